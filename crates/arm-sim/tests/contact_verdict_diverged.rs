//! A non-finite force, or one beyond the bound `max_force_n(dt)` (the arm's momentum at the
//! runner's divergence bound, 37.1 N·s, stopped within one step), is `diverged`; so is every
//! touched contact of a run that diverged. Surfaces never touched, and contacts that ended
//! before the final window, are stable with their own verdicts.
//!
//! Tolerance: none — the verdicts are categories; the bound is checked one part in 1e6 either
//! side of it.

use arm_sim::metrics::{max_force_n, ContactTrace, Verdict, ARM_MOMENTUM_BOUND_NS};

fn press_with(dt: f64, at: usize, value: f64) -> ContactTrace {
    let f = (0..2000)
        .map(|i| match i {
            _ if i == at => value,
            _ if i < 100 => 0.0,
            _ => 5.0,
        })
        .collect();
    ContactTrace::from_samples(dt, f)
}

#[test]
fn non_finite_forces_diverge() {
    for bad in [f64::NAN, f64::INFINITY] {
        let m = press_with(1e-3, 1500, bad).metrics();
        assert_eq!(m.verdict, Verdict::Diverged, "{bad}");
        assert!(!m.stable);
    }
}

#[test]
fn forces_beyond_the_bound_diverge() {
    let dt = 1e-3;
    let bound = max_force_n(dt);
    assert!((bound - ARM_MOMENTUM_BOUND_NS / dt).abs() < 1e-9 * bound);
    assert!((ARM_MOMENTUM_BOUND_NS - 37.1).abs() < 1e-9);
    let over = press_with(dt, 1500, bound * (1.0 + 1e-6)).metrics();
    assert_eq!(over.verdict, Verdict::Diverged);
    let under = press_with(dt, 1500, bound * (1.0 - 1e-6)).metrics();
    assert_ne!(under.verdict, Verdict::Diverged);
}

#[test]
fn a_diverged_run_marks_touched_contacts_only() {
    let mut touched = press_with(1e-3, 0, 0.0).metrics();
    assert_eq!(touched.verdict, Verdict::Settled);
    touched.mark_diverged();
    assert_eq!(touched.verdict, Verdict::Diverged);
    assert!(!touched.stable);
    let mut untouched = ContactTrace::from_samples(1e-3, vec![0.0; 2000]).metrics();
    assert_eq!(untouched.verdict, Verdict::NeverTouched);
    assert!(untouched.stable);
    untouched.mark_diverged();
    assert_eq!(untouched.verdict, Verdict::NeverTouched);
}

#[test]
fn a_contact_that_ended_early_has_left() {
    // A 20 ms half-sine strike at 0.5 s, then nothing: out of contact over the final window.
    let dt = 1e-3;
    let f = (0..2000)
        .map(|i| {
            let t = i as f64 * dt - 0.5;
            if (0.0..0.02).contains(&t) {
                30.0 * (std::f64::consts::PI * t / 0.02).sin()
            } else {
                0.0
            }
        })
        .collect();
    let m = ContactTrace::from_samples(dt, f).metrics();
    assert_eq!(m.verdict, Verdict::Left);
    assert!(m.stable);
    assert_eq!(m.episode_count, 1);
    let left = m.left_at_s.expect("left");
    assert!((left - 0.52).abs() < 1.5e-3, "{left}");
}
