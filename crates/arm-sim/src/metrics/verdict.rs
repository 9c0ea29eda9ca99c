//! The verdict on one contact: did it settle, keep oscillating (a limit cycle, or chatter:
//! repeated contact loss), grow, diverge — or was it never touched, or left for good. The
//! thresholds and where each comes from are in `docs/verdicts.md`.

use super::episodes::Span;
use serde::{Deserialize, Serialize};

/// One contact's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The force never exceeded the contact threshold. Stable: nothing happened there.
    NeverTouched,
    /// Touched, then left for good: out of contact over the whole final window. Stable: the
    /// contact ended, nothing oscillates or grows there.
    Left,
    /// In contact to the end, its residual oscillation about the final force below the floor
    /// ([`residual_floor_n`]) for at least the final window, with no contact loss there.
    Settled,
    /// Not settled, but the oscillation shrank by more than [`DECAY_RATIO`] across the final
    /// window: still settling when the run ended (not counted stable; a longer run would tell).
    Settling,
    /// A sustained oscillation in contact, above the floor and neither growing nor decaying.
    LimitCycle,
    /// A sustained oscillation that keeps losing contact: at least [`CHATTER_LOSSES`] contact
    /// losses in the final window.
    Chatter,
    /// The oscillation grows: its envelope over the last fifth of the run (the median of its
    /// blocks' amplitudes) is more than [`GROWTH_RATIO`] times that of the fifth before, plus
    /// the floor. Judged only when the first contact came before that fifth before: a contact
    /// that begins within the last two fifths has no earlier envelope to grow from.
    Growing,
    /// A non-finite force, one beyond [`max_force_n`], or a run that diverged.
    Diverged,
}

impl Verdict {
    /// Whether this verdict counts as stable: settled, left for good, or never touched.
    pub fn is_stable(self) -> bool {
        matches!(
            self,
            Verdict::Settled | Verdict::Left | Verdict::NeverTouched
        )
    }

    /// Whether it is a sustained oscillation (a limit cycle or chatter).
    pub fn is_sustained_oscillation(self) -> bool {
        matches!(self, Verdict::LimitCycle | Verdict::Chatter)
    }

    /// Its name in the JSON and the CSV (`snake_case`).
    pub fn key(self) -> &'static str {
        match self {
            Verdict::NeverTouched => "never_touched",
            Verdict::Left => "left",
            Verdict::Settled => "settled",
            Verdict::Settling => "settling",
            Verdict::LimitCycle => "limit_cycle",
            Verdict::Chatter => "chatter",
            Verdict::Growing => "growing",
            Verdict::Diverged => "diverged",
        }
    }

    /// Words for reports.
    pub fn label(self) -> &'static str {
        match self {
            Verdict::NeverTouched => "never touched",
            Verdict::Left => "left",
            Verdict::Settled => "settled",
            Verdict::Settling => "still settling",
            Verdict::LimitCycle => "limit cycle",
            Verdict::Chatter => "chatter",
            Verdict::Growing => "growing",
            Verdict::Diverged => "diverged",
        }
    }
}

/// The floor's part relative to the final force: the thesis's measure of force-control
/// performance is the force tracked within 10 % error (section 6.7).
pub const RESIDUAL_FRACTION: f64 = 0.10;
/// One count of the `williamson1995` torque sensor, N·m: 20 counts per N·m (Fig 5-15).
pub const TORQUE_COUNT_NM: f64 = 1.0 / 20.0;
/// The arm's reach from the shoulder axes to the hand's tip, m: upper arm 0.30, forearm 0.28,
/// hand 0.12 (`models/cog_arm.urdf`).
pub const REACH_M: f64 = 0.70;
/// The floor's absolute part, N: one torque-sensor count at the shoulder as a force at the
/// hand's tip, the smallest contact force any joint's sensor can tell from none (the sensor's
/// noise, 5 mV rms, is a quarter count).
pub const SENSOR_FLOOR_N: f64 = TORQUE_COUNT_NM / REACH_M;
/// The arm's momentum at the runner's divergence bound, N·s: its 0.53 kg moving at
/// 100 rad/s over the 0.70 m reach ([`REACH_M`]).
pub const ARM_MOMENTUM_BOUND_NS: f64 = 0.53 * 100.0 * REACH_M;

