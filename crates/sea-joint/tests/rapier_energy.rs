//! Energy consistency of the rapier coupling.
//!
//! Property: a link on a revolute multibody joint, oscillating against a lossless SEA spring
//! (every loss off, no gravity, controller off, ideal current drive, sensors off: the
//! `ideal_passive` recipe, backlash kept), keeps its total energy — the link's kinetic energy
//! from rapier's generalised velocity plus `SeaJoint::stored_energy_j()` — over 10 s at
//! `dt` = 1 ms with rapier's default 4 sub-steps.
//!
//! Tolerances. The brief's limits are 0.5 % for the thesis spring (ω·dt ≈ 0.05 for the coupled
//! mode of 0.05 kg·m² against 0.03 kg·m² on 45.65 N·m/rad) and 5 % for a spring 200× stiffer
//! (ω·dt ≈ 0.7). The coupling is the trapezoidal rule solved on a model of the joint, exact for
//! a lossless linear pair, so what is left is round-off and the model's error. rapier's angle is
//! `f64`: each step moves the spring's end by ~1e-16·|q| at random, a relative energy noise of
//! ~2e-14 over 10⁴ steps, far below what is measured; the rest is the model's second-order miss
//! of rapier's sub-stepped step (it grows as (ω·dt)²: ×190 from the thesis spring to the 200×
//! one, against (0.7/0.05)² ≈ 196). The model is the joint's own closed-form mechanics, so it
//! has no integration error of its own (with velocity Verlet in the model the stiff drift was
//! 9e-3, with Runge–Kutta 3.7e-5). Measured: 1.0e-9 (thesis spring), 1.9e-7 (200×), 8.9e-9
//! (200×, 2 s at 8 sub-steps), 1.8e-9 (two SEAs on one chain); with rapier's `f32` build, whose
//! angles set the floor then, 5.1e-6, 4.0e-5 and 1.1e-5 (thesis, 200×, two SEAs).
//! The tests assert the brief's limits and, to catch regressions, about ten times the measured
//! drift (1e-8, 2e-6, 1e-7, 2e-8). The explicit coupling is checked to lose more than 5 % in
//! 2 s, to show what the implicit one fixes. The two-mass period is checked to 1e-3 (the
//! trapezoidal rule's phase error is (ω·dt)²/12 ≈ 2e-4; measured 7.6e-5).
//!
//! With every loss on (the full thesis preset: friction with stiction, gearbox efficiency,
//! voltage drive, sensors, controller on but `Command::Off`) a pendulum under gravity may only
//! lose energy: link kinetic + gravity + SEA stored + winding magnetic energy, less the
//! electrical energy the drive put in, never rises by more than the coupling's error at a
//! stiction or band event — measured at 1.4e-9 J in one step on a 1 J swing (5e-9 J with
//! rapier's `f32` build), and never above the start over the run. The test allows
//! 1e-5 J per step and 1e-4 J in all, and checks that the losses took at least half the swing.
mod support;

use rapier3d::dynamics::{
    JointAxis, MassProperties, MultibodyJointHandle, RevoluteJointBuilder, RigidBodyBuilder,
};
use rapier3d::math::Vector;
use rapier3d::pipeline::PhysicsWorld;
use sea_joint::params::ActuatorParams;
use sea_joint::rapier::{AttachmentId, Coupling, SeaDrive, SingleLinkRig};
use sea_joint::{williamson1995, Command, SeaJoint};

/// The link's inertia about the joint, kg·m², as rapier stores it.
const LINK_INERTIA: f64 = 0.05;
/// Initial spring twist, rad.
const TWIST: f64 = 0.05;

struct Run {
    final_drift: f64,
    max_drift: f64,
    max_speed: f64,
    /// Times the link velocity changed sign, s.
    reversals: Vec<f64>,
    /// The drive's `(prediction_fallbacks, prediction_unconverged)`.
    counters: (u64, u64),
}

