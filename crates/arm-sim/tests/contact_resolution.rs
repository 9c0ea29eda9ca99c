//! Whether the physics step resolves a contact's peak: a peak is flagged resolved only when
//! at least `MIN_PEAK_WIDTH_STEPS` (5) consecutive samples are at or above half of it, which
//! guarantees a sampled peak within 5 % of the true one.
//!
//! The derivation, checked here exhaustively: a half-sine pulse lasting `N` steps, sampled in
//! the worst phase, reads low by `1 − cos(π/2N)` as point samples and `1 − (N/π)·sin(π/N)` as
//! step means (an impulse per step, or a force held over the step); 5 % needs `N ≥ 4.95` and
//! `N ≥ 5.67`. Over pulses of 1 to 40 steps in 0.1-step increments and 100 phases each, with
//! both samplings, every pulse with 5 samples at half height reads within 5 % (the worst
//! 2.9 %), while 4 samples at half height admit a pulse 8.3 % low — so 5 is the smallest width
//! that guarantees the 5 %.
//!
//! A 200 µs impact (a Hertzian contact's order) is then unresolved at a 1 ms step (one sample)
//! and resolved at 25 µs (8 steps: its peak within 5 %, the episode 8 ± 1 samples long: a
//! pulse of N steps holds N − 1 to N + 1 samples).

use arm_sim::metrics::{ContactTrace, MIN_PEAK_WIDTH_STEPS};
use std::f64::consts::PI;

/// A unit half-sine pulse lasting `n` steps whose first sample falls `phase` of a step after
/// its start, as point samples or as step means; with zeros around it.
fn pulse(n: f64, phase: f64, means: bool) -> Vec<f64> {
    (-3..(n as i64) + 4)
        .map(|k| {
            let t = k as f64 + phase;
            if means {
                let (a, b) = ((t - 1.0).max(0.0), t.min(n));
                if b > a {
                    n / PI * ((PI * a / n).cos() - (PI * b / n).cos())
                } else {
                    0.0
                }
            } else if t > 0.0 && t < n {
                (PI * t / n).sin()
            } else {
                0.0
            }
        })
        .collect()
}

/// The worst error of a sampled peak, among pulses whose peak is `width` samples wide at
/// half height or wider.
fn worst_error_at_width(width: u64) -> f64 {
    let mut worst = 0.0f64;
    for tenths in 10..=400 {
        let n = f64::from(tenths) / 10.0;
        for p in 0..100 {
            for means in [false, true] {
                let f = pulse(n, f64::from(p) / 100.0, means);
                let m = ContactTrace::from_samples(1.0, f).metrics();
                if m.peak_width_steps >= width {
                    worst = worst.max(1.0 - m.peak_force_n);
                }
            }
        }
    }
    worst
}

#[test]
fn five_samples_at_half_height_guarantee_the_peak_within_5_percent() {
    assert_eq!(MIN_PEAK_WIDTH_STEPS, 5);
    let at_five = worst_error_at_width(MIN_PEAK_WIDTH_STEPS);
    assert!(at_five <= 0.05, "worst error with 5 samples: {at_five}");
    let at_four = worst_error_at_width(MIN_PEAK_WIDTH_STEPS - 1);
    assert!(
        at_four > 0.05,
        "4 samples should admit a peak over 5 % low: {at_four}"
    );
}

/// A 200 µs, 100 N half-sine impact at 0.5 s in a 1 s trace sampled every `dt` (point samples).
fn impact(dt: f64) -> ContactTrace {
    let n = (1.0 / dt).round() as usize;
    let f = (0..n)
        .map(|i| {
            let t = (i + 1) as f64 * dt - 0.5;
            if t > 0.0 && t < 200e-6 {
                100.0 * (PI * t / 200e-6).sin()
            } else {
                0.0
            }
        })
        .collect();
    ContactTrace::from_samples(dt, f)
}

#[test]
fn a_short_impact_is_unresolved_at_1_ms_and_resolved_at_25_us() {
    // At 1 ms the pulse falls between samples or on one: no contact, or a one-sample spike.
    let coarse = impact(1e-3).metrics();
    assert!(
        coarse.first_impact_steps.unwrap_or(0) <= 1,
        "{:?}",
        coarse.first_impact_steps
    );
    assert!(coarse.first_impact_steps.is_none() || !coarse.peak_resolved);

    let fine = impact(25e-6).metrics();
    assert!(fine.peak_resolved, "width {}", fine.peak_width_steps);
    assert!(
        (fine.peak_force_n - 100.0).abs() <= 5.0,
        "{}",
        fine.peak_force_n
    );
    let steps = fine.first_impact_steps.expect("touched");
    assert!((7..=9).contains(&steps), "{steps} steps");
    let e = &fine.episodes[0];
    assert_eq!(e.steps, steps);
    assert!((e.duration_s - steps as f64 * 25e-6).abs() < 1e-12);
    assert!(e.resolved);
    assert_eq!(fine.unresolved_episodes, 0);
}

#[test]
fn a_one_sample_spike_is_unresolved() {
    let mut f = vec![0.0; 1000];
    f[500] = 80.0;
    let m = ContactTrace::from_samples(1e-3, f).metrics();
    assert!(!m.peak_resolved);
    assert_eq!(m.peak_width_steps, 1);
    assert_eq!(m.first_impact_steps, Some(1));
    assert_eq!(m.unresolved_episodes, 1);
    assert!(!m.episodes[0].resolved);
}
