//! The run loop: timeline → commands, step, measure, log; then metrics and limit checks.

use super::world::{ArmWorld, Variant};
use super::SimError;
use crate::log::{
    ContactState, Contacts, Event, FrameTransform, FrameTransforms, JointCommand, JointCommands,
    JointState, JointStates, Quaternion, RunLog, RunStatus, Time, Topic, Vector3,
};
use crate::metrics::{ContactMetrics, ContactTrace, JointMetrics, JointTrace};
use crate::safety::injury::{injury_metrics, InjuryMetrics};
use crate::scenario::{Action, JointTimeline, LoadedScenario, TimelineEvent};
use sea_joint::Command;
use serde::{Deserialize, Serialize};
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
    /// one than the SEA arm: see the README).
    pub dt_s: Option<f64>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            variant: Variant::Sea,
            log: None,
            tf_period_s: 0.01,
            dt_s: None,
        }
    }
}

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
    /// Wall-clock time of the stepping, s.
    pub wall_time_s: f64,
    /// The log written, if any.
    pub log: Option<PathBuf>,
    /// Time series (not serialised).
    #[serde(skip)]
    pub series: RunSeries,
}

/// Joint velocity beyond which a run is taken to have diverged, rad/s: about twelve times the
/// URDF's velocity limits (8.25 rad/s), far beyond anything the motors can drive.
const RUNAWAY_RAD_S: f64 = 100.0;

/// Runs `scenario` with `opts`.
pub fn run(scenario: &LoadedScenario, opts: &RunOptions) -> Result<RunResult, SimError> {
    let s = &scenario.scenario;
    let dt = opts.dt_s.unwrap_or(s.world.dt_s);
    let mut world = ArmWorld::build(scenario, opts.variant, dt)?;
    let steps = (s.world.duration_s / dt).round() as u64;
    let mut log = match &opts.log {
        Some(path) => {
            let meta = BTreeMap::from([
                ("scenario".to_string(), s.name.clone()),
                ("variant".to_string(), opts.variant.label().to_string()),
                ("dt_s".to_string(), dt.to_string()),
                ("file".to_string(), scenario.path.display().to_string()),
            ]);
            Some(RunLog::create(path, dt, meta)?)
        }
        None => None,
    };
    match run_loop(scenario, &mut world, opts, steps, log.as_mut()) {
        Ok(mut result) => {
            if let Some(l) = log {
                let status = match result.diverged_at_s {
                    Some(t) => RunStatus::Aborted(format!("diverged at {t:.4} s")),
                    None => RunStatus::Complete,
                };
                result.log = Some(l.finish(status)?);
            }
            Ok(result)
        }
        Err(e) => {
            if let Some(l) = log {
                // The error is what the caller needs; a log that cannot be closed is secondary.
                let _ = l.finish(RunStatus::Aborted(e.to_string()));
            }
            Err(e)
        }
    }
}

