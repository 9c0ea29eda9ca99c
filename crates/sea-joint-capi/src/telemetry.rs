//! Everything observable about a joint, filled by one call.

use crate::error::{guard, SeaStatus};
use crate::joint::{read_joint, SeaJoint};

/// A snapshot of a joint: its clock, state, energies, energy ledger (cumulative since the last
/// reset), statistics and limit events. Angles and torques are at the joint (gearbox output).
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SeaTelemetry {
    /// Time since the last reset, s.
    pub time_s: f64,
    /// Controller ticks run since the last reset.
    pub ticks: u64,
    /// Seed of the sensor noise generator.
    pub seed: u64,
    /// Motor-side angle at the joint, rad.
    pub motor_angle_rad: f64,
    /// Motor-side velocity at the joint, rad/s.
    pub motor_velocity_rad_s: f64,
    /// Deflection `motor angle - load angle`, backlash band included, rad.
    pub deflection_rad: f64,
    /// Spring twist (the deflection less the backlash band), rad.
    pub spring_twist_rad: f64,
    /// Torque the actuator applies to the load now, N·m.
    pub load_torque_nm: f64,
    /// Winding current, A.
    pub current_a: f64,
    /// Current the controller last asked for, A.
    pub desired_current_a: f64,
    /// Whether stiction holds the motor side now.
    pub stuck: bool,
    /// Motor-side kinetic energy, J.
    pub kinetic_energy_j: f64,
    /// Elastic energy in the spring, J.
    pub spring_energy_j: f64,
    /// Magnetic energy in the winding, J.
    pub magnetic_energy_j: f64,
    /// Stored mechanical energy, kinetic plus spring, J.
    pub stored_energy_j: f64,
    /// Mechanical balance `motor work - change of stored - losses - load work`, J; zero up to
    /// round-off.
    pub mechanical_residual_j: f64,
    /// Ledger: electrical energy into the winding, J.
    pub electrical_input_j: f64,
    /// Ledger: work of the motor's electromagnetic torque on the motor side, J.
    pub motor_work_j: f64,
    /// Ledger: resistive loss in the winding, J.
    pub winding_loss_j: f64,
    /// Ledger: gear-mesh loss, J.
    pub gearbox_loss_j: f64,
    /// Ledger: motor-side friction loss, J.
    pub friction_loss_j: f64,
    /// Ledger: spring damping and hysteresis loss, J.
    pub spring_loss_j: f64,
    /// Ledger: work the actuator did on the load, J.
    pub load_work_j: f64,
    /// Ledger: all losses together, J.
    pub dissipated_j: f64,
    /// Largest |spring twist| since the reset, rad.
    pub peak_spring_twist_rad: f64,
    /// Largest |gearbox output torque| since the reset, N·m.
    pub peak_gearbox_torque_nm: f64,
    /// Largest |winding current| since the reset, A.
    pub peak_current_a: f64,
    /// RMS gearbox torque since the reset, N·m.
    pub gearbox_rms_torque_nm: f64,
    /// Regime events the integrator could not place exactly (0 in a healthy run).
    pub unresolved_events: u64,
    /// Episodes of spring twist beyond its yield angle.
    pub spring_yield_count: u32,
    /// Episodes of gearbox torque beyond its intermittent rating.
    pub gearbox_overload_count: u32,
    /// Episodes of gearbox torque beyond its continuous rating.
    pub gearbox_continuous_count: u32,
    /// Episodes of current saturation: the controller's request clamped at the current limit,
    /// or (PWM drive) the winding current above it; one episode however long it lasts.
    pub current_saturation_count: u32,
    /// Episodes of supply-voltage saturation: the PWM duty clamped, or (ideal current drive)
    /// the voltage the winding needs above the supply.
    pub voltage_saturation_count: u32,
    /// Total time above the gearbox's intermittent rating, s.
    pub gearbox_overload_time_s: f64,
    /// Largest |spring twist| / yield angle seen (above 1: the spring yielded).
    pub spring_yield_peak_ratio: f64,
    /// Largest |gearbox torque| / intermittent rating seen.
    pub gearbox_overload_peak_ratio: f64,
}

