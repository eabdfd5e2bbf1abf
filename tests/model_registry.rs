//! The model registry as seen from outside: names through the Rust API and
//! the C ABI (every name round-trips, unknown names are errors listing the
//! allowed ones, NULL pointers are named), and the bounded-time guarantees
//! of the reference solver and the calibration (a Hertz + dashpot
//! contact with overdamping that used to run for ever, calibration requests
//! that returned a wrong damping with DC_OK).

mod common;

use common::c_abi::{error, message};

use demcontact::ffi::*;
use demcontact::law::TangentialModel;
use demcontact::{calibration, NormalModel, Separation};
use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

type Count = extern "C" fn() -> u32;
type Name = extern "C" fn(i32) -> *const std::ffi::c_char;
type FromName = unsafe extern "C" fn(*const std::ffi::c_char, *mut i32, *mut dc_error) -> dc_status;

/// Every name of one C enumeration: count, name(i) and from_name agree with
/// the Rust names, out-of-range values give NULL, unknown names and NULL
/// pointers are refused by name.
fn check_enumeration(rust_names: &[&str], parameter: &str, count: Count, name: Name, from_name: FromName) {
    assert_eq!(count() as usize, rust_names.len(), "{parameter}: count");
    for (i, want) in rust_names.iter().enumerate() {
        let p = name(i as i32);
        assert!(!p.is_null(), "{parameter}: name({i}) is NULL");
        let got = unsafe { CStr::from_ptr(p) }.to_str().unwrap();
        assert_eq!(got, *want, "{parameter}: name({i})");
        let c = CString::new(got).unwrap();
        let (mut v, mut err) = (-1, error());
        assert_eq!(
            unsafe { from_name(c.as_ptr(), &mut v, &mut err) },
            DC_OK,
            "{}",
            message(&err)
        );
        assert_eq!(v, i as i32, "{parameter}: from_name({got})");
    }
    for bad in [-1, count() as i32, i32::MAX, i32::MIN] {
        assert!(name(bad).is_null(), "{parameter}: name({bad}) must be NULL");
    }
    let unknown = CString::new("no such name").unwrap();
    let (mut v, mut err) = (7, error());
    let status = unsafe { from_name(unknown.as_ptr(), &mut v, &mut err) };
    let msg = message(&err);
    assert_eq!(status, DC_INVALID_ARGUMENT, "{parameter}: {msg}");
    assert!(
        msg.contains(parameter) && msg.contains(&rust_names.join(", ")),
        "{parameter}: {msg}"
    );
    let mut err = error();
    assert_eq!(unsafe { from_name(null(), &mut v, &mut err) }, DC_NULL_POINTER);
    assert!(message(&err).contains("name"), "{}", message(&err));
    let mut err = error();
    let c = CString::new(rust_names[0]).unwrap();
    assert_eq!(unsafe { from_name(c.as_ptr(), null_mut(), &mut err) }, DC_NULL_POINTER);
    // A NULL error buffer is allowed.
    assert_eq!(
        unsafe { from_name(unknown.as_ptr(), &mut v, null_mut()) },
        DC_INVALID_ARGUMENT
    );
}

#[test]
fn c_abi_names_come_from_the_registries() {
    check_enumeration(
        NormalModel::NAMES,
        "normal_model",
        dc_normal_model_count,
        dc_normal_model_name,
        dc_normal_model_from_name,
    );
    check_enumeration(
        TangentialModel::NAMES,
        "tangential_model",
        dc_tangential_model_count,
        dc_tangential_model_name,
        dc_tangential_model_from_name,
    );
    check_enumeration(
        Separation::NAMES,
        "separation",
        dc_separation_count,
        dc_separation_name,
        dc_separation_from_name,
    );
    // The C constants are the registry's indices.
    assert_eq!(NormalModel::Linear.index() as i32, DC_NORMAL_LINEAR);
    assert_eq!(NormalModel::Hertz.index() as i32, DC_NORMAL_HERTZ);
    assert_eq!(NormalModel::Tsuji.index() as i32, DC_NORMAL_TSUJI);
    assert_eq!(Separation::Overlap.index() as i32, DC_SEPARATION_OVERLAP);
    assert_eq!(Separation::Force.index() as i32, DC_SEPARATION_FORCE);
}

