//! One run of Algorithm 1: a fresh Q-table learning over episodes. This is the hot loop.
//!
//! The results are exactly those of the textbook loop (a dense table, `max` and ties found by a
//! pass over the row); what makes it fast is how the table is kept:
//!
//! * **Each state's row summary is cached** in an `Entry`: the maximum, how many actions
//!   tie at it, which one when it is unique, and where the row is stored. A step changes one Q
//!   value, so the summary is updated from the old and the new value in O(1); the row is
//!   rescanned only when its unique maximum drops. `max Q(s', ·)` and a greedy choice with a
//!   unique maximum are then one 8-byte load instead of a pass over the row.
//! * **Each row's tie mask** (the actions at its maximum) is kept alongside, so breaking a tie
//!   uniformly at random is one draw and a branch-free bit selection
//!   ([`crate::policy::nth_set_bit`]). A scan that stops at the chosen tie mispredicts
//!   about once per tied action, and was the single most expensive part of a step.
//! * **The table is sparse**: a row gets storage when its state is first visited; until then
//!   it is the shared all-zero row, as in a zero-initialised dense table. A 4×4 run visits about
//!   140 of its 4096 states, and zeroing a dense 256 KiB table per run cost over 4 ns per step.
//!
//! The step loop itself is specialised per action count (9 and 16, the paper's grids) and per
//! "record a trace or not", and its remaining branches are the ones that predict well; see the
//! comments in `Learner::run_steps`. Everything is plain integer and IEEE `f32`/`f64` arithmetic
//! in a fixed order, so native and wasm builds agree bit for bit.

use crate::config::Checked;
use crate::distance::DistanceTable;
use crate::env::{Dynamics, Rewards};
use crate::policy::{max_value, nth_set_bit, schedule, tie_mask};
use crate::rng::{Chance, RunRng};
use crate::rules::{learn, Algorithm};

pub mod rivals;

/// The cost of one move, precomputed for every (previous cell, chosen cell) pair.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Move {
    /// What the update rule subtracts for this move: `s × dmetric` for Q-SD, `+0.0` for Q
    /// ([`crate::rules::Algorithm::penalty`]), so the loop never branches on the algorithm.
    penalty: f32,
    /// `dmetric` as the `f32` the distance table holds, widened once here instead of every step.
    distance: f64,
}

/// Everything the runs of an experiment share, precomputed once from a [`Checked`] config.
#[derive(Debug, Clone)]
pub struct Model {
    dynamics: Dynamics,
    distances: DistanceTable,
    /// `moves[from * actions + to]`, `from` up to and including the start index.
    moves: Vec<Move>,
    explore: Vec<Chance>,
    /// Rewards by [`Dynamics::transition_code`], as summed (`f64`) and as learned from (`f32`).
    rewards: [f64; 4],
    rewards_f32: [f32; 4],
    alpha: f32,
    gamma: f32,
    max_steps: u32,
    seed: u64,
    /// The rule, the scale factor and ε per episode, for the rival rules' loop ([`rivals`]).
    algorithm: Algorithm,
    scale: f32,
    epsilons: Vec<f32>,
}

impl Model {
    /// Precomputes transitions, distances and the ε schedule of `checked`.
    pub fn new(checked: &Checked) -> Self {
        let c = checked.config();
        let layout = checked.layout();
        let rewards = Rewards {
            by_outcome: [c.reward_clean, c.reward_object, c.reward_repeat],
        };
        let distances = DistanceTable::new(layout, c.distance, c.start);
        let scale = c.scale as f32;
        let moves = (0..=layout.cells())
            .flat_map(|from| distances.row(from).iter())
            .map(|&d| Move {
                penalty: c.algorithm.penalty(scale, d),
                distance: f64::from(d),
            })
            .collect();
        Model {
            dynamics: Dynamics::new(layout),
            distances,
            moves,
            explore: schedule(c.epsilon, c.epsilon_decay, c.epsilon_min, c.episodes),
            rewards: rewards.by_code(),
            rewards_f32: rewards.by_code().map(|r| r as f32),
            alpha: c.alpha as f32,
            gamma: c.gamma as f32,
            max_steps: c.max_steps,
            seed: c.seed,
            algorithm: c.algorithm,
            scale,
            epsilons: crate::policy::epsilons(
                c.epsilon,
                c.epsilon_decay,
                c.epsilon_min,
                c.episodes,
            )
            .into_iter()
            .map(|e| e as f32)
            .collect(),
        }
    }

