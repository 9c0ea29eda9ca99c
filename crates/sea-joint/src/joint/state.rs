//! The joint's whole mutable state as a flat `f64` array, for hosts that save, restore and
//! copy joints (MuJoCo's `plugin_state`, a Python `SeaBank`, checkpoints).
//!
//! The layout is fixed ([`SeaJoint::STATE_LEN`] values whatever the parameters): a header
//! (magic number, layout version, a digest of the parameters), then every component's state.
//! Integers (the noise generator's words, the tick counter, encoder counts) are stored as two
//! exact 32-bit halves, so no value depends on a NaN payload surviving the host's copies;
//! booleans as 0 or 1; an `Option` as a flag and a value. Reading checks all of it and refuses
//! a state of other parameters, a value out of range, or one that would make the next step
//! loop for ever, naming the field.

use super::electrics::{DriveCommand, DriveOutput};
use super::{Command, LimitMonitor, SeaJoint};
use crate::params::ActuatorParams;

/// First value of every flat state.
const MAGIC: f64 = 5_340_001.0;
/// Layout version; bumped whenever the layout changes.
const VERSION: f64 = 1.0;
/// The latest clock a state may hold, s (31 years): far from where `f64` time stops resolving
/// the joint's sub-steps (at 1e9 s one float step is 1.2e-7 s).
const MAX_TIME_S: f64 = 1e9;

/// Why a flat state was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StateError {
    /// The buffer has the wrong length.
    #[error("state has {got} values, a SeaJoint state has {expected}")]
    Length {
        /// The buffer's length.
        got: usize,
        /// [`SeaJoint::STATE_LEN`].
        expected: usize,
    },
    /// The header is not that of a joint state of this layout version.
    #[error("not a SeaJoint state of layout version {VERSION}: value {index} is {value}")]
    Header {
        /// Index of the value.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// The state was written by a joint with other parameters.
    #[error(
        "state belongs to a joint with other actuator parameters (digest {found:#018x}, this \
         joint's {expected:#018x})"
    )]
    OtherParams {
        /// The digest in the state.
        found: u64,
        /// This joint's.
        expected: u64,
    },
    /// A value out of its range.
    #[error("state value {index} (`{field}`) = {value}: {rule}")]
    Value {
        /// Index of the value.
        index: usize,
        /// The field it holds.
        field: &'static str,
        /// The value.
        value: f64,
        /// What it must be.
        rule: &'static str,
    },
}

/// Digest of the parameters (FNV-1a over their TOML form), without the noise seed: the seed is
/// each joint's own and travels in the state. (It also could not be written as TOML above
/// `i64::MAX`, which would leave an empty string to digest.)
pub(crate) fn fingerprint(params: &ActuatorParams) -> u64 {
    let mut p = params.clone();
    p.sensors.seed = 0;
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in p.to_toml_string().bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Appends values to a flat state (or only counts them when it has no buffer).
pub(crate) struct Writer<'a> {
    buf: Option<&'a mut [f64]>,
    pos: usize,
}

impl Writer<'_> {
    pub(crate) fn f64(&mut self, x: f64) {
        if let Some(b) = self.buf.as_deref_mut() {
            b[self.pos] = x;
        }
        self.pos += 1;
    }

    pub(crate) fn u64(&mut self, x: u64) {
        self.f64((x >> 32) as f64);
        self.f64((x & 0xffff_ffff) as f64);
    }

    pub(crate) fn bool(&mut self, x: bool) {
        self.f64(if x { 1.0 } else { 0.0 });
    }

    pub(crate) fn opt(&mut self, x: Option<f64>) {
        self.bool(x.is_some());
        self.f64(x.unwrap_or(0.0));
    }
}

/// Reads values of a flat state back, checking each.
pub(crate) struct Reader<'a> {
    buf: &'a [f64],
    pos: usize,
}

