//! A compliant contact on a multibody link stays energy-consistent when the step does not resolve
//! it. A ball on a one-link pendulum (no gravity, rapier's damping off) against an undamped,
//! frictionless linear pad, at 1 ms steps with rapier's four sub-steps; the contact's
//! `ω = √(k/m_eff)`, `m_eff = I/R²` at the ball, is set by the pad's stiffness.
//!
//! Link contacts are held forces (rapier holds them over its sub-steps), taken by the implicit
//! midpoint rule (`arm_sim::contact::compliant`, `implicit`), which conserves the energy of a
//! linear spring at any `ω·dt` while the contact holds.
//!
//! - **Sustained contact** (`held_contact_keeps_its_energy`): a constant torque presses the ball
//!   1 mm into the pad and it oscillates ±0.5 mm about that without lifting off, at `ω·dt` = 0.5, 1
//!   and 1.4, for 2 s (160 to 450 periods). The energy `½·m_eff·v² + ½·k·δ̂² − F·δ̂`, with `δ̂` the
//!   depth in the coordinate rapier's sub-steps are trapezoidal in (half a sub-step back at the
//!   present velocity), must stay within 0.1 % of the oscillation's energy (its largest kinetic
//!   energy). The rule conserves it exactly; what is left is the pendulum's arc turning the normal
//!   (rapier's `f64` round-off in poses and velocities, ~1e-13 relative, is far below it): measured
//!   0.0024 %, 0.020 %, 0.032 % with rapier's `f64` build and the multibody's inverse mass at the
//!   present configuration, `sea_joint::rapier::MultibodyInverseMass`. With rapier's `f32` build
//!   they were 0.0093 %, 0.038 %, 0.017 % (and 0.021 %, 0.050 %, 0.050 % with rapier's `f32` factor
//!   from the start of the last sub-step), so round-off never set the 0.1 %. The reference is taken
//!   after three steps: the link's mass properties are computed at rapier's first step, so that
//!   step's force is at the explicit midpoint, and the velocity change the press causes is learnt
//!   from the step before, so the next takes the press a step late. That start-up kick changes the
//!   amplitude (by up to 19 % here, 34 % at `ω·dt` = 1.6 and 70 % at 1.8, where the ball still
//!   holds; the pair's own force has no such limit). With the mass properties computed before the
//!   first step, that step would be coupled but blind to the press, at the oscillation's full
//!   speed: the kick then doubles the energy at `ω·dt` = 1 and lifts the ball at 1.4. The explicit
//!   midpoint this replaced (the depth the present rate alone reaches by mid-step) lost the
//!   oscillation's energy balance by 110 %, 457 % and 121 % at the same `ω·dt`.
//! - **Impact** (`link_impact_peak_force`): the ball swings into the pad at 0.5 m/s, `ω·dt` = 0.25
//!   (12 steps per contact); the largest step force is within 5 % of the undamped peak
//!   `v·√(k·m_eff)` (measured +1.57 %; the sampled half-sine is low by at most `1 − cos(π/24)` =
//!   0.9 %; first touch and lift-off inside a step cost an energy error of order `(ω·dt)²`, 6 %, in
//!   either direction, which moves the peak by half as much). An impact is not asked to conserve
//!   energy at large `ω·dt`: touch-down and lift-off fall inside steps.

use arm_sim::contact::{ContactWorld, Material, MaterialKind};
use rapier3d::dynamics::{MassProperties, RevoluteJointBuilder, RigidBodyBuilder};
use rapier3d::geometry::ColliderBuilder;
use rapier3d::math::Vector;

/// Pendulum radius to the ball's centre, m.
const R: f64 = 0.3;
/// Ball radius, m.
const BALL: f64 = 0.02;
/// Ball mass, kg, at the ball's centre (with a 1e-6 kg·m² inertia of its own).
const MASS: f64 = 0.5;
/// Tangential speed of the ball at impact, m/s.
const V: f64 = 0.5;
const DT: f64 = 1e-3;
/// rapier's sub-step (its default four per step), s.
const H: f64 = DT / 4.0;

