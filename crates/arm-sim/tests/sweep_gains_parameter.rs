//! Controller gains are sweepable: `arm.actuator_override` in a scenario replaces actuator
//! fields of every joint, so a sweep over `arm.actuator_override.controller.pid.kp` runs the
//! same strike with different torque-loop gains (and different results), and a value the
//! actuator refuses makes that row's status an error naming the field, not a crash.

use arm_sim::sweep::{load_sweep, run_sweep};
use indicatif::ProgressBar;
use std::path::Path;

#[test]
fn sweeping_the_torque_loop_gain_changes_the_strike() {
    let dir = tempfile::tempdir().expect("temp dir");
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/strike_link_body.toml"),
    )
    .expect("read the shipped scenario")
    .replace(
        "urdf = \"../../models/strike_link.urdf\"",
        &format!("urdf = \"{}\"", models.join("strike_link.urdf").display()),
    );
    // The override table goes right after the [arm] block (the preset's own gain, so the base
    // scenario runs unchanged).
    let scenario = base.replace(
        "\n[[surfaces]]",
        "\n[arm.actuator_override.controller.pid]\nkp = 5.961\n\n[[surfaces]]",
    );
    std::fs::write(dir.path().join("s.toml"), &scenario).expect("write scenario");
    std::fs::write(
        dir.path().join("g.toml"),
        "name = \"gains\"\nscenario = \"s.toml\"\n\n[grid]\n\
         \"arm.actuator_override.controller.pid.kp\" = [2.0, 10.0, -1.0]\n",
    )
    .expect("write sweep");
    let sweep = load_sweep(&dir.path().join("g.toml")).expect("loads");
    let out = run_sweep(
        &sweep,
        &dir.path().join("r.csv"),
        0,
        1,
        &ProgressBar::hidden(),
    )
    .expect("runs");
    let t = &out.table;
    let status = t.column("status").expect("status");
    let peak = t.column("peak_force_n").expect("peak");
    let rows: Vec<&Vec<String>> = t.rows.values().collect();
    assert_eq!(rows[0][status], "ok");
    assert_eq!(rows[1][status], "ok");
    assert_ne!(
        rows[0][peak], rows[1][peak],
        "the gain must reach the actuator"
    );
    assert!(
        rows[2][status].starts_with("error:") && rows[2][status].contains("kp"),
        "{}",
        rows[2][status]
    );
    assert_eq!(out.failed, 1);
}
