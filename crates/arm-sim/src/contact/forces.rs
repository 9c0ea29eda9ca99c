//! The force law applied to one pair's points: the Hunt–Crossley normal force shared over the
//! manifold points (`k/N_eff` each), regularised Coulomb friction bounded so that no step
//! reverses a slip, and the wrenches both bodies take.
//!
//! Spreading one lumped law over several points: the material's `k` is the stiffness of the
//! whole contact, so a face pressed in evenly at `N` points gives `k·δⁿ`, as a single point
//! would. Each point counts 1 towards `N_eff` while penetrating and a weight falling smoothly
//! to 0 as its gap grows to the participation band; why, and what it costs, is in
//! `docs/contact.md`.

use super::hunt_crossley::{friction_fraction, hunt_crossley_n, ContactLaw};
use super::pairs::{BodyRef, ContactPoint};
use super::ContactSample;
use rapier3d::dynamics::{RigidBody, RigidBodyHandle};
use rapier3d::geometry::ColliderHandle;
use rapier3d::glamx::DVec3;

/// Force and torque (about the body's centre of mass) accumulated on one body this step.
#[derive(Debug, Clone, Copy)]
pub(super) struct Wrench {
    pub(super) body: RigidBodyHandle,
    pub(super) force: DVec3,
    pub(super) torque: DVec3,
}

/// Inverse effective mass of the body at `point` along the unit `dir`, 1/kg: what a unit impulse
/// there changes the point's velocity by. Zero for a missing or non-dynamic body.
fn inverse_mass_along(rb: Option<&RigidBody>, point: DVec3, dir: DVec3) -> f64 {
    match rb.filter(|rb| rb.is_dynamic()) {
        Some(rb) => rigid_coupling(rb, point, dir, point, dir),
        None => 0.0,
    }
}

/// Velocity change of the rigid body's material point `pi` along `ni` per unit impulse at `pj`
/// along `nj`, 1/kg.
pub(super) fn rigid_coupling(rb: &RigidBody, pi: DVec3, ni: DVec3, pj: DVec3, nj: DVec3) -> f64 {
    let mp = rb.mass_properties();
    let com = mp.world_com;
    let (ri_x_n, rj_x_n) = ((pi - com).cross(ni), (pj - com).cross(nj));
    let angular = mp.effective_world_inv_inertia * rj_x_n;
    ni.dot(mp.effective_inv_mass * nj) + ri_x_n.dot(angular)
}

/// Adds `force` at `point` to the body's accumulated wrench (dynamic bodies only).
fn accumulate(wrenches: &mut Vec<Wrench>, body: BodyRef, point: DVec3, force: DVec3) {
    let Some((rb, handle)) = body.filter(|(rb, _)| rb.is_dynamic()) else {
        return;
    };
    let torque = (point - rb.mass_properties().world_com).cross(force);
    match wrenches.iter_mut().find(|w| w.body == handle) {
        Some(w) => {
            w.force += force;
            w.torque += torque;
        }
        None => wrenches.push(Wrench {
            body: handle,
            force,
            torque,
        }),
    }
}

/// How much a manifold point counts towards `N_eff`: 1 when penetrating, falling smoothly
/// (cubic smoothstep, zero slope at both ends) to 0 as its gap grows to `band_m`.
pub(super) fn participation(depth_m: f64, band_m: f64) -> f64 {
    if depth_m >= 0.0 {
        return 1.0;
    }
    let s = (1.0 + depth_m / band_m).clamp(0.0, 1.0);
    s * s * (3.0 - 2.0 * s)
}

