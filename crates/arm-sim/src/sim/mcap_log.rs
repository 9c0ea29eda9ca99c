//! The MCAP log observer: every step's joints, commands and contacts, the joints' limit
//! events as they happen, a divergence, and the frame transforms at their own period.

use super::frame::{Frame, Observer};
use super::SimError;
use crate::log::{
    ContactState, Contacts, Event, FrameTransform, FrameTransforms, JointCommand, JointCommands,
    JointState, JointStates, Quaternion, RunLog, Time, Topic, Vector3,
};
use sea_joint::Command;
use std::io::{Seek, Write};

/// Writes a run into a [`RunLog`] frame by frame.
#[derive(Debug)]
pub struct LogRecorder<W: Write + Seek> {
    log: RunLog<W>,
    /// Steps between frame transforms.
    tf_every: u64,
    /// Each joint's monitor counts at the last step, in `JointEvents::named` order.
    event_counts: Vec<[u32; 5]>,
}

impl<W: Write + Seek> LogRecorder<W> {
    /// Records into `log`, the frame transforms every `tf_period_s` (s, at least every step) of
    /// a run stepping at `dt_s`, s, with `joints` joints.
    pub fn new(log: RunLog<W>, tf_period_s: f64, dt_s: f64, joints: usize) -> Self {
        Self {
            log,
            tf_every: ((tf_period_s / dt_s).round() as u64).max(1),
            event_counts: vec![[0u32; 5]; joints],
        }
    }

    /// The log, to finish.
    pub fn into_log(self) -> RunLog<W> {
        self.log
    }
}

impl<W: Write + Seek> Observer for LogRecorder<W> {
    fn observe(&mut self, frame: &Frame<'_>) -> Result<(), SimError> {
        write_step(&mut self.log, frame, &mut self.event_counts, self.tf_every)?;
        if frame.diverged {
            let ev = Event {
                time_s: frame.time_s,
                kind: "diverged".into(),
                source: String::new(),
                detail: "runaway joint velocity".into(),
            };
            self.log.write(Topic::Events, frame.step, &ev)?;
        }
        Ok(())
    }
}

fn write_step<W: Write + Seek>(
    log: &mut RunLog<W>,
    frame: &Frame<'_>,
    event_counts: &mut [[u32; 5]],
    tf_every: u64,
) -> Result<(), SimError> {
    let (world, step, t, forces, commands) = (
        frame.world,
        frame.step,
        frame.time_s,
        frame.forces_n,
        frame.commands,
    );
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
                .samples_on(s.collider)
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
                        x: tr.x,
                        y: tr.y,
                        z: tr.z,
                    },
                    rotation: Quaternion {
                        x: q.x,
                        y: q.y,
                        z: q.z,
                        w: q.w,
                    },
                })
            })
            .collect();
        log.write(Topic::Tf, step, &FrameTransforms { transforms })?;
    }
    Ok(())
}
