//! Drives revolute DOFs of rapier3d **multibody** joints with [`SeaJoint`]s.
//!
//! [`SeaDrive`] holds one [`SeaJoint`] per attached DOF. Call [`SeaDrive::apply`] once per
//! physics step, right before `PhysicsPipeline::step`: it reads each DOF's angle and velocity
//! from its multibody, advances the joint by the step and puts the joint's mean torque on the
//! two links along the joint axis (`+τ·axis` on the child, `−τ·axis` on the parent), which
//! rapier's reduced-coordinate dynamics turn into a generalised force on exactly that DOF.
//!
//! ```
//! use sea_joint::rapier::{SeaDrive, SingleLinkRig};
//! use sea_joint::{williamson1995, Command, SeaJoint};
//!
//! let mut rig = SingleLinkRig::new(0.05, 1.0, 0.1)?; // link: 0.05 kg·m² about the joint, 1 kg
//! let mut drive = SeaDrive::new();
//! let sea = SeaJoint::new(williamson1995())?;
//! let id = drive.attach("elbow", &rig.world.bodies, &mut rig.world.multibody_joints,
//!     rig.joint, rig.axis, sea)?;
//! drive.joint_mut(id).expect("attached").set_command(Command::Torque { torque_nm: 0.5 })?;
//! for _ in 0..100 {
//!     rig.step(&mut drive)?; // drive.apply(...) then PhysicsPipeline::step
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # What rapier does that a drive has to undo or respect
//!
//! - **Default joint damping.** rapier gives every free angular DOF of a multibody joint a
//!   damping of 0.1 N·m·s/rad (`MultibodyJoint::default_damping`, rapier 0.36), applied
//!   implicitly. [`SeaDrive::attach`] sets it to zero (or to
//!   [`AttachOptions::rapier_damping_nm_s_per_rad`]), and also clears any rapier motor and
//!   passive joint spring on that axis, so the SEA is the only actuator and the only spring.
//!   Joint limits and friction are left as they are. Test: `rapier_traps`, a link without SEA
//!   torque keeps its velocity.
//! - **The root of a multibody is a free 6-DOF joint until the first step.** A multibody built
//!   from a fixed base is created with a free root and collapsed to a fixed one only when the
//!   pipeline first runs forward kinematics; until then every DOF index is shifted by 6. The
//!   drive never stores a DOF index: it re-reads each link's `assembly_id` every step, and
//!   [`SeaDrive::attach`] runs `Multibody::forward_kinematics` first so the DOF layout it sees is
//!   already the final one. [`SingleLinkRig`] builds a fixed base the same way. Test:
//!   `rapier_traps`, the base stays put under gravity and the layout does not move.
//! - **User torques persist.** rapier keeps a torque added with `add_torque` until it is reset.
//!   `apply` takes back the torque it added at the previous step and adds the new one, so other
//!   torques on the same bodies (contact forces, the user's) are left alone, added before or
//!   after `apply`.
//! - **Link velocities lag.** After a step, a link's `RigidBody::angvel` is the velocity at the
//!   start of the last sub-step; the multibody's generalised velocities are current. The drive
//!   reads the multibody.
//!
//! # Coupling
//!
//! rapier integrates multibodies with `N` sub-steps of symplectic Euler (`N` =
//! `IntegrationParameters::num_solver_iterations`, 4 by default) and holds a user torque over
//! all of them: the case [`crate::coupling`] is written for. Each step the drive assembles the
//! multibody's mass matrix from the body jacobians (`W` = the block of `M⁻¹` on the attached
//! DOFs), learns the velocity change due to everything else (gravity, contacts, rapier's own
//! damping, other drives' cross-coupling) from the previous step ([`OtherForces`]), and hands
//! the attached DOFs of each multibody to one [`Coupler`] step ([`Coupling::Implicit`], the
//! default). Measured over 10 s (`rapier_energy`, 0.05 kg·m² link, `dt` = 1 ms, losses off):
//! drift ≤ 5.1e-6 with the thesis spring and ≤ 4.0e-5 with a spring 200× stiffer (ω·dt ≈ 0.7),
//! backlash included; the naive coupling ([`Coupling::Explicit`]) loses 19 % in 2 s and 65 % in
//! 10 s (98 % with one sub-step). The alternatives do worse: more sub-steps only shrink the
//! naive loss as `1/N`, and rapier's implicit joint spring (`MultibodyJoint::set_spring`) and
//! soft joint motors are backward Euler, which removes a fraction `ω²h²` of the energy per
//! sub-step — 1.1 % for 9 kN·m/rad on 0.05 kg·m² at `h` = 0.25 ms.
//!
//! The sub-step count `N` is read from the `IntegrationParameters` given to `apply`, plus the
//! largest `additional_solver_iterations` among the multibody's links. If other bodies in the
//! same island ask for more, set it with [`SeaDrive::set_substeps`].
//!
//! rapier computes a body's mass properties at its first step, so before that the mass matrix
//! is zero; the drive then skips the prediction for that step
//! ([`SeaDrive::prediction_fallbacks`]). Call `RigidBody::recompute_mass_properties_from_colliders`
//! after building to avoid it, as [`SingleLinkRig`] does.

