//! The energy-consistent coupling of SEA joints to any engine's articulated body.
//!
#![doc = include_str!("../../../../docs/coupling.md")]

mod linalg;
mod memory;
mod other_forces;
mod probe;
mod stops;

#[cfg(feature = "rapier")]
pub(crate) use linalg::{cholesky, cholesky_solve};
pub(crate) use memory::CouplingMemory;
pub use other_forces::OtherForces;
pub use stops::DofStop;

use crate::{SeaJoint, StepError};
use linalg::solve_dense;
use probe::Probe;
use stops::{constrain, StopScratch};

/// Newton iterations of the velocity prediction after which one whose residual is down to
/// round-off ([`UNCONVERGED_TOL`]) stops. While the springs stay engaged and no friction event
/// falls in the step the model is affine in the velocity with a slope that only depends on the
/// parameters and `dt`, so the slope kept from the last step makes one iteration exact; band
/// crossings and stiction take two or three, with secant slopes.
const NEWTON_ITERATIONS: usize = 6;
/// Most Newton iterations of a prediction still above [`UNCONVERGED_TOL`] after
/// [`NEWTON_ITERATIONS`]. A stiff spring (`ω·dt` of several) whose band crossings fall in the
/// step needs more: with the six-DOF arm on 1e4 N·m/rad springs at 1 ms, six left 135 of the
/// first 237 steps unconverged (residuals up to 1) and the arm diverged; 50 leave none in 2 s
/// (docs/coupling.md, "The stiff arm's divergence").
const NEWTON_ITERATIONS_MAX: usize = 50;
/// Relative finite-difference step of the prediction's torque sensitivity.
const FD_STEP: f64 = 1e-6;
/// The prediction has converged when every residual of the mean-velocity equation is below this
/// times `1 + |v̄|` (rad/s): a thousand times the round-off of the residual itself.
const RESIDUAL_TOL: f64 = 1e-12;
/// A prediction that ends its iterations with a relative residual above this counts as
/// unconverged ([`StepReport::unconverged`]). Between the convergence tolerance (1e-12) and this is round-off:
/// iterations that stall at 2e-12 to 5e-12 were seen in the arm's collisions.
pub const UNCONVERGED_TOL: f64 = 1e-9;
/// A Newton update smaller than this times `1 + |v̄|` is too short for a secant slope (its
/// torque difference would be mostly round-off); the previous slope is kept.
const SECANT_MIN_STEP: f64 = 1e-7;

/// How the host integrates the attached DOFs over one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepSpec {
    /// Step length, s (finite, > 0).
    pub dt_s: f64,
    /// Symplectic-Euler sub-steps the host takes within `dt_s` with the torque held (≥ 1):
    /// 1 for MuJoCo's Euler integrator, `num_solver_iterations` for rapier.
    pub substeps: usize,
}

/// One attached DOF at the start of the step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DofInput {
    /// The host's joint angle `q`, rad.
    pub angle_rad: f64,
    /// The host's joint velocity `q̇`, rad/s.
    pub velocity_rad_s: f64,
    /// The change of `q̇` over the coming step that every force other than the SEAs of this
    /// step will cause (gravity, contacts, springs, other actuators), rad/s. 0 for a free DOF.
    pub other_dv_rad_s: f64,
}

/// What the coupled step did to one DOF.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DofOutput {
    /// The joint's mean torque over the step, N·m: apply it, held, over the whole step
    /// (`+τ` on the child link, `−τ` on the parent).
    pub torque_nm: f64,
    /// The load angle the joint was stepped with, `q̂ = q − h·q̇/2`, rad.
    pub load_angle_rad: f64,
    /// The load velocity the joint was stepped with: the predicted mean over the step, rad/s.
    pub load_velocity_rad_s: f64,
    /// `dt·(W·τ)` on this DOF: the velocity change the SEAs' torques cause over the step, rad/s
    /// (0 when no inverse mass was given). [`OtherForces`] subtracts it from the observed change.
    /// In a step where a stop acted ([`StepReport::constrained`]) it also holds the change the
    /// stops were predicted to cause, so that what is learnt is the other forces without them.
    pub own_dv_rad_s: f64,
}