fn passive(stiffness_factor: f64, backlash: bool) -> ActuatorParams {
    let mut p = support::ideal_passive();
    p.spring.stiffness_positive_nm_per_rad *= stiffness_factor;
    p.spring.stiffness_negative_nm_per_rad *= stiffness_factor;
    if !backlash {
        p.gearbox.backlash_rad = 0.0;
    }
    p
}

fn oscillate(params: ActuatorParams, coupling: Coupling, seconds: f64) -> Run {
    let run = oscillate_with(params, coupling, seconds, |_, _| {});
    // No fallback; backlash band crossings included, every prediction converges.
    assert_eq!(run.counters, (0, 0));
    run
}

/// [`oscillate`], with `setup` run on the rig and the drive after attaching, and the drive's
/// counters returned rather than checked.
fn oscillate_with(
    params: ActuatorParams,
    coupling: Coupling,
    seconds: f64,
    setup: impl FnOnce(&mut SingleLinkRig, &mut SeaDrive),
) -> Run {
    let half_band = 0.5 * params.gearbox.backlash_rad;
    let mut sea = SeaJoint::new(params).expect("valid params");
    sea.reset(0.0, 0.0, TWIST + half_band, 0.0).expect("finite");
    let mut rig = SingleLinkRig::new(LINK_INERTIA, 1.0, 0.0).expect("rig");
    rig.world.gravity = Vector::ZERO;
    let mut drive = SeaDrive::new();
    drive.set_coupling(coupling);
    let id = drive
        .attach(
            "oscillator",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            sea,
        )
        .expect("attach");
    setup(&mut rig, &mut drive);
    let j = LINK_INERTIA;
    let energy = |rig: &SingleLinkRig, drive: &SeaDrive| {
        let w = rig.velocity_rad_s();
        0.5 * j * w * w + drive.joint(id).expect("attached").stored_energy_j()
    };
    let e0 = energy(&rig, &drive);
    let mut run = Run {
        final_drift: 0.0,
        max_drift: 0.0,
        max_speed: 0.0,
        reversals: Vec::new(),
        counters: (0, 0),
    };
    let steps = (seconds / 1e-3).round() as usize;
    let mut prev_w = 0.0;
    for i in 0..steps {
        rig.step(&mut drive).expect("step");
        let drift = (energy(&rig, &drive) - e0) / e0;
        run.final_drift = drift;
        run.max_drift = run.max_drift.max(drift.abs());
        let w = rig.velocity_rad_s();
        run.max_speed = run.max_speed.max(w.abs());
        if prev_w != 0.0 && w * prev_w < 0.0 {
            // Linear interpolation of the sign change inside the step.
            let t = (i as f64 + prev_w / (prev_w - w)) * 1e-3;
            run.reversals.push(t);
        }
        prev_w = w;
    }
    run.counters = (drive.prediction_fallbacks(), drive.prediction_unconverged());
    run
}

#[test]
fn thesis_spring_conserves_energy_within_half_percent() {
    let run = oscillate(passive(1.0, true), Coupling::Implicit, 10.0);
    println!(
        "thesis spring, 10 s: final drift {:.3e}, max |drift| {:.3e}, peak link speed {:.3} rad/s",
        run.final_drift, run.max_drift, run.max_speed
    );
    assert!(
        run.max_speed > 0.5,
        "the link must swing: {}",
        run.max_speed
    );
    assert!(
        run.max_drift < 5e-3,
        "brief: 0.5 %, got {:.3e}",
        run.max_drift
    );
    assert!(
        run.max_drift < 1e-8,
        "regression bound, got {:.3e}",
        run.max_drift
    );
}

#[test]
fn spring_200x_stiffer_stays_bounded() {
    let run = oscillate(passive(200.0, true), Coupling::Implicit, 10.0);
    println!(
        "200x spring, 10 s: final drift {:.3e}, max |drift| {:.3e}, peak link speed {:.3} rad/s",
        run.final_drift, run.max_drift, run.max_speed
    );
    assert!(
        run.max_speed > 5.0,
        "the link must swing: {}",
        run.max_speed
    );
    assert!(
        run.max_drift < 5e-2,
        "brief: 5 %, got {:.3e}",
        run.max_drift
    );
    assert!(
        run.max_drift < 2e-6,
        "regression bound, got {:.3e}",
        run.max_drift
    );
}

