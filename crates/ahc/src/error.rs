//! Library errors: typed, with the fields a user needs to fix the cause.

use thiserror::Error;

/// Every way the library can refuse input or fail to compute.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum Error {
    /// A parameter is outside its physically meaningful range.
    #[error("invalid value for `{key}`: {value} (allowed: {allowed})")]
    InvalidParameter {
        key: String,
        value: String,
        allowed: String,
    },
    /// A configuration key that no parameter has.
    #[error("unknown key `{key}`{}", suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownKey {
        key: String,
        suggestion: Option<String>,
    },
    /// A configuration value of the wrong TOML type.
    #[error("wrong type for `{key}`: expected {expected}, found {found} (allowed: {allowed})")]
    WrongType {
        key: String,
        expected: String,
        found: String,
        allowed: String,
    },
    /// A config or catalogue text is not valid TOML (`file` says which).
    #[error("{file} is not valid TOML: {message}")]
    Syntax { file: String, message: String },
    /// A valid TOML file whose content does not fit its schema (missing or extra fields).
    #[error("{file} does not fit its schema: {message}")]
    Schema { file: String, message: String },
    /// The integrator could not continue.
    #[error("solver failed at t = {t:.6} s: {reason}")]
    SolverFailed { t: f64, reason: String },
    /// The caller's watch asked the run to stop ([`crate::watch`]), at simulated time `t`.
    #[error("stopped at t = {t:.3} s at the caller's request")]
    Stopped { t: f64 },
}

/// Result with the library's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// Shorthand for an out-of-range parameter.
    pub fn invalid(
        key: impl Into<String>,
        value: impl ToString,
        allowed: impl Into<String>,
    ) -> Self {
        Error::InvalidParameter {
            key: key.into(),
            value: value.to_string(),
            allowed: allowed.into(),
        }
    }
}
