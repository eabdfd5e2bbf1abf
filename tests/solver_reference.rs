//! Reference collision solver against the closed forms of physics.md and the
//! paper (Zhang & Whiten 1996), the Tsuji–linear equivalence and the elastic
//! Hertz contact time.

use demcontact::{NormalModel, Separation};
use demcontact_analysis::collision::reference::{
    hertz_dashpot_restitution, solve, solve_normalised, solve_with_history,
};
use demcontact_analysis::collision::{Collision, Model};
use std::f64::consts::PI;

/// Linear spring–dashpot closed forms (paper eqs. 3–5, 10, 11; physics.md).
struct Linear {
    a: f64,
}

impl Linear {
    /// ξ(τ), ξ'(τ) for a < 1 (eq. 4), a > 1 (eq. 3) and a = 1.
    fn state(&self, t: f64) -> (f64, f64) {
        let a = self.a;
        if a < 1.0 {
            let w = (1.0 - a * a).sqrt();
            let e = (-a * t).exp();
            (e * (w * t).sin() / w, e * ((w * t).cos() - a / w * (w * t).sin()))
        } else if a > 1.0 {
            let w = (a * a - 1.0).sqrt();
            let e = (-a * t).exp();
            (e * (w * t).sinh() / w, e * ((w * t).cosh() - a / w * (w * t).sinh()))
        } else {
            let e = (-t).exp();
            (t * e, (1.0 - t) * e)
        }
    }
    /// Force-criterion end: ωτ_f = 2 arccos a (a < 1), Wτ_f = 2 arccosh a (a > 1).
    fn tau_f(&self) -> f64 {
        let a = self.a;
        if a < 1.0 {
            2.0 * a.acos() / (1.0 - a * a).sqrt()
        } else {
            2.0 * a.acosh() / (a * a - 1.0).sqrt()
        }
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

#[test]
fn linear_overlap_criterion_matches_eqs_4_10_11() {
    for &a in &[0.0, 0.05, 0.2, 0.5, 0.8, 0.95] {
        let o = solve_normalised(Model::Linear { a }, Separation::Overlap, 0).unwrap();
        let w = (1.0 - a * a).sqrt();
        // eq. 10: τ_x = π/ω; e_x = exp(−πa/ω)
        let tx = PI / w;
        let ex = (-PI * a / w).exp();
        assert!(rel(o.contact_time, tx) < 1e-13, "a={a}: τ {} vs {tx}", o.contact_time);
        assert!(
            (o.restitution - ex).abs() < 1e-13 * ex.max(1e-3),
            "a={a}: e {} vs {ex}",
            o.restitution
        );
        // eq. 5: φ(0) = 2a; peak force: at τ = 0 if a ≥ 1/2, else where φ' = ξ' − 2aφ = 0.
        if a >= 0.5 {
            assert_eq!(o.peak_force, 2.0 * a);
            assert_eq!(o.peak_force_time, 0.0);
        } else {
            // φ = e^{-aτ}[(1−2a²)/ω sin ωτ + 2a cos ωτ]: φ' = 0 at tan ωτ = ω(1 − 4a²)/(a(3 − 4a²))
            let tp = (w * (1.0 - 4.0 * a * a)).atan2(a * (3.0 - 4.0 * a * a)) / w;
            let (x, v) = Linear { a }.state(tp);
            assert!(
                (o.peak_force_time - tp).abs() < 1e-7,
                "a={a}: {} vs {tp}",
                o.peak_force_time
            );
            assert!(rel(o.peak_force, x + 2.0 * a * v) < 1e-13, "a={a}");
        }
        // Largest overlap at ξ' = 0: ωτ = atan(ω/a).
        let tm = w.atan2(a) / w;
        assert!(rel(o.max_overlap, Linear { a }.state(tm).0) < 1e-13, "a={a}");
        // eq. 11: attraction at the end φ(τ_x) = −2a e_x; it starts at ωτ_f = 2 arccos a
        // and its impulse is the rise of ξ' from −e_f to −e_x.
        if a > 0.0 {
            let tf = Linear { a }.tau_f();
            let ef = -Linear { a }.state(tf).1;
            assert!((o.attractive_duration - (tx - tf)).abs() < 1e-12, "a={a}");
            assert!((o.attractive_impulse - (ef - ex)).abs() < 1e-13, "a={a}");
            // The force at the end (eq. 11) from the history.
            let h = solve_with_history(
                &Collision::normalised(NormalModel::Linear, Separation::Overlap, a).unwrap(),
                50,
            )
            .unwrap()
            .history
            .unwrap();
            let last = h.last().unwrap();
            assert!(
                (last.normal_force + 2.0 * a * ex).abs() < 1e-12,
                "a={a}: {}",
                last.normal_force
            );
        } else {
            assert_eq!(o.attractive_impulse, 0.0);
        }
        assert!(o.separated);
    }
}

#[test]
fn linear_force_criterion_matches_closed_forms_both_sides_of_critical() {
    for &a in &[0.05, 0.3, 0.7, 0.99, 1.0, 1.01, 2.0, 10.0, 50.0] {
        let o = solve_normalised(Model::Linear { a }, Separation::Force, 0).unwrap();
        let lin = Linear { a };
        let tf = if a == 1.0 { 2.0 } else { lin.tau_f() };
        let (xf, vf) = lin.state(tf);
        // e_f = exp(−2a arccos(a)/ω) (a < 1), exp(−2a arccosh(a)/W) (a > 1), e^{-2} (a = 1).
        let ef = if a < 1.0 {
            (-2.0 * a * a.acos() / (1.0 - a * a).sqrt()).exp()
        } else if a > 1.0 {
            (-2.0 * a * a.acosh() / (a * a - 1.0).sqrt()).exp()
        } else {
            (-2.0f64).exp()
        };
        assert!(rel(-vf, ef) < 1e-12, "closed form self-check a={a}");
        assert!(rel(o.restitution, ef) < 1e-12, "a={a}: e {} vs {ef}", o.restitution);
        // τ_f is ill-conditioned when overdamped: φ crosses 0 with slope
        // φ' = ξ'_f (small), so a state error ε moves it by ε ξ_f/|ξ'_f|.
        let kappa = 1.0 + xf / (vf.abs() * tf);
        assert!(
            rel(o.contact_time, tf) < 1e-13 * kappa,
            "a={a}: τ {} vs {tf} (κ = {kappa:.1})",
            o.contact_time
        );
        // Overlap left at release: 2a e_f.
        assert!(
            rel(o.final_overlap, xf) < 1e-12 && rel(xf, 2.0 * a * ef) < 1e-12,
            "a={a}"
        );
        assert_eq!(o.attractive_impulse, 0.0);
        assert!(o.separated);
    }
}

#[test]
fn linear_overlap_criterion_sticks_when_overdamped() {
    for &a in &[1.0, 1.5, 10.0, 50.0] {
        let o = solve_normalised(Model::Linear { a }, Separation::Overlap, 0).unwrap();
        assert!(
            !o.separated && o.restitution == 0.0 && o.contact_time.is_infinite(),
            "a={a}: {o:?}"
        );
        assert!(rel(o.peak_force, 2.0 * a) < 1e-15);
        // The force turns attractive at τ_f and stays so; the attraction removes
        // all the momentum left there: ∫_{τ_f}^∞ −φ = ξ'(∞) − ξ'(τ_f) = e_f, over an
        // infinite time; the overlap tends to 0.
        let lin = Linear { a };
        let tf = if a == 1.0 { 2.0 } else { lin.tau_f() };
        let ef = -lin.state(tf).1;
        assert!(
            rel(o.attractive_impulse, ef) < 1e-12,
            "a={a}: attractive impulse {} vs e_f = {ef}",
            o.attractive_impulse
        );
        assert!(
            o.attractive_duration.is_infinite() && o.final_overlap == 0.0,
            "a={a}: {o:?}"
        );
        // JSON: infinite durations are null, like the contact time.
        let j = serde_json::to_value(&o).unwrap();
        assert!(j["contact_time"].is_null() && j["attractive_duration"].is_null(), "{j}");
        assert!(j["attractive_impulse"].as_f64().unwrap() > 0.0);
    }
}

/// a = 1.5 against the closed form ξ = e^{−aτ} sinh(Wτ)/W (physics.md): the
/// force φ = ξ + 2aξ' is a solution of the same overdamped equation, so it has
/// one zero (τ_f) and is negative after it; ∫_{τ_f}^T −φ dτ = ξ'(T) − ξ'(τ_f)
/// tends to the reported impulse. The history runs past the force zero, along
/// the closed form, until ξ ≤ 1e-3 ξ_max.
#[test]
fn sticking_linear_contact_attraction_matches_closed_form_and_history() {
    let a = 1.5;
    let lin = Linear { a };
    let tf = lin.tau_f();
    let ef = -lin.state(tf).1;
    // Closed-form attraction by quadrature of −φ on [τ_f, T] (Simpson, n = 20000).
    let phi = |t: f64| {
        let (x, v) = lin.state(t);
        x + 2.0 * a * v
    };
    let (t_end, n) = (80.0, 20_000);
    let hq = (t_end - tf) / n as f64;
    let mut q = -phi(tf) - phi(t_end);
    for k in 1..n {
        let t = tf + k as f64 * hq;
        assert!(phi(t) < 0.0, "φ({t}) = {} must stay attractive", phi(t));
        q += if k % 2 == 1 { -4.0 * phi(t) } else { -2.0 * phi(t) };
    }
    q *= hq / 3.0;
    let rest = -lin.state(t_end).1; // momentum still to be removed after T
    assert!(rest > 0.0 && rest < 1e-12, "{rest}");
    let o = solve_with_history(
        &Collision::normalised(NormalModel::Linear, Separation::Overlap, a).unwrap(),
        400,
    )
    .unwrap();
    assert!(
        (o.attractive_impulse - q).abs() < 1e-12,
        "impulse {} vs quadrature {q}",
        o.attractive_impulse
    );
    assert!(rel(o.attractive_impulse, ef) < 1e-12);
    eprintln!(
        "sticking linear a = 1.5: impulse {:.15}, e_f {ef:.15}, quadrature {q:.15}; history {} points to t = {:.2}",
        o.attractive_impulse,
        o.history.as_ref().map_or(0, |h| h.len()),
        o.history.as_ref().and_then(|h| h.last()).map_or(0.0, |p| p.t)
    );
    // The force-criterion restitution is the same number (same trajectory to τ_f).
    let f = solve_normalised(Model::Linear { a }, Separation::Force, 0).unwrap();
    assert!(rel(o.attractive_impulse, f.restitution) < 1e-12);
    let h = o.history.unwrap();
    let last = h.last().unwrap();
    assert!(
        last.overlap <= 1e-3 * o.max_overlap * (1.0 + 1e-9) && last.overlap > 0.0,
        "history ends at ξ = {} (max {})",
        last.overlap,
        o.max_overlap
    );
    assert!(last.t > tf && last.t < 20.0 && last.normal_force < 0.0);
    // Strong damping: the tail is cut at τ = 20 (the creep to 1e-3 ξ_max would take
    // ~2a ln(1e3) t0 in ~a² steps).
    let big = solve_with_history(
        &Collision::normalised(NormalModel::Linear, Separation::Overlap, 1000.0).unwrap(),
        100,
    )
    .unwrap();
    let last_big = *big.history.as_ref().unwrap().last().unwrap();
    assert!(
        last_big.t >= 20.0 && last_big.t < 21.0 && last_big.overlap > 1e-3 * big.max_overlap,
        "{last_big:?}"
    );
    // e_f = exp(−2a arccosh(a)/W) (physics.md; the state formula cancels badly at a = 1000).
    let (ab, wb) = (1000.0f64, (1000.0f64 * 1000.0 - 1.0).sqrt());
    let ef_big = (-2.0 * ab * ab.acosh() / wb).exp();
    assert!(
        rel(big.attractive_impulse, ef_big) < 1e-12,
        "a = 1000: {} vs {ef_big}",
        big.attractive_impulse
    );
    for p in &h {
        let (x, v) = lin.state(p.t);
        assert!(
            (p.overlap - x).abs() < 1e-13 && (p.overlap_rate - v).abs() < 1e-13,
            "t = {}: ({}, {}) vs ({x}, {v})",
            p.t,
            p.overlap,
            p.overlap_rate
        );
    }
}

/// Hertz + dashpot (b = 3) and Tsuji (α = 4) stick under the overlap
/// criterion; an independent continued integration (classical RK4, h = 1e-3,
/// to τ = 2000, written here) of ∫ max(−φ, 0) dτ plus the momentum still left
/// at the end equals the reported impulse, which also equals the
/// force-criterion restitution (the trajectories agree up to the force zero).
#[test]
fn sticking_hertz_and_tsuji_attraction_matches_continued_integration() {
    for model in [Model::Hertz { b: 3.0 }, Model::Tsuji { alpha: 4.0 }] {
        let o = solve_normalised(model, Separation::Overlap, 0).unwrap();
        assert!(!o.separated && o.attractive_duration.is_infinite() && o.final_overlap == 0.0);
        let f = solve_normalised(model, Separation::Force, 0).unwrap();
        assert!(
            rel(o.attractive_impulse, f.restitution) < 1e-12,
            "{model:?}: {} vs e_force {}",
            o.attractive_impulse,
            f.restitution
        );
        // Continued integration: classical RK4 in τ on a graded mesh
        // h = clamp(τ/100, 1e-9, 1e-3) (the forces are not smooth at the touch:
        // ξ^{1/4}, ξ^{3/2}, a dashpot jump; grading keeps the start error far
        // below the 1e-6 tolerance).
        let rhs = |y: [f64; 2]| [y[1], -model.force(y[0], y[1])];
        let (mut y, mut t) = ([0.0f64, 1.0f64], 0.0f64);
        let (mut imp, mut t_neg, mut phi_prev) = (0.0f64, 0.0f64, model.force(0.0, 1.0));
        let mut sign_changes = 0;
        while t < 2000.0 {
            let h = (0.01 * t).clamp(1e-9, 1e-3);
            let k1 = rhs(y);
            let k2 = rhs([y[0] + 0.5 * h * k1[0], y[1] + 0.5 * h * k1[1]]);
            let k3 = rhs([y[0] + 0.5 * h * k2[0], y[1] + 0.5 * h * k2[1]]);
            let k4 = rhs([y[0] + h * k3[0], y[1] + h * k3[1]]);
            let y1 = [
                y[0] + h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0]),
                y[1] + h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1]),
            ];
            // v' = −φ: on a step with φ < 0 the attractive impulse is the rise of
            // ξ'; on the step where φ crosses 0, the negative part of the
            // linearly interpolated φ.
            let phi = model.force(y1[0], y1[1]);
            if phi < 0.0 && phi_prev < 0.0 {
                imp += y1[1] - y[1];
                t_neg += h;
            } else if phi < 0.0 {
                imp += h * phi * phi / (2.0 * (phi_prev - phi));
                t_neg += h * phi / (phi - phi_prev);
            }
            if (phi < 0.0) != (phi_prev < 0.0) {
                sign_changes += 1;
            }
            phi_prev = phi;
            y = y1;
            t += h;
            assert!(y[0] > 0.0, "{model:?}: the overlap must not reach 0");
        }
        assert_eq!(sign_changes, 1, "{model:?}: one force zero, attractive after it");
        let rest = -y[1];
        assert!(rest > 0.0 && rest < 1e-6, "{model:?}: {rest}");
        assert!(
            (imp + rest - o.attractive_impulse).abs() < 1e-6,
            "{model:?}: continued {imp} + rest {rest} vs {}",
            o.attractive_impulse
        );
        assert!(t_neg > 1900.0);
        eprintln!(
            "sticking {model:?}: impulse {:.15} (e_force {:.15}); continued RK4 {imp:.15} + rest {rest:.3e}",
            o.attractive_impulse, f.restitution
        );
    }
}

