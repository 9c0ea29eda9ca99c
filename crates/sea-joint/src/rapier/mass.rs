//! The multibody's mass matrix from rapier's body jacobians, in `f64`, on the DOFs rapier's
//! solver integrates (kinematic ones left out).

use rapier3d::dynamics::{Multibody, RigidBodySet};
use rapier3d::math::Vector;

/// Marks a kinematic DOF in the reduced index map.
pub(super) const NONE: usize = usize::MAX;

/// Numbers the non-kinematic DOFs of `mb` as rapier's solver sees them: `reduced[dof]` is the
/// reduced index or [`NONE`]. Returns their count.
pub(super) fn reduced_numbering(mb: &Multibody, reduced: &mut Vec<usize>) -> usize {
    // Reduced (non-kinematic) DOF numbering, as rapier's solver sees it.
    let ndofs = mb.ndofs();
    reduced.clear();
    reduced.resize(ndofs, NONE);
    let mut nr = 0;
    for link in mb.links() {
        let kinematic = link.joint().kinematic;
        for k in 0..link.joint().ndofs() {
            if !kinematic {
                reduced[link.assembly_id() + k] = nr;
                nr += 1;
            }
        }
    }

    nr
}

/// `matrix` (row-major `nr × nr`) = `Σ Jᵀ·diag(m, I_world)·J` + armature over the links of `mb`,
/// on the reduced DOFs of [`reduced_numbering`].
pub(super) fn assemble_mass(
    mb: &Multibody,
    bodies: &RigidBodySet,
    reduced: &[usize],
    nr: usize,
    matrix: &mut Vec<f64>,
) {
    let ndofs = mb.ndofs();
    // Mass matrix M = Σ Jᵀ·diag(m, I_world)·J + armature, from the body jacobians.
    matrix.clear();
    matrix.resize(nr * nr, 0.0);
    for link in mb.links() {
        let Some(rb) = bodies.get(link.rigid_body_handle()) else {
            continue;
        };
        let props = &rb.mass_properties().local_mprops;
        let mass = f64::from(props.mass());
        let principal = props.principal_inertia();
        let frame = link.local_to_world().rotation * props.principal_inertia_local_frame;
        let axes = [frame * Vector::X, frame * Vector::Y, frame * Vector::Z];
        let mut inertia = [[0.0f64; 3]; 3];
        for (p, e) in axes.iter().enumerate() {
            let ip = f64::from(principal[p]);
            let e = [f64::from(e.x), f64::from(e.y), f64::from(e.z)];
            for r in 0..3 {
                for c in 0..3 {
                    inertia[r][c] += ip * e[r] * e[c];
                }
            }
        }
        let jac = mb.body_jacobian(link.link_id());
        if jac.ncols() != ndofs {
            continue;
        }
        for c1 in 0..ndofs {
            let r1 = reduced[c1];
            if r1 == NONE {
                continue;
            }
            let j1: [f64; 6] = std::array::from_fn(|k| f64::from(jac[(k, c1)]));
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
            for c2 in 0..ndofs {
                let r2 = reduced[c2];
                if r2 == NONE {
                    continue;
                }
                let mut s = 0.0;
                for (k, m) in mj1.iter().enumerate() {
                    s += m * f64::from(jac[(k, c2)]);
                }
                matrix[r1 * nr + r2] += s;
            }
        }
    }
    for (g, &r) in reduced.iter().enumerate().take(ndofs) {
        if r != NONE {
            matrix[r * nr + r] += mb.armature().get(g).map_or(0.0, |&a| f64::from(a));
        }
    }
}
