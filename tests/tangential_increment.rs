//! The tangential spring's loading increment as a parameter of the table
//! (`tangential_increment`: end_point or drift_mean; docs/physics.md,
//! "Tangential spring", "Order in dt"): a value set that names it builds
//! the law the Rust configuration builds, step for step; every tangential
//! spring reads it, a frictionless law does not.

use demcontact::ffi::*;
use demcontact::parameter::{id, Rule, Values};
use demcontact::{
    Contact, ContactState, DampingSpec, Error, Law, LawConfig, NormalModel, Pair, Separation, TangentialIncrement,
    TangentialModel,
};
use nalgebra::Vector3;

fn pair() -> Pair {
    Pair {
        effective_mass: 2.6e-4,
        effective_radius: 2.5e-3,
        effective_young: 4.0e11,
        effective_shear: 1.6e11,
        friction: 0.092,
    }
}

/// The forces of a loading oblique contact (overlap growing from first
/// touch, a slip velocity the spring sticks under: 4 (G*/E*) v_t/v_n =
/// 0.041 < mu), step by step.
fn history(law: &Law) -> Vec<[f64; 4]> {
    let (dt, vn, vt) = (2e-8, 3.9, 0.1);
    let mut state = ContactState::default();
    (1..200)
        .map(|k| {
            let contact = Contact {
                overlap: vn * dt * (k as f64 - 0.5),
                normal: Vector3::z(),
                relative_velocity: Vector3::new(vt, 0.0, -vn),
                dt,
            };
            let f = law.evaluate(&pair(), &contact, &mut state).unwrap();
            [
                f.normal_force,
                f.tangential_force.x,
                f.tangential_force.y,
                state.tangential_force.x,
            ]
        })
        .collect()
}

fn values(increment: Option<&str>) -> Values {
    let mut v = Values::new();
    demcontact::parameter::set_text(&mut v, id::NORMAL_MODEL, "hertz").unwrap();
    demcontact::parameter::set_text(&mut v, id::TANGENTIAL_MODEL, "mindlin").unwrap();
    v.set(id::RESTITUTION, 1.0).set(id::FRICTION, 0.092);
    if let Some(name) = increment {
        demcontact::parameter::set_text(&mut v, id::TANGENTIAL_INCREMENT, name).unwrap();
    }
    v
}

fn configured(increment: TangentialIncrement) -> Law {
    let config = LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
        .with_tangential(TangentialModel::Mindlin, 0.0)
        .with_tangential_increment(increment);
    Law::new(&config).unwrap()
}

#[test]
fn the_row_chooses_the_increment_step_for_step() {
    let drift = history(&Law::from_values(&values(Some("drift_mean"))).unwrap());
    let end = history(&Law::from_values(&values(Some("end_point"))).unwrap());
    let default = history(&Law::from_values(&values(None)).unwrap());
    assert_eq!(drift, history(&configured(TangentialIncrement::DriftMean)));
    assert_eq!(end, history(&configured(TangentialIncrement::EndPoint)));
    assert_eq!(
        default, end,
        "end_point is the default (the hosts' own laws' increment)"
    );
    // the two differ while the contact sticks during loading: the end-point
    // stiffness over-stiffens each increment by about k_t' delta' dt / 2
    let (d, e) = (drift[50][3], end[50][3]);
    assert!(d != e && d.signum() == e.signum(), "{d:e} vs {e:e}");
    // a configuration's values carry the choice back
    let v = configured(TangentialIncrement::DriftMean).config().values();
    assert_eq!(v.get(id::TANGENTIAL_INCREMENT), Some(1.0));
}

#[test]
fn every_tangential_spring_reads_it_and_a_frictionless_law_does_not() {
    let values = |tangential: &str| {
        let mut v = Values::new();
        demcontact::parameter::set_text(&mut v, id::NORMAL_MODEL, "linear").unwrap();
        demcontact::parameter::set_text(&mut v, id::TANGENTIAL_MODEL, tangential).unwrap();
        demcontact::parameter::set_text(&mut v, id::TANGENTIAL_INCREMENT, "drift_mean").unwrap();
        v.set(id::RESTITUTION, 0.5).set(id::NORMAL_STIFFNESS, 1e5);
        if tangential == "linear" {
            v.set(id::TANGENTIAL_STIFFNESS, 1e5).set(id::FRICTION, 0.3);
        }
        v
    };
    // the constant k_t's second-order form: the touch step's part of the
    // drift and the dashpot at the step's time
    let law = Law::from_values(&values("linear")).unwrap();
    assert_eq!(law.config().tangential_increment, TangentialIncrement::DriftMean);
    match Law::from_values(&values("none")) {
        Err(Error::Rule { error, message }) => {
            assert_eq!(
                (error.parameter, error.rule),
                (id::TANGENTIAL_INCREMENT, Rule::NotUsed),
                "{message}"
            );
            assert!(message.contains("tangential_increment"), "{message}");
        }
        other => panic!("a frictionless law took a tangential_increment: {other:?}"),
    }
    let mut w = Values::new();
    assert!(demcontact::parameter::set_text(&mut w, id::TANGENTIAL_INCREMENT, "midpoint").is_err());
}

#[test]
fn hosts_reach_it_through_the_c_abi_by_name() {
    let mut err = dc_error::EMPTY;
    let mut p = -1;
    for (host, name) in [
        (DC_HOST_LAMMPS, "tangential_increment"),
        (DC_HOST_YADE, "tangentialIncrement"),
    ] {
        let c = std::ffi::CString::new(name).unwrap();
        assert_eq!(
            unsafe { dc_parameter_from_name(host, c.as_ptr(), &mut p, &mut err) },
            DC_OK
        );
        assert_eq!(p, DC_PARAMETER_TANGENTIAL_INCREMENT);
    }
    let mut v = values(None);
    let text = std::ffi::CString::new("drift_mean").unwrap();
    assert_eq!(unsafe { dc_values_set_text(&mut v, p, text.as_ptr(), &mut err) }, DC_OK);
    let mut law = std::ptr::null_mut();
    assert_eq!(unsafe { dc_law_from_values(&v, &mut law, &mut err) }, DC_OK);
    for k in 0..2u32 {
        let name = unsafe { std::ffi::CStr::from_ptr(dc_parameter_choice_name(p, k)) };
        assert_eq!(name.to_str().unwrap(), TangentialIncrement::NAMES[k as usize]);
    }
    unsafe { dc_law_free(law) };
}
