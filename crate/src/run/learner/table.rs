//! The fast loop's Q-table layout. Its contents are exactly those of the textbook dense table
//! (zero-initialised; `max` and ties found by a pass over the row); what makes the loop fast is
//! how it is kept:
//!
//! * **Each state's row summary is cached** in an [`Entry`]: the maximum, how many actions
//!   tie at it, which one when it is unique, and where the row is stored. A step changes one Q
//!   value, so the summary is updated from the old and the new value in O(1). `max Q(s', ·)`
//!   (the bootstrap of the [`Fast`](crate::learn::rules::Fast) rules) and a greedy choice with a
//!   unique maximum are then one 8-byte load instead of a pass over the row.
//! * **Each row's tie mask** (the actions at its maximum) is kept alongside, so breaking a tie
//!   uniformly at random is one draw and a branch-free bit selection
//!   ([`crate::learn::policy::nth_set_bit`]). A scan that stops at the chosen tie mispredicts
//!   about once per tied action, and was the single most expensive part of a step.
//! * **Each row keeps an upper bound on its values below the maximum**, stored after its
//!   values (a row takes `actions + 1` floats).
//!   When the unique maximum drops (at `s > 0` about one step in five, as the penalty pulls the
//!   chosen value down), it stays the maximum whenever it is still above that bound, and only
//!   otherwise does the row need a pass (at `s = 0.1` on 0.002% of a 3×3 run's steps and 0.4%
//!   of a 4×4 one's, where it was 19% and 14%; 1–5% at `s ≥ 0.15`).
//! * **The table is sparse**: a row gets storage when its state is first visited; until then
//!   it is the shared all-zero row, as in a zero-initialised dense table. A 4×4 run visits about
//!   140 of its 4096 states, and zeroing a dense 256 KiB table per run cost over 4 ns per step.
//!
//! When the action was not the row's only maximum, the summary update
//! ([`Entry::after_write_beside`]) is branch-free: which case a step falls in (a new maximum, a
//! tie joined or left) depends on the float result of the update and was the loop's most
//! frequent misprediction.

use crate::learn::policy::{max_value, nth_set_bit, tie_mask};
use crate::learn::rng::RunRng;
use std::hint::select_unpredictable;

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
/// Packed into one 8-byte word (the maximum's bits low, the rest high): a run initialises one
/// per state (32 KiB for 4×4, where the dense table was 256 KiB), a step reads it with one load
/// and writes it with one store (a later 8-byte load of two 4-byte stores could not be
/// forwarded from them, and would wait for them to reach the cache).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Entry(u64);

impl Entry {
    #[inline(always)]
    fn new(best: f32, ties: u32, arg: usize, slot: usize) -> Self {
        debug_assert!((1..=64).contains(&ties) && arg < MAX_ACTIONS && slot < MAX_SLOTS);
        Entry::from_parts(
            best,
            (slot as u32) << SLOT_SHIFT | (ties - 1) << ARG_BITS | arg as u32,
        )
    }

    #[inline(always)]
    fn from_parts(best: f32, packed: u32) -> Self {
        Entry(u64::from(packed) << 32 | u64::from(best.to_bits()))
    }

    #[inline(always)]
    fn packed(self) -> u32 {
        (self.0 >> 32) as u32
    }

    /// A state never visited: the all-zero row (every action ties), in the shared zero slot.
    fn unvisited(actions: usize) -> Self {
        Entry::new(0.0, actions as u32, 0, 0)
    }

    /// `max_a Q(s, a)`.
    #[inline(always)]
    pub(super) fn best(self) -> f32 {
        f32::from_bits(self.0 as u32)
    }

    /// How many actions reach the maximum.
    #[inline(always)]
    pub(super) fn ties(self) -> u32 {
        ((self.packed() & EXTRA_MASK) >> ARG_BITS) + 1
    }

    /// Exactly one action reaches the maximum.
    #[inline(always)]
    pub(super) fn unique(self) -> bool {
        self.packed() & EXTRA_MASK == 0
    }

    /// The unique maximising action; meaningful only when [`Self::unique`].
    #[inline(always)]
    pub(super) fn arg(self) -> usize {
        (self.packed() & ARG_MASK) as usize
    }

    /// Where the row is stored (0: the shared zero row of unvisited states).
    #[inline(always)]
    pub(super) fn slot(self) -> usize {
        (self.packed() >> SLOT_SHIFT) as usize
    }

    /// This summary with the maximum `best`.
    #[inline(always)]
    pub(super) fn with_best(self, best: f32) -> Self {
        Entry(self.0 & !u64::from(u32::MAX) | u64::from(best.to_bits()))
    }

