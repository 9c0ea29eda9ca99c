//! The shipped hard-surface scenarios either resolve their impacts or say that they do not. The
//! Hertzian ones resolve them: the run's peak contact force at the scenario's own step is within
//! 5 % of the peak at a quarter of that step (the criterion), and the peak is resolved (at
//! least 5 samples above half of it, `metrics/episodes.rs`) at both steps. The ones on rapier's
//! rigid contact (`aluminium_rigid`, 1 ms) flag their peak as not resolved: it is an impulse per
//! step, not a force.
//!
//! Each run stops shortly after the impacts that carry the peak (0.85 s for the forearm, whose
//! impact is at 0.808 s; 0.95 s for the strike, whose hand bounces on its edges from 0.851 s to
//! about 0.93 s); what comes later is the press, at forces far below the peak.
//!
//! Tolerance: 5 % is the issue's. Measured (release, this code): forearm 2604.6 N at 25 µs,
//! 2628.8 N at 6.25 µs (0.9 %); strike 612.0 N at 6.25 µs, 634.9 N at 1.5625 µs (3.6 %). The
//! strike's first impact alone converges more slowly (599.5 → 634.9 N, 5.6 %) because the
//! hand's approach does (impact speed 1.116 → 1.149 m/s); the contact itself, the peak over
//! `v^(6/5)` (Hertz), agrees to 2.2 % (docs/contact.md, "Hertzian scenarios").

use arm_sim::scenario::load_scenario;
use arm_sim::sim::{run, RunOptions};

fn peak(file: &str, until_s: f64, dt_s: Option<f64>) -> (f64, bool) {
    let path = format!("{}/../../scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
    let mut sc = load_scenario(path.as_ref()).expect("shipped scenario");
    sc.scenario.world.duration_s = until_s;
    let opts = RunOptions {
        dt_s,
        ..RunOptions::default()
    };
    let r = run(&sc, &opts).expect("run");
    assert!(r.diverged_at_s.is_none(), "{file} diverged");
    let m = &r.contacts[0].metrics;
    (m.peak_force_n, m.peak_resolved)
}

fn converges(file: &str, until_s: f64) {
    let path = format!("{}/../../scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
    let dt = load_scenario(path.as_ref())
        .expect("shipped")
        .scenario
        .world
        .dt_s;
    let (own, own_resolved) = peak(file, until_s, None);
    let (fine, fine_resolved) = peak(file, until_s, Some(dt / 4.0));
    let rel = (own - fine).abs() / fine;
    println!(
        "{file}: {own:.1} N at {dt:e} s, {fine:.1} N at a quarter ({:.2} %)",
        rel * 100.0
    );
    assert!(own_resolved && fine_resolved, "{file}: peak not resolved");
    assert!(
        rel <= 0.05,
        "{file}: {own} N against {fine} N at a quarter of the step"
    );
}

#[test]
fn forearm_collision_on_hertzian_aluminium() {
    converges("forearm_collision_hertz.toml", 0.85);
}

#[test]
fn strike_on_hertzian_aluminium() {
    converges("strike_aluminium_hertz.toml", 0.95);
}

#[test]
fn rigid_metal_scenarios_flag_their_peaks_unresolved() {
    for file in [
        "strike_aluminium.toml",
        "forearm_collision.toml",
        "press_square_aluminium.toml",
        "shock_load_drop.toml",
    ] {
        let path = format!("{}/../../scenarios/{file}", env!("CARGO_MANIFEST_DIR"));
        let sc = load_scenario(path.as_ref()).expect("shipped scenario");
        let r = run(&sc, &RunOptions::default()).expect("run");
        for c in &r.contacts {
            assert_eq!(c.material, "aluminium_rigid", "{file}");
            assert!(
                !c.metrics.peak_resolved,
                "{file}: a rigid contact's {} N peak called resolved",
                c.metrics.peak_force_n
            );
        }
    }
}
