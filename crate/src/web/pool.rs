//! The bindings of a Train split over the page's pool of workers ([`crate::run::split`]): a [`Lab`]
//! over one block of runs hands over its exact sums as bytes, and [`Merge`] merges the blocks'
//! bytes into the curves so far and, at the end, into exactly what `qsd train --format json`
//! prints, whatever the split.

use super::lab::curves_object;
use super::{config_error, config_from, js_error, to_js, Lab};
use crate::run::report::to_json;
use crate::run::split::{self, Part};
use crate::{Experiment, Trainer};
use js_sys::{Array, Object, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;

/// The blocks a Train of `runs` runs is split into over `workers` workers, as
/// `[start, end, start, end, …]` ([`split::blocks`]: contiguous, nearly equal, none empty).
#[wasm_bindgen]
pub fn train_blocks(runs: u32, workers: u32) -> Vec<u32> {
    split::blocks(u64::from(runs), u64::from(workers))
        .into_iter()
        .flat_map(|r| [r.start as u32, r.end as u32])
        .collect()
}

#[wasm_bindgen]
impl Lab {
    /// A Lab over runs `start..end` of `config` only: one block of a split Train. Throws the
    /// config's typed error, or `{field: "runs", …}` for a block outside its runs.
    pub fn block(config: JsValue, start: u32, end: u32) -> Result<Lab, JsValue> {
        let checked = config_from(config)?;
        let runs = checked.config().runs;
        if start >= end || end > runs {
            let within = format!("a block of runs inside [0, {runs})");
            let e = crate::ConfigError::range("runs", within, format!("[{start}, {end})"));
            return Err(config_error(e));
        }
        let range = u64::from(start)..u64::from(end);
        Ok(Lab {
            trainer: Trainer::for_runs(Experiment::new(checked), range),
        })
    }

    /// This Lab's sums so far as bytes ([`Part::to_bytes`]), for [`Merge`].
    pub fn part(&self) -> Uint8Array {
        Uint8Array::from(Part::of(&self.trainer).to_bytes().as_slice())
    }
}

/// Merges the blocks of one Train, exactly (see [`crate::run::split`]).
#[wasm_bindgen]
pub struct Merge {
    exp: Experiment,
}

impl Merge {
    fn parts(&self, parts: &Array) -> Result<Vec<Part>, JsValue> {
        parts
            .iter()
            .map(|b| Part::read(&self.exp, &Uint8Array::new(&b).to_vec()).map_err(js_error))
            .collect()
    }
}

#[wasm_bindgen]
impl Merge {
    /// A merge of the blocks of `config`'s training.
    #[wasm_bindgen(constructor)]
    pub fn new(config: JsValue) -> Result<Merge, JsValue> {
        Ok(Merge {
            exp: Experiment::new(config_from(config)?),
        })
    }

    /// The training so far from its blocks' bytes ([`Lab::part`], an array of `Uint8Array`s):
    /// `{progress, curves, stderr}`, as [`Lab::progress`], [`Lab::curves`] and
    /// [`Lab::curves_stderr`] give them for one Lab.
    pub fn so_far(&self, parts: Array) -> Result<Object, JsValue> {
        let (progress, all) = split::merge(&self.exp, &self.parts(&parts)?);
        let out = Object::new();
        let p = to_js(&progress)?;
        Reflect::set(&p, &"fraction".into(), &progress.fraction().into())?;
        Reflect::set(&out, &"progress".into(), &p)?;
        Reflect::set(
            &out,
            &"curves".into(),
            &curves_object(&all.totals.curves())?.into(),
        )?;
        Reflect::set(
            &out,
            &"stderr".into(),
            &curves_object(&all.totals.stderr())?.into(),
        )?;
        Ok(out)
    }

    /// Exactly what `qsd train --format json` prints, from every block's finished bytes;
    /// throws unless they cover every run exactly once.
    pub fn result_json(&self, parts: Array) -> Result<String, JsValue> {
        let report = split::report(&self.exp, &self.parts(&parts)?).map_err(js_error)?;
        Ok(to_json(&report))
    }
}
