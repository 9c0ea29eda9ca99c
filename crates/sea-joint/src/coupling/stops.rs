//! The prediction with the host's one-sided stops (joint limits) on attached DOFs: which stops
//! act over the step (complementarity), and the inverse mass and other-forces change they
//! leave the rest of the DOFs. The derivation is in `docs/coupling.md` ("Stops").

use super::linalg::{cholesky, cholesky_solve};
use super::{predict, JointSlots, StepReport, Work};

/// A one-sided stop the host will enforce on an attached DOF over the coming step: a joint
/// past its limit, whose limit constraint the engine will put in its solve. The stop can only
/// push (keep the DOF's velocity at the end of the step from pointing further past the limit),
/// never pull; whether it acts is decided with the prediction (complementarity).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum DofStop {
    /// No stop acts on the DOF this step.
    #[default]
    Free,
    /// Past its upper limit: the host keeps the DOF's velocity at the end of the step `≤ 0`.
    Upper,
    /// Past its lower limit: the host keeps the DOF's velocity at the end of the step `≥ 0`.
    Lower,
}

/// Buffers of the constrained prediction (they grow to the largest body and never shrink).
#[derive(Debug, Clone, Default)]
pub(super) struct StopScratch {
    /// The DOFs whose stop acts, ascending.
    active: Vec<usize>,
    /// The candidate set of the next pass.
    next: Vec<usize>,
    /// `W_CC`, factorised.
    wcc: Vec<f64>,
    /// One right-hand side of `W_CC`.
    col: Vec<f64>,
    /// `W_c`, `n × n`.
    pub(super) wc: Vec<f64>,
    /// The free other-forces change of each DOF (the host's `b`).
    free_dv: Vec<f64>,
    /// `b_c`, when a stop acted.
    pub(super) bc: Vec<f64>,
}

/// Most passes of the active-set search (each adds the stops the last prediction ran into and
/// drops the ones that would pull). A stop changes state at most twice in practice.
fn max_passes(n: usize) -> usize {
    2 * n + 2
}

/// Whether the stop of DOF `a` is violated by an end-of-step velocity `v_end`.
fn violated(stop: DofStop, v_end: f64) -> bool {
    match stop {
        DofStop::Free => false,
        DofStop::Upper => v_end > 0.0,
        DofStop::Lower => v_end < 0.0,
    }
}

/// Whether a generalised stop impulse `lambda` (velocity change per unit `W_CC`) pulls.
fn pulls(stop: DofStop, lambda: f64) -> bool {
    match stop {
        DofStop::Free => true,
        DofStop::Upper => lambda > 0.0,
        DofStop::Lower => lambda < 0.0,
    }
}

/// After the free prediction (`work` holds its iterate), finds the stops that act and, if any
/// does, predicts again with the constrained `W_c = W − W_·C·W_CC⁻¹·W_C·` and other-forces change
/// `b_c = b + W_·C·W_CC⁻¹·(d_C − b_C)`, `d_c = −q̇_c` (the stopped DOF ends the step at rest).
/// Leaves in `work[a].other_dv` the host's `b` and returns, with the report, whether a stop
/// acted; `scratch.wc` and `scratch.bc` then hold the `W_c` and `b_c` the joints were predicted
/// with.
#[allow(clippy::too_many_arguments)]
pub(super) fn constrain<J: JointSlots + ?Sized>(
    dt: f64,
    joints: &mut J,
    work: &mut [Work],
    w: &[f64],
    stops: &[DofStop],
    scratch: &mut StopScratch,
    system: &mut [f64],
    rhs: &mut [f64],
    mut report: StepReport,
) -> (StepReport, bool) {
    let n = work.len();
    let StopScratch {
        active,
        next,
        wcc,
        col,
        wc,
        free_dv,
        bc,
    } = scratch;
    active.clear();
    free_dv.clear();
    free_dv.extend(work.iter().map(|wk| wk.other_dv));
    for _ in 0..max_passes(n) {
        // The next active set: the stops that act and push, plus those the prediction runs into.
        next.clear();
        let m = active.len();
        if m > 0 {
            // λ = W_CC⁻¹·(d_C − b_C − dt·(W·τ)_C): the stops' impulses of this prediction.
            col.clear();
            col.extend(active.iter().map(|&c| {
                let w_tau: f64 = (0..n)
                    .map(|k| w[c * n + k] * work[k].predicted_torque)
                    .sum();
                -work[c].velocity - free_dv[c] - dt * w_tau
            }));
            cholesky_solve(wcc, m, col);
            next.extend(
                active
                    .iter()
                    .zip(col.iter())
                    .filter(|&(&c, &lambda)| !pulls(stops[c], lambda))
                    .map(|(&c, _)| c),
            );
        }
        for (a, wk) in work.iter().enumerate() {
            let v_end = 2.0 * wk.mean_velocity - wk.velocity;
            if !active.contains(&a) && violated(stops[a], v_end) {
                next.push(a);
            }
        }
        next.sort_unstable();
        if *next == *active {
            break;
        }
        std::mem::swap(active, next);
        let m = active.len();
        for (a, wk) in work.iter_mut().enumerate() {
            wk.other_dv = free_dv[a];
        }
        if m == 0 {
            report = predict(dt, joints, work, w, system, rhs);
            continue;
        }
        // W_CC, factorised (a principal block of the positive definite W).
        wcc.clear();
        wcc.extend(
            active
                .iter()
                .flat_map(|&r| active.iter().map(move |&c| w[r * n + c])),
        );
        if !cholesky(wcc, m) {
            active.clear();
            report = predict(dt, joints, work, w, system, rhs);
            break;
        }
        // W_c, column by column: W_·j − W_·C·(W_CC⁻¹·W_Cj).
        wc.clear();
        wc.extend_from_slice(w);
        for j in 0..n {
            col.clear();
            col.extend(active.iter().map(|&c| w[c * n + j]));
            cholesky_solve(wcc, m, col);
            for i in 0..n {
                let s: f64 = active
                    .iter()
                    .zip(col.iter())
                    .map(|(&c, x)| w[i * n + c] * x)
                    .sum();
                wc[i * n + j] -= s;
            }
        }
        // b_c = b + W_·C·W_CC⁻¹·(d_C − b_C).
        col.clear();
        col.extend(active.iter().map(|&c| -work[c].velocity - free_dv[c]));
        cholesky_solve(wcc, m, col);
        for (i, wk) in work.iter_mut().enumerate() {
            let s: f64 = active
                .iter()
                .zip(col.iter())
                .map(|(&c, x)| w[i * n + c] * x)
                .sum();
            wk.other_dv = free_dv[i] + s;
        }
        // A stopped DOF's own row and column are zero and its change is d_c, exactly.
        for &c in active.iter() {
            for k in 0..n {
                wc[c * n + k] = 0.0;
                wc[k * n + c] = 0.0;
            }
            work[c].other_dv = -work[c].velocity;
        }
        report = predict(dt, joints, work, wc, system, rhs);
    }
    report.constrained = active.len();
    let acted = !active.is_empty();
    bc.clear();
    if acted {
        bc.extend(work.iter().map(|wk| wk.other_dv));
    }
    for (wk, &b) in work.iter_mut().zip(free_dv.iter()) {
        wk.other_dv = b;
    }
    (report, acted)
}