    /// The greedy action of this row (of `n` actions, `mask` its tie mask), ties broken
    /// uniformly at random: no draw and no look at the mask when the maximum is unique (most
    /// steps, once learning has separated the values). The same draws, and the same choice, as
    /// [`crate::learn::policy::greedy`] on the row.
    #[inline(always)]
    pub(super) fn greedy(self, mask: u64, n: usize, rng: &mut RunRng) -> usize {
        if self.unique() {
            self.arg()
        } else {
            nth_set_bit(mask, rng.below(self.ties()), n)
        }
    }

    /// The summary of the row at `slot` (of which this is the summary before the write), its
    /// tie mask and its bound `second` on the values below the maximum, after `Q(s, a)` changed
    /// from `old` to `new`; `row` already holds `new`.
    ///
    /// Two cases. The action was the only maximum: it still is while above the bound (else a
    /// pass over the row finds the new one). Otherwise, [`Self::after_write_beside`].
    #[inline(always)]
    pub(super) fn after_write(
        self,
        slot: usize,
        a: usize,
        old: f32,
        new: f32,
        (mask, second): (u64, f32),
        row: &[f32],
    ) -> (Self, u64, f32) {
        if mask == 1u64 << a {
            return if new > second {
                (Entry::new(new, 1, a, slot), mask, second)
            } else {
                Entry::scan(row, slot)
            };
        }
        self.after_write_beside(slot, a, old, new, (mask, second))
    }

    /// [`Self::after_write`] when the action was not the only maximum (one of several tied,
    /// or below it): the maximum cannot drop then, and the summary follows from comparing
    /// `new` with it, without a branch (which case a step falls in depends on the float result
    /// of the update, and was the loop's most frequent misprediction), and without the row.
    #[inline(always)]
    pub(super) fn after_write_beside(
        self,
        slot: usize,
        a: usize,
        old: f32,
        new: f32,
        (mask, second): (u64, f32),
    ) -> (Self, u64, f32) {
        let bit = 1u64 << a;
        debug_assert!(mask != bit);
        let (best, ties) = (self.best(), self.ties());
        let rose = new > best;
        let below = new < best;
        // `old` is at most the maximum, so `old >= best` is `old == best` (the action was one
        // of the maxima), without the unordered case an `==` on floats also tests.
        let was = old >= best;
        let mask_after = select_unpredictable(
            rose,
            bit,
            select_unpredictable(below, mask & !bit, mask | bit),
        );
        let joined = u32::from(!below & !was);
        let left = u32::from(below & was);
        let ties_after = select_unpredictable(rose, 1, ties + joined - left);
        // A new maximum leaves the old one below it, a value that drops below the maximum
        // joins the values the bound covers; a value joining the maximum may leave the bound
        // at the maximum, looser than it need be but still a bound.
        let second_after = max2(second, min2(new, best));
        let entry = Entry::new(
            max2(best, new),
            ties_after,
            mask_after.trailing_zeros() as usize,
            slot,
        );
        (entry, mask_after, second_after)
    }

    /// Summarises a row stored at `slot`: its maximum, tie mask and the largest value below
    /// the maximum (−∞ if none), in passes over the row.
    #[inline]
    pub(super) fn scan(row: &[f32], slot: usize) -> (Self, u64, f32) {
        let best = max_value(row);
        let mask = tie_mask(row, best);
        let second = row.iter().fold(
            f32::NEG_INFINITY,
            |s, &v| if v < best { max2(s, v) } else { s },
        );
        let entry = Entry::new(
            best,
            mask.count_ones(),
            mask.trailing_zeros() as usize,
            slot,
        );
        (entry, mask, second)
    }
}

/// The larger of two finite values, compared with `>` (`f32::max`'s NaN handling is slow in
/// wasm). Only ever a bound, so which of two equal values it returns does not matter.
#[inline(always)]
fn max2(a: f32, b: f32) -> f32 {
    if b > a {
        b
    } else {
        a
    }
}

/// A row's bound on its values below the maximum after one of them became `new`.
#[inline(always)]
pub(super) fn raise_bound(bound: f32, new: f32) -> f32 {
    max2(bound, new)
}

/// The smaller of two finite values, compared with `<`.
#[inline(always)]
fn min2(a: f32, b: f32) -> f32 {
    if b < a {
        b
    } else {
        a
    }
}

/// Rows a run starts with (one `memset` per growth rather than a call per new state). The
/// paper's runs visit about 70 (3×3) and 140 (4×4) states; storage then doubles as needed.
const FIRST_ROWS: usize = 128;

/// A run's Q-table, sparse by state: an [`Entry`] per state, and the rows and tie masks of the
/// states visited so far, by slot. Slot 0 is the all-zero row that every unvisited entry points
/// at; no update writes it.
#[derive(Debug, Clone)]
pub(super) struct QTable {
    actions: usize,
    pub(super) entries: Vec<Entry>,
    /// Row storage, `actions + 1` floats per slot: the Q values, then a bound on every value
    /// of the row below its maximum (−∞ if none). One slice for both keeps the loop's
    /// pointers in registers. Slots `used..` are zeroed and waiting.
    pub(super) rows: Vec<f32>,
    /// `masks[slot]`: which actions of that row reach its maximum.
    pub(super) masks: Vec<u64>,
    pub(super) used: usize,
    /// Slots a run can need at most: the zero row plus one per state.
    pub(super) max_rows: usize,
}

