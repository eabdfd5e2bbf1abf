//! Bad arguments: a message naming the argument and its valid range, exit code 2.

mod common;
use common::cli::usage_error;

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
    assert_names(&err, &["dt", "unstable", "must be below", "allowed range (0, "]);
}

/// The stability limit the refusal states is the number the check used and the
/// `stable_dt` a run reports: dt = limit is refused with "must be below <limit>",
/// and the largest dt below it is never told so (it runs, or is refused at run
/// time with "although below the stability limit <limit>").
#[test]
fn refusal_states_the_limit_the_check_used() {
    for model in ["linear", "hertz", "tsuji"] {
        let args = |dt: &str| {
            vec![
                "collide".to_string(),
                "--model".into(),
                model.into(),
                "--separation".into(),
                "force".into(),
                "--restitution".into(),
                "0.5".into(),
                "--dt".into(),
                dt.into(),
            ]
        };
        let run = |dt: &str| {
            let a = args(dt);
            let a: Vec<&str> = a.iter().map(|s| s.as_str()).collect();
            common::cli::run(&a)
        };
        // The printed shortest form of stable_dt (serde_json's parser may land
        // an ulp off it; Rust's and clap's f64 parsing does not).
        let mut a = args("0.01");
        a.push("--json".into());
        let text = common::cli::ok(&a.iter().map(|s| s.as_str()).collect::<Vec<_>>());
        let tail = &text[text.find("\"stable_dt\": ").expect("stable_dt in the JSON") + 13..];
        let lim: f64 = tail[..tail.find([',', '\n']).unwrap()].trim().parse().unwrap();
        let err = usage_error(&args(&format!("{lim:e}")).iter().map(|s| s.as_str()).collect::<Vec<_>>());
        assert_names(
            &err,
            &[&format!("dt = {lim:e} s is unstable: it must be below {lim:e} s")],
        );
        let below = f64::from_bits(lim.to_bits() - 1);
        let out = run(&format!("{below:e}"));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("must be below"), "{model}: {stderr}");
        if !out.status.success() {
            assert_eq!(out.status.code(), Some(2));
            assert_names(
                &stderr,
                &[&format!("although below the stability limit {lim:e} s"), "use dt <= "],
            );
        }
    }
}

/// Issue 9: a dissipative law whose host run gains energy is refused (exit 2)
/// with dt, the measured e and energy ratio, the limit and a verified dt; never
/// a result. Tsuji e = 0.5 (force criterion) at 0.9 of the former limit
/// J(x_el) = 2/(x_el^{1/4} (sqrt(3/2 + α²/4) + α/2)), x_el = 1.25^{2/5}: one
/// force evaluation, e = dt φ(dt, 1) − 1 (1.063). Linear a = 5 at 0.999 of
/// its limit 2(sqrt(26) − 5): e = dt(dt + 10) − 1 (1.018).
#[test]
fn energy_gaining_dt_is_refused() {
    use demcontact::{calibration, NormalModel, Separation};
    let alpha = calibration::calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    let x_el = 1.25f64.powf(0.4);
    let old = 2.0 / (x_el.sqrt().sqrt() * ((1.5 + 0.25 * alpha * alpha).sqrt() + 0.5 * alpha));
    let dt = 0.9 * old;
    let e = dt * (dt * dt.sqrt() + alpha * dt.sqrt().sqrt()) - 1.0;
    let lim_l = 2.0 * (26f64.sqrt() - 5.0);
    let dt_l = 0.999 * lim_l;
    let e_l = dt_l * (dt_l + 10.0) - 1.0;
    for (m, damping, dt, e) in [("tsuji", None, dt, e), ("linear", Some("5"), dt_l, e_l)] {
        let dts = format!("{dt:e}");
        let mut a = vec!["collide", "--model", m, "--separation", "force", "--dt", &dts];
        match damping {
            Some(d) => a.extend(["--damping", d]),
            None => a.extend(["--restitution", "0.5"]),
        }
        let err = usage_error(&a);
        assert!(e > 1.0);
        assert_names(
            &err,
            &[
                &format!("dt = {dt:e} s is numerically unstable"),
                "although below the stability limit",
                "gained energy",
                &format!("e = {}", &format!("{e}")[..8]),
                "kinetic energy after/before",
                "use dt <= ",
            ],
        );
        assert!(!err.contains("must be below"), "{err}");
    }
}

#[test]
fn unknown_subcommand_and_help() {
    let out = common::cli::run(&["frobnicate"]);
    assert_eq!(out.status.code(), Some(2));
    let help = common::cli::ok(&["collide", "--help"]);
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
