//! Surface materials: what a collider is made of as far as contact is concerned, and the named
//! materials a scenario can ask for: metals and polymers by their elastic constants (Hertz's
//! contact), `aluminium_rigid` (rapier's rigid contact), a natural-rubber pad (a lumped spring).
//!
//! The named materials are one table, [`MATERIALS`]: [`material`] looks a name up in it and
//! [`MATERIAL_NAMES`] lists it, for the scenario loader's checks and messages. Adding a material
//! is a constructor here and a row in that table; nothing else names materials.
//!
//! A [`MaterialKind::Rigid`] material is left to rapier's own (stiff) contact solver; only its
//! friction and restitution matter, and [`Material::apply_to_collider`] hands them to rapier. A
//! [`MaterialKind::Compliant`] material is registered with
//! [`CompliantContacts`](super::CompliantContacts), which switches rapier's contacts off for it and
//! applies a Hunt–Crossley force instead (see [`super::hunt_crossley`]). A compliant material
//! with [`Material::elastic`] constants is a Hertzian one: the stiffness of each of its contacts
//! comes from both bodies' moduli and the local radii of the two shapes there
//! ([`super::hertz`]), not from a lumped `k`. The constants' sources are in `docs/contact.md`.

use super::error::{field_name, ContactError};
use rapier3d::geometry::Collider;
use serde::{Deserialize, Serialize};

/// How a surface's contacts are resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MaterialKind {
    /// Rapier's own rigid contact (non-penetration constraints): hard surfaces such as metal.
    Rigid,
    /// The project's Hunt–Crossley force from the penetration depth and rate: soft surfaces such
    /// as rubber or human body regions.
    Compliant,
}

/// The elastic constants of a Hertzian material, and the radius its corners and edges are taken
/// to be rounded to.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Elastic {
    /// Young's modulus `E`, Pa.
    pub youngs_modulus_pa: f64,
    /// Poisson's ratio `ν`, dimensionless, 0 to 0.5 (0.5 excluded).
    pub poisson_ratio: f64,
    /// Radius of curvature of a box's edges and corners and a cylinder's rims, m: a flat face
    /// is not Hertzian, so a corner or edge striking a surface is taken as a spherical cap of
    /// this radius (a machined edge break; see `docs/contact.md`).
    pub edge_radius_m: f64,
}

/// The impact speed at which a named Hertzian material's restitution is given, m/s: its damping
/// `α` is the one that gives that restitution at this speed
/// ([`super::hunt_crossley::alpha_for_restitution`]).
pub const RESTITUTION_REFERENCE_SPEED_M_S: f64 = 1.0;

/// The edge radius of the named Hertzian materials, m: a 1 mm round, a common edge break on
/// machined parts (the ISO 13715 callouts run from 0.1 to 2 mm).
pub const DEFAULT_EDGE_RADIUS_M: f64 = 1e-3;