#[test]
fn a_body_asking_for_more_substeps_sets_the_drives_count() {
    // A free body elsewhere in the scene asks for 4 more sub-steps: rapier then takes 8 for the
    // whole scene (one solve group with multibodies), and the drive counts them
    // (`solver_substeps`). Told the 4 the link alone would give, it drifts more.
    let busier = |rig: &mut SingleLinkRig| {
        rig.world.bodies.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(10.0, 0.0, 0.0))
                .additional_mass(1.0)
                .can_sleep(false)
                .additional_solver_iterations(4),
        );
    };
    let counted = oscillate_with(passive(200.0, true), Coupling::Implicit, 2.0, |rig, _| {
        busier(rig)
    });
    let told_four = oscillate_with(
        passive(200.0, true),
        Coupling::Implicit,
        2.0,
        |rig, drive| {
            busier(rig);
            drive.set_substeps(Some(4));
        },
    );
    println!(
        "200x spring, 2 s, 8 rapier sub-steps: max |drift| {:.3e} counted, {:.3e} told 4",
        counted.max_drift, told_four.max_drift
    );
    assert_eq!(counted.counters, (0, 0));
    assert!(counted.max_drift < 1e-7, "got {:.3e}", counted.max_drift);
    assert!(told_four.max_drift > 10.0 * counted.max_drift);
}

#[test]
fn explicit_coupling_loses_energy() {
    let run = oscillate(passive(1.0, true), Coupling::Explicit, 2.0);
    println!(
        "explicit coupling, thesis spring, 2 s: final drift {:.3e}",
        run.final_drift
    );
    assert!(run.final_drift < -0.05, "got {:.3e}", run.final_drift);
}

#[test]
fn two_mass_period_matches_theory() {
    let p = passive(1.0, false);
    let jm = p.reflected_inertia_kg_m2();
    let jl = LINK_INERTIA;
    let w = |k: f64| (k * (1.0 / jl + 1.0 / jm)).sqrt();
    // Half a period on each side of the bilinear spring.
    let period = std::f64::consts::PI
        * (1.0 / w(p.spring.stiffness_positive_nm_per_rad)
            + 1.0 / w(p.spring.stiffness_negative_nm_per_rad));
    let run = oscillate(p, Coupling::Implicit, 3.0);
    let r = &run.reversals;
    assert!(r.len() > 10, "too few reversals: {}", r.len());
    // Reversals alternate between the two sides; a full period spans two of them.
    let n = (r.len() - 1) / 2 * 2;
    let measured = (r[n] - r[0]) / (n / 2) as f64;
    let err = (measured - period) / period;
    println!("two-mass period: measured {measured:.6} s, theory {period:.6} s, error {err:.2e}");
    assert!(err.abs() < 1e-3, "period error {err:.3e}");
}

