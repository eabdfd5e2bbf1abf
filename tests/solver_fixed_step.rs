//! Fixed-step integrators: the host scheme is the plain leapfrog, converges
//! to the reference at its theoretical order, detects unstable steps; the
//! RK4 alternative converges at its (higher) order.

use demcontact::accuracy::{convergence, dt_grid, observed_order, Integrator};
use demcontact::collision::fixed_step::{solve, solve_rk4, stable_timestep, FixedStep};
use demcontact::collision::{reference, Collision};
use demcontact::law::leapfrog_limit;
use demcontact::{calibration, Error, NormalModel, Separation};

/// The host recurrence written out by hand in normalised units
/// (LIGGGHTS nve/sphere, YADE NewtonIntegrator):
/// F_n = φ(δ_n, v_{n−1/2}) if δ_n > 0; v_{n+1/2} = v_{n−1/2} − h F_n; δ_{n+1} = δ_n + h v_{n+1/2}.
/// Force criterion: released (no force) from the first F ≤ 0 until δ ≤ 0.
fn by_hand(phi: impl Fn(f64, f64) -> f64, force_criterion: bool, h: f64, gap: f64) -> (f64, u64) {
    let (mut d, mut v) = (-gap, 1.0f64);
    let (mut touched, mut released, mut engaged) = (false, false, 0u64);
    loop {
        if d > 0.0 {
            touched = true;
            let mut f = if released { 0.0 } else { phi(d, v) };
            if force_criterion && f <= 0.0 {
                released = true;
                f = 0.0;
            }
            if f != 0.0 || !force_criterion {
                engaged += 1;
            }
            v -= h * f;
        } else if touched {
            return (-v, engaged);
        }
        d += h * v;
    }
}

#[test]
fn host_scheme_is_the_plain_leapfrog() {
    for sep in [Separation::Overlap, Separation::Force] {
        let fc = sep == Separation::Force;
        for (model, damping) in [
            (NormalModel::Linear, 0.3),
            (NormalModel::Tsuji, 0.9),
            (NormalModel::Hertz, 0.4),
        ] {
            let c = Collision::normalised(model, sep, damping).unwrap();
            let phi = |d: f64, v: f64| match model {
                NormalModel::Linear => d + 2.0 * damping * v,
                NormalModel::Hertz => d * d.sqrt() + damping * v,
                NormalModel::Tsuji => d * d.sqrt() + damping * d.sqrt().sqrt() * v,
            };
            for (h, gap) in [(0.01, 0.0), (0.01, 0.0037), (0.0731, 0.05)] {
                let o = solve(
                    &c,
                    &FixedStep {
                        dt: h,
                        initial_gap: gap,
                    },
                )
                .unwrap();
                let (e, n) = by_hand(phi, fc, h, gap);
                assert!(
                    (o.restitution - e).abs() <= 4e-16,
                    "{model:?} {sep:?} h={h}: {} vs {e}",
                    o.restitution
                );
                assert_eq!(o.contact_time, n as f64 * h, "{model:?} {sep:?} h={h}");
            }
        }
    }
}

#[test]
fn physical_units_give_the_normalised_errors() {
    // The host error depends only on dt/t0 (and the dimensionless damping):
    // a steel-on-steel collision at dt = 0.01 t0 has the same e as the
    // normalised one, to rounding.
    use demcontact::{Body, DampingSpec, Law, LawConfig, Pair};
    let s = Body::sphere(210e9, 0.3, 1e-3, 7800.0);
    let pair = Pair::from_bodies(&s, &s, 0.0).unwrap();
    let law = Law::new(&LawConfig::new(
        NormalModel::Tsuji,
        Separation::Force,
        DampingSpec::Normalised(1.1),
    ))
    .unwrap();
    let c = Collision::new(law, pair, 3.0).unwrap();
    let t0 = c.normalise().unwrap().scales.time;
    let o = solve(
        &c,
        &FixedStep {
            dt: 0.01 * t0,
            initial_gap: 0.0,
        },
    )
    .unwrap();
    let n = solve(
        &Collision::normalised(NormalModel::Tsuji, Separation::Force, 1.1).unwrap(),
        &FixedStep {
            dt: 0.01,
            initial_gap: 0.0,
        },
    )
    .unwrap();
    assert!(
        (o.restitution - n.restitution).abs() < 1e-12,
        "{} vs {}",
        o.restitution,
        n.restitution
    );
    assert_eq!(o.steps, n.steps);
}

