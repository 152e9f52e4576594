//! The wasm bindings: the only place that touches JavaScript. Everything here converts JS values
//! to core types and back; the work is done by the core. One file per part of the JS API, as
//! rapier.js keeps its `Raw*` types: `schema` (the schema and the paper's tables the page builds
//! its controls from), `config` (a link resolved, a config validated, warnings, a sweep's plan),
//! `lab` (the [`Lab`] a worker trains a slice at a time, one-call training, optimum, sweep
//! assembly, effect), `inspect` (one run move by move, Q-table files), `export` (the
//! downloaded files) and `geometry` (the table and the arm for drawing). This file holds what
//! they share: errors cross typed, as `{kind, field, allowed, got, reason, message}`
//! ([`crate::error::Typed`], `config_error`), values
//! cross as JSON-compatible objects (`to_js`).

use crate::config::Config;
use crate::error::ConfigError;
use js_sys::Object;
use serde::Serialize;
use wasm_bindgen::prelude::*;

mod config;
mod export;
mod geometry;
mod inspect;
mod lab;
mod pool;
mod schema;
pub use config::{
    config_warnings, plan_sweep, resolve_config, sweep_warnings, switch_preset, validate_config,
};
pub use export::{partial_csv, sweep_file_name, sweep_tables_csv, train_csv, train_file_name};
pub use geometry::{arm_poses, table_geometry};
pub use inspect::{
    learning_spread, load_q, load_q_bytes, play_moves, q_file_max_bytes, Inspector, LoadedQ,
};
pub use lab::{assemble_sweep, compare_effect, optimum, optimum_key, train, Lab};
pub use pool::{train_blocks, Merge};
pub use schema::{paper_tables, schema};

/// Installs the panic hook, so a panic reaches the console with its message.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// A plain JS error for failures that are not about one field (a result not yet ready).
fn js_error(message: impl std::fmt::Display) -> JsValue {
    js_sys::Error::new(&message.to_string()).into()
}

/// A thrown [`ConfigError`]: a JS `Error` with the message, carrying the parts of
/// [`crate::error::Typed`] (`kind`, `field`, `allowed`, `got`, `bytes`, `limit`, `reason`) as
/// properties, so the page finds its control and its words from them (the worker copies them
/// into its messages) and never reads the message to do so.
fn config_error(e: ConfigError) -> JsValue {
    let error = js_sys::Error::new(&e.to_string());
    if let Ok(parts) = to_js(&e.typed()) {
        let target: &Object = error.unchecked_ref();
        Object::assign(target, parts.unchecked_ref::<Object>());
    }
    error.into()
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(js_error)
}

fn parse_config(value: JsValue) -> Result<Config, ConfigError> {
    serde_wasm_bindgen::from_value(value)
        .map_err(|e| ConfigError::malformed("config", format!("not a configuration: {e}")))
}

fn config_from(value: JsValue) -> Result<crate::Checked, JsValue> {
    parse_config(value)
        .and_then(Config::check)
        .map_err(config_error)
}

/// Panics on purpose: the page's test of worker-crash recovery.
#[wasm_bindgen]
pub fn debug_panic() {
    panic!("debug_panic: a deliberate panic to test crash recovery");
}
