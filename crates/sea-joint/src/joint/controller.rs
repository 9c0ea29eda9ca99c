//! The embedded torque controller: what runs at each tick of its own clock.
//!
//! It mirrors the thesis's 6811 loop (section 5.7, Fig 5-17): sensed torque and its analogue
//! derivative, encoder velocity by differencing at its own slower rate, the load acceleration
//! from both, a PID servo on the torque error with a rolled-off integral, and the feedforward
//! terms of eq 3.3. The analysis module's sampled-data model discretises the same way.

use super::command::Command;
use super::sensors::SensorReading;
use super::state::{Reader, StateError, Writer};
use crate::params::{ActuatorParams, ControllerParams};
use serde::{Deserialize, Serialize};

/// What the controller computed at its last tick.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerTelemetry {
    /// Index of the tick (tick `k` falls at `k / rate_hz`).
    pub tick: u64,
    /// Time of the tick, s.
    pub time_s: f64,
    /// Desired output torque, N·m.
    pub desired_torque_nm: f64,
    /// Sensed output torque, N·m.
    pub sensed_torque_nm: f64,
    /// Sensed torque rate, N·m/s.
    pub sensed_torque_rate_nm_per_s: f64,
    /// Motor torque at the joint asked of the drive (after the limit), N·m.
    pub motor_torque_command_nm: f64,
    /// Desired winding current, A.
    pub current_command_a: f64,
    /// Estimated motor-side velocity at the joint, rad/s.
    pub motor_velocity_estimate_rad_s: f64,
    /// Estimated load angle, rad.
    pub load_angle_estimate_rad: f64,
    /// Estimated load velocity, rad/s.
    pub load_velocity_estimate_rad_s: f64,
    /// Estimated load acceleration, rad/s².
    pub load_acceleration_estimate_rad_s2: f64,
    /// Integral term, N·m.
    pub integral_nm: f64,
    /// Whether the motor torque command was clamped at the current limit.
    pub current_limited: bool,
    /// Signed PWM duty (voltage drive), fraction of full scale.
    pub pwm_duty: f64,
}

/// Controller state between ticks.
#[derive(Debug, Clone)]
pub(crate) struct Controller {
    p: ControllerParams,
    /// Nominal motor-side inertia the feedforward uses, kg·m².
    j: f64,
    /// Nominal stiffness the feedforward uses, N·m/rad.
    k: f64,
    /// Stiffness per twist direction and half the backlash band, for the load-angle estimate.
    k_pos: f64,
    k_neg: f64,
    half_band: f64,
    /// Sensed torque above which the band is taken to be taken up, N·m: a few noise deviations
    /// or one A/D count, and at least 0.1 % of the rated torque, so noise or a grazing contact
    /// around zero torque does not throw the estimate across the band.
    band_torque: f64,
    /// Motor torque at the joint the current limit allows, N·m.
    torque_limit: f64,
    /// N·Kt, N·m/A at the joint.
    torque_per_amp: f64,
    integ_a: f64,
    integ_b: f64,
    q: f64,
    vel_period: f64,
    next_vel_time: f64,
    last_vel_time: f64,
    last_vel_angle: f64,
    motor_vel: f64,
    last_load_vel: f64,
    load_acc: f64,
    td_prev: [f64; 2],
    pub(crate) telemetry: ControllerTelemetry,
}

impl Controller {
    pub(crate) fn new(p: &ActuatorParams, initial_motor_angle: f64) -> Self {
        let c = p.controller.clone();
        let period = c.period_s();
        let (a, b) = if c.pid.tau_rad_s > 0.0 {
            let a = (-c.pid.tau_rad_s * period).exp();
            (a, (1.0 - a) / (c.pid.tau_rad_s * c.pid.ti_s))
        } else {
            (1.0, period / c.pid.ti_s)
        };
        let vel_period = 1.0 / p.sensors.encoder.velocity_rate_hz;
        Self {
            j: p.reflected_inertia_kg_m2(),
            k: p.spring.mean_stiffness_nm_per_rad(),
            k_pos: p.spring.stiffness_positive_nm_per_rad,
            k_neg: p.spring.stiffness_negative_nm_per_rad,
            half_band: 0.5 * p.gearbox.backlash_rad,
            band_torque: {
                let t = &p.sensors.torque;
                let floor = 1e-3 * p.rated_output_torque_nm;
                if p.sensors.enabled {
                    let lsb = if t.adc_bits > 0 {
                        2.0 * t.adc_range_v / f64::from(1u32 << t.adc_bits)
                    } else {
                        0.0
                    };
                    (lsb.max(4.0 * t.noise_v_rms) / t.gain_v_per_nm).max(floor)
                } else {
                    floor
                }
            },
            torque_limit: p.max_motor_torque_nm(),
            torque_per_amp: p.gearbox.ratio * p.motor.torque_constant_nm_per_a,
            integ_a: a,
            integ_b: b,
            q: 0.0,
            vel_period,
            next_vel_time: vel_period,
            last_vel_time: 0.0,
            last_vel_angle: initial_motor_angle,
            motor_vel: 0.0,
            last_load_vel: 0.0,
            load_acc: 0.0,
            td_prev: [0.0; 2],
            telemetry: ControllerTelemetry::default(),
            p: c,
        }
    }

