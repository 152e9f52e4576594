//! The fast loop's Q-table layout. Its contents are exactly those of the textbook dense table
//! (zero-initialised; `max` and ties found by a pass over the row); what makes the loop fast is
//! how it is kept:
//!
//! * **Each state's row summary is cached** in an [`Entry`]: the maximum, how many actions
//!   tie at it, which one when it is unique, and where the row is stored. A step changes one Q
//!   value, so the summary is updated from the old and the new value in O(1); the row is
//!   rescanned only when its unique maximum drops. `max Q(s', ·)` (the bootstrap of the
//!   [`Fast`](crate::rules::Fast) rules) and a greedy choice with a unique maximum are then one
//!   8-byte load instead of a pass over the row.
//! * **Each row's tie mask** (the actions at its maximum) is kept alongside, so breaking a tie
//!   uniformly at random is one draw and a branch-free bit selection
//!   ([`crate::policy::nth_set_bit`]). A scan that stops at the chosen tie mispredicts
//!   about once per tied action, and was the single most expensive part of a step.
//! * **The table is sparse**: a row gets storage when its state is first visited; until then
//!   it is the shared all-zero row, as in a zero-initialised dense table. A 4×4 run visits about
//!   140 of its 4096 states, and zeroing a dense 256 KiB table per run cost over 4 ns per step.

use crate::policy::{max_value, nth_set_bit, tie_mask};
use crate::rng::RunRng;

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
pub(super) struct Entry {
    pub(super) best: f32,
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
    pub(super) fn ties(self) -> u32 {
        ((self.packed & EXTRA_MASK) >> ARG_BITS) + 1
    }

    /// Exactly one action reaches the maximum.
    #[inline(always)]
    pub(super) fn unique(self) -> bool {
        self.packed & EXTRA_MASK == 0
    }

    /// The unique maximising action; meaningful only when [`Self::unique`].
    #[inline(always)]
    pub(super) fn arg(self) -> usize {
        (self.packed & ARG_MASK) as usize
    }

    /// Where the row is stored (0: the shared zero row of unvisited states).
    #[inline(always)]
    pub(super) fn slot(self) -> usize {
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
    pub(super) fn with_slot(self, slot: usize) -> Self {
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
    pub(super) fn greedy(self, mask: u64, n: usize, rng: &mut RunRng) -> usize {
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
    pub(super) fn after_write(
        self,
        a: usize,
        old: f32,
        new: f32,
        row: &[f32],
        mask: &mut u64,
    ) -> Self {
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

/// A run's Q-table, sparse by state: an [`Entry`] per state, and the rows
/// (`actions` values each) and tie masks of the states visited so far, by slot. Slot 0 is the
/// all-zero row that every unvisited entry points at; no update writes it.
#[derive(Debug, Clone)]
pub(super) struct QTable {
    actions: usize,
    pub(super) entries: Vec<Entry>,
    /// Row storage, `actions` values per slot; slots `used..` are zeroed and waiting.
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
    pub(super) fn grow(rows: &mut Vec<f32>, masks: &mut Vec<u64>, actions: usize, max_rows: usize) {
        let have = masks.len();
        let more = have.max(FIRST_ROWS).min(max_rows - have);
        rows.resize((have + more) * actions, 0.0);
        // A zero row: every action ties.
        masks.resize(have + more, u64::MAX >> (MAX_ACTIONS - actions));
    }

    /// The dense table, row-major by state.
    pub(super) fn dense(&self) -> Vec<f32> {
        let n = self.actions;
        self.entries
            .iter()
            .flat_map(|e| &self.rows[e.slot() * n..(e.slot() + 1) * n])
            .copied()
            .collect()
    }

    /// The most memory a run's table can take over `states` states of `actions` actions: at
    /// worst every state holds an 8-byte summary, a row of `f32` values and an 8-byte tie mask.
    pub(super) fn max_bytes(states: usize, actions: usize) -> u64 {
        states as u64 * (16 + 4 * actions as u64)
    }

    /// Checks every cached summary and mask against its row (tests).
    #[cfg(test)]
    pub(super) fn check(&self) {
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
