#![allow(clippy::needless_range_loop)] // index loops mirror the bodies of a column
//! Loaded contacts (docs/physics.md, "Separation" and "Loaded
//! contacts"): contacts that stay loaded, are confined or re-approach over
//! many cycles, integrated with the hosts' leapfrog by `demcontact_analysis::scene`.
//!
//! - The ratchet: a bead pressed on a wall by P (1 + 0.95 sin ωt). Neither
//!   criterion of the law sinks (late peak overlap ≤ 3 δ_s), the old
//!   reference-overlap rule does; the results do not depend on dt; the linear
//!   law under the overlap criterion is the leapfrog's exact steady state;
//!   the same scene through the C ABI gives the core's numbers bit for bit.
//! - The kicked prestress: a bead squeezed between two walls and kicked
//!   comes back to rest with its preload.
//! - At rest (a stack on a wall under gravity, a sphere squeezed between two
//!   fixed spheres and loaded): the contact forces are the loads, the
//!   overlaps the closed-form static overlaps.
//!
//! Material of the ratchet case: glass-like beads, R = 2 mm, E = 5 MPa, ν = 0.45,
//! ρ = 2500 kg/m³, on a wall of the same material.

use demcontact::ffi::{
    dc_contact, dc_error, dc_law, dc_law_config, dc_law_config_default, dc_law_evaluate, dc_law_free, dc_law_new,
    dc_pair, dc_pair_from_spheres, DC_DAMPING_RESTITUTION, DC_FLAG_RELEASED, DC_NORMAL_LINEAR, DC_NORMAL_TSUJI, DC_OK,
    DC_SEPARATION_FORCE, DC_SEPARATION_OVERLAP,
};
use demcontact::{
    Body, ContactForce, ContactState, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation,
};
use demcontact_analysis::scene::{
    cyclic_load_on_wall, kicked_prestress, static_overlap, tangent_stiffness, Column, CyclicLoad, CyclicResult, Load,
    Member, Prestress, Rule,
};
use nalgebra::{Complex, Vector3};
use std::f64::consts::PI;

const G: f64 = 9.81;
const SEPARATIONS: [Separation; 2] = [Separation::Overlap, Separation::Force];

fn bead() -> Body {
    Body::sphere(5e6, 0.45, 0.002, 2500.0)
}

fn wall_pair() -> Pair {
    Pair::from_bodies(&bead(), &Body::wall(5e6, 0.45), 0.0).unwrap()
}

fn bead_pair() -> Pair {
    Pair::from_bodies(&bead(), &bead(), 0.0).unwrap()
}

/// Hertz spring constant k = 4/3 E* sqrt(R*) (Hertz 1882; paper eq. 6).
fn hertz_constant(p: &Pair) -> f64 {
    4.0 / 3.0 * p.effective_young * p.effective_radius.sqrt()
}

/// Steady load of the ratchet: P = 100 m g.
fn ratchet_load() -> f64 {
    100.0 * bead().mass * G
}

/// Linear stiffness of the ratchet case: the Hertz secant stiffness k = P/δ_s at the
/// steady load, δ_s = (P/k_H)^{2/3} (the Hertz spring's closed form).
fn linear_stiffness() -> f64 {
    let p = ratchet_load();
    p / (p / hertz_constant(&wall_pair())).powf(2.0 / 3.0)
}

/// Closed-form static overlap under `force`: F/k (linear), (F/k)^{2/3} (Hertz spring).
fn closed_static_overlap(model: NormalModel, pair: &Pair, force: f64) -> f64 {
    match model {
        NormalModel::Linear => force / linear_stiffness(),
        NormalModel::Hertz | NormalModel::Tsuji | NormalModel::Viscoelastic => {
            (force / hertz_constant(pair)).powf(2.0 / 3.0)
        }
    }
}

/// A law with restitution `e` calibrated for its own criterion (the linear
/// law with [`linear_stiffness`], the Hertz dashpot met at 0.1 m/s).
fn law(model: NormalModel, sep: Separation, e: f64) -> Law {
    let cfg = LawConfig::new(model, sep, DampingSpec::Restitution(e))
        .with_stiffness(linear_stiffness())
        .with_reference_speed(0.1);
    Law::new(&cfg).unwrap()
}

