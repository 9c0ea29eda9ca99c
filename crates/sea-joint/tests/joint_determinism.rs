//! The same actuator, seed and inputs give bit-for-bit the same run, sensor noise included; a
//! different seed gives a different noise sequence.
//!
//! Tolerance: none — determinism is equality of bits.

use sea_joint::{williamson1995, Command, SeaJoint};

fn run(seed: u64) -> Vec<u64> {
    let mut p = williamson1995();
    p.sensors.seed = seed;
    let mut j = SeaJoint::new(p).expect("valid preset");
    let mut out = Vec::new();
    for k in 0..2000 {
        let t = f64::from(k) * 1e-3;
        let cmd = if (t * 2.0).fract() < 0.5 { 1.0 } else { -0.5 };
        j.set_command(Command::Torque { torque_nm: cmd })
            .expect("finite");
        let torque = j
            .step(1e-3, 0.1 * (7.0 * t).sin(), 0.7 * (7.0 * t).cos())
            .expect("valid step");
        out.push(torque.to_bits());
        out.push(j.telemetry().sensed_torque_nm.to_bits());
    }
    out
}

#[test]
fn same_seed_same_bits_other_seed_other_noise() {
    assert_eq!(run(42), run(42));
    assert_ne!(run(42), run(43));
}

/// A coupled run of a free 0.05 kg·m² hinge under a square-wave torque command, set either
/// every step or only when it changes.
fn coupled(every_step: bool) -> Vec<u64> {
    use sea_joint::coupling::{step_one, DofInput, StepSpec};
    let mut j = SeaJoint::new(williamson1995()).expect("valid preset");
    // Steps that differ in their last bits (as a host's accumulated time gives them): the
    // mechanics cache sin/cos of ω·h for an h within 1e-12 of the last, so which copy of the
    // mechanics the prediction uses shows in the last bits.
    let inertia = 0.05;
    let (mut q, mut qd) = (0.0f64, 0.0f64);
    let mut last = None;
    let mut out = Vec::new();
    for k in 0..2000 {
        let dt = 1e-3 * (1.0 + 1e-13 * f64::from(k % 3));
        let t = f64::from(k) * 1e-3;
        let cmd = Command::Torque {
            torque_nm: if (t * 2.0).fract() < 0.5 { 1.0 } else { -0.5 },
        };
        if every_step || last != Some(cmd) {
            j.set_command(cmd).expect("finite");
            last = Some(cmd);
        }
        let dof = DofInput {
            angle_rad: q,
            velocity_rad_s: qd,
            other_dv_rad_s: 0.0,
        };
        let o = step_one(
            &mut j,
            StepSpec {
                dt_s: dt,
                substeps: 4,
            },
            dof,
            1.0 / inertia,
        )
        .expect("valid step");
        qd += o.torque_nm / inertia * dt;
        q += qd * dt;
        out.push(o.torque_nm.to_bits());
    }
    out
}

#[test]
fn setting_the_same_command_again_changes_no_bit() {
    assert_eq!(coupled(true), coupled(false));
}