/// How a coupled step went.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepReport {
    /// Whether the velocity was predicted (an inverse mass was given and the coupling is
    /// [`Coupling::Implicit`]).
    pub predicted: bool,
    /// Whether Newton's relative residual fell below 1e-12.
    pub converged: bool,
    /// Newton iterations taken.
    pub iterations: usize,
    /// The smallest relative residual reached (its iterate is the one used), rad/s per
    /// `1 + |v̄|` rad/s.
    pub residual: f64,
    /// How many of the host's stops ([`DofStop`]) acted in the prediction (0 when none was
    /// given, or none pushed).
    pub constrained: usize,
}

impl StepReport {
    /// A prediction that stopped short of convergence by more than round-off
    /// ([`UNCONVERGED_TOL`]); expected never: a count that grows means the joint's model and
    /// the engine disagree.
    pub fn unconverged(&self) -> bool {
        self.predicted && !self.converged && self.residual > UNCONVERGED_TOL
    }
}

/// Which coupling a [`Coupler`] uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coupling {
    /// The shifted angle and the implicit velocity prediction of the module docs (default).
    #[default]
    Implicit,
    /// The joint sees the DOF's angle and velocity at the start of the step, as is. Kept to
    /// measure what the implicit coupling fixes; it loses energy.
    Explicit,
}

/// A bad argument to a coupled step. Every variant that concerns one DOF names its index.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CouplingError {
    /// `dt` not finite and positive.
    #[error("step length dt = {0} s must be finite and > 0")]
    BadStep(f64),
    /// Zero sub-steps.
    #[error("substeps = 0: the host takes at least one sub-step per step")]
    BadSubsteps,
    /// Slices of the wrong length.
    #[error("{what} has length {got}, expected {expected} for {joints} joint(s)")]
    Shape {
        /// Which argument.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The length it must have.
        expected: usize,
        /// How many joints were given.
        joints: usize,
    },
    /// A non-finite entry of `W` (or a non-positive inverse inertia of a single DOF).
    #[error("inverse mass entry ({row}, {col}) = {value} must be finite{extra}")]
    BadInverseMass {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// The value.
        value: f64,
        /// An extra rule broken, if any.
        extra: &'static str,
    },
    /// A non-finite velocity change from the other forces.
    #[error("DOF {dof}: other_dv_rad_s = {value} must be finite")]
    BadOtherDv {
        /// The DOF's index.
        dof: usize,
        /// The value.
        value: f64,
    },
    /// The joint refused the step (a non-finite angle or velocity).
    #[error("DOF {dof}: {source}")]
    Step {
        /// The DOF's index.
        dof: usize,
        /// Why.
        #[source]
        source: StepError,
    },
}

/// The joints of one coupled step, by index. Implemented for slices of joints and of mutable
/// references to joints; an engine adapter whose joints live elsewhere implements it for a view
/// of its own.
pub trait JointSlots {
    /// How many joints.
    fn count(&self) -> usize;
    /// Joint `i` (`i < count()`).
    fn slot(&mut self, i: usize) -> &mut SeaJoint;
}

impl JointSlots for [SeaJoint] {
    fn count(&self) -> usize {
        self.len()
    }
    fn slot(&mut self, i: usize) -> &mut SeaJoint {
        &mut self[i]
    }
}

impl JointSlots for [&mut SeaJoint] {
    fn count(&self) -> usize {
        self.len()
    }
    fn slot(&mut self, i: usize) -> &mut SeaJoint {
        self[i]
    }
}

impl JointSlots for Vec<SeaJoint> {
    fn count(&self) -> usize {
        self.len()
    }
    fn slot(&mut self, i: usize) -> &mut SeaJoint {
        &mut self[i]
    }
}

/// Per-DOF working values of one step.
#[derive(Debug, Clone, Copy)]
struct Work {
    velocity: f64,
    shifted_angle: f64,
    other_dv: f64,
    probe: Probe,
    mean_velocity: f64,
    predicted_torque: f64,
    /// `−∂τ̄/∂v̄`, N·m·s/rad; NaN until known this step.
    sensitivity: f64,
    /// The Newton iterate with the smallest residual so far, and its torque.
    best_velocity: f64,
    best_torque: f64,
    torque: f64,
}

