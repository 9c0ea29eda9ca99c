//! One sinusoidal test on the rig at one frequency, and the single-frequency Fourier analysis of
//! its steady state (thesis 6.2): the building block of every sweep and of the limits test.

use super::fourier::complex_amplitude;
use super::world::{Fixture, RigError, RigWorld};
use crate::model::ArmModel;
use num_complex::Complex64;
use sea_joint::{ActuatorParams, Command};
use std::f64::consts::TAU;

/// What the test drives sinusoidally. Every sinusoid is `A·r(t)·sin(ωt)` with `r` a smooth ramp
/// from 0 to 1 over the first half of the settling time, so the start does not kick the rig.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Excitation {
    /// The motor torque at the joint, open loop (`Command::MotorTorque`; 6.2's "swept-sine motor
    /// current"), N·m.
    MotorTorque {
        /// Amplitude, N·m.
        amplitude_nm: f64,
        /// Constant offset, N·m.
        bias_nm: f64,
    },
    /// The desired output torque of the closed torque loop (`Command::Torque`), N·m.
    Torque {
        /// Amplitude, N·m.
        amplitude_nm: f64,
        /// Constant offset, N·m.
        bias_nm: f64,
    },
    /// The output shaft, moved by the position motor (`Fixture::Driven`), while the SEA holds
    /// `command`.
    Motion {
        /// Amplitude, rad.
        amplitude_rad: f64,
        /// The SEA's command, held.
        command: Command,
    },
    /// A desired output torque and an output motion at the same frequency, the motion's phasor
    /// being the torque's times `motion_per_torque`: with `1/Z` the motion presents the
    /// impedance `Z = T_l/θ_l` to a perfect torque loop. The performance-limit test (6.7).
    TorqueWithMotion {
        /// Torque amplitude, N·m.
        amplitude_nm: f64,
        /// Re of the motion phasor per unit torque phasor, rad/(N·m).
        motion_re_rad_per_nm: f64,
        /// Im of it, rad/(N·m).
        motion_im_rad_per_nm: f64,
    },
}

/// One test: rig, frequency, excitation, timing.
#[derive(Debug, Clone, PartialEq)]
pub struct SineTest {
    /// What holds the output.
    pub fixture: Fixture,
    /// Frequency, rad/s.
    pub w_rad_s: f64,
    /// What is driven.
    pub excitation: Excitation,
    /// Time before the measurement starts, s: at least this, and at least
    /// [`SineTest::settle_periods`] periods.
    pub settle_s: f64,
    /// Periods before the measurement starts, at least.
    pub settle_periods: f64,
    /// Whole periods measured.
    pub measure_periods: usize,
    /// Rig step, s.
    pub dt_s: f64,
}

/// The steady state of one test, as complex amplitudes (`x(t) = Re(X·e^{jωt})`, the mean removed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineResult {
    /// Frequency, rad/s.
    pub w_rad_s: f64,
    /// The excitation signal: the commanded torque (N·m) or the position motor's target (rad).
    pub excitation: Complex64,
    /// The output torque `T_l`, N·m.
    pub torque: Complex64,
    /// The output angle `θ_l`, rad.
    pub angle: Complex64,
    /// RMS of (output torque − desired torque) over RMS of the desired torque's variation, over
    /// the measured periods; NaN when no torque is commanded.
    pub tracking_error: f64,
    /// RMS of (output torque − a sinusoid of the desired amplitude at the output's own phase),
    /// the means removed, over RMS of the desired torque's variation: amplitude error and
    /// distortion (clipping) without the torque loop's phase lag. The performance-limit test
    /// uses it (see `experiments::limits`). NaN when no torque is commanded.
    pub shape_error: f64,
    /// Largest |output torque| over the measured periods, N·m.
    pub peak_torque_nm: f64,
    /// Whether the current or the supply voltage saturated at any moment of the measurement:
    /// the joint's `current_saturation` monitor (the command clamped at the current limit, or
    /// the winding current over it) or its `voltage_saturation` monitor spent time over the
    /// limit then.
    pub saturated: bool,
}

impl SineResult {
    /// `T_l` over the excitation.
    pub fn transfer(&self) -> Complex64 {
        self.torque / self.excitation
    }

    /// The impedance `T_l/θ_l` achieved, N·m/rad.
    pub fn impedance(&self) -> Complex64 {
        self.torque / self.angle
    }
}

fn ramp(t: f64, length: f64) -> (f64, f64) {
    if t >= length || length <= 0.0 {
        (1.0, 0.0)
    } else {
        let x = std::f64::consts::PI * t / length;
        (
            0.5 * (1.0 - x.cos()),
            0.5 * std::f64::consts::PI / length * x.sin(),
        )
    }
}

/// Runs `test` on a fresh rig of `model` with `actuator`.
pub fn run_sine(
    model: &ArmModel,
    actuator: &ActuatorParams,
    test: &SineTest,
) -> Result<SineResult, RigError> {
    run_sine_with_trace(model, actuator, test).map(|(r, _)| r)
}