fn run_loop(
    scenario: &LoadedScenario,
    world: &mut ArmWorld,
    opts: &RunOptions,
    steps: u64,
    mut log: Option<&mut RunLog>,
) -> Result<RunResult, SimError> {
    let s = &scenario.scenario;
    let dt = f64::from(world.physics.integration_parameters.dt);
    let tf_every = ((opts.tf_period_s / dt).round() as u64).max(1);
    // Every joint holds its initial pose until the timeline says otherwise.
    let mut timeline: Vec<TimelineEvent> = vec![TimelineEvent {
        at_s: 0.0,
        joint: "*".into(),
        action: Action::Hold,
    }];
    timeline.extend(s.timeline.iter().cloned());
    let mut schedules: Vec<JointTimeline> = world
        .joints
        .iter()
        .map(|j| JointTimeline::for_joint(&timeline, &j.name))
        .collect();
    let mut commands: Vec<Option<Command>> = vec![None; world.joints.len()];
    let mut traces: Vec<ContactTrace> = world
        .surfaces
        .iter()
        .map(|_| ContactTrace::new(dt, steps as usize))
        .collect();
    let mut joint_traces = vec![JointTrace::default(); world.joints.len()];
    let mut series = RunSeries {
        time_s: Vec::with_capacity(steps as usize),
        joints: world.joints.iter().map(|j| j.name.clone()).collect(),
        joint_torque_nm: vec![Vec::with_capacity(steps as usize); world.joints.len()],
        spring_twist_rad: vec![Vec::with_capacity(steps as usize); world.joints.len()],
        surfaces: world.surfaces.iter().map(|x| x.name.clone()).collect(),
        contact_force_n: vec![Vec::new(); world.surfaces.len()],
    };
    let mut event_counts = vec![[0u32; 5]; world.joints.len()];
    let mut forces = Vec::with_capacity(world.surfaces.len());
    let mut impact_speed: Vec<Option<f64>> = vec![None; world.surfaces.len()];
    let mut diverged_at = None;
    let mut gravity_ff = Vec::with_capacity(world.joints.len());
    let started = std::time::Instant::now();
    let mut step = 0u64;
    while step < steps {
        let t = step as f64 * dt;
        world.gravity_feedforward(&mut gravity_ff)?;
        for (k, j) in world.joints.iter().enumerate() {
            let Some(att) = world.drive.attachment_mut(j.id) else {
                continue;
            };
            let angle = att.rapier_angle_rad();
            if let Some(mut cmd) = schedules[k].command(t, angle) {
                if let Command::Position { feedforward_nm, .. } = &mut cmd {
                    *feedforward_nm = gravity_ff[k];
                }
                if commands[k] != Some(cmd) {
                    att.joint_mut()
                        .set_command(cmd)
                        .map_err(|source| SimError::Command {
                            joint: j.name.clone(),
                            source,
                        })?;
                    commands[k] = Some(cmd);
                }
            }
        }
        world.step()?;
        step += 1;
        let t_end = step as f64 * dt;
        world.surface_forces(&mut forces);
        for (trace, f) in traces.iter_mut().zip(&forces) {
            trace.push(*f);
        }
        for (k, surf) in world.surfaces.iter().enumerate() {
            if impact_speed[k].is_none() && forces[k] > 0.0 {
                impact_speed[k] = world
                    .physics
                    .contacts
                    .samples()
                    .iter()
                    .filter(|c| c.surface == surf.collider)
                    .map(|c| c.penetration_rate_m_s)
                    .reduce(f64::max);
            }
        }
        series.time_s.push(t_end);
        let mut runaway = false;
        for (k, j) in world.joints.iter().enumerate() {
            let Some(att) = world.drive.attachment(j.id) else {
                continue;
            };
            let sea = att.joint();
            joint_traces[k].observe(sea);
            series.joint_torque_nm[k].push(att.torque_nm());
            series.spring_twist_rad[k].push(sea.spring_twist_rad());
            let v = att.rapier_velocity_rad_s();
            if !(v.is_finite() && v.abs() < RUNAWAY_RAD_S && att.rapier_angle_rad().is_finite()) {
                runaway = true;
            }
        }
        if let Some(log) = log.as_deref_mut() {
            write_step(
                log,
                world,
                step,
                t_end,
                &forces,
                &commands,
                &mut event_counts,
                tf_every,
            )?;
        }
        if runaway {
            diverged_at = Some(t_end);
            if let Some(log) = log.as_deref_mut() {
                let ev = Event {
                    time_s: t_end,
                    kind: "diverged".into(),
                    source: String::new(),
                    detail: "runaway joint velocity".into(),
                };
                log.write(Topic::Events, step, &ev)?;
            }
            break;
        }
    }
    let wall = started.elapsed().as_secs_f64();
    for (k, tr) in traces.iter().enumerate() {
        series.contact_force_n[k] = tr.samples().to_vec();
    }
    let contacts: Vec<SurfaceResult> = world
        .surfaces
        .iter()
        .zip(&traces)
        .zip(&impact_speed)
        .map(|((surf, tr), impact)| SurfaceResult {
            name: surf.name.clone(),
            material: surf.material.name.clone(),
            metrics: tr.metrics(),
            impact_speed_m_s: *impact,
            injury: surf
                .region
                .as_ref()
                .map(|r| injury_metrics(r, tr.samples(), dt, surf.mass_kg)),
        })
        .collect();
    let joints: Vec<JointMetrics> = world
        .joints
        .iter()
        .zip(&joint_traces)
        .filter_map(|(j, tr)| world.drive.joint(j.id).map(|sea| tr.metrics(&j.name, sea)))
        .collect();
    let mut contacts = contacts;
    if diverged_at.is_some() {
        // A diverged run says nothing about its contacts' stability but that it is absent.
        for c in &mut contacts {
            c.metrics.stable = false;
        }
    }
    let stable = diverged_at.is_none() && contacts.iter().all(|c| c.metrics.stable);
    let mut breaches = Vec::new();
    let l = &s.limits;
    if let Some(max) = l.max_contact_force_n {
        for c in contacts.iter().filter(|c| c.metrics.peak_force_n > max) {
            breaches.push(format!(
                "contact force on `{}` peaked at {:.1} N > {max} N",
                c.name, c.metrics.peak_force_n
            ));
        }
    }
    for j in joints.iter().filter(|j| j.yield_ratio > l.max_yield_ratio) {
        breaches.push(format!(
            "spring of `{}` twisted to {:.2}× its yield angle > {}",
            j.name, j.yield_ratio, l.max_yield_ratio
        ));
    }
    if let Some(max) = l.max_gearbox_rating_ratio {
        for j in joints.iter().filter(|j| j.gearbox_rating_ratio > max) {
            breaches.push(format!(
                "gearbox of `{}` reached {:.2}× its intermittent rating > {max}",
                j.name, j.gearbox_rating_ratio
            ));
        }
    }
    if l.require_stable && !stable {
        breaches.push(match diverged_at {
            Some(t) => format!("the run diverged at {t:.3} s"),
            None => "a contact was not stable".to_string(),
        });
    }
    Ok(RunResult {
        scenario: s.name.clone(),
        variant: opts.variant,
        simulated_s: step as f64 * dt,
        steps: step,
        diverged_at_s: diverged_at,
        stable,
        contacts,
        joints,
        breaches,
        prediction_unconverged: world.drive.prediction_unconverged(),
        wall_time_s: wall,
        log: None,
        series,
    })
}

