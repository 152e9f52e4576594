//! The exports' bindings ([`crate::study::export`]): the page's files are written by the same
//! functions as `qsd train|sweep --format csv|tables-csv`, so a download is byte for byte the
//! CLI's output, and named by the core ([`crate::study::export::names`]). Results arrive as
//! JavaScript's `JSON.parse` of the core's own JSON text (correctly rounded, so every number
//! keeps its bits), as [`super::compare_effect`] takes them.

use super::{config_error, js_error, parse_config};
use crate::run::metrics::Curves;
use crate::run::report::{SweepReport, TrainReport};
use crate::study::export::{self, names, Export};
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;

/// `value` read as a `T`, or a one-line error starting with the argument's name.
fn read<T: DeserializeOwned>(value: JsValue, arg: &str, what: &str) -> Result<T, JsValue> {
    serde_wasm_bindgen::from_value(value).map_err(|e| js_error(format!("{arg}: not {what}: {e}")))
}

/// Exactly what `qsd train --format csv` prints for a finished result: `result` is the parsed
/// `result_json()` text (what `qsd train --format json` prints). One row per episode of the
/// curves (Fig. 5–7) and their standard errors.
#[wasm_bindgen]
pub fn train_csv(result: JsValue) -> Result<String, JsValue> {
    let r: TrainReport = read(result, "result", "a train result (qsd train --format json)")?;
    Ok(export::csv::train(&r))
}

/// The curves of a run still training, as the page's Export CSV saves them
/// ([`crate::study::export::csv::partial`]): `progress` is [`super::Lab::progress`]'s object,
/// `curves` and `stderr` [`super::Lab::curves`]' and [`super::Lab::curves_stderr`]'s (arrays
/// by curve name; NaN where no run has reached an episode, an empty cell).
#[wasm_bindgen]
pub fn partial_csv(progress: JsValue, curves: JsValue, stderr: JsValue) -> Result<String, JsValue> {
    let p = read(progress, "progress", "a Lab's progress")?;
    let c: Curves = read(curves, "curves", "a Lab's curves")?;
    let se: Curves = read(stderr, "stderr", "a Lab's standard errors")?;
    Ok(export::csv::partial(&p, &c, &se))
}

/// Exactly what `qsd sweep --format tables-csv` prints: `sweep` is the parsed sweep JSON
/// ([`super::assemble_sweep`]'s text). One row per scale factor: Tables III–VI, Fig. 8's
/// normalised values and the paper's published row.
#[wasm_bindgen]
pub fn sweep_tables_csv(sweep: JsValue) -> Result<String, JsValue> {
    let r: SweepReport = read(sweep, "sweep", "a sweep result (qsd sweep --format json)")?;
    Ok(export::tables::text(&r))
}

/// The file name of a train result's export, e.g. `qsd-train-3x3-qsd-s0.10-seed1.csv`:
/// `config` is the result's `config`, `format` one of `json`, `csv`, `partial-csv` (else a
/// typed `format` error).
#[wasm_bindgen]
pub fn train_file_name(config: JsValue, format: &str) -> Result<String, JsValue> {
    let export = Export::parse(format, &names::TRAIN).map_err(config_error)?;
    let config = parse_config(config).map_err(config_error)?;
    Ok(names::train(&config, export))
}

/// The file name of a sweep's export, e.g. `qsd-sweep-3x3-qsd-s0.00-0.24-seed1-tables.csv`:
/// `config` is the sweep's `config`, `scales` its results' `scale`, `format` one of `json`,
/// `csv`, `tables-csv`.
#[wasm_bindgen]
pub fn sweep_file_name(config: JsValue, scales: Vec<f64>, format: &str) -> Result<String, JsValue> {
    let export = Export::parse(format, &names::SWEEP).map_err(config_error)?;
    let config = parse_config(config).map_err(config_error)?;
    Ok(names::sweep(&config, &scales, export))
}

/// The words of the figures ([`crate::study::captions::captions`]), the very ones `qsd figures`
/// prints: `{lines, figures: [{file, title, x_label, y_label}]}` for Figs. 5, 6, 7 and 8, for
/// `config` swept over `scales` (a train result: its own `scale`). The page draws its
/// exported PNG/SVG with them.
#[wasm_bindgen]
pub fn figure_words(config: JsValue, scales: Vec<f64>) -> Result<JsValue, JsValue> {
    let config = parse_config(config).map_err(config_error)?;
    super::to_js(&crate::study::captions::captions(&config, &scales))
}

/// Fig. 8's curves and marked picks as `qsd figures` draws them, and the pick in context
/// ([`crate::study::pick::context`]), colours as `#rrggbb`: `{metrics: [{key, label, colour}], marks: [{x, label, colour,
/// dashed}], context: {pick, baseline, saving, window, paper_picks, paper_pick_here,
/// teaching}}`; `sweep` is the parsed sweep JSON.
#[wasm_bindgen]
pub fn sweep_pick(sweep: JsValue) -> Result<JsValue, JsValue> {
    let r: SweepReport = read(sweep, "sweep", "a sweep result (qsd sweep --format json)")?;
    #[derive(serde::Serialize)]
    struct Pick {
        metrics: [crate::study::captions::Metric; 3],
        marks: Vec<crate::study::captions::Mark>,
        context: crate::study::pick::PickContext,
    }
    super::to_js(&Pick {
        metrics: crate::study::captions::FIG8,
        marks: crate::study::captions::marks(&r),
        context: crate::study::pick::context(&r),
    })
}
