//! # sea-joint
//!
//! An engine-agnostic model of a series elastic actuator (SEA) joint after M. Williamson,
//! *Series Elastic Actuators* (MIT, 1995): a geared DC motor, a gearbox with backlash,
//! direction-dependent efficiency and torque ratings, a torsion spring, motor-side friction,
//! strain-gauge and encoder sensors, and an embedded torque controller that runs at its own
//! fixed rate whatever step the host engine takes.
//!
//! The core API takes and returns plain `f64` in SI units, so any physics engine can step it:
//! give it the load angle and velocity, get back the torque on the load.
//!
//! - [`SeaJoint`]: the steppable joint; [`Command`] says what it should do.
//! - [`params`]: what an actuator is (immutable, validated, serde).
//! - [`mod@preset`]: the thesis's actuator, every number with its section.
//! - [`coupling`]: the energy-consistent step that couples joints to any engine's articulated
//!   body (the shifted angle and the implicitly predicted mean velocity).
//! - [`analysis`]: transfer functions, impedance, passivity, performance limits, spring sizing.
//! - `rapier` (feature `rapier`): drives revolute DOFs of rapier3d multibody joints with SEAs.
#![warn(missing_docs)]

pub mod analysis;
pub mod coupling;
pub mod error;
mod joint;
pub mod params;
pub mod preset;
#[cfg(feature = "rapier")]
pub mod rapier;
mod rng;

pub use error::{ParamError, SeaError};
pub use joint::{
    Command, ControllerTelemetry, EnergyLedger, JointEvents, JointReset, JointStats, LimitMonitor,
    SeaJoint, SensorReading, StateError, StepError,
};
pub use params::ActuatorParams;
pub use preset::{preset, williamson1995, PRESETS, PRESET_NAMES};
