//! Absurd but finite values are refused where they are read, with the file, the field, the value
//! and the allowed range (exit 2), instead of panicking in parry (sizes of 1e19 to 1e30 m),
//! ending as "load state is not finite" with no file or field (gravity 1e308, masses), or
//! running and blaming the spring (an initial pose outside the URDF's joint limits). A URDF
//! nested 30,000 elements deep is refused before it is parsed (it overflowed the stack). An
//! axis whose length overflows `f64` is still a direction and is normalised.

mod common;
use arm_sim::model::ArmModel;
use common::{arm_sim, assert_bad_input};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// cog_arm and its actuator table copied into `dir` (the URDF with `edit` applied), and the
/// shortened aluminium strike on it (with `scenario_edit` applied); returns the scenario.
fn setup(dir: &Path, edit: Option<(&str, &str)>, scenario_edit: Option<(&str, &str)>) -> PathBuf {
    let mut urdf = std::fs::read_to_string(root().join("models/cog_arm.urdf")).expect("URDF");
    if let Some((from, to)) = edit {
        assert!(urdf.contains(from), "the URDF contains `{from}`");
        urdf = urdf.replacen(from, to, 1);
    }
    std::fs::write(dir.join("arm.urdf"), urdf).expect("write");
    std::fs::copy(
        root().join("models/cog_arm.actuators.toml"),
        dir.join("arm.actuators.toml"),
    )
    .expect("copy");
    let mut text = std::fs::read_to_string(root().join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("duration_s = 3.0", "duration_s = 0.05")
        .replace("\"../models/cog_arm.urdf\"", "\"arm.urdf\"");
    if let Some((from, to)) = scenario_edit {
        assert!(text.contains(from), "the scenario contains `{from}`");
        text = text.replacen(from, to, 1);
    }
    let path = dir.join("s.toml");
    std::fs::write(&path, text).expect("write");
    path
}

fn run_bad(scenario_edit: (&str, &str), needles: &[&str]) {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = setup(dir.path(), None, Some(scenario_edit));
    let o = arm_sim(&["run", s.to_str().expect("utf8")]);
    let mut all = vec!["s.toml"];
    all.extend_from_slice(needles);
    assert_bad_input(&o, &all);
}

fn urdf_bad(edit: (&str, &str), needles: &[&str]) {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = setup(dir.path(), Some(edit), None);
    let e = ArmModel::load(&dir.path().join("arm.urdf")).expect_err("refused");
    for n in needles.iter().chain(&["arm.urdf"]) {
        assert!(e.to_string().contains(n), "`{n}` missing: {e}");
    }
    assert!(arm_sim::input_error::is_input_error(&e));
    let o = arm_sim(&["run", s.to_str().expect("utf8")]);
    assert_bad_input(&o, needles);
}

#[test]
fn gravity_beyond_100_g() {
    run_bad(
        (
            "gravity_m_s2 = [0.0, 0.0, -9.81]",
            "gravity_m_s2 = [0.0, 0.0, -1e308]",
        ),
        &["world.gravity_m_s2", "1000 m/s²"],
    );
    run_bad(
        (
            "gravity_m_s2 = [0.0, 0.0, -9.81]",
            "gravity_m_s2 = [800.0, 800.0, 0.0]",
        ),
        &["world.gravity_m_s2", "magnitude"],
    );
}

#[test]
fn surface_sizes_positions_and_masses_beyond_their_ranges() {
    run_bad(
        (
            "half_extents_m = [0.12, 0.12, 0.01]",
            "half_extents_m = [1e20, 0.12, 0.01]",
        ),
        &["surfaces[0] (plate).shape.half_extents_m[0]", "(0, 1000] m"],
    );
    run_bad(
        (
            "position_m = [0.62, 0.0, -0.11]",
            "position_m = [0.62, 1e25, -0.11]",
        ),
        &["surfaces[0] (plate).position_m[1]", "1000"],
    );
    run_bad(
        (
            "material = \"aluminium_rigid\"",
            "material = \"aluminium_rigid\"\nbody = { kind = \"free\", mass_kg = 1e30 }",
        ),
        &["body.mass_kg", "1e30", "1e6"],
    );
}

#[test]
fn an_initial_pose_outside_the_joint_limits_names_the_joint_and_the_limits() {
    // shoulder_pitch's limits in cog_arm are [-2.6, 1.6] rad: this ran, diverged and blamed the
    // spring (exit 3).
    run_bad(
        ("shoulder_pitch = 0.4", "shoulder_pitch = 2.0"),
        &[
            "arm.initial_pose_rad.shoulder_pitch",
            "2",
            "[-2.6, 1.6]",
            "arm.urdf",
        ],
    );
}

#[test]
fn urdf_sizes_masses_and_origins_beyond_their_ranges() {
    urdf_bad(
        (
            r#"<box size="0.12 0.16 0.20"/>"#,
            r#"<box size="1e25 0.16 0.20"/>"#,
        ),
        &["geometry/box/@size (x)", "1e25", "(0, 1000] m"],
    );
    urdf_bad(
        (r#"<mass value="3.0"/>"#, r#"<mass value="1e30"/>"#),
        &["inertial/mass/@value", "1e6"],
    );
    urdf_bad(
        (
            "<child link=\"shoulder_link\"/>\n    <origin xyz=\"0 0 0\"",
            "<child link=\"shoulder_link\"/>\n    <origin xyz=\"1e20 0 0\"",
        ),
        &["shoulder_pitch", "origin/@xyz", "1000"],
    );
}

#[test]
fn an_axis_whose_length_overflows_is_still_a_direction() {
    let dir = tempfile::tempdir().expect("tempdir");
    setup(
        dir.path(),
        Some((
            r#"<axis xyz="0 -1 0"/>"#,
            r#"<axis xyz="0 -1e308 -1e308"/>"#,
        )),
        None,
    );
    let arm = ArmModel::load(&dir.path().join("arm.urdf")).expect("loads");
    let axis = arm.joint("shoulder_pitch").expect("joint").axis;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (axis[1] + h).abs() < 1e-12 && (axis[2] + h).abs() < 1e-12,
        "{axis:?}"
    );
}

#[test]
fn a_deeply_nested_urdf_is_refused_before_it_is_parsed() {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = setup(dir.path(), None, None);
    let deep = format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"x\">{}{}</robot>\n",
        "<link name=\"a\">".repeat(30_000),
        "</link>".repeat(30_000)
    );
    std::fs::write(dir.path().join("arm.urdf"), deep).expect("write");
    let o = arm_sim(&["run", s.to_str().expect("utf8")]);
    assert_bad_input(&o, &["arm.urdf", "nest more than 64"]);
}
