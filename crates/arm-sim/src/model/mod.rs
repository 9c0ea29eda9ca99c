//! Robot models: an arm described by a URDF and an actuator table beside it, checked, with a
//! series elastic actuator on every revolute joint, ready to insert into rapier.
//!
//! ```no_run
//! use arm_sim::model::{stiff_baseline, ArmModel};
//! use rapier3d::prelude::*;
//!
//! let arm = ArmModel::load(std::path::Path::new("models/cog_arm.urdf"))?; // + .actuators.toml
//! let stiff = arm.with_actuators(stiff_baseline);              // the same arm with load cells
//! let (mut bodies, mut colliders) = (RigidBodySet::new(), ColliderSet::new());
//! let mut multibody_joints = MultibodyJointSet::new();
//! let handles = arm.insert(&mut bodies, &mut colliders, &mut multibody_joints, Pose::IDENTITY)?;
//! # Ok::<(), arm_sim::model::ModelError>(())
//! ```
//!
//! - [`ArmModel::load`]: reads the URDF (through `urdf-rs`, keeping the `<limit>` effort and
//!   velocity and the `<dynamics>` that `rapier3d-urdf` drops) and the actuator table
//!   ([`actuator_table_path`]), and checks both.
//! - [`ArmModel::insert`]: the arm as one rapier multibody, base fixed.
//! - [`stiff_baseline`]: the same actuator with a stiff load cell in place of the spring.
//! - Kinematics and statics in f64 ([`ArmModel::gravity_torques_nm`],
//!   [`ArmModel::worst_case_gravity_torques_nm`], [`ArmModel::joint_axes_world`], …).
//! - [`ModelError`]: every way a model can be wrong, naming the file, the field and the value.
//!
//! The model is `models/cog_arm.urdf`: see `models/README.md` for its numbers and choices.

pub mod actuators;
mod baseline;
mod error;
mod kinematics;
mod math;
mod rapier;
mod urdf;

pub use actuators::actuator_table_path;
pub use baseline::{
    stiff_baseline, stiff_open_loop_baseline, LOAD_CELL_OVERLOAD_FACTOR,
    LOAD_CELL_STIFFNESS_NM_PER_RAD,
};
pub use error::ModelError;
pub use kinematics::{GravityTorques, LinkPose};

use ::rapier3d::dynamics::{MultibodyJointHandle, RigidBodyHandle};
use ::rapier3d::geometry::ColliderHandle;
use sea_joint::ActuatorParams;
use std::path::{Path, PathBuf};

/// A revolute joint and the series elastic actuator that drives it.
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// The joint's URDF name.
    pub name: String,
    /// The link the joint is mounted on.
    pub parent_link: String,
    /// The link it moves.
    pub child_link: String,
    /// Position of the joint frame in the parent link's frame (`<origin xyz>`), m.
    pub origin_xyz: [f64; 3],
    /// Orientation of the joint frame in the parent link's frame (`<origin rpy>`: fixed-axis
    /// roll, pitch, yaw), rad.
    pub origin_rpy: [f64; 3],
    /// Unit rotation axis in the joint frame (`<axis xyz>`, normalised). A positive angle turns
    /// the child about it by the right-hand rule.
    pub axis: [f64; 3],
    /// Lower angle limit, rad.
    pub lower_rad: f64,
    /// Upper angle limit, rad.
    pub upper_rad: f64,
    /// `<limit effort>`: largest torque the joint is specified for, N·m.
    pub effort_nm: f64,
    /// `<limit velocity>`: largest speed the joint is specified for, rad/s.
    pub velocity_rad_s: f64,
    /// `<dynamics damping>`, N·m·s/rad (0 when absent). Not applied by [`ArmModel::insert`].
    pub damping: f64,
    /// `<dynamics friction>`, N·m (0 when absent). Not applied by [`ArmModel::insert`].
    pub friction: f64,
    /// The actuator, from the actuator table (validated).
    pub actuator: ActuatorParams,
}

