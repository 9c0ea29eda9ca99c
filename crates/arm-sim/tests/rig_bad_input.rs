//! `arm-sim rig` refuses bad input with a clean error (exit 2, the offending name or value in
//! the message, no panic) and writes nothing: an unknown preset, a missing actuator file, a
//! missing rig model, a model that is not a one-joint rig, a grid out of range.

mod common;
use common::*;

fn out_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

#[test]
fn unknown_preset() {
    let d = out_dir();
    let out = d.path().join("rig");
    let o = arm_sim(&[
        "rig",
        "contact",
        "--preset",
        "no-such-arm",
        "--out",
        out.to_str().unwrap_or_default(),
    ]);
    assert_bad_input(&o, &["no-such-arm"]);
    assert!(!out.exists(), "nothing may be written on bad input");
}

#[test]
fn missing_actuator_file() {
    let o = arm_sim(&["rig", "contact", "--actuator", "/no/such/actuator.toml"]);
    assert_bad_input(&o, &["/no/such/actuator.toml"]);
}

#[test]
fn missing_model() {
    let o = arm_sim(&["rig", "contact", "--model", "/no/such/rig.urdf"]);
    assert_bad_input(&o, &["/no/such/rig.urdf"]);
}

#[test]
fn six_joint_arm_is_not_a_rig() {
    let arm = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/cog_arm.urdf");
    let o = arm_sim(&["rig", "contact", "--model", arm]);
    assert_bad_input(&o, &["cog_arm.urdf", "exactly one"]);
}

#[test]
fn grid_out_of_range() {
    let o = arm_sim(&["rig", "limits", "--grid", "1"]);
    assert_bad_input(&o, &["--grid", "1"]);
}
