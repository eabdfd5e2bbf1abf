//! Exact damping ↔ restitution maps, for every model and separation
//! criterion, in normalised units.
//!
//! Linear spring–dashpot, normalised as ξ'' + 2a ξ' + ξ = 0, ξ(0) = 0,
//! ξ'(0) = 1 (paper eq. 2), ω = sqrt(1 − a²):
//! - overlap criterion: ξ returns to 0 at ωτ = π (paper eq. 10), so
//!   e_x = exp(−π a/ω) for a < 1 and e_x = 0 (the particles stick) for a ≥ 1;
//!   inverse a = −ln e / sqrt(π² + ln² e).
//! - force criterion: φ = ξ + 2a ξ' returns to 0 at ωτ_f = 2 arccos a, where
//!   ξ' = −exp(−a τ_f), so e_f = exp(−2a arccos(a)/ω) (Schwager & Pöschel
//!   2008); for a > 1, with W = sqrt(a² − 1), e_f = exp(−2a arccosh(a)/W);
//!   at a = 1, e_f = e^{−2}. e_f falls monotonically from 1 (a = 0) to 0.
//!
//! Tsuji (paper eq. 9, ξ'' + α ξ^{1/4} ξ' + ξ^{3/2} = 0): with s = ξ^{5/4} the
//! phase-plane equation v dv/ds + (4α/5) v + (4/5) s = 0 becomes the linear
//! one with y = 2s/√5 and a = α/√5, and the force φ = ξ^{1/4}(s + α v)
//! vanishes exactly where y + 2a v = 0 does. So e_tsuji(α) = e_linear(α/√5)
//! for both criteria (docs/physics.md, "Calibration"; checked numerically in the tests of the
//! reference solver).
//!
//! Hertz spring with a constant dashpot, ξ'' + b ξ' + ξ^{3/2} = 0: no closed
//! form; e(b) comes from the reference collision solver. Under the overlap
//! criterion it sticks (e = 0) for b ≥ b* ≈ 1.12799 (1.1279881357: bisection
//! to 1e-9 on the reference solver's separated/stuck outcome, the latter from
//! its rigorous sticking certificate; e(b) falls continuously to 0 at b*,
//! e(b* − 1e-3) ≈ 2.1e-4; test `hertz_dashpot_overlap_criterion_sticks_from_b_star`).

use crate::error::{non_negative, restitution as check_e, Error, Result};
use crate::law::{NormalModel, Separation};
use std::f64::consts::PI;

/// h(a) = arccos(a)/sqrt(1 − a²) (a < 1), arccosh(a)/sqrt(a² − 1) (a > 1).
/// 1 − a and a − 1 are exact near 1, so both branches are accurate to a few
/// ulp; within 1e-6 of a = 1 the series 1 + ε/3 + 2ε²/15 (ε = 1 − a) is used.
fn h(a: f64) -> f64 {
    let eps = 1.0 - a;
    if eps.abs() < 1e-6 {
        1.0 + eps / 3.0 + 2.0 * eps * eps / 15.0
    } else if a < 1.0 {
        a.acos() / (eps * (1.0 + a)).sqrt()
    } else {
        a.acosh() / ((a - 1.0) * (a + 1.0)).sqrt()
    }
}

/// Restitution of the linear spring–dashpot with normalised damping `a`.
pub fn linear_restitution(separation: Separation, a: f64) -> f64 {
    match separation {
        Separation::Overlap => {
            if a >= 1.0 {
                0.0
            } else {
                (-PI * a / ((1.0 - a) * (1.0 + a)).sqrt()).exp()
            }
        }
        Separation::Force => (-2.0 * a * h(a)).exp(),
    }
}

