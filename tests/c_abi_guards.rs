//! The C ABI's guards, called from Rust through the exported `extern "C"`
//! functions: bad per-call inputs to `dc_law_evaluate` and
//! `dc_law_evaluate_batch` leave the contact state bitwise as it was and are
//! named, for every law kind, from a contact in the middle of a loading
//! (engaged, with tangential history); `dc_pair_check` checks the pair
//! fields its law reads and only those; `dc_pair_from_spheres` refuses bad
//! bodies and friction. (examples/c/collide.c repeats the per-call checks
//! from C, tests/c_abi.rs runs it.)

mod common;

use common::c_abi::{
    bits, contact_along_n, error, force_bits, garbage_force, glass_pair, message, sentinel_pair, Handle,
};
use demcontact::ffi::*;
use std::ptr::null;

/// A law of the C ABI and what its evaluation reads of the pair.
struct Kind {
    name: String,
    config: dc_law_config,
}

impl Kind {
    fn friction(&self) -> bool {
        self.config.tangential_model != DC_TANGENTIAL_NONE
    }
    /// Whether evaluating an engaged contact reads pair field `f` (the
    /// physics of each ingredient, written out independently of the core).
    fn reads(&self, f: Field) -> bool {
        let c = &self.config;
        let hertzian = c.normal_model != DC_NORMAL_LINEAR;
        let mindlin = c.tangential_model == DC_TANGENTIAL_MINDLIN;
        match f {
            Field::Young => hertzian,
            Field::Radius => hertzian || mindlin,
            Field::Shear => mindlin,
            Field::Friction => self.friction(),
            // Tsuji damping sqrt(m* k) (also for alpha = 0); a normalised
            // linear/Hertz dashpot (a requested restitution gives one); the
            // tangential dashpot 2 ratio sqrt(m* k_t).
            Field::Mass => {
                c.normal_model == DC_NORMAL_TSUJI
                    || c.damping_kind == DC_DAMPING_RESTITUTION
                    || (self.friction() && c.tangential_damping_ratio > 0.0)
            }
        }
    }
}

#[derive(Clone, Copy, Debug)]
enum Field {
    Mass,
    Radius,
    Young,
    Shear,
    Friction,
}

const FIELDS: [Field; 5] = [Field::Mass, Field::Radius, Field::Young, Field::Shear, Field::Friction];

impl Field {
    fn name(self) -> &'static str {
        match self {
            Field::Mass => "effective_mass",
            Field::Radius => "effective_radius",
            Field::Young => "effective_young",
            Field::Shear => "effective_shear",
            Field::Friction => "friction",
        }
    }
    fn set(self, p: &mut dc_pair, v: f64) {
        match self {
            Field::Mass => p.effective_mass = v,
            Field::Radius => p.effective_radius = v,
            Field::Young => p.effective_young = v,
            Field::Shear => p.effective_shear = v,
            Field::Friction => p.friction = v,
        }
    }
}

/// Every composition: 3 normal models × their damping kinds (restitution,
/// none, and for linear/Hertz a physical coefficient) × none / linear /
/// Mindlin tangential (with and without a tangential dashpot) × both
/// separation criteria.
fn kinds() -> Vec<Kind> {
    let mut out = Vec::new();
    for (normal, nname) in [
        (DC_NORMAL_LINEAR, "linear"),
        (DC_NORMAL_HERTZ, "hertz"),
        (DC_NORMAL_TSUJI, "tsuji"),
    ] {
        let mut dampings = vec![
            (DC_DAMPING_RESTITUTION, 0.5, "e=0.5"),
            (DC_DAMPING_NONE, 0.0, "elastic"),
        ];
        if normal != DC_NORMAL_TSUJI {
            dampings.push((DC_DAMPING_COEFFICIENT, 0.3, "q=0.3"));
        }
        for (damping_kind, damping_value, dname) in dampings {
            for (tangential, tname) in [
                (DC_TANGENTIAL_NONE, "frictionless"),
                (DC_TANGENTIAL_LINEAR, "linear-t"),
                (DC_TANGENTIAL_MINDLIN, "mindlin"),
            ] {
                let ratios: &[f64] = if tangential == DC_TANGENTIAL_NONE {
                    &[0.0]
                } else {
                    &[0.0, 0.3]
                };
                for &ratio in ratios {
                    for (separation, sname) in [(DC_SEPARATION_OVERLAP, "overlap"), (DC_SEPARATION_FORCE, "force")] {
                        out.push(Kind {
                            name: format!("{nname} {dname} {tname} ratio={ratio} {sname}"),
                            config: dc_law_config {
                                normal_model: normal,
                                separation,
                                damping_kind,
                                tangential_model: tangential,
                                damping_value,
                                normal_stiffness: if normal == DC_NORMAL_LINEAR { 1e3 } else { 0.0 },
                                reference_speed: if normal == DC_NORMAL_HERTZ { 1.0 } else { 0.0 },
                                tangential_stiffness: if tangential == DC_TANGENTIAL_LINEAR { 1e3 } else { 0.0 },
                                tangential_damping_ratio: ratio,
                                contact_time: 0.0,
                                tangential_restitution: 0.0,
                                integration: 0,
                                tangential_increment: 0,
                            },
                        });
                    }
                }
            }
        }
    }
    out
}

