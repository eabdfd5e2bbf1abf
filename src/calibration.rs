//! Damping ↔ restitution, for every model and separation criterion, in
//! normalised units.
//!
//! Where a model file gives a closed form (linear, Tsuji: `src/model/`),
//! it is used. Every other model is calibrated by one generic numerical
//! method over the dynamics: e(d) from the reference collision solver
//! ([`crate::dynamics::reference::restitution_normalised`]), which falls
//! from e(0) = 1 as the damping d grows, inverted by bracketing and a
//! safeguarded Illinois iteration (bisection every third step, so the
//! bracket shrinks to adjacent doubles in a bounded number of solves).
//!
//! Every result is checked: the damping must be finite and give the
//! requested e to [`CALIBRATION_TOLERANCE`] (relative); otherwise the
//! request is refused with an error naming `restitution` and the range the
//! calibration reaches. Both directions keep to the model's verified damping
//! range ([`NormalModel::check_damping`]; docs/physics.md, "The overdamped
//! limit"): a damping beyond it is refused naming `damping`, an e below
//! e(largest damping) naming `restitution`, each with its allowed range. Under the overlap criterion a model that sticks
//! beyond some damping (Hertz + dashpot for b ≥ b* ≈ 1.128: `src/model/hertz.rs`)
//! reaches e → 0 only in the limit d → b*, where e(d) falls faster than a
//! double can resolve d: below some e the request cannot be met.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::dynamics::reference::restitution_normalised;
use crate::error::{restitution as check_e, Error, Result};
pub use crate::model::linear::{linear_damping, linear_restitution};
use crate::model::{NormalModel, Separation};

/// Relative accuracy in e that every calibration meets (or refuses).
pub const CALIBRATION_TOLERANCE: f64 = 1e-9;
/// Solves of the numerical calibration after the bracket (bounded time).
const MAX_ITERATIONS: usize = 300;

/// Restitution of a model with normalised damping (a, α or b).
pub fn restitution(model: NormalModel, separation: Separation, damping: f64) -> Result<f64> {
    let d = model.check_damping(separation, damping)?;
    match model.closed_form_restitution(separation, d) {
        Some(e) => Ok(e),
        None => numerical_restitution(model, separation, d),
    }
}

/// e(d) from the reference solver (any model).
pub fn numerical_restitution(model: NormalModel, separation: Separation, damping: f64) -> Result<f64> {
    let d = model.check_damping(separation, damping)?;
    restitution_normalised(model.normalised(d), separation)
}

/// Normalised damping (a, α or b) giving restitution `e`, to
/// [`CALIBRATION_TOLERANCE`] relative in e, or an error naming
/// `restitution` and the range that can be reached.
pub fn calibrate(model: NormalModel, separation: Separation, e: f64) -> Result<f64> {
    let e = check_e(e)?;
    if e == 1.0 {
        return Ok(0.0);
    }
    match model.closed_form_damping(separation, e) {
        Some(d) => {
            let d = d?;
            let max = model.max_damping(separation);
            if !(d <= max) {
                let e_min = model.closed_form_restitution(separation, max).unwrap_or(f64::NAN);
                return Err(below_range(model, separation, e, e_min));
            }
            let back = model.closed_form_restitution(separation, d);
            match back {
                Some(got) if d.is_finite() && (got - e).abs() <= CALIBRATION_TOLERANCE * e => Ok(d),
                _ => Err(out_of_reach(model, separation, e, back.unwrap_or(f64::NAN), None)),
            }
        }
        None => numerical_damping(model, separation, e),
    }
}

/// The refusal of a restitution the calibration cannot meet; `reach` is the
/// smallest e reached (the range is [reach, 1]).
fn out_of_reach(model: NormalModel, separation: Separation, e: f64, got: f64, reach: Option<f64>) -> Error {
    let range = match reach {
        Some(r) => format!("[{r:e}, 1]"),
        None => "(0, 1] down to where the closed form loses accuracy".into(),
    };
    Error::NoSolution(format!(
        "restitution = {e:e} cannot be met to {CALIBRATION_TOLERANCE:e} (relative) by the {} model with {} \
         separation (nearest: {got:e}): allowed range {range}",
        model.name(),
        separation.name()
    ))
}

