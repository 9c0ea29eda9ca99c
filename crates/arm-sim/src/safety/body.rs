//! The ISO/TS 15066:2016 Annex A body model as a built-in library: for each of the twelve body
//! regions, the permissible force of a quasi-static (clamping) and a transient (free) contact,
//! and the effective spring constant and mass Annex A models the region with.
//!
//! Annex A models a collision as a linear spring (the body region, stiffness `k`) between two
//! masses, the body region `m_H` and the robot `m_R`, whose reduced mass is
//! `μ = (1/m_H + 1/m_R)⁻¹`. All the robot's kinetic energy at relative speed `v` goes into the
//! spring, `½·μ·v² = F²/(2k)`, so the peak force is `F = v·√(μ·k)` and the highest speed that keeps
//! it within a limit `F_max` is `v_max = F_max/√(μ·k)`. [`BodyRegion`] provides these relations;
//! [`BodyRegion::contact_material`] turns a region into a compliant surface for the contact
//! simulation.
//!
//! The figures are the standard's, converted to SI: the effective spring constants are listed in
//! N/mm and stored here in N/m. They are a model of pain-onset thresholds for adults, not of
//! injury, and ISO/TS 15066 marks the quasi-static force limits as based on a single study; treat
//! them as the standard's numbers, not as measured properties of a particular person.

use crate::contact::{Material, MaterialKind};
use serde::Serialize;

/// One body region of ISO/TS 15066:2016 Annex A.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BodyRegion {
    /// Region identifier, snake_case (e.g. `skull_forehead`); the key of [`body_region`].
    pub name: &'static str,
    /// Permissible force of a quasi-static contact (the region clamped between the robot and
    /// something else), in N. Source: ISO/TS 15066:2016 Table A.2, "maximum permissible force".
    pub quasi_static_force_n: f64,
    /// Effective spring constant of the region, in N/m. Source: ISO/TS 15066:2016 Table A.3,
    /// listed there in N/mm (multiplied by 1000 here).
    pub stiffness_n_per_m: f64,
    /// Effective mass of the region `m_H`, in kg. Source: ISO/TS 15066:2016 Table A.3.
    pub effective_mass_kg: f64,
    /// Permissible force of a transient contact (a free strike the region can recoil from), in N:
    /// twice the quasi-static force, the multiplier of ISO/TS 15066:2016 Table A.2. `None` for the
    /// skull/forehead and the face, for which the standard gives no transient value.
    pub transient_force_n: Option<f64>,
}

/// A region whose transient limit is the standard's 2 × quasi-static.
const fn region(
    name: &'static str,
    quasi_static_force_n: f64,
    stiffness_n_per_mm: f64,
    effective_mass_kg: f64,
) -> BodyRegion {
    BodyRegion {
        name,
        quasi_static_force_n,
        stiffness_n_per_m: stiffness_n_per_mm * 1000.0,
        effective_mass_kg,
        transient_force_n: Some(2.0 * quasi_static_force_n),
    }
}

/// A head region: the standard gives it no transient limit.
const fn head_region(
    name: &'static str,
    quasi_static_force_n: f64,
    stiffness_n_per_mm: f64,
    effective_mass_kg: f64,
) -> BodyRegion {
    BodyRegion {
        transient_force_n: None,
        ..region(
            name,
            quasi_static_force_n,
            stiffness_n_per_mm,
            effective_mass_kg,
        )
    }
}

/// The twelve body regions of ISO/TS 15066:2016 Annex A, head to foot.
///
/// | region | quasi-static force (N) | stiffness (N/mm) | effective mass (kg) |
/// |---|---|---|---|
/// | `skull_forehead` | 130 | 150 | 4.4 |
/// | `face` | 65 | 75 | 4.4 |
/// | `neck` | 150 | 50 | 1.2 |
/// | `back_shoulders` | 210 | 35 | 40 |
/// | `chest` | 140 | 25 | 40 |
/// | `abdomen` | 110 | 10 | 40 |
/// | `pelvis` | 180 | 25 | 40 |
/// | `upper_arm_elbow` | 150 | 30 | 3 |
/// | `lower_arm_wrist` | 160 | 40 | 2 |
/// | `hand_fingers` | 140 | 75 | 0.6 |
/// | `thigh_knee` | 220 | 50 | 75 |
/// | `lower_leg` | 130 | 60 | 75 |
pub const BODY_REGIONS: [BodyRegion; 12] = [
    head_region("skull_forehead", 130.0, 150.0, 4.4),
    head_region("face", 65.0, 75.0, 4.4),
    region("neck", 150.0, 50.0, 1.2),
    region("back_shoulders", 210.0, 35.0, 40.0),
    region("chest", 140.0, 25.0, 40.0),
    region("abdomen", 110.0, 10.0, 40.0),
    region("pelvis", 180.0, 25.0, 40.0),
    region("upper_arm_elbow", 150.0, 30.0, 3.0),
    region("lower_arm_wrist", 160.0, 40.0, 2.0),
    region("hand_fingers", 140.0, 75.0, 0.6),
    region("thigh_knee", 220.0, 50.0, 75.0),
    region("lower_leg", 130.0, 60.0, 75.0),
];