/// The coupled step for several joints of one articulated body, with its buffers (they grow to
/// the largest body given and never shrink).
#[derive(Debug, Clone, Default)]
pub struct Coupler {
    coupling: Coupling,
    work: Vec<Work>,
    system: Vec<f64>,
    rhs: Vec<f64>,
    stops: StopScratch,
}

impl Coupler {
    /// A coupler with the implicit coupling.
    pub fn new() -> Self {
        Self::default()
    }

    /// A coupler with the given coupling.
    pub fn with_coupling(coupling: Coupling) -> Self {
        Self {
            coupling,
            ..Self::default()
        }
    }

    /// The coupling in use.
    pub fn coupling(&self) -> Coupling {
        self.coupling
    }

    /// Chooses the coupling.
    pub fn set_coupling(&mut self, coupling: Coupling) {
        self.coupling = coupling;
    }

    /// Advances `joints` (DOFs `dofs`, the same order) by one host step and writes each joint's
    /// torque into `out`. `inverse_mass` is the `n × n` row-major block of the body's `M⁻¹` on
    /// those DOFs, `None` when the host has no mass matrix this step (the joints then see the
    /// shifted angle and the start-of-step velocity, and [`StepReport::predicted`] is false).
    ///
    /// On error no joint has been advanced, except for [`CouplingError::Step`], which a joint
    /// raises when it is stepped: the joints before it have been.
    pub fn step<J: JointSlots + ?Sized>(
        &mut self,
        spec: StepSpec,
        joints: &mut J,
        dofs: &[DofInput],
        inverse_mass: Option<&[f64]>,
        out: &mut [DofOutput],
    ) -> Result<StepReport, CouplingError> {
        self.step_with_stops(spec, joints, dofs, inverse_mass, &[], out)
    }

    /// [`Coupler::step`] with the host's one-sided stops on the attached DOFs (`stops`, one per
    /// DOF in the same order, or empty for none): a DOF past its limit whose limit the host
    /// will enforce over the step. The prediction then takes the stops that push into account
    /// (see the module docs, "Stops"); with every stop [`DofStop::Free`], or none pushing, the
    /// step is bit for bit [`Coupler::step`]'s.
    pub fn step_with_stops<J: JointSlots + ?Sized>(
        &mut self,
        spec: StepSpec,
        joints: &mut J,
        dofs: &[DofInput],
        inverse_mass: Option<&[f64]>,
        stops: &[DofStop],
        out: &mut [DofOutput],
    ) -> Result<StepReport, CouplingError> {
        self.step_with_constraints(spec, joints, dofs, inverse_mass, stops, &[], &[], out)
    }

