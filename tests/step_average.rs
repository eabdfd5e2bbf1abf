//! The step-averaged force (docs/physics.md, "Step-averaged force";
//! src/model/integration.rs): its closed-form means against quadrature, rest
//! equal to the point force bit for bit, the accuracy targets of the host
//! scheme against the reference solver, second order, the stable step
//! against the point scheme's, and the C ABI's names for it.

use demcontact::model::integration::{mean_power_1_2_roots, mean_power_1_4_roots, mean_power_3_2};
use demcontact::{
    calibration, Contact, ContactState, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation,
};
use demcontact_analysis::collision::leapfrog::{solve_unadvised, FixedStep};
use demcontact_analysis::collision::{reference, Collision};
use nalgebra::Vector3;

/// ∫_a^b x^p dx / (b − a) by 12-point Gauss–Legendre in y = x^{1/4}
/// (x = y⁴, dx = 4y³ dy): the integrand 4 y^{4p+3} is a polynomial of degree
/// at most 9 for p ∈ {1/4, 1/2, 3/2}, which the rule integrates exactly
/// (degree ≤ 23), so the only error is round-off: an independent evaluation.
#[allow(clippy::excessive_precision)] // the table's digits, as printed there
fn quadrature_mean(p: f64, a: f64, b: f64) -> f64 {
    // nodes and weights on [−1, 1] (Abramowitz & Stegun, table 25.4)
    const X: [f64; 6] = [
        0.125_233_408_511_468_915_5,
        0.367_831_498_998_180_193_7,
        0.587_317_954_286_617_447_3,
        0.769_902_674_194_304_687_0,
        0.904_117_256_370_474_856_7,
        0.981_560_634_246_719_250_7,
    ];
    const W: [f64; 6] = [
        0.249_147_045_813_402_785_0,
        0.233_492_536_538_354_808_8,
        0.203_167_426_723_065_921_7,
        0.160_078_328_543_346_226_3,
        0.106_939_325_995_318_430_9,
        0.047_175_336_386_511_827_2,
    ];
    let (ya, yb) = (a.powf(0.25), b.powf(0.25));
    let (mid, half) = (0.5 * (ya + yb), 0.5 * (yb - ya));
    let f = |y: f64| 4.0 * y.powf(4.0 * p + 3.0);
    let mut sum = 0.0;
    for k in 0..6 {
        sum += W[k] * (f(mid + half * X[k]) + f(mid - half * X[k]));
    }
    sum * half / (b - a)
}

#[test]
fn closed_form_means_equal_quadrature() {
    // intervals from the touch (a = 0) to close ends (b/a − 1 = 1e-9, where
    // the naive (b^{p+1} − a^{p+1})/(b − a) loses 9 digits): relative 1e-13,
    // about 100 ulp for the quadrature's sums of powers.
    let intervals: [(f64, f64); 6] = [
        (0.0, 1.0),
        (0.0, 3e-7),
        (0.25, 1.0),
        (1.0, 0.25),
        (2.0, 2.000_000_002),
        (1e-9, 5e-9),
    ];
    for (a, b) in intervals {
        let cases = [
            ("x^1/4", 0.25, mean_power_1_4_roots(a.sqrt().sqrt(), b.sqrt().sqrt())),
            ("x^1/2", 0.5, mean_power_1_2_roots(a.sqrt(), b.sqrt())),
            ("x^3/2", 1.5, mean_power_3_2(a, b)),
        ];
        for (what, p, closed) in cases {
            let (lo, hi) = (a.min(b), a.max(b));
            let q = if hi - lo <= 1e-6 * hi {
                // close ends, where the quadrature's own (b − a) cancels:
                // Taylor about the midpoint m, f(m) + f''(m) (b − a)²/24,
                // whose next term is (b/a − 1)⁴ ≈ 1e-36 smaller
                let (m, h) = (0.5 * (lo + hi), hi - lo);
                m.powf(p) + p * (p - 1.0) * m.powf(p - 2.0) * h * h / 24.0
            } else {
                quadrature_mean(p, lo, hi)
            };
            assert!(
                (closed - q).abs() <= 1e-13 * q,
                "{what} over [{a}, {b}]: closed form {closed} vs quadrature {q}"
            );
        }
    }
}

fn law(model: NormalModel, sep: Separation, e: f64, integration: Integration) -> Law {
    let damping = if e < 1.0 {
        DampingSpec::Restitution(e)
    } else {
        DampingSpec::None
    };
    Law::new(
        &LawConfig::new(model, sep, damping)
            .with_stiffness(1e4)
            .with_reference_speed(0.5)
            .with_integration(integration),
    )
    .unwrap()
}

fn glass_pair() -> Pair {
    Pair {
        effective_mass: 2.0e-5,
        effective_radius: 1.0e-3,
        effective_young: 3.0e10,
        effective_shear: 1.2e10,
        friction: 0.3,
    }
}

