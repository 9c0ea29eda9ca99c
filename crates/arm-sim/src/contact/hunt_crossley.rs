//! The contact force laws, as plain functions of penetration and velocity: the Hunt–Crossley
//! normal force, its series combination for two compliant surfaces touching, and regularised
//! Coulomb friction. No rapier types here, so the laws can be checked on their own.
//!
//! Hunt–Crossley (K. H. Hunt and F. R. E. Crossley, "Coefficient of restitution interpreted as
//! damping in vibroimpact", J. Appl. Mech. 42, 1975):
//! `F = k·δⁿ·(1 + (3/2)·α·δ̇)` with `δ ≥ 0` the penetration (m), `δ̇` its rate (m/s, positive
//! pressing in), `k` in N/mⁿ and `α` in s/m. The damping vanishes with the penetration, so the
//! force is continuous at first touch and at separation. On separation `δ̇ < 0`, and where
//! `δ̇ < −2/(3α)` the law would pull the surfaces together; the force is clamped at zero instead,
//! because a dry contact does not adhere.

use super::material::Material;

/// One compliant layer of a contact: stiffness `k` (N/mⁿ), exponent `n`, damping `α` (s/m).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Layer {
    stiffness: f64,
    exponent: f64,
    alpha_s_per_m: f64,
}

impl Layer {
    fn of(material: &Material) -> Self {
        Self {
            stiffness: material.stiffness_n_per_m,
            exponent: material.exponent,
            alpha_s_per_m: material.damping,
        }
    }

    fn elastic_n(&self, depth_m: f64) -> f64 {
        if depth_m > 0.0 {
            self.stiffness * depth_m.powf(self.exponent)
        } else {
            0.0
        }
    }
}

/// The force law of one contact pair: a compliant surface against a rigid body, or two compliant
/// surfaces in series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLaw {
    first: Layer,
    second: Option<Layer>,
    friction: f64,
    /// Whether each contact point is a contact of its own (Hertz: the stiffness scales with
    /// the point's `√R`) rather than a share of one lumped stiffness.
    per_point: bool,
}

impl ContactLaw {
    /// A compliant surface against anything rigid: the surface's own law and friction.
    pub fn single(surface: &Material) -> Self {
        Self {
            first: Layer::of(surface),
            second: None,
            friction: surface.friction,
            per_point: false,
        }
    }

    /// A Hertzian pair: `F = (4/3)·E*·√R·δ^(3/2)·(1 + (3/2)·α·δ̇)` at each contact point, with
    /// `E*` the pair's effective modulus (Pa), `α` its damping (s/m) and `μ` its friction; the
    /// law's stiffness is `(4/3)·E*` and each point scales it by its own `√R`
    /// ([`ContactLaw::per_point`]).
    pub fn hertz(effective_modulus_pa: f64, alpha_s_per_m: f64, friction: f64) -> Self {
        Self {
            first: Layer {
                stiffness: 4.0 / 3.0 * effective_modulus_pa,
                exponent: 1.5,
                alpha_s_per_m,
            },
            second: None,
            friction,
            per_point: true,
        }
    }

    /// Whether each contact point is a contact of its own, its force the law's times the point's
    /// stiffness factor (`√R` for Hertz), or a share `1/N_eff` of one lumped contact.
    pub fn per_point(&self) -> bool {
        self.per_point
    }

    /// Two compliant surfaces pressed together: the two layers in series (the same force through
    /// both, the penetration shared between them), and the mean of their friction coefficients
    /// (rapier's default `Average` combine rule, so a soft pair combines as a rigid one would).
    pub fn series(a: &Material, b: &Material) -> Self {
        Self {
            first: Layer::of(a),
            second: Some(Layer::of(b)),
            friction: 0.5 * (a.friction + b.friction),
            per_point: false,
        }
    }

    /// Coulomb friction coefficient of the pair, dimensionless.
    pub fn friction(&self) -> f64 {
        self.friction
    }