    /// [`Coupler::step_with_stops`] with further one-sided constraints on the attached DOFs:
    /// `rows` holds `m` rows of `n` entries (row-major, `n` the number of DOFs), each a row `R`
    /// of the constraint jacobian that the host keeps at `R·q̇ ≥ floors[r]` (rad/s) at the end of
    /// the step and can only push on (a rigid contact's normal, oriented apart, when every DOF of
    /// the body is attached; its floor `−gap/dt`). The prediction treats them as it treats stops.
    #[allow(clippy::too_many_arguments)]
    pub fn step_with_constraints<J: JointSlots + ?Sized>(
        &mut self,
        spec: StepSpec,
        joints: &mut J,
        dofs: &[DofInput],
        inverse_mass: Option<&[f64]>,
        stops: &[DofStop],
        rows: &[f64],
        floors: &[f64],
        out: &mut [DofOutput],
    ) -> Result<StepReport, CouplingError> {
        let n = joints.count();
        check_shapes(spec, n, dofs, inverse_mass, out)?;
        if !stops.is_empty() && stops.len() != n {
            return Err(CouplingError::Shape {
                what: "stops",
                got: stops.len(),
                expected: n,
                joints: n,
            });
        }
        if n == 0 && !rows.is_empty() || n > 0 && rows.len() % n != 0 {
            return Err(CouplingError::Shape {
                what: "rows",
                got: rows.len(),
                expected: n * (rows.len() / n.max(1)),
                joints: n,
            });
        }
        if floors.len() * n != rows.len() {
            return Err(CouplingError::Shape {
                what: "floors",
                got: floors.len(),
                expected: rows.len() / n.max(1),
                joints: n,
            });
        }
        if let Some(k) = floors.iter().position(|x| !x.is_finite()) {
            return Err(CouplingError::BadOtherDv {
                dof: k,
                value: floors[k],
            });
        }
        if let Some(k) = rows.iter().position(|x| !x.is_finite()) {
            return Err(CouplingError::BadInverseMass {
                row: k / n.max(1),
                col: k % n.max(1),
                value: rows[k],
                extra: " (a constraint row)",
            });
        }
        let Self {
            coupling,
            work,
            system,
            rhs,
            stops: stop_scratch,
        } = self;
        work.clear();
        let h = spec.dt_s / spec.substeps as f64;
        for (i, dof) in dofs.iter().enumerate() {
            work.push(Work::new(joints.slot(i), dof, h, spec.dt_s, *coupling));
        }
        system.resize(n * n, 0.0);
        rhs.resize(n, 0.0);
        run(
            spec.dt_s,
            *coupling,
            joints,
            work,
            inverse_mass,
            (stops, (rows, floors), stop_scratch),
            system,
            rhs,
            out,
        )
    }
}

/// One joint coupled on its own DOF, with inverse inertia `inverse_inertia` = `1/I`,
/// 1/(kg·m²), where `I` is the DOF's effective inertia seen by the joint (the diagonal entry of
/// `M⁻¹` for a DOF of a larger body whose other DOFs carry no SEA). Allocation-free.
pub fn step_one(
    joint: &mut SeaJoint,
    spec: StepSpec,
    dof: DofInput,
    inverse_inertia: f64,
) -> Result<DofOutput, CouplingError> {
    if !(inverse_inertia.is_finite() && inverse_inertia >= 0.0) {
        return Err(CouplingError::BadInverseMass {
            row: 0,
            col: 0,
            value: inverse_inertia,
            extra: " and >= 0",
        });
    }
    let w = [inverse_inertia];
    let mut out = [DofOutput::default()];
    check_shapes(spec, 1, &[dof], Some(&w), &out)?;
    let h = spec.dt_s / spec.substeps as f64;
    let mut work = [Work::new(joint, &dof, h, spec.dt_s, Coupling::Implicit)];
    let mut joints = [joint];
    run(
        spec.dt_s,
        Coupling::Implicit,
        &mut joints[..],
        &mut work,
        Some(&w),
        (&[], (&[], &[]), &mut StopScratch::default()),
        &mut [0.0],
        &mut [0.0],
        &mut out,
    )?;
    Ok(out[0])
}

fn check_shapes(
    spec: StepSpec,
    n: usize,
    dofs: &[DofInput],
    inverse_mass: Option<&[f64]>,
    out: &[DofOutput],
) -> Result<(), CouplingError> {
    if !(spec.dt_s.is_finite() && spec.dt_s > 0.0) {
        return Err(CouplingError::BadStep(spec.dt_s));
    }
    if spec.substeps == 0 {
        return Err(CouplingError::BadSubsteps);
    }
    let shape = |what, got, expected| {
        if got == expected {
            Ok(())
        } else {
            Err(CouplingError::Shape {
                what,
                got,
                expected,
                joints: n,
            })
        }
    };
    shape("dofs", dofs.len(), n)?;
    shape("out", out.len(), n)?;
    if let Some(w) = inverse_mass {
        shape("inverse_mass", w.len(), n * n)?;
        if let Some(k) = w.iter().position(|x| !x.is_finite()) {
            return Err(CouplingError::BadInverseMass {
                row: k / n,
                col: k % n,
                value: w[k],
                extra: "",
            });
        }
    }
    for (dof, d) in dofs.iter().enumerate() {
        if !(d.angle_rad.is_finite() && d.velocity_rad_s.is_finite()) {
            return Err(CouplingError::Step {
                dof,
                source: StepError::BadLoadState {
                    angle_rad: d.angle_rad,
                    velocity_rad_s: d.velocity_rad_s,
                },
            });
        }
        if !d.other_dv_rad_s.is_finite() {
            return Err(CouplingError::BadOtherDv {
                dof,
                value: d.other_dv_rad_s,
            });
        }
    }
    Ok(())
}