// Unit normal n (j → i) and a unit tangent t ⊥ n; the bodies approach at
// 0.2 m/s and slip at 0.05 m/s.
const DT: f64 = 1e-5;

fn contact(overlap: f64) -> dc_contact {
    contact_along_n(overlap, 0.2, 0.05, DT)
}

/// The state of a contact 5 steps into a loading (overlap 2, 4, ..., 10 µm):
/// engaged, and with friction a tangential spring force.
fn loaded_state(law: &Handle, k: &Kind, p: &dc_pair) -> dc_contact_state {
    let mut s = dc_contact_state::default();
    for i in 1..=5 {
        let mut f = garbage_force();
        let mut err = error();
        let st = unsafe { dc_law_evaluate(law.0, p, &contact(2e-6 * i as f64), &mut s, &mut f, &mut err) };
        assert_eq!(st, DC_OK, "{}: {}", k.name, message(&err));
        assert_ne!(f.flags & DC_FLAG_ENGAGED, 0, "{}: not engaged", k.name);
    }
    if k.friction() {
        assert!(s.tangential_force.norm() > 0.0, "{}: no tangential history", k.name);
    }
    s
}

/// The probe: the next step of the loading.
fn probe() -> dc_contact {
    contact(1.2e-5)
}

/// Evaluates `c` from `start`; returns (status, message, state, force).
fn evaluate(
    law: &Handle,
    p: &dc_pair,
    c: &dc_contact,
    start: &dc_contact_state,
) -> (i32, String, dc_contact_state, dc_force) {
    let mut s = *start;
    let mut f = garbage_force();
    let mut err = error();
    let st = unsafe { dc_law_evaluate(law.0, p, c, &mut s, &mut f, &mut err) };
    (st, message(&err), s, f)
}

/// A refused call: DC_INVALID_ARGUMENT, a message naming `name` and the
/// range, the state bitwise as it was, the force zeroed.
fn assert_refused(what: &str, r: &(i32, String, dc_contact_state, dc_force), start: &dc_contact_state, name: &str) {
    let (st, msg, s, f) = r;
    assert_eq!(*st, DC_INVALID_ARGUMENT, "{what}: status {st}, message {msg:?}");
    assert!(
        msg.contains(name) && msg.contains("is invalid: allowed range"),
        "{what}: message {msg:?} does not name {name} and its range"
    );
    assert_eq!(bits(s), bits(start), "{what}: the state changed");
    assert_eq!(
        force_bits(f),
        force_bits(&dc_force::default()),
        "{what}: force not zeroed"
    );
}

/// Bad contacts: (description, contact, name the message must contain).
fn bad_contacts() -> Vec<(String, dc_contact, String)> {
    let mut out = Vec::new();
    let bad = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    for x in bad {
        out.push((
            format!("overlap {x}"),
            dc_contact { overlap: x, ..probe() },
            "overlap".into(),
        ));
    }
    for x in bad.into_iter().chain([-1e-6, -f64::MIN_POSITIVE]) {
        out.push((format!("dt {x}"), dc_contact { dt: x, ..probe() }, "dt".into()));
    }
    for k in 0..3 {
        for x in bad {
            let mut c = probe();
            c.relative_velocity[k] = x;
            out.push((format!("velocity[{k}] {x}"), c, format!("relative_velocity[{k}]")));
        }
    }
    for scale in [1.01, 0.99, 1.0 + 1e-5, 0.5, 0.0] {
        let mut c = probe();
        c.normal *= scale;
        out.push((format!("normal × {scale}"), c, "|normal|".into()));
    }
    for x in bad {
        let mut c = probe();
        c.normal[1] = x;
        out.push((format!("normal[1] {x}"), c, "|normal|".into()));
    }
    out
}