#[test]
fn at_rest_the_step_average_is_the_point_force_bit_for_bit() {
    let pair = glass_pair();
    let n = Vector3::new(0.0, 0.0, 1.0);
    for model in NormalModel::ALL.iter().copied() {
        for sep in [Separation::Overlap, Separation::Force] {
            let point = law(model, sep, 0.5, Integration::Point);
            let averaged = law(model, sep, 0.5, Integration::StepAverage);
            for delta in [1e-9, 3.7e-7, 2e-5] {
                let contact = Contact {
                    overlap: delta,
                    normal: n,
                    relative_velocity: Vector3::zeros(),
                    dt: 1e-7,
                };
                let f = point.evaluate(&pair, &contact, &mut ContactState::default()).unwrap();
                // a contact at rest: the last step returned the same force at the same rate
                let mut state = ContactState {
                    previous_normal_force: f.normal_force,
                    previous_reach: 1.0,
                    ..Default::default()
                };
                let g = averaged.evaluate(&pair, &contact, &mut state).unwrap();
                assert_eq!(
                    g.normal_force.to_bits(),
                    f.normal_force.to_bits(),
                    "{model:?} {sep:?} delta {delta}: {} vs {}",
                    g.normal_force,
                    f.normal_force
                );
                assert_eq!(state.previous_normal_force, f.normal_force);
                assert_eq!(state.previous_reach, 1.0);
                // a contact made overlapping at rest (fresh state) likewise
                let g = averaged
                    .evaluate(&pair, &contact, &mut ContactState::default())
                    .unwrap();
                assert_eq!(
                    g.normal_force.to_bits(),
                    f.normal_force.to_bits(),
                    "{model:?} {sep:?} fresh"
                );
            }
        }
    }
}

