//! Bringing a run's table back into cache before it trains again, for the page's `Lab`
//! ([`crate::Trainer`]), which trains a block of runs a window of episodes at a time: between
//! two windows of a run, every other run of the block has trained, and its table has left the
//! cache.
//!
//! A step reads its state's entry to find the next one, so the steps of a cold table meet its
//! misses one at a time. Reading the table in order first, one load per cache line and each
//! independent of the others, lets the processor fetch many lines at once (and its prefetcher
//! run ahead). Measured in wasm under Node, a pass over a thousand 3×3 tables after the first
//! then cost about a third of its cold cost; on 4×4 (whose 32 KiB of entries are read whole)
//! it is about even.

use super::table::QTable;
use std::hint::black_box;

/// Floats or words of 4 bytes in a 64-byte cache line.
const LINE_F32: usize = 16;
/// 8-byte entries or masks in a cache line.
const LINE_U64: usize = 8;

/// Reads one value of every cache line of the table's storage in use: the entries, the rows
/// of the states visited so far and their tie masks. Reads only; the table is unchanged.
pub(super) fn warm(t: &QTable) {
    // Rows and masks grow together, a row's `actions + 1` floats to a mask.
    let width = t.rows.len() / t.masks.len().max(1);
    let mut acc = 0u64;
    for e in t.entries.iter().step_by(LINE_U64) {
        acc ^= u64::from(e.best().to_bits());
    }
    for v in t.rows[..t.used * width].iter().step_by(LINE_F32) {
        acc ^= u64::from(v.to_bits());
    }
    for m in t.masks[..t.used].iter().step_by(LINE_U64) {
        acc ^= m;
    }
    // The loads are the point: keep them from being optimised away.
    black_box(acc);
}

#[cfg(test)]
mod tests {
    use super::super::{Learner, Model};
    use crate::config::presets::Preset;

    #[test]
    fn a_warmed_run_trains_on_as_if_it_had_not_been() {
        let checked = Preset::Paper4x4.config().check().unwrap();
        let m = Model::new(&checked);
        let mut warmed = Learner::new(&m, checked.layout().states(), 3);
        warmed.train(&m, 20, &mut |_, _| {}, None);
        let mut cold = warmed.clone();
        warmed.warm();
        assert_eq!(warmed.q_table(), cold.q_table());
        for l in [&mut warmed, &mut cold] {
            l.train(&m, 20, &mut |_, _| {}, None);
        }
        assert_eq!(warmed.q_table(), cold.q_table());
        assert_eq!(warmed.greedy_episode(&m), cold.greedy_episode(&m));
    }
}