mod rig;

pub use crate::coupling::Coupling;
pub use rig::SingleLinkRig;

use crate::coupling::{
    cholesky, cholesky_solve, Coupler, CouplingError, DofInput, DofOutput, JointSlots, OtherForces,
    StepSpec,
};
use crate::{SeaJoint, StepError};
use rapier3d::dynamics::{
    IntegrationParameters, JointAxis, JointMotor, Multibody, MultibodyJointHandle,
    MultibodyJointSet, RigidBodyHandle, RigidBodySet,
};
use rapier3d::math::{Real, Vector};

/// Marks a kinematic DOF in the reduced index map.
const NONE: usize = usize::MAX;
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
    /// A rig dimension out of range (see [`SingleLinkRig::new`]).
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

/// Identifies an attachment in its [`SeaDrive`]; ids are never reused.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct AttachmentId(usize);

impl AttachmentId {
    /// Position of the attachment in [`SeaDrive::iter`].
    pub fn index(self) -> usize {
        self.0
    }
}

/// How [`SeaDrive::attach_with`] leaves rapier's own joint dynamics on the attached DOF.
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
    name: String,
    handle: MultibodyJointHandle,
    axis: JointAxis,
    joint: SeaJoint,
    /// The other forces' velocity change, learnt from the last step.
    other_forces: OtherForces,
    /// The torque this attachment put on (child, parent) at the last `apply`, to take back.
    applied: Option<(RigidBodyHandle, RigidBodyHandle, Vector)>,
    torque_nm: f64,
    load_angle_rad: f64,
    load_velocity_rad_s: f64,
    rapier_angle_rad: f64,
    rapier_velocity_rad_s: f64,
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

    /// Torque put on the link by the last [`SeaDrive::apply`] (the joint's mean torque over that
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

/// Per-attachment working values of one step.
#[derive(Debug, Clone, Copy)]
struct Work {
    attachment: usize,
    reduced: usize,
    child: RigidBodyHandle,
    parent: RigidBodyHandle,
    axis_world: Vector,
}

/// Buffers reused from step to step (they grow with the largest multibody and never shrink).
#[derive(Debug, Clone, Default)]
struct Scratch {
    done: Vec<bool>,
    group: Vec<usize>,
    work: Vec<Work>,
    dofs: Vec<DofInput>,
    out: Vec<DofOutput>,
    reduced: Vec<usize>,
    mass: Vec<f64>,
    column: Vec<f64>,
    w: Vec<f64>,
    coupler: Coupler,
}

/// The joints of one multibody's attachments, in the order of its `Work` rows, as the
/// coupled step sees them.
struct GroupSlots<'a> {
    attachments: &'a mut [Attachment],
    work: &'a [Work],
}

impl JointSlots for GroupSlots<'_> {
    fn count(&self) -> usize {
        self.work.len()
    }
    fn slot(&mut self, i: usize) -> &mut SeaJoint {
        &mut self.attachments[self.work[i].attachment].joint
    }
}

/// A set of SEA joints driving DOFs of rapier multibody joints. See the [module](self) docs.
#[derive(Debug, Clone, Default)]
pub struct SeaDrive {
    attachments: Vec<Attachment>,
    substeps: Option<usize>,
    coupling: Coupling,
    counters: Counters,
    scratch: Scratch,
}

/// The free angular DOFs of a joint from its locked-axes bits: how many, and the first as
/// `(spatial axis index, index among the joint's free DOFs)`.
fn free_angular(locked_bits: u8) -> (u32, Option<(usize, usize)>) {
    let is_free = |i: usize| locked_bits & (1 << i) == 0;
    let free_lin = (0..3).filter(|&i| is_free(i)).count();
    let count = (3..6).filter(|&i| is_free(i)).count() as u32;
    let first = (3..6).find(|&i| is_free(i)).map(|a| (a, free_lin));
    (count, first)
}

