//! What `qsd train` and `qsd sweep` print as JSON, and what the page exports: one vocabulary.

use crate::config::warnings::Warning;
use crate::config::Config;
use crate::run::metrics::Curves;
use crate::run::tables::{Normalised, TableRow};
use serde::{Deserialize, Serialize};

/// The greedy evaluation (ε = 0) of every run's learned policy after training.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Greedy {
    /// Fraction of runs whose greedy episode cleaned every free cell.
    pub success_rate: f64,
    /// Mean steps of the greedy episode.
    pub mean_steps: f64,
    /// Mean distance moved in the greedy episode.
    pub mean_distance: f64,
    /// The cleaning sequence (0-based cells) of run 0's greedy episode.
    pub sequence: Vec<usize>,
    /// The distance of that sequence.
    pub sequence_distance: f64,
    /// Whether that sequence cleaned every free cell.
    pub terminated: bool,
    /// The shortest cleaning tour's length ([`crate::task::optimum`]), the reference line.
    pub optimal_tour_length: f64,
    /// How much further run 0's greedy sequence moves than that tour (0.31: 31% further);
    /// `null` when the sequence did not clean every free cell.
    pub gap: Option<f64>,
    /// The spread of the greedy tours over every run.
    pub tours: Tours,
}

/// The greedy tours of the runs whose greedy policy cleans the table (their fraction of all
/// runs is [`Greedy::success_rate`]): how long they are, and how far from the shortest tour.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Tours {
    /// How many runs' greedy episodes cleaned every free cell.
    pub runs: u64,
    /// Their mean distance; `null` when no run cleaned the table.
    pub mean_length: Option<f64>,
    /// The shortest of them; `null` when none.
    pub min_length: Option<f64>,
    /// The longest of them; `null` when none.
    pub max_length: Option<f64>,
    /// The width of a histogram bin, as a fraction of the shortest tour (0.1).
    pub gap_bin_width: f64,
    /// How many of them are how much longer than the shortest tour: bin `k` counts tours with
    /// `length / optimal_tour_length − 1` in `[k, k + 1) × gap_bin_width`; the last bin counts
    /// every longer tour (see [`crate::run::evaluation::gap_bin`]).
    pub gap_histogram: Vec<u64>,
}

/// The result of `qsd train`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainReport {
    /// Every parameter, defaults filled in.
    pub config: Config,
    /// What makes this configuration unable to succeed or to mean anything
    /// ([`crate::config::warnings`]); empty for the paper's presets. Absent in older files: empty.
    #[serde(default)]
    pub warnings: Vec<Warning>,
    /// Environment steps taken during training, over all runs.
    pub total_steps: u64,
    /// The averaged curves (Fig. 5–7).
    pub curves: Curves,
    /// The standard error of each curve's mean, per episode; the 95% band is ±1.96 of it.
    pub curves_stderr: Curves,
    /// The greedy evaluation of the learned policies.
    pub greedy: Greedy,
    /// This configuration's row of Tables III–VI.
    pub table: TableRow,
}

/// One scale factor of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScaleResult {
    /// The scale factor `s`.
    pub scale: f64,
    /// Environment steps taken during training.
    pub total_steps: u64,
    /// The averaged curves.
    pub curves: Curves,
    /// Their standard errors (see [`TrainReport::curves_stderr`]).
    pub curves_stderr: Curves,
    /// The greedy evaluation.
    pub greedy: Greedy,
    /// The row of Tables III–VI.
    pub table: TableRow,
    /// Fig. 8's normalised metrics.
    pub normalised: Normalised,
    /// The paper's published row for this `s` (Tables III–VI, [`crate::study::paper`]), when the
    /// layout is the paper's and the paper tried this `s`; else `null`.
    pub paper: Option<TableRow>,
}

/// The result of `qsd sweep`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepReport {
    /// The base configuration as given; each result trains it with its own `scale`.
    pub config: Config,
    /// The sweep's warnings ([`crate::config::warnings::for_sweep`]).
    #[serde(default)]
    pub warnings: Vec<Warning>,
    /// One result per scale factor, in the order given.
    pub results: Vec<ScaleResult>,
    /// The chosen scale factor by the paper's Fig. 8 rule (see [`crate::run::tables`]).
    pub optimum_scale: f64,
    /// The Fig. 8 rule among the `s` that keep success (see [`crate::study::tradeoff`]).
    pub balanced_scale: f64,
    /// `optimum_scale` is the smallest or largest `s` swept: the optimum may lie beyond.
    pub optimum_at_edge: bool,
    /// `balanced_scale` is the smallest or largest `s` swept.
    pub balanced_at_edge: bool,
    /// The `s` on the Pareto front of (maximum success, total distance), in sweep order.
    pub pareto_front: Vec<f64>,
}

/// The result of `qsd optimum`: the layout and its shortest cleaning tour.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OptimumReport {
    /// `RxC`.
    pub grid: String,
    /// 0-based object cells.
    pub objects: Vec<usize>,
    /// The distance model.
    pub distance: crate::task::distance::DistanceModel,
    /// Where the arm starts ([`crate::task::start::Start`]); under `stay` the tour starts free.
    pub start: crate::task::start::Start,
    /// The tour (its fields are flattened into this object).
    #[serde(flatten)]
    pub optimum: crate::task::optimum::Optimum,
}

/// The JSON text `qsd train|sweep --format json` prints and the page exports, byte for byte.
/// NaN (an episode no run reached) is written as `null`.
pub fn to_json<T: Serialize>(report: &T) -> String {
    serde_json::to_string_pretty(report).expect("reports hold only plain data")
}
