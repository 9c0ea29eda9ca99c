//! One SEA attached to one DOF of a multibody joint, and how it is identified and attached.

use crate::coupling::OtherForces;
use crate::SeaJoint;
use rapier3d::dynamics::{JointAxis, MultibodyJointHandle, RigidBodyHandle};
use rapier3d::math::Vector;

/// Identifies an attachment in its [`SeaDrive`](super::SeaDrive); ids are never reused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AttachmentId(pub(super) usize);

impl AttachmentId {
    /// Position of the attachment in [`SeaDrive::iter`](super::SeaDrive::iter).
    pub fn index(self) -> usize {
        self.0
    }
}

/// How [`SeaDrive::attach_with`](super::SeaDrive::attach_with) leaves rapier's own joint dynamics on the attached DOF.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AttachOptions {
    /// rapier's joint damping on the DOF, N·m·s/rad (rapier's default is 0.1; the SEA models
    /// its own losses, so the default here is 0).
    pub rapier_damping_nm_s_per_rad: f64,
    /// Keep a rapier joint motor on the axis (default: cleared).
    pub keep_rapier_motor: bool,
    /// Keep a rapier passive joint spring on the axis (default: cleared).
    pub keep_rapier_spring: bool,
}

impl Default for AttachOptions {
    fn default() -> Self {
        Self {
            rapier_damping_nm_s_per_rad: 0.0,
            keep_rapier_motor: false,
            keep_rapier_spring: false,
        }
    }
}

/// One SEA driving one angular DOF of a multibody joint.
#[derive(Debug, Clone)]
pub struct Attachment {
    pub(super) name: String,
    pub(super) handle: MultibodyJointHandle,
    pub(super) axis: JointAxis,
    pub(super) joint: SeaJoint,
    /// The other forces' velocity change, learnt from the last step.
    pub(super) other_forces: OtherForces,
    /// The torque this attachment put on (child, parent) at the last `apply`, to take back.
    pub(super) applied: Option<(RigidBodyHandle, RigidBodyHandle, Vector)>,
    pub(super) torque_nm: f64,
    pub(super) load_angle_rad: f64,
    pub(super) load_velocity_rad_s: f64,
    pub(super) rapier_angle_rad: f64,
    pub(super) rapier_velocity_rad_s: f64,
}

impl Attachment {
    /// The name given at attach time (used in errors).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The driven multibody joint.
    pub fn handle(&self) -> MultibodyJointHandle {
        self.handle
    }

    /// The driven axis of that joint.
    pub fn axis(&self) -> JointAxis {
        self.axis
    }

    /// The SEA.
    pub fn joint(&self) -> &SeaJoint {
        &self.joint
    }

    /// The SEA, to command or reset it.
    pub fn joint_mut(&mut self) -> &mut SeaJoint {
        &mut self.joint
    }

    /// Torque put on the link by the last [`SeaDrive::apply`](super::SeaDrive::apply) (the joint's mean torque over that
    /// step), N·m about the joint axis.
    pub fn torque_nm(&self) -> f64 {
        self.torque_nm
    }

    /// Load angle given to the joint at the last `apply`: `q − h·q̇/2`, rad.
    pub fn load_angle_rad(&self) -> f64 {
        self.load_angle_rad
    }

    /// Load velocity given to the joint at the last `apply` (the predicted mean over the step),
    /// rad/s.
    pub fn load_velocity_rad_s(&self) -> f64 {
        self.load_velocity_rad_s
    }

    /// The DOF's rapier angle read at the last `apply`, rad.
    pub fn rapier_angle_rad(&self) -> f64 {
        self.rapier_angle_rad
    }

    /// The DOF's rapier velocity read at the last `apply`, rad/s.
    pub fn rapier_velocity_rad_s(&self) -> f64 {
        self.rapier_velocity_rad_s
    }
}
