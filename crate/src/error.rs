//! Errors are values with a message a user can act on (one line, naming the field and what is allowed).

use std::fmt;

/// Why a configuration was refused. Every variant names the offending field, so the CLI, the page
/// and the JSON API can all point the user at the control to fix.
#[derive(Debug, Clone, PartialEq)]
pub enum ConfigError {
    /// A number outside its allowed range (or NaN / infinite).
    OutOfRange {
        /// The field, in the CLI's vocabulary (`alpha`, `max-steps`, ...).
        field: &'static str,
        /// The allowed range, written as a user would read it, e.g. `(0, 1]`.
        allowed: &'static str,
        /// The value given, formatted.
        got: String,
    },
    /// A value that does not parse or does not make sense (a bad grid, an unknown name, ...).
    Invalid {
        /// The field, in the CLI's vocabulary.
        field: &'static str,
        /// What is wrong and what is allowed.
        reason: String,
    },
}

impl ConfigError {
    /// An [`ConfigError::OutOfRange`] for a number.
    pub fn range(field: &'static str, allowed: &'static str, got: impl fmt::Display) -> Self {
        ConfigError::OutOfRange {
            field,
            allowed,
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

    /// The field this error is about (its CLI flag and URL key).
    pub fn field(&self) -> &'static str {
        match self {
            ConfigError::OutOfRange { field, .. } | ConfigError::Invalid { field, .. } => field,
        }
    }

    /// The value refused, when the error is about one number.
    pub fn got(&self) -> Option<&str> {
        match self {
            ConfigError::OutOfRange { got, .. } => Some(got),
            ConfigError::Invalid { .. } => None,
        }
    }
}

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ConfigError::OutOfRange {
                field,
                allowed,
                got,
            } => write!(f, "{field}: must be in {allowed}, got {got}"),
            ConfigError::Invalid { field, reason } => write!(f, "{field}: {reason}"),
        }
    }
}

impl std::error::Error for ConfigError {}
