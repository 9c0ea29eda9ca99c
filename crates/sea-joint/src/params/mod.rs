//! Parameters of a series elastic actuator: immutable, validated, serde-able.
//!
//! Angles and torques are at the joint (the gearbox output) unless a field says "at the rotor".
//! Every block has a `validate` that names the failing field by its dotted path.

mod controller;
mod friction;
mod gearbox;
mod motor;
mod sensors;
mod spring;

pub use controller::{ControllerParams, PidGains, PositionLoopParams};
pub use friction::FrictionParams;
pub use gearbox::GearboxParams;
pub use motor::{DriveMode, MotorParams};
pub use sensors::{EncoderParams, SensorParams, TorqueSensorParams};
pub use spring::SpringParams;

use crate::error::{check, ParamError, SeaError};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Settings of the joint's internal integrator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorParams {
    /// Longest internal sub-step, s. The spring, backlash and stick–slip regimes are integrated
    /// exactly whatever the step; this bounds the error of what is held constant over a sub-step
    /// (motor current, friction level, efficiency factor, sensor-filter input).
    pub max_substep_s: f64,
}

/// Everything that describes one series elastic actuator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorParams {
    /// A short name, for reports.
    pub name: String,
    /// Rated output torque of the whole actuator, N·m: the torque the performance-limit maps
    /// treat as `T_max`. 4 (thesis 5.1).
    pub rated_output_torque_nm: f64,
    /// The motor and its amplifier.
    pub motor: MotorParams,
    /// The gearbox.
    pub gearbox: GearboxParams,
    /// The series spring.
    pub spring: SpringParams,
    /// Motor-side friction.
    pub friction: FrictionParams,
    /// Torque sensor and encoder.
    pub sensors: SensorParams,
    /// The embedded controller.
    pub controller: ControllerParams,
    /// The internal integrator.
    pub integrator: IntegratorParams,
}

impl ActuatorParams {
    /// Checks every field and the relations between blocks.
    pub fn validate(&self) -> Result<(), ParamError> {
        check::positive("rated_output_torque_nm", self.rated_output_torque_nm)?;
        self.motor.validate("motor")?;
        self.gearbox.validate("gearbox")?;
        self.spring.validate("spring")?;
        self.friction.validate("friction")?;
        self.sensors.validate("sensors")?;
        self.controller.validate("controller")?;
        // Below 0.1 µs a 1 ms engine step takes over 10,000 sub-steps per joint (1e-12 s took a
        // billion, a hang); above 1 s the held current and friction are meaningless.
        check::in_range(
            "integrator.max_substep_s",
            self.integrator.max_substep_s,
            1e-7,
            1.0,
            "a sub-step in s",
        )?;
        let half_band = 0.5 * self.gearbox.backlash_rad;
        if self.spring.yield_angle_rad <= half_band {
            return Err(ParamError::new(
                "spring.yield_angle_rad",
                self.spring.yield_angle_rad,
                format!(
                    "must exceed half the backlash band (gearbox.backlash_rad / 2 = {half_band})"
                ),
            ));
        }
        Ok(())
    }

    /// Reads and validates an actuator description from a TOML file.
    pub fn from_toml_file(path: &Path) -> Result<Self, SeaError> {
        let text = std::fs::read_to_string(path).map_err(|source| SeaError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let params: Self = toml::from_str(&text).map_err(|e| SeaError::Parse {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        params.validate().map_err(|source| SeaError::InvalidFile {
            path: path.to_path_buf(),
            source,
        })?;
        Ok(params)
    }

    /// Parses and validates an actuator description from TOML text (the format of
    /// [`ActuatorParams::to_toml_string`]). A range error is [`SeaError::Param`], naming the field.
    pub fn from_toml_str(text: &str) -> Result<Self, SeaError> {
        let params: Self = toml::from_str(text).map_err(|e| SeaError::ParseText {
            message: e.to_string(),
        })?;
        params.validate()?;
        Ok(params)
    }

    /// Serialises to TOML (the format `from_toml_file` reads).
    pub fn to_toml_string(&self) -> String {
        // Serialising plain numbers, strings and bools cannot fail.
        toml::to_string_pretty(self).unwrap_or_default()
    }

    /// Motor-side inertia at the joint: `N²·J_rotor + J_extra`, kg·m².
    pub fn reflected_inertia_kg_m2(&self) -> f64 {
        self.gearbox.ratio * self.gearbox.ratio * self.motor.rotor_inertia_kg_m2
            + self.gearbox.extra_inertia_kg_m2
    }

    /// Largest motor torque at the joint the current limit allows, before efficiency, N·m.
    pub fn max_motor_torque_nm(&self) -> f64 {
        self.gearbox.ratio * self.motor.torque_constant_nm_per_a * self.motor.current_limit_a
    }

    /// The same actuator with every loss switched off: no friction, unit gearbox efficiency, no
    /// spring damping or hysteresis. Winding resistance stays (it is needed for the electrics) but
    /// with an ideal current drive it takes no power from the mechanics.
    pub fn without_losses(mut self) -> Self {
        self.friction = FrictionParams::NONE;
        self.gearbox.forward_efficiency = 1.0;
        self.gearbox.backdrive_efficiency = 1.0;
        self.spring.damping_nm_s_per_rad = 0.0;
        self.spring.hysteresis_nm = 0.0;
        self
    }

    /// The same actuator as a passive mechanism: controller and sensor models off, on an ideal
    /// current drive, so the winding carries no current and the joint is the motor-side inertia
    /// on its spring and backlash band (with whatever losses remain). With
    /// [`ActuatorParams::without_losses`] it conserves energy exactly: the case energy tests of
    /// a coupling use.
    pub fn passive(mut self) -> Self {
        self.sensors.enabled = false;
        self.controller.enabled = false;
        self.motor.drive = DriveMode::IdealCurrent;
        self
    }
}
