//! The coupled step against the exact trapezoidal solution of a linear two-DOF chain.
//!
//! Property: two lossless, passive SEAs with linear springs (one stiffness both ways, no backlash) on a body with a constant, coupled
//! mass matrix (a linear chain: `M` has off-diagonal terms), under a constant other force, with
//! the host integrating by symplectic Euler with `N` sub-steps. For linear springs the joint's
//! mean torque over a step is affine in the load's mean velocity `v̄`, with coefficients that
//! follow from the harmonic oscillator in closed form:
//! `τ̄(v̄) = k/dt·[u₀·sin(ωdt)/ω + (θ̇₀ − v̄)(1 − cos ωdt)/ω²]`, `u₀ = θ₀ − q̂₀`. The trapezoidal
//! coupling's `v̄ = q̇ + b/2 + dt/2·W·τ̄(v̄)` is then a 2 × 2 linear system, solved here on its
//! own, independently of the library's Newton iteration and model.
//!
//! Tolerance. Both sides evaluate the same closed form, but the library's Newton iteration
//! stops at a relative residual of 1e-12 (`1 + |v̄|` ≈ 3 rad/s here, so up to ~3e-12 rad/s of
//! `v̄` per step), where the reference solves the 2 × 2 system exactly. The oscillation is
//! neutrally stable, so these per-step differences are carried forward and add up: over 2000
//! steps, up to ~6e-9 rad/s in `v̄`, more where the stiff spring's fast mode amplifies them.
//! Measured worst differences are in each test; the bounds are about four times them, far
//! below any modelling error (the coupling's model error in rapier is 1e-6 to 1e-5). The
//! lossless total energy (link kinetic + the constant force's potential + springs + motor
//! kinetic) is bounded the same way: the scheme conserves it up to the Newton residual.

use nalgebra::{Matrix2, Vector2};
use sea_joint::coupling::{Coupler, DofInput, DofOutput, StepSpec};
use sea_joint::{williamson1995, ActuatorParams, SeaJoint};

const DT: f64 = 1e-3;
const SUBSTEPS: usize = 4;
const STEPS: usize = 2000;

fn params(stiffness_factor: f64) -> ActuatorParams {
    let mut p = williamson1995().without_losses().passive();
    p.gearbox.backlash_rad = 0.0;
    // One stiffness both ways (the preset's differ by direction), so the spring is linear.
    p.spring.stiffness_positive_nm_per_rad *= stiffness_factor;
    p.spring.stiffness_negative_nm_per_rad = p.spring.stiffness_positive_nm_per_rad;
    p
}

/// The reference motor side: `(θ, θ̇)` of one joint, integrated in closed form.
#[derive(Clone, Copy)]
struct Motor {
    theta: f64,
    omega: f64,
    j: f64,
    k: f64,
}

impl Motor {
    fn w(&self) -> f64 {
        (self.k / self.j).sqrt()
    }
    /// `τ̄ = a + b·v̄` for a load starting at `q0`.
    fn affine(&self, q0: f64) -> (f64, f64) {
        let w = self.w();
        let (s, c) = (w * DT).sin_cos();
        let u0 = self.theta - q0;
        let a = self.k / DT * (u0 * s / w + self.omega * (1.0 - c) / (w * w));
        let b = -self.k / DT * (1.0 - c) / (w * w);
        (a, b)
    }
    fn advance(&mut self, q0: f64, v: f64) {
        let w = self.w();
        let (s, c) = (w * DT).sin_cos();
        let u0 = self.theta - q0;
        let du0 = self.omega - v;
        let u1 = u0 * c + du0 * s / w;
        let du1 = -u0 * w * s + du0 * c;
        self.theta = q0 + v * DT + u1;
        self.omega = v + du1;
    }
}

struct Chain {
    m: Matrix2<f64>,
    force: Vector2<f64>,
    q: Vector2<f64>,
    qd: Vector2<f64>,
}

impl Chain {
    /// The host's step: `N` sub-steps of symplectic Euler under held torques.
    fn step(&mut self, tau: Vector2<f64>) {
        let h = DT / SUBSTEPS as f64;
        let acc = self.m.try_inverse().expect("SPD") * (tau + self.force);
        for _ in 0..SUBSTEPS {
            self.qd += h * acc;
            self.q += h * self.qd;
        }
    }
}

fn chain() -> Chain {
    // Two links of a planar chain linearised about a pose: a coupled, constant mass matrix.
    Chain {
        m: Matrix2::new(0.09, 0.025, 0.025, 0.04),
        force: Vector2::new(-0.3, 0.1),
        q: Vector2::new(0.02, -0.01),
        qd: Vector2::new(1.5, -0.8),
    }
}

