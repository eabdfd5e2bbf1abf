#![allow(clippy::needless_range_loop)] // index loops mirror the equations of motion per body
//! Per-contact behaviour of the composed laws: first-touch force (paper
//! eq. 5), separation criteria, the re-approach rule, state handling, input
//! errors, and dense 1D scenes (resting stack, squeezed sphere).

use demcontact::law::{FLAG_ENGAGED, FLAG_RELEASED, FLAG_SLIDING};
use demcontact::{Contact, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use nalgebra::Vector3;

fn pair() -> Pair {
    Pair {
        effective_mass: 1.0,
        effective_radius: 1.0,
        effective_young: 0.75, // k = 4/3 E* sqrt(R*) = 1
        effective_shear: 0.3,
        friction: 0.5,
    }
}

/// Contact along z with overlap d and approach speed `rate` (δ' > 0).
fn contact(d: f64, rate: f64) -> Contact {
    Contact {
        overlap: d,
        normal: Vector3::z(),
        relative_velocity: Vector3::new(0.0, 0.0, -rate),
        dt: 1e-3,
    }
}

fn law(model: NormalModel, sep: Separation, damping: DampingSpec) -> Law {
    Law::new(&LawConfig::new(model, sep, damping).with_stiffness(1.0)).unwrap()
}

#[test]
fn linear_dashpot_force_jumps_at_first_touch_eq5() {
    // Normalised: φ(0) = 2a with ξ'(0) = 1 (m* = k = v0 = 1).
    let a = 0.3;
    let l = law(NormalModel::Linear, Separation::Overlap, DampingSpec::Normalised(a));
    let f = l
        .evaluate(&pair(), &contact(1e-300, 1.0), &mut ContactState::default())
        .unwrap();
    assert!((f.normal_force - 2.0 * a).abs() < 1e-15);
    // Tsuji starts from zero.
    let t = law(NormalModel::Tsuji, Separation::Overlap, DampingSpec::Normalised(1.0));
    let f = t
        .evaluate(&pair(), &contact(1e-300, 1.0), &mut ContactState::default())
        .unwrap();
    assert!(f.normal_force.abs() < 1e-70);
}

#[test]
fn overlap_criterion_allows_attraction_force_criterion_releases() {
    // Unloading fast at small overlap: k x + q x' < 0.
    let over = law(NormalModel::Linear, Separation::Overlap, DampingSpec::Normalised(0.5));
    let mut s = ContactState::default();
    let f = over.evaluate(&pair(), &contact(0.01, -1.0), &mut s).unwrap();
    assert!(f.normal_force < 0.0 && f.flags & FLAG_ENGAGED != 0);
    assert!((f.force.z - f.normal_force).abs() < 1e-15);

    let force = law(NormalModel::Linear, Separation::Force, DampingSpec::Normalised(0.5));
    let mut s = ContactState::default();
    let f = force.evaluate(&pair(), &contact(0.01, -1.0), &mut s).unwrap();
    assert_eq!(f.normal_force, 0.0);
    assert_eq!(f.force, Vector3::zeros());
    assert_eq!(f.flags, FLAG_RELEASED);
    assert_eq!(s, ContactState::default());
}

#[test]
fn force_criterion_is_memoryless_and_continuous_on_re_approach() {
    // F_n = max(0, F_s(δ) + F_d(δ, δ')) (docs/physics.md, "Separation").
    let l = law(NormalModel::Tsuji, Separation::Force, DampingSpec::Normalised(2.0));
    let p = pair();
    let phi = |d: f64, v: f64| d.powf(1.5) + 2.0 * d.powf(0.25) * v;
    let mut s = ContactState::default();
    // Released at δ = 0.2 while separating fast, and still at δ = 0.15.
    let f = l.evaluate(&p, &contact(0.2, -5.0), &mut s).unwrap();
    assert_eq!(f.flags, FLAG_RELEASED);
    let f = l.evaluate(&p, &contact(0.15, -1.0), &mut s).unwrap();
    assert_eq!((f.flags, f.normal_force), (FLAG_RELEASED, 0.0));
    // Approaching again at the same overlap: the full law on δ, the same
    // force as a fresh contact with the same kinematics (no memory).
    let f = l.evaluate(&p, &contact(0.15, 0.1), &mut s).unwrap();
    let fresh = l
        .evaluate(&p, &contact(0.15, 0.1), &mut ContactState::default())
        .unwrap();
    assert_eq!(f, fresh);
    assert_eq!(f.flags & FLAG_ENGAGED, FLAG_ENGAGED);
    let expect = phi(0.15, 0.1);
    assert!(
        (f.normal_force - expect).abs() < 1e-14 * expect,
        "{} vs {expect}",
        f.normal_force
    );
    // No jump: just past the rate where F_s + F_d = 0 the force is tiny.
    let v0 = -0.15f64.powf(1.5) / (2.0 * 0.15f64.powf(0.25));
    let f = l.evaluate(&p, &contact(0.15, v0 + 1e-9), &mut s).unwrap();
    assert!(f.normal_force >= 0.0 && f.normal_force < 1e-8, "{}", f.normal_force);
    // δ ≤ 0 ends the contact and resets the state.
    let f = l.evaluate(&p, &contact(-1e-9, -1.0), &mut s).unwrap();
    assert_eq!(f.flags, 0);
    assert_eq!(s, ContactState::default());
}

#[test]
fn frictionless_law_leaves_history_alone_and_mindlin_slides() {
    let p = pair();
    let l = law(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(0.5));
    let mut s = ContactState::default();
    let mut c = contact(0.1, 0.0);
    c.relative_velocity = Vector3::new(3.0, 0.0, 0.0);
    let f = l.evaluate(&p, &c, &mut s).unwrap();
    assert_eq!(s.tangential_force, Vector3::zeros());
    assert_eq!(f.tangential_force, Vector3::zeros());

    let cfg = LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(0.5))
        .with_tangential(TangentialModel::Mindlin, 0.0);
    let m = Law::new(&cfg).unwrap();
    let mut s = ContactState::default();
    let mut sliding = false;
    for _ in 0..2000 {
        let f = m.evaluate(&p, &c, &mut s).unwrap();
        assert!(f.tangential_force.norm() <= p.friction * f.normal_force * (1.0 + 1e-14));
        assert!(f.tangential_force.x <= 0.0, "friction opposes sliding");
        sliding |= f.flags & FLAG_SLIDING != 0;
    }
    assert!(sliding);
}

