//! The rapier adapter's cost per engine step: `SeaDrive::apply` for one SEA on a pendulum link,
//! the joint's own `step` included, the rapier step itself excluded.
//!
//! Run with `cargo bench -p sea-joint --features rapier --bench drive_apply`. Cases: the
//! williamson1995 preset swinging under a 1 N·m square-wave torque command (backlash band
//! crossings and friction events included), and the ideal joint (no losses, ideal drive and
//! sensors) on the same swing. Subtract `joint_step`'s figure for the same joint to get the
//! coupling alone (mass matrix, prediction, bookkeeping).

use criterion::{criterion_group, criterion_main, Criterion};
use sea_joint::params::DriveMode;
use sea_joint::rapier::{SeaDrive, SingleLinkRig};
use sea_joint::{williamson1995, ActuatorParams, Command, SeaJoint};
use std::time::{Duration, Instant};

fn run_case(c: &mut Criterion, name: &str, p: ActuatorParams) {
    let mut rig = SingleLinkRig::new(0.05, 1.0, 0.1).expect("valid rig");
    let mut drive = SeaDrive::new();
    let sea = SeaJoint::new(p).expect("valid parameters");
    let id = drive
        .attach(
            "joint",
            &rig.world.bodies,
            &mut rig.world.multibody_joints,
            rig.joint,
            rig.axis,
            sea,
        )
        .expect("attachable");
    let mut step: u64 = 0;
    c.bench_function(name, |b| {
        b.iter_custom(|iters| {
            let mut inside = Duration::ZERO;
            for _ in 0..iters {
                // A 1 N·m square wave at 1 Hz keeps the pendulum swinging through every regime.
                let torque_nm = if (step / 500) % 2 == 0 { 1.0 } else { -1.0 };
                if step % 500 == 0 {
                    drive
                        .joint_mut(id)
                        .expect("attached")
                        .set_command(Command::Torque { torque_nm })
                        .expect("finite");
                }
                step += 1;
                let w = &mut rig.world;
                let t0 = Instant::now();
                drive
                    .apply(
                        &w.integration_parameters,
                        &mut w.bodies,
                        &mut w.multibody_joints,
                    )
                    .expect("valid step");
                inside += t0.elapsed();
                w.step();
            }
            inside
        })
    });
}

fn bench(c: &mut Criterion) {
    run_case(c, "drive_apply_1ms/preset", williamson1995());
    let mut ideal = williamson1995().without_losses();
    ideal.sensors.enabled = false;
    ideal.motor.drive = DriveMode::IdealCurrent;
    run_case(c, "drive_apply_1ms/ideal", ideal);
}

criterion_group!(benches, bench);
criterion_main!(benches);
