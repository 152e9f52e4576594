//! Tables III–VI and Fig. 8: summaries of the averaged curves, and the choice of `s`.
//!
//! The paper's wording is loose; these are the exact rules (also in the README and `--help`):
//! - **max_success_rate**: the maximum over episodes of the success-rate curve (Table III/IV),
//!   under the configuration's success definition ([`crate::task::success`]: `terminated` reads
//!   `success_rate`, `clean` reads `clean_success_rate`).
//! - **success_episode_count**: the first episode (1-based) from which the success rate stays
//!   within a band of that maximum for every later episode ("reached consistently"). The band is
//!   [`CONSISTENT_BAND`] (2 points) or three standard errors of a success rate estimated from
//!   `runs` runs, `3·√(p(1−p)/runs)`, whichever is wider: the curve is an average of finitely many
//!   runs, and its noisy maximum would otherwise almost never be "held" (`episodes + 1`: never).
//! - **total_distance**: the mean over all episodes of the mean episode distance (Table V/VI).
//! - **min_distance**: the minimum over episodes of the mean episode distance.
//! - **distance_episode_count**: the first episode (1-based) from which the mean episode distance
//!   stays below `total_distance` for every later episode (`episodes + 1` if the last is not below).
//! - **normalised** (Fig. 8): each of total distance, minimum distance and distance episode count,
//!   min–max normalised over the sweep's scale factors (0 when all are equal).
//! - **optimum_scale**: the `s` with the smallest sum of the three normalised values (the "dip");
//!   ties go to the smaller `s`. It looks at distance only; [`crate::study::tradeoff`] adds the
//!   balanced pick that keeps success, the edge flags and the Pareto front.
//!
//! The paper's own rows are in [`crate::study::paper`].

use crate::math;
use crate::run::metrics::Curves;
use crate::task::success::Success;
use serde::{Deserialize, Serialize};

/// The least the success rate may dip below its maximum and still count as "reached consistently".
pub const CONSISTENT_BAND: f64 = 0.02;

/// The band for a maximum `p` estimated from `runs` runs: at least [`CONSISTENT_BAND`], and wide
/// enough (three standard errors) that sampling noise alone rarely breaks it.
pub fn consistency_band(p: f64, runs: u64) -> f64 {
    let se = math::sqrt(p * (1.0 - p) / runs.max(1) as f64);
    CONSISTENT_BAND.max(3.0 * se)
}

/// One scale factor's row of Tables III–VI.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// Maximum success rate over episodes, as a fraction (Table III/IV).
    pub max_success_rate: f64,
    /// First episode from which the maximum is held (within the band) to the end.
    pub success_episode_count: usize,
    /// Mean over episodes of the mean episode distance (Table V/VI "total distance").
    pub total_distance: f64,
    /// Minimum over episodes of the mean episode distance.
    pub min_distance: f64,
    /// First episode from which the episode distance stays below `total_distance`.
    pub distance_episode_count: usize,
}

/// Fig. 8's three normalised metrics for one scale factor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Normalised {
    /// Normalised total distance.
    pub total_distance: f64,
    /// Normalised minimum distance.
    pub min_distance: f64,
    /// Normalised distance episode count.
    pub episode_count: f64,
}

/// The first 1-based episode from which `holds` is true for every later episode.
fn settles_from(values: &[f64], holds: impl Fn(f64) -> bool) -> usize {
    values.iter().rposition(|&v| !holds(v)).map_or(1, |i| i + 2)
}

impl TableRow {
    /// Summarises one scale factor's curves, averaged over `runs` runs, with successes counted
    /// as `definition` says.
    pub fn from_curves(c: &Curves, definition: Success, runs: u64) -> Self {
        let success = c.success(definition);
        let max_success_rate = success.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let dist = &c.mean_episode_distance;
        let total_distance = dist.iter().sum::<f64>() / dist.len() as f64;
        let band = consistency_band(max_success_rate, runs);
        TableRow {
            max_success_rate,
            success_episode_count: settles_from(success, |v| v >= max_success_rate - band),
            total_distance,
            min_distance: dist.iter().copied().fold(f64::INFINITY, f64::min),
            distance_episode_count: settles_from(dist, |v| v < total_distance),
        }
    }
}