/// Normalised damping `a` of the linear spring–dashpot giving restitution `e`.
pub fn linear_damping(separation: Separation, e: f64) -> Result<f64> {
    let e = check_e(e)?;
    if e == 1.0 {
        return Ok(0.0);
    }
    let ln_e = e.ln();
    match separation {
        Separation::Overlap => Ok(-ln_e / (PI * PI + ln_e * ln_e).sqrt()),
        Separation::Force => {
            // Solve g(a) = 2a h(a) + ln e = 0; g is increasing. Bracket, then
            // Newton steps safeguarded by bisection.
            let target = -ln_e;
            let g = |a: f64| 2.0 * a * h(a) - target;
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            while g(hi) < 0.0 {
                lo = hi;
                hi *= 2.0;
                if !hi.is_finite() {
                    return Err(Error::NoSolution(format!("no damping gives restitution {e:e}")));
                }
            }
            // Small-a start: 2a(π/2) ≈ −ln e.
            let mut a = (target / PI).clamp(lo, hi);
            for _ in 0..200 {
                let ga = g(a);
                if ga == 0.0 {
                    return Ok(a);
                }
                if ga < 0.0 {
                    lo = a
                } else {
                    hi = a
                }
                let da = 1e-7 * a.max(1e-3);
                let slope = (g(a + da) - g(a - da)) / (2.0 * da);
                let mut next = a - ga / slope;
                if !(next > lo && next < hi) {
                    next = 0.5 * (lo + hi);
                }
                if (next - a).abs() <= 1e-16 * a.abs() || hi - lo <= 1e-16 * hi {
                    return Ok(next);
                }
                a = next;
            }
            Ok(a)
        }
    }
}

/// Restitution of a model with normalised damping (a, α or b).
pub fn restitution(model: NormalModel, separation: Separation, damping: f64) -> Result<f64> {
    let d = non_negative("damping", damping)?;
    match model {
        NormalModel::Linear => Ok(linear_restitution(separation, d)),
        NormalModel::Tsuji => Ok(linear_restitution(separation, d / 5f64.sqrt())),
        NormalModel::Hertz => hertz_restitution(separation, d),
    }
}

/// Normalised damping (a, α or b) giving restitution `e`, accurate to ~1e-13
/// relative in e for linear and Tsuji (closed forms).
pub fn calibrate(model: NormalModel, separation: Separation, e: f64) -> Result<f64> {
    match model {
        NormalModel::Linear => linear_damping(separation, e),
        NormalModel::Tsuji => Ok(5f64.sqrt() * linear_damping(separation, e)?),
        NormalModel::Hertz => hertz_damping(separation, e),
    }
}

/// e(b) of the Hertz spring with a constant dashpot, from the reference solver.
fn hertz_restitution(separation: Separation, b: f64) -> Result<f64> {
    crate::collision::hertz_dashpot_restitution(b, separation)
}

