//! References for the elastic oblique impact of a sphere on a wall in Maw,
//! Barber & Fawcett's normalisation (Wear 38:101, 1976; see
//! [`super::oblique`] for Ψ, κ and χ): their theory, its no-slip limit, and
//! the no-slip limit of this crate's incremental spring.
//!
//! All three depend on χ and Ψ1 only, so they are computed in normalised
//! units: m = R = v_n = 1, Hertz k = (4/3) E* sqrt(R) = 1 (E* = 3/4),
//! λ = 1 + m R²/I = 7/2 (solid sphere), G* = χ E*/(2λ), μ = 1, so that
//! κ = 4 G*/E* and c_in = Ψ1/κ. The normal motion is Hertz's, δ'' = −δ^{3/2}
//! (e = 1), and the contact-point velocity obeys c' = λ F_t.
//!
//! # Maw et al.'s theory ([`theory_psi2`])
//! Maw et al. solve the Mindlin–Deresiewicz contact of elastically similar
//! bodies (no normal–tangential coupling) with Coulomb friction pointwise,
//! under the Hertz normal history. The method of dimensionality reduction
//! solves the same problem exactly for any loading history of an
//! axisymmetric contact (Popov & Heß 2015, *Method of Dimensionality
//! Reduction in Contact Mechanics and Friction*, Springer;
//! applied to this impact by Lyashenko & Popov 2015, Sci. Rep. 5:8479): a
//! row of independent springs at x ∈ (−a, a) on the 1-D profile
//! g(x) = x²/R, each of normal stiffness E* dx and tangential stiffness
//! 4 G* dx, the tangential one a spring–slider with |f_t| ≤ μ f_n that enters
//! the contact unstressed (when a(t) = |x|) and is released when it leaves.
//! Here the springs are n_e cells of width dx = 1.01 a_max/n_e at the cell
//! midpoints x_i (x > 0, doubled by symmetry), stepped with the host scheme
//! (the contact-point velocity of the half step, as [`super::oblique`]);
//! the normal force is Hertz's k δ^{3/2} itself. The error is O(dx) + O(dt):
//! [`Resolution`] sets both, and the report compares two resolutions.
//!
//! No slip (μ → ∞, [`theory_no_slip_ratio`]): every spring keeps the
//! displacement since it entered, so F_t(t) = −∫ 8 G* min_{[s,t]} a dξ(s):
//! an increment of tangential displacement dξ at contact radius a(s) stiffens
//! with the contact while it grows (the new annulus enters unstressed:
//! Mindlin & Deresiewicz 1953) and loses, when the contact shrinks below
//! a(s), the part outside. In this limit c_out/c_in = Ψ2/Ψ1 is independent
//! of Ψ1: the small-angle limit of Maw et al.'s theory.
//!
//! # The incremental spring without slider ([`spring_no_slip_ratio`])
//! The continuous limit of [`demcontact::tangential::CoulombSpring`] with μ → ∞
//! (docs/physics.md, "Tangential spring"): F' = −k_t c while loading
//! (δ' > 0) and F' = F a'/a − k_t c while unloading, k_t = 8 G* a
//! (Mindlin 1949), a = sqrt(R δ). While unloading H = F/a obeys H' = −8 G* c,
//! which removes the a'/a singularity at the end of the contact; the system
//! (δ, δ', c, F or H) is integrated with classical RK4 (steps of the given
//! count per 3.2 normalised time units), the switch at δ' = 0 and the end at
//! δ = 0 located inside their steps by regula falsi on fresh RK4 steps. The
//! sqrt(δ) at both ends limits the order to about 1.5 (measured): 16000
//! steps are accurate to ~1e-6.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use demcontact::error::{non_negative, positive, Error, Result};

/// λ = 1 + m R²/I of a solid sphere (I = 2/5 m R²).
const LAMBDA: f64 = 3.5;
/// Normalised E* (so that k = (4/3) E* sqrt(R) = 1 with R = 1).
const YOUNG: f64 = 0.75;
/// About the normalised Hertz contact time (3.218...): the step is this over
/// the number of steps asked for.
const CONTACT_TIME: f64 = 3.2;

/// Discretisation of Maw et al.'s theory (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resolution {
    /// Springs on x > 0.
    pub elements: usize,
    /// Time steps per normalised time 3.2 (about one contact).
    pub steps: usize,
}

