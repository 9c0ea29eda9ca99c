//! The prediction with the host's one-sided constraints on the attached DOFs — stops (joint
//! limits) and contact rows: which act over the step (complementarity), and the inverse mass
//! and other-forces change they leave the DOFs. The derivation is in `docs/coupling.md`
//! ("Stops").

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
    /// Every one-sided row `R` (`m × n`): `R·q̇` at the end of the step must be `≥` its floor.
    rows: Vec<f64>,
    /// Each row's floor, rad/s (0 for a stop).
    floors: Vec<f64>,
    /// `W·Rᵀ`, `n × m` (column `r` is row `r`'s response).
    wr: Vec<f64>,
    /// `R·W·Rᵀ`, `m × m`.
    s: Vec<f64>,
    /// The rows that act, ascending.
    active: Vec<usize>,
    /// The candidate set of the next pass.
    next: Vec<usize>,
    /// `S_CC`, factorised.
    scc: Vec<f64>,
    /// One right-hand side of `S_CC`.
    col: Vec<f64>,
    /// `W_c`, `n × n`.
    pub(super) wc: Vec<f64>,
    /// The free other-forces change of each DOF (the host's `b`).
    free_dv: Vec<f64>,
    /// `b_c`, when a row acted.
    pub(super) bc: Vec<f64>,
}

/// Most passes of the active-set search (each adds the rows the last prediction ran into and
/// drops the ones that would pull).
fn max_passes(m: usize) -> usize {
    2 * m + 2
}

/// `Σ_k a[k]·b[k]`.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// After the free prediction (`work` holds its iterate), finds the one-sided constraints that
/// act — the stops of `stops` and the rows of `extra_rows` (`m × n`, each `R` with `R·q̇ ≥` its
/// floor in `extra_floors` at the end of the step) — and, if any does, predicts again with the
/// constrained `W_c = W − W·R_Cᵀ·S_CC⁻¹·R_C·W` and other-forces change
/// `b_c = b + W·R_Cᵀ·S_CC⁻¹·(d_C − R_C·b)`, `S = R·W·Rᵀ`, `d = floor − R·q̇` (a constraint that
/// acts ends the step on its floor: at rest along its row for a stop).
/// Leaves in `work[a].other_dv` the host's `b` and returns, with the report, whether a
/// constraint acted; `scratch.wc` and `scratch.bc` then hold the `W_c` and `b_c` the joints were
/// predicted with.
#[allow(clippy::too_many_arguments)]
pub(super) fn constrain<J: JointSlots + ?Sized>(
    dt: f64,
    joints: &mut J,
    work: &mut [Work],
    w: &[f64],
    (stops, extra_rows, extra_floors): (&[DofStop], &[f64], &[f64]),
    scratch: &mut StopScratch,
    system: &mut [f64],
    rhs: &mut [f64],
    mut report: StepReport,
) -> (StepReport, bool) {
    let n = work.len();
    let StopScratch {
        rows,
        floors,
        wr,
        s,
        active,
        next,
        scc,
        col,
        wc,
        free_dv,
        bc,
    } = scratch;
    // The rows: a stop past an upper limit keeps −q̇_c ≥ 0, past a lower one q̇_c ≥ 0.
    rows.clear();
    floors.clear();
    for (c, stop) in stops.iter().enumerate() {
        let sign = match stop {
            DofStop::Free => continue,
            DofStop::Upper => -1.0,
            DofStop::Lower => 1.0,
        };
        rows.extend((0..n).map(|k| if k == c { sign } else { 0.0 }));
        floors.push(0.0);
    }
    rows.extend_from_slice(extra_rows);
    floors.extend_from_slice(extra_floors);
    let m = rows.len() / n;
    wr.clear();
    wr.resize(n * m, 0.0);
    for i in 0..n {
        for r in 0..m {
            wr[i * m + r] = dot(&w[i * n..(i + 1) * n], &rows[r * n..(r + 1) * n]);
        }
    }
    s.clear();
    s.resize(m * m, 0.0);
    for r in 0..m {
        for q in 0..m {
            s[r * m + q] = (0..n).map(|i| rows[r * n + i] * wr[i * m + q]).sum();
        }
    }
    active.clear();
    free_dv.clear();
    free_dv.extend(work.iter().map(|wk| wk.other_dv));
    // d_r − R_r·b for every row (the target change less what the other forces do).
    let target = |r: usize, work: &[Work], free_dv: &[f64]| -> f64 {
        floors[r]
            - (0..n)
                .map(|i| rows[r * n + i] * (work[i].velocity + free_dv[i]))
                .sum::<f64>()
    };
    for _ in 0..max_passes(m) {
        next.clear();
        let mc = active.len();
        if mc > 0 {
            // λ = S_CC⁻¹·(d_C − R_C·b − dt·R_C·W·τ): the impulses of this prediction.
            col.clear();
            col.extend(active.iter().map(|&r| {
                let r_w_tau: f64 = (0..n)
                    .map(|i| wr[i * m + r] * work[i].predicted_torque)
                    .sum();
                target(r, work, free_dv) - dt * r_w_tau
            }));
            cholesky_solve(scc, mc, col);
            next.extend(
                active
                    .iter()
                    .zip(col.iter())
                    .filter(|&(_, &lambda)| lambda >= 0.0)
                    .map(|(&r, _)| r),
            );
        }
        for r in 0..m {
            let v_end: f64 = (0..n)
                .map(|i| rows[r * n + i] * (2.0 * work[i].mean_velocity - work[i].velocity))
                .sum();
            if !active.contains(&r) && v_end < floors[r] {
                next.push(r);
            }
        }
        next.sort_unstable();
        if *next == *active {
            break;
        }
        std::mem::swap(active, next);
        let mc = active.len();
        for (a, wk) in work.iter_mut().enumerate() {
            wk.other_dv = free_dv[a];
        }
        if mc == 0 {
            report = predict(dt, joints, work, w, system, rhs);
            continue;
        }
        // S_CC, factorised (positive definite while the active rows are independent).
        scc.clear();
        let s_all: &[f64] = s;
        scc.extend(
            active
                .iter()
                .flat_map(|&r| active.iter().map(move |&q| s_all[r * m + q])),
        );
        if !cholesky(scc, mc) {
            active.clear();
            report = predict(dt, joints, work, w, system, rhs);
            break;
        }
        // W_c, column by column: W_·j − (W·R_Cᵀ)·S_CC⁻¹·(R_C·W)_·j.
        wc.clear();
        wc.extend_from_slice(w);
        for j in 0..n {
            col.clear();
            col.extend(active.iter().map(|&r| wr[j * m + r]));
            cholesky_solve(scc, mc, col);
            for i in 0..n {
                let x: f64 = active
                    .iter()
                    .zip(col.iter())
                    .map(|(&r, x)| wr[i * m + r] * x)
                    .sum();
                wc[i * n + j] -= x;
            }
        }
        // b_c = b + (W·R_Cᵀ)·S_CC⁻¹·(d_C − R_C·b).
        col.clear();
        col.extend(active.iter().map(|&r| target(r, work, free_dv)));
        cholesky_solve(scc, mc, col);
        for (i, wk) in work.iter_mut().enumerate() {
            let x: f64 = active
                .iter()
                .zip(col.iter())
                .map(|(&r, x)| wr[i * m + r] * x)
                .sum();
            wk.other_dv = free_dv[i] + x;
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
