// Included (`include!`) by the build scripts of the plugins whose C++ shim
// is a static archive linked into the plugin library and the launcher with
// the host's library and MPI (liggghts-plugin/build.rs,
// lammps-plugin/build.rs; after mpi_paths.rs, for `use std::path`).

/// Link flags of the plugin's cdylib and of the launcher `bin`: the whole
/// `archive` (its static constructors and the entry points the Rust side
/// re-exports must be kept), then `-l<host>`, MPI (`mpi_libdir` as -L and
/// rpath) and the C++ runtime.
fn link_plugin(archive: &std::path::Path, host: &str, mpi_libdir: &[PathBuf], bin: &str) {
    let mut args: Vec<String> = vec![
        "-Wl,--whole-archive".into(),
        archive.display().to_string(),
        "-Wl,--no-whole-archive".into(),
        "-Wl,--no-as-needed".into(),
        format!("-l{host}"),
    ];
    for dir in mpi_libdir {
        args.push(format!("-L{}", dir.display()));
        args.push(format!("-Wl,-rpath,{}", dir.display()));
    }
    args.push("-lmpi".into());
    args.push("-Wl,--as-needed".into());
    args.push("-lstdc++".into());
    for a in &args {
        println!("cargo:rustc-cdylib-link-arg={a}");
        println!("cargo:rustc-link-arg-bin={bin}={a}");
    }
}