/// The two laws of the ratchet and their load frequency ω/ω0:
/// Tsuji at 0.5 ω0, linear at resonance.
const RATCHET_LAWS: [(NormalModel, f64); 2] = [(NormalModel::Tsuji, 0.5), (NormalModel::Linear, 1.0)];

fn ratchet_load_case(frequency_ratio: f64, steps_per_period: usize) -> CyclicLoad {
    CyclicLoad {
        mean_load: ratchet_load(),
        amplitude: 0.95,
        frequency_ratio,
        cycles: 200,
        steps_per_period,
    }
}

/// The ratchet with e = 0.1.
fn ratchet(model: NormalModel, sep: Separation, rule: Rule, ratio: f64, steps_per_period: usize) -> CyclicResult {
    cyclic_load_on_wall(
        &law(model, sep, 0.1),
        &wall_pair(),
        &ratchet_load_case(ratio, steps_per_period),
        rule,
    )
    .unwrap()
}

/// Largest overlap over cycles [from, to), over δ_s.
fn window_max(r: &CyclicResult, from: usize, to: usize) -> f64 {
    r.max_overlap_per_cycle[from..to].iter().fold(0.0f64, |a, &b| a.max(b)) / r.static_overlap
}

#[test]
fn static_overlap_is_the_closed_form() {
    // Bisection to the last bit of the law's own F_s against (F/k)^{2/3} or
    // F/k: both within a few ulp of the root (F_s is κx with κ from one
    // square root, powf is within 1 ulp), so 8 ulp ≈ 1.8e-15.
    let pw = wall_pair();
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        let l = law(model, Separation::Force, 0.5);
        for f in [1e-9, 1e-4, ratchet_load(), 10.0] {
            let got = static_overlap(&l, &pw, f).unwrap();
            let want = closed_static_overlap(model, &pw, f);
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON * want,
                "{model:?} F = {f}: {got:e} vs {want:e}"
            );
        }
    }
}

#[test]
fn ratchet_cycles_are_whole_load_periods() {
    // Each recorded cycle must be one load period 2π/ω, also when
    // steps_per_period/ratio is not an integer (200/0.3 = 666.7), else the
    // per-cycle record drifts against the load.
    for ratio in [0.3, 0.5, 0.7, 1.0, 1.3] {
        let r = cyclic_load_on_wall(
            &law(NormalModel::Tsuji, Separation::Force, 0.1),
            &wall_pair(),
            &CyclicLoad {
                cycles: 3,
                ..ratchet_load_case(ratio, 200)
            },
            Rule::Law,
        )
        .unwrap();
        let steps = 2.0 * PI / (ratio * r.natural_frequency) / r.dt;
        assert!(
            (steps - steps.round()).abs() < 1e-9 && (steps.round() - 200.0 / ratio).abs() <= 0.5,
            "ratio {ratio}: {steps} steps per load cycle"
        );
    }
}

/// The bound on the maximum overlap. A contact without memory under a load that peaks
/// at 1.95 P responds like a damped oscillator about δ_s: for the linear law
/// (damping ratio a, paper eq. 2) the steady peak is
/// δ_s (1 + 0.95/sqrt((1 − r²)² + (2ar)²)), r = ω/ω0, which is 1.80 δ_s at
/// resonance for a = 0.59 (e = 0.1, overlap calibration) and at most
/// 1 + 0.95/(2a sqrt(1 − a²)) = 2.0 δ_s at any frequency (a = 1.24 of the
/// force calibration: at most 1.95 δ_s). The Hertz spring stiffens under
/// load (quasi-static peak 1.95^{2/3} δ_s = 1.56 δ_s). 3 δ_s leaves room
/// for the nonlinearity of the release and of the Hertz spring, and is 30
/// times below what the old rule reaches.
const RATCHET_BOUND: f64 = 3.0;

