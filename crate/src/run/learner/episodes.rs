//! The hot loop: a run's episodes of Algorithm 1 under a [`Fast`] rule (Q-learning, Eq. 1, and
//! Q-SD, Eq. 3) on the sparse table of [`super::table`], step by step.
//!
//! Most steps are on a settled row (visited, its maximum unique): a greedy step draws once and
//! its summary update asks one question (is the moved maximum still above the row's bound on
//! the rest?); an exploring one draws its cell, and when that is not the maximum and stays below
//! it, only the bound can change. Tied and new rows take a second path, complete in itself, with
//! a branch-free summary update. The choice between the two is made once, right after the ε
//! draw, and nothing decided on one side is carried to the other (carried flags cost registers,
//! and the loop has few to spare). Two runs interleaved step by step, a branch-free ε choice and
//! a copy of the loop per layout as a function of its own were all measured slower (README,
//! Speed).
//!
//! The loop is specialised per rule, per action count (9 and 16, the paper's grids) and per
//! "record a trace or not", and runs many episodes per call so that the per-episode work joins
//! it. Everything is plain integer and IEEE `f32`/`f64` arithmetic in a fixed order, so native
//! and wasm builds agree bit for bit, and the results are those of the dense loop of
//! [`super::rivals`] with the same rule (tested in `fast.rs`).

use super::fast::Learner;
use super::model::Move;
use super::table::{raise_bound, Entry, QTable};
use super::{Episode, Model};
use crate::learn::policy::nth_set_bit;
use crate::learn::rng::{Chance, RunRng};
use crate::learn::rules::{learn, Algorithm, Fast, QLearning, Qsd};
use crate::task::env::transition_by_bit;
use std::hint::select_unpredictable;

/// What every step reads from the model, sliced to lengths the compiler can see (in the
/// specialised copies they are constants, so bounds checks compare with immediates and hold no
/// register).
struct Tables<'m> {
    bits: &'m [u32],
    moves: &'m [Move],
    rewards: [f64; 4],
    rewards_f32: [f32; 4],
    alpha: f32,
    gamma: f32,
    goal: u32,
    max_steps: u32,
}

impl<'m> Tables<'m> {
    #[inline(always)]
    fn new(m: &'m Model, n: usize) -> Self {
        Tables {
            bits: &m.dynamics.bits()[..n],
            moves: &m.moves[..(n + 1) * n],
            rewards: m.rewards,
            rewards_f32: m.rewards_f32,
            alpha: m.alpha,
            gamma: m.gamma,
            goal: m.dynamics.all_clean(),
            max_steps: m.max_steps,
        }
    }
}

/// One episode in flight: the run's table as plain slices and every loop variable. Plain
/// slices rather than the `Vec`s: their pointers and lengths then stay in registers (a store
/// through a `Vec`'s buffer could, for all the compiler knows, change the `Vec` itself).
struct Flight<'a> {
    entries: &'a mut [Entry],
    rows: &'a mut [f32],
    masks: &'a mut [u64],
    used: usize,
    /// A copy of the run's generator, so its state stays in registers; written back at the end.
    rng: RunRng,
    explore: Chance,
    state: u32,
    prev: usize,
    out: Episode,
    /// The or of the steps' outcome codes: bit 0 is "object cell", so it keeps, without a
    /// branch, whether the episode ever tried one.
    codes: usize,
    /// Where the generator, the slot count and the arm's position go back to.
    home: (&'a mut RunRng, &'a mut usize, &'a mut usize),
}

impl<'a> Flight<'a> {
    /// Starts the next episode of `l`.
    fn new(l: &'a mut Learner, m: &Model, states: usize) -> Self {
        let explore = m.explore[l.next_episode];
        l.next_episode += 1;
        // Room for every first visit the episode can make: the loop then never checks.
        l.table.reserve(m.max_steps);
        let Learner {
            table, rng, rest, ..
        } = l;
        let QTable {
            entries,
            rows,
            masks,
            used,
            ..
        } = table;
        Flight {
            entries: &mut entries[..states],
            rows,
            masks,
            used: *used,
            rng: rng.clone(),
            explore,
            state: 0,
            prev: *rest,
            out: Episode::default(),
            codes: 0,
            home: (rng, used, rest),
        }
    }

