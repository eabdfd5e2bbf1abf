//! A pair's own E* and G* (`effective_modulus`, `effective_shear_modulus`,
//! docs/physics.md "A pair's own E* and G*"): given, they replace the mix of
//! the bodies' E and ν in the laws that read them, the bodies' E and ν are
//! then not required, and a law that reads neither refuses them.
//!
//! The bodies are LAMMPS's examples/granular/in.pour.flatwall types as
//! docs/lammps.md converts them: type 1 E = 1000, ν = 0.3 (E* of two type-1
//! bodies 549.45), type 2 E = 200, ν = 0.3 (the mix of the two 183.2).

use demcontact::ffi::*;
use demcontact::parameter::words::Dialect;
use demcontact::parameter::{id, set_name, Host, Rule, Values};
use demcontact::{Contact, ContactState, Error, Law, Pair};
use nalgebra::Vector3;
use std::ffi::CStr;
use std::ptr::null_mut;

/// E* = E/(2(1 − ν²)) of two type-1 bodies (docs/physics.md, "Convention").
const E_STAR: f64 = 1000.0 / (2.0 * (1.0 - 0.3 * 0.3));
/// G* = G/(2(2 − ν)), G = E/(2(1 + ν)) of two type-1 bodies.
const G_STAR: f64 = 1000.0 / (2.0 * 1.3) / (2.0 * (2.0 - 0.3));

fn body(young: f64, poisson: f64) -> Values {
    let mut v = Values::new();
    v.set(id::YOUNG, young).set(id::POISSON, poisson);
    v
}

/// An elastic law of `normal` (and `tangential` with friction 0.5 where
/// named), with these pair values.
fn law_values(normal: &str, tangential: Option<&str>, own: &[(demcontact::parameter::Parameter, f64)]) -> Values {
    let mut v = Values::new();
    set_name(&mut v, id::NORMAL_MODEL, normal).unwrap();
    v.set(id::RESTITUTION, 1.0);
    if normal == "linear" {
        v.set(id::NORMAL_STIFFNESS, 1e5);
    }
    if let Some(t) = tangential {
        set_name(&mut v, id::TANGENTIAL_MODEL, t).unwrap();
        v.set(id::FRICTION, 0.5);
        if t == "linear" {
            v.set(id::TANGENTIAL_STIFFNESS, 3e4);
        }
    }
    for (p, x) in own {
        v.set(*p, *x);
    }
    v
}

fn rule_of(e: &Error) -> demcontact::parameter::RuleError {
    match e {
        Error::Rule { error, .. } => *error,
        other => panic!("not a rule error: {other}"),
    }
}

