//! The current- and voltage-saturation monitors report real episodes and physical peak ratios.
//!
//! Each monitor watches one signal on one clock, and this test rebuilds that signal from the
//! joint's public API, step by step, then compares the monitor with the rebuilt one:
//! - current saturation, on the mechanics' sub-step clock: the larger of the current the
//!   controller asked for at its last tick over the current limit (held until the next tick)
//!   and, with a voltage drive, the winding current over the limit. Every engine step here is
//!   one sub-step (0.1 ms: a tenth of the controller period, under `max_substep_s`), so the
//!   winding current after each step is the one the monitor saw. The commands are
//!   `MotorTorque`, whose request is the command itself: request ratio = |T| / (N·Kt·I_max).
//! - voltage saturation, on the controller's clock: the voltage the drive was asked for at the
//!   tick over the supply, rebuilt from the telemetry (the PWM drive's feedforward
//!   `R̂·i_q + K̂e·ω̂`), or from the state at the tick (an ideal current drive's `R·i + Ke·ω`).
//!
//! The bug this guards against: the current monitor mixed a per-tick flag with the sub-step
//! ratio, so a winding current that stayed above the limit counted a new episode at every
//! tick, and both saturations reported the flag's sentinel 2.0 as their peak ratio.
//!
//! Tolerances: counts exact; peak ratios to 1e-12 relative (the same quantity computed in the
//! same order, so only round-off could differ); times over the limit to 1e-9 relative (sums of
//! a few thousand steps of 0.1 ms or periods of 1 ms in another order).

use sea_joint::params::{ActuatorParams, DriveMode};
use sea_joint::{williamson1995, Command, LimitMonitor, SeaJoint};

/// Engine step, s: one sub-step of the joint.
const DT: f64 = 1e-4;

/// The monitor the test rebuilds from outside.
#[derive(Debug, Default)]
struct Rebuilt {
    count: u32,
    first_time_s: Option<f64>,
    time_over_s: f64,
    peak_ratio: f64,
    active: bool,
}

impl Rebuilt {
    fn observe(&mut self, ratio: f64, over: bool, t: f64, h: f64) {
        self.peak_ratio = self.peak_ratio.max(ratio);
        if over {
            if !self.active {
                self.count += 1;
                self.first_time_s.get_or_insert(t);
            }
            self.time_over_s += h;
        }
        self.active = over;
    }

    fn assert_matches(&self, m: &LimitMonitor, what: &str) {
        assert_eq!(
            m.count, self.count,
            "{what}: count, monitor {m:?}, rebuilt {self:?}"
        );
        assert_eq!(m.active, self.active, "{what}: active");
        let close = |a: f64, b: f64, rel: f64| (a - b).abs() <= rel * b.abs().max(1e-300);
        assert!(
            close(m.peak_ratio, self.peak_ratio, 1e-12),
            "{what}: peak ratio {} (rebuilt {})",
            m.peak_ratio,
            self.peak_ratio
        );
        assert!(
            close(m.time_over_s, self.time_over_s, 1e-9),
            "{what}: time over {} (rebuilt {})",
            m.time_over_s,
            self.time_over_s
        );
        match (m.first_time_s, self.first_time_s) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "{what}: first time {a} vs {b}"),
            (a, b) => assert_eq!(a, b, "{what}: first time"),
        }
        assert_ne!(m.peak_ratio, 2.0, "{what}: the old flag's sentinel");
    }
}

/// The drive's quantiser of the desired current (`electrics::quantise`), written out again.
fn quantise(x: f64, full_scale: f64, bits: u32) -> f64 {
    if bits == 0 {
        return x.clamp(-full_scale, full_scale);
    }
    let half = f64::from(1u32 << (bits - 1));
    let lsb = full_scale / half;
    (x / lsb).round().clamp(-half, half - 1.0) * lsb
}

/// What the test saw of both monitors over a run.
struct Run {
    joint: SeaJoint,
    current: Rebuilt,
    voltage: Rebuilt,
    ever_limited: bool,
}

/// Holds the load still at 0, its spring twisted to carry `holding_nm`, and commands
/// `motor_torque_nm` (before the current limit) for `seconds`, rebuilding both saturation
/// monitors as it goes.
fn held_run(p: ActuatorParams, holding_nm: f64, motor_torque_nm: f64, seconds: f64) -> Run {
    let mut j = SeaJoint::new(p.clone()).expect("valid params");
    j.reset_holding(0.0, holding_nm).expect("finite");
    j.set_command(Command::MotorTorque {
        torque_nm: motor_torque_nm,
    })
    .expect("finite");
    let period = p.controller.period_s();
    let i_max = p.motor.current_limit_a;
    let n = p.gearbox.ratio;
    let request = motor_torque_nm.abs() / p.max_motor_torque_nm();
    let (mut current, mut voltage) = (Rebuilt::default(), Rebuilt::default());
    let mut ever_limited = false;
    let steps = (seconds / DT).round() as usize;
    for k in 0..steps {
        let ticks_before = j.ticks();
        let omega_rotor_at_tick = j.motor_velocity_rad_s() * n;
        j.step(DT, 0.0, 0.0).expect("valid step");
        let t_end = (k + 1) as f64 * DT;
        let tel = *j.telemetry();
        if j.ticks() > ticks_before {
            // A tick at this step's start: the voltage the drive was asked for then.
            ever_limited |= tel.current_limited;
            let i_des = tel.current_command_a;
            let (v, saturated) = match p.motor.drive {
                DriveMode::IdealCurrent => {
                    let v = p.motor.winding_resistance_ohm * i_des
                        + p.motor.back_emf_v_s_per_rad * omega_rotor_at_tick;
                    (v, v.abs() > p.motor.supply_voltage_v)
                }
                DriveMode::VoltageFeedforward {
                    model_resistance_ohm,
                    model_back_emf_v_s_per_rad,
                    pwm_bits,
                    current_command_bits,
                } => {
                    let i_q = quantise(i_des, i_max, current_command_bits);
                    let v = model_resistance_ohm * i_q
                        + model_back_emf_v_s_per_rad * tel.motor_velocity_estimate_rad_s * n;
                    let steps = f64::from((1u32 << pwm_bits) - 1);
                    (
                        v,
                        (v.abs() / p.motor.supply_voltage_v * steps).round() > steps,
                    )
                }
            };
            voltage.observe(
                v.abs() / p.motor.supply_voltage_v,
                saturated,
                tel.time_s,
                period,
            );
        }
        let winding = match p.motor.drive {
            DriveMode::IdealCurrent => 0.0,
            DriveMode::VoltageFeedforward { .. } => j.current_a().abs() / i_max,
        };
        current.observe(
            request.max(winding),
            tel.current_limited || winding > 1.0,
            t_end,
            DT,
        );
    }
    Run {
        joint: j,
        current,
        voltage,
        ever_limited,
    }
}

