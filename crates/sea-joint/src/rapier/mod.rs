//! Drives revolute DOFs of rapier3d **multibody** joints with [`SeaJoint`]s.
//!
#![doc = include_str!("../../../../docs/rapier-adapter.md")]

mod attachment;
mod error;
mod links;
mod mass;
mod rig;
mod step;
mod substeps;

pub use crate::coupling::Coupling;
pub use attachment::{AttachOptions, Attachment, AttachmentId};
pub use error::RapierAdapterError;
pub use mass::MultibodyInverseMass;
pub use rig::SingleLinkRig;
pub use substeps::solver_substeps;

use crate::coupling::OtherForces;
use crate::SeaJoint;
use links::{check_link_bodies, revolute_dof};
use rapier3d::dynamics::{
    IntegrationParameters, JointAxis, JointMotor, MultibodyJointHandle, MultibodyJointSet,
    RigidBodyHandle, RigidBodySet,
};
use step::{drive_multibody, Counters, Scratch, StepSettings};

/// A set of SEA joints driving DOFs of rapier multibody joints. See the [module](self) docs.
#[derive(Debug, Clone, Default)]
pub struct SeaDrive {
    attachments: Vec<Attachment>,
    substeps: Option<usize>,
    coupling: Coupling,
    counters: Counters,
    scratch: Scratch,
    /// Whether the multibodies' poses and body jacobians are those rapier's last step left
    /// (its last sub-step ends with a forward kinematics): then the drive need not run its own.
    /// Cleared by [`SeaDrive::attach`] and [`SeaDrive::forget_history`], set by a step.
    kinematics_current: bool,
}

impl SeaDrive {
    /// An empty drive.
    pub fn new() -> Self {
        Self::default()
    }

    /// Overrides the number of rapier sub-steps per step the coupling assumes (see the module
    /// docs); `None` takes [`solver_substeps`] of the `IntegrationParameters` and the bodies.
    pub fn set_substeps(&mut self, substeps: Option<usize>) {
        self.substeps = substeps.map(|n| n.max(1));
    }

    /// Chooses the coupling (default [`Coupling::Implicit`]).
    pub fn set_coupling(&mut self, coupling: Coupling) {
        self.coupling = coupling;
    }

    /// The coupling in use.
    pub fn coupling(&self) -> Coupling {
        self.coupling
    }

    /// How many multibody steps skipped the velocity prediction because the mass matrix was
    /// not positive definite — normally only before a body's first step, when rapier has not
    /// computed its mass properties yet (call `RigidBody::recompute_mass_properties_from_colliders`
    /// after building to avoid even that).
    pub fn prediction_fallbacks(&self) -> u64 {
        self.counters.fallbacks
    }

    /// How many multibody steps ended the velocity prediction's Newton iteration without
    /// converging (a relative residual above 1e-9 left by a band crossing or stiction event the
    /// secants did not resolve). Every step that stops short of convergence uses the iterate
    /// with the smallest residual. Expected to stay 0 (it does in every shipped scenario): a
    /// count that grows means the model and the engine disagree.
    pub fn prediction_unconverged(&self) -> u64 {
        self.counters.unconverged
    }

    /// How many multibody steps predicted with a joint limit acting on an attached DOF (rapier's
    /// limit constraint of a DOF past its limit, pushing it back: [`crate::coupling::DofStop`]).
    pub fn prediction_stopped(&self) -> u64 {
        self.counters.stopped
    }

    /// The sub-step override, if any.
    pub fn substeps(&self) -> Option<usize> {
        self.substeps
    }

    /// Attaches `joint` to the angular DOF `axis` of the multibody joint `handle` with the
    /// default [`AttachOptions`] (rapier damping, motor and spring on that DOF cleared).
    ///
    /// The joint is [reset](SeaJoint::reset) to the DOF's present angle and velocity, keeping
    /// its deflection and motor velocity; its ledger, clock and controller start afresh.
    pub fn attach(
        &mut self,
        name: impl Into<String>,
        bodies: &RigidBodySet,
        multibody_joints: &mut MultibodyJointSet,
        handle: MultibodyJointHandle,
        axis: JointAxis,
        joint: SeaJoint,
    ) -> Result<AttachmentId, RapierAdapterError> {
        self.attach_with(
            name,
            bodies,
            multibody_joints,
            handle,
            axis,
            joint,
            AttachOptions::default(),
        )
    }

