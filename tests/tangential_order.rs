//! Order in dt of the tangential spring under the host scheme
//! (docs/physics.md, "Tangential spring", "Order in dt"): Chung & Ooi (2011,
//! Granular Matter 13:643) Test 4, an alumina sphere hitting a rigid plane
//! elastically at 3.9 m/s at incidence θ from the normal, with the Hertz and
//! Mindlin springs, against the continuous law solved without the host
//! scheme (`collision::oblique_reference`).

use demcontact::{
    Body, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation, TangentialIncrement, TangentialModel,
};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::oblique::{self, Oblique, SpherePair};
use demcontact_analysis::collision::oblique_reference::WallReference;
use nalgebra::Vector3;

/// Chung & Ooi's Test 4 sphere on a rigid plane: aluminium oxide, R = 2.5 mm,
/// E = 3.8e11 Pa, ν = 0.23, ρ = 4000 kg/m³, μ = 0.092. With a rigid plane
/// E* = E/(1 − ν²) and G* = G/(2 − ν) (Mindlin 1949), G = E/(2(1 + ν)).
fn alumina() -> Pair {
    let (e, nu, r, rho, mu) = (3.8e11, 0.23, 2.5e-3, 4000.0, 0.092);
    let m = rho * 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
    let g = e / (2.0 * (1.0 + nu));
    Pair {
        effective_mass: m,
        effective_radius: r,
        effective_young: e / (1.0 - nu * nu),
        effective_shear: g / (2.0 - nu),
        friction: mu,
    }
}

const SPEED: f64 = 3.9;
const PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];
const DIVISIONS: [f64; 4] = [30.0, 100.0, 300.0, 1000.0];

fn law(increment: TangentialIncrement, integration: Integration, damping_ratio: f64) -> Law {
    let config = LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
        .with_tangential(TangentialModel::Mindlin, damping_ratio)
        .with_integration(integration)
        .with_tangential_increment(increment);
    Law::new(&config).unwrap()
}

/// Test 4 at incidence `theta` [deg] without spin.
fn test4(law: Law, theta: f64) -> Oblique {
    let (s, c) = theta.to_radians().sin_cos();
    Oblique::new(
        law,
        alumina(),
        SPEED * c,
        Vector3::new(SPEED * s, 0.0, 0.0),
        Vector3::zeros(),
    )
    .unwrap()
}

/// e_t = c_out/c_in, c the tangential velocity of the contact point (Chung &
/// Ooi's tangential restitution).
fn tangential_restitution(o: &Oblique, v: &Vector3<f64>, w: &Vector3<f64>) -> f64 {
    o.contact_velocity(v, w).x / o.contact_velocity(&o.velocity, &o.spin).x
}

/// Worst errors over the touch phases at dt = t_c/`n` against the
/// reference: relative rebound spin, e_t of the contact point, e_t of the
/// centre (v_x out/in) and rebound angle atan(v_x/v_z) \[rad\].
#[derive(Debug, Clone, Copy, Default)]
struct Errors {
    spin: f64,
    et: f64,
    centre_et: f64,
    angle: f64,
}

fn worst(o: &Oblique, n: f64) -> Errors {
    let r = WallReference::solve(o, 2000).unwrap();
    let et_ref = tangential_restitution(o, &r.velocity, &r.spin);
    let angle = |v: &Vector3<f64>| (v.x / v.z).atan();
    let dt = r.contact_time / n;
    let mut e = Errors::default();
    for phase in PHASES {
        let gap = phase * o.normal_speed() * dt;
        let out = oblique::solve(o, &FixedStep { dt, initial_gap: gap }).unwrap();
        e.spin = e.spin.max((out.spin.y / r.spin.y - 1.0).abs());
        e.et =
            e.et.max((tangential_restitution(o, &out.velocity, &out.spin) - et_ref).abs());
        e.centre_et = e.centre_et.max(((out.velocity.x - r.velocity.x) / o.velocity.x).abs());
        e.angle = e.angle.max((angle(&out.velocity) - angle(&r.velocity)).abs());
    }
    e
}

