//! Named actuator presets, starting with the thesis's own actuator.

use crate::error::SeaError;
use crate::params::*;

/// Builds a preset's parameters.
pub type MakePreset = fn() -> ActuatorParams;

/// The named presets: adding one is its function here and a row in this table.
pub const PRESETS: &[(&str, MakePreset)] = &[("williamson1995", williamson1995)];

/// Names accepted by [`preset`], in the order of [`PRESETS`].
pub const PRESET_NAMES: &[&str] = &{
    let mut names = [""; PRESETS.len()];
    let mut i = 0;
    while i < names.len() {
        names[i] = PRESETS[i].0;
        i += 1;
    }
    names
};

/// Looks up a preset by name.
pub fn preset(name: &str) -> Result<ActuatorParams, SeaError> {
    PRESETS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, make)| make())
        .ok_or_else(|| SeaError::UnknownPreset {
            name: name.to_string(),
            known: PRESET_NAMES.join(", "),
        })
}

/// Back-EMF constant of the MicroMo 3557K, V·s/rad: 48 V over the no-load speed of 5200 rpm.
const KE_3557K: f64 = 48.0 / (5200.0 * 2.0 * std::f64::consts::PI / 60.0);
/// Winding resistance of the 3557K, Ω: 48 V over the stall current 0.177 N·m / 0.086 N·m/A.
const R_3557K: f64 = 48.0 / (0.177 / 0.086);

