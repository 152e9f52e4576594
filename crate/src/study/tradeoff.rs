//! Choosing `s` honestly: the paper's Fig. 8 rule looks at distance only, so on our numbers it
//! picks the largest `s` swept, whose success has collapsed. Beside it (never instead of it):
//!
//! - **balanced_scale**: the Fig. 8 rule restricted to the scale factors whose maximum success
//!   rate (Tables III/IV) stays within a margin of the reference's, the reference being the
//!   smallest `s` swept (`s = 0`, plain Q-learning, in the paper's sweeps). The margin for a
//!   scale factor of maximum success `p` against the reference's `p₀`, both from `runs` runs, is
//!   [`SUCCESS_MARGIN`] (2 points) or the 95% noise band of the difference of two such rates,
//!   `1.96·√((p₀(1−p₀) + p(1−p))/runs)`, whichever is wider. Among those that qualify the
//!   smallest sum of Fig. 8's three normalised values wins; ties go to the smaller `s`. The
//!   reference always qualifies, so there is always a pick.
//! - **at the edge**: a pick that is the smallest or the largest `s` swept, where the best
//!   value may lie outside the list.
//! - **pareto_front**: the scale factors not dominated in (maximum success ↑, total distance ↓):
//!   no other swept `s` has at least the success and at most the distance, and one of them
//!   strictly. Every defensible choice lies on it.

use crate::math;
use crate::run::tables::{Normalised, TableRow};

/// The least drop in maximum success rate that counts as a loss (2 points), however many runs.
pub const SUCCESS_MARGIN: f64 = 0.02;

/// How far a maximum success rate `p` may fall below the reference's `p0` and still count as
/// kept: [`SUCCESS_MARGIN`], or 1.96 standard errors of the difference, whichever is wider.
pub fn success_margin(p0: f64, p: f64, runs: u64) -> f64 {
    let var = (p0 * (1.0 - p0) + p * (1.0 - p)) / runs.max(1) as f64;
    SUCCESS_MARGIN.max(1.96 * math::sqrt(var))
}

/// Fig. 8's sum for one scale factor.
pub fn fig8_score(n: &Normalised) -> f64 {
    n.total_distance + n.min_distance + n.episode_count
}

/// The index of the smallest scale factor (the first of equals).
fn smallest(scales: &[f64]) -> usize {
    (0..scales.len()).fold(0, |b, i| if scales[i] < scales[b] { i } else { b })
}

/// The index of the balanced pick (see the module doc) among a sweep's `rows`, their Fig. 8
/// values `norm` and `scales`, each result averaged over `runs` runs.
pub fn balanced(rows: &[TableRow], norm: &[Normalised], scales: &[f64], runs: u64) -> usize {
    let p0 = rows[smallest(scales)].max_success_rate;
    let kept = |i: usize| {
        let p = rows[i].max_success_rate;
        p >= p0 - success_margin(p0, p, runs)
    };
    let better = |i: usize, b: usize| {
        let (si, sb) = (fig8_score(&norm[i]), fig8_score(&norm[b]));
        si < sb || (si == sb && scales[i] < scales[b])
    };
    (0..rows.len())
        .filter(|&i| kept(i))
        .fold(smallest(scales), |b, i| if better(i, b) { i } else { b })
}

/// `true` when index `i` is the smallest or the largest of `scales`.
pub fn at_edge(scales: &[f64], i: usize) -> bool {
    let s = scales[i];
    scales.iter().all(|&x| x >= s) || scales.iter().all(|&x| x <= s)
}

