//! Bad input to `arm-sim run` — a missing or malformed scenario, a missing URDF, a joint the model
//! does not have, NaN in a pose, a rapier sub-step count out of range — exits 2 with a message naming the file, the field and the
//! value, never panics, and writes nothing (no log, not even a `.partial`).

mod common;

use common::{arm_sim, assert_bad_input};
use std::path::Path;

fn scenario_with(dir: &Path, edit: impl Fn(String) -> String) -> std::path::PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let text = std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("duration_s = 3.0", "duration_s = 0.05")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        );
    let path = dir.join("bad.toml");
    std::fs::write(&path, edit(text)).expect("write");
    path
}

fn run_expecting_bad(scenario: &Path, needles: &[&str]) {
    let dir = scenario.parent().expect("dir");
    let log = dir.join("run.mcap");
    let o = arm_sim(&[
        "run",
        scenario.to_str().expect("utf8"),
        "--mcap",
        log.to_str().expect("utf8"),
    ]);
    assert_bad_input(&o, needles);
    assert!(!log.exists(), "a log was written");
    let partials: Vec<_> = std::fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("entry").file_name())
        .filter(|n| n.to_string_lossy().contains(".partial"))
        .collect();
    assert!(partials.is_empty(), "a partial log was left: {partials:?}");
}

#[test]
fn missing_scenario_file() {
    let dir = tempfile::tempdir().expect("tempdir");
    run_expecting_bad(&dir.path().join("nope.toml"), &["nope.toml"]);
}

#[test]
fn malformed_scenario() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| t.replace("[world]", "[world"));
    run_expecting_bad(&p, &["bad.toml"]);
}

#[test]
fn missing_urdf() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| {
        t.replace("cog_arm.urdf", "no_such_arm.urdf")
    });
    run_expecting_bad(&p, &["no_such_arm.urdf"]);
}

#[test]
fn a_joint_the_model_does_not_have() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| {
        t.replace("joint = \"shoulder_pitch\"", "joint = \"knee\"")
    });
    run_expecting_bad(&p, &["bad.toml", "timeline[0].joint", "knee"]);
}

#[test]
fn nan_in_the_initial_pose() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| {
        t.replace("shoulder_pitch = 0.4", "shoulder_pitch = nan")
    });
    run_expecting_bad(
        &p,
        &["bad.toml", "arm.initial_pose_rad.shoulder_pitch", "NaN"],
    );
}

#[test]
fn nan_in_a_surface_pose() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| {
        t.replace(
            "position_m = [0.62, 0.0, -0.11]",
            "position_m = [0.62, nan, -0.11]",
        )
    });
    run_expecting_bad(&p, &["bad.toml", "position_m[1]", "NaN"]);
}

#[test]
fn a_run_shorter_than_one_step_or_absurdly_long() {
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| {
        t.replace("duration_s = 0.05", "duration_s = 0.0001")
    });
    run_expecting_bad(&p, &["bad.toml", "world.duration_s", "one step"]);
    let p = scenario_with(dir.path(), |t| {
        t.replace("duration_s = 0.05", "duration_s = 1e12")
    });
    run_expecting_bad(&p, &["bad.toml", "world.duration_s", "1e8 steps"]);
}

#[test]
fn rapier_substeps_out_of_range() {
    let dir = tempfile::tempdir().expect("tempdir");
    for n in ["0", "65"] {
        let p = scenario_with(dir.path(), |t| {
            // The base scenario may set its own count: replace it rather than repeat the key.
            let t: String = t
                .lines()
                .filter(|l| !l.starts_with("substeps ="))
                .map(|l| format!("{l}\n"))
                .collect();
            t.replace(
                "duration_s = 0.05",
                &format!("duration_s = 0.05\nsubsteps = {n}"),
            )
        });
        run_expecting_bad(&p, &["bad.toml", "world.substeps", n]);
    }
}

#[test]
fn a_bad_file_among_several_stops_everything_before_any_run() {
    let dir = tempfile::tempdir().expect("tempdir");
    let good = scenario_with(dir.path(), |t| t);
    let good_path = dir.path().join("good.toml");
    std::fs::rename(&good, &good_path).expect("rename");
    let bad = scenario_with(dir.path(), |t| {
        t.replace("cog_arm.urdf", "missing_arm.urdf")
            .replace("strike_aluminium", "other")
    });
    let out = dir.path().join("out");
    let o = arm_sim(&[
        "run",
        good_path.to_str().expect("utf8"),
        bad.to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
    ]);
    assert_bad_input(&o, &["missing_arm.urdf"]);
    assert!(
        !out.exists(),
        "the first scenario ran and wrote into {}",
        out.display()
    );
}

#[test]
fn a_comparison_step_that_would_take_too_many_steps() {
    // 1e-300 s panicked (3e302 steps); 1e-12 s aborted allocating terabytes.
    let dir = tempfile::tempdir().expect("tempdir");
    let p = scenario_with(dir.path(), |t| t);
    for dt in ["1e-300", "1e-12"] {
        let o = arm_sim(&[
            "run",
            p.to_str().expect("utf8"),
            "--baseline",
            "stiff",
            "--compare-dt-s",
            dt,
        ]);
        assert_bad_input(&o, &["--compare-dt-s", dt, "bad.toml", "steps"]);
    }
}
