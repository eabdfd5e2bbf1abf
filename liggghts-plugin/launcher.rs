//! `demcontact-liggghts`: LIGGGHTS 3.8 with the demcontact contact model
//! registered. Takes exactly the command line of `liggghts` (also under
//! `mpirun`); the body is LIGGGHTS's own `main` in
//! `liggghts-plugin/launcher.cpp`.

use std::os::raw::{c_char, c_int};

#[path = "../support/launcher.rs"]
#[allow(dead_code)]
mod common;

extern "C" {
    fn demcontact_liggghts_main(argc: c_int, argv: *mut *mut c_char) -> c_int;
}

fn main() {
    common::run_c_main(demcontact_liggghts_main)
}
