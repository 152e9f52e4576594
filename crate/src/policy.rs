//! ε-greedy action selection (Algorithm 1, line 4) over one row of the Q-table.

use crate::rng::{Chance, RunRng};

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
    let mut k = rng.below(m.ties);
    for (a, &v) in row.iter().enumerate().skip(m.first) {
        if v == m.best {
            if k == 0 {
                return a;
            }
            k -= 1;
        }
    }
    m.first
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

/// The exploration rate of every episode: `max(ε_min, ε · decay^e)`, precomputed as thresholds.
pub fn schedule(epsilon: f64, decay: f64, min: f64, episodes: u32) -> Vec<Chance> {
    let mut eps = epsilon;
    (0..episodes)
        .map(|_| {
            let c = Chance::new(eps.max(min));
            eps *= decay;
            c
        })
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
    fn decay_reaches_the_floor() {
        let s = schedule(0.5, 0.5, 0.1, 5);
        assert_eq!(s[0], Chance::new(0.5));
        assert_eq!(s[1], Chance::new(0.25));
        assert_eq!(s[4], Chance::new(0.1));
    }
}