/// Two coaxial links about world Z, each on a revolute multibody joint driven by its own SEA:
/// base —(SEA 1)— link 1 —(SEA 2)— link 2. Checks the coupled prediction of one multibody.
#[test]
fn two_seas_on_one_chain_conserve_energy() {
    let (j1, j2) = (0.04f64, 0.02f64);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1e-3;
    let base = world.insert_body(RigidBodyBuilder::fixed());
    let link = |world: &mut PhysicsWorld, j: f64| {
        let body = RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(Vector::ZERO, 1.0, Vector::splat(j)));
        let h = world.insert_body(body);
        world.bodies[h].recompute_mass_properties_from_colliders(&world.colliders);
        h
    };
    let l1 = link(&mut world, j1);
    let l2 = link(&mut world, j2);
    let joint = RevoluteJointBuilder::new(Vector::Z);
    let h1: MultibodyJointHandle = world
        .multibody_joints
        .insert(base, l1, joint, true)
        .expect("joint 1");
    let h2 = world
        .multibody_joints
        .insert(l1, l2, joint, true)
        .expect("joint 2");
    let mut drive = SeaDrive::new();
    let mut attach = |name: &str, h, twist: f64| -> AttachmentId {
        let p = passive(1.0, true);
        let half_band = 0.5 * p.gearbox.backlash_rad;
        let mut sea = SeaJoint::new(p).expect("valid");
        sea.reset(0.0, 0.0, twist + half_band.copysign(twist), 0.0)
            .expect("finite");
        drive
            .attach(
                name,
                &world.bodies,
                &mut world.multibody_joints,
                h,
                JointAxis::AngX,
                sea,
            )
            .expect("attach")
    };
    let a1 = attach("shoulder", h1, 0.04);
    let a2 = attach("elbow", h2, -0.03);
    let velocity = |world: &PhysicsWorld, h| {
        let (mb, id) = world.multibody_joints.get(h).expect("joint");
        mb.joint_velocity(mb.link(id).expect("link"))[0]
    };
    let energy = |world: &PhysicsWorld, drive: &SeaDrive| {
        let (w1, w2) = (velocity(world, h1), velocity(world, h2));
        let kinetic = 0.5 * j1 * w1 * w1 + 0.5 * j2 * (w1 + w2).powi(2);
        let stored = |a| drive.joint(a).expect("attached").stored_energy_j();
        kinetic + stored(a1) + stored(a2)
    };
    let e0 = energy(&world, &drive);
    let mut max_drift: f64 = 0.0;
    let mut max_speed: f64 = 0.0;
    for _ in 0..5000 {
        support::step_world(&mut drive, &mut world);
        max_drift = max_drift.max(((energy(&world, &drive) - e0) / e0).abs());
        max_speed = max_speed.max(velocity(&world, h2).abs());
    }
    println!("two SEAs on a chain, 5 s: max |drift| {max_drift:.3e}, peak speed {max_speed:.3}");
    assert!(max_speed > 0.5);
    assert!(max_drift < 5e-3, "brief: 0.5 %, got {max_drift:.3e}");
    assert!(max_drift < 2e-8, "regression bound, got {max_drift:.3e}");
}

#[test]
fn full_preset_pendulum_only_loses_energy() {
    let mut sea = SeaJoint::new(williamson1995()).expect("valid");
    sea.set_command(Command::Off).expect("finite");
    // 1 kg at 0.1 m, released horizontal.
    let mut rig = SingleLinkRig::new(LINK_INERTIA, 1.0, 0.1).expect("rig");
    let mut drive = SeaDrive::new();
    let id = drive
        .attach(
            "pendulum",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            sea,
        )
        .expect("attach");
    let g = -rig.world.gravity.y;
    let energy = |rig: &SingleLinkRig, drive: &SeaDrive| {
        let (w, q) = (rig.velocity_rad_s(), rig.angle_rad());
        let j = drive.joint(id).expect("attached");
        0.5 * LINK_INERTIA * w * w + g * 0.1 * q.sin() + j.stored_energy_j() + j.magnetic_energy_j()
            - j.energy().electrical_input_j
    };
    let e0 = energy(&rig, &drive);
    let (mut prev, mut max_rise, mut max_step_rise) = (e0, 0.0f64, 0.0f64);
    for _ in 0..5000 {
        rig.step(&mut drive).expect("step");
        let e = energy(&rig, &drive);
        max_rise = max_rise.max(e - e0);
        max_step_rise = max_step_rise.max(e - prev);
        prev = e;
    }
    println!(
        "full preset pendulum, 5 s: energy {e0:.4} -> {prev:.4} J, largest rise over start \
         {max_rise:.2e} J, largest rise in one step {max_step_rise:.2e} J"
    );
    assert!(
        prev < e0 - 0.5,
        "the losses must take most of the swing: {prev}"
    );
    assert!(max_step_rise < 1e-5, "{max_step_rise:.3e}");
    assert!(max_rise < 1e-4, "{max_rise:.3e}");
}