/// A surface material.
///
/// The normal force of a compliant contact is the Hunt–Crossley law
/// `F = k·δⁿ·(1 + (3/2)·α·δ̇)`, clamped at zero (no adhesion), with `δ` the penetration (m) and
/// `δ̇` its rate (m/s, positive while pressing in); `n = 1` is a linear spring whose damping grows
/// with the penetration (no force jump at first touch, unlike Kelvin–Voigt `k·δ + c·δ̇`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Name, for reports and error messages.
    pub name: String,
    /// Rigid (rapier's contact) or compliant (the project's force).
    pub kind: MaterialKind,
    /// Contact stiffness `k`, N/mⁿ (N/m for the linear `n = 1`): the lumped stiffness of the
    /// whole contact, not a modulus. Unused for rigid materials (0 there).
    pub stiffness_n_per_m: f64,
    /// Hunt–Crossley damping `α`, s/m (not a damping coefficient in N·s/m): the damping force is
    /// `(3/2)·α·δ̇` times the elastic force. For a linear pad this acts as a dashpot of
    /// `(3/2)·α·k·δ` N·s/m. Restitution at impact speed `v` is about `1 − α·v`
    /// ([`super::hunt_crossley::alpha_for_restitution`]). Unused for rigid materials.
    pub damping: f64,
    /// Exponent `n` of the penetration, dimensionless, 1 to 3: 1 for a thin pad under a flat
    /// indenter, 1.5 for Hertzian sphere-on-half-space contact. Unused for rigid materials (1).
    pub exponent: f64,
    /// Coulomb friction coefficient `μ`, dimensionless. For a compliant surface it is the pair's
    /// coefficient whatever the other collider is (two compliant surfaces average theirs); for a
    /// rigid one it goes to rapier, which combines it with the other collider's.
    pub friction: f64,
    /// Coefficient of restitution, dimensionless, 0 to 1. Rigid: handed to rapier. Compliant:
    /// informational only, the restitution the damping was chosen to give at 1 m/s (the force law
    /// uses `damping`, never this).
    pub restitution: f64,
    /// Elastic constants, for a Hertzian material (compliant, exponent 1.5): each contact's
    /// stiffness is then `(4/3)·E*·√R` from both bodies' constants and the shapes' local radii,
    /// and `stiffness_n_per_m` is only informational (the stiffness against a rigid flat at the
    /// material's own edge radius). `None`: a lumped `stiffness_n_per_m`, or a rigid material.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub elastic: Option<Elastic>,
}

/// The constructor of a named material.
pub type MakeMaterial = fn() -> Material;

/// The named materials, in the order messages list them: a name and the constructor of the
/// material it stands for (whose [`Material::name`] is that name).
pub const MATERIALS: &[(&str, MakeMaterial)] = &[
    ("aluminium", Material::aluminium),
    ("steel", Material::steel),
    ("nylon", Material::nylon),
    ("abs", Material::abs),
    ("aluminium_rigid", Material::aluminium_rigid),
    ("rubber", Material::rubber),
];

/// Names accepted by [`material`], in the order of [`MATERIALS`].
pub const MATERIAL_NAMES: &[&str] = &{
    let mut names = [""; MATERIALS.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = MATERIALS[i].0;
        i += 1;
    }
    names
};

/// The named material `name` (one of [`MATERIAL_NAMES`]), or `None` for a name not in
/// [`MATERIALS`].
pub fn material(name: &str) -> Option<Material> {
    MATERIALS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, make)| make())
}

impl Material {
    /// A Hertzian material of these constants, friction and restitution (at
    /// [`RESTITUTION_REFERENCE_SPEED_M_S`]): exponent 1.5, the damping `α` that gives that
    /// restitution ([`super::hunt_crossley::alpha_for_restitution`]), and the informational
    /// stiffness against a rigid flat at its own edge radius. `None` when the restitution is
    /// not within 0 (excluded) to 1.
    pub fn hertz(name: &str, elastic: Elastic, friction: f64, restitution: f64) -> Option<Self> {
        let damping = super::hunt_crossley::alpha_for_restitution(
            restitution,
            RESTITUTION_REFERENCE_SPEED_M_S,
        )?;
        let e_star = super::hertz::effective_modulus_pa(&elastic, None);
        Some(Self {
            name: name.to_string(),
            kind: MaterialKind::Compliant,
            stiffness_n_per_m: super::hertz::stiffness(e_star, elastic.edge_radius_m),
            damping,
            exponent: 1.5,
            friction,
            restitution,
            elastic: Some(elastic),
        })
    }

    /// A named Hertzian material (its constants are valid by construction).
    fn named_hertz(
        name: &str,
        youngs_modulus_pa: f64,
        poisson_ratio: f64,
        friction: f64,
        restitution: f64,
    ) -> Self {
        let elastic = Elastic {
            youngs_modulus_pa,
            poisson_ratio,
            edge_radius_m: DEFAULT_EDGE_RADIUS_M,
        };
        match Self::hertz(name, elastic, friction, restitution) {
            Some(m) => m,
            None => unreachable!("the named materials' restitutions lie within (0, 1]"),
        }
    }

