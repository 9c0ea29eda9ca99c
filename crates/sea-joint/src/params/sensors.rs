//! The torque sensor (strain gauges on the spring) and the motor encoder.

use crate::error::{check, ParamError};
use serde::{Deserialize, Serialize};

/// Strain-gauge torque sensor on the spring webs (thesis 5.5.2, 5.6, 5.7).
///
/// Signal chain: true spring torque → bridge and amplifier (`gain_v_per_nm`, `offset_v`, additive
/// Gaussian noise of `noise_v_rms`) → first-order amplifier low-pass at `amplifier_cutoff_hz` →
/// A/D of `adc_bits` over ±`adc_range_v`. A second channel differentiates the amplifier output with
/// an analogue differentiator `s/(1 + s/ωd)` (`differentiator_cutoff_hz`) and samples it over
/// ±`derivative_adc_range_v_per_s`. The controller turns volts back to N·m with the nominal gain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorqueSensorParams {
    /// Amplifier output per N·m of spring torque, V/N·m.
    pub gain_v_per_nm: f64,
    /// Amplifier output at zero torque, V (a calibration error; the controller does not remove it).
    pub offset_v: f64,
    /// RMS of white noise added at the A/D input at each sample, V; 0 = noiseless.
    pub noise_v_rms: f64,
    /// Cut-off of the amplifier's first-order low-pass, Hz. 2000 (section 5.6).
    pub amplifier_cutoff_hz: f64,
    /// Cut-off of the analogue differentiator, Hz. 100 (section 5.6).
    pub differentiator_cutoff_hz: f64,
    /// A/D resolution, bits; 0 = not quantised. 8 (section 5.7).
    pub adc_bits: u32,
    /// A/D input range for the torque channel, ±V.
    pub adc_range_v: f64,
    /// A/D input range for the derivative channel, ±V/s.
    pub derivative_adc_range_v_per_s: f64,
}

impl TorqueSensorParams {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let f = |n: &str| format!("{prefix}.{n}");
        check::positive(&f("gain_v_per_nm"), self.gain_v_per_nm)?;
        check::finite(&f("offset_v"), self.offset_v)?;
        check::non_negative(&f("noise_v_rms"), self.noise_v_rms)?;
        check::positive(&f("amplifier_cutoff_hz"), self.amplifier_cutoff_hz)?;
        check::positive(
            &f("differentiator_cutoff_hz"),
            self.differentiator_cutoff_hz,
        )?;
        if self.adc_bits > 24 {
            return Err(ParamError::new(
                f("adc_bits"),
                self.adc_bits,
                "must lie in 0..=24 (0 = not quantised)",
            ));
        }
        check::positive(&f("adc_range_v"), self.adc_range_v)?;
        check::positive(
            &f("derivative_adc_range_v_per_s"),
            self.derivative_adc_range_v_per_s,
        )?;
        Ok(())
    }
}

/// Incremental quadrature encoder on the motor shaft (thesis 5.2, 5.7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EncoderParams {
    /// Lines per motor revolution. HEDS 5010: 360.
    pub lines_per_rev: u32,
    /// Counts per line from quadrature decoding (4).
    pub counts_per_line: u32,
    /// Width of the hardware counter, bits; the count wraps at 2^bits. 16 (section 5.2).
    pub counter_bits: u32,
    /// Rate at which velocity is estimated by differencing counts, Hz. 250 (section 5.7).
    pub velocity_rate_hz: f64,
}

impl EncoderParams {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        let f = |n: &str| format!("{prefix}.{n}");
        if self.lines_per_rev == 0 {
            return Err(ParamError::new(
                f("lines_per_rev"),
                self.lines_per_rev,
                "must be > 0",
            ));
        }
        if self.counts_per_line == 0 {
            return Err(ParamError::new(
                f("counts_per_line"),
                self.counts_per_line,
                "must be > 0",
            ));
        }
        if !(2..=32).contains(&self.counter_bits) {
            return Err(ParamError::new(
                f("counter_bits"),
                self.counter_bits,
                "must lie in 2..=32",
            ));
        }
        check::in_range(
            &f("velocity_rate_hz"),
            self.velocity_rate_hz,
            super::controller::RATE_RANGE_HZ.0,
            super::controller::RATE_RANGE_HZ.1,
            "a sampling rate in Hz",
        )?;
        Ok(())
    }

    /// Counts per motor revolution.
    pub fn counts_per_rev(&self) -> f64 {
        f64::from(self.lines_per_rev) * f64::from(self.counts_per_line)
    }
}

/// Both sensors, and whether the controller uses them or reads the true state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorParams {
    /// `false` gives the controller the exact spring torque, its derivative and the motor state
    /// (the ideal case); `true` runs the models below.
    pub enabled: bool,
    /// Seed of the noise generator; the same seed gives the same noise.
    pub seed: u64,
    /// The torque sensor.
    pub torque: TorqueSensorParams,
    /// The motor encoder.
    pub encoder: EncoderParams,
}

impl SensorParams {
    /// Checks every field; `prefix` is the path of this block inside its parent.
    pub fn validate(&self, prefix: &str) -> Result<(), ParamError> {
        self.torque.validate(&format!("{prefix}.torque"))?;
        self.encoder.validate(&format!("{prefix}.encoder"))
    }
}