impl Reader<'_> {
    fn next(&mut self) -> (usize, f64) {
        let i = self.pos;
        self.pos += 1;
        (i, self.buf[i])
    }

    fn refuse(index: usize, field: &'static str, value: f64, rule: &'static str) -> StateError {
        StateError::Value {
            index,
            field,
            value,
            rule,
        }
    }

    /// A finite value.
    pub(crate) fn f64(&mut self, field: &'static str) -> Result<f64, StateError> {
        let (i, x) = self.next();
        if x.is_finite() {
            Ok(x)
        } else {
            Err(Self::refuse(i, field, x, "must be finite"))
        }
    }

    fn half(&mut self, field: &'static str) -> Result<u64, StateError> {
        let (i, x) = self.next();
        if (0.0..4_294_967_296.0).contains(&x) && x.fract() == 0.0 {
            Ok(x as u64)
        } else {
            Err(Self::refuse(
                i,
                field,
                x,
                "must be an integer half word in [0, 2^32)",
            ))
        }
    }

    pub(crate) fn u64(&mut self, field: &'static str) -> Result<u64, StateError> {
        let hi = self.half(field)?;
        let lo = self.half(field)?;
        Ok((hi << 32) | lo)
    }

    pub(crate) fn bool(&mut self, field: &'static str) -> Result<bool, StateError> {
        let (i, x) = self.next();
        match x {
            0.0 => Ok(false),
            1.0 => Ok(true),
            _ => Err(Self::refuse(i, field, x, "must be 0 or 1")),
        }
    }

    pub(crate) fn opt(&mut self, field: &'static str) -> Result<Option<f64>, StateError> {
        let some = self.bool(field)?;
        let x = self.f64(field)?;
        Ok(some.then_some(x))
    }

    /// A code in `0..n`.
    pub(crate) fn code(&mut self, field: &'static str, n: u32) -> Result<u32, StateError> {
        let (i, x) = self.next();
        if (0.0..f64::from(n)).contains(&x) && x.fract() == 0.0 {
            Ok(x as u32)
        } else {
            Err(Self::refuse(i, field, x, "is not a known code"))
        }
    }

    /// Index of the next value (for errors found after reading a group of values).
    pub(crate) fn position(&self) -> usize {
        self.pos
    }
}

impl SeaJoint {
    /// Length of the flat state ([`SeaJoint::write_state`]), the same for every joint.
    pub const STATE_LEN: usize = 141;

    /// [`SeaJoint::STATE_LEN`].
    pub fn state_len(&self) -> usize {
        Self::STATE_LEN
    }

    /// Writes the joint's whole mutable state into `out` (exactly [`SeaJoint::STATE_LEN`]
    /// values): restored into a joint built with the same parameters, it continues bit for bit
    /// as this one would, coupled steps included. The parameters themselves are not in it.
    pub fn write_state(&self, out: &mut [f64]) -> Result<(), StateError> {
        if out.len() != Self::STATE_LEN {
            return Err(StateError::Length {
                got: out.len(),
                expected: Self::STATE_LEN,
            });
        }
        let mut w = Writer {
            buf: Some(out),
            pos: 0,
        };
        self.save(&mut w);
        debug_assert_eq!(w.pos, Self::STATE_LEN);
        Ok(())
    }

    /// Restores a state written by [`SeaJoint::write_state`] of a joint with the same
    /// parameters. Refuses (and leaves the joint as it was) a buffer of the wrong length, a
    /// state of other parameters, or a value out of range, naming it.
    pub fn read_state(&mut self, src: &[f64]) -> Result<(), StateError> {
        if src.len() != Self::STATE_LEN {
            return Err(StateError::Length {
                got: src.len(),
                expected: Self::STATE_LEN,
            });
        }
        for (index, expected) in [(0, MAGIC), (1, VERSION)] {
            if src[index] != expected {
                return Err(StateError::Header {
                    index,
                    value: src[index],
                });
            }
        }
        let mut r = Reader { buf: src, pos: 2 };
        let found = r.u64("params digest")?;
        if found != self.fingerprint {
            return Err(StateError::OtherParams {
                found,
                expected: self.fingerprint,
            });
        }
        let mut next = self.clone();
        next.load(&mut r)?;
        debug_assert_eq!(r.pos, Self::STATE_LEN);
        *self = next;
        Ok(())
    }