    /// Aluminium 6061-T6, Hertzian: `E = 68.9 GPa`, `ν = 0.33`, `μ = 0.6`, restitution 0.5 at
    /// 1 m/s, edges rounded to 1 mm.
    ///
    /// - Elastic constants: typical handbook values for 6061-T6 (ASM Handbook Vol. 2; the MatWeb
    ///   and ASM Aerospace Specification Metals data sheets: 68.9 GPa, 0.33).
    /// - Friction: aluminium on mild steel, dry, static `μ ≈ 0.61` (kinetic 0.47), as tabulated in
    ///   Marks' Standard Handbook for Mechanical Engineers; the arm's striker is taken to be steel
    ///   or hard-anodised. Aluminium on aluminium is much higher (static 1.05–1.35) and would need
    ///   its own material.
    /// - Restitution: an assumption, not a measurement: 0.5, a mid value for metal-on-metal impacts
    ///   at about 1 m/s on aluminium, which yields at far lower speeds (the plastic loss is lumped
    ///   into the Hunt–Crossley damping).
    pub fn aluminium() -> Self {
        Self::named_hertz("aluminium", 68.9e9, 0.33, 0.6, 0.5)
    }

    /// Carbon steel (AISI 1045 class), Hertzian: `E = 200 GPa`, `ν = 0.29`, `μ = 0.6`,
    /// restitution 0.7 at 1 m/s, edges rounded to 1 mm.
    ///
    /// - Elastic constants: typical values for carbon steels (MatWeb's AISI 1045: 200 GPa,
    ///   0.29; Callister's table of moduli gives 207 GPa and 0.30 for 1020).
    /// - Friction: mild steel on mild steel, dry, static 0.74 and kinetic 0.57 (Marks'); 0.6.
    /// - Restitution: an assumption: 0.7, hard steel on steel at about 1 m/s (Goldsmith's
    ///   *Impact* gives 0.6–0.9 for steel spheres on steel plates at low speeds).
    pub fn steel() -> Self {
        Self::named_hertz("steel", 200e9, 0.29, 0.6, 0.7)
    }

    /// Nylon 6/6 (polyamide, dry as moulded), Hertzian: `E = 2.8 GPa`, `ν = 0.40`, `μ = 0.4`,
    /// restitution 0.6 at 1 m/s, edges rounded to 1 mm.
    ///
    /// - Elastic constants: typical values (MatWeb's overview of nylon 66: tensile modulus
    ///   1.6–3.8 GPa, dry 2.8; Callister: ν = 0.39). Conditioned (moist) nylon is about 40 %
    ///   softer.
    /// - Friction: nylon on steel, dry, 0.3–0.5 (Marks'); 0.4.
    /// - Restitution: an assumption: 0.6 (polymers lose more to viscoelasticity than metals).
    pub fn nylon() -> Self {
        Self::named_hertz("nylon", 2.8e9, 0.40, 0.4, 0.6)
    }

    /// ABS, Hertzian: `E = 2.3 GPa`, `ν = 0.35`, `μ = 0.5`, restitution 0.6 at 1 m/s, edges
    /// rounded to 1 mm.
    ///
    /// - Elastic constants: typical values (MatWeb's overview of ABS, moulded: tensile modulus
    ///   2.0–2.6 GPa; ν 0.35).
    /// - Friction: ABS on steel, dry, about 0.5 (an assumption within the 0.3–0.6 polymers show).
    /// - Restitution: an assumption: 0.6.
    pub fn abs() -> Self {
        Self::named_hertz("abs", 2.3e9, 0.35, 0.5, 0.6)
    }