/// Observed order from the first to the last division.
fn order(errors: &[Errors], field: fn(&Errors) -> f64) -> f64 {
    let (first, last) = (field(&errors[0]), field(&errors[errors.len() - 1]));
    (first / last).ln() / (DIVISIONS[DIVISIONS.len() - 1] / DIVISIONS[0]).ln()
}

fn errors(o: &Oblique) -> Vec<Errors> {
    DIVISIONS.iter().map(|&n| worst(o, n)).collect()
}

const ANGLES: [f64; 5] = [5.0, 10.0, 20.0, 30.0, 45.0];

/// The reference is converged far below the errors measured against it: 2000
/// and 4000 RK4 steps per phase agree to 1e-10 in spin and e_t (6e-12 at 5°).
#[test]
fn reference_is_converged() {
    for theta in ANGLES {
        let o = test4(law(TangentialIncrement::EndPoint, Integration::Point, 0.0), theta);
        let (a, b) = (
            WallReference::solve(&o, 2000).unwrap(),
            WallReference::solve(&o, 4000).unwrap(),
        );
        let spin = (a.spin.y / b.spin.y - 1.0).abs();
        let et =
            (tangential_restitution(&o, &a.velocity, &a.spin) - tangential_restitution(&o, &b.velocity, &b.spin)).abs();
        assert!(spin < 1e-10 && et < 1e-10, "θ = {theta}°: spin {spin:e}, e_t {et:e}");
    }
    // Sliding throughout (Ψ1 ≥ 4χ − 2/3, θ ≥ 30°), the reference meets the
    // closed forms of an elastic impact: e_t = 1 − λ μ 2/tan θ (λ = 7/2),
    // ω = (5/2) μ 2 v_n/R.
    let p = alumina();
    for theta in [45.0f64, 60.0, 80.0] {
        let o = test4(law(TangentialIncrement::EndPoint, Integration::Point, 0.0), theta);
        let r = WallReference::solve(&o, 2000).unwrap();
        let et = tangential_restitution(&o, &r.velocity, &r.spin);
        let vn = o.normal_speed();
        assert!(
            (et - (1.0 - 7.0 * p.friction * vn / o.velocity.x)).abs() < 1e-12,
            "θ = {theta}°: {et}"
        );
        let spin = 5.0 * p.friction * vn / p.effective_radius;
        assert!(
            (r.spin.y / spin - 1.0).abs() < 1e-12,
            "θ = {theta}°: {} vs {spin}",
            r.spin.y
        );
        assert_eq!(r.transitions, 0);
    }
}

