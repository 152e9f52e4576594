//! A configuration checked at the edge, as `qsd` checks it: a link's keys resolved, a config
//! validated with its typed first problem, its warnings, and a sweep's plan and warnings.

use super::{config_error, config_from, js_error, parse_config, to_js};
use crate::config::Config;
use crate::error::ConfigError;
use serde::Serialize;
use wasm_bindgen::prelude::*;

#[derive(Serialize)]
struct ResolvedOut<'a> {
    config: Config,
    problems: Vec<crate::error::Typed<'a>>,
    warnings: Vec<crate::config::warnings::Warning>,
}

/// The core's resolution rule on a link's keys: `pairs` is `[[key, text], …]` (URL keys are
/// the CLI's flags). Returns `{config, problems: [{kind, field, allowed, got, reason, message}], warnings:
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
        problems: r.problems.iter().map(ConfigError::typed).collect(),
        warnings,
    })
}

/// What makes `config` (the object [`validate_config`] takes) unable to succeed or to mean
/// anything, before any training: `[{field, message}]`, possibly empty, exactly the
/// `warnings` of its train result ([`crate::config::warnings`]). Throws the typed error of a config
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
        Err(e) => to_js(&e.typed()),
    }
}

/// A sweep's plan, checked before any work as `qsd sweep` checks it: `scales` is the Scales
/// text (empty: the paper's scales of the config's preset). Returns the scale factors, or
/// throws `{field: "scales", …}` (or the config's own error).
#[wasm_bindgen]
pub fn plan_sweep(config: JsValue, scales: &str) -> Result<Vec<f64>, JsValue> {
    let checked = config_from(config)?;
    let text = Some(scales).filter(|t| !t.trim().is_empty());
    let scales = crate::study::sweep::scales_for(checked.config(), text).map_err(config_error)?;
    crate::study::sweep::experiments(&checked, &scales).map_err(config_error)?;
    Ok(scales)
}

/// A sweep's warnings before any work, as its assembled JSON will carry them
/// ([`crate::config::warnings::for_sweep`]): `[{field, message}]`; `scales` as [`plan_sweep`] takes it.
/// Throws what [`plan_sweep`] throws.
#[wasm_bindgen]
pub fn sweep_warnings(config: JsValue, scales: &str) -> Result<JsValue, JsValue> {
    let checked = config_from(config)?;
    let text = Some(scales).filter(|t| !t.trim().is_empty());
    let scales = crate::study::sweep::scales_for(checked.config(), text).map_err(config_error)?;
    to_js(&crate::config::warnings::for_sweep(&checked, &scales))
}

/// The configuration a switch to preset `name` makes of `config`
/// ([`crate::config::presets::Preset::switched_from`]: the preset's values, `s` and the seed kept);
/// throws the typed error of an unknown preset or a bad config.
#[wasm_bindgen]
pub fn switch_preset(config: JsValue, name: &str) -> Result<JsValue, JsValue> {
    let from = parse_config(config).map_err(config_error)?;
    let preset = crate::config::presets::Preset::parse(name).map_err(config_error)?;
    to_js(&preset.switched_from(&from))
}
