//! `demcontact collide` and `demcontact calibrate` against the paper's closed
//! forms and against the library called directly.

mod common;
use common::cli::{close, collide, f, json};
use demcontact::calibration;
use demcontact::{NormalModel, Separation};
use demcontact_analysis::collision::{fixed_step, reference, Collision};
use std::f64::consts::PI;

const MODELS: [(&str, NormalModel); 3] = [
    ("linear", NormalModel::Linear),
    ("hertz", NormalModel::Hertz),
    ("tsuji", NormalModel::Tsuji),
];
const SEPARATIONS: [(&str, Separation); 2] = [("overlap", Separation::Overlap), ("force", Separation::Force)];

#[test]
fn json_has_the_documented_keys() {
    let j = json(&collide("tsuji", "force", &["--restitution", "0.5"]));
    for key in [
        "restitution",
        "contact_time",
        "peak_force",
        "peak_force_time",
        "damping",
        "integrator",
        "model",
        "separation",
        "separated",
        "attractive_impulse",
        "attractive_duration",
        "max_overlap",
        "final_overlap",
        "units",
        "scales",
        "normalised",
    ] {
        assert!(j.get(key).is_some(), "missing key {key} in {j}");
    }
    assert_eq!(j["integrator"], "reference");
    assert_eq!(j["model"], "tsuji");
    assert_eq!(j["separation"], "force");
    assert_eq!(j["units"], "normalised");
}

/// The reference integrator meets a requested e to 1e-10 (its accuracy is ~1e-14,
/// the calibration's 1e-12), for every model and criterion; the damping it reports
/// is the library's calibration.
#[test]
fn requested_restitution_is_met() {
    for (m, model) in MODELS {
        for (s, sep) in SEPARATIONS {
            for e in ["0.05", "0.5", "0.9"] {
                let j = json(&collide(m, s, &["--restitution", e]));
                let e: f64 = e.parse().unwrap();
                assert!((f(&j, "restitution") - e).abs() < 1e-10, "{m} {s} e={e}: {j}");
                let d = calibration::calibrate(model, sep, e).unwrap();
                assert!((f(&j, "damping") - d).abs() <= 1e-12 * d, "{m} {s} e={e}: damping {j}");
            }
        }
    }
}

/// Linear model, overlap criterion: contact time π/ω (paper eq. 10), e = exp(−πa/ω),
/// and an attractive impulse before the end (the force turns negative, eq. 11).
#[test]
fn linear_overlap_matches_eq_10() {
    for a in [0.1f64, 0.3, 0.7] {
        let j = json(&collide("linear", "overlap", &["--damping", &a.to_string()]));
        let w = (1.0 - a * a).sqrt();
        assert!((f(&j, "contact_time") - PI / w).abs() < 1e-10, "a={a}: {j}");
        assert!((f(&j, "restitution") - (-PI * a / w).exp()).abs() < 1e-12, "a={a}: {j}");
        assert!(f(&j, "attractive_impulse") > 0.0, "a={a}: {j}");
        assert!(f(&j, "final_overlap").abs() < 1e-12);
    }
}

/// Linear model: the force jumps to 2a at touch (paper eq. 5); for a ≥ 1/2 that is
/// the peak (φ'(0) = 1 − 4a² < 0). Force criterion: ωτ_f = 2 arccos a and the
/// overlap left is 2a e_f (physics.md).
#[test]
fn linear_force_criterion_closed_forms() {
    for a in [0.6f64, 0.9] {
        let j = json(&collide("linear", "force", &["--damping", &a.to_string()]));
        assert!((f(&j, "peak_force") - 2.0 * a).abs() < 1e-12, "a={a}: {j}");
        assert!(f(&j, "peak_force_time").abs() < 1e-12);
        let w = (1.0 - a * a).sqrt();
        let e_f = (-2.0 * a * a.acos() / w).exp();
        assert!((f(&j, "restitution") - e_f).abs() < 1e-12, "a={a}: {j}");
        assert!((f(&j, "contact_time") - 2.0 * a.acos() / w).abs() < 1e-10, "a={a}: {j}");
        assert!((f(&j, "final_overlap") - 2.0 * a * e_f).abs() < 1e-10, "a={a}: {j}");
        assert_eq!(f(&j, "attractive_impulse"), 0.0);
    }
}