#[test]
fn bad_inputs_are_named() {
    let l = law(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(0.5));
    let p = pair();
    let mut s = ContactState::default();
    let err = l.evaluate(&p, &contact(f64::NAN, 1.0), &mut s).unwrap_err().to_string();
    assert!(err.contains("overlap"), "{err}");
    let mut c = contact(0.1, 1.0);
    c.normal = Vector3::new(0.0, 0.0, 2.0);
    assert!(l.evaluate(&p, &c, &mut s).unwrap_err().to_string().contains("normal"));
    let mut c = contact(0.1, 1.0);
    c.relative_velocity.z = f64::NAN;
    let err = l.evaluate(&p, &c, &mut s).unwrap_err().to_string();
    assert!(err.contains("relative_velocity"), "{err}");
    let bad = Pair {
        effective_mass: -1.0,
        ..p
    };
    let err = l.evaluate(&bad, &contact(0.1, 1.0), &mut s).unwrap_err().to_string();
    assert!(err.contains("effective_mass"), "{err}");

    for (cfg, name) in [
        (
            LawConfig::new(NormalModel::Linear, Separation::Force, DampingSpec::Restitution(0.5)),
            "normal_stiffness",
        ),
        (
            LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(1.2)),
            "restitution",
        ),
        (
            LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Normalised(-1.0)),
            "damping",
        ),
        (
            LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Coefficient(1.0)),
            "damping_coefficient = 1 is not used by normal_model tsuji",
        ),
        (
            LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::None)
                .with_tangential(TangentialModel::Linear { stiffness: f64::NAN }, 0.0),
            "tangential_stiffness",
        ),
    ] {
        let err = Law::new(&cfg).unwrap_err().to_string();
        assert!(err.contains(name), "{name}: {err}");
    }
}