    /// Aluminium left to rapier's rigid contact (non-penetration constraints): `μ = 0.6`,
    /// restitution 0.5 (the friction and restitution of [`Material::aluminium`]), no stiffness.
    ///
    /// What `aluminium` was before the Hertzian contact: its contact force is rapier's constraint
    /// impulse over the step, which on an impact grows as `1/dt` and is not a physical force
    /// (`docs/contact.md`). Kept for comparison with earlier results and for the rig's rigid
    /// plate.
    pub fn aluminium_rigid() -> Self {
        Self {
            name: "aluminium_rigid".to_string(),
            kind: MaterialKind::Rigid,
            stiffness_n_per_m: 0.0,
            damping: 0.0,
            exponent: 1.0,
            friction: 0.6,
            restitution: 0.5,
            elastic: None,
        }
    }

    /// A 10 mm natural-rubber pad: compliant, linear (`n = 1`), `k = 1.0e5 N/m`, `α = 0.2 s/m`,
    /// `μ = 0.8`.
    ///
    /// Assumptions, stated so they can be replaced by a measured pad:
    /// - Stiffness: a thin pad compressed by a flat striker behaves as a linear spring
    ///   `k = E·A/t`. Natural rubber of Shore A hardness 50 has `E ≈ 2.5 MPa` (Gent's 1958 relation
    ///   between Shore A hardness and Young's modulus); with a pad thickness `t = 10 mm` and a
    ///   contact face `A = 20 mm × 20 mm = 4 cm²`, `k = 2.5e6 · 4e-4 / 0.01 = 1.0e5 N/m`. A pad
    ///   bonded on both faces is stiffer (shape-factor effect); a larger striker face scales `k`
    ///   with its area.
    /// - Damping: natural rubber is resilient (rebound resilience 70–80 %, i.e. restitution about
    ///   0.85); taking restitution 0.8 at 1 m/s, Hunt and Crossley's `e ≈ 1 − α·v` gives
    ///   `α = 0.2 s/m`.
    /// - Friction: dry natural rubber on clean metal, `μ` typically 0.6–1.0; 0.8 taken.
    pub fn rubber() -> Self {
        Self {
            name: "rubber".to_string(),
            kind: MaterialKind::Compliant,
            stiffness_n_per_m: 1.0e5,
            damping: 0.2,
            exponent: 1.0,
            friction: 0.8,
            restitution: 0.8,
            elastic: None,
        }
    }

