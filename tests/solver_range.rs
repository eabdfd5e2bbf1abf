//! The verified damping range of every model and criterion
//! (`ModelInfo::max_damping`; docs/physics.md, "The overdamped limit"):
//! within it the reference solver converges to its accuracy, checked
//! against the closed forms (linear, Tsuji) and the overdamped asymptotes
//! (Hertz, viscoelastic), in bounded time; beyond it every layer (Rust
//! solver, calibration, `Law::new`, C ABI) refuses, naming `damping` (or
//! `restitution`, for an e below that of the largest damping) and the range.

use demcontact::calibration;
use demcontact::dynamics::reference::{restitution_normalised, solve_normalised};
use demcontact::ffi::*;
use demcontact::law::{DampingSpec, Law, LawConfig};
use demcontact::{Error, NormalModel, Separation};
use std::ffi::CStr;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

/// Each call must end well within this (the fuzz harness allows 5 s).
const CALL_LIMIT: Duration = Duration::from_secs(1);

fn message(err: &dc_error) -> String {
    unsafe { CStr::from_ptr(err.message.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

fn new_error() -> dc_error {
    dc_error::EMPTY
}

/// The law's exponents and damper scale: spring ξ^p, damper D ξ^q ξ' with
/// D = c × (the model's damping) (docs/physics.md, "Normal models").
fn exponents(model: NormalModel) -> (f64, f64, f64) {
    match model {
        NormalModel::Linear => (1.0, 0.0, 2.0),
        NormalModel::Hertz => (1.5, 0.0, 1.0),
        NormalModel::Tsuji => (1.5, 0.25, 1.0),
        NormalModel::Viscoelastic => (1.5, 0.5, 1.0),
    }
}

/// Leading overdamped force-criterion restitution e0 = ξ_m^{p−q}/D with
/// ξ_m = ((q + 1)/D)^{1/(q+1)} (docs/physics.md, "The overdamped limit").
fn e0(model: NormalModel, d: f64) -> f64 {
    let (p, q, c) = exponents(model);
    let big_d = c * d;
    let xm = ((q + 1.0) / big_d).powf(1.0 / (q + 1.0));
    xm.powf(p - q) / big_d
}

/// κ = 2(p − q)/(q + 1) of the first correction: the force zero comes
/// about 2 ln(1/e0) fast time units after touch, over which the creep
/// shrinks ξ by κ e0 ln(1/e0)/(p − q) (docs/physics.md, "The overdamped limit").
fn kappa(model: NormalModel) -> f64 {
    let (p, q, _) = exponents(model);
    2.0 * (p - q) / (q + 1.0)
}

/// A log sweep of [1e-3, max] with `per_decade` points, jittered off round
/// numbers, and max itself.
fn sweep(max: f64, per_decade: usize) -> Vec<f64> {
    let n = ((max.log10() + 3.0) * per_decade as f64).round() as usize;
    let mut v: Vec<f64> = (0..n)
        .map(|i| 1e-3 * 10f64.powf(i as f64 / per_decade as f64) * (1.0 + 1.7e-3 * (i % 5) as f64))
        .filter(|&d| d < max)
        .collect();
    v.push(max);
    v
}

#[test]
fn the_asymptote_is_the_limit_of_the_closed_forms() {
    // Linear and Tsuji: e_f → e0 (1 − κ e0 ln(1/e0) + O(e0)); the linear
    // closed form gives the O(e0) term 2 e0 (= κ e0 for both).
    for model in [NormalModel::Linear, NormalModel::Tsuji] {
        for d in [1e3, 1e4, 1e5, 1e6] {
            let e = model.closed_form_restitution(Separation::Force, d).unwrap();
            let a = e0(model, d);
            let first = kappa(model) * a * (1.0 / a).ln();
            let rel = e / a - 1.0;
            assert!(
                (rel + first).abs() <= 3.0 * a + 1e-15,
                "{model} {d:e}: {rel:e} vs {:e}",
                -first
            );
        }
    }
}

/// Within the verified range: every solve succeeds in bounded time and has
/// the solver's accuracy (closed forms; overdamped asymptotes where e0 is
/// small enough that their unknown O(e0) term is below 1e-9).
#[test]
fn the_reference_solver_converges_over_the_verified_range() {
    let mut worst = (Duration::ZERO, String::new());
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            let max = model.max_damping(sep);
            let mut c_visco = None;
            for d in sweep(max, 12).into_iter().rev() {
                let t = Instant::now();
                let o = solve_normalised(model.normalised(d), sep, 0)
                    .unwrap_or_else(|e| panic!("{model} {sep} {d:e}: {e}"));
                let e_only = restitution_normalised(model.normalised(d), sep).unwrap();
                let dt = t.elapsed();
                assert!(dt < CALL_LIMIT, "{model} {sep} {d:e}: {dt:?}");
                if dt > worst.0 {
                    worst = (dt, format!("{model} {sep} {d:e}"));
                }
                let e = o.restitution;
                assert!(
                    (e - e_only).abs() <= 1e-13 * e,
                    "{model} {sep} {d:e}: {e:e} vs {e_only:e}"
                );
                if let Some(exact) = model.closed_form_restitution(sep, d) {
                    // The solver's tolerance 3e-15 per step, over tens of steps;
                    // a creeping overlap-criterion contact may be declared
                    // stuck at a speed below 1.5e-15 (its energy floor).
                    let floor = if sep == Separation::Overlap { 1.5e-15 } else { 0.0 };
                    assert!(
                        (e - exact).abs() <= 1e-12 * exact + floor,
                        "{model} {sep} {d:e}: {e:e} vs {exact:e}"
                    );
                    continue;
                }
                match (sep, model) {
                    (Separation::Force, _) => {
                        let a = e0(model, d);
                        if a <= 1e-11 {
                            // First correction −κ e0 ln(1/e0); the O(e0) term's
                            // coefficient (κ for the linear and Tsuji closed
                            // forms) is bounded by 3κ.
                            let tol = kappa(model) * a * ((1.0 / a).ln() + 3.0) + 1e-13;
                            assert!(
                                (e / a - 1.0).abs() <= tol,
                                "{model} {d:e}: e/e0 − 1 = {:e} > {tol:e}",
                                e / a - 1.0
                            );
                        }
                    }
                    (Separation::Overlap, NormalModel::Hertz) => {
                        // b* ≈ 1.12799 (src/model/hertz.rs): stuck above it.
                        if d >= 1.13 {
                            assert!(e == 0.0 && !o.separated, "{d:e}: {e:e}");
                        }
                    }
                    (Separation::Overlap, _) => {
                        // e = C d^{-5} for d ≫ 1 (the d = 1 law at impact speed d⁵).
                        if d >= 10.0 {
                            let c = e * d.powi(5);
                            let c0 = *c_visco.get_or_insert(c);
                            assert!((c / c0 - 1.0).abs() < 1e-9, "{d:e}: e d^5 = {c} vs {c0}");
                        }
                    }
                }
            }
        }
    }
    eprintln!("slowest solve in the verified ranges: {:?} ({})", worst.0, worst.1);
}

/// Beyond the range (and at NaN, inf, negative): every layer refuses with
/// the damping's name and range; at the largest damping every layer works.
#[test]
fn beyond_the_range_every_layer_refuses_naming_damping() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            let max = model.max_damping(sep);
            let range = format!("allowed range [0, {max:e}]");
            let config = |d: f64| {
                LawConfig::new(model, sep, DampingSpec::Normalised(d))
                    .with_stiffness(1.0)
                    .with_reference_speed(1.0)
            };
            let c_config = |d: f64| dc_law_config {
                normal_model: model.index() as i32,
                separation: sep.index() as i32,
                damping_kind: DC_DAMPING_NORMALISED,
                tangential_model: DC_TANGENTIAL_NONE,
                damping_value: d,
                normal_stiffness: 1.0,
                reference_speed: 1.0,
                tangential_stiffness: 0.0,
                tangential_damping_ratio: 0.0,
                contact_time: 0.0,
                tangential_restitution: 0.0,
                integration: 0,
                tangential_increment: 0,
            };
            // The largest damping: accepted everywhere.
            assert!(solve_normalised(model.normalised(max), sep, 0).is_ok());
            assert!(calibration::restitution(model, sep, max).is_ok());
            assert!(Law::new(&config(max)).is_ok(), "{model} {sep}");
            let mut e = f64::NAN;
            let s = unsafe { dc_restitution(model.index() as i32, sep.index() as i32, max, &mut e, null_mut()) };
            assert_eq!(s, DC_OK, "{model} {sep}");
            let mut h = null_mut();
            let s = unsafe { dc_law_new(&c_config(max), &mut h, null_mut()) };
            assert_eq!(s, DC_OK, "{model} {sep}");
            unsafe { dc_law_free(h) };

            let above = max * (1.0 + f64::EPSILON);
            assert!(above > max);
            for d in [above, 10.0 * max, 1e300, f64::INFINITY, f64::NAN, -1.0] {
                let named = |e: Error| {
                    let m = e.to_string();
                    assert!(
                        // the model's verified range, or the table's for a
                        // value outside every range (inf, NaN, < 0)
                        (m.starts_with("damping = ") || m.starts_with("normalised_damping = "))
                            && m.contains("allowed range"),
                        "{model} {sep} {d:e}: {m}"
                    );
                    if d.is_finite() && d >= 0.0 {
                        assert!(m.contains(&range), "{model} {sep} {d:e}: {m}");
                    }
                };
                named(solve_normalised(model.normalised(d), sep, 0).unwrap_err());
                named(restitution_normalised(model.normalised(d), sep).unwrap_err());
                named(calibration::restitution(model, sep, d).unwrap_err());
                named(Law::new(&config(d)).unwrap_err());
                let (mut e, mut err) = (1234.5, new_error());
                let s = unsafe { dc_restitution(model.index() as i32, sep.index() as i32, d, &mut e, &mut err) };
                assert_eq!(s, DC_INVALID_ARGUMENT, "{model} {sep} {d:e}: {}", message(&err));
                assert_eq!(e, 1234.5);
                assert!(message(&err).starts_with("damping = "), "{}", message(&err));
                let (mut h, mut err) = (null_mut(), new_error());
                let s = unsafe { dc_law_new(&c_config(d), &mut h, &mut err) };
                assert_eq!(s, DC_INVALID_ARGUMENT, "{model} {sep} {d:e}: {}", message(&err));
                assert!(h.is_null());
                let m = message(&err);
                assert!(m.starts_with("damping") && m.contains("allowed range"), "{m}");
            }
        }
    }
}