    /// Writes the controller's state (flat state, see `state.rs`).
    pub(crate) fn save(&self, w: &mut Writer<'_>) {
        for x in [
            self.q,
            self.next_vel_time,
            self.last_vel_time,
            self.last_vel_angle,
            self.motor_vel,
            self.last_load_vel,
            self.load_acc,
            self.td_prev[0],
            self.td_prev[1],
        ] {
            w.f64(x);
        }
        let t = &self.telemetry;
        w.u64(t.tick);
        for x in [
            t.time_s,
            t.desired_torque_nm,
            t.sensed_torque_nm,
            t.sensed_torque_rate_nm_per_s,
            t.motor_torque_command_nm,
            t.current_command_a,
            t.motor_velocity_estimate_rad_s,
            t.load_angle_estimate_rad,
            t.load_velocity_estimate_rad_s,
            t.load_acceleration_estimate_rad_s2,
            t.integral_nm,
        ] {
            w.f64(x);
        }
        w.bool(t.current_limited);
        w.f64(t.pwm_duty);
    }

    /// Reads what [`Controller::save`] wrote.
    pub(crate) fn load(&mut self, r: &mut Reader<'_>) -> Result<(), StateError> {
        self.q = r.f64("controller integral state")?;
        self.next_vel_time = r.f64("controller next velocity sample")?;
        self.last_vel_time = r.f64("controller last velocity sample")?;
        self.last_vel_angle = r.f64("controller last velocity angle")?;
        self.motor_vel = r.f64("controller motor velocity")?;
        self.last_load_vel = r.f64("controller last load velocity")?;
        self.load_acc = r.f64("controller load acceleration")?;
        self.td_prev[0] = r.f64("controller desired torque history")?;
        self.td_prev[1] = r.f64("controller desired torque history")?;
        let t = &mut self.telemetry;
        t.tick = r.u64("telemetry tick")?;
        for (x, name) in [
            (&mut t.time_s, "telemetry.time_s"),
            (&mut t.desired_torque_nm, "telemetry.desired_torque_nm"),
            (&mut t.sensed_torque_nm, "telemetry.sensed_torque_nm"),
            (
                &mut t.sensed_torque_rate_nm_per_s,
                "telemetry.sensed_torque_rate_nm_per_s",
            ),
            (
                &mut t.motor_torque_command_nm,
                "telemetry.motor_torque_command_nm",
            ),
            (&mut t.current_command_a, "telemetry.current_command_a"),
            (
                &mut t.motor_velocity_estimate_rad_s,
                "telemetry.motor_velocity_estimate_rad_s",
            ),
            (
                &mut t.load_angle_estimate_rad,
                "telemetry.load_angle_estimate_rad",
            ),
            (
                &mut t.load_velocity_estimate_rad_s,
                "telemetry.load_velocity_estimate_rad_s",
            ),
            (
                &mut t.load_acceleration_estimate_rad_s2,
                "telemetry.load_acceleration_estimate_rad_s2",
            ),
            (&mut t.integral_nm, "telemetry.integral_nm"),
        ] {
            *x = r.f64(name)?;
        }
        t.current_limited = r.bool("telemetry.current_limited")?;
        t.pwm_duty = r.f64("telemetry.pwm_duty")?;
        Ok(())
    }

    /// When the encoder's next velocity sample falls, s.
    pub(crate) fn next_velocity_sample_s(&self) -> f64 {
        self.next_vel_time
    }

    /// Whether the encoder's next velocity sample is within two of its periods (plus one
    /// controller period) of `time_s`: otherwise the catch-up loop of the next tick would run
    /// for as long as the gap.
    pub(crate) fn velocity_clock_near(&self, time_s: f64, period: f64) -> bool {
        (self.next_vel_time - time_s).abs() <= 2.0 * self.vel_period + period
    }