    /// [`SeaDrive::attach`] with explicit options.
    #[allow(clippy::too_many_arguments)]
    pub fn attach_with(
        &mut self,
        name: impl Into<String>,
        bodies: &RigidBodySet,
        multibody_joints: &mut MultibodyJointSet,
        handle: MultibodyJointHandle,
        axis: JointAxis,
        mut joint: SeaJoint,
        options: AttachOptions,
    ) -> Result<AttachmentId, RapierAdapterError> {
        let name = name.into();
        let damping = options.rapier_damping_nm_s_per_rad;
        if !(damping.is_finite() && damping >= 0.0) {
            return Err(RapierAdapterError::BadOption {
                name,
                option: "rapier_damping_nm_s_per_rad",
                value: damping,
                expected: "finite and >= 0",
            });
        }
        if let Some(other) = self
            .attachments
            .iter()
            .find(|a| a.handle == handle && a.axis == axis)
        {
            return Err(RapierAdapterError::AlreadyAttached {
                name,
                handle,
                axis,
                other: other.name.clone(),
            });
        }
        let unknown = |name: String| RapierAdapterError::UnknownHandle { name, handle };
        let Some(link_id) = multibody_joints.rigid_body_link(RigidBodyHandle(handle.0)) else {
            return Err(unknown(name));
        };
        let (mb_index, link_index) = (link_id.multibody, link_id.id);
        let Some(mb) = multibody_joints.get_multibody_mut(mb_index) else {
            return Err(unknown(name));
        };
        if link_index == 0 {
            return Err(RapierAdapterError::RootLink { name, handle });
        }
        check_link_bodies(mb, bodies, &name)?;
        // Settle the root (a fixed base is a free joint until the first forward kinematics), so
        // the layout read below is the one every later step sees.
        mb.forward_kinematics(bodies, true);
        let Some(link) = mb.link(link_index) else {
            return Err(unknown(name));
        };
        let axis_index = axis as usize;
        let local = revolute_dof(link, axis, &name, handle)?;
        if link.joint().kinematic {
            return Err(RapierAdapterError::Kinematic { name, handle });
        }
        let dof = link.assembly_id() + local;
        let angle = link.joint().coords()[axis_index];
        let velocity = mb.joint_velocity(link)[local];
        if let Some(d) = mb.damping_mut().get_mut(dof) {
            *d = damping;
        }
        if let Some(link) = mb.link_mut(link_index) {
            if !options.keep_rapier_motor {
                let bit = rapier3d::dynamics::JointAxesMask::from_bits_truncate(1 << axis_index);
                link.joint.data.motor_axes.remove(bit);
                link.joint.data.motors[axis_index] = JointMotor::default();
            }
            if !options.keep_rapier_spring {
                link.joint.set_spring(axis_index, 0.0, 0.0);
            }
        }
        let deflection = joint.deflection_rad();
        let motor_velocity = joint.motor_velocity_rad_s();
        joint
            .reset(angle, velocity, deflection, motor_velocity)
            .map_err(|source| RapierAdapterError::Step {
                name: name.clone(),
                source,
            })?;
        let id = AttachmentId(self.attachments.len());
        self.kinematics_current = false;
        self.attachments.push(Attachment {
            name,
            handle,
            axis,
            joint,
            other_forces: OtherForces::new(),
            applied: None,
            torque_nm: 0.0,
            load_angle_rad: angle,
            load_velocity_rad_s: velocity,
            rapier_angle_rad: angle,
            rapier_velocity_rad_s: velocity,
        });
        let n = self.attachments.len();
        let s = &mut self.scratch;
        s.done.reserve(n);
        s.group.reserve(n);
        s.work.reserve(n);
        s.dofs.reserve(n);
        s.stops.reserve(n);
        s.out.reserve(n);
        Ok(id)
    }

    /// Forgets what the drive learned from the previous step (the velocity change due to other
    /// forces). Call it after setting a DOF's velocity by hand, which the drive would otherwise
    /// take for a force acting over the next step, and after setting coordinates or a root pose
    /// by hand: the next step then runs the multibodies' forward kinematics before reading
    /// their poses and mass matrices (otherwise it takes them as rapier's last step left them).
    pub fn forget_history(&mut self) {
        self.kinematics_current = false;
        for a in &mut self.attachments {
            a.other_forces.forget();
            a.joint.forget_coupling_history();
        }
    }

    /// Number of attachments.
    pub fn len(&self) -> usize {
        self.attachments.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.attachments.is_empty()
    }

    /// An attachment.
    pub fn attachment(&self, id: AttachmentId) -> Option<&Attachment> {
        self.attachments.get(id.0)
    }

    /// An attachment, mutably.
    pub fn attachment_mut(&mut self, id: AttachmentId) -> Option<&mut Attachment> {
        self.attachments.get_mut(id.0)
    }

    /// The SEA of an attachment.
    pub fn joint(&self, id: AttachmentId) -> Option<&SeaJoint> {
        self.attachments.get(id.0).map(|a| &a.joint)
    }