/// The smallest restitution of the range, e(max): met just above it, and
/// refused just below it naming `restitution` and the range, whose printed
/// lower bound is itself accepted.
#[test]
fn restitution_below_the_range_is_refused_naming_restitution() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            let max = model.max_damping(sep);
            let e_min = calibration::restitution(model, sep, max).unwrap();
            if e_min == 0.0 {
                continue; // stuck at the largest damping: every e is below it
            }
            let d = calibration::calibrate(model, sep, e_min * (1.0 + 1e-6)).unwrap();
            assert!(d <= max, "{model} {sep}: {d:e}");
            for e in [e_min * (1.0 - 1e-6), e_min / 10.0, 1e-300, 5e-324] {
                let t = Instant::now();
                let err = calibration::calibrate(model, sep, e).unwrap_err();
                assert!(t.elapsed() < CALL_LIMIT, "{model} {sep} {e:e}: {:?}", t.elapsed());
                let m = err.to_string();
                assert!(
                    matches!(
                        err,
                        Error::OutOfRange {
                            parameter: "restitution",
                            ..
                        }
                    ),
                    "{m}"
                );
                assert!(m.starts_with("restitution = ") && m.contains("allowed range ["), "{m}");
                // The printed lower bound is met.
                let lower: f64 = m
                    .split("allowed range [")
                    .nth(1)
                    .unwrap()
                    .split(',')
                    .next()
                    .unwrap()
                    .parse()
                    .unwrap();
                assert!(lower >= e_min && lower <= e_min * 1.001, "{m}");
                assert!(calibration::calibrate(model, sep, lower).is_ok(), "{m}");
                let law = LawConfig::new(model, sep, DampingSpec::Restitution(e))
                    .with_stiffness(1.0)
                    .with_reference_speed(1.0);
                let m = Law::new(&law).unwrap_err().to_string();
                assert!(m.starts_with("restitution = ") && m.contains("allowed range ["), "{m}");
                let (mut d, mut err) = (1234.5, new_error());
                let s = unsafe { dc_calibrate(model.index() as i32, sep.index() as i32, e, &mut d, &mut err) };
                assert_eq!(s, DC_INVALID_ARGUMENT, "{}", message(&err));
                assert_eq!(d, 1234.5);
                assert!(message(&err).starts_with("restitution = "), "{}", message(&err));
            }
        }
    }
}