/// The indices, in sweep order, of the rows on the Pareto front of (maximum success rate,
/// total distance): higher success and lower distance are better.
pub fn pareto_front(rows: &[TableRow]) -> Vec<usize> {
    let dominates = |a: &TableRow, b: &TableRow| {
        a.max_success_rate >= b.max_success_rate
            && a.total_distance <= b.total_distance
            && (a.max_success_rate > b.max_success_rate || a.total_distance < b.total_distance)
    };
    (0..rows.len())
        .filter(|&i| !rows.iter().any(|other| dominates(other, &rows[i])))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run::tables::normalise_rows;
    use crate::study::paper::{Published, PAPER_3X3, PAPER_4X4};

    fn picks(p: &Published) -> (f64, f64, Vec<f64>) {
        let (norm, best) = normalise_rows(p.rows);
        let bal = balanced(p.rows, &norm, p.scales, 1000);
        let front = pareto_front(p.rows).iter().map(|&i| p.scales[i]).collect();
        (p.scales[best], p.scales[bal], front)
    }

    #[test]
    fn on_the_papers_numbers_both_rules_pick_the_papers_s() {
        // Table III/V: success 86 86 86 84 79 68 56; Fig. 8 dips at 0.10 (the paper's choice).
        let (fig8, bal, front) = picks(&PAPER_3X3);
        assert_eq!((fig8, bal), (0.10, 0.10));
        assert_eq!(front, vec![0.08, 0.10]);
        // Table IV/VI: 0.10's 47% is 11 points below s = 0's 58%, outside the 4.3-point margin.
        let (fig8, bal, front) = picks(&PAPER_4X4);
        assert_eq!((fig8, bal), (0.08, 0.08));
        assert_eq!(front, vec![0.06, 0.08]);
    }

    fn row(success: f64, total: f64) -> TableRow {
        TableRow {
            max_success_rate: success,
            success_episode_count: 1,
            total_distance: total,
            min_distance: total,
            distance_episode_count: 1,
        }
    }

    #[test]
    fn a_collapsed_success_is_not_balanced_however_short_its_tours() {
        // Distance falls with s, and so does success (as in our sweeps): Fig. 8 takes the last.
        let rows = [
            row(0.86, 13.4),
            row(0.866, 13.2),
            row(0.85, 13.0),
            row(0.54, 11.0),
        ];
        let scales = [0.0, 0.05, 0.1, 0.24];
        let (norm, best) = normalise_rows(&rows);
        assert_eq!(best, 3);
        assert!(at_edge(&scales, best));
        let bal = balanced(&rows, &norm, &scales, 1000);
        assert_eq!(bal, 2);
        assert!(!at_edge(&scales, bal));
        assert_eq!(pareto_front(&rows), vec![1, 2, 3]);
    }

    #[test]
    fn the_margin_widens_for_few_runs() {
        assert_eq!(success_margin(0.86, 0.86, 1_000_000), SUCCESS_MARGIN);
        // 100 runs at 0.5: 1.96 × √(0.5/100) ≈ 0.139.
        assert!((success_margin(0.5, 0.5, 100) - 0.1386).abs() < 1e-4);
        let rows = [row(0.5, 13.0), row(0.37, 11.0)];
        let (norm, _) = normalise_rows(&rows);
        assert_eq!(balanced(&rows, &norm, &[0.0, 0.2], 100), 1);
        assert_eq!(balanced(&rows, &norm, &[0.0, 0.2], 10_000), 0);
    }

    #[test]
    fn the_reference_is_the_smallest_s_in_any_order() {
        let rows = [row(0.5, 11.0), row(0.9, 13.0), row(0.885, 12.0)];
        let scales = [0.3, 0.0, 0.1];
        let (norm, _) = normalise_rows(&rows);
        assert_eq!(balanced(&rows, &norm, &scales, 1_000_000), 2);
        assert!(at_edge(&scales, 0) && at_edge(&scales, 1) && !at_edge(&scales, 2));
        assert!(at_edge(&[0.1], 0));
    }

    #[test]
    fn equal_points_are_both_on_the_front() {
        let rows = [row(0.8, 12.0), row(0.8, 12.0), row(0.7, 12.5)];
        assert_eq!(pareto_front(&rows), vec![0, 1]);
    }
}
