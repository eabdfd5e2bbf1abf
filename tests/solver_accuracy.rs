//! Accuracy studies: the dt advisor is reliable over touch phases, the study
//! runs for every model/criterion and serialises, Hertz calibration through
//! the reference solver round-trips.

use demcontact::{calibration, Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::accuracy::{
    advise_dt, convergence, dt_grid, study, Integrator, TIMING_MAX_REPEATS, TIMING_MIN_REPEATS, TIMING_MIN_TOTAL,
};
use demcontact_analysis::collision::fixed_step::{solve, FixedStep};
use demcontact_analysis::collision::{reference, Collision};

/// Worst |e − e_ref| over `n` touch phases θ = (j + 0.123)/n (not the
/// advisor's own phase grid).
fn worst(c: &Collision, dt: f64, n: usize, e_ref: f64) -> f64 {
    (0..n)
        .map(|j| {
            let theta = (j as f64 + 0.123) / n as f64;
            let o = solve(
                c,
                &FixedStep {
                    dt,
                    initial_gap: theta * dt * c.impact_speed,
                },
            )
            .unwrap();
            (o.restitution - e_ref).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn dt_advisor_meets_the_tolerance_at_any_touch_phase() {
    // A physical collision (steel, 2 mm, 1.5 m/s), every model and criterion.
    let s = Body::sphere(210e9, 0.3, 2e-3, 7800.0);
    let pair = Pair::from_bodies(&s, &Body::wall(210e9, 0.3), 0.0).unwrap();
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for sep in [Separation::Overlap, Separation::Force] {
            let mut cfg = LawConfig::new(model, sep, DampingSpec::Restitution(0.6)).with_reference_speed(1.5);
            if model == NormalModel::Linear {
                cfg = cfg.with_stiffness(1e7);
            }
            let c = Collision::new(Law::new(&cfg).unwrap(), pair, 1.5).unwrap();
            let e_ref = reference::solve(&c).unwrap().restitution;
            assert!((e_ref - 0.6).abs() < 1e-11, "{model:?} {sep:?}: {e_ref}");
            // 1e-4 needs ~t_c/7000 steps: checked for one case only (debug-build cost).
            let tols: &[f64] = if model == NormalModel::Tsuji && sep == Separation::Force {
                &[1e-3, 1e-4]
            } else {
                &[1e-3]
            };
            for &tol in tols {
                let adv = advise_dt(&c, Integrator::Verlet, tol, 8).unwrap();
                // Independent check: 41 other phases, at dt and slightly below.
                for f in [1.0, 0.95, 0.85] {
                    let w = worst(&c, f * adv.dt, 41, e_ref);
                    assert!(
                        w <= 1.1 * tol,
                        "{model:?} {sep:?} tol {tol:e}: worst {w:e} at {f} dt = {:e} s",
                        f * adv.dt
                    );
                }
                // Not absurdly conservative: the error is first order, so at 4 dt
                // its envelope must exceed the tolerance (else dt could have been
                // larger). The end phase frac(t_c/dt) dominates the error of a
                // linear dashpot (sawtooth with a jump), so sweep it: 8 steps
                // 4 dt (1 − k/8 · 4 dt/t_c).
                let tc = reference::solve(&c).unwrap().contact_time;
                let w4 = (0..8)
                    .map(|k| worst(&c, 4.0 * adv.dt * (1.0 - k as f64 / 8.0 * 4.0 * adv.dt / tc), 5, e_ref))
                    .fold(0.0, f64::max);
                eprintln!(
                    "{model:?} {sep:?} tol {tol:e}: dt = {:.3e} s = {:.4} t0 = t_c/{:.0}; verified {:.2e}; at 4 dt {:.2e}",
                    adv.dt,
                    adv.dt_normalised,
                    1.0 / adv.dt_over_contact_time,
                    adv.verified_error,
                    w4
                );
                assert!(w4 > tol, "{model:?} {sep:?}: advisor too conservative ({w4:e} at 4 dt)");
                assert!(adv.dt < adv.stable_dt);
            }
        }
    }
    // Bad tolerance is named.
    let c = Collision::normalised(NormalModel::Linear, Separation::Force, 0.2).unwrap();
    let msg = advise_dt(&c, Integrator::Verlet, 0.0, 8).unwrap_err().to_string();
    assert!(msg.contains("tolerance"), "{msg}");
}

#[test]
fn study_covers_every_model_and_criterion_and_serialises() {
    let s = study(0.5, 3, 2).unwrap();
    // every model of the registry × 2 criteria × every integrator
    assert_eq!(s.len(), NormalModel::ALL.len() * 2 * Integrator::ALL.len());
    for integ in Integrator::ALL {
        assert!(s.iter().any(|c| c.integrator == integ), "{integ:?} missing");
    }
    for c in &s {
        assert!(c
            .points
            .iter()
            .all(|p| p.cpu_seconds > 0.0 && p.force_evaluations > 0.0));
        assert!(
            (c.reference.restitution - 0.5).abs() < 1e-11,
            "{} {:?}",
            c.model,
            c.separation
        );
        // Errors fall as dt falls (coarse grid: factor 2 in dt).
        let e: Vec<f64> = c.points.iter().map(|p| p.error_restitution.max(1e-15)).collect();
        assert!(e[2] < e[0], "{} {:?} {:?}: {e:?}", c.model, c.separation, c.integrator);
    }
    // Timing is repeated inside the library (accuracy module docs): at least
    // TIMING_MIN_REPEATS runs; more only while the runs so far added up to
    // less than TIMING_MIN_TOTAL, so (repeats − 1) fastest runs fit in it.
    for c in &s {
        for p in &c.points {
            let phases = c.phases as f64;
            assert!(
                (TIMING_MIN_REPEATS..=TIMING_MAX_REPEATS).contains(&p.timing_repeats),
                "{}",
                p.timing_repeats
            );
            if p.timing_repeats > TIMING_MIN_REPEATS {
                assert!(
                    (p.timing_repeats - 1) as f64 * p.cpu_seconds * phases < TIMING_MIN_TOTAL,
                    "{} repeats of {:e} s",
                    p.timing_repeats,
                    p.cpu_seconds * phases
                );
            }
        }
    }
    let json = serde_json::to_string(&s).unwrap();
    for key in [
        "\"error_restitution\"",
        "\"cpu_seconds\"",
        "\"timing_repeats\"",
        "\"order_restitution\"",
        "\"integrator\":\"rk4\"",
    ] {
        assert!(json.contains(key), "{key}");
    }
    // A sticking case has no convergence study, with a clear error.
    let err = convergence(
        NormalModel::Linear,
        Separation::Overlap,
        2.0,
        Integrator::Verlet,
        &dt_grid(0.01, 2.0, 2),
        2,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("sticks"), "{err}");
}

#[test]
fn hertz_calibration_round_trips_through_the_reference_solver() {
    for sep in [Separation::Overlap, Separation::Force] {
        for i in 0..=10 {
            let e = 0.01 + 0.098 * i as f64;
            let b = calibration::calibrate(NormalModel::Hertz, sep, e).unwrap();
            let back = calibration::restitution(NormalModel::Hertz, sep, b).unwrap();
            assert!((back - e).abs() <= 1e-12 * e, "{sep:?} e={e}: b={b} -> {back}");
            // And through a law and a physical collision at the reference speed.
            let law = Law::new(
                &LawConfig::new(NormalModel::Hertz, sep, DampingSpec::Restitution(e)).with_reference_speed(0.8),
            )
            .unwrap();
            let s = Body::sphere(1e8, 0.4, 5e-3, 2000.0);
            let pair = Pair::from_bodies(&s, &s, 0.0).unwrap();
            let o = reference::solve(&Collision::new(law, pair, 0.8).unwrap()).unwrap();
            assert!((o.restitution - e).abs() <= 1e-11, "{sep:?} e={e}: {}", o.restitution);
        }
    }
}
