//! What a run found: the summary ([`RunResult`], serialised as the run's JSON) and the time
//! series for plots ([`RunSeries`]).

use super::world::Variant;
use crate::metrics::{ContactMetrics, JointMetrics};
use crate::safety::injury::InjuryMetrics;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// One surface's result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SurfaceResult {
    /// Surface name.
    pub name: String,
    /// Material name.
    pub material: String,
    /// Its contact metrics.
    #[serde(flatten)]
    pub metrics: ContactMetrics,
    /// Speed at which the arm first pressed into it, m/s: the compliant contact's penetration
    /// rate at the first step with a force (`None` for rigid surfaces, or if never touched).
    pub impact_speed_m_s: Option<f64>,
    /// Injury measures, when the surface is an ISO/TS 15066 body region.
    pub injury: Option<InjuryMetrics>,
}

/// Time series of a run, for plots.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunSeries {
    /// Times, s.
    pub time_s: Vec<f64>,
    /// Joint names, in the order of the per-joint series.
    pub joints: Vec<String>,
    /// Torque on each joint's link, N·m.
    pub joint_torque_nm: Vec<Vec<f64>>,
    /// Spring twist of each joint, rad.
    pub spring_twist_rad: Vec<Vec<f64>>,
    /// Surface names, in the order of the contact series.
    pub surfaces: Vec<String>,
    /// Normal force on each surface, N.
    pub contact_force_n: Vec<Vec<f64>>,
}

/// What a run found.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    /// Scenario name.
    pub scenario: String,
    /// Which actuators.
    pub variant: Variant,
    /// Simulated time reached, s.
    pub simulated_s: f64,
    /// Physics steps taken.
    pub steps: u64,
    /// Time the run diverged (a non-finite or runaway joint state), s.
    pub diverged_at_s: Option<f64>,
    /// Every contact stable and no divergence.
    pub stable: bool,
    /// Per surface.
    pub contacts: Vec<SurfaceResult>,
    /// Per joint.
    pub joints: Vec<JointMetrics>,
    /// The scenario's limits that were breached, in words.
    pub breaches: Vec<String>,
    /// Steps whose SEA velocity prediction ended its Newton iteration unconverged
    /// (`SeaDrive::prediction_unconverged`): a health check of the coupling, expected to be 0.
    pub prediction_unconverged: u64,
    /// When the run was stopped by SIGINT/SIGTERM, s (the results cover the run up to there);
    /// absent from the JSON of a run that was not.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interrupted_at_s: Option<f64>,
    /// Wall-clock time of the stepping, s.
    pub wall_time_s: f64,
    /// The log written, if any.
    pub log: Option<PathBuf>,
    /// Time series (not serialised).
    #[serde(skip)]
    pub series: RunSeries,
    /// Wall time of each part of the physics steps, when [`super::RunOptions::time_phases`]
    /// asked for it (not serialised).
    #[serde(skip)]
    pub phase_times: Option<super::PhaseTimes>,
}
