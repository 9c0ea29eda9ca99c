//! The per-step path allocates nothing once its buffers have grown to the run's largest need,
//! counted by `stats_alloc`'s instrumented global allocator.
//!
//! What must allocate nothing: one SEA joint's `step`; on the arm of the aluminium strike, the
//! compliant contacts' force pass and the SEA drive (`SeaDrive::apply`: six joints and the
//! coupling) inside the world's step, and the runner's metrics and series observers. rapier's
//! own pipeline step allocates (in rapier 0.36 about 19 blocks a step: its multibody mass
//! matrices and solver buffers are fresh `DMatrix`es), and so does its change tracking the first
//! time a step a body is taken mutably (`RigidBodySet::get_mut` pushes the handle onto a list the
//! pipeline takes away each step) — which the drive must do to put its torques on the links. So
//! the test takes every link mutably once before the drive runs (the same marks the drive would
//! set) and counts what the drive itself allocates; rapier's count is printed, not asserted: it
//! is rapier's, outside this workspace. The plate is Hertzian aluminium, built as a rounded box:
//! in the steps where a link comes within the contacts' participation band of it, parry computes
//! the pair's manifold, and for a rounded box or a cylinder it does so by GJK and EPA, whose
//! polytope it allocates afresh each call (measured: 1 to 9 blocks a step, in 12 of 1500 steps
//! here); the force pass is held to none in every other step, and its count in those is printed.
//! The runner's step is held to no more than the world's parts add up to, in the steps before
//! either world touches the plate. The count is global (all threads), so this binary holds one
//! test.

use arm_sim::scenario::load_scenario;
use arm_sim::sim::{ArmWorld, Measurements, Observer, Runner, SeriesRecorder, SimError, Variant};
use rapier3d::parry::bounding_volume::BoundingVolume;
use stats_alloc::{Region, StatsAlloc, INSTRUMENTED_SYSTEM};
use std::alloc::System;

#[global_allocator]
static GLOBAL: &StatsAlloc<System> = &INSTRUMENTED_SYSTEM;

/// Allocations and reallocations since `region` began.
fn count(region: &Region<'_, System>) -> usize {
    let c = region.change();
    c.allocations + c.reallocations
}

/// Allocations and reallocations `f` made.
fn allocations<R>(f: impl FnOnce() -> R) -> (R, usize) {
    let region = Region::new(GLOBAL);
    let r = f();
    (r, count(&region))
}