impl Work {
    fn new(joint: &mut SeaJoint, dof: &DofInput, h: f64, dt: f64, coupling: Coupling) -> Self {
        joint.sync_coupling_model();
        let velocity = dof.velocity_rad_s;
        let shifted_angle = match coupling {
            Coupling::Implicit => dof.angle_rad - 0.5 * h * velocity,
            Coupling::Explicit => dof.angle_rad,
        };
        Self {
            velocity,
            shifted_angle,
            other_dv: dof.other_dv_rad_s,
            probe: Probe::new(joint),
            mean_velocity: velocity,
            predicted_torque: 0.0,
            sensitivity: joint.coupling_memory().slope_for(dt),
            best_velocity: velocity,
            best_torque: 0.0,
            torque: 0.0,
        }
    }
}

/// The prediction, the joints' steps and the outputs. `system` is `n × n`, `rhs` `n` long.
#[allow(clippy::too_many_arguments)]
fn run<J: JointSlots + ?Sized>(
    dt: f64,
    coupling: Coupling,
    joints: &mut J,
    work: &mut [Work],
    inverse_mass: Option<&[f64]>,
    (stops, (rows, floors), stop_scratch): (&[DofStop], (&[f64], &[f64]), &mut StopScratch),
    system: &mut [f64],
    rhs: &mut [f64],
    out: &mut [DofOutput],
) -> Result<StepReport, CouplingError> {
    let n = work.len();
    let mut report = StepReport::default();
    let mut constrained = false;
    if let (Coupling::Implicit, Some(w)) = (coupling, inverse_mass) {
        report = predict(dt, joints, work, w, system, rhs);
        // Only a DOF past its limit costs anything more: the free path is unchanged.
        if !rows.is_empty() || stops.iter().any(|s| *s != DofStop::Free) {
            (report, constrained) = constrain(
                dt,
                joints,
                work,
                w,
                (stops, rows, floors),
                stop_scratch,
                system,
                rhs,
                report,
            );
        }
    }

    // Step the joints along the predicted paths.
    for (i, wk) in work.iter_mut().enumerate() {
        wk.torque = joints
            .slot(i)
            .step(dt, wk.shifted_angle, wk.mean_velocity)
            .map_err(|source| CouplingError::Step { dof: i, source })?;
    }
    for (a, wk) in work.iter().enumerate() {
        let own_dv = match (inverse_mass, constrained) {
            (None, _) => 0.0,
            (Some(w), false) => (0..n)
                .map(|c| dt * w[a * n + c] * work[c].torque)
                .sum::<f64>(),
            // The stops' share (b_c − b) counts as the step's own: it is the SEAs' torques and
            // the stops together that the prediction stood for.
            (Some(_), true) => {
                let wc = &stop_scratch.wc;
                stop_scratch.bc[a] - wk.other_dv
                    + (0..n)
                        .map(|c| dt * wc[a * n + c] * work[c].torque)
                        .sum::<f64>()
            }
        };
        out[a] = DofOutput {
            torque_nm: wk.torque,
            load_angle_rad: wk.shifted_angle,
            load_velocity_rad_s: wk.mean_velocity,
            own_dv_rad_s: own_dv,
        };
        // Without a mass matrix the slope is not learnt; forget the old one as well, as the
        // step it belonged to is no longer the last. A slope not known (NaN) is none at all.
        joints.slot(a).coupling_memory_mut().slope = inverse_mass
            .filter(|_| wk.sensitivity.is_finite())
            .map(|_| (dt, wk.sensitivity));
    }
    Ok(report)
}