/// The energy check of the end-point form (tests/tangential_energy.rs) for
/// the drift mean: elastic wall impacts gain no more energy than the
/// leapfrog's own error (ω dt)²/2, ω = 2/dt_stable of the undamped law, and
/// the tangential part (against the frictionless twin) none beyond it
/// either; the largest gain falls at least 4× when dt falls 4×. The same
/// with a damped spring (ratio 0.3): its dashpot reads the slip velocity
/// extrapolated to the step's time, which could in principle push energy in
/// (an extrapolated velocity can oppose the drift's); it must not.
#[test]
fn drift_mean_impacts_create_no_energy_beyond_the_integrator_error() {
    let glass = |nu: f64, mu: f64| {
        let bead = Body::sphere(5e6, nu, 0.002, 2500.0);
        Pair::from_bodies(&bead, &Body::wall(5e6, nu), mu).unwrap()
    };
    let pairs = [glass(0.22, 0.3), glass(0.45, 3.0), alumina()];
    for (tangential, ratio) in [
        (TangentialModel::Mindlin, 0.0),
        (TangentialModel::Linear { stiffness: 300.0 }, 0.0),
        (TangentialModel::Mindlin, 0.3),
        (TangentialModel::Linear { stiffness: 300.0 }, 0.3),
    ] {
        let config = |t: TangentialModel, ratio: f64| {
            LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
                .with_tangential(t, ratio)
                .with_tangential_increment(TangentialIncrement::DriftMean)
        };
        let l = Law::new(&config(tangential, ratio)).unwrap();
        let undamped = Law::new(&config(tangential, 0.0)).unwrap();
        let frictionless = Law::new(&config(TangentialModel::None, 0.0)).unwrap();
        let mut worst = [f64::NEG_INFINITY; 3];
        let mut worst_tangential = f64::NEG_INFINITY;
        for p in pairs {
            if tangential != TangentialModel::Mindlin && p == alumina() {
                continue; // 300 N/m is far below the alumina's normal stiffness
            }
            let tc = WallReference::solve(&Oblique::new(l, p, 1.0, Vector3::x(), Vector3::zeros()).unwrap(), 200)
                .unwrap()
                .contact_time;
            for (k, n) in [200.0, 400.0, 800.0].into_iter().enumerate() {
                let dt = tc / n;
                let w = 2.0 / undamped.stable_timestep(&p, 1.0).unwrap();
                let tol = 0.5 * (w * dt).powi(2);
                for theta in [0.0f64, 3.0, 5.0, 10.0, 15.0, 30.0, 45.0, 60.0, 85.0] {
                    for sy in [-2.0, -0.5, 0.0, 0.5, 1.0, 2.0] {
                        for sx in [0.0, 1.0] {
                            for phase in [0.0, 0.5] {
                                let vt = Vector3::new(theta.to_radians().tan(), 0.0, 0.0);
                                let spin = Vector3::new(sx, sy, 0.3) / p.effective_radius;
                                let o = Oblique::new(l, p, 1.0, vt, spin).unwrap();
                                let step = FixedStep {
                                    dt,
                                    initial_gap: phase * dt,
                                };
                                let out = oblique::solve(&o, &step).unwrap();
                                let gain = out.energy_after / out.energy_before - 1.0;
                                assert!(
                                    gain <= tol,
                                    "{tangential:?} ratio {ratio} θ {theta} spin ({sx}, {sy}) t_c/{n}: {gain:e} > {tol:e}"
                                );
                                let twin = oblique::solve(&Oblique { law: frictionless, ..o }, &step).unwrap();
                                let tangential_gain = (out.energy_after - twin.energy_after) / out.energy_before;
                                assert!(tangential_gain <= tol, "tangential part: {tangential_gain:e} > {tol:e}");
                                worst_tangential = worst_tangential.max(tangential_gain);
                                worst[k] = worst[k].max(gain);
                            }
                        }
                    }
                }
            }
        }
        println!(
            "{tangential:?} ratio {ratio}: largest energy gain at t_c/200, /400, /800: {:.3e} {:.3e} {:.3e}; of the \
             tangential part {worst_tangential:.3e}",
            worst[0], worst[1], worst[2]
        );
        assert!(worst[2] <= 0.25 * worst[0].max(0.0) + 1e-15, "{worst:?}");
    }
}

