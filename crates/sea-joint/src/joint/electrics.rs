//! The motor winding and its drive: current from the commanded current or applied voltage.

use crate::params::{DriveMode, MotorParams};

/// What the winding did over one sub-step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct WindingStep {
    /// Mean current over the sub-step, A: the torque-producing current.
    pub mean_current_a: f64,
    /// Electrical energy drawn from the supply, J.
    pub electrical_input_j: f64,
    /// Energy dissipated in the winding resistance, J.
    pub winding_loss_j: f64,
}

/// The winding current, integrated exactly for a voltage held over the sub-step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Winding {
    r: f64,
    l: f64,
    ke: f64,
    /// Last `(h, 1 − e^{−h·R/L})`: sub-step lengths repeat.
    decay_cache: (f64, f64),
    /// Winding current, A.
    pub current_a: f64,
}

impl Winding {
    pub(crate) fn new(m: &MotorParams) -> Self {
        Self {
            r: m.winding_resistance_ohm,
            l: m.winding_inductance_h,
            ke: m.back_emf_v_s_per_rad,
            decay_cache: (0.0, 0.0),
            current_a: 0.0,
        }
    }

    /// Magnetic energy stored in the winding, J.
    pub(crate) fn magnetic_energy_j(&self) -> f64 {
        0.5 * self.l * self.current_a * self.current_a
    }

    /// Voltage the winding needs to hold current `i` at rotor speed `omega_rotor`, V.
    pub(crate) fn voltage_for(&self, i: f64, omega_rotor: f64) -> f64 {
        self.r * i + self.ke * omega_rotor
    }

    /// An ideal current amplifier: the current is `i` for the whole sub-step.
    pub(crate) fn drive_current(&mut self, i: f64, omega_rotor: f64, h: f64) -> WindingStep {
        self.current_a = i;
        let loss = self.r * i * i * h;
        WindingStep {
            mean_current_a: i,
            electrical_input_j: loss + self.ke * omega_rotor * i * h,
            winding_loss_j: loss,
        }
    }

    /// Voltage `v` held for `h` at (approximately constant) rotor speed `omega_rotor`:
    /// `L di/dt = v − R i − Ke ω` solved in closed form, so any step is stable.
    pub(crate) fn drive_voltage(&mut self, v: f64, omega_rotor: f64, h: f64) -> WindingStep {
        let i_ss = (v - self.ke * omega_rotor) / self.r;
        let i0 = self.current_a;
        let (mean, sq_integral, i1);
        if self.l <= 0.0 {
            i1 = i_ss;
            mean = i_ss;
            sq_integral = i_ss * i_ss * h;
        } else {
            let tau = self.l / self.r;
            let x = h / tau;
            let d = i0 - i_ss;
            // 1 − e^{−x} via expm1 when x is small, where the subtraction would lose digits.
            let one_minus = if x < 1e-3 {
                -(-x).exp_m1()
            } else {
                1.0 - (-x).exp()
            };
            let decay = 1.0 - one_minus;
            let one_minus2 = one_minus * (1.0 + decay);
            i1 = i_ss + d * decay;
            mean = i_ss + d * one_minus / x;
            sq_integral =
                i_ss * i_ss * h + 2.0 * i_ss * d * tau * one_minus + d * d * 0.5 * tau * one_minus2;
        }
        self.current_a = i1;
        WindingStep {
            mean_current_a: mean,
            electrical_input_j: v * mean * h,
            winding_loss_j: self.r * sq_integral,
        }
    }
}

/// The controller's side of the drive: turns a desired current into what the amplifier applies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum DriveOutput {
    /// Current for an ideal amplifier, A.
    Current(f64),
    /// Voltage for the H-bridge, V.
    Voltage(f64),
}

/// Result of the feedforward motor model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct DriveCommand {
    pub output: DriveOutput,
    /// Whether the PWM duty hit its limit.
    pub voltage_saturated: bool,
    /// PWM duty as a fraction of full scale, signed by direction (0 for a current drive).
    pub duty: f64,
}

/// Quantises `x` to `bits` over ±`full_scale` (0 bits = unquantised), saturating.
pub(crate) fn quantise(x: f64, full_scale: f64, bits: u32) -> f64 {
    if bits == 0 {
        return x.clamp(-full_scale, full_scale);
    }
    let half = f64::from(1u32 << (bits - 1));
    let lsb = full_scale / half;
    (x / lsb).round().clamp(-half, half - 1.0) * lsb
}

/// Maps a desired current (already within the current limit) to the amplifier command; with a
/// PWM drive, also the voltage its feedforward asked for before the duty was clamped, V.
pub(crate) fn drive_command(
    m: &MotorParams,
    i_desired: f64,
    omega_rotor_estimate: f64,
) -> (DriveCommand, Option<f64>) {
    match m.drive {
        DriveMode::IdealCurrent => (
            DriveCommand {
                output: DriveOutput::Current(i_desired),
                voltage_saturated: false,
                duty: 0.0,
            },
            None,
        ),
        DriveMode::VoltageFeedforward {
            model_resistance_ohm,
            model_back_emf_v_s_per_rad,
            pwm_bits,
            current_command_bits,
        } => {
            let i_q = quantise(i_desired, m.current_limit_a, current_command_bits);
            let v = model_resistance_ohm * i_q + model_back_emf_v_s_per_rad * omega_rotor_estimate;
            // Duty is magnitude only; direction is a separate bit (section 5.7).
            let steps = f64::from((1u32 << pwm_bits) - 1);
            let raw = (v.abs() / m.supply_voltage_v * steps).round();
            let saturated = raw > steps;
            let duty = raw.min(steps) / steps;
            let signed = if v < 0.0 { -duty } else { duty };
            (
                DriveCommand {
                    output: DriveOutput::Voltage(signed * m.supply_voltage_v),
                    voltage_saturated: saturated,
                    duty: signed,
                },
                Some(v),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::williamson1995;

    #[test]
    fn voltage_step_settles_to_ohms_law_and_balances_energy() {
        let m = williamson1995().motor;
        let mut w = Winding::new(&m);
        let (mut input, mut loss) = (0.0, 0.0);
        for _ in 0..1000 {
            let s = w.drive_voltage(12.0, 0.0, 1e-5);
            input += s.electrical_input_j;
            loss += s.winding_loss_j;
        }
        let i_ss = 12.0 / m.winding_resistance_ohm;
        assert!((w.current_a - i_ss).abs() < 1e-9 * i_ss);
        // Supply energy = resistive loss + stored magnetic energy (no motion).
        let residual = input - loss - w.magnetic_energy_j();
        assert!(residual.abs() < 1e-12 * input, "residual {residual}");
    }

    #[test]
    fn quantiser_saturates_and_rounds() {
        assert!((quantise(10.0, 1.0, 8) - 127.0 / 128.0).abs() < 1e-15);
        assert!((quantise(-10.0, 1.0, 8) + 1.0).abs() < 1e-15);
        assert!((quantise(0.3, 1.0, 0) - 0.3).abs() < 1e-15);
    }
}
