//! Errors are values with a message a user can act on (one line, naming the field and what is
//! allowed). Each kind of failure is its own variant, built with what it needs to say; the CLI
//! prints its message, and the page receives its parts ([`Typed`]: `{kind, field, allowed, got,
//! reason, message}`) and finds its control and its words from them, never from the message.

use serde::Serialize;
use std::borrow::Cow;
use std::fmt;

/// Why a configuration (or a value given beside one: a run, a state, a file) was refused. Every
/// variant names the offending field, so the CLI, the page and the JSON API can all point the
/// user at the control to fix.
#[derive(Debug, Clone, PartialEq)]
pub enum ConfigError {
    /// A number outside its allowed range (or NaN, infinite, or not a number at all).
    OutOfRange {
        /// The field, in the CLI's vocabulary (`alpha`, `max-steps`, ...).
        field: &'static str,
        /// The allowed values as a user reads them: an interval (`(0, 1]`, read "in (0, 1]")
        /// or a description (`a run 0 to 9 of the 10 runs`).
        allowed: Cow<'static, str>,
        /// The value given, formatted.
        got: String,
    },
    /// Text that is not a value of the field's kind: not `ROWSxCOLS`, not a cell, not JSON.
    Malformed {
        /// The field, in the CLI's vocabulary.
        field: &'static str,
        /// What is wrong and what was expected.
        reason: String,
    },
    /// A name that is none of the field's names (a preset, a rule, a distance model, a format).
    UnknownName {
        /// The field.
        field: &'static str,
        /// The name given, quoted.
        got: String,
        /// The names allowed, comma-separated.
        allowed: Cow<'static, str>,
    },
    /// A key (a link key or a flag) that no field has; the field is `key`.
    UnknownKey {
        /// The key given, quoted.
        got: String,
    },
    /// A field, or an item of a list, given more than once.
    Repeated {
        /// The field.
        field: &'static str,
        /// The value given again, quoted.
        got: String,
        /// `true` when the last value is used (a link, flags); `false` when the list is refused.
        last_wins: bool,
    },
    /// Work or data larger than a limit: a Q-table, the memory of a training, a file.
    TooLarge {
        /// The field whose value makes it large (`grid`, `runs`, `scales`, `q-file`, ...).
        field: &'static str,
        /// The bytes it would take.
        bytes: u64,
        /// The most bytes allowed.
        limit: u64,
        /// The sentence: both sizes in words and what to give instead.
        reason: String,
    },
    /// Values each fine alone that contradict each other or the table (an object off the grid,
    /// no free cell, a cell the UR10 cannot reach, an option that needs another).
    Invalid {
        /// The field, in the CLI's vocabulary.
        field: &'static str,
        /// What is wrong and what is allowed.
        reason: String,
    },
}

impl ConfigError {
    /// An [`ConfigError::OutOfRange`] for a number.
    pub fn range(
        field: &'static str,
        allowed: impl Into<Cow<'static, str>>,
        got: impl fmt::Display,
    ) -> Self {
        ConfigError::OutOfRange {
            field,
            allowed: allowed.into(),
            got: got.to_string(),
        }
    }

    /// An [`ConfigError::Invalid`] with a free-form reason.
    pub fn invalid(field: &'static str, reason: impl Into<String>) -> Self {
        ConfigError::Invalid {
            field,
            reason: reason.into(),
        }
    }

    /// A [`ConfigError::Malformed`] text.
    pub fn malformed(field: &'static str, reason: impl Into<String>) -> Self {
        ConfigError::Malformed {
            field,
            reason: reason.into(),
        }
    }

    /// An [`ConfigError::UnknownName`]; `got` as the message shows it (quoted by the caller).
    pub fn unknown_name(
        field: &'static str,
        got: String,
        allowed: impl Into<Cow<'static, str>>,
    ) -> Self {
        ConfigError::UnknownName {
            field,
            got,
            allowed: allowed.into(),
        }
    }

