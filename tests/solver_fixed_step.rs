//! Fixed-step integrators: the host scheme is the plain leapfrog, converges
//! to the reference at its theoretical order, detects unstable steps; the
//! RK4 alternative converges at its (higher) order.

use demcontact::law::leapfrog_limit;
use demcontact::{calibration, Error, NormalModel, Separation};
use demcontact_analysis::accuracy::{convergence, dt_grid, observed_order, Integrator};
use demcontact_analysis::collision::fixed_step::{solve, solve_rk4, stable_timestep, FixedStep};
use demcontact_analysis::collision::{reference, Collision};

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
                NormalModel::Viscoelastic => d * d.sqrt() + damping * d.sqrt() * v,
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
/// Theory (analysis/src/accuracy.rs docs): damped 1 (dashpot on the half-step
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
            // Just below the limit: an answer that gains no energy (damped: e ≤ 1;
            // elastic: e² within the leapfrog's band G, module docs "Energy"), or
            // the run-time refusal, which names the same limit and does not say
            // "must be below" (dt is below it). Half the limit: always an answer.
            let dt = 0.98 * lim;
            match solve(
                &c,
                &FixedStep {
                    dt,
                    initial_gap: 0.3 * lim,
                },
            ) {
                Ok(o) => {
                    assert!(
                        o.restitution.is_finite() && o.contact_time.is_finite(),
                        "{model:?} {d}: {o:?}"
                    );
                    if d > 0.0 {
                        assert!(o.restitution <= 1.0, "{model:?} {d}: {o:?}");
                    } else {
                        assert!(
                            o.restitution.powi(2) <= band(model, o.max_overlap, dt),
                            "{model:?}: {o:?}"
                        );
                    }
                }
                Err(e @ Error::Unstable { .. }) => {
                    let msg = e.to_string();
                    assert!(!msg.contains("must be below"), "{msg}");
                    assert!(
                        msg.contains(&format!("although below the stability limit {lim:e} s")),
                        "{msg}"
                    );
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
            NormalModel::Viscoelastic => x * x.sqrt() + d * x.sqrt() * v,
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

// ---------------------------------------------------------------------------
// Stability limit and energy checks (analysis/src/collision/fixed_step.rs, "Energy";
// src/law.rs, Law::stable_timestep, "Largest overlap"), checked against the
// recurrence written out by hand in normalised units (m* = k = v0 = 1).

/// Normalised force φ(ξ, ξ') of a model with dimensionless damping d.
fn phi(model: NormalModel, d: f64, x: f64, v: f64) -> f64 {
    match model {
        NormalModel::Linear => x + 2.0 * d * v,
        NormalModel::Hertz => x * x.sqrt() + d * v,
        NormalModel::Tsuji => x * x.sqrt() + d * x.sqrt().sqrt() * v,
        NormalModel::Viscoelastic => x * x.sqrt() + d * x.sqrt() * v,
    }
}

/// Tangent stiffness ω² (1/t0²) and dashpot viscosity (1/t0) at overlap ξ.
fn coefficients(model: NormalModel, d: f64, x: f64) -> (f64, f64) {
    match model {
        NormalModel::Linear => (1.0, 2.0 * d),
        NormalModel::Hertz => (1.5 * x.sqrt(), d),
        NormalModel::Tsuji => (1.5 * x.sqrt(), d * x.sqrt().sqrt()),
        NormalModel::Viscoelastic => (1.5 * x.sqrt(), d * x.sqrt()),
    }
}

/// The elastic leapfrog's energy band G = 1/(1 − (ω dt/2)²) with ω at the
/// largest overlap `x` (normalised; fixed_step docs, "Energy").
fn band(model: NormalModel, x: f64, h: f64) -> f64 {
    let w2 = coefficients(model, 0.0, x).0;
    1.0 / (1.0 - 0.25 * w2 * h * h)
}

/// The elastic largest overlap ξ_el (½ = ∫ φ_spring).
fn x_el(model: NormalModel) -> f64 {
    if model == NormalModel::Linear {
        1.0
    } else {
        1.25f64.powf(0.4)
    }
}

/// The former limit: Jury with the coefficients at ξ_el.
fn old_limit(model: NormalModel, d: f64) -> f64 {
    let (w2, g) = coefficients(model, d, x_el(model));
    leapfrog_limit(w2, g)
}

/// One host run by hand, first force evaluation at ξ_1 = s h (touch phase
/// 1 − s), with the bookkeeping of the run-time checks.
#[derive(Debug, Clone, Copy)]
struct Hand {
    /// e, or NaN when the run did not separate within the step cap.
    e: f64,
    evaluations: u64,
    max_overlap: f64,
    /// max over the contact of H_n / (½ G_n): H_n = ½ v̄² + U(ξ_n), G_n at
    /// the largest overlap so far (> 1: energy beyond the elastic band).
    energy_over_band: f64,
    /// largest ω dt at the overlaps visited.
    wdt: f64,
    /// max over the contact of (H_n/½ − 1)/(G_n − 1): the energy excess as
    /// a share of the elastic band's.
    excess_share: f64,
}

fn hand(model: NormalModel, d: f64, fc: bool, h: f64, s: f64) -> Hand {
    hand_capped(model, d, fc, h, s, 100_000)
}

/// [`hand`] stopped after `cap` force evaluations (e then NaN).
fn hand_capped(model: NormalModel, d: f64, fc: bool, h: f64, s: f64, cap: u64) -> Hand {
    let (mut x, mut v) = (-(1.0 - s) * h, 1.0f64);
    let mut r = Hand {
        e: f64::NAN,
        evaluations: 0,
        max_overlap: 0.0,
        energy_over_band: 0.0,
        wdt: 0.0,
        excess_share: 0.0,
    };
    let mut touched = false;
    loop {
        if x > 0.0 {
            touched = true;
            let mut f = phi(model, d, x, v);
            if fc && f <= 0.0 {
                f = 0.0;
            }
            r.evaluations += 1;
            if x > r.max_overlap {
                r.max_overlap = x;
                r.wdt = r.wdt.max(coefficients(model, 0.0, x).0.sqrt() * h);
            }
            let v_old = v;
            v -= h * f;
            let vbar = 0.5 * (v_old + v);
            let u = if model == NormalModel::Linear {
                0.5 * x * x
            } else {
                0.4 * x * x * x.sqrt()
            };
            let g = band(model, r.max_overlap, h);
            r.energy_over_band = r.energy_over_band.max((0.5 * vbar * vbar + u) / (0.5 * g));
            r.excess_share = r.excess_share.max(((0.5 * vbar * vbar + u) / 0.5 - 1.0) / (g - 1.0));
            if r.evaluations >= cap {
                return r;
            }
        } else if touched {
            r.e = -v;
            return r;
        }
        x += h * v;
    }
}

impl Hand {
    /// Whether the library must refuse this run, and how close the decision
    /// is to a threshold (relative): cases within 1e-9 are not compared (the
    /// library evaluates the law in 3D and may round differently, 4e-16 on e:
    /// host_scheme_is_the_plain_leapfrog).
    fn must_refuse(&self, damped: bool, model: NormalModel, h: f64) -> (bool, f64) {
        let g_end = band(model, self.max_overlap, h);
        let mut margins = vec![(self.wdt / 2.0 - 1.0).abs(), (self.energy_over_band - 1.0).abs()];
        let mut refuse = self.wdt >= 2.0 || self.energy_over_band > 1.0;
        if damped {
            refuse |= self.e > 1.0;
            margins.push((self.e - 1.0).abs());
        } else {
            refuse |= self.e * self.e > g_end;
            margins.push((self.e * self.e / g_end - 1.0).abs());
        }
        (refuse, margins.into_iter().fold(f64::INFINITY, f64::min))
    }
}

/// The limit against a brute-force scan: for dt on a grid (steps of 2.5e-4
/// of the limit) and 256 touch phases, the smallest dt at which the scheme
/// evaluates the force at an overlap ξ_vis with dt ≥ J(ξ_vis) (the Jury limit
/// with the coefficients frozen there). The limit must not exceed it (no dt
/// below the limit visits a locally unstable overlap), and where the limit is
/// set by the overlaps the run reaches (below J(ξ_el)) it must agree with it
/// to 4 grid steps (the grid and the sampling of the phase maximum; the
/// library maximises the second evaluation exactly). The former limit J(ξ_el)
/// fails the first check for Hertz and Tsuji with little damping.
#[test]
fn stable_limit_matches_a_brute_force_scan_of_the_overlaps_visited() {
    let tsuji_half = calibration::calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    let hertz_half = calibration::calibrate(NormalModel::Hertz, Separation::Force, 0.5).unwrap();
    for (model, d) in [
        (NormalModel::Hertz, 0.0),
        (NormalModel::Hertz, hertz_half),
        (NormalModel::Hertz, 0.3),
        (NormalModel::Hertz, 3.0),
        (NormalModel::Tsuji, 0.0),
        (NormalModel::Tsuji, tsuji_half),
        (NormalModel::Tsuji, 2.0),
        (NormalModel::Linear, 0.0),
        (NormalModel::Linear, 5.0),
    ] {
        for sep in [Separation::Overlap, Separation::Force] {
            let fc = sep == Separation::Force;
            let c = Collision::normalised(model, sep, d).unwrap();
            let lim = stable_timestep(&c).unwrap();
            let j_el = old_limit(model, d);
            // The overlaps a run visits are those of its first oscillation:
            // 2000 evaluations cover it (sticking runs creep on for ever).
            let unstable = |h: f64| {
                (0..256).any(|j| {
                    let r = hand_capped(model, d, fc, h, (j as f64 + 0.5) / 256.0, 2000);
                    let (w2, g) = coefficients(model, d, r.max_overlap);
                    h >= leapfrog_limit(w2, g)
                })
            };
            // Coarse scan (1 % of the limit), then fine (2.5e-4) in the bracket.
            let step = 2.5e-4 * lim;
            let mut brute = None;
            let mut h = 0.5 * lim;
            while h < 1.2 * j_el {
                if unstable(h) {
                    let mut g = h - 0.01 * lim;
                    while !unstable(g) {
                        g += step;
                    }
                    brute = Some(g);
                    break;
                }
                h += 0.01 * lim;
            }
            let brute = brute.unwrap_or(f64::INFINITY);
            eprintln!(
                "{model:?} {sep:?} d={d:.4}: limit {lim:.6} t0, J(x_el) {j_el:.6}, brute force {brute:.6} (ratio {:.5})",
                brute / lim
            );
            assert!(
                lim <= brute,
                "{model:?} {sep:?} {d}: limit {lim} above the brute-force {brute}"
            );
            assert!(lim <= j_el * (1.0 + 1e-15));
            if lim < j_el * (1.0 - 1e-9) {
                assert!(brute <= lim + 4.0 * step, "{model:?} {sep:?} {d}: {lim} vs {brute}");
            } else if model == NormalModel::Linear {
                // Constant coefficients: the limit is the Jury limit itself.
                assert!(brute <= lim + step && (lim - 2.0 * ((1.0 + d * d).sqrt() - d)).abs() < 1e-12);
            }
        }
    }
}

/// A scan of dt over fractions of the limit, for every model and criterion,
/// elastic and damped (e = 0.9, 0.5, 0.1 calibrated, and a strong damping),
/// at 4 touch phases: no reported e exceeds 1 for a damped law, no elastic
/// e² leaves the leapfrog's band; a refusal happens exactly when the run
/// written out by hand gains energy (module docs, "Energy") or dt ≥ limit;
/// every refusal names dt and the limit the check used, says "must be below"
/// only for dt ≥ limit, and a run-time refusal advises a dt that is then
/// accepted (with |e − e_ref| ≤ 0.01 at these phases) and is below dt.
#[test]
fn dt_scan_no_damped_run_gains_energy_and_refusals_are_consistent() {
    let fractions = [
        0.1, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 0.98, 0.99, 0.995, 0.999, 1.0, 1.001, 1.5,
    ];
    let (mut accepted, mut refused_run, mut refused_limit, mut skipped) = (0, 0, 0, 0);
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for sep in [Separation::Overlap, Separation::Force] {
            let fc = sep == Separation::Force;
            let strong = match model {
                NormalModel::Linear => 5.0,
                NormalModel::Hertz => 5.0,
                NormalModel::Tsuji => 5.0 * 5f64.sqrt(),
                NormalModel::Viscoelastic => 5.0,
            };
            let mut dampings = vec![0.0, strong];
            for e in [0.9, 0.5, 0.1] {
                dampings.push(calibration::calibrate(model, sep, e).unwrap());
            }
            for d in dampings {
                let c = Collision::normalised(model, sep, d).unwrap();
                let lim = stable_timestep(&c).unwrap();
                let r = reference::solve(&c).unwrap();
                let mut advised: Option<f64> = None;
                let mut first_gain: Option<f64> = None;
                for &fr in &fractions {
                    let dt = fr * lim;
                    for j in 0..4 {
                        let theta = j as f64 / 4.0;
                        let out = solve(
                            &c,
                            &FixedStep {
                                dt,
                                initial_gap: theta * dt,
                            },
                        );
                        let who = format!("{model:?} {sep:?} d={d:.4} dt={fr}·limit phase {theta}");
                        match out {
                            Ok(o) => {
                                assert!(dt < lim, "{who}: accepted at or above the limit");
                                if d > 0.0 {
                                    assert!(o.restitution <= 1.0, "{who}: e = {}", o.restitution);
                                } else {
                                    assert!(o.restitution.powi(2) <= band(model, o.max_overlap, dt) * (1.0 + 1e-12));
                                }
                                // Not refused: the hand-written run gains no energy either
                                // (overdamped overlap-criterion contacts stick: not compared).
                                if o.separated {
                                    let h = hand(model, d, fc, dt, 1.0 - theta);
                                    let (refuse, margin) = h.must_refuse(d > 0.0, model, dt);
                                    if margin > 1e-9 {
                                        assert!(!refuse, "{who}: accepted, but by hand {h:?}");
                                        assert!(
                                            (o.restitution - h.e).abs() <= 1e-13,
                                            "{who}: {} vs {h:?}",
                                            o.restitution
                                        );
                                    } else {
                                        skipped += 1;
                                    }
                                }
                                accepted += 1;
                            }
                            Err(err @ Error::Unstable { .. }) => {
                                let Error::Unstable { dt: edt, limit, .. } = err.clone() else {
                                    unreachable!()
                                };
                                let msg = err.to_string();
                                assert_eq!(edt, dt, "{who}");
                                assert_eq!(limit, lim, "{who}: the message must state the limit the check used");
                                assert!(msg.contains(&format!("dt = {dt:e} s")), "{who}: {msg}");
                                if dt >= lim {
                                    assert!(msg.contains(&format!("must be below {lim:e} s")), "{who}: {msg}");
                                    refused_limit += 1;
                                    continue;
                                }
                                assert!(!msg.contains("must be below"), "{who}: {msg}");
                                assert!(
                                    msg.contains(&format!("although below the stability limit {lim:e} s")),
                                    "{who}: {msg}"
                                );
                                let h = hand(model, d, fc, dt, 1.0 - theta);
                                let (refuse, margin) = h.must_refuse(d > 0.0, model, dt);
                                assert!(refuse || margin <= 1e-9, "{who}: refused, but by hand {h:?}: {msg}");
                                if d > 0.0 && h.e > 1.0 {
                                    assert!(
                                        msg.contains("gained energy") && msg.contains(&format!("e = {}", h.e))
                                            || msg.contains("energy grew"),
                                        "{who}: {msg}"
                                    );
                                }
                                first_gain = Some(first_gain.map_or(fr, |f: f64| f.min(fr)));
                                // The advice: the verified accurate dt, below dt and accepted.
                                let a = *advised.get_or_insert_with(|| {
                                    demcontact_analysis::accuracy::advise_dt(
                                        &c,
                                        demcontact_analysis::accuracy::Integrator::Verlet,
                                        demcontact_analysis::collision::fixed_step::ADVICE_TOLERANCE,
                                        4,
                                    )
                                    .unwrap()
                                    .dt
                                });
                                assert!(msg.contains(&format!("use dt <= {a:e} s")), "{who}: {msg}");
                                assert!(a < dt, "{who}: advice {a} not below {dt}");
                                refused_run += 1;
                            }
                            Err(e) => panic!("{who}: {e}"),
                        }
                    }
                }
                if let Some(a) = advised {
                    for j in 0..4 {
                        let o = solve(
                            &c,
                            &FixedStep {
                                dt: a,
                                initial_gap: j as f64 / 4.0 * a,
                            },
                        )
                        .unwrap();
                        assert!(
                            (o.restitution - r.restitution).abs() <= 0.01,
                            "{model:?} {sep:?} {d}: advice {a}"
                        );
                    }
                }
                eprintln!(
                    "{model:?} {sep:?} d={d:.4}: limit {lim:.5}, first run-time refusal at {first_gain:?} of it, advice {advised:?}"
                );
            }
        }
    }
    eprintln!("accepted {accepted}, refused at run time {refused_run}, refused by the limit {refused_limit}, near-threshold (not compared) {skipped}");
    assert!(refused_run > 0 && refused_limit > 0 && accepted > refused_run);
}

/// The two cases of the loaded-contacts study (docs/physics.md, "Time step"). (1) Tsuji, e = 0.5 under the force criterion,
/// at 0.9 of the former limit J(ξ_el): with the touch at a step boundary
/// (the CLI's gap 0) the contact gets a single force evaluation, at ξ_1 = h
/// with rate 1, and leaves with e = h φ(h, 1) − 1 > 1 (1.063): refused, with
/// dt, e, the energy ratio, the limit and a verified dt in the message. At
/// other touch phases the run is refused exactly when the recurrence by hand
/// gains energy, and otherwise returns the recurrence's e ≤ 1. (2) Linear,
/// a = 5, near the limit 2(sqrt(26) − 5): one evaluation at ξ_1 = h gives
/// ξ'_{3/2} = 1 − h(h + 2a), so the run gains energy in one step iff
/// h(h + 2a) > 2, h > sqrt(a² + 2) − a = 0.9905 of the limit: refused there;
/// below it the run is stable and passive but the explicit dashpot reverses
/// the velocity (1 − 2ah < 0 for h > 1/(2a), half the limit), so e is far
/// from the reference: a host's genuine result, returned.
#[test]
fn near_limit_cases_are_refused_or_the_hosts_passive_result() {
    let check_phases = |c: &Collision, model: NormalModel, d: f64, fc: bool, dt: f64| {
        for j in 0..8 {
            let theta = j as f64 / 8.0;
            let h = hand(model, d, fc, dt, 1.0 - theta);
            let (refuse, margin) = h.must_refuse(true, model, dt);
            assert!(margin > 1e-9);
            match solve(
                c,
                &FixedStep {
                    dt,
                    initial_gap: theta * dt,
                },
            ) {
                Ok(o) => {
                    assert!(o.restitution <= 1.0, "phase {theta}: {o:?}");
                    // A sticking overlap-criterion run (a = 5 is overdamped) ends
                    // with the certificate, which the hand run does not apply.
                    if o.separated {
                        assert!(
                            !refuse && (o.restitution - h.e).abs() <= 1e-13,
                            "phase {theta}: {o:?} vs {h:?}"
                        );
                    }
                }
                Err(Error::Unstable { .. }) => assert!(refuse, "phase {theta}: refused, by hand {h:?}"),
                Err(e) => panic!("{e}"),
            }
        }
    };
    let advice = |c: &Collision| {
        demcontact_analysis::accuracy::advise_dt(
            c,
            demcontact_analysis::accuracy::Integrator::Verlet,
            demcontact_analysis::collision::fixed_step::ADVICE_TOLERANCE,
            4,
        )
        .unwrap()
        .dt
    };
    // (1) Tsuji.
    let alpha = calibration::calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    let c = Collision::normalised(NormalModel::Tsuji, Separation::Force, alpha).unwrap();
    let lim = stable_timestep(&c).unwrap();
    let dt = 0.9 * old_limit(NormalModel::Tsuji, alpha);
    assert!(dt < lim);
    let e1 = dt * phi(NormalModel::Tsuji, alpha, dt, 1.0) - 1.0;
    let h = hand(NormalModel::Tsuji, alpha, true, dt, 1.0);
    assert_eq!(h.evaluations, 1);
    assert!((h.e - e1).abs() < 1e-15 && e1 > 1.0, "{h:?} vs {e1}");
    let err = solve(&c, &FixedStep { dt, initial_gap: 0.0 }).unwrap_err();
    let msg = err.to_string();
    eprintln!("{msg}");
    let a = advice(&c);
    for part in [
        format!("dt = {dt:e} s is numerically unstable"),
        format!("although below the stability limit {lim:e} s"),
        format!("e = {}", h.e),
        format!("kinetic energy after/before = {:.6}", h.e * h.e),
        format!("use dt <= {a:e} s"),
    ] {
        assert!(msg.contains(&part), "missing {part:?} in {msg}");
    }
    assert!(matches!(err, Error::Unstable { limit, .. } if limit == lim));
    let r = reference::solve(&c).unwrap();
    let o = solve(
        &c,
        &FixedStep {
            dt: a,
            initial_gap: 0.0,
        },
    )
    .unwrap();
    assert!(
        (o.restitution - r.restitution).abs() <= 0.01,
        "advice {a}: {}",
        o.restitution
    );
    check_phases(&c, NormalModel::Tsuji, alpha, true, dt);
    // (2) Linear a = 5, both criteria.
    let a5 = 5.0f64;
    let h1 = (a5 * a5 + 2.0).sqrt() - a5;
    for sep in [Separation::Force, Separation::Overlap] {
        let c = Collision::normalised(NormalModel::Linear, sep, a5).unwrap();
        let lim = stable_timestep(&c).unwrap();
        let r = reference::solve(&c).unwrap();
        for fr in [0.9, 0.95, 0.98, 0.99, 0.995, 0.999] {
            let dt = fr * lim;
            let out = solve(&c, &FixedStep { dt, initial_gap: 0.0 });
            eprintln!(
                "linear a=5 {sep:?} at {fr} of the limit (h1 = {:.5} of it): {:?} (reference e = {:.5})",
                h1 / lim,
                out.as_ref().map(|o| o.restitution).map_err(|e| e.to_string()),
                r.restitution
            );
            if dt > h1 {
                let msg = out.unwrap_err().to_string();
                assert!(msg.contains("gained energy") && msg.contains("although below"), "{msg}");
            } else {
                let o = out.unwrap();
                assert!(o.restitution <= 1.0);
            }
            check_phases(&c, NormalModel::Linear, a5, sep == Separation::Force, dt);
        }
    }
}

/// The RK4 alternative near its own limit (read off its refusal of a huge
/// step): no damped run reports e > 1, and its refusals say "must be below"
/// only for a dt at or above the limit they state.
#[test]
fn rk4_scan_no_damped_run_gains_energy() {
    let (mut ok, mut refused) = (0, 0);
    for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for sep in [Separation::Overlap, Separation::Force] {
            for e in [0.9, 0.5, 0.1] {
                let d = calibration::calibrate(model, sep, e).unwrap();
                let c = Collision::normalised(model, sep, d).unwrap();
                let lim = match solve_rk4(&c, 1e3) {
                    Err(Error::Unstable { limit, .. }) => limit,
                    other => panic!("{other:?}"),
                };
                for fr in [0.3, 0.5, 0.7, 0.9, 0.95, 0.99, 0.999, 1.0, 1.2] {
                    let dt = fr * lim;
                    match solve_rk4(&c, dt) {
                        Ok(o) => {
                            assert!(dt < lim && o.restitution <= 1.0, "{model:?} {sep:?} {e} {fr}: {o:?}");
                            ok += 1;
                        }
                        Err(err @ Error::Unstable { .. }) => {
                            let msg = err.to_string();
                            assert_eq!(msg.contains("must be below"), dt >= lim, "{msg}");
                            assert!(msg.contains(&format!("{lim:e} s")), "{msg}");
                            if dt < lim {
                                eprintln!("rk4 {model:?} {sep:?} e={e} at {fr} of its limit: {msg}");
                            }
                            refused += 1;
                        }
                        Err(err) => panic!("{model:?} {sep:?} {e} {fr}: {err}"),
                    }
                }
            }
        }
    }
    eprintln!("rk4: {ok} accepted, {refused} refused");
}

