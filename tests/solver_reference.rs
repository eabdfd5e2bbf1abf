//! Reference collision solver against the closed forms of physics.md and the
//! paper (Zhang & Whiten 1996), the Tsuji–linear equivalence and the elastic
//! Hertz contact time.

use demcontact::collision::reference::{hertz_dashpot_restitution, solve, solve_normalised, solve_with_history};
use demcontact::collision::{Collision, Criterion, Model};
use demcontact::{NormalModel, Separation};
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
        let o = solve_normalised(Model::Linear { a }, Criterion::Overlap, 0).unwrap();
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
        let o = solve_normalised(Model::Linear { a }, Criterion::Force, 0).unwrap();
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
        let o = solve_normalised(Model::Linear { a }, Criterion::Overlap, 0).unwrap();
        assert!(
            !o.separated && o.restitution == 0.0 && o.contact_time.is_infinite(),
            "a={a}: {o:?}"
        );
        assert!(rel(o.peak_force, 2.0 * a) < 1e-15);
    }
}

#[test]
fn tsuji_equals_linear_with_a_alpha_over_sqrt5() {
    // physics.md: e_tsuji(α) = e_linear(α/√5) for both criteria; the solver
    // integrates the Tsuji equation directly (no use of the mapping).
    let mut worst: f64 = 0.0;
    for sep in [Criterion::Overlap, Criterion::Force] {
        for &alpha in &[0.01, 0.1, 0.5, 1.0, 1.5, 2.0, 2.2, 3.0, 10.0, 50.0] {
            let a = alpha / 5f64.sqrt();
            if sep == Criterion::Overlap && a >= 0.999 {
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
    let t = solve_normalised(Model::Tsuji { alpha: 3.0 }, Criterion::Overlap, 0).unwrap();
    assert!(!t.separated && t.restitution == 0.0);
}

#[test]
fn elastic_hertz_contact_time_is_3_21807() {
    // ξ'' = −ξ^{3/2}: τ_c = 2 ∫0^ξm dξ/sqrt(1 − 0.8 ξ^{5/2}), ξm = 1.25^{0.4};
    // = 2 ξm B(2/5, 1/2)/(5/2)... = 3.2180704... (physics.md: 3.21807).
    for sep in [Criterion::Overlap, Criterion::Force] {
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
    let on = solve_normalised(Model::Tsuji { alpha: 1.2 }, Criterion::Force, 0).unwrap();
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
