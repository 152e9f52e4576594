//! Experiments: many independent runs of Algorithm 1, averaged (Section IV: "an average of 1000
//! such runs"). Run `i` is seeded by `(seed, i)`, so runs may be computed in any grouping, order
//! or place and still merge into identical results.

use crate::config::Checked;
use crate::run::agent::Agent;
pub use crate::run::evaluation::GreedyTotals;
use crate::run::learner::{Episode, Model};
use crate::run::metrics::Totals;
use crate::run::report::TrainReport;
use crate::run::tables::TableRow;
use std::ops::Range;
use std::sync::OnceLock;

/// Memory the page may spend on the Q-tables of runs trained side by side (see [`Trainer`]).
pub const BLOCK_BYTES: u64 = 64 << 20;

/// A validated configuration with its precomputed model: the entry point for training.
#[derive(Debug, Clone)]
pub struct Experiment {
    checked: Checked,
    model: Model,
    /// The shortest tour's length, solved on first use (the greedy tours are binned against it).
    optimal: OnceLock<f64>,
}

/// The results of some of an experiment's runs. Merge parts with [`Partial::merge`].
#[derive(Debug, Clone, PartialEq)]
pub struct Partial {
    /// Per-episode sums of the training episodes.
    pub totals: Totals,
    /// Sums of the greedy evaluation after training.
    pub greedy: GreedyTotals,
}

impl Partial {
    fn new(episodes: usize) -> Self {
        Partial {
            totals: Totals::new(episodes),
            greedy: GreedyTotals::default(),
        }
    }

    /// Adds the results of other runs of the same experiment.
    pub fn merge(&mut self, other: Partial) {
        self.totals.merge(&other.totals);
        self.greedy.merge(other.greedy);
    }
}

impl Experiment {
    /// Prepares an experiment.
    pub fn new(checked: Checked) -> Self {
        let model = Model::new(&checked);
        Experiment {
            checked,
            model,
            optimal: OnceLock::new(),
        }
    }

    /// The validated configuration.
    pub fn checked(&self) -> &Checked {
        &self.checked
    }

    /// The precomputed model shared by every run.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// A fresh learner for run `run`.
    pub fn learner(&self, run: u64) -> Agent {
        Agent::new(&self.model, self.checked.layout().states(), run)
    }

    /// Trains runs `runs` one after another (run-major: one Q-table in memory at a time).
    pub fn run_range(&self, runs: Range<u64>) -> Partial {
        let mut part = Partial::new(self.model.episodes());
        self.run_range_into(&mut part, runs);
        part
    }

    /// [`Self::run_range`] added into `part` (sums of other runs of this experiment): a
    /// worker keeps one set of sums per experiment instead of one more per unit of work.
    pub fn run_range_into(&self, part: &mut Partial, runs: Range<u64>) {
        let episodes = self.model.episodes();
        let states = self.checked.layout().states();
        let mut learner: Option<Agent> = None;
        for run in runs {
            // One table for all the runs, cleared between them.
            let learner = match &mut learner {
                Some(l) => {
                    l.restart(&self.model, states, run);
                    l
                }
                none => none.insert(self.learner(run)),
            };
            let totals = &mut part.totals;
            learner.train(&self.model, episodes, &mut |e, ep| totals.add(e, ep), None);
            let (ep, seq) = learner.greedy_episode(&self.model);
            part.greedy.add(run, ep, seq, self.optimal_tour_length());
        }
    }

    /// Turns the merged results of all runs into the report that `qsd train` prints.
    pub fn report(&self, all: &Partial) -> TrainReport {
        let curves = all.totals.curves();
        let c = self.checked.config();
        TrainReport {
            config: self.checked.config().clone(),
            warnings: self.checked.warnings(),
            total_steps: all.totals.total_steps(),
            table: TableRow::from_curves(&curves, c.success, u64::from(c.runs)),
            curves,
            curves_stderr: all.totals.stderr(),
            greedy: all.greedy.summary(self.optimal_tour_length()),
        }
    }

    /// The shortest cleaning tour of this layout, distance model and start rule.
    pub fn optimum(&self) -> crate::task::optimum::Optimum {
        let c = self.checked.config();
        crate::task::optimum::shortest_tour(self.checked.layout(), c.distance, c.start.cell())
    }