/// Elastic Hertz/Tsuji: contact time 3.21807 t0 (physics.md), e = 1.
#[test]
fn elastic_hertz_contact_time() {
    for m in ["hertz", "tsuji"] {
        let j = json(&collide(m, "force", &["--damping", "0"]));
        assert!((f(&j, "contact_time") - 3.21807).abs() < 1e-5, "{m}: {j}");
        assert!((f(&j, "restitution") - 1.0).abs() < 1e-12, "{m}: {j}");
    }
}

/// `--integrator verlet --dt` returns exactly what the library's host scheme returns,
/// and reports its error against the reference solution.
#[test]
fn verlet_matches_library_call() {
    for (m, model) in MODELS {
        for (s, sep) in SEPARATIONS {
            let j = json(&collide(
                m,
                s,
                &["--damping", "0.4", "--integrator", "verlet", "--dt", "0.01"],
            ));
            assert_eq!(j["integrator"], "verlet");
            let c = Collision::normalised(model, sep, 0.4).unwrap();
            let lib = fixed_step::solve(
                &c,
                &fixed_step::FixedStep {
                    dt: 0.01,
                    initial_gap: 0.0,
                },
            )
            .unwrap();
            // serde_json prints the shortest representation that round-trips.
            assert!(close(f(&j, "restitution"), lib.restitution), "{m} {s}");
            assert!(close(f(&j, "contact_time"), lib.contact_time), "{m} {s}");
            assert!(close(f(&j, "peak_force"), lib.peak_force), "{m} {s}");
            let r = reference::solve(&c).unwrap();
            let err = f(&j["reference"], "error_restitution");
            assert!(close(err, lib.restitution - r.restitution), "{m} {s}");
            // Second-order scheme at dt = 0.01 t0: the error is small but not zero.
            assert!(err.abs() < 1e-2 && err != 0.0, "{m} {s}: {err}");
        }
    }
}

/// `--dt` alone selects verlet; the rk4 alternative is far more accurate at the same dt
/// (4th order against the host scheme's 1st order with damping, analysis/src/accuracy.rs).
#[test]
fn dt_selects_verlet_and_rk4_is_more_accurate() {
    let base = collide("linear", "force", &["--restitution", "0.5", "--dt", "0.02"]);
    let v = json(&base);
    assert_eq!(v["integrator"], "verlet");
    let mut a = base.clone();
    a.extend(["--integrator", "rk4"]);
    let r = json(&a);
    assert_eq!(r["integrator"], "rk4");
    let ev = f(&v["reference"], "error_restitution").abs();
    let er = f(&r["reference"], "error_restitution").abs();
    assert!(er < 1e-3 * ev, "rk4 error {er} should be far below verlet error {ev}");
}

/// Physical units: two equal glass-like spheres. The scales follow from the inputs by
/// the paper's eqs. 7–8 computed here independently (E* = E/(2(1−ν²)), R* = R/2,
/// m* = m/2, k = 4/3 E* sqrt(R*)), and the normalised results equal the normalised run.
#[test]
fn physical_units_scale_like_eqs_7_8() {
    let (young, nu, r, rho, v0) = (7e10_f64, 0.25_f64, 1e-3_f64, 2500.0_f64, 0.5_f64);
    let j = json(&collide(
        "tsuji",
        "force",
        &[
            "--restitution",
            "0.4",
            "--young",
            "7e10",
            "--poisson",
            "0.25",
            "--radius",
            "1e-3",
            "--density",
            "2500",
            "--speed",
            "0.5",
        ],
    ));
    assert_eq!(j["units"], "SI");
    let m = rho * 4.0 / 3.0 * PI * r.powi(3);
    let (m_eff, r_eff, e_eff) = (m / 2.0, r / 2.0, young / (2.0 * (1.0 - nu * nu)));
    let k = 4.0 / 3.0 * e_eff * r_eff.sqrt();
    let delta0 = (m_eff * v0 * v0 / k).powf(0.4);
    let t0 = delta0 / v0;
    let sc = &j["scales"];
    assert!((f(sc, "time") / t0 - 1.0).abs() < 1e-12, "{sc} vs t0 = {t0}");
    assert!((f(&j, "effective_mass") / m_eff - 1.0).abs() < 1e-12);
    assert!((f(&j, "spring_constant") / k - 1.0).abs() < 1e-12);
    // Tsuji's e does not depend on the impact speed or the material.
    assert!((f(&j, "restitution") - 0.4).abs() < 1e-10, "{j}");
    let n = json(&collide("tsuji", "force", &["--restitution", "0.4"]));
    assert!((f(&j, "contact_time") / t0 - f(&n, "contact_time")).abs() < 1e-10);
    assert!((f(&j["normalised"], "peak_force") - f(&n, "peak_force")).abs() < 1e-10);
    // Sphere on a wall: m* = m, R* = R, E* = E/(2(1−ν²)).
    let w = json(&collide(
        "hertz",
        "overlap",
        &[
            "--damping",
            "0",
            "--young",
            "7e10",
            "--poisson",
            "0.25",
            "--radius",
            "1e-3",
            "--mass",
            "1e-5",
            "--speed",
            "0.5",
            "--wall",
        ],
    ));
    assert!((f(&w, "effective_mass") - 1e-5).abs() < 1e-18);
    assert!((f(&w, "spring_constant") / (4.0 / 3.0 * e_eff * r.sqrt()) - 1.0).abs() < 1e-12);
}

