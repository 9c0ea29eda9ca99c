//! Per-joint metrics: shock loads against the spring's and the gearbox's limits, saturation, and
//! the passivity observer.

use sea_joint::SeaJoint;
use serde::{Deserialize, Serialize};

/// Running record of a joint's passivity observer.
#[derive(Debug, Clone, Copy, Default)]
pub struct JointTrace {
    peak_energy_to_world_j: f64,
}

impl JointTrace {
    /// Observes the joint after a step.
    pub fn observe(&mut self, joint: &SeaJoint) {
        self.peak_energy_to_world_j = self.peak_energy_to_world_j.max(joint.energy().load_work_j);
    }

    /// The metrics of `joint` at the end of a run.
    pub fn metrics(&self, name: &str, joint: &SeaJoint) -> JointMetrics {
        let p = joint.params();
        let s = joint.stats();
        let e = joint.events();
        JointMetrics {
            name: name.to_string(),
            peak_spring_twist_rad: s.peak_spring_twist_rad,
            yield_ratio: s.peak_spring_twist_rad / p.spring.yield_angle_rad,
            yield_events: e.spring_yield.count,
            peak_gearbox_torque_nm: s.peak_gearbox_torque_nm,
            gearbox_rating_ratio: s.peak_gearbox_torque_nm / p.gearbox.intermittent_torque_nm,
            gearbox_overload_events: e.gearbox_overload.count,
            gearbox_rms_torque_nm: s.gearbox_rms_torque_nm(),
            continuous_rating_ratio: s.gearbox_rms_torque_nm() / p.gearbox.continuous_torque_nm,
            current_saturation_s: e.current_saturation.time_over_s,
            voltage_saturation_s: e.voltage_saturation.time_over_s,
            energy_to_world_j: joint.energy().load_work_j,
            peak_energy_to_world_j: self.peak_energy_to_world_j,
            dissipated_j: joint.energy().dissipated_j(),
        }
    }
}

/// What one joint went through.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointMetrics {
    /// Joint name.
    pub name: String,
    /// Largest spring twist, rad.
    pub peak_spring_twist_rad: f64,
    /// Peak twist over the yield angle (> 1: yielded).
    pub yield_ratio: f64,
    /// Episodes beyond yield.
    pub yield_events: u32,
    /// Largest gearbox output torque, N·m.
    pub peak_gearbox_torque_nm: f64,
    /// Peak gearbox torque over the intermittent rating (> 1: shock overload).
    pub gearbox_rating_ratio: f64,
    /// Episodes above the intermittent rating.
    pub gearbox_overload_events: u32,
    /// RMS gearbox torque over the run, N·m.
    pub gearbox_rms_torque_nm: f64,
    /// RMS torque over the continuous rating.
    pub continuous_rating_ratio: f64,
    /// Time in current saturation (the request clamped at the current limit, or the winding
    /// current above it), s.
    pub current_saturation_s: f64,
    /// Time in voltage saturation (controller ticks, one period each, whose drive needed more
    /// than the supply voltage), s.
    pub voltage_saturation_s: f64,
    /// Passivity observer: work done on the world, J (accumulated).
    pub energy_to_world_j: f64,
    /// Its peak over the run, J.
    pub peak_energy_to_world_j: f64,
    /// Energy the joint dissipated (winding, gearbox, friction, spring), J.
    pub dissipated_j: f64,
}