#[allow(clippy::too_many_arguments)]
fn write_step(
    log: &mut RunLog,
    world: &ArmWorld,
    step: u64,
    t: f64,
    forces: &[f64],
    commands: &[Option<Command>],
    event_counts: &mut [[u32; 5]],
    tf_every: u64,
) -> Result<(), SimError> {
    let mut states = Vec::with_capacity(world.joints.len());
    let mut cmds = Vec::with_capacity(world.joints.len());
    for (k, j) in world.joints.iter().enumerate() {
        let Some(att) = world.drive.attachment(j.id) else {
            continue;
        };
        let sea = att.joint();
        states.push(JointState {
            name: j.name.clone(),
            position_rad: att.rapier_angle_rad(),
            velocity_rad_s: att.rapier_velocity_rad_s(),
            torque_nm: att.torque_nm(),
            spring_twist_rad: sea.spring_twist_rad(),
            motor_angle_rad: sea.motor_angle_rad(),
            motor_velocity_rad_s: sea.motor_velocity_rad_s(),
            current_a: sea.current_a(),
            energy_to_world_j: sea.energy().load_work_j,
        });
        let tel = sea.telemetry();
        cmds.push(JointCommand {
            name: j.name.clone(),
            command: commands[k].unwrap_or(Command::Off),
            desired_torque_nm: tel.desired_torque_nm,
            sensed_torque_nm: tel.sensed_torque_nm,
            motor_torque_command_nm: tel.motor_torque_command_nm,
        });
        // Every monitor, each with its peak ratio so far (the saturations' is a physical
        // ratio too, no longer a flag's sentinel).
        for (i, (kind, m)) in sea.events().named().into_iter().enumerate() {
            if m.count > event_counts[k][i] {
                let ev = Event {
                    time_s: t,
                    kind: kind.into(),
                    source: j.name.clone(),
                    detail: format!("peak ratio {:.3}", m.peak_ratio),
                };
                log.write(Topic::Events, step, &ev)?;
            }
            event_counts[k][i] = m.count;
        }
    }
    log.write(
        Topic::Joints,
        step,
        &JointStates {
            time_s: t,
            joints: states,
        },
    )?;
    log.write(
        Topic::Commands,
        step,
        &JointCommands {
            time_s: t,
            joints: cmds,
        },
    )?;
    let contacts = world
        .surfaces
        .iter()
        .zip(forces)
        .map(|(s, f)| ContactState {
            surface: s.name.clone(),
            normal_force_n: *f,
            penetration_m: world
                .physics
                .contacts
                .samples()
                .iter()
                .filter(|c| c.surface == s.collider)
                .map(|c| c.penetration_m)
                .fold(0.0, f64::max),
        })
        .collect();
    log.write(
        Topic::Contacts,
        step,
        &Contacts {
            time_s: t,
            contacts,
        },
    )?;
    if step % tf_every.max(1) == 0 {
        let stamp = Time::from_nanos(log.step_time_ns(step));
        let frames = world
            .links
            .iter()
            .map(|(n, b)| (n, b))
            .chain(world.surfaces.iter().map(|s| (&s.name, &s.body)));
        let transforms = frames
            .filter_map(|(name, body)| {
                let p = world.physics.bodies.get(*body)?.position();
                let (tr, q) = (p.translation, p.rotation);
                Some(FrameTransform {
                    timestamp: stamp,
                    parent_frame_id: "world".into(),
                    child_frame_id: name.clone(),
                    translation: Vector3 {
                        x: f64::from(tr.x),
                        y: f64::from(tr.y),
                        z: f64::from(tr.z),
                    },
                    rotation: Quaternion {
                        x: f64::from(q.x),
                        y: f64::from(q.y),
                        z: f64::from(q.z),
                        w: f64::from(q.w),
                    },
                })
            })
            .collect();
        log.write(Topic::Tf, step, &FrameTransforms { transforms })?;
    }
    Ok(())
}
