//! Shared helpers of the YADE integration tests (`tests/yade_*.rs`): run a
//! script of `tests/yade/` in real YADE through the `demcontact-yade`
//! launcher and read its JSON output.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The plugin library the tests load: `cargo test` builds the crate only as
/// an rlib, so the cdylib (with the shim: `--features yade`) is built here
/// once, with the same profile and target directory, and copied aside so
/// that another test building the library without the feature cannot
/// replace it under us.
pub fn plugin_library() -> PathBuf {
    static BUILD: std::sync::Once = std::sync::Once::new();
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_demcontact-yade"));
    let profile_dir = exe.parent().unwrap().to_path_buf();
    let copy = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("yade-plugin")
        .join("libdemcontact.so");
    BUILD.call_once(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(["build", "--lib", "--features", "yade", "--target-dir"])
            .arg(profile_dir.parent().unwrap());
        if profile_dir.file_name().unwrap() == "release" {
            cmd.arg("--release");
        }
        assert!(
            cmd.status().unwrap().success(),
            "cargo build --lib --features yade failed"
        );
        std::fs::create_dir_all(copy.parent().unwrap()).unwrap();
        std::fs::copy(profile_dir.join("libdemcontact.so"), &copy).unwrap();
    });
    copy
}

/// `demcontact-yade` with the freshly built plugin.
pub fn yade_command() -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_demcontact-yade"));
    cmd.env("DEMCONTACT_YADE_LIB", plugin_library());
    cmd
}

pub fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/yade").join(name)
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("yade").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `demcontact-yade -n -j threads -x script args...` in `dir`; panics
/// with YADE's output if it fails. Returns (stdout, stderr).
pub fn run_yade(dir: &Path, threads: usize, script_name: &str, args: &[&str]) -> (String, String) {
    let out = yade_command()
        .current_dir(dir)
        .arg("-n")
        .arg("-j")
        .arg(threads.to_string())
        .arg("-x")
        .arg(script(script_name))
        .args(args)
        .output()
        .expect("cannot start demcontact-yade");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        out.status.success(),
        "yade {script_name} failed ({}):\n--- stdout\n{stdout}\n--- stderr\n{stderr}",
        out.status
    );
    (stdout, stderr)
}

/// Writes `cases` as JSON, runs `script` on it and parses the JSON result.
pub fn run_cases(dir: &Path, threads: usize, script_name: &str, cases: &serde_json::Value) -> serde_json::Value {
    let input = dir.join("cases.json");
    let output = dir.join(format!("results-j{threads}.json"));
    std::fs::write(&input, serde_json::to_string_pretty(cases).unwrap()).unwrap();
    run_yade(
        dir,
        threads,
        script_name,
        &[input.to_str().unwrap(), output.to_str().unwrap()],
    );
    serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap()
}