/// Friction of a body region on the robot's surface, dimensionless: an assumption (skin or
/// clothing on metal), not a figure of the standard, whose model has no friction.
const BODY_FRICTION: f64 = 0.5;

/// A body region name that is not one of [`BODY_REGIONS`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error(
    "unknown body region `{requested}`; the ISO/TS 15066 regions are: {}",
    .known.join(", ")
)]
pub struct UnknownRegion {
    /// The name that was looked up.
    pub requested: String,
    /// Every known region name, in the order of [`BODY_REGIONS`].
    pub known: Vec<&'static str>,
}

/// The region called `name` (exactly, e.g. `hand_fingers`), or an error listing the known names.
pub fn body_region(name: &str) -> Result<BodyRegion, UnknownRegion> {
    BODY_REGIONS
        .iter()
        .find(|r| r.name == name)
        .copied()
        .ok_or_else(|| UnknownRegion {
            requested: name.to_string(),
            known: BODY_REGIONS.iter().map(|r| r.name).collect(),
        })
}

impl BodyRegion {
    /// Whether the region is part of the head (`skull_forehead`, `face`), where the standard
    /// allows no transient contact and HIC applies.
    pub fn is_head(&self) -> bool {
        matches!(self.name, "skull_forehead" | "face")
    }

    /// Reduced mass `μ = (1/m_H + 1/m_R)⁻¹` of the region and a robot of effective mass
    /// `robot_effective_mass_kg` (`m_R`, kg; Annex A takes half the mass of the moving parts plus
    /// the payload), in kg.
    ///
    /// An infinite robot mass (a robot that does not yield) gives `m_H`; the masses are meant to
    /// be positive.
    pub fn reduced_mass_kg(&self, robot_effective_mass_kg: f64) -> f64 {
        1.0 / (1.0 / self.effective_mass_kg + 1.0 / robot_effective_mass_kg)
    }

    /// Highest relative speed, m/s, at which a transient strike by a robot of effective mass
    /// `robot_effective_mass_kg` (kg) keeps the peak force within `force_limit_n` (N):
    /// `v_max = F_max/√(μ·k)` (ISO/TS 15066 Annex A).
    ///
    /// Pass [`transient_force_n`](Self::transient_force_n) for the standard's limit; it is a
    /// parameter because the head regions have none, and a design may want a margin.
    pub fn max_transfer_speed_m_s(&self, robot_effective_mass_kg: f64, force_limit_n: f64) -> f64 {
        force_limit_n / self.impact_impedance_n_s_per_m(robot_effective_mass_kg)
    }

    /// Peak force, N, of the Annex A linear-spring model when a robot of effective mass
    /// `robot_effective_mass_kg` (kg) strikes the region at `speed_m_s` (m/s):
    /// `F = v·√(μ·k)`, the inverse of [`max_transfer_speed_m_s`](Self::max_transfer_speed_m_s).
    pub fn linear_peak_force_n(&self, robot_effective_mass_kg: f64, speed_m_s: f64) -> f64 {
        speed_m_s * self.impact_impedance_n_s_per_m(robot_effective_mass_kg)
    }

    /// Energy, J, stored in the region's spring when it carries `force_n` (N): `E = F²/(2k)`, the
    /// energy a strike may transfer for its peak force to stay at `force_n`.
    pub fn transferred_energy_j(&self, force_n: f64) -> f64 {
        force_n * force_n / (2.0 * self.stiffness_n_per_m)
    }

    /// The region as a compliant surface for the contact simulation, named `body:<region>`.
    ///
    /// - Stiffness: the region's effective spring constant; exponent 1, a linear spring, as the
    ///   standard models it.
    /// - Damping 0: the standard's model is a pure spring and gives no damping; a real body
    ///   dissipates energy, so the simulated forces are those of the standard's model, not of a
    ///   person. Restitution 1.0 is what zero damping gives (informational only, see
    ///   [`Material::restitution`]).
    /// - Friction 0.5: an assumption (skin or clothing on metal), not from the standard.
    pub fn contact_material(&self) -> Material {
        Material {
            name: format!("body:{}", self.name),
            kind: MaterialKind::Compliant,
            stiffness_n_per_m: self.stiffness_n_per_m,
            damping: 0.0,
            exponent: 1.0,
            friction: BODY_FRICTION,
            restitution: 1.0,
            elastic: None,
        }
    }

    /// `√(μ·k)`, N·s/m: the ratio of peak force to impact speed in the Annex A model.
    fn impact_impedance_n_s_per_m(&self, robot_effective_mass_kg: f64) -> f64 {
        (self.reduced_mass_kg(robot_effective_mass_kg) * self.stiffness_n_per_m).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
    }

