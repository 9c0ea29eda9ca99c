//! Rust errors as Python exceptions.

use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::PyErr;

pyo3::create_exception!(
    sea_joint,
    SeaError,
    PyValueError,
    "A value the actuator model refused (bad parameters, TOML, command, step, state or array). A subclass of ValueError; the message is the Rust error's."
);

/// Any Rust error of the model as a [`SeaError`] with its message.
pub(crate) fn sea_err(e: impl std::fmt::Display) -> PyErr {
    SeaError::new_err(e.to_string())
}

/// A [`SeaError`] with a message made here.
pub(crate) fn value_err(msg: impl Into<String>) -> PyErr {
    SeaError::new_err(msg.into())
}

/// An index out of range.
pub(crate) fn index_err(msg: impl Into<String>) -> PyErr {
    PyIndexError::new_err(msg.into())
}