/// Linear model with physical stiffness and mass: t0 = sqrt(m*/k), contact time π t0
/// when undamped, and a requested e is met.
#[test]
fn physical_linear() {
    let j = json(&collide(
        "linear",
        "overlap",
        &[
            "--restitution",
            "0.7",
            "--stiffness",
            "1e5",
            "--mass",
            "0.002",
            "--speed",
            "2",
        ],
    ));
    let t0 = (0.001f64 / 1e5).sqrt();
    assert!((f(&j["scales"], "time") / t0 - 1.0).abs() < 1e-12);
    assert!((f(&j, "restitution") - 0.7).abs() < 1e-10);
    let a = f(&j, "damping");
    let w = (1.0 - a * a).sqrt();
    assert!((f(&j, "contact_time") / (PI / w * t0) - 1.0).abs() < 1e-10);
    // q = 2 a sqrt(m* k)
    assert!((f(&j, "dashpot_coefficient") / (2.0 * a * (0.001f64 * 1e5).sqrt()) - 1.0).abs() < 1e-12);
    // Mass from --radius and --density: m = ρ 4/3 π R³, m* = m/2.
    let j = json(&collide(
        "linear",
        "force",
        &[
            "--damping",
            "0.1",
            "--stiffness",
            "1e5",
            "--radius",
            "0.01",
            "--density",
            "2000",
            "--speed",
            "1",
        ],
    ));
    let m = 2000.0 * 4.0 / 3.0 * PI * 1e-6;
    assert!((f(&j, "effective_mass") / (m / 2.0) - 1.0).abs() < 1e-12);
}

/// A Hertz spring with a constant dashpot: e depends on the impact speed, so a
/// requested e is met at the given --speed (the law's reference speed), to 1e-10.
#[test]
fn physical_hertz_dashpot_meets_e_at_its_speed() {
    for v in ["0.01", "3"] {
        let j = json(&collide(
            "hertz",
            "force",
            &[
                "--restitution",
                "0.6",
                "--young",
                "2.1e11",
                "--poisson",
                "0.3",
                "--radius",
                "1e-3",
                "--density",
                "7800",
                "--speed",
                v,
            ],
        ));
        assert!((f(&j, "restitution") - 0.6).abs() < 1e-10, "v0 = {v}: {j}");
    }
}

/// calibrate → damping → collide gives back e (round trip through the CLI), and the
/// damping equals the library's; the other-criterion e is the library's too.
#[test]
fn calibrate_round_trip() {
    for (m, model) in MODELS {
        for (s, sep) in SEPARATIONS {
            for e in [0.1, 0.6] {
                let c = json(&[
                    "calibrate",
                    "--model",
                    m,
                    "--separation",
                    s,
                    "--restitution",
                    &e.to_string(),
                ]);
                let d = f(&c, "damping");
                assert!(close(d, calibration::calibrate(model, sep, e).unwrap()));
                assert!((f(&c, "reference_restitution") - e).abs() < 1e-10);
                let other = if sep == Separation::Force {
                    Separation::Overlap
                } else {
                    Separation::Force
                };
                assert!(close(
                    f(&c, "other_separation_restitution"),
                    calibration::restitution(model, other, d).unwrap()
                ));
                let j = json(&collide(m, s, &["--damping", &format!("{d:e}")]));
                assert!((f(&j, "restitution") - e).abs() < 1e-10, "{m} {s} {e}: {j}");
            }
        }
    }
}