/// Bodies on the z axis (index 0 lowest), resting on a wall at z = 0,
/// integrated with the hosts' leapfrog through Law::evaluate.
struct Column {
    z: Vec<f64>,
    v: Vec<f64>,
    radius: f64,
    mass: f64,
    states: Vec<ContactState>,
}

impl Column {
    /// Contact forces on each body (+z up) and the overlaps.
    fn forces(&mut self, law: &Law, pair_ww: &Pair, pair_pp: &Pair, dt: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.z.len();
        let mut f = vec![0.0; n];
        let mut overlaps = vec![0.0; n];
        // Wall contact (i = body 0, j = wall, normal +z).
        let c = Contact {
            overlap: self.radius - self.z[0],
            normal: Vector3::z(),
            relative_velocity: Vector3::new(0.0, 0.0, self.v[0]),
            dt,
        };
        overlaps[0] = c.overlap;
        f[0] += law.evaluate(pair_ww, &c, &mut self.states[0]).unwrap().force.z;
        for k in 1..n {
            // i = upper body k, j = lower body k−1, normal +z.
            let c = Contact {
                overlap: 2.0 * self.radius - (self.z[k] - self.z[k - 1]),
                normal: Vector3::z(),
                relative_velocity: Vector3::new(0.0, 0.0, self.v[k] - self.v[k - 1]),
                dt,
            };
            overlaps[k] = c.overlap;
            let fz = law.evaluate(pair_pp, &c, &mut self.states[k]).unwrap().force.z;
            f[k] += fz;
            f[k - 1] -= fz;
        }
        (f, overlaps)
    }
}

#[test]
fn resting_stack_settles_without_pass_through_force_criterion() {
    // Three glass beads (r = 2 mm) dropped onto a wall with gravity:
    // force separation, Tsuji, e = 0.3.
    let (r, rho, e_mod, nu) = (0.002, 2500.0, 5e6, 0.45);
    let bead = demcontact::Body::sphere(e_mod, nu, r, rho);
    let pp = Pair::from_bodies(&bead, &bead, 0.0).unwrap();
    let pw = Pair::from_bodies(&bead, &demcontact::Body::wall(e_mod, nu), 0.0).unwrap();
    let law = Law::new(&LawConfig::new(
        NormalModel::Tsuji,
        Separation::Force,
        DampingSpec::Restitution(0.3),
    ))
    .unwrap();
    let g = 9.81;
    let dt = 0.02 * law.stable_timestep(&pw, 1.0).unwrap();
    let mut col = Column {
        z: vec![r + 1e-4, 3.0 * r + 3e-4, 5.0 * r + 6e-4],
        v: vec![0.0; 3],
        radius: r,
        mass: bead.mass,
        states: vec![ContactState::default(); 3],
    };
    let steps = (0.6 / dt) as usize;
    let mut max_overlap: f64 = 0.0;
    let (mut f, _) = col.forces(&law, &pw, &pp, dt);
    for step in 0..steps {
        for k in 0..3 {
            col.v[k] += dt * (f[k] / col.mass - g);
            col.z[k] += dt * col.v[k];
        }
        let (nf, ov) = col.forces(&law, &pw, &pp, dt);
        f = nf;
        if step > steps / 10 {
            max_overlap = ov.iter().cloned().fold(max_overlap, f64::max);
        }
        assert!(col.z.iter().chain(col.v.iter()).all(|x| x.is_finite()));
        assert!(
            col.z[0] > 0.0 && col.z[1] > col.z[0] && col.z[2] > col.z[1],
            "pass-through at step {step}"
        );
    }
    // At rest: the wall carries 3 weights, the contacts above 2 and 1.
    let w = col.mass * g;
    let (f_wall, f_mid, f_top) = (
        f[0] + f[1] + f[2], // total contact force on the column = wall reaction
        f[1] + f[2],
        f[2],
    );
    for (got, want) in [(f_wall, 3.0 * w), (f_mid, 2.0 * w), (f_top, w)] {
        assert!((got - want).abs() < 1e-6 * want, "{got} vs {want}");
    }
    assert!(col.v.iter().all(|v| v.abs() < 1e-6), "{:?}", col.v);
    // Overlaps stay small against the radius (Hertz at 3 weights is ~1e-6 m).
    assert!(max_overlap < 1e-3 * r * 100.0, "max overlap {max_overlap}");
}

