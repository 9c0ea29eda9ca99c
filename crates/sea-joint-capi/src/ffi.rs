//! Checked conversions at the C boundary: raw pointers to references, C strings to `&str`,
//! caller arrays to owned vectors, and values into caller memory.
//!
//! Every helper checks for NULL (returning [`SeaStatus::SEA_ERR_NULL`] naming the argument) and
//! for lengths that no allocation can have. Inputs are copied out of caller memory before any
//! output is written, so overlapping input and output arrays are not undefined behaviour.
//! Reads and writes of plain values are unaligned-tolerant.

use std::ffi::{c_char, CStr};

use crate::error::{FfiError, SeaStatus};

/// Borrows `*ptr` immutably for the call.
///
/// # Safety
/// `ptr` is NULL or points to a live `T` that nothing mutates during the returned borrow.
pub(crate) unsafe fn borrow<'a, T>(ptr: *const T, what: &str) -> Result<&'a T, FfiError> {
    // SAFETY: NULL is mapped to `None`; otherwise the caller guarantees a live, unaliased `T`.
    unsafe { ptr.as_ref() }.ok_or_else(|| FfiError::null(what))
}

/// Borrows `*ptr` mutably for the call.
///
/// # Safety
/// `ptr` is NULL or points to a live `T` that nothing else reads or writes during the returned
/// borrow.
pub(crate) unsafe fn borrow_mut<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, FfiError> {
    // SAFETY: NULL is mapped to `None`; otherwise the caller guarantees exclusive access.
    unsafe { ptr.as_mut() }.ok_or_else(|| FfiError::null(what))
}

/// Copies the plain value at `ptr`.
///
/// # Safety
/// `ptr` is NULL or points to `size_of::<T>()` readable bytes holding a valid `T` (for the
/// `#[repr(C)]` structs of `f64`, `u32` and `u64` fields used here, any bytes are).
pub(crate) unsafe fn read<T: Copy>(ptr: *const T, what: &str) -> Result<T, FfiError> {
    if ptr.is_null() {
        return Err(FfiError::null(what));
    }
    // SAFETY: non-NULL and readable by the caller's contract; no alignment is assumed.
    Ok(unsafe { ptr.read_unaligned() })
}

/// Fails if an out-pointer is NULL.
pub(crate) fn check_out<T>(ptr: *mut T, what: &str) -> Result<(), FfiError> {
    if ptr.is_null() {
        Err(FfiError::null(what))
    } else {
        Ok(())
    }
}

/// Writes the value `make` gives to the out-pointer `out` (called `what`): a NULL `out` is
/// refused before `make` runs, and nothing is written when `make` fails.
///
/// # Safety
/// `out` is NULL or points to `size_of::<T>()` writable bytes.
pub(crate) unsafe fn write_out<T>(
    out: *mut T,
    what: &str,
    make: impl FnOnce() -> Result<T, FfiError>,
) -> Result<(), FfiError> {
    check_out(out, what)?;
    let value = make()?;
    // SAFETY: non-NULL (checked above) and writable by the caller's contract.
    unsafe { write(out, value) };
    Ok(())
}

/// Writes `value` to `ptr`, which was checked non-NULL by [`check_out`].
///
/// # Safety
/// `ptr` is non-NULL and points to `size_of::<T>()` writable bytes.
pub(crate) unsafe fn write<T>(ptr: *mut T, value: T) {
    // SAFETY: the caller's contract; no alignment is assumed.
    unsafe { ptr.write_unaligned(value) }
}

/// Makes a new handle for the handle out-pointer `out`: NULL is refused and `*out` is set to
/// NULL before `make` runs, so that a failed call leaves no dangling handle behind; then the
/// value `make` gives moves to the heap and its handle is written to `*out`.
///
/// # Safety
/// `out` is NULL or points to a writable pointer.
pub(crate) unsafe fn new_handle<T>(
    out: *mut *mut T,
    make: impl FnOnce() -> Result<T, FfiError>,
) -> Result<(), FfiError> {
    check_out(out, "out")?;
    // SAFETY: non-NULL and writable by the caller's contract.
    unsafe { write(out, std::ptr::null_mut()) };
    let handle = Box::into_raw(Box::new(make()?));
    // SAFETY: as above.
    unsafe { write(out, handle) };
    Ok(())
}

