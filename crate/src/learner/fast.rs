//! The optimised loop of Algorithm 1 for the [`Fast`] rules (Q-learning, Eq. 1, and Q-SD,
//! Eq. 3) on the sparse table of [`super::table`]. This is the hot loop.
//!
//! The step loop is specialised per rule, per action count (9 and 16, the paper's grids) and
//! per "record a trace or not", and its remaining branches are the ones that predict well; see
//! the comments in `Learner::run_steps`. Everything is plain integer and IEEE `f32`/`f64`
//! arithmetic in a fixed order, so native and wasm builds agree bit for bit, and the results are
//! those of the dense loop of [`super::rivals`] with the same rule (tested below).

use super::greedy::greedy_walk;
use super::table::QTable;
use super::{Episode, Model};
use crate::rng::{Chance, RunRng};
use crate::rules::{learn, Algorithm, Fast, QLearning, Qsd};

/// One run of a [`Fast`] rule: its own Q-table (zero-initialised) and its own generator.
#[derive(Debug, Clone)]
pub struct Learner {
    table: QTable,
    rng: RunRng,
    next_episode: usize,
    /// The arm's position before the next episode (a cell, or the start index).
    rest: usize,
}

impl Learner {
    /// Run `run` of the experiment described by `model`.
    ///
    /// # Panics
    /// If the model's rule is not a [`Fast`] one ([`Algorithm::fast`]); the others run on
    /// [`super::RivalLearner`].
    pub fn new(model: &Model, states: usize, run: u64) -> Self {
        let algorithm = model.algorithm();
        assert!(algorithm.fast(), "{algorithm:?} runs on the dense loop");
        Learner {
            table: QTable::new(states, model.actions()),
            rng: RunRng::for_run(model.seed, run),
            next_episode: 0,
            rest: model.first_start(),
        }
    }

    /// How many episodes this run has learned from.
    pub fn episodes_done(&self) -> usize {
        self.next_episode
    }

