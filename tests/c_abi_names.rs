//! The names and model properties hosts take from the core
//! (`dc_*_count/_name/_from_name`, `dc_law_info`; include/demcontact.h):
//! every value has a name that maps back to it, unknown names and NULLs are
//! refused with a message, and the stress–strain exponent of each model is
//! that of its force law.

mod common;

use common::c_abi::{error, message};
use demcontact::ffi::*;
use demcontact::{DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use std::ffi::{CStr, CString};

type Name = extern "C" fn(i32) -> *const std::ffi::c_char;
type FromName = unsafe extern "C" fn(*const std::ffi::c_char, *mut i32, *mut dc_error) -> dc_status;

fn check_enumeration(what: &str, count: u32, name: Name, from_name: FromName, expected: &[&str]) {
    let names: Vec<String> = (0..count as i32)
        .map(|k| {
            let p = name(k);
            assert!(!p.is_null(), "{what} {k} has no name");
            unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
        })
        .collect();
    assert_eq!(names, expected, "{what}");
    assert!(
        name(count as i32).is_null() && name(-1).is_null(),
        "{what}: a name out of range"
    );
    for (k, n) in names.iter().enumerate() {
        let c = CString::new(n.as_str()).unwrap();
        let mut v = -7;
        let mut err = error();
        assert_eq!(unsafe { from_name(c.as_ptr(), &mut v, &mut err) }, DC_OK);
        assert_eq!(v, k as i32, "{what} {n}");
    }
    // unknown, differently cased, and NULL
    for bad in ["bogus", &names[0].to_uppercase(), ""] {
        let c = CString::new(bad).unwrap();
        let mut v = -7;
        let mut err = error();
        assert_eq!(unsafe { from_name(c.as_ptr(), &mut v, &mut err) }, DC_INVALID_ARGUMENT);
        assert_eq!(v, -7, "{what}: value written on error");
        let m = message(&err);
        // the core's wording for every invalid parameter: `name = "value" is invalid: allowed ...`
        assert!(
            m.contains(&format!("\"{bad}\" is invalid")) && m.contains("allowed"),
            "{m}"
        );
        let allowed = &m[m.find("allowed").unwrap()..];
        for n in &names {
            assert!(
                allowed.split([' ', ',']).any(|w| w == n),
                "{what}: {m} does not list {n}"
            );
        }
    }
    let mut v = 0;
    let mut err = error();
    assert_eq!(
        unsafe { from_name(std::ptr::null(), &mut v, &mut err) },
        DC_NULL_POINTER
    );
    assert!(message(&err).contains("name"), "{}", message(&err));
    let c = CString::new(names[0].as_str()).unwrap();
    assert_eq!(
        unsafe { from_name(c.as_ptr(), std::ptr::null_mut(), &mut err) },
        DC_NULL_POINTER
    );
    // err may be NULL
    assert_eq!(unsafe { from_name(c.as_ptr(), &mut v, std::ptr::null_mut()) }, DC_OK);
}

#[test]
fn every_enumeration_value_has_a_name_that_maps_back() {
    check_enumeration(
        "normal model",
        dc_normal_model_count(),
        dc_normal_model_name,
        dc_normal_model_from_name,
        &["linear", "hertz", "tsuji", "viscoelastic"],
    );
    check_enumeration(
        "tangential model",
        dc_tangential_model_count(),
        dc_tangential_model_name,
        dc_tangential_model_from_name,
        &["none", "linear", "mindlin"],
    );
    check_enumeration(
        "separation",
        dc_separation_count(),
        dc_separation_name,
        dc_separation_from_name,
        &["overlap", "force"],
    );
}

/// p of F_s = k δ^p from dc_law_info against the elastic normal force of the
/// law itself: F(2δ)/F(δ) = 2^p. Linear 1 and Hertz 3/2 (Hertz 1882) are
/// exact powers, so the ratio is exact in floating point up to the rounding
/// of δ^{3/2} (a few ulp).
#[test]
fn law_info_gives_the_exponent_of_each_models_force_law() {
    let pair = Pair {
        effective_mass: 1e-3,
        effective_radius: 2.5e-3,
        effective_young: 3e6,
        effective_shear: 1e6,
        friction: 0.0,
    };
    for (model, code, p) in [
        (NormalModel::Linear, DC_NORMAL_LINEAR, 1.0),
        (NormalModel::Hertz, DC_NORMAL_HERTZ, 1.5),
        (NormalModel::Tsuji, DC_NORMAL_TSUJI, 1.5),
    ] {
        let mut info = dc_model_info {
            stress_strain_exponent: f64::NAN,
            uses_normal_stiffness: 7,
            uses_reference_speed: 7,
        };
        let mut err = error();
        assert_eq!(unsafe { dc_law_info(code, &mut info, &mut err) }, DC_OK);
        assert_eq!(info.stress_strain_exponent, p, "{model:?}");
        assert_eq!(info.uses_normal_stiffness, u32::from(model == NormalModel::Linear));
        assert_eq!(info.uses_reference_speed, u32::from(model == NormalModel::Hertz));
        let law = Law::new(
            &LawConfig::new(model, Separation::Overlap, DampingSpec::None)
                .with_stiffness(if model == NormalModel::Linear { 2e4 } else { 0.0 }),
        )
        .unwrap();
        let (x, x2) = (1e-4, 2e-4);
        let ratio = law.normal_force(&pair, x2, 0.0) / law.normal_force(&pair, x, 0.0);
        assert!((ratio / 2f64.powf(p) - 1.0).abs() < 1e-14, "{model:?}: {ratio}");
    }
    let mut info = dc_model_info {
        stress_strain_exponent: 0.0,
        uses_normal_stiffness: 0,
        uses_reference_speed: 0,
    };
    let mut err = error();
    assert_eq!(unsafe { dc_law_info(17, &mut info, &mut err) }, DC_INVALID_ARGUMENT);
    assert!(message(&err).contains("normal_model = 17"), "{}", message(&err));
    assert_eq!(
        unsafe { dc_law_info(0, std::ptr::null_mut(), &mut err) },
        DC_NULL_POINTER
    );
}

/// `dc_law_config_default` is `LawConfig::default` (one definition, in
/// src/law.rs), and the C config converts to and from the Rust one without
/// loss for each kind of damping and tangential model.
#[test]
fn the_c_default_config_is_the_rust_default() {
    let mut c = dc_law_config::from(&LawConfig::new(
        NormalModel::Linear,
        Separation::Overlap,
        DampingSpec::Coefficient(3.0),
    ));
    unsafe { dc_law_config_default(&mut c) };
    assert_eq!(c.to_config().unwrap(), LawConfig::default());
    assert_eq!(c, dc_law_config::from(&LawConfig::default()));
    use demcontact::law::TangentialModel;
    for damping in [
        DampingSpec::None,
        DampingSpec::Normalised(0.25),
        DampingSpec::Restitution(0.5),
        DampingSpec::Coefficient(3.0),
    ] {
        for tangential in [
            TangentialModel::None,
            TangentialModel::Linear { stiffness: 7.0 },
            TangentialModel::Mindlin,
        ] {
            for &normal in NormalModel::ALL {
                let mut rust = LawConfig::new(normal, Separation::Overlap, damping);
                rust.tangential = tangential;
                rust.normal_stiffness = 2.0;
                rust.reference_speed = 0.5;
                rust.tangential_damping_ratio = 0.125;
                assert_eq!(dc_law_config::from(&rust).to_config().unwrap(), rust);
            }
        }
    }
}

/// `dc_values_of_config` gives back the values of a law's configuration
/// (`dc_law_get_config`): the law made from them has the same
/// configuration, for each normal model, a linear tangential spring, a
/// contact time and an elastic law (whose configuration has no damping).
#[test]
fn the_values_of_a_laws_config_make_the_same_law() {
    let cases: &[&[(dc_parameter, f64)]] = &[
        &[
            (DC_PARAMETER_NORMAL_MODEL, 0.0),
            (DC_PARAMETER_NORMAL_STIFFNESS, 1e4),
            (DC_PARAMETER_RESTITUTION, 0.7),
        ],
        &[
            (DC_PARAMETER_NORMAL_MODEL, 1.0),
            (DC_PARAMETER_RESTITUTION, 0.5),
            (DC_PARAMETER_REFERENCE_SPEED, 2.0),
        ],
        &[
            (DC_PARAMETER_NORMAL_MODEL, 2.0),
            (DC_PARAMETER_RESTITUTION, 1.0),
            (DC_PARAMETER_FRICTION, 0.4),
        ],
        &[
            (DC_PARAMETER_NORMAL_MODEL, 2.0),
            (DC_PARAMETER_RESTITUTION, 0.8),
            (DC_PARAMETER_TANGENTIAL_MODEL, 1.0),
            (DC_PARAMETER_TANGENTIAL_STIFFNESS, 5e3),
            (DC_PARAMETER_TANGENTIAL_DAMPING_RATIO, 0.2),
        ],
        &[
            (DC_PARAMETER_NORMAL_MODEL, 0.0),
            (DC_PARAMETER_CONTACT_TIME, 1e-3),
            (DC_PARAMETER_RESTITUTION, 0.6),
            (DC_PARAMETER_TANGENTIAL_MODEL, 1.0),
            (DC_PARAMETER_TANGENTIAL_RESTITUTION, 0.5),
        ],
    ];
    let law_of = |v: &dc_values| {
        let mut law = std::ptr::null_mut();
        let mut err = error();
        let st = unsafe { dc_law_from_values(v, &mut law, &mut err) };
        assert_eq!(st, DC_OK, "{}", message(&err));
        let mut c = dc_law_config::from(&LawConfig::default());
        assert_eq!(unsafe { dc_law_get_config(law, &mut c, &mut err) }, DC_OK);
        unsafe { dc_law_free(law) };
        c
    };
    for case in cases {
        let mut v = dc_values::new();
        for &(p, x) in *case {
            let mut err = error();
            assert_eq!(
                unsafe { dc_values_set(&mut v, p, x, &mut err) },
                DC_OK,
                "{}",
                message(&err)
            );
        }
        let config = law_of(&v);
        let mut back = dc_values::new();
        let mut err = error();
        assert_eq!(
            unsafe { dc_values_of_config(&config, &mut back, &mut err) },
            DC_OK,
            "{}",
            message(&err)
        );
        assert_eq!(law_of(&back), config, "{case:?}");
    }
}

/// dc_values_compose: the names a host gives its law, by the core's rules
/// (a contact time makes the law linear, a tangential restitution the
/// tangential spring; YADE's own tangential default), and the rule a
/// parameter given with another model breaks, rendered in the host's words.
#[test]
fn a_host_composes_its_laws_names_by_the_cores_rules() {
    let set = |v: &mut dc_values, p: dc_parameter, x: f64| {
        let mut err = error();
        assert_eq!(unsafe { dc_values_set(v, p, x, &mut err) }, DC_OK, "{}", message(&err));
    };
    let mut v = dc_values::new();
    set(&mut v, DC_PARAMETER_RESTITUTION, 0.5);
    set(&mut v, DC_PARAMETER_CONTACT_TIME, 1e-3);
    set(&mut v, DC_PARAMETER_TANGENTIAL_RESTITUTION, 0.5);
    let mut yade = v;
    let mut err = error();
    assert_eq!(
        unsafe { dc_values_compose(&mut yade, DC_HOST_YADE, &mut err) },
        DC_OK,
        "{}",
        message(&err)
    );
    assert_eq!(
        yade.value[DC_PARAMETER_NORMAL_MODEL as usize],
        f64::from(DC_NORMAL_LINEAR)
    );
    assert_eq!(
        yade.value[DC_PARAMETER_TANGENTIAL_MODEL as usize],
        f64::from(DC_TANGENTIAL_LINEAR)
    );
    for p in [DC_PARAMETER_SEPARATION, DC_PARAMETER_INTEGRATION] {
        assert!((yade.given >> p) & 1 == 1, "{p}");
    }
    // the host's own default: YADE's mindlin, the core's none
    let mut plain = dc_values::new();
    set(&mut plain, DC_PARAMETER_RESTITUTION, 0.5);
    for (host, tangential) in [
        (DC_HOST_YADE, DC_TANGENTIAL_MINDLIN),
        (DC_HOST_LAMMPS, DC_TANGENTIAL_NONE),
    ] {
        let mut w = plain;
        assert_eq!(unsafe { dc_values_compose(&mut w, host, &mut err) }, DC_OK);
        assert_eq!(
            w.value[DC_PARAMETER_TANGENTIAL_MODEL as usize],
            f64::from(tangential),
            "host {host}"
        );
    }
    // a contact time with a Hertz law named: refused, the set unchanged
    set(&mut v, DC_PARAMETER_NORMAL_MODEL, f64::from(DC_NORMAL_HERTZ));
    let before = v;
    assert_eq!(
        unsafe { dc_values_compose(&mut v, DC_HOST_YADE, &mut err) },
        DC_INVALID_ARGUMENT
    );
    assert_eq!(v, before);
    assert_eq!(
        (err.rule, err.parameter, err.other),
        (
            DC_RULE_NEEDS_CHOICE,
            DC_PARAMETER_CONTACT_TIME,
            DC_PARAMETER_NORMAL_MODEL
        )
    );
    let prefix = CString::new("Ip2_FrictMat_FrictMat_DemContactPhys.").unwrap();
    let dialect = dc_dialect {
        host: DC_HOST_YADE,
        units: DC_UNITS_SI,
        quoted: 1,
        reserved: 0,
        prefix: prefix.as_ptr(),
        lines: [std::ptr::null(); 3],
        time_step: std::ptr::null(),
    };
    let mut out = [0 as std::ffi::c_char; 1024];
    let mut status = error();
    assert_eq!(
        unsafe {
            dc_error_render(
                &err,
                &dialect,
                std::ptr::null(),
                out.as_mut_ptr(),
                out.len(),
                &mut status,
            )
        },
        DC_OK
    );
    let m = unsafe { CStr::from_ptr(out.as_ptr()) }.to_str().unwrap();
    assert!(
        m.starts_with("Ip2_FrictMat_FrictMat_DemContactPhys.tc = 0.001 is the contact time")
            && m.ends_with(
                "it needs Ip2_FrictMat_FrictMat_DemContactPhys.law = 'linear' (the default when \
                 Ip2_FrictMat_FrictMat_DemContactPhys.tc is given), not 'hertz'"
            ),
        "{m}"
    );
}

/// dc_parameter_angle_name: YADE gives the friction as an angle (its
/// names from the core's table), every other host and parameter as a number.
#[test]
fn a_host_that_gives_the_friction_as_an_angle_reads_its_names_from_the_core() {
    let name = |host, p, scope| {
        let s = dc_parameter_angle_name(host, p, scope);
        (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_str().unwrap().to_string())
    };
    assert_eq!(
        name(DC_HOST_YADE, DC_PARAMETER_FRICTION, DC_SCOPE_PAIR).as_deref(),
        Some("frictAngle")
    );
    assert_eq!(
        name(DC_HOST_YADE, DC_PARAMETER_FRICTION, DC_SCOPE_BODY).as_deref(),
        Some("frictionAngle")
    );
    assert_eq!(name(DC_HOST_YADE, DC_PARAMETER_FRICTION, DC_SCOPE_LAW), None);
    for host in [DC_HOST_CORE, DC_HOST_LIGGGHTS, DC_HOST_LAMMPS] {
        assert_eq!(name(host, DC_PARAMETER_FRICTION, DC_SCOPE_PAIR), None, "host {host}");
    }
    assert_eq!(name(DC_HOST_YADE, DC_PARAMETER_RESTITUTION, DC_SCOPE_PAIR), None);
    // YADE's own tangential default, in its row (the core's is a rule)
    let describe = |host| {
        let mut info = std::mem::MaybeUninit::<dc_parameter_info>::zeroed();
        let mut err = error();
        assert_eq!(
            unsafe { dc_parameter_describe(DC_PARAMETER_TANGENTIAL_MODEL, host, info.as_mut_ptr(), &mut err) },
            DC_OK
        );
        let info = unsafe { info.assume_init() };
        let text = unsafe { CStr::from_ptr(info.default_text.as_ptr()) }
            .to_str()
            .unwrap()
            .to_string();
        (info.has_default, info.default_value, text)
    };
    assert_eq!(
        describe(DC_HOST_YADE),
        (1, f64::from(DC_TANGENTIAL_MINDLIN), "mindlin".to_string())
    );
    let (has, _, text) = describe(DC_HOST_LAMMPS);
    assert_eq!(
        (has, text.as_str()),
        (0, "mindlin when a friction > 0 is given, else none")
    );
    assert_eq!(name(DC_HOST_YADE, -1, DC_SCOPE_PAIR), None);
    assert_eq!(name(99, DC_PARAMETER_FRICTION, DC_SCOPE_PAIR), None);
}

/// `err` rendered by dc_error_render in the dialect of `host` (quoted
/// script values after `prefix`, or deck keywords).
fn rendered(err: &dc_error, host: dc_host, quoted: bool, prefix: &str) -> String {
    render_in(err, host, quoted, prefix, None, None)
}

/// `err` rendered by dc_error_render in the dialect of `host`, with the
/// dialect's name of the time step and a subject where given.
fn render_in(
    err: &dc_error,
    host: dc_host,
    quoted: bool,
    prefix: &str,
    time_step: Option<&str>,
    subject: Option<&str>,
) -> String {
    let text = |t: Option<&str>| t.map(|t| CString::new(t).unwrap());
    let (prefix, time_step, subject) = (CString::new(prefix).unwrap(), text(time_step), text(subject));
    let dialect = dc_dialect {
        host,
        units: DC_UNITS_SI,
        quoted: u32::from(quoted),
        reserved: 0,
        prefix: prefix.as_ptr(),
        lines: [std::ptr::null(); 3],
        time_step: time_step.as_ref().map_or(std::ptr::null(), |t| t.as_ptr()),
    };
    let mut out = [0 as std::ffi::c_char; 1024];
    let mut status = error();
    let s = unsafe {
        dc_error_render(
            err,
            &dialect,
            subject.as_ref().map_or(std::ptr::null(), |t| t.as_ptr()),
            out.as_mut_ptr(),
            out.len(),
            &mut status,
        )
    };
    assert_eq!(s, DC_OK, "{}", message(&status));
    unsafe { CStr::from_ptr(out.as_ptr()) }.to_str().unwrap().to_string()
}

const IP2: &str = "Ip2_FrictMat_FrictMat_DemContactPhys.";

/// A restitution that no damping gives is DC_NO_SOLUTION with the rule as
/// data (DC_RULE_NO_DAMPING: the restitution, the normal model, the
/// separation), worded by the core in every host's names. The case is real:
/// the Hertz spring with a dashpot sticks under the overlap criterion beyond
/// b* ~ 1.128, and e(b) falls to 0 there faster than a double resolves b, so
/// the calibration reaches e >= 2.7e-15 only (src/calibration.rs; `demcontact
/// calibrate --model hertz --separation overlap --restitution 1e-30`).
#[test]
fn a_restitution_no_damping_gives_is_worded_in_each_hosts_names() {
    let set = |v: &mut dc_values, p: dc_parameter, x: f64| {
        let mut err = error();
        assert_eq!(unsafe { dc_values_set(v, p, x, &mut err) }, DC_OK, "{}", message(&err));
    };
    let mut v = dc_values::new();
    set(&mut v, DC_PARAMETER_NORMAL_MODEL, f64::from(DC_NORMAL_HERTZ));
    set(&mut v, DC_PARAMETER_SEPARATION, f64::from(DC_SEPARATION_OVERLAP));
    set(&mut v, DC_PARAMETER_REFERENCE_SPEED, 1.0);
    set(&mut v, DC_PARAMETER_RESTITUTION, 1e-30);
    let mut law = std::ptr::null_mut();
    let mut err = error();
    let s = unsafe { dc_law_from_values(&v, &mut law, &mut err) };
    assert!(law.is_null());
    assert_eq!(s, DC_NO_SOLUTION, "{}", message(&err));
    assert_eq!(
        (err.rule, err.parameter, err.other, err.normal_model),
        (
            DC_RULE_NO_DAMPING,
            DC_PARAMETER_RESTITUTION,
            DC_PARAMETER_SEPARATION,
            DC_NORMAL_HERTZ
        )
    );
    assert_eq!((err.value, err.other_value), (1e-30, f64::from(DC_SEPARATION_OVERLAP)));
    assert_eq!(
        message(&err),
        "restitution = 1e-30: no damping of normal_model hertz, separation overlap gives this coefficient of \
         restitution"
    );
    // the Rust API's message keeps what the calibration reaches
    let rust = Law::from_values(&v).unwrap_err().to_string();
    assert!(
        rust.starts_with(
            "restitution = 1e-30: no damping of normal_model hertz, separation overlap gives this coefficient of \
             restitution (restitution = 1e-30 cannot be met"
        ) && rust.contains("allowed range [2.7"),
        "{rust}"
    );
    // dc_law_new: the config's name of the restitution
    let config = dc_law_config {
        normal_model: DC_NORMAL_HERTZ,
        separation: DC_SEPARATION_OVERLAP,
        damping_kind: DC_DAMPING_RESTITUTION,
        tangential_model: DC_TANGENTIAL_NONE,
        damping_value: 1e-30,
        normal_stiffness: 0.0,
        reference_speed: 1.0,
        tangential_stiffness: 0.0,
        tangential_damping_ratio: 0.0,
        contact_time: 0.0,
        tangential_restitution: 0.0,
        integration: DC_INTEGRATION_POINT,
        tangential_increment: 0,
    };
    let mut e2 = error();
    let s = unsafe { dc_law_new(&config, &mut law, &mut e2) };
    assert!(law.is_null());
    assert_eq!((s, e2.rule), (DC_NO_SOLUTION, DC_RULE_NO_DAMPING));
    assert_eq!(
        message(&e2),
        "damping_value = 1e-30: no damping of normal_model hertz, separation overlap gives this coefficient of \
         restitution (restitution)"
    );
    assert_eq!(
        rendered(&err, DC_HOST_LAMMPS, false, ""),
        "restitution = 1e-30: no damping of law hertz, separation overlap gives this coefficient of restitution"
    );
    assert_eq!(
        rendered(&err, DC_HOST_LIGGGHTS, false, ""),
        "coefficientRestitution = 1e-30: no damping of law hertz, separation overlap gives this coefficient of \
         restitution"
    );
    assert_eq!(
        rendered(&err, DC_HOST_YADE, true, IP2),
        "Ip2_FrictMat_FrictMat_DemContactPhys.en = 1e-30: no damping of Ip2_FrictMat_FrictMat_DemContactPhys.law = \
         'hertz', Ip2_FrictMat_FrictMat_DemContactPhys.separation = 'overlap' gives this coefficient of restitution"
    );
    assert_eq!(
        rendered(&err, DC_HOST_CORE, false, ""),
        "restitution = 1e-30: no damping of normal_model hertz, separation overlap gives this coefficient of \
         restitution"
    );
    // a restitution the calibration reaches is no such error
    set(&mut v, DC_PARAMETER_RESTITUTION, 0.5);
    let s = unsafe { dc_law_from_values(&v, &mut law, &mut err) };
    assert_eq!(s, DC_OK, "{}", message(&err));
    unsafe { dc_law_free(law) };
}

/// dc_values_set_angle: YADE gives the friction as an angle; its tangent is
/// the value, checked by the friction's row, and a tangent out of range is
/// worded with the angle's name (DC_RULE_ANGLE_RANGE). A host that gives
/// the friction as a number is refused.
#[test]
fn a_friction_given_as_an_angle_is_checked_and_worded_by_its_angle() {
    let mut v = dc_values::new();
    let mut err = error();
    assert_eq!(
        unsafe {
            dc_values_set_angle(
                &mut v,
                DC_HOST_YADE,
                DC_PARAMETER_FRICTION,
                DC_SCOPE_PAIR,
                0.3,
                &mut err,
            )
        },
        DC_OK,
        "{}",
        message(&err)
    );
    assert_eq!(v.value[DC_PARAMETER_FRICTION as usize], 0.3f64.tan());
    assert_eq!((v.given >> DC_PARAMETER_FRICTION) & 1, 1);
    let before = v;
    let s = unsafe {
        dc_values_set_angle(
            &mut v,
            DC_HOST_YADE,
            DC_PARAMETER_FRICTION,
            DC_SCOPE_PAIR,
            -0.3,
            &mut err,
        )
    };
    assert_eq!(s, DC_INVALID_ARGUMENT);
    assert_eq!(v, before);
    assert_eq!(
        (err.rule, err.parameter, err.angle, err.value),
        (DC_RULE_ANGLE_RANGE, DC_PARAMETER_FRICTION, -0.3, (-0.3f64).tan())
    );
    let tan = (-0.3f64).tan();
    assert_eq!(
        rendered(&err, DC_HOST_YADE, true, IP2),
        format!(
            "Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle = -0.3 (friction tan(-0.3)): friction = {tan} is \
             invalid: allowed range [0, inf)"
        )
    );
    // a dialect without the angle: the coefficient, from the angle
    assert_eq!(
        rendered(&err, DC_HOST_LAMMPS, false, ""),
        format!("friction = tan(-0.3) = {tan} is invalid: allowed range [0, inf)")
    );
    // NaN is named by the angle too
    let s = unsafe {
        dc_values_set_angle(
            &mut v,
            DC_HOST_YADE,
            DC_PARAMETER_FRICTION,
            DC_SCOPE_PAIR,
            f64::NAN,
            &mut err,
        )
    };
    assert_eq!((s, err.rule), (DC_INVALID_ARGUMENT, DC_RULE_ANGLE_RANGE));
    assert!(
        rendered(&err, DC_HOST_YADE, true, IP2)
            .starts_with("Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle = NaN (friction tan(NaN)): friction = NaN"),
        "{}",
        rendered(&err, DC_HOST_YADE, true, IP2)
    );
    for host in [DC_HOST_LAMMPS, DC_HOST_LIGGGHTS, DC_HOST_CORE] {
        let s = unsafe { dc_values_set_angle(&mut v, host, DC_PARAMETER_FRICTION, DC_SCOPE_PAIR, 0.3, &mut err) };
        assert_eq!(s, DC_INVALID_ARGUMENT, "host {host}");
        assert!(message(&err).contains("gives it as a number"), "{}", message(&err));
    }
    assert_eq!(v, before);
}

/// `rendered` with the dialect's name of the time step.
fn rendered_step(err: &dc_error, host: dc_host, quoted: bool, prefix: &str, time_step: &str) -> String {
    render_in(err, host, quoted, prefix, Some(time_step), None)
}

/// dc_check_timestep: a host's time step not finite and > 0 is the rule
/// DC_RULE_TIME_STEP_VALUE with dt as data, worded with each host's name of
/// its time step (LAMMPS's and LIGGGHTS's `timestep`, YADE's `O.dt`), the
/// same words the shims assert (tests/lammps_collisions.rs,
/// tests/liggghts_errors.rs); dc_law_check_timestep reports the same rule.
#[test]
fn a_time_step_not_finite_and_positive_is_worded_by_each_hosts_name_of_it() {
    let mut err = error();
    for dt in [1e-5, f64::MIN_POSITIVE, 1e300] {
        assert_eq!(unsafe { dc_check_timestep(dt, &mut err) }, DC_OK, "{dt}");
    }
    for (dt, shown) in [(0.0, "0"), (-1e-5, "-1e-5"), (f64::NAN, "NaN"), (f64::INFINITY, "inf")] {
        let s = unsafe { dc_check_timestep(dt, &mut err) };
        assert_eq!(s, DC_INVALID_ARGUMENT, "{dt}");
        assert_eq!(err.rule, DC_RULE_TIME_STEP_VALUE);
        assert!(err.value.to_bits() == dt.to_bits(), "{dt}: value {}", err.value);
        assert_eq!(
            (
                err.range.low,
                err.range.high,
                err.range.low_closed,
                err.range.high_closed
            ),
            (0.0, f64::INFINITY, 0, 0)
        );
        assert_eq!(
            message(&err),
            format!("dt = {shown}: the time step must be finite and > 0")
        );
        assert_eq!(
            rendered_step(&err, DC_HOST_LAMMPS, false, "", "timestep"),
            format!("timestep = {shown}: the time step must be finite and > 0")
        );
        assert_eq!(
            rendered_step(&err, DC_HOST_LIGGGHTS, false, "", "timestep"),
            format!("timestep = {shown}: the time step must be finite and > 0")
        );
        // YADE's prefix is its Ip2's, not the scene's: O.dt as it is
        assert_eq!(
            rendered_step(&err, DC_HOST_YADE, true, IP2, "O.dt"),
            format!("O.dt = {shown}: the time step must be finite and > 0")
        );
        assert_eq!(
            rendered(&err, DC_HOST_CORE, false, ""),
            format!("dt = {shown}: the time step must be finite and > 0")
        );
    }
    // the law's check: the same rule before any stable step
    let config = dc_law_config {
        normal_model: DC_NORMAL_HERTZ,
        separation: DC_SEPARATION_FORCE,
        damping_kind: DC_DAMPING_RESTITUTION,
        tangential_model: DC_TANGENTIAL_NONE,
        damping_value: 0.5,
        normal_stiffness: 0.0,
        reference_speed: 1.0,
        tangential_stiffness: 0.0,
        tangential_damping_ratio: 0.0,
        contact_time: 0.0,
        tangential_restitution: 0.0,
        integration: DC_INTEGRATION_POINT,
        tangential_increment: 0,
    };
    let mut law = std::ptr::null_mut();
    assert_eq!(
        unsafe { dc_law_new(&config, &mut law, &mut err) },
        DC_OK,
        "{}",
        message(&err)
    );
    let mut pair = unsafe { std::mem::zeroed::<dc_pair>() };
    let s = unsafe { dc_pair_from_spheres(7e10, 0.22, 1e-3, 1e-5, 7e10, 0.22, 1e-3, 1e-5, 0.0, &mut pair, &mut err) };
    assert_eq!(s, DC_OK, "{}", message(&err));
    let s = unsafe { dc_law_check_timestep(law, &pair, 0.0, 0.0, &mut err) };
    unsafe { dc_law_free(law) };
    assert_eq!(
        (s, err.rule, err.value),
        (DC_INVALID_ARGUMENT, DC_RULE_TIME_STEP_VALUE, 0.0)
    );
    assert_eq!(
        rendered_step(&err, DC_HOST_YADE, true, IP2, "O.dt"),
        "O.dt = 0: the time step must be finite and > 0"
    );
}

/// A material's friction angle (YADE's FrictMat.frictionAngle, scope
/// DC_SCOPE_BODY) is the body's angle: worded with the material's attribute,
/// where the Ip2's frictAngle (DC_SCOPE_PAIR) names the pair's.
#[test]
fn a_bodys_friction_angle_is_worded_by_the_bodys_name_of_it() {
    let mut v = dc_values::new();
    let mut err = error();
    let s = unsafe {
        dc_values_set_angle(
            &mut v,
            DC_HOST_YADE,
            DC_PARAMETER_FRICTION,
            DC_SCOPE_BODY,
            0.4,
            &mut err,
        )
    };
    assert_eq!(s, DC_OK, "{}", message(&err));
    assert_eq!(v.value[DC_PARAMETER_FRICTION as usize], 0.4f64.tan());
    let before = v;
    let s = unsafe {
        dc_values_set_angle(
            &mut v,
            DC_HOST_YADE,
            DC_PARAMETER_FRICTION,
            DC_SCOPE_BODY,
            -0.3,
            &mut err,
        )
    };
    assert_eq!(s, DC_INVALID_ARGUMENT);
    assert_eq!(v, before);
    assert_eq!(
        (err.rule, err.angle, err.angle_scope),
        (DC_RULE_ANGLE_RANGE, -0.3, DC_SCOPE_BODY)
    );
    let tan = (-0.3f64).tan();
    assert_eq!(
        rendered(&err, DC_HOST_YADE, true, "O.materials[0] (FrictMat)."),
        format!(
            "O.materials[0] (FrictMat).frictionAngle = -0.3 (friction tan(-0.3)): friction = {tan} is invalid: \
             allowed range [0, inf)"
        )
    );
    // the pair's angle keeps the pair's name
    let s = unsafe {
        dc_values_set_angle(
            &mut v,
            DC_HOST_YADE,
            DC_PARAMETER_FRICTION,
            DC_SCOPE_PAIR,
            -0.3,
            &mut err,
        )
    };
    assert_eq!((s, err.angle_scope), (DC_INVALID_ARGUMENT, DC_SCOPE_PAIR));
    assert!(
        rendered(&err, DC_HOST_YADE, true, IP2).starts_with("Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle = -0.3"),
        "{}",
        rendered(&err, DC_HOST_YADE, true, IP2)
    );
    // no angle of a law, and no scope that is none
    for scope in [DC_SCOPE_LAW, 7] {
        let s = unsafe { dc_values_set_angle(&mut v, DC_HOST_YADE, DC_PARAMETER_FRICTION, scope, 0.3, &mut err) };
        assert_eq!(s, DC_INVALID_ARGUMENT, "scope {scope}");
        assert!(message(&err).contains("scope"), "{}", message(&err));
    }
    assert_eq!(v, before);
}

/// A value that a pair takes as the mean of its two bodies' (YADE's
/// ViscElMat tc and et) is mixed by the core (dc_values_give_mean): both
/// given, their mean; neither, not given; one alone is DC_RULE_ONE_SIDED
/// with that value, the set unchanged, worded by the core about the bodies
/// the host names.
#[test]
fn a_mean_of_two_bodies_given_by_one_only_is_refused_in_the_hosts_words() {
    let mut v = dc_values::new();
    let mut err = error();
    let (a, b) = (1e-3, 3e-3);
    let s = unsafe { dc_values_give_mean(&mut v, DC_PARAMETER_CONTACT_TIME, &a, &b, &mut err) };
    assert_eq!(s, DC_OK, "{}", message(&err));
    assert_eq!(v.value[DC_PARAMETER_CONTACT_TIME as usize], 0.5 * (a + b));
    assert_ne!(v.given & (1 << DC_PARAMETER_CONTACT_TIME), 0);
    let before = v;
    let none = std::ptr::null();
    let s = unsafe { dc_values_give_mean(&mut v, DC_PARAMETER_TANGENTIAL_RESTITUTION, none, none, &mut err) };
    assert_eq!((s, v), (DC_OK, before));
    for (i, j) in [(&a as *const f64, none), (none, &a as *const f64)] {
        let s = unsafe { dc_values_give_mean(&mut v, DC_PARAMETER_CONTACT_TIME, i, j, &mut err) };
        assert_eq!(s, DC_INVALID_ARGUMENT);
        assert_eq!(v, before);
        assert_eq!(
            (err.rule, err.parameter, err.value),
            (DC_RULE_ONE_SIDED, DC_PARAMETER_CONTACT_TIME, a)
        );
    }
    assert_eq!(
        render_in(
            &err,
            DC_HOST_YADE,
            true,
            IP2,
            None,
            Some("O.materials[0] (ViscElMat), not O.materials[1]")
        ),
        "tc = 0.001 is given by one body of the pair only (O.materials[0] (ViscElMat), not O.materials[1]): the \
         pair takes the mean of its two bodies' tc; give tc to both, or set the pair's own \
         Ip2_FrictMat_FrictMat_DemContactPhys.tc"
    );
    // the core's own words, and no values to give to
    assert!(
        message(&err).contains("contact_time = 0.001 is given by one body of the pair only"),
        "{}",
        message(&err)
    );
    let s = unsafe { dc_values_give_mean(std::ptr::null_mut(), DC_PARAMETER_CONTACT_TIME, &a, &b, &mut err) };
    assert_eq!(s, DC_NULL_POINTER, "{}", message(&err));
}

/// Every row's meaning reaches a host whole: it fits `dc_parameter_info`'s
/// DC_TEXT_CAPACITY with its NUL (a longer one is cut, and YADE's
/// docstrings and the hosts' tables would carry the cut text).
#[test]
fn every_parameter_meaning_fits_the_c_abi_text() {
    for p in demcontact::parameter::Parameter::all() {
        let m = p.info().meaning;
        assert!(m.len() < DC_TEXT_CAPACITY, "{}: {} bytes", p.name(), m.len());
    }
}
