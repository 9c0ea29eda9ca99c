//! The messages of a run log and their JSON schemas.

use serde::Serialize;

/// One joint's state at a step.
#[derive(Debug, Clone, Serialize)]
pub struct JointState {
    /// Joint name (as in the URDF).
    pub name: String,
    /// Joint (load) angle, rad.
    pub position_rad: f64,
    /// Joint velocity, rad/s.
    pub velocity_rad_s: f64,
    /// Torque the actuator applied to the link over the step, N·m.
    pub torque_nm: f64,
    /// Spring twist, rad.
    pub spring_twist_rad: f64,
    /// Motor-side angle at the joint, rad.
    pub motor_angle_rad: f64,
    /// Motor-side velocity at the joint, rad/s.
    pub motor_velocity_rad_s: f64,
    /// Winding current, A.
    pub current_a: f64,
    /// Passivity observer: work done on the world so far, J.
    pub energy_to_world_j: f64,
}

/// All joints at a step (`/joints`).
#[derive(Debug, Clone, Serialize)]
pub struct JointStates {
    /// Simulated time, s.
    pub time_s: f64,
    /// One entry per joint.
    pub joints: Vec<JointState>,
}

/// One joint's command and controller output at a step.
#[derive(Debug, Clone, Serialize)]
pub struct JointCommand {
    /// Joint name.
    pub name: String,
    /// The command in force (mode and its numbers).
    pub command: sea_joint::Command,
    /// Desired output torque at the last controller tick, N·m.
    pub desired_torque_nm: f64,
    /// Sensed torque at the last tick, N·m.
    pub sensed_torque_nm: f64,
    /// Motor torque asked of the drive at the last tick, N·m.
    pub motor_torque_command_nm: f64,
}

/// All commands at a step (`/commands`).
#[derive(Debug, Clone, Serialize)]
pub struct JointCommands {
    /// Simulated time, s.
    pub time_s: f64,
    /// One entry per joint.
    pub joints: Vec<JointCommand>,
}

/// One contact at a step.
#[derive(Debug, Clone, Serialize)]
pub struct ContactState {
    /// Surface name.
    pub surface: String,
    /// Normal force, N.
    pub normal_force_n: f64,
    /// Penetration (compliant surfaces), m.
    pub penetration_m: f64,
}

/// All contacts at a step (`/contacts`).
#[derive(Debug, Clone, Serialize)]
pub struct Contacts {
    /// Simulated time, s.
    pub time_s: f64,
    /// One entry per surface.
    pub contacts: Vec<ContactState>,
}

/// A limit crossed, or the run's end (`/events`).
#[derive(Debug, Clone, Serialize)]
pub struct Event {
    /// Simulated time, s.
    pub time_s: f64,
    /// A monitor of `sea_joint::JointEvents::named` (`spring_yield`, `gearbox_overload`,
    /// `gearbox_continuous`, `current_saturation`, `voltage_saturation`), or `diverged`.
    pub kind: String,
    /// The joint or surface concerned (empty for the run).
    pub source: String,
    /// For a monitor, `peak ratio R`: the largest |quantity| / limit it has seen so far (above 1
    /// once it has been over its limit); for `diverged`, a message.
    pub detail: String,
}

/// A Foxglove timestamp.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Time {
    /// Seconds.
    pub sec: u32,
    /// Nanoseconds.
    pub nsec: u32,
}

impl Time {
    /// From nanoseconds.
    pub fn from_nanos(ns: u64) -> Self {
        Self {
            sec: (ns / 1_000_000_000) as u32,
            nsec: (ns % 1_000_000_000) as u32,
        }
    }
}

/// A 3-vector in Foxglove's form.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Vector3 {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
}

/// A quaternion in Foxglove's form.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Quaternion {
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// z.
    pub z: f64,
    /// w.
    pub w: f64,
}

/// `foxglove.FrameTransform`.
#[derive(Debug, Clone, Serialize)]
pub struct FrameTransform {
    /// Time of the transform.
    pub timestamp: Time,
    /// Parent frame.
    pub parent_frame_id: String,
    /// Child frame.
    pub child_frame_id: String,
    /// Translation of the child in the parent, m.
    pub translation: Vector3,
    /// Rotation of the child in the parent.
    pub rotation: Quaternion,
}

/// `foxglove.FrameTransforms` (`/tf`).
#[derive(Debug, Clone, Serialize)]
pub struct FrameTransforms {
    /// The transforms.
    pub transforms: Vec<FrameTransform>,
}

const NUMBER: &str = r#"{"type":"number"}"#;

fn object(props: &[(&str, String)]) -> String {
    let p: Vec<String> = props.iter().map(|(k, v)| format!("\"{k}\":{v}")).collect();
    format!(r#"{{"type":"object","properties":{{{}}}}}"#, p.join(","))
}

fn array(items: String) -> String {
    format!(r#"{{"type":"array","items":{items}}}"#)
}

fn string() -> String {
    r#"{"type":"string"}"#.to_string()
}

fn num() -> String {
    NUMBER.to_string()
}

/// JSON schema of `/joints`.
pub fn joint_states_schema() -> String {
    let joint = object(&[
        ("name", string()),
        ("position_rad", num()),
        ("velocity_rad_s", num()),
        ("torque_nm", num()),
        ("spring_twist_rad", num()),
        ("motor_angle_rad", num()),
        ("motor_velocity_rad_s", num()),
        ("current_a", num()),
        ("energy_to_world_j", num()),
    ]);
    object(&[("time_s", num()), ("joints", array(joint))])
}

/// JSON schema of `/commands`.
pub fn joint_commands_schema() -> String {
    let joint = object(&[
        ("name", string()),
        ("command", r#"{"type":"object"}"#.to_string()),
        ("desired_torque_nm", num()),
        ("sensed_torque_nm", num()),
        ("motor_torque_command_nm", num()),
    ]);
    object(&[("time_s", num()), ("joints", array(joint))])
}

/// JSON schema of `/contacts`.
pub fn contacts_schema() -> String {
    let c = object(&[
        ("surface", string()),
        ("normal_force_n", num()),
        ("penetration_m", num()),
    ]);
    object(&[("time_s", num()), ("contacts", array(c))])
}

/// JSON schema of `/events`.
pub fn event_schema() -> String {
    object(&[
        ("time_s", num()),
        ("kind", string()),
        ("source", string()),
        ("detail", string()),
    ])
}

/// JSON schema of `foxglove.FrameTransforms`, as Foxglove publishes it.
pub fn frame_transforms_schema() -> String {
    let time = object(&[
        ("sec", r#"{"type":"integer","minimum":0}"#.into()),
        (
            "nsec",
            r#"{"type":"integer","minimum":0,"maximum":999999999}"#.into(),
        ),
    ]);
    let vec3 = object(&[("x", num()), ("y", num()), ("z", num())]);
    let quat = object(&[("x", num()), ("y", num()), ("z", num()), ("w", num())]);
    let tf = object(&[
        ("timestamp", time),
        ("parent_frame_id", string()),
        ("child_frame_id", string()),
        ("translation", vec3),
        ("rotation", quat),
    ]);
    format!(
        r#"{{"title":"foxglove.FrameTransforms","description":"An array of FrameTransform messages","$comment":"Generated by https://github.com/foxglove/schemas","type":"object","properties":{{"transforms":{}}}}}"#,
        array(tf)
    )
}