    /// Ends the episode: the generator, the slot count and the arm's position go back to the
    /// run.
    fn finish(self, m: &Model) -> Episode {
        let (rng, used, rest) = self.home;
        *rng = self.rng;
        *used = self.used;
        *rest = m.next_start(self.prev);
        Episode {
            touched_object: self.codes & 1 != 0,
            ..self.out
        }
    }

    /// One step of Algorithm 1 under rule `R` with `n` actions; `false` once the episode has
    /// ended (at `goal` or the step limit). Records the chosen cell into `trace` if `TRACE`.
    #[inline(always)]
    fn step<R: Fast, const TRACE: bool>(
        &mut self,
        t: &Tables,
        n: usize,
        trace: &mut Vec<u8>,
    ) -> bool {
        let state = self.state;
        let here = self.entries[state as usize];
        // ε-greedy (Algorithm 1, line 4), then the update, on one of two paths (module doc).
        // A 1-action row is unique even unvisited, and has no slot yet.
        let explore = self.explore.happens(&mut self.rng);
        let (action, next, code, distance) = if here.unique() & (n > 1 || here.slot() != 0) {
            let (slot, arg) = (here.slot(), here.arg());
            let action = if explore {
                self.rng.below(n as u32) as usize
            } else {
                arg
            };
            let (next, code, mv, old, new) = self.learn::<R>(t, n, state, slot, action);
            let bound = slot * (n + 1) + n;
            if action == arg {
                // The unique maximum moved, up or down: still the maximum while above every
                // other value, which the row's bound tells without a look at the row.
                self.entries[state as usize] = if new > self.rows[bound] {
                    here.with_best(new)
                } else {
                    let row = &mut self.rows[slot * (n + 1)..][..n + 1];
                    let (entry, mask, second) = Entry::scan(&row[..n], slot);
                    self.masks[slot] = mask;
                    row[n] = second;
                    entry
                };
            } else if new < here.best() {
                // Another value moved and stays below the maximum: only the bound may change.
                self.rows[bound] = raise_bound(self.rows[bound], new);
            } else {
                let row = &mut self.rows[slot * (n + 1)..][..n + 1];
                let (entry, mask, second) = here.after_write(
                    slot,
                    action,
                    old,
                    new,
                    (self.masks[slot], row[n]),
                    &row[..n],
                );
                self.entries[state as usize] = entry;
                self.masks[slot] = mask;
                row[n] = second;
            }
            (action, next, code, mv)
        } else {
            // A tie or a first visit. First visit: the state gets its own (zero) row, without a
            // branch (first visits are common early on and unpredictable).
            let fresh = here.slot() == 0;
            let slot = select_unpredictable(fresh, self.used, here.slot());
            self.used += usize::from(fresh);
            let mask = self.masks[slot];
            let action = if explore {
                self.rng.below(n as u32) as usize
            } else {
                nth_set_bit(mask, self.rng.below(here.ties()), n)
            };
            let (next, code, mv, old, new) = self.learn::<R>(t, n, state, slot, action);
            let bound = slot * (n + 1) + n;
            let bounds = (mask, self.rows[bound]);
            // With two actions or more the row ties here, so the action was not the only
            // maximum; a 1-action row's first visit is.
            let (entry, mask, second) = if n > 1 {
                here.after_write_beside(slot, action, old, new, bounds)
            } else {
                here.after_write(slot, action, old, new, bounds, &self.rows[bound - n..bound])
            };
            self.entries[state as usize] = entry;
            self.masks[slot] = mask;
            self.rows[bound] = second;
            (action, next, code, mv)
        };
        self.out.steps += 1;
        self.out.reward += t.rewards[code];
        self.out.distance += distance;
        self.codes |= code;
        if TRACE {
            trace.push(action as u8);
        }
        self.prev = action;
        self.state = next;
        let terminated = next == t.goal;
        self.out.terminated = terminated;
        !terminated && self.out.steps < t.max_steps
    }

