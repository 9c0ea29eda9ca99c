//! Status codes, the thread-local last error message, and the panic guard every exported
//! function runs its body in.

use std::cell::RefCell;
use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::ffi;

/// What a call did. Every function that can fail returns one; on anything but `SEA_OK`,
/// `sea_last_error_message` names the problem.
#[repr(C)]
#[allow(non_camel_case_types)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SeaStatus {
    /// Success.
    SEA_OK = 0,
    /// A pointer argument that must not be NULL was NULL (the message names it).
    SEA_ERR_NULL = 1,
    /// An argument out of its domain: a non-finite or non-positive step, a non-finite angle,
    /// velocity or command value, an unknown command kind, a zero count, a repeated joint, a
    /// string that is not UTF-8.
    SEA_ERR_INVALID_ARGUMENT = 2,
    /// Actuator parameters that could not be made: an unknown preset name, TOML that does not
    /// parse, or a parameter out of its physical range (the message names the field).
    SEA_ERR_PARAM = 3,
    /// A state vector that was refused: wrong length, saved from a joint with other parameters,
    /// or holding impossible values.
    SEA_ERR_STATE = 4,
    /// A caller buffer shorter than needed; nothing was written (the function reports the
    /// length it needs).
    SEA_ERR_BUFFER_TOO_SMALL = 5,
    /// A Rust panic was caught at the boundary: a bug in this library. Handles passed to the
    /// failing call stay memory-safe to use and free, but their state is unspecified.
    SEA_ERR_PANIC = 6,
}

/// An error on its way to C: the status to return and the message to leave behind.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct FfiError {
    pub(crate) status: SeaStatus,
    pub(crate) message: String,
}

impl FfiError {
    /// An error with `status` and `message`.
    pub(crate) fn new(status: SeaStatus, message: impl Into<String>) -> Self {
        Self {
            status,
            message: message.into(),
        }
    }

    /// The argument called `what` was NULL.
    pub(crate) fn null(what: &str) -> Self {
        Self::new(
            SeaStatus::SEA_ERR_NULL,
            format!("argument `{what}` is NULL"),
        )
    }

    /// An argument out of its domain.
    pub(crate) fn invalid(message: impl Into<String>) -> Self {
        Self::new(SeaStatus::SEA_ERR_INVALID_ARGUMENT, message)
    }
}

impl From<sea_core::ParamError> for FfiError {
    fn from(e: sea_core::ParamError) -> Self {
        Self::new(SeaStatus::SEA_ERR_PARAM, e.to_string())
    }
}

impl From<sea_core::SeaError> for FfiError {
    fn from(e: sea_core::SeaError) -> Self {
        Self::new(SeaStatus::SEA_ERR_PARAM, e.to_string())
    }
}

impl From<sea_core::StepError> for FfiError {
    fn from(e: sea_core::StepError) -> Self {
        Self::invalid(e.to_string())
    }
}

impl From<sea_core::StateError> for FfiError {
    fn from(e: sea_core::StateError) -> Self {
        Self::new(SeaStatus::SEA_ERR_STATE, e.to_string())
    }
}

impl From<sea_core::coupling::CouplingError> for FfiError {
    fn from(e: sea_core::coupling::CouplingError) -> Self {
        Self::invalid(e.to_string())
    }
}

thread_local! {
    /// The message of the last failed call on this thread; empty after a successful one.
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

/// Leaves `message` as this thread's last error (NUL bytes, which C cannot hold, become `?`).
fn set_last_error(message: &str) {
    let c = CString::new(message.replace('\0', "?")).unwrap_or_default();
    // `try_with`: during thread teardown the slot may be gone; then there is nobody to tell.
    let _ = LAST_ERROR.try_with(|slot| *slot.borrow_mut() = c);
}

/// Clears this thread's last error.
fn clear_last_error() {
    let _ = LAST_ERROR.try_with(|slot| {
        if !slot.borrow().is_empty() {
            *slot.borrow_mut() = CString::default();
        }
    });
}

/// This thread's last error message (empty if the last call succeeded).
pub(crate) fn last_error() -> String {
    LAST_ERROR
        .try_with(|slot| slot.borrow().to_string_lossy().into_owned())
        .unwrap_or_default()
}

/// The text of a panic payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(no message)".to_string()
    }
}