#[test]
fn the_per_step_path_allocates_nothing() {
    // One joint.
    let mut j = sea_joint::SeaJoint::new(sea_joint::williamson1995()).expect("preset");
    j.set_command(sea_joint::Command::Torque { torque_nm: 1.0 })
        .expect("finite");
    let ((), n) = allocations(|| {
        for k in 0..5000 {
            let t = k as f64 * 1e-3;
            j.step(1e-3, 0.05 * (12.0 * t).sin(), 0.6 * (12.0 * t).cos())
                .expect("step");
        }
    });
    assert_eq!(n, 0, "allocations in 5000 joint steps");

    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let scenario =
        load_scenario(&root.join("scenarios/strike_aluminium.toml")).expect("shipped scenario");
    // The strike touches the plate at about 0.85 s and presses on it from 1 s: by 1.5 s every
    // buffer has met its largest need.
    let warm_up = 1500;

    // The runner as `arm-sim run` steps it (no log): its step, and its observers.
    let mut runner = Runner::new(&scenario, Variant::Sea, None).expect("world");
    let steps = runner.steps();
    let mut measurements = Measurements::new(runner.world(), runner.dt_s(), steps);
    let mut series = SeriesRecorder::new(runner.world(), steps);
    let (mut in_advance, mut in_observers) = (0, 0);
    // Steps in which neither world below touches the plate (the strike touches it at about
    // 0.85 s, the arm left to fall at about 1.58 s), where the runner's step and the world's
    // parts run the same code with no manifold of parry's: from 0.3 s to 0.8 s.
    const EARLY: std::ops::Range<u64> = 300..800;
    let (mut early_advance, mut early_parts) = (0, 0);
    for k in 0..steps {
        let r = &mut runner;
        let (frame, n) = allocations(move || r.advance().expect("step").expect("not done"));
        let ((), m) = allocations(|| {
            measurements.observe(&frame).expect("observe");
            series.observe(&frame).expect("observe");
        });
        if k >= warm_up {
            in_advance += n;
            in_observers += m;
        }
        if EARLY.contains(&k) {
            early_advance += n;
        }
    }
    assert_eq!(in_observers, 0, "the observers allocated");

    // The same world's step taken apart: the contacts' force pass runs before the closure, the
    // drive inside it, rapier after it. The joints hold the start pose (their commands are off:
    // the springs and gravity move the arm), so the world differs from the runner's, but every
    // part is the same code.
    let mut world =
        ArmWorld::build(&scenario, Variant::Sea, scenario.scenario.world.dt_s).expect("world");
    let links: Vec<_> = world.links.iter().map(|(_, h)| *h).collect();
    let plate = world.surfaces[0].collider;
    let (mut in_contacts, mut in_drive, mut in_rapier) = (0, 0, 0);
    let (mut touching_steps, mut in_contacts_touching) = (0, 0);
    for k in 0..steps {
        // Whether a link is within the contacts' participation band of the (Hertzian, rounded)
        // plate: parry then computes the pair's manifold, and for a rounded box or a cylinder it
        // does so by GJK and EPA, whose polytope parry allocates afresh each call.
        let band = world.physics.contacts.participation_gap_m();
        let plate_box = world.physics.colliders[plate].compute_aabb().loosened(band);
        let touching = world.physics.colliders.iter().any(|(h, c)| {
            h != plate
                && c.parent().is_some_and(|b| links.contains(&b))
                && c.compute_aabb().intersects(&plate_box)
        });
        let drive = &mut world.drive;
        let region = Region::new(GLOBAL);
        let (mut contacts, mut driven) = (0, 0);
        world
            .physics
            .step_with(|params, bodies, multibody_joints| {
                contacts = count(&region);
                // rapier's change tracking, paid here rather than inside the drive.
                for &h in &links {
                    let _ = bodies.get_mut(h);
                }
                let (r, n) = allocations(|| drive.apply(params, bodies, multibody_joints));
                driven = n;
                r.map_err(SimError::from)
            })
            .expect("step");
        let total = count(&region);
        if EARLY.contains(&k) {
            early_parts += total;
        }
        if k >= warm_up && touching {
            touching_steps += 1;
            in_contacts_touching += contacts;
        }
        if k >= warm_up && !touching {
            in_contacts += contacts;
            in_drive += driven;
            in_rapier += total - contacts - driven;
        }
    }
    let counted = (steps - warm_up) as usize;
    println!(
        "allocations in {counted} steps after the warm-up: runner step {in_advance}, of which \
         (in the world stepped apart) contacts {in_contacts}, SEA drive {in_drive}, rapier \
         {in_rapier}; observers {in_observers}; contacts in the {touching_steps} steps with a \
         link at the plate (parry's manifolds) {in_contacts_touching}"
    );
    assert_eq!(
        in_contacts, 0,
        "the compliant contacts' force pass allocated"
    );
    assert_eq!(in_drive, 0, "the SEA drive allocated");
    // What the runner adds to the world's step (timeline, gravity compensation, surface
    // forces) allocates nothing either: its step costs no more than the world's parts, compared
    // where neither world is in contact (in contact the two worlds' parry manifolds differ).
    assert!(
        early_advance <= early_parts,
        "the runner's step allocated {early_advance} times in steps {EARLY:?}, the world's parts \
         {early_parts}"
    );
}