    /// The kind's name as JSON and the page see it (`out-of-range`, `unknown-key`, ...).
    pub fn kind(&self) -> &'static str {
        match self {
            ConfigError::OutOfRange { .. } => "out-of-range",
            ConfigError::Malformed { .. } => "malformed",
            ConfigError::UnknownName { .. } => "unknown-name",
            ConfigError::UnknownKey { .. } => "unknown-key",
            ConfigError::Repeated { .. } => "repeated",
            ConfigError::TooLarge { .. } => "too-large",
            ConfigError::Invalid { .. } => "invalid",
        }
    }

    /// The field this error is about (its CLI flag and URL key; `key` for an unknown key).
    pub fn field(&self) -> &'static str {
        match self {
            ConfigError::UnknownKey { .. } => "key",
            ConfigError::OutOfRange { field, .. }
            | ConfigError::Malformed { field, .. }
            | ConfigError::UnknownName { field, .. }
            | ConfigError::Repeated { field, .. }
            | ConfigError::TooLarge { field, .. }
            | ConfigError::Invalid { field, .. } => field,
        }
    }

    /// The value refused, when the error is about one value.
    pub fn got(&self) -> Option<&str> {
        match self {
            ConfigError::OutOfRange { got, .. }
            | ConfigError::UnknownName { got, .. }
            | ConfigError::UnknownKey { got }
            | ConfigError::Repeated { got, .. } => Some(got),
            _ => None,
        }
    }

    /// The message without its field: what the page shows after the field's name or value.
    pub fn reason(&self) -> String {
        match self {
            ConfigError::OutOfRange { allowed, got, .. } => {
                let interval = allowed.starts_with(['(', '[']);
                let word = if interval { "in " } else { "" };
                format!("must be {word}{allowed}, got {got}")
            }
            ConfigError::UnknownName { got, allowed, .. } => {
                format!("unknown {got}; allowed: {allowed}")
            }
            ConfigError::UnknownKey { got } => format!("{got} is not recognised; ignored"),
            ConfigError::Repeated {
                got,
                last_wins: true,
                ..
            } => format!("given more than once; the last value, {got}, is used"),
            ConfigError::Repeated { got, .. } => {
                format!("{got} given twice; give each at most once")
            }
            ConfigError::Malformed { reason, .. }
            | ConfigError::TooLarge { reason, .. }
            | ConfigError::Invalid { reason, .. } => reason.clone(),
        }
    }

    /// The error's parts, as JavaScript and JSON see them.
    pub fn typed(&self) -> Typed<'_> {
        let (bytes, limit) = match self {
            ConfigError::TooLarge { bytes, limit, .. } => (Some(*bytes), Some(*limit)),
            _ => (None, None),
        };
        Typed {
            kind: self.kind(),
            field: self.field(),
            allowed: self.allowed(),
            got: self.got(),
            bytes,
            limit,
            reason: self.reason(),
            message: self.to_string(),
        }
    }
}

/// A [`ConfigError`] taken apart: `{kind, field, allowed, got, bytes, limit, reason, message}`
/// (`bytes` and `limit` for `too-large` only; `null` where a part does not apply).
#[derive(Debug, Serialize)]
pub struct Typed<'a> {
    /// [`ConfigError::kind`].
    pub kind: &'static str,
    /// [`ConfigError::field`].
    pub field: &'static str,
    /// [`ConfigError::allowed`].
    pub allowed: Option<&'a str>,
    /// [`ConfigError::got`].
    pub got: Option<&'a str>,
    /// The bytes needed, for `too-large`.
    pub bytes: Option<u64>,
    /// The limit in bytes, for `too-large`.
    pub limit: Option<u64>,
    /// [`ConfigError::reason`].
    pub reason: String,
    /// The one-line message, `field: reason`.
    pub message: String,
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field(), self.reason())
    }
}

impl std::error::Error for ConfigError {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::presets::Preset;