    /// Shares the length of another experiment's [`Self::optimum`] tour, solved there, with
    /// this one: for experiments of the same layout, distance model and start rule (a sweep's,
    /// which differ only in `s`). Does nothing if this one has solved its own already.
    pub fn share_optimum(&self, from: &Experiment) {
        debug_assert_eq!(
            self.checked.optimum_key(),
            from.checked.optimum_key(),
            "the same layout, distances and start"
        );
        let _ = self.optimal.set(from.optimal_tour_length());
    }

    /// The length of [`Self::optimum`]'s tour, solved once.
    pub fn optimal_tour_length(&self) -> f64 {
        *self
            .optimal
            .get_or_init(|| self.optimum().optimal_tour_length)
    }

    /// Trains every run and reports.
    pub fn train(&self) -> TrainReport {
        self.report(&self.run_range(0..u64::from(self.checked.config().runs)))
    }
}

/// Trains an experiment a slice at a time, for the page: runs are trained side by side in
/// blocks (as many as fit in [`BLOCK_BYTES`]), all runs of a block advancing together, so the
/// curves grow in whole episodes. The result equals [`Experiment::train`].
///
/// A pass gives every run of the block the same episodes, one run after another: each run's
/// table then stays in cache for that window of episodes, where one episode per run and round
/// found it cold every time (the page trained 1.5–2× slower than run after run).
#[derive(Debug, Clone)]
pub struct Trainer {
    exp: Experiment,
    /// The runs this trainer trains: all of them, or one block of a split ([`crate::run::split`]).
    runs: Range<u64>,
    block_runs: u64,
    block_start: u64,
    /// The block's runs: `None` before their first pass (a run's table is made just before it
    /// first trains, so that it is still in cache then) and after their last (evaluated, its
    /// memory free for the next run's table).
    block: Vec<Option<Agent>>,
    episode: usize,
    done: Partial,
    live: Totals,
    trace: Vec<u8>,
    /// Steps per round (one episode of every run of the block), from the last pass; before
    /// the first, the most a round can take.
    round_steps: u64,
    /// Environment steps trained so far, over all runs.
    steps: u64,
}

/// Where a [`Trainer`] is (read back by the page's partial CSV, [`crate::study::export::csv::partial`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Progress {
    /// Episodes completed by the current block.
    pub episode: usize,
    /// Episodes per run.
    pub episodes: usize,
    /// Runs in the experiment.
    pub runs: u64,
    /// Runs completely trained and evaluated.
    pub runs_done: u64,
    /// First run of the current block.
    pub block_start: u64,
    /// One past the last run of the current block.
    pub block_end: u64,
}

impl Progress {
    /// The share of the experiment's episodes done, 0 to 1: the runs before the block in full,
    /// the block's runs `episode` episodes each (the page's progress bars; runs are trained in
    /// blocks, each block episode by episode).
    pub fn fraction(&self) -> f64 {
        let total = self.runs as f64 * self.episodes as f64;
        if total == 0.0 {
            return 0.0;
        }
        let before = self.block_start as f64 * self.episodes as f64;
        let block = (self.block_end - self.block_start) as f64 * self.episode as f64;
        ((before + block) / total).min(1.0)
    }
}

impl Trainer {
    /// A trainer for `exp`, before its first episode.
    pub fn new(exp: Experiment) -> Self {
        let runs = u64::from(exp.checked.config().runs);
        Self::for_runs(exp, 0..runs)
    }

    /// A trainer of runs `runs` of `exp` only (clamped to its runs): one block of a training
    /// split over workers, merged with the others by [`crate::run::split`].
    pub fn for_runs(exp: Experiment, runs: Range<u64>) -> Self {
        let all = u64::from(exp.checked.config().runs);
        let runs = runs.start.min(all)..runs.end.min(all);
        let per_run = Agent::max_bytes(&exp.model, exp.checked.layout().states());
        let block_runs = (BLOCK_BYTES / per_run).max(1);
        let episodes = exp.model.episodes();
        let first = runs.start;
        let mut t = Trainer {
            exp,
            runs,
            block_runs,
            block_start: first,
            block: Vec::new(),
            episode: 0,
            done: Partial::new(episodes),
            live: Totals::new(episodes),
            trace: Vec::new(),
            round_steps: 0,
            steps: 0,
        };
        t.start_block(first);
        t
    }

    /// One past the last run this trainer trains.
    fn runs(&self) -> u64 {
        self.runs.end
    }

    /// The runs this trainer trains ([`Self::for_runs`]).
    pub fn run_range(&self) -> Range<u64> {
        self.runs.clone()
    }

