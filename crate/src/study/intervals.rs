//! 95% intervals for one scale factor's row of Tables III–VI, from the curves' standard errors
//! (`curves_stderr`): what the reproduction figure draws around ours, beside the paper's points.
//!
//! - **max success rate** (Tables III/IV): ±1.96 standard errors of the success rate at the
//!   episode where it peaks (a binomial error from `runs` runs), clipped to 0–1. The maximum
//!   of a noisy curve leans high; the interval is that episode's, not the maximum's.
//! - **minimum distance** (Tables V/VI): ±1.96 standard errors of the mean episode distance at
//!   the episode where it is least.
//! - **total distance** (Tables V/VI): the mean over episodes of per-episode means, whose
//!   episodes share runs and so are correlated; the reports keep no per-run totals. The mean of
//!   the per-episode standard errors bounds the standard error of their mean from above
//!   (Minkowski: sd(ΣXᵢ)/n ≤ Σsd(Xᵢ)/n), so ±1.96 of it is a conservative 95% interval.
//!
//! A curve from one run has no standard error (NaN): its interval is `None`.

use crate::run::metrics::Curves;
use crate::task::success::Success;
use serde::Serialize;

/// A closed interval `[low, high]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    /// The lower end.
    pub low: f64,
    /// The upper end.
    pub high: f64,
}

/// The 95% intervals of one row's plotted columns (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RowIntervals {
    /// Maximum success rate, as a fraction.
    pub max_success_rate: Option<Interval>,
    /// Total distance.
    pub total_distance: Option<Interval>,
    /// Minimum distance.
    pub min_distance: Option<Interval>,
}

/// `value ± 1.96·se`, when `se` is finite.
fn around(value: f64, se: f64) -> Option<Interval> {
    let half = 1.96 * se;
    (se.is_finite() && value.is_finite()).then_some(Interval {
        low: value - half,
        high: value + half,
    })
}

/// The index of the first extreme of `values` by `better` (NaN skipped).
fn first_extreme(values: &[f64], better: fn(f64, f64) -> bool) -> Option<usize> {
    (0..values.len())
        .filter(|&i| values[i].is_finite())
        .fold(None, |b, i| match b {
            Some(j) if !better(values[i], values[j]) => Some(j),
            _ => Some(i),
        })
}

/// The intervals of the row [`crate::run::tables::TableRow::from_curves`] makes of `curves`, with
/// their standard errors `stderr` and successes counted as `success` says.
pub fn row_intervals(curves: &Curves, stderr: &Curves, success: Success) -> RowIntervals {
    let rate = curves.success(success);
    let rate_se = stderr.success(success);
    let max_success_rate = first_extreme(rate, |a, b| a > b)
        .and_then(|i| around(rate[i], rate_se[i]))
        .map(|r| Interval {
            low: r.low.max(0.0),
            high: r.high.min(1.0),
        });
    let dist = &curves.mean_episode_distance;
    let dist_se = &stderr.mean_episode_distance;
    let min_distance = first_extreme(dist, |a, b| a < b).and_then(|i| around(dist[i], dist_se[i]));
    let n = dist.len().max(1) as f64;
    let total = dist.iter().sum::<f64>() / n;
    let mean_se = dist_se.iter().sum::<f64>() / n;
    RowIntervals {
        max_success_rate,
        total_distance: around(total, mean_se),
        min_distance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::tables::TableRow;

    fn curves(success: &[f64], dist: &[f64]) -> Curves {
        let n = success.len();
        Curves {
            success_rate: success.to_vec(),
            clean_success_rate: vec![0.0; n],
            mean_reward: vec![0.0; n],
            mean_steps: vec![0.0; n],
            mean_episode_distance: dist.to_vec(),
            mean_step_distance: vec![0.0; n],
        }
    }

    #[test]
    fn each_interval_is_centred_on_the_tables_value() {
        let c = curves(&[0.2, 0.9, 0.6], &[20.0, 10.0, 12.0]);
        let se = curves(&[0.01, 0.05, 0.02], &[1.0, 0.5, 3.0]);
        let row = TableRow::from_curves(&c, Success::Terminated, 100);
        let i = row_intervals(&c, &se, Success::Terminated);
        let s = i.max_success_rate.unwrap();
        assert!((s.low - (0.9 - 0.098)).abs() < 1e-12 && (s.high - 0.998).abs() < 1e-12);
        let m = i.min_distance.unwrap();
        assert_eq!((m.low + m.high) / 2.0, row.min_distance);
        assert!(
            (m.high - m.low - 2.0 * 1.96 * 0.5).abs() < 1e-12,
            "the least episode's error"
        );
        let t = i.total_distance.unwrap();
        assert!(((t.low + t.high) / 2.0 - row.total_distance).abs() < 1e-12);
        assert!(
            (t.high - t.low - 2.0 * 1.96 * 1.5).abs() < 1e-12,
            "the mean error"
        );
    }

    #[test]
    fn a_rate_interval_stays_in_range_and_one_run_has_none() {
        let c = curves(&[1.0, 0.9], &[1.0, 1.0]);
        let se = curves(&[0.1, 0.1], &[f64::NAN, f64::NAN]);
        let i = row_intervals(&c, &se, Success::Terminated);
        assert_eq!(i.max_success_rate.unwrap().high, 1.0);
        assert!(i.min_distance.is_none() && i.total_distance.is_none());
    }
}