    /// The number of values [`SeaJoint::save`] writes (checked against `STATE_LEN` in tests).
    #[cfg(test)]
    fn counted_state_len(&self) -> usize {
        let mut w = Writer { buf: None, pos: 0 };
        self.save(&mut w);
        w.pos
    }
}

impl SeaJoint {
    /// Writes every mutable field, in the layout's order.
    fn save(&self, w: &mut Writer<'_>) {
        w.f64(MAGIC);
        w.f64(VERSION);
        w.u64(self.fingerprint);
        w.u64(self.seed);
        w.f64(self.state.theta);
        w.f64(self.state.omega);
        w.bool(self.state.stuck);
        save_rotation(w, self.mech.rotation_cache);
        w.f64(self.winding.current_a);
        self.sensors.save(w);
        self.controller.save(w);
        save_command(w, &self.command);
        w.f64(self.time_s);
        w.u64(self.next_tick);
        save_drive(w, &self.drive);
        w.bool(self.pending.is_some());
        let (at, pending) = self.pending.unwrap_or((0.0, self.drive));
        w.f64(at);
        save_drive(w, &pending);
        w.f64(self.desired_current);
        w.f64(self.load_angle);
        w.f64(self.load_velocity);
        for (_, x) in self.energy.named() {
            w.f64(x);
        }
        w.f64(self.initial_stored_j);
        let ev = &self.events;
        for m in [
            &ev.spring_yield,
            &ev.gearbox_overload,
            &ev.gearbox_continuous,
            &ev.current_saturation,
            &ev.voltage_saturation,
        ] {
            save_monitor(w, m);
        }
        let s = &self.stats;
        for x in [
            s.peak_spring_twist_rad,
            s.peak_gearbox_torque_nm,
            s.peak_current_a,
            s.gearbox_torque_sq_integral,
            s.time_s,
        ] {
            w.f64(x);
        }
        w.u64(s.unresolved_events);
        save_rotation(w, self.coupling.mech.rotation_cache);
        w.bool(self.coupling.slope.is_some());
        let (slope_dt, slope) = self.coupling.slope.unwrap_or((0.0, 0.0));
        w.f64(slope_dt);
        w.f64(slope);
        w.bool(self.coupling_stale);
    }

