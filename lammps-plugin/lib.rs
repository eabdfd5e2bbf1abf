//! `libdemcontact_lammps.so`: the core's C ABI (every `dc_*` function of
//! include/demcontact.h) plus the LAMMPS shim of `pair_style demcontact`.
//! LAMMPS builds with the PLUGIN package load it with `plugin load`
//! (`lammpsplugin_init`, defined in C++); Debian's build has no PLUGIN
//! package, so a deck registers the style through LAMMPS's python command
//! (docs/lammps.md), which calls [`demcontact_lammps_register`].
//!
//! rustc's version script for a cdylib exports only symbols defined in Rust,
//! so the C++ entry points are re-exported here.

use std::os::raw::{c_char, c_int, c_void};

pub use demcontact::ffi;

extern "C" {
    fn demcontact_lammps_register_impl(lmp: *mut c_void, why: *mut c_char, n: usize) -> c_int;
    fn lammpsplugin_init_impl(lmp: *mut c_void, handle: *mut c_void, regfunc: *mut c_void);
}

/// Registers `pair_style demcontact` in the LAMMPS instance `lmp` (a
/// `LAMMPS_NS::LAMMPS *`); 0 on success, else a message in `why` (`n`
/// bytes): not a LAMMPS instance, or a LAMMPS other than the one this
/// library was built against.
///
/// # Safety
/// `lmp` is null or a live LAMMPS instance; `why` holds `n` bytes.
#[no_mangle]
pub unsafe extern "C" fn demcontact_lammps_register(lmp: *mut c_void, why: *mut c_char, n: usize) -> c_int {
    demcontact_lammps_register_impl(lmp, why, n)
}

/// The standard LAMMPS plugin entry (`plugin load libdemcontact_lammps.so`).
///
/// # Safety
/// Called by LAMMPS's plugin loader with its own arguments.
#[no_mangle]
pub unsafe extern "C" fn lammpsplugin_init(lmp: *mut c_void, handle: *mut c_void, regfunc: *mut c_void) {
    lammpsplugin_init_impl(lmp, handle, regfunc)
}