#[test]
fn rust_names_round_trip_and_unknown_names_are_errors() {
    for &m in NormalModel::ALL {
        assert_eq!(m.to_string().parse::<NormalModel>().unwrap(), m);
    }
    for &s in Separation::ALL {
        assert_eq!(s.to_string().parse::<Separation>().unwrap(), s);
    }
    let e = "Tsuji".parse::<NormalModel>().unwrap_err().to_string();
    assert!(e.contains("normal_model") && e.contains("linear, hertz, tsuji"), "{e}");
    let e = "energy".parse::<Separation>().unwrap_err().to_string();
    assert!(e.contains("separation") && e.contains("overlap, force"), "{e}");
    let e = TangentialModel::from_name("coulomb", 1.0).unwrap_err().to_string();
    assert!(
        e.contains("tangential_model") && e.contains("none, linear, mindlin"),
        "{e}"
    );
    // The CLI offers exactly the registry's names.
    let err = common::cli::usage_error(&[
        "calibrate",
        "--model",
        "hetz",
        "--separation",
        "force",
        "--restitution",
        "0.5",
    ]);
    for name in NormalModel::NAMES {
        assert!(err.contains(name), "{err}");
    }
}

fn restitution_c(model: dc_normal_model, sep: dc_separation, damping: f64) -> (dc_status, f64, String) {
    let (mut e, mut err) = (f64::NAN, error());
    let s = unsafe { dc_restitution(model, sep, damping, &mut e, &mut err) };
    (s, e, message(&err))
}

/// Regression: dc_restitution for Hertz + dashpot, overlap criterion, at
/// b = 6844236.8652021261 did not return. That b lies beyond the verified
/// damping range of the model (docs/physics.md, "The overdamped limit"): it
/// is refused at once, naming the damping and the range.
#[test]
#[allow(clippy::excessive_precision)] // the value as the issue reports it
fn overdamped_hertz_dashpot_returns_quickly() {
    let t = Instant::now();
    let (s, _, msg) = restitution_c(DC_NORMAL_HERTZ, DC_SEPARATION_OVERLAP, 6844236.8652021261);
    assert!(t.elapsed() < Duration::from_secs(2), "took {:?}", t.elapsed());
    assert_eq!(s, DC_INVALID_ARGUMENT, "{msg}");
    let max = NormalModel::Hertz.max_damping(Separation::Overlap);
    assert!(
        msg.starts_with("damping = ") && msg.contains(&format!("allowed range [0, {max:e}]")),
        "{msg}"
    );
}

/// A log sweep of b over [1e2, 1e9]: every call ends quickly; within the
/// verified range with e = 0 (all these b are above b* ≈ 1.128, the overlap
/// criterion sticks) or, under the force criterion, a finite e in [0, 1]
/// that does not increase with b; beyond it refused naming the damping.
#[test]
fn log_sweep_of_hertz_damping_is_bounded() {
    let n = 140;
    let mut worst = Duration::ZERO;
    for sep in [DC_SEPARATION_OVERLAP, DC_SEPARATION_FORCE] {
        let max = NormalModel::Hertz.max_damping(Separation::from_index(sep as usize).unwrap());
        let mut last = 1.0f64;
        for i in 0..=n {
            let b = 1e2 * 1e7f64.powf(i as f64 / n as f64) * (1.0 + 1e-3 * (i % 7) as f64);
            let t = Instant::now();
            let (s, e, msg) = restitution_c(DC_NORMAL_HERTZ, sep, b);
            let dt = t.elapsed();
            worst = worst.max(dt);
            assert!(dt < Duration::from_secs(1), "b = {b}: {dt:?}");
            if b > max {
                assert!(
                    s == DC_INVALID_ARGUMENT && msg.starts_with("damping = "),
                    "b = {b}: {s} {msg}"
                );
                continue;
            }
            assert_eq!(s, DC_OK, "b = {b}: {msg}");
            if sep == DC_SEPARATION_OVERLAP {
                assert_eq!(e, 0.0, "b = {b}");
            } else {
                assert!((0.0..=1.0).contains(&e), "b = {b}: e = {e}");
                assert!(e <= last * (1.0 + 1e-9), "b = {b}: e = {e} after {last}");
                last = e;
            }
        }
    }
    eprintln!("slowest call of the sweep: {worst:?}");
}