#[test]
fn squeezed_sphere_keeps_momentum_and_no_pass_through() {
    // Two outer spheres hit a middle one from both sides at once.
    let (r, m) = (0.01, 1e-2);
    let bead = demcontact::Body {
        young: 1e7,
        poisson: 0.3,
        radius: r,
        mass: m,
    };
    let pp = Pair::from_bodies(&bead, &bead, 0.0).unwrap();
    for sep in [Separation::Force, Separation::Overlap] {
        let law = Law::new(&LawConfig::new(NormalModel::Tsuji, sep, DampingSpec::Restitution(0.5))).unwrap();
        let dt = 0.01 * law.stable_timestep(&pp, 2.0).unwrap();
        let mut z = [0.0, 2.0 * r + 1e-5, 4.0 * r + 2e-5];
        let mut v = [1.0, 0.0, -1.0];
        let mut s = [ContactState::default(); 2];
        let p0: f64 = v.iter().sum::<f64>() * m;
        for _ in 0..200_000 {
            let mut f = [0.0; 3];
            for k in 0..2 {
                let c = Contact {
                    overlap: 2.0 * r - (z[k + 1] - z[k]),
                    normal: Vector3::z(),
                    relative_velocity: Vector3::new(0.0, 0.0, v[k + 1] - v[k]),
                    dt,
                };
                let fz = law.evaluate(&pp, &c, &mut s[k]).unwrap().force.z;
                f[k + 1] += fz;
                f[k] -= fz;
                assert!(c.overlap < r, "pass-through");
            }
            for k in 0..3 {
                v[k] += dt * f[k] / m;
                z[k] += dt * v[k];
            }
        }
        let p1: f64 = v.iter().sum::<f64>() * m;
        assert!((p1 - p0).abs() < 1e-12, "momentum {p0} -> {p1}");
        let ke: f64 = v.iter().map(|v| 0.5 * m * v * v).sum();
        assert!(ke <= 0.5 * m * 2.0 * (1.0 + 1e-9), "energy must not grow: {ke}");
        assert!(v[0] < 0.0 && v[2] > 0.0, "outer spheres rebound: {v:?}");
    }
}

/// A law of parameter values: linear normal spring k = 1e5 N/m, elastic,
/// linear tangential spring given by `tangential` (with friction 0.5), and
/// the normal model `normal`.
fn ratio_law(normal: &str, tangential: &[(demcontact::parameter::Parameter, f64)]) -> Result<Law, demcontact::Error> {
    use demcontact::parameter::{id, set_name, Values};
    let mut v = Values::new();
    set_name(&mut v, id::NORMAL_MODEL, normal).unwrap();
    set_name(&mut v, id::TANGENTIAL_MODEL, "linear").unwrap();
    v.set(id::RESTITUTION, 1.0).set(id::FRICTION, 0.5);
    if normal == "linear" {
        v.set(id::NORMAL_STIFFNESS, 1e5);
    }
    for (p, x) in tangential {
        v.set(*p, *x);
    }
    Law::from_values(&v)
}

fn rule_of(e: &demcontact::Error) -> demcontact::parameter::RuleError {
    match e {
        demcontact::Error::Rule { error, .. } => *error,
        other => panic!("not a rule error: {other}"),
    }
}

