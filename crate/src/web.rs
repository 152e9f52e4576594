//! The wasm bindings: the only place that touches JavaScript (with its parts `web/inspect.rs`,
//! the inspector's bindings, and `web/export.rs`, the exported files'). Everything here converts JS values to core types and back; the
//! work is done by [`Trainer`], [`crate::sweep::assemble`], [`crate::inspect`],
//! [`crate::effect`] and [`crate::kinematics`]. Configuration errors cross typed, as `{field, allowed, got, message}`.

use crate::config::Config;
use crate::distance::DistanceModel;
use crate::error::ConfigError;
use crate::kinematics::{self, TableGeometry};
use crate::presets::Preset;
use crate::report::to_json;
use crate::schema;
use crate::{Experiment, Trainer};
use js_sys::{Float64Array, Object, Reflect, Uint8Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod export;
mod inspect;
mod pool;
pub use export::{partial_csv, sweep_file_name, sweep_tables_csv, train_csv, train_file_name};
pub use inspect::{
    learning_spread, load_q, load_q_bytes, play_moves, q_file_max_bytes, Inspector, LoadedQ,
};
pub use pool::{train_blocks, Merge};

/// Installs the panic hook, so a panic reaches the console with its message.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// A plain JS error for failures that are not about one field (a result not yet ready).
fn js_error(message: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&message.to_string()).into()
}

/// A [`ConfigError`] as JavaScript sees it: `{field, allowed, got, message}`, so the page
/// finds the control from `field` and never reads the message to do so.
#[derive(Serialize)]
struct TypedError<'a> {
    field: &'a str,
    allowed: Option<&'a str>,
    got: Option<&'a str>,
    message: String,
}

fn typed(e: &ConfigError) -> TypedError<'_> {
    TypedError {
        field: e.field(),
        allowed: e.allowed(),
        got: e.got(),
        message: e.to_string(),
    }
}

/// A thrown [`ConfigError`]: a JS `Error` with the message, carrying `field`, `allowed` and
/// `got` as properties (the worker copies them into its messages).
fn config_error(e: ConfigError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    let t = typed(&e);
    let _ = Reflect::set(&error, &"field".into(), &t.field.into());
    let _ = Reflect::set(&error, &"allowed".into(), &t.allowed.into());
    let _ = Reflect::set(&error, &"got".into(), &t.got.into());
    error.into()
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_error)
}

fn parse_config(value: JsValue) -> Result<Config, ConfigError> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| ConfigError::invalid("config", format!("not a configuration: {e}")))
}

fn config_from(value: JsValue) -> Result<crate::Checked, JsValue> {
    parse_config(value)
        .and_then(Config::check)
        .map_err(config_error)
}

#[derive(Serialize)]
struct PresetOut {
    name: &'static str,
    label: &'static str,
    about: &'static str,
    config: Config,
    scales: &'static [f64],
}

#[derive(Serialize)]
struct ModelOut {
    name: &'static str,
    unit: &'static str,
    unit_words: &'static str,
}

#[derive(Serialize)]
struct SuccessOut {
    name: &'static str,
    label: &'static str,
    words: &'static str,
    curve: &'static str,
}

#[derive(Serialize)]
struct OptionOut {
    name: &'static str,
    label: &'static str,
}

#[derive(Serialize)]
struct SchemaOut {
    fields: &'static [schema::Field],
    presets: Vec<PresetOut>,
    distance_models: Vec<ModelOut>,
    /// Each success definition with what it counts and the curve it reads.
    success_definitions: Vec<SuccessOut>,
    /// Each choice field's options, by its JSON name.
    choices: std::collections::BTreeMap<&'static str, Vec<OptionOut>>,
    resolution_rule: &'static str,
    /// The figures' colours ([`crate::palette::SERIES`], in the order series take them).
    palette: Vec<ColourOut>,
}

#[derive(Serialize)]
struct ColourOut {
    name: &'static str,
    hex: String,
}

