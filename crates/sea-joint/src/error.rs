//! Errors of the `sea-joint` crate.
//!
//! Every error names what was wrong: the parameter's dotted path (`spring.yield_angle_rad`), the
//! offending value and the rule it broke, or the file that could not be read or parsed. Nothing in
//! this crate panics on bad input.

use std::path::PathBuf;

/// A parameter that failed validation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid parameter `{field}` = {value}: {reason}")]
pub struct ParamError {
    /// Dotted path of the field inside [`crate::ActuatorParams`], e.g. `motor.rotor_inertia_kg_m2`.
    pub field: String,
    /// The offending value, formatted.
    pub value: String,
    /// The rule the value broke.
    pub reason: String,
}

impl ParamError {
    /// Builds an error for `field` holding `value` that broke `reason`.
    pub fn new(
        field: impl Into<String>,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        Self {
            field: field.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }
}

/// Anything that can go wrong when building an actuator description from outside data.
#[derive(Debug, thiserror::Error)]
pub enum SeaError {
    /// A parameter is out of its physical range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A preset name that does not exist.
    #[error("unknown preset `{name}` (known presets: {known})")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// The names that exist, comma separated.
        known: String,
    },
    /// An actuator file could not be read.
    #[error("cannot read actuator file `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// An actuator file is not valid TOML for [`crate::ActuatorParams`].
    #[error("cannot parse actuator file `{path}`: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// The parser's message, which names the field and line.
        message: String,
    },
    /// Actuator TOML text (not from a file) that does not parse.
    #[error("cannot parse actuator TOML: {message}")]
    ParseText {
        /// The parser's message, which names the field and line.
        message: String,
    },
    /// A parameter in a file is out of range.
    #[error("in actuator file `{path}`: {source}")]
    InvalidFile {
        /// The file.
        path: PathBuf,
        /// What was wrong.
        source: ParamError,
    },
}

/// Checks used by every parameter block's `validate`.
pub(crate) mod check {
    use super::ParamError;

    /// `value` must be finite and strictly positive.
    pub fn positive(field: &str, value: f64) -> Result<(), ParamError> {
        if value.is_finite() && value > 0.0 {
            Ok(())
        } else {
            Err(ParamError::new(field, value, "must be finite and > 0"))
        }
    }

    /// `value` must be finite and not negative.
    pub fn non_negative(field: &str, value: f64) -> Result<(), ParamError> {
        if value.is_finite() && value >= 0.0 {
            Ok(())
        } else {
            Err(ParamError::new(field, value, "must be finite and >= 0"))
        }
    }

    /// `value` must be finite.
    pub fn finite(field: &str, value: f64) -> Result<(), ParamError> {
        if value.is_finite() {
            Ok(())
        } else {
            Err(ParamError::new(field, value, "must be finite"))
        }
    }

    /// `value` must lie in `[lo, hi]`; `why` says what the bounds keep out (in the message).
    pub fn in_range(
        field: &str,
        value: f64,
        lo: f64,
        hi: f64,
        why: &str,
    ) -> Result<(), ParamError> {
        if value.is_finite() && (lo..=hi).contains(&value) {
            Ok(())
        } else {
            Err(ParamError::new(
                field,
                value,
                format!("must lie in [{lo:e}, {hi:e}] ({why})"),
            ))
        }
    }

    /// `value` must lie in `(lo, hi]`.
    pub fn in_half_open(field: &str, value: f64, lo: f64, hi: f64) -> Result<(), ParamError> {
        if value.is_finite() && value > lo && value <= hi {
            Ok(())
        } else {
            Err(ParamError::new(
                field,
                value,
                format!("must lie in ({lo}, {hi}]"),
            ))
        }
    }
}
