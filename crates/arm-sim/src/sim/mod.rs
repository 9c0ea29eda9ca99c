//! Running a scenario: the rapier world of an arm driven by SEAs ([`world`]), the core that
//! steps it one frame at a time and follows the timeline ([`runner`]), and what watches the
//! frames ([`frame`]): the metrics ([`measure`]), the time series ([`series`]) and the MCAP log
//! ([`mcap_log`]); the limits are checked on the result ([`limits`], the [`result`]).
//!
//! To watch a run yourself, implement [`Observer`] and pass it to [`Runner::run_with`] beside
//! the others, or loop over [`Runner::advance`].

pub mod frame;
pub mod limits;
pub mod mcap_log;
pub mod measure;
pub mod result;
pub mod runner;
pub mod series;
pub mod world;

pub use frame::{Frame, Observer};
pub use mcap_log::LogRecorder;
pub use measure::Measurements;
pub use result::{RunResult, RunSeries, SurfaceResult};
pub use runner::{run, RunOptions, Runner};
pub use series::SeriesRecorder;
pub use world::{ArmWorld, PhaseTimes, Variant};

use std::path::PathBuf;

/// Why a run could not be set up or was stopped.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The scenario file.
    #[error(transparent)]
    Scenario(Box<crate::scenario::ScenarioError>),
    /// The arm model.
    #[error(transparent)]
    Model(Box<crate::model::ModelError>),
    /// A joint name in the scenario that the model does not have.
    #[error(
        "in scenario `{path}`: `{field}` names joint `{name}`, which the arm model does not have"
    )]
    UnknownJoint {
        /// The scenario file.
        path: PathBuf,
        /// The field.
        field: String,
        /// The name given.
        name: String,
    },
    /// An initial angle outside the joint's limits in the URDF.
    #[error(
        "in scenario `{path}`: `arm.initial_pose_rad.{joint}` = {value} rad is outside the \
         joint's limits in `{urdf}`: allowed [{lower}, {upper}] rad"
    )]
    PoseOutsideLimits {
        /// The scenario file.
        path: PathBuf,
        /// The joint.
        joint: String,
        /// The angle given, rad.
        value: f64,
        /// The URDF's lower limit, rad.
        lower: f64,
        /// The URDF's upper limit, rad.
        upper: f64,
        /// The URDF.
        urdf: PathBuf,
    },
    /// An actuator's parameters.
    #[error("actuator of joint `{joint}`: {source}")]
    Actuator {
        /// The joint.
        joint: String,
        /// What was wrong.
        source: sea_joint::ParamError,
    },
    /// The rapier adapter.
    #[error(transparent)]
    Drive(Box<sea_joint::rapier::RapierAdapterError>),
    /// The world's gravity or step length (a step given to [`ArmWorld::build`], such as a
    /// comparison or baseline step, can be out of range even when the scenario's is not).
    #[error("world: {source}")]
    World {
        /// What was wrong.
        source: crate::contact::ContactError,
    },
    /// A surface's material.
    #[error("surface `{surface}`: {source}")]
    Contact {
        /// The surface.
        surface: String,
        /// What was wrong.
        source: crate::contact::ContactError,
    },
    /// A command the timeline produced that the joint refused.
    #[error("command for joint `{joint}`: {source}")]
    Command {
        /// The joint.
        joint: String,
        /// What was wrong.
        source: sea_joint::StepError,
    },
    /// The run log.
    #[error(transparent)]
    Log(Box<crate::log::LogError>),
}

/// What the scenario says (its file, the arm model it names, its joints, actuators, surfaces,
/// gravity and steps) is the caller's input; the drive, a refused command and the log are
/// failures of the run.
impl crate::input_error::InputError for SimError {
    fn is_input_error(&self) -> bool {
        matches!(
            self,
            SimError::Scenario(_)
                | SimError::Model(_)
                | SimError::UnknownJoint { .. }
                | SimError::PoseOutsideLimits { .. }
                | SimError::Actuator { .. }
                | SimError::Contact { .. }
                | SimError::World { .. }
        )
    }
}

// Boxed so that a `Result<_, SimError>` stays small on the run loop's path.
impl From<crate::scenario::ScenarioError> for SimError {
    fn from(e: crate::scenario::ScenarioError) -> Self {
        SimError::Scenario(Box::new(e))
    }
}

impl From<crate::model::ModelError> for SimError {
    fn from(e: crate::model::ModelError) -> Self {
        SimError::Model(Box::new(e))
    }
}

impl From<sea_joint::rapier::RapierAdapterError> for SimError {
    fn from(e: sea_joint::rapier::RapierAdapterError) -> Self {
        SimError::Drive(Box::new(e))
    }
}

impl From<crate::log::LogError> for SimError {
    fn from(e: crate::log::LogError) -> Self {
        SimError::Log(Box::new(e))
    }
}
