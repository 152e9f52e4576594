//! Reading a field's text and checking its value: decimal numbers only, cells, scale lists.
//! The CLI's flags and the page's link keys are read here alike.

use super::{field, Field};
use crate::error::ConfigError;
use crate::task::start::Start;

/// Most scale factors one sweep takes.
pub const MAX_SCALES: usize = 64;

impl Field {
    fn out_of_range(&self, got: impl Into<String>) -> ConfigError {
        ConfigError::OutOfRange {
            field: self.flag,
            allowed: self.allowed.into(),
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
            _ => Err(self.out_of_range(crate::fmt::quoted(t))),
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

    /// Reads where the arm starts: one cell, `stay`, or `none` / nothing for a free first move.
    pub fn parse_start(&self, text: &str) -> Result<Start, ConfigError> {
        match text.trim() {
            "" | "none" => Ok(Start::Free),
            "stay" => Ok(Start::Stay),
            t => self.parse_cell_number(t).map(Start::Cell),
        }
    }

    fn parse_cell_number(&self, text: &str) -> Result<usize, ConfigError> {
        let t = text.trim();
        match t.parse::<usize>() {
            Ok(cell) if !t.starts_with('+') => Ok(cell),
            _ => Err(ConfigError::malformed(
                self.flag,
                format!(
                    "{} is not a cell; allowed: {}",
                    crate::fmt::quoted(t),
                    self.allowed
                ),
            )),
        }
    }

    /// Reads a sweep's scale factors: 1 to [`MAX_SCALES`], each in `scale`'s
    /// range (the messages are [`crate::study::sweep::experiments`]'s, which checks them again).
    pub fn parse_scales(&self, text: &str) -> Result<Vec<f64>, ConfigError> {
        let parts: Vec<&str> = text.split(',').collect();
        let max = MAX_SCALES;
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
