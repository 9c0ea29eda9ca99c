//! The Head Injury Criterion (HIC) of a sampled head acceleration pulse, for judging a simulated
//! strike on the head regions of [`super::body`].
//!
//! `HIC = max over t1 < t2, t2 − t1 ≤ T_max, of (t2 − t1)·[(1/(t2 − t1))·∫ₜ₁ᵗ² a(t) dt]^2.5`,
//! with `a` the resultant acceleration of the head's centre of gravity in g and the times in s;
//! HIC15 and HIC36 take `T_max` = 15 ms and 36 ms.
//!
//! The integral is the trapezoid rule on the samples (one cumulative vector), and the maximum is
//! an exact search over every pair of samples at most `T_max` apart: `O(n·w)` for `n` samples and
//! a window of `w` samples, about 4·10⁷ cheap steps for 10⁵ samples and HIC36 at 10 kHz. The
//! window ends are therefore sample times; between samples the trapezoid integral is what the
//! samples define, so a coarse sampling of a short pulse underestimates it.

use serde::Serialize;

/// The HIC15 window, s.
pub const HIC15_WINDOW_S: f64 = 0.015;

/// The HIC36 window, s.
pub const HIC36_WINDOW_S: f64 = 0.036;

/// Relative slack on `max_window_s / dt_s` before rounding down to whole samples, so that a window
/// that is a whole number of steps (36 ms at 0.1 ms gives 359.99999999999994 in `f64`) keeps its
/// last sample.
const WINDOW_ROUNDING_SLACK: f64 = 1e-9;

/// The maximising window and its HIC.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HicResult {
    /// The Head Injury Criterion, dimensionless by convention (the value of
    /// `Δt·mean(a)^2.5` with `Δt` in s and `a` in g).
    pub hic: f64,
    /// Start of the maximising window, s, with the first sample at `t = 0`.
    pub t1_s: f64,
    /// End of the maximising window, s (`t1_s = t2_s = 0` when the whole pulse is zero).
    pub t2_s: f64,
}

/// A refused acceleration record or window.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HicError {
    /// Fewer than two samples: no interval to integrate over (covers the empty record).
    #[error("HIC needs at least two acceleration samples (one interval), got {len}")]
    TooFewSamples {
        /// Number of samples given.
        len: usize,
    },
    /// A NaN or infinite sample.
    #[error("acceleration sample {index} is {value} g: every sample must be finite")]
    NonFiniteSample {
        /// Index of the first such sample.
        index: usize,
        /// Its value, g.
        value: f64,
    },
    /// A sample interval that is not finite and positive.
    #[error("sample interval dt = {dt_s} s: it must be finite and positive")]
    InvalidStep {
        /// The refused interval, s.
        dt_s: f64,
    },
    /// A maximum window that is not finite and positive.
    #[error("maximum window = {max_window_s} s: it must be finite and positive")]
    InvalidWindow {
        /// The refused window, s.
        max_window_s: f64,
    },
    /// A maximum window shorter than one sample interval, so no pair of samples fits in it.
    #[error(
        "maximum window {max_window_s} s is shorter than the sample interval {dt_s} s: no window \
         fits"
    )]
    WindowShorterThanStep {
        /// The window, s.
        max_window_s: f64,
        /// The sample interval, s.
        dt_s: f64,
    },
}

