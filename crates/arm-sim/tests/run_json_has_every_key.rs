//! `arm-sim run --json` carries every field the runner promises, for the SEA arm and for a
//! baseline: `stable`; per contact `peak_force_n` with `peak_resolved` and `peak_width_steps`,
//! `impulse_ns`, `bounces`, the episodes (`episode_count`, `episodes` with each one's
//! `duration_s` and `steps`, `first_impact_steps`, `first_impact_s`, `unresolved_episodes`),
//! `settling_time_s`, `oscillation_amplitude_n`, `oscillation_frequency_hz`,
//! `oscillation_resolved`, `residual_floor_n`, `late_contact_losses`, and the `verdict` (one of
//! its eight names) with `stable` = the verdict is settled, left or never touched; per joint `peak_spring_twist_rad`, `yield_ratio`,
//! `peak_gearbox_torque_nm`, `gearbox_rating_ratio`, the saturation times and the passivity
//! observer's `energy_to_world_j`; and the coupling's health check `prediction_unconverged`,
//! which must be 0 for the SEA arm.
//!
//! Tolerance: none — keys are present or not, and the count is exact. The strike is cut to 1 s
//! (first contact at 0.85 s) and the baseline runs at 0.2 ms, where `stiff-open-loop` is
//! stable, to keep the test short.

mod common;

use common::{arm_sim, stderr, stdout};
use std::path::Path;

#[test]
fn run_json_has_every_key_for_the_sea_and_the_baseline() {
    let dir = tempfile::tempdir().expect("tempdir");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let original =
        std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml")).expect("scenario");
    for edited in [
        "duration_s = 3.0",
        "require_stable = true",
        "\"../models/cog_arm.urdf\"",
    ] {
        assert!(
            original.contains(edited),
            "the scenario no longer has `{edited}`"
        );
    }
    let text = original
        .replace("duration_s = 3.0", "duration_s = 1.0")
        // Cut short, the contact has not settled: that is not what this test is about.
        .replace("require_stable = true", "require_stable = false")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!(
                "{:?}",
                root.join("models/cog_arm.urdf").display().to_string()
            ),
        );
    let scenario = dir.path().join("strike.toml");
    std::fs::write(&scenario, text).expect("write");
    let o = arm_sim(&[
        "run",
        scenario.to_str().expect("utf8"),
        "--json",
        "--baseline",
        "stiff-open-loop",
        "--compare-dt-s",
        "0.0002",
    ]);
    assert!(o.status.success(), "stderr:\n{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON on stdout");
    let sea = &v["sea"];
    let baseline = &v["baselines"][0];
    assert_eq!(baseline["variant"], "stiff-open-loop");
    for (label, r) in [("sea", sea), ("baseline", baseline)] {
        assert!(r["stable"].is_boolean(), "{label}: stable");
        assert!(
            r["prediction_unconverged"].is_u64(),
            "{label}: prediction_unconverged"
        );
        let contacts = r["contacts"].as_array().expect("contacts");
        assert_eq!(contacts.len(), 1, "{label}: one surface");
        for key in [
            "peak_force_n",
            "peak_resolved",
            "peak_width_steps",
            "impulse_ns",
            "bounces",
            "episode_count",
            "episodes",
            "first_impact_steps",
            "first_impact_s",
            "unresolved_episodes",
            "settling_time_s",
            "oscillation_amplitude_n",
            "oscillation_frequency_hz",
            "oscillation_resolved",
            "residual_floor_n",
            "late_contact_losses",
            "verdict",
            "stable",
        ] {
            assert!(contacts[0].get(key).is_some(), "{label}: contact key {key}");
        }
        let c = &contacts[0];
        let verdict = c["verdict"].as_str().expect("verdict is a name");
        let stable_verdicts = ["settled", "left", "never_touched"];
        let other = ["settling", "limit_cycle", "chatter", "growing", "diverged"];
        assert!(
            stable_verdicts.contains(&verdict) || other.contains(&verdict),
            "{label}: verdict {verdict}"
        );
        assert_eq!(
            c["stable"].as_bool(),
            Some(stable_verdicts.contains(&verdict)),
            "{label}: stable follows the verdict"
        );
        let episodes = c["episodes"].as_array().expect("episodes");
        assert!(!episodes.is_empty(), "{label}: the hand touched the plate");
        for key in ["start_s", "duration_s", "steps", "peak_force_n", "resolved"] {
            assert!(episodes[0].get(key).is_some(), "{label}: episode key {key}");
        }
        assert_eq!(c["first_impact_steps"], episodes[0]["steps"]);
        assert!(
            contacts[0]["peak_force_n"].as_f64().expect("number") > 0.0,
            "{label}: the hand reached the plate"
        );
        let joints = r["joints"].as_array().expect("joints");
        assert_eq!(joints.len(), 6, "{label}: six joints");
        for j in joints {
            for key in [
                "name",
                "peak_spring_twist_rad",
                "yield_ratio",
                "peak_gearbox_torque_nm",
                "gearbox_rating_ratio",
                "current_saturation_s",
                "voltage_saturation_s",
                "energy_to_world_j",
            ] {
                assert!(j.get(key).is_some(), "{label}: joint key {key}");
            }
        }
    }
    assert_eq!(sea["prediction_unconverged"], 0);
}
