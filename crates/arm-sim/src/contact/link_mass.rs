//! The inverse effective masses and velocities of points on a multibody link: what the
//! compliant contact needs to take its force implicitly on links.
//!
//! A link's velocity is not its own: it follows from the multibody's generalised velocities, so a
//! force at a point of the link is felt through the whole chain. For a unit direction `n` at a
//! point `p`, `u = Jᵀ·(n, r × n)` (`J` the link's body jacobian: centre-of-mass velocity and
//! angular velocity per generalised velocity, `r = p − com`) gives the point's velocity along
//! `n` as `u·q̇`, and two points' mutual inverse effective mass as `u_iᵀ·M⁻¹·u_j`, `M` the
//! multibody's mass matrix: `sea_joint::rapier::MultibodyInverseMass`, the factor the SEA drive
//! takes its `W` from (`f64`, at the present configuration, on the DOFs rapier's solver
//! integrates). One [`LinkInverseMass::load`] computes each point's `u` once for both uses; the
//! multibody's factor is loaded once per force pass, however many of its links' pairs use it,
//! and the buffers are reused.

use rapier3d::dynamics::{MultibodyIndex, MultibodyJointSet, RigidBodyHandle, RigidBodySet};
use rapier3d::glamx::DVec3;
use sea_joint::rapier::MultibodyInverseMass;

/// A multibody's factor, and the force pass it was loaded in.
#[derive(Debug, Clone)]
struct Factor {
    multibody: MultibodyIndex,
    call: u64,
    mass: MultibodyInverseMass,
}

/// The rows `u_i` of one link's points and what follows from them (see the module docs).
#[derive(Debug, Clone, Default)]
pub(crate) struct LinkInverseMass {
    /// The factors of the multibodies met so far (an entry is reused once its multibody is gone).
    factors: Vec<Factor>,
    /// The entry of the loaded link's multibody, when its solves were made.
    loaded: Option<usize>,
    /// The points' rows `u_i` on the reduced DOFs and, when solved, `M⁻¹·u_i`, concatenated.
    rows: Vec<f64>,
    solved: Vec<f64>,
    /// The points' velocities along their directions, m/s.
    velocities: Vec<f64>,
}

impl LinkInverseMass {
    /// Loads link `body`'s `points` (each a position and a unit direction, world frame) in force
    /// pass `call`: their velocities along their directions from the multibody's generalised
    /// velocities (current after a step, where the link body's own velocity dates from the start
    /// of the last sub-step), and, when `couple`, the solves `M⁻¹·u_i` that
    /// [`Self::add_coupling`] needs, against the multibody's factor (loaded at the first use in
    /// the pass).
    ///
    /// `None` when `body` is not a link, or its jacobian does not span the multibody's DOFs.
    /// Otherwise whether the solves were made: `false` when not asked for, or when the factor is
    /// not usable (before the bodies' mass properties are computed).
    pub(crate) fn load(
        &mut self,
        (multibody_joints, bodies): (&MultibodyJointSet, &RigidBodySet),
        body: RigidBodyHandle,
        points: &[(DVec3, DVec3)],
        couple: bool,
        call: u64,
    ) -> Option<bool> {
        self.loaded = None;
        let link_id = multibody_joints.rigid_body_link(body)?;
        let mb = multibody_joints.get_multibody(link_id.multibody)?;
        let ndofs = mb.ndofs();
        let com = bodies.get(body)?.mass_properties().world_com;
        let jac = mb.body_jacobian(link_id.id);
        if ndofs == 0 || jac.ncols() != ndofs {
            return None;
        }
        let q_dot = mb.generalized_velocity();
        let factor = if couple {
            let f = self.factor_of(multibody_joints, link_id.multibody);
            let entry = &mut self.factors[f];
            if entry.call != call {
                // The poses do not change within a pass: one load serves all its pairs.
                entry.mass.load(mb, bodies);
                entry.call = call;
            }
            entry.mass.is_factorised().then_some(f)
        } else {
            None
        };
        let mass = factor.map(|f| &self.factors[f].mass);
        let nr = mass.map_or(0, MultibodyInverseMass::dofs);
        self.rows.clear();
        self.solved.clear();
        self.velocities.clear();
        for &(point, dir) in points {
            let r_x_n = (point - com).cross(dir);
            let start = self.rows.len();
            self.rows.resize(start + nr, 0.0);
            let mut velocity = 0.0;
            for j in 0..ndofs {
                let c = |k: usize| jac[(k, j)];
                let lin = DVec3::new(c(0), c(1), c(2));
                let ang = DVec3::new(c(3), c(4), c(5));
                let u = lin.dot(dir) + ang.dot(r_x_n);
                velocity += u * q_dot[j];
                if let Some(r) = mass.and_then(|m| m.reduced_index(j)) {
                    self.rows[start + r] = u;
                }
            }
            self.velocities.push(velocity);
        }
        let (Some(f), Some(mass)) = (factor, mass) else {
            return Some(false);
        };
        self.solved.extend_from_slice(&self.rows);
        if nr > 0 {
            for x in self.solved.chunks_exact_mut(nr) {
                if !mass.solve(x) {
                    return Some(false);
                }
            }
        }
        self.loaded = Some(f);
        Some(true)
    }

    /// The entry of `multibody` in `factors`, made (or taken over from a multibody that is
    /// gone) on the first meeting.
    fn factor_of(
        &mut self,
        multibody_joints: &MultibodyJointSet,
        multibody: MultibodyIndex,
    ) -> usize {
        if let Some(f) = self.factors.iter().position(|f| f.multibody == multibody) {
            return f;
        }
        let gone = self
            .factors
            .iter()
            .position(|f| multibody_joints.get_multibody(f.multibody).is_none());
        let f = gone.unwrap_or_else(|| {
            self.factors.push(Factor {
                multibody,
                call: 0,
                mass: MultibodyInverseMass::new(),
            });
            self.factors.len() - 1
        });
        self.factors[f].multibody = multibody;
        // Not loaded in any pass yet (passes count from 1).
        self.factors[f].call = 0;
        f
    }

    /// The loaded points' velocities along their directions, m/s, in point order.
    pub(crate) fn velocities(&self) -> &[f64] {
        &self.velocities
    }

    /// Adds the loaded link's share of the points' mutual inverse effective masses to the
    /// row-major `n × n` block `out`: `out[i·n + j] += u_iᵀ·M⁻¹·u_j`, the velocity change along
    /// direction `i` at point `i` per unit impulse along direction `j` at point `j`. Returns
    /// `false` when the last [`Self::load`] made no solves, `out` does not fit the points, or an
    /// entry is not finite; `out` is then unusable.
    pub(crate) fn add_coupling(&self, out: &mut [f64]) -> bool {
        let Some(f) = self.loaded else {
            return false;
        };
        let (n, nr) = (self.velocities.len(), self.factors[f].mass.dofs());
        if n == 0 || out.len() != n * n || self.solved.len() != n * nr {
            return false;
        }
        for i in 0..n {
            for j in 0..n {
                let w: f64 = (0..nr)
                    .map(|k| self.rows[i * nr + k] * self.solved[j * nr + k])
                    .sum();
                if !w.is_finite() {
                    return false;
                }
                out[i * n + j] += w;
            }
        }
        true
    }
}
