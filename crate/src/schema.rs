//! The configuration schema: one owner for every fact about a field. Each [`Field`] has its JSON
//! name, its CLI flag (which is also its URL key), its kind, allowed range, unit and one-line
//! help. The CLI builds its flags and `--help` from [`FIELDS`]; the page gets the same table
//! through the wasm binding and builds its controls, option lists, hints and URL handling from
//! it. Checking a value ([`Field::check`]) and reading a value from text ([`Field::parse`]) live
//! here too, so a number means the same thing on the command line, in JSON and in a link.
//! [`crate::resolve`] turns a preset plus the fields given into a [`crate::Config`].

use crate::distance::DistanceModel;
use crate::error::ConfigError;
use crate::presets::Preset;
use crate::rules::Algorithm;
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
    /// One 0-based cell, or `none`.
    Cell,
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
            Kind::Cell => "cell",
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
}

impl Choice {
    /// The names accepted, in menu order.
    pub fn names(self) -> Vec<&'static str> {
        match self {
            Choice::Preset => Preset::ALL.iter().map(|p| p.name()).collect(),
            Choice::Algorithm => Algorithm::ALL.iter().map(|a| a.name()).collect(),
            Choice::Distance => DistanceModel::ALL.iter().map(|d| d.name()).collect(),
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
        }
    }
}

/// A menu label for an update rule.
pub fn algorithm_label(a: Algorithm) -> &'static str {
    match a {
        Algorithm::Q => "Q-learning (Eq. 1)",
        Algorithm::Qsd => "Q-SD (Eq. 3)",
        Algorithm::Sarsa => "SARSA (with the Q-SD penalty)",
        Algorithm::ExpectedSarsa => "Expected SARSA (with the Q-SD penalty)",
        Algorithm::Shaped => "Shaped reward: r − s·d inside the target",
        Algorithm::Aware => "Position-aware Q-SD (the arm's cell in the state)",
    }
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
    /// The numeric range, for real and whole numbers.
    pub range: Option<Range>,
    /// `true` when the field is part of [`crate::Config`] (`scales` is a sweep's).
    pub config: bool,
}

/// Largest seed: 2^53 − 1, so a seed survives a round trip through JavaScript numbers and JSON.
pub const MAX_SEED: u64 = (1 << 53) - 1;

const fn real(range: Range) -> Option<Range> {
    Some(range)
}

const REWARD: Option<Range> = real(Range::closed(-1000.0, 1000.0));
const UNIT: Option<Range> = real(Range::closed(0.0, 1.0));