/// The largest force that is still physics at step `dt_s`, N: [`ARM_MOMENTUM_BOUND_NS`]
/// stopped within one step (3.7·10⁴ N at 1 ms, 1.5·10⁶ N at 25 µs). A force beyond it means
/// the numbers ran away, not the arm.
pub fn max_force_n(dt_s: f64) -> f64 {
    ARM_MOMENTUM_BOUND_NS / dt_s
}
/// Growth: the last fifth's envelope over the fifth before's, beyond which it grows.
pub const GROWTH_RATIO: f64 = 1.5;
/// Decay: the first quarter of the final window's amplitude over its last quarter's, beyond
/// which a contact that has not settled is still settling.
pub const DECAY_RATIO: f64 = 1.5;
/// Contact losses in the final window from which a contact chatters.
pub const CHATTER_LOSSES: u32 = 2;
/// Samples per period an oscillation needs for the step to resolve it: a sampled sinusoid's
/// peak is within 5 % in the worst phase from `cos(π/N) ≥ 0.95`, `N ≥ 9.9`.
pub const MIN_OSCILLATION_PERIOD_STEPS: f64 = 10.0;
/// The final window: this fraction of the run …
pub const FINAL_WINDOW_FRACTION: f64 = 0.05;
/// … and at least this long, s.
pub const FINAL_WINDOW_MIN_S: f64 = 0.05;

/// The residual oscillation a settled contact with final force `final_force_n` may keep, N:
/// `max(RESIDUAL_FRACTION·|F|, SENSOR_FLOOR_N)`.
pub fn residual_floor_n(final_force_n: f64) -> f64 {
    (RESIDUAL_FRACTION * final_force_n.abs()).max(SENSOR_FLOOR_N)
}

/// What the verdict found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Assessment {
    pub verdict: Verdict,
    pub floor_n: f64,
    pub amplitude_n: f64,
    pub frequency_hz: f64,
    /// First sample of the settled stretch, for a settled contact.
    pub settled_from: Option<usize>,
    pub late_losses: u32,
}

/// √2 × the RMS deviation of `s` from `centre` (a sinusoid's amplitude; a lone spike barely
/// moves it); `centre` `None` is the mean of `s`. 0 for an empty slice.
fn amplitude(s: &[f64], centre: Option<f64>) -> f64 {
    if s.is_empty() {
        return 0.0;
    }
    let c = centre.unwrap_or_else(|| s.iter().sum::<f64>() / s.len() as f64);
    (2.0 * s.iter().map(|x| (x - c) * (x - c)).sum::<f64>() / s.len() as f64).sqrt()
}

/// The envelope of `s`: the median over its blocks of `block` samples of each block's
/// [`amplitude`] about its own mean (a lone spike, or a command's step, moves one block, not the
/// median; a growing cycle moves them all).
fn envelope(s: &[f64], block: usize) -> f64 {
    let mut a: Vec<f64> = s.chunks(block.max(1)).map(|b| amplitude(b, None)).collect();
    if a.is_empty() {
        return 0.0;
    }
    a.sort_by(f64::total_cmp);
    a[a.len() / 2]
}

/// The band whose crossings give the oscillation's frequency, as a fraction `h/RMS` of its RMS
/// deviation: a crossing counts when the trace goes from below `mean − h` to above `mean + h`
/// or back, so jitter narrower than the band cannot add crossings. A plain mean-crossing count
/// of the hand's ring on aluminium (a 1.2 kHz tone with a few hundredths of a newton of
/// step-to-step jitter on it) read 1833 Hz (`docs/verdicts.md`, "The hand's ring on aluminium").
pub const CROSSING_BAND_FRACTION: f64 = 0.25;