/// Observed orders of the host scheme, per model, criterion, damped/elastic.
/// Theory (src/accuracy.rs docs): damped 1 (dashpot on the half-step
/// velocity, force jump at touch, attraction at δ = 0); elastic 2 (linear:
/// F' jumps at touch) or 5/2 (Hertz: F'' ~ δ^{-1/2}). Bands: ±0.15 damped,
/// ±0.35 elastic. The elastic error is entirely phase-dependent (zero phase
/// mean; the fit uses the mean |error| over 16 touch phases), and the end
/// phase frac(t_c/dt) is pseudo-random in dt, which leaves a few tenths of
/// noise in the slope over 1.7 decades of dt.
#[test]
fn host_scheme_converges_at_its_theoretical_order() {
    let dts = dt_grid(0.02, 2f64.sqrt(), 12);
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for sep in [Separation::Overlap, Separation::Force] {
            let damped = calibration::calibrate(model, sep, 0.5).unwrap();
            for d in [damped, 0.0] {
                let c = convergence(model, sep, d, Integrator::Verlet, &dts, 16).unwrap();
                let p = c.order_restitution;
                eprintln!(
                    "verlet {model:?} {sep:?} damping {d:.4}: order e {p:.3} (expected {}), t_c {:.2}, peak {:.2}; |e err| {:.2e} .. {:.2e}",
                    c.expected_order_restitution,
                    c.order_contact_time,
                    c.order_peak_force,
                    c.points[0].error_restitution,
                    c.points.last().unwrap().error_restitution
                );
                if d > 0.0 {
                    assert!((p - 1.0).abs() < 0.15, "{model:?} {sep:?} damped: order {p}");
                    assert!(
                        (c.order_peak_force - 1.0).abs() < 0.15,
                        "{model:?} {sep:?}: peak order {}",
                        c.order_peak_force
                    );
                } else {
                    let expect = c.expected_order_restitution;
                    assert!(
                        (p - expect).abs() < 0.35,
                        "{model:?} {sep:?} elastic: order {p}, expected {expect}"
                    );
                    assert!(
                        (c.order_peak_force - 2.0).abs() < 0.2,
                        "{model:?} {sep:?}: peak order {}",
                        c.order_peak_force
                    );
                }
                // Contact time = steps × dt: error below dt plus the trajectory error.
                for pt in &c.points {
                    assert!(
                        pt.error_contact_time * c.reference.contact_time < 1.5 * pt.dt + 0.2 * pt.dt,
                        "{model:?} {sep:?}"
                    );
                }
            }
        }
    }
}

/// RK4 (start at touch, ξ = s⁴ for the non-smooth Hertz/Tsuji ends, Hermite
/// event location): order 4 in e, contact time and peak force for every
/// model and criterion, damped and elastic. Band: ±0.25 for the linear law
/// (one phase; the smallest errors approach the 1e-12 fit floor);
/// (3.7, 4.6) for Hertz/Tsuji on dt/t0 ∈ [0.0011, 0.025]: three phases
/// (s, τ, s) with different, partly cancelling error constants leave the
/// contact-time slope slightly pre-asymptotic.
#[test]
fn rk4_converges_at_its_theoretical_order() {
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        // Hertz/Tsuji: from dt = 0.025 t0 (coarser steps are pre-asymptotic:
        // fewer than 5 s-steps in the start phase).
        let top = if model == NormalModel::Linear { 0.1 } else { 0.025 };
        let dts = dt_grid(top, 2f64.sqrt(), 10);
        for sep in [Separation::Overlap, Separation::Force] {
            let damped = calibration::calibrate(model, sep, 0.5).unwrap();
            for d in [damped, 0.0] {
                let c = convergence(model, sep, d, Integrator::Rk4, &dts, 1).unwrap();
                eprintln!(
                    "rk4 {model:?} {sep:?} damping {d:.4}: order e {:.3}, t_c {:.2}, peak {:.2}; |e err| {:.2e} .. {:.2e}",
                    c.order_restitution,
                    c.order_contact_time,
                    c.order_peak_force,
                    c.points[0].error_restitution,
                    c.points.last().unwrap().error_restitution
                );
                let (lo, hi) = if model == NormalModel::Linear {
                    (3.75, 4.25)
                } else {
                    (3.7, 4.6)
                };
                for (what, p) in [("e", c.order_restitution), ("peak", c.order_peak_force)] {
                    assert!(p > lo && p < hi, "{model:?} {sep:?} {d}: {what} order {p}");
                }
                // Contact time: the error terms of the three phases have opposite
                // signs for Hertz/Tsuji (a near-zero crossing around dt = 0.018 t0
                // for Tsuji/overlap), so the slope is fitted on the five smallest
                // steps, where the local ratio has settled near 2^4 per halving.
                let d5: Vec<f64> = c.points[5..].iter().map(|p| p.dt).collect();
                let e5: Vec<f64> = c.points[5..].iter().map(|p| p.error_contact_time).collect();
                let p = observed_order(&d5, &e5, 1e-13);
                assert!(p > lo - 0.2 && p < hi, "{model:?} {sep:?} {d}: t_c order {p}");
                // The smallest step gets e to ~1e-11.
                assert!(c.points.last().unwrap().error_restitution < 5e-11, "{model:?} {sep:?}");
            }
        }
    }
}