    /// The most memory one run's table may take, over `states` states (for sizing blocks of runs
    /// side by side).
    pub fn max_bytes(m: &Model, states: usize) -> u64 {
        QTable::max_bytes(states, m.actions())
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
                self.learn::<true>(m, explore, t)
            }
            // An empty `Vec` does not allocate, and `TRACE = false` never touches it.
            None => self.learn::<false>(m, explore, &mut Vec::new()),
        }
    }

    /// Picks the copy of the loop specialised to the model's rule.
    #[inline(always)]
    fn learn<const TRACE: bool>(
        &mut self,
        m: &Model,
        explore: Chance,
        trace: &mut Vec<u8>,
    ) -> Episode {
        match m.algorithm() {
            Algorithm::Q => self.learn_sized::<QLearning, TRACE>(m, explore, trace),
            Algorithm::Qsd => self.learn_sized::<Qsd, TRACE>(m, explore, trace),
            other => unreachable!("{other:?} runs on the dense loop (see `Learner::new`)"),
        }
    }

    /// Picks a copy of the loop specialised to the paper's grids: with the action count a
    /// compile-time constant, row offsets are LEAs and the row passes are unrolled.
    ///
    /// Not inlined into the caller: the loop then gets the registers to itself instead of
    /// sharing them with the caller's per-episode bookkeeping (measured: faster).
    #[inline(never)]
    fn learn_sized<R: Fast, const TRACE: bool>(
        &mut self,
        m: &Model,
        explore: Chance,
        trace: &mut Vec<u8>,
    ) -> Episode {
        match m.actions() {
            9 => self.run_steps::<R, TRACE>(m, 9, explore, trace),
            16 => self.run_steps::<R, TRACE>(m, 16, explore, trace),
            n => self.run_steps::<R, TRACE>(m, n, explore, trace),
        }
    }

    /// The body of Algorithm 1 under rule `R` for `n` actions; `TRACE` records the chosen cells.
    #[inline(always)]
    fn run_steps<R: Fast, const TRACE: bool>(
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
        let mut prev = self.rest;
        let mut out = Episode::default();
        // Bit 0 of an outcome code is "object cell": or-ing the codes keeps, without a branch,
        // whether the episode ever tried one.
        let mut codes = 0usize;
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
            // The bootstrap of a `Fast` rule, max Q(s', ·), from the cached summary. Read before
            // this step's write: the target uses Q(s', ·) as it was, even if s' = s.
            let next_best = entries[next as usize].best;
            let terminated = next == goal;
            // No bootstrap from the terminal state, without a branch: its entry's maximum is
            // −0.0 (see `QTable::new`), and r + γ·(−0.0) = r + (−0.0) = r bit for bit.
            let mv = m.moves[prev * n + action];
            let target = R::target(m.rewards_f32[code], m.gamma, next_best, mv.cost);
            let old = row[action];
            let new = learn(old, target, m.alpha, R::penalty(mv.cost));
            row[action] = new;
            entries[state as usize] = here.after_write(action, old, new, row, mask);
            out.steps += 1;
            out.reward += m.rewards[code];
            out.distance += mv.distance;
            codes |= code;
            if TRACE {
                trace.push(action as u8);
            }
            prev = action;
            if terminated || out.steps >= m.max_steps {
                break terminated;
            }
            state = next;
        };
        out.touched_object = codes & 1 != 0;
        self.rng = rng;
        self.rest = m.next_start(prev);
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
            c.algorithm = Algorithm::Q;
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
    fn the_fast_loop_is_the_dense_loop_bit_for_bit() {
        // The dense loop runs any rule by the book (a pass over the row for every max and tie);
        // the fast loop must give the same episodes, tables and greedy walks.
        use crate::start::Start;
        for (preset, alg, scale, start) in [
            (Preset::Paper3x3, Algorithm::Qsd, 0.1, Start::Free),
            (Preset::Paper3x3, Algorithm::Qsd, 0.0, Start::Free),
            (Preset::Paper3x3, Algorithm::Q, 0.3, Start::Free),
            (Preset::Paper4x4, Algorithm::Qsd, 0.05, Start::Free),
            (Preset::Paper3x3, Algorithm::Qsd, 0.1, Start::Stay),
            (Preset::Paper4x4, Algorithm::Qsd, 0.05, Start::Stay),
            (Preset::Paper3x3, Algorithm::Qsd, 0.2, Start::Cell(0)),
        ] {
            let mut c = preset.config();
            c.algorithm = alg;
            c.scale = scale;
            c.start = start;
            c.episodes = 60;
            let checked = c.check().unwrap();
            let m = Model::new(&checked);
            let states = checked.layout().states();
            for run in 0..4 {
                let mut fast = Learner::new(&m, states, run);
                let mut dense = super::super::RivalLearner::new(&m, states, run);
                let (mut t1, mut t2) = (Vec::new(), Vec::new());
                for e in 0..m.episodes() {
                    let a = fast.episode(&m, Some(&mut t1));
                    let b = dense.episode(&m, Some(&mut t2));
                    assert_eq!(
                        (a, &t1),
                        (b, &t2),
                        "{alg:?} s = {scale} run {run} episode {e}"
                    );
                }
                let bits = |q: &[f32]| q.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&fast.q_table()), bits(dense.q_table()));
                assert_eq!(fast.greedy_episode(&m), dense.greedy_episode(&m));
            }
        }
    }

    /// The distance of `cells` visited in order, the arm starting over `from`.
    fn path(m: &Model, from: usize, cells: &[u8]) -> f64 {
        let n = m.actions();
        let mut prev = from;
        let mut sum = 0.0;
        for &g in cells {
            sum += m.moves[prev * n + g as usize].distance;
            prev = g as usize;
        }
        sum
    }

    #[test]
    fn under_stay_an_episode_starts_where_the_last_one_ended() {
        let (m, states) = model(|c| c.start = crate::start::Start::Stay);
        let mut l = Learner::new(&m, states, 3);
        let (mut first, mut second) = (Vec::new(), Vec::new());
        let a = l.episode(&m, Some(&mut first));
        assert_eq!(
            a.distance,
            path(&m, m.first_start(), &first),
            "the first is free"
        );
        let b = l.episode(&m, Some(&mut second));
        let last = *first.last().unwrap() as usize;
        assert_eq!(b.distance, path(&m, last, &second));
        // The free start would have cost less whenever the second episode begins elsewhere.
        let free = path(&m, m.first_start(), &second);
        assert!(last == second[0] as usize || b.distance > free);
    }

    #[test]
    fn touching_an_object_is_recorded_and_does_not_count_as_clean() {
        // ε = 1: every move random, so early episodes try G5 (cell 4) now and then.
        let (m, states) = model(|c| c.epsilon = 1.0);
        let mut l = Learner::new(&m, states, 0);
        let mut trace = Vec::new();
        let (mut touched, mut clean) = (0, 0);
        for _ in 0..m.episodes() {
            let e = l.episode(&m, Some(&mut trace));
            assert_eq!(e.touched_object, trace.contains(&4));
            assert_eq!(e.clean(), e.terminated && !trace.contains(&4));
            touched += usize::from(e.touched_object);
            clean += usize::from(e.clean());
        }
        assert!(touched > 0 && touched < m.episodes(), "{touched}");
        assert!(clean <= m.episodes() - touched);
    }

    #[test]
    #[should_panic(expected = "dense loop")]
    fn a_rival_rule_is_refused() {
        let (m, states) = model(|c| c.algorithm = Algorithm::Sarsa);
        Learner::new(&m, states, 0);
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
