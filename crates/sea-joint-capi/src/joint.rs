//! `SeaJoint` handles: create, clone, free, reset, and the plain step.

use sea_core::JointReset;

use crate::error::{guard, guard_value, FfiError, SeaStatus};
use crate::ffi;
use crate::params::SeaParams;

/// One series elastic actuator joint with its embedded controller (opaque). Made by
/// `sea_joint_new`, `sea_joint_new_with_seed` or `sea_joint_clone`; released by
/// `sea_joint_free`. May move between threads; must not be used by two at once.
#[derive(Debug, Clone)]
pub struct SeaJoint {
    pub(crate) inner: sea_core::SeaJoint,
}

impl SeaJoint {
    /// The Rust joint inside the handle.
    pub fn joint(&self) -> &sea_core::SeaJoint {
        &self.inner
    }
}

/// Where `sea_joint_reset` places the joint. All zero is a joint at rest with an untwisted
/// spring and the load at angle 0.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SeaJointReset {
    /// Load angle, rad.
    pub load_angle_rad: f64,
    /// Load velocity, rad/s.
    pub load_velocity_rad_s: f64,
    /// Deflection `motor angle - load angle` at the joint, rad (backlash band included).
    pub deflection_rad: f64,
    /// Motor-side velocity at the joint, rad/s.
    pub motor_velocity_rad_s: f64,
}

impl From<SeaJointReset> for JointReset {
    fn from(r: SeaJointReset) -> Self {
        JointReset {
            load_angle_rad: r.load_angle_rad,
            load_velocity_rad_s: r.load_velocity_rad_s,
            deflection_rad: r.deflection_rad,
            motor_velocity_rad_s: r.motor_velocity_rad_s,
        }
    }
}

/// Builds a joint from `params`, optionally with its own noise seed, into `out`.
///
/// # Safety
/// `params` is NULL or a live handle; `out` is NULL or writable.
unsafe fn new_joint(
    params: *const SeaParams,
    seed: Option<u64>,
    out: *mut *mut SeaJoint,
) -> Result<(), FfiError> {
    // SAFETY: `out` is NULL or writable, `params` NULL or a live handle (caller's contract).
    unsafe {
        ffi::new_handle(out, || {
            let p = ffi::borrow(params, "params")?.inner.clone();
            let inner = match seed {
                Some(seed) => sea_core::SeaJoint::with_seed(p, seed)?,
                None => sea_core::SeaJoint::new(p)?,
            };
            Ok(SeaJoint { inner })
        })
    }
}

/// Writes `get` of the joint behind `joint` to the out-pointer `out` (called `what`), which is
/// checked first: the body of every function that reads one value off a joint.
///
/// # Safety
/// `joint` is NULL or a live handle; `out` is NULL or writable.
pub(crate) unsafe fn read_joint<T>(
    joint: *const SeaJoint,
    out: *mut T,
    what: &str,
    get: impl FnOnce(&sea_core::SeaJoint) -> T,
) -> Result<(), FfiError> {
    // SAFETY: the caller's contract.
    unsafe { ffi::write_out(out, what, || Ok(get(&ffi::borrow(joint, "joint")?.inner))) }
}

/// Makes a joint of `params` at rest (untwisted spring, load at 0 rad, command off), its sensor
/// noise seeded from the parameters' `sensors.seed`, and writes its handle to `*out`.
///
/// Returns `SEA_ERR_PARAM` if the parameters do not validate. `*out` is NULL on failure.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_new(
    params: *const SeaParams,
    out: *mut *mut SeaJoint,
) -> SeaStatus {
    // SAFETY: the function's contract is `new_joint`'s.
    guard("sea_joint_new", || unsafe { new_joint(params, None, out) })
}

/// As `sea_joint_new`, with the sensor noise generator seeded by `seed` instead: the same
/// parameters, commands, steps and seed give the same torques bit for bit.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_new_with_seed(
    params: *const SeaParams,
    seed: u64,
    out: *mut *mut SeaJoint,
) -> SeaStatus {
    guard("sea_joint_new_with_seed", || {
        // SAFETY: the function's contract is `new_joint`'s.
        unsafe { new_joint(params, Some(seed), out) }
    })
}

/// Writes to `*out` an independent copy of `joint`, in the same state: stepping both the same
/// way gives the same torques bit for bit.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_clone(
    joint: *const SeaJoint,
    out: *mut *mut SeaJoint,
) -> SeaStatus {
    // SAFETY: `out` is NULL or writable, `joint` NULL or a live handle (contract).
    guard("sea_joint_clone", || unsafe {
        ffi::new_handle(out, || Ok(ffi::borrow(joint, "joint")?.clone()))
    })
}

/// Releases a `SeaJoint` handle. NULL is accepted and ignored.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle, not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_free(joint: *mut SeaJoint) {
    guard_value((), || {
        // SAFETY: NULL or a live handle from `new_handle`, freed once (contract).
        unsafe { ffi::free_handle(joint) }
    })
}