/// Drops a handle made by [`new_handle`]; NULL is ignored.
///
/// # Safety
/// `ptr` is NULL or a handle from [`new_handle`] of the same `T` that has not been freed, and
/// is not used afterwards.
pub(crate) unsafe fn free_handle<T>(ptr: *mut T) {
    if !ptr.is_null() {
        // SAFETY: `ptr` came from `Box::into_raw` of a `Box<T>` and is freed once.
        drop(unsafe { Box::from_raw(ptr) });
    }
}

/// Refuses an element count whose byte size no allocation can have.
fn check_len<T>(len: usize, what: &str) -> Result<(), FfiError> {
    let max = isize::MAX as usize / size_of::<T>().max(1);
    if len > max {
        Err(FfiError::invalid(format!(
            "length {len} of `{what}` is larger than any array can be"
        )))
    } else {
        Ok(())
    }
}

/// Copies `len` values from the caller's array `ptr` (which may be NULL only if `len` is 0).
///
/// # Safety
/// `ptr` is NULL or points to `len` readable values of `T`.
pub(crate) unsafe fn read_array<T: Copy>(
    ptr: *const T,
    len: usize,
    what: &str,
) -> Result<Vec<T>, FfiError> {
    if len == 0 {
        return Ok(Vec::new());
    }
    if ptr.is_null() {
        return Err(FfiError::null(what));
    }
    check_len::<T>(len, what)?;
    let mut out = Vec::with_capacity(len);
    for i in 0..len {
        // SAFETY: `i < len` and the caller guarantees `len` readable values; no alignment is
        // assumed.
        out.push(unsafe { ptr.add(i).read_unaligned() });
    }
    Ok(out)
}

/// Copies `len` values from the caller's array `ptr` (which may be NULL only if `len` is 0) into
/// `buf`, replacing what it held. Allocates only when `buf` has less capacity than `len`.
///
/// # Safety
/// `ptr` is NULL or points to `len` readable values of `T`.
pub(crate) unsafe fn read_array_into<T: Copy>(
    ptr: *const T,
    len: usize,
    what: &str,
    buf: &mut Vec<T>,
) -> Result<(), FfiError> {
    buf.clear();
    // SAFETY: the caller's contract for `ptr` and `len`.
    unsafe { read_each(ptr, len, what, |_, v| buf.push(v)) }?;
    Ok(())
}

/// Calls `each(i, ptr[i])` for the `len` values of the caller's array `ptr` (which may be NULL
/// only if `len` is 0), after checking the pointer and the length. Allocates nothing.
///
/// # Safety
/// `ptr` is NULL or points to `len` readable values of `T`.
pub(crate) unsafe fn read_each<T: Copy>(
    ptr: *const T,
    len: usize,
    what: &str,
    mut each: impl FnMut(usize, T),
) -> Result<(), FfiError> {
    if len == 0 {
        return Ok(());
    }
    if ptr.is_null() {
        return Err(FfiError::null(what));
    }
    check_len::<T>(len, what)?;
    for i in 0..len {
        // SAFETY: `i < len` and the caller guarantees `len` readable values; no alignment is
        // assumed.
        each(i, unsafe { ptr.add(i).read_unaligned() });
    }
    Ok(())
}

/// Checks that `ptr` can receive `len` values: non-NULL unless `len` is 0.
pub(crate) fn check_out_array<T>(ptr: *mut T, len: usize, what: &str) -> Result<(), FfiError> {
    if len > 0 && ptr.is_null() {
        return Err(FfiError::null(what));
    }
    check_len::<T>(len, what)
}

/// Writes `values` into the caller's array `ptr`, checked by [`check_out_array`] for at least
/// `values.len()` elements.
///
/// # Safety
/// `ptr` points to at least `values.len()` writable values of `T`.
pub(crate) unsafe fn write_array<T: Copy>(ptr: *mut T, values: &[T]) {
    for (i, v) in values.iter().enumerate() {
        // SAFETY: `i < values.len()`, within the caller's array; no alignment is assumed.
        unsafe { ptr.add(i).write_unaligned(*v) };
    }
}