/// Runs the body of an exported function: catches a panic, turns the result into a status and
/// records the message of an error (or clears it on success).
pub(crate) fn guard(name: &str, body: impl FnOnce() -> Result<(), FfiError>) -> SeaStatus {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            clear_last_error();
            SeaStatus::SEA_OK
        }
        Ok(Err(e)) => {
            set_last_error(&format!("{name}: {}", e.message));
            e.status
        }
        Err(payload) => {
            set_last_error(&format!(
                "{name}: internal error (Rust panic): {}",
                panic_text(payload.as_ref())
            ));
            SeaStatus::SEA_ERR_PANIC
        }
    }
}

/// Runs `body`, which must not fail, catching a panic: then `fallback` is returned.
pub(crate) fn guard_value<T>(fallback: T, body: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(body)).unwrap_or(fallback)
}

/// The message of the last call on this thread that failed, as a NUL-terminated UTF-8 string;
/// `""` if the last call that returns a `SeaStatus` succeeded. Never NULL.
///
/// The pointer stays valid until the next call on this thread of a function that returns a
/// `SeaStatus` (this function and `sea_last_error_copy` do not count); copy the text to keep it.
/// The string belongs to the library: do not free it.
#[no_mangle]
pub extern "C" fn sea_last_error_message() -> *const c_char {
    static EMPTY: &[u8] = b"\0";
    guard_value(EMPTY.as_ptr().cast(), || {
        LAST_ERROR
            .try_with(|slot| slot.borrow().as_ptr())
            .unwrap_or(EMPTY.as_ptr().cast())
    })
}

/// Copies this thread's last error message, NUL-terminated, into `buf` of `len` bytes, and
/// writes the bytes it needs (message plus NUL) into `*needed` when `needed` is not NULL.
///
/// Returns `SEA_ERR_BUFFER_TOO_SMALL` (writing nothing into `buf`) when `len` is less than that;
/// call with `buf = NULL, len = 0` to ask for the length. Unlike every other call, this one
/// leaves the last error message as it was, whatever it returns.
///
/// # Safety
/// `buf` must be NULL or point to `len` writable bytes; `needed` must be NULL or point to a
/// writable `size_t`.
#[no_mangle]
pub unsafe extern "C" fn sea_last_error_copy(
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
) -> SeaStatus {
    let message = last_error();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the caller's contract for `buf`, `len` and `needed`.
        unsafe { ffi::write_c_string(&message, buf, len, needed, "buf") }
    }));
    match result {
        Ok(Ok(())) => SeaStatus::SEA_OK,
        Ok(Err(e)) => e.status,
        Err(_) => SeaStatus::SEA_ERR_PANIC,
    }
}