fn unit_axis(index: usize) -> Vector {
    match index {
        0 => Vector::X,
        1 => Vector::Y,
        _ => Vector::Z,
    }
}

/// Checks that every link body of `mb` exists and that non-root ones are dynamic, which
/// `Multibody::forward_kinematics` assumes (it panics otherwise).
fn check_link_bodies(
    mb: &Multibody,
    bodies: &RigidBodySet,
    name: &str,
) -> Result<(), RapierAdapterError> {
    for link in mb.links() {
        let body = link.rigid_body_handle();
        match bodies.get(body) {
            None => {
                return Err(RapierAdapterError::BadLinkBody {
                    name: name.to_string(),
                    body,
                    problem: "missing from the RigidBodySet",
                })
            }
            Some(rb) if !link.is_root() && !rb.is_dynamic() => {
                return Err(RapierAdapterError::BadLinkBody {
                    name: name.to_string(),
                    body,
                    problem: "not dynamic",
                })
            }
            Some(_) => {}
        }
    }
    Ok(())
}

impl SeaDrive {
    /// An empty drive.
    pub fn new() -> Self {
        Self::default()
    }

    /// Overrides the number of rapier sub-steps per step the coupling assumes (see the module
    /// docs); `None` reads it from the `IntegrationParameters` and the links.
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
        let locked = link.joint().data.locked_axes.bits();
        if axis_index < 3 || locked & (1 << axis_index) != 0 {
            return Err(RapierAdapterError::NotFreeAngular { name, handle, axis });
        }
        let (count, free) = free_angular(locked);
        let Some((_, local)) = free.filter(|_| count == 1) else {
            return Err(RapierAdapterError::NotRevolute {
                name,
                handle,
                count,
            });
        };
        if link.joint().kinematic {
            return Err(RapierAdapterError::Kinematic { name, handle });
        }
        let dof = link.assembly_id() + local;
        let angle = f64::from(link.joint().coords()[axis_index]);
        let velocity = f64::from(mb.joint_velocity(link)[local]);
        if let Some(d) = mb.damping_mut().get_mut(dof) {
            *d = damping as Real;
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
        s.out.reserve(n);
        Ok(id)
    }

    /// Forgets what the drive learned from the previous step (the velocity change due to other
    /// forces). Call it after setting a DOF's velocity by hand, which the drive would otherwise
    /// take for a force acting over the next step.
    pub fn forget_history(&mut self) {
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
    /// `PhysicsPipeline::step` (call it right before). Resets the user torques of the driven
    /// bodies first. Allocates nothing once its buffers have grown to the largest multibody.
    ///
    /// The velocity change due to forces other than the drives' is taken from the previous step;
    /// after changing a DOF's velocity by hand, call [`SeaDrive::forget_history`].
    ///
    /// On error the remaining attachments of that step are not advanced.
    pub fn apply(
        &mut self,
        params: &IntegrationParameters,
        bodies: &mut RigidBodySet,
        multibody_joints: &mut MultibodyJointSet,
    ) -> Result<(), RapierAdapterError> {
        let dt = f64::from(params.dt);
        if !(dt.is_finite() && dt > 0.0) {
            return Err(RapierAdapterError::BadStep { dt });
        }
        let Self {
            attachments,
            substeps,
            coupling,
            counters,
            scratch,
        } = self;
        // Check every attachment's multibody, and take back the torques of the last step.
        for att in attachments.iter_mut() {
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
                substeps: *substeps,
                num_solver_iterations: params.num_solver_iterations,
                coupling: *coupling,
            };
            drive_multibody(attachments, scratch, &settings, counters, mb, bodies)?;
        }
        Ok(())
    }
}

/// What one [`SeaDrive::apply`] needs to know about the step.
#[derive(Debug, Clone, Copy)]
struct StepSettings {
    dt: f64,
    substeps: Option<usize>,
    num_solver_iterations: usize,
    coupling: Coupling,
}

/// The drive's diagnostic counters (see [`SeaDrive::prediction_fallbacks`] and
/// [`SeaDrive::prediction_unconverged`]).
#[derive(Debug, Clone, Copy, Default)]
struct Counters {
    fallbacks: u64,
    unconverged: u64,
}

