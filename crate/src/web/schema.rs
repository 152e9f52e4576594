//! The core's fixed facts, handed to the page: the configuration schema (every field, preset,
//! distance model, success definition, the resolution rule and the palette) and the paper's
//! published tables. The page builds its controls from these and keeps no copy of its own.

use super::{config_error, to_js};
use crate::config::presets::Preset;
use crate::config::schema;
use crate::config::Config;
use crate::task::distance::DistanceModel;
use serde::Serialize;
use wasm_bindgen::prelude::*;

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
    /// Each update rule in words ([`crate::learn::rules::Words`]), in menu order.
    rules: Vec<crate::learn::rules::Words>,
    /// Each choice field's options, by its JSON name.
    choices: std::collections::BTreeMap<&'static str, Vec<OptionOut>>,
    resolution_rule: &'static str,
    /// The figures' colours ([`crate::study::palette::SERIES`], in the order series take them).
    palette: Vec<ColourOut>,
}

#[derive(Serialize)]
struct ColourOut {
    name: &'static str,
    hex: String,
}

/// The core's configuration schema: every field (names, kind, range, unit, help), every preset
/// with its full configuration and the paper's scale factors, every distance model with its
/// unit, every success definition with its words and curve, every update rule in words
/// ([`crate::learn::rules::Words`]), the resolution rule's text and the
/// figures' colour-blind-safe palette ([`crate::study::palette`]). The page builds its controls from this.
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
        success_definitions: crate::task::success::Success::ALL
            .iter()
            .map(|&s| SuccessOut {
                name: s.name(),
                label: s.label(),
                words: s.words(),
                curve: s.curve(),
            })
            .collect(),
        rules: crate::learn::rules::Algorithm::ALL
            .iter()
            .map(|a| a.words())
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
        resolution_rule: crate::config::resolve::RULE,
        palette: crate::study::palette::SERIES
            .iter()
            .map(|c| ColourOut {
                name: c.name,
                hex: c.hex(),
            })
            .collect(),
    })
}

/// The paper's published Tables III–VI for a preset (`"paper-3x3"`, `"paper-4x4"`):
/// `{tables, scales, rows: [{max_success_rate, success_episode_count, total_distance,
/// min_distance, distance_episode_count}], chosen_scale}`, from [`crate::study::paper`]; rows in the
/// order of `scales`, success as a fraction, distances in cell units.
#[wasm_bindgen]
pub fn paper_tables(preset: &str) -> Result<JsValue, JsValue> {
    to_js(&Preset::parse(preset).map_err(config_error)?.published())
}
