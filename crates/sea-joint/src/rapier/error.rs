//! What can go wrong attaching or driving a joint.

use crate::coupling::CouplingError;
use crate::StepError;
use rapier3d::dynamics::{JointAxis, MultibodyJointHandle, RigidBodyHandle};

/// What can go wrong attaching or driving a joint. Every variant names the joint.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RapierAdapterError {
    /// The handle is not (or no longer) in the `MultibodyJointSet`.
    #[error("joint `{name}`: multibody joint handle {handle:?} is not in the MultibodyJointSet")]
    UnknownHandle {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
    },
    /// The handle is a multibody's root link, which has no parent to push against.
    #[error(
        "joint `{name}`: handle {handle:?} is the root of its multibody; only a joint between a \
         parent and a child link can be driven"
    )]
    RootLink {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
    },
    /// The axis is linear or locked.
    #[error("joint `{name}`: axis {axis:?} of handle {handle:?} is not a free angular DOF")]
    NotFreeAngular {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
        /// The axis given.
        axis: JointAxis,
    },
    /// The joint has more than one free angular DOF (a spherical joint), whose coordinates are
    /// not angles about a fixed axis.
    #[error(
        "joint `{name}`: handle {handle:?} has {count} free angular DOFs; only a joint with \
         exactly one (revolute, or revolute plus slides) can be driven"
    )]
    NotRevolute {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
        /// Its number of free angular DOFs.
        count: u32,
    },
    /// The joint is kinematic: rapier ignores forces on it.
    #[error("joint `{name}`: handle {handle:?} is a kinematic multibody joint")]
    Kinematic {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
    },
    /// Another attachment already drives this DOF.
    #[error("joint `{name}`: axis {axis:?} of handle {handle:?} is already driven by `{other}`")]
    AlreadyAttached {
        /// The attachment's name.
        name: String,
        /// The handle given.
        handle: MultibodyJointHandle,
        /// The axis given.
        axis: JointAxis,
        /// The attachment that drives it.
        other: String,
    },
    /// A body of the joint's multibody is missing, or a non-root link is not dynamic (rapier
    /// would panic on either).
    #[error("joint `{name}`: link body {body:?} of its multibody is {problem}")]
    BadLinkBody {
        /// The attachment's name.
        name: String,
        /// The offending body.
        body: RigidBodyHandle,
        /// "missing from the RigidBodySet" or "not dynamic".
        problem: &'static str,
    },
    /// The joint refused the step (a non-finite angle or velocity from rapier, or a bad `dt`).
    #[error("joint `{name}`: {source}")]
    Step {
        /// The attachment's name.
        name: String,
        /// Why.
        #[source]
        source: StepError,
    },
    /// The coupled step refused its input (a non-finite inverse mass).
    #[error("joint `{name}`: {source}")]
    Coupling {
        /// The first attachment of the multibody.
        name: String,
        /// Why.
        #[source]
        source: CouplingError,
    },
    /// `IntegrationParameters::dt` is not finite and positive.
    #[error("step length dt = {dt} s must be finite and > 0")]
    BadStep {
        /// The step length given, s.
        dt: f64,
    },
    /// An attach option out of range.
    #[error("joint `{name}`: option {option} = {value} is out of range ({expected})")]
    BadOption {
        /// The attachment's name.
        name: String,
        /// The option.
        option: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// A rig dimension out of range (see [`SingleLinkRig::new`](super::SingleLinkRig::new)).
    #[error("rig: {what} = {value} is out of range ({expected})")]
    BadRig {
        /// The dimension.
        what: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
}
