//! Contact episodes of a force trace and whether the step resolves them: each episode's
//! duration in steps and seconds, and the width of its peak pulse, against the minimum a
//! sampled pulse needs for its peak to be within 5 % (derived in `docs/verdicts.md`).

use serde::{Deserialize, Serialize};

/// Force above which a surface is in contact, N.
pub const CONTACT_ON_N: f64 = 0.05;
/// Force below which a contact has ended, N.
pub const CONTACT_OFF_N: f64 = 0.01;

/// Samples at or above half its peak a pulse needs for the step to resolve it. A half-sine
/// pulse's sampled peak is within 5 % of the true one in the worst phase only when it lasts
/// `N ≥ 5.67` steps (step means; point samples need `N ≥ 4.95`); 5 samples at half height
/// guarantee `N ≥ 6.0` for both, 4 admit a 4.4-step pulse 8 % low (`docs/verdicts.md`).
pub const MIN_PEAK_WIDTH_STEPS: u64 = 5;

/// Episodes listed one by one in [`super::ContactMetrics::episodes`]; the counts and extremes
/// cover them all.
pub const EPISODES_LISTED: usize = 20;

/// One contact episode: from the first sample above [`CONTACT_ON_N`] to the last before the
/// force falls below [`CONTACT_OFF_N`] (or the end of the run).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactEpisode {
    /// Its start: the end of its first step in contact, s.
    pub start_s: f64,
    /// Its duration, s (`steps · dt`).
    pub duration_s: f64,
    /// Its samples in contact (physics steps).
    pub steps: u64,
    /// Its largest force, N.
    pub peak_force_n: f64,
    /// Consecutive samples at or above half that peak, around it.
    pub peak_width_steps: u64,
    /// Whether the step resolves its peak: `peak_width_steps ≥` [`MIN_PEAK_WIDTH_STEPS`].
    pub resolved: bool,
    /// Whether the run ended with it still in contact.
    pub ongoing: bool,
}

/// An episode by sample index: `[start, end)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Span {
    pub start: usize,
    pub end: usize,
}

/// The contact episodes of `f` (hysteresis between [`CONTACT_ON_N`] and [`CONTACT_OFF_N`]).
pub(crate) fn spans(f: &[f64]) -> Vec<Span> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, &x) in f.iter().enumerate() {
        match start {
            None if x > CONTACT_ON_N => start = Some(i),
            Some(s) if x < CONTACT_OFF_N => {
                out.push(Span { start: s, end: i });
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push(Span {
            start: s,
            end: f.len(),
        });
    }
    out
}

/// Consecutive samples of `f` at or above half of `f[i]`, around `i` (0 when `f[i]` is not a
/// positive force).
pub(crate) fn peak_width(f: &[f64], i: usize) -> u64 {
    if f[i].is_nan() || f[i] <= 0.0 {
        return 0;
    }
    let half = 0.5 * f[i];
    let before = f[..i].iter().rev().take_while(|&&x| x >= half).count();
    let after = f[i + 1..].iter().take_while(|&&x| x >= half).count();
    (before + 1 + after) as u64
}

/// The index of the largest sample of `f[span]` (the first of equals).
pub(crate) fn peak_index(f: &[f64], span: Span) -> usize {
    let mut best = span.start;
    for i in span.start..span.end {
        if f[i] > f[best] {
            best = i;
        }
    }
    best
}

/// The episode of `span` in trace `f` sampled every `dt_s`.
pub(crate) fn episode(f: &[f64], dt_s: f64, span: Span) -> ContactEpisode {
    let p = peak_index(f, span);
    let steps = (span.end - span.start) as u64;
    let width = peak_width(f, p);
    ContactEpisode {
        start_s: (span.start + 1) as f64 * dt_s,
        duration_s: steps as f64 * dt_s,
        steps,
        peak_force_n: f[p],
        peak_width_steps: width,
        resolved: width >= MIN_PEAK_WIDTH_STEPS,
        ongoing: span.end == f.len(),
    }
}
