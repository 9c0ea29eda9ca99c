//! A contact that settles gets the verdict `settled` (stable), with the settling time its
//! envelope predicts; one whose residual oscillation stays under the floor settles at once.
//!
//! Trace 1: a press `F = 10·(1 − e^{−8τ}·cos 30τ)` N from τ = 0 at 0.5 s, 4 s at 1 ms. The floor
//! is `max(10 % · 10 N, 0.071 N) = 1 N`. Each 50 ms block's √2·RMS deviation from 10 N is the
//! envelope `10·e^{−8τ}` times a factor between 1/√2 and √2 (a block holds 1.5 rad of the
//! 30 rad/s cycle, not a whole number of periods), so the envelope falls under the floor between
//! τ = ln(10/√2)/8 = 0.245 s and ln(10·√2)/8 = 0.331 s; the block grid adds up to one block,
//! 0.05 s: the settling time is asserted in [0.19, 0.39] s. The episode starts at the first
//! sample above 0.05 N (index 501, by construction) and lasts to the end: 3499 steps.
//!
//! Trace 2: 5 N with a 0.3 N, 20 Hz ripple (below the 0.5 N floor): settled, its residual
//! √2·RMS over the final window (four whole periods) the ripple's 0.3 N to round-off (1e-9).
//!
//! Trace 3: trace 1 with a lone 500 N one-sample spike at 3.5 s: the spike moves one block of
//! the growth envelope's median (no growth) and the settled stretch starts after it.

use arm_sim::metrics::{ContactTrace, Verdict};

fn press(spike_at: Option<usize>) -> ContactTrace {
    let dt = 1e-3;
    let f = (0..4000)
        .map(|i| {
            let t = i as f64 * dt;
            let f = if t < 0.5 {
                0.0
            } else {
                10.0 * (1.0 - (-(t - 0.5) * 8.0).exp() * (30.0 * (t - 0.5)).cos())
            };
            if Some(i) == spike_at {
                500.0
            } else {
                f
            }
        })
        .collect();
    ContactTrace::from_samples(dt, f)
}

#[test]
fn a_damped_press_settles() {
    let m = press(None).metrics();
    assert_eq!(m.verdict, Verdict::Settled);
    assert!(m.stable);
    assert_eq!(m.bounces, 0);
    assert!(
        (m.residual_floor_n - 1.0).abs() < 1e-3,
        "{}",
        m.residual_floor_n
    );
    let s = m.settling_time_s.expect("settled");
    assert!((0.19..=0.39).contains(&s), "settling time {s}");
    assert_eq!(m.first_impact_steps, Some(3499));
    assert!(m.oscillation_amplitude_n < m.residual_floor_n);
}

#[test]
fn a_ripple_under_the_floor_is_settled() {
    let dt = 1e-3;
    let f = (0..4000)
        .map(|i| 5.0 + 0.3 * (2.0 * std::f64::consts::PI * 20.0 * i as f64 * dt).sin())
        .collect();
    let m = ContactTrace::from_samples(dt, f).metrics();
    assert_eq!(m.verdict, Verdict::Settled);
    assert!(
        (m.oscillation_amplitude_n - 0.3).abs() < 1e-9,
        "{}",
        m.oscillation_amplitude_n
    );
    assert!((m.residual_floor_n - 0.5).abs() < 1e-9);
}

#[test]
fn a_lone_spike_is_neither_growth_nor_unsettled() {
    let m = press(Some(3500)).metrics();
    assert_eq!(m.verdict, Verdict::Settled);
    let s = m.settling_time_s.expect("settled");
    assert!(s > 3.0, "settled after the spike: {s}");
    assert_eq!(m.peak_force_n, 500.0);
    assert!(!m.peak_resolved, "a one-sample spike is not resolved");
}
