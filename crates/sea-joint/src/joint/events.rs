//! Limit monitors: spring yield, gearbox shock loads, current and voltage saturation.
//!
//! Each monitor counts how often its limit was crossed, when it first and last was, for how
//! long in all, and the peak of the monitored ratio whether or not the limit was crossed. A limit
//! is recorded, never enforced by a panic: a yielded spring keeps its linear law and the report
//! says it yielded.

use serde::{Deserialize, Serialize};

/// One monitored limit.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct LimitMonitor {
    /// Number of separate episodes above the limit.
    pub count: u32,
    /// Time the first episode began, s; `None` if never.
    pub first_time_s: Option<f64>,
    /// Time the last episode began, s; `None` if never.
    pub last_time_s: Option<f64>,
    /// Total time spent above the limit, s.
    pub time_over_s: f64,
    /// Largest value of |quantity| / limit seen.
    pub peak_ratio: f64,
    /// Time of that peak, s.
    pub peak_time_s: f64,
    /// Whether the quantity is above the limit now.
    pub active: bool,
}

impl LimitMonitor {
    /// Records `ratio` = |quantity| / limit over an interval of `h` ending at `t`.
    pub(crate) fn observe(&mut self, ratio: f64, t: f64, h: f64) {
        if ratio > self.peak_ratio {
            self.peak_ratio = ratio;
            self.peak_time_s = t;
        }
        let over = ratio > 1.0;
        if over {
            if !self.active {
                self.count += 1;
                self.first_time_s.get_or_insert(t);
                self.last_time_s = Some(t);
            }
            self.time_over_s += h;
        }
        self.active = over;
    }

    /// Records a flag (saturated or not) at a controller tick, counted for one tick period.
    pub(crate) fn observe_flag(&mut self, saturated: bool, t: f64, period: f64) {
        self.observe(if saturated { 2.0 } else { 0.0 }, t, period);
        if !saturated && self.peak_ratio == 0.0 {
            self.peak_time_s = 0.0;
        }
    }
}

/// All limit monitors of a joint.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct JointEvents {
    /// Spring twist against its yield angle.
    pub spring_yield: LimitMonitor,
    /// Gearbox output torque against its intermittent rating (shock loads).
    pub gearbox_overload: LimitMonitor,
    /// Gearbox output torque against its continuous rating (instantaneous; see
    /// [`JointStats::gearbox_rms_torque_nm`] for the thermal view).
    pub gearbox_continuous: LimitMonitor,
    /// Motor current against the current limit (command clamped, or the winding current above
    /// the limit with a voltage drive).
    pub current_saturation: LimitMonitor,
    /// Supply voltage: the PWM duty clamped, or the voltage an ideal current drive would need.
    pub voltage_saturation: LimitMonitor,
}

impl JointEvents {
    /// Every monitor with its field name, in declaration order: what logs and bindings iterate
    /// over, so none is left out and a new one is added in one place.
    pub fn named(&self) -> [(&'static str, &LimitMonitor); 5] {
        [
            ("spring_yield", &self.spring_yield),
            ("gearbox_overload", &self.gearbox_overload),
            ("gearbox_continuous", &self.gearbox_continuous),
            ("current_saturation", &self.current_saturation),
            ("voltage_saturation", &self.voltage_saturation),
        ]
    }
}

/// Running statistics of a joint.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct JointStats {
    /// Largest |spring twist|, rad.
    pub peak_spring_twist_rad: f64,
    /// Largest |gearbox output torque|, N·m.
    pub peak_gearbox_torque_nm: f64,
    /// Largest |winding current|, A.
    pub peak_current_a: f64,
    /// ∫ gearbox torque² dt, N²·m²·s (for the RMS).
    pub gearbox_torque_sq_integral: f64,
    /// Simulated time, s.
    pub time_s: f64,
    /// Events the integrator gave up locating (chatter); should stay 0.
    pub unresolved_events: u64,
}

impl JointStats {
    /// RMS gearbox torque over the run, N·m: compare with the continuous rating.
    pub fn gearbox_rms_torque_nm(&self) -> f64 {
        if self.time_s > 0.0 {
            (self.gearbox_torque_sq_integral / self.time_s).sqrt()
        } else {
            0.0
        }
    }
}
