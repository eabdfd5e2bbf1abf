//! The linear spring from a requested contact time (`LawConfig::contact_time`,
//! YADE's ViscElMat `tc`) and the tangential spring from a tangential
//! restitution (`tangential_restitution`, ViscElMat's `et`), against
//! independent solutions: the reference solver's contact time and e
//! (adaptive, rel. tol. 3e-15, src/dynamics/reference.rs), YADE's closed form
//! of the overlap case, and the damped oscillator's closed form for the
//! tangential part; the parameter rules with their messages; the C ABI
//! (`dc_law_config.contact_time`, `dc_law_normal_force_parts`).

mod common;

use common::c_abi::{contact_along_n, error, message, Handle};
use demcontact::ffi::*;
use demcontact::{Contact, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::collision::{reference, Collision};
use nalgebra::Vector3;
use std::f64::consts::PI;

fn pair(mass: f64) -> Pair {
    Pair {
        effective_mass: mass,
        effective_radius: 2e-3,
        effective_young: 5e6,
        effective_shear: 2e6,
        friction: 0.4,
    }
}

fn law(separation: Separation, damping: DampingSpec, tc: f64) -> Law {
    Law::new(&LawConfig::new(NormalModel::Linear, separation, damping).with_contact_time(tc)).unwrap()
}

/// The reference solver's contact time and e of every pair equal the
/// requested t_c and e, for both criteria, from e = 1 down to e = 0.01 (an
/// overdamped dashpot, a ≈ 5, under the force criterion), for masses over six
/// decades and two impact speeds (the linear law's t_c and e depend on
/// neither). Bound 1e-9: the solver's tolerance 3e-15 with its event location
/// (src/dynamics/reference.rs); measured worst below.
#[test]
fn every_pair_lasts_the_requested_contact_time_with_the_requested_restitution() {
    let mut worst: f64 = 0.0;
    for separation in [Separation::Overlap, Separation::Force] {
        for e in [1.0, 0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.05, 0.01] {
            for tc in [1e-4, 2.5e-3] {
                let l = law(separation, DampingSpec::Restitution(e), tc);
                for mass in [1e-6, 0.02, 3.0] {
                    for speed in [0.1, 2.0] {
                        let out = reference::solve(&Collision::new(l, pair(mass), speed).unwrap()).unwrap();
                        let dt = (out.contact_time / tc - 1.0).abs();
                        let de = (out.restitution - e).abs();
                        assert!(
                            dt < 1e-9,
                            "{separation:?} e = {e} tc = {tc} m = {mass}: t = {}",
                            out.contact_time
                        );
                        assert!(
                            de < 1e-9,
                            "{separation:?} e = {e} tc = {tc} m = {mass}: e = {}",
                            out.restitution
                        );
                        worst = worst.max(dt).max(de);
                    }
                }
            }
        }
    }
    eprintln!("worst relative contact-time or absolute e error: {worst:e}");
}

/// A normalised damping given directly (no restitution) also sets the
/// spring from t_c: beyond critical damping under the force criterion (the
/// contact still ends, at τ_f = 2 arccosh(a)/sqrt(a² − 1)) and elastic.
#[test]
fn a_normalised_or_no_damping_gives_the_contact_time_too() {
    for (separation, damping) in [
        (Separation::Force, DampingSpec::Normalised(3.0)),
        (Separation::Force, DampingSpec::Normalised(1.0)),
        (Separation::Overlap, DampingSpec::Normalised(0.6)),
        (Separation::Overlap, DampingSpec::None),
        (Separation::Force, DampingSpec::None),
    ] {
        let tc = 1e-3;
        let l = law(separation, damping, tc);
        let out = reference::solve(&Collision::new(l, pair(0.01), 1.0).unwrap()).unwrap();
        assert!(
            (out.contact_time / tc - 1.0).abs() < 1e-9,
            "{separation:?} {damping:?}: t = {}",
            out.contact_time
        );
    }
}

/// Under the overlap criterion the spring is YADE's ViscElMat closed form
/// k = m* (π² + ln² e)/t_c² (Pournin et al. 2001), and the dashpot
/// q = −2 m* ln(e)/t_c; under the force criterion t_c is the time to the
/// force zero, τ_f = 2 arccos(a)/sqrt(1 − a²) of that criterion's own a, so
/// k = m* (τ_f/t_c)².
#[test]
fn the_overlap_case_is_yades_closed_form() {
    let (tc, m) = (2e-3, 0.37);
    for e in [0.9, 0.5, 0.1] {
        let l = law(Separation::Overlap, DampingSpec::Restitution(e), tc);
        let c = Collision::new(l, pair(m), 1.0).unwrap();
        let (k, q) = c.spring_and_dashpot();
        let ln = f64::ln(e);
        assert!(
            (k / (m * (PI * PI + ln * ln) / (tc * tc)) - 1.0).abs() < 1e-14,
            "e = {e}: k = {k}"
        );
        assert!((q / (-2.0 * m * ln / tc) - 1.0).abs() < 1e-14, "e = {e}: q = {q}");
        // Force criterion, same e: its own a and τ_f = 2 h(a)
        let lf = law(Separation::Force, DampingSpec::Restitution(e), tc);
        let (kf, _) = Collision::new(lf, pair(m), 1.0).unwrap().spring_and_dashpot();
        let a = lf.normalised_damping().unwrap();
        let tau = if a < 1.0 {
            2.0 * a.acos() / (1.0 - a * a).sqrt()
        } else {
            2.0 * a.acosh() / (a * a - 1.0).sqrt()
        };
        assert!(
            (kf / (m * (tau / tc).powi(2)) - 1.0).abs() < 1e-13,
            "e = {e}: k_force = {kf}"
        );
    }
}

/// The force split the hosts read (YADE's Fn, Fv): F_s = k δ, F_d = q δ',
/// and their sum is the normal force of the step (engaged), or ≤ 0 when
/// the force criterion releases the contact.
#[test]
fn the_normal_force_parts_are_those_of_the_step() {
    let p = pair(0.02);
    for separation in [Separation::Overlap, Separation::Force] {
        let l = law(separation, DampingSpec::Restitution(0.3), 1e-3);
        let (k, q) = Collision::new(l, p, 1.0).unwrap().spring_and_dashpot();
        for (x, rate) in [(1e-5, 0.3), (4e-5, -0.01), (2e-6, -0.5)] {
            let (fs, fd) = l.normal_force_parts(&p, x, rate);
            assert!((fs - k * x).abs() <= 1e-15 * fs.abs());
            assert!((fd - q * rate).abs() <= 1e-15 * fd.abs());
            let n = Vector3::new(0.0, 0.0, 1.0);
            let c = Contact {
                overlap: x,
                normal: n,
                relative_velocity: n * -rate,
                dt: 1e-7,
            };
            let f = l.evaluate(&p, &c, &mut ContactState::default()).unwrap();
            if separation == Separation::Force && fs + fd <= 0.0 {
                assert_eq!(f.normal_force, 0.0);
            } else {
                assert_eq!(f.normal_force, fs + fd, "{separation:?} x = {x} rate = {rate}");
            }
        }
    }
}

/// The tangential spring and dashpot of e_t, read off the law (two steps of
/// a fresh contact at different dt: F_t = −(k_t dt + γ) v_t), make the
/// contact point (mass (2/7) m*) a damped oscillator whose half period is
/// t_c and whose velocity ratio over it is e_t (closed form of
/// m x'' + γ x' + k x = 0).
#[test]
fn the_tangential_restitution_sets_an_oscillator_of_half_period_tc() {
    let (tc, m) = (1e-3, 0.05);
    for et in [1.0, 0.9, 0.5, 0.1] {
        let config = LawConfig::new(NormalModel::Linear, Separation::Force, DampingSpec::Restitution(0.5))
            .with_contact_time(tc)
            .with_tangential_restitution(et);
        let l = Law::new(&config).unwrap();
        let mut p = pair(m);
        p.friction = 1e9; // no sliding
        let vt = 1e-3;
        let ft = |dt: f64| {
            let n = Vector3::new(0.0, 0.0, 1.0);
            let c = Contact {
                overlap: 1e-5,
                normal: n,
                relative_velocity: Vector3::new(vt, 0.0, 0.0),
                dt,
            };
            l.evaluate(&p, &c, &mut ContactState::default())
                .unwrap()
                .tangential_force
                .x
        };
        let (d1, d2) = (1e-6, 3e-6);
        let (f1, f2) = (ft(d1), ft(d2));
        let kt = -(f2 - f1) / ((d2 - d1) * vt);
        let gamma = -f1 / vt - kt * d1;
        let mt = 2.0 / 7.0 * m;
        let beta = gamma / (2.0 * mt);
        let wd = (kt / mt - beta * beta).sqrt();
        assert!((PI / wd / tc - 1.0).abs() < 1e-9, "et = {et}: half period {}", PI / wd);
        assert!(((-beta * PI / wd).exp() - et).abs() < 1e-9, "et = {et}");
        // YADE's ViscElMat ks, cs (Pournin et al. 2001 with the corrected factor)
        let ln = f64::ln(et);
        assert!((kt / (2.0 / 7.0 * m * (PI * PI + ln * ln) / (tc * tc)) - 1.0).abs() < 1e-9);
        assert!((gamma - (-4.0 / 7.0 * m * ln / tc)).abs() <= 1e-9 * (1.0 + gamma.abs()));
    }
}

fn refused(config: LawConfig, name: &str) {
    let err = Law::new(&config).unwrap_err().to_string();
    // its range, or the rule of the table it breaks (two alternatives
    // given, a parameter the law does not read, one that needs another)
    assert!(
        err.contains(&format!("{name} = ")) || err.contains(&format!("with {name}")),
        "{config:?}: {err}"
    );
    assert!(
        err.contains("allowed range")
            || err.contains("give one of them")
            || err.contains("is not used by")
            || err.contains(" needs "),
        "{config:?}: {err}"
    );
}

#[test]
fn bad_combinations_are_refused_naming_the_parameter() {
    let base = LawConfig::new(NormalModel::Linear, Separation::Force, DampingSpec::Restitution(0.5));
    for tc in [-1e-3, f64::NAN, f64::INFINITY] {
        refused(base.with_contact_time(tc), "contact_time");
    }
    refused(base.with_contact_time(1e-3).with_stiffness(1e4), "normal_stiffness");
    refused(
        LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(0.5)).with_contact_time(1e-3),
        "contact_time",
    );
    refused(
        LawConfig::new(NormalModel::Linear, Separation::Force, DampingSpec::Coefficient(0.1)).with_contact_time(1e-3),
        "contact_time",
    );
    refused(
        LawConfig::new(NormalModel::Linear, Separation::Overlap, DampingSpec::Normalised(1.5)).with_contact_time(1e-3),
        "damping",
    );
    let timed = base.with_contact_time(1e-3);
    for et in [0.0 - 0.1, 1.5, f64::NAN] {
        refused(timed.with_tangential_restitution(et), "tangential_restitution");
    }
    refused(
        base.with_stiffness(1e4).with_tangential_restitution(0.5),
        "tangential_restitution",
    );
    let mut k = timed.with_tangential_restitution(0.5);
    k.tangential = demcontact::TangentialModel::Linear { stiffness: 10.0 };
    refused(k, "tangential_stiffness");
    let mut r = timed.with_tangential_restitution(0.5);
    r.tangential_damping_ratio = 0.2;
    refused(r, "tangential_damping_ratio");
    let mut mindlin = timed.with_tangential_restitution(0.5);
    mindlin.tangential = demcontact::TangentialModel::Mindlin;
    refused(mindlin, "tangential_restitution");
    // the pair: the spring reads m*
    let l = law(Separation::Force, DampingSpec::None, 1e-3);
    let mut p = pair(1.0);
    p.effective_mass = 0.0;
    let err = l.check_pair(&p).unwrap_err().to_string();
    assert!(err.contains("effective_mass") && err.contains("contact time"), "{err}");
}

