//! Limit monitors: spring yield, gearbox shock loads, current and voltage saturation.
//!
//! Each monitor watches one ratio (|quantity| / limit) on one clock: the mechanics' sub-steps
//! or the controller's ticks. It counts how often its limit was crossed (an episode lasts as
//! long as the ratio stays over the limit, however many samples that takes), when it first and
//! last was, for how long in all, and the peak of the ratio whether or not the limit was
//! crossed. A limit is recorded, never enforced by a panic: a yielded spring keeps its linear
//! law and the report says it yielded.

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
    /// Records `ratio` = |quantity| / limit over an interval of `h` ending at `t`; the limit is
    /// crossed where the ratio is above 1.
    pub(crate) fn observe(&mut self, ratio: f64, t: f64, h: f64) {
        self.observe_crossing(ratio, ratio > 1.0, t, h);
    }

    /// [`LimitMonitor::observe`] with the crossing decided by the caller: `over` is the exact
    /// test the limit itself applies (a clamp's `|x| > limit`, a rounded PWM duty above full
    /// scale), which the rounded quotient `ratio` may not reproduce right at the limit.
    pub(crate) fn observe_crossing(&mut self, ratio: f64, over: bool, t: f64, h: f64) {
        self.note_peak(ratio, t);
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

    /// Records `ratio` at `t` for the peak only, leaving episodes and time alone: for a part of
    /// the monitored signal that is held constant over the intervals observed next, whose peak
    /// is thus known (and time-stamped) when it is set.
    pub(crate) fn note_peak(&mut self, ratio: f64, t: f64) {
        if ratio > self.peak_ratio {
            self.peak_ratio = ratio;
            self.peak_time_s = t;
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
    /// Motor current against the current limit, on the mechanics' sub-step clock. One signal:
    /// the larger of the current the controller asked for at its last tick, before its clamp,
    /// over the limit (`|request| / (N·Kt·I_max)`, held until the next tick) and, with a
    /// voltage drive, the winding current over the limit (a PWM drive has no current loop, so
    /// the winding can exceed the limit the command obeyed). Over the limit when the controller
    /// clamped or the winding current is above the limit.
    ///
    /// Folded into one monitor rather than split into two because both answer the one question
    /// a host asks (did the motor want, or carry, more than its current rating?) and an
    /// overload usually shows in both at once: split, one overload would be reported twice,
    /// and the winding half alone would break a sustained clamp into many episodes wherever
    /// the winding current dips under the limit between ticks. Sampling the held request at
    /// every sub-step, not once per tick, is what lets the two share a clock. The request's
    /// peak is noted at its tick (`peak_time_s` is then the tick's time); episodes and time
    /// over are counted per sub-step (their times are sub-step ends, as for the other sub-step
    /// monitors). What the held request adds to a sub-step is its crossing, which is
    /// [`ControllerTelemetry::current_limited`], already in the flat state: a joint restored
    /// between ticks continues this monitor bit for bit, and the layout is unchanged.
    ///
    /// [`ControllerTelemetry::current_limited`]: super::ControllerTelemetry::current_limited
    pub current_saturation: LimitMonitor,
    /// Supply voltage, on the controller's clock (each tick counted for one period): the
    /// voltage the drive was asked for at the tick over the supply voltage — a PWM drive's
    /// feedforward voltage before its duty is clamped (over the limit when the duty is), or
    /// the voltage an ideal current drive's winding would need for the commanded current at
    /// the motor's speed then (over the limit when it exceeds the supply).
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
