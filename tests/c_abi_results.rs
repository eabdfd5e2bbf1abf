//! No wrong answer with DC_OK: the cases the fuzz harness
//! (tests/fuzz_c_abi.rs) and a hostile-caller probe found, each through the
//! exported `extern "C"` functions. A result out of range or a non-finite
//! state becomes an error naming the input, and a failed call leaves the
//! state as it was.

mod common;

use common::c_abi::{bits, contact_along_n, error, glass_pair, message, Handle, N, T};
use demcontact::ffi::*;
use nalgebra::Vector3;
use std::ptr::null_mut;
use std::time::{Duration, Instant};

fn law(normal: dc_normal_model, separation: dc_separation, tangential: dc_tangential_model) -> Handle {
    let config = dc_law_config {
        normal_model: normal,
        separation,
        damping_kind: DC_DAMPING_RESTITUTION,
        tangential_model: tangential,
        damping_value: 0.5,
        normal_stiffness: if normal == DC_NORMAL_LINEAR { 1e3 } else { 0.0 },
        reference_speed: 1.0,
        tangential_stiffness: 1e3,
        tangential_damping_ratio: 0.0,
        contact_time: 0.0,
        tangential_restitution: 0.0,
        integration: 0,
        tangential_increment: 0,
    };
    Handle::new(&config, "law")
}

fn contact(overlap: f64, vn: f64, vt: f64) -> dc_contact {
    contact_along_n(overlap, vn, vt, 1e-5)
}

fn evaluate(l: &Handle, p: &dc_pair, c: &dc_contact, s: &mut dc_contact_state) -> (dc_status, String, dc_force) {
    let mut f = dc_force::default();
    let mut err = error();
    let st = unsafe { dc_law_evaluate(l.0, p, c, s, &mut f, &mut err) };
    (st, message(&err), f)
}

/// A contact a few steps into a loading with slip: engaged, with a
/// tangential spring force.
fn loaded(l: &Handle, p: &dc_pair) -> dc_contact_state {
    let mut s = dc_contact_state::default();
    for i in 1..=5 {
        let (st, msg, _) = evaluate(l, p, &contact(2e-6 * i as f64, 0.2, 0.05), &mut s);
        assert_eq!(st, DC_OK, "{msg}");
    }
    assert!(s.tangential_force.norm() > 0.0);
    s
}

/// Regression: v = 1e300 (finite) gave DC_OK with a non-finite state. Now the
/// overflow is refused, named by the inputs, and the state is kept.
#[test]
fn an_overflowing_contact_is_refused_by_name_and_keeps_the_state() {
    let p = glass_pair();
    for normal in [DC_NORMAL_LINEAR, DC_NORMAL_HERTZ, DC_NORMAL_TSUJI] {
        for sep in [DC_SEPARATION_OVERLAP, DC_SEPARATION_FORCE] {
            let l = law(normal, sep, DC_TANGENTIAL_MINDLIN);
            let start = loaded(&l, &p);
            for (vn, vt) in [(1e300, 0.0), (0.2, 1e300), (1e300, 1e300), (1e200, 1e200)] {
                let mut s = start;
                let (st, msg, f) = evaluate(&l, &p, &contact(1.2e-5, vn, vt), &mut s);
                if st == DC_OK {
                    // an outcome that is finite (e.g. released) is a result
                    assert!(f.force.iter().all(|x| x.is_finite()), "{msg}");
                    assert!(s.tangential_force.iter().all(|x| x.is_finite()));
                    continue;
                }
                assert_eq!(st, DC_NO_SOLUTION, "normal {normal} sep {sep} v ({vn}, {vt}): {msg}");
                assert!(
                    msg.contains("overlap = ") && msg.contains("|relative_velocity| = ") && msg.contains("overflows"),
                    "{msg}"
                );
                assert_eq!(bits(&s), bits(&start), "{msg}");
                // not poisoned: the next valid step goes on from the kept state
                let (st, msg, _) = evaluate(&l, &p, &contact(1.2e-5, 0.2, 0.05), &mut s);
                assert_eq!(st, DC_OK, "{msg}");
            }
        }
    }
}