/// Where damped runs start to gain energy (by hand, 64 touch phases, dt in
/// steps of 1/2000 of the limit): below the stability limit for every damped
/// case, which is why every run is checked (fixed_step docs, "Energy").
/// Strong damping: the first gain is the one-step exit, dt(dt + 2a) > 2 at
/// touch on a step boundary, dt > sqrt(a² + 2) − a (derived in
/// near_limit_cases_are_refused_or_the_hosts_passive_result).
/// Weak damping: the leapfrog's energy band, e up to (1 − (dt/2)²)^{−1/2}
/// ≈ 1 + dt²/8, meets the loss 1 − e ≈ πa (overlap criterion, eq. 10):
/// dt ≈ sqrt(8πa) = 5.01 sqrt(a) t0, to leading order (10 %: the next terms
/// are O(dt²) ≈ 3 % and O(a) here, plus the sampling of the phases).
#[test]
fn damped_runs_gain_energy_below_the_stability_limit() {
    let first_gain = |model: NormalModel, d: f64, fc: bool| -> Option<f64> {
        let lim = stable_timestep(
            &Collision::normalised(model, if fc { Separation::Force } else { Separation::Overlap }, d).unwrap(),
        )
        .unwrap();
        (1..2000).map(|i| i as f64 / 2000.0).find(|fr| {
            // s = j/64, j = 1..64: the first evaluation at s dt, including a
            // touch on a step boundary (s = 1, the worst case of one step).
            (1..=64).any(|j| hand(model, d, fc, fr * lim, j as f64 / 64.0).e > 1.0)
        })
    };
    let mut last = 0.0;
    for a in [0.05f64, 0.2, 0.57, 5.0, 20.0] {
        let lim = 2.0 * ((1.0 + a * a).sqrt() - a);
        let fr = first_gain(NormalModel::Linear, a, true).expect("a gain below the limit");
        eprintln!("linear a = {a}: e > 1 from {fr} of the limit {lim:.5} t0");
        assert!(fr > last, "a = {a}: {fr} after {last}");
        last = fr;
        if a >= 5.0 {
            let one_step = ((a * a + 2.0).sqrt() - a) / lim;
            assert!((fr - one_step).abs() <= 1.0 / 2000.0, "a = {a}: {fr} vs {one_step}");
        }
    }
    for a in [1e-4f64, 1e-3] {
        let lim = 2.0 * ((1.0 + a * a).sqrt() - a);
        let fr = first_gain(NormalModel::Linear, a, false).unwrap();
        let estimate = (8.0 * std::f64::consts::PI * a).sqrt();
        eprintln!(
            "linear a = {a}: e > 1 from dt = {:.4} t0, sqrt(8 pi a) = {estimate:.4}",
            fr * lim
        );
        assert!((fr * lim / estimate - 1.0).abs() < 0.1, "a = {a}");
    }
    let alpha = calibration::calibrate(NormalModel::Tsuji, Separation::Force, 0.5).unwrap();
    let fr = first_gain(NormalModel::Tsuji, alpha, true).unwrap();
    eprintln!("tsuji e = 0.5 (force): e > 1 from {fr} of the limit");
    assert!(fr < 1.0);
}

