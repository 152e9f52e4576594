//! `qsd reproduce`: the paper's published Tables III–VI ([`crate::study::paper`]) beside ours from one
//! sweep over the paper's scale factors, the differences and their RMS, the optimum `s` by the
//! Fig. 8 rule ([`crate::run::tables`]), and the drop in distance at the paper's chosen `s`.
//!
//! The paper reports that Q-SD moved the arm 8.61% (3×3) and 6.7% (4×4) less than Q-learning
//! without saying which distance it means. [`Reduction`] computes each candidate, at the
//! paper's chosen `s` against `s = 0` (Eq. 3 with `s = 0` is Eq. 1):
//! - **total distance**: Table V/VI's total distance (the mean over episodes of the mean
//!   episode distance);
//! - **minimum distance**: Table V/VI's minimum over episodes of the mean episode distance;
//! - **distance per step**: the mean over episodes of Fig. 7's average distance per step.
//!
//! For the first two the paper's own tables give a value too, so one sees whether the headline
//! follows from the published tables at all.

use crate::config::Config;
use crate::run::report::SweepReport;
use crate::run::tables::TableRow;
use crate::study::paper::Published;
use serde::Serialize;

/// One scale factor's published row and ours.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RowPair {
    /// The scale factor `s`.
    pub scale: f64,
    /// Ours ([`crate::run::tables`]).
    pub ours: TableRow,
    /// The paper's, as printed.
    pub paper: TableRow,
}

/// The root mean square of ours − paper over the paper's scale factors, column by column.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rms {
    /// Maximum success rate, in percentage points (Tables III/IV).
    pub success_points: f64,
    /// Success episode count, in episodes.
    pub success_episode_count: f64,
    /// Total distance, in cells (Tables V/VI).
    pub total_distance: f64,
    /// Minimum distance, in cells.
    pub min_distance: f64,
    /// Distance episode count, in episodes.
    pub distance_episode_count: f64,
}

/// The drop of one distance quantity from `s = 0` to the paper's chosen `s`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reduction {
    /// Which quantity: `total distance`, `minimum distance` or `distance per step`.
    pub quantity: &'static str,
    /// Ours: `1 − value(s*) / value(0)` (0.05: 5% less distance).
    pub ours: f64,
    /// The same from the paper's own Tables V/VI; `null` for a quantity they do not print.
    pub paper_tables: Option<f64>,
}

/// One grid's reproduction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GridReproduction {
    /// The published tables compared, e.g. "Tables III and V".
    pub tables: &'static str,
    /// The configuration swept (its `scale` is the sweep's first).
    pub config: Config,
    /// One pair per scale factor the paper tried, in its order.
    pub rows: Vec<RowPair>,
    /// The RMS of the differences.
    pub rms: Rms,
    /// `true` when our total distance dips and then rises with `s`, as Table V/VI's does: its
    /// smallest value is neither at the first `s` nor the last, and the last is above it.
    pub total_dips_then_rises: bool,
    /// Our optimum `s` by the Fig. 8 rule.
    pub optimum_scale: f64,
    /// The `s` the paper chose.
    pub paper_chosen_scale: f64,
    /// Each candidate's drop at the paper's chosen `s`.
    pub reductions: Vec<Reduction>,
    /// The drop the paper reports (8.61% on 3×3, 6.7% on 4×4), as a fraction.
    pub headline_reduction: f64,
    /// The candidate whose drop (ours) comes nearest to the headline.
    pub nearest_quantity: &'static str,
}

/// What `qsd reproduce` prints: one reproduction per grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reproduction {
    /// In the order the grids were asked for.
    pub grids: Vec<GridReproduction>,
}

fn rms(pairs: &[RowPair], f: impl Fn(&TableRow) -> f64) -> f64 {
    let sum: f64 = pairs
        .iter()
        .map(|p| (f(&p.ours) - f(&p.paper)).powi(2))
        .sum();
    crate::math::sqrt(sum / pairs.len() as f64)
}

/// `true` when `values` dip and then rise: the smallest is inside, and the last above it.
pub fn dips_then_rises(values: &[f64]) -> bool {
    let low = (0..values.len()).fold(0, |b, i| if values[i] < values[b] { i } else { b });
    low > 0 && low + 1 < values.len() && values[values.len() - 1] > values[low]
}

fn drop(at_zero: f64, at_chosen: f64) -> f64 {
    1.0 - at_chosen / at_zero
}

