//! What can go wrong loading or inserting an arm model.
//!
//! Every error names the file, the element or field (`inertial/mass/@value`, `limit/@effort`,
//! an actuator's dotted path such as `spring.yield_angle_rad`) and the offending value.

use sea_joint::ParamError;
use std::path::PathBuf;

/// An arm model that could not be loaded or inserted.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A file could not be read (missing, unreadable, not UTF-8).
    #[error("cannot read {what} `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// What the file was for: "URDF" or "actuator table".
        what: &'static str,
        /// The underlying I/O error.
        source: std::io::Error,
    },
    /// The URDF is not well-formed XML, or not valid URDF (a missing attribute, a number that
    /// does not parse).
    #[error("malformed URDF `{path}`: {message}")]
    MalformedUrdf {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// The actuator table is not valid TOML, or not in the table's format.
    #[error("malformed actuator table `{path}`: {message}")]
    MalformedActuatorTable {
        /// The file.
        path: PathBuf,
        /// The parser's message, which names the line or field.
        message: String,
    },
    /// A link's mass, centre of mass, inertia or geometry is out of range.
    #[error("in `{path}`: link `{link}`: {field} = {value}: {reason}")]
    InvalidLink {
        /// The URDF file.
        path: PathBuf,
        /// The link's name.
        link: String,
        /// The element and attribute, e.g. `inertial/mass/@value`.
        field: String,
        /// The offending value, formatted.
        value: String,
        /// The rule it broke.
        reason: String,
    },
    /// A joint's origin, axis, limits or dynamics are out of range.
    #[error("in `{path}`: joint `{joint}`: {field} = {value}: {reason}")]
    InvalidJoint {
        /// The URDF file.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// The element and attribute, e.g. `limit/@effort`.
        field: String,
        /// The offending value, formatted.
        value: String,
        /// The rule it broke.
        reason: String,
    },
    /// The links and joints do not form one tree (a joint names a link that does not exist, a
    /// link has two parents, two roots, a loop, a duplicate name).
    #[error("in `{path}`: {message}")]
    InvalidStructure {
        /// The URDF file.
        path: PathBuf,
        /// What is wrong, naming the elements.
        message: String,
    },
    /// A movable joint of a type no series elastic actuator can drive.
    #[error(
        "in `{path}`: joint `{joint}` is {joint_type}: an actuator is required on every movable \
         joint, and a series elastic actuator drives a revolute joint with limits; only revolute \
         and fixed joints are supported"
    )]
    UnsupportedJoint {
        /// The URDF file.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// Its URDF type, e.g. `continuous`, `prismatic`.
        joint_type: String,
    },
    /// The actuator table names a joint the URDF does not have.
    #[error(
        "in actuator table `{path}`: joint `{joint}` does not exist in `{urdf}` (its revolute \
         joints: {known})"
    )]
    UnknownJoint {
        /// The actuator table.
        path: PathBuf,
        /// The URDF file.
        urdf: PathBuf,
        /// The name in the table.
        joint: String,
        /// The URDF's revolute joints, comma separated.
        known: String,
    },
    /// The actuator table gives an actuator to a joint that is not revolute.
    #[error(
        "in actuator table `{path}`: joint `{joint}` is {joint_type} in `{urdf}`, not revolute: \
         only a revolute joint takes an actuator"
    )]
    NotRevolute {
        /// The actuator table.
        path: PathBuf,
        /// The URDF file.
        urdf: PathBuf,
        /// The joint's name.
        joint: String,
        /// Its URDF type.
        joint_type: String,
    },
    /// A revolute joint has no entry in the actuator table.
    #[error("in `{urdf}`: revolute joint `{joint}` has no actuator: add `[joints.{joint}]` to `{table}`")]
    MissingActuator {
        /// The URDF file.
        urdf: PathBuf,
        /// The actuator table.
        table: PathBuf,
        /// The joint's name.
        joint: String,
    },
    /// An entry of the actuator table is not a preset with overrides or a full table.
    #[error("in actuator table `{path}`: joint `{joint}`: {message}")]
    InvalidActuatorEntry {
        /// The actuator table.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// What is wrong, naming the key.
        message: String,
    },
    /// An entry names a preset that does not exist.
    #[error("in actuator table `{path}`: joint `{joint}`: unknown preset `{name}` (known presets: {known})")]
    UnknownPreset {
        /// The actuator table.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// The preset asked for.
        name: String,
        /// The presets that exist, comma separated.
        known: String,
    },
    /// A joint's actuator parameters fail validation.
    #[error("in actuator table `{path}`: joint `{joint}`: {source}")]
    InvalidActuator {
        /// The actuator table.
        path: PathBuf,
        /// The joint's name.
        joint: String,
        /// The failing parameter, its value and its rule.
        source: ParamError,
    },
    /// A configuration vector of the wrong length, or with a non-finite angle.
    #[error("joint configuration: {message}")]
    InvalidConfiguration {
        /// What is wrong.
        message: String,
    },
    /// rapier refused a joint when the arm was inserted.
    #[error("cannot insert joint `{joint}` into the multibody joint set: {reason}")]
    Insert {
        /// The joint's name.
        joint: String,
        /// Why.
        reason: String,
    },
}

/// Every model error is the model files' fault: an unreadable or malformed URDF or actuator
/// table, a value out of range, a structure the simulation cannot drive.
impl crate::input_error::InputError for ModelError {
    fn is_input_error(&self) -> bool {
        true
    }
}