/// HIC of `accel_g`, the resultant acceleration in g sampled every `dt_s` seconds (first sample at
/// `t = 0`), over windows of at most `max_window_s` seconds.
///
/// HIC is defined on the magnitude of the resultant acceleration, which is never negative; a
/// negative sample (a single signed axis, or a filtered signal that undershoots) is taken as its
/// absolute value rather than allowed to cancel part of the integral.
///
/// Of windows with equal HIC, the earliest (then the shortest) is reported.
pub fn hic(accel_g: &[f64], dt_s: f64, max_window_s: f64) -> Result<HicResult, HicError> {
    if accel_g.len() < 2 {
        return Err(HicError::TooFewSamples { len: accel_g.len() });
    }
    if let Some((index, &value)) = accel_g.iter().enumerate().find(|(_, a)| !a.is_finite()) {
        return Err(HicError::NonFiniteSample { index, value });
    }
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return Err(HicError::InvalidStep { dt_s });
    }
    if !(max_window_s.is_finite() && max_window_s > 0.0) {
        return Err(HicError::InvalidWindow { max_window_s });
    }
    // Saturating float-to-int cast: a window far longer than the record just means "all of it".
    let max_steps = (max_window_s / dt_s * (1.0 + WINDOW_ROUNDING_SLACK)).floor() as usize;
    if max_steps == 0 {
        return Err(HicError::WindowShorterThanStep { max_window_s, dt_s });
    }

    // cumulative[i] = ∫₀^{i·dt} |a| dt in g·s; monotone, so every window's integral is ≥ 0 and
    // its 2.5th power is defined.
    let mut cumulative = Vec::with_capacity(accel_g.len());
    let mut integral = 0.0;
    cumulative.push(integral);
    for pair in accel_g.windows(2) {
        integral += 0.5 * (pair[0].abs() + pair[1].abs()) * dt_s;
        cumulative.push(integral);
    }

    let last = cumulative.len() - 1;
    let mut best = HicResult {
        hic: 0.0,
        t1_s: 0.0,
        t2_s: 0.0,
    };
    for (i, &start) in cumulative.iter().enumerate() {
        for (steps, &end) in (1..=max_steps.min(last - i)).zip(&cumulative[i + 1..]) {
            let width_s = steps as f64 * dt_s;
            let mean_g = (end - start) / width_s;
            // mean^2.5 as mean²·√mean: one square root, no powf, in the O(n·w) inner loop.
            let value = width_s * mean_g * mean_g * mean_g.sqrt();
            if value > best.hic {
                best = HicResult {
                    hic: value,
                    t1_s: i as f64 * dt_s,
                    t2_s: (i + steps) as f64 * dt_s,
                };
            }
        }
    }
    Ok(best)
}

/// HIC15: [`hic`] over windows of at most 15 ms.
pub fn hic15(accel_g: &[f64], dt_s: f64) -> Result<HicResult, HicError> {
    hic(accel_g, dt_s, HIC15_WINDOW_S)
}