fn check_chi(chi: f64) -> Result<f64> {
    positive("chi", chi)
}

/// Maw et al.'s Ψ2 for incidence Ψ1 and parameter χ (module docs). A
/// non-finite `friction` is the no-slip limit.
fn mdr(chi: f64, psi1: f64, friction: f64, res: &Resolution) -> Result<f64> {
    check_chi(chi)?;
    non_negative("psi1", psi1)?;
    if res.elements < 1 || res.steps < 10 {
        return Err(Error::invalid(
            "resolution",
            res.elements.min(res.steps) as f64,
            "elements >= 1, steps >= 10",
        ));
    }
    let shear = chi * YOUNG / (2.0 * LAMBDA);
    let kappa = 4.0 * shear / YOUNG;
    // Ψ2 is linear in c without slip: then c_in = 1 and the ratio is returned.
    let c_in = if friction.is_finite() { psi1 / kappa } else { 1.0 };
    // Elastic largest overlap (5/4)^{2/5} (energy ½ = (2/5) δ^{5/2}); the
    // 1 % margin covers the scheme's overshoot.
    let a_max = 1.25f64.powf(0.2);
    let dx = 1.01 * a_max / res.elements as f64;
    let x2: Vec<f64> = (0..res.elements).map(|i| ((i as f64 + 0.5) * dx).powi(2)).collect();
    let mut u = vec![0.0; res.elements];
    let stiffness = 4.0 * shear * dx;
    let dt = CONTACT_TIME / res.steps as f64;
    let (mut delta, mut rate, mut c) = (0.0f64, 1.0f64, c_in);
    let mut steps = 0usize;
    loop {
        delta += dt * rate;
        if !(delta > 0.0) {
            break;
        }
        let mut ft = 0.0;
        for (ui, &xi2) in u.iter_mut().zip(&x2) {
            let gap = delta - xi2;
            if gap > 0.0 {
                let mut w = *ui - c * dt;
                let limit = friction * YOUNG * gap / (4.0 * shear);
                if w.abs() > limit {
                    w = limit.copysign(w);
                }
                *ui = w;
                ft += w;
            } else {
                // outside the contact (never entered, or released)
                *ui = 0.0;
            }
        }
        ft *= 2.0 * stiffness;
        rate -= dt * delta * delta.sqrt();
        c += dt * LAMBDA * ft;
        steps += 1;
        if steps > 100 * res.steps {
            return Err(Error::NoSolution("MBF reference: the contact did not end".into()));
        }
    }
    Ok(if friction.is_finite() { kappa * c } else { c })
}

/// Maw et al.'s Ψ2 (module docs) at incidence Ψ1 for parameter χ.
pub fn theory_psi2(chi: f64, psi1: f64, res: &Resolution) -> Result<f64> {
    mdr(chi, psi1, 1.0, res)
}

/// Ψ2/Ψ1 of Maw et al.'s theory without slip (μ → ∞; module docs).
pub fn theory_no_slip_ratio(chi: f64, res: &Resolution) -> Result<f64> {
    mdr(chi, 0.0, f64::INFINITY, res)
}