    /// One real refusal of each kind, from the code that makes it, taken apart as the page
    /// receives it: the kind, the field, what is allowed, the value and the reason, and a
    /// message that is `field: reason` on one line.
    #[test]
    fn every_kind_is_made_somewhere_and_taken_apart_whole() {
        let problems = |pairs: &[(&str, &str)]| crate::resolve(pairs.iter().copied()).problems;
        let mut aware = Preset::Paper3x3.config();
        aware.algorithm = crate::learn::rules::Algorithm::Aware;
        aware.grid = "4x5".into();
        aware.objects = vec![0, 1, 2, 3, 4];
        // (the error, its kind, field, allowed and got)
        type Case = (
            ConfigError,
            &'static str,
            &'static str,
            Option<&'static str>,
            Option<&'static str>,
        );
        let cases: Vec<Case> = vec![
            (
                problems(&[("alpha", "2")]).remove(0),
                "out-of-range",
                "alpha",
                Some("(0, 1]"),
                Some("2"),
            ),
            (
                problems(&[("grid", "three")]).remove(0),
                "malformed",
                "grid",
                Some("ROWSxCOLS, each 1 to 8 (e.g. 3x3)"),
                None,
            ),
            (
                problems(&[("algorithm", "greedy")]).remove(0),
                "unknown-name",
                "algorithm",
                Some(crate::learn::rules::Algorithm::NAMES),
                Some("\"greedy\""),
            ),
            (
                problems(&[("bogus", "1")]).remove(0),
                "unknown-key",
                "key",
                None,
                Some("\"bogus\""),
            ),
            (
                problems(&[("seed", "1"), ("seed", "2")]).remove(0),
                "repeated",
                "seed",
                Some("[0, 9007199254740991]"),
                Some("\"2\""),
            ),
            (
                crate::task::layout::Layout::new(5, 5, &[]).unwrap_err(),
                "too-large",
                "grid",
                Some("ROWSxCOLS, each 1 to 8 (e.g. 3x3)"),
                None,
            ),
            (
                aware.check().unwrap_err(),
                "too-large",
                "algorithm",
                Some(crate::learn::rules::Algorithm::NAMES),
                None,
            ),
            (
                crate::task::layout::Layout::new(3, 3, &[9]).unwrap_err(),
                "invalid",
                "objects",
                Some("cells of the grid, 0-based, comma-separated, or none"),
                None,
            ),
        ];
        for (e, kind, field, allowed, got) in cases {
            let t = e.typed();
            assert_eq!((t.kind, t.field), (kind, field), "{e}");
            assert_eq!((t.allowed, t.got), (allowed, got), "{e}");
            assert_eq!(t.message, format!("{field}: {}", t.reason));
            assert!(!t.message.contains('\n'), "{e}");
            let sized = matches!(e, ConfigError::TooLarge { bytes, limit, .. } if bytes > limit);
            assert_eq!(t.bytes.is_some(), kind == "too-large", "{e}");
            assert_eq!(sized, kind == "too-large", "{e}");
        }
    }

    /// An interval reads "must be in [a, b]"; a described range reads as it is written.
    #[test]
    fn a_range_reads_as_an_interval_or_as_its_words() {
        let interval = ConfigError::range("alpha", "(0, 1]", 2);
        assert_eq!(interval.to_string(), "alpha: must be in (0, 1], got 2");
        let words = ConfigError::range("run", "a run 0 to 9 of the 10 runs", 12);
        assert_eq!(
            words.to_string(),
            "run: must be a run 0 to 9 of the 10 runs, got 12"
        );
        let json = serde_json::to_value(words.typed()).unwrap();
        let keys: Vec<&str> = json
            .as_object()
            .unwrap()
            .keys()
            .map(|k| k.as_str())
            .collect();
        let mut want = vec![
            "kind", "field", "allowed", "got", "bytes", "limit", "reason", "message",
        ];
        want.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, want);
    }
}