    /// How the total penetration `depth_m` splits between the two layers at elastic equilibrium
    /// `k₁·δ₁^n₁ = k₂·δ₂^n₂`, `δ₁ + δ₂ = δ`: `(δ₁, δ₂)`, m. A single layer takes all of it.
    fn split(&self, depth_m: f64) -> (f64, f64) {
        let Some(second) = self.second else {
            return (depth_m, 0.0);
        };
        if depth_m <= 0.0 {
            return (0.0, 0.0);
        }
        let first = self.first;
        if first.exponent == second.exponent {
            // Closed form: δᵢ = (F/kᵢ)^(1/n), so δᵢ/δ = kᵢ^(−1/n) / Σ kⱼ^(−1/n).
            let c1 = first.stiffness.powf(-1.0 / first.exponent);
            let c2 = second.stiffness.powf(-1.0 / second.exponent);
            let d1 = depth_m * c1 / (c1 + c2);
            return (d1, depth_m - d1);
        }
        // Different exponents: bisect on δ₁, where k₁δ₁^n₁ − k₂(δ − δ₁)^n₂ rises monotonically
        // from negative to positive. 64 halvings reach f64 resolution; no allocation.
        let (mut lo, mut hi) = (0.0, depth_m);
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if first.elastic_n(mid) < second.elastic_n(depth_m - mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let d1 = 0.5 * (lo + hi);
        (d1, depth_m - d1)
    }

    /// Elastic (undamped) normal force at penetration `depth_m`, N; zero when not penetrating.
    pub fn elastic_force_n(&self, depth_m: f64) -> f64 {
        let (d1, _) = self.split(depth_m);
        self.first.elastic_n(d1)
    }

    /// Hunt–Crossley damping `α` of the pair at penetration `depth_m`, s/m. For two layers, each
    /// layer's `α` weighted by its share of the penetration: the exact value when one layer is
    /// much stiffer than the other (it then takes no penetration and no damping), and an
    /// approximation between (the layers' rates differ from their static shares in motion).
    pub fn alpha_s_per_m(&self, depth_m: f64) -> f64 {
        match self.second {
            None => self.first.alpha_s_per_m,
            Some(second) => {
                let (d1, d2) = self.split(depth_m);
                if d1 + d2 > 0.0 {
                    (self.first.alpha_s_per_m * d1 + second.alpha_s_per_m * d2) / (d1 + d2)
                } else {
                    0.5 * (self.first.alpha_s_per_m + second.alpha_s_per_m)
                }
            }
        }
    }

    /// The clamped Hunt–Crossley normal force at penetration `depth_m` (m) and penetration rate
    /// `rate_m_s` (m/s, positive pressing in), N: never negative.
    pub fn normal_force_n(&self, depth_m: f64, rate_m_s: f64) -> f64 {
        hunt_crossley_n(
            self.elastic_force_n(depth_m),
            self.alpha_s_per_m(depth_m),
            rate_m_s,
        )
    }
}

/// `F_el·(1 + (3/2)·α·δ̇)` clamped at zero, N: the Hunt–Crossley force from its elastic part
/// `elastic_n` (N), damping `alpha_s_per_m` (s/m) and penetration rate `rate_m_s` (m/s).
pub fn hunt_crossley_n(elastic_n: f64, alpha_s_per_m: f64, rate_m_s: f64) -> f64 {
    (elastic_n * (1.0 + 1.5 * alpha_s_per_m * rate_m_s)).max(0.0)
}

/// The restitution of a Hunt–Crossley impact with damping `alpha_s_per_m` (s/m) at impact speed
/// `impact_speed_m_s` (m/s), dimensionless, for any exponent `n`.
///
/// Exact, not the first-order estimate: along the impact, `m·v·dv/dδ = −k·δⁿ·(1 + a·v/v₀)`
/// with `a = (3/2)·α·v₀`, and in the variable `s = δⁿ⁺¹/(n + 1)` this no longer involves `n`.
/// Integrating from the approach speed to the rebound speed `e·v₀`, back at `s = 0`, gives
/// `a·(1 + e) = ln((1 + a)/(1 − a·e))` (derivation in `docs/contact.md`); its root `e` in
/// `(0, min(1, 1/a))` is found by bisection (the left side less the right falls with `e`). The
/// force never clamps before separation in a single impact: the rebound speed stays below
/// `v₀/a`, where the damping would cancel the spring. 1 for a negative or non-finite input.
pub fn restitution_for_alpha(alpha_s_per_m: f64, impact_speed_m_s: f64) -> f64 {
    let a = 1.5 * alpha_s_per_m * impact_speed_m_s;
    if !(a.is_finite() && a > 0.0) {
        return 1.0;
    }
    let excess = |e: f64| a * (1.0 + e) - (1.0 + a).ln() + (1.0 - a * e).ln();
    let (mut lo, mut hi) = (0.0, (1.0 / a).min(1.0));
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The Hunt–Crossley damping `α` (s/m) that gives restitution `restitution` at impact speed
/// `impact_speed_m_s`, for any exponent: the exact inverse of [`restitution_for_alpha`], the root
/// `a = (3/2)·α·v` in `(0, 1/e)` of `a·(1 + e) = ln((1 + a)/(1 − a·e))`, by bisection.
///
/// Hunt and Crossley's first-order result `α = (1 − e)/v` (for `e` near 1) is within 5 % of this
/// for `e ≥ 0.95` but understates the damping needed for lower restitution: it gives `e = 0.66`
/// where 0.5 was asked (this gives `α·v = 0.955` there; `docs/contact.md` tabulates both).
/// `None` unless the restitution lies within 0 (excluded: no finite damping stops the rebound)
/// to 1 and the speed is finite and positive.
pub fn alpha_for_restitution(restitution: f64, impact_speed_m_s: f64) -> Option<f64> {
    let e = restitution;
    let valid = e > 0.0 && e <= 1.0 && impact_speed_m_s.is_finite() && impact_speed_m_s > 0.0;
    if !valid {
        return None;
    }
    if e == 1.0 {
        return Some(0.0);
    }
    // a·(1 + e) − ln(1 + a) + ln(1 − a·e): positive just above a = 0 (it starts as
    // a²·(1 − e²)/2), −∞ at a = 1/e, one root between.
    let excess = |a: f64| a * (1.0 + e) - (1.0 + a).ln() + (1.0 - a * e).ln();
    let (mut lo, mut hi) = (0.0, 1.0 / e);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if mid > 0.0 && excess(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi) / (1.5 * impact_speed_m_s))
}

/// Regularised Coulomb friction's fraction of `μ·F_n` at slip speed `slip_m_s` (m/s):
/// `s/√(s² + ε²)` with `ε = regularisation_m_s`. It rises smoothly from 0 at rest to 1 when
/// sliding, so the friction force has no discontinuity at zero slip for the explicit integrator
/// to chatter on; at `s = 10·ε` it is within 0.5 % of full Coulomb friction.
pub fn friction_fraction(slip_m_s: f64, regularisation_m_s: f64) -> f64 {
    let s = slip_m_s.abs();
    if s == 0.0 {
        return 0.0;
    }
    s / (s * s + regularisation_m_s * regularisation_m_s).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pad(k: f64, n: f64, alpha: f64, mu: f64) -> Material {
        Material {
            stiffness_n_per_m: k,
            exponent: n,
            damping: alpha,
            friction: mu,
            ..Material::rubber()
        }
    }

    #[test]
    fn linear_law_and_no_adhesion() {
        let law = ContactLaw::single(&pad(1e5, 1.0, 0.2, 0.8));
        assert_eq!(law.normal_force_n(-1e-3, 0.0), 0.0);
        assert!((law.normal_force_n(1e-3, 0.0) - 100.0).abs() < 1e-9);
        // Pressing in at 1 m/s: 1 + 1.5·0.2·1 = 1.3.
        assert!((law.normal_force_n(1e-3, 1.0) - 130.0).abs() < 1e-9);
        // Pulling out faster than 2/(3α) = 3.33 m/s would be adhesive: clamped.
        assert_eq!(law.normal_force_n(1e-3, -4.0), 0.0);
    }

    #[test]
    fn series_of_equal_layers_halves_the_stiffness() {
        let law = ContactLaw::series(&pad(1e5, 1.0, 0.2, 0.6), &pad(1e5, 1.0, 0.4, 1.0));
        assert!((law.elastic_force_n(2e-3) - 100.0).abs() < 1e-9);
        assert!((law.alpha_s_per_m(2e-3) - 0.3).abs() < 1e-12);
        assert!((law.friction() - 0.8).abs() < 1e-12);
    }

    #[test]
    fn series_with_different_exponents_balances_the_layers() {
        let (a, b) = (pad(1e5, 1.0, 0.2, 0.8), pad(3e6, 1.5, 0.2, 0.8));
        let law = ContactLaw::series(&a, &b);
        let depth = 4e-3;
        let (d1, d2) = law.split(depth);
        assert!((d1 + d2 - depth).abs() < 1e-15);
        let (f1, f2) = (1e5 * d1, 3e6 * d2.powf(1.5));
        assert!((f1 - f2).abs() < 1e-9 * f1, "{f1} vs {f2}");
        // Softer than either layer alone.
        assert!(law.elastic_force_n(depth) < 1e5 * depth);
        assert!(law.elastic_force_n(depth) < 3e6 * depth.powf(1.5));
    }

    #[test]
    fn friction_fraction_is_smooth_and_saturates() {
        assert_eq!(friction_fraction(0.0, 1e-3), 0.0);
        assert!((friction_fraction(1e-3, 1e-3) - 0.5f64.sqrt()).abs() < 1e-12);
        assert!(friction_fraction(1e-2, 1e-3) > 0.995);
        assert!(friction_fraction(-1.0, 1e-3) > 0.999_999);
    }

    #[test]
    fn alpha_from_restitution() {
        // Near e = 1, Hunt and Crossley's α = (1 − e)/v: 1 − e = 0.01 at 2 m/s gives 0.005 s/m
        // to the first order; the next term is about (1 − e) of it, 1 % here (the series of
        // a·(1 + e) = ln((1 + a)/(1 − a·e)) gives a = 3·(1 − e²)/(2·(1 + e³)) + O(a²)).
        let alpha = alpha_for_restitution(0.99, 2.0).expect("valid");
        assert!((alpha - 0.005).abs() < 0.02 * 0.005, "{alpha}");
        let a2 = 3.0 * (1.0 - 0.99f64.powi(2)) / (2.0 * (1.0 + 0.99f64.powi(3)));
        assert!((1.5 * alpha * 2.0 - a2).abs() < a2 * a2, "{alpha} vs {a2}");
        // e = 0.5 at 1 m/s: a = 1.4328 solves 1.5·a = ln((1 + a)/(1 − a/2)).
        let alpha = alpha_for_restitution(0.5, 1.0).expect("valid");
        assert!((1.5 * alpha - 1.432_8).abs() < 1e-4, "{alpha}");
        for e in [0.05, 0.2, 0.5, 0.8, 0.999] {
            let alpha = alpha_for_restitution(e, 1.5).expect("valid");
            let back = restitution_for_alpha(alpha, 1.5);
            // Round-off: near e = 1 the bracketed function is of order a², a few hundredths.
            assert!((back - e).abs() < 1e-7, "e {e}: {back}");
        }
        assert_eq!(alpha_for_restitution(1.0, 1.0), Some(0.0));
        assert_eq!(alpha_for_restitution(1.2, 1.0), None);
        assert_eq!(alpha_for_restitution(0.0, 1.0), None);
        assert_eq!(alpha_for_restitution(0.8, 0.0), None);
    }

    #[test]
    fn undamped_impact_restitutes_fully_and_damping_lowers_it_with_speed() {
        assert_eq!(restitution_for_alpha(0.0, 1.0), 1.0);
        let slow = restitution_for_alpha(0.2, 0.5);
        let fast = restitution_for_alpha(0.2, 2.0);
        assert!(fast < slow && slow < 1.0, "{slow} {fast}");
    }
}
