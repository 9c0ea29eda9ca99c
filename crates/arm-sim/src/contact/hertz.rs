//! Hertz's elastic contact of two curved bodies: the effective modulus and radius of a pair, the
//! stiffness `k = (4/3)·E*·√R` of `F = k·δ^(3/2)`, the local radius of curvature of a shape at a
//! contact point, and the closed forms of a Hertzian impact the tests check the force pass
//! against. No rapier state here beyond reading a shape's dimensions.
//!
//! K. L. Johnson, *Contact Mechanics* (Cambridge University Press, 1985), §4.2 (two elastic
//! spheres: `F = (4/3)·E*·√R·δ^(3/2)`, `1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂`,
//! `1/R = 1/R₁ + 1/R₂`) and §11.4 (the quasi-static impact of a sphere: maximum compression,
//! peak force and duration). The derivation and the assumptions (corners and edges as spherical
//! caps of an edge radius, the side of a cylinder as a sphere of its radius) are in
//! `docs/contact.md`.

use super::material::Elastic;
use rapier3d::glamx::DVec3;
use rapier3d::parry::shape::{Shape, TypedShape};

/// The constant of Hertz's impact duration: an elastic (`e = 1`) impact at speed `v` of reduced
/// mass `m` lasts `t = HERTZ_DURATION·(m²/(R·E*²·v))^(1/5)`. The duration is
/// `2·∫dδ/v(δ)` over the approach with `v(δ) = v·√(1 − (δ/δ_max)^(5/2))`, that is
/// `t = 2·(2/5)·B(2/5, 1/2)·δ_max/v = 2.9433·δ_max/v` (Johnson §11.4: 2.94), and
/// `2.9433·(15/16)^(2/5) = 2.8683`.
pub const HERTZ_DURATION: f64 = 2.868_266;

/// The effective modulus `E*` of two bodies, Pa: `1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂`. `None`
/// for the second body is a rigid one (`E₂ = ∞`).
pub fn effective_modulus_pa(a: &Elastic, b: Option<&Elastic>) -> f64 {
    let compliance = |e: &Elastic| (1.0 - e.poisson_ratio * e.poisson_ratio) / e.youngs_modulus_pa;
    1.0 / (compliance(a) + b.map_or(0.0, compliance))
}

/// The effective radius `R` of two surfaces with radii of curvature `r1_m` and `r2_m` at the
/// point of contact, m: `1/R = 1/R₁ + 1/R₂`, a flat surface being `f64::INFINITY`. Infinite when
/// both are flat (a flat-on-flat point, which Hertz's theory does not cover).
pub fn effective_radius_m(r1_m: f64, r2_m: f64) -> f64 {
    let curvature = 1.0 / r1_m + 1.0 / r2_m;
    if curvature > 0.0 {
        1.0 / curvature
    } else {
        f64::INFINITY
    }
}

/// Hertz's stiffness `k = (4/3)·E*·√R`, N/m^(3/2), of `F = k·δ^(3/2)`.
pub fn stiffness(effective_modulus_pa: f64, effective_radius_m: f64) -> f64 {
    4.0 / 3.0 * effective_modulus_pa * effective_radius_m.sqrt()
}

/// The radius of curvature of `shape` at `local_point` (in the shape's own frame, on or near its
/// surface), m, `f64::INFINITY` where it is flat:
/// - a ball, a capsule: their radius;
/// - a cuboid: `edge_radius_m` within `edge_radius_m` of two or more faces (an edge or a corner,
///   taken as rounded with that radius: the round's surface lies there), flat elsewhere;
/// - a cylinder: `edge_radius_m` on the rim (within `edge_radius_m` of the side and of a cap),
///   the cylinder's radius on the side (a line contact taken as a sphere's; see `docs/contact.md`),
///   flat on a cap;
/// - a rounded cuboid: flat on its faces, its border radius on the rounds of its edges and
///   corners (where the point lies beyond the inner box in two or three directions);
/// - parry's other rounded shapes: their border radius;
/// - anything else: flat.
pub fn local_radius_m(shape: &dyn Shape, local_point: DVec3, edge_radius_m: f64) -> f64 {
    let tol = edge_radius_m;
    match shape.as_typed_shape() {
        TypedShape::Ball(b) => b.radius,
        TypedShape::Capsule(c) => c.radius,
        TypedShape::Cuboid(c) => {
            let h = c.half_extents;
            let near = (0..3)
                .filter(|&i| local_point[i].abs() >= h[i] - tol)
                .count();
            if near >= 2 {
                edge_radius_m
            } else {
                f64::INFINITY
            }
        }
        TypedShape::Cylinder(c) => {
            let radial = local_point.x.hypot(local_point.z);
            let side = radial >= c.radius - tol;
            let cap = local_point.y.abs() >= c.half_height - tol;
            match (side, cap) {
                (true, true) => edge_radius_m,
                (true, false) => c.radius,
                _ => f64::INFINITY,
            }
        }
        TypedShape::RoundCuboid(r) => {
            // Flat where the point lies beyond the inner box in one direction only (a face), on
            // the round where it lies beyond it in two or three (an edge or a corner).
            let h = r.inner_shape.half_extents;
            let beyond = (0..3).filter(|&i| local_point[i].abs() > h[i]).count();
            if beyond >= 2 {
                r.border_radius
            } else {
                f64::INFINITY
            }
        }
        TypedShape::RoundCylinder(r) => r.border_radius,
        TypedShape::RoundCone(r) => r.border_radius,
        TypedShape::RoundConvexPolyhedron(r) => r.border_radius,
        TypedShape::RoundTriangle(r) => r.border_radius,
        _ => f64::INFINITY,
    }
}

