//! `SeaParams` handles: actuator descriptions from a preset name or TOML text, the lossless
//! variant, and TOML out.

use std::ffi::{c_char, CString};
use std::sync::OnceLock;

use sea_core::ActuatorParams;

use crate::error::{guard, guard_value, FfiError, SeaStatus};
use crate::ffi;

/// An immutable, validated actuator description (opaque). Made by `sea_params_preset`,
/// `sea_params_from_toml`, `sea_params_without_losses`, `sea_params_clone` or
/// `sea_joint_get_params`; released by `sea_params_free`. A joint copies what it needs, so the
/// handle may be freed as soon as the joints are made.
#[derive(Debug, Clone)]
pub struct SeaParams {
    pub(crate) inner: ActuatorParams,
}

impl SeaParams {
    /// The description inside the handle.
    pub fn params(&self) -> &ActuatorParams {
        &self.inner
    }
}

/// Writes to `*out` a new handle holding `change` of a copy of `params`' description.
///
/// # Safety
/// `params` is NULL or a live handle; `out` is NULL or writable.
unsafe fn derive(
    params: *const SeaParams,
    out: *mut *mut SeaParams,
    change: impl FnOnce(ActuatorParams) -> ActuatorParams,
) -> Result<(), FfiError> {
    // SAFETY: `out` is NULL or writable, `params` NULL or a live handle (caller's contract).
    unsafe {
        ffi::new_handle(out, || {
            let inner = change(ffi::borrow(params, "params")?.inner.clone());
            Ok(SeaParams { inner })
        })
    }
}

/// Makes the preset actuator called `name` (see `sea_preset_name`; `"williamson1995"` is the
/// thesis's actuator) and writes its handle to `*out`.
///
/// Returns `SEA_ERR_PARAM` for an unknown name (the message lists the known ones),
/// `SEA_ERR_NULL` for a NULL argument. `*out` is NULL on failure.
///
/// # Safety
/// `name` must be NULL or a NUL-terminated string; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_params_preset(
    name: *const c_char,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: `out` is NULL or writable, `name` NULL or NUL-terminated (contract).
    guard("sea_params_preset", || unsafe {
        ffi::new_handle(out, || {
            let inner = sea_core::preset(ffi::c_str(name, "name")?)?;
            Ok(SeaParams { inner })
        })
    })
}

/// Parses and validates an actuator description in TOML (the format `sea_params_to_toml`
/// writes) and writes its handle to `*out`.
///
/// Returns `SEA_ERR_PARAM` when the text does not parse (the message gives the line and the
/// field) or a value is out of range (the message names the field by its dotted path, e.g.
/// `spring.yield_angle_rad`). `*out` is NULL on failure.
///
/// # Safety
/// `toml` must be NULL or a NUL-terminated UTF-8 string; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_params_from_toml(
    toml: *const c_char,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: `out` is NULL or writable, `toml` NULL or NUL-terminated (contract).
    guard("sea_params_from_toml", || unsafe {
        ffi::new_handle(out, || {
            let inner = ActuatorParams::from_toml_str(ffi::c_str(toml, "toml")?)?;
            Ok(SeaParams { inner })
        })
    })
}

/// Writes to `*out` a new handle: the actuator of `params` with every loss switched off (no
/// friction, unit gearbox efficiency, no spring damping or hysteresis). `params` is unchanged.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_params_without_losses(
    params: *const SeaParams,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: the function's contract is `derive`'s.
    guard("sea_params_without_losses", || unsafe {
        derive(params, out, ActuatorParams::without_losses)
    })
}

/// Writes to `*out` a new handle: the actuator of `params` as a passive mechanism (controller
/// and sensor models off, on an ideal current drive, so the winding carries no current). With
/// `sea_params_without_losses` first, the joint conserves energy exactly: what energy tests of
/// a coupling use. `params` is unchanged.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_params_passive(
    params: *const SeaParams,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: the function's contract is `derive`'s.
    guard("sea_params_passive", || unsafe {
        derive(params, out, ActuatorParams::passive)
    })
}