    /// The update rule.
    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    /// Number of actions (cells).
    pub fn actions(&self) -> usize {
        self.dynamics.actions()
    }

    /// Episodes per run.
    pub fn episodes(&self) -> usize {
        self.explore.len()
    }
}

/// What one episode did: the per-episode quantities that the metrics average.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Episode {
    /// Reached `S_T` (every free cell clean) before the step limit.
    pub terminated: bool,
    /// Steps taken.
    pub steps: u32,
    /// Summed reward (Eq. 2).
    pub reward: f64,
    /// Summed `dmetric`: the distance the arm moved.
    pub distance: f64,
}

/// Fields of [`Entry::packed`], low bits first: the argmax (6 bits: at most 64 actions), the
/// number of ties minus one (6 bits; minus one so that "unique maximum" is a single test against
/// zero) and the row's slot in [`QTable::rows`] (20 bits; a layout has at most 2¹⁸ states).
const ARG_BITS: u32 = 6;
const EXTRA_BITS: u32 = 6;
const SLOT_SHIFT: u32 = ARG_BITS + EXTRA_BITS;
const ARG_MASK: u32 = (1 << ARG_BITS) - 1;
const EXTRA_MASK: u32 = ((1 << EXTRA_BITS) - 1) << ARG_BITS;
/// Most actions an [`Entry`] can describe (and a tie mask hold).
const MAX_ACTIONS: usize = 1 << ARG_BITS;
/// Most rows a [`QTable`] can address.
const MAX_SLOTS: usize = 1 << (32 - SLOT_SHIFT);

/// What the table knows about one state's row without reading it: `max_a Q(s, a)`, how many
/// actions reach it, the action that does when it is unique, and where the row is stored.
/// Packed into 8 bytes: a run initialises one per state (32 KiB for 4×4, where the dense table
/// was 256 KiB), and a step reads it with one load.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry {
    best: f32,
    packed: u32,
}

impl Entry {
    #[inline(always)]
    fn new(best: f32, ties: u32, arg: usize, slot: usize) -> Self {
        debug_assert!((1..=64).contains(&ties) && arg < MAX_ACTIONS && slot < MAX_SLOTS);
        Entry {
            best,
            packed: (slot as u32) << SLOT_SHIFT | (ties - 1) << ARG_BITS | arg as u32,
        }
    }

    /// A state never visited: the all-zero row (every action ties), in the shared zero slot.
    fn unvisited(actions: usize) -> Self {
        Entry::new(0.0, actions as u32, 0, 0)
    }

    /// Summarises a row stored at `slot` and sets its tie `mask`: two passes, the maximum and
    /// then the mask, from which the tie count and the first maximising action follow.
    #[inline(always)]
    fn scan(row: &[f32], slot: usize, mask: &mut u64) -> Self {
        let best = max_value(row);
        let m = tie_mask(row, best);
        *mask = m;
        Entry::new(best, m.count_ones(), m.trailing_zeros() as usize, slot)
    }

    /// How many actions reach the maximum.
    #[inline(always)]
    fn ties(self) -> u32 {
        ((self.packed & EXTRA_MASK) >> ARG_BITS) + 1
    }

    /// Exactly one action reaches the maximum.
    #[inline(always)]
    fn unique(self) -> bool {
        self.packed & EXTRA_MASK == 0
    }

    /// The unique maximising action; meaningful only when [`Self::unique`].
    #[inline(always)]
    fn arg(self) -> usize {
        (self.packed & ARG_MASK) as usize
    }

    /// Where the row is stored (0: the shared zero row of unvisited states).
    #[inline(always)]
    fn slot(self) -> usize {
        (self.packed >> SLOT_SHIFT) as usize
    }

    #[inline(always)]
    fn with_ties(self, ties: u32) -> Self {
        Entry {
            best: self.best,
            packed: self.packed & !EXTRA_MASK | (ties - 1) << ARG_BITS,
        }
    }

    #[inline(always)]
    fn with_arg(self, arg: u32) -> Self {
        Entry {
            best: self.best,
            packed: self.packed & !ARG_MASK | arg,
        }
    }

    #[inline(always)]
    fn with_slot(self, slot: usize) -> Self {
        Entry {
            best: self.best,
            packed: self.packed & ((1 << SLOT_SHIFT) - 1) | (slot as u32) << SLOT_SHIFT,
        }
    }

