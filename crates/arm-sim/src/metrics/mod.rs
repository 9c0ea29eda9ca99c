//! What a run measured: contact stability, duration and resolution, and shock loads, from the
//! time series a run records. Every threshold and where it comes from: `docs/verdicts.md`.
//!
//! Definitions (also in `docs/arm.md`):
//! - **In contact**: the normal force exceeds [`CONTACT_ON_N`]; contact ends when it falls below
//!   [`CONTACT_OFF_N`] (hysteresis, so noise at the threshold is not a bounce).
//! - **Episodes** ([`ContactEpisode`]): each stretch in contact, its duration in steps and
//!   seconds; **bounces** are the episodes after the first.
//! - **Resolution**: a peak is resolved when at least [`MIN_PEAK_WIDTH_STEPS`] consecutive
//!   samples around it are at or above half of it — a half-sine pulse of at least 6 steps,
//!   whose sampled peak is then within 5 % of the true one.
//!   An oscillation is resolved when its period is at least [`MIN_OSCILLATION_PERIOD_STEPS`].
//! - **Final window**: the last [`FINAL_WINDOW_FRACTION`] of the run, at least
//!   [`FINAL_WINDOW_MIN_S`], in four blocks; **final force**: the mean of the last 10 %.
//! - **Verdict** ([`Verdict`]), in this order: `diverged` (a non-finite force or one beyond
//!   [`max_force_n`]; or the run diverged), `never touched`, `left` (out of contact over the
//!   whole final window), `chatter` (at least [`CHATTER_LOSSES`] contact losses in the final
//!   window), `growing` (the envelope of the last fifth of the run — the median of its blocks'
//!   √2·RMS — above [`GROWTH_RATIO`] × the fifth before's plus the floor), `settled` (blocks back from the end, each with √2·RMS deviation
//!   from the final force within the floor [`residual_floor_n`] and no contact loss, covering at
//!   least the final window), else `still settling` (the final window's first block's
//!   amplitude above [`DECAY_RATIO`] × its last's) or `limit cycle`.
//! - **Stable**: settled, left, or never touched ([`Verdict::is_stable`]).
//! - **Passivity observer** (per joint): the work the actuator has done on the world,
//!   accumulated (`EnergyLedger::load_work_j`), and its peak over the run.

mod contact;
mod episodes;
mod joint;
mod verdict;

pub use contact::{ContactMetrics, ContactTrace};
pub use episodes::{
    ContactEpisode, CONTACT_OFF_N, CONTACT_ON_N, EPISODES_LISTED, MIN_PEAK_WIDTH_STEPS,
};
pub use joint::{JointMetrics, JointTrace};
pub use verdict::{
    max_force_n, residual_floor_n, Verdict, ARM_MOMENTUM_BOUND_NS, CHATTER_LOSSES,
    CROSSING_BAND_FRACTION, DECAY_RATIO, FINAL_WINDOW_FRACTION, FINAL_WINDOW_MIN_S, GROWTH_RATIO,
    MIN_OSCILLATION_PERIOD_STEPS, REACH_M, RESIDUAL_FRACTION, SENSOR_FLOOR_N, TORQUE_COUNT_NM,
};
