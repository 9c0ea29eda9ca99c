//! The step length the drive gives its joints: rapier's `f32` step read as the decimal the user
//! wrote.
//!
//! rapier keeps `IntegrationParameters::dt` in `f32`, where 1 ms is 1.0000000475e-3 s. Taken
//! as it is, a 1 kHz joint's ticks and the engine's step ends drift apart by 4.75e-11 s a step;
//! after about 21 steps the drift passes the joint's tolerance for "at a tick" (1e-9 s) and from
//! then on every engine step ends just past a tick and splits a sub-step, recomputing the
//! coefficients the regular sub-step keeps (see `SeaJoint::step`). The drive therefore reads
//! `dt` as the shortest decimal that rounds to the same `f32` (`0.001f32` → 1e-3 s): the step
//! the user asked for. The two differ by less than one `f32` rounding (6e-8 of the step), far
//! below anything the joint's model resolves.

use std::fmt::Write;

/// The shortest decimal that rounds to `dt`, as an `f64` (see the module docs). Allocates
/// nothing; the drive caches it per `f32` value.
pub(crate) fn decimal_step_s(dt: f32) -> f64 {
    /// Room for any `f32`'s shortest form (at most about 50 characters without an exponent).
    struct Buffer {
        bytes: [u8; 64],
        len: usize,
    }
    impl Write for Buffer {
        fn write_str(&mut self, s: &str) -> std::fmt::Result {
            let end = self.len + s.len();
            let slot = self.bytes.get_mut(self.len..end).ok_or(std::fmt::Error)?;
            slot.copy_from_slice(s.as_bytes());
            self.len = end;
            Ok(())
        }
    }
    let mut b = Buffer {
        bytes: [0; 64],
        len: 0,
    };
    let exact = f64::from(dt);
    if write!(b, "{dt:e}").is_err() {
        return exact;
    }
    std::str::from_utf8(&b.bytes[..b.len])
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .filter(|d| *d as f32 == dt)
        .unwrap_or(exact)
}

#[cfg(test)]
mod tests {
    use super::decimal_step_s;

    #[test]
    fn a_millisecond_in_f32_is_read_as_a_millisecond() {
        assert_eq!(f64::from(1e-3f32), 1.0000000474974513e-3);
        assert_eq!(decimal_step_s(1e-3), 1e-3);
        assert_eq!(decimal_step_s(2e-4), 2e-4);
        assert_eq!(decimal_step_s(1.0 / 60.0), 0.016666668);
    }

    #[test]
    fn every_result_rounds_back_to_the_engines_step() {
        for bits in (0x3000_0000u32..0x4000_0000).step_by(7919) {
            let dt = f32::from_bits(bits);
            let d = decimal_step_s(dt);
            assert_eq!(d as f32, dt, "{dt:e}");
            assert!((d - f64::from(dt)).abs() <= f64::from(dt) * 6e-8);
        }
        assert!(decimal_step_s(f32::NAN).is_nan());
        assert_eq!(decimal_step_s(f32::INFINITY), f64::INFINITY);
    }
}
