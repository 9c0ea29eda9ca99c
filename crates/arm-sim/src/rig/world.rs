//! The rig in rapier: `models/sea_rig.urdf`'s one joint driven by a [`SeaJoint`] through the same
//! [`SeaDrive`] adapter as the arm, with the shaft's far end clamped, free, moved by a stiff
//! position motor, or pressed against a plate (thesis 5.8).

use crate::contact::{ContactError, ContactWorld, Material, MaterialKind};
use crate::model::{ArmModel, ModelError};
use rapier3d::dynamics::{
    JointAxis, MassProperties, MotorModel, MultibodyJointHandle, RigidBodyBuilder, RigidBodyHandle,
};
use rapier3d::geometry::{ColliderBuilder, ColliderHandle};
use rapier3d::math::{Pose, Vector};
use sea_joint::rapier::{AttachOptions, AttachmentId, RapierAdapterError, SeaDrive};
use sea_joint::{ActuatorParams, Command, SeaJoint, StepError};

/// The rig's position motor (the thesis's RH-14 harmonic-drive servo), as rapier's implicit
/// joint motor on the output DOF: stiffness, N·m/rad. Chosen stiff against everything the SEA
/// can do: its 4 N·m rating moves it by 0.8 mrad, against test motions of 5 mrad and up; the
/// experiments measure the motion actually achieved, as the thesis did (6.7). With
/// [`POSITION_MOTOR_INERTIA_KG_M2`] on the shaft it closes at √(5000/0.0206) = 490 rad/s.
pub const POSITION_MOTOR_STIFFNESS_NM_PER_RAD: f64 = 5000.0;
/// The position motor's damping, N·m·s/rad: ζ = 5/(2·√(5000·0.0206)) = 0.25 on the shaft with
/// the rotor's inertia (rapier's implicit motor is stable at any gain; this damping only keeps
/// the servo's own ringing out of the measurements).
pub const POSITION_MOTOR_DAMPING_NM_S_PER_RAD: f64 = 5.0;
/// The position motor's rotor inertia as the output shaft feels it, kg·m², added to the output
/// link when the fixture is [`Fixture::Driven`]. The thesis gives no figure for the RH-14-6002
/// and its harmonic drive; 0.02 kg·m² is assumed, of the order of a small servo motor's rotor
/// reflected through a 100:1 harmonic drive. It matters numerically as well: on the bare lever
/// (6.0e-4 kg·m²) the stiff motor and the SEA trade large velocity corrections every step, and
/// at the sweeps' 0.5 ms step that read as an extra 0.05 N·m·s/rad of damping in the measured
/// closed-loop impedance (it vanishes at 0.1 ms); with the rotor's inertia the measured
/// impedance is within 6 % of the linear model's at 10 rad/s under the linear assumptions.
pub const POSITION_MOTOR_INERTIA_KG_M2: f64 = 0.02;
/// Gap between the pad and the plate at angle 0, m: the plate's face is tangent to the pad.
const PLATE_GAP_M: f64 = 0.0;
/// The pad's centre on the output link (x), and its radius, m: as in `models/sea_rig.urdf`.
const PAD_CENTRE_M: f64 = 0.11;
/// The pad's radius, m.
const PAD_RADIUS_M: f64 = 0.01;

/// What holds the output shaft's far end.
#[derive(Debug, Clone, PartialEq)]
pub enum Fixture {
    /// A rigid clamp at angle 0 (the joint's limits set to `[0, 0]`).
    Clamped,
    /// Nothing: the output link turns freely.
    Free,
    /// The position motor, following [`RigWorld::set_position_target`].
    Driven,
    /// A fixed plate of this material beside the pad, touched at angle 0 and pressed by positive
    /// torque: rapier's rigid contact for a rigid material, the compliant contact otherwise.
    Surface(Material),
}

