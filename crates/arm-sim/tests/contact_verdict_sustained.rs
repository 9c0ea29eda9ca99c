//! A sustained oscillation is reported as one, with its amplitude and frequency: a limit cycle
//! when the contact holds, chatter when it keeps losing contact. Neither is stable.
//!
//! Limit cycle: `5 + 1.0·sin(2π·20 t)` N from 0.5 s, 4 s at 1 ms. The floor is 0.5 N (10 % of
//! 5 N); the final window (0.2 s, four whole periods) gives √2·RMS = 1.0 N to round-off
//! (asserted 1e-9) and 8 mean crossings, give or take the one at the window's edge: 20 Hz
//! ± 2.5 Hz. Its period, 50 steps, is resolved (≥ 10).
//!
//! Chatter: `max(0, 5 + 8·sin(2π·25 t))` N: the force falls below the contact threshold once a
//! period, five losses in the 0.2 s window (≥ 2 is chatter), asserted exactly.
//!
//! Unresolved: the same limit cycle at 400 Hz sampled at 1 ms (2.5 steps a period) is flagged
//! `oscillation_resolved = false`.

use arm_sim::metrics::{ContactTrace, Verdict};
use std::f64::consts::PI;

fn trace(f: impl Fn(f64) -> f64) -> ContactTrace {
    let dt = 1e-3;
    let samples = (0..4000)
        .map(|i| {
            let t = (i + 1) as f64 * dt;
            if t < 0.5 {
                0.0
            } else {
                f(t)
            }
        })
        .collect();
    ContactTrace::from_samples(dt, samples)
}

#[test]
fn a_steady_oscillation_in_contact_is_a_limit_cycle() {
    let m = trace(|t| 5.0 + (2.0 * PI * 20.0 * t).sin()).metrics();
    assert_eq!(m.verdict, Verdict::LimitCycle);
    assert!(m.verdict.is_sustained_oscillation());
    assert!(!m.stable);
    assert!(
        (m.oscillation_amplitude_n - 1.0).abs() < 1e-9,
        "{}",
        m.oscillation_amplitude_n
    );
    assert!(
        (m.oscillation_frequency_hz - 20.0).abs() <= 2.5,
        "{}",
        m.oscillation_frequency_hz
    );
    assert!(m.oscillation_resolved);
    assert_eq!(m.late_contact_losses, 0);
}

#[test]
fn repeated_contact_loss_is_chatter() {
    let m = trace(|t| (5.0 + 8.0 * (2.0 * PI * 25.0 * t).sin()).max(0.0)).metrics();
    assert_eq!(m.verdict, Verdict::Chatter);
    assert!(m.verdict.is_sustained_oscillation());
    assert!(!m.stable);
    assert_eq!(m.late_contact_losses, 5);
    assert!(m.bounces > 80, "25 Hz over 3.5 s: {}", m.bounces);
}

#[test]
fn an_oscillation_faster_than_the_step_resolves_is_flagged() {
    let m = trace(|t| 5.0 + (2.0 * PI * 400.0 * t).sin()).metrics();
    assert!(!m.stable);
    assert!(!m.oscillation_resolved, "{} Hz", m.oscillation_frequency_hz);
}