#[test]
fn bad_contact_inputs_leave_the_state_and_are_named_for_every_law() {
    let kinds = kinds();
    assert_eq!(kinds.len(), 8 * 5 * 2, "compositions");
    let p = glass_pair();
    let mut refused = 0;
    for k in &kinds {
        let law = Handle::new(&k.config, &k.name);
        let start = loaded_state(&law, k, &p);
        // The probe itself is valid and, with friction, advances the state:
        // the refusals below leave a state the call would have changed.
        let (st, msg, s, f) = evaluate(&law, &p, &probe(), &start);
        assert_eq!(st, DC_OK, "{}: {msg}", k.name);
        assert_ne!(f.flags & DC_FLAG_ENGAGED, 0, "{}", k.name);
        if k.friction() {
            assert_ne!(
                bits(&s),
                bits(&start),
                "{}: the probe does not change the state",
                k.name
            );
        }
        for (what, c, name) in bad_contacts() {
            let r = evaluate(&law, &p, &c, &start);
            assert_refused(&format!("{}, {what}", k.name), &r, &start, &name);
            refused += 1;
        }
    }
    assert_eq!(refused, kinds.len() * bad_contacts().len());
}

#[test]
fn a_normal_is_only_read_in_contact() {
    // overlap <= 0: no contact, the state is reset whatever the normal.
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        let p = glass_pair();
        let start = loaded_state(&law, &k, &p);
        let mut c = contact(-1e-6);
        c.normal[0] = f64::NAN;
        let (st, msg, s, f) = evaluate(&law, &p, &c, &start);
        assert_eq!(st, DC_OK, "{}: {msg}", k.name);
        assert_eq!(bits(&s), [0; 3], "{}", k.name);
        assert_eq!(force_bits(&f), force_bits(&dc_force::default()), "{}", k.name);
    }
}

#[test]
fn non_finite_pair_fields_fail_if_read_and_change_nothing_if_not() {
    let p = glass_pair();
    let mut read_cases = 0;
    let mut unread_cases = 0;
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        let start = loaded_state(&law, &k, &p);
        let valid = evaluate(&law, &p, &probe(), &start);
        assert_eq!(valid.0, DC_OK, "{}: {}", k.name, valid.1);
        for field in FIELDS {
            for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let mut bad = p;
                field.set(&mut bad, x);
                let what = format!("{}, {} = {x}", k.name, field.name());
                let r = evaluate(&law, &bad, &probe(), &start);
                if k.reads(field) {
                    assert_refused(&what, &r, &start, field.name());
                    read_cases += 1;
                } else {
                    // not read: the same result, bit for bit
                    assert_eq!(r.0, DC_OK, "{what}: {}", r.1);
                    assert_eq!(bits(&r.2), bits(&valid.2), "{what}: state");
                    assert_eq!(force_bits(&r.3), force_bits(&valid.3), "{what}: force");
                    unread_cases += 1;
                }
            }
        }
    }
    // both branches ran
    assert!(read_cases > 0 && unread_cases > 0, "{read_cases} / {unread_cases}");
}

#[test]
fn a_non_finite_tangential_state_is_named_and_kept() {
    let p = glass_pair();
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        let mut start = loaded_state(&law, &k, &p);
        start.tangential_force[2] = f64::NAN;
        let r = evaluate(&law, &p, &probe(), &start);
        if k.friction() {
            assert_refused(&k.name, &r, &start, "state.tangential_force");
        } else {
            // a frictionless law does not read the state in contact
            assert_eq!(r.0, DC_OK, "{}: {}", k.name, r.1);
            assert_eq!(bits(&r.2), bits(&start), "{}", k.name);
        }
    }
}