#[test]
fn cyclic_load_does_not_ratchet_and_the_old_rule_does() {
    for (model, ratio) in RATCHET_LAWS {
        for sep in SEPARATIONS {
            let r = ratchet(model, sep, Rule::Law, ratio, 200);
            let late = r.late_max_ratio(20);
            assert!(late <= RATCHET_BOUND, "{model:?} {sep:?}: {late} δ_s");
            // No memory builds up: the late peaks are those of cycles 80–100
            // (the transient decays as exp(−ζ ω0 t), gone after a few cycles).
            let mid = window_max(&r, 80, 100);
            assert!(
                (late - mid).abs() <= 1e-9 * late,
                "{model:?} {sep:?}: {mid} then {late}"
            );
        }
        // The old rule (δ_r kept from the release, re-engage on δ − δ_r)
        // sinks past the bound and is still sinking at the end.
        let old = ratchet(model, Separation::Force, Rule::ReferenceOverlap, ratio, 200);
        let late = old.late_max_ratio(20);
        assert!(late > RATCHET_BOUND, "{model:?} old rule: {late} δ_s");
        let (c100, c199) = (old.max_overlap_per_cycle[100], old.max_overlap_per_cycle[199]);
        assert!(
            c199 > c100,
            "{model:?} old rule: cycle 100 {c100:e}, cycle 199 {c199:e}"
        );
    }
}

#[test]
fn ratchet_does_not_depend_on_dt() {
    // The hosts' leapfrog is first order here: the dashpot sees v_{n−1/2},
    // half a step late. For the linear response that perturbs the
    // denominator k − mω² + iqω by qω²h/2, at most ωh/2 of its modulus
    // (≥ qω), so the peak changes by ≤ ω0 h/2 = π/N relatively between N
    // and 2N steps per period 2π/ω0 (ω ≤ ω0 here). The same bound is asked
    // of the nonlinear cases and of the old rule: a dt artefact would not
    // meet it.
    let n = 200;
    for (model, ratio) in RATCHET_LAWS {
        for (sep, rule) in [
            (Separation::Overlap, Rule::Law),
            (Separation::Force, Rule::Law),
            (Separation::Force, Rule::ReferenceOverlap),
        ] {
            let coarse = ratchet(model, sep, rule, ratio, n).late_max_ratio(20);
            let fine = ratchet(model, sep, rule, ratio, 2 * n).late_max_ratio(20);
            let tol = PI / n as f64;
            assert!(
                (coarse - fine).abs() <= tol * fine,
                "{model:?} {sep:?} {rule:?}: {coarse} (N = {n}) vs {fine} (N = {})",
                2 * n
            );
        }
    }
}

#[test]
fn linear_overlap_criterion_is_the_leapfrogs_exact_steady_state() {
    // Under the overlap criterion the linear law is F = kδ + qδ' at every
    // overlap (δ stays > 0), so the scene is the linear difference equation
    // of the hosts' scheme (force from δ_n and u_{n−1/2} = δ'):
    //   (δ_{n+1} − 2δ_n + δ_{n−1})/h² = (L_n − kδ_n − q(δ_n − δ_{n−1})/h)/m,
    // L_n = P + AP sin(ωnh). Its steady state is δ_n = P/k + Re(X z^n),
    // z = e^{iωh}, X = −iAP/(m D), D = (z − 2 + 1/z)/h² + k/m + q(1 − 1/z)/(mh).
    for n in [100, 200, 400] {
        let l = law(NormalModel::Linear, Separation::Overlap, 0.1);
        let pw = wall_pair();
        let load = ratchet_load_case(1.0, n);
        let r = cyclic_load_on_wall(&l, &pw, &load, Rule::Law).unwrap();
        let (k, m, p, amp) = (linear_stiffness(), pw.effective_mass, load.mean_load, load.amplitude);
        let a = l.normalised_damping().unwrap();
        let q = 2.0 * a * (m * k).sqrt(); // paper eq. 2
        let h = r.dt;
        let w = load.frequency_ratio * r.natural_frequency;
        let z = Complex::new(0.0, w * h).exp();
        let one = Complex::new(1.0, 0.0);
        let d = (z - 2.0 + one / z) / (h * h) + k / m + (one - one / z) * (q / (m * h));
        let x = Complex::new(0.0, -amp * p / m) / d;
        // Samples recorded: δ after each step, n = 1..cycles·N_c.
        let per_cycle = (2.0 * PI / (w * h)).round() as usize;
        let total = load.cycles * per_cycle;
        let predicted = ((total - 20 * per_cycle + 1)..=total)
            .map(|j| p / k + (x * z.powu(j as u32)).re)
            .fold(f64::NEG_INFINITY, f64::max)
            / r.static_overlap;
        // Tolerance: the transient has decayed by exp(−a ω0 t) ≈ e^{−600};
        // the scene's time is a running sum of dt, whose rounding shifts the
        // load phase by at most ω Σ n ε h ≈ 3e-9 rad after 4e4 steps.
        let got = r.late_max_ratio(20);
        assert!(
            (got - predicted).abs() <= 1e-8 * predicted,
            "N = {n}: {got} vs {predicted}"
        );
        // And the continuous limit, 1 + A/(2a) at resonance, within the
        // first-order bound ωh/2 of the response plus the sampling of the
        // peak (1 − cos(π/N_c)).
        let continuous = 1.0 + amp / (2.0 * a);
        let bound = (w * h / 2.0 + 1.0 - (PI / per_cycle as f64).cos()) * (continuous - 1.0);
        assert!(
            (got - continuous).abs() <= bound,
            "N = {n}: {got} vs {continuous} ± {bound}"
        );
    }
}