/// `tangential_stiffness_ratio` κ gives the linear tangential spring
/// k_t = κ k_n of the linear normal spring (docs/physics.md, "Tangential
/// spring"): the law of κ = 0.25 with k_n = 1e5 is the law of
/// tangential_stiffness = 25000, bit for bit over a loading, sliding and
/// unloading path (κ k_n is exact in binary here: no rounding).
#[test]
fn a_tangential_stiffness_ratio_is_the_spring_of_its_product() {
    use demcontact::parameter::id;
    let by_ratio = ratio_law("linear", &[(id::TANGENTIAL_STIFFNESS_RATIO, 0.25)]).unwrap();
    let by_value = ratio_law("linear", &[(id::TANGENTIAL_STIFFNESS, 25000.0)]).unwrap();
    assert_eq!(by_ratio.tangential(), by_value.tangential());
    let p = Pair {
        effective_mass: 0.01,
        effective_radius: 0.005,
        effective_young: 0.0,
        effective_shear: 0.0,
        friction: 0.5,
    };
    let (mut a, mut b) = (ContactState::default(), ContactState::default());
    let mut slid = false;
    for k in 0..400 {
        let t = k as f64 * 1e-5;
        let c = Contact {
            overlap: 1e-4 * (std::f64::consts::PI * t / 4e-3).sin().max(0.0) + 1e-9,
            normal: Vector3::z(),
            relative_velocity: Vector3::new(0.3 * (t * 900.0).cos(), 0.1, -0.01),
            dt: 1e-5,
        };
        let fa = by_ratio.evaluate(&p, &c, &mut a).unwrap();
        let fb = by_value.evaluate(&p, &c, &mut b).unwrap();
        assert_eq!(fa, fb, "step {k}");
        assert_eq!(a, b, "step {k}");
        slid |= fa.flags & FLAG_SLIDING != 0;
    }
    assert!(slid, "the path never reached the Coulomb limit");
    // the control: another ratio is another spring
    let other = ratio_law("linear", &[(id::TANGENTIAL_STIFFNESS_RATIO, 0.5)]).unwrap();
    assert_ne!(other.tangential(), by_value.tangential());
}

/// The ratio's rules are its table row's and its read's: a range of
/// (0, inf), one of the three ways to set the linear tangential spring, a
/// normal stiffness to multiply (a Hertz spring has none), not read by the
/// Mindlin spring; each refusal names the parameter in the host's words.
#[test]
fn a_tangential_stiffness_ratio_is_refused_where_it_cannot_act() {
    use demcontact::parameter::words::Dialect;
    use demcontact::parameter::{id, set_name, Host, Rule, Values};
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = ratio_law("linear", &[(id::TANGENTIAL_STIFFNESS_RATIO, bad)]).unwrap_err();
        let r = rule_of(&e);
        assert_eq!(
            (r.parameter, r.rule),
            (id::TANGENTIAL_STIFFNESS_RATIO, Rule::Range),
            "{bad}: {e}"
        );
    }
    let e = ratio_law(
        "linear",
        &[
            (id::TANGENTIAL_STIFFNESS_RATIO, 0.25),
            (id::TANGENTIAL_STIFFNESS, 25000.0),
        ],
    )
    .unwrap_err();
    assert_eq!(rule_of(&e).rule, Rule::Conflict, "{e}");
    // a Hertz normal spring has no constant k_n to multiply
    let e = ratio_law("hertz", &[(id::TANGENTIAL_STIFFNESS_RATIO, 0.25)]).unwrap_err();
    let r = rule_of(&e);
    assert_eq!(
        (r.parameter, r.rule, r.other),
        (
            id::TANGENTIAL_STIFFNESS_RATIO,
            Rule::Requires,
            Some(id::NORMAL_STIFFNESS)
        ),
        "{e}"
    );
    let m = Dialect::of_host(Host::Lammps).rule(&r);
    assert_eq!(
        m,
        "tangential_stiffness_ratio = 0.25 needs stiffness, which law linear takes (not law hertz)"
    );
    let m = Dialect::of_host(Host::Yade).rule(&r);
    assert_eq!(m, "ksRatio = 0.25 needs kn, which law='linear' takes (not law='hertz')");
    // the Mindlin spring does not read it
    let mut v = Values::new();
    set_name(&mut v, id::NORMAL_MODEL, "hertz").unwrap();
    set_name(&mut v, id::TANGENTIAL_MODEL, "mindlin").unwrap();
    v.set(id::RESTITUTION, 1.0)
        .set(id::FRICTION, 0.5)
        .set(id::TANGENTIAL_STIFFNESS_RATIO, 0.25);
    let e = Law::from_values(&v).unwrap_err();
    assert_eq!(
        (rule_of(&e).parameter, rule_of(&e).rule),
        (id::TANGENTIAL_STIFFNESS_RATIO, Rule::NotUsed),
        "{e}"
    );
}

