//! Build script of the core: nothing to compile (the host shims are built by
//! their own packages, liggghts-plugin/build.rs and yade-plugin/build.rs);
//! with `--features header-check`, bindings of include/demcontact.h for
//! tests/header.rs.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    // The host tests (tests/liggghts_*.rs, tests/yade_*.rs) are targets of
    // the plugin packages, whose build scripts set these cfgs; in this
    // package they compile to nothing.
    println!("cargo:rustc-check-cfg=cfg(demcontact_lto)");
    println!("cargo:rustc-check-cfg=cfg(demcontact_host, values(\"liggghts\", \"yade\", \"lammps\"))");
    // The cross-language LTO build of the LIGGGHTS plugin (docs/liggghts.md,
    // *Speed*): the core's per-contact entry point is marked for inlining
    // into the shim (src/ffi.rs); the plugin's build script compiles the shim
    // as bitcode on the same condition.
    if cross_language_lto() {
        println!("cargo:rustc-cfg=demcontact_lto");
    }
    println!("cargo:rerun-if-changed=include/demcontact.h");
    #[cfg(feature = "header-check")]
    header_check();
}

/// True when the Rust code is built with `-Clinker-plugin-lto` (the last
/// occurrence wins, as for rustc); the same test as liggghts-plugin/build.rs.
fn cross_language_lto() -> bool {
    let flags = std::env::var("CARGO_ENCODED_RUSTFLAGS").unwrap_or_default();
    let args: Vec<&str> = flags.split('\x1f').collect();
    let mut on = false;
    for (k, a) in args.iter().enumerate() {
        let opt = match a.strip_prefix("-C") {
            Some("") => args.get(k + 1).copied().unwrap_or(""),
            Some(o) => o,
            None => continue,
        };
        if let Some(v) = opt.strip_prefix("linker-plugin-lto") {
            on = !matches!(v, "=no" | "=n" | "=off" | "=false");
        }
    }
    on
}

/// Generates Rust declarations from `include/demcontact.h` for
/// `tests/header.rs`: `header_bindings.rs` with bindgen's own types (layout
/// and constants), and `header_functions.rs` with the structs left out so the
/// declarations name the Rust definitions of `src/ffi.rs` (signatures).
#[cfg(feature = "header-check")]
fn header_check() {
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").unwrap());
    let base = || {
        bindgen::Builder::default()
            .header("include/demcontact.h")
            .allowlist_type("dc_.*")
            .layout_tests(false)
    };
    base()
        .allowlist_var("DC_.*")
        .generate()
        .expect("bindgen could not parse include/demcontact.h")
        .write_to_file(out.join("header_bindings.rs"))
        .expect("could not write header bindings");
    let mut functions = base().allowlist_function("dc_.*");
    for t in [
        "dc_status",
        "dc_error",
        "dc_normal_model",
        "dc_separation",
        "dc_damping_kind",
        "dc_tangential_model",
        "dc_law_config",
        "dc_pair",
        "dc_contact",
        "dc_contact_state",
        "dc_force",
        "dc_law",
        "dc_model_info",
    ] {
        functions = functions.blocklist_type(t);
    }
    functions
        .generate()
        .expect("bindgen could not parse include/demcontact.h")
        .write_to_file(out.join("header_functions.rs"))
        .expect("could not write header bindings");
}