impl QTable {
    /// A zero-initialised table of `states` rows of `actions` values: every state unvisited.
    pub(super) fn new(states: usize, actions: usize) -> Self {
        // Guaranteed by the layout limits (at most 64 cells, a 32 MiB dense table).
        assert!((1..=MAX_ACTIONS).contains(&actions) && states < MAX_SLOTS);
        let mut t = QTable {
            actions,
            entries: vec![Entry::unvisited(actions); states],
            rows: Vec::new(),
            masks: Vec::new(),
            used: 1,
            max_rows: states + 1,
        };
        t.mark_terminal();
        t.grow();
        t
    }

    /// The terminal state S_T (every free cell clean) is the last state. An episode ends on
    /// reaching it, so its row is never updated; its maximum is stored as −0.0 (equal to the
    /// row's 0.0) so that bootstrapping from it adds exactly nothing: `x + (−0.0) == x` for
    /// every `x`, while `−0.0 + 0.0` would be `+0.0`. The loop then needs no branch for "no
    /// bootstrap at the terminal state".
    fn mark_terminal(&mut self) {
        let last = self.entries.len() - 1;
        self.entries[last] = self.entries[last].with_best(-0.0);
    }

    /// Back to the zero table of [`Self::new`], keeping the storage: every state unvisited, the
    /// rows used so far zeroed again. Cheaper than a new table (no allocation, and the memory is
    /// still in cache), which a run-after-run training makes one per run.
    pub(super) fn clear(&mut self) {
        let n = self.actions;
        self.entries.fill(Entry::unvisited(n));
        self.mark_terminal();
        for row in self.rows[..self.used * (n + 1)].chunks_exact_mut(n + 1) {
            row[..n].fill(0.0);
            row[n] = f32::NEG_INFINITY;
        }
        self.masks[..self.used].fill(u64::MAX >> (MAX_ACTIONS - n));
        self.used = 1;
    }

    /// Zeroes more rows (as many as there are, at least [`FIRST_ROWS`]), never beyond `max_rows`.
    #[cold]
    #[inline(never)]
    fn grow(&mut self) {
        let (have, n) = (self.masks.len(), self.actions);
        let more = have.max(FIRST_ROWS).min(self.max_rows - have);
        self.rows.resize((have + more) * (n + 1), 0.0);
        // A zero row: every action ties, and no value is below the maximum.
        for slot in have..have + more {
            self.rows[slot * (n + 1) + n] = f32::NEG_INFINITY;
        }
        self.masks
            .resize(have + more, u64::MAX >> (MAX_ACTIONS - n));
    }

    /// Makes room for `steps` more first visits (an episode of `steps` steps leaves at most that
    /// many states), so that the loop never checks for room.
    #[inline]
    pub(super) fn reserve(&mut self, steps: u32) {
        let want = self.used.saturating_add(steps as usize).min(self.max_rows);
        while self.masks.len() < want {
            self.grow();
        }
    }

    /// The Q values of the row at `slot`.
    pub(super) fn row(&self, slot: usize) -> &[f32] {
        &self.rows[slot * (self.actions + 1)..][..self.actions]
    }

    /// The dense table, row-major by state.
    pub(super) fn dense(&self) -> Vec<f32> {
        self.entries
            .iter()
            .flat_map(|e| self.row(e.slot()))
            .copied()
            .collect()
    }

    /// The most memory a run's table can take over `states` states of `actions` actions: at
    /// worst every state holds an 8-byte summary, a row of `f32` values, an 8-byte tie mask and
    /// a 4-byte bound.
    pub(super) fn max_bytes(states: usize, actions: usize) -> u64 {
        states as u64 * (20 + 4 * actions as u64)
    }

    /// Checks every cached summary, mask and bound against its row (tests).
    #[cfg(test)]
    pub(super) fn check(&self) {
        let n = self.actions;
        for (state, e) in self.entries.iter().enumerate() {
            let row = self.row(e.slot());
            let m = crate::learn::policy::row_max(row);
            assert_eq!(e.best(), m.best, "state {state}: {row:?}");
            assert_eq!(e.ties(), m.ties, "state {state}: {row:?}");
            if m.ties == 1 {
                assert_eq!(e.arg(), m.first, "state {state}: {row:?}");
            }
            assert_eq!(self.masks[e.slot()], tie_mask(row, m.best), "state {state}");
            let second = self.rows[e.slot() * (n + 1) + n];
            assert!(
                row.iter().all(|&v| v == m.best || v <= second),
                "state {state}: bound {second} under {row:?}"
            );
        }
    }
}
