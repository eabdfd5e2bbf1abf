//! Build of the YADE shim (cargo feature `yade`), included by the root
//! build.rs as `mod yade_shim`.
//!
//! Compiles yade-plugin/plugin.cpp with `cc` into a static archive that is
//! linked, whole, into the cdylib `libdemcontact.so` only (`cargo_metadata(false)`
//! plus `rustc-cdylib-link-arg`): the rlib, the `demcontact` CLI and the test
//! binaries never see YADE. The defines match Debian's YADE 2023.02a build
//! (yade-double): Eigen unvectorised and unaligned, OpenMP on.

use std::path::{Path, PathBuf};

/// Where Debian's yade-double keeps libyade.so and the plugin libraries.
pub const YADE_LIB_DIR: &str = "/usr/lib/x86_64-linux-gnu/yade-double";

pub fn build() {
    let manifest = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    let plugin = manifest.join("yade-plugin");
    for f in ["plugin.cpp", "yade_abi.hpp", "build_shim.rs"] {
        println!("cargo:rerun-if-changed={}", plugin.join(f).display());
    }
    println!(
        "cargo:rerun-if-changed={}",
        manifest.join("cpp/demcontact.hpp").display()
    );

    let lib_dir = Path::new(YADE_LIB_DIR);
    for needed in ["libyade.so", "libpkg_common.so", "libpkg_dem.so"] {
        if !lib_dir.join(needed).exists() {
            panic!(
                "feature `yade`: {} not found; install Debian's YADE 2023.02a (apt-get install yade \
                 libboost-python1.74-dev libboost-serialization1.74-dev libeigen3-dev libpython3.11-dev)",
                lib_dir.join(needed).display()
            );
        }
    }
    // Debian's interpreter (YADE runs on /usr/bin/python3 = 3.11), never
    // another python3 that may come first on PATH.
    let python_inc = Path::new("/usr/include/python3.11");
    if !python_inc.join("Python.h").exists() {
        panic!("feature `yade`: /usr/include/python3.11/Python.h not found (apt-get install libpython3.11-dev)");
    }

    cc::Build::new()
        .cpp(true)
        .cargo_metadata(false)
        .file(plugin.join("plugin.cpp"))
        .include(&plugin)
        .include(manifest.join("include"))
        .include(manifest.join("cpp"))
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