fn message(e: &dc_error) -> String {
    unsafe { CStr::from_ptr(e.message.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

#[test]
fn the_given_moduli_replace_the_mix_exactly() {
    let (i, j) = (body(1000.0, 0.3), body(200.0, 0.3));
    // control: without them the pair is the mix, far from the given values
    let mixed = Law::from_values(&law_values("hertz", Some("mindlin"), &[]))
        .unwrap()
        .pair([&i, &j])
        .unwrap();
    let mix = 1.0 / (0.91 / 1000.0 + 0.91 / 200.0);
    assert!(
        (mixed.effective_young - mix).abs() < 1e-12 * mix,
        "{}",
        mixed.effective_young
    );
    assert!(mixed.effective_young < 0.5 * E_STAR);
    let law = Law::from_values(&law_values(
        "hertz",
        Some("mindlin"),
        &[(id::EFFECTIVE_MODULUS, E_STAR), (id::EFFECTIVE_SHEAR_MODULUS, G_STAR)],
    ))
    .unwrap();
    let p = law.pair([&i, &j]).unwrap();
    assert_eq!(
        (p.effective_young, p.effective_shear, p.friction),
        (E_STAR, G_STAR, 0.5)
    );
    // one given, the other mixed: the mix is the one without the override
    let law = Law::from_values(&law_values(
        "hertz",
        Some("mindlin"),
        &[(id::EFFECTIVE_MODULUS, E_STAR)],
    ))
    .unwrap();
    let p = law.pair([&i, &j]).unwrap();
    assert_eq!((p.effective_young, p.effective_shear), (E_STAR, mixed.effective_shear));
    // every Hertz-based normal model reads it
    for normal in ["tsuji", "viscoelastic"] {
        let law = Law::from_values(&law_values(normal, None, &[(id::EFFECTIVE_MODULUS, E_STAR)])).unwrap();
        assert_eq!(law.pair([&i, &j]).unwrap().effective_young, E_STAR, "{normal}");
    }
    // Mindlin on a linear spring reads G*
    let law = Law::from_values(&law_values(
        "linear",
        Some("mindlin"),
        &[(id::EFFECTIVE_SHEAR_MODULUS, G_STAR)],
    ))
    .unwrap();
    assert_eq!(law.pair([&i, &j]).unwrap().effective_shear, G_STAR);
}

/// The C ABI path a host takes: dc_values_set, dc_law_from_values,
/// dc_pair_from_values, dc_law_evaluate and dc_law_stiffness.
#[test]
fn the_c_abi_gives_and_uses_the_given_moduli() {
    let mut v = dc_values {
        value: [0.0; DC_VALUES_CAPACITY],
        given: 0,
    };
    let mut err = dc_error::EMPTY;
    unsafe {
        for (p, x) in [
            (DC_PARAMETER_NORMAL_MODEL, DC_NORMAL_HERTZ as f64),
            (DC_PARAMETER_TANGENTIAL_MODEL, 2.0),
            (DC_PARAMETER_RESTITUTION, 1.0),
            (DC_PARAMETER_FRICTION, 0.5),
            (DC_PARAMETER_EFFECTIVE_MODULUS, E_STAR),
            (DC_PARAMETER_EFFECTIVE_SHEAR_MODULUS, G_STAR),
        ] {
            assert_eq!(dc_values_set(&mut v, p, x, &mut err), DC_OK, "{}", message(&err));
        }
        let mut law = null_mut();
        assert_eq!(dc_law_from_values(&v, &mut law, &mut err), DC_OK, "{}", message(&err));
        // the law says it does not need the bodies' E and ν
        for p in [DC_PARAMETER_YOUNG, DC_PARAMETER_POISSON] {
            let mut need = -1;
            assert_eq!(dc_law_needs(&v, p, &mut need, &mut err), DC_OK);
            assert_eq!(need, DC_NEED_UNUSED, "parameter {p}");
        }
        let mut need = -1;
        assert_eq!(
            dc_law_needs(&v, DC_PARAMETER_EFFECTIVE_MODULUS, &mut need, &mut err),
            DC_OK
        );
        assert_eq!(need, DC_NEED_OPTIONAL);
        // bodies without E and ν
        let none = Values::new();
        let mut pair: dc_pair = Pair {
            effective_mass: 0.0,
            effective_radius: 0.0,
            effective_young: 0.0,
            effective_shear: 0.0,
            friction: 0.0,
        };
        assert_eq!(
            dc_pair_from_values(law, &none, &none, &mut pair, &mut err),
            DC_OK,
            "{}",
            message(&err)
        );
        assert_eq!((pair.effective_young, pair.effective_shear), (E_STAR, G_STAR));
        // two unit spheres of mass 1: R* = 0.5, m* = 0.5
        pair.set_bodies(1.0, 1.0, 1.0, 1.0);
        let delta = 1e-3;
        // at rest (no overlap rate, no slip): the elastic Hertz force
        // (docs/physics.md, "Normal models"), to rounding (a few ulps of
        // the two products and square roots)
        let contact = Contact {
            overlap: delta,
            normal: Vector3::new(0.0, 0.0, 1.0),
            relative_velocity: Vector3::zeros(),
            dt: 1e-5,
        };
        let mut state = ContactState::default();
        let mut force = demcontact::ContactForce::default();
        assert_eq!(
            dc_law_evaluate(law, &pair, &contact, &mut state, &mut force, &mut err),
            DC_OK,
            "{}",
            message(&err)
        );
        let hertz = 4.0 / 3.0 * E_STAR * 0.5f64.sqrt() * delta.powf(1.5);
        assert!(
            (force.normal_force - hertz).abs() <= 4.0 * f64::EPSILON * hertz,
            "{} vs {hertz}",
            force.normal_force
        );
        // Mindlin's k_t = 8 G* sqrt(R* δ) (docs/physics.md, "Tangential spring")
        let mut k = dc_stiffness::default();
        assert_eq!(dc_law_stiffness(law, &pair, delta, &mut k, &mut err), DC_OK);
        let kt = 8.0 * G_STAR * (0.5 * delta).sqrt();
        assert!(
            (k.tangential - kt).abs() <= 4.0 * f64::EPSILON * kt,
            "{} vs {kt}",
            k.tangential
        );
        dc_law_free(law);
    }
}

#[test]
fn the_hertz_force_is_the_closed_form_of_the_given_modulus() {
    let (i, j) = (body(1000.0, 0.3), body(200.0, 0.3));
    let law = Law::from_values(&law_values("hertz", None, &[(id::EFFECTIVE_MODULUS, E_STAR)])).unwrap();
    let mut pair = law.pair([&i, &j]).unwrap();
    // R* = 0.3 · 0.7 / 1.0 = 0.21
    pair.set_bodies(0.3, 2.0, 0.7, 5.0);
    for delta in [1e-6, 1e-4, 1e-2] {
        let contact = Contact {
            overlap: delta,
            normal: Vector3::new(1.0, 0.0, 0.0),
            relative_velocity: Vector3::zeros(),
            dt: 1e-5,
        };
        let f = law
            .evaluate(&pair, &contact, &mut ContactState::default())
            .unwrap()
            .normal_force;
        let hertz = 4.0 / 3.0 * E_STAR * pair.effective_radius.sqrt() * delta.powf(1.5);
        assert!(
            (f - hertz).abs() <= 4.0 * f64::EPSILON * hertz,
            "delta {delta}: {f} vs {hertz}"
        );
    }
}

#[test]
fn the_bodies_need_no_e_or_nu_the_given_moduli_cover() {
    let none = Values::new();
    let both = &[(id::EFFECTIVE_MODULUS, E_STAR), (id::EFFECTIVE_SHEAR_MODULUS, G_STAR)];
    for (normal, tangential, own) in [
        ("hertz", None, &both[..1]),
        ("tsuji", None, &both[..1]),
        ("hertz", Some("mindlin"), &both[..]),
        ("linear", Some("mindlin"), &both[1..]),
    ] {
        let law = Law::from_values(&law_values(normal, tangential, own)).unwrap();
        let p = law.pair([&none, &none]);
        assert!(p.is_ok(), "{normal} {tangential:?}: {:?}", p.err());
    }
    // E* alone leaves G* to mix: Mindlin still needs the bodies' E, and the
    // message names the one replacement that would do
    let law = Law::from_values(&law_values("hertz", Some("mindlin"), &both[..1])).unwrap();
    let (k, e) = law.pair([&body(1000.0, 0.3), &none]).unwrap_err();
    assert_eq!(k, 1);
    let r = rule_of(&e);
    assert_eq!(
        (r.parameter, r.rule, r.other),
        (id::YOUNG, Rule::Missing, Some(id::EFFECTIVE_SHEAR_MODULUS))
    );
    let m = Dialect::of_host(Host::Lammps).rule(&r);
    assert!(m.contains("needs youngs_modulus (or effective_shear_modulus)"), "{m}");
    // and without either, the bodies' E is required as before
    let law = Law::from_values(&law_values("hertz", None, &[])).unwrap();
    let r = rule_of(&law.pair([&none, &none]).unwrap_err().1);
    assert_eq!(
        (r.parameter, r.rule, r.other),
        (id::YOUNG, Rule::Missing, Some(id::EFFECTIVE_MODULUS))
    );
}

#[test]
fn a_law_that_does_not_read_them_refuses_them() {
    for (normal, tangential, p, name) in [
        ("linear", None, id::EFFECTIVE_MODULUS, "effective_modulus"),
        ("linear", Some("linear"), id::EFFECTIVE_MODULUS, "effective_modulus"),
        ("hertz", None, id::EFFECTIVE_SHEAR_MODULUS, "effective_shear_modulus"),
        (
            "hertz",
            Some("linear"),
            id::EFFECTIVE_SHEAR_MODULUS,
            "effective_shear_modulus",
        ),
    ] {
        let e = Law::from_values(&law_values(normal, tangential, &[(p, 500.0)])).unwrap_err();
        let r = rule_of(&e);
        assert_eq!((r.parameter, r.rule, r.value), (p, Rule::NotUsed, 500.0), "{normal}");
        let m = e.to_string();
        assert!(
            m.starts_with(&format!("{name} = 500 is not used by normal_model {normal}")),
            "{m}"
        );
    }
    // the C ABI's error and the hosts' names
    let v = law_values("linear", None, &[(id::EFFECTIVE_MODULUS, 500.0)]);
    let mut err = dc_error::EMPTY;
    let mut law = null_mut();
    assert_eq!(
        unsafe { dc_law_from_values(&v, &mut law, &mut err) },
        DC_INVALID_ARGUMENT
    );
    assert!(law.is_null());
    assert_eq!(
        (err.rule, err.parameter),
        (DC_RULE_NOT_USED, DC_PARAMETER_EFFECTIVE_MODULUS)
    );
    let m = message(&err);
    assert_eq!(
        m,
        "effective_modulus = 500 is not used by normal_model linear (it applies to normal_model hertz, \
         normal_model tsuji, normal_model viscoelastic)"
    );
    let r = rule_of(&Law::from_values(&v).unwrap_err());
    let m = Dialect::of_host(Host::Lammps).rule(&r);
    assert!(
        m.starts_with("effective_modulus = 500 is not used by law linear"),
        "{m}"
    );
    let m = Dialect::of_host(Host::Liggghts).rule(&r);
    assert!(m.starts_with("effectiveModulus = 500 is not used by law linear"), "{m}");
    let m = Dialect::of_host(Host::Yade).rule(&r);
    assert!(
        m.starts_with("effectiveModulus = 500 is not used by law='linear'"),
        "{m}"
    );
}

#[test]
fn values_outside_zero_to_infinity_are_refused() {
    for p in [id::EFFECTIVE_MODULUS, id::EFFECTIVE_SHEAR_MODULUS] {
        for x in [0.0, -549.0, f64::NAN, f64::INFINITY] {
            let e = Law::from_values(&law_values("hertz", Some("mindlin"), &[(p, x)])).unwrap_err();
            let r = rule_of(&e);
            assert_eq!((r.parameter, r.rule), (p, Rule::Range), "{} = {x}", p.name());
            let m = e.to_string();
            assert!(
                m.starts_with(&format!("{} = ", p.name())) && m.ends_with("is invalid: allowed range (0, inf) Pa"),
                "{m}"
            );
            // and where a host sets it
            let mut v = dc_values {
                value: [0.0; DC_VALUES_CAPACITY],
                given: 0,
            };
            let mut err = dc_error::EMPTY;
            let s = unsafe { dc_values_set(&mut v, p.index() as dc_parameter, x, &mut err) };
            assert_eq!(
                (s, err.rule, err.parameter),
                (DC_INVALID_ARGUMENT, DC_RULE_RANGE, p.index() as i32)
            );
            assert_eq!(v.given, 0);
        }
    }
    // the smallest and a huge positive value are fine
    for x in [f64::MIN_POSITIVE, 1e300] {
        let law = Law::from_values(&law_values("hertz", None, &[(id::EFFECTIVE_MODULUS, x)])).unwrap();
        assert_eq!(law.pair([&Values::new(), &Values::new()]).unwrap().effective_young, x);
    }
}
