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
    assert_names(&err, &["--stiffness", "[1e-20, 1e20]"]);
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

/// Regression: a dissipative law whose host run gains energy is refused (exit 2)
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

// ---- every numeric flag of every subcommand, with bad values -----------------

/// The values every numeric flag is tried with (the bad-input sweep: 58 bad argument
/// sets, 6 errors naming no argument).
const BAD_VALUES: [&str; 10] = ["0", "-1", "NaN", "inf", "-inf", "1e300", "1e-320", "", "abc", "1e21"];

/// Words of the solvers' internals that a message must not show.
const INTERNAL: [&str; 12] = [
    " t = ",
    "state",
    "subdivision",
    "f64",
    "u32",
    "Some(",
    "None",
    "Overlap",
    "NormalModel",
    "Separation::",
    "Error::",
    "panicked",
];

/// One numeric flag in one command line: `args` with `{}` where its value
/// goes, the flag, and its allowed range as the message states it and as a
/// predicate on the parsed value.
struct Case {
    args: Vec<String>,
    flag: &'static str,
    allowed: &'static str,
    ok: fn(f64) -> bool,
}

fn unit_interval(v: f64) -> bool {
    v > 0.0 && v <= 1.0
}
fn non_negative(v: f64) -> bool {
    v >= 0.0
}
fn positive(v: f64) -> bool {
    v > 0.0
}
fn physical(v: f64) -> bool {
    (1e-20..=1e20).contains(&v)
}
fn poisson(v: f64) -> bool {
    v > -1.0 && v <= 0.5
}
fn tolerance(v: f64) -> bool {
    (1e-10..1.0).contains(&v)
}
fn points(v: f64) -> bool {
    v.fract() == 0.0 && (1.0..=60.0).contains(&v)
}
fn phases(v: f64) -> bool {
    v.fract() == 0.0 && (1.0..=1000.0).contains(&v)
}

/// `base` with `flag {}` set (replacing the flag if `base` has it, and the
/// flags it excludes).
fn case(base: &[&str], flag: &'static str, allowed: &'static str, ok: fn(f64) -> bool) -> Case {
    let mut args: Vec<String> = base.iter().map(|s| s.to_string()).collect();
    let excluded: &[&str] = match flag {
        "--damping" => &["--restitution"],
        "--restitution" => &["--damping"],
        "--mass" => &["--density"],
        "--density" => &["--mass"],
        _ => &[],
    };
    for f in std::iter::once(&flag).chain(excluded) {
        if let Some(i) = args.iter().position(|a| a == f) {
            args.drain(i..i + 2);
        }
    }
    args.push(flag.into());
    args.push("{}".into());
    Case {
        args,
        flag,
        allowed,
        ok,
    }
}

/// Runs every case with every bad value: exit status 2 (never a signal or a
/// panic), nothing on stdout; a value outside the flag's range (or no
/// number) is refused naming the flag and its allowed range; a value inside
/// it runs, or is refused naming a flag; no message shows internals.
fn check_all(cases: &[Case]) -> usize {
    let mut runs = 0;
    for c in cases {
        for v in BAD_VALUES {
            let args: Vec<String> = c.args.iter().map(|a| a.replace("{}", v)).collect();
            let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
            let out = common::cli::run(&a);
            runs += 1;
            let err = String::from_utf8_lossy(&out.stderr);
            let parsed = v.trim().parse::<f64>().ok().filter(|x| x.is_finite());
            let in_range = parsed.is_some_and(c.ok);
            assert!(
                out.status.code().is_some(),
                "{a:?}: killed by a signal ({:?}): {err}",
                out.status
            );
            for w in INTERNAL {
                assert!(!err.contains(w), "{a:?}: message shows {w:?}: {err}");
            }
            if out.status.success() {
                assert!(in_range, "{a:?}: accepted a value outside {}", c.allowed);
                continue;
            }
            assert_eq!(out.status.code(), Some(2), "{a:?}: {err}");
            assert!(out.stdout.is_empty(), "{a:?}: output on stdout with an error");
            if in_range {
                // refused for what it does with the other values: names a flag
                assert!(err.contains("--"), "{a:?}: names no flag: {err}");
            } else {
                assert_names(&err, &[c.flag, "allowed range", c.allowed]);
            }
        }
    }
    runs
}

/// The models and criteria, in turns (each flag meets each model).
fn laws() -> Vec<(&'static str, &'static str)> {
    use demcontact::{NormalModel, Separation};
    NormalModel::ALL
        .iter()
        .enumerate()
        .map(|(i, m)| (m.name(), Separation::ALL[i % Separation::ALL.len()].name()))
        .collect()
}