/// The frequency of `s`'s oscillation about its mean, Hz: its crossings of the band of
/// ± [`CROSSING_BAND_FRACTION`] × its RMS deviation about the mean, two a period. A trace that
/// never crosses the band (one-sided spikes on a steady force, whose mean they pull up by less
/// than the band) is counted by its plain mean crossings: a spike rate, not a tone.
fn frequency(s: &[f64], dt_s: f64) -> f64 {
    if s.len() < 2 {
        return 0.0;
    }
    let n = s.len() as f64;
    let mean = s.iter().sum::<f64>() / n;
    let rms = (s.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n).sqrt();
    let band = CROSSING_BAND_FRACTION * rms;
    // The side of the band the trace was last on: -1 below, +1 above, 0 not yet out of it.
    let mut side = 0i8;
    let mut crossings = 0usize;
    for &x in s {
        let now = if x > mean + band {
            1
        } else if x < mean - band {
            -1
        } else {
            continue;
        };
        if side != 0 && now != side {
            crossings += 1;
        }
        side = now;
    }
    if crossings == 0 {
        crossings = s
            .windows(2)
            .filter(|w| (w[0] - mean) * (w[1] - mean) < 0.0)
            .count();
    }
    crossings as f64 / 2.0 / (n * dt_s)
}

/// The verdict on trace `f` sampled every `dt_s` with episodes `spans` and final force
/// `final_force_n` (see [`Verdict`] and `docs/verdicts.md`).
pub(crate) fn assess(f: &[f64], dt_s: f64, spans: &[Span], final_force_n: f64) -> Assessment {
    let n = f.len();
    let floor_n = residual_floor_n(final_force_n);
    // The final window: four blocks of `block` samples.
    let block = ((n as f64 * FINAL_WINDOW_FRACTION / 4.0).ceil() as usize)
        .max((FINAL_WINDOW_MIN_S / 4.0 / dt_s).ceil() as usize)
        .min(n / 8)
        .max(1);
    let window = (4 * block).min(n);
    let w0 = n - window;
    let tail = &f[w0..];
    let amplitude_n = amplitude(tail, None);
    let frequency_hz = if amplitude_n > 1e-9 {
        frequency(tail, dt_s)
    } else {
        0.0
    };
    let late_losses = spans.iter().filter(|s| s.end >= w0 && s.end < n).count() as u32;
    let mut out = Assessment {
        verdict: Verdict::Diverged,
        floor_n,
        amplitude_n,
        frequency_hz,
        settled_from: None,
        late_losses,
    };
    let bound = max_force_n(dt_s);
    if f.iter().any(|x| !x.is_finite() || x.abs() > bound) {
        return out;
    }
    let (Some(first), Some(last)) = (spans.first(), spans.last()) else {
        out.verdict = Verdict::NeverTouched;
        return out;
    };
    if last.end <= w0 {
        out.verdict = Verdict::Left;
        return out;
    }
    if late_losses >= CHATTER_LOSSES {
        out.verdict = Verdict::Chatter;
        return out;
    }
    let fifth = n / 5;
    let before_from = n.saturating_sub(2 * fifth);
    let a_last = envelope(&f[n - fifth..], block);
    let a_before = envelope(&f[before_from..n - fifth], block);
    // A contact that starts inside the fifth before (or later) compares its impact with the
    // free flight before it: every new contact would read as growth.
    if first.start <= before_from && a_last > GROWTH_RATIO * a_before + floor_n {
        out.verdict = Verdict::Growing;
        return out;
    }
    // Settled: blocks back from the end, each within the floor of the final force and without
    // a contact loss, covering at least the final window.
    let loss_in = |a: usize, b: usize| spans.iter().any(|s| s.end >= a && s.end < b && s.end < n);
    let mut k = n;
    while k >= first.start + block {
        let a = k - block;
        if amplitude(&f[a..k], Some(final_force_n)) > floor_n || loss_in(a, k) {
            break;
        }
        k = a;
    }
    if n - k >= window && window > 0 {
        out.verdict = Verdict::Settled;
        out.settled_from = Some(k);
        return out;
    }
    let a_first = amplitude(&tail[..block.min(tail.len())], None);
    let a_end = amplitude(&tail[tail.len().saturating_sub(block)..], None);
    out.verdict = if a_end * DECAY_RATIO < a_first {
        Verdict::Settling
    } else {
        Verdict::LimitCycle
    };
    out
}
