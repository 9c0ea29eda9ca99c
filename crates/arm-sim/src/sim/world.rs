//! Builds the rapier world of a scenario: the arm on its multibody with one SEA per joint, the
//! surfaces and free bodies, compliant contacts for soft materials.

use super::SimError;
use crate::contact::{CompliantContacts, ContactWorld, Material, MaterialKind};
use crate::model::actuators::apply_override;
use crate::model::{stiff_baseline, stiff_open_loop_baseline, ArmModel, GravityTorques};
use crate::safety::body::BodyRegion;
use crate::scenario::{BodySpec, LoadedScenario, MaterialSpec, ShapeSpec};
use rapier3d::dynamics::{
    JointAxis, MultibodyJointHandle, MultibodyJointSet, RigidBodyBuilder, RigidBodyHandle,
    RigidBodySet,
};
use rapier3d::geometry::{ColliderBuilder, ColliderHandle, ColliderSet};
use rapier3d::glamx::{DQuat, DVec3, EulerRot};
use rapier3d::math::Pose;
use sea_joint::rapier::{AttachmentId, SeaDrive};
use sea_joint::SeaJoint;
use serde::{Deserialize, Serialize};

/// Which actuators drive the arm.
///
/// As a command-line value (`arm-sim run --baseline`) it names a baseline, so only the stiff
/// variants are offered there: the SEA run is always made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// The series elastic actuators of the model's actuator table.
    #[value(skip)]
    Sea,
    /// The same motors, gearboxes and gains with a stiff load cell in place of each spring
    /// ([`stiff_baseline`]).
    #[value(help = "The stiff actuator with the SEA's loop gains")]
    Stiff,
    /// The stiff actuator with its torque servo off: desired torque fed forward to the current
    /// ([`stiff_open_loop_baseline`]).
    #[value(help = "The stiff actuator with its torque servo off")]
    StiffOpenLoop,
}

impl Variant {
    /// Lower-case name for file names: `sea`, `stiff`, `stiff-open-loop`.
    pub fn file_label(self) -> &'static str {
        match self {
            Variant::Sea => "sea",
            Variant::Stiff => "stiff",
            Variant::StiffOpenLoop => "stiff-open-loop",
        }
    }

    /// Short name for reports.
    pub fn label(self) -> &'static str {
        match self {
            Variant::Sea => "SEA",
            Variant::Stiff => "stiff",
            Variant::StiffOpenLoop => "stiff-open-loop",
        }
    }
}

/// A surface in the world.
#[derive(Debug, Clone)]
pub struct Surface {
    /// Its name in the scenario.
    pub name: String,
    /// Its collider.
    pub collider: ColliderHandle,
    /// Its body.
    pub body: RigidBodyHandle,
    /// Its material.
    pub material: Material,
    /// The ISO/TS 15066 body region it stands for, if its material is `body:<region>`.
    pub region: Option<BodyRegion>,
    /// Its mass if it is a free body, kg.
    pub mass_kg: Option<f64>,
}

/// One driven joint.
#[derive(Debug, Clone)]
pub struct DrivenJoint {
    /// Joint name.
    pub name: String,
    /// Its attachment in the drive.
    pub id: AttachmentId,
    /// Its multibody joint.
    pub handle: MultibodyJointHandle,
}

/// The assembled world.
pub struct ArmWorld {
    /// rapier's sets (the arm is in `multibody_joints`), step settings and the compliant
    /// surfaces.
    pub physics: ContactWorld,
    /// The SEA drive.
    pub drive: SeaDrive,
    /// Surfaces, in scenario order.
    pub surfaces: Vec<Surface>,
    /// Joints, in model order.
    pub joints: Vec<DrivenJoint>,
    /// Link names and bodies, for the frame transforms.
    pub links: Vec<(String, RigidBodyHandle)>,
    /// The arm model (for gravity compensation).
    pub model: ArmModel,
    /// Gravity in the arm's base frame, m/s².
    pub gravity_base_m_s2: [f64; 3],
    /// Whether position commands get gravity compensation.
    pub gravity_compensation: bool,
    gravity_torques: GravityTorques,
    q_scratch: Vec<f64>,
    /// Wall time of each part of the steps, when asked for (`Some`; for benchmarks: it reads
    /// the clock four times a step).
    pub phase_times: Option<PhaseTimes>,
}