#[test]
fn pair_check_checks_what_the_law_reads_and_only_that() {
    let p = glass_pair();
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        let mut err = error();
        assert_eq!(unsafe { dc_pair_check(law.0, &p, &mut err) }, DC_OK, "{}", k.name);
        for field in FIELDS {
            // 0 is a valid friction coefficient
            let bad: &[f64] = match field {
                Field::Friction => &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.5, -f64::MIN_POSITIVE],
                _ => &[f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 0.0, -1.0],
            };
            for &x in bad {
                let mut q = p;
                field.set(&mut q, x);
                let mut err = error();
                let st = unsafe { dc_pair_check(law.0, &q, &mut err) };
                let msg = message(&err);
                let what = format!("{}, {} = {x}", k.name, field.name());
                if k.reads(field) {
                    assert_eq!(st, DC_INVALID_ARGUMENT, "{what}: {msg}");
                    let range = if matches!(field, Field::Friction) {
                        "[0, inf)"
                    } else {
                        "(0, inf)"
                    };
                    assert!(
                        msg.starts_with(&format!("{} = ", field.name()))
                            && msg.contains(range)
                            && msg.contains(", for the "),
                        "{what}: {msg}"
                    );
                } else {
                    assert_eq!(st, DC_OK, "{what}: {msg}");
                    assert_eq!(msg, "", "{what}");
                }
            }
        }
        // a friction coefficient of zero is fine for every law
        let mut q = p;
        q.friction = 0.0;
        assert_eq!(unsafe { dc_pair_check(law.0, &q, &mut err) }, DC_OK, "{}", k.name);
    }
}

#[test]
fn pair_check_and_stable_timestep_need_their_pointers_and_m_star() {
    let k = &kinds()[0];
    let law = Handle::new(&k.config, &k.name);
    let p = glass_pair();
    let mut err = error();
    assert_eq!(unsafe { dc_pair_check(null(), &p, &mut err) }, DC_NULL_POINTER);
    assert!(message(&err).contains("law"));
    assert_eq!(unsafe { dc_pair_check(law.0, null(), &mut err) }, DC_NULL_POINTER);
    assert!(message(&err).contains("pair"));
    // an elastic frictionless linear law reads nothing of the pair, but its
    // stable time step is in m*
    let elastic = kinds()
        .into_iter()
        .find(|k| {
            k.config.normal_model == DC_NORMAL_LINEAR
                && k.config.damping_kind == DC_DAMPING_NONE
                && k.config.tangential_model == DC_TANGENTIAL_NONE
        })
        .unwrap();
    let law = Handle::new(&elastic.config, &elastic.name);
    let mut q = p;
    q.effective_mass = 0.0;
    q.effective_young = -1.0;
    assert_eq!(
        unsafe { dc_pair_check(law.0, &q, &mut err) },
        DC_OK,
        "{}",
        message(&err)
    );
    let mut dt = -1.0;
    let st = unsafe { dc_law_stable_timestep(law.0, &q, 1.0, &mut dt, &mut err) };
    assert_eq!(st, DC_INVALID_ARGUMENT);
    assert!(message(&err).starts_with("effective_mass = 0"), "{}", message(&err));
    q.effective_mass = p.effective_mass;
    let st = unsafe { dc_law_stable_timestep(law.0, &q, 1.0, &mut dt, &mut err) };
    assert_eq!(st, DC_OK, "{}", message(&err));
    assert!(dt > 0.0 && dt.is_finite());
}