#[test]
fn tsuji_equals_linear_with_a_alpha_over_sqrt5() {
    // physics.md: e_tsuji(α) = e_linear(α/√5) for both criteria; the solver
    // integrates the Tsuji equation directly (no use of the mapping).
    let mut worst: f64 = 0.0;
    for sep in [Separation::Overlap, Separation::Force] {
        for &alpha in &[0.01, 0.1, 0.5, 1.0, 1.5, 2.0, 2.2, 3.0, 10.0, 50.0] {
            let a = alpha / 5f64.sqrt();
            if sep == Separation::Overlap && a >= 0.999 {
                continue;
            }
            let t = solve_normalised(Model::Tsuji { alpha }, sep, 0).unwrap();
            let l = solve_normalised(Model::Linear { a }, sep, 0).unwrap();
            let err = (t.restitution - l.restitution).abs();
            worst = worst.max(err / l.restitution);
            assert!(
                err <= 1e-12 * l.restitution.max(1e-3),
                "{sep:?} α={alpha}: {} vs {}",
                t.restitution,
                l.restitution
            );
        }
    }
    eprintln!("tsuji/linear equivalence: worst relative difference {worst:e}");
    // Overdamped Tsuji under the overlap criterion sticks, like linear a ≥ 1.
    let t = solve_normalised(Model::Tsuji { alpha: 3.0 }, Separation::Overlap, 0).unwrap();
    assert!(!t.separated && t.restitution == 0.0);
}

