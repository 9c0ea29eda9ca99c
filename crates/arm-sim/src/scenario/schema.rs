//! The scenario file format: what a `scenarios/*.toml` file may say.
//!
//! A scenario is a world (gravity, step, duration), an arm model with its initial pose, the
//! surfaces and free bodies it may hit, a timeline of joint commands, and the limits whose breach
//! makes the run fail. Paths inside the file are relative to the file.

use crate::contact::{material, Material, MaterialKind, MATERIAL_NAMES};
use crate::safety::body::{body_region, BodyRegion};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name, used in reports and log names.
    pub name: String,
    /// What the scenario shows.
    #[serde(default)]
    pub description: String,
    /// Gravity, step and duration.
    pub world: WorldSpec,
    /// The arm and where it starts.
    pub arm: ArmSpec,
    /// Surfaces and free bodies.
    #[serde(default)]
    pub surfaces: Vec<SurfaceSpec>,
    /// Joint commands over time.
    #[serde(default)]
    pub timeline: Vec<TimelineEvent>,
    /// Limits whose breach fails the run.
    #[serde(default)]
    pub limits: LimitsSpec,
}

/// Gravity, step and duration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldSpec {
    /// Gravity in the world frame, m/s² (z up).
    pub gravity_m_s2: [f64; 3],
    /// Physics step, s. The joints' controllers keep their own clocks whatever this is.
    pub dt_s: f64,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Seed of every noise source (sensor noise of each joint is seeded from it).
    #[serde(default)]
    pub seed: u64,
    /// rapier sub-steps per physics step (`IntegrationParameters::num_solver_iterations`; rapier's
    /// default, 4, when absent). Each sub-step re-solves the contacts and the multibody's mass
    /// matrix, so it sets most of rapier's cost; the SEA coupling reads it and stays
    /// energy-consistent at any count.
    #[serde(default = "default_substeps")]
    pub substeps: usize,
}

fn default_substeps() -> usize {
    4
}

/// The arm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmSpec {
    /// URDF file, relative to the scenario file.
    pub urdf: PathBuf,
    /// Base position in the world, m.
    #[serde(default)]
    pub base_position_m: [f64; 3],
    /// Base orientation as roll, pitch, yaw, rad.
    #[serde(default)]
    pub base_rpy_rad: [f64; 3],
    /// Initial joint angles by joint name, rad (others start at 0).
    #[serde(default)]
    pub initial_pose_rad: BTreeMap<String, f64>,
    /// Fields replaced in every joint's actuator, by their dotted paths in `ActuatorParams` (as
    /// an actuator table's `override`: `[arm.actuator_override.controller.pid] kp = 3.0`).
    /// Applied before a stiff baseline is derived, so the baseline shares the gains. What a
    /// sweep varies to study controller gains.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub actuator_override: Option<toml::Table>,
    /// Whether position commands carry a gravity-compensation feed-forward (computed from the
    /// model at the measured pose), and the springs start pre-twisted to hold the initial pose.
    #[serde(default = "default_true")]
    pub gravity_compensation: bool,
    /// What the arm's links are made of, by name: one of [`crate::contact::MATERIAL_NAMES`]
    /// (default `aluminium`). A Hertzian surface's pairs with the links take their effective
    /// modulus, damping and friction from both materials; lumped (rubber, `body:`) surfaces
    /// ignore it, and rapier's rigid contacts do not read it.
    #[serde(default = "default_link_material")]
    pub link_material: String,
}

fn default_true() -> bool {
    true
}

fn default_link_material() -> String {
    "aluminium".to_string()
}

/// A surface or a free body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSpec {
    /// Name, used in reports and logs.
    pub name: String,
    /// Shape.
    pub shape: ShapeSpec,
    /// Position of the shape's centre in the world, m.
    pub position_m: [f64; 3],
    /// Orientation as roll, pitch, yaw, rad.
    #[serde(default)]
    pub rpy_rad: [f64; 3],
    /// Material: a named one ([`crate::contact::MATERIAL_NAMES`]: the Hertzian `"aluminium"`,
    /// `"steel"`, `"nylon"`, `"abs"`, the rigid `"aluminium_rigid"`, the lumped `"rubber"`),
    /// `"body:<region>"` (an ISO/TS 15066 body region, see [`crate::safety::body`]), or a table
    /// with its own numbers.
    pub material: MaterialSpec,
    /// Fixed to the world (default) or a free body.
    #[serde(default)]
    pub body: BodySpec,
}

/// A primitive shape.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeSpec {
    /// A box.
    Box {
        /// Half extents along x, y, z, m.
        half_extents_m: [f64; 3],
    },
    /// A sphere.
    Sphere {
        /// Radius, m.
        radius_m: f64,
    },
    /// A cylinder along its local y axis (rapier's convention).
    Cylinder {
        /// Radius, m.
        radius_m: f64,
        /// Half the height, m.
        half_height_m: f64,
    },
}

/// A material by name or by its numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum MaterialSpec {
    /// A named material ([`crate::contact::MATERIAL_NAMES`]: `aluminium`, `steel`, `nylon`,
    /// `abs`, Hertzian; `aluminium_rigid`, rapier's rigid contact; `rubber`, a lumped compliant
    /// pad), or `body:<region>`, the effective spring of an ISO/TS 15066 body region (compliant,
    /// linear).
    Named(String),
    /// A compliant material given by its numbers.
    Custom(CustomMaterial),
}

