//! The strain-gauge torque sensor and the motor encoder, as the controller sees them.

use super::electrics::Quantiser;
use super::state::{Reader, StateError, Writer};
use crate::params::SensorParams;
use crate::rng::NoiseRng;
use std::f64::consts::TAU;

/// Coefficients of the exact first-order-hold update of `ẏ = (x − y)/τ` over a step `h`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FohCoefficients {
    h: f64,
    decay: f64,
    one_minus_over_r: f64,
}

impl FohCoefficients {
    fn new(h: f64, tau: f64) -> Self {
        let r = h / tau;
        let one_minus = -(-r).exp_m1();
        let one_minus_over_r = if r > 1e-8 {
            one_minus / r
        } else {
            1.0 - 0.5 * r
        };
        Self {
            h,
            decay: 1.0 - one_minus,
            one_minus_over_r,
        }
    }

    /// `y(h)` from `y0` for an input moving linearly from `x0` to `x1`.
    fn apply(&self, y0: f64, x0: f64, x1: f64) -> f64 {
        x1 + (y0 - x0) * self.decay - (x1 - x0) * self.one_minus_over_r
    }
}

#[cfg(test)]
fn low_pass_foh(y0: f64, x0: f64, x1: f64, h: f64, tau: f64) -> f64 {
    FohCoefficients::new(h, tau).apply(y0, x0, x1)
}

/// What the controller reads at a tick.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SensorReading {
    /// Sensed spring torque, N·m.
    pub torque_nm: f64,
    /// Sensed rate of change of the spring torque, N·m/s.
    pub torque_rate_nm_per_s: f64,
    /// Motor-side angle at the joint from the encoder, rad (software-unwrapped count).
    pub motor_angle_rad: f64,
    /// Raw hardware counter value (wraps at 2^counter_bits).
    pub encoder_count: u32,
}

/// Analogue filter states and the digital encoder bookkeeping.
#[derive(Debug, Clone)]
pub(crate) struct Sensors {
    enabled: bool,
    gain: f64,
    offset: f64,
    noise: f64,
    tau_amp: f64,
    omega_d: f64,
    /// The torque channel's and the derivative channel's converters.
    adc: Quantiser,
    d_adc: Quantiser,
    counts_per_rad_joint: f64,
    counter_mask: u64,
    rng: NoiseRng,
    /// Filter coefficients for the joint's regular sub-step (`SubstepGrid`)…
    grid_amp_foh: FohCoefficients,
    grid_diff_foh: FohCoefficients,
    /// …and for the last other length: a pure function of the length, never reused for another.
    amp_foh: FohCoefficients,
    diff_foh: FohCoefficients,
    /// Amplifier output, V.
    amp_v: f64,
    /// Low-pass state of the differentiator, V.
    diff_lp_v: f64,
    /// Last spring torque fed in, N·m (start of the next sub-step).
    last_torque: f64,
    /// Software count the controller keeps by summing wrapped differences.
    unwrapped_count: i64,
    last_raw: u64,
}

impl Sensors {
    /// The sensors at `initial_torque` (N·m) and `initial_motor_angle` (rad), their noise seeded
    /// from `seed`, filters prepared for a regular sub-step of `grid_h` (s).
    pub(crate) fn new(
        p: &SensorParams,
        seed: u64,
        gear_ratio: f64,
        initial_torque: f64,
        initial_motor_angle: f64,
        grid_h: f64,
    ) -> Self {
        let t = &p.torque;
        let counts_per_rad_joint = p.encoder.counts_per_rev() * gear_ratio / TAU;
        let counter_mask = if p.encoder.counter_bits >= 64 {
            u64::MAX
        } else {
            (1u64 << p.encoder.counter_bits) - 1
        };
        let v0 = t.gain_v_per_nm * initial_torque + t.offset_v;
        let count0 = (initial_motor_angle * counts_per_rad_joint).floor() as i64;
        Self {
            enabled: p.enabled,
            gain: t.gain_v_per_nm,
            offset: t.offset_v,
            noise: t.noise_v_rms,
            tau_amp: 1.0 / (TAU * t.amplifier_cutoff_hz),
            omega_d: TAU * t.differentiator_cutoff_hz,
            adc: Quantiser::new(t.adc_range_v, t.adc_bits),
            d_adc: Quantiser::new(t.derivative_adc_range_v_per_s, t.adc_bits),
            counts_per_rad_joint,
            counter_mask,
            rng: NoiseRng::new(seed),
            grid_amp_foh: FohCoefficients::new(grid_h, 1.0 / (TAU * t.amplifier_cutoff_hz)),
            grid_diff_foh: FohCoefficients::new(grid_h, 1.0 / (TAU * t.differentiator_cutoff_hz)),
            amp_foh: FohCoefficients::new(grid_h, 1.0 / (TAU * t.amplifier_cutoff_hz)),
            diff_foh: FohCoefficients::new(grid_h, 1.0 / (TAU * t.differentiator_cutoff_hz)),
            amp_v: v0,
            diff_lp_v: v0,
            last_torque: initial_torque,
            unwrapped_count: count0,
            last_raw: (count0 as u64) & counter_mask,
        }
    }

