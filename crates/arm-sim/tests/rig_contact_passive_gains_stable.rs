//! Gain sets that the analysis calls passive stay stable in contact on the rig (thesis 6.6, and
//! chapter 3's reason for wanting passivity): 1 N·m held against the aluminium plate (rapier's
//! rigid contact) and the rubber pad (the compliant contact) for 10 s, the torque's oscillation
//! over the last second is no larger than over the second second.
//!
//! "No growth" is `late ≤ 1.25·early + 1 mN·m` (`HoldFigures::stable`), each the median of four
//! one-second RMS windows ([1, 5) s and the last four seconds). The sensed torque the loop feeds
//! back is noisy (the 8-bit converter's step is 2.5 V/256 over 0.39 V/(N·m) = 25 mN·m; with the
//! sensor noise it keeps a steady RMS of about 10 mN·m): measured over a 30 s hold of the preset
//! on rubber, single one-second windows scatter over 8.0–17.0 mN·m with no trend (so the former
//! `late ≤ 1.1·early + 1 mN·m` on single windows passed or failed by chance: 10.1 → 12.2 failed
//! it after the switch to rapier's f64 build), medians of four over 10.3–11.7 mN·m (14 %); 25 %
//! is that spread with room. A growing contact oscillation exceeds it within seconds. Each gain set is first checked to be passive by the
//! continuous-time analysis (`passivity_continuous`), so the test cannot silently use a set that
//! is not.
//!
//! What this does not show: that a non-passive or unstable loop would fail it. A loop the
//! sampled analysis calls unstable (K = 200, |eigenvalue| 1.36) was tried: the motor chatters at
//! the current limit near the Nyquist frequency, which the motor's inertia filters down to a
//! steady 0.03 N·m at the output, so it too shows no growth. "No growth" is the issue's
//! criterion for contact stability, not a proof of passivity.

use arm_sim::contact::Material;
use arm_sim::model::ArmModel;
use arm_sim::report::passivity_grid;
use arm_sim::rig::experiments::contact::hold;
use sea_joint::analysis::{passivity_continuous, LinearModel};
use sea_joint::ActuatorParams;
use std::path::Path;

fn rig() -> ArmModel {
    ArmModel::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models/sea_rig.urdf"))
        .expect("the shipped rig model loads")
}

/// The preset, a softer loop and a stiffer one, all with τ above the passivity bound
/// √(1/(T_i·T_d)) (thesis 3.4.2).
fn gain_sets(p: &ActuatorParams) -> Vec<(&'static str, ActuatorParams)> {
    let mut soft = p.clone();
    soft.controller.pid.kp = 2.0;
    let mut stiff = p.clone();
    stiff.controller.pid.kp = 10.0;
    vec![("preset", p.clone()), ("K = 2", soft), ("K = 10", stiff)]
}

fn check(material: Material) {
    let model = rig();
    for (name, p) in gain_sets(&model.joints[0].actuator) {
        p.validate().expect("valid gains");
        let report = passivity_continuous(
            &LinearModel::from_params(&p),
            &passivity_grid(p.controller.rate_hz),
        );
        assert!(
            report.passive,
            "{name}: not passive by analysis: {report:?}"
        );
        let (figures, _) = hold(&model, &p, material.clone()).expect("runs");
        assert!(
            figures.stable(),
            "{name} on {}: oscillation grew from {} to {} N·m RMS",
            material.name,
            figures.early_rms_nm,
            figures.late_rms_nm
        );
        assert!(
            (figures.late_mean_nm - 1.0).abs() < 0.15,
            "{name} on {}: holds {} N·m, not the 1 N·m asked",
            material.name,
            figures.late_mean_nm
        );
    }
}

#[test]
fn passive_gain_sets_stay_stable_on_aluminium() {
    check(Material::aluminium_rigid());
}

#[test]
fn passive_gain_sets_stay_stable_on_rubber() {
    check(Material::rubber());
}