/// Writes to `*out` a new `SeaParams` handle with the parameters `joint` was built with.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_get_params(
    joint: *const SeaJoint,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: `out` is NULL or writable, `joint` NULL or a live handle (contract).
    guard("sea_joint_get_params", || unsafe {
        ffi::new_handle(out, || {
            let inner = ffi::borrow(joint, "joint")?.inner.params().clone();
            Ok(SeaParams { inner })
        })
    })
}

/// Writes the seed of `joint`'s sensor noise generator into `*seed_out`.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `seed_out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_seed(joint: *const SeaJoint, seed_out: *mut u64) -> SeaStatus {
    guard("sea_joint_seed", || {
        // SAFETY: the function's contract is `read_joint`'s.
        unsafe { read_joint(joint, seed_out, "seed_out", sea_core::SeaJoint::seed) }
    })
}

/// Places the joint as `*state` says and restarts it: sensor filters settle on the new spring
/// torque; the controller, clock (time 0, tick 0), energy ledger, events and statistics restart;
/// the noise generator is re-seeded, with `seed` when `use_seed` is true, else with the joint's
/// own seed (which `use_seed` also replaces). The command is kept.
///
/// Returns `SEA_ERR_INVALID_ARGUMENT` for a non-finite value; the joint is unchanged then.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call;
/// `state` must be NULL or point to a readable `SeaJointReset`.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_reset(
    joint: *mut SeaJoint,
    state: *const SeaJointReset,
    use_seed: bool,
    seed: u64,
) -> SeaStatus {
    guard("sea_joint_reset", || {
        // SAFETY: `state` is NULL or readable (contract).
        let r = unsafe { ffi::read(state, "state")? };
        // SAFETY: `joint` is NULL or a live, unshared handle (contract).
        let j = unsafe { ffi::borrow_mut(joint, "joint")? };
        j.inner
            .reset_to(&r.into(), use_seed.then_some(seed))
            .map_err(FfiError::from)
    })
}

/// Resets the joint at rest with the load at `load_angle_rad` (rad) and the spring preloaded to
/// hold `torque_nm` (N·m, on the load): what a joint holding a weight looks like at time 0.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_reset_holding(
    joint: *mut SeaJoint,
    load_angle_rad: f64,
    torque_nm: f64,
) -> SeaStatus {
    guard("sea_joint_reset_holding", || {
        // SAFETY: `joint` is NULL or a live, unshared handle (contract).
        let j = unsafe { ffi::borrow_mut(joint, "joint")? };
        j.inner
            .reset_holding(load_angle_rad, torque_nm)
            .map_err(FfiError::from)
    })
}