    /// The greedy action of this row (of `n` actions, `mask` its tie mask), ties broken
    /// uniformly at random: no draw and no look at the mask when the maximum is unique (most
    /// steps, once learning has separated the values). The same draws, and the same choice, as
    /// [`crate::policy::greedy`] on the row.
    #[inline(always)]
    fn greedy(self, mask: u64, n: usize, rng: &mut RunRng) -> usize {
        if self.unique() {
            self.arg()
        } else {
            nth_set_bit(mask, rng.below(self.ties()), n)
        }
    }

    /// The summary after `Q(s, a)` changed from `old` to `new` (`row` already holds `new`), with
    /// the row's tie `mask` kept up to date alongside.
    ///
    /// Branches, not selects: whether `new` rises above the maximum depends on a long chain of
    /// float operations, and with selects the next step (whenever it stays in this state) had to
    /// wait for that chain; predicted branches let it go ahead. (Measured: selects were slower.)
    #[inline(always)]
    fn after_write(self, a: usize, old: f32, new: f32, row: &[f32], mask: &mut u64) -> Self {
        let best = self.best;
        let bit = 1u64 << a;
        if new > best {
            *mask = bit;
            Entry::new(new, 1, a, self.slot())
        } else if old == best {
            if new == best {
                self
            } else {
                self.leave(bit, row, mask)
            }
        } else if new == best {
            *mask |= bit;
            self.with_ties(self.ties() + 1)
        } else {
            self
        }
    }

    /// The action at `bit`, one of the maximising ones, dropped below the maximum.
    #[inline(always)]
    fn leave(self, bit: u64, row: &[f32], mask: &mut u64) -> Self {
        let ties = self.ties();
        if ties == 1 {
            // The maximum itself dropped: only a pass over the row can tell the new one.
            return Entry::scan(row, self.slot(), mask);
        }
        *mask &= !bit;
        let left = self.with_ties(ties - 1);
        if ties == 2 {
            // One action is left at the maximum: it is the new unique argmax.
            left.with_arg(mask.trailing_zeros())
        } else {
            left
        }
    }
}

/// Rows a run starts with (one `memset` per growth rather than a call per new state). The
/// paper's runs visit about 70 (3×3) and 140 (4×4) states; storage then doubles as needed.
const FIRST_ROWS: usize = 128;

/// A run's Q-table, sparse by state (see the module docs): an [`Entry`] per state, and the rows
/// (`actions` values each) and tie masks of the states visited so far, by slot. Slot 0 is the
/// all-zero row that every unvisited entry points at; no update writes it.
#[derive(Debug, Clone)]
struct QTable {
    actions: usize,
    entries: Vec<Entry>,
    /// Row storage, `actions` values per slot; slots `used..` are zeroed and waiting.
    rows: Vec<f32>,
    /// `masks[slot]`: which actions of that row reach its maximum.
    masks: Vec<u64>,
    used: usize,
    /// Slots a run can need at most: the zero row plus one per state.
    max_rows: usize,
}

impl QTable {
    fn new(states: usize, actions: usize) -> Self {
        // Guaranteed by the layout limits (at most 64 cells, a 32 MiB dense table).
        assert!((1..=MAX_ACTIONS).contains(&actions) && states < MAX_SLOTS);
        let mut entries = vec![Entry::unvisited(actions); states];
        // The terminal state S_T (every free cell clean) is the last state. An episode ends on
        // reaching it, so its row is never updated; its maximum is stored as −0.0 (equal to the
        // row's 0.0) so that bootstrapping from it adds exactly nothing: `x + (−0.0) == x` for
        // every `x`, while `−0.0 + 0.0` would be `+0.0`. The loop then needs no branch for
        // "no bootstrap at the terminal state".
        entries[states - 1].best = -0.0;
        let mut t = QTable {
            actions,
            entries,
            rows: Vec::new(),
            masks: Vec::new(),
            used: 1,
            max_rows: states + 1,
        };
        QTable::grow(&mut t.rows, &mut t.masks, actions, t.max_rows);
        t
    }

