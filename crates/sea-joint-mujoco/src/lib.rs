//! The MuJoCo actuator plugin `sea_joint.sea`: the sea-joint series elastic actuator declared in
//! MJCF and stepped inside MuJoCo's own `mj_step`.
//!
//! The plugin is the C shim `csrc/sea_plugin.c` (MuJoCo's plugin API is C) over the C ABI of
//! `sea-joint-capi`, which this library links in whole; this Rust part only turns the MJCF
//! configuration attributes into actuator parameters ([`config`]). Build, MJCF attributes, state
//! layout and the compute/advance semantics: `docs/mujoco-plugin.md`.

#![deny(unsafe_op_in_unsafe_fn)]

// The C ABI the shim calls, linked into this library.
use sea_joint_c as _;

pub mod config;

use std::ffi::{c_char, CStr, CString};

#[cfg(sea_mujoco_plugin)]
extern "C" {
    fn sea_mj_register(out_slot: *mut i32) -> i32;
}

/// Registers the plugin `sea_joint.sea` with MuJoCo (also done when the library is loaded, by
/// the shim's constructor) and writes its slot into `*out_slot` when not NULL. Returns 0 on
/// success, -1 when this build has no plugin in it (it was built without `MUJOCO_DIR`).
///
/// # Safety
/// `out_slot` must be NULL or point to a writable `int32_t`.
#[no_mangle]
pub unsafe extern "C" fn sea_joint_mujoco_register(out_slot: *mut i32) -> i32 {
    #[cfg(sea_mujoco_plugin)]
    {
        // SAFETY: the caller's contract is the shim's.
        unsafe { sea_mj_register(out_slot) }
    }
    #[cfg(not(sea_mujoco_plugin))]
    {
        let _ = out_slot;
        -1
    }
}

/// Resolves the plugin's configuration attributes `keys[i] = values[i]` (`n` pairs, NULL or empty
/// values meaning "not given"; keys this function does not read are ignored) into the TOML text
/// of an actuator description, written to `*toml_out` (free it with [`sea_mj_string_free`]).
/// Returns 0 on success; -1 on a bad attribute, with the message (naming the attribute) copied,
/// NUL-terminated and truncated to fit, into `err[0..err_len]`.
///
/// # Safety
/// `keys` and `values` must each hold `n` pointers, each NULL or a NUL-terminated string;
/// `toml_out` must be writable; `err` must be NULL or hold `err_len` writable bytes.
#[no_mangle]
pub unsafe extern "C" fn sea_mj_resolve_params(
    keys: *const *const c_char,
    values: *const *const c_char,
    n: usize,
    toml_out: *mut *mut c_char,
    err: *mut c_char,
    err_len: usize,
) -> i32 {
    let result = std::panic::catch_unwind(|| {
        let mut pairs = Vec::with_capacity(n);
        for i in 0..n {
            // SAFETY: `keys` and `values` hold `n` pointers (contract).
            let (k, v) = unsafe { (*keys.add(i), *values.add(i)) };
            if k.is_null() {
                continue;
            }
            // SAFETY: NUL-terminated strings (contract).
            let key = unsafe { CStr::from_ptr(k) }.to_string_lossy().into_owned();
            let value = if v.is_null() {
                String::new()
            } else {
                // SAFETY: as above.
                unsafe { CStr::from_ptr(v) }.to_string_lossy().into_owned()
            };
            pairs.push((key, value));
        }
        config::resolve(&pairs)
    });
    let outcome = match result {
        Ok(Ok(params)) => match CString::new(params.to_toml_string()) {
            Ok(text) => {
                // SAFETY: writable (contract).
                unsafe { *toml_out = text.into_raw() };
                return 0;
            }
            Err(_) => "the actuator's TOML holds a NUL byte".to_string(),
        },
        Ok(Err(e)) => e.to_string(),
        Err(_) => "internal error (a panic) while reading the configuration".to_string(),
    };
    if !err.is_null() && err_len > 0 {
        let bytes = outcome.as_bytes();
        let len = bytes.len().min(err_len - 1);
        // SAFETY: `err` holds `err_len > len` writable bytes (contract).
        unsafe {
            std::ptr::copy_nonoverlapping(bytes.as_ptr().cast::<c_char>(), err, len);
            *err.add(len) = 0;
        }
    }
    -1
}

/// Frees a string made by [`sea_mj_resolve_params`]; NULL is ignored.
///
/// # Safety
/// `s` must be NULL or a string from `sea_mj_resolve_params`, not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn sea_mj_string_free(s: *mut c_char) {
    if !s.is_null() {
        // SAFETY: made by `CString::into_raw` (contract).
        drop(unsafe { CString::from_raw(s) });
    }
}
