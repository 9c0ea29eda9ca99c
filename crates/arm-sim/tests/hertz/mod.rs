//! The Hertzian impacts the `contact_hertz_*` tests measure: a ball striking a fixed plate, as a
//! free body (impulses) or on a one-link pendulum (held forces, the implicit midpoint), without
//! gravity, through the force pass the arm uses. What each test asserts, and its tolerance, is in
//! its own header.

#![allow(dead_code)] // Each test file uses only some of these.

use arm_sim::contact::hertz::{effective_modulus_pa, HertzImpact};
use arm_sim::contact::{ContactWorld, Elastic, Material};
use rapier3d::dynamics::{MassProperties, RevoluteJointBuilder, RigidBodyBuilder};
use rapier3d::geometry::ColliderBuilder;
use rapier3d::math::Vector;

/// Ball radius, m.
pub const BALL_M: f64 = 0.01;
/// Ball mass, kg (a test mass at the ball's centre, not a solid ball's).
pub const MASS_KG: f64 = 0.05;
/// Pendulum radius to the ball's centre, m: short, so the ball stays near the origin, where
/// rapier's `f64` poses resolve finest.
pub const ARM_M: f64 = 0.05;
/// The ball's own moment of inertia about its centre, kg·m².
pub const BALL_INERTIA: f64 = 1e-8;
/// The plate's top face is at z = 0 (the ball moves along −z).
const PLATE_HALF_M: f64 = 0.05;

/// Steel of the named material's constants, with restitution `e` at 1 m/s and no friction.
pub fn steel(e: f64) -> Material {
    let named = Material::steel();
    let elastic: Elastic = named.elastic.expect("steel is Hertzian");
    Material::hertz("test steel", elastic, 0.0, e).expect("valid restitution")
}

/// `E*` of steel on steel.
pub fn steel_on_steel_pa() -> f64 {
    let e = Material::steel().elastic.expect("steel is Hertzian");
    effective_modulus_pa(&e, Some(&e))
}

/// What one impact measured.
#[derive(Debug, Clone, Copy)]
pub struct Measured {
    /// The largest normal force of a step, N.
    pub peak_n: f64,
    /// The time the ball's surface spent below the plate's, s, from its centre's height each
    /// step, the crossings interpolated linearly.
    pub duration_s: f64,
    /// The sum of the normal force times the step, N·s.
    pub impulse_n_s: f64,
    /// The ball's speed away from the plate after the impact, m/s.
    pub rebound_m_s: f64,
}

/// Accumulates one impact's force samples and the gap's crossings.
struct Recorder {
    dt: f64,
    peak: f64,
    impulse: f64,
    last_gap: Option<f64>,
    touch: Option<f64>,
    lift: Option<f64>,
    time: f64,
}

impl Recorder {
    fn new(dt: f64) -> Self {
        Self {
            dt,
            peak: 0.0,
            impulse: 0.0,
            last_gap: None,
            touch: None,
            lift: None,
            time: 0.0,
        }
    }

    /// The gap (m, negative in contact) at the start of a step and that step's force (N).
    fn record(&mut self, gap: f64, force: f64) {
        self.peak = self.peak.max(force);
        self.impulse += force * self.dt;
        if let Some(last) = self.last_gap {
            let crossing = self.time - self.dt + self.dt * last / (last - gap);
            if last > 0.0 && gap <= 0.0 && self.touch.is_none() {
                self.touch = Some(crossing);
            }
            if last <= 0.0 && gap > 0.0 && self.touch.is_some() && self.lift.is_none() {
                self.lift = Some(crossing);
            }
        }
        self.last_gap = Some(gap);
        self.time += self.dt;
    }

    fn done(&self) -> bool {
        self.lift.is_some()
    }

    fn measured(&self, rebound_m_s: f64) -> Measured {
        let (t0, t1) = (
            self.touch.expect("the ball touched the plate"),
            self.lift.expect("the ball left the plate"),
        );
        Measured {
            peak_n: self.peak,
            duration_s: t1 - t0,
            impulse_n_s: self.impulse,
            rebound_m_s,
        }
    }
}

/// A fixed Hertzian plate of `plate` under the ball, top face at z = 0.
fn plate(world: &mut ContactWorld, x_m: f64, plate: Material) {
    let body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(x_m, 0.0, -PLATE_HALF_M)));
    let collider = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(PLATE_HALF_M, PLATE_HALF_M, PLATE_HALF_M)
            .friction(0.0)
            .build(),
        body,
        &mut world.bodies,
    );
    world
        .contacts
        .install(&mut world.colliders, collider, plate)
        .expect("a Hertzian plate");
}

