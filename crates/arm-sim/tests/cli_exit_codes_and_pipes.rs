//! The exit-code convention is in `--help`, and a closed standard output (`arm-sim ... | head`)
//! panics no command: `run` of two scenarios still writes both scenarios' files and exits with
//! its own code; `analyze` and `sweep --dry-run` exit 0.

mod common;
use common::stderr;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// Runs `arm-sim args` with its standard output closed before it writes anything.
fn with_closed_stdout(args: &[&str]) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    drop(child.stdout.take());
    child.wait_with_output().expect("ends")
}

fn short_scenario(dir: &Path, name: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    let text = std::fs::read_to_string(root.join("scenarios/strike_aluminium.toml"))
        .expect("scenario")
        .replace("duration_s = 3.0", "duration_s = 0.05")
        .replace("name = \"strike_aluminium\"", &format!("name = {name:?}"))
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        );
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).expect("write");
    path
}

#[test]
fn help_states_the_exit_codes() {
    let o = common::arm_sim(&["--help"]);
    let text = common::stdout(&o);
    for needle in [
        "Exit status:",
        "2  bad input",
        "3  `run`",
        "1  anything else",
    ] {
        assert!(
            text.contains(needle),
            "`{needle}` missing from --help:\n{text}"
        );
    }
}

#[test]
fn a_closed_stdout_stops_the_printing_not_the_runs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let a = short_scenario(dir.path(), "first");
    let b = short_scenario(dir.path(), "second");
    let out = dir.path().join("out");
    let o = with_closed_stdout(&[
        "run",
        a.to_str().expect("utf8"),
        b.to_str().expect("utf8"),
        "--out",
        out.to_str().expect("utf8"),
    ]);
    let err = stderr(&o);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(o.status.code(), Some(0), "{err}");
    for name in ["first", "second"] {
        assert!(
            out.join(format!("{name}.json")).exists(),
            "{name}.json: {err}"
        );
        assert!(
            out.join(format!("{name}_sea.mcap")).exists(),
            "{name}_sea.mcap"
        );
    }
}

#[test]
fn other_commands_with_a_closed_stdout_do_not_panic() {
    let sweep =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/link_regions.toml");
    for args in [
        vec!["analyze", "--preset", "williamson1995"],
        vec!["analyze", "--preset", "williamson1995", "--json"],
        vec!["sweep", sweep.to_str().expect("utf8"), "--dry-run"],
    ] {
        let o = with_closed_stdout(&args);
        let err = stderr(&o);
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(o.status.code(), Some(0), "{args:?}: {err}");
    }
}
