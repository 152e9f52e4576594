//! ε-greedy action selection (Algorithm 1, line 4) over one row of the Q-table.

use crate::learn::rng::{Chance, RunRng};

/// `max_a Q(s, a)` over a row, comparing with `>` (Q values are finite; `f32::max`'s NaN
/// handling is slow in wasm). Four independent lanes instead of one serial chain: the maximum
/// is exact whatever the order, and the shorter dependency chain halves the latency.
#[inline(always)]
pub fn max_value(row: &[f32]) -> f32 {
    #[inline(always)]
    fn gt(a: f32, b: f32) -> f32 {
        if b > a {
            b
        } else {
            a
        }
    }
    let mut lanes = [row[0]; 4];
    let chunks = row.chunks_exact(4);
    let rest = chunks.remainder();
    for c in chunks {
        for i in 0..4 {
            lanes[i] = gt(lanes[i], c[i]);
        }
    }
    for (i, &v) in rest.iter().enumerate() {
        lanes[i] = gt(lanes[i], v);
    }
    gt(gt(lanes[0], lanes[1]), gt(lanes[2], lanes[3]))
}

/// A row's maximum, the first action reaching it and how many actions tie there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RowMax {
    /// `max_a Q(s, a)`.
    pub best: f32,
    /// The lowest action with that value.
    pub first: usize,
    /// How many actions have that value.
    pub ties: u32,
}

/// Computes [`RowMax`] in one reduction plus one counting pass (both branch-free).
#[inline(always)]
pub fn row_max(row: &[f32]) -> RowMax {
    let best = max_value(row);
    let mut ties = 0u32;
    let mut first = usize::MAX;
    for (a, &v) in row.iter().enumerate().rev() {
        let hit = v == best;
        first = if hit { a } else { first };
        ties += u32::from(hit);
    }
    RowMax { best, first, ties }
}

/// The greedy action of a row, ties broken uniformly at random. A zero-initialised table is all
/// ties, and "first index wins" would bias the agent towards G1.
#[inline(always)]
pub fn greedy(row: &[f32], rng: &mut RunRng) -> usize {
    greedy_given(row, row_max(row), rng)
}

/// [`greedy`] when the row's [`RowMax`] is already known (the training loop carries it over
/// from the previous step's target, so a unique maximum costs nothing here).
#[inline(always)]
pub fn greedy_given(row: &[f32], m: RowMax, rng: &mut RunRng) -> usize {
    if m.ties == 1 {
        return m.first;
    }
    nth_max(row, m.best, m.first, rng.below(m.ties))
}

/// The `k`-th (0-based, in action order) action of `row` whose value equals `best`, searching
/// from `from` (any index at or before the first such action). With `k` drawn uniformly from
/// `0..ties` this is an exactly uniform choice among the tied actions.
#[inline]
pub fn nth_max(row: &[f32], best: f32, from: usize, mut k: u32) -> usize {
    for (a, &v) in row.iter().enumerate().skip(from) {
        if v == best {
            if k == 0 {
                return a;
            }
            k -= 1;
        }
    }
    debug_assert!(false, "fewer than k + 1 actions reach the maximum");
    from
}

/// The actions of `row` (at most 64) whose value equals `best`, as a bit mask.
#[inline]
pub fn tie_mask(row: &[f32], best: f32) -> u64 {
    debug_assert!(row.len() <= 64);
    row.iter()
        .enumerate()
        .fold(0, |m, (a, &v)| m | u64::from(v == best) << a)
}

/// For every byte value: how many bits it has set, and where its `k`-th set bit is.
struct ByteTables {
    ones: [u8; 256],
    nth: [[u8; 8]; 256],
}

const BYTES: ByteTables = {
    let mut t = ByteTables {
        ones: [0; 256],
        nth: [[0; 8]; 256],
    };
    let mut b = 0;
    while b < 256 {
        let mut bit = 0;
        while bit < 8 {
            if b >> bit & 1 == 1 {
                t.nth[b][t.ones[b] as usize] = bit as u8;
                t.ones[b] += 1;
            }
            bit += 1;
        }
        b += 1;
    }
    t
};