/// The thesis actuator with a 30 V supply: at the current limit its stalled winding needs
/// 48 V, so the PWM saturates too.
fn low_supply(drive: DriveMode) -> ActuatorParams {
    let mut p = williamson1995();
    p.motor.supply_voltage_v = 30.0;
    p.motor.drive = drive;
    p
}

#[test]
fn a_held_overload_is_one_current_episode_at_the_requested_ratio() {
    let p = williamson1995();
    let limit = p.max_motor_torque_nm();
    let run = held_run(p, 0.0, 1.5 * limit, 0.5);
    let m = run.joint.events().current_saturation;
    run.current.assert_matches(&m, "current saturation");
    assert_eq!(m.count, 1, "one sustained overload, one episode: {m:?}");
    assert!(m.active);
    // Requested 1.5 × the limit from the first tick to the end; the winding stays below that.
    assert!((m.peak_ratio - 1.5).abs() < 1e-12, "peak {}", m.peak_ratio);
    assert!((m.time_over_s - 0.5).abs() < 1e-9, "{}", m.time_over_s);
}

#[test]
fn a_winding_current_held_over_the_limit_is_one_episode_not_one_per_tick() {
    // The feedforward over-estimates the winding resistance by half, so the winding settles
    // half again above the current asked for: 0.9 × the limit asked, never clamped, about
    // 1.35 × the limit flowing. A 96 V supply leaves the PWM clear of its limit, and the spring
    // starts twisted to about the torque the motor then holds, so the motor barely moves (a
    // wind-up from rest would swing it fast enough for the back-EMF to pull the current under
    // the limit: several real episodes).
    let mut p = williamson1995();
    p.motor.supply_voltage_v = 96.0;
    let r = p.motor.winding_resistance_ohm;
    let ke = p.motor.back_emf_v_s_per_rad;
    p.motor.drive = DriveMode::VoltageFeedforward {
        model_resistance_ohm: 1.5 * r,
        model_back_emf_v_s_per_rad: ke,
        pwm_bits: 8,
        current_command_bits: 8,
    };
    let limit = p.max_motor_torque_nm();
    let run = held_run(p, 1.35 * limit, 0.9 * limit, 0.5);
    assert!(!run.ever_limited, "the controller never clamps");
    let m = run.joint.events().current_saturation;
    run.current.assert_matches(&m, "current saturation");
    assert_eq!(m.count, 1, "one sustained overshoot, one episode: {m:?}");
    assert!(m.peak_ratio > 1.3, "{m:?}");
    assert_eq!(run.joint.events().voltage_saturation.count, 0);
}

#[test]
fn voltage_saturation_reports_the_demanded_voltage_over_the_supply() {
    let pwm = williamson1995().motor.drive;
    for drive in [pwm, DriveMode::IdealCurrent] {
        let p = low_supply(drive);
        let limit = p.max_motor_torque_nm();
        let run = held_run(p, 0.0, 1.5 * limit, 0.5);
        let m = run.joint.events().voltage_saturation;
        let what = format!("voltage saturation, {drive:?}");
        run.voltage.assert_matches(&m, &what);
        assert_eq!(
            m.count, 1,
            "{what}: one sustained saturation, one episode: {m:?}"
        );
        // The stall's 48 V asked of 30 V, and more while the motor winds the spring up.
        assert!(m.peak_ratio > 1.5, "{what}: {m:?}");
        run.current
            .assert_matches(&run.joint.events().current_saturation, &what);
    }
}

#[test]
fn the_monitors_continue_bit_for_bit_from_a_flat_state_taken_between_ticks() {
    // Mid-way between two ticks of a saturated run: what the monitor holds of the last tick's
    // request must be in the flat state.
    let p = low_supply(williamson1995().motor.drive);
    let limit = p.max_motor_torque_nm();
    let mut a = SeaJoint::new(p.clone()).expect("valid params");
    a.set_command(Command::MotorTorque {
        torque_nm: 1.5 * limit,
    })
    .expect("finite");
    for _ in 0..1005 {
        a.step(DT, 0.0, 0.0).expect("valid step");
    }
    let mut buf = vec![0.0; SeaJoint::STATE_LEN];
    a.write_state(&mut buf).expect("length");
    let mut b = SeaJoint::new(p).expect("valid params");
    b.read_state(&buf).expect("same params");
    for _ in 0..2000 {
        a.step(DT, 0.0, 0.0).expect("valid step");
        b.step(DT, 0.0, 0.0).expect("valid step");
    }
    assert_eq!(a.events(), b.events());
}