/// The core's configuration schema: every field (names, kind, range, unit, help), every preset
/// with its full configuration and the paper's scale factors, every distance model with its
/// unit, every success definition with its words and curve, the resolution rule's text and the
/// figures' colour-blind-safe palette ([`crate::palette`]). The page builds its controls from this.
#[wasm_bindgen]
pub fn schema() -> Result<JsValue, JsValue> {
    to_js(&SchemaOut {
        fields: &schema::FIELDS,
        presets: Preset::ALL
            .iter()
            .map(|&p| PresetOut {
                name: p.name(),
                label: p.label(),
                about: p.about(),
                config: p.config(),
                scales: p.paper_scales(),
            })
            .collect(),
        distance_models: DistanceModel::ALL
            .iter()
            .map(|&m| ModelOut {
                name: m.name(),
                unit: m.unit(),
                unit_words: schema::unit_words(m),
            })
            .collect(),
        success_definitions: crate::success::Success::ALL
            .iter()
            .map(|&s| SuccessOut {
                name: s.name(),
                label: s.label(),
                words: s.words(),
                curve: s.curve(),
            })
            .collect(),
        choices: schema::FIELDS
            .iter()
            .filter_map(|f| match f.kind {
                schema::Kind::Choice(c) => Some((f.key, c.options())),
                _ => None,
            })
            .map(|(key, options)| {
                let options = options
                    .into_iter()
                    .map(|(name, label)| OptionOut { name, label })
                    .collect();
                (key, options)
            })
            .collect(),
        resolution_rule: crate::resolve::RULE,
        palette: crate::palette::SERIES
            .iter()
            .map(|c| ColourOut {
                name: c.name,
                hex: c.hex(),
            })
            .collect(),
    })
}

#[derive(Serialize)]
struct ResolvedOut<'a> {
    config: Config,
    problems: Vec<TypedError<'a>>,
    warnings: Vec<crate::warnings::Warning>,
}

/// The core's resolution rule on a link's keys: `pairs` is `[[key, text], …]` (URL keys are
/// the CLI's flags). Returns `{config, problems: [{field, allowed, got, message}], warnings:
/// [{field, message}]}`; a field with a problem keeps the preset's value. Exactly what `qsd`
/// does with the same flags. `warnings` are the resolved configuration's
/// ([`crate::Checked::warnings`]; empty when it does not pass [`Config::check`]).
#[wasm_bindgen]
pub fn resolve_config(pairs: JsValue) -> Result<JsValue, JsValue> {
    let pairs: Vec<(String, String)> = serde_wasm_bindgen::from_value(pairs)
        .map_err(|e| js_error(format!("pairs: expected [[key, text], ...]: {e}")))?;
    let r = crate::resolve(pairs.iter().map(|(k, v)| (k.as_str(), v.as_str())));
    let warnings = r
        .config
        .clone()
        .check()
        .map(|c| c.warnings())
        .unwrap_or_default();
    to_js(&ResolvedOut {
        config: r.config,
        problems: r.problems.iter().map(typed).collect(),
        warnings,
    })
}

/// What makes `config` (the object [`validate_config`] takes) unable to succeed or to mean
/// anything, before any training: `[{field, message}]`, possibly empty, exactly the
/// `warnings` of its train result ([`crate::warnings`]). Throws the typed error of a config
/// that does not validate.
#[wasm_bindgen]
pub fn config_warnings(config: JsValue) -> Result<JsValue, JsValue> {
    to_js(&config_from(config)?.warnings())
}

/// `null` when `config` is valid, else `{field, allowed, got, message}` for its first problem.
#[wasm_bindgen]
pub fn validate_config(config: JsValue) -> Result<JsValue, JsValue> {
    match parse_config(config).and_then(Config::check) {
        Ok(_) => Ok(JsValue::NULL),
        Err(e) => to_js(&typed(&e)),
    }
}

/// A sweep's plan, checked before any work as `qsd sweep` checks it: `scales` is the Scales
/// text (empty: the paper's scales of the config's preset). Returns the scale factors, or
/// throws `{field: "scales", …}` (or the config's own error).
#[wasm_bindgen]
pub fn plan_sweep(config: JsValue, scales: &str) -> Result<Vec<f64>, JsValue> {
    let checked = config_from(config)?;
    let text = Some(scales).filter(|t| !t.trim().is_empty());
    let scales = crate::sweep::scales_for(checked.config(), text).map_err(config_error)?;
    crate::sweep::experiments(&checked, &scales).map_err(config_error)?;
    Ok(scales)
}

/// A sweep's warnings before any work, as its assembled JSON will carry them
/// ([`crate::warnings::for_sweep`]): `[{field, message}]`; `scales` as [`plan_sweep`] takes it.
/// Throws what [`plan_sweep`] throws.
#[wasm_bindgen]
pub fn sweep_warnings(config: JsValue, scales: &str) -> Result<JsValue, JsValue> {
    let checked = config_from(config)?;
    let text = Some(scales).filter(|t| !t.trim().is_empty());
    let scales = crate::sweep::scales_for(checked.config(), text).map_err(config_error)?;
    to_js(&crate::warnings::for_sweep(&checked, &scales))
}