#[test]
fn stability_bound_is_the_jury_limit_of_the_scheme() {
    // Spectral radius of the one-step matrix [[1 − h², h(1 − 2ah)], [−h, 1 − 2ah]]
    // just below and above h* = 2(sqrt(1 + a²) − a) = leapfrog_limit(1, 2a).
    let radius = |a: f64, h: f64| {
        let tr = 2.0 - h * h - 2.0 * a * h;
        let det = 1.0 - 2.0 * a * h;
        let disc = tr * tr - 4.0 * det;
        if disc < 0.0 {
            det.abs().sqrt()
        } else {
            ((tr.abs() + disc.sqrt()) / 2.0).max(((tr.abs() - disc.sqrt()) / 2.0).abs())
        }
    };
    for &a in &[0.0f64, 0.1, 0.5, 1.0, 3.0, 50.0] {
        let hs = 2.0 * ((1.0 + a * a).sqrt() - a);
        assert!((leapfrog_limit(1.0, 2.0 * a) - hs).abs() < 1e-12 * hs);
        assert!(radius(a, 0.999 * hs) <= 1.0 + 1e-12, "a={a}");
        assert!(radius(a, 1.001 * hs) > 1.0, "a={a}");
    }
}

#[test]
fn unstable_dt_is_reported_with_the_limit() {
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for &d in &[0.0, 0.5, 20.0] {
            let c = Collision::normalised(model, Separation::Force, d).unwrap();
            let lim = stable_timestep(&c).unwrap();
            match solve(
                &c,
                &FixedStep {
                    dt: 1.01 * lim,
                    initial_gap: 0.0,
                },
            ) {
                Err(Error::Unstable { dt, limit, .. }) => {
                    assert_eq!(dt, 1.01 * lim);
                    assert_eq!(limit, lim);
                }
                other => panic!("{model:?} d={d}: expected Unstable, got {other:?}"),
            }
            let msg = solve(
                &c,
                &FixedStep {
                    dt: 2.0 * lim,
                    initial_gap: 0.0,
                },
            )
            .unwrap_err()
            .to_string();
            assert!(msg.contains("dt =") && msg.contains("must be below"), "{msg}");
            // Just below the limit: a finite (inaccurate) answer with e ≤ 1.1, or
            // the run-time check's Unstable (energy grown 4×); never NaN or
            // garbage. Half the limit: always an answer.
            match solve(
                &c,
                &FixedStep {
                    dt: 0.98 * lim,
                    initial_gap: 0.3 * lim,
                },
            ) {
                Ok(o) => assert!(
                    o.restitution.is_finite() && (0.0..=1.1).contains(&o.restitution) && o.contact_time.is_finite(),
                    "{model:?} {d}: {o:?}"
                ),
                Err(Error::Unstable { reason, .. }) => {
                    assert!(reason.contains("run time") || reason.contains("energy"), "{reason}")
                }
                Err(e) => panic!("{model:?} {d}: {e}"),
            }
            let o = solve(
                &c,
                &FixedStep {
                    dt: 0.5 * lim,
                    initial_gap: 0.3 * lim,
                },
            )
            .unwrap();
            assert!(
                o.restitution.is_finite() && o.restitution >= 0.0 && o.contact_time.is_finite(),
                "{model:?} {d}: {o:?}"
            );
            assert!(matches!(solve_rk4(&c, 3.0 * lim), Err(Error::Unstable { .. })));
        }
    }
    // Invalid steps are named.
    let c = Collision::normalised(NormalModel::Linear, Separation::Overlap, 0.1).unwrap();
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let msg = solve(&c, &FixedStep { dt, initial_gap: 0.0 }).unwrap_err().to_string();
        assert!(msg.contains("dt"), "{msg}");
    }
    let msg = solve(
        &c,
        &FixedStep {
            dt: 0.01,
            initial_gap: -1.0,
        },
    )
    .unwrap_err()
    .to_string();
    assert!(msg.contains("initial_gap"), "{msg}");
}

#[test]
fn overdamped_overlap_criterion_sticks_in_the_host_scheme_too() {
    for (model, d) in [
        (NormalModel::Linear, 2.0),
        (NormalModel::Tsuji, 4.0),
        (NormalModel::Hertz, 3.0),
    ] {
        let c = Collision::normalised(model, Separation::Overlap, d).unwrap();
        let r = reference::solve(&c).unwrap();
        assert!(!r.separated && r.restitution == 0.0);
        let o = solve(
            &c,
            &FixedStep {
                dt: 0.01,
                initial_gap: 0.0,
            },
        )
        .unwrap();
        assert!(
            !o.separated && o.restitution == 0.0 && o.contact_time.is_infinite(),
            "{model:?}: {o:?}"
        );
        // The force criterion separates, and the host converges to the reference.
        let c = Collision::normalised(model, Separation::Force, d).unwrap();
        let r = reference::solve(&c).unwrap();
        let o = solve(
            &c,
            &FixedStep {
                dt: 0.001,
                initial_gap: 0.0,
            },
        )
        .unwrap();
        assert!(r.separated && o.separated);
        assert!(
            (o.restitution - r.restitution).abs() < 0.02 * r.restitution,
            "{model:?}: {} vs {}",
            o.restitution,
            r.restitution
        );
    }
}