#[test]
fn batches_stop_at_the_bad_contact_and_leave_it_and_the_rest_alone() {
    let p = glass_pair();
    const LEN: usize = 5;
    const BAD: usize = 2;
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        let start = loaded_state(&law, &k, &p);
        let single = evaluate(&law, &p, &probe(), &start);
        assert_eq!(single.0, DC_OK);
        // one shared pair, a non-finite dt in contact BAD; then one pair per
        // contact with a non-finite field the law reads in pair BAD
        let mut cases: Vec<(Vec<dc_pair>, Vec<dc_contact>, &str)> = Vec::new();
        let mut cs = vec![probe(); LEN];
        cs[BAD].dt = f64::NAN;
        cases.push((vec![p], cs, "dt"));
        if let Some(field) = FIELDS.iter().find(|f| k.reads(**f)) {
            let mut ps = vec![p; LEN];
            field.set(&mut ps[BAD], f64::NAN);
            cases.push((ps, vec![probe(); LEN], field.name()));
        }
        for (pairs, contacts, name) in cases {
            let pair_per_contact = usize::from(pairs.len() > 1);
            let mut states = vec![start; LEN];
            let mut forces = vec![garbage_force(); LEN];
            let mut done = 99usize;
            let mut err = error();
            let st = unsafe {
                dc_law_evaluate_batch(
                    law.0,
                    LEN,
                    pairs.as_ptr(),
                    pair_per_contact,
                    contacts.as_ptr(),
                    states.as_mut_ptr(),
                    forces.as_mut_ptr(),
                    &mut done,
                    &mut err,
                )
            };
            let msg = message(&err);
            let what = format!("{} batch, bad {name}", k.name);
            assert_eq!(st, DC_INVALID_ARGUMENT, "{what}: {msg}");
            assert_eq!(done, BAD, "{what}");
            assert!(
                msg.starts_with(&format!("contact {BAD}: {name} = ")) && msg.contains("allowed range"),
                "{what}: {msg}"
            );
            for i in 0..BAD {
                assert_eq!(bits(&states[i]), bits(&single.2), "{what}: state {i}");
                assert_eq!(force_bits(&forces[i]), force_bits(&single.3), "{what}: force {i}");
            }
            for (i, s) in states.iter().enumerate().skip(BAD) {
                assert_eq!(bits(s), bits(&start), "{what}: state {i} changed");
            }
            assert_eq!(force_bits(&forces[BAD]), force_bits(&dc_force::default()), "{what}");
            for (i, f) in forces.iter().enumerate().skip(BAD + 1) {
                assert_eq!(force_bits(f), force_bits(&garbage_force()), "{what}: force {i} written");
            }
        }
    }
}

#[test]
fn pair_from_spheres_refuses_bad_bodies_and_friction_and_writes_nothing() {
    let r = 0.005;
    let m = 1e-3;
    let good = [5e6, 0.45, r, m, 6e6, 0.3, r, m, 0.5];
    let names = [
        "young_i",
        "poisson_i",
        "radius_i",
        "mass_i",
        "young_j",
        "poisson_j",
        "radius_j",
        "mass_j",
        "friction",
    ];
    let call = |a: &[f64; 9], out: &mut dc_pair, err: &mut dc_error| unsafe {
        dc_pair_from_spheres(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8], out, err)
    };
    let nan = f64::NAN;
    let inf = f64::INFINITY;
    let mut cases: Vec<([f64; 9], &str, &str)> = Vec::new();
    for side in [0, 4] {
        for x in [-5e6, 0.0, nan, inf, -inf] {
            let mut a = good;
            a[side] = x;
            cases.push((a, names[side], "(0, inf)"));
        }
        for x in [0.7, -1.0, -1.5, nan] {
            let mut a = good;
            a[side + 1] = x;
            cases.push((a, names[side + 1], "(-1, 0.5]"));
        }
        for slot in [2, 3] {
            for x in [-1.0, 0.0, nan, -inf] {
                let mut a = good;
                a[side + slot] = x;
                cases.push((a, names[side + slot], "(0, inf]"));
            }
        }
    }
    for x in [-0.5, nan, inf, -inf] {
        let mut a = good;
        a[8] = x;
        cases.push((a, "friction", "[0, inf)"));
    }
    // two walls
    let mut a = good;
    a[2] = inf;
    a[6] = inf;
    cases.push((a, "radius_i", "when radius_j is infinite"));
    let mut a = good;
    a[3] = inf;
    a[7] = inf;
    cases.push((a, "mass_i", "when mass_j is infinite"));
    // valid bodies whose E* underflows to 0
    let mut a = good;
    a[0] = 1e-320;
    a[4] = 1e-320;
    cases.push((a, "effective_young", "(0, inf)"));
    for (a, name, range) in cases {
        let mut out = sentinel_pair();
        let mut err = error();
        let st = call(&a, &mut out, &mut err);
        let msg = message(&err);
        assert_eq!(st, DC_INVALID_ARGUMENT, "{a:?}: {msg}");
        assert!(
            msg.starts_with(&format!("{name} = ")) && msg.contains(range),
            "{a:?}: {msg} should name {name} and {range}"
        );
        assert_eq!(out, sentinel_pair(), "{a:?}: pair written on failure");
    }
    // the valid pair passes dc_pair_check for every law
    let mut out = sentinel_pair();
    let mut err = error();
    assert_eq!(call(&good, &mut out, &mut err), DC_OK, "{}", message(&err));
    for k in kinds() {
        let law = Handle::new(&k.config, &k.name);
        assert_eq!(unsafe { dc_pair_check(law.0, &out, &mut err) }, DC_OK, "{}", k.name);
    }
}
