//! The C ABI's arguments: pointers that may be NULL, C strings, and text
//! buffers (the bottom of src/ffi/, used by every export).

use crate::error::Error;
use std::ffi::c_char;

#[inline]
pub(crate) fn non_null<'a, T>(p: *const T, parameter: &'static str) -> Result<&'a T, Error> {
    // SAFETY: the caller passes a valid pointer or NULL, as documented.
    unsafe { p.as_ref() }.ok_or(Error::NullPointer { parameter })
}

#[inline]
pub(crate) fn non_null_mut<'a, T>(p: *mut T, parameter: &'static str) -> Result<&'a mut T, Error> {
    // SAFETY: as above.
    unsafe { p.as_mut() }.ok_or(Error::NullPointer { parameter })
}

/// Reads the C string `s` (invalid UTF-8 is replaced, so it matches no name
/// and an error shows it).
pub(crate) unsafe fn string_arg<'a>(
    s: *const c_char,
    parameter: &'static str,
) -> Result<std::borrow::Cow<'a, str>, Error> {
    let s = non_null(s, parameter)?;
    Ok(std::ffi::CStr::from_ptr(s).to_string_lossy())
}

/// Copies `text` (truncated on a char boundary) NUL-terminated into `buf`.
pub(crate) fn copy_text(buf: &mut [c_char], text: &str) {
    if buf.is_empty() {
        return;
    }
    let mut n = text.len().min(buf.len() - 1);
    while !text.is_char_boundary(n) {
        n -= 1;
    }
    for (dst, &src) in buf.iter_mut().zip(text.as_bytes()[..n].iter()) {
        *dst = src as c_char;
    }
    buf[n] = 0;
}