/// Writes to `*out` an independent copy of `params`.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `out` must be NULL or writable.
#[no_mangle]
pub unsafe extern "C" fn sea_params_clone(
    params: *const SeaParams,
    out: *mut *mut SeaParams,
) -> SeaStatus {
    // SAFETY: the function's contract is `derive`'s.
    guard("sea_params_clone", || unsafe { derive(params, out, |p| p) })
}

/// Writes the TOML text of `params` (NUL-terminated, UTF-8) into `buf` of `len` bytes, and the
/// bytes it needs (text plus NUL) into `*needed` when `needed` is not NULL.
///
/// Returns `SEA_ERR_BUFFER_TOO_SMALL`, writing nothing into `buf`, when `len` is less than
/// that: call first with `buf = NULL, len = 0` to learn the length. The text parses back with
/// `sea_params_from_toml` to equal parameters.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle; `buf` must be NULL or point to `len`
/// writable bytes; `needed` must be NULL or point to a writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn sea_params_to_toml(
    params: *const SeaParams,
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> SeaStatus {
    guard("sea_params_to_toml", || {
        // SAFETY: `params` is NULL or a live handle (contract).
        let p = unsafe { ffi::borrow(params, "params")? };
        let text = p.inner.to_toml_string();
        // SAFETY: `buf`/`len` and `needed` per the contract.
        unsafe { ffi::write_c_string(&text, buf, len, needed, "buf") }
    })
}

/// Releases a `SeaParams` handle. NULL is accepted and ignored. Joints made from it are not
/// affected.
///
/// # Safety
/// `params` must be NULL or a live `SeaParams` handle, not used again afterwards.
#[no_mangle]
pub unsafe extern "C" fn sea_params_free(params: *mut SeaParams) {
    guard_value((), || {
        // SAFETY: NULL or a live handle from `new_handle`, freed once (contract).
        unsafe { ffi::free_handle(params) }
    })
}

/// The preset names as NUL-terminated strings, made once.
fn preset_names() -> &'static [CString] {
    static NAMES: OnceLock<Vec<CString>> = OnceLock::new();
    NAMES.get_or_init(|| {
        sea_core::PRESET_NAMES
            .iter()
            .filter_map(|n| CString::new(*n).ok())
            .collect()
    })
}

/// The number of preset actuators `sea_params_preset` knows.
#[no_mangle]
pub extern "C" fn sea_preset_count() -> usize {
    guard_value(0, || preset_names().len())
}