/// A free ball of `ball` striking a fixed plate of `plate` at `speed_m_s`, stepped at `dt_s`.
pub fn free_impact(
    ball: Material,
    plate_material: Material,
    speed_m_s: f64,
    dt_s: f64,
) -> Measured {
    let mut world = ContactWorld::new([0.0; 3], dt_s).expect("valid world");
    plate(&mut world, 0.0, plate_material);
    // Two steps clear of the plate.
    let start = BALL_M + 2.0 * speed_m_s * dt_s;
    let body = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.0, start))
            .linvel(Vector::new(0.0, 0.0, -speed_m_s))
            .can_sleep(false),
    );
    let collider = world.colliders.insert_with_parent(
        ColliderBuilder::ball(BALL_M)
            .mass(MASS_KG)
            .friction(0.0)
            .build(),
        body,
        &mut world.bodies,
    );
    world
        .contacts
        .set_partner_material(collider, ball)
        .expect("valid ball material");
    let mut rec = Recorder::new(dt_s);
    for _ in 0..1_000_000 {
        let gap = world.bodies[body].translation().z - BALL_M;
        let force: f64 = world.step().iter().map(|s| s.normal_force_n).sum();
        rec.record(gap, force);
        if rec.done() {
            break;
        }
    }
    rec.measured(world.bodies[body].linvel().z)
}

/// The pendulum's effective mass at the ball's centre, kg.
pub fn link_effective_mass_kg() -> f64 {
    (MASS_KG * ARM_M * ARM_M + BALL_INERTIA) / (ARM_M * ARM_M)
}

/// The ball on a one-link pendulum (a multibody link, so its contact is a held force) swinging
/// into a fixed plate of `plate` at `speed_m_s`, stepped at `dt_s` with rapier's four sub-steps.
pub fn link_impact(
    ball: Material,
    plate_material: Material,
    speed_m_s: f64,
    dt_s: f64,
) -> Measured {
    let mut world = ContactWorld::new([0.0; 3], dt_s).expect("valid world");
    // The pivot at x = −ARM, z = ball height: the ball moves −z through x = 0 at angle 0, about
    // the y axis.
    let start = BALL_M + 2.0 * speed_m_s * dt_s;
    let base = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(-ARM_M, 0.0, start)));
    let link = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(-ARM_M, 0.0, start))
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(
                Vector::new(ARM_M, 0.0, 0.0),
                MASS_KG,
                Vector::splat(BALL_INERTIA),
            )),
    );
    let collider = world.colliders.insert_with_parent(
        ColliderBuilder::ball(BALL_M)
            .translation(Vector::new(ARM_M, 0.0, 0.0))
            .density(0.0)
            .friction(0.0)
            .build(),
        link,
        &mut world.bodies,
    );
    let joint = world
        .multibody_joints
        .insert(base, link, RevoluteJointBuilder::new(Vector::Y), true)
        .expect("joint");
    {
        let (mb, link_id) = world.multibody_joints.get_mut(joint).expect("multibody");
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, true);
        let dof = mb.link(link_id).expect("link").assembly_id();
        mb.damping_mut()[dof] = 0.0;
        // Rotating about +y takes +x to −z: the ball moves down at ω·ARM.
        mb.generalized_velocity_mut()[dof] = speed_m_s / ARM_M;
    }
    plate(&mut world, 0.0, plate_material);
    world
        .contacts
        .set_partner_material(collider, ball)
        .expect("valid ball material");
    world.contacts.use_forces_for([link]);
    let mut rec = Recorder::new(dt_s);
    let mut rebound = 0.0;
    for _ in 0..1_000_000 {
        let centre = world.colliders[collider].position().translation;
        let gap = centre.z - BALL_M;
        let force: f64 = world.step().iter().map(|s| s.normal_force_n).sum();
        rec.record(gap, force);
        let (mb, link_id) = world.multibody_joints.get(joint).expect("multibody");
        let dof = mb.link(link_id).expect("link").assembly_id();
        rebound = -mb.generalized_velocity()[dof] * ARM_M;
        if rec.done() {
            break;
        }
    }
    rec.measured(rebound)
}

/// Hertz's closed forms for the free ball (reduced mass: the ball's, the plate fixed).
pub fn closed_form(mass_kg: f64, speed_m_s: f64) -> HertzImpact {
    HertzImpact::new(mass_kg, speed_m_s, steel_on_steel_pa(), BALL_M)
}