    /// Reads every mutable field after the header and digest; `self` is a scratch copy.
    fn load(&mut self, r: &mut Reader<'_>) -> Result<(), StateError> {
        self.seed = r.u64("seed")?;
        self.state.theta = r.f64("motor angle")?;
        self.state.omega = r.f64("motor velocity")?;
        self.state.stuck = r.bool("stiction holds")?;
        self.mech.rotation_cache = load_rotation(r, "joint rotation cache")?;
        self.winding.current_a = r.f64("winding current")?;
        self.sensors.load(r)?;
        // The controller's next velocity sample is its second value.
        let vel_at = r.position() + 1;
        self.controller.load(r)?;
        self.command = load_command(r)?;
        let time_at = r.position();
        self.time_s = r.f64("time")?;
        self.next_tick = r.u64("next controller tick")?;
        self.drive = load_drive(r)?;
        let has_pending = r.bool("pending drive command")?;
        let at = r.f64("pending drive command time")?;
        let pending = load_drive(r)?;
        self.pending = has_pending.then_some((at, pending));
        self.desired_current = r.f64("desired current")?;
        self.load_angle = r.f64("load angle")?;
        self.load_velocity = r.f64("load velocity")?;
        let e = &mut self.energy;
        for (x, name) in [
            (&mut e.electrical_input_j, "energy.electrical_input_j"),
            (&mut e.motor_work_j, "energy.motor_work_j"),
            (&mut e.winding_loss_j, "energy.winding_loss_j"),
            (&mut e.gearbox_loss_j, "energy.gearbox_loss_j"),
            (&mut e.friction_loss_j, "energy.friction_loss_j"),
            (&mut e.spring_loss_j, "energy.spring_loss_j"),
            (&mut e.load_work_j, "energy.load_work_j"),
        ] {
            *x = r.f64(name)?;
        }
        self.initial_stored_j = r.f64("initial stored energy")?;
        let ev = &mut self.events;
        for m in [
            &mut ev.spring_yield,
            &mut ev.gearbox_overload,
            &mut ev.gearbox_continuous,
            &mut ev.current_saturation,
            &mut ev.voltage_saturation,
        ] {
            *m = load_monitor(r)?;
        }
        let s = &mut self.stats;
        for (x, name) in [
            (&mut s.peak_spring_twist_rad, "stats.peak_spring_twist_rad"),
            (
                &mut s.peak_gearbox_torque_nm,
                "stats.peak_gearbox_torque_nm",
            ),
            (&mut s.peak_current_a, "stats.peak_current_a"),
            (
                &mut s.gearbox_torque_sq_integral,
                "stats.gearbox_torque_sq_integral",
            ),
            (&mut s.time_s, "stats.time_s"),
        ] {
            *x = r.f64(name)?;
        }
        s.unresolved_events = r.u64("stats.unresolved_events")?;
        self.coupling.mech.rotation_cache = load_rotation(r, "coupling rotation cache")?;
        let has_slope = r.bool("coupling slope known")?;
        let slope_dt = r.f64("coupling slope step")?;
        let slope = r.f64("coupling slope")?;
        self.coupling.slope = has_slope.then_some((slope_dt, slope));
        self.coupling_stale = r.bool("coupling model stale")?;

        // The step's catch-up loops run every tick between the clock and the time: a tick
        // counter far behind the clock would run them for ever. And past MAX_TIME_S a sub-step
        // may round to nothing (at 5e12 s one float step is 1e-3 s), so the loop would not move.
        let behind = self.time_s - self.next_tick as f64 * self.period;
        if !((0.0..=MAX_TIME_S).contains(&self.time_s) && behind.abs() <= 2.0 * self.period) {
            return Err(StateError::Value {
                index: time_at,
                field: "time",
                value: self.time_s,
                rule: "must be in [0, 1e9] s and within two controller periods of the next tick's time",
            });
        }
        if !self
            .controller
            .velocity_clock_near(self.time_s, self.period)
        {
            return Err(StateError::Value {
                index: vel_at,
                field: "controller next velocity sample",
                value: self.controller.next_velocity_sample_s(),
                rule: "must be within two encoder velocity periods of the joint's time",
            });
        }
        Ok(())
    }
}

/// A rotation cache `(w, dt, sin(w·dt), cos(w·dt))` is saved as `(w, dt)` and its pair rebuilt
/// on load: the same call gives the same bits, and no pair is taken on trust from outside.
fn save_rotation(w: &mut Writer<'_>, c: (f64, f64, f64, f64)) {
    w.f64(c.0);
    w.f64(c.1);
}

fn load_rotation(
    r: &mut Reader<'_>,
    field: &'static str,
) -> Result<(f64, f64, f64, f64), StateError> {
    let w = r.f64(field)?;
    let dt = r.f64(field)?;
    let (sn, cs) = (w * dt).sin_cos();
    Ok((w, dt, sn, cs))
}

