//! The embedded torque controller's configuration.

use crate::error::{check, ParamError};
use serde::{Deserialize, Serialize};

/// The loop and sampling rates accepted, Hz: from 1 Hz to 1 MHz (real torque loops run at 100 Hz
/// to 100 kHz; the thesis's at 1 kHz).
pub const RATE_RANGE_HZ: (f64, f64) = (1.0, 1e6);

/// Gains of the torque servo `K·(1 + 1/(T_i·(s + τ)) + s·T_d)` (thesis 3.4.2).
///
/// The servo maps torque error (N·m) to motor torque at the joint (N·m), so `kp` is
/// dimensionless. The derivative acts on the sensed torque, not on the error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PidGains {
    /// Proportional gain `K`, dimensionless (N·m of motor torque per N·m of torque error).
    pub kp: f64,
    /// Integral time `T_i`, s. `f64::INFINITY` is not allowed: set `integral_enabled = false`.
    pub ti_s: f64,
    /// Derivative time `T_d`, s; 0 = no derivative.
    pub td_s: f64,
    /// Roll-off `τ` of the integral, rad/s; 0 is a pure integrator.
    pub tau_rad_s: f64,
    /// Whether the integral term is used.
    pub integral_enabled: bool,
}

impl PidGains {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let f = |n: &str| format!("{prefix}.{n}");
        check::non_negative(&f("kp"), self.kp)?;
        check::positive(&f("ti_s"), self.ti_s)?;
        check::non_negative(&f("td_s"), self.td_s)?;
        check::non_negative(&f("tau_rad_s"), self.tau_rad_s)?;
        Ok(())
    }
}

/// Outer position loop over the torque servo (position command mode).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionLoopParams {
    /// Stiffness of the position loop, N·m/rad of load-angle error.
    pub kp_nm_per_rad: f64,
    /// Damping of the position loop, N·m·s/rad of load velocity error.
    pub kd_nm_s_per_rad: f64,
    /// Largest torque the position loop may ask for, N·m.
    pub max_torque_nm: f64,
}

impl PositionLoopParams {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let f = |n: &str| format!("{prefix}.{n}");
        check::non_negative(&f("kp_nm_per_rad"), self.kp_nm_per_rad)?;
        check::non_negative(&f("kd_nm_s_per_rad"), self.kd_nm_s_per_rad)?;
        check::positive(&f("max_torque_nm"), self.max_torque_nm)
    }
}

/// The embedded controller: its clock, its servo and its feedforward.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerParams {
    /// Whether the controller runs; `false` leaves the motor unpowered (zero current).
    pub enabled: bool,
    /// Loop rate, Hz. Ticks fall at `k / rate_hz` whatever step the engine calls with. 1000.
    pub rate_hz: f64,
    /// Time between sampling and applying the new output, s, in `[0, 1/rate_hz)`; the previous
    /// output is held meanwhile.
    pub computation_delay_s: f64,
    /// The torque servo.
    pub pid: PidGains,
    /// Feedforward of the load acceleration `K_ff·J·θ̈_l` (eq 3.3, 6.5); must be < 1. 0.27.
    pub kff: f64,
    /// Whether to add `(J/k)·T̈_d` (eq 3.3); the thesis left it out (section 5.7).
    pub torque_second_derivative_ff: bool,
    /// Whether the desired torque itself is fed forward (the `T_l` term of eq 3.3).
    pub torque_ff: bool,
    /// Bound on the integral term's contribution, N·m (anti-windup); the integrator also stops
    /// while the output is saturated in its direction.
    pub integral_limit_nm: f64,
    /// The outer position loop used in position mode.
    pub position: PositionLoopParams,
}

impl ControllerParams {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let f = |n: &str| format!("{prefix}.{n}");
        // The joint steps tick by tick: a rate far below 1 Hz or above 1 MHz is no embedded
        // loop, and at the extremes the tick arithmetic stops terminating.
        check::in_range(
            &f("rate_hz"),
            self.rate_hz,
            RATE_RANGE_HZ.0,
            RATE_RANGE_HZ.1,
            "a loop rate in Hz",
        )?;
        check::non_negative(&f("computation_delay_s"), self.computation_delay_s)?;
        if self.computation_delay_s >= 1.0 / self.rate_hz {
            return Err(ParamError::new(
                f("computation_delay_s"),
                self.computation_delay_s,
                format!(
                    "must be shorter than one tick (1/rate_hz = {} s)",
                    1.0 / self.rate_hz
                ),
            ));
        }
        self.pid.validate(&f("pid"))?;
        check::finite(&f("kff"), self.kff)?;
        if self.kff >= 1.0 || self.kff < 0.0 {
            return Err(ParamError::new(
                f("kff"),
                self.kff,
                "must lie in [0, 1): K_ff >= 1 is not passive (eq 6.5)",
            ));
        }
        check::positive(&f("integral_limit_nm"), self.integral_limit_nm)?;
        self.position.validate(&f("position"))
    }

    /// Control period, s.
    pub fn period_s(&self) -> f64 {
        1.0 / self.rate_hz
    }
}
