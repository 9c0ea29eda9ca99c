//! The contact force on a collider from rapier's own (rigid) contacts, read back after a step,
//! so that a strike on a hard surface can be reported in newtons like one on a compliant pad.
//!
//! Rapier stores, per solver contact, the normal impulse it applied over the step; the force is
//! their sum divided by the step, as rapier's own contact-force events compute it. Only normal
//! impulses are summed: rapier keeps friction impulses in a per-contact tangent basis it does
//! not expose, so friction is not included.

use super::error::ContactError;
use rapier3d::geometry::{ColliderHandle, NarrowPhase};

/// The rigid contact force on one collider over the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidContactForce {
    /// Vector sum of the normal contact forces on the collider, world frame, N.
    pub force_world_n: [f64; 3],
    /// Sum of the normal forces' magnitudes, N (equal to the vector's length when all contacts
    /// push the same way; larger when the collider is squeezed from several sides).
    pub normal_force_n: f64,
    /// Number of contact pairs that carried a non-zero impulse.
    pub pairs_in_contact: usize,
}

/// The normal force rapier's contacts exerted on `collider` during the last step of length
/// `dt_s` (s, the `IntegrationParameters::dt` of that step). Call it after `PhysicsPipeline::step`.
///
/// Compliant pairs contribute nothing (rapier does not solve them; their forces are the
/// [`ContactSample`](super::ContactSample)s). With CCD substeps, the impulses are those of the
/// last substep and `dt_s` should be that substep's length. A collider with no contact pair
/// (or not in the narrow phase) reads zero.
pub fn rigid_contact_force(
    narrow_phase: &NarrowPhase,
    collider: ColliderHandle,
    dt_s: f64,
) -> Result<RigidContactForce, ContactError> {
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(ContactError::InvalidValue {
            field: "dt_s".to_string(),
            value: dt_s,
            reason: "the step length must be finite and positive",
        });
    }
    let mut force = [0.0f64; 3];
    let mut magnitude = 0.0;
    let mut pairs_in_contact = 0;
    for pair in narrow_phase.contact_pairs_with(collider) {
        // Each manifold's impulse pushes along its normal, which points from `collider1` to
        // `collider2`: `collider2` is pushed along it, `collider1` against it.
        let sign = if pair.collider2 == collider {
            1.0
        } else {
            -1.0
        };
        let impulse = pair.total_impulse();
        let impulse_magnitude = pair.total_impulse_magnitude();
        if impulse_magnitude == 0.0 {
            continue;
        }
        pairs_in_contact += 1;
        magnitude += impulse_magnitude / dt_s;
        for (f, j) in force.iter_mut().zip(impulse.to_array()) {
            *f += sign * j / dt_s;
        }
    }
    Ok(RigidContactForce {
        force_world_n: force,
        normal_force_n: magnitude,
        pairs_in_contact,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_step_is_refused_and_no_pair_reads_zero() {
        let narrow_phase = NarrowPhase::new();
        for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            let err = rigid_contact_force(&narrow_phase, ColliderHandle::invalid(), dt)
                .expect_err("bad step");
            assert!(err.to_string().contains("dt_s"), "{err}");
        }
        let none = rigid_contact_force(&narrow_phase, ColliderHandle::invalid(), 1e-3)
            .expect("valid step");
        assert_eq!(none.force_world_n, [0.0; 3]);
        assert_eq!(none.pairs_in_contact, 0);
    }
}
