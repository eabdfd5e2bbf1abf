//! The Tsuji et al. (1992) law, F = k δ^{3/2} + α sqrt(m* k) δ^{1/4} δ'
//! (paper eq. 6): the Hertz spring (`hertz.rs`) with a damper that makes e
//! independent of the impact speed, and everything about it.
//!
//! Normalised (Hertz scales): ξ'' + α ξ^{1/4} ξ' + ξ^{3/2} = 0 (paper eq. 9),
//! α in the m* convention (for two equal spheres α(m*) = √2 α(Tsuji)).
//!
//! Exact calibration (docs/physics.md, "Calibration"): with s = ξ^{5/4} the
//! phase-plane equation v dv/ds + (4α/5) v + (4/5) s = 0 becomes the linear
//! one with y = 2s/√5 and a = α/√5, and the force φ = ξ^{1/4}(s + α v)
//! vanishes exactly where y + 2a v = 0 does. So e_tsuji(α) = e_linear(α/√5)
//! for both criteria (checked numerically in the tests of the reference
//! solver).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::hertz::{self, HertzSpring};
use super::linear::{linear_damping, linear_restitution};
use super::parts::{Damping, HertzPowerDamper, SpringAt};
use super::{ModelInfo, NormalDamping, NormalLaw, NormalSpec, NormalisedForm, Separation};
use crate::error::{Error, Result};
use crate::pair::{self, Pair};
use crate::parameter::table::{id, Read};

pub const INFO: ModelInfo = ModelInfo {
    name: "tsuji",
    formula: "F = k d^1.5 + alpha sqrt(m* k) d^0.25 d' (Tsuji et al. 1992; Zhang & Whiten eq. 6)",
    damping_symbol: "alpha",
    damping_letter: "α",
    damping_meaning: "alpha in F = k d^1.5 + alpha sqrt(m* k) d^0.25 d' (Zhang & Whiten eq. 6), m* convention",
    stress_strain_exponent: 1.5,
    damping_label: "alpha (m* convention)",
    material_spring: true,
    accepts_coefficient: false,
    damping_speed_exponent: 0.0,
    first_order_restitution: None,
    published_restitution: &[],
    reads: &[
        // E* of the Hertz spring: the pair's own, or mixed from the bodies'
        // E and ν (docs/physics.md, "Convention")
        Read::optional(id::EFFECTIVE_MODULUS),
        Read::always(id::YOUNG).unless(id::EFFECTIVE_MODULUS),
        Read::always(id::POISSON).unless(id::EFFECTIVE_MODULUS),
    ],
    // [overlap, force]: e0 = 5/(4α²) = 1.25e-12 at α = 1e6 (docs/physics.md,
    // "The overdamped limit").
    max_damping: [1e6, 1e6],
};

/// Tsuji et al. (1992) damping F_d = α sqrt(m* k) x^{1/4} xdot (paper eq. 6).
/// α uses the effective mass m*; Tsuji's own α used the particle mass, so for
/// two equal spheres α(m*) = √2 α(Tsuji).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TsujiDamping {
    pub alpha: f64,
}

impl Damping for TsujiDamping {
    #[inline(always)]
    fn coefficient(&self, pair: &Pair, k: f64) -> f64 {
        self.alpha * (pair.effective_mass * k).sqrt()
    }
    #[inline(always)]
    fn force(c: f64, x: f64, xdot: f64) -> f64 {
        c * x.sqrt().sqrt() * xdot
    }
    #[inline(always)]
    fn viscosity(c: f64, x: f64) -> f64 {
        c * x.sqrt().sqrt()
    }
    /// m* is read even for α = 0 (elastic): the damping term is then
    /// 0 × sqrt(m* κ), which a non-finite m* turns into NaN.
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        pair::require("effective_mass", pair.effective_mass, "(0, inf), for the Tsuji damping")
    }
    const EXPONENT: f64 = 0.25;
    #[inline(always)]
    fn mean_force(c: f64, a: f64, b: f64, xdot: f64) -> f64 {
        let (r, s) = (a.sqrt().sqrt(), b.sqrt().sqrt());
        c * super::integration::mean_power_1_4_roots(r, s) * xdot
    }
    /// α sqrt(m* k) x^{1/4} = α sqrt(m* κ) with the spring's secant stiffness
    /// κ = k sqrt(x): one square root.
    #[inline(always)]
    fn force_at(&self, pair: &Pair, _k: f64, spring: &SpringAt, xdot: f64) -> f64 {
        self.alpha * (pair.effective_mass * spring.secant_stiffness).sqrt() * xdot
    }
}