    #[test]
    fn table_figures_in_si() {
        let skull = body_region("skull_forehead").expect("known region");
        assert_eq!(skull.quasi_static_force_n, 130.0);
        assert_eq!(skull.stiffness_n_per_m, 150_000.0);
        assert_eq!(skull.effective_mass_kg, 4.4);

        let hand = body_region("hand_fingers").expect("known region");
        assert_eq!(hand.quasi_static_force_n, 140.0);
        assert_eq!(hand.stiffness_n_per_m, 75_000.0);
        assert_eq!(hand.effective_mass_kg, 0.6);
        assert_eq!(hand.transient_force_n, Some(280.0));

        let abdomen = body_region("abdomen").expect("known region");
        assert_eq!(abdomen.stiffness_n_per_m, 10_000.0);
        assert_eq!(abdomen.effective_mass_kg, 40.0);

        let leg = body_region("lower_leg").expect("known region");
        assert_eq!(leg.quasi_static_force_n, 130.0);
        assert_eq!(leg.stiffness_n_per_m, 60_000.0);
        assert_eq!(leg.effective_mass_kg, 75.0);
        assert_eq!(leg.transient_force_n, Some(260.0));
    }

    #[test]
    fn names_are_the_twelve_identifiers_and_unique() {
        let names: Vec<&str> = BODY_REGIONS.iter().map(|r| r.name).collect();
        assert_eq!(
            names,
            [
                "skull_forehead",
                "face",
                "neck",
                "back_shoulders",
                "chest",
                "abdomen",
                "pelvis",
                "upper_arm_elbow",
                "lower_arm_wrist",
                "hand_fingers",
                "thigh_knee",
                "lower_leg",
            ]
        );
        for r in &BODY_REGIONS {
            assert_eq!(body_region(r.name), Ok(*r));
        }
    }

    #[test]
    fn only_the_head_lacks_a_transient_limit() {
        for r in &BODY_REGIONS {
            if r.is_head() {
                assert_eq!(r.transient_force_n, None, "{}", r.name);
            } else {
                assert_eq!(
                    r.transient_force_n,
                    Some(2.0 * r.quasi_static_force_n),
                    "{}",
                    r.name
                );
            }
        }
        let heads: Vec<&str> = BODY_REGIONS
            .iter()
            .filter(|r| r.is_head())
            .map(|r| r.name)
            .collect();
        assert_eq!(heads, ["skull_forehead", "face"]);
    }

    #[test]
    fn every_region_material_validates() {
        for r in &BODY_REGIONS {
            let m = r.contact_material();
            assert_eq!(m.validate(r.name), Ok(()), "{}", r.name);
            assert_eq!(m.name, format!("body:{}", r.name));
            assert_eq!(m.kind, MaterialKind::Compliant);
            assert_eq!(m.stiffness_n_per_m, r.stiffness_n_per_m);
            assert_eq!(m.exponent, 1.0);
            assert_eq!(m.damping, 0.0);
        }
    }

    #[test]
    fn unknown_region_lists_known_names() {
        let e = body_region("elbow").expect_err("not a region name");
        assert_eq!(e.requested, "elbow");
        assert_eq!(e.known.len(), 12);
        let msg = e.to_string();
        assert!(msg.contains("`elbow`"), "{msg}");
        for r in &BODY_REGIONS {
            assert!(msg.contains(r.name), "{msg} lacks {}", r.name);
        }
        // Exact match only: a differently cased name is refused rather than guessed at.
        assert!(body_region("Chest").is_err());
    }

    #[test]
    fn reduced_mass() {
        let chest = body_region("chest").expect("known region");
        assert!(close(chest.reduced_mass_kg(40.0), 20.0, 1e-12));
        assert!(close(chest.reduced_mass_kg(10.0), 8.0, 1e-12));
        assert_eq!(chest.reduced_mass_kg(f64::INFINITY), 40.0);
    }

    #[test]
    fn max_speed_gives_the_force_limit_back() {
        for r in &BODY_REGIONS {
            for robot_kg in [0.5, 2.0, 10.0, 50.0] {
                let f = r.transient_force_n.unwrap_or(r.quasi_static_force_n);
                let v = r.max_transfer_speed_m_s(robot_kg, f);
                let mu = r.reduced_mass_kg(robot_kg);
                assert!(close(v * (mu * r.stiffness_n_per_m).sqrt(), f, 1e-12));
                assert!(close(r.linear_peak_force_n(robot_kg, v), f, 1e-12));
                // Energy balance of the spring model: ½·μ·v² = F²/(2k).
                assert!(close(0.5 * mu * v * v, r.transferred_energy_j(f), 1e-12));
            }
        }
        // Hand, 2 kg robot: μ = (1/0.6 + 1/2)⁻¹ = 0.4615 kg, v = 280/√(0.4615·75000) = 1.505 m/s.
        let hand = body_region("hand_fingers").expect("known region");
        let v = hand.max_transfer_speed_m_s(2.0, 280.0);
        assert!(close(
            v,
            280.0 / (0.6 * 2.0 / 2.6 * 75_000.0_f64).sqrt(),
            1e-12
        ));
        assert!((v - 1.505).abs() < 1e-3, "{v}");
    }

    #[test]
    fn transferred_energy() {
        let hand = body_region("hand_fingers").expect("known region");
        assert!(close(
            hand.transferred_energy_j(140.0),
            140.0 * 140.0 / 150_000.0,
            1e-12
        ));
    }
}