/// What went wrong building or stepping the rig.
#[derive(Debug, thiserror::Error)]
pub enum RigError {
    /// The rig's model (URDF or actuator table).
    #[error(transparent)]
    Model(Box<ModelError>),
    /// The model is not a one-joint rig.
    #[error("rig model `{path}`: {problem}")]
    NotARig {
        /// The URDF.
        path: std::path::PathBuf,
        /// What is wrong.
        problem: String,
    },
    /// The actuator's parameters.
    #[error("rig actuator: {0}")]
    Actuator(#[from] sea_joint::ParamError),
    /// The rapier adapter.
    #[error(transparent)]
    Drive(Box<RapierAdapterError>),
    /// The surface.
    #[error("rig surface: {0}")]
    Contact(#[from] ContactError),
    /// A command the joint refused.
    #[error("rig command: {0}")]
    Command(#[from] StepError),
    /// A plot.
    #[error(transparent)]
    Plot(#[from] crate::plot::PlotError),
    /// A fit.
    #[error("{what}: {source}")]
    Fit {
        /// Which sweep.
        what: String,
        /// Why it failed.
        source: super::fit::FitError,
    },
    /// The simulation blew up (a non-finite state).
    #[error("the rig diverged at t = {time_s} s: {what} = {value}")]
    Diverged {
        /// Simulated time, s.
        time_s: f64,
        /// The quantity.
        what: &'static str,
        /// Its value.
        value: f64,
    },
}

/// The rig's model and actuator are the caller's input; the adapter, the surface, a command, a
/// plot, a fit or a diverged run are failures of the experiment.
impl crate::input_error::InputError for RigError {
    fn is_input_error(&self) -> bool {
        matches!(
            self,
            RigError::Model(_) | RigError::NotARig { .. } | RigError::Actuator(_)
        )
    }
}

impl From<RapierAdapterError> for RigError {
    fn from(e: RapierAdapterError) -> Self {
        RigError::Drive(Box::new(e))
    }
}

impl From<ModelError> for RigError {
    fn from(e: ModelError) -> Self {
        RigError::Model(Box::new(e))
    }
}

/// One step's record of the rig.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RigSample {
    /// Time at the end of the step, s.
    pub time_s: f64,
    /// Torque the actuator puts on the output (its spring torque, the true value), N·m.
    pub torque_nm: f64,
    /// The desired output torque at the controller's last tick, N·m.
    pub desired_torque_nm: f64,
    /// The motor torque at the joint the controller asked for at its last tick, N·m.
    pub motor_torque_command_nm: f64,
    /// Output angle, rad (the joint's own load angle).
    pub angle_rad: f64,
    /// Output velocity, rad/s.
    pub velocity_rad_s: f64,
    /// Normal force between pad and plate, N (0 without a surface).
    pub contact_force_n: f64,
}

/// The rig world: rapier's sets, the SEA on the output joint, and the fixture.
pub struct RigWorld {
    /// Rapier and the compliant contacts.
    pub world: ContactWorld,
    /// The adapter holding the SEA.
    pub drive: SeaDrive,
    /// The SEA's attachment.
    pub id: AttachmentId,
    /// The output joint.
    pub joint: MultibodyJointHandle,
    /// The output link.
    pub link: RigidBodyHandle,
    /// The plate, if any.
    pub plate: Option<ColliderHandle>,
    fixture: Fixture,
    target: (f64, f64),
}

impl std::fmt::Debug for RigWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RigWorld")
            .field("fixture", &self.fixture)
            .field("time_s", &self.world.time_s())
            .finish_non_exhaustive()
    }
}

impl RigWorld {
    /// Builds the rig from `model` (a URDF with exactly one revolute joint) with `actuator` on
    /// its joint (the model's own actuator when `None`), `fixture` on the output, step `dt_s`.
    pub fn new(
        model: &ArmModel,
        actuator: Option<&ActuatorParams>,
        fixture: Fixture,
        dt_s: f64,
    ) -> Result<Self, RigError> {
        let [spec] = model.joints.as_slice() else {
            return Err(RigError::NotARig {
                path: model.urdf_path.clone(),
                problem: format!(
                    "has {} revolute joints; a rig has exactly one",
                    model.joints.len()
                ),
            });
        };
        let params = actuator.unwrap_or(&spec.actuator).clone();
        let sea = SeaJoint::new(params)?;
        let mut world = ContactWorld::new([0.0, 0.0, -9.81], dt_s)?;
        let handles = model.insert(
            &mut world.bodies,
            &mut world.colliders,
            &mut world.multibody_joints,
            Pose::IDENTITY,
        )?;
        let not_rig = |problem: &str| RigError::NotARig {
            path: model.urdf_path.clone(),
            problem: problem.to_string(),
        };
        let joint = handles
            .joint(&spec.name)
            .ok_or_else(|| not_rig("its joint was not inserted"))?;
        let link = handles
            .link(&spec.child_link)
            .ok_or_else(|| not_rig("its output link was not inserted"))?;
        let mut drive = SeaDrive::new();
        if fixture == Fixture::Driven {
            // The position motor's rotor, reflected through its gear, turns with the shaft.
            if let Some(rb) = world.bodies.get_mut(link) {
                let i = POSITION_MOTOR_INERTIA_KG_M2;
                rb.set_additional_mass_properties(
                    MassProperties::new(Vector::ZERO, 0.0, Vector::new(i, i, i)),
                    true,
                );
                rb.recompute_mass_properties_from_colliders(&world.colliders);
            }
        }
        let options = AttachOptions {
            keep_rapier_motor: true,
            ..AttachOptions::default()
        };
        let id = drive.attach_with(
            spec.name.clone(),
            &world.bodies,
            &mut world.multibody_joints,
            joint,
            JointAxis::AngX,
            sea,
            options,
        )?;
        let mut plate = None;
        {
            let Some((mb, link_id)) = world.multibody_joints.get_mut(joint) else {
                return Err(not_rig("its joint is not in the multibody set"));
            };
            let Some(l) = mb.link_mut(link_id) else {
                return Err(not_rig("its joint has no link"));
            };
            let data = &mut l.joint.data;
            match &fixture {
                Fixture::Clamped => {
                    data.set_limits(JointAxis::AngX, [0.0, 0.0]);
                }
                Fixture::Driven => {
                    data.set_motor_model(JointAxis::AngX, MotorModel::ForceBased);
                    data.set_motor(
                        JointAxis::AngX,
                        0.0,
                        0.0,
                        POSITION_MOTOR_STIFFNESS_NM_PER_RAD,
                        POSITION_MOTOR_DAMPING_NM_S_PER_RAD,
                    );
                }
                Fixture::Free | Fixture::Surface(_) => {}
            }
        }
        if let Fixture::Surface(material) = &fixture {
            material.validate(&material.name)?;
            // The plate's face at y = pad radius + gap, centred on the pad, 6 cm square.
            let half = Vector::new(0.03, 0.005, 0.03);
            let centre = Vector::new(PAD_CENTRE_M, (PAD_RADIUS_M + PLATE_GAP_M) + half.y, 0.0);
            let body = world
                .bodies
                .insert(RigidBodyBuilder::fixed().translation(centre).build());
            let mut collider = ColliderBuilder::cuboid(half.x, half.y, half.z).build();
            material.apply_to_collider(&mut collider);
            let handle = world
                .colliders
                .insert_with_parent(collider, body, &mut world.bodies);
            if material.kind == MaterialKind::Compliant {
                world
                    .contacts
                    .install(&mut world.colliders, handle, material.clone())?;
                world.contacts.use_forces_for([link]);
            }
            plate = Some(handle);
        }
        Ok(Self {
            world,
            drive,
            id,
            joint,
            link,
            plate,
            fixture,
            target: (0.0, 0.0),
        })
    }

