//! The coupled step across the nonlinear events: backlash and stiction.
//!
//! Property 1 (backlash, energy). A lossless, passive SEA with the preset's 0.5° backlash on a
//! free 0.05 kg·m² hinge that the host integrates by symplectic Euler (one sub-step, as
//! MuJoCo's Euler integrator does), link at 2 rad/s, motor at rest, 10 s at 1 ms: the total
//! energy (link kinetic + the joint's stored energy, at the joint's shifted load angle) stays
//! within 1e-6 of its start. The scheme is exact for the linear spring and the free band; what
//! is left is each band crossing inside a step, where the torque is not affine in `v̄` and
//! Newton's secants stop at the 1e-12 residual (the issue measured 2.5e-10 for this case in
//! MuJoCo). The naive loop on the same host, `step(dt, q, q̇)`, must lose more than 1 % (the
//! issue measured 36.5 %), which is what makes this test able to fail.
//!
//! Property 2 (stiction and friction, passivity). The preset's losses on (friction with
//! stiction, gearbox efficiency, spring damping and hysteresis), passive, the link pushed by a
//! constant torque below what stiction holds: the total energy, less the work of the constant
//! torque, may only fall (up to 1e-9 J per step, far below the 1e-3 J the losses take), the
//! motor side ends stuck and does not move over the last second, and no prediction is left unconverged.

use sea_joint::coupling::{self, DofInput, DofOutput, StepSpec};
use sea_joint::{williamson1995, SeaJoint};

const INERTIA: f64 = 0.05;
const DT: f64 = 1e-3;

struct Hinge {
    q: f64,
    qd: f64,
}

impl Hinge {
    fn step(&mut self, torque: f64) {
        self.qd += DT * torque / INERTIA;
        self.q += DT * self.qd;
    }
}

/// The energy of link and joint; the joint's load angle is the shifted `q̂` in the coupled
/// loop and `q` in the naive one, and its stored energy is taken at the angle it last saw.
fn energy(h: &Hinge, j: &SeaJoint) -> f64 {
    0.5 * INERTIA * h.qd * h.qd + j.stored_energy_j()
}

fn lossless_drift(coupled: bool, seconds: f64) -> f64 {
    let p = williamson1995().without_losses().passive();
    assert!(p.gearbox.backlash_rad > 0.0);
    let mut joint = SeaJoint::new(p).expect("valid");
    let mut hinge = Hinge { q: 0.0, qd: 2.0 };
    let shift = if coupled { 0.5 * DT * hinge.qd } else { 0.0 };
    joint
        .reset(hinge.q - shift, hinge.qd, 0.0, 0.0)
        .expect("finite");
    let e0 = energy(&hinge, &joint);
    let spec = StepSpec {
        dt_s: DT,
        substeps: 1,
    };
    let steps = (seconds / DT).round() as usize;
    let mut worst: f64 = 0.0;
    for _ in 0..steps {
        let torque = if coupled {
            let dof = DofInput {
                angle_rad: hinge.q,
                velocity_rad_s: hinge.qd,
                other_dv_rad_s: 0.0,
            };
            coupling::step_one(&mut joint, spec, dof, 1.0 / INERTIA)
                .expect("coupled step")
                .torque_nm
        } else {
            joint.step(DT, hinge.q, hinge.qd).expect("step")
        };
        hinge.step(torque);
        worst = worst.max((energy(&hinge, &joint) - e0).abs() / e0);
    }
    worst
}

#[test]
fn coupled_backlash_keeps_energy_and_the_naive_loop_does_not() {
    let coupled = lossless_drift(true, 10.0);
    let naive = lossless_drift(false, 10.0);
    eprintln!("10 s drift: coupled {coupled:e}, naive {naive:e}");
    assert!(coupled < 1e-6, "coupled drift {coupled:e}");
    assert!(
        naive > 1e-2,
        "naive drift {naive:e}: the test could not fail"
    );
}

#[test]
fn stiction_holds_a_pushed_link_and_friction_only_takes_energy() {
    let p = williamson1995().passive();
    assert!(p.friction.stiction_nm > 0.0);
    let mut joint = SeaJoint::new(p.clone()).expect("valid");
    let mut hinge = Hinge { q: 0.0, qd: 1.0 };
    joint
        .reset(hinge.q - 0.5 * DT * hinge.qd, hinge.qd, 0.0, 0.0)
        .expect("finite");
    // A push the motor side's stiction can hold through the spring.
    let push = 0.5 * p.friction.stiction_nm;
    let spec = StepSpec {
        dt_s: DT,
        substeps: 1,
    };
    let total = |h: &Hinge, j: &SeaJoint| energy(h, j) - push * (h.q - 0.5 * DT * h.qd);
    let e0 = total(&hinge, &joint);
    let mut last = e0;
    let mut unconverged = 0;
    let mut worst_rise: f64 = 0.0;
    let mut held_at = f64::NAN;
    for step in 0..3000 {
        if step == 2000 {
            held_at = joint.motor_angle_rad();
        }
        let dof = DofInput {
            angle_rad: hinge.q,
            velocity_rad_s: hinge.qd,
            other_dv_rad_s: DT * push / INERTIA,
        };
        let mut out = [DofOutput::default()];
        let mut coupler = coupling::Coupler::new();
        let report = coupler
            .step(
                spec,
                std::slice::from_mut(&mut joint),
                &[dof],
                Some(&[1.0 / INERTIA]),
                &mut out,
            )
            .expect("coupled step");
        unconverged += usize::from(report.unconverged());
        hinge.step(out[0].torque_nm + push);
        let e = total(&hinge, &joint);
        worst_rise = worst_rise.max(e - last);
        last = e;
    }
    eprintln!(
        "worst rise {worst_rise:e} J, lost {:e} J, final velocity {:e} rad/s, stuck {}",
        e0 - last,
        hinge.qd,
        joint.is_stuck()
    );
    assert!(
        worst_rise < 1e-9,
        "energy rose by {worst_rise:e} J in a step"
    );
    assert!(e0 - last > 1e-3, "the losses took only {:e} J", e0 - last);
    assert!(joint.is_stuck(), "stiction does not hold the motor side");
    // The link still rings on the spring (only the spring's own damping reaches it), but the
    // motor side has not moved over the last second.
    assert_eq!(joint.motor_angle_rad(), held_at, "the motor side slipped");
    assert_eq!(unconverged, 0);
}
