//! Which errors are the caller's input being wrong (a scenario, an actuator table, a sweep file,
//! a preset name, a parameter), as opposed to a failure of the run itself: the `arm-sim` tool
//! exits 2 for the first, 1 for the second.
//!
//! Each error type says so itself through [`InputError::is_input_error`], next to its variants;
//! [`is_input_error`] asks an error of unknown type, as found in a chain of causes. An error type
//! that can carry bad input implements the trait beside its definition and gets one line in
//! [`is_input_error`].

use std::error::Error;

/// An error that knows whether it was caused by its caller's input.
pub trait InputError {
    /// Whether this error is the caller's input being wrong (a file, a field, a name, a value),
    /// rather than something failing while the input was being used.
    fn is_input_error(&self) -> bool;
}

/// `sea_joint`'s errors all describe its caller's input: parameters out of range, an unknown
/// preset, an unreadable or malformed actuator file.
impl InputError for sea_joint::SeaError {
    fn is_input_error(&self) -> bool {
        true
    }
}

/// A parameter out of its range.
impl InputError for sea_joint::ParamError {
    fn is_input_error(&self) -> bool {
        true
    }
}

/// An unknown spring material or shape, or a request out of range or that no spring meets.
impl InputError for sea_joint::analysis::spring_design::SpringDesignError {
    fn is_input_error(&self) -> bool {
        true
    }
}

/// A number as error messages show it: as Rust prints it, or in exponent form when it is very
/// large or very small (`1e30`, not thirty-one digits).
pub fn number(v: f64) -> String {
    if v != 0.0 && v.is_finite() && !(1e-4..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        v.to_string()
    }
}

/// Whether `e`, of a type that implements [`InputError`] (any other type says no), is the
/// caller's input being wrong. It asks `e` alone, not its causes.
pub fn is_input_error(e: &(dyn Error + 'static)) -> bool {
    fn says<E: InputError + Error + 'static>(e: &(dyn Error + 'static)) -> Option<bool> {
        e.downcast_ref::<E>().map(E::is_input_error)
    }
    says::<sea_joint::SeaError>(e)
        .or_else(|| says::<sea_joint::ParamError>(e))
        .or_else(|| says::<sea_joint::analysis::spring_design::SpringDesignError>(e))
        .or_else(|| says::<crate::scenario::ScenarioError>(e))
        .or_else(|| says::<crate::model::ModelError>(e))
        .or_else(|| says::<crate::sweep::SweepError>(e))
        .or_else(|| says::<crate::rig::RigError>(e))
        .or_else(|| says::<crate::sim::SimError>(e))
        .or_else(|| says::<crate::output::OutputError>(e))
        .unwrap_or(false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::SweepError;

    #[test]
    fn each_type_answers_for_itself_and_other_types_say_no() {
        let shard = SweepError::Shard("3/2".into());
        let table = SweepError::Table {
            path: "t.csv".into(),
            message: "cannot write".into(),
        };
        assert!(is_input_error(&shard));
        assert!(!is_input_error(&table));
        let parse = crate::scenario::ScenarioError::Parse {
            path: "s.toml".into(),
            message: "expected `=`".into(),
        };
        assert!(is_input_error(&parse));
        assert!(!is_input_error(&std::io::Error::other("disk full")));
    }
}