    /// Takes `action` in `state` (its row at `slot`) and learns from it (Eq. 1 or Eq. 3 by
    /// `R`): returns the next state, the outcome code, the distance moved and the old and new
    /// `Q(state, action)`.
    #[inline(always)]
    fn learn<R: Fast>(
        &mut self,
        t: &Tables,
        n: usize,
        state: u32,
        slot: usize,
        action: usize,
    ) -> (u32, usize, f64, f32, f32) {
        let (next, code) = transition_by_bit(state, t.bits[action]);
        // The bootstrap of a `Fast` rule, max Q(s', ·), from the cached summary. Read before
        // this step's write: the target uses Q(s', ·) as it was, even if s' = s. No bootstrap
        // from the terminal state, without a branch: its entry's maximum is −0.0 (see
        // `QTable::new`), and r + γ·(−0.0) = r + (−0.0) = r bit for bit.
        let next_best = self.entries[next as usize].best();
        let mv = t.moves[self.prev * n + action];
        let target = R::target(t.rewards_f32[code], t.gamma, next_best, mv.scaled_distance);
        let q = &mut self.rows[slot * (n + 1) + action];
        let old = *q;
        let new = learn(old, target, t.alpha, R::penalty(mv.scaled_distance));
        *q = new;
        (next, code, mv.distance, old, new)
    }
}

/// Learns from the next `count` episodes of `l` (Algorithm 1), handing each to
/// `each(episode index, episode)`; records the last one's chosen cells into `trace` if given.
/// One call runs many episodes so that the per-episode work (the sums of `each`) joins the
/// specialised loop instead of a chain of dispatches per episode.
pub(super) fn train(
    m: &Model,
    l: &mut Learner,
    count: usize,
    each: &mut dyn FnMut(usize, &Episode),
    trace: Option<&mut Vec<u8>>,
) {
    match trace {
        Some(t) => by_rule::<true>(m, l, count, each, t),
        // An empty `Vec` does not allocate, and `TRACE = false` never touches it.
        None => by_rule::<false>(m, l, count, each, &mut Vec::new()),
    }
}

/// Picks the copy of the loop specialised to the model's rule.
#[inline(always)]
fn by_rule<const TRACE: bool>(
    m: &Model,
    l: &mut Learner,
    count: usize,
    each: &mut dyn FnMut(usize, &Episode),
    trace: &mut Vec<u8>,
) {
    match m.algorithm() {
        Algorithm::Q => sized::<QLearning, TRACE>(m, l, count, each, trace),
        Algorithm::Qsd => sized::<Qsd, TRACE>(m, l, count, each, trace),
        other => unreachable!("{other:?} runs on the dense loop (see `Learner::new`)"),
    }
}

/// Picks a copy of the loop specialised to the paper's grids: with the action count a
/// compile-time constant, row offsets are LEAs and the tie selection is unrolled.
#[inline(never)]
fn sized<R: Fast, const TRACE: bool>(
    m: &Model,
    l: &mut Learner,
    count: usize,
    each: &mut dyn FnMut(usize, &Episode),
    trace: &mut Vec<u8>,
) {
    // The paper's layouts: 9 actions over 2⁸ states, 16 over 2¹².
    match (m.actions(), l.table.entries.len()) {
        (9, 256) => episodes::<R, TRACE>(m, 9, 256, l, count, each, trace),
        (16, 4096) => episodes::<R, TRACE>(m, 16, 4096, l, count, each, trace),
        (n, states) => episodes::<R, TRACE>(m, n, states, l, count, each, trace),
    }
}

/// `count` episodes of `l`, one after another.
#[inline(always)]
fn episodes<R: Fast, const TRACE: bool>(
    m: &Model,
    n: usize,
    states: usize,
    l: &mut Learner,
    count: usize,
    each: &mut dyn FnMut(usize, &Episode),
    trace: &mut Vec<u8>,
) {
    let t = Tables::new(m, n);
    for _ in 0..count {
        let e = l.next_episode;
        if TRACE {
            trace.clear();
        }
        let mut flight = Flight::new(l, m, states);
        while flight.step::<R, TRACE>(&t, n, trace) {}
        each(e, &flight.finish(m));
    }
}