/// The ratchet through `dc_pair_from_spheres`, `dc_law_new` and
/// `dc_law_evaluate`, with the arithmetic of `scene::Column::step` (load at
/// t_n, force from δ_n and v_{n−1/2}, v += dt F/m, z += dt v), on the dt,
/// ω0 and δ_s of the core's run. Returns the per-cycle peak overlaps and
/// how many steps the contact was force-released.
fn ratchet_through_c_abi(cfg: &dc_law_config, load: &CyclicLoad, core: &CyclicResult) -> (Vec<f64>, usize) {
    let b = bead();
    let mut err = dc_error::EMPTY;
    let mut pair = dc_pair {
        effective_mass: 0.0,
        effective_radius: 0.0,
        effective_young: 0.0,
        effective_shear: 0.0,
        friction: 0.0,
    };
    let mut handle: *mut dc_law = std::ptr::null_mut();
    // SAFETY: every pointer is to a live local; the handle is freed below.
    unsafe {
        let s = dc_pair_from_spheres(
            b.young,
            b.poisson,
            b.radius,
            b.mass,
            5e6,
            0.45,
            f64::INFINITY,
            f64::INFINITY,
            0.0,
            &mut pair,
            &mut err,
        );
        assert_eq!(s, DC_OK);
        assert_eq!(dc_law_new(cfg, &mut handle, &mut err), DC_OK);
    }
    let (r, m, dt) = (pair.effective_radius, pair.effective_mass, core.dt);
    let omega = load.frequency_ratio * core.natural_frequency;
    let (mean, amplitude) = (-load.mean_load, -load.amplitude * load.mean_load);
    let per_cycle = (load.steps_per_period as f64 / load.frequency_ratio).round() as usize;
    let (mut z, mut v, mut t) = (r - core.static_overlap, 0.0, 0.0);
    let mut state = ContactState::default();
    let mut force = ContactForce::default();
    let mut maxima = Vec::new();
    let mut released = 0;
    for _ in 0..load.cycles {
        let mut peak = f64::NEG_INFINITY;
        for _ in 0..per_cycle {
            // i = bead (upper), j = wall at z = 0: δ = r − z, n = +z, v_i − v_j = v.
            let contact = dc_contact {
                overlap: r - z,
                normal: Vector3::z(),
                relative_velocity: Vector3::new(0.0, 0.0, v),
                dt,
            };
            // SAFETY: as above.
            let s = unsafe { dc_law_evaluate(handle, &pair, &contact, &mut state, &mut force, &mut err) };
            assert_eq!(s, DC_OK);
            if force.flags & DC_FLAG_RELEASED != 0 {
                released += 1;
            }
            let f = mean + amplitude * (omega * t).sin() + force.force.z;
            v += dt * f / m;
            z += dt * v;
            t += dt;
            peak = peak.max(r - z);
        }
        maxima.push(peak);
    }
    // SAFETY: created by dc_law_new above, freed once.
    unsafe { dc_law_free(handle) };
    (maxima, released)
}

