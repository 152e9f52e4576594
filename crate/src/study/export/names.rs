//! The names exported files are saved under, saying what they hold: the command, the grid, the
//! update rule, `s` and the seed, e.g. `qsd-train-3x3-qsd-s0.10-seed1.csv`, so a second export
//! of other settings does not collide with the first and a folder of them reads as a lab book.
//! A sweep names its range of `s` (`qsd-sweep-3x3-qsd-s0.00-0.24-seed1-tables.csv`). Every
//! character is one of `a-z 0-9 . -`, safe in any file system.

use crate::config::Config;
use crate::error::ConfigError;
use crate::task::layout::Layout;

/// What a file holds: the result's JSON, its curves as CSV (of a run still training: partial
/// curves), or a sweep's Tables III–VI as CSV. Named as `qsd --format` names them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Export {
    /// `--format json`: the complete record.
    Json,
    /// `--format csv`: the curves ([`super::csv`]).
    Csv,
    /// The curves of a run still training ([`super::csv::partial`]).
    PartialCsv,
    /// `sweep --format tables-csv` ([`super::tables`]).
    TablesCsv,
}

/// What a train result can be exported as.
pub const TRAIN: [Export; 3] = [Export::Json, Export::Csv, Export::PartialCsv];

/// What a sweep can be exported as.
pub const SWEEP: [Export; 3] = [Export::Json, Export::Csv, Export::TablesCsv];

impl Export {
    /// The name: `json`, `csv`, `partial-csv`, `tables-csv`.
    pub fn name(self) -> &'static str {
        match self {
            Export::Json => "json",
            Export::Csv => "csv",
            Export::PartialCsv => "partial-csv",
            Export::TablesCsv => "tables-csv",
        }
    }

    /// The export `name` among `allowed` (the `format` field's error names them all).
    pub fn parse(name: &str, allowed: &[Export]) -> Result<Export, ConfigError> {
        allowed
            .iter()
            .copied()
            .find(|e| e.name() == name)
            .ok_or_else(|| {
                let names: Vec<&str> = allowed.iter().map(|e| e.name()).collect();
                ConfigError::range(
                    "format",
                    format!("one of {}", names.join(", ")),
                    crate::fmt::quoted(name),
                )
            })
    }

    /// How the name ends.
    fn suffix(self) -> &'static str {
        match self {
            Export::Json => ".json",
            Export::Csv => ".csv",
            Export::PartialCsv => "-partial.csv",
            Export::TablesCsv => "-tables.csv",
        }
    }
}

/// `s` in a name: two decimals (`0.10`, as the page and the tables show it) when they say it
/// exactly, else every digit it needs (`0.125`), so two different `s` never share a name.
fn scale(s: f64) -> String {
    let two = format!("{s:.2}");
    if two.parse::<f64>() == Ok(s) {
        two
    } else {
        s.to_string()
    }
}

/// The grid as `RxC` (`03X3` is `3x3`); a grid that does not parse is kept as its text, with
/// anything but letters and digits written as `-`.
fn grid(config: &Config) -> String {
    match Layout::parse_grid(&config.grid) {
        Ok((rows, cols)) => format!("{rows}x{cols}"),
        Err(_) => config
            .grid
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() {
                    c.to_ascii_lowercase()
                } else {
                    '-'
                }
            })
            .collect(),
    }
}

/// A train result's file: `qsd-train-3x3-qsd-s0.10-seed1.json` (`.csv`, `-partial.csv`).
pub fn train(config: &Config, export: Export) -> String {
    format!(
        "qsd-train-{}-{}-s{}-seed{}{}",
        grid(config),
        config.algorithm.name(),
        scale(config.scale),
        config.seed,
        export.suffix()
    )
}

/// A sweep's file, over the smallest to the largest of `scales`:
/// `qsd-sweep-3x3-qsd-s0.00-0.24-seed1.json` (`.csv`, `-tables.csv`); one scale factor:
/// `s0.10`.
pub fn sweep(config: &Config, scales: &[f64], export: Export) -> String {
    let lo = scales.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = scales.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let range = match (lo.is_finite(), lo == hi) {
        (false, _) => String::new(),
        (true, true) => format!("-s{}", scale(lo)),
        (true, false) => format!("-s{}-{}", scale(lo), scale(hi)),
    };
    format!(
        "qsd-sweep-{}-{}{range}-seed{}{}",
        grid(config),
        config.algorithm.name(),
        config.seed,
        export.suffix()
    )
}
