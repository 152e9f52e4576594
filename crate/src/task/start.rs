//! Where the arm is before an episode's first move. The paper leaves it open: Algorithm 2
//! measures each move from the previous cell, and the first move of an episode has none.
//!
//! * [`Start::Free`] (the default): the arm starts over whichever cell it chooses first, so the
//!   first move costs nothing.
//! * [`Start::Cell`]: the arm starts every episode over one cell (`--start 0`: over G1), so the
//!   first move costs its distance from there.
//! * [`Start::Stay`]: the arm stays where the previous episode ended; the first episode of a run
//!   starts free. A reading some implementations use.
//!
//! In JSON a start is `null`, a cell number, or `"stay"`; in the CLI and a link it is `none`, a
//! cell, or `stay`.

use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Where the arm is before an episode's first move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Start {
    /// The first move of every episode is free.
    #[default]
    Free,
    /// Every episode starts with the arm over this 0-based cell.
    Cell(usize),
    /// Each episode starts where the previous one ended (the first one free).
    Stay,
}

impl Start {
    /// The fixed start cell, if the arm starts every episode over one.
    pub fn cell(self) -> Option<usize> {
        match self {
            Start::Cell(c) => Some(c),
            Start::Free | Start::Stay => None,
        }
    }

    /// `true` when each episode starts where the previous one ended.
    pub fn stays(self) -> bool {
        self == Start::Stay
    }

    /// As the CLI and a link write it: `none`, the cell, or `stay`.
    pub fn text(self) -> String {
        match self {
            Start::Free => "none".into(),
            Start::Cell(c) => c.to_string(),
            Start::Stay => "stay".into(),
        }
    }
}

impl Serialize for Start {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Start::Free => s.serialize_none(),
            Start::Cell(c) => s.serialize_u64(*c as u64),
            Start::Stay => s.serialize_str("stay"),
        }
    }
}

struct StartVisitor;

impl Visitor<'_> for StartVisitor {
    type Value = Start;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("null, a 0-based cell, or \"stay\"")
    }

    fn visit_unit<E: de::Error>(self) -> Result<Start, E> {
        Ok(Start::Free)
    }

    fn visit_none<E: de::Error>(self) -> Result<Start, E> {
        Ok(Start::Free)
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Start, E> {
        usize::try_from(v)
            .map(Start::Cell)
            .map_err(|_| E::custom("start: cell out of range"))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Start, E> {
        u64::try_from(v)
            .map_err(|_| E::invalid_value(de::Unexpected::Signed(v), &self))
            .and_then(|v| self.visit_u64(v))
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Start, E> {
        // JavaScript numbers arrive as f64 through serde-wasm-bindgen.
        if v >= 0.0 && v.fract() == 0.0 && v < 9_007_199_254_740_992.0 {
            self.visit_u64(v as u64)
        } else {
            Err(E::invalid_value(de::Unexpected::Float(v), &self))
        }
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Start, E> {
        match v {
            "stay" => Ok(Start::Stay),
            _ => Err(E::invalid_value(de::Unexpected::Str(v), &self)),
        }
    }
}

impl<'de> Deserialize<'de> for Start {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Start, D::Error> {
        d.deserialize_any(StartVisitor)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_is_null_a_cell_or_stay() {
        for (start, json) in [
            (Start::Free, "null"),
            (Start::Cell(0), "0"),
            (Start::Cell(15), "15"),
            (Start::Stay, "\"stay\""),
        ] {
            assert_eq!(serde_json::to_string(&start).unwrap(), json);
            assert_eq!(serde_json::from_str::<Start>(json).unwrap(), start);
        }
        for bad in ["-1", "1.5", "\"go\"", "true"] {
            assert!(serde_json::from_str::<Start>(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn only_a_cell_start_has_a_cell() {
        assert_eq!(Start::Cell(3).cell(), Some(3));
        assert_eq!(Start::Stay.cell(), None);
        assert!(Start::Stay.stays() && !Start::Free.stays());
        assert_eq!(Start::Stay.text(), "stay");
        assert_eq!(Start::Free.text(), "none");
    }
}
