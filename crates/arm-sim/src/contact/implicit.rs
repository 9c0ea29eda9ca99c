//! The implicit midpoint rule for a compliant contact whose force rapier holds over its step
//! (contacts on multibody links).
//!
//! rapier holds a user force constant over its step and moves the bodies by `N` symplectic
//! sub-steps, which are exactly trapezoidal in the coordinate shifted back by half a sub-step at
//! the current velocity (the same observation as `sea_joint::rapier`'s coupling). In that
//! coordinate a held force `F̄` that is the contact law at the middle of the step, at the depths
//! and rates the force itself produces, is the implicit midpoint rule: for a linear spring on a
//! mass it gives `F̄ = k·(δ + v·dt/2)/(1 + ω²dt²/4)`, stable and energy-conserving at any
//! `ω·dt`, where a force taken at the explicit midpoint (the depth the present rate alone
//! reaches by mid-step) grows the oscillation once `ω·dt` nears 1: the hand on the rubber pad
//! at 1 ms.
//!
//! The points of a pair are coupled through the bodies: a force at one point moves the others.
//! With `W` the pair's inverse effective masses between its points along their normals
//! (`W[i][j]`: velocity change of the separation at point `i` per unit impulse at point `j`),
//! the mid-step lowering `s` of the points' penetration rates solves `s = dt/2 · W · F̄(s)`,
//! `F̄_j(s_j)` the Hunt–Crossley force of point `j` at rate `r_j − s_j` and depth
//! `δ_j + dt/2·(r_j − s_j)`. Each `F̄_j` falls as `s_j` grows and `W` is positive
//! semi-definite, so Newton's method from `s = 0` (with a halving line search for the kinks
//! where a point's force reaches zero) converges.

use super::hunt_crossley::{hunt_crossley_n, ContactLaw};
use rapier3d::na::{SMatrix, SVector};

/// Most points of one pair the implicit rule takes (the Newton system is a stack matrix of
/// this size); a pair with more keeps the explicit midpoint.
pub(crate) const MAX_POINTS: usize = 8;
/// Most Newton iterations.
const NEWTON_ITERATIONS: usize = 30;
/// Most halvings of a Newton step that does not reduce the residual.
const LINE_SEARCH_HALVINGS: usize = 8;

/// One point's held force at rate lowering `s`, N (see the module docs). `depth_m` is the
/// point's depth in the shifted coordinate, `rate_m_s` its present penetration rate (positive
/// pressing in), `share` its factor on the law's elastic force (`1/N_eff` of a lumped law, the
/// point's `√R` for a Hertzian one).
fn point_force(law: &ContactLaw, depth_m: f64, rate_m_s: f64, share: f64, dt: f64, s: f64) -> f64 {
    let rate = rate_m_s - s;
    let depth = depth_m + 0.5 * dt * rate;
    if depth <= 0.0 {
        return 0.0;
    }
    hunt_crossley_n(
        law.elastic_force_n(depth) * share,
        law.alpha_s_per_m(depth),
        rate,
    )
}

/// The equations of one held pair.
struct Pair<'a> {
    law: &'a ContactLaw,
    depth_m: &'a [f64],
    rate_m_s: &'a [f64],
    shares: &'a [f64],
    dt: f64,
    /// Row-major `n × n` coupling, 1/kg.
    w: &'a [f64],
}

impl Pair<'_> {
    fn force(&self, j: usize, s: f64) -> f64 {
        point_force(
            self.law,
            self.depth_m[j],
            self.rate_m_s[j],
            self.shares[j],
            self.dt,
            s,
        )
    }

    /// Largest residual of `s = dt/2·W·F̄(s)`, m/s; the forces and residuals at `s` go to
    /// `forces` and `g`.
    fn residual(&self, s: &[f64], forces: &mut [f64], g: &mut [f64]) -> f64 {
        let n = s.len();
        for j in 0..n {
            forces[j] = self.force(j, s[j]);
        }
        let mut largest: f64 = 0.0;
        for i in 0..n {
            let wf: f64 = (0..n).map(|j| self.w[i * n + j] * forces[j]).sum();
            g[i] = s[i] - 0.5 * self.dt * wf;
            largest = largest.max(g[i].abs());
        }
        largest
    }
}