    /// The fixture.
    pub fn fixture(&self) -> &Fixture {
        &self.fixture
    }

    /// The SEA.
    pub fn sea(&self) -> &SeaJoint {
        self.drive
            .joint(self.id)
            .expect("the rig's attachment exists for its whole life")
    }

    /// Sets the SEA's command.
    pub fn set_command(&mut self, command: Command) -> Result<(), RigError> {
        if let Some(j) = self.drive.joint_mut(self.id) {
            j.set_command(command)?;
        }
        Ok(())
    }

    /// Sets the position motor's target angle (rad) and velocity (rad/s); ignored unless the
    /// fixture is [`Fixture::Driven`].
    pub fn set_position_target(&mut self, angle_rad: f64, velocity_rad_s: f64) {
        self.target = (angle_rad, velocity_rad_s);
    }

    /// One step: the SEA, the position motor's new target, rapier. Returns the step's record.
    pub fn step(&mut self) -> Result<RigSample, RigError> {
        if self.fixture == Fixture::Driven {
            if let Some((mb, link_id)) = self.world.multibody_joints.get_mut(self.joint) {
                if let Some(l) = mb.link_mut(link_id) {
                    l.joint.data.set_motor(
                        JointAxis::AngX,
                        self.target.0,
                        self.target.1,
                        POSITION_MOTOR_STIFFNESS_NM_PER_RAD,
                        POSITION_MOTOR_DAMPING_NM_S_PER_RAD,
                    );
                }
            }
        }
        let drive = &mut self.drive;
        let compliant: f64 = self
            .world
            .step_with(|params, bodies, multibody_joints| {
                drive.apply(params, bodies, multibody_joints)
            })?
            .iter()
            .map(|s| s.normal_force_n)
            .sum();
        let contact_force_n = match (&self.fixture, self.plate) {
            (Fixture::Surface(m), Some(plate)) if m.kind == MaterialKind::Rigid => {
                self.world.rigid_contact_force(plate)?.normal_force_n
            }
            _ => compliant,
        };
        let att = self
            .drive
            .attachment(self.id)
            .expect("the rig's attachment exists for its whole life");
        let sea = att.joint();
        let t = sea.telemetry();
        let sample = RigSample {
            time_s: self.world.time_s(),
            torque_nm: sea.load_torque_nm(),
            desired_torque_nm: t.desired_torque_nm,
            motor_torque_command_nm: t.motor_torque_command_nm,
            angle_rad: att.load_angle_rad(),
            velocity_rad_s: att.load_velocity_rad_s(),
            contact_force_n,
        };
        for (what, value) in [
            ("torque_nm", sample.torque_nm),
            ("angle_rad", sample.angle_rad),
        ] {
            if !value.is_finite() {
                return Err(RigError::Diverged {
                    time_s: sample.time_s,
                    what,
                    value,
                });
            }
        }
        Ok(sample)
    }
}