    /// Advances the analogue filters over a sub-step in which the spring torque went to `torque`.
    pub(crate) fn advance(&mut self, torque: f64, h: f64) {
        if !self.enabled || h <= 0.0 {
            self.last_torque = torque;
            return;
        }
        let x0 = self.gain * self.last_torque + self.offset;
        let x1 = self.gain * torque + self.offset;
        let (amp, diff) = if h == self.grid_amp_foh.h {
            (&self.grid_amp_foh, &self.grid_diff_foh)
        } else {
            if h != self.amp_foh.h {
                self.amp_foh = FohCoefficients::new(h, self.tau_amp);
                self.diff_foh = FohCoefficients::new(h, 1.0 / self.omega_d);
            }
            (&self.amp_foh, &self.diff_foh)
        };
        let a0 = self.amp_v;
        let a1 = amp.apply(a0, x0, x1);
        self.amp_v = a1;
        self.diff_lp_v = diff.apply(self.diff_lp_v, a0, a1);
        self.last_torque = torque;
    }

    /// Writes the filters' and the encoder's state (flat state, see `state.rs`).
    pub(crate) fn save(&self, w: &mut Writer<'_>) {
        // The coefficients are a pure function of the sub-step length; the last other length
        // is kept only so a restored joint recomputes no more than the original would (the
        // same arithmetic gives the same bits), and no coefficient is taken on trust.
        w.f64(self.amp_foh.h);
        w.f64(self.amp_v);
        w.f64(self.diff_lp_v);
        w.f64(self.last_torque);
        w.u64(self.unwrapped_count as u64);
        w.u64(self.last_raw);
        self.rng.save(w);
    }

    /// Reads what [`Sensors::save`] wrote.
    pub(crate) fn load(&mut self, r: &mut Reader<'_>) -> Result<(), StateError> {
        let at = r.position();
        let h = r.f64("sensor filter step")?;
        if h <= 0.0 {
            return Err(StateError::Value {
                index: at,
                field: "sensor filter step",
                value: h,
                rule: "must be > 0",
            });
        }
        self.amp_foh = FohCoefficients::new(h, self.tau_amp);
        self.diff_foh = FohCoefficients::new(h, 1.0 / self.omega_d);
        self.amp_v = r.f64("torque amplifier output")?;
        self.diff_lp_v = r.f64("torque differentiator state")?;
        self.last_torque = r.f64("sensor last torque")?;
        self.unwrapped_count = r.u64("encoder software count")? as i64;
        self.last_raw = r.u64("encoder raw count")?;
        self.rng.load(r)
    }

    /// Samples both channels and the encoder. `true_*` are used directly when the sensor models
    /// are off.
    pub(crate) fn read(
        &mut self,
        true_torque: f64,
        true_rate: f64,
        motor_angle: f64,
    ) -> SensorReading {
        let raw_count = (motor_angle * self.counts_per_rad_joint).floor() as i64;
        let raw = (raw_count as u64) & self.counter_mask;
        // The controller sees only the wrapped counter; it unwraps by the shortest difference.
        let modulus = self.counter_mask.wrapping_add(1);
        let mut diff = raw.wrapping_sub(self.last_raw) & self.counter_mask;
        if modulus != 0 && diff >= modulus / 2 {
            diff = diff.wrapping_sub(modulus);
        }
        self.unwrapped_count = self.unwrapped_count.wrapping_add(diff as i64);
        self.last_raw = raw;
        let encoder_count = raw as u32;
        if !self.enabled {
            return SensorReading {
                torque_nm: true_torque,
                torque_rate_nm_per_s: true_rate,
                motor_angle_rad: motor_angle,
                encoder_count,
            };
        }
        let noise_v = self.noise * self.rng.gaussian();
        let v = self.adc.apply(self.amp_v + noise_v);
        // The differentiator's high-frequency gain is ω_d, so input noise reaches it scaled so.
        let dv_true = self.omega_d * (self.amp_v - self.diff_lp_v);
        let dv = self.d_adc.apply(dv_true + self.omega_d * noise_v);
        SensorReading {
            torque_nm: v / self.gain,
            torque_rate_nm_per_s: dv / self.gain,
            motor_angle_rad: self.unwrapped_count as f64 / self.counts_per_rad_joint,
            encoder_count,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::low_pass_foh;

    #[test]
    fn first_order_hold_is_exact_for_a_ramp() {
        // Reference: y' = (x − y)/τ with x = t, y(0) = 0 ⇒ y = t − τ(1 − e^{−t/τ}).
        let tau = 0.3;
        let mut y = 0.0;
        let h = 0.05;
        for k in 0..40 {
            let t0 = k as f64 * h;
            y = low_pass_foh(y, t0, t0 + h, h, tau);
        }
        let t = 40.0 * h;
        let exact = t - tau * (1.0 - (-t / tau).exp());
        assert!((y - exact).abs() < 1e-12, "{y} vs {exact}");
    }
}