/// Reads a NUL-terminated UTF-8 string.
///
/// # Safety
/// `ptr` is NULL or points to a NUL-terminated string that stays unchanged during the call.
pub(crate) unsafe fn c_str<'a>(ptr: *const c_char, what: &str) -> Result<&'a str, FfiError> {
    if ptr.is_null() {
        return Err(FfiError::null(what));
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    let s = unsafe { CStr::from_ptr(ptr) };
    s.to_str().map_err(|e| {
        FfiError::invalid(format!(
            "`{what}` is not valid UTF-8 (byte {})",
            e.valid_up_to()
        ))
    })
}

/// Copies `text` NUL-terminated into `buf` of `len` bytes, reporting the bytes needed through
/// `needed` (optional). Writes nothing into `buf` when it is too short.
///
/// # Safety
/// `buf` is NULL or points to `len` writable bytes; `needed` is NULL or writable.
pub(crate) unsafe fn write_c_string(
    text: &str,
    buf: *mut c_char,
    len: usize,
    needed: *mut usize,
    what: &str,
) -> Result<(), FfiError> {
    let need = text.len() + 1;
    if !needed.is_null() {
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { write(needed, need) };
    }
    check_out_array(buf, len, what)?;
    if len < need {
        return Err(FfiError::new(
            SeaStatus::SEA_ERR_BUFFER_TOO_SMALL,
            format!("`{what}` holds {len} bytes, {need} are needed"),
        ));
    }
    let bytes: Vec<c_char> = text
        .bytes()
        .chain(std::iter::once(0))
        .map(|b| b as c_char)
        .collect();
    // SAFETY: `buf` has `len >= need = bytes.len()` writable bytes.
    unsafe { write_array(buf, &bytes) };
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_pointers_are_errors_naming_the_argument() {
        // SAFETY: NULL is allowed and refused.
        let e = unsafe { borrow::<f64>(std::ptr::null(), "x") }.expect_err("null");
        assert_eq!(e.status, SeaStatus::SEA_ERR_NULL);
        assert!(e.message.contains("`x`"));
        // SAFETY: NULL is allowed and refused.
        let e = unsafe { read_array::<f64>(std::ptr::null(), 3, "arr") }.expect_err("null");
        assert_eq!(e.status, SeaStatus::SEA_ERR_NULL);
        // SAFETY: a zero-length array may be NULL.
        let v = unsafe { read_array::<f64>(std::ptr::null(), 0, "arr") }.expect("empty");
        assert!(v.is_empty());
        // SAFETY: NULL is allowed and refused.
        let e = unsafe { c_str(std::ptr::null(), "name") }.expect_err("null");
        assert_eq!(e.status, SeaStatus::SEA_ERR_NULL);
    }

    #[test]
    fn absurd_lengths_are_refused_before_reading() {
        let x = 1.0f64;
        // SAFETY: the length is refused before anything past `x` is read.
        let e = unsafe { read_array(&x, usize::MAX, "arr") }.expect_err("too long");
        assert_eq!(e.status, SeaStatus::SEA_ERR_INVALID_ARGUMENT);
    }

    #[test]
    fn non_utf8_strings_are_refused() {
        let bytes = [0xffu8 as c_char, 0];
        // SAFETY: NUL-terminated.
        let e = unsafe { c_str(bytes.as_ptr(), "s") }.expect_err("bad utf8");
        assert_eq!(e.status, SeaStatus::SEA_ERR_INVALID_ARGUMENT);
    }

    #[test]
    fn strings_are_written_only_when_they_fit() {
        let mut buf = [7 as c_char; 4];
        let mut need = 0;
        // SAFETY: `buf` has 4 writable bytes.
        let e = unsafe { write_c_string("abcd", buf.as_mut_ptr(), 4, &mut need, "buf") };
        assert_eq!(
            e.expect_err("short").status,
            SeaStatus::SEA_ERR_BUFFER_TOO_SMALL
        );
        assert_eq!(need, 5);
        assert_eq!(buf, [7; 4]);
        // SAFETY: as above.
        unsafe { write_c_string("abc", buf.as_mut_ptr(), 4, std::ptr::null_mut(), "buf") }
            .expect("fits");
        assert_eq!(buf, [97, 98, 99, 0]);
    }
}
