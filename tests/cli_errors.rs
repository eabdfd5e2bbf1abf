//! Bad arguments: a message naming the argument and its valid range, exit code 2.

mod cli_common;
use cli_common::usage_error;

const BASE: [&str; 5] = ["collide", "--model", "linear", "--separation", "force"];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    let mut v = BASE.to_vec();
    v.extend_from_slice(extra);
    v
}

fn assert_names(err: &str, needles: &[&str]) {
    for n in needles {
        assert!(err.contains(n), "message should contain {n:?}: {err}");
    }
}

#[test]
fn restitution_out_of_range() {
    for e in ["1.5", "0", "-0.2"] {
        let err = usage_error(&with(&["--restitution", e]));
        assert_names(&err, &["restitution", "(0, 1]"]);
    }
    let err = usage_error(&[
        "calibrate",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--restitution",
        "1.5",
    ]);
    assert_names(&err, &["restitution", "(0, 1]"]);
}

#[test]
fn non_finite_numbers() {
    for v in ["NaN", "inf", "-inf"] {
        let err = usage_error(&with(&["--restitution", v]));
        assert_names(&err, &["--restitution", "finite"]);
        let err = usage_error(&with(&["--damping", "0.1", "--dt", v]));
        assert_names(&err, &["--dt"]);
    }
    let err = usage_error(&with(&["--damping", "abc"]));
    assert_names(&err, &["--damping", "not a number"]);
}

#[test]
fn negative_values() {
    let err = usage_error(&with(&["--damping", "0.1", "--dt", "-1"]));
    assert_names(&err, &["--dt", "(0, inf)"]);
    let err = usage_error(&with(&["--damping", "-0.1"]));
    assert_names(&err, &["damping", "[0, inf)"]);
    let err = usage_error(&with(&[
        "--damping",
        "0.1",
        "--stiffness",
        "-5",
        "--mass",
        "1",
        "--speed",
        "1",
    ]));
    assert_names(&err, &["--stiffness", "(0, inf)"]);
}

#[test]
fn choices_and_combinations() {
    let err = usage_error(&[
        "collide",
        "--model",
        "cubic",
        "--separation",
        "force",
        "--damping",
        "0.1",
    ]);
    assert_names(&err, &["--model", "linear", "hertz", "tsuji"]);
    let err = usage_error(&with(&["--damping", "0.1", "--restitution", "0.5"]));
    assert_names(&err, &["--damping", "--restitution"]);
    let err = usage_error(&BASE);
    assert_names(&err, &["--damping", "--restitution"]);
    let err = usage_error(&with(&["--damping", "0.1", "--integrator", "reference", "--dt", "0.1"]));
    assert_names(&err, &["--dt"]);
    let err = usage_error(&with(&["--damping", "0.1", "--integrator", "verlet"]));
    assert_names(&err, &["--dt"]);
}

#[test]
fn incomplete_physical_parameters() {
    let err = usage_error(&[
        "collide",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--damping",
        "0.1",
        "--young",
        "1e9",
        "--radius",
        "0.01",
        "--density",
        "1000",
        "--speed",
        "1",
    ]);
    assert_names(&err, &["--poisson"]);
    let err = usage_error(&[
        "collide",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--damping",
        "0.1",
        "--young",
        "1e9",
        "--poisson",
        "0.7",
        "--radius",
        "0.01",
        "--density",
        "1000",
        "--speed",
        "1",
    ]);
    assert_names(&err, &["poisson", "(-1, 0.5]"]);
    let err = usage_error(&with(&[
        "--damping",
        "0.1",
        "--young",
        "1e9",
        "--stiffness",
        "1",
        "--mass",
        "1",
        "--speed",
        "1",
    ]));
    assert_names(&err, &["--young"]);
    let err = usage_error(&[
        "collide",
        "--model",
        "hertz",
        "--separation",
        "force",
        "--damping",
        "0.1",
        "--stiffness",
        "1",
    ]);
    assert_names(&err, &["--stiffness"]);
}

/// A dt above the host scheme's stability limit is refused with the limit, not
/// answered with garbage.
#[test]
fn unstable_dt() {
    let err = usage_error(&with(&["--damping", "0.1", "--dt", "3"]));
    assert_names(&err, &["dt", "unstable"]);
}

#[test]
fn unknown_subcommand_and_help() {
    let out = cli_common::run(&["frobnicate"]);
    assert_eq!(out.status.code(), Some(2));
    let help = cli_common::ok(&["collide", "--help"]);
    for flag in [
        "--model",
        "--separation",
        "--damping",
        "--restitution",
        "--integrator",
        "--dt",
        "--json",
        "--young",
    ] {
        assert!(help.contains(flag), "help lacks {flag}");
    }
}