fn save_command(w: &mut Writer<'_>, c: &Command) {
    let (code, v) = match *c {
        Command::Off => (0.0, [0.0; 4]),
        Command::MotorTorque { torque_nm } => (1.0, [torque_nm, 0.0, 0.0, 0.0]),
        Command::Torque { torque_nm } => (2.0, [torque_nm, 0.0, 0.0, 0.0]),
        Command::Impedance {
            stiffness_nm_per_rad,
            damping_nm_s_per_rad,
            equilibrium_rad,
            bias_nm,
        } => (
            3.0,
            [
                stiffness_nm_per_rad,
                damping_nm_s_per_rad,
                equilibrium_rad,
                bias_nm,
            ],
        ),
        Command::Position {
            target_rad,
            velocity_rad_s,
            feedforward_nm,
        } => (4.0, [target_rad, velocity_rad_s, feedforward_nm, 0.0]),
    };
    w.f64(code);
    for x in v {
        w.f64(x);
    }
}

fn load_command(r: &mut Reader<'_>) -> Result<Command, StateError> {
    let code = r.code("command mode", 5)?;
    let mut v = [0.0; 4];
    for x in &mut v {
        *x = r.f64("command value")?;
    }
    Ok(match code {
        0 => Command::Off,
        1 => Command::MotorTorque { torque_nm: v[0] },
        2 => Command::Torque { torque_nm: v[0] },
        3 => Command::Impedance {
            stiffness_nm_per_rad: v[0],
            damping_nm_s_per_rad: v[1],
            equilibrium_rad: v[2],
            bias_nm: v[3],
        },
        _ => Command::Position {
            target_rad: v[0],
            velocity_rad_s: v[1],
            feedforward_nm: v[2],
        },
    })
}

fn save_drive(w: &mut Writer<'_>, d: &DriveCommand) {
    let (kind, value) = match d.output {
        DriveOutput::Current(i) => (0.0, i),
        DriveOutput::Voltage(v) => (1.0, v),
    };
    w.f64(kind);
    w.f64(value);
    w.bool(d.voltage_saturated);
    w.f64(d.duty);
}

fn load_drive(r: &mut Reader<'_>) -> Result<DriveCommand, StateError> {
    let kind = r.code("drive output kind", 2)?;
    let value = r.f64("drive output")?;
    Ok(DriveCommand {
        output: if kind == 0 {
            DriveOutput::Current(value)
        } else {
            DriveOutput::Voltage(value)
        },
        voltage_saturated: r.bool("drive voltage saturated")?,
        duty: r.f64("drive duty")?,
    })
}

fn save_monitor(w: &mut Writer<'_>, m: &LimitMonitor) {
    w.f64(f64::from(m.count));
    w.opt(m.first_time_s);
    w.opt(m.last_time_s);
    w.f64(m.time_over_s);
    w.f64(m.peak_ratio);
    w.f64(m.peak_time_s);
    w.bool(m.active);
}

fn load_monitor(r: &mut Reader<'_>) -> Result<LimitMonitor, StateError> {
    let at = r.position();
    let count = r.f64("event count")?;
    if !((0.0..=f64::from(u32::MAX)).contains(&count) && count.fract() == 0.0) {
        return Err(StateError::Value {
            index: at,
            field: "event count",
            value: count,
            rule: "must be an integer in [0, 2^32)",
        });
    }
    Ok(LimitMonitor {
        count: count as u32,
        first_time_s: r.opt("event first time")?,
        last_time_s: r.opt("event last time")?,
        time_over_s: r.f64("event time over")?,
        peak_ratio: r.f64("event peak ratio")?,
        peak_time_s: r.f64("event peak time")?,
        active: r.bool("event active")?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::williamson1995;

    #[test]
    fn state_len_matches_the_layout() {
        let j = SeaJoint::new(williamson1995()).expect("preset");
        assert_eq!(j.counted_state_len(), SeaJoint::STATE_LEN);
    }

    #[test]
    fn integers_round_trip_through_halves() {
        let mut buf = [0.0; 2];
        for x in [0u64, 1, u64::MAX, 0x8000_0000_0000_0001, 1 << 53] {
            let mut w = Writer {
                buf: Some(&mut buf),
                pos: 0,
            };
            w.u64(x);
            let mut r = Reader { buf: &buf, pos: 0 };
            assert_eq!(r.u64("x"), Ok(x));
        }
    }
}