/// The paper's published Tables III–VI for a preset (`"paper-3x3"`, `"paper-4x4"`):
/// `{tables, scales, rows: [{max_success_rate, success_episode_count, total_distance,
/// min_distance, distance_episode_count}], chosen_scale}`, from [`crate::paper`]; rows in the
/// order of `scales`, success as a fraction, distances in cell units.
#[wasm_bindgen]
pub fn paper_tables(preset: &str) -> Result<JsValue, JsValue> {
    to_js(&Preset::parse(preset).map_err(config_error)?.published())
}

/// Panics on purpose: the page's test of worker-crash recovery.
#[wasm_bindgen]
pub fn debug_panic() {
    panic!("debug_panic: a deliberate panic to test crash recovery");
}

fn curves_object(c: &crate::metrics::Curves) -> Result<Object, JsValue> {
    let out = Object::new();
    for (name, values) in c.named() {
        Reflect::set(&out, &name.into(), &Float64Array::from(values.as_slice()))?;
    }
    Ok(out)
}

/// The whole training in one call, run after run, as `qsd train --threads 1` does it: exactly
/// what `qsd train --format json` prints. The page trains through [`Lab`] (its curves grow);
/// this is the benchmark's and the tests' comparison of wasm with native on the same path.
#[wasm_bindgen]
pub fn train(config: JsValue) -> Result<String, JsValue> {
    Ok(to_json(&Experiment::new(config_from(config)?).train()))
}

/// The exact optimum of a configuration's layout: `{optimal_tour_length, tour, optimal_steps}`
/// (Held–Karp, under its distance model and start rule).
#[wasm_bindgen]
pub fn optimum(config: JsValue) -> Result<JsValue, JsValue> {
    to_js(&Experiment::new(config_from(config)?).optimum())
}

/// Assembles a sweep from train results computed separately (e.g. one scale factor per worker):
/// `reports` are the `JSON.parse`d `result_json()` texts of the same base `config` with different
/// `scale`, in sweep order (JavaScript's `JSON.parse` rounds exactly, so no number changes).
/// Returns exactly what `qsd sweep --format json` prints for those scales.
#[wasm_bindgen]
pub fn assemble_sweep(config: JsValue, reports: Vec<JsValue>) -> Result<String, JsValue> {
    let base = config_from(config)?;
    if reports.is_empty() {
        return Err(js_error("reports: give at least one train result"));
    }
    let parsed = reports
        .into_iter()
        .map(serde_wasm_bindgen::from_value::<crate::TrainReport>)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| js_error(format!("reports: not a train result: {e}")))?;
    Ok(to_json(&crate::sweep::assemble(&base, parsed)))
}

/// The effect of B against A ([`crate::effect::Effect::between`]): `a` is the pinned result,
/// `b` the new one, each a parsed `result_json()` text (what Export JSON saves and `qsd train
/// --format json` prints). Returns `{label_a, label_b, differs, window: {first, last,
/// episodes_a, episodes_b}, reward, success, step_distance, notes, sentence}`, each of the
/// three `{curve, a, b, se_a, se_b, difference, ci95, relative_percent, relative_ci95}`.
/// Throws a JS `Error` whose one-line message starts with the argument at fault (`a: …`,
/// `b: …`). JavaScript's `JSON.parse` reads the texts (correctly rounded, as serde_json's
/// `float_roundtrip` natively), so the wasm build carries no JSON parser of its own.
#[wasm_bindgen]
pub fn compare_effect(a: JsValue, b: JsValue) -> Result<JsValue, JsValue> {
    use crate::effect::{Effect, EffectError, Side};
    let read = |v: JsValue, side: Side| {
        serde_wasm_bindgen::from_value::<crate::report::TrainReport>(v).map_err(|e| {
            js_error(EffectError::Result {
                side,
                reason: format!("not a train result (qsd train --format json): {e}"),
            })
        })
    };
    let (a, b) = (read(a, Side::A)?, read(b, Side::B)?);
    to_js(&Effect::between(&a, &b).map_err(js_error)?)
}

/// One training experiment, trained a slice at a time (see [`Trainer`]).
#[wasm_bindgen]
pub struct Lab {
    trainer: Trainer,
}

