//! A short run of the CLI on mutants (issue 14's "a short run of the CLI on mutants"): 40 seeded
//! byte and field mutants of the shipped aluminium strike (shortened to 50 ms) through
//! `arm-sim run --out DIR --json`. Each must end within a minute with 0, 2 or 3, never panic,
//! give a bad-input refusal as an `error:` message naming the file (the scenario, or the URDF a
//! mutated path names), and leave its summary when
//! it ran.

mod common;
use common::{mutate, stderr, Rng};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

#[test]
fn run_on_mutants_ends_cleanly_with_a_convention_code() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let base = std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("duration_s = 3.0", "duration_s = 0.05")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        );
    let dir = tempfile::tempdir().expect("tempdir");
    let mut rng = Rng(14);
    let mut codes = std::collections::BTreeMap::new();
    for k in 0..40 {
        let text = mutate(&base, &mut rng);
        let path = dir.path().join(format!("m{k}.toml"));
        std::fs::write(&path, &text).expect("write");
        let out = dir.path().join(format!("out{k}"));
        let mut child = Command::new(env!("CARGO_BIN_EXE_arm-sim"))
            .args([
                "run",
                path.to_str().expect("utf8"),
                "--out",
                out.to_str().expect("utf8"),
                "--json",
            ])
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .expect("starts");
        let started = Instant::now();
        while child.try_wait().expect("poll").is_none() {
            if started.elapsed() > Duration::from_secs(60) {
                let _ = child.kill();
                panic!("mutant {k} hangs:\n{text}");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let o = child.wait_with_output().expect("ends");
        let err = stderr(&o);
        let code = o.status.code();
        assert!(
            !err.contains("panicked"),
            "mutant {k} panicked:\n{err}\n{text}"
        );
        assert!(
            matches!(code, Some(0 | 2 | 3)),
            "mutant {k}: exit {code:?}\n{err}\n{text}"
        );
        if code == Some(2) {
            assert!(err.starts_with("error: "), "mutant {k}: {err}");
            // The scenario, or the URDF or actuator table a mutated path names.
            let names_file = err.contains(&format!("m{k}.toml"))
                || err.contains("cannot read URDF")
                || err.contains("actuator table");
            assert!(names_file, "mutant {k}: {err}\n{text}");
        } else {
            let has_json = std::fs::read_dir(&out)
                .map(|d| {
                    d.flatten()
                        .any(|e| e.path().extension().is_some_and(|x| x == "json"))
                })
                .unwrap_or(false);
            assert!(has_json, "mutant {k} ran but wrote no summary: {err}");
        }
        *codes.entry(code).or_insert(0) += 1;
    }
    println!("exit codes: {codes:?}");
    assert!(codes.len() > 1, "every mutant ended alike: {codes:?}");
}