/// `bounds`: (torque, v̄, q and θ, energy), relative.
fn run(stiffness_factor: f64, bounds: [f64; 4]) {
    let p = params(stiffness_factor);
    let j = p.reflected_inertia_kg_m2();
    let k = p.spring.stiffness_positive_nm_per_rad;
    let mut body = chain();
    let mut reference = chain();
    let w_mat = body.m.try_inverse().expect("SPD");
    let w = [w_mat[(0, 0)], w_mat[(0, 1)], w_mat[(1, 0)], w_mat[(1, 1)]];
    let deflections = [0.01, -0.02];
    let h = DT / SUBSTEPS as f64;
    let mut joints: Vec<SeaJoint> = (0..2)
        .map(|i| {
            let mut sea = SeaJoint::new(p.clone()).expect("valid");
            // The joint's load angle is the shifted one from the start.
            let q_hat = body.q[i] - 0.5 * h * body.qd[i];
            sea.reset(q_hat, body.qd[i], deflections[i], 0.0)
                .expect("finite");
            sea
        })
        .collect();
    let mut motors: Vec<Motor> = (0..2)
        .map(|i| Motor {
            theta: body.q[i] - 0.5 * h * body.qd[i] + deflections[i],
            omega: 0.0,
            j,
            k,
        })
        .collect();
    // The constant force's potential is taken at the shifted angle q̂, the coordinate in which
    // the host's sub-steps are trapezoidal (and in which the joints see the load).
    let energy = |c: &Chain, joints: &[SeaJoint]| {
        0.5 * c.qd.dot(&(c.m * c.qd)) - c.force.dot(&(c.q - 0.5 * h * c.qd))
            + joints.iter().map(SeaJoint::stored_energy_j).sum::<f64>()
    };
    let e0 = energy(&body, &joints);
    let scale = body.qd.norm();
    let mut coupler = Coupler::new();
    let mut out = [DofOutput::default(); 2];
    let spec = StepSpec {
        dt_s: DT,
        substeps: SUBSTEPS,
    };
    let mut worst_energy: f64 = 0.0;
    // Torques are compared on the scale of the largest initial spring torque, N·m.
    let torque_scale = k * 0.02;
    let mut worst = [0.0f64; 4];
    for step in 0..STEPS {
        // The other force's velocity change over the step.
        let b = DT * (w_mat * body.force);
        let dofs = [0, 1].map(|i| DofInput {
            angle_rad: body.q[i],
            velocity_rad_s: body.qd[i],
            other_dv_rad_s: b[i],
        });
        let report = coupler
            .step(spec, &mut joints[..], &dofs, Some(&w), &mut out)
            .expect("step");
        assert!(report.predicted && !report.unconverged(), "step {step}");
        body.step(Vector2::new(out[0].torque_nm, out[1].torque_nm));

        // The reference: v̄ = q̇ + b/2 + dt/2·W·(a + B·v̄), solved directly.
        let q_hat = reference.q - 0.5 * h * reference.qd;
        let (a0, b0) = motors[0].affine(q_hat[0]);
        let (a1, b1) = motors[1].affine(q_hat[1]);
        let a = Vector2::new(a0, a1);
        let bdiag = Matrix2::new(b0, 0.0, 0.0, b1);
        let lhs = Matrix2::identity() - 0.5 * DT * w_mat * bdiag;
        let rhs = reference.qd + 0.5 * b + 0.5 * DT * w_mat * a;
        let v = lhs.lu().solve(&rhs).expect("regular");
        let tau = a + bdiag * v;
        motors[0].advance(q_hat[0], v[0]);
        motors[1].advance(q_hat[1], v[1]);
        reference.step(tau);

        for i in 0..2 {
            let d_tau = (out[i].torque_nm - tau[i]).abs() / torque_scale;
            worst[0] = worst[0].max(d_tau);
            assert!(
                d_tau < bounds[0],
                "step {step} DOF {i}: torque {} vs {}",
                out[i].torque_nm,
                tau[i]
            );
            let d_v = (out[i].load_velocity_rad_s - v[i]).abs() / scale;
            worst[1] = worst[1].max(d_v);
            assert!(
                d_v < bounds[1],
                "step {step} DOF {i}: v̄ {} vs {}",
                out[i].load_velocity_rad_s,
                v[i]
            );
            let d_q = (body.q[i] - reference.q[i]).abs() / scale;
            worst[2] = worst[2].max(d_q);
            assert!(
                d_q < bounds[2],
                "step {step} DOF {i}: q {} vs {}",
                body.q[i],
                reference.q[i]
            );
            let d_m = (joints[i].motor_angle_rad() - motors[i].theta).abs() / scale;
            worst[3] = worst[3].max(d_m);
            assert!(
                d_m < bounds[2],
                "step {step} DOF {i}: θ {} vs {}",
                joints[i].motor_angle_rad(),
                motors[i].theta
            );
        }
        worst_energy = worst_energy.max(((energy(&body, &joints) - e0) / e0).abs());
    }
    eprintln!("worst relative differences (torque, v̄, q, θ): {worst:?}; energy {worst_energy:e}");
    assert!(worst_energy < bounds[3], "energy drift {worst_energy:e}");
}

#[test]
fn two_dof_chain_matches_the_trapezoidal_solution_thesis_spring() {
    // Measured: torque 3.8e-9, v̄ 1.2e-9, q and θ 8.8e-11, energy 4.5e-10.
    run(1.0, [1.5e-8, 5e-9, 4e-10, 2e-9]);
}

#[test]
fn two_dof_chain_matches_the_trapezoidal_solution_stiff_spring() {
    // 200× stiffer: ω·dt ≈ 0.6 on the motor side, where an explicit coupling blows up.
    // Measured: torque 3.3e-8, v̄ 1.5e-7, q and θ 2.7e-10, energy 7.4e-9.
    run(200.0, [1.5e-7, 6e-7, 1.2e-9, 3e-8]);
}