/// With tangential_increment drift_mean, the tangential dashpot reads the slip velocity extrapolated to the step's
/// time, v + (v − v_prev)/2 (docs/physics.md, "Order in dt"), v_prev the
/// state's last slip velocity rotated into this step's tangent plane; v itself
/// on a fresh contact's first step. The spring's increment keeps v. A failed
/// step leaves the state as it was, a contact that ends resets it, and an
/// undamped law leaves the new field (and, in point mode, `previous_reach`)
/// at zero.
#[test]
fn tangential_dashpot_reads_the_slip_velocity_at_the_step_time() {
    let p = pair();
    let (kt, ratio, dt) = (300.0, 0.3, 1e-3);
    let gamma = 2.0 * ratio * (p.effective_mass * kt).sqrt();
    for integration in [demcontact::Integration::Point, demcontact::Integration::StepAverage] {
        let config = |ratio: f64| {
            LawConfig::new(NormalModel::Hertz, Separation::Overlap, DampingSpec::None)
                .with_stiffness(1.0)
                .with_tangential(TangentialModel::Linear { stiffness: kt }, ratio)
                .with_integration(integration)
                .with_tangential_increment(demcontact::TangentialIncrement::DriftMean)
        };
        let l = Law::new(&config(ratio)).unwrap();
        let at = |v: Vector3<f64>, normal: Vector3<f64>| Contact {
            overlap: 0.5,
            normal,
            relative_velocity: v,
            dt,
        };
        // F_n = 0.5^1.5 = 0.354, μ F_n = 0.18: the slip stays far below it
        let (v1, v2) = (Vector3::new(1e-3, 2e-3, 0.0), Vector3::new(3e-3, -1e-3, 0.0));
        let mut s = ContactState::default();
        let f1 = l.evaluate(&p, &at(v1, Vector3::z()), &mut s).unwrap();
        let spring1 = -v1 * (kt * dt);
        assert!(
            (f1.tangential_force - (spring1 - v1 * gamma)).norm() < 1e-15,
            "{integration:?}: {f1:?}"
        );
        assert_eq!(s.previous_slip_velocity, v1);
        assert!(s.previous_reach != 0.0);
        let before = s;
        let f2 = l.evaluate(&p, &at(v2, Vector3::z()), &mut s).unwrap();
        let spring2 = spring1 - v2 * (kt * dt);
        let expected = spring2 - (v2 + (v2 - v1) * 0.5) * gamma;
        assert!(
            (f2.tangential_force - expected).norm() < 1e-15,
            "{integration:?}: {f2:?}"
        );
        assert!((s.tangential_force - spring2).norm() < 1e-15);
        // a failed step (non-unit normal) writes nothing
        let mut failed = s;
        assert!(l.evaluate(&p, &at(v2, Vector3::z() * 2.0), &mut failed).is_err());
        assert_eq!(failed, s);
        // the frame turns by 90° after the first step (normal z to y): the
        // stored v1 and spring force are projected onto the new tangent
        // plane and keep their length, as the spring force always is
        let mut turned = before;
        let v3 = Vector3::new(1e-3, 0.0, 1e-3);
        let f3 = l.evaluate(&p, &at(v3, Vector3::y()), &mut turned).unwrap();
        let mut previous = v1 - Vector3::y() * v1.y;
        previous *= v1.norm() / previous.norm();
        let spring = {
            let mut f = spring1 - Vector3::y() * spring1.y;
            f *= spring1.norm() / f.norm();
            f
        };
        let expected = spring - v3 * (kt * dt) - (v3 + (v3 - previous) * 0.5) * gamma;
        assert!(
            (f3.tangential_force - expected).norm() < 1e-15,
            "{integration:?}: {f3:?} vs {expected:?}"
        );
        // the contact ends: fresh again
        l.evaluate(
            &p,
            &Contact {
                overlap: -0.1,
                ..at(v2, Vector3::z())
            },
            &mut s,
        )
        .unwrap();
        assert_eq!(s, ContactState::default());
        // undamped: the new field is never written
        let u = Law::new(&config(0.0)).unwrap();
        let mut s = ContactState::default();
        for v in [v1, v2] {
            u.evaluate(&p, &at(v, Vector3::z()), &mut s).unwrap();
        }
        assert_eq!(s.previous_slip_velocity, Vector3::zeros());
        if integration == demcontact::Integration::Point {
            assert_eq!(s.previous_reach, 0.0);
        }
    }
}

