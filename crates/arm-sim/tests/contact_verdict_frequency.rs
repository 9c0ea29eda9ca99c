//! The residual oscillation's frequency is its tone's, not the rate at which step-to-step jitter
//! crosses the mean (`docs/verdicts.md`, "The hand's ring on aluminium": the hand pressing on
//! aluminium rings at 1.2 kHz with a few hundredths of a newton of jitter on it, and a plain
//! mean-crossing count read 1833 Hz).
//!
//! The trace: `2.3 + 0.4·sin(2π·1200 t) + j` N at 5 µs from 0.05 s to 0.2 s, `j` a deterministic
//! uniform jitter in ±0.06 N. The final window is 10 000 samples (0.05 s, 60 periods). Its RMS
//! deviation is `√(0.4²/2 + 0.06²/3)` = 0.285 N, so the counted band is ±0.0713 N
//! (`CROSSING_BAND_FRACTION` = 0.25) about a mean within 1e-3 N of 2.3. While the sine is within
//! ±0.13 N of the mean it is monotone (its amplitude is 0.4 N), and there the trace can be above
//! the band only where the sine is above +0.011 N and below it only where the sine is below
//! −0.011 N: one band crossing per half period, none more. So 120 crossings, or 119 with the
//! window's edge: 1200 Hz within one crossing's 10 Hz (asserted). The same window crosses its
//! mean far more often (asserted > 1.5 × 1200 Hz, so the trace does fool a plain count): near the
//! mean the sine moves 0.015 N a sample, an eighth of the jitter's 0.12 N span.

use arm_sim::metrics::{ContactTrace, CROSSING_BAND_FRACTION};
use std::f64::consts::PI;

const DT: f64 = 5e-6;

/// Uniform in [-1, 1), from a 64-bit linear congruential generator (Knuth's MMIX constants).
fn jitter(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

#[test]
fn jitter_on_a_tone_does_not_raise_its_frequency() {
    let mut state = 1u64;
    let samples: Vec<f64> = (0..40_000)
        .map(|i| {
            let t = (i + 1) as f64 * DT;
            if t < 0.05 {
                0.0
            } else {
                2.3 + 0.4 * (2.0 * PI * 1200.0 * t).sin() + 0.06 * jitter(&mut state)
            }
        })
        .collect();
    // A plain mean-crossing count of the final window (the last 10 000 samples).
    let tail = &samples[samples.len() - 10_000..];
    let mean = tail.iter().sum::<f64>() / tail.len() as f64;
    let plain = tail
        .windows(2)
        .filter(|w| (w[0] - mean) * (w[1] - mean) < 0.0)
        .count() as f64
        / 2.0
        / (tail.len() as f64 * DT);
    assert!(
        plain > 1.5 * 1200.0,
        "the jitter should fool a plain count: {plain} Hz"
    );

    // The derivation above is for a band of a quarter of the RMS deviation.
    assert_eq!(CROSSING_BAND_FRACTION, 0.25);
    let m = ContactTrace::from_samples(DT, samples).metrics();
    assert!(
        (m.oscillation_frequency_hz - 1200.0).abs() <= 10.0,
        "{} Hz",
        m.oscillation_frequency_hz
    );
    assert!(m.oscillation_resolved);
}
