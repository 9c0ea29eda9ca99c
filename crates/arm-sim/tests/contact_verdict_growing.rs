//! A growing oscillation in contact is `growing`, not stable.
//!
//! Trace: `10 + A(t)·sin(2π·20 t)` N from 0.5 s, `A = 0.5·e^{2(t − 2.8 s)}` N, 4 s at 1 ms. Each
//! 50 ms block holds one period, so its √2·RMS is `A` at the block's middle to within the
//! envelope's 5 % growth over half a block. The growth test compares the median block of the
//! last fifth (A(3.6 s) = 2.48 N) with the fifth before's (A(2.8 s) = 0.50 N): 2.48 N exceeds
//! 1.5·0.50 N plus the floor (1.0 N, 10 % of 10 N), 1.75 N, by 40 %, far over the 5 % above. The force
//! stays above 10 − A(4 s) = 4.5 N: no contact loss, so it is not chatter.
//!
//! The same trace with the envelope held at 0.5 N after 2.8 s is a limit cycle — the
//! threshold does not fire on a steady cycle.
//!
//! A contact that begins late — at 3.0 s, inside the fifth before the last (3.2 s onwards is the
//! last fifth, 2.4 s the fifth before's start) — with a decaying ring is not growing: the fifth
//! before holds mostly free flight, whose zero envelope any impact would exceed (the safety
//! sweep's slow strikes, whose contact begins near the end of their 1.1 s run, read `growing`
//! before this rule).

use arm_sim::metrics::{ContactTrace, Verdict};
use std::f64::consts::PI;

fn trace(a: impl Fn(f64) -> f64) -> ContactTrace {
    trace_from(0.5, a)
}

/// `10 + a(t)·sin(2π·20 t)` N from `start_s`, no contact before; 4 s at 1 ms.
fn trace_from(start_s: f64, a: impl Fn(f64) -> f64) -> ContactTrace {
    let dt = 1e-3;
    let samples = (0..4000)
        .map(|i| {
            let t = (i + 1) as f64 * dt;
            if t < start_s {
                0.0
            } else {
                10.0 + a(t) * (2.0 * PI * 20.0 * t).sin()
            }
        })
        .collect();
    ContactTrace::from_samples(dt, samples)
}

#[test]
fn a_growing_cycle_is_growing() {
    let m = trace(|t| 0.5 * (2.0 * (t - 2.8)).exp()).metrics();
    assert_eq!(m.verdict, Verdict::Growing);
    assert!(!m.stable);
    assert_eq!(m.late_contact_losses, 0);
}

#[test]
fn a_steady_cycle_above_the_floor_is_not_growing() {
    let m = trace(|t| 0.5 * (2.0 * (t.min(2.8) - 2.8)).exp() + 1.0).metrics();
    assert_eq!(m.verdict, Verdict::LimitCycle);
}

#[test]
fn a_contact_that_begins_late_is_not_growing() {
    let m = trace_from(3.0, |t| 5.0 * (-(t - 3.0) / 1.0).exp()).metrics();
    assert_ne!(m.verdict, Verdict::Growing, "{:?}", m.verdict);
    assert_eq!(m.late_contact_losses, 0);
}