/// The paper's point in one number: the overlap-criterion calibration run under the
/// force criterion gives a larger e (0.1 requested → about 0.25 for Tsuji, physics.md).
#[test]
fn wrong_criterion_gives_wrong_restitution() {
    let c = json(&[
        "calibrate",
        "--model",
        "tsuji",
        "--separation",
        "overlap",
        "--restitution",
        "0.1",
    ]);
    let e_force = f(&c, "other_separation_restitution");
    assert!(e_force > 0.2 && e_force < 0.3, "{c}");
    // Tsuji's own (particle-mass) alpha for two equal spheres is alpha(m*)/sqrt(2).
    assert!((f(&c, "damping_particle_mass_equal_spheres") * 2f64.sqrt() - f(&c, "damping")).abs() < 1e-14);
}

#[test]
fn text_output_and_history_csv() {
    let dir = common::cli::temp_dir("history");
    let csv = dir.join("h.csv");
    let out = common::cli::ok(&collide(
        "linear",
        "overlap",
        &["--damping", "0.3", "--history", csv.to_str().unwrap()],
    ));
    assert!(out.contains("restitution e") && out.contains("contact time"), "{out}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,overlap,overlap_rate,normal_force"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert!(rows.len() > 50);
    // First sample: touch, force 2a (eq. 5); φ = ξ + 2a ξ' on every sample.
    assert!((rows[0][3] - 0.6).abs() < 1e-12);
    for r in &rows {
        assert!((r[3] - (r[1] + 0.6 * r[2])).abs() < 1e-9, "{r:?}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// Overdamped linear contact (a = 1.5) under the overlap criterion sticks: the
/// JSON carries null for the infinite contact time and attractive duration (top
/// level and normalised block), and the attractive impulse is the whole rebound
/// momentum left at the force zero, e_f = exp(−2a arccosh(a)/W) (physics.md);
/// the host scheme (dt = 0.005 t0) reports the same, to its first-order error
/// (measured 1.8e-3 relative at this dt, 3.6e-3 at 0.01: solver_fixed_step).
#[test]
fn sticking_contact_reports_null_durations_and_the_whole_attraction() {
    let a = 1.5f64;
    let e_f = (-2.0 * a * a.acosh() / (a * a - 1.0).sqrt()).exp();
    for (dt, tol) in [(None, 1e-12), (Some("0.005"), 2e-3)] {
        let mut args = collide("linear", "overlap", &["--damping", "1.5"]);
        if let Some(dt) = dt {
            args.extend(["--dt", dt]);
        }
        let j = json(&args);
        assert_eq!(j["separated"], false, "{j}");
        for key in ["contact_time", "attractive_duration"] {
            assert!(j[key].is_null() && j["normalised"][key].is_null(), "{key}: {j}");
        }
        assert!(
            (f(&j, "attractive_impulse") - e_f).abs() < tol * e_f,
            "dt {dt:?}: {} vs e_f = {e_f}",
            f(&j, "attractive_impulse")
        );
        assert_eq!(f(&j, "final_overlap"), 0.0);
        assert_eq!(f(&j, "restitution"), 0.0);
    }
}

/// Regression: linear a = 5 near its limit 2(sqrt(26) − 5) but below the one-step
/// energy gain (dt < (sqrt(27) − 5) t0, solver_fixed_step): the host scheme is
/// stable and passive there, and `collide --dt` returns what a host computes,
/// e ≤ 1, exactly the library's host run, with the reference and the error
/// (here O(1): the explicit dashpot reverses the velocity for dt > t0/(2a)).
#[test]
fn strongly_damped_near_limit_run_is_the_hosts_passive_result() {
    let c = Collision::normalised(NormalModel::Linear, Separation::Force, 5.0).unwrap();
    let lim = fixed_step::stable_timestep(&c).unwrap();
    let dt = 0.98 * lim;
    assert!(dt < 27f64.sqrt() - 5.0 && dt > 0.1);
    let dts = format!("{dt:e}");
    let j = json(&collide("linear", "force", &["--damping", "5", "--dt", &dts]));
    let lib = fixed_step::solve(&c, &fixed_step::FixedStep { dt, initial_gap: 0.0 }).unwrap();
    let r = reference::solve(&c).unwrap();
    assert!(
        close(f(&j, "restitution"), lib.restitution) && lib.restitution <= 1.0,
        "{j}"
    );
    assert!(close(
        f(&j["reference"], "error_restitution"),
        lib.restitution - r.restitution
    ));
    assert!(close(f(&j, "stable_dt"), lim));
}
