//! The wasm bindings: the only place that touches JavaScript. Everything here converts JS values
//! to core types and back; the work is done by [`Trainer`], [`Sweep`](crate::sweep::Sweep) and
//! [`crate::kinematics`]. Errors cross as JS `Error`s with the core's one-line messages.

use crate::config::Config;
use crate::kinematics::{self, TableGeometry};
use crate::presets::Preset;
use crate::report::to_json;
use crate::{Experiment, Trainer};
use js_sys::{Array, Float64Array, Object, Reflect, Uint8Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;

/// Installs the panic hook, so a panic reaches the console with its message.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn js_error(message: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&message.to_string()).into()
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_error)
}

fn config_from(value: JsValue) -> Result<crate::Checked, JsValue> {
    let config: Config =
        serde_wasm_bindgen::from_value(value).map_err(|e| js_error(format!("config: {e}")))?;
    config.check().map_err(js_error)
}

/// The preset names, in menu order.
#[wasm_bindgen]
pub fn presets() -> Array {
    Preset::ALL
        .iter()
        .map(|p| JsValue::from_str(p.name()))
        .collect()
}

/// The full configuration of a preset (`paper-3x3`, `paper-4x4`).
#[wasm_bindgen]
pub fn default_config(preset: &str) -> Result<JsValue, JsValue> {
    to_js(&Preset::parse(preset).map_err(js_error)?.config())
}

/// The paper's scale factors for a preset.
#[wasm_bindgen]
pub fn paper_scales(preset: &str) -> Result<Vec<f64>, JsValue> {
    Ok(Preset::parse(preset)
        .map_err(js_error)?
        .paper_scales()
        .to_vec())
}

/// `undefined` when `config` is valid, else the one-line message naming the bad field.
#[wasm_bindgen]
pub fn validate_config(config: JsValue) -> Option<String> {
    config_from(config).err().and_then(|e| {
        e.as_string().or_else(|| {
            Reflect::get(&e, &"message".into())
                .ok()
                .and_then(|m| m.as_string())
        })
    })
}

/// Panics on purpose: the page's test of worker-crash recovery.
#[wasm_bindgen]
pub fn debug_panic() {
    panic!("debug_panic: a deliberate panic to test crash recovery");
}

fn curves_object(c: &crate::metrics::Curves) -> Result<Object, JsValue> {
    let out = Object::new();
    for (name, values) in [
        ("success_rate", &c.success_rate),
        ("mean_reward", &c.mean_reward),
        ("mean_steps", &c.mean_steps),
        ("mean_episode_distance", &c.mean_episode_distance),
        ("mean_step_distance", &c.mean_step_distance),
    ] {
        Reflect::set(&out, &name.into(), &Float64Array::from(values.as_slice()))?;
    }
    Ok(out)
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
    let base = config_from(config)?.config().clone();
    if reports.is_empty() {
        return Err(js_error("reports: give at least one train result"));
    }
    let parsed = reports
        .into_iter()
        .map(serde_wasm_bindgen::from_value::<crate::TrainReport>)
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| js_error(format!("reports: not a train result: {e}")))?;
    Ok(to_json(&crate::sweep::assemble(base, parsed)))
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

    /// `{episode, episodes, runs, runs_done, block_start, block_end}`.
    pub fn progress(&self) -> Result<JsValue, JsValue> {
        to_js(&self.trainer.progress())
    }

    /// The curves so far, as fresh `Float64Array`s (transferable to the main thread).
    pub fn curves(&self) -> Result<Object, JsValue> {
        curves_object(&self.trainer.curves())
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

/// A sweep over scale factors, trained a slice at a time.
#[wasm_bindgen]
pub struct Sweep {
    sweep: crate::sweep::Sweep,
}

#[derive(Serialize)]
struct SweepProgress {
    scale_index: usize,
    scales: usize,
    runs_done: u64,
    runs: u64,
    fraction: f64,
}

#[wasm_bindgen]
impl Sweep {
    /// Validates `config` and `scales` and prepares the sweep.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue, scales: Vec<f64>) -> Result<Sweep, JsValue> {
        let checked = config_from(config)?;
        Ok(Sweep {
            sweep: crate::sweep::Sweep::new(&checked, &scales).map_err(js_error)?,
        })
    }

    /// Trains about `step_budget` steps (whole runs, at least one).
    pub fn advance(&mut self, step_budget: f64) -> bool {
        self.sweep.advance(step_budget.max(0.0) as u64)
    }

    /// `true` once every scale factor is trained.
    #[wasm_bindgen(getter)]
    pub fn finished(&self) -> bool {
        self.sweep.finished()
    }

    /// `{scale_index, scales, runs_done, runs, fraction}` over the whole sweep.
    pub fn progress(&self) -> Result<JsValue, JsValue> {
        let (scale_index, runs_done, runs) = self.sweep.progress();
        to_js(&SweepProgress {
            scale_index,
            scales: (runs / self.sweep.runs_per_scale()) as usize,
            runs_done,
            runs,
            fraction: runs_done as f64 / runs as f64,
        })
    }

    /// Exactly what `qsd sweep --format json` prints.
    pub fn result_json(&self) -> Result<String, JsValue> {
        self.sweep
            .report()
            .map(|r| to_json(&r))
            .ok_or_else(|| js_error("the sweep has not finished"))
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