/// Every field, in the order the CLI's help and the page's settings list them.
pub const FIELDS: [Field; 20] = [
    Field {
        key: "preset",
        flag: "preset",
        kind: Kind::Choice(Choice::Preset),
        label: "Preset",
        help: "Starting configuration; every field not given takes its value",
        unit: "",
        allowed: "paper-3x3, paper-4x4",
        range: None,
        config: true,
    },
    Field {
        key: "grid",
        flag: "grid",
        kind: Kind::Grid,
        label: "Grid",
        help: "Grid as ROWSxCOLS; 3x3 and 4x4 bring the paper's objects unless --objects is given",
        unit: "",
        allowed: "ROWSxCOLS, each 1 to 8 (e.g. 3x3)",
        range: None,
        config: true,
    },
    Field {
        key: "objects",
        flag: "objects",
        kind: Kind::Cells,
        label: "Objects",
        help: "Comma-separated 0-based object cells (the paper's G5 is 4); none for no objects",
        unit: "",
        allowed: "cells of the grid, 0-based, comma-separated, or none",
        range: None,
        config: true,
    },
    Field {
        key: "algorithm",
        flag: "algorithm",
        kind: Kind::Choice(Choice::Algorithm),
        label: "Update rule",
        help: "Update rule: qsd (Eq. 3), q (Eq. 1), or a rival: sarsa, expected-sarsa, shaped (penalty inside the target), aware (arm cell in the state)",
        unit: "",
        allowed: Algorithm::NAMES,
        range: None,
        config: true,
    },
    Field {
        key: "distance",
        flag: "distance",
        kind: Kind::Choice(Choice::Distance),
        label: "Distance model",
        help: "dmetric of Eq. 3: euclidean (cells), paper-literal (Algorithm 2 as printed), or the UR10's motion: metres, joint (sum of |dq|) or time",
        unit: "",
        allowed: DistanceModel::NAMES,
        range: None,
        config: true,
    },
    Field {
        key: "start",
        flag: "start",
        kind: Kind::Cell,
        label: "Start cell",
        help: "Cell the arm starts each episode over (0-based); none: the first move is free",
        unit: "",
        allowed: "a cell of the grid, 0-based, or none",
        range: None,
        config: true,
    },
    Field {
        key: "alpha",
        flag: "alpha",
        kind: Kind::Real,
        label: "Learning rate α",
        help: "Learning rate alpha of Eq. 1 and Eq. 3",
        unit: "",
        allowed: "(0, 1]",
        range: real(Range::open_min(0.0, 1.0)),
        config: true,
    },
    Field {
        key: "gamma",
        flag: "gamma",
        kind: Kind::Real,
        label: "Discount γ",
        help: "Discount gamma of Eq. 1 and Eq. 3",
        unit: "",
        allowed: "[0, 1]",
        range: UNIT,
        config: true,
    },
    Field {
        key: "epsilon",
        flag: "epsilon",
        kind: Kind::Real,
        label: "Exploration ε",
        help: "Exploration epsilon of the epsilon-greedy policy",
        unit: "",
        allowed: "[0, 1]",
        range: UNIT,
        config: true,
    },
    Field {
        key: "epsilon_decay",
        flag: "epsilon-decay",
        kind: Kind::Real,
        label: "ε decay per episode",
        help: "Multiplicative epsilon decay per episode; 1 = none",
        unit: "",
        allowed: "(0, 1]",
        range: real(Range::open_min(0.0, 1.0)),
        config: true,
    },
    Field {
        key: "epsilon_min",
        flag: "epsilon-min",
        kind: Kind::Real,
        label: "Minimum ε",
        help: "Floor of the decayed epsilon",
        unit: "",
        allowed: "[0, epsilon]",
        range: UNIT,
        config: true,
    },
    Field {
        key: "max_steps",
        flag: "max-steps",
        kind: Kind::Integer,
        label: "Max steps",
        help: "Step limit of an episode (the episode is truncated there)",
        unit: "steps",
        allowed: "[1, 100000]",
        range: real(Range::closed(1.0, 100_000.0)),
        config: true,
    },
    Field {
        key: "episodes",
        flag: "episodes",
        kind: Kind::Integer,
        label: "Episodes",
        help: "Episodes per run",
        unit: "",
        allowed: "[1, 100000]",
        range: real(Range::closed(1.0, 100_000.0)),
        config: true,
    },
    Field {
        key: "runs",
        flag: "runs",
        kind: Kind::Integer,
        label: "Runs",
        help: "Independent runs averaged (the paper: 1000)",
        unit: "",
        allowed: "[1, 1000000]",
        range: real(Range::closed(1.0, 1_000_000.0)),
        config: true,
    },
    Field {
        key: "scale",
        flag: "scale",
        kind: Kind::Real,
        label: "Scale factor s",
        help: "Scale factor s of the distance penalty s x dmetric (Eq. 3); 0 is Q-learning",
        unit: "reward per distance unit",
        allowed: "[0, 1000]",
        range: real(Range::closed(0.0, 1000.0)),
        config: true,
    },
    Field {
        key: "seed",
        flag: "seed",
        kind: Kind::Integer,
        label: "Seed",
        help: "Experiment seed; run i draws from a generator seeded by (seed, i)",
        unit: "",
        allowed: "[0, 9007199254740991]",
        range: real(Range::closed(0.0, MAX_SEED as f64)),
        config: true,
    },
    Field {
        key: "reward_clean",
        flag: "reward-clean",
        kind: Kind::Real,
        label: "Reward: unclean cell",
        help: "Reward for cleaning an unclean cell (Eq. 2: +1)",
        unit: "reward",
        allowed: "[-1000, 1000]",
        range: REWARD,
        config: true,
    },
    Field {
        key: "reward_object",
        flag: "reward-object",
        kind: Kind::Real,
        label: "Reward: object cell",
        help: "Reward for trying to clean an object cell (Eq. 2: -1)",
        unit: "reward",
        allowed: "[-1000, 1000]",
        range: REWARD,
        config: true,
    },
    Field {
        key: "reward_repeat",
        flag: "reward-repeat",
        kind: Kind::Real,
        label: "Reward: already clean",
        help: "Reward for cleaning an already clean cell (Eq. 2: -0.01)",
        unit: "reward",
        allowed: "[-1000, 1000]",
        range: REWARD,
        config: true,
    },
    Field {
        key: "scales",
        flag: "scales",
        kind: Kind::Scales,
        label: "Scales",
        help: "Comma-separated scale factors of a sweep [default: the paper's for the preset]",
        unit: "",
        allowed: "1 to 64 numbers, each in [0, 1000]",
        range: real(Range::closed(0.0, 1000.0)),
        config: false,
    },
];