#[wasm_bindgen]
impl Lab {
    /// Validates `config` (an object with the JSON config's keys) and prepares training.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Lab, JsValue> {
        Ok(Lab {
            trainer: Trainer::new(Experiment::new(config_from(config)?)),
        })
    }

    /// Trains whole rounds until about `step_budget` steps are done (at least one round).
    pub fn advance(&mut self, step_budget: f64) -> bool {
        self.trainer.advance(step_budget.max(0.0) as u64)
    }

    /// `true` once every run is trained.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.trainer.finished()
    }

    /// Environment steps trained so far, over all runs (for the page's steps-per-second meter).
    pub fn steps_done(&self) -> f64 {
        self.trainer.steps_done() as f64
    }

    /// `{episode, episodes, runs, runs_done, block_start, block_end, fraction}`, `fraction`
    /// the share done ([`crate::experiment::Progress::fraction`]).
    pub fn progress(&self) -> Result<JsValue, JsValue> {
        let progress = self.trainer.progress();
        let object = to_js(&progress)?;
        Reflect::set(&object, &"fraction".into(), &progress.fraction().into())?;
        Ok(object)
    }

    /// The curves so far, as fresh `Float64Array`s (transferable to the main thread).
    pub fn curves(&self) -> Result<Object, JsValue> {
        curves_object(&self.trainer.curves())
    }

    /// The standard errors of [`Lab::curves`], the same keys (the 95% band is ±1.96 of them;
    /// NaN where fewer than two runs have reached an episode).
    pub fn curves_stderr(&self) -> Result<Object, JsValue> {
        curves_object(&self.trainer.curves_stderr())
    }

    /// The cells of the latest episode of the block's first run.
    pub fn live_episode(&self) -> Uint8Array {
        Uint8Array::from(self.trainer.live_episode())
    }

    /// Exactly what `qsd train --format json` prints for this configuration.
    pub fn result_json(&self) -> Result<String, JsValue> {
        self.trainer
            .report()
            .map(|r| to_json(&r))
            .ok_or_else(|| js_error("training has not finished"))
    }
}

#[derive(Serialize)]
struct PoseOut {
    cell: usize,
    x: f64,
    y: f64,
    base_yaw: f64,
    shoulder: f64,
    elbow: f64,
    wrist1: f64,
    points: PointsOut,
    /// The side view in the arm's plane, `(r, z)`: base, shoulder, elbow, wrist, tool.
    side: [[f64; 2]; 5],
}

#[derive(Serialize)]
struct PointsOut {
    base: [f64; 3],
    shoulder: [f64; 3],
    elbow: [f64; 3],
    wrist: [f64; 3],
    tool: [f64; 3],
}

/// `{rows, cols, cell_size, near_edge}` of the default table for a grid, metres.
#[wasm_bindgen]
pub fn table_geometry(rows: usize, cols: usize) -> Result<JsValue, JsValue> {
    let g = TableGeometry::for_grid(rows, cols);
    #[derive(Serialize)]
    struct Out {
        rows: usize,
        cols: usize,
        cell_size: f64,
        near_edge: f64,
    }
    to_js(&Out {
        rows: g.rows,
        cols: g.cols,
        cell_size: g.cell_size,
        near_edge: g.near_edge,
    })
}

/// The UR10's pose over every cell centre (tool down, elbow up), for drawing.
#[wasm_bindgen]
pub fn arm_poses(rows: usize, cols: usize) -> Result<JsValue, JsValue> {
    let geom = TableGeometry::for_grid(rows, cols);
    let poses = kinematics::table_poses(&geom).map_err(js_error)?;
    let out: Vec<PoseOut> = poses
        .iter()
        .enumerate()
        .map(|(cell, p)| {
            let c = geom.cell_centre(cell);
            let pts = kinematics::forward(p);
            PoseOut {
                cell,
                x: c.x,
                y: c.y,
                base_yaw: p.base_yaw,
                shoulder: p.shoulder,
                elbow: p.elbow,
                wrist1: p.wrist1,
                points: PointsOut {
                    base: pts.base.to_array(),
                    shoulder: pts.shoulder.to_array(),
                    elbow: pts.elbow.to_array(),
                    wrist: pts.wrist.to_array(),
                    tool: pts.tool.to_array(),
                },
                side: kinematics::side_view(p).map(|v| v.to_array()),
            }
        })
        .collect();
    to_js(&out)
}
