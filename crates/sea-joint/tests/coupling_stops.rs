//! A stop (a joint limit the host enforces) in the coupled step: a lossless, passive SEA with a
//! linear spring 200× the thesis's (ω·dt ≈ 0.7 against the 0.05 kg·m² link), pre-twisted by
//! 0.01 rad, on a link that a constant 200 N·m (more than the spring's 93 N·m either way) presses
//! into a wall at `q = 0`; the host (symplectic Euler, one sub-step) stops the link there
//! inelastically. The link cannot move, so the exact motion is the motor side oscillating against
//! a fixed load: the joint's stored energy (motor kinetic + spring) must stay constant and the
//! link at rest.
//!
//! The same wall given as a constraint row (`Coupler::step_with_constraints`, `R = [−1]`, floor
//! 0: how a contact would be given) must give the same result bit for bit.
//!
//! Tolerance. With the stop the joint is stepped with `v̄ = 0` on a load that does not move: the
//! coupled run must be the joint stepped on its own against a fixed load, whose energy error (its
//! own sub-stepping and round-off; measured 6.6e-13 relative over the 2000 steps with this stiff
//! spring) is the reference. The bound is that error plus 1e-12 (round-off of the comparison).
//! Without the stop
//! (`Coupler::step`) the prediction moves the stopped link and the joint books each step's
//! difference as work on it: the test also checks that this error is larger than 1 % (the
//! measured figure, 100 %, is printed), so that the first check can fail.

use sea_joint::coupling::{Coupler, DofInput, DofOutput, DofStop, StepSpec};
use sea_joint::{williamson1995, SeaJoint};

const DT: f64 = 1e-3;
const INERTIA: f64 = 0.05;
const STEPS: usize = 2000;
/// The constant torque pressing the link into the wall, N·m.
const PRESS_NM: f64 = 200.0;

/// Runs the pressed link; returns the largest relative change of the joint's stored energy
/// and the largest link speed.
fn pressed_joint() -> SeaJoint {
    let mut p = williamson1995().without_losses().passive();
    p.gearbox.backlash_rad = 0.0;
    p.spring.stiffness_positive_nm_per_rad *= 200.0;
    p.spring.stiffness_negative_nm_per_rad = p.spring.stiffness_positive_nm_per_rad;
    let mut joint = SeaJoint::new(p).expect("valid");
    // Twisted so that the spring pushes the link (+) into the wall.
    joint.reset(0.0, 0.0, 0.01, 0.0).expect("finite");
    joint
}

/// The joint on a load held fixed at 0: the largest relative change of its stored energy.
fn fixed_load() -> f64 {
    let mut joint = pressed_joint();
    let e0 = joint.stored_energy_j();
    let mut worst = 0.0f64;
    for _ in 0..STEPS {
        joint.step(DT, 0.0, 0.0).expect("step");
        worst = worst.max(((joint.stored_energy_j() - e0) / e0).abs());
    }
    worst
}

/// How the wall is given to the coupling.
#[derive(Clone, Copy, PartialEq)]
enum Wall {
    /// Not at all (`Coupler::step`).
    Unknown,
    /// As a stop on the DOF.
    Stop,
    /// As a constraint row `R = [−1]` with floor 0 (`−q̇ ≥ 0`), as a contact would be given.
    Row,
}

fn run(wall: Wall) -> (f64, f64) {
    let mut joints = [pressed_joint()];
    let e0 = joints[0].stored_energy_j();
    let (mut q, mut qd) = (0.0f64, 0.0f64);
    let mut coupler = Coupler::new();
    let spec = StepSpec {
        dt_s: DT,
        substeps: 1,
    };
    let mut out = [DofOutput::default()];
    let (mut worst, mut fastest) = (0.0f64, 0.0f64);
    for _ in 0..STEPS {
        let dof = DofInput {
            angle_rad: q,
            velocity_rad_s: qd,
            other_dv_rad_s: DT * PRESS_NM / INERTIA,
        };
        let on_wall = q >= 0.0;
        let stop = [if on_wall {
            DofStop::Upper
        } else {
            DofStop::Free
        }];
        let (row, floor): (&[f64], &[f64]) = if on_wall {
            (&[-1.0], &[0.0])
        } else {
            (&[], &[])
        };
        let (stops, rows, floors): (&[DofStop], &[f64], &[f64]) = match wall {
            Wall::Unknown => (&[], &[], &[]),
            Wall::Stop => (&stop, &[], &[]),
            Wall::Row => (&[], row, floor),
        };
        coupler
            .step_with_constraints(
                spec,
                &mut joints[..],
                &[dof],
                Some(&[1.0 / INERTIA]),
                stops,
                rows,
                floors,
                &mut out,
            )
            .expect("step");
        // The host: symplectic Euler, the wall an inelastic one-sided stop at q = 0.
        qd += DT * (out[0].torque_nm + PRESS_NM) / INERTIA;
        if q >= 0.0 && qd > 0.0 {
            qd = 0.0;
        }
        q += DT * qd;
        let e = joints[0].stored_energy_j() + 0.5 * INERTIA * qd * qd;
        worst = worst.max(((e - e0) / e0).abs());
        fastest = fastest.max(qd.abs());
    }
    (worst, fastest)
}

#[test]
fn a_link_pressed_on_a_stop_keeps_the_joints_energy() {
    let reference = fixed_load();
    let (with, speed) = run(Wall::Stop);
    let (as_row, _) = run(Wall::Row);
    let (without, _) = run(Wall::Unknown);
    println!(
        "relative energy error: fixed load {reference:.3e}, with the stop {with:.3e}, \
         without {without:.3e}"
    );
    assert!(
        with <= reference + 1e-12,
        "with the stop the energy moved by {with:.3e} (fixed load: {reference:.3e})"
    );
    assert!(speed == 0.0, "the link moved at {speed} rad/s");
    // A stop is the row −q̇ ≥ 0: the same arithmetic.
    assert_eq!(
        with, as_row,
        "the wall as a row differs from the wall as a stop"
    );
    assert!(
        without > 1e-2,
        "without the stop the error is only {without:.3e}"
    );
}