/// The series elastic actuator of M. Williamson, *Series Elastic Actuators*, MIT 1995.
///
/// | parameter | value | source |
/// |---|---|---|
/// | rotor inertia | 4.59e-6 kg·m² | Table 5.1 |
/// | torque constant | 0.086 N·m/A | Table 5.1 |
/// | back-EMF constant | 48 V / 544.5 rad/s = 0.0881 V·s/rad | Table 5.1 (no-load speed) |
/// | winding resistance | 48 V / 2.06 A = 23.3 Ω | Table 5.1 (stall torque / Kt) |
/// | winding inductance | 1.1 mH | **assumed**: not in the thesis; typical of a 35 mm 48 V coreless motor (L/R ≈ 47 µs, far above the loop's bandwidth) |
/// | supply | 48 V | Table 5.1, 5.7 |
/// | current limit | 2.06 A | the stall current: the most 48 V drives through the winding at rest |
/// | drive | voltage feedforward (R and back-EMF), 8-bit PWM + direction, 8-bit current word | 5.7 |
/// | gear ratio | 66 | Table 5.1 |
/// | gearbox efficiency | 0.60 forward | Table 5.1 |
/// | back-drive efficiency | 0.60 | **assumed** equal to forward: the thesis gives one figure |
/// | backlash | 0.5° = 8.7 mrad | **assumed**: not measured; Fig 5-10 shows a kink at zero twist from it |
/// | extra inertia | 0.0100 kg·m² | 6.2: identified total 0.03 kg·m² minus `N²·J_rotor` = 0.0200 |
/// | gearbox ratings | 1.8 N·m continuous, 2.4 N·m intermittent | Table 5.1 |
/// | spring stiffness | 46.3 / 45.0 N·m/rad | 5.4 |
/// | spring yield | 7.4° = 0.129 rad | 5.4 |
/// | spring damping, hysteresis | 0 | the one-piece cross spring was chosen because the composite one was lossy (5.3) |
/// | viscous friction | 0.237 N·m·s/rad | 6.2: the identified damping ζ = 0.1027 at ωn = 38.4 rad/s, `2ζωn·J` with J = 0.03 |
/// | Coulomb / static friction | 0.02 / 0.03 N·m, Stribeck 0.05 rad/s | **assumed**: the thesis blames stiction for the low-frequency lag of Fig 6-1 but gives no number |
/// | torque sensor | 20 A/D counts per N·m, 8-bit A/D over ±2.5 V, 2 kHz amplifier, 100 Hz differentiator | Fig 5-15, 5.6, 5.7 |
/// | sensor noise | 5 mV rms (¼ LSB) | **assumed** |
/// | encoder | 360 lines × 4, 16-bit counter, velocity by differencing at 250 Hz | 5.2, 5.7 |
/// | loop rate | 1 kHz | 5.6 |
/// | servo gains | K = 5.961, T_i = 0.500 s, T_d = 0.01518 s, τ = 11.86 rad/s | τ from Table 6.1; K, T_i, T_d solved from the three poles of Table 6.2 (−13.90, −65.73 ± 75.52j) with the identified plant k/J = 1475 (eq 6.1): the fixed-point gains of Table 6.1 have no stated scale |
/// | K_ff | 0.27 | 6.5 |
/// | rated output torque | 4 N·m | 5.1 |
pub fn williamson1995() -> ActuatorParams {
    ActuatorParams {
        name: "williamson1995".to_string(),
        rated_output_torque_nm: 4.0,
        motor: MotorParams {
            rotor_inertia_kg_m2: 4.59e-6,
            torque_constant_nm_per_a: 0.086,
            back_emf_v_s_per_rad: KE_3557K,
            winding_resistance_ohm: R_3557K,
            winding_inductance_h: 1.1e-3,
            supply_voltage_v: 48.0,
            current_limit_a: 0.177 / 0.086,
            drive: DriveMode::VoltageFeedforward {
                model_resistance_ohm: R_3557K,
                model_back_emf_v_s_per_rad: KE_3557K,
                pwm_bits: 8,
                current_command_bits: 8,
            },
        },
        gearbox: GearboxParams {
            ratio: 66.0,
            forward_efficiency: 0.60,
            backdrive_efficiency: 0.60,
            efficiency_blend_power_w: 1e-3,
            backlash_rad: 0.5_f64.to_radians(),
            extra_inertia_kg_m2: 0.03 - 66.0 * 66.0 * 4.59e-6,
            continuous_torque_nm: 1.8,
            intermittent_torque_nm: 2.4,
        },
        spring: SpringParams {
            stiffness_positive_nm_per_rad: 46.3,
            stiffness_negative_nm_per_rad: 45.0,
            yield_angle_rad: 0.129,
            damping_nm_s_per_rad: 0.0,
            hysteresis_nm: 0.0,
        },
        friction: FrictionParams {
            coulomb_nm: 0.02,
            stiction_nm: 0.03,
            stribeck_velocity_rad_s: 0.05,
            viscous_nm_s_per_rad: 2.0 * 0.1027 * 38.406 * 0.03,
        },
        sensors: SensorParams {
            enabled: true,
            seed: 1995,
            torque: TorqueSensorParams {
                gain_v_per_nm: 20.0 * 5.0 / 256.0,
                offset_v: 0.0,
                noise_v_rms: 0.005,
                amplifier_cutoff_hz: 2000.0,
                differentiator_cutoff_hz: 100.0,
                adc_bits: 8,
                adc_range_v: 2.5,
                derivative_adc_range_v_per_s: 200.0,
            },
            encoder: EncoderParams {
                lines_per_rev: 360,
                counts_per_line: 4,
                counter_bits: 16,
                velocity_rate_hz: 250.0,
            },
        },
        controller: ControllerParams {
            enabled: true,
            rate_hz: 1000.0,
            computation_delay_s: 0.0,
            pid: PidGains {
                kp: 5.961,
                ti_s: 0.5,
                td_s: 0.01518,
                tau_rad_s: 11.86,
                integral_enabled: true,
            },
            kff: 0.27,
            torque_second_derivative_ff: false,
            torque_ff: true,
            integral_limit_nm: 4.0,
            position: PositionLoopParams {
                kp_nm_per_rad: 20.0,
                kd_nm_s_per_rad: 1.0,
                max_torque_nm: 4.0,
            },
        },
        integrator: IntegratorParams {
            max_substep_s: 2.5e-4,
        },
    }
}

#[cfg(test)]
mod registry_tests {
    use super::*;

    #[test]
    fn every_listed_preset_resolves_and_is_valid() {
        assert_eq!(PRESET_NAMES.len(), PRESETS.len());
        for name in PRESET_NAMES {
            let p = preset(name).expect("a listed name is in the table");
            p.validate().expect("a preset is valid");
        }
        let err = preset("nonesuch").expect_err("unknown");
        assert!(err.to_string().contains("williamson1995"), "{err}");
    }
}