/// The drift-mean increment: second order at every angle of Test 4, in both
/// integration modes, and within the accuracy asked of it at 5°, where the
/// contact sticks from the touch (Ψ1 = κ tan θ = 0.83 < 1).
#[test]
fn drift_mean_is_second_order() {
    for integration in [Integration::Point, Integration::StepAverage] {
        for theta in ANGLES {
            let o = test4(law(TangentialIncrement::DriftMean, integration, 0.0), theta);
            let e = errors(&o);
            let (os, oe, oc, oa) = (
                order(&e, |e| e.spin),
                order(&e, |e| e.et),
                order(&e, |e| e.centre_et),
                order(&e, |e| e.angle),
            );
            let show = |f: fn(&Errors) -> f64| e.iter().map(|e| format!("{:.2e}", f(e))).collect::<Vec<_>>().join(" ");
            println!(
                "{integration:?} θ = {theta}°: spin {} ({os:.2}); e_t {} ({oe:.2}); centre e_t {} ({oc:.2}); angle {} ({oa:.2})",
                show(|e| e.spin),
                show(|e| e.et),
                show(|e| e.centre_et),
                show(|e| e.angle)
            );
            // The normal part alone (sliding throughout, θ ≥ 30°) converges at
            // order 2.5; the 1.7 asked leaves room for the round-off of the
            // t_c/1000 errors (1e-8 there, 1e-13 with the step average at 45°).
            for (what, o) in [("spin", os), ("e_t", oe), ("centre e_t", oc), ("angle", oa)] {
                assert!(o >= 1.7, "{integration:?} θ = {theta}°: order of {what} {o:.2}");
            }
            if theta == 5.0 {
                // measured 1.1e-2 and 1.1e-3 (point), 1.5e-2 and 1.3e-3 (step average)
                assert!(e[0].spin <= 2e-2 && e[1].spin <= 2e-3, "{integration:?}: {e:?}");
                // measured 1.5e-4 and 1.8e-4 of v_x, 5.2e-4 and 6.2e-4 of e_t
                assert!(e[1].centre_et <= 3e-4 && e[1].et <= 7e-4, "{integration:?}: {e:?}");
            }
        }
    }
}

/// The damped spring (damping ratios 0.1 and 0.3) is second order too: the
/// dashpot reads the slip velocity extrapolated to the step's time
/// (docs/physics.md, "Order in dt"). Reading the drift's velocity v_{n−1/2}
/// instead made it first order (measured, ratio 0.1 at 5°: spin errors
/// 1.14e-2 3.40e-3 1.10e-3 3.26e-4 at t_c/30 to t_c/1000, order 1.01; ratio
/// 0.3: order 0.95; first order at 5°, 10° and 20° in both modes).
#[test]
fn damped_drift_mean_is_second_order() {
    for integration in [Integration::Point, Integration::StepAverage] {
        for ratio in [0.1, 0.3] {
            for theta in ANGLES {
                let o = test4(law(TangentialIncrement::DriftMean, integration, ratio), theta);
                let e = errors(&o);
                let (os, oe) = (order(&e, |e| e.spin), order(&e, |e| e.et));
                let show =
                    |f: fn(&Errors) -> f64| e.iter().map(|e| format!("{:.2e}", f(e))).collect::<Vec<_>>().join(" ");
                println!(
                    "{integration:?} ratio {ratio} θ = {theta}°: spin {} ({os:.2}); e_t {} ({oe:.2})",
                    show(|e| e.spin),
                    show(|e| e.et)
                );
                for (what, o) in [("spin", os), ("e_t", oe)] {
                    assert!(
                        o >= 1.7,
                        "{integration:?} ratio {ratio} θ = {theta}°: order of {what} {o:.2}"
                    );
                }
                if theta == 5.0 {
                    // at t_c/100, measured: spin 6.1e-4 and 6.6e-4 (ratio 0.1,
                    // point and step average), 2.6e-4 and 2.2e-4 (0.3); e_t
                    // 5.0e-4, 5.4e-4, 2.6e-4, 2.2e-4. The dashpot at v_{n−1/2}
                    // gave spin errors of 3.4e-3 (0.1) and 1.8e-3 (0.3) there.
                    let bound = if ratio == 0.1 { 1e-3 } else { 5e-4 };
                    assert!(
                        e[1].spin <= bound && e[1].et <= bound,
                        "{integration:?} ratio {ratio}: {e:?}"
                    );
                }
            }
        }
    }
}

