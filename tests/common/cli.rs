//! Running the built `demcontact` binary: its output, its JSON, its usage
//! errors, and the argument lists the CLI tests share. The binary is the
//! `demcontact-cli` package's: these helpers run in that package's test
//! targets (cli/Cargo.toml); in the other packages' targets they are unused.

use std::process::{Command, Output};

/// Runs `demcontact` with `args`.
pub fn run(args: &[&str]) -> Output {
    let Some(bin) = option_env!("CARGO_BIN_EXE_demcontact") else {
        panic!("common::cli runs the demcontact binary: a test target of the demcontact-cli package")
    };
    Command::new(bin)
        .args(args)
        .output()
        .expect("the demcontact binary runs")
}

/// Runs `demcontact` with `args`, expects success and returns stdout.
pub fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "demcontact {args:?} failed ({:?}): {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8 output")
}

/// Runs `demcontact` with `args` plus `--json` and parses stdout.
pub fn json(args: &[&str]) -> serde_json::Value {
    let mut a = args.to_vec();
    a.push("--json");
    let s = ok(&a);
    serde_json::from_str(&s).unwrap_or_else(|e| panic!("demcontact {a:?}: not JSON ({e}): {s}"))
}

/// Runs `demcontact` with `args`, expects exit code 2 and returns stderr.
pub fn usage_error(args: &[&str]) -> String {
    let out = run(args);
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(
        out.status.code(),
        Some(2),
        "demcontact {args:?} should exit with 2; stdout: {} stderr: {err}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(out.stdout.is_empty(), "no output on stdout for a usage error");
    err
}

/// A number field of a JSON object.
pub fn f(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("key {key} is not a number in {v}"))
}

/// A fresh empty folder under the system temp dir.
pub fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("demcontact-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Equal up to JSON transport and build differences: serde_json's default parser may
/// land one ulp off the printed shortest form, and the binary links the library with thin LTO and the
/// test harness without, so a transcendental call may be constant-folded in one and
/// computed at run time in the other (last-ulp differences in the reference values,
/// amplified in error values that are differences of nearly equal numbers).
pub fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-14 + 1e-12 * b.abs()
}

/// `collide --model MODEL --separation SEPARATION` followed by `rest`.
pub fn collide<'a>(model: &'a str, separation: &'a str, rest: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec!["collide", "--model", model, "--separation", separation];
    a.extend_from_slice(rest);
    a
}
