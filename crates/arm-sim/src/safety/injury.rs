//! Injury measures of one contact with a body region: the peak force against the ISO/TS 15066
//! permissible force, the energy transferred, and for the head the Head Injury Criterion.

use super::body::BodyRegion;
use super::hic::hic;
use serde::{Deserialize, Serialize};

/// Standard gravity, m/s², for accelerations in g.
const G0_M_S2: f64 = 9.806_65;

/// The injury measures of one contact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InjuryMetrics {
    /// The body region (ISO/TS 15066 Annex A name).
    pub region: String,
    /// Whether the region is clamped (a fixed surface: the quasi-static case) rather than a free
    /// effective mass (the transient case).
    pub clamped: bool,
    /// Permissible quasi-static force, N.
    pub quasi_static_limit_n: f64,
    /// Permissible transient force, N (`None`: transient contact not permitted — skull,
    /// forehead and face).
    pub transient_limit_n: Option<f64>,
    /// The limit that applies: quasi-static when clamped, transient otherwise, N (`None`: no
    /// contact permitted at all).
    pub applicable_limit_n: Option<f64>,
    /// Peak force over the applicable limit (infinite when no contact is permitted and the
    /// region was touched; 0 when it was not).
    pub peak_force_ratio: f64,
    /// Whether the peak force stayed within the applicable limit.
    pub within_limits: bool,
    /// Energy transferred at the peak, `F²/(2k)` with the region's effective spring, J (the
    /// standard's linear model).
    pub transferred_energy_j: f64,
    /// HIC15 of the head's acceleration (force over effective mass), for a free head region.
    pub hic15: Option<f64>,
    /// HIC36 of the same.
    pub hic36: Option<f64>,
}

/// The measures of a contact with `region` whose normal force was `force_n` (one sample per step
/// of `dt_s`). `free_mass_kg` is the struck body's mass if it is free (then the contact is
/// transient, and a head's acceleration is `F/m`), `None` if it is clamped.
pub fn injury_metrics(
    region: &BodyRegion,
    force_n: &[f64],
    dt_s: f64,
    free_mass_kg: Option<f64>,
) -> InjuryMetrics {
    let peak = force_n.iter().fold(0.0f64, |m, &f| m.max(f));
    let clamped = free_mass_kg.is_none();
    let applicable = if clamped {
        Some(region.quasi_static_force_n)
    } else {
        region.transient_force_n
    };
    let ratio = match applicable {
        Some(l) => peak / l,
        None if peak > 0.0 => f64::INFINITY,
        None => 0.0,
    };
    let (hic15, hic36) = match (region.is_head(), free_mass_kg) {
        (true, Some(m)) if m > 0.0 && !force_n.is_empty() => {
            let accel_g: Vec<f64> = force_n.iter().map(|f| f / m / G0_M_S2).collect();
            (
                hic(&accel_g, dt_s, 0.015).ok().map(|r| r.hic),
                hic(&accel_g, dt_s, 0.036).ok().map(|r| r.hic),
            )
        }
        _ => (None, None),
    };
    InjuryMetrics {
        region: region.name.to_string(),
        clamped,
        quasi_static_limit_n: region.quasi_static_force_n,
        transient_limit_n: region.transient_force_n,
        applicable_limit_n: applicable,
        peak_force_ratio: ratio,
        within_limits: ratio <= 1.0,
        transferred_energy_j: region.transferred_energy_j(peak),
        hic15,
        hic36,
    }
}
