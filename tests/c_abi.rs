//! Compiles the C and C++ examples against include/demcontact.h and the
//! built libdemcontact, runs them, and checks what they print against the
//! Rust core.

use demcontact::calibration::calibrate;
use demcontact::{NormalModel, Separation};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Directory holding libdemcontact.so (target/<profile>/). `cargo test`
/// builds the library only as an rlib, so the cdylib is built here if it is
/// missing, with the same profile and target directory.
fn lib_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().to_path_buf();
    static BUILD: std::sync::Once = std::sync::Once::new();
    BUILD.call_once(|| {
        let profile = dir.file_name().unwrap().to_str().unwrap().to_string();
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(root())
            .args(["build", "--lib", "--target-dir"])
            .arg(dir.parent().unwrap());
        if profile == "release" {
            cmd.arg("--release");
        }
        // Rebuild with the features this test was built with, so a host
        // plugin library in the same target directory is not replaced.
        let features: Vec<&str> = [
            ("liggghts", cfg!(feature = "liggghts")),
            ("yade", cfg!(feature = "yade")),
        ]
        .iter()
        .filter(|f| f.1)
        .map(|f| f.0)
        .collect();
        if !features.is_empty() {
            cmd.arg("--features").arg(features.join(","));
        }
        assert!(cmd.status().unwrap().success(), "cargo build --lib failed");
    });
    assert!(
        dir.join("libdemcontact.so").exists(),
        "libdemcontact.so not found in {}",
        dir.display()
    );
    dir
}

fn build_and_run(compiler: &str, source: &str, extra: &[&str]) -> HashMap<String, String> {
    let out_dir = std::env::temp_dir().join(format!("demcontact-abi-{}", std::process::id()));
    std::fs::create_dir_all(&out_dir).unwrap();
    let exe = out_dir.join(Path::new(source).file_stem().unwrap());
    let lib = lib_dir();
    let status = Command::new(compiler)
        .args(["-O2", "-Wall", "-Wextra", "-Werror"])
        .args(extra)
        .arg(root().join(source))
        .arg(format!("-I{}", root().join("include").display()))
        .arg(format!("-I{}", root().join("cpp").display()))
        .arg(format!("-L{}", lib.display()))
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-ldemcontact")
        .arg("-lm")
        .arg("-o")
        .arg(&exe)
        .status()
        .expect("compiler not found");
    assert!(status.success(), "{compiler} failed on {source}");
    let out = Command::new(&exe).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{source} failed:\n{text}");
    text.lines()
        .filter_map(|l| l.split_once(' '))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn num(map: &HashMap<String, String>, key: &str) -> f64 {
    map[key].parse().unwrap_or_else(|_| panic!("{key} = {}", map[key]))
}

#[test]
fn c_program_calibrates_evaluates_and_gets_errors() {
    let out = build_and_run("cc", "examples/c/collide.c", &["-std=c99"]);
    assert_eq!(out["failures"], "0");
    let alpha = calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    assert_eq!(num(&out, "alpha"), alpha);
    assert_eq!(num(&out, "law_alpha"), alpha);
    assert!((num(&out, "roundtrip") - 0.5).abs() < 1e-12);
    // dt = t_stable/200: a well-resolved collision; leapfrog error O(dt²)
    // of the resolved contact keeps e within 1e-3 of the request.
    let e = num(&out, "restitution");
    assert!((e - 0.5).abs() < 1e-3, "e = {e}");
    assert!(num(&out, "min_force") >= 0.0, "force separation: never attractive");
    assert!(num(&out, "peak_force") > 0.0);
}

#[test]
fn cpp_program_uses_the_wrapper_from_threads() {
    let out = build_and_run("c++", "examples/cpp/collide.cpp", &["-std=c++11", "-pthread"]);
    assert_eq!(out["failures"], "0");
    for key in ["linear_overlap", "linear_force", "tsuji_overlap", "tsuji_force"] {
        let e = num(&out, &format!("restitution_{key}"));
        // dt = 1e-4 t0 resolves the contact to ~1e-3 in e (first-touch and
        // release are located to one step, an O(dt) error).
        assert!((e - 0.6).abs() < 2e-3, "{key}: {e}");
    }
    assert!((num(&out, "threads_restitution") - 0.3).abs() < 2e-3);
}