/// The position of the `k`-th (0-based, from the lowest) set bit of `mask`, looking at its low
/// `bits` bits only (`k` must be below their number of set bits). With `k` drawn uniformly from
/// `0..ties` this is the same exactly uniform tie-break as [`nth_max`] on the row.
///
/// Branch-free, a byte at a time through two small tables (2.3 KiB, built at compile time): which
/// tie wins is random, so a scan that stops at it mispredicts about once per tied action, and
/// that cost more than the rest of a training step. Portable: no `popcnt`/`pdep` needed.
#[inline(always)]
pub fn nth_set_bit(mask: u64, mut k: u32, bits: usize) -> usize {
    debug_assert!(k < (mask & (u64::MAX >> (64 - bits.max(1)))).count_ones());
    if bits <= 16 {
        // Two bytes (the paper's grids, whose action count the loop knows): the tie is in the
        // low byte or, past its set bits, in the high one.
        let (lo, hi) = (mask as u8 as usize, (mask >> 8) as u8 as usize);
        let ones = u32::from(BYTES.ones[lo]);
        let low = k < ones;
        let byte = if low { lo } else { hi };
        let j = if low { k } else { k - ones };
        return usize::from(BYTES.nth[byte][(j & 7) as usize]) + if low { 0 } else { 8 };
    }
    let mut pos = 0;
    let mut found = false;
    for byte in 0..bits.div_ceil(8) {
        let b = (mask >> (8 * byte)) as u8 as usize;
        let ones = u32::from(BYTES.ones[b]);
        let here = !found & (k < ones);
        // `k & 7` keeps the index in bounds when this byte is not the one (its value is unused).
        let at = 8 * byte + usize::from(BYTES.nth[b][(k & 7) as usize]);
        pos = if here { at } else { pos };
        k -= if found | here { 0 } else { ones };
        found |= here;
    }
    pos
}

/// ε-greedy: with probability ε a uniformly random cell (objects included), otherwise greedy.
#[inline(always)]
pub fn epsilon_greedy(row: &[f32], m: RowMax, explore: Chance, rng: &mut RunRng) -> usize {
    if explore.happens(rng) {
        rng.below(row.len() as u32) as usize
    } else {
        greedy_given(row, m, rng)
    }
}

/// The exploration rate of every episode: `max(ε_min, ε · decay^e)`.
pub fn epsilons(epsilon: f64, decay: f64, min: f64, episodes: u32) -> Vec<f64> {
    let mut eps = epsilon;
    (0..episodes)
        .map(|_| {
            let e = eps.max(min);
            eps *= decay;
            e
        })
        .collect()
}

/// [`epsilons`] as thresholds for the hot loop.
pub fn schedule(epsilon: f64, decay: f64, min: f64, episodes: u32) -> Vec<Chance> {
    epsilons(epsilon, decay, min, episodes)
        .into_iter()
        .map(Chance::new)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unique_maximum_is_chosen() {
        let mut rng = RunRng::from_seed_u64(1);
        assert_eq!(greedy(&[0.0, 2.0, 1.0], &mut rng), 1);
        assert_eq!(max_value(&[0.0, 2.0, 1.0]), 2.0);
    }

    #[test]
    fn ties_are_broken_uniformly() {
        let mut rng = RunRng::from_seed_u64(2);
        let row = [0.0f32, 1.0, -1.0, 1.0, 1.0];
        let mut counts = [0u32; 5];
        for _ in 0..30_000 {
            counts[greedy(&row, &mut rng)] += 1;
        }
        assert_eq!(counts[0] + counts[2], 0);
        for a in [1, 3, 4] {
            assert!((9_500..10_500).contains(&counts[a]), "{counts:?}");
        }
    }

    #[test]
    fn nth_set_bit_is_the_nth_tie() {
        let mut rng = RunRng::from_seed_u64(4);
        for n in [1usize, 5, 9, 16, 17, 40, 64] {
            for _ in 0..300 {
                // Rows with few distinct values, so that ties of every size occur.
                let row: Vec<f32> = (0..n).map(|_| (rng.below(3) as f32) * 0.5).collect();
                let m = row_max(&row);
                let mask = tie_mask(&row, m.best);
                assert_eq!(mask.count_ones(), m.ties);
                for k in 0..m.ties {
                    assert_eq!(
                        nth_set_bit(mask, k, n),
                        nth_max(&row, m.best, 0, k),
                        "{row:?} {k}"
                    );
                }
            }
        }
    }

    #[test]
    fn decay_reaches_the_floor() {
        let s = schedule(0.5, 0.5, 0.1, 5);
        assert_eq!(s[0], Chance::new(0.5));
        assert_eq!(s[1], Chance::new(0.25));
        assert_eq!(s[4], Chance::new(0.1));
    }
}