/// Largest |e − e_ref| of the host scheme over 16 touch phases at
/// dt = t_c/steps (t_c: the reference contact time).
fn worst_error(model: NormalModel, sep: Separation, e: f64, integration: Integration, steps: f64) -> f64 {
    let d = if e < 1.0 {
        calibration::calibrate(model, sep, e).unwrap()
    } else {
        0.0
    };
    let base = Collision::normalised(model, sep, d).unwrap();
    let r = reference::solve(&base).unwrap();
    let c = Collision {
        law: Law::new(&base.law.config().with_integration(integration)).unwrap(),
        ..base
    };
    let dt = r.contact_time / steps;
    (0..16)
        .map(|p| {
            let gap = (p as f64 + 0.5) / 16.0 * dt * c.impact_speed;
            let o = solve_unadvised(&c, &FixedStep { dt, initial_gap: gap }).unwrap();
            (o.restitution - r.restitution).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn step_average_meets_the_accuracy_targets_at_second_order() {
    // Issue targets, e = 0.5: |Δe| ≤ 5e-4 at t_c/50 and ≤ 1e-4 at t_c/100,
    // max over touch phases, for Tsuji, linear and Hertz + dashpot, both
    // criteria. Second order: from t_c/100 to t_c/400 the error falls by
    // at least 4^1.8 ≈ 12 (a first-order error falls by 4). And it is at
    // least 10 times below the point scheme's at every step.
    for model in [
        NormalModel::Tsuji,
        NormalModel::Linear,
        NormalModel::Hertz,
        NormalModel::Viscoelastic,
    ] {
        for sep in [Separation::Force, Separation::Overlap] {
            let at = |steps| worst_error(model, sep, 0.5, Integration::StepAverage, steps);
            let point = |steps| worst_error(model, sep, 0.5, Integration::Point, steps);
            let (e50, e100, e400) = (at(50.0), at(100.0), at(400.0));
            let what = format!("{model:?} {sep:?}");
            assert!(e50 <= 5e-4, "{what}: {e50:.3e} at t_c/50");
            assert!(e100 <= 1e-4, "{what}: {e100:.3e} at t_c/100");
            assert!(e100 / e400 >= 4f64.powf(1.8), "{what}: {e100:.3e} -> {e400:.3e}");
            for (steps, err) in [(50.0, e50), (100.0, e100)] {
                let p = point(steps);
                assert!(
                    10.0 * err <= p,
                    "{what} t_c/{steps}: step average {err:.3e}, point {p:.3e}"
                );
            }
        }
    }
    // the moonshot, met by Tsuji (force): 1e-4 at t_c/30
    let e30 = worst_error(
        NormalModel::Tsuji,
        Separation::Force,
        0.5,
        Integration::StepAverage,
        30.0,
    );
    assert!(e30 <= 1e-4, "Tsuji force: {e30:.3e} at t_c/30");
}

#[test]
fn elastic_collisions_keep_their_energy_better_than_the_point_scheme() {
    // e = 1: the error in e is the scheme's energy error, O(dt²) (module docs
    // of the leapfrog); the step average removes the touch-phase part of it.
    // Measured at t_c/100: Tsuji 3.6e-9 (point 7.1e-6), linear 1.5e-7 (point
    // 1.9e-6): at least 10 times below the point scheme's.
    for model in [NormalModel::Tsuji, NormalModel::Linear, NormalModel::Hertz] {
        let a = worst_error(model, Separation::Force, 1.0, Integration::StepAverage, 100.0);
        let p = worst_error(model, Separation::Force, 1.0, Integration::Point, 100.0);
        assert!(10.0 * a <= p, "{model:?}: step average {a:.3e}, point {p:.3e}");
    }
}

/// Steps a damped linear contact under a constant load W through the law
/// (the host's leapfrog: force from x_n and v_{n−1/2}) from 1 % off its
/// equilibrium; returns max |δ − δ_eq|/δ_eq over the last 1000 of `n` steps.
fn loaded_drift(integration: Integration, a: f64, h: f64, n: usize) -> f64 {
    // m* = 1, k = 1e4 (t0 = 0.01), a = q/(2 sqrt(m k))
    let (m, k): (f64, f64) = (1.0, 1e4);
    let q = 2.0 * a * (m * k).sqrt();
    let cfg = LawConfig::new(NormalModel::Linear, Separation::Overlap, DampingSpec::Coefficient(q))
        .with_stiffness(k)
        .with_integration(integration);
    let law = Law::new(&cfg).unwrap();
    let pair = Pair {
        effective_mass: m,
        effective_radius: 1.0,
        effective_young: 1.0,
        effective_shear: 1.0,
        friction: 0.0,
    };
    let dt = h * (m / k).sqrt();
    let weight = 10.0;
    let eq = weight / k;
    let (mut x, mut v) = (1.01 * eq, 0.0);
    let mut state = ContactState::default();
    let n_hat = Vector3::new(0.0, 0.0, 1.0);
    let mut worst: f64 = 0.0;
    for step in 0..n {
        let c = Contact {
            overlap: x,
            normal: n_hat,
            relative_velocity: n_hat * -v,
            dt,
        };
        let f = match law.evaluate(&pair, &c, &mut state) {
            Ok(f) => f.normal_force,
            Err(_) => return f64::INFINITY,
        };
        v += dt * (weight - f) / m;
        x += dt * v;
        if !x.is_finite() || x <= 0.0 {
            return f64::INFINITY;
        }
        if step + 1000 >= n {
            worst = worst.max((x - eq).abs() / eq);
        }
    }
    worst
}

#[test]
fn the_stable_step_is_not_smaller_than_the_point_schemes() {
    // Point scheme: stable iff h < 2 (sqrt(1 + a²) − a) (Jury, docs/physics.md
    // "Time step"). Step average on an isolated loaded contact: the
    // trapezoidal dashpot, stable for every h < 2. Measured: at 0.98 of the
    // point limit and at 1.5 times it (below 2) the step average decays to
    // equilibrium; the point scheme decays below its limit and diverges
    // above it (so the test can tell them apart).
    for a in [0.05f64, 0.2158, 1.0, 5.0] {
        let limit = 2.0 * ((1.0 + a * a).sqrt() - a);
        let below = 0.98 * limit;
        let above = (1.5 * limit).min(1.98);
        let n = 20_000;
        let p_below = loaded_drift(Integration::Point, a, below, n);
        let p_above = loaded_drift(Integration::Point, a, above, n);
        let s_below = loaded_drift(Integration::StepAverage, a, below, n);
        let s_above = loaded_drift(Integration::StepAverage, a, above, n);
        assert!(p_below < 1e-3, "a = {a}: point at 0.98 of its limit: {p_below:e}");
        assert!(
            p_above > 1.0,
            "a = {a}: point above its limit stayed bounded: {p_above:e}"
        );
        assert!(s_below < 1e-3, "a = {a}: step average at h = {below}: {s_below:e}");
        assert!(s_above < 1e-3, "a = {a}: step average at h = {above}: {s_above:e}");
    }
}

#[test]
fn c_abi_names_the_modes_and_refuses_unknown_ones() {
    use demcontact::ffi::*;
    use std::ffi::CStr;
    assert_eq!(dc_integration_count(), 2);
    let name = |i| unsafe { CStr::from_ptr(dc_integration_name(i)) }.to_str().unwrap();
    assert_eq!(name(DC_INTEGRATION_POINT), "point");
    assert_eq!(name(DC_INTEGRATION_STEP_AVERAGE), "step_average");
    assert!(dc_integration_name(2).is_null());
    let mut cfg = unsafe {
        let mut c = std::mem::zeroed::<dc_law_config>();
        dc_law_config_default(&mut c);
        c
    };
    cfg.integration = 7;
    let mut err = unsafe { std::mem::zeroed::<dc_error>() };
    let mut law = std::ptr::null_mut();
    let status = unsafe { dc_law_new(&cfg, &mut law, &mut err) };
    let message = unsafe { CStr::from_ptr(err.message.as_ptr()) }.to_str().unwrap();
    assert_eq!(status, DC_INVALID_ARGUMENT);
    assert!(
        message.contains("integration") && message.contains("dc_integration_count"),
        "{message}"
    );
    let mut mode = -1;
    let status = unsafe { dc_integration_from_name(c"midpoint".as_ptr(), &mut mode, &mut err) };
    let message = unsafe { CStr::from_ptr(err.message.as_ptr()) }.to_str().unwrap();
    assert_eq!(status, DC_INVALID_ARGUMENT);
    assert!(message.contains("point, step_average"), "{message}");
}