#[test]
fn collide_flags_one_by_one() {
    let mut cases = Vec::new();
    for (m, s) in laws() {
        let base = ["collide", "--model", m, "--separation", s, "--restitution", "0.5"];
        cases.push(case(&base, "--restitution", "(0, 1]", unit_interval));
        cases.push(case(&base, "--damping", "[0, inf)", non_negative));
        cases.push(case(&base, "--dt", "(0, inf)", positive));
    }
    let linear = [
        "collide",
        "--model",
        "linear",
        "--separation",
        "force",
        "--restitution",
        "0.5",
        "--stiffness",
        "1e4",
        "--mass",
        "0.01",
        "--speed",
        "1",
    ];
    for f in ["--stiffness", "--mass", "--speed"] {
        cases.push(case(&linear, f, "[1e-20, 1e20]", physical));
    }
    let with_radius: Vec<&str> = linear.iter().copied().chain(["--radius", "0.005"]).collect();
    for f in ["--radius", "--density"] {
        cases.push(case(&with_radius, f, "[1e-20, 1e20]", physical));
    }
    for (m, s) in laws().into_iter().filter(|(m, _)| *m != "linear") {
        let base = [
            "collide",
            "--model",
            m,
            "--separation",
            s,
            "--restitution",
            "0.5",
            "--young",
            "5e6",
            "--poisson",
            "0.45",
            "--radius",
            "0.005",
            "--density",
            "2500",
            "--speed",
            "1",
        ];
        for f in ["--young", "--radius", "--density", "--mass", "--speed"] {
            cases.push(case(&base, f, "[1e-20, 1e20]", physical));
        }
        cases.push(case(&base, "--poisson", "(-1, 0.5]", poisson));
        cases.push(case(&base, "--dt", "(0, inf)", positive));
    }
    let runs = check_all(&cases);
    assert!(runs > 300, "{runs}");
}

#[test]
fn calibrate_and_accuracy_flags_one_by_one() {
    let mut cases = Vec::new();
    for (m, s) in laws() {
        let base = ["calibrate", "--model", m, "--separation", s, "--restitution", "0.5"];
        cases.push(case(&base, "--restitution", "(0, 1]", unit_interval));
        let study = [
            "accuracy",
            "--model",
            m,
            "--separation",
            s,
            "--points",
            "2",
            "--phases",
            "1",
        ];
        cases.push(case(&study, "--restitution", "(0, 1]", unit_interval));
        cases.push(case(&study, "--damping", "[0, inf)", non_negative));
        cases.push(case(&study, "--largest-dt", "(0, inf)", positive));
        cases.push(case(&study, "--target-error", "[1e-10, 1)", tolerance));
    }
    // --points and --phases: the cost grows with them, so with one law
    let study = [
        "accuracy",
        "--model",
        "linear",
        "--separation",
        "force",
        "--points",
        "2",
        "--phases",
        "1",
    ];
    cases.push(case(&study, "--points", "[1, 60]", points));
    cases.push(case(&study, "--phases", "[1, 1000]", phases));
    // the dt advisor with physical parameters
    let advisor = [
        "accuracy",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--phases",
        "1",
        "--target-error",
        "1e-2",
        "--young",
        "5e6",
        "--poisson",
        "0.45",
        "--radius",
        "0.005",
        "--density",
        "2500",
        "--speed",
        "1",
    ];
    cases.push(case(&advisor, "--speed", "[1e-20, 1e20]", physical));
    cases.push(case(&advisor, "--young", "[1e-20, 1e20]", physical));
    let runs = check_all(&cases);
    assert!(runs > 150, "{runs}");
}

/// The physical range holds what it promises: at its corners, the
/// combinations that make the overlap scale largest and smallest (and every
/// parameter at one end), the collision runs with the requested e (the
/// reference solver meets the calibration to 1e-6, far below the tolerance
/// the corners could break: a non-finite scale gives no e at all).
#[test]
fn the_corners_of_the_physical_range_run() {
    let (lo, hi) = ("1e-20", "1e20");
    for (m, s) in laws() {
        let corners: Vec<Vec<&str>> = if m == "linear" {
            // δ0 = v0 sqrt(m*/k)
            vec![
                vec!["--stiffness", lo, "--mass", hi, "--speed", hi],
                vec!["--stiffness", hi, "--mass", lo, "--speed", lo],
                vec!["--stiffness", lo, "--radius", hi, "--density", hi, "--speed", hi],
                vec!["--stiffness", hi, "--radius", lo, "--density", lo, "--speed", lo],
            ]
        } else {
            // δ0 = (m* v0²/k)^(2/5), k ∝ E* sqrt(R*)
            vec![
                vec!["--young", lo, "--radius", hi, "--density", hi, "--speed", hi],
                vec!["--young", hi, "--radius", lo, "--density", lo, "--speed", lo],
                vec!["--young", lo, "--radius", lo, "--density", lo, "--speed", lo],
                vec!["--young", hi, "--radius", hi, "--mass", hi, "--speed", hi],
            ]
        };
        for corner in corners {
            let mut a = vec!["collide", "--model", m, "--separation", s, "--restitution", "0.5"];
            if m != "linear" {
                a.extend(["--poisson", "0.45"]);
            }
            a.extend(corner);
            let j = common::cli::json(&a);
            let e = common::cli::f(&j, "restitution");
            assert!((e - 0.5).abs() < 1e-6, "{a:?}: e = {e}");
            for k in ["contact_time", "peak_force", "max_overlap"] {
                let x = common::cli::f(&j, k);
                assert!(x.is_finite() && x > 0.0, "{a:?}: {k} = {x}");
            }
        }
    }
}
