//! One joint's `step` per 1 ms controller tick: the cost an engine pays per SEA per step.
//!
//! Run with `cargo bench -p sea-joint --bench joint_step`. Cases: the full williamson1995 preset
//! with its sensor noise on, the same with the noise off, the preset with one internal sub-step
//! per 1 ms tick (`integrator.max_substep_s` = 1 ms), and the ideal case (ideal current drive,
//! ideal sensors, no losses), and the preset through `coupling::step_one` (the energy-consistent
//! coupled step a host without rapier calls: the joint's step plus its prediction). The load
//! swings sinusoidally (±0.05 rad at 2 Hz) so every regime is visited; its angles and velocities
//! come from a table of one second, so the timing holds no libm call of the benchmark's own.
//!
//! Each joint restarts (`SeaJoint::reset`) every 100 s of simulated time, as a scenario would:
//! criterion runs millions of steps, and a joint's `f64` clock summed over hours of 1 ms steps
//! drifts off the controller's ticks by more than the joint's 1 ns tolerance, after which every
//! step ends beside a tick and splits a sub-step (correct, only slower: see docs/performance.md).

use criterion::{criterion_group, criterion_main, Criterion};
use sea_joint::coupling::{self, DofInput, StepSpec};
use sea_joint::params::DriveMode;
use sea_joint::{williamson1995, ActuatorParams, Command, SeaJoint};
use std::hint::black_box;

/// Steps in the input table: one second at 1 ms.
const TABLE: usize = 1000;
/// Steps between restarts: 100 s.
const RESTART: usize = 100_000;

/// The load's angle (rad) and velocity (rad/s) at each step of one second.
fn load_table() -> Vec<(f64, f64)> {
    let w = std::f64::consts::TAU * 2.0;
    (0..TABLE)
        .map(|k| {
            let t = k as f64 * 1e-3;
            (0.05 * (w * t).sin(), 0.05 * w * (w * t).cos())
        })
        .collect()
}

/// The benchmark's joint: commanded, and restarted every [`RESTART`] steps.
struct Bench {
    joint: SeaJoint,
    table: Vec<(f64, f64)>,
    k: usize,
}

impl Bench {
    fn new(p: ActuatorParams) -> Self {
        let mut joint = SeaJoint::new(p).expect("valid preset");
        joint
            .set_command(Command::Torque { torque_nm: 1.0 })
            .expect("finite");
        Self {
            joint,
            table: load_table(),
            k: 0,
        }
    }

    /// The next step's load state, restarting the joint when its time has come.
    fn next(&mut self) -> (f64, f64) {
        if self.k == RESTART {
            self.k = 0;
            let (q, qd) = self.table[0];
            self.joint.reset(q, qd, 0.0, qd).expect("finite");
        }
        let input = self.table[self.k % TABLE];
        self.k += 1;
        input
    }
}

fn run_case(c: &mut Criterion, name: &str, p: ActuatorParams) {
    let mut bench = Bench::new(p);
    c.bench_function(name, |b| {
        b.iter(|| {
            let (angle, vel) = bench.next();
            black_box(
                bench
                    .joint
                    .step(black_box(1e-3), angle, vel)
                    .expect("valid step"),
            )
        })
    });
}

fn coupled_case(c: &mut Criterion, name: &str, p: ActuatorParams) {
    let mut bench = Bench::new(p);
    let spec = StepSpec {
        dt_s: 1e-3,
        substeps: 1,
    };
    c.bench_function(name, |b| {
        b.iter(|| {
            let (angle_rad, velocity_rad_s) = bench.next();
            let dof = DofInput {
                angle_rad,
                velocity_rad_s,
                other_dv_rad_s: 0.0,
            };
            black_box(
                coupling::step_one(&mut bench.joint, black_box(spec), dof, 20.0)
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
