//! Sweeps over the scale factor `s` (Tables III–VI, Fig. 8), computable all at once or a slice
//! at a time.

use crate::config::schema::MAX_SCALES;
use crate::config::Checked;
use crate::error::ConfigError;
use crate::run::experiment::{Experiment, Partial};
use crate::run::report::{ScaleResult, SweepReport, TrainReport};
use crate::run::tables::normalise_rows;
use crate::study::tradeoff;

/// A sweep's scale factors: `text` (read by [`crate::config::schema::parse_scales`]) when given, else
/// the paper's for the configuration's preset (paper-3x3's when it names none), as `qsd sweep`
/// and the page's Scales box both mean it.
pub fn scales_for(config: &crate::Config, text: Option<&str>) -> Result<Vec<f64>, ConfigError> {
    match text {
        Some(text) => crate::config::schema::parse_scales(text),
        None => {
            let preset = config
                .preset
                .as_deref()
                .map(crate::config::presets::Preset::parse);
            let preset = preset
                .transpose()?
                .unwrap_or(crate::config::presets::Preset::Paper3x3);
            Ok(preset.paper_scales().to_vec())
        }
    }
}

/// The experiments of a sweep of `base` over `scales`, one per scale factor, each validated
/// like `scale` (the error names `scales`). They share one solve of the shortest tour (it does
/// not depend on `s`; on 4×4 it took 6% of a sweep when each experiment solved it).
pub fn experiments(base: &Checked, scales: &[f64]) -> Result<Vec<Experiment>, ConfigError> {
    if scales.is_empty() || scales.len() > MAX_SCALES {
        return Err(ConfigError::invalid(
            "scales",
            format!("give 1 to {MAX_SCALES} scale factors, got {}", scales.len()),
        ));
    }
    let experiments: Vec<Experiment> = scales
        .iter()
        .map(|&s| {
            base.with_scale(s).map(Experiment::new).map_err(|_| {
                ConfigError::range("scales", "[0, 1000] (each)", crate::fmt::show_number(s))
            })
        })
        .collect::<Result<_, _>>()?;
    for e in &experiments[1..] {
        e.share_optimum(&experiments[0]);
    }
    Ok(experiments)
}

/// A sweep in progress: one experiment per scale factor, trained run by run.
#[derive(Debug, Clone)]
pub struct Sweep {
    base: Checked,
    experiments: Vec<Experiment>,
    partials: Vec<Partial>,
    scale_index: usize,
    next_run: u64,
}

impl Sweep {
    /// Prepares a sweep of `base` over `scales` (each validated like `scale`).
    pub fn new(base: &Checked, scales: &[f64]) -> Result<Self, ConfigError> {
        let experiments = experiments(base, scales)?;
        let partials = experiments.iter().map(|e| e.run_range(0..0)).collect();
        Ok(Sweep {
            base: base.clone(),
            experiments,
            partials,
            scale_index: 0,
            next_run: 0,
        })
    }

    /// Runs per scale factor.
    pub fn runs_per_scale(&self) -> u64 {
        u64::from(self.experiments[0].checked().config().runs)
    }

    /// `true` once every scale factor is trained.
    pub fn finished(&self) -> bool {
        self.scale_index == self.experiments.len()
    }

    /// Trains up to `max_runs` further runs (at least one); returns [`Self::finished`].
    pub fn advance_runs(&mut self, max_runs: u64) -> bool {
        let mut left = max_runs.max(1);
        while !self.finished() && left > 0 {
            let end = (self.next_run + left).min(self.runs_per_scale());
            let part = self.experiments[self.scale_index].run_range(self.next_run..end);
            self.partials[self.scale_index].merge(part);
            left -= end - self.next_run;
            self.next_run = end;
            if self.next_run == self.runs_per_scale() {
                self.scale_index += 1;
                self.next_run = 0;
            }
        }
        self.finished()
    }

    /// Trains about `step_budget` environment steps (whole runs, at least one).
    pub fn advance(&mut self, step_budget: u64) -> bool {
        let c = self.experiments[0].checked().config();
        // A run takes at most episodes × max_steps steps; estimate with that bound halved.
        let per_run = (u64::from(c.episodes) * u64::from(c.max_steps) / 2).max(1);
        self.advance_runs((step_budget / per_run).max(1))
    }