/// A fixed joint (no actuator): a rigid connection between two links.
#[derive(Debug, Clone, PartialEq)]
pub struct FixedJointSpec {
    /// The joint's URDF name.
    pub name: String,
    /// The link it is mounted on.
    pub parent_link: String,
    /// The link it carries.
    pub child_link: String,
    /// Position of the child's frame in the parent's frame, m.
    pub origin_xyz: [f64; 3],
    /// Orientation of the child's frame in the parent's frame (roll, pitch, yaw), rad.
    pub origin_rpy: [f64; 3],
}

/// A link's mass properties.
#[derive(Debug, Clone, PartialEq)]
pub struct LinkSpec {
    /// The link's URDF name.
    pub name: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Inertia tensor about the centre of mass, in the link frame's axes (the URDF's
    /// `<inertial>` tensor turned by its `<origin rpy>`), kg·m².
    pub inertia_kg_m2: [[f64; 3]; 3],
    /// Centre of mass in the link frame, m.
    pub com: [f64; 3],
}

/// An arm: its links and joints, an actuator for every revolute joint, and the URDF to insert.
#[derive(Debug, Clone)]
pub struct ArmModel {
    /// The URDF robot's name.
    pub name: String,
    /// The URDF file it was loaded from.
    pub urdf_path: PathBuf,
    /// The actuator table it was loaded from.
    pub actuator_table_path: PathBuf,
    /// The root link, fixed to the world by [`ArmModel::insert`]; its frame is the base frame of
    /// the kinematics functions.
    pub base_link: String,
    /// The revolute joints, each with its actuator, in the URDF's order.
    pub joints: Vec<JointSpec>,
    /// The fixed joints, in the URDF's order (none in `cog_arm`).
    pub fixed_joints: Vec<FixedJointSpec>,
    /// Every link's mass properties, in the URDF's order.
    pub links: Vec<LinkSpec>,
    /// The parsed URDF. [`ArmModel::insert`] takes the geometry, the joint frames and the limits
    /// from it, and the mass properties from [`ArmModel::links`].
    pub robot: urdf_rs::Robot,
}

/// Handles of an inserted arm, each with its URDF name.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmHandles {
    /// One rigid body per link.
    pub links: Vec<(String, RigidBodyHandle)>,
    /// One multibody joint per URDF joint.
    pub joints: Vec<(String, MultibodyJointHandle)>,
    /// One collider per `<collision>` element, named by its link.
    pub colliders: Vec<(String, ColliderHandle)>,
}

impl ArmHandles {
    /// The body of link `name`.
    pub fn link(&self, name: &str) -> Option<RigidBodyHandle> {
        self.links.iter().find(|(n, _)| n == name).map(|(_, h)| *h)
    }

    /// The multibody joint `name`.
    pub fn joint(&self, name: &str) -> Option<MultibodyJointHandle> {
        self.joints.iter().find(|(n, _)| n == name).map(|(_, h)| *h)
    }
}

impl ArmModel {
    /// Loads the URDF at `urdf_path` and the actuator table beside it
    /// ([`actuator_table_path`]: `NAME.urdf` → `NAME.actuators.toml`).
    pub fn load(urdf_path: &Path) -> Result<Self, ModelError> {
        Self::load_with_actuators(urdf_path, &actuator_table_path(urdf_path))
    }

    /// Loads the URDF at `urdf_path` with the actuator table at `actuator_table`.
    ///
    /// Checks the URDF (see [`ModelError`]), then the table: every entry must name a revolute
    /// joint of the URDF and resolve to valid parameters, and every revolute joint must have an
    /// entry.
    pub fn load_with_actuators(
        urdf_path: &Path,
        actuator_table: &Path,
    ) -> Result<Self, ModelError> {
        let parsed = urdf::read(urdf_path)?;
        let table = actuators::read(actuator_table)?;
        Self::assemble(urdf_path, actuator_table, parsed, table)
    }

    /// [`ArmModel::load_with_actuators`] from the two files' texts (`urdf_path` and
    /// `actuator_table` name them in messages): the same checks without the files, for tools
    /// and for fuzzing the readers (`fuzz/`).
    pub fn from_texts(
        urdf_path: &Path,
        urdf_text: &str,
        actuator_table: &Path,
        table_text: &str,
    ) -> Result<Self, ModelError> {
        let parsed = urdf::parse(urdf_path, urdf_text)?;
        let table = actuators::parse(actuator_table, table_text)?;
        Self::assemble(urdf_path, actuator_table, parsed, table)
    }