/// The name of a status code, e.g. `"SEA_ERR_NULL"`, as a static NUL-terminated string (never
/// NULL, never freed); `"SEA_UNKNOWN_STATUS"` for a value that is not a status.
#[no_mangle]
pub extern "C" fn sea_status_name(status: i32) -> *const c_char {
    let name: &'static str = match status {
        0 => "SEA_OK\0",
        1 => "SEA_ERR_NULL\0",
        2 => "SEA_ERR_INVALID_ARGUMENT\0",
        3 => "SEA_ERR_PARAM\0",
        4 => "SEA_ERR_STATE\0",
        5 => "SEA_ERR_BUFFER_TOO_SMALL\0",
        6 => "SEA_ERR_PANIC\0",
        _ => "SEA_UNKNOWN_STATUS\0",
    };
    name.as_ptr().cast()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    fn message() -> String {
        // SAFETY: the pointer is a live NUL-terminated string until the next status call.
        unsafe { CStr::from_ptr(sea_last_error_message()) }
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn error_sets_message_and_success_clears_it() {
        let status = guard("f", || Err(FfiError::invalid("bad thing")));
        assert_eq!(status, SeaStatus::SEA_ERR_INVALID_ARGUMENT);
        assert_eq!(message(), "f: bad thing");
        assert_eq!(guard("g", || Ok(())), SeaStatus::SEA_OK);
        assert_eq!(message(), "");
    }

    #[test]
    fn panic_is_caught_and_reported() {
        let status = guard("boom", || panic!("kaboom {}", 42));
        assert_eq!(status, SeaStatus::SEA_ERR_PANIC);
        let m = message();
        assert!(m.contains("boom") && m.contains("kaboom 42"), "{m}");
        assert_eq!(guard_value(7, || panic!("x")), 7);
    }

    #[test]
    fn nul_bytes_in_a_message_do_not_lose_it() {
        let _ = guard("n", || Err(FfiError::invalid("a\0b")));
        assert_eq!(message(), "n: a?b");
    }

    #[test]
    fn last_error_is_per_thread() {
        let _ = guard("main", || Err(FfiError::invalid("here")));
        let other = std::thread::spawn(message).join().expect("thread");
        assert_eq!(other, "");
        assert_eq!(message(), "main: here");
    }

    #[test]
    fn copy_reports_needed_length_and_refuses_short_buffers() {
        let _ = guard("c", || Err(FfiError::invalid("12345")));
        let mut needed = 0usize;
        // SAFETY: NULL buffer of length 0, `needed` is a live usize.
        let s = unsafe { sea_last_error_copy(std::ptr::null_mut(), 0, &mut needed) };
        assert_eq!(s, SeaStatus::SEA_ERR_BUFFER_TOO_SMALL);
        assert_eq!(needed, "c: 12345".len() + 1);
        let mut buf = vec![1 as c_char; needed];
        // SAFETY: `buf` has `needed` writable bytes.
        let s = unsafe { sea_last_error_copy(buf.as_mut_ptr(), buf.len(), &mut needed) };
        assert_eq!(s, SeaStatus::SEA_OK);
        // SAFETY: the copy is NUL-terminated inside `buf`.
        let text = unsafe { CStr::from_ptr(buf.as_ptr()) };
        assert_eq!(text.to_str().expect("utf8"), "c: 12345");
        // The copy did not clear the message.
        assert_eq!(message(), "c: 12345");
    }

    #[test]
    fn status_names_match_the_enum() {
        for (s, n) in [
            (SeaStatus::SEA_OK, "SEA_OK"),
            (SeaStatus::SEA_ERR_NULL, "SEA_ERR_NULL"),
            (
                SeaStatus::SEA_ERR_INVALID_ARGUMENT,
                "SEA_ERR_INVALID_ARGUMENT",
            ),
            (SeaStatus::SEA_ERR_PARAM, "SEA_ERR_PARAM"),
            (SeaStatus::SEA_ERR_STATE, "SEA_ERR_STATE"),
            (
                SeaStatus::SEA_ERR_BUFFER_TOO_SMALL,
                "SEA_ERR_BUFFER_TOO_SMALL",
            ),
            (SeaStatus::SEA_ERR_PANIC, "SEA_ERR_PANIC"),
        ] {
            // SAFETY: static NUL-terminated string.
            let got = unsafe { CStr::from_ptr(sea_status_name(s as i32)) };
            assert_eq!(got.to_str().expect("utf8"), n);
        }
        // SAFETY: static NUL-terminated string.
        let unknown = unsafe { CStr::from_ptr(sea_status_name(99)) };
        assert_eq!(unknown.to_str().expect("utf8"), "SEA_UNKNOWN_STATUS");
    }
}