    /// `(scale index, runs done over the whole sweep, runs in the whole sweep)`.
    pub fn progress(&self) -> (usize, u64, u64) {
        let runs = self.runs_per_scale();
        let done = self.scale_index as u64 * runs + self.next_run;
        (self.scale_index, done, runs * self.experiments.len() as u64)
    }

    /// The report, once finished.
    pub fn report(&self) -> Option<SweepReport> {
        if !self.finished() {
            return None;
        }
        let reports: Vec<TrainReport> = self
            .experiments
            .iter()
            .zip(&self.partials)
            .map(|(e, p)| e.report(p))
            .collect();
        Some(assemble(&self.base, reports))
    }
}

/// Builds the sweep report of `base` from one train report per scale factor (in sweep order).
/// Fig. 8's pick and the balanced pick, their edge flags and the Pareto front come from the
/// table rows ([`crate::run::tables`], [`crate::study::tradeoff`]); each result carries the paper's row
/// for its `s` when the layout is the paper's ([`crate::study::paper::comparable`]); the warnings are
/// [`crate::config::warnings::for_sweep`]'s.
pub fn assemble(base: &Checked, reports: Vec<TrainReport>) -> SweepReport {
    let config = base.config().clone();
    let rows: Vec<_> = reports.iter().map(|r| r.table.clone()).collect();
    let scales: Vec<f64> = reports.iter().map(|r| r.config.scale).collect();
    let (normalised, best) = normalise_rows(&rows);
    let balanced = tradeoff::balanced(&rows, &normalised, &scales, u64::from(config.runs));
    let paper = crate::study::paper::comparable(&config);
    let results = reports
        .into_iter()
        .zip(normalised)
        .map(|(r, n)| ScaleResult {
            paper: paper.and_then(|p| p.row(r.config.scale)).cloned(),
            scale: r.config.scale,
            total_steps: r.total_steps,
            curves: r.curves,
            curves_stderr: r.curves_stderr,
            greedy: r.greedy,
            table: r.table,
            normalised: n,
        })
        .collect();
    SweepReport {
        warnings: crate::config::warnings::for_sweep(base, &scales),
        config,
        results,
        optimum_scale: scales[best],
        balanced_scale: scales[balanced],
        optimum_at_edge: tradeoff::at_edge(&scales, best),
        balanced_at_edge: tradeoff::at_edge(&scales, balanced),
        pareto_front: tradeoff::pareto_front(&rows)
            .into_iter()
            .map(|i| scales[i])
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    #[test]
    fn sliced_sweep_equals_independent_trainings() {
        let mut c = Preset::Paper3x3.config();
        c.runs = 12;
        c.episodes = 20;
        let base = c.check().unwrap();
        let scales = [0.0, 0.1, 0.2];
        let mut sweep = Sweep::new(&base, &scales).unwrap();
        while !sweep.advance_runs(5) {}
        let report = sweep.report().unwrap();
        for (r, &s) in report.results.iter().zip(&scales) {
            let alone = Experiment::new(base.with_scale(s).unwrap()).train();
            assert_eq!(r.curves, alone.curves);
            assert_eq!(r.table, alone.table);
        }
        assert!(scales.contains(&report.optimum_scale));
    }

    #[test]
    fn bad_scales_are_named() {
        let base = Preset::Paper3x3.config().check().unwrap();
        assert_eq!(Sweep::new(&base, &[]).unwrap_err().field(), "scales");
        let e = Sweep::new(&base, &[0.1, -1.0]).unwrap_err();
        assert_eq!(e.to_string(), "scales: must be in [0, 1000] (each), got -1");
        assert_eq!(
            scales_for(base.config(), Some("0,x")).unwrap_err().field(),
            "scales"
        );
        let mut c = Preset::Paper4x4.config();
        assert_eq!(
            scales_for(&c, None).unwrap(),
            Preset::Paper4x4.paper_scales()
        );
        c.preset = None;
        assert_eq!(
            scales_for(&c, None).unwrap(),
            Preset::Paper3x3.paper_scales()
        );
        let e = Sweep::new(&base, &[1e308]).unwrap_err();
        assert_eq!(
            e.to_string(),
            "scales: must be in [0, 1000] (each), got 1e308"
        );
    }
}