#[test]
fn elastic_hertz_contact_time_is_3_21807() {
    // ξ'' = −ξ^{3/2}: τ_c = 2 ∫0^ξm dξ/sqrt(1 − 0.8 ξ^{5/2}), ξm = 1.25^{0.4};
    // = 2 ξm B(2/5, 1/2)/(5/2)... = 3.2180704... (physics.md: 3.21807).
    for sep in [Separation::Overlap, Separation::Force] {
        for model in [Model::Hertz { b: 0.0 }, Model::Tsuji { alpha: 0.0 }] {
            let o = solve_normalised(model, sep, 0).unwrap();
            // Closed form: τ_c = 2 ξm ∫0^1 du/sqrt(1 − u^{5/2}) = 2 ξm (2/5) B(2/5, 1/2).
            let xm = 1.25f64.powf(0.4);
            let beta = gamma(0.4) * gamma(0.5) / gamma(0.9);
            let tc = 2.0 * xm * 0.4 * beta;
            assert!((tc - 3.21807).abs() < 5e-6, "closed form {tc}");
            assert!(
                rel(o.contact_time, tc) < 1e-12,
                "{model:?} {sep:?}: {} vs {tc}",
                o.contact_time
            );
            assert!((o.restitution - 1.0).abs() < 1e-13, "{}", o.restitution);
            assert!(rel(o.max_overlap, xm) < 1e-13);
            assert!(rel(o.peak_force, xm.powf(1.5)) < 1e-13);
            assert!(rel(o.peak_force_time, tc / 2.0) < 1e-9);
        }
    }
}

