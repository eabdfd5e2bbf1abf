//! `demcontact-lammps`: Debian's LAMMPS with `pair_style demcontact`
//! registered. Takes exactly the command line of `lmp` (also under
//! `mpirun`); the body is LAMMPS's own `main` in `lammps-plugin/launcher.cpp`.

use std::os::raw::{c_char, c_int};

#[path = "../support/launcher.rs"]
#[allow(dead_code)]
mod common;

extern "C" {
    fn demcontact_lammps_main(argc: c_int, argv: *mut *mut c_char) -> c_int;
}

fn main() {
    // The C++ shim calls the core through the C ABI: referencing the `dc_*`
    // functions here keeps their definitions (from the rlib) in the
    // executable for it.
    use demcontact::ffi;
    std::hint::black_box([
        ffi::dc_law_new as *const (),
        ffi::dc_law_free as *const (),
        ffi::dc_law_evaluate as *const (),
        ffi::dc_law_config_default as *const (),
        ffi::dc_pair_from_spheres as *const (),
        ffi::dc_law_stable_timestep as *const (),
        ffi::dc_status_name as *const (),
        ffi::dc_calibrate as *const (),
        ffi::dc_law_info as *const (),
        ffi::dc_normal_model_count as *const (),
        ffi::dc_normal_model_name as *const (),
        ffi::dc_tangential_model_count as *const (),
        ffi::dc_tangential_model_name as *const (),
        ffi::dc_separation_count as *const (),
        ffi::dc_separation_name as *const (),
    ]);
    // Arguments as the C runtime would pass them; the strings live until
    // exit.
    let args: Vec<*mut c_char> = common::c_args().into_iter().map(|a| a.into_raw()).collect();
    let argc = args.len() as c_int;
    let mut argv = args;
    argv.push(std::ptr::null_mut());
    let rc = unsafe { demcontact_lammps_main(argc, argv.as_mut_ptr()) };
    std::process::exit(rc);
}