    /// The model from a checked URDF and actuator table: every table entry names a revolute
    /// joint, every revolute joint has an entry.
    fn assemble(
        urdf_path: &Path,
        actuator_table: &Path,
        parsed: urdf::ParsedUrdf,
        mut table: std::collections::BTreeMap<String, ActuatorParams>,
    ) -> Result<Self, ModelError> {
        for name in table.keys() {
            match parsed.joints.iter().find(|j| &j.name == name) {
                None => {
                    return Err(ModelError::UnknownJoint {
                        path: actuator_table.to_path_buf(),
                        urdf: urdf_path.to_path_buf(),
                        joint: name.clone(),
                        known: parsed
                            .joints
                            .iter()
                            .filter(|j| j.kind == urdf::Kind::Revolute)
                            .map(|j| j.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", "),
                    })
                }
                Some(j) if j.kind != urdf::Kind::Revolute => {
                    return Err(ModelError::NotRevolute {
                        path: actuator_table.to_path_buf(),
                        urdf: urdf_path.to_path_buf(),
                        joint: name.clone(),
                        joint_type: "fixed".to_string(),
                    })
                }
                Some(_) => {}
            }
        }
        let mut joints = Vec::new();
        let mut fixed_joints = Vec::new();
        for j in parsed.joints {
            match j.kind {
                urdf::Kind::Fixed => fixed_joints.push(FixedJointSpec {
                    name: j.name,
                    parent_link: j.parent_link,
                    child_link: j.child_link,
                    origin_xyz: j.origin_xyz,
                    origin_rpy: j.origin_rpy,
                }),
                urdf::Kind::Revolute => {
                    let Some(actuator) = table.remove(&j.name) else {
                        return Err(ModelError::MissingActuator {
                            urdf: urdf_path.to_path_buf(),
                            table: actuator_table.to_path_buf(),
                            joint: j.name,
                        });
                    };
                    joints.push(JointSpec {
                        name: j.name,
                        parent_link: j.parent_link,
                        child_link: j.child_link,
                        origin_xyz: j.origin_xyz,
                        origin_rpy: j.origin_rpy,
                        axis: j.axis,
                        lower_rad: j.lower_rad,
                        upper_rad: j.upper_rad,
                        effort_nm: j.effort_nm,
                        velocity_rad_s: j.velocity_rad_s,
                        damping: j.damping,
                        friction: j.friction,
                        actuator,
                    });
                }
            }
        }
        Ok(Self {
            name: parsed.robot.name.clone(),
            urdf_path: urdf_path.to_path_buf(),
            actuator_table_path: actuator_table.to_path_buf(),
            base_link: parsed.base_link,
            joints,
            fixed_joints,
            links: parsed.links,
            robot: parsed.robot,
        })
    }

    /// Mass of every link together, the fixed base link included, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.links.iter().map(|l| l.mass_kg).sum()
    }

    /// Mass of the links that move (every link but the base link), kg.
    pub fn moving_mass_kg(&self) -> f64 {
        self.links
            .iter()
            .filter(|l| l.name != self.base_link)
            .map(|l| l.mass_kg)
            .sum()
    }

    /// The revolute joint `name`.
    pub fn joint(&self, name: &str) -> Option<&JointSpec> {
        self.joints.iter().find(|j| j.name == name)
    }

    /// The link `name`.
    pub fn link(&self, name: &str) -> Option<&LinkSpec> {
        self.links.iter().find(|l| l.name == name)
    }

    /// The same arm with every joint's actuator replaced by `f(actuator)`, e.g.
    /// `arm.with_actuators(stiff_baseline)`. The result is not validated again: `f` should keep
    /// valid parameters valid, as [`stiff_baseline`] does.
    pub fn with_actuators(&self, f: impl Fn(&ActuatorParams) -> ActuatorParams) -> Self {
        let mut out = self.clone();
        for j in &mut out.joints {
            j.actuator = f(&j.actuator);
        }
        out
    }
}