    fn start_block(&mut self, start: u64) {
        let end = (start + self.block_runs).min(self.runs());
        self.block_start = start;
        self.block = (start..end).map(|_| None).collect();
        self.episode = 0;
        self.round_steps = (end - start) * u64::from(self.exp.checked.config().max_steps);
    }

    /// `true` once every run is trained and evaluated.
    pub fn finished(&self) -> bool {
        self.block.is_empty()
    }

    /// Trains whole rounds (one episode of every run in the block) until about `step_budget`
    /// environment steps are done; always at least one round. Returns [`Self::finished`].
    ///
    /// The rounds go in passes, each of as many rounds as the budget left allows at the last
    /// pass's pace: a pass trains each run of the block for all its rounds before the next
    /// run, so the curves still grow in whole episodes. A budget of one step is one round.
    ///
    /// A pass costs more than its steps: it brings every table of the block back into cache,
    /// and a block left unfinished at the end of a call holds all its tables at once, each
    /// made in memory that is no longer in cache. So a call may run up to a quarter of its
    /// budget over or under to avoid a pass: it finishes the block when the rest of it fits
    /// in a quarter of the budget, and starts no other pass with less than a quarter left.
    pub fn advance(&mut self, step_budget: u64) -> bool {
        let episodes = self.exp.model.episodes();
        let slack = step_budget / 4;
        let mut steps = 0u64;
        while !self.block.is_empty() {
            let left = step_budget.saturating_sub(steps);
            let rest = episodes - self.episode;
            let mut window = usize::try_from(left / self.round_steps.max(1))
                .unwrap_or(usize::MAX)
                .clamp(1, rest);
            if ((rest - window) as u64).saturating_mul(self.round_steps) <= slack {
                window = rest;
            }
            let last = window == rest;
            let mut pass = 0u64;
            for (i, slot) in self.block.iter_mut().enumerate() {
                let run = self.block_start + i as u64;
                if let Some(l) = slot {
                    l.warm();
                }
                let learner = slot.get_or_insert_with(|| self.exp.learner(run));
                let trace = (i == 0).then_some(&mut self.trace);
                let live = &mut self.live;
                let mut each = |e: usize, ep: &Episode| {
                    live.add(e, ep);
                    pass += u64::from(ep.steps);
                };
                learner.train(&self.exp.model, window, &mut each, trace);
                if last {
                    let (ep, seq) = learner.greedy_episode(&self.exp.model);
                    let optimal = self.exp.optimal_tour_length();
                    self.done.greedy.add(run, ep, seq, optimal);
                    *slot = None;
                }
            }
            self.round_steps = pass / window as u64;
            self.episode += window;
            steps += pass;
            self.steps += pass;
            if last {
                self.finish_block();
            }
            if step_budget.saturating_sub(steps) <= slack {
                break;
            }
        }
        self.finished()
    }

    /// Every run of the block has trained and been evaluated: its sums join the finished ones.
    fn finish_block(&mut self) {
        let episodes = self.exp.model.episodes();
        self.done
            .totals
            .merge(&std::mem::replace(&mut self.live, Totals::new(episodes)));
        let next = self.block_start + self.block.len() as u64;
        if next < self.runs() {
            self.start_block(next);
        } else {
            self.block.clear();
        }
    }

    /// Environment steps trained so far, over all runs (the page's throughput meter).
    pub fn steps_done(&self) -> u64 {
        self.steps
    }

    /// Where training is.
    pub fn progress(&self) -> Progress {
        let block_end = self.block_start + self.block.len() as u64;
        Progress {
            episode: self.episode,
            episodes: self.exp.model.episodes(),
            runs: self.runs(),
            runs_done: if self.finished() {
                self.runs()
            } else {
                self.block_start
            },
            block_start: self.block_start,
            block_end: if self.finished() {
                self.runs()
            } else {
                block_end
            },
        }
    }

    /// The curves so far: episode `e` averaged over every run that has completed it.
    pub fn curves(&self) -> crate::run::metrics::Curves {
        self.totals_so_far().curves()
    }

    /// The standard errors of [`Self::curves`] (the 95% band is ±1.96 of them).
    pub fn curves_stderr(&self) -> crate::run::metrics::Curves {
        self.totals_so_far().stderr()
    }

    /// The sums so far: every finished run's, and the current block's episodes (what
    /// [`Self::curves`] averages), with the finished runs' greedy sums.
    pub fn partial(&self) -> Partial {
        Partial {
            totals: self.totals_so_far(),
            greedy: self.done.greedy.clone(),
        }
    }