/// Regression: negative dt and dt = 0 gave DC_OK (dt = 0: no tangential
/// spring at all); now dt must be finite and > 0.
#[test]
fn dt_must_be_positive() {
    let p = glass_pair();
    let l = law(DC_NORMAL_TSUJI, DC_SEPARATION_FORCE, DC_TANGENTIAL_MINDLIN);
    let start = loaded(&l, &p);
    for dt in [0.0, -0.0, -1e-5, -f64::MIN_POSITIVE] {
        let mut s = start;
        let c = dc_contact {
            dt,
            ..contact(1.2e-5, 0.2, 0.05)
        };
        let (st, msg, _) = evaluate(&l, &p, &c, &mut s);
        assert_eq!(st, DC_INVALID_ARGUMENT, "{dt}: {msg}");
        assert!(
            msg.starts_with("dt = ") && msg.contains("allowed range (0, inf)"),
            "{msg}"
        );
        assert_eq!(bits(&s), bits(&start));
    }
}

/// Regression: a negative μ gave DC_OK with the tangential force along the
/// slip (driving it); a negative G* (Mindlin) makes the spring do the same,
/// and a negative E* a spring that pulls (or, under the force criterion, a
/// silent release). Refused on every call, named with dc_pair_check's range.
#[test]
fn negative_pair_constants_that_would_create_energy_are_refused() {
    let good = glass_pair();
    type Case = (&'static str, fn(&mut dc_pair), &'static str, dc_tangential_model);
    let cases: [Case; 4] = [
        (
            "friction",
            |p| p.friction = -0.5,
            "friction = -0.5",
            DC_TANGENTIAL_LINEAR,
        ),
        (
            "friction",
            |p| p.friction = -0.5,
            "friction = -0.5",
            DC_TANGENTIAL_MINDLIN,
        ),
        (
            "shear",
            |p| p.effective_shear *= -1.0,
            "effective_shear = -",
            DC_TANGENTIAL_MINDLIN,
        ),
        (
            "young",
            |p| p.effective_young *= -1.0,
            "effective_young = -",
            DC_TANGENTIAL_NONE,
        ),
    ];
    for (what, set, named, tangential) in cases {
        for normal in [DC_NORMAL_LINEAR, DC_NORMAL_HERTZ, DC_NORMAL_TSUJI] {
            if what == "young" && normal == DC_NORMAL_LINEAR {
                continue; // the linear spring's k is the law's, E* is not read
            }
            for sep in [DC_SEPARATION_OVERLAP, DC_SEPARATION_FORCE] {
                let l = law(normal, sep, tangential);
                let start = if tangential == DC_TANGENTIAL_NONE {
                    dc_contact_state::default()
                } else {
                    loaded(&l, &good)
                };
                let mut p = good;
                set(&mut p);
                let mut s = start;
                let (st, msg, f) = evaluate(&l, &p, &contact(1.2e-5, 0.2, 0.05), &mut s);
                assert_eq!(
                    st, DC_INVALID_ARGUMENT,
                    "{what} normal {normal} sep {sep}: {msg}, force {f:?}"
                );
                assert!(msg.contains(named) && msg.contains("allowed range"), "{msg}");
                assert_eq!(bits(&s), bits(&start));
                assert_eq!(f.force, Vector3::zeros());
            }
        }
    }
}

/// The stored spring force nearly along the new normal (the frame turned by
/// almost 90° since the last step): rotating it into the tangent plane
/// rescales it by a large factor, which multiplied the projection's
/// round-off along n as well. F_t is in the tangent plane to round-off.
#[test]
fn a_far_turned_spring_lands_in_the_tangent_plane() {
    let p = glass_pair();
    let l = law(DC_NORMAL_HERTZ, DC_SEPARATION_OVERLAP, DC_TANGENTIAL_LINEAR);
    let n = Vector3::from(N);
    let t = Vector3::from(T);
    let mut worst: f64 = 0.0;
    for k in 1..=12 {
        let tilt = 10f64.powi(-k);
        let mut s = dc_contact_state {
            tangential_force: (n + t * tilt) * 1e-3,
            ..Default::default()
        };
        let c = dc_contact {
            relative_velocity: Vector3::zeros(),
            ..contact(1e-5, 0.0, 0.0)
        };
        let (st, msg, f) = evaluate(&l, &p, &c, &mut s);
        assert_eq!(st, DC_OK, "{msg}");
        let ft = f.tangential_force;
        if ft.norm() > 0.0 {
            worst = worst.max(ft.dot(&n).abs() / ft.norm());
        }
    }
    // two projections and a rescale: a few ε
    assert!(worst <= 8.0 * f64::EPSILON, "|F_t·n|/|F_t| = {worst:e}");
}

