//! The inverse effective masses and velocities of points on a multibody link, from rapier's
//! own factorised mass matrix: what the compliant contact needs to take its force implicitly
//! on links.
//!
//! A link's velocity is not its own: it follows from the multibody's generalised velocities, so a
//! force at a point of the link is felt through the whole chain. For a unit direction `n` at a
//! point `p`, `u = Jᵀ·(n, r × n)` (`J` the link's body jacobian: centre-of-mass velocity and
//! angular velocity per generalised velocity, `r = p − com`) gives the point's velocity along
//! `n` as `u·q̇`, and two points' mutual inverse effective mass as `u_iᵀ·M⁻¹·u_j`, `M` the
//! multibody's mass matrix. rapier keeps `M` factorised (`Multibody::inv_augmented_mass`, from
//! the start of the last sub-step, with its armature and joint damping). One
//! [`LinkInverseMass::load`] computes each point's `u` once for both uses; the buffers are
//! reused.

use rapier3d::dynamics::{MultibodyIndex, MultibodyJointSet, RigidBodyHandle, RigidBodySet};
use rapier3d::glamx::DVec3;
use rapier3d::na::DVector;

/// The rows `u_i` of one link's points and what follows from them (see the module docs).
#[derive(Debug, Clone, Default)]
pub(crate) struct LinkInverseMass {
    /// The solve's buffer (the factor is `f32`).
    x: DVector<f32>,
    /// Degrees of freedom of the loaded multibody.
    ndofs: usize,
    /// The points' rows `u_i` and, when solved, `M⁻¹·u_i`, concatenated.
    rows: Vec<f64>,
    solved: Vec<f64>,
    /// The points' velocities along their directions, m/s.
    velocities: Vec<f64>,
    /// Multibodies whose factor was seen with the right size (rapier's factor is empty until a
    /// multibody's first step, and nalgebra's solve panics on a size mismatch; reading the size
    /// allocates, so it is read until it is right, then remembered).
    sized: Vec<(MultibodyIndex, usize)>,
}

impl LinkInverseMass {
    /// Loads link `body`'s `points` (each a position and a unit direction, world frame): their
    /// velocities along their directions from the multibody's generalised velocities (current
    /// after a step, where the link body's own velocity dates from the start of the last
    /// sub-step), and, when `couple`, the solves `M⁻¹·u_i` that [`Self::add_coupling`] needs.
    ///
    /// `None` when `body` is not a link or its multibody has kinematic links (rapier's factor
    /// then leaves their DOFs out). Otherwise whether the solves were made: `false` when not
    /// asked for, or when the factor is not usable yet (before the multibody's first step it is
    /// empty).
    pub(crate) fn load(
        &mut self,
        multibody_joints: &MultibodyJointSet,
        bodies: &RigidBodySet,
        body: RigidBodyHandle,
        points: &[(DVec3, DVec3)],
        couple: bool,
    ) -> Option<bool> {
        let link_id = multibody_joints.rigid_body_link(body)?;
        let mb = multibody_joints.get_multibody(link_id.multibody)?;
        if mb.links().any(|l| l.joint().kinematic) {
            return None;
        }
        let ndofs = mb.ndofs();
        let com = bodies.get(body)?.mass_properties().world_com.as_dvec3();
        let jac = mb.body_jacobian(link_id.id);
        if ndofs == 0 || jac.ncols() != ndofs {
            return None;
        }
        self.ndofs = ndofs;
        self.rows.clear();
        self.solved.clear();
        self.velocities.clear();
        let q_dot = mb.generalized_velocity();
        for &(point, dir) in points {
            let r_x_n = (point - com).cross(dir);
            let mut velocity = 0.0;
            for j in 0..ndofs {
                let c = |k: usize| f64::from(jac[(k, j)]);
                let lin = DVec3::new(c(0), c(1), c(2));
                let ang = DVec3::new(c(3), c(4), c(5));
                // Rounded to the factor's precision, so the solve and the products agree.
                let u = f64::from((lin.dot(dir) + ang.dot(r_x_n)) as f32);
                velocity += u * f64::from(q_dot[j]);
                self.rows.push(u);
            }
            self.velocities.push(velocity);
        }
        if !couple {
            return Some(false);
        }
        let lu = mb.inv_augmented_mass();
        let key = (link_id.multibody, ndofs);
        if !self.sized.contains(&key) {
            if lu.l().nrows() != ndofs {
                return Some(false);
            }
            self.sized.retain(|(m, _)| *m != link_id.multibody);
            self.sized.push(key);
        }
        // (nalgebra's resize clones; a new vector only when the size changes.)
        if self.x.len() != ndofs {
            self.x = DVector::zeros(ndofs);
        }
        for row in self.rows.chunks_exact(ndofs) {
            for (x, &u) in self.x.iter_mut().zip(row) {
                *x = u as f32;
            }
            if !lu.solve_mut(&mut self.x) {
                self.solved.clear();
                return Some(false);
            }
            self.solved.extend(self.x.iter().map(|&v| f64::from(v)));
        }
        Some(true)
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
        let (n, ndofs) = (self.velocities.len(), self.ndofs);
        if n == 0 || out.len() != n * n || self.solved.len() != n * ndofs {
            return false;
        }
        for i in 0..n {
            for j in 0..n {
                let w: f64 = (0..ndofs)
                    .map(|k| self.rows[i * ndofs + k] * self.solved[j * ndofs + k])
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