    /// Checks every field; `prefix` is prepended to the field names in the error (e.g.
    /// `surfaces.pad`), so `surfaces.pad.stiffness_n_per_m = -1: ...`.
    ///
    /// Rules: a non-empty name; stiffness finite, positive for a compliant material and
    /// non-negative for a rigid one; damping finite and non-negative; exponent finite within 1
    /// to 3 (below 1 the stiffness `dF/dδ` is infinite at first touch, which no explicit time step
    /// can follow; the contact laws in use are 1 and 1.5); friction finite and non-negative;
    /// restitution within 0 to 1; elastic constants only on a compliant material of exponent 1.5,
    /// with a finite positive modulus and edge radius and a Poisson ratio within 0 to 0.5.
    pub fn validate(&self, prefix: &str) -> Result<(), ContactError> {
        if self.name.trim().is_empty() {
            return Err(ContactError::EmptyName {
                field: field_name(prefix, "name"),
            });
        }
        let invalid = |field: &str, value: f64, reason: &'static str| {
            Err(ContactError::InvalidValue {
                field: field_name(prefix, field),
                value,
                reason,
            })
        };
        let k = self.stiffness_n_per_m;
        match self.kind {
            MaterialKind::Compliant if !(k.is_finite() && k > 0.0) => {
                return invalid(
                    "stiffness_n_per_m",
                    k,
                    "a compliant material needs a finite, positive stiffness",
                );
            }
            MaterialKind::Rigid if !(k.is_finite() && k >= 0.0) => {
                return invalid(
                    "stiffness_n_per_m",
                    k,
                    "must be finite and non-negative (it is unused for a rigid material)",
                );
            }
            _ => {}
        }
        if !(self.damping.is_finite() && self.damping >= 0.0) {
            return invalid(
                "damping",
                self.damping,
                "the Hunt-Crossley damping (s/m) must be finite and non-negative",
            );
        }
        if !(self.exponent.is_finite() && (1.0..=3.0).contains(&self.exponent)) {
            return invalid("exponent", self.exponent, "must lie within 1 to 3");
        }
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return invalid("friction", self.friction, "must be finite and non-negative");
        }
        if !(self.restitution.is_finite() && (0.0..=1.0).contains(&self.restitution)) {
            return invalid("restitution", self.restitution, "must lie within 0 to 1");
        }
        if let Some(e) = &self.elastic {
            if self.kind != MaterialKind::Compliant {
                return invalid(
                    "elastic.youngs_modulus_pa",
                    e.youngs_modulus_pa,
                    "elastic constants make a Hertzian (compliant) material: a rigid one has none",
                );
            }
            if self.exponent != 1.5 {
                return invalid(
                    "exponent",
                    self.exponent,
                    "a Hertzian material (with elastic constants) has exponent 1.5",
                );
            }
            if !(e.youngs_modulus_pa.is_finite() && e.youngs_modulus_pa > 0.0) {
                return invalid(
                    "elastic.youngs_modulus_pa",
                    e.youngs_modulus_pa,
                    "Young's modulus (Pa) must be finite and positive",
                );
            }
            if !(e.poisson_ratio.is_finite() && (0.0..0.5).contains(&e.poisson_ratio)) {
                return invalid(
                    "elastic.poisson_ratio",
                    e.poisson_ratio,
                    "Poisson's ratio must lie within 0 to 0.5 (0.5 excluded)",
                );
            }
            if !(e.edge_radius_m.is_finite() && e.edge_radius_m > 0.0) {
                return invalid(
                    "elastic.edge_radius_m",
                    e.edge_radius_m,
                    "the edge radius (m) must be finite and positive",
                );
            }
        }
        Ok(())
    }

    /// Hands friction and restitution to rapier's collider, for a rigid surface whose
    /// contacts rapier resolves. Harmless on a compliant surface, whose rapier contacts are off.
    pub fn apply_to_collider(&self, collider: &mut Collider) {
        collider.set_friction(self.friction);
        collider.set_restitution(self.restitution);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_named_material_is_valid_and_carries_its_name() {
        assert_eq!(MATERIAL_NAMES.len(), MATERIALS.len());
        for name in MATERIAL_NAMES {
            let m = material(name).expect("a listed name is in the table");
            assert_eq!(m.name, *name);
            assert_eq!(m.validate(name), Ok(()));
        }
        assert_eq!(material("rubber"), Some(Material::rubber()));
        assert_eq!(material("brass"), None);
        assert_eq!(
            material("aluminium_rigid").map(|m| m.kind),
            Some(MaterialKind::Rigid)
        );
    }

    #[test]
    fn errors_name_the_field_and_value() {
        let mut m = Material::rubber();
        m.stiffness_n_per_m = -3.0;
        let e = m.validate("surfaces.pad").expect_err("negative stiffness");
        let msg = e.to_string();
        assert!(msg.contains("surfaces.pad.stiffness_n_per_m"), "{msg}");
        assert!(msg.contains("-3"), "{msg}");

        let mut m = Material::rubber();
        m.damping = f64::NAN;
        let msg = m.validate("").expect_err("NaN damping").to_string();
        assert!(msg.starts_with("`damping` = NaN"), "{msg}");

        let mut m = Material::rubber();
        m.exponent = 0.5;
        assert!(m.validate("p").is_err());
        let mut m = Material::aluminium_rigid();
        m.restitution = 1.5;
        assert!(m.validate("p").is_err());
        let mut m = Material::aluminium_rigid();
        m.friction = f64::INFINITY;
        assert!(m.validate("p").is_err());
        let mut m = Material::aluminium_rigid();
        m.name = "  ".to_string();
        assert_eq!(
            m.validate("p"),
            Err(ContactError::EmptyName {
                field: "p.name".to_string()
            })
        );
    }

    #[test]
    fn rigid_material_may_have_zero_stiffness_compliant_may_not() {
        let mut m = Material::rubber();
        m.stiffness_n_per_m = 0.0;
        assert!(m.validate("").is_err());
        let m = Material::aluminium_rigid();
        assert_eq!(m.stiffness_n_per_m, 0.0);
        assert_eq!(m.validate(""), Ok(()));
    }

    #[test]
    fn hertzian_materials_are_checked() {
        let m = Material::aluminium();
        assert_eq!(m.kind, MaterialKind::Compliant);
        assert_eq!(m.exponent, 1.5);
        // Informational k against a rigid flat at the 1 mm edge: (4/3)·68.9e9/(1 − 0.33²)·√1e-3.
        let k = 4.0 / 3.0 * 68.9e9 / (1.0 - 0.33 * 0.33) * 1e-3f64.sqrt();
        assert!(
            (m.stiffness_n_per_m - k).abs() < 1e-9 * k,
            "{}",
            m.stiffness_n_per_m
        );
        for (field, edit) in [
            (
                "p.elastic.poisson_ratio",
                (|e: &mut Elastic| e.poisson_ratio = 0.5) as fn(&mut Elastic),
            ),
            ("p.elastic.youngs_modulus_pa", |e| {
                e.youngs_modulus_pa = -1.0
            }),
            ("p.elastic.edge_radius_m", |e| e.edge_radius_m = 0.0),
        ] {
            let mut bad = Material::steel();
            if let Some(e) = bad.elastic.as_mut() {
                edit(e);
            }
            let msg = bad.validate("p").expect_err(field).to_string();
            assert!(msg.contains(field), "{msg}");
        }
        let mut bad = Material::nylon();
        bad.exponent = 1.0;
        assert!(bad.validate("p").is_err());
        let mut bad = Material::aluminium_rigid();
        bad.elastic = Material::abs().elastic;
        assert!(bad.validate("p").is_err());
        assert!(Material::hertz("x", Material::abs().elastic.expect("hertz"), 0.5, 0.0).is_none());
    }

    #[test]
    fn reads_from_toml() {
        let m: Material = toml::from_str(
            "name = \"pad\"\nkind = \"compliant\"\nstiffness_n_per_m = 2e4\ndamping = 0.3\n\
             exponent = 1.5\nfriction = 0.7\nrestitution = 0.75\n",
        )
        .expect("valid TOML");
        assert_eq!(m.kind, MaterialKind::Compliant);
        assert_eq!(m.validate(""), Ok(()));
    }

    #[test]
    fn hertzian_material_round_trips_through_toml() {
        let text = toml::to_string(&Material::steel()).expect("serialise");
        assert!(text.contains("[elastic]"), "{text}");
        let back: Material = toml::from_str(&text).expect("valid TOML");
        assert_eq!(back, Material::steel());
        // An unknown field in the elastic table is refused.
        let bad = text.replace("poisson_ratio", "poisson");
        assert!(toml::from_str::<Material>(&bad).is_err());
        // A rigid material written without the table reads as before.
        let rigid: Material = toml::from_str(
            "name = \"r\"\nkind = \"rigid\"\nstiffness_n_per_m = 0\ndamping = 0\nexponent = 1\n\
             friction = 0.5\nrestitution = 0.3\n",
        )
        .expect("valid TOML");
        assert_eq!(rigid.elastic, None);
        assert_eq!(rigid.validate(""), Ok(()));
    }
}