/// The SI law: α is dimensionless, so a physical coefficient is refused.
pub fn compose(spec: &NormalSpec) -> Result<NormalLaw> {
    let alpha = match spec.damping {
        NormalDamping::Elastic => 0.0,
        NormalDamping::Normalised(alpha) => alpha,
        NormalDamping::Coefficient(_) => {
            return Err(Error::InvalidChoice {
                parameter: "damping_kind",
                value: 3,
                allowed: "none, normalised or restitution for the tsuji model (alpha is dimensionless)",
            })
        }
    };
    Ok(NormalLaw::TsujiDamped(
        spec.compose(HertzSpring, TsujiDamping { alpha }),
    ))
}

/// α = c/sqrt(m* k) (c = α sqrt(m* k), the damper's coefficient), Hertz t0.
pub fn normalise(k: f64, c: f64, m: f64, v0: f64) -> (f64, f64) {
    (c / (m * k).sqrt(), hertz::time_scale(k, m, v0))
}

/// The normalised form φ = ξ^{3/2} + α ξ^{1/4} ξ'.
pub struct Form;

/// The Hertz spring with the damper α ξ^{1/4} ξ' (shared with `viscoelastic.rs`).
type Shared = HertzPowerDamper<1>;

impl NormalisedForm for Form {
    const SMOOTH_AT_TOUCH: bool = false;
    /// As the Hertz spring's (the touch limits it).
    const ELASTIC_VERLET_ORDER: f64 = 2.5;
    #[inline]
    fn force(alpha: f64, xi: f64, v: f64) -> f64 {
        Shared::force(alpha, xi, v)
    }
    #[inline]
    fn dforce_t(alpha: f64, xi: f64, v: f64) -> f64 {
        Shared::dforce_t(alpha, xi, v)
    }
    #[inline]
    fn force_s(alpha: f64, s: f64, v: f64) -> f64 {
        Shared::force_s(alpha, s, v)
    }
    /// φ/s = s⁵ + α ξ'.
    #[inline]
    fn force_s_reduced(alpha: f64, s: f64, v: f64) -> f64 {
        Shared::force_s_reduced(alpha, s, v)
    }
    /// s³ dφ/dτ (smooth at s = 0).
    #[inline]
    fn dforce_s(alpha: f64, s: f64, v: f64) -> f64 {
        Shared::dforce_s(alpha, s, v)
    }
    #[inline]
    fn spring_stiffness(xi: f64) -> f64 {
        <hertz::Form as NormalisedForm>::spring_stiffness(xi)
    }
    #[inline]
    fn energy(xi: f64) -> f64 {
        <hertz::Form as NormalisedForm>::energy(xi)
    }
    fn elastic_max_overlap() -> f64 {
        <hertz::Form as NormalisedForm>::elastic_max_overlap()
    }
    fn frozen_coefficients(alpha: f64, x: f64) -> (f64, f64) {
        Shared::frozen_coefficients(alpha, x)
    }
    /// α² ≥ 5: {ξ' ≥ −c ξ^{5/4}}, c = (α + sqrt(α² − 5))/2.5, is invariant
    /// (on the boundary d(ξ' + cξ^{5/4})/dτ = ξ^{3/2}(αc − 1 − 1.25c²) ≥ 0),
    /// and ∫dξ/ξ^{5/4} diverges at 0. At α² = 5 the boundary is a trajectory.
    fn sticks(alpha: f64, xi: f64, v: f64) -> bool {
        alpha * alpha >= 5.0 && -v <= (alpha + (alpha * alpha - 5.0).sqrt()) / 2.5 * xi * xi.sqrt().sqrt()
    }
    fn restitution(separation: Separation, alpha: f64) -> Option<f64> {
        Some(linear_restitution(separation, alpha / 5f64.sqrt()))
    }
    fn damping(separation: Separation, e: f64) -> Option<Result<f64>> {
        Some(linear_damping(separation, e).map(|a| 5f64.sqrt() * a))
    }
}