/// Lanczos Γ (g = 7, n = 9), accurate to ~1e-15 for x > 0.5.
fn gamma(x: f64) -> f64 {
    const G: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    let x = x - 1.0;
    let mut s = G[0];
    for (i, g) in G.iter().enumerate().skip(1) {
        s += g / (x + i as f64);
    }
    let t = x + 7.5;
    (2.0 * PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * s
}

#[test]
fn hertz_dashpot_restitution_is_smooth_monotone_and_consistent() {
    // e(b) falls from 1, is the same through the physical API, and the force
    // criterion gives a larger e than the overlap criterion (paper Fig. 6).
    // Under the overlap criterion the bodies stick (e = 0) beyond some b*:
    // the dashpot force b ξ' outlasts the spring ξ^{3/2} as ξ → 0.
    let mut prev = [1.0, 1.0];
    let mut stuck_from = None;
    for i in 1..=40 {
        let b = 0.05 * i as f64;
        for (j, sep) in [Separation::Overlap, Separation::Force].into_iter().enumerate() {
            let e = hertz_dashpot_restitution(b, sep).unwrap();
            if j == 0 && e == 0.0 {
                stuck_from.get_or_insert(b);
            } else {
                assert!(e < prev[j] && e > 0.0, "b={b} {sep:?}: {e}");
                assert!(stuck_from.is_none() || j == 1, "overlap e must stay 0 once stuck");
            }
            prev[j] = e;
        }
        assert!(prev[1] > prev[0]);
    }
    let b_star = stuck_from.expect("overlap criterion sticks for large b");
    eprintln!("hertz + dashpot, overlap criterion: stuck from b = {b_star} (grid 0.05)");
    assert!(b_star > 0.5 && b_star < 2.0);
    // Physical units: q and v0 arbitrary, b = q t0/m*; same e.
    let c = Collision::normalised(NormalModel::Hertz, Separation::Force, 0.7).unwrap();
    let phys = Collision::new(c.law, c.pair, 1.0).unwrap();
    let e = solve(&phys).unwrap().restitution;
    assert!((e - hertz_dashpot_restitution(0.7, Separation::Force).unwrap()).abs() < 1e-15);
    // The solver's own consistency: e from an independent small-damping
    // expansion is not available, so compare the two formulations of the
    // start (the s-variable) indirectly through Tsuji (tested above) and check
    // Hertz e at b → 0: 1 − e ≈ b ∫ξ'² dτ (energy loss), ∫ξ'²dτ over the elastic
    // contact = 2 ∫0^ξm sqrt(1 − 0.8 ξ^{5/2}) dξ.
    let b = 1e-6;
    let e = hertz_dashpot_restitution(b, Separation::Overlap).unwrap();
    let n = 200_000;
    let xm = 1.25f64.powf(0.4);
    let mut integral = 0.0;
    for k in 0..n {
        let x = xm * (k as f64 + 0.5) / n as f64;
        integral += (1.0 - 0.8 * x.powf(2.5)).max(0.0).sqrt();
    }
    integral *= 2.0 * xm / n as f64;
    // ½(1 − e²) = b ∫ξ'² ⇒ 1 − e ≈ b ∫ξ'² to first order.
    assert!(
        ((1.0 - e) / b - integral).abs() < 1e-4,
        "{} vs {integral}",
        (1.0 - e) / b
    );
}

#[test]
fn physical_units_scale_consistently() {
    // Steel sphere on steel: results in SI equal the normalised ones times the scales.
    use demcontact::{Body, DampingSpec, Law, LawConfig, Pair};
    let steel = Body::sphere(210e9, 0.3, 1e-3, 7800.0);
    let pair = Pair::from_bodies(&steel, &steel, 0.0).unwrap();
    let law = Law::new(&LawConfig::new(
        NormalModel::Tsuji,
        Separation::Force,
        DampingSpec::Normalised(1.2),
    ))
    .unwrap();
    let c = Collision::new(law, pair, 2.5).unwrap();
    let o = solve(&c).unwrap();
    let n = c.normalise().unwrap();
    let on = solve_normalised(Model::Tsuji { alpha: 1.2 }, Separation::Force, 0).unwrap();
    assert!(rel(o.restitution, on.restitution) < 1e-15);
    assert!(rel(o.contact_time, on.contact_time * n.scales.time) < 1e-14);
    assert!(rel(o.peak_force, on.peak_force * n.scales.force) < 1e-14);
    // t_c ≈ 2.87 (m*²/(R* E*² v0))^{1/5} (physics.md) for the elastic case, to 0.1 %.
    let el = Law::new(&LawConfig::new(
        NormalModel::Hertz,
        Separation::Overlap,
        DampingSpec::None,
    ))
    .unwrap();
    let o = solve(&Collision::new(el, pair, 2.5).unwrap()).unwrap();
    let m = pair.effective_mass;
    let approx = 2.87 * (m * m / (pair.effective_radius * pair.effective_young.powi(2) * 2.5)).powf(0.2);
    assert!(rel(o.contact_time, approx) < 2e-3, "{} vs {approx}", o.contact_time);
}

/// Hertz + constant dashpot under the overlap criterion sticks for
/// b ≥ b* ≈ 1.12799 (calibration module docs): found by bisection on the
/// reference solver's outcome (separated or stuck, the latter from the
/// rigorous certificate); e(b) falls continuously to 0 as b → b*.
#[test]
fn hertz_dashpot_overlap_criterion_sticks_from_b_star() {
    let stuck = |b: f64| {
        !solve_normalised(Model::Hertz { b }, Separation::Overlap, 0)
            .unwrap()
            .separated
    };
    let (mut lo, mut hi) = (1.0, 1.3);
    assert!(!stuck(lo) && stuck(hi));
    while hi - lo > 1e-9 {
        let mid = 0.5 * (lo + hi);
        if stuck(mid) {
            hi = mid
        } else {
            lo = mid
        }
    }
    let e_lo = solve_normalised(Model::Hertz { b: lo }, Separation::Overlap, 0).unwrap();
    eprintln!(
        "hertz + dashpot, overlap criterion: b* in [{lo:.10}, {hi:.10}]; e({lo:.10}) = {:.3e}; e(b* - 1e-3) = {:.3e}",
        e_lo.restitution,
        hertz_dashpot_restitution(lo - 1e-3, Separation::Overlap).unwrap()
    );
    assert!((lo - 1.12799).abs() < 1e-5, "b* = {lo}");
}
