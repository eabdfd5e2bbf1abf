//! What the launchers of the host plugins share (liggghts-plugin/,
//! yade-plugin/ and lammps-plugin/launcher.rs include this file as their
//! module `common`):
//! one form for their own errors, one rule for finding the plugin library, and
//! (for the hosts whose launcher is the host's own C++ `main`) the call of
//! that `main` with this process's arguments.

use std::ffi::CString;
use std::os::raw::{c_char, c_int};
use std::os::unix::ffi::OsStringExt;
use std::path::{Path, PathBuf};

/// A failure of the launcher itself (not of the host it runs): "NAME:
/// message" on stderr, exit status 2.
pub fn fail(msg: impl std::fmt::Display) -> ! {
    eprintln!("{}: {msg}", env!("CARGO_BIN_NAME"));
    std::process::exit(2)
}

/// The folder of this executable (where cargo also puts the package's
/// cdylib).
pub fn exe_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap_or_else(|e| fail(format!("cannot locate myself: {e}")));
    exe.parent().map(Path::to_path_buf).unwrap_or_default()
}

/// Whether the file at `lib` contains `marker` (a symbol name only the
/// plugin has, e.g. a class it registers): the core's libdemcontact.so or a
/// stale file is not the plugin.
pub fn contains(lib: &Path, marker: &[u8]) -> bool {
    std::fs::read(lib)
        .map(|bytes| bytes.windows(marker.len()).any(|w| w == marker))
        .unwrap_or(false)
}

/// The plugin library `file` of package `package`: the path in environment
/// variable `env_var` if set, else the most recently built of `file` next to
/// this executable and in its `deps/` that contains `marker`. Canonical;
/// refused (naming the file, the variable and the build command) if it does
/// not exist or lacks `marker`.
pub fn plugin_library(env_var: &str, file: &str, marker: &[u8], package: &str) -> PathBuf {
    let dir = exe_dir();
    let candidates = [dir.join(file), dir.join("deps").join(file)];
    let lib = match std::env::var_os(env_var) {
        Some(l) => PathBuf::from(l),
        None => {
            let mut found: Vec<(std::time::SystemTime, &PathBuf)> = candidates
                .iter()
                .filter_map(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok().map(|t| (t, p)))
                .collect();
            found.sort_by_key(|(t, _)| std::cmp::Reverse(*t));
            let newest = found.into_iter().map(|(_, p)| p).find(|p| contains(p, marker));
            newest.unwrap_or(&candidates[0]).clone()
        }
    };
    let lib = lib.canonicalize().unwrap_or_else(|e| {
        fail(format!(
            "plugin library {} not found ({e}); build it with `cargo build --release -p {package}`",
            lib.display()
        ))
    });
    if !contains(&lib, marker) {
        fail(format!(
            "{} is not {file} (it lacks {}); build the plugin with `cargo build --release -p {package}` (or \
             point {env_var} at it)",
            lib.display(),
            String::from_utf8_lossy(marker)
        ));
    }
    lib
}

/// This process's arguments as C strings, for a C `main(argc, argv)`.
pub fn c_args() -> Vec<CString> {
    std::env::args_os()
        .map(|a| {
            CString::new(a.into_vec()).unwrap_or_else(|e| fail(format!("argument {:?} holds a NUL byte", e.into_vec())))
        })
        .collect()
}

/// The C ABI functions the C++ shims call: referencing them keeps their
/// definitions (from the core's rlib) in a launcher executable.
pub fn keep_c_abi() {
    use demcontact::ffi;
    std::hint::black_box([
        ffi::dc_law_new as *const (),
        ffi::dc_law_free as *const (),
        ffi::dc_law_evaluate as *const (),
        ffi::dc_law_config_default as *const (),
        ffi::dc_pair_from_spheres as *const (),
        ffi::dc_law_stable_timestep as *const (),
        ffi::dc_status_name as *const (),
        ffi::dc_calibrate as *const (),
        ffi::dc_law_info as *const (),
        ffi::dc_normal_model_count as *const (),
        ffi::dc_normal_model_name as *const (),
        ffi::dc_tangential_model_count as *const (),
        ffi::dc_tangential_model_name as *const (),
        ffi::dc_separation_count as *const (),
        ffi::dc_separation_name as *const (),
    ]);
}

/// Runs the host's C++ `main` (LAMMPS's or LIGGGHTS's, in the shim) with
/// this process's arguments, as the C runtime would pass them, and exits
/// with its status.
pub fn run_c_main(main: unsafe extern "C" fn(c_int, *mut *mut c_char) -> c_int) -> ! {
    keep_c_abi();
    // the strings live until exit
    let mut argv: Vec<*mut c_char> = c_args().into_iter().map(|a| a.into_raw()).collect();
    let argc = argv.len() as c_int;
    argv.push(std::ptr::null_mut());
    // SAFETY: argv holds argc NUL-terminated strings and a final null, as a
    // C main expects, and outlives the call.
    let rc = unsafe { main(argc, argv.as_mut_ptr()) };
    std::process::exit(rc)
}
