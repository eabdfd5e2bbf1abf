//! Build script: host shims are compiled only when their cargo feature is on,
//! so the core never needs LIGGGHTS or YADE.

#[cfg(feature = "yade")]
#[path = "yade-plugin/build_shim.rs"]
mod yade_shim;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=include/demcontact.h");
    #[cfg(feature = "header-check")]
    header_check();
    #[cfg(feature = "yade")]
    yade_shim::build();
}

/// Generates Rust declarations from `include/demcontact.h`; `tests/header.rs`
/// checks them against the Rust definitions in `src/ffi.rs`.
#[cfg(feature = "header-check")]
fn header_check() {
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    bindgen::Builder::default()
        .header("include/demcontact.h")
        .allowlist_function("dc_.*")
        .allowlist_type("dc_.*")
        .allowlist_var("DC_.*")
        .generate()
        .expect("bindgen could not parse include/demcontact.h")
        .write_to_file(out.join("header_bindings.rs"))
        .expect("could not write header bindings");
}