    fn totals_so_far(&self) -> Totals {
        let mut all = self.done.totals.clone();
        all.merge(&self.live);
        all
    }

    /// The cells chosen in the latest episode of the block's first run.
    pub fn live_episode(&self) -> &[u8] {
        &self.trace
    }

    /// The report, once [`Self::finished`]; `None` before.
    pub fn report(&self) -> Option<TrainReport> {
        self.finished().then(|| self.exp.report(&self.done))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    fn exp(runs: u32, grid4: bool) -> Experiment {
        let mut c = if grid4 {
            Preset::Paper4x4
        } else {
            Preset::Paper3x3
        }
        .config();
        c.runs = runs;
        c.episodes = 30;
        c.scale = 0.1;
        Experiment::new(c.check().unwrap())
    }

    #[test]
    fn split_runs_merge_to_the_same_report() {
        let e = exp(40, false);
        let whole = e.run_range(0..40);
        let mut parts = e.run_range(25..40);
        parts.merge(e.run_range(0..10));
        parts.merge(e.run_range(10..25));
        assert_eq!(e.report(&parts), e.report(&whole));
    }

    #[test]
    fn trainer_equals_run_major_training() {
        for grid4 in [false, true] {
            let e = exp(20, grid4);
            let mut t = Trainer::new(e.clone());
            t.block_runs = 7; // force several blocks
            t.start_block(0);
            let mut calls = 0;
            while !t.advance(500) {
                calls += 1;
            }
            assert!(calls > 3);
            assert_eq!(t.report().unwrap(), e.train());
        }
    }

    #[test]
    fn a_pass_leaves_the_curves_in_whole_episodes() {
        // One block; a budget of a few rounds trains a window of several episodes per pass.
        let mut t = Trainer::new(exp(30, false));
        t.advance(5 * 30 * 10);
        let p = t.progress();
        assert!(p.episode > 1 && p.episode < 30, "{p:?}");
        let curves = t.curves();
        let reached = curves.success_rate.iter().filter(|v| !v.is_nan()).count();
        assert_eq!(
            reached, p.episode,
            "every run has completed exactly these episodes"
        );
        assert!(curves.success_rate[..p.episode].iter().all(|v| !v.is_nan()));
        let steps = t.curves().mean_steps[..p.episode].iter().sum::<f64>() * 30.0;
        assert_eq!(t.steps_done(), steps.round() as u64);
        while !t.advance(1000) {}
        assert_eq!(t.report().unwrap(), exp(30, false).train());
    }

    #[test]
    fn a_call_finishes_a_block_whose_rest_fits_in_a_quarter_of_its_budget() {
        // 10 runs of at most 10 steps an episode: the first pass's pace is 100 steps a round.
        let e = exp(10, false);
        assert_eq!(e.checked().config().max_steps, 10);
        let mut t = Trainer::new(e.clone());
        // 24 rounds fit; the other 6 take at most 600 steps, a quarter of the budget.
        assert!(t.advance(2400));
        assert_eq!(t.report().unwrap(), e.train());
        // 20 rounds fit, and the other 10 may take more than a quarter of the budget.
        let mut t = Trainer::new(e);
        assert!(!t.advance(2000));
        assert_eq!(t.progress().episode, 20);
    }

    #[test]
    fn a_call_starts_no_pass_with_less_than_a_quarter_of_its_budget_left() {
        let e = exp(20, false);
        let first_block = e.run_range(0..10).totals.total_steps();
        let mut t = Trainer::new(e.clone());
        t.block_runs = 10;
        t.start_block(0);
        // The first block in one pass, then a tenth of it left: not worth a pass of the next.
        t.advance(first_block + first_block / 10);
        let p = t.progress();
        assert_eq!(
            (p.runs_done, p.block_start, p.episode),
            (10, 10, 0),
            "{p:?}"
        );
        assert_eq!(
            p.fraction(),
            0.5,
            "the first of two blocks is half the work"
        );
        while !t.advance(first_block) {}
        assert_eq!(t.report().unwrap(), e.train());
    }

    #[test]
    fn advance_one_step_is_one_round() {
        let mut t = Trainer::new(exp(5, false));
        t.advance(1);
        assert_eq!(t.progress().episode, 1);
        assert!(!t.live_episode().is_empty());
        assert!(t.curves().success_rate[1].is_nan());
    }
}
