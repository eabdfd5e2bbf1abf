//! `demcontact accuracy` and `demcontact stability`: JSON consistent with the library.

mod common;
use common::cli::{close, f, json};
use demcontact::{calibration, NormalModel, Separation};
use demcontact_analysis::accuracy::{self, Integrator};
use demcontact_analysis::collision::Collision;

/// One study through the CLI equals the library's study (errors are deterministic;
/// CPU times are not compared), and the observed order of the host scheme in e is
/// its theoretical order 1 for a damped law (analysis/src/accuracy.rs) within 0.15.
#[test]
fn accuracy_json_matches_library() {
    let j = json(&[
        "accuracy",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--restitution",
        "0.5",
        "--points",
        "6",
        "--phases",
        "4",
        "--integrator",
        "verlet",
    ]);
    let studies = j["studies"].as_array().expect("studies array");
    assert_eq!(studies.len(), 1);
    let s = &studies[0];
    assert_eq!(s["model"], "tsuji");
    assert_eq!(s["separation"], "force");
    assert_eq!(s["integrator"], "verlet");
    let d = calibration::calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    assert!(close(f(s, "damping"), d));
    let dts = accuracy::dt_grid(0.1, 2f64.sqrt(), 6);
    let lib = accuracy::convergence(NormalModel::Tsuji, Separation::Force, d, Integrator::Verlet, &dts, 4).unwrap();
    let pts = s["points"].as_array().unwrap();
    assert_eq!(pts.len(), lib.points.len());
    for (p, q) in pts.iter().zip(&lib.points) {
        assert!(close(f(p, "dt"), q.dt));
        assert!(close(f(p, "error_restitution"), q.error_restitution));
        assert!(close(f(p, "error_contact_time"), q.error_contact_time));
        assert!(f(p, "cpu_seconds") > 0.0);
    }
    assert!((f(s, "order_restitution") - 1.0).abs() < 0.15, "{s}");
}

/// All models × criteria × integrators by default; markdown output is a table.
#[test]
fn accuracy_default_covers_everything() {
    let j = json(&["accuracy", "--points", "3", "--phases", "1"]);
    // every model of the registry × 2 criteria × 2 integrators
    assert_eq!(j["studies"].as_array().unwrap().len(), NormalModel::ALL.len() * 2 * 2);
    let md = common::cli::ok(&["accuracy", "--points", "3", "--phases", "1", "--format", "markdown"]);
    assert!(md.contains("| model | separation | integrator |"), "{md}");
}

/// The dt advisor through the CLI: the advised dt meets the tolerance when run by
/// the library at several touch phases, and a physical collision gets dt in seconds
/// = dt/t0 × t0.
#[test]
fn dt_advisor() {
    let j = json(&[
        "accuracy",
        "--model",
        "linear",
        "--separation",
        "force",
        "--restitution",
        "0.5",
        "--target-error",
        "1e-3",
        "--integrator",
        "verlet",
        "--points",
        "3",
    ]);
    let a = &j["advice"][0]["advice"];
    let dt = f(a, "dt_normalised");
    assert!(dt > 0.0 && f(a, "verified_error") <= 1e-3, "{a}");
    let c = Collision::normalised(NormalModel::Linear, Separation::Force, 0.25527563760776).unwrap();
    let e_ref = demcontact_analysis::collision::reference::solve(&c)
        .unwrap()
        .restitution;
    for k in 0..7 {
        let step = demcontact_analysis::collision::fixed_step::FixedStep {
            dt,
            initial_gap: k as f64 / 7.0 * dt,
        };
        let o = demcontact_analysis::collision::fixed_step::solve(&c, &step).unwrap();
        assert!(
            (o.restitution - e_ref).abs() <= 1.05e-3,
            "phase {k}: {}",
            o.restitution - e_ref
        );
    }
    let p = json(&[
        "accuracy",
        "--model",
        "tsuji",
        "--separation",
        "force",
        "--restitution",
        "0.5",
        "--target-error",
        "1e-2",
        "--integrator",
        "verlet",
        "--young",
        "2.1e11",
        "--poisson",
        "0.3",
        "--radius",
        "1e-3",
        "--density",
        "7800",
        "--speed",
        "1",
    ]);
    let a = &p["advice"][0]["advice"];
    assert!(p["studies"].as_array().unwrap().is_empty());
    let t0 = f(a, "dt") / f(a, "dt_normalised");
    // t0 of steel spheres R = 1 mm at 1 m/s (paper eqs. 7-8), a few microseconds.
    let m = 7800.0 * 4.0 / 3.0 * std::f64::consts::PI * 1e-9 / 2.0;
    let k = 4.0 / 3.0 * 2.1e11 / (2.0 * (1.0 - 0.09)) * (0.5e-3f64).sqrt();
    let t0_expected = (m / k).powf(0.4);
    assert!((t0 / t0_expected - 1.0).abs() < 1e-9, "{t0} vs {t0_expected}");
}

#[test]
fn accuracy_errors() {
    let err = common::cli::usage_error(&["accuracy", "--target-error", "1e-3"]);
    assert!(err.contains("--model") && err.contains("--separation"), "{err}");
    let err = common::cli::usage_error(&[
        "accuracy",
        "--model",
        "linear",
        "--separation",
        "force",
        "--target-error",
        "2",
        "--points",
        "2",
    ]);
    assert!(err.contains("tolerance") && err.contains("[1e-10, 1)"), "{err}");
    let err = common::cli::usage_error(&["accuracy", "--points", "0"]);
    assert!(err.contains("--points"), "{err}");
    let err = common::cli::usage_error(&["accuracy", "--speed", "1", "--points", "2"]);
    assert!(err.contains("--target-error"), "{err}");
    let err = common::cli::usage_error(&["accuracy", "--restitution", "1.5"]);
    assert!(err.contains("restitution") && err.contains("(0, 1]"), "{err}");
}

/// The stability table through the CLI: every row passes its checks, invalid rows
/// are rejected with a message naming a parameter, no NaN is printed.
#[test]
fn stability_table() {
    let j = json(&["stability"]);
    let rows = j["rows"].as_array().unwrap();
    assert_eq!(rows.len(), demcontact_analysis::stability::cases().len());
    assert_eq!(j["failed"], 0, "{}", serde_json::to_string_pretty(&j).unwrap());
    for r in rows {
        assert_eq!(r["ok"], true, "{r}");
        if r["case"]["must_fail"] == true {
            let status = r["status"].as_str().unwrap();
            assert!(status.contains("invalid: allowed"), "{status}");
        }
    }
    let md = common::cli::ok(&["stability", "--format", "markdown"]);
    assert!(md.contains("| case | model |"));
    // No number cell is NaN (a case label or an error message may say "NaN").
    for line in md.lines().filter(|l| l.starts_with('|')) {
        assert!(line.split('|').all(|c| c.trim() != "NaN"), "{line}");
    }
}