    /// Zeroes more rows (as many as there are, at least [`FIRST_ROWS`]), never beyond `max_rows`.
    #[cold]
    #[inline(never)]
    fn grow(rows: &mut Vec<f32>, masks: &mut Vec<u64>, actions: usize, max_rows: usize) {
        let have = masks.len();
        let more = have.max(FIRST_ROWS).min(max_rows - have);
        rows.resize((have + more) * actions, 0.0);
        // A zero row: every action ties.
        masks.resize(have + more, u64::MAX >> (MAX_ACTIONS - actions));
    }

    /// The dense table, row-major by state.
    fn dense(&self) -> Vec<f32> {
        let n = self.actions;
        self.entries
            .iter()
            .flat_map(|e| &self.rows[e.slot() * n..(e.slot() + 1) * n])
            .copied()
            .collect()
    }

    /// Checks every cached summary and mask against its row (tests).
    #[cfg(test)]
    fn check(&self) {
        let n = self.actions;
        for (state, e) in self.entries.iter().enumerate() {
            let row = &self.rows[e.slot() * n..(e.slot() + 1) * n];
            let m = crate::policy::row_max(row);
            assert_eq!(e.best, m.best, "state {state}: {row:?}");
            assert_eq!(e.ties(), m.ties, "state {state}: {row:?}");
            if m.ties == 1 {
                assert_eq!(e.arg(), m.first, "state {state}: {row:?}");
            }
            assert_eq!(self.masks[e.slot()], tie_mask(row, m.best), "state {state}");
        }
    }
}

/// One run: its own Q-table (zero-initialised) and its own generator.
#[derive(Debug, Clone)]
pub struct Learner {
    table: QTable,
    rng: RunRng,
    next_episode: usize,
}

impl Learner {
    /// Run `run` of the experiment described by `model`.
    pub fn new(model: &Model, states: usize, run: u64) -> Self {
        Learner {
            table: QTable::new(states, model.actions()),
            rng: RunRng::for_run(model.seed, run),
            next_episode: 0,
        }
    }

    /// How many episodes this run has learned from.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// The Q-table, row-major by state (`Q[S, G]`), expanded from the sparse storage.
    pub fn q_table(&self) -> Vec<f32> {
        self.table.dense()
    }

    /// Learns from the next episode (Algorithm 1). Records the chosen cells into `trace` if given.
    pub fn episode(&mut self, m: &Model, trace: Option<&mut Vec<u8>>) -> Episode {
        let explore = m.explore[self.next_episode];
        self.next_episode += 1;
        match trace {
            Some(t) => {
                t.clear();
                self.learn_sized::<true>(m, explore, t)
            }
            // An empty `Vec` does not allocate, and `TRACE = false` never touches it.
            None => self.learn_sized::<false>(m, explore, &mut Vec::new()),
        }
    }

    /// Picks a copy of the loop specialised to the paper's grids: with the action count a
    /// compile-time constant, row offsets are LEAs and the row passes are unrolled.
    ///
    /// Not inlined into the caller: the loop then gets the registers to itself instead of
    /// sharing them with the caller's per-episode bookkeeping (measured: faster).
    #[inline(never)]
    fn learn_sized<const TRACE: bool>(
        &mut self,
        m: &Model,
        explore: Chance,
        trace: &mut Vec<u8>,
    ) -> Episode {
        match m.actions() {
            9 => self.run_steps::<TRACE>(m, 9, explore, trace),
            16 => self.run_steps::<TRACE>(m, 16, explore, trace),
            n => self.run_steps::<TRACE>(m, n, explore, trace),
        }
    }

