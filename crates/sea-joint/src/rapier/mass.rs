//! A multibody's inverse mass: the one source of `M⁻¹` for whatever couples a force to a
//! multibody implicitly — the SEA drive's `W` (`super::step`) and the points of arm-sim's held
//! contacts on links. What it computes, and how it differs from rapier's own factor, is on
//! [`MultibodyInverseMass`].

use crate::coupling::{cholesky, cholesky_solve};
use rapier3d::dynamics::{Multibody, RigidBodySet};
use rapier3d::math::Vector;

/// Marks a kinematic DOF in the reduced index map.
const NONE: usize = usize::MAX;

/// A multibody's mass matrix, factorised: [`MultibodyInverseMass::load`] assembles `M` in
/// `f64` from rapier's body jacobians at the multibody's present configuration, on the DOFs
/// rapier's solver integrates, and factorises it (Cholesky); [`MultibodyInverseMass::solve`]
/// applies `M⁻¹`. The SEA drive takes its `W` from it, and arm-sim's held contacts on links the
/// coupling of their points.
///
/// `M = Σ_links Jᵀ·diag(m, I_world)·J + armature`, `J` a link's body jacobian (its centre of
/// mass's velocity and its angular velocity per generalised velocity). rapier keeps a factor of
/// its own (`Multibody::inv_augmented_mass`), but from the start of its last sub-step
/// (one sub-step behind the present configuration), and of the *augmented* matrix, which adds
/// each DOF's joint damping times the sub-step `h` and its implicit spring's stiffness times
/// `h²` to the diagonal. Here damping and springs are forces like gravity, which the users learn
/// from the last step ([`crate::coupling::OtherForces`]); the drive zeroes both on the DOFs it
/// drives (rapier's default damping of 0.1 N·m·s/rad on the others would add 2.5e-5 kg·m² at
/// `h` = 0.25 ms). Test: `rapier_inverse_mass`, the two agree to round-off without damping.
///
/// Vectors are in the *reduced* numbering: the multibody's DOFs in order, kinematic ones left
/// out, as rapier's solver sees them ([`MultibodyInverseMass::reduced_index`]). Allocates
/// nothing once its buffers have grown to the largest multibody loaded.
#[derive(Debug, Clone, Default)]
pub struct MultibodyInverseMass {
    /// `reduced[dof]`: the reduced index of a multibody DOF, or [`NONE`].
    reduced: Vec<usize>,
    /// Number of reduced DOFs.
    count: usize,
    /// `M`'s lower triangle (the reduced numbering keeps the DOFs' order, so `c2 ≤ c1` is
    /// `r2 ≤ r1`), factorised in place into `L` (row-major `count × count`; the upper triangle
    /// is never written nor read).
    factor: Vec<f64>,
    factorised: bool,
}

impl MultibodyInverseMass {
    /// Nothing loaded.
    pub fn new() -> Self {
        Self::default()
    }

    /// Assembles and factorises `mb`'s mass matrix at the configuration of its last forward
    /// kinematics (rapier's step ends with one, so after a step it is the present one; after
    /// setting coordinates by hand, call `Multibody::forward_kinematics` first). Returns
    /// whether the factor is usable ([`Self::is_factorised`]). It is not when a link's body is
    /// missing from `bodies`, when a link's body jacobian does not span the multibody's DOFs
    /// (before its first forward kinematics), or when `M` is not positive definite — as before
    /// the bodies' first step, when rapier has not computed their mass properties yet (call
    /// `RigidBody::recompute_mass_properties_from_colliders` after building to have them from
    /// the start). The reduced numbering is set in every case.
    pub fn load(&mut self, mb: &Multibody, bodies: &RigidBodySet) -> bool {
        self.number(mb);
        self.factorised = self.assemble(mb, bodies) && cholesky(&mut self.factor, self.count);
        self.factorised
    }

    /// Whether the last [`Self::load`] left a usable factor.
    pub fn is_factorised(&self) -> bool {
        self.factorised
    }

    /// The number of DOFs rapier's solver integrates: the length of [`Self::solve`]'s vectors.
    pub fn dofs(&self) -> usize {
        self.count
    }

    /// The reduced index of the loaded multibody's DOF `dof` (`link.assembly_id()` plus the
    /// DOF's index among its joint's free ones); `None` for a kinematic DOF or one past the end.
    pub fn reduced_index(&self, dof: usize) -> Option<usize> {
        self.reduced.get(dof).copied().filter(|&r| r != NONE)
    }

    /// `x = M⁻¹·b` in place, in the reduced numbering. Returns `false`, leaving `b` as it was,
    /// when there is no usable factor or `b`'s length is not [`Self::dofs`].
    pub fn solve(&self, b: &mut [f64]) -> bool {
        if !self.factorised || b.len() != self.count {
            return false;
        }
        cholesky_solve(&self.factor, self.count, b);
        true
    }

