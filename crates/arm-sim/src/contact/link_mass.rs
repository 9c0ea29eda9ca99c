//! The inverse effective mass of a point on a multibody link, from rapier's own factorised
//! mass matrix: what the compliant contact needs to take its force implicitly on links.
//!
//! A link's velocity is not its own: it follows from the multibody's generalised velocities, so a
//! force at a point of the link is felt through the whole chain. Its inverse effective mass
//! along a unit direction `n` at point `p` is `uᵀ·M⁻¹·u` with `u = Jᵀ·(n, r × n)`, `J` the
//! link's body jacobian (centre-of-mass velocity and angular velocity per generalised velocity),
//! `r = p − com` and `M` the multibody's mass matrix. rapier keeps `M` factorised
//! (`Multibody::inv_augmented_mass`, from the start of the last sub-step, with its armature and
//! joint damping); the solve reuses one buffer.

use rapier3d::dynamics::{
    Multibody, MultibodyIndex, MultibodyJointSet, RigidBodyHandle, RigidBodySet,
};
use rapier3d::glamx::DVec3;
use rapier3d::na::DVector;

/// Reusable buffers of [`LinkInverseMass::along`].
#[derive(Debug, Clone, Default)]
pub(crate) struct LinkInverseMass {
    u: DVector<f32>,
    x: DVector<f32>,
    /// The points' rows `u_i` and `M⁻¹·u_i`, concatenated.
    rows: Vec<f64>,
    solved: Vec<f64>,
    /// Multibodies whose factor was seen with the right size (rapier's factor is empty until a
    /// multibody's first step, and nalgebra's solve panics on a size mismatch; reading the size
    /// allocates, so it is read until it is right, then remembered).
    sized: Vec<(MultibodyIndex, usize)>,
}

impl LinkInverseMass {
    /// Fills `u = Jᵀ·(dir, r × dir)` for the material point of link `body` at `point`, and
    /// returns its multibody. `None` when `body` is not a link or the multibody has kinematic
    /// links (rapier's factor then leaves their DOFs out).
    fn fill_row<'a>(
        &mut self,
        multibody_joints: &'a MultibodyJointSet,
        bodies: &RigidBodySet,
        body: RigidBodyHandle,
        point: DVec3,
        dir: DVec3,
    ) -> Option<(&'a Multibody, MultibodyIndex)> {
        let link_id = multibody_joints.rigid_body_link(body)?;
        let mb = multibody_joints.get_multibody(link_id.multibody)?;
        if mb.links().any(|l| l.joint().kinematic) {
            return None;
        }
        let ndofs = mb.ndofs();
        let rb = bodies.get(body)?;
        let jac = mb.body_jacobian(link_id.id);
        if ndofs == 0 || jac.ncols() != ndofs {
            return None;
        }
        let r = point - rb.mass_properties().world_com.as_dvec3();
        let r_x_n = r.cross(dir);
        // (nalgebra's resize clones; a new vector only when the size changes.)
        if self.u.len() != ndofs {
            self.u = DVector::zeros(ndofs);
        }
        for j in 0..ndofs {
            let c = |k: usize| f64::from(jac[(k, j)]);
            let lin = DVec3::new(c(0), c(1), c(2));
            let ang = DVec3::new(c(3), c(4), c(5));
            self.u[j] = (lin.dot(dir) + ang.dot(r_x_n)) as f32;
        }
        Some((mb, link_id.multibody))
    }

    /// Velocity of the material point of link `body` at `point` along the unit `dir`, m/s, from
    /// the multibody's generalised velocities (current after a step, where the link body's own
    /// velocity dates from the start of the last sub-step). `None` when `body` is not a link or its multibody has kinematic links.
    pub(crate) fn velocity_along(
        &mut self,
        multibody_joints: &MultibodyJointSet,
        bodies: &RigidBodySet,
        body: RigidBodyHandle,
        point: DVec3,
        dir: DVec3,
    ) -> Option<f64> {
        let (mb, _) = self.fill_row(multibody_joints, bodies, body, point, dir)?;
        let v: f64 = self
            .u
            .iter()
            .zip(mb.generalized_velocity().iter())
            .map(|(a, b)| f64::from(*a) * f64::from(*b))
            .sum();
        v.is_finite().then_some(v)
    }

    /// Adds the link's share of the points' mutual inverse effective masses to the row-major
    /// `n × n` block `out` (`n = points.len()`, each point a `(position, unit direction)`):
    /// `out[i·n + j] += u_iᵀ·M⁻¹·u_j`, the velocity change along direction `i` at point `i`
    /// per unit impulse along direction `j` at point `j`. Returns `false`, adding nothing, when
    /// `body` is not a link, the multibody has kinematic links (rapier's factor then leaves their
    /// DOFs out), or the factor is not usable yet (before the multibody's first step it is
    /// empty).
    pub(crate) fn add_coupling(
        &mut self,
        multibody_joints: &MultibodyJointSet,
        bodies: &RigidBodySet,
        body: RigidBodyHandle,
        points: &[(DVec3, DVec3)],
        out: &mut [f64],
    ) -> bool {
        let n = points.len();
        if n == 0 || out.len() != n * n {
            return false;
        }
        // Rows u_i, then x_i = M⁻¹·u_i, stored one after the other.
        let mut ndofs = 0;
        for (i, &(point, dir)) in points.iter().enumerate() {
            let Some((mb, index)) = self.fill_row(multibody_joints, bodies, body, point, dir)
            else {
                return false;
            };
            ndofs = mb.ndofs();
            if i == 0 {
                let lu = mb.inv_augmented_mass();
                let key = (index, ndofs);
                if !self.sized.contains(&key) {
                    if lu.l().nrows() != ndofs {
                        return false;
                    }
                    self.sized.retain(|(m, _)| *m != index);
                    self.sized.push(key);
                }
                self.rows.clear();
                self.solved.clear();
            }
            if self.x.len() != ndofs {
                self.x = DVector::zeros(ndofs);
            }
            self.x.copy_from(&self.u);
            if !mb.inv_augmented_mass().solve_mut(&mut self.x) {
                return false;
            }
            self.rows.extend(self.u.iter().map(|&v| f64::from(v)));
            self.solved.extend(self.x.iter().map(|&v| f64::from(v)));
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