/// Bounded time for every input: a log sweep of e over [1e-320, 1] through
/// the calibration, and of the damping over [1e-3, 1e300] through the
/// restitution, per model and criterion; each call well under a second.
#[test]
fn every_calibration_and_restitution_returns_fast() {
    let mut worst = (Duration::ZERO, String::new());
    let mut time = |what: String, f: &mut dyn FnMut()| {
        let t = Instant::now();
        f();
        let dt = t.elapsed();
        assert!(dt < CALL_LIMIT, "{what}: {dt:?}");
        if dt > worst.0 {
            worst = (dt, what);
        }
    };
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            // 4 per decade down to 1e-20, then every 10 decades.
            let es = (0..=80)
                .map(|i| 10f64.powf(-i as f64 / 4.0) * (1.0 - 1e-3 * (i % 3) as f64))
                .chain((3..=32).map(|k| 10f64.powi(-10 * k)));
            for e in es {
                time(
                    format!("calibrate {model} {sep} e = {e:e}"),
                    &mut || match calibration::calibrate(model, sep, e) {
                        Ok(d) => assert!(d <= model.max_damping(sep)),
                        Err(err) => assert!(err.to_string().contains("restitution"), "{err}"),
                    },
                );
            }
            for i in 0..=303 {
                let d = 1e-3 * 10f64.powi(i);
                time(format!("restitution {model} {sep} d = {d:e}"), &mut || {
                    let _ = calibration::restitution(model, sep, d);
                });
            }
        }
    }
    eprintln!("slowest call: {:?} ({})", worst.0, worst.1);
}

/// `Law::new` itself (not only `dc_law_new`) gives a law whose calibrated
/// damping is finite and in the verified range, or refuses naming the
/// restitution: tiny and subnormal e for every model and criterion.
#[test]
fn law_new_keeps_a_calibrated_damping_in_range() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            for e in [0.5, 1e-6, 1e-15, 1.3e-45, f64::MIN_POSITIVE, 1e-320, 5e-324] {
                let config = LawConfig::new(model, sep, DampingSpec::Restitution(e))
                    .with_stiffness(1.0)
                    .with_reference_speed(1.0);
                match Law::new(&config) {
                    Ok(law) => {
                        let d = law.normalised_damping().unwrap();
                        assert!(
                            d.is_finite() && (0.0..=model.max_damping(sep)).contains(&d),
                            "{model} {sep} e = {e:e}: d = {d:e}"
                        );
                    }
                    Err(err) => {
                        let m = err.to_string();
                        assert!(
                            m.contains("restitution = ") && m.contains("allowed range"),
                            "{model} {sep}: {m}"
                        );
                    }
                }
            }
        }
    }
}
