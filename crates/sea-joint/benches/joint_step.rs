//! One joint's `step` per 1 ms controller tick: the cost an engine pays per SEA per step.
//!
//! Run with `cargo bench -p sea-joint --bench joint_step`. Cases: the full williamson1995 preset
//! with its sensor noise on, the same with the noise off, the preset with one internal sub-step
//! per 1 ms tick (`integrator.max_substep_s` = 1 ms), and the ideal case (ideal current drive,
//! ideal sensors, no losses), and the preset through `coupling::step_one` (the energy-consistent
//! coupled step a host without rapier calls: the joint's step plus its prediction). The load
//! swings sinusoidally so every regime is visited.

use criterion::{criterion_group, criterion_main, Criterion};
use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::params::DriveMode;
use sea_joint::{williamson1995, ActuatorParams, Command, SeaJoint};
use std::hint::black_box;

fn run_case(c: &mut Criterion, name: &str, p: ActuatorParams) {
    let mut j = SeaJoint::new(p).expect("valid preset");
    j.set_command(Command::Torque { torque_nm: 1.0 })
        .expect("finite");
    let mut t: f64 = 0.0;
    c.bench_function(name, |b| {
        b.iter(|| {
            let w = 12.0;
            let angle = 0.05 * (w * t).sin();
            let vel = 0.05 * w * (w * t).cos();
            t += 1e-3;
            black_box(j.step(black_box(1e-3), angle, vel).expect("valid step"))
        })
    });
}

fn coupled_case(c: &mut Criterion, name: &str, p: ActuatorParams) {
    let mut j = SeaJoint::new(p).expect("valid preset");
    j.set_command(Command::Torque { torque_nm: 1.0 })
        .expect("finite");
    let spec = StepSpec {
        dt_s: 1e-3,
        substeps: 1,
    };
    let mut t: f64 = 0.0;
    c.bench_function(name, |b| {
        b.iter(|| {
            let w = 12.0;
            let dof = DofInput {
                angle_rad: 0.05 * (w * t).sin(),
                velocity_rad_s: 0.05 * w * (w * t).cos(),
                other_dv_rad_s: 0.0,
            };
            t += 1e-3;
            black_box(
                coupling::step_one(&mut j, black_box(spec), dof, 20.0)
                    .expect("valid step")
                    .torque_nm,
            )
        })
    });
}

fn bench(c: &mut Criterion) {
    run_case(c, "joint_step_1ms/preset_noise_on", williamson1995());
    let mut quiet = williamson1995();
    quiet.sensors.torque.noise_v_rms = 0.0;
    run_case(c, "joint_step_1ms/preset_noise_off", quiet);
    let mut coarse = williamson1995();
    coarse.integrator.max_substep_s = 1e-3;
    run_case(c, "joint_step_1ms/preset_substep_1ms", coarse);
    let mut ideal = williamson1995().without_losses();
    ideal.sensors.enabled = false;
    ideal.motor.drive = DriveMode::IdealCurrent;
    run_case(c, "joint_step_1ms/ideal", ideal);
    coupled_case(
        c,
        "joint_step_1ms/preset_coupled_step_one",
        williamson1995(),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