/// Through the C ABI: the two fields at the end of dc_law_config, and
/// dc_law_normal_force_parts with its checks.
#[test]
fn the_c_abi_takes_the_contact_time_and_gives_the_force_parts() {
    let mut c = std::mem::MaybeUninit::<dc_law_config>::uninit();
    unsafe { dc_law_config_default(c.as_mut_ptr()) };
    let mut c = unsafe { c.assume_init() };
    assert_eq!((c.contact_time, c.tangential_restitution), (0.0, 0.0));
    c.normal_model = DC_NORMAL_LINEAR;
    c.damping_kind = DC_DAMPING_RESTITUTION;
    c.damping_value = 0.4;
    c.contact_time = 1e-3;
    c.tangential_model = DC_TANGENTIAL_LINEAR;
    c.tangential_restitution = 0.6;
    let law = Handle::new(&c, "contact time");
    let p = common::c_abi::glass_pair();
    let contact = contact_along_n(1e-5, 0.2, 0.05, 1e-6);
    let mut state = dc_contact_state::default();
    let mut force = dc_force::default();
    let mut err = error();
    let s = unsafe { dc_law_evaluate(law.0, &p, &contact, &mut state, &mut force, &mut err) };
    assert_eq!(s, DC_OK);
    let (mut fs, mut fd) = (f64::NAN, f64::NAN);
    let s = unsafe { dc_law_normal_force_parts(law.0, &p, 1e-5, 0.2, &mut fs, &mut fd, &mut err) };
    assert_eq!(s, DC_OK, "{}", message(&err));
    assert_eq!(fs + fd, force.normal_force);
    for (x, rate, name) in [
        (-1e-6, 0.1, "overlap"),
        (f64::NAN, 0.1, "overlap"),
        (1e-6, f64::INFINITY, "overlap_rate"),
    ] {
        let s = unsafe { dc_law_normal_force_parts(law.0, &p, x, rate, &mut fs, &mut fd, &mut err) };
        assert_eq!(s, DC_INVALID_ARGUMENT);
        assert!(message(&err).starts_with(&format!("{name} = ")), "{}", message(&err));
    }
    let s = unsafe { dc_law_normal_force_parts(law.0, &p, 1e-6, 0.1, std::ptr::null_mut(), &mut fd, &mut err) };
    assert_eq!(s, DC_NULL_POINTER);
    let mut bad = p;
    bad.effective_mass = -1.0;
    let s = unsafe { dc_law_normal_force_parts(law.0, &bad, 1e-6, 0.1, &mut fs, &mut fd, &mut err) };
    assert_eq!(s, DC_INVALID_ARGUMENT);
    assert!(message(&err).contains("effective_mass"), "{}", message(&err));
    // refused with the core's message
    c.normal_stiffness = 1e3;
    let mut h = std::ptr::null_mut();
    let s = unsafe { dc_law_new(&c, &mut h, &mut err) };
    assert_eq!(s, DC_INVALID_ARGUMENT);
    assert!(
        message(&err).starts_with("normal_stiffness = 1000 cannot be given with contact_time"),
        "{}",
        message(&err)
    );
}