/// The field with this CLI flag / URL key, if any.
pub fn by_flag(flag: &str) -> Option<&'static Field> {
    FIELDS.iter().find(|f| f.flag == flag)
}

/// The field with this CLI flag; for names the core itself uses, so a miss is a bug.
pub(crate) fn field(flag: &str) -> &'static Field {
    by_flag(flag).unwrap_or_else(|| panic!("schema: no field {flag}"))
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

impl Field {
    fn out_of_range(&self, got: impl Into<String>) -> ConfigError {
        ConfigError::OutOfRange {
            field: self.flag,
            allowed: self.allowed,
            got: got.into(),
        }
    }

    /// Checks a number against the field's own range (cross-field rules, such as
    /// `epsilon-min ≤ epsilon`, are [`crate::Config::check`]'s).
    pub fn check(&self, v: f64) -> Result<f64, ConfigError> {
        match self.range {
            Some(r) if r.contains(v) => Ok(v),
            _ => Err(self.out_of_range(crate::fmt::show_number(v))),
        }
    }

    /// Reads a real number: decimal notation only (`0.1`, `-2`, `1e-3`), as Rust and JSON
    /// write numbers; `0x10`, `inf` and `NaN` are refused with the field's range.
    pub fn parse_real(&self, text: &str) -> Result<f64, ConfigError> {
        let t = text.trim();
        let decimal = !t.is_empty()
            && t.chars()
                .all(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'));
        match t.parse::<f64>() {
            Ok(v) if decimal => self.check(v),
            _ => Err(self.out_of_range(format!("{t:?}"))),
        }
    }

    /// Reads a whole number in the field's range (`1000`, `1e3`; not `1.5`).
    pub fn parse_integer(&self, text: &str) -> Result<u64, ConfigError> {
        let v = self.parse_real(text)?;
        if v.fract() != 0.0 {
            return Err(self.out_of_range(text.trim()));
        }
        Ok(v as u64)
    }

    /// Reads a list of cells (`4,7`), or `none` / nothing for none.
    pub fn parse_cells(&self, text: &str) -> Result<Vec<usize>, ConfigError> {
        let t = text.trim();
        if t.is_empty() || t == "none" {
            return Ok(Vec::new());
        }
        t.split(',')
            .map(|part| self.parse_cell_number(part))
            .collect()
    }

    /// Reads one cell, or `none` / nothing for none.
    pub fn parse_cell(&self, text: &str) -> Result<Option<usize>, ConfigError> {
        let t = text.trim();
        if t.is_empty() || t == "none" {
            return Ok(None);
        }
        self.parse_cell_number(t).map(Some)
    }

    fn parse_cell_number(&self, text: &str) -> Result<usize, ConfigError> {
        let t = text.trim();
        match t.parse::<usize>() {
            Ok(cell) if !t.starts_with('+') => Ok(cell),
            _ => Err(ConfigError::invalid(
                self.flag,
                format!("{t:?} is not a cell; allowed: {}", self.allowed),
            )),
        }
    }

    /// Reads a sweep's scale factors: 1 to [`crate::sweep::MAX_SCALES`], each in `scale`'s
    /// range (the messages are [`crate::sweep::experiments`]'s, which checks them again).
    pub fn parse_scales(&self, text: &str) -> Result<Vec<f64>, ConfigError> {
        let parts: Vec<&str> = text.split(',').collect();
        let max = crate::sweep::MAX_SCALES;
        if parts.len() > max || text.trim().is_empty() {
            let n = if text.trim().is_empty() {
                0
            } else {
                parts.len()
            };
            let reason = format!("give 1 to {max} scale factors, got {n}");
            return Err(ConfigError::invalid(self.flag, reason));
        }
        let each = |got: String| ConfigError::range(self.flag, "[0, 1000] (each)", got);
        parts
            .iter()
            .map(|p| {
                self.parse_real(p).map_err(|e| match e {
                    ConfigError::OutOfRange { got, .. } => each(got),
                    other => other,
                })
            })
            .collect()
    }
}

/// The sweep's scale factors from `--scales` / `scales=`: [`Field::parse_scales`] of `scales`.
pub fn parse_scales(text: &str) -> Result<Vec<f64>, ConfigError> {
    field("scales").parse_scales(text)
}

#[cfg(test)]
#[path = "schema_tests.rs"]
mod tests;