/// The forces of one pair from its manifold points: accumulates them on both bodies and returns
/// the pair's sample. `dt` is `None` when the step length is unusable (no friction).
#[allow(clippy::too_many_arguments)]
pub(super) fn pair_forces(
    law: &ContactLaw,
    points: &[ContactPoint],
    body_s: BodyRef,
    body_o: BodyRef,
    dt: Option<f64>,
    band_m: f64,
    regularisation_m_s: f64,
    wrenches: &mut Vec<Wrench>,
    surface: ColliderHandle,
    other: ColliderHandle,
) -> ContactSample {
    let (rb_s, rb_o) = (body_s.map(|b| b.0), body_o.map(|b| b.0));
    // At least 1: the caller only passes pairs with a penetrating point.
    let n_eff: f64 = points
        .iter()
        .map(|p| participation(p.depth_m, band_m))
        .sum();
    // A lumped law shares its stiffness over the points; a per-point (Hertzian) one gives each
    // point its own, scaled by its `√R`.
    let share = if law.per_point() { 1.0 } else { 1.0 / n_eff };
    let elastic = |p: &ContactPoint| law.elastic_force_n(p.depth_m) * p.stiffness_factor * share;
    // Penetration rate, positive pressing in: the other body moving into the surface.
    let rate = |p: &ContactPoint| -p.relative_velocity.dot(p.normal);
    let normal_of =
        |p: &ContactPoint| hunt_crossley_n(elastic(p), law.alpha_s_per_m(p.depth_m), rate(p));
    // First pass for the totals: the friction bound shares out the normal force, the reported
    // rate and the fallback centre are weighted by the elastic force.
    let normal_total: f64 = points.iter().map(normal_of).sum();
    let elastic_total: f64 = points.iter().map(elastic).sum();
    let depth_max = points.iter().map(|p| p.depth_m).fold(0.0, f64::max);

    let mut friction_total = DVec3::ZERO;
    let (mut rate_sum, mut centre_weighted, mut centre_elastic) = (0.0, DVec3::ZERO, DVec3::ZERO);
    let (mut normal_weighted, mut normal_elastic) = (DVec3::ZERO, DVec3::ZERO);
    for p in points.iter().filter(|p| p.depth_m > 0.0) {
        let (e, f_n) = (elastic(p), normal_of(p));
        let w = if elastic_total > 0.0 {
            e / elastic_total
        } else {
            // Penetrations so small that δⁿ underflows.
            0.0
        };
        rate_sum += w * rate(p);
        centre_weighted += f_n * p.point;
        centre_elastic += w * p.point;
        normal_weighted += f_n * p.normal;
        normal_elastic += w * p.normal;

        let v_n = p.relative_velocity.dot(p.normal);
        let v_t = p.relative_velocity - v_n * p.normal;
        let slip = v_t.length();
        let mut friction = DVec3::ZERO;
        if slip > 0.0 && f_n > 0.0 && law.friction() > 0.0 {
            let dir = v_t / slip;
            let coulomb = law.friction() * f_n * friction_fraction(slip, regularisation_m_s);
            // The bound: this point's share of the force that would stop the slip in one step,
            // so friction can slow a slip to rest but never reverse it.
            let bound = dt.map_or(0.0, |dt| {
                let inv_mass =
                    inverse_mass_along(rb_s, p.point, dir) + inverse_mass_along(rb_o, p.point, dir);
                if inv_mass > 0.0 {
                    (f_n / normal_total) * slip / (inv_mass * dt)
                } else {
                    f64::INFINITY
                }
            });
            friction = -coulomb.min(bound) * dir;
        }
        friction_total += friction;
        // On the other body; the surface's body gets the opposite, at the same point.
        let force = f_n * p.normal + friction;
        accumulate(wrenches, body_o, p.point, force);
        accumulate(wrenches, body_s, p.point, -force);
    }

    let (point, normal) = if normal_total > 0.0 {
        (
            centre_weighted / normal_total,
            normal_weighted.normalize_or_zero(),
        )
    } else {
        (centre_elastic, normal_elastic.normalize_or_zero())
    };
    ContactSample {
        surface,
        other,
        normal_force_n: normal_total,
        friction_force_n: friction_total.length(),
        penetration_m: depth_max,
        penetration_rate_m_s: rate_sum,
        point_world: point.to_array(),
        normal_world: normal.to_array(),
    }
}

#[cfg(test)]
mod tests {
    use super::participation;

    #[test]
    fn participation_is_one_inside_and_fades_over_the_band() {
        assert_eq!(participation(1e-4, 1e-3), 1.0);
        assert_eq!(participation(0.0, 1e-3), 1.0);
        assert!((participation(-0.5e-3, 1e-3) - 0.5).abs() < 1e-12);
        assert_eq!(participation(-1e-3, 1e-3), 0.0);
        assert_eq!(participation(-2e-3, 1e-3), 0.0);
    }
}