/// Hertz's closed forms for a sphere-like impact at speed `v`: reduced mass `m`, effective modulus
/// `E*` and radius `R` (Johnson §11.4), for an elastic impact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzImpact {
    /// Maximum compression `δ_max = (15·m·v²/(16·E*·√R))^(2/5)`, m.
    pub max_compression_m: f64,
    /// Peak force `k·δ_max^(3/2)`, N.
    pub peak_force_n: f64,
    /// Contact duration `2.868·(m²/(R·E*²·v))^(1/5)`, s.
    pub duration_s: f64,
}

impl HertzImpact {
    /// The closed forms for reduced mass `mass_kg`, speed `speed_m_s`, `E*` and `R`.
    pub fn new(
        mass_kg: f64,
        speed_m_s: f64,
        effective_modulus_pa: f64,
        effective_radius_m: f64,
    ) -> Self {
        let (m, v, e, r) = (mass_kg, speed_m_s, effective_modulus_pa, effective_radius_m);
        let max_compression_m = (15.0 * m * v * v / (16.0 * e * r.sqrt())).powf(0.4);
        Self {
            max_compression_m,
            peak_force_n: stiffness(e, r) * max_compression_m.powf(1.5),
            duration_s: HERTZ_DURATION * (m * m / (r * e * e * v)).powf(0.2),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rapier3d::glamx::DVec3;
    use rapier3d::parry::shape::{Ball, Cuboid, Cylinder, RoundShape};

    fn steel() -> Elastic {
        Elastic {
            youngs_modulus_pa: 200e9,
            poisson_ratio: 0.3,
            edge_radius_m: 1e-3,
        }
    }

    #[test]
    fn effective_modulus_of_like_bodies_and_on_a_rigid_one() {
        // Two equal bodies: E* = E/(2·(1 − ν²)) = 200e9/1.82.
        let like = effective_modulus_pa(&steel(), Some(&steel()));
        assert!((like - 200e9 / 1.82).abs() < 1e-6 * like, "{like}");
        let rigid = effective_modulus_pa(&steel(), None);
        assert!((rigid - 200e9 / 0.91).abs() < 1e-6 * rigid, "{rigid}");
    }

    #[test]
    fn effective_radius_and_stiffness() {
        assert_eq!(effective_radius_m(0.02, f64::INFINITY), 0.02);
        assert!((effective_radius_m(0.02, 0.02) - 0.01).abs() < 1e-15);
        assert_eq!(
            effective_radius_m(f64::INFINITY, f64::INFINITY),
            f64::INFINITY
        );
        // k = (4/3)·1e11·√0.01 = 1.333e10.
        let k = stiffness(1e11, 0.01);
        assert!((k - 4.0 / 3.0 * 1e10).abs() < 1e-3, "{k}");
    }

    #[test]
    fn local_radii_of_the_shapes() {
        let ball = Ball::new(0.03);
        assert!((local_radius_m(&ball, DVec3::new(0.0, 0.0, -0.03), 1e-3) - 0.03).abs() < 1e-9);
        let cube = Cuboid::new(DVec3::new(0.1, 0.05, 0.01));
        // Face centre, an edge, a corner.
        let face = DVec3::new(0.0, 0.0, 0.01);
        assert_eq!(local_radius_m(&cube, face, 1e-3), f64::INFINITY);
        let edge = DVec3::new(0.0995, 0.0, 0.01);
        assert_eq!(local_radius_m(&cube, edge, 1e-3), 1e-3);
        let corner = DVec3::new(0.1, 0.05, 0.01);
        assert_eq!(local_radius_m(&cube, corner, 2e-3), 2e-3);
        let cyl = Cylinder::new(0.1, 0.015);
        let side = DVec3::new(0.015, 0.0, 0.0);
        assert!((local_radius_m(&cyl, side, 1e-3) - 0.015).abs() < 1e-9);
        let rim = DVec3::new(0.0, 0.1, 0.015);
        assert_eq!(local_radius_m(&cyl, rim, 1e-3), 1e-3);
        let cap = DVec3::new(0.0, 0.1, 0.0);
        assert_eq!(local_radius_m(&cyl, cap, 1e-3), f64::INFINITY);
        // A rounded cuboid: inner half extents 0.05, border 2 mm.
        let round = RoundShape {
            inner_shape: Cuboid::new(DVec3::splat(0.05)),
            border_radius: 2e-3,
        };
        let on_face = DVec3::new(0.01, 0.052, -0.03);
        assert_eq!(local_radius_m(&round, on_face, 1e-3), f64::INFINITY);
        let s = 2e-3 / 2f64.sqrt();
        let on_edge = DVec3::new(0.05 + s, 0.05 + s, 0.0);
        assert_eq!(local_radius_m(&round, on_edge, 1e-3), 2e-3);
    }

    #[test]
    fn closed_forms_are_consistent() {
        // Energy: the work k·δ^(5/2)/(5/2) at δ_max is the kinetic energy m·v²/2.
        let (m, v, e, r) = (0.3, 1.4, 1.1e11, 0.03);
        let h = HertzImpact::new(m, v, e, r);
        let work = stiffness(e, r) * h.max_compression_m.powf(2.5) / 2.5;
        assert!((work - 0.5 * m * v * v).abs() < 1e-12 * work, "{work}");
        // Johnson's t = 2.94·δ_max/v.
        let t = 2.943_275 * h.max_compression_m / v;
        assert!(
            (h.duration_s - t).abs() < 1e-6 * t,
            "{} vs {t}",
            h.duration_s
        );
    }
}
