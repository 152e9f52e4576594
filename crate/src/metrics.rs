//! Per-episode metrics averaged over runs (the curves of Fig. 5–7), accumulated exactly.
//!
//! Each run's per-episode value is truncated once to a fixed-point integer (2⁻³² units; an
//! `i64` holds any one episode's value within the config limits) and summed in `i128`. Integer sums do not depend on order, so runs split across calls, workers or threads
//! merge into bit-identical aggregates.

use crate::learner::Episode;
use serde::{Deserialize, Serialize};

const FIXED: f64 = 4_294_967_296.0; // 2^32

/// `v` in fixed point. Truncation (not `round`, a libm call) keeps this a single instruction.
#[inline]
pub(crate) fn fixed(v: f64) -> i128 {
    i128::from((v * FIXED) as i64)
}

/// Back from fixed point, divided by `n`.
pub(crate) fn unfixed(sum: i128, n: f64) -> f64 {
    sum as f64 / FIXED / n
}

/// Sums over runs, per episode index. Merge partial sums with [`Totals::merge`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Totals {
    runs: Vec<u64>,
    successes: Vec<u64>,
    steps: Vec<u64>,
    reward: Vec<i128>,
    distance: Vec<i128>,
    step_distance: Vec<i128>,
}

impl Totals {
    /// Empty sums for `episodes` episodes.
    pub fn new(episodes: usize) -> Self {
        Totals {
            runs: vec![0; episodes],
            successes: vec![0; episodes],
            steps: vec![0; episodes],
            reward: vec![0; episodes],
            distance: vec![0; episodes],
            step_distance: vec![0; episodes],
        }
    }

    /// Adds one run's episode `e`.
    #[inline]
    pub fn add(&mut self, e: usize, ep: &Episode) {
        self.runs[e] += 1;
        self.successes[e] += u64::from(ep.terminated);
        self.steps[e] += u64::from(ep.steps);
        self.reward[e] += fixed(ep.reward);
        self.distance[e] += fixed(ep.distance);
        self.step_distance[e] += fixed(ep.distance / f64::from(ep.steps));
    }

    /// Adds another set of sums (other runs of the same experiment).
    pub fn merge(&mut self, other: &Totals) {
        fn add<T: Copy + std::ops::AddAssign>(a: &mut [T], b: &[T]) {
            a.iter_mut().zip(b).for_each(|(x, &y)| *x += y);
        }
        add(&mut self.runs, &other.runs);
        add(&mut self.successes, &other.successes);
        add(&mut self.steps, &other.steps);
        add(&mut self.reward, &other.reward);
        add(&mut self.distance, &other.distance);
        add(&mut self.step_distance, &other.step_distance);
    }

    /// Every environment step taken, over all runs and episodes.
    pub fn total_steps(&self) -> u64 {
        self.steps.iter().sum()
    }

    /// The averaged curves; an episode no run has reached yet is NaN (`null` in JSON).
    pub fn curves(&self) -> Curves {
        let n = |e: usize| self.runs[e] as f64;
        let mean_int = |v: &[u64]| (0..v.len()).map(|e| v[e] as f64 / n(e)).collect();
        let mean_fixed = |v: &[i128]| (0..v.len()).map(|e| unfixed(v[e], n(e))).collect();
        Curves {
            success_rate: mean_int(&self.successes),
            mean_reward: mean_fixed(&self.reward),
            mean_steps: mean_int(&self.steps),
            mean_episode_distance: mean_fixed(&self.distance),
            mean_step_distance: mean_fixed(&self.step_distance),
        }
    }
}

/// The averaged curves of an experiment: one number per episode, averaged over runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curves {
    /// Fraction of runs whose episode terminated (Fig. 6).
    pub success_rate: Vec<f64>,
    /// Mean summed reward of the episode (Fig. 5).
    pub mean_reward: Vec<f64>,
    /// Mean number of steps.
    pub mean_steps: Vec<f64>,
    /// Mean summed distance of the episode.
    pub mean_episode_distance: Vec<f64>,
    /// Mean of episode distance ÷ its steps: the paper's "average distance" (Fig. 7).
    pub mean_step_distance: Vec<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ep(terminated: bool, steps: u32, reward: f64, distance: f64) -> Episode {
        Episode {
            terminated,
            steps,
            reward,
            distance,
        }
    }

    #[test]
    fn means_over_runs() {
        let mut t = Totals::new(1);
        t.add(0, &ep(true, 8, 8.0, 7.0));
        t.add(0, &ep(false, 10, 5.5, 12.0));
        let c = t.curves();
        assert_eq!(c.success_rate, vec![0.5]);
        assert_eq!(c.mean_steps, vec![9.0]);
        assert!((c.mean_reward[0] - 6.75).abs() < 1e-9);
        assert!((c.mean_step_distance[0] - (7.0 / 8.0 + 1.2) / 2.0).abs() < 1e-9);
        assert_eq!(t.total_steps(), 18);
    }

    #[test]
    fn merge_is_order_independent_bit_for_bit() {
        let eps: Vec<Episode> = (0..50)
            .map(|i| {
                ep(
                    i % 3 == 0,
                    1 + i % 7,
                    0.1 * i as f64 - 0.01,
                    1.414 * i as f64,
                )
            })
            .collect();
        let mut all = Totals::new(1);
        eps.iter().for_each(|e| all.add(0, e));
        let (mut a, mut b) = (Totals::new(1), Totals::new(1));
        eps[..17].iter().for_each(|e| a.add(0, e));
        eps[17..].iter().rev().for_each(|e| b.add(0, e));
        b.merge(&a);
        assert_eq!(b, all);
    }

    #[test]
    fn unreached_episodes_are_nan() {
        assert!(Totals::new(2).curves().success_rate[1].is_nan());
    }
}
