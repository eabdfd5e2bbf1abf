//! Build script of the LAMMPS plugin package (lammps-plugin/Cargo.toml).
//!
//! Debian's liblammps-dev ships only part of LAMMPS's C++ headers (no
//! fmt/, GRANULAR/, fix_neigh_history.h, lammpsplugin.h, version.h), so the
//! shim is compiled against the headers of the source package of exactly
//! the installed version, which `scripts/lammps-headers.sh` (called by
//! scripts/install-deps.sh) puts in target/lammps-src/<version>/src, or
//! against DEMCONTACT_LAMMPS_SRC. The C++ goes into a static archive linked
//! whole into libdemcontact_lammps.so and the demcontact-lammps launcher,
//! with liblammps and MPI.

use std::env;
use std::path::PathBuf;
use std::process::Command;

const SOURCES: &[&str] = &[
    "pair_demcontact.cpp",
    "fix_wall_gran_demcontact.cpp",
    "registration.cpp",
    "launcher.cpp",
];
const HEADERS: &[&str] = &[
    "../support/mpi_paths.rs",
    "../support/plugin_link.rs",
    "pair_demcontact.h",
    "fix_wall_gran_demcontact.h",
    "deck_keywords.h",
    "run_warnings.h",
    "../cpp/demcontact_validity.hpp",
    "../include/demcontact.h",
    "../cpp/demcontact_host.hpp",
];

fn main() {
    for f in SOURCES.iter().chain(HEADERS) {
        println!("cargo:rerun-if-changed={f}");
    }
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rustc-check-cfg=cfg(demcontact_host, values(\"liggghts\", \"yade\", \"lammps\"))");
    println!("cargo:rustc-check-cfg=cfg(demcontact_lto)");
    println!("cargo:rustc-cfg=demcontact_host=\"lammps\"");
    println!("cargo:rerun-if-env-changed=DEMCONTACT_LAMMPS_SRC");

    let src = lammps_src();
    println!("cargo:rerun-if-changed={}", src.display());
    let (mpi_include, mpi_libdir) = mpi_paths();
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .cargo_metadata(false)
        .std("c++11")
        .define("OMPI_SKIP_MPICXX", None)
        // the size of tagint/bigint of Debian's build (lmp -h)
        .define("LAMMPS_SMALLBIG", None)
        .include(&src)
        .include(src.join("GRANULAR"))
        .include("../include")
        .include("../cpp")
        .include(".")
        .flag("-fvisibility=hidden")
        .flag("-fvisibility-inlines-hidden")
        .flag_if_supported("-Wno-unused-parameter");
    for dir in &mpi_include {
        build.include(dir);
    }
    for f in SOURCES {
        build.file(f);
    }
    build.compile("demcontact_lammps_shim");
    let archive = PathBuf::from(env::var("OUT_DIR").unwrap()).join("libdemcontact_lammps_shim.a");
    link_plugin(&archive, "lammps", &mpi_libdir, "demcontact-lammps");
}

/// LAMMPS's source headers for the installed version.
fn lammps_src() -> PathBuf {
    if let Ok(dir) = env::var("DEMCONTACT_LAMMPS_SRC") {
        return PathBuf::from(dir);
    }
    let version = Command::new("dpkg-query")
        .args(["-W", "-f=${Version}", "lammps"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
        .unwrap_or_else(|| panic!("demcontact-lammps: LAMMPS is not installed (apt-get install lammps liblammps-dev)"));
    let root = PathBuf::from(env::var("CARGO_MANIFEST_DIR").unwrap()).join("..");
    let dir = root.join("target/lammps-src").join(&version).join("src");
    if !dir.join("pair.h").exists() || !dir.join("fix_neigh_history.h").exists() {
        panic!(
            "demcontact-lammps: the C++ headers of LAMMPS {version} are not in {} (run `bash \
             scripts/lammps-headers.sh`, which scripts/install-deps.sh calls, or set DEMCONTACT_LAMMPS_SRC)",
            dir.display()
        );
    }
    dir
}

include!("../support/mpi_paths.rs");
include!("../support/plugin_link.rs");
