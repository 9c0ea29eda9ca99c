//! Running many sine tests in parallel (rayon, one test per task) with a progress bar, and the
//! frequency grids of the sweeps.

use super::sine::{run_sine, SineResult, SineTest};
use super::world::RigError;
use crate::model::ArmModel;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use sea_joint::ActuatorParams;

/// One test with the actuator it runs on (sweeps vary the actuator: backlash, K_ff).
#[derive(Debug, Clone)]
pub struct Job {
    /// The actuator.
    pub actuator: ActuatorParams,
    /// The test.
    pub test: SineTest,
}

/// `n` frequencies evenly spaced in log from `w_min` to `w_max`, rad/s.
pub fn log_spaced(w_min: f64, w_max: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![w_min],
        _ => (0..n)
            .map(|i| w_min * (w_max / w_min).powf(i as f64 / (n - 1) as f64))
            .collect(),
    }
}

/// A progress bar for `len` tests labelled `what`, drawn on stderr only when it is a terminal.
pub fn progress_bar(len: usize, what: &str, visible: bool) -> ProgressBar {
    if !visible {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) =
        ProgressStyle::with_template("{prefix:>20} [{bar:30}] {pos}/{len} tests, {eta} left")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_prefix(what.to_string());
    bar
}

/// Runs every job on all cores; results in the order of `jobs`. The first error (in job order)
/// is returned if any fails.
pub fn run_jobs(
    model: &ArmModel,
    jobs: &[Job],
    bar: &ProgressBar,
) -> Result<Vec<SineResult>, RigError> {
    let results: Vec<Result<SineResult, RigError>> = jobs
        .par_iter()
        .map(|job| {
            let r = run_sine(model, &job.actuator, &job.test);
            bar.inc(1);
            r
        })
        .collect();
    results.into_iter().collect()
}