/// Solves for the points' mid-step rate lowerings `s` (m/s, written to `out`) of a held pair:
/// `depth_m` and `rate_m_s` per point as in [`point_force`], `w` the row-major `n × n` coupling
/// (1/kg), `shares` the points' factors on the law's elastic force (as in [`point_force`]), `dt`
/// the step (s). Returns `false`, with
/// `out` zeroed (the explicit midpoint), when there are more than [`MAX_POINTS`] points or the
/// iteration fails to produce finite values.
pub(crate) fn midpoint_shifts(
    law: &ContactLaw,
    depth_m: &[f64],
    rate_m_s: &[f64],
    shares: &[f64],
    dt: f64,
    w: &[f64],
    out: &mut [f64],
) -> bool {
    let n = out.len();
    out.fill(0.0);
    if n == 0
        || n > MAX_POINTS
        || depth_m.len() != n
        || rate_m_s.len() != n
        || shares.len() != n
        || w.len() != n * n
        || !(shares.iter().all(|&x| x > 0.0) && dt > 0.0)
    {
        return false;
    }
    let pair = Pair {
        law,
        depth_m,
        rate_m_s,
        shares,
        dt,
        w,
    };
    let mut forces = [0.0; MAX_POINTS];
    let mut g = [0.0; MAX_POINTS];
    let mut trial = [0.0; MAX_POINTS];
    let (mut f_trial, mut g_trial) = ([0.0; MAX_POINTS], [0.0; MAX_POINTS]);
    let scale = 1.0 + rate_m_s.iter().fold(0.0f64, |m, r| m.max(r.abs()));
    let tol = 1e-12 * scale;
    let mut norm = pair.residual(out, &mut forces[..n], &mut g[..n]);
    for _ in 0..NEWTON_ITERATIONS {
        if norm <= tol {
            break;
        }
        // J = I + dt/2·W·D, D = diag(−∂F̄_j/∂s_j) ≥ 0, padded with the identity.
        let mut jac = SMatrix::<f64, MAX_POINTS, MAX_POINTS>::identity();
        let mut rhs = SVector::<f64, MAX_POINTS>::zeros();
        let e = 1e-7 * scale;
        for j in 0..n {
            let d = -(pair.force(j, out[j] + e) - forces[j]) / e;
            for i in 0..n {
                jac[(i, j)] += 0.5 * dt * w[i * n + j] * d;
            }
            rhs[j] = -g[j];
        }
        let Some(delta) = jac.lu().solve(&rhs) else {
            break;
        };
        let mut step = 1.0;
        let mut improved = false;
        for _ in 0..=LINE_SEARCH_HALVINGS {
            for k in 0..n {
                trial[k] = out[k] + step * delta[k];
            }
            let trial_norm = pair.residual(&trial[..n], &mut f_trial[..n], &mut g_trial[..n]);
            if trial_norm.is_finite() && trial_norm < norm {
                out.copy_from_slice(&trial[..n]);
                forces[..n].copy_from_slice(&f_trial[..n]);
                g[..n].copy_from_slice(&g_trial[..n]);
                norm = trial_norm;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        if !improved {
            break;
        }
    }
    if out.iter().all(|s| s.is_finite()) {
        true
    } else {
        out.fill(0.0);
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::{Material, MaterialKind};

    fn linear(k: f64) -> ContactLaw {
        let m = Material {
            name: "linear".to_string(),
            kind: MaterialKind::Compliant,
            stiffness_n_per_m: k,
            damping: 0.0,
            exponent: 1.0,
            friction: 0.0,
            restitution: 1.0,
            elastic: None,
        };
        ContactLaw::single(&m)
    }

    #[test]
    fn one_linear_point_is_the_implicit_midpoint() {
        // k = 1e5 N/m on 0.1 kg at 1 ms: ω·dt = 1. F̄ = k·(δ + v·dt/2)/(1 + ω²dt²/4).
        let (k, m, dt, depth, rate) = (1e5, 0.1, 1e-3, 2e-4, 0.3);
        let law = linear(k);
        let mut s = [0.0];
        assert!(midpoint_shifts(
            &law,
            &[depth],
            &[rate],
            &[1.0],
            dt,
            &[1.0 / m],
            &mut s
        ));
        let f = point_force(&law, depth, rate, 1.0, dt, s[0]);
        let w2 = k / m;
        let expected = k * (depth + rate * dt / 2.0) / (1.0 + w2 * dt * dt / 4.0);
        assert!((f - expected).abs() < 1e-9 * expected, "{f} vs {expected}");
    }

    #[test]
    fn coupled_points_satisfy_their_equations_and_too_many_points_are_refused() {
        let law = linear(1e5);
        let (dt, shares) = (1e-3, [0.5, 0.5]);
        let depth = [1e-4, 3e-4];
        let rate = [0.2, -0.1];
        // Two points on one body: strongly coupled.
        let w = [12.0, 9.0, 9.0, 11.0];
        let mut s = [0.0; 2];
        assert!(midpoint_shifts(
            &law, &depth, &rate, &shares, dt, &w, &mut s
        ));
        for i in 0..2 {
            let wf: f64 = (0..2)
                .map(|j| w[i * 2 + j] * point_force(&law, depth[j], rate[j], shares[j], dt, s[j]))
                .sum();
            assert!((s[i] - 0.5 * dt * wf).abs() < 1e-12, "point {i}");
        }
        let mut many = [0.0; MAX_POINTS + 1];
        let n = many.len();
        assert!(!midpoint_shifts(
            &law,
            &vec![1e-4; n],
            &vec![0.0; n],
            &vec![1.0; n],
            dt,
            &vec![0.0; n * n],
            &mut many
        ));
        assert!(many.iter().all(|&x| x == 0.0));
    }
}