    /// The body of Algorithm 1 for `n` actions; `TRACE` records the chosen cells.
    #[inline(always)]
    fn run_steps<const TRACE: bool>(
        &mut self,
        m: &Model,
        n: usize,
        explore: Chance,
        trace: &mut Vec<u8>,
    ) -> Episode {
        let QTable {
            entries,
            rows: storage,
            masks: mask_storage,
            used,
            max_rows,
            ..
        } = &mut self.table;
        // Plain slices rather than the `Vec`s: their pointers and lengths then stay in registers
        // (a store through a `Vec`'s buffer could, for all the compiler knows, change the `Vec`
        // itself). `rows` and `masks` are re-sliced only when storage grows.
        let entries = &mut entries[..];
        let mut rows = &mut storage[..];
        let mut masks = &mut mask_storage[..];
        // A local copy keeps the generator state in registers for the whole episode instead of
        // a store and a reload through `self` around every draw.
        let mut rng = self.rng.clone();
        let goal = m.dynamics.all_clean();
        let mut state = 0u32;
        let mut prev = m.distances.start_index();
        let mut out = Episode::default();
        out.terminated = loop {
            // Loaded afresh rather than carried over from last step's look at `next`: when the
            // state changed (most steps) this load does not wait for last step's update, which
            // ends a long chain of float operations.
            let mut here = entries[state as usize];
            if here.slot() == 0 {
                // First visit: the state gets its own (zero) row. Done before any float is live,
                // because the rare growth call clobbers every vector register.
                here = here.with_slot(*used);
                *used += 1;
                if *used > mask_storage.len() {
                    QTable::grow(storage, mask_storage, n, *max_rows);
                }
                rows = &mut storage[..];
                masks = &mut mask_storage[..];
            }
            let row = &mut rows[here.slot() * n..][..n];
            let mask = &mut masks[here.slot()];
            let action = if explore.happens(&mut rng) {
                rng.below(n as u32) as usize
            } else {
                here.greedy(*mask, n, &mut rng)
            };
            let (next, code) = m.dynamics.transition_code(state, action);
            // Read before this step's write: the target uses Q(s', ·) as it was, even if s' = s.
            let next_best = entries[next as usize].best;
            let terminated = next == goal;
            // No bootstrap from the terminal state, without a branch: its entry's maximum is
            // −0.0 (see `QTable::new`), and r + γ·(−0.0) = r + (−0.0) = r bit for bit.
            let target = m.rewards_f32[code] + m.gamma * next_best;
            let mv = m.moves[prev * n + action];
            let old = row[action];
            let new = learn(old, target, m.alpha, mv.penalty);
            row[action] = new;
            entries[state as usize] = here.after_write(action, old, new, row, mask);
            out.steps += 1;
            out.reward += m.rewards[code];
            out.distance += mv.distance;
            if TRACE {
                trace.push(action as u8);
            }
            if terminated || out.steps >= m.max_steps {
                break terminated;
            }
            state = next;
            prev = action;
        };
        self.rng = rng;
        out
    }

    /// Follows the learned policy greedily (ε = 0, no learning) for one episode; returns what it did
    /// and the cleaning sequence. Ties are still broken at random, from this run's generator.
    pub fn greedy_episode(&mut self, m: &Model) -> (Episode, Vec<u8>) {
        let n = m.actions();
        let (table, rng) = (&self.table, &mut self.rng);
        greedy_walk(m, |state, _| {
            let here = table.entries[state as usize];
            here.greedy(table.masks[here.slot()], n, rng)
        })
    }
}