/// b(e) of the Hertz spring with a constant dashpot: bracketing and
/// safeguarded secant iteration on the reference solver's e(b), which
/// decreases monotonically from e(0) = 1.
fn hertz_damping(separation: Separation, e: f64) -> Result<f64> {
    let e = check_e(e)?;
    if e == 1.0 {
        return Ok(0.0);
    }
    let f = |b: f64| -> Result<f64> { Ok(hertz_restitution(separation, b)? - e) };
    let (mut lo, mut hi) = (0.0f64, 0.5f64);
    let (mut flo, mut fhi) = (1.0 - e, f(hi)?);
    while fhi > 0.0 {
        lo = hi;
        flo = fhi;
        hi *= 2.0;
        if hi > 1e6 {
            return Err(Error::NoSolution(format!(
                "no dashpot coefficient gives restitution {e:e} for the hertz model with {separation:?} separation"
            )));
        }
        fhi = f(hi)?;
    }
    // Illinois (modified regula falsi): superlinear and always bracketed.
    let mut side = 0i32;
    for _ in 0..200 {
        let b = (lo * fhi - hi * flo) / (fhi - flo);
        let fb = f(b)?;
        if fb == 0.0 || (hi - lo) <= 4e-16 * hi {
            return Ok(b);
        }
        if (fb > 0.0) == (flo > 0.0) {
            lo = b;
            flo = fb;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = b;
            fhi = fb;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
        if fb.abs() <= 1e-15 * e {
            return Ok(b);
        }
    }
    Ok(0.5 * (lo + hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_overlap_matches_paper_eq10_11() {
        for &a in &[0.0f64, 0.05, 0.3, 0.7, 0.99] {
            let w = (1.0 - a * a).sqrt();
            let e = linear_restitution(Separation::Overlap, a);
            // velocity at τ = π/ω from eq. 4: ξ' = e^{-aτ}(cos ωτ − (a/ω) sin ωτ)
            let tau = PI / w;
            let v = (-a * tau).exp() * ((w * tau).cos() - a / w * (w * tau).sin());
            assert!((e + v).abs() < 1e-14, "a={a}: {e} vs {}", -v);
        }
        assert_eq!(linear_restitution(Separation::Overlap, 1.0), 0.0);
        assert_eq!(linear_restitution(Separation::Overlap, 3.0), 0.0);
    }

    #[test]
    fn force_criterion_is_continuous_through_critical_damping() {
        let at1 = linear_restitution(Separation::Force, 1.0);
        assert!((at1 - (-2.0f64).exp()).abs() < 1e-15);
        for &d in &[1e-9, 1e-7, 1e-6 * 1.0001, 1e-5, 1e-3] {
            for a in [1.0 - d, 1.0 + d] {
                let e = linear_restitution(Separation::Force, a);
                // e ≈ e^{-2}(1 - 2(a-1)(1 - 1/3)) to first order
                let approx = (-2.0f64).exp() * (1.0 - 4.0 / 3.0 * (a - 1.0));
                assert!((e - approx).abs() < 3.0 * d * d + 1e-15, "a={a} e={e} approx={approx}");
            }
        }
    }

    #[test]
    fn force_criterion_velocity_at_zero_force() {
        // Direct check from eq. 4: at ωτ_f = 2 arccos a, φ = ξ + 2aξ' = 0 and e = −ξ'.
        for &a in &[0.01, 0.2, 0.5, 0.9] {
            let w = (1.0f64 - a * a).sqrt();
            let tau = 2.0 * a.acos() / w;
            let xi = (-a * tau).exp() * (w * tau).sin() / w;
            let v = (-a * tau).exp() * ((w * tau).cos() - a / w * (w * tau).sin());
            assert!((xi + 2.0 * a * v).abs() < 1e-14);
            assert!((linear_restitution(Separation::Force, a) + v).abs() < 1e-14);
        }
        // a > 1 (eq. 3): ξ = e^{-aτ} sinh(Wτ)/W
        for &a in &[1.5, 4.0, 50.0] {
            let w = (a * a - 1.0f64).sqrt();
            let tau = 2.0 * a.acosh() / w;
            let xi = (-a * tau).exp() * (w * tau).sinh() / w;
            let v = (-a * tau).exp() * ((w * tau).cosh() - a / w * (w * tau).sinh());
            assert!((xi + 2.0 * a * v).abs() < 1e-13 * (1.0 + v.abs()));
            let e = linear_restitution(Separation::Force, a);
            assert!((e + v).abs() < 1e-12 * e, "a={a}: {e} vs {}", -v);
        }
    }

    #[test]
    fn round_trips_linear_and_tsuji() {
        for model in [NormalModel::Linear, NormalModel::Tsuji] {
            for sep in [Separation::Overlap, Separation::Force] {
                for i in 0..=98 {
                    let e = 0.01 + 0.01 * i as f64;
                    let d = calibrate(model, sep, e).unwrap();
                    let back = restitution(model, sep, d).unwrap();
                    assert!((back - e).abs() <= 1e-12 * e, "{model:?} {sep:?} e={e}: {back}");
                }
            }
        }
    }

    #[test]
    fn tsuji_alpha_is_sqrt5_times_linear_a() {
        let a = calibrate(NormalModel::Linear, Separation::Overlap, 0.5).unwrap();
        let alpha = calibrate(NormalModel::Tsuji, Separation::Overlap, 0.5).unwrap();
        assert!((alpha - 5f64.sqrt() * a).abs() < 1e-15);
    }

    #[test]
    fn bad_restitution_is_named() {
        for e in [0.0, -0.1, 1.5, f64::NAN] {
            let err = calibrate(NormalModel::Tsuji, Separation::Force, e)
                .unwrap_err()
                .to_string();
            assert!(err.contains("restitution") && err.contains("(0, 1]"), "{err}");
        }
        assert_eq!(calibrate(NormalModel::Linear, Separation::Force, 1.0).unwrap(), 0.0);
    }
}
