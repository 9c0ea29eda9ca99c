//! Contact metrics from a force time series: peak, impulse, episodes and their resolution
//! ([`super::episodes`]), and the verdict ([`super::verdict`]).

use super::episodes::{
    episode, peak_width, spans, ContactEpisode, EPISODES_LISTED, MIN_PEAK_WIDTH_STEPS,
};
use super::verdict::{assess, Verdict, MIN_OSCILLATION_PERIOD_STEPS};
use serde::{Deserialize, Serialize};

/// A surface's contact force over a run, one sample per physics step: sample `i` is the force
/// at the end of step `i`, time `(i + 1)·dt`.
#[derive(Debug, Clone, Default)]
pub struct ContactTrace {
    dt: f64,
    force: Vec<f64>,
}

/// What one surface's contact did.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactMetrics {
    /// Largest normal force, N (see `peak_resolved`).
    pub peak_force_n: f64,
    /// Time of that peak, s.
    pub peak_time_s: f64,
    /// Consecutive samples at or above half the peak, around it.
    pub peak_width_steps: u64,
    /// Whether the step resolves the peak: `peak_width_steps ≥`
    /// [`super::MIN_PEAK_WIDTH_STEPS`]; when not, the peak is not a physical force (the table
    /// prints it as unresolved).
    pub peak_resolved: bool,
    /// ∫ force dt, N·s.
    pub impulse_ns: f64,
    /// First contact, s; `None` if never touched.
    pub first_contact_s: Option<f64>,
    /// The first impact's (first episode's) duration in physics steps.
    pub first_impact_steps: Option<u64>,
    /// Its duration, s.
    pub first_impact_s: Option<f64>,
    /// Contact episodes.
    pub episode_count: u32,
    /// Contact episodes after the first.
    pub bounces: u32,
    /// Episodes whose peak the step does not resolve.
    pub unresolved_episodes: u32,
    /// The shortest episode's duration in physics steps.
    pub shortest_episode_steps: Option<u64>,
    /// The first [`super::EPISODES_LISTED`] episodes.
    pub episodes: Vec<ContactEpisode>,
    /// Final force (mean of the last 10 % of the run), N.
    pub final_force_n: f64,
    /// The residual oscillation a settled contact may keep, N ([`super::residual_floor_n`]).
    pub residual_floor_n: f64,
    /// Time from first contact to the start of the settled stretch, s (settled contacts only).
    pub settling_time_s: Option<f64>,
    /// The oscillation over the final window: √2 × its RMS deviation from its mean, N.
    pub oscillation_amplitude_n: f64,
    /// Its frequency from crossings of a band about its mean, Hz (0 when none; see
    /// `docs/verdicts.md`).
    pub oscillation_frequency_hz: f64,
    /// Whether the step resolves that oscillation: its period is at least
    /// [`super::MIN_OSCILLATION_PERIOD_STEPS`] steps (true when there is none). An unresolved
    /// one is the step's, not the contact's: rerun at a shorter step to judge it.
    pub oscillation_resolved: bool,
    /// Contact losses in the final window.
    pub late_contact_losses: u32,
    /// When the contact ended for good, s (verdict `left` only).
    pub left_at_s: Option<f64>,
    /// See [`Verdict`].
    pub verdict: Verdict,
    /// [`Verdict::is_stable`].
    pub stable: bool,
}

impl ContactTrace {
    /// An empty trace for a run with step `dt_s` and about `steps` samples.
    pub fn new(dt_s: f64, steps: usize) -> Self {
        Self {
            dt: dt_s,
            force: Vec::with_capacity(steps),
        }
    }

    /// A trace of `samples` taken every `dt_s`.
    pub fn from_samples(dt_s: f64, samples: Vec<f64>) -> Self {
        Self {
            dt: dt_s,
            force: samples,
        }
    }

    /// Records the force of the next step, N.
    pub fn push(&mut self, force_n: f64) {
        self.force.push(force_n);
    }

    /// The samples recorded, N.
    pub fn samples(&self) -> &[f64] {
        &self.force
    }

    /// Computes the metrics of the module doc.
    pub fn metrics(&self) -> ContactMetrics {
        let f = &self.force;
        let n = f.len();
        let dt = self.dt;
        let (mut peak, mut peak_i) = (0.0_f64, 0usize);
        for (i, &x) in f.iter().enumerate() {
            if x > peak {
                peak = x;
                peak_i = i;
            }
        }
        let impulse = f.iter().sum::<f64>() * dt;
        let spans = spans(f);
        let episodes: Vec<ContactEpisode> = spans.iter().map(|&s| episode(f, dt, s)).collect();
        let tail = (n / 10).max(1);
        let final_force = if n > 0 {
            f[n - tail..].iter().sum::<f64>() / tail as f64
        } else {
            0.0
        };
        let a = assess(f, dt, &spans, final_force);
        let peak_width = if n > 0 { peak_width(f, peak_i) } else { 0 };
        let first = spans.first();
        ContactMetrics {
            peak_force_n: peak,
            peak_time_s: (peak_i + 1) as f64 * dt,
            peak_width_steps: peak_width,
            peak_resolved: peak_width >= MIN_PEAK_WIDTH_STEPS,
            impulse_ns: impulse,
            first_contact_s: first.map(|s| (s.start + 1) as f64 * dt),
            first_impact_steps: episodes.first().map(|e| e.steps),
            first_impact_s: episodes.first().map(|e| e.duration_s),
            episode_count: episodes.len() as u32,
            bounces: (episodes.len() as u32).saturating_sub(1),
            unresolved_episodes: episodes.iter().filter(|e| !e.resolved).count() as u32,
            shortest_episode_steps: episodes.iter().map(|e| e.steps).min(),
            final_force_n: final_force,
            residual_floor_n: a.floor_n,
            settling_time_s: match (a.settled_from, first) {
                (Some(s), Some(st)) => Some(s.saturating_sub(st.start) as f64 * dt),
                _ => None,
            },
            oscillation_amplitude_n: a.amplitude_n,
            oscillation_frequency_hz: a.frequency_hz,
            oscillation_resolved: a.frequency_hz * dt * MIN_OSCILLATION_PERIOD_STEPS <= 1.0,
            late_contact_losses: a.late_losses,
            left_at_s: (a.verdict == Verdict::Left)
                .then(|| spans.last().map(|s| s.end as f64 * dt))
                .flatten(),
            verdict: a.verdict,
            stable: a.verdict.is_stable(),
            episodes: episodes.into_iter().take(EPISODES_LISTED).collect(),
        }
    }
}

impl ContactMetrics {
    /// Marks the contact of a run that diverged: touched contacts get [`Verdict::Diverged`]
    /// (the run says nothing about their stability but that it is absent); one never touched
    /// keeps its verdict.
    pub fn mark_diverged(&mut self) {
        if self.verdict != Verdict::NeverTouched {
            self.verdict = Verdict::Diverged;
            self.stable = false;
        }
    }
}