#[test]
fn ratchet_through_the_c_abi_matches_the_core() {
    for (model, c_model, ratio) in [
        (NormalModel::Tsuji, DC_NORMAL_TSUJI, 0.5),
        (NormalModel::Linear, DC_NORMAL_LINEAR, 1.0),
    ] {
        for (sep, c_sep) in [
            (Separation::Overlap, DC_SEPARATION_OVERLAP),
            (Separation::Force, DC_SEPARATION_FORCE),
        ] {
            let mut cfg = std::mem::MaybeUninit::<dc_law_config>::uninit();
            // SAFETY: dc_law_config_default writes every field.
            let mut cfg = unsafe {
                dc_law_config_default(cfg.as_mut_ptr());
                cfg.assume_init()
            };
            cfg.normal_model = c_model;
            cfg.separation = c_sep;
            cfg.damping_kind = DC_DAMPING_RESTITUTION;
            cfg.damping_value = 0.1;
            cfg.normal_stiffness = linear_stiffness();
            let load = ratchet_load_case(ratio, 200);
            let core = ratchet(model, sep, Rule::Law, ratio, 200);
            let (maxima, released) = ratchet_through_c_abi(&cfg, &load, &core);
            // The same law code on the same inputs in the same order: the
            // same doubles.
            assert_eq!(maxima, core.max_overlap_per_cycle, "{model:?} {sep:?}");
            let ds = closed_static_overlap(model, &wall_pair(), load.mean_load);
            let late = maxima[180..].iter().fold(0.0f64, |a, &b| a.max(b)) / ds;
            assert!(late <= RATCHET_BOUND, "{model:?} {sep:?} through the C ABI: {late} δ_s");
            // The force criterion's release path is what is exercised: the
            // contact is force-free for part of each cycle; the overlap
            // criterion never releases.
            match sep {
                Separation::Force => assert!(released >= load.cycles, "{model:?}: released {released} steps"),
                Separation::Overlap => assert_eq!(released, 0, "{model:?}"),
            }
        }
    }
}

#[test]
fn kicked_prestress_keeps_the_preload() {
    // A bead squeezed between two walls (overlap 1e-6 m each side) and
    // kicked along the line. At rest the bead must be where both contacts
    // balance, F_s(δ_1) = F_s(δ_2) with δ_1 + δ_2 = 2 δ_p: δ_1 = δ_2 = δ_p,
    // the preload, whatever happened during the kick, unless the rule
    // remembers something. Round-off: δ_p is r − z with z ≈ r = 2 mm, one
    // ulp of z is 4e-13 δ_p, so 1e-10 is far above it (and implies the
    // required ≥ 0.99). At rest: after 200 periods the speed is at its
    // round-off floor, a fraction of an ulp of z per step (≈ 3e-14 m/s),
    // below 1e-9 of the kick.
    let pw = wall_pair();
    for model in [NormalModel::Tsuji, NormalModel::Linear] {
        for e in [0.1, 0.5] {
            for kick in [0.01, 0.1] {
                let case = Prestress {
                    preload_overlap: 1e-6,
                    kick,
                    periods: 200,
                    steps_per_period: 200,
                };
                for sep in SEPARATIONS {
                    let r = kicked_prestress(&law(model, sep, e), &pw, &case, Rule::Law).unwrap();
                    let what = format!("{model:?} {sep:?} e = {e} kick {kick}");
                    // The kick releases one contact at once (F_s − F_d < 0):
                    // the release path is what is tested.
                    assert!(law(model, sep, e).normal_force(&pw, 1e-6, -kick) < 0.0, "{what}");
                    for f in r.final_forces {
                        assert!(f >= 0.99 * r.preload, "{what}: {f} of {}", r.preload);
                        assert!((f / r.preload - 1.0).abs() <= 1e-10, "{what}: {}", f / r.preload);
                    }
                    assert!(r.final_speed <= 1e-9 * kick, "{what}: speed {}", r.final_speed);
                }
                if e == 0.1 && kick == 0.01 {
                    // The lost-preload case: the old rule ends with δ_r > 0 kept
                    // from a release and loses most of the preload.
                    let old = kicked_prestress(&law(model, Separation::Force, e), &pw, &case, Rule::ReferenceOverlap)
                        .unwrap();
                    let kept = old.final_forces[0] / old.preload;
                    assert!(kept < 0.99, "{model:?} old rule keeps {kept} of the preload");
                }
            }
        }
    }
}

