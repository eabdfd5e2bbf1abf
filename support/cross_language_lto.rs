// Included (`include!`) by the build scripts of the core (build.rs) and of
// the LIGGGHTS plugin (liggghts-plugin/build.rs): both must agree on whether
// this is the cross-language LTO build of docs/liggghts.md, *Speed*.

/// True when the Rust code is built with `-Clinker-plugin-lto` (Rust objects
/// as LLVM bitcode, optimised at link time; the last occurrence wins, as for
/// rustc).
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
