//! What counts as a successful episode (Tables III/IV, Fig. 6, Fig. 8's success side).
//!
//! The paper calls trying to clean an object cell a "failed state" (Section II), yet an episode
//! goes on after one. Two readings, both always computed ([`crate::run::metrics::Curves`] carries
//! `success_rate` and `clean_success_rate`); [`Success`] picks the one the tables and the
//! page's success chart use:
//!
//! * [`Success::Terminated`] (the default): the episode reached `S_T`, every free cell clean,
//!   before the step limit.
//! * [`Success::Clean`]: it reached `S_T` **and** never tried an object cell on the way.

use serde::{Deserialize, Serialize};

/// Which episodes count as successes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Success {
    /// Every free cell cleaned within the step limit.
    #[default]
    Terminated,
    /// Every free cell cleaned within the step limit, without ever trying an object cell.
    Clean,
}

impl Success {
    /// The names accepted on the command line and in the URL.
    pub const NAMES: &'static str = "terminated, clean";

    /// Every definition, in the order the names list them.
    pub const ALL: [Success; 2] = [Success::Terminated, Success::Clean];

    /// The definition's name (CLI, URL and JSON).
    pub fn name(self) -> &'static str {
        match self {
            Success::Terminated => "terminated",
            Success::Clean => "clean",
        }
    }

    /// Parses a name.
    pub fn parse(name: &str) -> Option<Self> {
        Success::ALL.into_iter().find(|s| s.name() == name)
    }

    /// A menu label.
    pub fn label(self) -> &'static str {
        match self {
            Success::Terminated => "Table cleaned",
            Success::Clean => "Table cleaned, no object touched",
        }
    }

    /// What a success is, in a phrase that completes "success: …" in captions and tables.
    pub fn words(self) -> &'static str {
        match self {
            Success::Terminated => "every free cell cleaned within the step limit",
            Success::Clean => {
                "every free cell cleaned within the step limit without touching an object"
            }
        }
    }

    /// The curve's name in reports (`success_rate` or `clean_success_rate`).
    pub fn curve(self) -> &'static str {
        match self {
            Success::Terminated => "success_rate",
            Success::Clean => "clean_success_rate",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_match_the_list() {
        for s in Success::ALL {
            assert_eq!(Success::parse(s.name()), Some(s));
            let json = serde_json::to_string(&s).unwrap();
            assert_eq!(json, format!("\"{}\"", s.name()));
        }
        let names: Vec<_> = Success::ALL.iter().map(|s| s.name()).collect();
        assert_eq!(names.join(", "), Success::NAMES);
    }
}