/// The reproduction of `published` by `sweep`, which must hold `s = 0`, the paper's chosen `s`
/// and every other scale factor the paper tried; `None` when it does not (or the layout is not
/// the paper's: no result carries a published row).
pub fn reproduce(sweep: &SweepReport, published: &Published) -> Option<GridReproduction> {
    let result = |s: f64| sweep.results.iter().find(|r| r.scale == s);
    let rows = published
        .scales
        .iter()
        .map(|&s| {
            let r = result(s)?;
            Some(RowPair {
                scale: s,
                ours: r.table.clone(),
                paper: r.paper.clone()?,
            })
        })
        .collect::<Option<Vec<_>>>()?;
    let (zero, chosen) = (result(0.0)?, result(published.chosen_scale)?);
    let (paper_zero, paper_chosen) = (published.row(0.0)?, published.row(published.chosen_scale)?);
    let per_step = |r: &crate::run::report::ScaleResult| {
        let c = &r.curves.mean_step_distance;
        c.iter().sum::<f64>() / c.len() as f64
    };
    let reductions = vec![
        Reduction {
            quantity: "total distance",
            ours: drop(zero.table.total_distance, chosen.table.total_distance),
            paper_tables: Some(drop(paper_zero.total_distance, paper_chosen.total_distance)),
        },
        Reduction {
            quantity: "minimum distance",
            ours: drop(zero.table.min_distance, chosen.table.min_distance),
            paper_tables: Some(drop(paper_zero.min_distance, paper_chosen.min_distance)),
        },
        Reduction {
            quantity: "distance per step",
            ours: drop(per_step(zero), per_step(chosen)),
            paper_tables: None,
        },
    ];
    let headline = published.headline_reduction;
    let off = |r: &Reduction| (r.ours - headline).abs();
    let nearest = reductions
        .iter()
        .fold(&reductions[0], |b, r| if off(r) < off(b) { r } else { b })
        .quantity;
    let totals: Vec<f64> = rows.iter().map(|p| p.ours.total_distance).collect();
    Some(GridReproduction {
        tables: published.tables,
        config: sweep.config.clone(),
        rms: Rms {
            success_points: rms(&rows, |t| t.max_success_rate * 100.0),
            success_episode_count: rms(&rows, |t| t.success_episode_count as f64),
            total_distance: rms(&rows, |t| t.total_distance),
            min_distance: rms(&rows, |t| t.min_distance),
            distance_episode_count: rms(&rows, |t| t.distance_episode_count as f64),
        },
        total_dips_then_rises: dips_then_rises(&totals),
        rows,
        optimum_scale: sweep.optimum_scale,
        paper_chosen_scale: published.chosen_scale,
        reductions,
        headline_reduction: headline,
        nearest_quantity: nearest,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    #[test]
    fn a_dip_needs_an_inside_minimum_and_a_rise() {
        assert!(dips_then_rises(&[3.0, 2.0, 4.0]));
        assert!(!dips_then_rises(&[3.0, 2.0, 1.0]), "still falling");
        assert!(!dips_then_rises(&[1.0, 2.0, 3.0]), "rising from the start");
        assert!(dips_then_rises(
            &crate::study::paper::PAPER_3X3
                .rows
                .iter()
                .map(|r| r.total_distance)
                .collect::<Vec<_>>()
        ));
    }

    #[test]
    fn the_papers_own_tables_against_themselves_have_no_error() {
        // A sweep whose rows are the paper's: every RMS is 0, the reductions are the tables'.
        let p = crate::study::paper::PAPER_3X3;
        let mut c = Preset::Replica3x3.config();
        c.runs = 4;
        c.episodes = 3;
        let checked = c.check().unwrap();
        let mut sweep = crate::study::sweep::Sweep::new(&checked, p.scales).unwrap();
        while !sweep.advance_runs(4) {}
        let mut report = sweep.report().unwrap();
        for (r, row) in report.results.iter_mut().zip(p.rows) {
            r.table = row.clone();
        }
        let g = reproduce(&report, &p).unwrap();
        assert_eq!(g.rms.success_points, 0.0);
        assert_eq!(g.rms.total_distance, 0.0);
        assert_eq!(g.reductions[0].ours, g.reductions[0].paper_tables.unwrap());
        // Table V: 15.45 → 15.08 is 2.4% less; 14.19 → 13.30 is 6.3% less.
        assert!((g.reductions[0].ours - (1.0 - 15.08 / 15.45)).abs() < 1e-12);
        assert!((g.reductions[1].ours - (1.0 - 13.30 / 14.19)).abs() < 1e-12);
        assert!(g.total_dips_then_rises);
        assert_eq!(g.rows.len(), 7);
    }

    #[test]
    fn a_sweep_without_the_papers_scales_is_not_a_reproduction() {
        let mut c = Preset::Replica3x3.config();
        c.runs = 2;
        c.episodes = 2;
        let checked = c.check().unwrap();
        let mut sweep = crate::study::sweep::Sweep::new(&checked, &[0.0, 0.1]).unwrap();
        while !sweep.advance_runs(2) {}
        let report = sweep.report().unwrap();
        assert!(reproduce(&report, &crate::study::paper::PAPER_3X3).is_none());
    }
}
