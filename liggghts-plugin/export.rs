//! Exports the LIGGGHTS registration from `libdemcontact.so` (feature
//! `liggghts`). rustc's version script for a cdylib exports only symbols
//! defined in Rust, so the C++ shim's entry points are re-exported here; see
//! `liggghts-plugin/demcontact_liggghts.h`.

use std::os::raw::c_int;

extern "C" {
    fn demcontact_liggghts_register_impl() -> c_int;
}

/// Registers the demcontact model in LIGGGHTS's granular factories
/// (idempotent); 0 on success. Declared in `liggghts-plugin/demcontact_liggghts.h`.
#[no_mangle]
pub extern "C" fn demcontact_liggghts_register() -> c_int {
    // SAFETY: a C++ function without arguments that catches nothing and
    // only touches LIGGGHTS's factory tables.
    unsafe { demcontact_liggghts_register_impl() }
}
