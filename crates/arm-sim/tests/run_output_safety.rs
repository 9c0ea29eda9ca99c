//! Outputs of `arm-sim run` cannot collide or escape: a scenario name that would climb out of
//! `--out` is refused (exit 2), `--mcap` naming the scenario itself is refused and leaves it
//! untouched (exit 2), and a second run writing the same outputs while the first still runs is
//! refused (exit 1) while the first finishes with a complete, readable log.

mod common;

use common::{arm_sim, assert_bad_input, stderr};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The shipped aluminium strike, shortened to `duration_s`, with `edit` applied, in `dir`.
fn scenario(dir: &Path, duration_s: &str, edit: impl Fn(String) -> String) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let text = std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("duration_s = 3.0", &format!("duration_s = {duration_s}"))
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        );
    let path = dir.join("s.toml");
    std::fs::write(&path, edit(text)).expect("write");
    path
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

#[test]
fn a_scenario_name_with_a_path_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    for bad in ["../../x", "a/b", ".hidden"] {
        let s = scenario(dir.path(), "0.01", |t| {
            t.replace("name = \"strike_aluminium\"", &format!("name = {bad:?}"))
        });
        let out = dir.path().join("deep/er/out");
        let o = arm_sim(&[
            "run",
            s.to_str().expect("utf8"),
            "--out",
            out.to_str().expect("utf8"),
        ]);
        assert_bad_input(&o, &["s.toml", "`name`", bad]);
        assert!(!out.exists(), "{bad}: the output folder was made");
        assert!(!dir.path().join("x_sea.mcap").exists());
        assert!(!dir.path().join("deep/x.json").exists());
    }
}

#[test]
fn an_mcap_log_over_the_scenario_file_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let s = scenario(dir.path(), "0.01", |t| t);
    let before = std::fs::read(&s).expect("read");
    // Spelt differently, the same file.
    let same = dir.path().join(".").join("s.toml");
    let o = arm_sim(&[
        "run",
        s.to_str().expect("utf8"),
        "--mcap",
        same.to_str().expect("utf8"),
    ]);
    assert_bad_input(&o, &["s.toml", "overwrite an input"]);
    assert_eq!(
        std::fs::read(&s).expect("read"),
        before,
        "the scenario was changed"
    );
    // The URDF too (here through --out: the log would be `NAME_sea.mcap`).
    let o = arm_sim(&[
        "run",
        s.to_str().expect("utf8"),
        "--mcap",
        Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../models/cog_arm.urdf")
            .to_str()
            .expect("utf8"),
    ]);
    assert_bad_input(&o, &["cog_arm.urdf", "overwrite an input"]);
}

#[test]
fn a_second_writer_of_the_same_outputs_is_refused_and_the_first_completes() {
    let dir = tempfile::tempdir().expect("tempdir");
    // Long enough (15,000 steps, seconds even optimised) for the second to start while the
    // first runs; whether the contact settles is not the point here.
    let s = scenario(dir.path(), "3.0", |t| {
        t.replace("dt_s = 0.001", "dt_s = 0.0002")
            .replace("require_stable = true", "require_stable = false")
    });
    let out = dir.path().join("out");
    let args = [
        "run",
        s.to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
        "--json",
    ];
    let mut first = std::process::Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start the first run");
    // Wait until the first is writing its log under its own per-process name.
    let partial = format!("strike_aluminium_sea.mcap.{}.partial", first.id());
    let started = Instant::now();
    while !names(&out).contains(&partial) {
        assert!(
            started.elapsed() < Duration::from_secs(120),
            "the first run never started its log: {:?}",
            names(&out)
        );
        if let Some(status) = first.try_wait().expect("poll") {
            panic!("the first run ended before the second started: {status}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let second = arm_sim(&args);
    let first_still_running = first.try_wait().expect("poll").is_none();
    let err = stderr(&second);
    assert_eq!(second.status.code(), Some(1), "second run; stderr:\n{err}");
    assert!(err.contains("another arm-sim process is writing"), "{err}");
    assert!(second.stdout.is_empty(), "the second run printed a result");
    assert!(first_still_running, "the check needs the runs to overlap");
    let first = first.wait_with_output().expect("first run ends");
    assert_eq!(
        first.status.code(),
        Some(0),
        "first run: {}",
        stderr(&first)
    );
    let files = names(&out);
    assert!(
        !files.iter().any(|n| n.contains(".partial")),
        "partial files left: {files:?}"
    );
    let bytes = std::fs::read(out.join("strike_aluminium_sea.mcap")).expect("the log");
    let mut n = 0;
    for m in mcap::MessageStream::new(&bytes).expect("stream") {
        m.expect("every message reads");
        n += 1;
    }
    assert!(n > 1000, "{n} messages");
    let summary = mcap::Summary::read(&bytes)
        .expect("summary")
        .expect("present");
    assert_eq!(summary.channels.len(), 5);
    // After the first, a third run may write them again.
    let third = arm_sim(&args);
    assert_eq!(third.status.code(), Some(0), "{}", stderr(&third));
}
