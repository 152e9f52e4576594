//! The Fig. 8 pick in context, for the page's sweep panel: what the paper picked (Section V:
//! `s` = 0.1 on 3×3, 0.08 on 4×4, [`crate::study::paper`]), how much distance our pick saves against
//! the smallest `s` swept (`s` = 0 is plain Q-learning, Eq. 1) with its 95% interval
//! ([`crate::study::effect`]: the average distance per step over the last half of the episodes, the
//! quantity the paper's headline reduction speaks of), and whether the sweep runs a teaching
//! reading of the paper (success-calibrated, [`crate::config::presets`]), whose distances are not
//! meant to match Tables V/VI.

use crate::config::presets::Preset;
use crate::run::report::{ScaleResult, SweepReport, TrainReport};
use crate::study::effect::{Difference, Effect, Window};
use crate::study::paper::{PAPER_3X3, PAPER_4X4};
use serde::Serialize;

/// The paper's own pick on one of its grids.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PaperPick {
    /// `3x3` or `4x4`.
    pub grid: &'static str,
    /// The `s` it chose from Fig. 8.
    pub scale: f64,
    /// The drop in distance it reports at that `s`, as a fraction.
    pub reduction: f64,
}

/// The pick in context (see the [module](self)).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PickContext {
    /// Our pick by the Fig. 8 rule.
    pub pick: f64,
    /// The `s` it is measured against: the smallest swept.
    pub baseline: f64,
    /// The average distance per step at `pick` against `baseline` (`a` the baseline's, `b`
    /// the pick's; negative `difference`: the pick moves less), over `window`; `None` when
    /// the pick is the baseline.
    pub saving: Option<Difference>,
    /// The episodes averaged.
    pub window: Option<Window>,
    /// The paper's picks on both its grids.
    pub paper_picks: Vec<PaperPick>,
    /// The paper's pick for this sweep's layout, when it is the paper's.
    pub paper_pick_here: Option<f64>,
    /// The paper's columns are shown, but the settings are not the replica reading: a teaching
    /// preset's distances come out lower than Tables V/VI by design.
    pub teaching: bool,
}

/// One sweep result as the train result it was assembled from.
fn as_train(report: &SweepReport, r: &ScaleResult) -> TrainReport {
    let mut config = report.config.clone();
    config.scale = r.scale;
    TrainReport {
        config,
        warnings: Vec::new(),
        total_steps: r.total_steps,
        curves: r.curves.clone(),
        curves_stderr: r.curves_stderr.clone(),
        greedy: r.greedy.clone(),
        table: r.table.clone(),
    }
}

/// `true` when `report` reads the paper as a replica preset does (success without touching an
/// object, the start, the distance model and the step limit of the replica of its grid).
fn is_replica(report: &SweepReport) -> bool {
    let c = &report.config;
    [Preset::Replica3x3, Preset::Replica4x4].iter().any(|p| {
        let r = p.config();
        (r.grid.as_str(), r.success, r.start, r.distance, r.max_steps)
            == (c.grid.as_str(), c.success, c.start, c.distance, c.max_steps)
    })
}

/// The pick of `report` in context.
pub fn context(report: &SweepReport) -> PickContext {
    let pick = report.optimum_scale;
    let smallest = report
        .results
        .iter()
        .min_by(|a, b| a.scale.total_cmp(&b.scale));
    let at_pick = report.results.iter().find(|r| r.scale == pick);
    let effect = match (smallest, at_pick) {
        (Some(a), Some(b)) if a.scale != b.scale => {
            Effect::between(&as_train(report, a), &as_train(report, b)).ok()
        }
        _ => None,
    };
    let published = crate::study::paper::comparable(&report.config);
    PickContext {
        pick,
        baseline: smallest.map_or(f64::NAN, |r| r.scale),
        window: effect.as_ref().map(|e| e.window),
        saving: effect.map(|e| e.step_distance),
        paper_picks: [("3x3", PAPER_3X3), ("4x4", PAPER_4X4)]
            .into_iter()
            .map(|(grid, p)| PaperPick {
                grid,
                scale: p.chosen_scale,
                reduction: p.headline_reduction,
            })
            .collect(),
        paper_pick_here: published.map(|p| p.chosen_scale),
        teaching: published.is_some() && !is_replica(report),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sweep(preset: Preset, scales: &[f64]) -> SweepReport {
        let mut c = preset.config();
        (c.runs, c.episodes) = (30, 40);
        let mut s = crate::study::sweep::Sweep::new(&c.check().unwrap(), scales).unwrap();
        while !s.advance_runs(30) {}
        s.report().unwrap()
    }

    #[test]
    fn the_saving_is_the_effect_of_the_pick_against_the_smallest_s() {
        let r = sweep(Preset::Paper3x3, &[0.0, 0.1, 0.2]);
        let c = context(&r);
        assert_eq!(c.baseline, 0.0);
        assert_eq!(c.paper_pick_here, Some(0.1));
        assert!(c.teaching, "paper-3x3 is the teaching reading");
        let at = |s: f64| r.results.iter().find(|x| x.scale == s).unwrap();
        if c.pick == 0.0 {
            assert!(c.saving.is_none());
            return;
        }
        let e = Effect::between(&as_train(&r, at(0.0)), &as_train(&r, at(c.pick))).unwrap();
        let saving = c.saving.unwrap();
        assert_eq!(saving, e.step_distance);
        let [lo, hi] = saving.relative_ci95.unwrap();
        let pct = saving.relative_percent.unwrap();
        assert!(lo <= pct && pct <= hi, "{lo} {pct} {hi}");
        assert_eq!(c.window.unwrap().last, 40);
    }

    #[test]
    fn the_papers_picks_are_section_vs_and_a_replica_is_not_teaching() {
        let r = sweep(Preset::Replica4x4, &[0.0, 0.08]);
        let c = context(&r);
        let picks: Vec<(&str, f64)> = c.paper_picks.iter().map(|p| (p.grid, p.scale)).collect();
        assert_eq!(picks, [("3x3", 0.1), ("4x4", 0.08)]);
        assert_eq!(c.paper_pick_here, Some(0.08));
        assert!(!c.teaching);
        let mut off = sweep(Preset::Paper3x3, &[0.0, 0.1]);
        off.config.objects = vec![0];
        let c = context(&off);
        assert_eq!((c.paper_pick_here, c.teaching), (None, false));
    }
}