/// The extrapolated tangential dashpot's stability limit under the leapfrog
/// (`law::leapfrog_limit` with twice the dashpot, docs/physics.md, "Order in
/// dt"): a slip degree of freedom of mass m* on the core's linear tangential
/// spring (k_t = 300 N/m, at a fixed overlap, sticking) decays at 0.98 of
/// h = 2/(sqrt(w² + g²) + g) and grows at 1.02 of it, below the limit of the
/// dashpot at v_{n−1/2}, 2/(sqrt(w² + g²/4) + g/2).
#[test]
fn extrapolated_tangential_dashpot_is_stable_below_its_jury_limit() {
    let mut p = pair();
    p.friction = 1e9; // sticking throughout (|v| < 1, F_t < 1e3 N)
    let kt = 300.0;
    for ratio in [0.1, 0.3, 1.0, 3.0] {
        for integration in [demcontact::Integration::Point, demcontact::Integration::StepAverage] {
            let config = LawConfig::new(NormalModel::Hertz, Separation::Overlap, DampingSpec::None)
                .with_stiffness(1.0)
                .with_tangential(TangentialModel::Linear { stiffness: kt }, ratio)
                .with_integration(integration)
                .with_tangential_increment(demcontact::TangentialIncrement::DriftMean);
            let l = Law::new(&config).unwrap();
            let w2 = kt / p.effective_mass;
            let g = 2.0 * ratio * w2.sqrt();
            let limit = demcontact::law::leapfrog_limit(w2, 2.0 * g);
            assert!(limit < demcontact::law::leapfrog_limit(w2, g));
            let amplitude = |h: f64| {
                let mut s = ContactState::default();
                let mut v = 1e-3;
                for _ in 0..4000 {
                    let c = Contact {
                        overlap: 0.5,
                        normal: Vector3::z(),
                        relative_velocity: Vector3::new(v, 0.0, 0.0),
                        dt: h,
                    };
                    let f = l.evaluate(&p, &c, &mut s).unwrap();
                    assert_eq!(f.flags & FLAG_SLIDING, 0);
                    v += h * f.tangential_force.x / p.effective_mass;
                    if v.abs() > 1.0 {
                        break; // grown 1000-fold
                    }
                }
                v.abs() / 1e-3
            };
            let (below, above) = (amplitude(0.98 * limit), amplitude(1.02 * limit));
            assert!(
                below < 1.0 && above > 1e3,
                "ratio {ratio} {integration:?}: amplitude {below:e} at 0.98 of the limit, {above:e} at 1.02"
            );
        }
    }
}
