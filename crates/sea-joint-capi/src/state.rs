//! The joint's complete state as a flat array of doubles: save it, restore it, and the joint
//! replays bit for bit (the noise generator, tick counter, energy ledger, events and coupling
//! memory are all in it).

use crate::error::{guard, guard_value, FfiError, SeaStatus};
use crate::ffi;
use crate::joint::SeaJoint;

/// The number of doubles in a joint's state vector (the same for every joint).
#[no_mangle]
pub extern "C" fn sea_joint_state_len() -> usize {
    guard_value(0, || sea_core::SeaJoint::STATE_LEN)
}

/// Writes the complete state of `joint` into `buf[0..sea_joint_state_len()]`; `len` is the
/// number of doubles `buf` holds.
///
/// Returns `SEA_ERR_BUFFER_TOO_SMALL`, writing nothing, when `len` is less than
/// `sea_joint_state_len()`; a longer buffer is filled at its start only.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle; `buf` must be NULL or hold `len` writable
/// doubles.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_get_state(
    joint: *const SeaJoint,
    buf: *mut f64,
    len: usize,
) -> SeaStatus {
    guard("sea_joint_get_state", || {
        // SAFETY: `joint` is NULL or a live handle (contract).
        let j = unsafe { ffi::borrow(joint, "joint")? };
        let need = sea_core::SeaJoint::STATE_LEN;
        if len < need {
            return Err(FfiError::new(
                SeaStatus::SEA_ERR_BUFFER_TOO_SMALL,
                format!("`buf` holds {len} doubles, the state needs {need}"),
            ));
        }
        ffi::check_out_array(buf, len, "buf")?;
        let mut state = vec![0.0; need];
        j.inner.write_state(&mut state)?;
        // SAFETY: `buf` holds `len >= need` writable doubles (contract, non-NULL checked).
        unsafe { ffi::write_array(buf, &state) };
        Ok(())
    })
}

/// Restores into `joint` a state written by `sea_joint_get_state`; `len` must equal
/// `sea_joint_state_len()`. Stepping the joint afterwards replays, bit for bit, what the joint
/// the state came from did.
///
/// Returns `SEA_ERR_STATE` for a wrong length, a state saved from a joint with other parameters
/// or impossible values; the joint is unchanged then.
///
/// # Safety
/// `joint` must be NULL or a live `SeaJoint` handle not used by another thread during the call;
/// `buf` must be NULL or hold `len` readable doubles.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_set_state(
    joint: *mut SeaJoint,
    buf: *const f64,
    len: usize,
) -> SeaStatus {
    guard("sea_joint_set_state", || {
        let need = sea_core::SeaJoint::STATE_LEN;
        if len != need {
            return Err(FfiError::new(
                SeaStatus::SEA_ERR_STATE,
                format!("a joint state has {need} doubles, {len} were given"),
            ));
        }
        // SAFETY: `buf` is NULL or holds `len` doubles (contract).
        let state = unsafe { ffi::read_array(buf, len, "buf")? };
        // SAFETY: `joint` is NULL or a live, unshared handle (contract).
        let j = unsafe { ffi::borrow_mut(joint, "joint")? };
        j.inner.read_state(&state)?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::sea_joint_command_torque;
    use crate::error::last_error;
    use crate::joint::sea_joint_free;
    use crate::joint::tests::{preset_joint, run};
    use std::ptr;

    fn bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn saved_state_replays_bit_for_bit() {
        let n = sea_joint_state_len();
        assert!(n > 0);
        let a = preset_joint(21);
        let b = preset_joint(99);
        let mut s = vec![0.0; n];
        // SAFETY: live handles, buffers of the stated lengths; freed once.
        unsafe {
            sea_joint_command_torque(a, 0.8);
            run(a, 150);
            assert_eq!(sea_joint_get_state(a, s.as_mut_ptr(), n), SeaStatus::SEA_OK);
            let first = run(a, 300);
            assert_eq!(sea_joint_set_state(a, s.as_ptr(), n), SeaStatus::SEA_OK);
            assert_eq!(bits(&run(a, 300)), bits(&first));
            // Into another joint of the same parameters (other seed, other command).
            assert_eq!(
                sea_joint_set_state(b, s.as_ptr(), n),
                SeaStatus::SEA_OK,
                "{}",
                last_error()
            );
            sea_joint_command_torque(b, 0.8);
            assert_eq!(bits(&run(b, 300)), bits(&first));
            sea_joint_free(a);
            sea_joint_free(b);
        }
    }

    #[test]
    fn bad_lengths_and_null_are_refused() {
        let n = sea_joint_state_len();
        let j = preset_joint(1);
        let mut s = vec![0.0; n + 1];
        // SAFETY: buffers hold at least the lengths given; NULL is part of the contract.
        unsafe {
            assert_eq!(
                sea_joint_get_state(j, s.as_mut_ptr(), n - 1),
                SeaStatus::SEA_ERR_BUFFER_TOO_SMALL
            );
            assert_eq!(
                sea_joint_get_state(j, s.as_mut_ptr(), n + 1),
                SeaStatus::SEA_OK
            );
            assert_eq!(
                sea_joint_get_state(j, ptr::null_mut(), n),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_get_state(ptr::null(), s.as_mut_ptr(), n),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_set_state(j, s.as_ptr(), n + 1),
                SeaStatus::SEA_ERR_STATE
            );
            assert_eq!(
                sea_joint_set_state(j, ptr::null(), n),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_joint_set_state(j, ptr::null(), usize::MAX),
                SeaStatus::SEA_ERR_STATE
            );
            sea_joint_free(j);
        }
    }

    #[test]
    fn a_state_of_other_params_is_refused() {
        let n = sea_joint_state_len();
        let a = preset_joint(1);
        let p = crate::params::SeaParams {
            inner: sea_core::williamson1995().without_losses(),
        };
        let mut b = ptr::null_mut();
        let mut s = vec![0.0; n];
        // SAFETY: live handles, buffers of the stated lengths; freed once.
        unsafe {
            assert_eq!(crate::joint::sea_joint_new(&p, &mut b), SeaStatus::SEA_OK);
            assert_eq!(sea_joint_get_state(a, s.as_mut_ptr(), n), SeaStatus::SEA_OK);
            assert_eq!(
                sea_joint_set_state(b, s.as_ptr(), n),
                SeaStatus::SEA_ERR_STATE
            );
            sea_joint_free(a);
            sea_joint_free(b);
        }
    }
}
