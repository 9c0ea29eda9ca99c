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

/// The exponentials of one sub-step length `h` for the winding's exact update.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Decay {
    /// The sub-step length they belong to, s.
    h: f64,
    /// `x = h·R/L`.
    x: f64,
    /// `1 − e^{−x}`.
    one_minus: f64,
    /// `e^{−x}`.
    decay: f64,
}

impl Decay {
    fn new(h: f64, tau: f64) -> Self {
        let x = h / tau;
        // 1 − e^{−x} via expm1 when x is small, where the subtraction would lose digits.
        let one_minus = if x < 1e-3 {
            -(-x).exp_m1()
        } else {
            1.0 - (-x).exp()
        };
        Self {
            h,
            x,
            one_minus,
            decay: 1.0 - one_minus,
        }
    }
}

/// The winding current, integrated exactly for a voltage held over the sub-step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Winding {
    r: f64,
    l: f64,
    ke: f64,
    /// The exponentials for the joint's regular sub-step (`SubstepGrid`) and for the last
    /// other length: a pure function of `h`, kept so the regular sub-step never recomputes
    /// them.
    grid: Decay,
    last: Decay,
    /// Winding current, A.
    pub current_a: f64,
}

impl Winding {
    /// A winding at zero current whose regular sub-step is `grid_h` (s).
    pub(crate) fn new(m: &MotorParams, grid_h: f64) -> Self {
        // R > 0 is validated; with L = 0 the update never reads its exponentials.
        let grid = Decay::new(grid_h, m.winding_inductance_h / m.winding_resistance_ohm);
        Self {
            r: m.winding_resistance_ohm,
            l: m.winding_inductance_h,
            ke: m.back_emf_v_s_per_rad,
            grid,
            last: grid,
            current_a: 0.0,
        }
    }

    /// The exponentials for a sub-step of `h`, computed only for a length not seen last.
    fn decay(&mut self, h: f64) -> Decay {
        if h == self.grid.h {
            return self.grid;
        }
        if h != self.last.h {
            self.last = Decay::new(h, self.l / self.r);
        }
        self.last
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
            let Decay {
                x,
                one_minus,
                decay,
                ..
            } = self.decay(h);
            let d = i0 - i_ss;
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

/// `x.round()` (half away from zero), bit for bit, without the libm call that `f64::round`
/// is on x86-64's baseline (no SSE4.1): the controller rounds three times a tick.
#[inline]
pub(crate) fn round_half_away(x: f64) -> f64 {
    // Integers, infinities and NaN from 2^52 up round to themselves; below, the cast truncates
    // exactly and the remainder `x − t` is exact too. No branch on the remainder: the noisy
    // readings it rounds make such a branch a coin flip.
    if x.is_nan() || x.abs() >= 4_503_599_627_370_496.0 {
        return x;
    }
    let t = x as i64 as f64;
    let r = x - t;
    let up = f64::from(u8::from(r >= 0.5)) - f64::from(u8::from(r <= -0.5));
    // A result of zero keeps the sign of `x` (−0.3 rounds to −0, as `f64::round` does); any
    // other result has it already.
    (t + up).copysign(x)
}

/// A converter of `bits` over ±`full_scale` (0 bits = unquantised), saturating; its step is
/// computed once (the controller quantises three times a tick).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Quantiser {
    full_scale: f64,
    /// Codes on each side, `2^(bits−1)` (0 when unquantised).
    half: f64,
    /// One code's step, `full_scale / half`.
    lsb: f64,
}

impl Quantiser {
    #[inline]
    pub(crate) fn new(full_scale: f64, bits: u32) -> Self {
        let half = if bits == 0 {
            0.0
        } else {
            f64::from(1u32 << (bits - 1))
        };
        Self {
            full_scale,
            half,
            lsb: if bits == 0 { 0.0 } else { full_scale / half },
        }
    }

    /// `x` quantised.
    #[inline]
    pub(crate) fn apply(&self, x: f64) -> f64 {
        if self.half == 0.0 {
            return x.clamp(-self.full_scale, self.full_scale);
        }
        round_half_away(x / self.lsb).clamp(-self.half, self.half - 1.0) * self.lsb
    }
}

/// Quantises `x` to `bits` over ±`full_scale` (0 bits = unquantised), saturating.
#[cfg(test)]
pub(crate) fn quantise(x: f64, full_scale: f64, bits: u32) -> f64 {
    Quantiser::new(full_scale, bits).apply(x)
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
            let i_q = Quantiser::new(m.current_limit_a, current_command_bits).apply(i_desired);
            let v = model_resistance_ohm * i_q + model_back_emf_v_s_per_rad * omega_rotor_estimate;
            // Duty is magnitude only; direction is a separate bit (section 5.7).
            let steps = f64::from((1u32 << pwm_bits) - 1);
            let raw = round_half_away(v.abs() / m.supply_voltage_v * steps);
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
        let mut w = Winding::new(&m, 1e-5);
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
    fn rounding_without_libm_is_f64_round_bit_for_bit() {
        let mut x: f64 = 1e-3;
        let mut cases = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            2.5,
            -2.5,
            0.49999999999999994,
            -0.49999999999999994,
            4503599627370495.5,
            4503599627370496.0,
            9.1e18,
            -9.3e18,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN_POSITIVE,
        ];
        while x < 1e17 {
            for d in [0.0, 0.5, -0.5, 0.25, 1e-9] {
                cases.extend([x + d, -x - d, x.next_up(), (-x).next_down()]);
            }
            x *= 1.37;
        }
        for c in cases {
            assert_eq!(round_half_away(c).to_bits(), c.round().to_bits(), "{c:e}");
        }
        assert!(round_half_away(f64::NAN).is_nan());
    }

    #[test]
    fn quantiser_saturates_and_rounds() {
        assert!((quantise(10.0, 1.0, 8) - 127.0 / 128.0).abs() < 1e-15);
        assert!((quantise(-10.0, 1.0, 8) + 1.0).abs() < 1e-15);
        assert!((quantise(0.3, 1.0, 0) - 0.3).abs() < 1e-15);
    }
}