/// Newton on g(v̄) = v̄ − v − b/2 − dt/2·W·τ̄(v̄) = 0, with τ̄ from the probes and its Jacobian
/// I + dt/2·W·D, D = diag(−∂τ̄/∂v̄). D starts from last step's slope (a finite difference on
/// the first step) and is updated by secants, so a step in which the model stays affine costs
/// two probe evaluations per joint: one to start, one to confirm.
fn predict<J: JointSlots + ?Sized>(
    dt: f64,
    joints: &mut J,
    work: &mut [Work],
    w: &[f64],
    system: &mut [f64],
    rhs: &mut [f64],
) -> StepReport {
    let na = work.len();
    for (i, wk) in work.iter_mut().enumerate() {
        wk.mean_velocity = wk.velocity + 0.5 * wk.other_dv;
        let mech = &mut joints.slot(i).coupling_memory_mut().mech;
        wk.predicted_torque = wk
            .probe
            .mean_torque(mech, wk.shifted_angle, wk.mean_velocity, dt);
    }
    // The largest relative residual seen so far; its iterate is kept in `best_*`.
    let mut best = f64::INFINITY;
    let mut converged = false;
    let mut iterations = 0;
    for iteration in 0..=NEWTON_ITERATIONS_MAX {
        iterations = iteration;
        let mut norm: f64 = 0.0;
        for a in 0..na {
            let w_tau: f64 = (0..na)
                .map(|c| w[a * na + c] * work[c].predicted_torque)
                .sum();
            let wk = &work[a];
            let residual = wk.mean_velocity - wk.velocity - 0.5 * wk.other_dv - 0.5 * dt * w_tau;
            norm = norm.max(residual.abs() / (1.0 + wk.mean_velocity.abs()));
            rhs[a] = -residual;
        }
        if norm < best {
            best = norm;
            for wk in work.iter_mut() {
                wk.best_velocity = wk.mean_velocity;
                wk.best_torque = wk.predicted_torque;
            }
        }
        converged = norm <= RESIDUAL_TOL;
        // Past the usual budget only a residual above round-off keeps iterating, so a step
        // that stalls at round-off ends where it always did.
        let done = iteration >= NEWTON_ITERATIONS && best <= UNCONVERGED_TOL;
        if converged || done || iteration == NEWTON_ITERATIONS_MAX {
            break;
        }

        for (i, wk) in work.iter_mut().enumerate() {
            if !wk.sensitivity.is_finite() {
                let mech = &mut joints.slot(i).coupling_memory_mut().mech;
                let v = wk.mean_velocity;
                let step = FD_STEP * (1.0 + v.abs());
                let tau_up = wk.probe.mean_torque(mech, wk.shifted_angle, v + step, dt);
                wk.sensitivity = -(tau_up - wk.predicted_torque) / step;
            }
        }
        for a in 0..na {
            for (c, wc) in work.iter().enumerate() {
                let identity = if a == c { 1.0 } else { 0.0 };
                system[a * na + c] = identity + 0.5 * dt * w[a * na + c] * wc.sensitivity;
            }
        }
        if !solve_dense(system, na, rhs) || rhs.iter().any(|d| !d.is_finite()) {
            break;
        }
        for (i, wk) in work.iter_mut().enumerate() {
            let delta = rhs[i];
            let mech = &mut joints.slot(i).coupling_memory_mut().mech;
            let v = wk.mean_velocity + delta;
            let tau = wk.probe.mean_torque(mech, wk.shifted_angle, v, dt);
            if delta.abs() > SECANT_MIN_STEP * (1.0 + v.abs()) {
                let secant = -(tau - wk.predicted_torque) / delta;
                if secant.is_finite() {
                    wk.sensitivity = secant;
                }
            }
            wk.mean_velocity = v;
            wk.predicted_torque = tau;
        }
    }
    if !converged {
        // Band crossings or stiction can defeat Newton; take the best iterate seen rather than
        // the last.
        for wk in work.iter_mut() {
            wk.mean_velocity = wk.best_velocity;
            wk.predicted_torque = wk.best_torque;
        }
    }
    StepReport {
        predicted: true,
        converged,
        iterations,
        residual: best,
        constrained: 0,
    }
}