/// Regression: `dc_law_stable_timestep` gave inf for tiny speeds (elastic
/// Hertz: the stiffness vanishes with the overlap; with a dashpot the limit
/// stays at 2 m*/q) and 0 when the stiffness/mass ratio overflows, with
/// DC_OK. Both are errors naming the speed and m*.
#[test]
fn stable_timestep_is_finite_and_positive_or_an_error() {
    let config = dc_law_config {
        normal_model: DC_NORMAL_HERTZ,
        separation: DC_SEPARATION_FORCE,
        damping_kind: DC_DAMPING_NONE,
        tangential_model: DC_TANGENTIAL_NONE,
        damping_value: 0.0,
        normal_stiffness: 0.0,
        reference_speed: 0.0,
        tangential_stiffness: 0.0,
        tangential_damping_ratio: 0.0,
        contact_time: 0.0,
        tangential_restitution: 0.0,
        integration: 0,
        tangential_increment: 0,
    };
    let mut h = null_mut();
    assert_eq!(unsafe { dc_law_new(&config, &mut h, null_mut()) }, DC_OK);
    let l = Handle(h);
    let good = glass_pair();
    let cases = [
        (good, 1e-300),
        (good, 5e-324),
        (
            dc_pair {
                effective_young: 1e300,
                effective_mass: 1e-300,
                ..good
            },
            1.0,
        ),
    ];
    for (p, v) in cases {
        let mut dt = 1234.5;
        let mut err = error();
        let s = unsafe { dc_law_stable_timestep(l.0, &p, v, &mut dt, &mut err) };
        let msg = message(&err);
        if s == DC_OK {
            assert!(dt.is_finite() && dt > 0.0, "{v:e}: dt = {dt:e}");
        } else {
            assert!(msg.contains("max_impact_speed = "), "{msg}");
            assert_eq!(dt, 1234.5);
        }
    }
    let mut dt = 0.0;
    let mut err = error();
    let s = unsafe { dc_law_stable_timestep(l.0, &good, 1e-300, &mut dt, &mut err) };
    assert_eq!(s, DC_NO_SOLUTION, "dt = {dt:e}");
    // as data: the speed is the parameter, with the pair's R* and m*, so a
    // host words it in its own names and units without reading the text
    assert_eq!(
        (err.rule, err.parameter),
        (DC_RULE_NO_STABLE_STEP, DC_PARAMETER_MAX_IMPACT_SPEED)
    );
    assert_eq!((err.max_impact_speed, err.value), (1e-300, 1e-300));
    assert_eq!(
        (err.effective_radius, err.effective_mass),
        (good.effective_radius, good.effective_mass)
    );
    let yade = std::ffi::CString::new("O.dt").unwrap();
    let prefix = std::ffi::CString::new("Ip2.").unwrap();
    let dialect = dc_dialect {
        host: DC_HOST_YADE,
        units: DC_UNITS_NONE,
        quoted: 1,
        reserved: 0,
        prefix: prefix.as_ptr(),
        lines: [std::ptr::null(); 3],
        time_step: yade.as_ptr(),
    };
    let mut out = [0 as std::ffi::c_char; 512];
    let subject = std::ffi::CString::new("spheres of material 0").unwrap();
    let st = unsafe {
        dc_error_render(
            &err,
            &dialect,
            subject.as_ptr(),
            out.as_mut_ptr(),
            out.len(),
            null_mut(),
        )
    };
    assert_eq!(st, DC_OK);
    let text = unsafe { std::ffi::CStr::from_ptr(out.as_ptr()) }
        .to_string_lossy()
        .into_owned();
    assert!(
        text.starts_with("no stable time step for spheres of material 0: at Ip2.maxImpactSpeed = 1e-300 (R* = "),
        "{text}"
    );
    assert!(!text.contains("max_impact_speed") && !text.contains(" m/s"), "{text}");
}