/// Advances the joint by `dt_s` (s, finite, > 0) while the load moves linearly from
/// `load_angle_rad` (rad) at `load_velocity_rad_s` (rad/s), and writes into `*torque_out` the
/// mean torque the actuator applied to the load over the step (N·m, positive along the joint
/// axis). For an engine that integrates the load itself, `sea_joint_step_coupled` keeps the
/// exchange energy-consistent.
///
/// Returns `SEA_ERR_INVALID_ARGUMENT` for a bad `dt_s` or a non-finite load state; nothing is
/// advanced then.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call;
/// `torque_out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_step(
    joint: *mut SeaJoint,
    dt_s: f64,
    load_angle_rad: f64,
    load_velocity_rad_s: f64,
    torque_out: *mut f64,
) -> SeaStatus {
    // SAFETY: `torque_out` is NULL or writable, `joint` NULL or a live, unshared handle
    // (contract).
    guard("sea_joint_step", || unsafe {
        ffi::write_out(torque_out, "torque_out", || {
            let j = ffi::borrow_mut(joint, "joint")?;
            Ok(j.inner.step(dt_s, load_angle_rad, load_velocity_rad_s)?)
        })
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::error::last_error;
    use std::ptr;

    /// A joint of the preset with noise seed `seed` (free with `sea_joint_free`).
    pub(crate) fn preset_joint(seed: u64) -> *mut SeaJoint {
        let p = SeaParams {
            inner: sea_core::williamson1995(),
        };
        let mut j = ptr::null_mut();
        // SAFETY: live params, writable out.
        let s = unsafe { sea_joint_new_with_seed(&p, seed, &mut j) };
        assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
        j
    }

    /// Steps `j` `n` times under a fixed torque command with a moving load; returns the torques.
    pub(crate) fn run(j: *mut SeaJoint, n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 1e-3;
                let mut tau = f64::NAN;
                // SAFETY: live handle, writable out.
                let s = unsafe { sea_joint_step(j, 1e-3, 0.2 * t, 0.2, &mut tau) };
                assert_eq!(s, SeaStatus::SEA_OK, "{}", last_error());
                tau
            })
            .collect()
    }

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn step_matches_the_rust_joint_bit_for_bit() {
        let j = preset_joint(5);
        // SAFETY: live handle.
        unsafe { sea_joint_command_torque(j, 0.5) };
        let got = run(j, 300);
        let mut r = sea_core::SeaJoint::with_seed(sea_core::williamson1995(), 5).expect("valid");
        r.set_command(sea_core::Command::Torque { torque_nm: 0.5 })
            .expect("finite");
        let want: Vec<f64> = (0..300)
            .map(|i| {
                let t = i as f64 * 1e-3;
                r.step(1e-3, 0.2 * t, 0.2).expect("step")
            })
            .collect();
        assert_eq!(bits(&got), bits(&want));
        let mut seed = 0;
        // SAFETY: live handle, writable out; freed once.
        unsafe {
            assert_eq!(sea_joint_seed(j, &mut seed), SeaStatus::SEA_OK);
            sea_joint_free(j);
        }
        assert_eq!(seed, 5);
    }

    #[test]
    fn clone_replays_and_reset_with_seed_restarts() {
        let a = preset_joint(9);
        // SAFETY: live handles, valid pointers; each freed once.
        unsafe {
            sea_joint_command_torque(a, 0.3);
            run(a, 100);
            let mut b = ptr::null_mut();
            assert_eq!(sea_joint_clone(a, &mut b), SeaStatus::SEA_OK);
            assert_eq!(bits(&run(a, 200)), bits(&run(b, 200)));

            let fresh = preset_joint(9);
            sea_joint_command_torque(fresh, 0.3);
            let want = run(fresh, 200);
            let zero = SeaJointReset::default();
            assert_eq!(sea_joint_reset(b, &zero, true, 9), SeaStatus::SEA_OK);
            let mut r = sea_core::SeaJoint::with_seed(sea_core::williamson1995(), 9).expect("ok");
            r.set_command(sea_core::Command::Torque { torque_nm: 0.3 })
                .expect("finite");
            for _ in 0..100 {
                r.step(1e-3, 0.0, 0.0).expect("step");
            }
            r.reset_to(&JointReset::default(), Some(9)).expect("reset");
            let rust: Vec<f64> = (0..200)
                .map(|i| r.step(1e-3, 0.2 * (i as f64 * 1e-3), 0.2).expect("step"))
                .collect();
            assert_eq!(bits(&run(b, 200)), bits(&rust));
            assert!(!want.is_empty());
            sea_joint_free(a);
            sea_joint_free(b);
            sea_joint_free(fresh);
        }
    }

    #[test]
    fn reset_holding_preloads_the_spring() {
        let j = preset_joint(1);
        // SAFETY: live handle; freed once.
        unsafe {
            assert_eq!(sea_joint_reset_holding(j, 0.4, 1.2), SeaStatus::SEA_OK);
            let torque = (*j).inner.load_torque_nm();
            assert!((torque - 1.2).abs() < 1e-9, "{torque}");
            assert_eq!(
                sea_joint_reset_holding(j, f64::NAN, 0.0),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            sea_joint_free(j);
        }
    }

    #[test]
    fn bad_arguments_are_errors_not_crashes() {
        let j = preset_joint(1);
        let mut tau = 0.0;
        let bad_state = SeaJointReset {
            deflection_rad: f64::INFINITY,
            ..SeaJointReset::default()
        };
        // SAFETY: NULL and bad values are part of the contract; live handle freed once.
        unsafe {
            assert_eq!(
                sea_joint_step(ptr::null_mut(), 1e-3, 0.0, 0.0, &mut tau),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_step(j, 1e-3, 0.0, 0.0, ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            assert!(last_error().contains("torque_out"));
            for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
                assert_eq!(
                    sea_joint_step(j, dt, 0.0, 0.0, &mut tau),
                    SeaStatus::SEA_ERR_INVALID_ARGUMENT
                );
            }
            assert_eq!(
                sea_joint_step(j, 1e-3, f64::NAN, 0.0, &mut tau),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!((*j).inner.ticks(), 0, "a refused step advanced the joint");
            assert_eq!(
                sea_joint_reset(j, &bad_state, false, 0),
                SeaStatus::SEA_ERR_INVALID_ARGUMENT
            );
            assert_eq!(
                sea_joint_reset(j, ptr::null(), false, 0),
                SeaStatus::SEA_ERR_NULL
            );
            let mut out = ptr::null_mut();
            assert_eq!(
                sea_joint_new(ptr::null(), &mut out),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(sea_joint_clone(j, ptr::null_mut()), SeaStatus::SEA_ERR_NULL);
            let mut params = ptr::null_mut();
            assert_eq!(sea_joint_get_params(j, &mut params), SeaStatus::SEA_OK);
            assert_eq!((*params).inner, sea_core::williamson1995());
            crate::params::sea_params_free(params);
            sea_joint_free(ptr::null_mut());
            sea_joint_free(j);
        }
    }

    #[test]
    fn invalid_params_are_refused() {
        let mut bad = sea_core::williamson1995();
        bad.motor.rotor_inertia_kg_m2 = -1.0;
        let p = SeaParams { inner: bad };
        let mut j = ptr::null_mut();
        // SAFETY: live params, writable out.
        let s = unsafe { sea_joint_new(&p, &mut j) };
        assert_eq!(s, SeaStatus::SEA_ERR_PARAM);
        assert!(j.is_null());
        assert!(last_error().contains("motor.rotor_inertia_kg_m2"));
    }

    use crate::command::sea_joint_command_torque;
}