/// The elastic leapfrog's energy band (fixed_step docs, "Energy"), by hand
/// over dt up to the limit (400 steps) and 64 touch phases: for the linear
/// spring e² ∈ [1 − q, G] and H_n ≤ ½ G exactly (q = (dt/2)², G = 1/(1 − q);
/// it is sharp: the largest share of G − 1 reached tends to 1 as the sampling
/// refines); for Hertz (and Tsuji, the same spring when elastic), with ω at
/// the largest overlap, the shares stay well below 1, the room the run-time
/// check relies on. Round-off: 1e-12 relative.
#[test]
fn elastic_energy_stays_in_the_leapfrog_band() {
    for model in [NormalModel::Linear, NormalModel::Hertz] {
        let lim = stable_timestep(&Collision::normalised(model, Separation::Force, 0.0).unwrap()).unwrap();
        let (mut exit_share, mut contact_share) = (0.0f64, 0.0f64);
        for i in 1..400 {
            let dt = i as f64 / 400.0 * lim;
            for j in 1..=64 {
                let h = hand(model, 0.0, true, dt, j as f64 / 64.0);
                let g = band(model, h.max_overlap, dt);
                let e2 = h.e * h.e;
                exit_share = exit_share.max((e2 - 1.0) / (g - 1.0));
                contact_share = contact_share.max(h.excess_share);
                assert!(e2 <= g * (1.0 + 1e-12), "{model:?} dt={dt}: {h:?}");
                assert!(h.energy_over_band <= 1.0 + 1e-12, "{model:?} dt={dt}: {h:?}");
                if model == NormalModel::Linear {
                    assert!(e2 >= (1.0 - 0.25 * dt * dt) * (1.0 - 1e-12), "dt={dt}: {h:?}");
                }
            }
        }
        eprintln!(
            "{model:?} elastic: largest share of the band G - 1 at the exit {exit_share:.3}, during the contact {contact_share:.3}"
        );
        if model == NormalModel::Linear {
            assert!(exit_share > 0.9 && contact_share > 0.9, "the linear band is sharp");
        } else {
            assert!(exit_share < 1.0 && contact_share < 1.0);
        }
    }
}
