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