/// Regression: `dc_calibrate` returned an infinite damping for a subnormal e
/// and `dc_law_new` accepted it. A damping from DC_OK is finite; otherwise
/// the error names the restitution.
#[test]
fn calibration_of_a_tiny_restitution_is_finite_or_refused_by_name() {
    for model in [DC_NORMAL_LINEAR, DC_NORMAL_TSUJI] {
        for sep in [DC_SEPARATION_OVERLAP, DC_SEPARATION_FORCE] {
            for e in [5e-324, 1.3e-320, 1e-310, f64::MIN_POSITIVE, 1e-300, 1e-45] {
                let mut d = 1234.5;
                let mut err = error();
                let s = unsafe { dc_calibrate(model, sep, e, &mut d, &mut err) };
                let msg = message(&err);
                if s == DC_OK {
                    assert!(d.is_finite() && d >= 0.0, "model {model} sep {sep} e {e:e}: {d:e}");
                } else {
                    assert!(msg.contains("restitution = "), "{msg}");
                    assert_eq!(d, 1234.5);
                }
                let config = dc_law_config {
                    normal_model: model,
                    separation: sep,
                    damping_kind: DC_DAMPING_RESTITUTION,
                    tangential_model: DC_TANGENTIAL_NONE,
                    damping_value: e,
                    normal_stiffness: 1e3,
                    reference_speed: 1.0,
                    tangential_stiffness: 0.0,
                    tangential_damping_ratio: 0.0,
                    contact_time: 0.0,
                    tangential_restitution: 0.0,
                    integration: 0,
                    tangential_increment: 0,
                };
                let mut h = null_mut();
                let mut err = error();
                let s = unsafe { dc_law_new(&config, &mut h, &mut err) };
                let _guard = Handle(h);
                if s == DC_OK {
                    let mut d = f64::NAN;
                    assert_eq!(unsafe { dc_law_normalised_damping(h, &mut d, null_mut()) }, DC_OK);
                    assert!(d.is_finite(), "dc_law_new accepted e {e:e} with damping {d:e}");
                } else {
                    assert!(message(&err).contains("damping_value = "), "{}", message(&err));
                    assert!(h.is_null());
                }
            }
        }
    }
}

/// Regression: `dc_restitution` gave NaN at DBL_MAX with DC_OK. An e from
/// DC_OK is in [0, 1]; otherwise the error names the damping.
#[test]
fn restitution_is_in_range_or_refused_by_name() {
    for model in [DC_NORMAL_LINEAR, DC_NORMAL_TSUJI] {
        for sep in [DC_SEPARATION_OVERLAP, DC_SEPARATION_FORCE] {
            for d in [1e154, 1.3e154, 1e200, 1e300, f64::MAX] {
                let mut e = 1234.5;
                let mut err = error();
                let s = unsafe { dc_restitution(model, sep, d, &mut e, &mut err) };
                if s == DC_OK {
                    assert!(
                        (0.0..=1.0).contains(&e),
                        "model {model} sep {sep} damping {d:e}: e = {e}"
                    );
                } else {
                    assert!(message(&err).contains("damping = "), "{}", message(&err));
                    assert_eq!(e, 1234.5);
                }
            }
        }
    }
}

/// Regression: e = 1 for a linear (or Tsuji) damping a > 1.3e154 under the
/// force criterion, where e_f = exp(−2a arccosh(a)/sqrt(a² − 1)) ≈ 1/(4a²)
/// (docs/physics.md, "Calibration") is below 1e-308: (a − 1)(a + 1)
/// overflows in `calibration::h`, h becomes 0 and e = exp(0).
#[test]
fn a_huge_damping_gives_a_vanishing_restitution() {
    for model in [DC_NORMAL_LINEAR, DC_NORMAL_TSUJI] {
        for d in [1e154, 1.3e154, 1e155, 1e200, 1e300] {
            let mut e = f64::NAN;
            let s = unsafe { dc_restitution(model, DC_SEPARATION_FORCE, d, &mut e, null_mut()) };
            // e ≈ 1/(4a²) (a = d, or d/√5 for Tsuji): at most 5/(4 d²), written
            // 1.25/d/d because d² overflows
            assert!(
                s != DC_OK || e <= 1.25 / d / d * (1.0 + 1e-6),
                "model {model} damping {d:e}: e = {e}"
            );
        }
    }
}

/// Regression: `dc_restitution` for Hertz + dashpot under the overlap
/// criterion at b = 6844236.8652021261 did not return in 600 s.
#[test]
fn hertz_restitution_returns_in_bounded_time() {
    let t = Instant::now();
    let mut e = f64::NAN;
    let mut err = error();
    let s = unsafe {
        dc_restitution(
            DC_NORMAL_HERTZ,
            DC_SEPARATION_OVERLAP,
            6_844_236.865_202_126,
            &mut e,
            &mut err,
        )
    };
    assert!(t.elapsed() < Duration::from_secs(5), "took {:?}", t.elapsed());
    assert!(
        s != DC_OK || e == 0.0,
        "b* ≈ 1.128 < b: the contact sticks, e = 0; got {e}"
    );
}

