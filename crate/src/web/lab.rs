//! Training from JavaScript: the [`Lab`] a Web Worker trains a slice at a time, the whole
//! training in one call, a layout's optimum, a sweep assembled from separate results and the
//! effect of one result against another.

use super::{config_from, js_error, to_js};
use crate::run::report::to_json;
use crate::{Experiment, Trainer};
use js_sys::{Float64Array, Object, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

pub(super) fn curves_object(c: &crate::run::metrics::Curves) -> Result<Object, JsValue> {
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

/// What a configuration's shortest tour depends on ([`crate::Checked::optimum_key`]): the page
/// keeps a solved [`optimum`] until this changes.
#[wasm_bindgen]
pub fn optimum_key(config: JsValue) -> Result<String, JsValue> {
    Ok(config_from(config)?.optimum_key())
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
    Ok(to_json(&crate::study::sweep::assemble(&base, parsed)))
}

/// The effect of B against A ([`crate::study::effect::Effect::between`]): `a` is the pinned result,
/// `b` the new one, each a parsed `result_json()` text (what Export JSON saves and `qsd train
/// --format json` prints). Returns `{label_a, label_b, differs, window: {first, last,
/// episodes_a, episodes_b}, reward, success, step_distance, notes, sentence}`, each of the
/// three `{curve, a, b, se_a, se_b, difference, ci95, relative_percent, relative_ci95}`.
/// Throws a JS `Error` whose one-line message starts with the argument at fault (`a: …`,
/// `b: …`). JavaScript's `JSON.parse` reads the texts (correctly rounded, as serde_json's
/// `float_roundtrip` natively), so the wasm build carries no JSON parser of its own.
#[wasm_bindgen]
pub fn compare_effect(a: JsValue, b: JsValue) -> Result<JsValue, JsValue> {
    use crate::study::effect::{Effect, EffectError, Side};
    let read = |v: JsValue, side: Side| {
        serde_wasm_bindgen::from_value::<crate::run::report::TrainReport>(v).map_err(|e| {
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
    pub(super) trainer: Trainer,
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
    /// the share done ([`crate::run::experiment::Progress::fraction`]).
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