fn normalise(values: &[f64]) -> Vec<f64> {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    values
        .iter()
        .map(|&v| if hi > lo { (v - lo) / (hi - lo) } else { 0.0 })
        .collect()
}

/// Fig. 8 for a sweep's rows, and the index of the optimum (smallest sum; first on ties).
pub fn normalise_rows(rows: &[TableRow]) -> (Vec<Normalised>, usize) {
    let pick = |f: fn(&TableRow) -> f64| normalise(&rows.iter().map(f).collect::<Vec<_>>());
    let total = pick(|r| r.total_distance);
    let min = pick(|r| r.min_distance);
    let count = pick(|r| r.distance_episode_count as f64);
    let norm: Vec<Normalised> = (0..rows.len())
        .map(|i| Normalised {
            total_distance: total[i],
            min_distance: min[i],
            episode_count: count[i],
        })
        .collect();
    let score = |n: &Normalised| n.total_distance + n.min_distance + n.episode_count;
    let best = (0..norm.len()).fold(0, |b, i| {
        if score(&norm[i]) < score(&norm[b]) {
            i
        } else {
            b
        }
    });
    (norm, best)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curves(success: &[f64], dist: &[f64]) -> Curves {
        Curves {
            success_rate: success.to_vec(),
            clean_success_rate: success.iter().map(|v| v / 2.0).collect(),
            mean_reward: vec![0.0; success.len()],
            mean_steps: vec![0.0; success.len()],
            mean_episode_distance: dist.to_vec(),
            mean_step_distance: vec![0.0; success.len()],
        }
    }

    #[test]
    fn consistent_maximum_ignores_an_early_spike() {
        let r = TableRow::from_curves(
            &curves(&[0.1, 0.9, 0.5, 0.89, 0.9, 0.88], &[1.0; 6]),
            Success::Terminated,
            1_000_000,
        );
        assert_eq!(r.max_success_rate, 0.9);
        assert_eq!(r.success_episode_count, 4);
    }

    #[test]
    fn the_band_widens_for_few_runs() {
        assert_eq!(consistency_band(0.9, 1_000_000), CONSISTENT_BAND);
        // 100 runs: 3 × √(0.09 / 100) = 0.09, so a dip to 0.82 still holds a maximum of 0.9.
        let r = TableRow::from_curves(
            &curves(&[0.1, 0.9, 0.82, 0.85], &[1.0; 4]),
            Success::Terminated,
            100,
        );
        assert_eq!(r.success_episode_count, 2);
    }

    #[test]
    fn distance_count_is_where_it_stays_below_the_mean() {
        let r = TableRow::from_curves(
            &curves(&[0.0; 5], &[20.0, 10.0, 16.0, 12.0, 11.0]),
            Success::Terminated,
            100,
        );
        assert_eq!(r.total_distance, 13.8);
        assert_eq!(r.min_distance, 10.0);
        assert_eq!(r.distance_episode_count, 4);
        let never = TableRow::from_curves(
            &curves(&[0.0; 3], &[1.0, 1.0, 5.0]),
            Success::Terminated,
            100,
        );
        assert_eq!(never.distance_episode_count, 4);
    }

    #[test]
    fn the_success_definition_picks_the_curve() {
        let c = curves(&[0.2, 0.8, 0.8], &[1.0; 3]);
        let terminated = TableRow::from_curves(&c, Success::Terminated, 1000);
        let clean = TableRow::from_curves(&c, Success::Clean, 1000);
        assert_eq!(terminated.max_success_rate, 0.8);
        assert_eq!(clean.max_success_rate, 0.4);
        assert_eq!(clean.total_distance, terminated.total_distance);
    }

    #[test]
    fn the_papers_tables_v_and_vi_pick_its_s() {
        // The printed numbers (crate::study::paper): the dip is at s = 0.10 (3×3) and 0.08 (4×4).
        for paper in [
            crate::study::paper::PAPER_3X3,
            crate::study::paper::PAPER_4X4,
        ] {
            let (norm, best) = normalise_rows(paper.rows);
            assert_eq!(paper.scales[best], paper.chosen_scale, "{}", paper.tables);
            assert_eq!(norm[best].total_distance, 0.0);
        }
        let (norm, _) = normalise_rows(crate::study::paper::PAPER_3X3.rows);
        assert_eq!(norm[6].total_distance, 1.0);
    }
}
