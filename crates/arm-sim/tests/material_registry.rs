//! The named materials are one registry, `arm_sim::contact::MATERIAL_NAMES`: a scenario may name
//! every material in it (`arm-sim run` accepts it and the world is built with exactly that
//! material), and a name not in it is refused before anything runs (exit 2) with a message that
//! lists every registered name. The test names no material of its own, so a material added to the
//! registry is covered here without editing this file.

mod common;

use arm_sim::contact::{material, MATERIAL_NAMES};
use arm_sim::scenario::load_scenario;
use arm_sim::sim::{ArmWorld, Variant};
use common::{arm_sim, assert_bad_input, shipped_scenario, stderr, stdout, write};
use std::path::{Path, PathBuf};

/// The aluminium strike scenario, ten steps long (the hand is still in the air), with the plate
/// made of `name`.
fn scenario_with_material(dir: &Path, name: &str) -> PathBuf {
    let text = shipped_scenario("strike_aluminium")
        .replace("duration_s = 3.0", "duration_s = 0.01")
        .replace(
            "material = \"aluminium_rigid\"",
            &format!("material = {name:?}"),
        );
    write(dir, &format!("with_{name}.toml"), &text)
}

#[test]
fn every_registered_material_is_accepted_and_used() {
    assert!(!MATERIAL_NAMES.is_empty());
    let dir = tempfile::tempdir().expect("tempdir");
    for name in MATERIAL_NAMES {
        let path = scenario_with_material(dir.path(), name);
        let scenario = load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        let world = ArmWorld::build(&scenario, Variant::Sea, scenario.scenario.world.dt_s)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(Some(world.surfaces[0].material.clone()), material(name));

        let o = arm_sim(&["run", path.to_str().expect("utf8"), "--json"]);
        assert_eq!(o.status.code(), Some(0), "{name}: {}", stderr(&o));
        let json: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("JSON summary");
        assert_eq!(json["sea"]["contacts"][0]["material"], *name, "{json}");
    }
}

#[test]
fn an_unregistered_material_is_refused_with_the_registered_names() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = scenario_with_material(dir.path(), "unobtainium");
    let msg = load_scenario(&path)
        .expect_err("unknown material")
        .to_string();
    let mut needles = vec![
        "unobtainium",
        "surfaces[0] (plate).material",
        "body:<region>",
    ];
    needles.extend(MATERIAL_NAMES);
    for n in &needles {
        assert!(msg.contains(n), "`{n}` missing from: {msg}");
    }
    let o = arm_sim(&["run", path.to_str().expect("utf8")]);
    assert_bad_input(&o, &needles);
}