/// Steps `col` until it is at rest, at most `max_steps`: every free body's
/// speed moves it by less than 4 ulp of its position per step (the
/// overlaps no longer change), and its velocity changes by less than
/// 1e-13 `force_scale` dt/m per step. By the update m (v_{n+1/2} − v_{n−1/2})
/// = dt × (sum of the forces on the body), the net force on each body is
/// then below 1e-13 `force_scale`. Returns the steps taken.
fn settle(col: &mut Column, dt: f64, force_scale: f64, max_steps: usize) -> usize {
    for step in 1..=max_steps {
        let before: Vec<f64> = col.members.iter().map(|m| m.v).collect();
        col.step(dt).unwrap();
        let rest = col.members.iter().zip(&before).all(|(m, &v0)| {
            m.fixed
                || ((m.v - v0).abs() * m.mass / dt <= 1e-13 * force_scale
                    && m.v.abs() * dt <= 4.0 * f64::EPSILON * m.z.abs())
        });
        if rest && step > 1 {
            return step;
        }
    }
    panic!("not at rest after {max_steps} steps");
}

/// Laws of the rest tests: every model, both criteria, e = 0.5, point and
/// step-averaged (at rest the step average is the point force exactly:
/// docs/physics.md, "Step-averaged force").
fn rest_laws() -> Vec<(NormalModel, Separation, Law)> {
    let mut out = Vec::new();
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for sep in SEPARATIONS {
            let point = law(model, sep, 0.5);
            let averaged = Law::new(&point.config().with_integration(Integration::StepAverage)).unwrap();
            out.push((model, sep, point));
            out.push((model, sep, averaged));
        }
    }
    out
}

#[test]
fn resting_stack_carries_the_weights() {
    // Four beads on a wall under gravity (Load::Constant(−m g) on each),
    // released touching and at rest. At rest contact c (below bead c) carries
    // the weights above it, (4 − c) m g: by the settle criterion each bead's
    // net force is below 1e-13 m g, so each contact force is its load to
    // 4e-13 plus a few ulp of the force sums: 1e-12 relative. Its overlap is
    // then the static overlap of that load, to the rounding of the
    // positions: a few ulp of z (z up to 14 mm) on δ.
    let b = bead();
    let (pw, pp) = (wall_pair(), bead_pair());
    let n = 4;
    let w = b.mass * G;
    for (model, sep, l) in rest_laws() {
        let mut members = vec![Member::wall(0.0)];
        for i in 0..n {
            let mut s = Member::sphere(b.radius, b.mass, b.radius * (1 + 2 * i) as f64);
            s.load = Load::Constant(-w);
            members.push(s);
        }
        let mut pairs = vec![pw];
        pairs.resize(n, pp);
        let mut col = Column::new(members, vec![l; n], pairs, Rule::Law).unwrap();
        // dt: 1/100 of the period of the stiffest contact (the wall's at
        // full load) with one bead: the chain's highest mode, below twice
        // that frequency, has ≥ 50 steps per period.
        let k = tangent_stiffness(&l, &pw, closed_static_overlap(model, &pw, n as f64 * w));
        let dt = 2.0 * PI / (k / b.mass).sqrt() / 100.0;
        let steps = settle(&mut col, dt, w, 1_000_000);
        let z_top = col.members[n].z;
        for c in 0..n {
            let load = (n - c) as f64 * w;
            let f = col.contacts[c].normal_force;
            let what = format!("{model:?} {sep:?} contact {c} after {steps} steps");
            assert!((f - load).abs() <= 1e-12 * load, "{what}: {f} vs {load}");
            let want = closed_static_overlap(model, &col.pairs[c], load);
            let got = col.overlap(c);
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON * z_top,
                "{what}: overlap {got:e} vs {want:e}"
            );
        }
    }
}