/// The refusal of an e below `e_min`, the restitution at the largest
/// damping of the verified range.
fn below_range(model: NormalModel, separation: Separation, e: f64, e_min: f64) -> Error {
    Error::OutOfRange {
        parameter: "restitution",
        value: e,
        // e_min rounded up to the digits shown: the bound printed is allowed.
        allowed: format!(
            "[{:.4e}, 1] for the {} model under the {} criterion (e at the largest damping, {} ≤ {:e}, of the \
             range within which the reference solver is verified)",
            e_min * (1.0 + 1e-4),
            model.name(),
            separation.name(),
            model.damping_symbol(),
            model.max_damping(separation)
        ),
    }
}

/// The generic calibration (module docs): e(d) is decreasing, e(0) = 1.
pub fn numerical_damping(model: NormalModel, separation: Separation, e: f64) -> Result<f64> {
    let e = check_e(e)?;
    if e == 1.0 {
        return Ok(0.0);
    }
    let f = |d: f64| -> Result<f64> { Ok(numerical_restitution(model, separation, d)? - e) };
    let (mut lo, mut hi) = (0.0f64, 0.5f64);
    let (mut flo, mut fhi) = (1.0 - e, f(hi)?);
    // e(lo) itself (flo is reweighted by the Illinois steps).
    let mut e_lo = 1.0;
    let max = model.max_damping(separation);
    while fhi > 0.0 {
        // e(max) > e: below the verified range.
        if hi >= max {
            return Err(below_range(model, separation, e, fhi + e));
        }
        lo = hi;
        flo = fhi;
        e_lo = fhi + e;
        hi = (2.0 * hi).min(max);
        // Where the solver gives up (its work limits), the request is out of
        // reach: e(lo) is the smallest e met.
        fhi = f(hi).map_err(|_| out_of_reach(model, separation, e, e_lo, Some(e_lo)))?;
    }
    // Illinois (modified regula falsi), bisection every third step.
    let mut side = 0i32;
    for i in 0..MAX_ITERATIONS {
        if fhi == 0.0 {
            break;
        }
        let mut d = (lo * fhi - hi * flo) / (fhi - flo);
        if i % 3 == 2 || !(d > lo && d < hi) {
            d = 0.5 * (lo + hi);
        }
        if !(d > lo && d < hi) {
            break; // lo and hi are adjacent doubles
        }
        let fd = match f(d) {
            Ok(fd) => fd,
            // The solver gave up inside the bracket (e.g. a creeping exit
            // next to the sticking threshold): refuse with what was reached.
            Err(_) => return Err(out_of_reach(model, separation, e, e_lo, Some(e_lo))),
        };
        if (fd > 0.0) == (flo > 0.0) {
            lo = d;
            flo = fd;
            e_lo = fd + e;
            if side == -1 {
                fhi *= 0.5;
            }
            side = -1;
        } else {
            hi = d;
            fhi = fd;
            if side == 1 {
                flo *= 0.5;
            }
            side = 1;
        }
        if fd.abs() <= 1e-3 * CALIBRATION_TOLERANCE * e {
            return Ok(d);
        }
    }
    // The Illinois weights are not the values: evaluate both ends again.
    let (elo, ehi) = (e_lo, f(hi).map(|x| x + e).unwrap_or(0.0));
    let (d, got) = if (elo - e).abs() <= (ehi - e).abs() {
        (lo, elo)
    } else {
        (hi, ehi)
    };
    if (got - e).abs() <= CALIBRATION_TOLERANCE * e {
        Ok(d)
    } else {
        Err(out_of_reach(model, separation, e, got, Some(elo.min(1.0))))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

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