#[test]
fn cli_collide_with_overdamped_hertz_ends() {
    let t = Instant::now();
    let err = common::cli::usage_error(&[
        "collide",
        "--model",
        "hertz",
        "--separation",
        "overlap",
        "--damping",
        "6844236.8652021261",
    ]);
    assert!(t.elapsed() < Duration::from_secs(10), "took {:?}", t.elapsed());
    assert!(
        err.contains("damping") && err.contains("allowed range [0, 1e5]"),
        "{err}"
    );
}

/// Calibration meets its stated accuracy or refuses, naming `restitution`
/// and the range it reaches: tiny and subnormal e for every model and
/// criterion, through the Rust API and dc_calibrate.
#[test]
fn calibration_meets_its_accuracy_or_refuses() {
    for &model in NormalModel::ALL {
        for &sep in Separation::ALL {
            for e in [0.3, 1e-3, 1e-12, 1.3e-45, 1e-300, 1e-320, f64::MIN_POSITIVE / 4.0] {
                let t = Instant::now();
                match calibration::calibrate(model, sep, e) {
                    Ok(d) => {
                        assert!(d.is_finite() && d >= 0.0, "{model} {sep} e = {e:e}: d = {d}");
                        let back = calibration::restitution(model, sep, d).unwrap();
                        assert!(
                            (back - e).abs() <= calibration::CALIBRATION_TOLERANCE * e,
                            "{model} {sep} e = {e:e}: d = {d} gives {back:e}"
                        );
                    }
                    Err(err) => {
                        let m = err.to_string();
                        assert!(
                            m.contains("restitution") && m.contains("allowed range"),
                            "{model} {sep}: {m}"
                        );
                    }
                }
                assert!(
                    t.elapsed() < Duration::from_secs(5),
                    "{model} {sep} e = {e:e}: {:?}",
                    t.elapsed()
                );
                let (mut d, mut err) = (f64::NAN, error());
                let s = unsafe { dc_calibrate(model.index() as i32, sep.index() as i32, e, &mut d, &mut err) };
                assert!(
                    s == DC_OK && d.is_finite() || s == DC_NO_SOLUTION || s == DC_INVALID_ARGUMENT,
                    "{model} {sep} e = {e:e}: {s}"
                );
                if s != DC_OK {
                    assert!(message(&err).contains("restitution"), "{}", message(&err));
                }
            }
        }
    }
}

/// The header's enumeration constants are the registries' names and
/// indices (`DC_NORMAL_<NAME> <index>`, ...): the registry is the source,
/// the header is checked against it.
#[test]
fn header_constants_are_the_registry() {
    let header = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../include/demcontact.h")).unwrap();
    let defined = |prefix: &str| -> Vec<(String, usize)> {
        let mut v: Vec<(String, usize)> = header
            .lines()
            .filter_map(|l| l.strip_prefix("#define "))
            .filter_map(|l| l.strip_prefix(prefix))
            .filter_map(|l| {
                let mut it = l.split_whitespace();
                let name = it.next()?.to_lowercase();
                let value = it.next()?.parse().ok()?;
                Some((name, value))
            })
            .collect();
        v.sort_by_key(|(_, i)| *i);
        v
    };
    let want = |names: &[&str]| -> Vec<(String, usize)> {
        names.iter().enumerate().map(|(i, n)| (n.to_string(), i)).collect()
    };
    assert_eq!(defined("DC_NORMAL_"), want(NormalModel::NAMES));
    assert_eq!(defined("DC_SEPARATION_"), want(Separation::NAMES));
    assert_eq!(defined("DC_TANGENTIAL_"), want(TangentialModel::NAMES));
}