/// One greedy episode (ε = 0, no learning), whatever the table: `choose(state, prev)` picks each
/// action (`prev` is the arm's cell, or the start index before the first move).
pub(crate) fn greedy_walk(
    m: &Model,
    mut choose: impl FnMut(u32, usize) -> usize,
) -> (Episode, Vec<u8>) {
    let n = m.actions();
    let goal = m.dynamics.all_clean();
    let mut state = 0u32;
    let mut prev = m.distances.start_index();
    let mut out = Episode::default();
    let mut sequence = Vec::with_capacity(m.max_steps.min(64) as usize);
    while out.steps < m.max_steps {
        let action = choose(state, prev);
        let (next, code) = m.dynamics.transition_code(state, action);
        out.steps += 1;
        out.reward += m.rewards[code];
        out.distance += m.moves[prev * n + action].distance;
        sequence.push(action as u8);
        if next == goal {
            out.terminated = true;
            break;
        }
        state = next;
        prev = action;
    }
    (out, sequence)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets::Preset;

    fn model(edit: impl FnOnce(&mut crate::config::Config)) -> (Model, usize) {
        let mut c = Preset::Paper3x3.config();
        edit(&mut c);
        let checked = c.check().unwrap();
        (Model::new(&checked), checked.layout().states())
    }

    #[test]
    fn a_terminated_episode_cleaned_every_free_cell() {
        let (m, states) = model(|c| c.max_steps = 1000);
        let mut l = Learner::new(&m, states, 0);
        let mut trace = Vec::new();
        let e = l.episode(&m, Some(&mut trace));
        assert!(e.terminated);
        for g in [0, 1, 2, 3, 5, 6, 7, 8] {
            assert!(trace.contains(&g), "cell {g} never cleaned: {trace:?}");
        }
        assert_eq!(trace.len() as u32, e.steps);
    }

    #[test]
    fn first_update_matches_eq3_by_hand() {
        // One step on a zero table: Q(s0, a) = α·r − s·0 (first move is free).
        let (m, states) = model(|c| {
            c.max_steps = 1;
            c.epsilon = 0.0;
            c.scale = 0.5;
        });
        let mut l = Learner::new(&m, states, 3);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let a = trace[0] as usize;
        let want = if a == 4 { -0.3 } else { 0.3 };
        assert!((l.q_table()[a] - want).abs() < 1e-7);
    }

    #[test]
    fn second_move_pays_the_distance_penalty() {
        let (m, states) = model(|c| {
            c.max_steps = 2;
            c.scale = 0.5;
            c.alpha = 1.0;
            c.gamma = 0.0;
        });
        let mut l = Learner::new(&m, states, 5);
        let mut trace = Vec::new();
        l.episode(&m, Some(&mut trace));
        let (a0, a1) = (trace[0] as usize, trace[1] as usize);
        let layout = crate::layout::Layout::new(3, 3, &[4]).unwrap();
        let d = crate::distance::DistanceModel::Euclidean.between(&layout, a0, a1) as f32;
        let (s1, _) = m.dynamics.transition(0, a0);
        let r = m.rewards_f32[m.dynamics.transition(s1, a1).1 as usize];
        let got = l.q_table()[s1 as usize * 9 + a1];
        assert!(
            (got - (r - 0.5 * d)).abs() < 1e-6,
            "{got} vs {}",
            r - 0.5 * d
        );
    }

    /// Trains `runs` runs of `episodes` episodes (one with a trace) and checks every cached
    /// row summary and tie mask against a pass over its row.
    fn check_summaries(preset: Preset, edit: impl Fn(&mut crate::config::Config)) {
        let mut c = preset.config();
        edit(&mut c);
        let checked = c.check().unwrap();
        let m = Model::new(&checked);
        for run in 0..3 {
            let mut l = Learner::new(&m, checked.layout().states(), run);
            let mut trace = Vec::new();
            for e in 0..m.episodes() {
                let ep = l.episode(&m, (e % 7 == 0).then_some(&mut trace));
                assert!(ep.steps >= 1 && ep.steps <= m.max_steps);
            }
            l.table.check();
            l.greedy_episode(&m);
        }
    }

    #[test]
    fn cached_summaries_match_the_rows() {
        // Rising maxima (s = 0), falling ones (large s: many rescans), Q-learning, exploration
        // only, a decaying ε, the 4×4 grid and the generic (not specialised) action count.
        check_summaries(Preset::Paper3x3, |c| c.episodes = 300);
        check_summaries(Preset::Paper3x3, |c| c.scale = 0.24);
        check_summaries(Preset::Paper3x3, |c| {
            c.algorithm = crate::rules::Algorithm::Q;
            c.scale = 0.5;
        });
        check_summaries(Preset::Paper3x3, |c| c.epsilon = 1.0);
        check_summaries(Preset::Paper3x3, |c| {
            c.epsilon = 0.9;
            c.epsilon_decay = 0.95;
        });
        check_summaries(Preset::Paper4x4, |c| c.scale = 0.08);
        check_summaries(Preset::Paper3x3, |c| {
            c.grid = "2x3".into();
            c.objects = vec![];
            c.scale = 0.1;
        });
        check_summaries(Preset::Paper3x3, |c| {
            c.grid = "8x8".into();
            c.objects = (0..52).collect();
            c.max_steps = 40;
            c.scale = 0.01;
        });
    }

    #[test]
    fn the_terminal_row_is_never_written() {
        let (m, states) = model(|c| c.episodes = 200);
        let mut l = Learner::new(&m, states, 1);
        for _ in 0..m.episodes() {
            l.episode(&m, None);
        }
        let goal = states - 1;
        assert_eq!(l.table.entries[goal].slot(), 0);
        assert_eq!(l.table.entries[goal].best.to_bits(), (-0.0f32).to_bits());
        assert!(l.q_table()[goal * 9..].iter().all(|&q| q == 0.0));
    }

    #[test]
    fn greedy_episode_respects_the_step_limit() {
        let (m, states) = model(|_| {});
        let mut l = Learner::new(&m, states, 0);
        let (e, seq) = l.greedy_episode(&m);
        assert!(e.steps <= 10);
        assert_eq!(seq.len() as u32, e.steps);
    }
}
