//! Viscoelastic Hertz (src/model/viscoelastic.rs) against independent
//! results: the first-order restitution 1 − C1 d with C1 from the elastic
//! Hertz trajectory (a quadrature here, independent of the solver), the
//! calibration round trip at the reference speed, e(v) falling with the
//! impact speed as v^{1/5} predicts, the SI law against the normalised one,
//! and the reference solver against the published e(v): Ramírez et al.'s
//! second-order coefficient (overlap criterion) and Müller & Pöschel's Padé
//! approximants (force criterion), within the rounding of their printed
//! coefficients.

use demcontact::{calibration, Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::collision::{reference, Collision};

/// C1 = 2 ∫0^{ξm} ξ^{1/2} (1 − 0.8 ξ^{5/2})^{1/2} dξ, ξm = 1.25^{2/5}
/// (0.8 ξm^{5/2} = 1), by composite Simpson on ξ = ξm sin²θ, which makes the
/// integrand smooth at both ends: 2 ξm^{3/2} ∫0^{π/2} 2 sin²θ cosθ (1 − sin⁵θ)^{1/2} dθ.
fn c1_quadrature() -> f64 {
    let xm = 1.25f64.powf(0.4);
    let f = |th: f64| {
        let (sn, cs) = th.sin_cos();
        2.0 * sn * sn * cs * (1.0 - sn.powi(5)).max(0.0).sqrt()
    };
    let n = 4000;
    let h = std::f64::consts::FRAC_PI_2 / n as f64;
    let mut s = f(0.0) + f(std::f64::consts::FRAC_PI_2);
    for i in 1..n {
        s += f(i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    2.0 * xm.powf(1.5) * s * h / 3.0
}

#[test]
fn first_order_restitution_is_one_minus_c1_d() {
    let c1 = c1_quadrature();
    // = (4/5) 1.25^{3/5} B(3/5, 3/2), the model file's constant; the published
    // first coefficient of the expansion is 1.15344 (five decimals).
    let stated = NormalModel::Viscoelastic.info().first_order_restitution.unwrap();
    assert!((c1 - stated).abs() < 1e-9, "C1 = {c1}, stated {stated}");
    assert!((c1 - 1.15344).abs() < 1e-5, "C1 = {c1}");
    for sep in [Separation::Overlap, Separation::Force] {
        for d in [1e-4, 3e-4, 1e-3] {
            let e = calibration::restitution(NormalModel::Viscoelastic, sep, d).unwrap();
            // e = 1 − C1 d + C2 d² + ...: the slope error is O(d), C2 < 1.
            let slope = (1.0 - e) / d;
            assert!(
                (slope - c1).abs() < 2.0 * d,
                "{sep}: d = {d}: (1 − e)/d = {slope}, C1 = {c1}"
            );
        }
    }
}

/// Up to the force zero both criteria follow the same trajectory; there
/// dφ/dτ = −ξ^{3/2}/d < 0 (φ = 0 means ξ' = −ξ/d), so under the overlap
/// criterion the force stays attractive until ξ = 0 and slows the exit:
/// e_overlap < e_force. For small d the exit speed is ≈ 1 and
/// φ ≈ ξ^{1/2}(ξ − d) is attractive for ξ < d, so the difference is the
/// impulse ∫0^d ξ^{1/2}(d − ξ) dξ = (4/15) d^{5/2} (to leading order).
#[test]
fn the_overlap_criterion_loses_the_attraction_phase() {
    let diff = |d: f64| {
        let ex = calibration::restitution(NormalModel::Viscoelastic, Separation::Overlap, d).unwrap();
        let ef = calibration::restitution(NormalModel::Viscoelastic, Separation::Force, d).unwrap();
        assert!(ef > ex, "d = {d}: {ex} {ef}");
        ef - ex
    };
    for d in [0.05, 0.3, 1.0, 3.0] {
        diff(d);
    }
    let ratio = |d: f64| diff(d) / (4.0 / 15.0 * d.powf(2.5));
    let (r3, r4) = (ratio(1e-3), ratio(1e-4));
    assert!((r3 - 1.0).abs() < 0.1 && (r4 - 1.0).abs() < 0.05, "{r3} {r4}");
    assert!((r4 - 1.0).abs() < (r3 - 1.0).abs(), "{r3} {r4}");
}

#[test]
fn calibration_at_the_reference_speed_and_e_of_v() {
    let bead = Body::sphere(5e6, 0.45, 0.002, 2500.0);
    let pair = Pair::from_bodies(&bead, &bead, 0.0).unwrap();
    let v_ref = 0.5;
    for sep in [Separation::Overlap, Separation::Force] {
        let config =
            LawConfig::new(NormalModel::Viscoelastic, sep, DampingSpec::Restitution(0.6)).with_reference_speed(v_ref);
        let law = Law::new(&config).unwrap();
        let at = |v: f64| {
            reference::solve(&Collision::new(law, pair, v).unwrap())
                .unwrap()
                .restitution
        };
        let e_ref = at(v_ref);
        assert!((e_ref - 0.6).abs() < 1e-9, "{sep}: e(v_ref) = {e_ref}");
        // d ∝ v^{1/5}: the normalised damping at v is d_ref (v/v_ref)^{1/5}.
        let d_ref = law.normalised_damping().unwrap();
        let mut last = 1.0;
        for v in [0.01, 0.1, 0.5, 2.0, 10.0] {
            let e = at(v);
            let d = d_ref * (v / v_ref).powf(0.2);
            let e_norm = calibration::restitution(NormalModel::Viscoelastic, sep, d).unwrap();
            assert!((e - e_norm).abs() < 1e-12, "{sep} v = {v}: {e} vs {e_norm}");
            assert!(e < last, "{sep}: e must fall with the impact speed");
            last = e;
        }
    }
}

fn published(form: &str) -> demcontact::model::PublishedRestitution {
    *NormalModel::Viscoelastic
        .info()
        .published_restitution
        .iter()
        .find(|p| p.form.contains(form))
        .unwrap_or_else(|| panic!("no published form {form}"))
}

/// C2 of e = 1 − C1 d + C2 d² + O(d³) under the overlap criterion (whose
/// series is in integer powers of d): g(d) = (e − 1 + C1 d)/d² = C2 − C3 d + …,
/// Richardson R(d) = 2 g(d) − g(2d) = C2 + O(d²), then once more,
/// C2 ≈ R(d) + (R(d) − R(2d))/3, with |R(d) − R(2d)|/3 bounding what is left.
/// Ramírez et al. print C2 = 0.79826: within a unit of its last digit (their
/// figures are truncated: C1 = 1.1534489 is printed 1.15344), the
/// extrapolation remainder, and the solver's round-off (e to ~1e-13,
/// divided by d² and amplified ≤ 4× by the extrapolation).
#[test]
fn the_second_order_coefficient_is_ramirez_et_al_s() {
    let c1 = NormalModel::Viscoelastic.info().first_order_restitution.unwrap();
    let g = |d: f64| {
        let e = calibration::restitution(NormalModel::Viscoelastic, Separation::Overlap, d).unwrap();
        (e - 1.0 + c1 * d) / (d * d)
    };
    let d = 1e-3;
    let r = |d: f64| 2.0 * g(d) - g(2.0 * d);
    let (r1, r2) = (r(d), r(2.0 * d));
    let c2 = r1 + (r1 - r2) / 3.0;
    let tolerance = 1e-5 + (r1 - r2).abs() / 3.0 + 4.0 * 1e-13 / (d * d);
    eprintln!("C2 = {c2:.8} (Ramírez et al.: 0.79826), tolerance {tolerance:.1e}");
    assert!((c2 - 0.79826).abs() <= tolerance, "C2 = {c2}");
    // and the published series itself, at small d, within its O(d³)
    let series = published("C1 d + C2 d²");
    for d in [1e-3, 1e-2] {
        let e = calibration::restitution(NormalModel::Viscoelastic, Separation::Overlap, d).unwrap();
        let off = (e - (series.restitution)(d)).abs();
        assert!(off <= (series.rounding)(d) + d * d * d, "d = {d}: {off}");
    }
}

/// Müller & Pöschel's approximants describe the force criterion. For small
/// v* = √d a Padé approximant is the series to its order (O(v*^10) for
/// [3/6]), so there the reference solution must lie within the rounding of
/// the printed coefficients; over the whole range [3/6] must be the closer
/// one of the two wherever rounding does not dominate (v* ≥ 0.2).
#[test]
fn the_force_criterion_is_muller_and_poschel_s_pade() {
    let (p36, p14) = (published("[3/6]"), published("[1/4]"));
    assert_eq!(p36.separation, Separation::Force);
    let e =
        |v_star: f64| calibration::restitution(NormalModel::Viscoelastic, Separation::Force, v_star * v_star).unwrap();
    for v_star in [0.02, 0.05, 0.1, 0.2, 0.3] {
        let d = v_star * v_star;
        let off = (e(v_star) - (p36.restitution)(d)).abs();
        let bound = (p36.rounding)(d) + 1e-12;
        assert!(off <= bound, "v* = {v_star}: |e − Padé [3/6]| = {off:e} > {bound:e}");
    }
    let (mut worst36, mut worst14) = ((0.0f64, 0.0), (0.0f64, 0.0));
    for i in 4..=80 {
        let v_star = 0.05 * i as f64;
        let d = v_star * v_star;
        let ev = e(v_star);
        let (o36, o14) = ((ev - (p36.restitution)(d)).abs(), (ev - (p14.restitution)(d)).abs());
        assert!(o36 < o14, "v* = {v_star}: [3/6] off by {o36:e}, [1/4] by {o14:e}");
        if o36 > worst36.0 {
            worst36 = (o36, v_star);
        }
        if o14 > worst14.0 {
            worst14 = (o14, v_star);
        }
    }
    eprintln!(
        "v* in [0.2, 4]: largest |e − Padé [3/6]| {:.2e} at v* = {:.2}, [1/4] {:.2e} at {:.2}",
        worst36.0, worst36.1, worst14.0, worst14.1
    );
}

/// The approximants' Taylor coefficients in v* (power-series division of
/// their printed coefficients) against what this project derives on its
/// own: no v* term, −C1 at v*², C2 (Ramírez et al.: shared by both
/// criteria) at v*⁴, and at v*⁵ the delayed recovery's (4/15) (e_force −
/// e_overlap = (4/15) d^{5/2}, `the_overlap_criterion_loses_the_attraction_phase`;
/// the overlap series has no odd powers of v*). Tolerance: the first-order
/// effect on each Taylor coefficient of the printed coefficients' rounding
/// (a unit of each one's last digit, as in the model file).
#[test]
fn the_pade_expands_to_the_derived_series() {
    let c1 = NormalModel::Viscoelastic.info().first_order_restitution.unwrap();
    // Taylor coefficients of P/Q up to x^5
    let taylor = |p: &[f64], q: &[f64]| -> [f64; 6] {
        let mut c = [0.0; 6];
        for k in 0..6 {
            let pk = p.get(k).copied().unwrap_or(0.0);
            let s: f64 = (1..=k).map(|j| q.get(j).copied().unwrap_or(0.0) * c[k - j]).sum();
            c[k] = (pk - s) / q[0];
        }
        c
    };
    use demcontact::model::viscoelastic::{PADE_3_6, PADE_3_6_ROUNDING};
    let ((p, q), (dp, dq)) = (PADE_3_6, PADE_3_6_ROUNDING);
    // (the published entry evaluates these coefficients)
    for x in [0.1, 1.0, 3.0] {
        let poly = |c: &[f64]| c.iter().rev().fold(0.0, |s, &ck| s * x + ck);
        assert_eq!((published("[3/6]").restitution)(x * x), poly(&p) / poly(&q));
    }
    let c = taylor(&p, &q);
    let mut bound = [0.0; 6];
    for (coeffs, deltas, is_p) in [(&p[..], &dp[..], true), (&q[..], &dq[..], false)] {
        for (i, &delta) in deltas.iter().enumerate() {
            let mut moved = coeffs.to_vec();
            moved[i] += delta;
            let c_moved = if is_p { taylor(&moved, &q) } else { taylor(&p, &moved) };
            for k in 0..6 {
                bound[k] += (c_moved[k] - c[k]).abs();
            }
        }
    }
    eprintln!("Padé [3/6] Taylor coefficients {c:?}, rounding bounds {bound:?}");
    let expected = [1.0, 0.0, -c1, 0.0, 0.79826, 4.0 / 15.0];
    for k in 0..6 {
        // C2 itself is printed to five decimals
        let tolerance = 1.01 * bound[k] + if k == 4 { 1e-5 } else { 1e-15 };
        assert!(
            (c[k] - expected[k]).abs() <= tolerance,
            "v*^{k}: {} against {} (tolerance {tolerance:e})",
            c[k],
            expected[k]
        );
    }
}
