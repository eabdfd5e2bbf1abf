//! Build script of the YADE plugin package (yade-plugin/Cargo.toml).
//!
//! Compiles plugin.cpp with `cc` into a static archive that is linked, whole,
//! into this package's cdylib `libdemcontact_yade.so` only
//! (`cargo_metadata(false)` plus `rustc-cdylib-link-arg`): the launcher, the
//! test binaries and the core package never see YADE. The defines match
//! Debian's YADE 2023.02a build (yade-double): Eigen unvectorised and
//! unaligned, OpenMP on.

use std::path::{Path, PathBuf};

/// Where Debian's yade-double keeps libyade.so and the plugin libraries.
const YADE_LIB_DIR: &str = "/usr/lib/x86_64-linux-gnu/yade-double";

fn main() {
    let plugin = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let root = plugin.parent().expect("yade-plugin/ has a parent").to_path_buf();
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    for f in ["plugin.cpp", "yade_abi.hpp", "build.rs"] {
        println!("cargo:rerun-if-changed={}", plugin.join(f).display());
    }
    for f in [
        "cpp/demcontact.hpp",
        "cpp/demcontact_host.hpp",
        "cpp/demcontact_validity.hpp",
        "include/demcontact.h",
    ] {
        println!("cargo:rerun-if-changed={}", root.join(f).display());
    }
    // The host tests of tests/ are this package's: `#![cfg(demcontact_host
    // = "yade")]` (in the core package they compile to nothing).
    println!("cargo:rustc-check-cfg=cfg(demcontact_lto)");
    println!("cargo:rustc-check-cfg=cfg(demcontact_host, values(\"liggghts\", \"yade\", \"lammps\"))");
    println!("cargo:rustc-cfg=demcontact_host=\"yade\"");

    let lib_dir = Path::new(YADE_LIB_DIR);
    for needed in ["libyade.so", "libpkg_common.so", "libpkg_dem.so"] {
        if !lib_dir.join(needed).exists() {
            panic!(
                "demcontact-yade: {} not found; install Debian's YADE 2023.02a (apt-get install yade \
                 libboost-python1.74-dev libboost-serialization1.74-dev libeigen3-dev libpython3.11-dev)",
                lib_dir.join(needed).display()
            );
        }
    }
    // Debian's interpreter (YADE runs on /usr/bin/python3 = 3.11), never
    // another python3 that may come first on PATH.
    let python_inc = Path::new("/usr/include/python3.11");
    if !python_inc.join("Python.h").exists() {
        panic!("demcontact-yade: /usr/include/python3.11/Python.h not found (apt-get install libpython3.11-dev)");
    }

    cc::Build::new()
        .cpp(true)
        .cargo_metadata(false)
        .file(plugin.join("plugin.cpp"))
        .include(&plugin)
        .include(root.join("include"))
        .include(root.join("cpp"))
        .include("/usr/include/eigen3")
        .include(python_inc)
        .flag("-std=c++17")
        .flag("-fPIC")
        .flag("-fvisibility-inlines-hidden")
        .flag_if_supported("-Wno-unused-parameter")
        .flag_if_supported("-Wno-deprecated-copy")
        .flag_if_supported("-Wno-deprecated-declarations")
        .define("EIGEN_DONT_VECTORIZE", None)
        .define("EIGEN_DONT_ALIGN", None)
        .define("EIGEN_DONT_PARALLELIZE", None)
        .define("BOOST_PYTHON_NO_LIB", None)
        .define("BOOST_BIND_GLOBAL_PLACEHOLDERS", None)
        .define("BOOST_ALLOW_DEPRECATED_HEADERS", None)
        .opt_level(2)
        .compile("demcontact_yade_shim");

    let archive = out.join("libdemcontact_yade_shim.a");
    let arg = |a: &str| println!("cargo:rustc-cdylib-link-arg={a}");
    arg("-Wl,--whole-archive");
    arg(archive.to_str().expect("utf-8 OUT_DIR"));
    arg("-Wl,--no-whole-archive");
    arg(&format!("-L{YADE_LIB_DIR}"));
    arg(&format!("-Wl,-rpath,{YADE_LIB_DIR}"));
    for l in [
        "yade",
        "pkg_common",
        "pkg_dem",
        "boost_python311",
        "boost_serialization",
        "python3.11",
        "stdc++",
    ] {
        arg(&format!("-l{l}"));
    }
    // Every YADE symbol the declarations use must exist in these libraries.
    arg("-Wl,--no-undefined");
}