/// [`run_sine`], also returning the output torque over the measured periods, its mean removed
/// (N·m, one sample per step). Two tests of the same frequency, timing and step sample the same
/// instants, so their traces can be compared sample by sample.
pub fn run_sine_with_trace(
    model: &ArmModel,
    actuator: &ActuatorParams,
    test: &SineTest,
) -> Result<(SineResult, Vec<f64>), RigError> {
    let mut rig = RigWorld::new(model, Some(actuator), test.fixture.clone(), test.dt_s)?;
    let w = test.w_rad_s;
    let period = TAU / w;
    let settle = test.settle_s.max(test.settle_periods * period);
    let dt = rig.world.integration_parameters.dt;
    let settle_steps = (settle / dt).ceil() as usize;
    let measure_steps = ((test.measure_periods as f64 * period) / dt)
        .round()
        .max(1.0) as usize;
    let ramp_s = settle / 2.0;
    let n = measure_steps;
    let (mut times, mut exc, mut torque, mut angle, mut desired) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    let mut peak: f64 = 0.0;
    // Time the joint has spent saturated so far, s; its growth over the measurement says
    // whether it saturated then, even between two steps' ends.
    let saturated_s = |rig: &RigWorld| {
        let e = rig.sea().events();
        e.current_saturation.time_over_s + e.voltage_saturation.time_over_s
    };
    let mut saturated_before = 0.0;
    for k in 0..settle_steps + measure_steps {
        if k == settle_steps {
            saturated_before = saturated_s(&rig);
        }
        // The signals at the start of the step: the controller samples the command then.
        let t = k as f64 * dt;
        let (r, dr) = ramp(t, ramp_s);
        let (sin, cos) = (w * t).sin_cos();
        let (excitation, desired_nm) = match test.excitation {
            Excitation::MotorTorque {
                amplitude_nm,
                bias_nm,
            } => {
                let v = bias_nm + amplitude_nm * r * sin;
                rig.set_command(Command::MotorTorque { torque_nm: v })?;
                (v, f64::NAN)
            }
            Excitation::Torque {
                amplitude_nm,
                bias_nm,
            } => {
                let v = bias_nm + amplitude_nm * r * sin;
                rig.set_command(Command::Torque { torque_nm: v })?;
                (v, v)
            }
            Excitation::Motion {
                amplitude_rad,
                command,
            } => {
                let a = amplitude_rad * r * sin;
                let v = amplitude_rad * (r * w * cos + dr * sin);
                rig.set_command(command)?;
                rig.set_position_target(a, v);
                (a, f64::NAN)
            }
            Excitation::TorqueWithMotion {
                amplitude_nm,
                motion_re_rad_per_nm,
                motion_im_rad_per_nm,
            } => {
                // θ̂ = T̂·m with T(t) = Im(A·e^{jωt}) and θ(t) = Im(θ̂·e^{jωt}).
                let theta =
                    amplitude_nm * Complex64::new(motion_re_rad_per_nm, motion_im_rad_per_nm);
                let e = Complex64::from_polar(1.0, w * t);
                let a = r * (theta * e).im;
                let v = r * (theta * Complex64::new(0.0, w) * e).im + dr * (theta * e).im;
                let td = amplitude_nm * r * sin;
                rig.set_command(Command::Torque { torque_nm: td })?;
                rig.set_position_target(a, v);
                (td, td)
            }
        };
        let s = rig.step()?;
        if k >= settle_steps {
            times.push(t);
            exc.push(excitation);
            torque.push(s.torque_nm);
            angle.push(s.angle_rad);
            desired.push(desired_nm);
            peak = peak.max(s.torque_nm.abs());
        }
    }
    let saturated = saturated_s(&rig) > saturated_before;
    let demean = |v: &mut Vec<f64>| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        v.iter_mut().for_each(|x| *x -= m);
    };
    let tracking_error = if desired.iter().all(|d| d.is_finite()) {
        let err = torque
            .iter()
            .zip(&desired)
            .map(|(t, d)| (t - d).powi(2))
            .sum::<f64>();
        let mut d = desired.clone();
        demean(&mut d);
        let var = d.iter().map(|x| x * x).sum::<f64>();
        (err / var).sqrt()
    } else {
        f64::NAN
    };
    for v in [&mut exc, &mut torque, &mut angle, &mut desired] {
        demean(v);
    }
    let torque_amp = complex_amplitude(&torque, &times, w);
    let shape_error = if desired.iter().all(|d| d.is_finite()) {
        let desired_amp = complex_amplitude(&desired, &times, w).norm();
        let ideal = Complex64::from_polar(desired_amp, torque_amp.arg());
        let (mut err, mut var) = (0.0, 0.0);
        for ((&t, &x), &d) in times.iter().zip(&torque).zip(&desired) {
            let reference = (ideal * Complex64::from_polar(1.0, w * t)).re;
            err += (x - reference).powi(2);
            var += d * d;
        }
        (err / var).sqrt()
    } else {
        f64::NAN
    };
    let result = SineResult {
        w_rad_s: w,
        excitation: complex_amplitude(&exc, &times, w),
        torque: torque_amp,
        angle: complex_amplitude(&angle, &times, w),
        tracking_error,
        shape_error,
        peak_torque_nm: peak,
        saturated,
    };
    Ok((result, torque))
}