    /// One tick at time `t`: returns the desired winding current (after the current limit), A,
    /// and the current asked for before that limit over the limit, `|u| / (N·Kt·I_max)`
    /// ([`ControllerTelemetry::current_limited`] is the exact test `|u| > N·Kt·I_max`, which
    /// this rounded quotient may miss right at the limit).
    pub(crate) fn tick(
        &mut self,
        tick: u64,
        t: f64,
        r: &SensorReading,
        cmd: &Command,
    ) -> (f64, f64) {
        let period = self.p.period_s();
        // Encoder velocity by differencing at its own (slower) rate, held in between.
        let vel_updated = t + 1e-9 * period >= self.next_vel_time;
        if vel_updated {
            let dt = t - self.last_vel_time;
            if dt > 0.0 {
                self.motor_vel = (r.motor_angle_rad - self.last_vel_angle) / dt;
            }
            self.last_vel_time = t;
            self.last_vel_angle = r.motor_angle_rad;
            while self.next_vel_time <= t + 1e-9 * period {
                self.next_vel_time += self.vel_period;
            }
        }
        // θ_l = θ_m − deflection(T), inverting the nominal spring law with its backlash band
        // (a loaded spring has taken up the band on the side the torque acts); near zero torque
        // the load may sit anywhere in the band, and the estimate moves through the band's
        // middle as the sensed torque crosses ±band_torque.
        // θ̇_l = θ̇_m − Ṫ/k; θ̈_l by differencing θ̇_l at the velocity rate.
        let sensed = r.torque_nm;
        let k = if sensed >= 0.0 {
            self.k_pos
        } else {
            self.k_neg
        };
        let deflection = sensed / k + self.half_band * (sensed / self.band_torque).clamp(-1.0, 1.0);
        let load_angle = r.motor_angle_rad - deflection;
        let load_vel = self.motor_vel - r.torque_rate_nm_per_s / self.k;
        if vel_updated {
            self.load_acc = (load_vel - self.last_load_vel) / self.vel_period;
            self.last_load_vel = load_vel;
        }

        let mut tel = ControllerTelemetry {
            tick,
            time_s: t,
            sensed_torque_nm: r.torque_nm,
            sensed_torque_rate_nm_per_s: r.torque_rate_nm_per_s,
            motor_velocity_estimate_rad_s: self.motor_vel,
            load_angle_estimate_rad: load_angle,
            load_velocity_estimate_rad_s: load_vel,
            load_acceleration_estimate_rad_s2: self.load_acc,
            ..ControllerTelemetry::default()
        };

        let cmd = if self.p.enabled { cmd } else { &Command::Off };
        let desired = match *cmd {
            Command::Off => None,
            Command::MotorTorque { torque_nm } => Some((torque_nm, false)),
            Command::Torque { torque_nm } => Some((torque_nm, true)),
            Command::Impedance {
                stiffness_nm_per_rad,
                damping_nm_s_per_rad,
                equilibrium_rad,
                bias_nm,
            } => Some((
                -stiffness_nm_per_rad * (load_angle - equilibrium_rad)
                    - damping_nm_s_per_rad * load_vel
                    + bias_nm,
                true,
            )),
            Command::Position {
                target_rad,
                velocity_rad_s,
                feedforward_nm,
            } => {
                let pl = &self.p.position;
                let t_d = pl.kp_nm_per_rad * (target_rad - load_angle)
                    + pl.kd_nm_s_per_rad * (velocity_rad_s - load_vel)
                    + feedforward_nm;
                Some((t_d.clamp(-pl.max_torque_nm, pl.max_torque_nm), true))
            }
        };

        let u = match desired {
            None => {
                self.q = 0.0;
                0.0
            }
            Some((torque, false)) => {
                self.q = 0.0;
                tel.desired_torque_nm = torque;
                torque
            }
            Some((t_d, true)) => {
                tel.desired_torque_nm = t_d;
                let g = &self.p.pid;
                let e = t_d - r.torque_nm;
                let integral = if g.integral_enabled {
                    g.kp * self.q
                } else {
                    0.0
                };
                let servo = g.kp * e + integral - g.kp * g.td_s * r.torque_rate_nm_per_s;
                let mut ff = if self.p.torque_ff { t_d } else { 0.0 };
                ff += self.p.kff * self.j * self.load_acc;
                if self.p.torque_second_derivative_ff {
                    let tdd = (t_d - 2.0 * self.td_prev[0] + self.td_prev[1]) / (period * period);
                    ff += self.j / self.k * tdd;
                }
                self.td_prev = [t_d, self.td_prev[0]];
                let raw = ff + servo;
                let saturated = raw.abs() > self.torque_limit;
                // Anti-windup: hold the integral while the output is pinned in the error's
                // direction, and bound its contribution.
                if g.integral_enabled && !(saturated && e * raw > 0.0) {
                    self.q = self.integ_a * self.q + self.integ_b * e;
                    let q_max = self.p.integral_limit_nm / g.kp.max(f64::MIN_POSITIVE);
                    self.q = self.q.clamp(-q_max, q_max);
                }
                tel.integral_nm = integral;
                raw
            }
        };
        let limited = u.clamp(-self.torque_limit, self.torque_limit);
        tel.current_limited = u.abs() > self.torque_limit;
        tel.motor_torque_command_nm = limited;
        tel.current_command_a = limited / self.torque_per_amp;
        self.telemetry = tel;
        (tel.current_command_a, u.abs() / self.torque_limit)
    }
}
