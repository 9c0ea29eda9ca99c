//! Helpers shared by the CLI-process tests: run the built `arm-sim` binary, write actuator TOML
//! files derived from the thesis preset and scenarios derived from a shipped one, and check a
//! failure is a clean bad-input exit.

#![allow(dead_code)] // Each test file uses only some of these.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// Runs `arm-sim` with `args`.
pub fn arm_sim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_arm-sim"))
        .args(args)
        .output()
        .expect("the arm-sim binary runs")
}

/// stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

/// stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Asserts `o` is a bad-input failure: exit code 2, an `error:` message on stderr containing
/// every one of `needles`, no panic, and nothing on stdout (no half-printed report).
pub fn assert_bad_input(o: &Output, needles: &[&str]) {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(2), "exit code; stderr:\n{err}");
    assert!(!err.contains("panicked"), "panicked:\n{err}");
    assert!(
        err.starts_with("error: "),
        "stderr should start with `error: `:\n{err}"
    );
    for n in needles {
        assert!(err.contains(n), "stderr should mention `{n}`:\n{err}");
    }
    assert!(
        o.stdout.is_empty(),
        "stdout should be empty:\n{}",
        stdout(o)
    );
}

/// The thesis preset as a TOML table, to edit.
pub fn preset_table() -> toml::Table {
    toml::from_str(&sea_joint::williamson1995().to_toml_string()).expect("the preset's TOML parses")
}

/// Sets `table[path...] = value` for a dotted path like `motor.rotor_inertia_kg_m2`.
pub fn set(table: &mut toml::Table, dotted: &str, value: toml::Value) {
    let mut parts: Vec<&str> = dotted.split('.').collect();
    let last = parts.pop().expect("a non-empty path");
    let mut t = table;
    for p in parts {
        t = t
            .get_mut(p)
            .and_then(toml::Value::as_table_mut)
            .unwrap_or_else(|| panic!("no table `{p}` in the preset"));
    }
    t.insert(last.to_string(), value);
}

/// Writes `text` to `name` in `dir` and returns the path.
pub fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write the test file");
    p
}

/// Writes the preset with `dotted` set to `value` into `dir/name`.
pub fn preset_with(dir: &Path, name: &str, dotted: &str, value: toml::Value) -> PathBuf {
    let mut t = preset_table();
    set(&mut t, dotted, value);
    write(dir, name, &toml::to_string(&t).expect("serialise TOML"))
}

/// The text of the shipped scenario `scenarios/NAME.toml` with its URDF path made absolute, so a
/// copy runs from any folder.
pub fn shipped_scenario(name: &str) -> String {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let urdf = root.join("models/cog_arm.urdf");
    std::fs::read_to_string(root.join(format!("scenarios/{name}.toml")))
        .expect("a shipped scenario")
        .replace(
            "\"../models/cog_arm.urdf\"",
            &format!("{:?}", urdf.display().to_string()),
        )
}