/// HIC36: [`hic`] over windows of at most 36 ms.
pub fn hic36(accel_g: &[f64], dt_s: f64) -> Result<HicResult, HicError> {
    hic(accel_g, dt_s, HIC36_WINDOW_S)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// `A·sin(π·t/T)` for `t` in `[0, T]`, zero for `pad` samples either side, sampled every `dt`.
    fn half_sine(amplitude_g: f64, duration_s: f64, dt_s: f64, pad: usize) -> Vec<f64> {
        let n = (duration_s / dt_s).round() as usize;
        let mut a = vec![0.0; pad];
        a.extend((0..=n).map(|k| amplitude_g * (PI * k as f64 / n as f64).sin()));
        a.extend(std::iter::repeat_n(0.0, pad));
        a
    }

    /// The half-sine constant `c` in `HIC = c·A^2.5·T`, by brute force over centred windows of
    /// fraction `w` of the pulse: the exact integral gives a mean of `(2A/(πw))·sin(πw/2)`, so
    /// `HIC/(A^2.5·T) = w·((2/(πw))·sin(πw/2))^2.5`, maximised here on a grid of 10⁶ widths.
    fn half_sine_constant() -> (f64, f64) {
        let steps = 1_000_000;
        (1..=steps)
            .map(|k| {
                let w = k as f64 / steps as f64;
                let mean = 2.0 / (PI * w) * (PI * w / 2.0).sin();
                (w * mean.powf(2.5), w)
            })
            .fold((0.0, 0.0), |best, x| if x.0 > best.0 { x } else { best })
    }

    #[test]
    fn half_sine_constant_is_0_4146() {
        let (c, w) = half_sine_constant();
        assert!((c - 0.4146).abs() < 1e-4, "{c}");
        // The optimum is a centred window about two thirds of the pulse long.
        assert!((w - 0.670).abs() < 1e-3, "{w}");
    }

    #[test]
    fn half_sine_pulse() {
        let (amplitude, duration, dt, pad) = (60.0, 0.010, 1e-4, 200);
        let a = half_sine(amplitude, duration, dt, pad);
        let (c, w) = half_sine_constant();
        let expected = c * amplitude.powf(2.5) * duration;
        for r in [hic15(&a, dt), hic36(&a, dt)] {
            let r = r.expect("valid pulse");
            assert!(
                (r.hic - expected).abs() <= 0.01 * expected,
                "HIC {} vs {expected}",
                r.hic
            );
            // The maximising window is centred on the pulse and about w·T long.
            let centre = pad as f64 * dt + duration / 2.0;
            assert!(((r.t1_s + r.t2_s) / 2.0 - centre).abs() <= dt, "{r:?}");
            assert!(
                ((r.t2_s - r.t1_s) - w * duration).abs() <= 2.0 * dt,
                "{r:?}"
            );
        }
    }

    #[test]
    fn long_constant_pulse_is_window_limited() {
        let dt = 1e-4;
        let mut a = vec![0.0; 100];
        a.extend(std::iter::repeat_n(50.0, 1001)); // 0.1 s of 50 g
        a.extend(std::iter::repeat_n(0.0, 100));
        for (r, window) in [
            (hic15(&a, dt), HIC15_WINDOW_S),
            (hic36(&a, dt), HIC36_WINDOW_S),
        ] {
            let r = r.expect("valid pulse");
            let expected = window * 50.0_f64.powf(2.5);
            assert!(
                (r.hic - expected).abs() <= 1e-9 * expected,
                "{} vs {expected}",
                r.hic
            );
            assert!(((r.t2_s - r.t1_s) - window).abs() < 1e-12, "{r:?}");
        }
    }

    #[test]
    fn negative_samples_count_as_their_magnitude() {
        let dt = 1e-4;
        let a = half_sine(40.0, 0.008, dt, 20);
        let flipped: Vec<f64> = a.iter().map(|x| -x).collect();
        assert_eq!(hic15(&a, dt), hic15(&flipped, dt));
    }

    #[test]
    fn zero_pulse_has_zero_hic() {
        let r = hic15(&[0.0; 50], 1e-3).expect("valid record");
        assert_eq!(
            r,
            HicResult {
                hic: 0.0,
                t1_s: 0.0,
                t2_s: 0.0
            }
        );
    }

    #[test]
    fn refused_input() {
        assert_eq!(hic15(&[], 1e-4), Err(HicError::TooFewSamples { len: 0 }));
        assert_eq!(hic15(&[3.0], 1e-4), Err(HicError::TooFewSamples { len: 1 }));
        let e = hic15(&[1.0, 2.0, f64::INFINITY, f64::NAN], 1e-4).expect_err("infinite sample");
        assert_eq!(
            e,
            HicError::NonFiniteSample {
                index: 2,
                value: f64::INFINITY
            }
        );
        assert!(e.to_string().contains("sample 2 is inf"), "{e}");
        match hic15(&[1.0, f64::NAN], 1e-4) {
            Err(HicError::NonFiniteSample { index: 1, value }) => assert!(value.is_nan()),
            other => panic!("expected a NaN sample error, got {other:?}"),
        }
        for dt in [0.0, -1e-4, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(hic15(&[1.0, 2.0], dt), Err(HicError::InvalidStep { .. })),
                "dt = {dt}"
            );
        }
        for window in [0.0, -0.015, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(
                    hic(&[1.0, 2.0], 1e-4, window),
                    Err(HicError::InvalidWindow { .. })
                ),
                "window = {window}"
            );
        }
        assert_eq!(
            hic(&[1.0, 2.0], 1e-3, 5e-4),
            Err(HicError::WindowShorterThanStep {
                max_window_s: 5e-4,
                dt_s: 1e-3
            })
        );
    }
}