    /// The SEA of an attachment, to command or reset it.
    pub fn joint_mut(&mut self, id: AttachmentId) -> Option<&mut SeaJoint> {
        self.attachments.get_mut(id.0).map(Attachment::joint_mut)
    }

    /// The attachment with this name, if any.
    pub fn find(&self, name: &str) -> Option<AttachmentId> {
        self.attachments
            .iter()
            .position(|a| a.name == name)
            .map(AttachmentId)
    }

    /// All attachments in attach order.
    pub fn iter(&self) -> impl Iterator<Item = (AttachmentId, &Attachment)> {
        self.attachments
            .iter()
            .enumerate()
            .map(|(i, a)| (AttachmentId(i), a))
    }

    /// Advances every SEA by `params.dt` and sets the torques rapier will apply over the coming
    /// `PhysicsPipeline::step` (call it right before). It first takes back the torques it put
    /// on the driven bodies at the last step, and only those: other torques on the same bodies
    /// (contacts, the user's) are left alone. Allocates nothing once its buffers have grown to
    /// the largest multibody.
    ///
    /// The velocity change due to forces other than the drives' is taken from the previous step;
    /// after changing a DOF's velocity by hand, call [`SeaDrive::forget_history`].
    ///
    /// On error the remaining attachments of that step are not advanced. An attachment whose
    /// joint or multibody is gone is found before anything changes: the bodies then keep the
    /// torques of the last step.
    pub fn apply(
        &mut self,
        params: &IntegrationParameters,
        bodies: &mut RigidBodySet,
        multibody_joints: &mut MultibodyJointSet,
    ) -> Result<(), RapierAdapterError> {
        let dt = params.dt;
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RapierAdapterError::BadStep { dt });
        }
        let Self {
            attachments,
            substeps,
            coupling,
            counters,
            scratch,
            kinematics_current,
        } = self;
        // Check every attachment's multibody first, so that a refused step leaves every torque
        // of the last step in place; then take those torques back.
        for att in attachments.iter() {
            let Some(link_id) = multibody_joints.rigid_body_link(RigidBodyHandle(att.handle.0))
            else {
                return Err(RapierAdapterError::UnknownHandle {
                    name: att.name.clone(),
                    handle: att.handle,
                });
            };
            let (mb_index, link_index) = (link_id.multibody, link_id.id);
            let mb = multibody_joints.get_multibody(mb_index).ok_or_else(|| {
                RapierAdapterError::UnknownHandle {
                    name: att.name.clone(),
                    handle: att.handle,
                }
            })?;
            let Some(_parent) = mb
                .link(link_index)
                .and_then(|l| l.parent_id())
                .and_then(|p| mb.link(p))
            else {
                return Err(RapierAdapterError::RootLink {
                    name: att.name.clone(),
                    handle: att.handle,
                });
            };
        }
        for att in attachments.iter_mut() {
            // Take back last step's torque rather than resetting the bodies' torques: other
            // code (contact forces, the user) may have torques on the same links.
            if let Some((child, parent, torque)) = att.applied.take() {
                if let Some(rb) = bodies.get_mut(child) {
                    rb.add_torque(-torque, false);
                }
                if let Some(rb) = bodies.get_mut(parent) {
                    rb.add_torque(torque, false);
                }
            }
        }
        // One count for every multibody of the step (see `substeps`).
        let step_substeps =
            substeps.unwrap_or_else(|| solver_substeps(params, bodies.iter().map(|(_, rb)| rb)));
        scratch.done.clear();
        scratch.done.resize(attachments.len(), false);
        for first in 0..attachments.len() {
            if scratch.done[first] {
                continue;
            }
            let mb_of = |i: usize| {
                multibody_joints
                    .rigid_body_link(RigidBodyHandle(attachments[i].handle.0))
                    .map(|l| l.multibody)
            };
            let mb_index = mb_of(first);
            scratch.group.clear();
            for i in first..attachments.len() {
                if !scratch.done[i] && mb_of(i) == mb_index {
                    scratch.done[i] = true;
                    scratch.group.push(i);
                }
            }
            let Some(mb) = mb_index.and_then(|i| multibody_joints.get_multibody_mut(i)) else {
                return Err(RapierAdapterError::UnknownHandle {
                    name: attachments[first].name.clone(),
                    handle: attachments[first].handle,
                });
            };
            let settings = StepSettings {
                dt,
                substeps: step_substeps,
                coupling: *coupling,
                forward_kinematics: !*kinematics_current,
            };
            drive_multibody(attachments, scratch, &settings, counters, mb, bodies)?;
        }
        *kinematics_current = true;
        Ok(())
    }
}
