//! The configuration schema: one owner for every fact about a field. Each [`Field`] has its JSON
//! name, its CLI flag (which is also its URL key), its kind, allowed range, unit and one-line
//! help. The CLI builds its flags and `--help` from [`FIELDS`]; the page gets the same table
//! through the wasm binding and builds its controls, option lists, hints and URL handling from
//! it. Checking a value ([`Field::check`]) and reading a value from text ([`Field::parse_real`]
//! and its siblings) live here too, so a number means the same thing on the command line, in
//! JSON and in a link.
//! [`crate::resolve()`] turns a preset plus the fields given into a [`crate::Config`].

use crate::config::presets::Preset;
use crate::error::ConfigError;
use crate::learn::rules::Algorithm;
use crate::task::distance::DistanceModel;
use crate::task::success::Success;
use serde::Serialize;

/// What kind of value a field holds, and so how its text is read. In JSON a kind is its name
/// (`"real"`, `"choice"`, …); a choice's options are listed apart, by field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A finite real number in a range.
    Real,
    /// A whole number in a range (counts and the seed).
    Integer,
    /// One of a list of names.
    Choice(Choice),
    /// `ROWSxCOLS`.
    Grid,
    /// A comma-separated list of 0-based cells, or `none`.
    Cells,
    /// Where the arm starts ([`crate::task::start::Start`]): one 0-based cell, `none` or `stay`.
    Start,
    /// A comma-separated list of scale factors (a sweep's, not part of [`crate::Config`]).
    Scales,
}

impl Kind {
    /// The kind's name, as JavaScript sees it.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Real => "real",
            Kind::Integer => "integer",
            Kind::Choice(_) => "choice",
            Kind::Grid => "grid",
            Kind::Cells => "cells",
            Kind::Start => "start",
            Kind::Scales => "scales",
        }
    }
}

impl Serialize for Kind {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// The enumerations a [`Kind::Choice`] field picks from; each lists its names in one place.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Choice {
    /// [`Preset`].
    Preset,
    /// [`Algorithm`].
    Algorithm,
    /// [`DistanceModel`].
    Distance,
    /// [`Success`].
    Success,
}

impl Choice {
    /// The names accepted, in menu order.
    pub fn names(self) -> Vec<&'static str> {
        match self {
            Choice::Preset => Preset::ALL.iter().map(|p| p.name()).collect(),
            Choice::Algorithm => Algorithm::ALL.iter().map(|a| a.name()).collect(),
            Choice::Distance => DistanceModel::ALL.iter().map(|d| d.name()).collect(),
            Choice::Success => Success::ALL.iter().map(|s| s.name()).collect(),
        }
    }

    /// `(name, label)` of every option, for menus.
    pub fn options(self) -> Vec<(&'static str, &'static str)> {
        match self {
            Choice::Preset => Preset::ALL.iter().map(|p| (p.name(), p.label())).collect(),
            Choice::Algorithm => Algorithm::ALL
                .iter()
                .map(|&a| (a.name(), algorithm_label(a)))
                .collect(),
            Choice::Distance => DistanceModel::ALL
                .iter()
                .map(|&d| (d.name(), distance_label(d)))
                .collect(),
            Choice::Success => Success::ALL.iter().map(|s| (s.name(), s.label())).collect(),
        }
    }
}

/// A menu label for an update rule (the rule's own, [`crate::learn::rules::Rule::LABEL`]).
pub fn algorithm_label(a: Algorithm) -> &'static str {
    a.words().label
}

/// A menu label for a distance model.
pub fn distance_label(d: DistanceModel) -> &'static str {
    match d {
        DistanceModel::Euclidean => "Euclidean",
        DistanceModel::PaperLiteral => "Paper, literal",
        DistanceModel::Metres => "Metres (table)",
        DistanceModel::Joint => "Joint angles",
        DistanceModel::Time => "Move time",
    }
}

/// What one unit of `dmetric` is under a distance model, in words (its symbol is
/// [`DistanceModel::unit`]).
pub fn unit_words(d: DistanceModel) -> &'static str {
    match d {
        DistanceModel::Euclidean => "cells moved",
        DistanceModel::PaperLiteral => "units of the paper's Algorithm 2",
        DistanceModel::Metres => "metres moved",
        DistanceModel::Joint => "radians of joint motion",
        DistanceModel::Time => "seconds of arm motion",
    }
}

/// A numeric range: `[min, max]`, or `(min, max]` when `min_open`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    /// The smallest value (excluded when `min_open`).
    pub min: f64,
    /// `true` when `min` itself is not allowed.
    pub min_open: bool,
    /// The largest value allowed.
    pub max: f64,
}

impl Range {
    const fn closed(min: f64, max: f64) -> Range {
        Range {
            min,
            min_open: false,
            max,
        }
    }

    const fn open_min(min: f64, max: f64) -> Range {
        Range {
            min,
            min_open: true,
            max,
        }
    }

    /// `true` when `v` is finite and inside the range.
    pub fn contains(&self, v: f64) -> bool {
        let low = if self.min_open {
            v > self.min
        } else {
            v >= self.min
        };
        v.is_finite() && low && v <= self.max
    }
}

/// One configuration field, as every front door names and checks it.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Field {
    /// The JSON name (`max_steps`), as in [`crate::Config`].
    pub key: &'static str,
    /// The CLI flag without `--` and the URL key (`max-steps`); errors name the field by it.
    pub flag: &'static str,
    /// What the value is.
    pub kind: Kind,
    /// A short name for a form control.
    pub label: &'static str,
    /// One line of help (the CLI's `--help`, the page's hint).
    pub help: &'static str,
    /// The unit of the value, or `""`.
    pub unit: &'static str,
    /// What is allowed, as error messages say it (`(0, 1]`).
    pub allowed: &'static str,
    /// The numeric range, for real and whole numbers, and of each side of a grid.
    pub range: Option<Range>,
    /// `true` when the field is part of [`crate::Config`] (`scales` is a sweep's).
    pub config: bool,
}

/// The field with this CLI flag / URL key, if any.
pub fn by_flag(flag: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.flag == flag)
}

/// The field with this CLI flag; for names the core itself uses, so a miss is a bug.
pub(crate) fn field(flag: &str) -> &'static Field {
    by_flag(flag).unwrap_or_else(|| panic!("schema: no field {flag}"))
}

// An error's `allowed` text is the schema's, so it is read here: `error` is a leaf that knows no
// schema.
impl ConfigError {
    /// What the field allows: the error's own range or names, else the schema's words for the
    /// field (`None` for a field outside the schema).
    pub fn allowed(&self) -> Option<&str> {
        match self {
            ConfigError::OutOfRange { allowed, .. } | ConfigError::UnknownName { allowed, .. } => {
                Some(allowed)
            }
            _ => by_flag(self.field()).map(|f| f.allowed),
        }
    }
}

/// One line of `--help` for a field: its help, unit and what it allows.
pub fn field_help(flag: &str) -> String {
    let f = field(flag);
    let unit = if f.unit.is_empty() {
        String::new()
    } else {
        format!("; unit: {}", f.unit)
    };
    format!("{} [allowed: {}{unit}]", f.help, f.allowed)
}

mod fields;
mod parse;

pub use fields::{FIELDS, MAX_SEED};
pub use parse::{parse_scales, MAX_SCALES};

#[cfg(test)]
mod tests;
