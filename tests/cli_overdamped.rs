//! The CLI at the ends of the verified damping range (docs/physics.md, "The
//! overdamped limit"): `--damping` beyond it and a `--restitution` below
//! e(largest damping) are refused quickly with exit code 2, naming the
//! argument and its allowed range, in the user's terms; the largest damping
//! itself runs.

mod common;

use demcontact::{NormalModel, Separation};
use std::time::{Duration, Instant};

/// A process start plus at most a few solves.
const LIMIT: Duration = Duration::from_secs(5);

/// Words about the solver's internals that no message may show.
const INTERNAL: &[&str] = &[
    "t = ",
    "state",
    "subdivision",
    "steps",
    "events",
    "normalised time",
    "Error",
];

fn assert_user_terms(msg: &str) {
    for w in INTERNAL {
        assert!(!msg.contains(w), "internal wording {w:?} in: {msg}");
    }
}

fn collide(model: NormalModel, sep: Separation, flag: &str, value: &str) -> Vec<String> {
    [
        "collide",
        "--model",
        model.name(),
        "--separation",
        sep.name(),
        flag,
        value,
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(|s| s.as_str()).collect()
}

#[test]
fn damping_beyond_the_range_is_refused_naming_it() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            let max = model.max_damping(sep);
            for d in [max * 1.001, max * 1e4, 1e300] {
                let args = collide(model, sep, "--damping", &format!("{d:e}"));
                let t = Instant::now();
                let err = common::cli::usage_error(&strs(&args));
                assert!(t.elapsed() < LIMIT, "{args:?}: {:?}", t.elapsed());
                assert!(
                    err.contains("damping") && err.contains(&format!("allowed range [0, {max:e}]")),
                    "{args:?}: {err}"
                );
                assert_user_terms(&err);
            }
            // The largest damping of the range runs.
            let args = collide(model, sep, "--damping", &format!("{max:e}"));
            let t = Instant::now();
            let out = common::cli::json(&strs(&args));
            assert!(t.elapsed() < LIMIT, "{args:?}: {:?}", t.elapsed());
            let e = common::cli::f(&out, "restitution");
            assert!((0.0..1e-9).contains(&e), "{args:?}: e = {e}");
        }
    }
}

#[test]
fn a_tiny_restitution_is_met_or_refused_naming_it() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            for e in ["1e-320", "1e-100", "4.6e-322"] {
                for command in ["collide", "calibrate"] {
                    let mut args = collide(model, sep, "--restitution", e);
                    args[0] = command.to_string();
                    let t = Instant::now();
                    let out = common::cli::run(&strs(&args));
                    assert!(t.elapsed() < LIMIT, "{args:?}: {:?}", t.elapsed());
                    let err = String::from_utf8_lossy(&out.stderr).to_string();
                    assert_user_terms(&err);
                    if out.status.success() {
                        // Only where a contact sticks beyond a threshold inside
                        // the range (overlap criterion; closed-form inverse).
                        assert_eq!(sep, Separation::Overlap, "{args:?}");
                        continue;
                    }
                    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
                    assert!(
                        err.contains("restitution") && err.contains("allowed range ["),
                        "{args:?}: {err}"
                    );
                }
            }
        }
    }
}

/// A request that the chosen criterion meets is not refused because the
/// report's comparison line (the same damping under the other criterion,
/// the paper's Fig. 6) falls outside that criterion's verified range: the
/// viscoelastic law at e = 1e-10 under the force criterion needs d = 1.18e6,
/// beyond the overlap criterion's [0, 1e2]. The line says so instead.
#[test]
fn calibrate_meets_a_request_whose_damping_the_other_criterion_cannot_take() {
    let out = common::cli::run(&[
        "calibrate",
        "--model",
        "viscoelastic",
        "--separation",
        "force",
        "--restitution",
        "1e-10",
    ]);
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(out.status.success(), "{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(
        text.contains("the same damping is outside the overlap criterion's verified range")
            && text.contains("allowed range [0, 1e2]"),
        "{text}"
    );
    // the reference solver meets the request
    let e: f64 = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("reference solver with this damping: e = "))
        .expect("the reference line")
        .parse()
        .unwrap();
    assert!((e / 1e-10 - 1.0).abs() < 1e-9, "{e}"); // the calibration's precision
}