    /// The block of `M⁻¹` on the reduced DOFs `dofs`: `w[a·n + b] = (M⁻¹)[dofs[a]][dofs[b]]`,
    /// `n = dofs.len()`, written into `w` (resized). With `M = L·Lᵀ`, `M⁻¹ = L⁻ᵀ·L⁻¹`, so the
    /// block is the dot products of the columns `L⁻¹·e_d` — one forward substitution per DOF,
    /// starting at the DOF's own row (the entries above are zero), where solving `M·x = e_d`
    /// takes a forward and a backward pass over every row. `scratch` holds those columns.
    /// Returns `false`, `w` zeroed, without a usable factor or for an index out of range.
    pub fn inverse_block(&self, dofs: &[usize], scratch: &mut Vec<f64>, w: &mut Vec<f64>) -> bool {
        let (n, count) = (dofs.len(), self.count);
        w.clear();
        w.resize(n * n, 0.0);
        if !self.factorised || dofs.iter().any(|&d| d >= count) {
            return false;
        }
        let l = &self.factor;
        scratch.clear();
        scratch.resize(n * count, 0.0);
        for (k, &d) in dofs.iter().enumerate() {
            let y = &mut scratch[k * count..(k + 1) * count];
            y[d] = 1.0 / l[d * count + d];
            for i in d + 1..count {
                let mut s = 0.0;
                for j in d..i {
                    s -= l[i * count + j] * y[j];
                }
                y[i] = s / l[i * count + i];
            }
        }
        for a in 0..n {
            for b in 0..=a {
                // Rows above both DOFs' own are zero in both columns.
                let start = dofs[a].max(dofs[b]);
                let (ya, yb) = (&scratch[a * count..], &scratch[b * count..]);
                let dot: f64 = (start..count).map(|i| ya[i] * yb[i]).sum();
                w[a * n + b] = dot;
                w[b * n + a] = dot;
            }
        }
        true
    }

    /// Numbers the non-kinematic DOFs of `mb` as rapier's solver sees them.
    fn number(&mut self, mb: &Multibody) {
        self.reduced.clear();
        self.reduced.resize(mb.ndofs(), NONE);
        self.count = 0;
        for link in mb.links() {
            let kinematic = link.joint().kinematic;
            for k in 0..link.joint().ndofs() {
                if !kinematic {
                    self.reduced[link.assembly_id() + k] = self.count;
                    self.count += 1;
                }
            }
        }
    }

    /// `factor` = `Σ Jᵀ·diag(m, I_world)·J` + armature over the links of `mb`, on the reduced
    /// DOFs. `false` when a link's body is missing or its jacobian does not fit.
    fn assemble(&mut self, mb: &Multibody, bodies: &RigidBodySet) -> bool {
        let (ndofs, nr) = (mb.ndofs(), self.count);
        let (reduced, matrix) = (&self.reduced, &mut self.factor);
        matrix.clear();
        matrix.resize(nr * nr, 0.0);
        for link in mb.links() {
            let Some(rb) = bodies.get(link.rigid_body_handle()) else {
                return false;
            };
            let props = &rb.mass_properties().local_mprops;
            let mass = props.mass();
            let principal = props.principal_inertia();
            let frame = link.local_to_world().rotation * props.principal_inertia_local_frame;
            let axes = [frame * Vector::X, frame * Vector::Y, frame * Vector::Z];
            let mut inertia = [[0.0f64; 3]; 3];
            for (p, e) in axes.iter().enumerate() {
                let ip = principal[p];
                let e = [e.x, e.y, e.z];
                for r in 0..3 {
                    for c in 0..3 {
                        inertia[r][c] += ip * e[r] * e[c];
                    }
                }
            }
            let jac = mb.body_jacobian(link.link_id());
            if jac.ncols() != ndofs {
                return false;
            }
            for c1 in 0..ndofs {
                let r1 = reduced[c1];
                if r1 == NONE {
                    continue;
                }
                let j1: [f64; 6] = std::array::from_fn(|k| jac[(k, c1)]);
                if j1.iter().all(|&x| x == 0.0) {
                    continue;
                }
                let mj1 = [
                    mass * j1[0],
                    mass * j1[1],
                    mass * j1[2],
                    inertia[0][0] * j1[3] + inertia[0][1] * j1[4] + inertia[0][2] * j1[5],
                    inertia[1][0] * j1[3] + inertia[1][1] * j1[4] + inertia[1][2] * j1[5],
                    inertia[2][0] * j1[3] + inertia[2][1] * j1[4] + inertia[2][2] * j1[5],
                ];
                // Only the lower triangle: the Cholesky factorisation reads no other entry.
                for c2 in 0..=c1 {
                    let r2 = reduced[c2];
                    if r2 == NONE {
                        continue;
                    }
                    let mut s = 0.0;
                    for (k, m) in mj1.iter().enumerate() {
                        s += m * jac[(k, c2)];
                    }
                    matrix[r1 * nr + r2] += s;
                }
            }
        }
        for (g, &r) in reduced.iter().enumerate() {
            if r != NONE {
                matrix[r * nr + r] += mb.armature().get(g).map_or(0.0, |&a| a);
            }
        }
        true
    }
}
