//! Bad sweep files are refused before anything runs: exit 2, a message naming the file, the
//! field and the value, and no output folder made. Cases: an unknown parameter, an empty range,
//! a body region that does not exist, an unknown variant, a bad shard.

mod common;
use common::*;
use std::path::Path;

fn sweep_with(dir: &Path, body: &str) -> String {
    let scenario =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml");
    let text = format!(
        "name = \"bad\"\nscenario = \"{}\"\n{body}\n",
        scenario.display()
    );
    let path = dir.join("bad.toml");
    std::fs::write(&path, text).expect("write");
    path.display().to_string()
}

fn check(body: &str, extra: &[&str], needles: &[&str]) {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = sweep_with(dir.path(), body);
    let out = dir.path().join("out");
    let mut args = vec![
        "sweep",
        file.as_str(),
        "--out",
        out.to_str().unwrap_or_default(),
    ];
    args.extend_from_slice(extra);
    let o = arm_sim(&args);
    let mut all = vec!["bad.toml"];
    all.extend_from_slice(needles);
    if extra.is_empty() {
        assert_bad_input(&o, &all);
    } else {
        assert_bad_input(&o, needles);
    }
    assert!(!out.exists(), "nothing may be written for a bad sweep");
}

#[test]
fn unknown_parameter() {
    check(
        "[grid]\n\"timeline[0].action.sped_rad_s\" = [1.0]",
        &[],
        &["sped_rad_s", "unknown parameter"],
    );
}

#[test]
fn empty_range() {
    check(
        "[grid]\n\"timeline[0].action.speed_rad_s\" = []",
        &[],
        &["speed_rad_s", "empty range"],
    );
}

#[test]
fn unknown_region() {
    check(
        "[grid]\n\"surfaces[0].material\" = [\"body:chest\", \"body:elbowz\"]",
        &[],
        &["body:elbowz", "surfaces[0].material"],
    );
}

#[test]
fn unknown_variant() {
    check(
        "variants = [\"sea\", \"rigid\"]",
        &[],
        &["rigid", "variants"],
    );
}

#[test]
fn bad_shard() {
    check("", &["--shard", "2/2"], &["2/2"]);
}

#[test]
fn a_row_count_that_overflows_is_refused() {
    // 16 parameters × 16 values = 2^64 rows, which wrapped to 0 and "ran" an empty table.
    let paths = [
        "world.gravity_m_s2[0]",
        "world.gravity_m_s2[1]",
        "world.gravity_m_s2[2]",
        "world.dt_s",
        "world.duration_s",
        "arm.initial_pose_rad.elbow",
        "surfaces[0].shape.half_extents_m[0]",
        "surfaces[0].shape.half_extents_m[1]",
        "surfaces[0].shape.half_extents_m[2]",
        "surfaces[0].position_m[0]",
        "surfaces[0].position_m[1]",
        "surfaces[0].position_m[2]",
        "timeline[0].at_s",
        "timeline[0].action.target_rad",
        "timeline[0].action.speed_rad_s",
        "limits.max_yield_ratio",
    ];
    let values: Vec<String> = (1..=16).map(|i| format!("{}.0", i)).collect();
    let grid: String = paths
        .iter()
        .map(|p| format!("{p:?} = [{}]\n", values.join(", ")))
        .collect();
    check(&format!("[grid]\n{grid}"), &[], &["`grid`", "overflows"]);
}

#[test]
fn more_rows_than_the_bound_are_refused_unless_asked_for() {
    // 1000³ rows: refused at once, without making any row (it aborted allocating them all).
    let values: Vec<String> = (0..1000).map(|i| format!("{}.0", 1 + i)).collect();
    let list = values.join(", ");
    let body = format!(
        "[grid]\n\"timeline[0].action.speed_rad_s\" = [{list}]\n\
         \"timeline[0].action.target_rad\" = [{list}]\n\"timeline[0].at_s\" = [{list}]\n"
    );
    let started = std::time::Instant::now();
    check(&body, &[], &["1000000000 rows", "100000", "--max-rows"]);
    assert!(started.elapsed() < std::time::Duration::from_secs(30));
}

#[test]
fn random_samples_out_of_range() {
    check(
        "[random]\nsamples = 1000000000\n\"timeline[0].action.speed_rad_s\" = { uniform = [1.0, 2.0] }",
        &[],
        &["random.samples", "1000000000", "[1, 1000000]"],
    );
}

#[test]
fn a_stiff_step_that_takes_no_step_or_too_many_is_refused() {
    // 1.0 s gave rows of 0 steps recorded "ok, stable, peak 0".
    check(
        "variants = [\"sea\", \"stiff\"]\nstiff_dt_s = 1.0",
        &[],
        &["stiff_dt_s", "1", "(0, 0.01]"],
    );
    // 1e-12 s would allocate terabytes of time series.
    check(
        "variants = [\"stiff\"]\nstiff_dt_s = 1e-12",
        &[],
        &["stiff_dt_s", "1e-12", "steps", "row 0"],
    );
    // 9 ms is in range, but the row's run (here 5 ms) is shorter than one step.
    check(
        "variants = [\"stiff\"]\nstiff_dt_s = 0.009\n[grid]\n\"world.duration_s\" = [1.1, 0.005]",
        &[],
        &["stiff_dt_s", "row 1", "no step"],
    );
}
