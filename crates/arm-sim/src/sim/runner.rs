//! The runner: a core that steps a scenario's world one frame at a time ([`Runner`]: timeline →
//! commands, gravity compensation, the step, divergence), and [`run`], which watches it with the
//! observers — metrics ([`Measurements`]), time series ([`SeriesRecorder`]), the MCAP log
//! ([`LogRecorder`]) — and checks the scenario's limits on the result.

use super::frame::{Frame, Observer};
use super::mcap_log::LogRecorder;
use super::measure::Measurements;
use super::result::RunResult;
use super::series::SeriesRecorder;
use super::world::{ArmWorld, PhaseTimes, Variant};
use super::SimError;
use crate::log::{RunLog, RunStatus};
use crate::scenario::{Action, JointTimeline, LoadedScenario, TimelineEvent};
use sea_joint::Command;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// How to run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunOptions {
    /// Which actuators.
    pub variant: Variant,
    /// Where to write the MCAP log, if anywhere.
    pub log: Option<PathBuf>,
    /// Period of the logged frame transforms, s (the other channels are logged every step):
    /// `/tf` at 100 Hz whatever the step.
    pub tf_period_s: f64,
    /// Physics step to use instead of the scenario's, s (the stiff baselines need a far shorter
    /// one than the SEA arm: see `docs/arm.md`).
    pub dt_s: Option<f64>,
    /// Time the parts of every physics step ([`crate::sim::PhaseTimes`], in
    /// [`RunResult::phase_times`]); for benchmarks.
    pub time_phases: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            variant: Variant::Sea,
            log: None,
            tf_period_s: 0.01,
            dt_s: None,
            time_phases: false,
        }
    }
}

/// Joint velocity beyond which a run is taken to have diverged, rad/s: about twelve times the
/// URDF's velocity limits (8.25 rad/s), far beyond anything the motors can drive.
const RUNAWAY_RAD_S: f64 = 100.0;

/// A scenario's world and timeline, stepped one [`Frame`] at a time.
///
/// ```no_run
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// use arm_sim::sim::{Runner, Variant};
/// let scenario = arm_sim::scenario::load_scenario("scenarios/strike_aluminium.toml".as_ref())?;
/// let mut runner = Runner::new(&scenario, Variant::Sea, None)?;
/// let mut peak = 0.0f64;
/// while let Some(frame) = runner.advance()? {
///     peak = frame.forces_n.iter().copied().fold(peak, f64::max);
/// }
/// println!("peak contact force {peak:.1} N");
/// # Ok(()) }
/// ```
pub struct Runner {
    world: ArmWorld,
    /// The step asked for, s, and the one rapier takes, s (the same with rapier's `f64` build).
    dt_requested_s: f64,
    dt_s: f64,
    steps: u64,
    step: u64,
    schedules: Vec<JointTimeline>,
    commands: Vec<Option<Command>>,
    gravity_ff: Vec<f64>,
    forces: Vec<f64>,
    diverged_at_s: Option<f64>,
    /// When a stop was asked for ([`crate::interrupt`]), s: the run ended there.
    interrupted_at_s: Option<f64>,
}

impl std::fmt::Debug for Runner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Runner")
            .field("dt_s", &self.dt_s)
            .field("step", &self.step)
            .field("steps", &self.steps)
            .field("diverged_at_s", &self.diverged_at_s)
            .finish_non_exhaustive()
    }
}

impl Runner {
    /// Builds `scenario`'s world for `variant`, stepping at `dt_s` (s) or the scenario's step.
    pub fn new(
        scenario: &LoadedScenario,
        variant: Variant,
        dt_s: Option<f64>,
    ) -> Result<Self, SimError> {
        let s = &scenario.scenario;
        let dt_requested_s = dt_s.unwrap_or(s.world.dt_s);
        let world = ArmWorld::build(scenario, variant, dt_requested_s)?;
        let steps = (s.world.duration_s / dt_requested_s).round() as u64;
        // Every joint holds its initial pose until the timeline says otherwise.
        let mut timeline: Vec<TimelineEvent> = vec![TimelineEvent {
            at_s: 0.0,
            joint: "*".into(),
            action: Action::Hold,
        }];
        timeline.extend(s.timeline.iter().cloned());
        let schedules = world
            .joints
            .iter()
            .map(|j| JointTimeline::for_joint(&timeline, &j.name))
            .collect();
        let joints = world.joints.len();
        let surfaces = world.surfaces.len();
        Ok(Self {
            dt_s: world.physics.integration_parameters.dt,
            world,
            dt_requested_s,
            steps,
            step: 0,
            schedules,
            commands: vec![None; joints],
            gravity_ff: Vec::with_capacity(joints),
            forces: Vec::with_capacity(surfaces),
            diverged_at_s: None,
            interrupted_at_s: None,
        })
    }

    /// The world.
    pub fn world(&self) -> &ArmWorld {
        &self.world
    }

    /// The step rapier takes, s (the requested one: rapier's `f64` build keeps it exactly).
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// The steps the scenario's duration takes.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// When the run diverged, s, if it did.
    pub fn diverged_at_s(&self) -> Option<f64> {
        self.diverged_at_s
    }

    /// When the run was stopped by SIGINT/SIGTERM ([`crate::interrupt`]), s, if it was.
    pub fn interrupted_at_s(&self) -> Option<f64> {
        self.interrupted_at_s
    }