impl MaterialSpec {
    /// The contact material this names or gives, with the body region of a `body:<region>`
    /// name. A name that is neither a named material ([`crate::contact::material()`]) nor a body
    /// region is refused; the reason lists the names there are.
    pub fn resolve(&self) -> Result<(Material, Option<BodyRegion>), String> {
        match self {
            MaterialSpec::Named(name) => match name.strip_prefix("body:") {
                Some(region) => {
                    let region = body_region(region).map_err(|e| e.to_string())?;
                    Ok((region.contact_material(), Some(region)))
                }
                None => material(name).map(|m| (m, None)).ok_or_else(|| {
                    format!(
                        "unknown material (known: {}, body:<region>, or a table)",
                        MATERIAL_NAMES.join(", ")
                    )
                }),
            },
            MaterialSpec::Custom(c) => Ok((c.material(), None)),
        }
    }
}

/// A compliant material given by its numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CustomMaterial {
    /// Name, for reports.
    pub name: String,
    /// Contact stiffness, N/m.
    pub stiffness_n_per_m: f64,
    /// Contact damping (the contact model's damping parameter; see `contact::Material`).
    pub damping: f64,
    /// Coulomb friction coefficient.
    #[serde(default = "default_friction")]
    pub friction: f64,
}

impl CustomMaterial {
    /// The compliant contact material of these numbers: linear (`n = 1`), restitution 0.5
    /// (informational only for a compliant material).
    pub fn material(&self) -> Material {
        Material {
            name: self.name.clone(),
            kind: MaterialKind::Compliant,
            stiffness_n_per_m: self.stiffness_n_per_m,
            damping: self.damping,
            exponent: 1.0,
            friction: self.friction,
            restitution: 0.5,
            elastic: None,
        }
    }
}

fn default_friction() -> f64 {
    0.6
}

/// Whether a surface is fixed or a free body.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BodySpec {
    /// Fixed to the world.
    #[default]
    Fixed,
    /// A free body (a dropped mass, a struck object).
    Free {
        /// Mass, kg.
        mass_kg: f64,
        /// Initial velocity, m/s.
        #[serde(default)]
        velocity_m_s: [f64; 3],
    },
    /// A free body with the effective mass of its `body:<region>` material (ISO/TS 15066
    /// Annex A): the transient-contact case. Gravity does not act on it: the effective mass
    /// stands for the part of the body a strike moves, which the rest of the body holds up.
    /// (A fixed surface with a `body:` material is the clamped, quasi-static case.)
    EffectiveMass {
        /// Initial velocity, m/s.
        #[serde(default)]
        velocity_m_s: [f64; 3],
    },
}

/// One entry of the timeline: from `at_s` on, `joint` (or every joint, `"*"`) follows `action`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimelineEvent {
    /// When the action starts, s.
    pub at_s: f64,
    /// The joint it applies to, or `"*"` for all.
    pub joint: String,
    /// What the joint does from then on.
    pub action: Action,
}

/// What a joint is told to do.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Action {
    /// Motor unpowered.
    Off,
    /// Hold the joint's angle at the moment the action starts (position mode).
    Hold,
    /// Closed-loop output torque, N·m.
    Torque {
        /// Desired torque, N·m.
        torque_nm: f64,
    },
    /// A square wave of desired torque (thesis Fig 6-11), starting on `high_nm`.
    TorqueSquareWave {
        /// Low level, N·m.
        low_nm: f64,
        /// High level, N·m.
        high_nm: f64,
        /// Period, s.
        period_s: f64,
    },
    /// Virtual spring and damper about an angle.
    Impedance {
        /// Virtual stiffness, N·m/rad.
        stiffness_nm_per_rad: f64,
        /// Virtual damping, N·m·s/rad.
        damping_nm_s_per_rad: f64,
        /// Equilibrium angle, rad.
        equilibrium_rad: f64,
    },
    /// Go to an angle and hold it (position mode).
    Position {
        /// Target angle, rad.
        target_rad: f64,
    },
    /// A joint-space move at constant speed to an angle, then hold it: how a scenario swings
    /// the arm into a surface at a chosen speed.
    Move {
        /// Final angle, rad.
        target_rad: f64,
        /// Speed of the move, rad/s (> 0).
        speed_rad_s: f64,
    },
}

/// Limits whose breach makes `arm-sim run` exit non-zero.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LimitsSpec {
    /// Largest allowed contact force on any surface, N.
    #[serde(default)]
    pub max_contact_force_n: Option<f64>,
    /// Largest allowed spring twist over yield angle (1 = yield).
    #[serde(default = "one")]
    pub max_yield_ratio: f64,
    /// Largest allowed gearbox torque over its intermittent rating (1 = rating).
    #[serde(default)]
    pub max_gearbox_rating_ratio: Option<f64>,
    /// Whether an unstable contact (see the README's definitions) fails the run.
    #[serde(default = "yes")]
    pub require_stable: bool,
}

fn one() -> f64 {
    1.0
}

fn yes() -> bool {
    true
}

impl Default for LimitsSpec {
    fn default() -> Self {
        Self {
            max_contact_force_n: None,
            max_yield_ratio: 1.0,
            max_gearbox_rating_ratio: None,
            require_stable: true,
        }
    }
}