/// A sticking host contact reports the attraction it would see if it kept
/// stepping for ever: the recurrence continued by hand (to a residual speed
/// below 1e-9 v0) gives Σ max(−F_n, 0) dt plus the momentum still left, which
/// must equal the reported impulse; the discrete force has one sign change and
/// stays attractive. Against the reference (all rebound momentum left at the
/// force zero) the impulse converges at first order, like e.
#[test]
fn sticking_host_contact_reports_the_whole_attraction() {
    for (model, d) in [
        (NormalModel::Linear, 1.5),
        (NormalModel::Tsuji, 4.0),
        (NormalModel::Hertz, 3.0),
    ] {
        let phi = |x: f64, v: f64| match model {
            NormalModel::Linear => x + 2.0 * d * v,
            NormalModel::Hertz => x * x.sqrt() + d * v,
            NormalModel::Tsuji => x * x.sqrt() + d * x.sqrt().sqrt() * v,
        };
        let c = Collision::normalised(model, Separation::Overlap, d).unwrap();
        let r = reference::solve(&c).unwrap();
        assert!(!r.separated && r.attractive_duration.is_infinite());
        let mut errs = Vec::new();
        for h in [0.01, 0.005] {
            let o = solve(
                &c,
                &FixedStep {
                    dt: h,
                    initial_gap: 0.0,
                },
            )
            .unwrap();
            assert!(!o.separated && o.attractive_duration.is_infinite() && o.final_overlap == 0.0);
            // By hand, from the touch (gap 0: δ_0 = 0 gets no force, δ_1 = h).
            let (mut x, mut v) = (0.0f64, 1.0f64);
            let (mut imp, mut flips, mut prev_neg, mut n) = (0.0f64, 0, false, 0u64);
            loop {
                if x > 0.0 {
                    let f = phi(x, v);
                    if f < 0.0 {
                        imp -= f * h;
                    }
                    if (f < 0.0) != prev_neg {
                        flips += 1;
                        prev_neg = f < 0.0;
                    }
                    v -= h * f;
                }
                x += h * v;
                n += 1;
                assert!(x > 0.0 || n == 1, "{model:?}: overlap reached 0");
                if (v.abs() < 1e-9 && n > 100) || n > 20_000_000 {
                    break;
                }
            }
            assert!(v.abs() < 1e-9, "{model:?} h={h}: residual {v}");
            assert_eq!(flips, 1, "{model:?} h={h}: the discrete force turns attractive once");
            assert!(
                (imp + v.abs() - o.attractive_impulse).abs() < 1e-12 + 1e-12 * imp,
                "{model:?} h={h}: continued {imp} + {} vs {}",
                v.abs(),
                o.attractive_impulse
            );
            errs.push((o.attractive_impulse - r.attractive_impulse).abs());
        }
        eprintln!(
            "sticking {model:?} {d}: reference impulse {:.10}, host error {:.3e} (dt 0.01), {:.3e} (0.005)",
            r.attractive_impulse, errs[0], errs[1]
        );
        assert!(errs[0] < 0.05 * r.attractive_impulse, "{model:?}: {errs:?}");
        // RK4: same outcome, converging at its higher order.
        let rk: Vec<f64> = [0.02, 0.01]
            .iter()
            .map(|&h| {
                let o = solve_rk4(&c, h).unwrap();
                assert!(!o.separated && o.attractive_duration.is_infinite() && o.final_overlap == 0.0);
                (o.attractive_impulse - r.attractive_impulse).abs()
            })
            .collect();
        eprintln!(
            "sticking {model:?} {d}: rk4 impulse error {:.3e} (dt 0.02), {:.3e} (0.01)",
            rk[0], rk[1]
        );
        // Fourth order: a factor ~16 per halving (>= 8 allowed: pre-asymptotic
        // Hertz/Tsuji phases, see rk4_converges_at_its_theoretical_order).
        assert!(rk[1] < 1e-7 && rk[0] / rk[1] > 8.0, "{model:?}: {rk:?}");
        let ratio = errs[0] / errs[1];
        assert!(
            ratio > 1.6 && ratio < 2.5,
            "{model:?}: first order expected, ratio {ratio}"
        );
    }
}