impl SeaTelemetry {
    /// The snapshot of a Rust joint.
    pub fn of(j: &sea_core::SeaJoint) -> Self {
        let e = j.energy();
        let s = j.stats();
        let ev = j.events();
        Self {
            time_s: j.time_s(),
            ticks: j.ticks(),
            seed: j.seed(),
            motor_angle_rad: j.motor_angle_rad(),
            motor_velocity_rad_s: j.motor_velocity_rad_s(),
            deflection_rad: j.deflection_rad(),
            spring_twist_rad: j.spring_twist_rad(),
            load_torque_nm: j.load_torque_nm(),
            current_a: j.current_a(),
            desired_current_a: j.desired_current_a(),
            stuck: j.is_stuck(),
            kinetic_energy_j: j.kinetic_energy_j(),
            spring_energy_j: j.spring_energy_j(),
            magnetic_energy_j: j.magnetic_energy_j(),
            stored_energy_j: j.stored_energy_j(),
            mechanical_residual_j: j.mechanical_residual_j(),
            electrical_input_j: e.electrical_input_j,
            motor_work_j: e.motor_work_j,
            winding_loss_j: e.winding_loss_j,
            gearbox_loss_j: e.gearbox_loss_j,
            friction_loss_j: e.friction_loss_j,
            spring_loss_j: e.spring_loss_j,
            load_work_j: e.load_work_j,
            dissipated_j: e.dissipated_j(),
            peak_spring_twist_rad: s.peak_spring_twist_rad,
            peak_gearbox_torque_nm: s.peak_gearbox_torque_nm,
            peak_current_a: s.peak_current_a,
            gearbox_rms_torque_nm: s.gearbox_rms_torque_nm(),
            unresolved_events: s.unresolved_events,
            spring_yield_count: ev.spring_yield.count,
            gearbox_overload_count: ev.gearbox_overload.count,
            gearbox_continuous_count: ev.gearbox_continuous.count,
            current_saturation_count: ev.current_saturation.count,
            voltage_saturation_count: ev.voltage_saturation.count,
            gearbox_overload_time_s: ev.gearbox_overload.time_over_s,
            spring_yield_peak_ratio: ev.spring_yield.peak_ratio,
            gearbox_overload_peak_ratio: ev.gearbox_overload.peak_ratio,
        }
    }
}

/// Fills `*out` with everything observable about `joint` now.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_telemetry(
    joint: *const SeaJoint,
    out: *mut SeaTelemetry,
) -> SeaStatus {
    guard("sea_joint_telemetry", || {
        // SAFETY: the function's contract is `read_joint`'s.
        unsafe { read_joint(joint, out, "out", SeaTelemetry::of) }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::sea_joint_command_torque;
    use crate::joint::sea_joint_free;
    use crate::joint::tests::{preset_joint, run};

    #[test]
    fn telemetry_reports_the_joint() {
        let j = preset_joint(3);
        let mut t = SeaTelemetry::default();
        // SAFETY: live handle, writable out; freed once.
        unsafe {
            sea_joint_command_torque(j, 1.0);
            run(j, 500);
            assert_eq!(sea_joint_telemetry(j, &mut t), SeaStatus::SEA_OK);
            assert_eq!(t, SeaTelemetry::of(&(*j).inner));
            assert!((t.time_s - 0.5).abs() < 1e-9, "{}", t.time_s);
            assert!(t.ticks >= 499, "{}", t.ticks);
            assert_eq!(t.seed, 3);
            assert!(t.electrical_input_j > 0.0);
            assert!(t.peak_gearbox_torque_nm > 0.0);
            let sum = t.kinetic_energy_j + t.spring_energy_j;
            assert!((t.stored_energy_j - sum).abs() <= 1e-12 * sum.abs().max(1e-12));
            assert_eq!(
                sea_joint_telemetry(j, std::ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_telemetry(std::ptr::null(), &mut t),
                SeaStatus::SEA_ERR_NULL
            );
            sea_joint_free(j);
        }
    }
}