/// δ_1 of the squeezed sphere: F_s(δ_1) − F_s(2δ_p − δ_1) = W (both contacts
/// with the same pair), by bisection to the last bit on [δ_p, 2δ_p] (the
/// left side increases with δ_1).
fn squeezed_equilibrium(model: NormalModel, pair: &Pair, preload_overlap: f64, w: f64) -> f64 {
    let spring = |x: f64| match model {
        NormalModel::Linear => linear_stiffness() * x,
        _ => hertz_constant(pair) * x * x.sqrt(),
    };
    let g = |x: f64| spring(x) - spring(2.0 * preload_overlap - x) - w;
    let (mut lo, mut hi) = (preload_overlap, 2.0 * preload_overlap);
    assert!(g(lo) < 0.0 && g(hi) > 0.0);
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        if g(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
}

#[test]
fn squeezed_sphere_carries_its_load() {
    // Fixed sphere, free sphere, fixed sphere, each contact pre-squeezed to
    // the overlap of a force 2W, and a load W = m g down on the middle one.
    // At rest: F_lower − F_upper = W, to 1e-13 (settle) of W plus the
    // rounding of two forces of about 2W: 1e-12 of the larger force; the
    // overlaps solve the equilibrium F_s(δ_1) − F_s(2δ_p − δ_1) = W, to a
    // few ulp of the positions (z up to 8 mm) and the creep `settle` allows.
    let b = bead();
    let pp = bead_pair();
    let w = b.mass * G;
    for (model, sep, l) in rest_laws() {
        let dp = closed_static_overlap(model, &pp, 2.0 * w);
        let fixed = |z: f64| Member {
            fixed: true,
            ..Member::sphere(b.radius, b.mass, z)
        };
        let mut middle = Member::sphere(b.radius, b.mass, 2.0 * b.radius - dp);
        middle.load = Load::Constant(-w);
        let members = vec![fixed(0.0), middle, fixed(4.0 * b.radius - 2.0 * dp)];
        let mut col = Column::new(members, vec![l; 2], vec![pp; 2], Rule::Law).unwrap();
        let k = tangent_stiffness(&l, &pp, 2.0 * dp);
        let dt = 2.0 * PI / (2.0 * k / b.mass).sqrt() / 100.0;
        let steps = settle(&mut col, dt, w, 1_000_000);
        let (lower, upper) = (col.contacts[0].normal_force, col.contacts[1].normal_force);
        let what = format!("{model:?} {sep:?} {:?} after {steps} steps", l.config().integration);
        assert!(
            (lower - upper - w).abs() <= 1e-12 * lower,
            "{what}: {lower} − {upper} vs {w}"
        );
        let want = squeezed_equilibrium(model, &pp, dp, w);
        let z_top = col.members[2].z;
        // At rest by `settle` the middle sphere may still creep by up to
        // 4 eps z per step, its two dashpots (viscosity c_v, exact: F_d is
        // linear in the rate) then holding a spring imbalance of up to
        // (c_v1 + c_v2) 4 eps z / dt, which displaces it from the equilibrium
        // by that over k1 + k2 (measured with the step average on Hertz: a
        // creep of 3 ulp per step, 1.8e-17 m).
        let (d1, d2) = (col.overlap(0), col.overlap(1));
        let viscosity = |x: f64| l.normal_force(&pp, x, 1.0) - l.normal_force(&pp, x, 0.0);
        let creep = 4.0 * f64::EPSILON * col.members[1].z / dt;
        let held =
            (viscosity(d1) + viscosity(d2)) * creep / (tangent_stiffness(&l, &pp, d1) + tangent_stiffness(&l, &pp, d2));
        for (got, want) in [(d1, want), (d2, 2.0 * dp - want)] {
            assert!(
                (got - want).abs() <= 8.0 * f64::EPSILON * z_top + held,
                "{what}: overlap {got:e} vs {want:e} (creep bound {held:e})"
            );
        }
    }
}