/// The end-point increment is first order at 5° (the test above would fail
/// on it): the error falls only 0.93 decades per decade of dt.
#[test]
fn end_point_is_first_order_at_small_incidence() {
    for integration in [Integration::Point, Integration::StepAverage] {
        let e = errors(&test4(law(TangentialIncrement::EndPoint, integration, 0.0), 5.0));
        let (os, oe) = (order(&e, |e| e.spin), order(&e, |e| e.et));
        assert!(os < 1.2 && oe < 1.2, "{integration:?}: orders {os:.2}, {oe:.2}");
        // at t_c/100: 4.5e-2 of the spin (drift mean: 1.1e-3)
        assert!(e[1].spin > 3e-2, "{e:?}");
    }
}

/// The default increment is the first-order form bit for bit: the grid's
/// hash was recorded with the crate as it was before the increment became a
/// choice, with R* and m* as R_i R_j/(R_i + R_j) (the one formula of the core
/// and the hosts, `pair::effective_radius`; the first recording used
/// 1/(1/R_i + 1/R_j), which differs in the last bits). The dashpot that
/// reads the slip velocity at the step's time comes with drift_mean only:
/// the end point's damped spring (ratio 0.3) is the first-order form too.
#[test]
fn end_point_increment_is_unchanged_bit_for_bit() {
    assert_eq!(LawConfig::default().tangential_increment, TangentialIncrement::EndPoint);
    assert_eq!(end_point_grid_hash(), 0x2e1b_5eac_1b6e_ac9f);
}

/// FNV-1a over the bits of every outcome of a grid of oblique impacts with
/// the default (end-point) increment: wall impacts and two-sphere impacts,
/// Mindlin and constant k_t, with and without dashpot, both integrations.
fn end_point_grid_hash() -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    let p = alumina();
    for integration in [Integration::Point, Integration::StepAverage] {
        for (model, ratio) in [
            (TangentialModel::Mindlin, 0.0),
            (TangentialModel::Mindlin, 0.3),
            (TangentialModel::Linear { stiffness: 2e6 }, 0.0),
        ] {
            let config = LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
                .with_tangential(model, ratio)
                .with_integration(integration);
            let law = Law::new(&config).unwrap();
            for theta in [3.0f64, 5.0, 10.0, 20.0, 45.0] {
                let (s, c) = theta.to_radians().sin_cos();
                let o = Oblique::new(
                    law,
                    p,
                    3.9 * c,
                    Vector3::new(3.9 * s, 0.5, 0.0),
                    Vector3::new(0.0, 0.0, 300.0),
                )
                .unwrap();
                for (n, phase) in [(30.0, 0.0), (100.0, 0.37), (300.0, 0.81)] {
                    let dt = 6.1e-6 / n;
                    let out = oblique::solve(
                        &o,
                        &FixedStep {
                            dt,
                            initial_gap: phase * 3.9 * c * dt,
                        },
                    )
                    .unwrap();
                    out.velocity.iter().chain(out.spin.iter()).for_each(|&x| eat(x));
                    eat(out.tangential_impulse.x);
                }
                let bi = Body::sphere(3.8e11, 0.23, 2.5e-3, 4000.0);
                let bj = Body::sphere(7e10, 0.25, 1.5e-3, 2500.0);
                let pair = SpherePair::new(
                    law,
                    (&bi, &bj),
                    0.3,
                    Vector3::new(0.0, 0.0, 1.0),
                    Vector3::new(3.9 * s, 0.2, -3.9 * c),
                    (Vector3::new(10.0, -50.0, 30.0), Vector3::new(0.0, 80.0, 0.0)),
                )
                .unwrap();
                let dt = 6.1e-6 / 100.0;
                let out = oblique::solve_pair(
                    &pair,
                    &FixedStep {
                        dt,
                        initial_gap: 0.4 * 3.9 * c * dt,
                    },
                )
                .unwrap();
                out.relative_velocity
                    .iter()
                    .chain(out.spin_i.iter())
                    .chain(out.spin_j.iter())
                    .for_each(|&x| eat(x));
            }
        }
    }
    h
}