/// The name of preset `index` (0-based, below `sea_preset_count()`), as a static
/// NUL-terminated string (never freed); NULL when `index` is out of range.
#[no_mangle]
pub extern "C" fn sea_preset_name(index: usize) -> *const c_char {
    guard_value(std::ptr::null(), || {
        preset_names()
            .get(index)
            .map_or(std::ptr::null(), |n| n.as_ptr())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::last_error;
    use std::ffi::CStr;
    use std::ptr;

    fn preset(name: &str) -> (SeaStatus, *mut SeaParams) {
        let name = CString::new(name).expect("no NUL");
        let mut p = ptr::null_mut();
        // SAFETY: NUL-terminated name, writable out.
        let s = unsafe { sea_params_preset(name.as_ptr(), &mut p) };
        (s, p)
    }

    fn toml_of(p: *const SeaParams) -> String {
        let mut need = 0;
        // SAFETY: size query.
        let s = unsafe { sea_params_to_toml(p, ptr::null_mut(), 0, &mut need) };
        assert_eq!(s, SeaStatus::SEA_ERR_BUFFER_TOO_SMALL);
        let mut buf = vec![0 as c_char; need];
        // SAFETY: `buf` holds `need` bytes.
        let s = unsafe { sea_params_to_toml(p, buf.as_mut_ptr(), need, ptr::null_mut()) };
        assert_eq!(s, SeaStatus::SEA_OK);
        // SAFETY: NUL-terminated by the call.
        unsafe { CStr::from_ptr(buf.as_ptr()) }
            .to_str()
            .expect("utf8")
            .to_string()
    }

    #[test]
    fn preset_round_trips_through_toml() {
        let (s, p) = preset("williamson1995");
        assert_eq!(s, SeaStatus::SEA_OK);
        assert!(!p.is_null());
        let text = toml_of(p);
        let c = CString::new(text).expect("no NUL");
        let mut q = ptr::null_mut();
        // SAFETY: valid string and out-pointer.
        let s = unsafe { sea_params_from_toml(c.as_ptr(), &mut q) };
        assert_eq!(s, SeaStatus::SEA_OK);
        // SAFETY: both live handles.
        unsafe {
            assert_eq!((*p).inner, (*q).inner);
            assert_eq!((*p).inner, sea_core::williamson1995());
            sea_params_free(p);
            sea_params_free(q);
        }
    }

    #[test]
    fn unknown_preset_is_a_param_error_naming_it() {
        let (s, p) = preset("no_such_actuator");
        assert_eq!(s, SeaStatus::SEA_ERR_PARAM);
        assert!(p.is_null());
        let m = last_error();
        assert!(m.contains("no_such_actuator"), "{m}");
        assert!(m.contains("williamson1995"), "{m}");
    }

    #[test]
    fn bad_toml_is_a_param_error_naming_the_problem() {
        let mut q = ptr::null_mut();
        let junk = CString::new("this is = = not toml").expect("no NUL");
        // SAFETY: valid string and out-pointer.
        let s = unsafe { sea_params_from_toml(junk.as_ptr(), &mut q) };
        assert_eq!(s, SeaStatus::SEA_ERR_PARAM);
        assert!(q.is_null());
        assert!(!last_error().is_empty());

        let mut p = sea_core::williamson1995();
        p.spring.yield_angle_rad = -1.0;
        let bad = CString::new(p.to_toml_string()).expect("no NUL");
        // SAFETY: valid string and out-pointer.
        let s = unsafe { sea_params_from_toml(bad.as_ptr(), &mut q) };
        assert_eq!(s, SeaStatus::SEA_ERR_PARAM);
        let m = last_error();
        assert!(m.contains("yield_angle_rad"), "{m}");
    }

    #[test]
    fn without_losses_and_clone_make_new_handles() {
        let (_, p) = preset("williamson1995");
        let mut l = ptr::null_mut();
        let mut c = ptr::null_mut();
        let mut pp = ptr::null_mut();
        // SAFETY: live handle, writable outs; all handles freed once.
        unsafe {
            assert_eq!(sea_params_passive(p, &mut pp), SeaStatus::SEA_OK);
            assert_eq!((*pp).inner, sea_core::williamson1995().passive());
            sea_params_free(pp);
            assert_eq!(sea_params_without_losses(p, &mut l), SeaStatus::SEA_OK);
            assert_eq!(sea_params_clone(p, &mut c), SeaStatus::SEA_OK);
            assert_eq!((*l).inner, sea_core::williamson1995().without_losses());
            assert_eq!((*c).inner, (*p).inner);
            assert_eq!((*l).inner.friction.coulomb_nm, 0.0);
            sea_params_free(p);
            sea_params_free(l);
            sea_params_free(c);
        }
    }

    #[test]
    fn null_arguments_are_errors_and_free_accepts_null() {
        let mut p = ptr::null_mut();
        // SAFETY: NULL arguments are part of the contract.
        unsafe {
            assert_eq!(
                sea_params_preset(ptr::null(), &mut p),
                SeaStatus::SEA_ERR_NULL
            );
            let name = CString::new("williamson1995").expect("no NUL");
            assert_eq!(
                sea_params_preset(name.as_ptr(), ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_params_to_toml(ptr::null(), ptr::null_mut(), 0, ptr::null_mut()),
                SeaStatus::SEA_ERR_NULL
            );
            assert_eq!(
                sea_params_without_losses(ptr::null(), &mut p),
                SeaStatus::SEA_ERR_NULL
            );
            assert!(last_error().contains("params"));
            sea_params_free(ptr::null_mut());
        }
    }

    #[test]
    fn preset_names_are_listed() {
        assert_eq!(sea_preset_count(), sea_core::PRESET_NAMES.len());
        // SAFETY: static NUL-terminated string.
        let first = unsafe { CStr::from_ptr(sea_preset_name(0)) };
        assert_eq!(first.to_str().expect("utf8"), sea_core::PRESET_NAMES[0]);
        assert!(sea_preset_name(sea_preset_count()).is_null());
    }
}
