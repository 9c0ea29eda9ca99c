//! `require_stable` fails a run on the contact verdict: the breach names the surface, its
//! verdict, the residual oscillation's amplitude and frequency and the floor, and says when the
//! step does not resolve that oscillation; a settled contact breaches nothing, and a diverged
//! run is reported once, as diverged.
//!
//! Tolerance: none — the messages are text, the verdicts set by hand on a real run's result.

use arm_sim::metrics::Verdict;
use arm_sim::scenario::{load_scenario, LimitsSpec};
use arm_sim::sim::{run, RunOptions, RunResult};

fn strike() -> RunResult {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/strike_aluminium.toml"
    );
    let mut sc = load_scenario(path.as_ref()).expect("shipped scenario");
    sc.scenario.world.duration_s = 3.0;
    run(&sc, &RunOptions::default()).expect("run")
}

#[test]
fn an_unstable_verdict_is_named_in_the_breach() {
    let mut r = strike();
    let limits = LimitsSpec::default();
    assert!(limits.require_stable);
    assert_eq!(r.contacts[0].metrics.verdict, Verdict::Settled);
    assert!(limits.check(&r).is_empty(), "{:?}", limits.check(&r));

    let m = &mut r.contacts[0].metrics;
    m.verdict = Verdict::Chatter;
    m.stable = false;
    m.oscillation_amplitude_n = 12.5;
    m.oscillation_frequency_hz = 400.0;
    m.oscillation_resolved = false;
    m.residual_floor_n = 0.25;
    r.stable = false;
    let breaches = limits.check(&r);
    assert_eq!(breaches.len(), 1, "{breaches:?}");
    let b = &breaches[0];
    for part in [
        "`plate`",
        "chatter",
        "12.500 N",
        "400 Hz",
        "floor 0.250 N",
        "does not resolve",
    ] {
        assert!(b.contains(part), "`{part}` not in: {b}");
    }

    r.diverged_at_s = Some(1.5);
    r.contacts[0].metrics.mark_diverged();
    let breaches = limits.check(&r);
    assert_eq!(breaches, vec!["the run diverged at 1.500 s".to_string()]);
}
