//! Build script of the LIGGGHTS plugin package (liggghts-plugin/Cargo.toml).
//!
//! - Debian's `libliggghts-dev` (3.8.0) lacks the generated `style_*_model.h`
//!   lists and ships an incomplete `fix_insert_stream_predefined.h` that does
//!   not compile. The shim is therefore compiled against a generated include
//!   directory: links to every installed LIGGGHTS header, the five style
//!   lists generated from the installed model headers (so the model ids match
//!   the library, which was built from the same headers), and a compilable
//!   declaration of `FixInsertStreamPredefined` (that fix is not part of
//!   LIGGGHTS-PUBLIC; the library's loops find no instance of it).
//! - The C++ is compiled with `cc` into a static archive that is linked,
//!   whole, into this package's cdylib `libdemcontact_liggghts.so` and its
//!   `demcontact-liggghts` launcher, together with libliggghts and MPI. The
//!   core package (libdemcontact.so/.a, the CLI) never sees LIGGGHTS.

use std::env;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const LIGGGHTS_INCLUDE: &str = "/usr/include/liggghts";

// Paths relative to this package (cargo runs the build script there).
const SOURCES: &[&str] = &[
    "registration.cpp",
    "settings_access.cpp",
    "run_report.cpp",
    "launcher.cpp",
];

const HEADERS: &[&str] = &[
    "normal_model_demcontact.h",
    "demcontact_liggghts.h",
    "fix_insert_stream_predefined.h",
    "../include/demcontact.h",
    "../cpp/demcontact.hpp",
    "../cpp/demcontact_host.hpp",
    "../cpp/demcontact_validity.hpp",
];

/// Model kinds of LIGGGHTS's granular model system: file prefix and macro.
const MODEL_KINDS: &[(&str, &str)] = &[
    ("surface", "SURFACE_MODEL"),
    ("normal", "NORMAL_MODEL"),
    ("tangential", "TANGENTIAL_MODEL"),
    ("cohesion", "COHESION_MODEL"),
    ("rolling", "ROLLING_MODEL"),
];

