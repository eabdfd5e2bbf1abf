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
    common::run_c_main(demcontact_lammps_main)
}