    /// Takes the next step and shows it, or `None` once the scenario's duration is reached, the
    /// run has diverged, or a stop was asked for ([`crate::interrupt`]).
    pub fn advance(&mut self) -> Result<Option<Frame<'_>>, SimError> {
        if self.step >= self.steps || self.diverged_at_s.is_some() {
            return Ok(None);
        }
        if self.interrupted_at_s.is_some() || crate::interrupt::requested() {
            self.interrupted_at_s = Some(self.step as f64 * self.dt_s);
            return Ok(None);
        }
        let world = &mut self.world;
        let t = self.step as f64 * self.dt_s;
        world.gravity_feedforward(&mut self.gravity_ff)?;
        for (k, j) in world.joints.iter().enumerate() {
            let Some(att) = world.drive.attachment_mut(j.id) else {
                continue;
            };
            let angle = att.rapier_angle_rad();
            if let Some(mut cmd) = self.schedules[k].command(t, angle) {
                if let Command::Position { feedforward_nm, .. } = &mut cmd {
                    *feedforward_nm = self.gravity_ff[k];
                }
                if self.commands[k] != Some(cmd) {
                    att.joint_mut()
                        .set_command(cmd)
                        .map_err(|source| SimError::Command {
                            joint: j.name.clone(),
                            source,
                        })?;
                    self.commands[k] = Some(cmd);
                }
            }
        }
        world.step()?;
        self.step += 1;
        let t_end = self.step as f64 * self.dt_s;
        world.surface_forces(&mut self.forces);
        let runaway = world.joints.iter().any(|j| {
            world.drive.attachment(j.id).is_some_and(|att| {
                let v = att.rapier_velocity_rad_s();
                !(v.is_finite() && v.abs() < RUNAWAY_RAD_S && att.rapier_angle_rad().is_finite())
            })
        });
        if runaway {
            self.diverged_at_s = Some(t_end);
        }
        Ok(Some(Frame {
            step: self.step,
            time_s: t_end,
            world: &self.world,
            forces_n: &self.forces,
            commands: &self.commands,
            diverged: runaway,
        }))
    }

    /// Steps to the end, showing every frame to each of `observers` in turn; returns the wall
    /// time of the stepping, s.
    pub fn run_with(&mut self, observers: &mut [&mut dyn Observer]) -> Result<f64, SimError> {
        let started = std::time::Instant::now();
        while let Some(frame) = self.advance()? {
            for o in observers.iter_mut() {
                o.observe(&frame)?;
            }
        }
        Ok(started.elapsed().as_secs_f64())
    }
}

/// Runs `scenario` with `opts`.
pub fn run(scenario: &LoadedScenario, opts: &RunOptions) -> Result<RunResult, SimError> {
    let mut runner = Runner::new(scenario, opts.variant, opts.dt_s)?;
    if opts.time_phases {
        runner.world.phase_times = Some(PhaseTimes::default());
    }
    let s = &scenario.scenario;
    let (dt, steps) = (runner.dt_s(), runner.steps());
    let mut log = match &opts.log {
        Some(path) => {
            let meta = BTreeMap::from([
                ("scenario".to_string(), s.name.clone()),
                ("variant".to_string(), opts.variant.label().to_string()),
                ("dt_s".to_string(), runner.dt_requested_s.to_string()),
                ("file".to_string(), scenario.path.display().to_string()),
            ]);
            let log = RunLog::create(path, runner.dt_requested_s, meta)?;
            Some(LogRecorder::new(
                log,
                opts.tf_period_s,
                dt,
                runner.world().joints.len(),
            ))
        }
        None => None,
    };
    let mut measurements = Measurements::new(runner.world(), dt, steps);
    let mut series = SeriesRecorder::new(runner.world(), steps);
    let stepped = {
        let mut observers: Vec<&mut dyn Observer> = vec![&mut measurements, &mut series];
        if let Some(l) = log.as_mut() {
            observers.push(l);
        }
        runner.run_with(&mut observers)
    };
    let wall = match stepped {
        Ok(wall) => wall,
        Err(e) => {
            if let Some(l) = log {
                // The error is what the caller needs; a log that cannot be closed is secondary.
                let _ = l.into_log().close(RunStatus::Aborted(e.to_string()));
            }
            return Err(e);
        }
    };
    let diverged_at = runner.diverged_at_s();
    let world = runner.world();
    let (contacts, joints) = measurements.results(world, diverged_at.is_some());
    let stable = diverged_at.is_none() && contacts.iter().all(|c| c.metrics.stable);
    let mut result = RunResult {
        scenario: s.name.clone(),
        variant: opts.variant,
        simulated_s: runner.step as f64 * dt,
        steps: runner.step,
        diverged_at_s: diverged_at,
        stable,
        contacts,
        joints,
        breaches: Vec::new(),
        prediction_unconverged: world.drive.prediction_unconverged(),
        interrupted_at_s: runner.interrupted_at_s(),
        wall_time_s: wall,
        log: None,
        series: series.finish(&measurements),
        phase_times: world.phase_times,
    };
    result.breaches = s.limits.check(&result);
    if let Some(l) = log {
        let status = match (runner.interrupted_at_s(), diverged_at) {
            (Some(t), _) => RunStatus::Interrupted(format!("stopped by a signal at {t:.4} s")),
            (None, Some(t)) => RunStatus::Aborted(format!("diverged at {t:.4} s")),
            (None, None) => RunStatus::Complete,
        };
        result.log = Some(l.into_log().close(status)?);
    }
    Ok(result)
}