fn main() {
    for f in SOURCES.iter().chain(HEADERS) {
        println!("cargo:rerun-if-changed={f}");
    }
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=../support/cross_language_lto.rs");
    println!("cargo:rerun-if-changed=../support/mpi_paths.rs");
    println!("cargo:rerun-if-changed=../support/plugin_link.rs");
    // The host tests of tests/ are this package's: `#![cfg(demcontact_host
    // = "liggghts")]` (in the core package they compile to nothing).
    println!("cargo:rustc-check-cfg=cfg(demcontact_lto)");
    println!("cargo:rustc-check-cfg=cfg(demcontact_host, values(\"liggghts\", \"yade\", \"lammps\"))");
    println!("cargo:rustc-cfg=demcontact_host=\"liggghts\"");
    println!("cargo:rerun-if-env-changed=DEMCONTACT_LIGGGHTS_INCLUDE");
    println!("cargo:rerun-if-env-changed=DEMCONTACT_MPI_INCLUDE");

    let liggghts_include =
        PathBuf::from(env::var("DEMCONTACT_LIGGGHTS_INCLUDE").unwrap_or_else(|_| LIGGGHTS_INCLUDE.into()));
    if !liggghts_include.join("pair_gran_base.h").exists() {
        panic!(
            "demcontact-liggghts: LIGGGHTS headers not found in {} (install libliggghts-dev, or set \
             DEMCONTACT_LIGGGHTS_INCLUDE)",
            liggghts_include.display()
        );
    }
    let out = PathBuf::from(env::var("OUT_DIR").unwrap());
    let include = out.join("liggghts-include");
    make_include_dir(&liggghts_include, &include);

    let (mpi_include, mpi_libdir) = mpi_paths();
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .cargo_metadata(false)
        .std("c++11")
        .define("OMPI_SKIP_MPICXX", None)
        .include(&include)
        .include("../include")
        .include("../cpp")
        .include(".")
        .flag("-fvisibility=hidden")
        .flag("-fvisibility-inlines-hidden")
        // Fields of LIGGGHTS's SurfacesIntersectData are written one by one just
        // before the model runs; vector loads of two of them stall on store
        // forwarding (measured: the largest single cost in the shim).
        .flag_if_supported("-fno-tree-slp-vectorize")
        // LIGGGHTS headers are not warning-clean; our own code is compiled
        // with the same flags.
        .flag_if_supported("-Wno-unused-parameter")
        .flag_if_supported("-Wno-deprecated-copy")
        .flag_if_supported("-Wno-class-memaccess")
        .flag_if_supported("-Wno-sign-compare")
        .flag_if_supported("-Wno-unused-variable")
        .flag_if_supported("-Wno-unused-but-set-variable")
        .flag_if_supported("-Wno-misleading-indentation")
        .flag_if_supported("-Wno-reorder")
        .flag_if_supported("-Wno-overloaded-virtual")
        .flag_if_supported("-Wno-return-type")
        .flag_if_supported("-Wno-extra")
        // clang only (the cross-language LTO build)
        .flag_if_supported("-Wno-deprecated-register")
        .flag_if_supported("-Wno-unused-private-field");
    for dir in &mpi_include {
        build.include(dir);
    }
    if cross_language_lto() {
        // LLVM bitcode, so that the linker (rust-lld, which also links the
        // Rust bitcode) can inline the core's per-contact call into the shim.
        let cxx = env::var("DEMCONTACT_LTO_CXX").unwrap_or_else(|_| "clang++".into());
        let runs = Command::new(&cxx)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success());
        if !runs {
            panic!(
                "demcontact-liggghts with -Clinker-plugin-lto: the shim must be compiled by clang as LLVM \
                 bitcode, but `{cxx} --version` does not run (apt-get install clang, or set \
                 DEMCONTACT_LTO_CXX)"
            );
        }
        build.compiler(&cxx).flag("-flto=thin");
        println!("cargo:rustc-cfg=demcontact_lto");
    }
    for f in SOURCES {
        build.file(f);
    }
    build.compile("demcontact_liggghts_shim");
    let archive = out.join("libdemcontact_liggghts_shim.a");

    // Link flags: the whole archive (the static constructor that registers
    // the model must be kept), then LIGGGHTS, MPI and the C++ runtime.
    link_plugin(&archive, "liggghts", &mpi_libdir, "demcontact-liggghts");
}

include!("../support/cross_language_lto.rs");

/// A directory with links to all LIGGGHTS headers plus the generated ones.
fn make_include_dir(liggghts: &Path, dir: &Path) {
    let _ = fs::remove_dir_all(dir);
    fs::create_dir_all(dir).expect("cannot create the LIGGGHTS include directory");
    let mut headers: Vec<PathBuf> = fs::read_dir(liggghts)
        .expect("cannot read the LIGGGHTS include directory")
        .map(|e| e.expect("cannot read the LIGGGHTS include directory").path())
        .collect();
    headers.sort();
    for h in &headers {
        let name = h.file_name().unwrap();
        if name == "fix_insert_stream_predefined.h" {
            continue;
        }
        std::os::unix::fs::symlink(h, dir.join(name)).expect("cannot link a LIGGGHTS header");
    }
    fs::copy(
        "fix_insert_stream_predefined.h",
        dir.join("fix_insert_stream_predefined.h"),
    )
    .expect("cannot copy fix_insert_stream_predefined.h");
    for (kind, mac) in MODEL_KINDS {
        let prefix = format!("{kind}_model_");
        let mut list = String::from("/* generated by liggghts-plugin/build.rs */\n");
        for h in &headers {
            let name = h.file_name().unwrap().to_string_lossy().into_owned();
            if !(name.starts_with(&prefix) && name.ends_with(".h")) {
                continue;
            }
            let text = fs::read_to_string(h).unwrap_or_default();
            // Model headers start with `#ifdef NORMAL_MODEL NORMAL_MODEL(...)`;
            // base headers (`#ifndef NORMAL_MODEL`) are not models.
            if text.lines().any(|l| l.trim() == format!("#ifdef {mac}")) {
                list.push_str(&format!("#include \"{name}\"\n"));
            }
        }
        fs::write(dir.join(format!("style_{kind}_model.h")), list).expect("cannot write a style header");
    }
}

include!("../support/mpi_paths.rs");
include!("../support/plugin_link.rs");