/// The pendulum and the pad: `(world, link, joint, k, m_eff)`. The pad's −y face is at
/// `y = BALL − start_depth_m` (so the ball starts that deep in it, or clear of it when
/// negative), and the ball moves +y at `v0` m/s.
fn rig(
    omega_dt: f64,
    start_depth_m: f64,
    v0: f64,
) -> (
    ContactWorld,
    rapier3d::dynamics::RigidBodyHandle,
    rapier3d::dynamics::MultibodyJointHandle,
    f64,
    f64,
) {
    let mut world = ContactWorld::new([0.0; 3], DT).expect("valid world");
    let base = world.bodies.insert(RigidBodyBuilder::fixed());
    // The ball's mass at its centre, and a small inertia of its own about it.
    let i_com = 1e-6;
    let link = world.bodies.insert(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(
                Vector::new(R, 0.0, 0.0),
                MASS,
                Vector::splat(i_com),
            )),
    );
    let ball = ColliderBuilder::ball(BALL)
        .translation(Vector::new(R, 0.0, 0.0))
        .density(0.0)
        .build();
    world
        .colliders
        .insert_with_parent(ball, link, &mut world.bodies);
    let joint = world
        .multibody_joints
        .insert(base, link, RevoluteJointBuilder::new(Vector::Z), true)
        .expect("joint");
    // The link's mass properties are left to rapier's first step (no
    // `recompute_mass_properties_from_colliders`): the contact's first step then has no mass
    // matrix and takes the explicit midpoint (see `held_contact_keeps_its_energy`).
    let m_eff = (MASS * R * R + i_com) / (R * R);
    let w = omega_dt / DT;
    let k = w * w * m_eff;
    {
        let (mb, link_id) = world.multibody_joints.get_mut(joint).expect("multibody");
        mb.forward_kinematics(&world.bodies, true);
        mb.update_rigid_bodies(&mut world.bodies, true);
        let dof = mb.link(link_id).expect("link").assembly_id();
        mb.damping_mut()[dof] = 0.0;
        mb.generalized_velocity_mut()[dof] = v0 / R;
    }
    let half = 0.05;
    let pad_body = world
        .bodies
        .insert(RigidBodyBuilder::fixed().translation(Vector::new(
            R,
            BALL - start_depth_m + half,
            0.0,
        )));
    let pad = world.colliders.insert_with_parent(
        ColliderBuilder::cuboid(half, half, half).build(),
        pad_body,
        &mut world.bodies,
    );
    let material = Material {
        name: "linear pad".to_string(),
        kind: MaterialKind::Compliant,
        stiffness_n_per_m: k,
        damping: 0.0,
        exponent: 1.0,
        friction: 0.0,
        restitution: 1.0,
        elastic: None,
    };
    world
        .contacts
        .install(&mut world.colliders, pad, material)
        .expect("compliant pad");
    world.contacts.use_forces_for([link]);
    (world, link, joint, k, m_eff)
}

/// The ball's tangential speed, m/s (from the multibody's generalised velocity).
fn speed(world: &ContactWorld, joint: rapier3d::dynamics::MultibodyJointHandle) -> f64 {
    let (mb, link_id) = world.multibody_joints.get(joint).expect("multibody");
    let dof = mb.link(link_id).expect("link").assembly_id();
    mb.generalized_velocity()[dof] * R
}

#[test]
fn held_contact_keeps_its_energy() {
    // Static deflection 1 mm; the oscillation's amplitude half of it, so it never lifts off.
    let delta_eq = 1e-3;
    let amplitude = 0.5 * delta_eq;
    for omega_dt in [0.5, 1.0, 1.4] {
        let w = omega_dt / DT;
        let (mut world, link, joint, k, m_eff) = rig(omega_dt, delta_eq, amplitude * w);
        let press = k * delta_eq;
        world.bodies[link].add_torque(Vector::new(0.0, 0.0, press * R), true);
        let oscillation = 0.5 * k * amplitude * amplitude;
        // Depth from the ball centre's height: the pad's face is at BALL − δ_eq.
        let energy = |world: &ContactWorld| {
            let v = speed(world, joint);
            // In the coordinate rapier's sub-steps are trapezoidal in: half a sub-step back.
            let depth = world.bodies[link].mass_properties().world_com.y + delta_eq - 0.5 * H * v;
            0.5 * m_eff * v * v + 0.5 * k * depth * depth - press * depth
        };
        // The first step has no mass matrix yet (rapier computes the link's mass properties at
        // its first step), so its force is at the explicit midpoint and nothing is learnt from
        // it; the second has no
        // record of the velocity change the press causes (learnt from the step before). The
        // reference is taken once the pair has both.
        let mut lifted = false;
        for _ in 0..3 {
            lifted |= world.step().is_empty();
        }
        let e_ref = energy(&world);
        let (mut worst, mut kinetic): (f64, f64) = (0.0, 0.0);
        for _ in 0..2000 {
            if world.step().is_empty() {
                lifted = true;
                break;
            }
            worst = worst.max((energy(&world) - e_ref).abs());
            kinetic = kinetic.max(0.5 * m_eff * speed(&world, joint).powi(2));
        }
        println!(
            "ω·dt = {omega_dt}: energy drift {worst:.3e} J of the oscillation's {kinetic:.3e} J \
             ({:.4} %; nominal {oscillation:.3e} J)",
            100.0 * worst / kinetic
        );
        assert!(!lifted, "ω·dt = {omega_dt}: the ball left the pad");
        // The start-up kick changes the amplitude; the oscillation's energy is its largest
        // kinetic energy.
        assert!(
            worst < 1e-3 * kinetic,
            "ω·dt = {omega_dt}: energy drift {:.4} % of the oscillation",
            100.0 * worst / kinetic
        );
    }
}

#[test]
fn link_impact_peak_force() {
    let (mut world, _link, joint, k, m_eff) = rig(0.25, -0.001, V);
    let mut peak: f64 = 0.0;
    let mut touched = false;
    for _ in 0..200 {
        let force: f64 = world.step().iter().map(|s| s.normal_force_n).sum();
        peak = peak.max(force);
        touched |= force > 0.0;
        if touched && force == 0.0 && speed(&world, joint) < 0.0 {
            break;
        }
    }
    assert!(touched, "the ball never reached the pad");
    let expected = V * (k * m_eff).sqrt();
    let err = peak / expected - 1.0;
    println!(
        "impact: peak {peak:.2} N, undamped {expected:.2} N ({:+.2} %)",
        100.0 * err
    );
    assert!(err.abs() < 0.05, "peak force error {err:.4}");
}