/// Wall time spent in each part of [`ArmWorld::step`] since timing was switched on.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTimes {
    /// Steps timed.
    pub steps: u64,
    /// The compliant contacts' force pass, s.
    pub contacts_s: f64,
    /// The SEA drive (`SeaDrive::apply`: every joint's model and the coupling), s.
    pub drive_s: f64,
    /// rapier's pipeline step (and the contacts' bookkeeping after it), s.
    pub rapier_s: f64,
}

impl PhaseTimes {
    /// The whole physics step, s.
    pub fn step_s(&self) -> f64 {
        self.contacts_s + self.drive_s + self.rapier_s
    }
}

impl std::fmt::Debug for ArmWorld {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ArmWorld")
            .field("joints", &self.joints.len())
            .field("surfaces", &self.surfaces.len())
            .finish_non_exhaustive()
    }
}

/// `xyz` and roll–pitch–yaw (URDF convention, `Rz·Ry·Rx`) as a rapier pose.
pub fn pose(xyz: [f64; 3], rpy: [f64; 3]) -> Pose {
    let rot = DQuat::from_euler(EulerRot::ZYX, rpy[2], rpy[1], rpy[0]);
    Pose::from_parts(DVec3::new(xyz[0], xyz[1], xyz[2]), rot)
}

impl ArmWorld {
    /// Builds the world of `scenario` with the arm's actuators of `variant`, stepping at `dt_s`.
    pub fn build(scenario: &LoadedScenario, variant: Variant, dt_s: f64) -> Result<Self, SimError> {
        let s = &scenario.scenario;
        let urdf = scenario.urdf_path();
        let mut model = ArmModel::load(&urdf)?;
        if let Some(ov) = &s.arm.actuator_override {
            for j in &mut model.joints {
                j.actuator =
                    apply_override(&j.actuator, ov, "arm.actuator_override").map_err(|reason| {
                        SimError::Scenario(Box::new(crate::scenario::ScenarioError::Invalid {
                            path: scenario.path.clone(),
                            field: format!("arm.actuator_override (joint `{}`)", j.name),
                            value: toml::Value::Table(ov.clone()).to_string(),
                            reason,
                        }))
                    })?;
            }
        }
        match variant {
            Variant::Sea => {}
            Variant::Stiff => model = model.with_actuators(stiff_baseline),
            Variant::StiffOpenLoop => model = model.with_actuators(stiff_open_loop_baseline),
        }
        // Check names before building anything, so a typo is reported as the scenario's.
        for (name, &angle) in &s.arm.initial_pose_rad {
            let Some(joint) = model.joint(name) else {
                return Err(SimError::UnknownJoint {
                    path: scenario.path.clone(),
                    field: format!("arm.initial_pose_rad.{name}"),
                    name: name.clone(),
                });
            };
            // Outside its limits the joint starts in its limit and the run diverges, blaming
            // the spring.
            if !(joint.lower_rad..=joint.upper_rad).contains(&angle) {
                return Err(SimError::PoseOutsideLimits {
                    path: scenario.path.clone(),
                    joint: name.clone(),
                    value: angle,
                    lower: joint.lower_rad,
                    upper: joint.upper_rad,
                    urdf: urdf.clone(),
                });
            }
        }
        for (i, ev) in s.timeline.iter().enumerate() {
            if ev.joint != "*" && model.joint(&ev.joint).is_none() {
                return Err(SimError::UnknownJoint {
                    path: scenario.path.clone(),
                    field: format!("timeline[{i}].joint"),
                    name: ev.joint.clone(),
                });
            }
        }

        let mut bodies = RigidBodySet::new();
        let mut colliders = ColliderSet::new();
        let mut multibody_joints = MultibodyJointSet::new();
        let base = pose(s.arm.base_position_m, s.arm.base_rpy_rad);
        let handles = model.insert(&mut bodies, &mut colliders, &mut multibody_joints, base)?;

        // Initial pose: displace each joint's coordinate, then settle the kinematics.
        for (name, angle) in &s.arm.initial_pose_rad {
            let Some(handle) = handles.joint(name) else {
                continue;
            };
            if let Some((mb, link_id)) = multibody_joints.get_mut(handle) {
                if let Some(link) = mb.link_mut(link_id) {
                    link.joint.apply_displacement(&[*angle]);
                }
            }
        }
        for (_, handle) in &handles.joints {
            if let Some((mb, _)) = multibody_joints.get_mut(*handle) {
                mb.forward_kinematics(&bodies, true);
                mb.update_rigid_bodies(&mut bodies, true);
            }
        }

        let mut drive = SeaDrive::new();
        let mut joints = Vec::with_capacity(model.joints.len());
        for (k, spec) in model.joints.iter().enumerate() {
            let Some(handle) = handles.joint(&spec.name) else {
                return Err(SimError::from(crate::model::ModelError::InvalidStructure {
                    path: urdf.clone(),
                    message: format!("joint `{}` was not inserted", spec.name),
                }));
            };
            let mut params = spec.actuator.clone();
            // Each joint keeps its own seed from the table; the scenario's seed shifts them all.
            params.sensors.seed = params
                .sensors
                .seed
                .wrapping_add(s.world.seed.wrapping_mul(1000))
                .wrapping_add(k as u64);
            let sea = SeaJoint::new(params).map_err(|source| SimError::Actuator {
                joint: spec.name.clone(),
                source,
            })?;
            let axis = free_angular_axis(&multibody_joints, handle).ok_or_else(|| {
                SimError::from(crate::model::ModelError::InvalidStructure {
                    path: urdf.clone(),
                    message: format!("joint `{}` has no free angular axis", spec.name),
                })
            })?;
            let id = drive.attach(
                spec.name.clone(),
                &bodies,
                &mut multibody_joints,
                handle,
                axis,
                sea,
            )?;
            joints.push(DrivenJoint {
                name: spec.name.clone(),
                id,
                handle,
            });
        }

        // Gravity in the base frame, for the model's static torques.
        let g_world = DVec3::new(
            s.world.gravity_m_s2[0],
            s.world.gravity_m_s2[1],
            s.world.gravity_m_s2[2],
        );
        let g_base = base.rotation.inverse() * g_world;
        let gravity_base_m_s2 = [g_base.x, g_base.y, g_base.z];
        if s.arm.gravity_compensation {
            // Start in static equilibrium: each spring pre-twisted to carry its joint's gravity
            // load (past the backlash band on the loaded side), so the arm does not drop at t = 0.
            let q: Vec<f64> = model
                .joints
                .iter()
                .map(|j| s.arm.initial_pose_rad.get(&j.name).copied().unwrap_or(0.0))
                .collect();
            let tau_g = model.gravity_torques_nm(&q, gravity_base_m_s2)?;
            for (dj, (angle, tg)) in joints.iter().zip(q.iter().zip(&tau_g)) {
                // The spring holds the gravity load: its torque on the link is −τ_g.
                if let Some(j) = drive.joint_mut(dj.id) {
                    j.reset_holding(*angle, -tg)
                        .map_err(|source| SimError::Command {
                            joint: dj.name.clone(),
                            source,
                        })?;
                }
            }
            drive.forget_history();
        }

        let mut contacts = CompliantContacts::new();
        contacts.use_forces_for(handles.links.iter().map(|(_, h)| *h));
        // The links' material, for the Hertzian surfaces they meet. Checked when the scenario
        // was loaded; refused again here, never guessed.
        let link_material = crate::contact::material(&s.arm.link_material).ok_or_else(|| {
            SimError::from(crate::scenario::ScenarioError::Invalid {
                path: scenario.path.clone(),
                field: "arm.link_material".to_string(),
                value: s.arm.link_material.clone(),
                reason: format!(
                    "unknown material (known: {})",
                    crate::contact::MATERIAL_NAMES.join(", ")
                ),
            })
        })?;
        for (_, link) in &handles.links {
            for &collider in bodies.get(*link).map_or(&[][..], |rb| rb.colliders()) {
                contacts
                    .set_partner_material(collider, link_material.clone())
                    .map_err(|e| SimError::Contact {
                        surface: "arm.link_material".to_string(),
                        source: e,
                    })?;
            }
        }
        let mut surfaces = Vec::with_capacity(s.surfaces.len());
        for (i, spec) in s.surfaces.iter().enumerate() {
            let p = pose(spec.position_m, spec.rpy_rad);
            // Checked when the scenario was loaded; refused again here, never guessed.
            let (material, region) = spec.material.resolve().map_err(|reason| {
                SimError::from(crate::scenario::ScenarioError::Invalid {
                    path: scenario.path.clone(),
                    field: format!("surfaces[{i}] ({}).material", spec.name),
                    value: match &spec.material {
                        MaterialSpec::Named(name) => name.clone(),
                        MaterialSpec::Custom(c) => c.name.clone(),
                    },
                    reason,
                })
            })?;
            let velocity = |v: [f64; 3]| DVec3::new(v[0], v[1], v[2]);
            let (rb, mass_kg) = match spec.body {
                BodySpec::Fixed => (RigidBodyBuilder::fixed().pose(p).build(), None),
                BodySpec::Free {
                    velocity_m_s,
                    mass_kg,
                } => (
                    RigidBodyBuilder::dynamic()
                        .pose(p)
                        .linvel(velocity(velocity_m_s))
                        .build(),
                    Some(mass_kg),
                ),
                BodySpec::EffectiveMass { velocity_m_s } => (
                    RigidBodyBuilder::dynamic()
                        .pose(p)
                        .linvel(velocity(velocity_m_s))
                        .gravity_scale(0.0)
                        .can_sleep(false)
                        .build(),
                    region.map(|r| r.effective_mass_kg),
                ),
            };
            let body = bodies.insert(rb);
            let mut builder = match spec.shape {
                // A Hertzian box is built with its edges and corners rounded to the material's
                // edge radius (within its outer extents), the geometry the contact model assumes:
                // a sharp box's contact normal flips between faces at an edge, and the depth
                // along the new normal can jump by a tenth of a millimetre in one step.
                ShapeSpec::Box { half_extents_m: h } => match material.elastic {
                    Some(e) => {
                        let r = e
                            .edge_radius_m
                            .min(0.5 * h.iter().copied().fold(f64::INFINITY, f64::min));
                        ColliderBuilder::round_cuboid(h[0] - r, h[1] - r, h[2] - r, r)
                    }
                    None => ColliderBuilder::cuboid(h[0], h[1], h[2]),
                },
                ShapeSpec::Sphere { radius_m } => ColliderBuilder::ball(radius_m),
                ShapeSpec::Cylinder {
                    radius_m,
                    half_height_m,
                } => ColliderBuilder::cylinder(half_height_m, radius_m),
            };
            if let Some(m) = mass_kg {
                builder = builder.mass(m);
            }
            let mut collider = builder.build();
            material.apply_to_collider(&mut collider);
            let collider = colliders.insert_with_parent(collider, body, &mut bodies);
            if material.kind == MaterialKind::Compliant {
                contacts
                    .install(&mut colliders, collider, material.clone())
                    .map_err(|e| SimError::Contact {
                        surface: spec.name.clone(),
                        source: e,
                    })?;
            }
            surfaces.push(Surface {
                name: spec.name.clone(),
                collider,
                body,
                material,
                region,
                mass_kg,
            });
        }

        let mut physics = ContactWorld::new(s.world.gravity_m_s2, dt_s)
            .map_err(|source| SimError::World { source })?;
        physics.integration_parameters.num_solver_iterations = s.world.substeps;
        physics.bodies = bodies;
        physics.colliders = colliders;
        physics.multibody_joints = multibody_joints;
        physics.contacts = contacts;
        let gravity_torques = GravityTorques::new(&model)?;
        let n_joints = model.joints.len();
        Ok(Self {
            physics,
            drive,
            surfaces,
            joints,
            links: handles.links.clone(),
            model,
            gravity_base_m_s2,
            gravity_compensation: s.arm.gravity_compensation,
            gravity_torques,
            phase_times: None,
            q_scratch: vec![0.0; n_joints],
        })
    }