fn stiffness(l: &Handle, p: &dc_pair, x: f64) -> (dc_status, String, dc_stiffness) {
    let mut k = dc_stiffness::default();
    let mut err = error();
    let st = unsafe { dc_law_stiffness(l.0, p, x, &mut k, &mut err) };
    (st, message(&err), k)
}

/// `dc_law_stiffness` (what LIGGGHTS's rolling-resistance models read as
/// sidata.kn and kt): the spring's secant F_s/δ equals the normal force of
/// `dc_law_evaluate` at rest (no damping force at δ' = 0) over δ, and the
/// closed forms 4/3 E* sqrt(R* δ) (Hertz springs) or k (linear); k_t is
/// Mindlin's 8 G* sqrt(R* δ), the linear k_t, or 0 without friction. No
/// contact (δ <= 0) has no stiffness; a NaN overlap, a NULL pointer and a
/// negative E* are refused by name.
#[test]
fn the_contact_stiffness_is_the_springs_secant_and_k_t() {
    let p = glass_pair();
    let hertz = |x: f64| 4.0 / 3.0 * p.effective_young * (p.effective_radius * x).sqrt();
    let mindlin = |x: f64| 8.0 * p.effective_shear * (p.effective_radius * x).sqrt();
    for normal in [DC_NORMAL_LINEAR, DC_NORMAL_HERTZ, DC_NORMAL_TSUJI] {
        for (tangential, expect_kt) in [
            (DC_TANGENTIAL_NONE, 0.0),
            (DC_TANGENTIAL_LINEAR, 1e3),
            (DC_TANGENTIAL_MINDLIN, f64::NAN),
        ] {
            let l = law(normal, DC_SEPARATION_FORCE, tangential);
            for x in [1e-7, 3.3e-6, 1e-4] {
                let (st, msg, k) = stiffness(&l, &p, x);
                assert_eq!(st, DC_OK, "{msg}");
                let kn = if normal == DC_NORMAL_LINEAR { 1e3 } else { hertz(x) };
                assert!(
                    (k.normal - kn).abs() <= 4.0 * f64::EPSILON * kn,
                    "{normal} {x}: {k:?} against {kn}"
                );
                let kt = if expect_kt.is_nan() { mindlin(x) } else { expect_kt };
                assert!(
                    (k.tangential - kt).abs() <= 4.0 * f64::EPSILON * kt,
                    "{tangential}: {k:?} against {kt}"
                );
                // at rest the normal force is the spring's: F_n = secant x
                let mut s = dc_contact_state::default();
                let (st, msg, f) = evaluate(&l, &p, &contact(x, 0.0, 0.0), &mut s);
                assert_eq!(st, DC_OK, "{msg}");
                let fs = k.normal * x;
                assert!(
                    (f.normal_force - fs).abs() <= 4.0 * f64::EPSILON * fs,
                    "{f:?} against {fs}"
                );
            }
            for x in [0.0, -1e-5] {
                let (st, msg, k) = stiffness(&l, &p, x);
                assert_eq!((st, k.normal, k.tangential), (DC_OK, 0.0, 0.0), "{msg}");
            }
            let (st, msg, _) = stiffness(&l, &p, f64::NAN);
            assert_eq!(st, DC_INVALID_ARGUMENT);
            assert!(msg.contains("overlap = NaN"), "{msg}");
        }
    }
    let l = law(DC_NORMAL_TSUJI, DC_SEPARATION_FORCE, DC_TANGENTIAL_MINDLIN);
    let bad = dc_pair {
        effective_young: -5e6,
        ..glass_pair()
    };
    let (st, msg, _) = stiffness(&l, &bad, 1e-6);
    assert_eq!(st, DC_NO_SOLUTION);
    assert!(msg.contains("effective_young = -5000000"), "{msg}");
    let mut err = error();
    let st = unsafe { dc_law_stiffness(l.0, &p, 1e-6, null_mut(), &mut err) };
    assert_eq!(st, DC_NULL_POINTER);
    assert!(message(&err).contains("stiffness"), "{}", message(&err));
}
