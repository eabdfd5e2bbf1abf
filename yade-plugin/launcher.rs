//! `demcontact-yade`: runs Debian's `yade-double` so that it loads the
//! demcontact plugin (libdemcontact_yade.so) at boot.
//!
//! Same command line as `yade` (all arguments are passed on). YADE loads
//! every `lib*.so` under `$YADE_PREFIX/lib/x86_64-linux-gnu/yade-double`; the
//! launcher keeps a prefix folder whose library directory holds symlinks to
//! the system plugin libraries, to the system `py` package and to our
//! library, and starts YADE with `YADE_PREFIX` set to it.
//!
//! Environment:
//! - `DEMCONTACT_YADE_LIB`: the library to load (default: the newer of
//!   `libdemcontact_yade.so` next to this executable, where `cargo build`
//!   puts the cdylib, and `deps/libdemcontact_yade.so`; a library without the
//!   YADE classes is refused with a message);
//! - `DEMCONTACT_YADE_PREFIX`: the prefix folder (default:
//!   `demcontact-yade-prefix` next to the library);
//! - `DEMCONTACT_YADE_BIN`: the YADE executable (default `/usr/bin/yade-double`).

use common::fail;
use std::ffi::OsString;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../support/launcher.rs"]
#[allow(dead_code)]
mod common;

const SYSTEM_LIB_DIR: &str = "/usr/lib/x86_64-linux-gnu/yade-double";
const LIB_SUBDIR: &str = "lib/x86_64-linux-gnu/yade-double";

/// Creates `link -> target` unless it already points there (safe when
/// several launchers start at once).
fn ensure_symlink(target: &Path, link: &Path) {
    if let Ok(current) = std::fs::read_link(link) {
        if current == target {
            return;
        }
        let _ = std::fs::remove_file(link);
    }
    if let Err(e) = std::os::unix::fs::symlink(target, link) {
        let ok = e.kind() == std::io::ErrorKind::AlreadyExists
            && std::fs::read_link(link).map(|c| c == target).unwrap_or(false);
        if !ok {
            fail(format!(
                "cannot create symlink {} -> {}: {e}",
                link.display(),
                target.display()
            ));
        }
    }
}

/// File name of the plugin library (this package's cdylib).
const PLUGIN: &str = "libdemcontact_yade.so";

const MARKER: &[u8] = b"Law2_ScGeom_DemContactPhys_DemContact";

fn main() {
    // a library without the YADE classes (e.g. the core's libdemcontact.so):
    // YADE would boot without them
    let lib = common::plugin_library("DEMCONTACT_YADE_LIB", PLUGIN, MARKER, "demcontact-yade");
    let prefix = std::env::var_os("DEMCONTACT_YADE_PREFIX")
        .map(PathBuf::from)
        .unwrap_or_else(|| lib.parent().unwrap_or(Path::new(".")).join("demcontact-yade-prefix"));
    let lib_dir = prefix.join(LIB_SUBDIR);
    std::fs::create_dir_all(&lib_dir).unwrap_or_else(|e| fail(format!("cannot create {}: {e}", lib_dir.display())));

    let system = Path::new(SYSTEM_LIB_DIR);
    let entries = std::fs::read_dir(system).unwrap_or_else(|e| {
        fail(format!(
            "{SYSTEM_LIB_DIR} not readable ({e}): is Debian's yade installed?"
        ))
    });
    for entry in entries.flatten() {
        let name = entry.file_name();
        ensure_symlink(&system.join(&name), &lib_dir.join(&name));
    }
    ensure_symlink(&lib, &lib_dir.join(PLUGIN));
    // A prefix made by an older launcher links the plugin under the core's
    // name (the plugin used to be libdemcontact.so): YADE would load both.
    let _ = std::fs::remove_file(lib_dir.join("libdemcontact.so"));

    let yade = std::env::var_os("DEMCONTACT_YADE_BIN").unwrap_or_else(|| OsString::from("/usr/bin/yade-double"));
    let err = Command::new(&yade)
        .args(std::env::args_os().skip(1))
        .env("YADE_PREFIX", &prefix)
        .exec();
    fail(format!("cannot run {}: {err}", Path::new(&yade).display()))
}