    /// One physics step: compliant contact forces, SEA torques, then rapier.
    pub fn step(&mut self) -> Result<(), SimError> {
        self.step_with(true)
    }

    /// One physics step with the SEAs left out (the joints then carry no torque): the cost of
    /// the rest of the world, for benchmarks.
    pub fn step_without_seas(&mut self) -> Result<(), SimError> {
        self.step_with(false)
    }

    fn step_with(&mut self, seas: bool) -> Result<(), SimError> {
        let drive = &mut self.drive;
        // The clock is read only when timing was asked for (`phase_times`).
        let timing = self.phase_times.is_some();
        let clock = || timing.then(std::time::Instant::now);
        let t0 = clock();
        let (mut t1, mut t2) = (None, None);
        let stepped = self.physics.step_with(|params, bodies, multibody_joints| {
            t1 = clock();
            if seas {
                drive.apply(params, bodies, multibody_joints)?;
            }
            t2 = clock();
            Ok::<(), SimError>(())
        });
        if let (Some(times), Some(t0), Some(t1), Some(t2)) = (self.phase_times.as_mut(), t0, t1, t2)
        {
            let t3 = std::time::Instant::now();
            times.steps += 1;
            times.contacts_s += (t1 - t0).as_secs_f64();
            times.drive_s += (t2 - t1).as_secs_f64();
            times.rapier_s += (t3 - t2).as_secs_f64();
        }
        stepped.map(|_| ())
    }