/// Ψ2/Ψ1 of the incremental spring without slider (module docs), RK4 with
/// `steps` steps per normalised time 3.2.
pub fn spring_no_slip_ratio(chi: f64, steps: usize) -> Result<f64> {
    check_chi(chi)?;
    if steps < 10 {
        return Err(Error::invalid("steps", steps as f64, "[10, inf)"));
    }
    let shear = chi * YOUNG / (2.0 * LAMBDA);
    let h = CONTACT_TIME / steps as f64;
    // y = (δ, δ', c, F) while loading, (δ, δ', c, H = F/a) while unloading.
    let rhs = |y: &[f64; 4], unloading: bool| -> [f64; 4] {
        let d = y[0].max(0.0);
        let a = d.sqrt();
        if unloading {
            [y[1], -d * a, LAMBDA * a * y[3], -8.0 * shear * y[2]]
        } else {
            [y[1], -d * a, LAMBDA * y[3], -8.0 * shear * a * y[2]]
        }
    };
    let rk4 = |y: &[f64; 4], h: f64, unloading: bool| -> [f64; 4] {
        let add =
            |y: &[f64; 4], k: &[f64; 4], s: f64| [y[0] + s * k[0], y[1] + s * k[1], y[2] + s * k[2], y[3] + s * k[3]];
        let k1 = rhs(y, unloading);
        let k2 = rhs(&add(y, &k1, 0.5 * h), unloading);
        let k3 = rhs(&add(y, &k2, 0.5 * h), unloading);
        let k4 = rhs(&add(y, &k3, h), unloading);
        let mut out = *y;
        for i in 0..4 {
            out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        out
    };
    // The state at the zero of component `i` inside the step from `y` (where
    // it is > 0) to `next` (≤ 0): a fresh RK4 step of θh, θ by the Illinois
    // variant of regula falsi; returns (state, θ).
    let event = |y: &[f64; 4], next: &[f64; 4], i: usize, unloading: bool| -> ([f64; 4], f64) {
        let (mut lo, mut flo, mut hi, mut fhi) = (0.0, y[i], 1.0, next[i]);
        let mut best = (*next, 1.0);
        for _ in 0..100 {
            let theta = (lo * fhi - hi * flo) / (fhi - flo);
            let m = rk4(y, theta * h, unloading);
            best = (m, theta);
            if m[i] == 0.0 || hi - lo < 1e-15 {
                break;
            }
            if m[i] > 0.0 {
                lo = theta;
                flo = m[i];
                fhi *= 0.5;
            } else {
                hi = theta;
                fhi = m[i];
                flo *= 0.5;
            }
        }
        best
    };
    let mut y: [f64; 4] = [0.0, 1.0, 1.0, 0.0];
    let mut unloading = false;
    for _ in 0..100 * steps {
        let next = rk4(&y, h, unloading);
        if !unloading && !(next[1] > 0.0) {
            // δ' = 0 inside the step: switch there, then finish the step.
            let (mut m, theta) = event(&y, &next, 1, false);
            unloading = true;
            m[3] /= m[0].sqrt();
            y = rk4(&m, (1.0 - theta) * h, true);
            continue;
        }
        if !(next[0] > 0.0) {
            if !unloading {
                return Err(Error::NoSolution("spring reference: no unloading".into()));
            }
            return Ok(event(&y, &next, 0, true).0[2]);
        }
        y = next;
    }
    Err(Error::NoSolution("spring reference: the contact did not end".into()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gross sliding (Ψ1 above 4χ − 1): Ψ2 = Ψ1 − 4χ, since every spring
    /// then slides at its limit μ f_n, and Σ f_n dt is the normal impulse
    /// 2 m v_n up to the springs' O(dx²) (below) and the scheme's normal
    /// error 2χ|e − 1| (~1e-7 at 2000 steps).
    #[test]
    fn theory_slides_throughout_above_four_chi_minus_one() {
        let chi = 3.5 * 0.55 / 1.55;
        let res = Resolution {
            elements: 200,
            steps: 2000,
        };
        // The springs' normal forces sum to Hertz's k δ^{3/2} (the normal
        // motion) up to the midpoint rule's O(dx²), relative (1/n_e)².
        let tol = (1.0 / res.elements as f64).powi(2);
        for psi1 in [4.0 * chi - 0.9, 4.0 * chi + 2.0] {
            let psi2 = theory_psi2(chi, psi1, &res).unwrap();
            assert!((psi2 - (psi1 - 4.0 * chi)).abs() < tol * psi1, "{psi1}: {psi2}");
        }
        // below the threshold the impact sticks for part of the contact
        let psi1 = 4.0 * chi - 1.5;
        let psi2 = theory_psi2(chi, psi1, &res).unwrap();
        assert!(psi2 - (psi1 - 4.0 * chi) > 1e-2, "{psi2}");
    }

    /// The reference is used against first-order host-scheme errors of
    /// 1e-3 and their extrapolations (~1e-4): its own step-halving change
    /// must be far below, and falling.
    #[test]
    fn spring_reference_converges() {
        let chi = 3.5 * 0.55 / 1.55;
        let r: Vec<f64> = [4000, 8000, 16000]
            .iter()
            .map(|&n| spring_no_slip_ratio(chi, n).unwrap())
            .collect();
        let (d1, d2) = ((r[1] - r[0]).abs(), (r[2] - r[1]).abs());
        assert!(d2 < d1 && d2 < 1e-5, "{r:?}");
    }
}
