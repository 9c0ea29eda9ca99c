//! The simulation agrees with ISO/TS 15066 Annex A's closed form where the closed form applies:
//! a free chest region (40 kg, 25 N/mm) strikes a single rigid link (the stiff drive, motor
//! unpowered) at 2–4 m/s. Each run's peak force is within 5 % of `v·√(μ·k)` with
//! `μ = (1/m_H + 1/m_R)⁻¹`, and the envelope speed found by the sweep within 5 % of
//! `v_max = F_max/√(μ·k)` (F_max = 280 N, the transient limit).
//!
//! `m_R` = 0.357 kg: the link's 1.62e-2 kg·m² and the motor's reflected 0.030 kg·m² at the
//! hand's 0.36 m (models/strike_link.urdf). Tolerance 5 %, the issue's. What separates the run
//! from the closed form: the load cell (2e4 N·m/rad, not rigid: the motor follows through it at
//! about three times the contact frequency), the motor's viscous friction (0.24 N·m·s/rad,
//! about 2 % of the contact force here), and the contact's 0.2 ms step. Measured: +2 to +4 %
//! per run, −3.3 % on the envelope.

use arm_sim::safety::body_region;
use arm_sim::sweep::envelope::{envelope, Bound};
use arm_sim::sweep::{load_sweep, run_sweep};
use indicatif::ProgressBar;
use std::path::Path;

#[test]
fn rigid_link_strike_matches_the_standard_closed_form() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/sweep_closed_form.toml");
    let sweep = load_sweep(&path).expect("the sweep file loads");
    let dir = tempfile::tempdir().expect("temp dir");
    let table = dir.path().join("results.csv");
    let out = run_sweep(&sweep, &table, 0, 1, &ProgressBar::hidden()).expect("runs");
    assert_eq!(out.failed, 0);
    let chest = body_region("chest").expect("known region");
    let m_r = (1.6206e-2 + 0.030) / (0.36 * 0.36);
    let t = &out.table;
    let col = |n: &str| t.column(n).expect("column");
    for r in t.rows.values() {
        let v: f64 = r[col("impact_speed_m_s")].parse().expect("speed");
        let f: f64 = r[col("peak_force_n")].parse().expect("force");
        let closed = chest.linear_peak_force_n(m_r, v);
        assert!(
            (f / closed - 1.0).abs() < 0.05,
            "at {v} m/s: simulated {f} N, closed form {closed} N"
        );
    }
    let env = envelope(&sweep, t).expect("envelope");
    let [row] = env.rows.as_slice() else {
        panic!("one group expected: {:?}", env.rows);
    };
    assert_eq!(row.bound, Bound::Crossing, "{row:?}");
    let limit = chest
        .transient_force_n
        .expect("chest has a transient limit");
    let v_max = chest.max_transfer_speed_m_s(m_r, limit);
    assert!(
        (row.speed_m_s / v_max - 1.0).abs() < 0.05,
        "envelope {} m/s against v_max {v_max} m/s",
        row.speed_m_s
    );
    let reported = row.closed_form_m_s.expect("closed form reported");
    assert!(
        (reported / v_max - 1.0).abs() < 1e-3,
        "{reported} vs {v_max}"
    );
}