    /// Gravity torque each joint must supply at the present pose, N·m, in joint order (zeros
    /// when gravity compensation is off).
    pub fn gravity_feedforward(&mut self, out: &mut Vec<f64>) -> Result<(), SimError> {
        out.clear();
        out.resize(self.joints.len(), 0.0);
        if !self.gravity_compensation {
            return Ok(());
        }
        for (q, j) in self.q_scratch.iter_mut().zip(&self.joints) {
            *q = self
                .drive
                .attachment(j.id)
                .map_or(0.0, |a| a.rapier_angle_rad());
        }
        self.gravity_torques
            .evaluate(&self.model, &self.q_scratch, self.gravity_base_m_s2, out);
        for t in out.iter_mut() {
            *t = -*t;
        }
        Ok(())
    }

    /// The compliant contacts of the last step on the surface whose collider is `collider`.
    pub fn samples_on(
        &self,
        collider: ColliderHandle,
    ) -> impl Iterator<Item = &crate::contact::ContactSample> + '_ {
        self.physics
            .contacts
            .samples()
            .iter()
            .filter(move |c| c.surface == collider)
    }

    /// Normal contact force on each surface this step, N, in scenario order.
    pub fn surface_forces(&self, out: &mut Vec<f64>) {
        out.clear();
        let dt = self.physics.integration_parameters.dt;
        for s in &self.surfaces {
            let f = match s.material.kind {
                MaterialKind::Compliant => {
                    self.samples_on(s.collider).map(|c| c.normal_force_n).sum()
                }
                MaterialKind::Rigid => {
                    crate::contact::rigid_contact_force(&self.physics.narrow_phase, s.collider, dt)
                        .map(|r| r.normal_force_n)
                        .unwrap_or(0.0)
                }
            };
            out.push(f);
        }
    }
}

/// The one free angular axis of a revolute multibody joint.
fn free_angular_axis(set: &MultibodyJointSet, handle: MultibodyJointHandle) -> Option<JointAxis> {
    let (mb, link_id) = set.get(handle)?;
    let locked = mb.link(link_id)?.joint().data.locked_axes.bits();
    [
        (3, JointAxis::AngX),
        (4, JointAxis::AngY),
        (5, JointAxis::AngZ),
    ]
    .into_iter()
    .find(|(bit, _)| locked & (1 << bit) == 0)
    .map(|(_, a)| a)
}