/// One step of the attachments in `scratch.group`, all on the multibody `mb`.
fn drive_multibody(
    attachments: &mut [Attachment],
    scratch: &mut Scratch,
    settings: &StepSettings,
    counters: &mut Counters,
    mb: &mut Multibody,
    bodies: &mut RigidBodySet,
) -> Result<(), RapierAdapterError> {
    let StepSettings {
        dt,
        substeps,
        num_solver_iterations,
        coupling,
    } = *settings;
    check_link_bodies(mb, bodies, &attachments[scratch.group[0]].name)?;
    // The pipeline does this at the start of its step too; here it settles the root and makes
    // the poses and body jacobians current.
    mb.forward_kinematics(bodies, true);

    let substeps = substeps.unwrap_or_else(|| {
        let extra = mb
            .links()
            .filter_map(|l| bodies.get(l.rigid_body_handle()))
            .map(|rb| rb.additional_solver_iterations())
            .max()
            .unwrap_or(0);
        num_solver_iterations.max(1) + extra
    });

    // Reduced (non-kinematic) DOF numbering, as rapier's solver sees it.
    let ndofs = mb.ndofs();
    scratch.reduced.clear();
    scratch.reduced.resize(ndofs, NONE);
    let mut nr = 0;
    for link in mb.links() {
        let kinematic = link.joint().kinematic;
        for k in 0..link.joint().ndofs() {
            if !kinematic {
                scratch.reduced[link.assembly_id() + k] = nr;
                nr += 1;
            }
        }
    }

    // Mass matrix M = Σ Jᵀ·diag(m, I_world)·J + armature, from the body jacobians.
    scratch.mass.clear();
    scratch.mass.resize(nr * nr, 0.0);
    for link in mb.links() {
        let Some(rb) = bodies.get(link.rigid_body_handle()) else {
            continue;
        };
        let props = &rb.mass_properties().local_mprops;
        let mass = f64::from(props.mass());
        let principal = props.principal_inertia();
        let frame = link.local_to_world().rotation * props.principal_inertia_local_frame;
        let axes = [frame * Vector::X, frame * Vector::Y, frame * Vector::Z];
        let mut inertia = [[0.0f64; 3]; 3];
        for (p, e) in axes.iter().enumerate() {
            let ip = f64::from(principal[p]);
            let e = [f64::from(e.x), f64::from(e.y), f64::from(e.z)];
            for r in 0..3 {
                for c in 0..3 {
                    inertia[r][c] += ip * e[r] * e[c];
                }
            }
        }
        let jac = mb.body_jacobian(link.link_id());
        if jac.ncols() != ndofs {
            continue;
        }
        for c1 in 0..ndofs {
            let r1 = scratch.reduced[c1];
            if r1 == NONE {
                continue;
            }
            let j1: [f64; 6] = std::array::from_fn(|k| f64::from(jac[(k, c1)]));
            if j1.iter().all(|&x| x == 0.0) {
                continue;
            }
            let mj1 = [
                mass * j1[0],
                mass * j1[1],
                mass * j1[2],
                inertia[0][0] * j1[3] + inertia[0][1] * j1[4] + inertia[0][2] * j1[5],
                inertia[1][0] * j1[3] + inertia[1][1] * j1[4] + inertia[1][2] * j1[5],
                inertia[2][0] * j1[3] + inertia[2][1] * j1[4] + inertia[2][2] * j1[5],
            ];
            for c2 in 0..ndofs {
                let r2 = scratch.reduced[c2];
                if r2 == NONE {
                    continue;
                }
                let mut s = 0.0;
                for (k, m) in mj1.iter().enumerate() {
                    s += m * f64::from(jac[(k, c2)]);
                }
                scratch.mass[r1 * nr + r2] += s;
            }
        }
    }
    for g in 0..ndofs {
        let r = scratch.reduced[g];
        if r != NONE {
            scratch.mass[r * nr + r] += mb.armature().get(g).map_or(0.0, |&a| f64::from(a));
        }
    }
    // Before a body's first step rapier has not computed its mass properties yet (they are
    // zero): the prediction is then skipped for this step.
    let mass_ok = cholesky(&mut scratch.mass, nr);
    if !mass_ok {
        counters.fallbacks += 1;
    }

    // The attached DOFs: state, and the velocity change from other forces.
    scratch.work.clear();
    scratch.dofs.clear();
    for &ai in &scratch.group {
        let att = &attachments[ai];
        let unknown = || RapierAdapterError::UnknownHandle {
            name: att.name.clone(),
            handle: att.handle,
        };
        let child = RigidBodyHandle(att.handle.0);
        let link = mb
            .links()
            .find(|l| l.rigid_body_handle() == child)
            .ok_or_else(unknown)?;
        let axis_index = att.axis as usize;
        let locked = link.joint().data.locked_axes.bits();
        let (count, free) = free_angular(locked);
        let local = match free {
            Some((a, local)) if count == 1 && a == axis_index => local,
            _ if count != 1 => {
                return Err(RapierAdapterError::NotRevolute {
                    name: att.name.clone(),
                    handle: att.handle,
                    count,
                })
            }
            _ => {
                return Err(RapierAdapterError::NotFreeAngular {
                    name: att.name.clone(),
                    handle: att.handle,
                    axis: att.axis,
                })
            }
        };
        let reduced = scratch.reduced[link.assembly_id() + local];
        if reduced == NONE {
            return Err(RapierAdapterError::Kinematic {
                name: att.name.clone(),
                handle: att.handle,
            });
        }
        let parent = link.parent_id().and_then(|p| mb.link(p)).ok_or_else(|| {
            RapierAdapterError::RootLink {
                name: att.name.clone(),
                handle: att.handle,
            }
        })?;
        let rotation = parent.local_to_world().rotation * link.joint().data.local_frame1.rotation;
        let angle = f64::from(link.joint().coords()[axis_index]);
        let velocity = f64::from(mb.joint_velocity(link)[local]);
        scratch.dofs.push(DofInput {
            angle_rad: angle,
            velocity_rad_s: velocity,
            other_dv_rad_s: att.other_forces.estimate(velocity, dt),
        });
        scratch.work.push(Work {
            attachment: ai,
            reduced,
            child,
            parent: parent.rigid_body_handle(),
            axis_world: rotation * unit_axis(axis_index - 3),
        });
    }

    // W = the attached block of M⁻¹.
    let na = scratch.work.len();
    scratch.w.clear();
    scratch.w.resize(na * na, 0.0);
    scratch.column.resize(nr, 0.0);
    for (b, wb) in scratch.work.iter().enumerate() {
        if !mass_ok {
            break;
        }
        scratch.column.fill(0.0);
        scratch.column[wb.reduced] = 1.0;
        cholesky_solve(&scratch.mass, nr, &mut scratch.column);
        for (a, wa) in scratch.work.iter().enumerate() {
            scratch.w[a * na + b] = scratch.column[wa.reduced];
        }
    }

    // A nearly singular mass matrix can factor and still overflow its inverse: no prediction.
    let w_finite = scratch.w.iter().all(|x| x.is_finite());
    if mass_ok && !w_finite {
        counters.fallbacks += 1;
    }
    let mass_ok = mass_ok && w_finite;

    // The coupled step (sea_joint::coupling): the prediction, then the joints along it.
    scratch.out.clear();
    scratch.out.resize(na, DofOutput::default());
    scratch.coupler.set_coupling(coupling);
    let spec = StepSpec { dt_s: dt, substeps };
    let mut slots = GroupSlots {
        attachments,
        work: &scratch.work,
    };
    let report = scratch
        .coupler
        .step(
            spec,
            &mut slots,
            &scratch.dofs,
            mass_ok.then_some(&scratch.w[..]),
            &mut scratch.out,
        )
        .map_err(|e| {
            let name = |dof: usize| attachments[scratch.work[dof].attachment].name.clone();
            match e {
                CouplingError::Step { dof, source } => RapierAdapterError::Step {
                    name: name(dof),
                    source,
                },
                other => RapierAdapterError::Coupling {
                    name: name(0),
                    source: other,
                },
            }
        })?;
    if report.unconverged() {
        counters.unconverged += 1;
    }
    for ((wk, dof), out) in scratch.work.iter().zip(&scratch.dofs).zip(&scratch.out) {
        let att = &mut attachments[wk.attachment];
        att.torque_nm = out.torque_nm;
        att.load_angle_rad = out.load_angle_rad;
        att.load_velocity_rad_s = out.load_velocity_rad_s;
        att.rapier_angle_rad = dof.angle_rad;
        att.rapier_velocity_rad_s = dof.velocity_rad_s;
        // Without a mass matrix the own share of the velocity change is unknown: forget the
        // step rather than count it as a force from elsewhere.
        att.other_forces
            .record(dof.velocity_rad_s, dt, mass_ok.then_some(out.own_dv_rad_s));
    }

    // Put the torques on the links, and remember them to take back next step.
    for (wk, out) in scratch.work.iter().zip(&scratch.out) {
        let torque = wk.axis_world * (out.torque_nm as Real);
        if let Some(rb) = bodies.get_mut(wk.child) {
            rb.add_torque(torque, true);
        }
        if let Some(rb) = bodies.get_mut(wk.parent) {
            rb.add_torque(-torque, true);
        }
        attachments[wk.attachment].applied = Some((wk.child, wk.parent, torque));
    }
    Ok(())
}
