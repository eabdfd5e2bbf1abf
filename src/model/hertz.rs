//! The Hertz spring with a constant dashpot, F = k δ^{3/2} + q δ',
//! k = 4/3 E* sqrt(R*) (Hertz 1882; paper eq. 6), and everything about it.
//! The Hertz spring itself is shared with the Tsuji law (`tsuji.rs`).
//!
//! Normalised (δ0 = (m* v0²/k)^{2/5}, t0 = δ0/v0, paper eqs. 7–8):
//! ξ'' + b ξ' + ξ^{3/2} = 0 with b = q t0/m*, which depends on the impact
//! speed (b ∝ v0^{−1/5}); a normalised b therefore refers to a reference
//! speed (`reference_speed`).
//!
//! No closed form for e(b): the calibration is numerical over the reference
//! solver (`crate::calibration`). Under the overlap criterion the contact
//! sticks (e = 0) for b ≥ b* ≈ 1.12799 (1.1279881357: bisection to 1e-9 on
//! the reference solver's separated/stuck outcome, the latter from the
//! sticking certificate below; e(b) falls continuously to 0 at b*,
//! e(b* − 1e-3) ≈ 2.1e-4; test `hertz_dashpot_overlap_criterion_sticks_from_b_star`).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::parts::{NoDamping, Spring, SpringAt, ViscousCoefficient, ViscousDamping};
use super::{ModelInfo, NormalDamping, NormalLaw, NormalSpec, NormalisedForm, Separation};
use crate::error::{non_negative, positive, Result};
use crate::pair::{self, Pair};
use crate::parameter::table::{id, Read};

pub const INFO: ModelInfo = ModelInfo {
    name: "hertz",
    formula: "F = k d^1.5 + q d', k = 4/3 E* sqrt(R*) (Hertz spring, constant dashpot)",
    damping_symbol: "b",
    damping_letter: "b",
    damping_meaning: "b = q t0 / m* at the impact speed v0 (t0 from Zhang & Whiten eqs. 7-8)",
    stress_strain_exponent: 1.5,
    damping_label: "b",
    material_spring: true,
    accepts_coefficient: true,
    damping_speed_exponent: -0.2,
    first_order_restitution: None,
    published_restitution: &[],
    reads: &[
        // E* of the Hertz spring: the pair's own, or mixed from the bodies'
        // E and ν (docs/physics.md, "Convention")
        Read::optional(id::EFFECTIVE_MODULUS),
        Read::always(id::YOUNG).unless(id::EFFECTIVE_MODULUS),
        Read::always(id::POISSON).unless(id::EFFECTIVE_MODULUS),
        // the normalised damping b refers to an impact speed
        Read::damped(id::REFERENCE_SPEED),
        Read::one_of(id::DAMPING_COEFFICIENT, &[id::RESTITUTION, id::NORMALISED_DAMPING]),
    ],
    // [overlap, force]: e0 = b^{-5/2} = 3.2e-13 at b = 1e5 (docs/physics.md,
    // "The overdamped limit").
    max_damping: [1e5, 1e5],
};

/// Hertz spring F = k x^{3/2}, k = 4/3 E* sqrt(R*) (Hertz 1882; paper eq. 6).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HertzSpring;

impl Spring for HertzSpring {
    /// With a = sqrt(R* x): κ = k sqrt(x) = 4/3 E* a and F = κ x — one
    /// square root for the spring, shared with Tsuji and Mindlin.
    #[inline(always)]
    fn at(&self, pair: &Pair, x: f64) -> SpringAt {
        let a = (pair.effective_radius * x).sqrt();
        let secant = 4.0 / 3.0 * pair.effective_young * a;
        SpringAt {
            overlap: x,
            force: secant * x,
            secant_stiffness: secant,
            contact_radius: a,
        }
    }
    #[inline(always)]
    fn constant(&self, pair: &Pair) -> f64 {
        4.0 / 3.0 * pair.effective_young * pair.effective_radius.sqrt()
    }
    #[inline(always)]
    fn force(k: f64, x: f64) -> f64 {
        k * x * x.sqrt()
    }
    #[inline(always)]
    fn stiffness(k: f64, x: f64) -> f64 {
        1.5 * k * x.sqrt()
    }
    fn elastic_max_overlap(k: f64, m: f64, v: f64) -> f64 {
        // ½ m v² = (2/5) k x^{5/2}
        (1.25 * m * v * v / k).powf(0.4)
    }
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        pair::require(
            "effective_young",
            pair.effective_young,
            "(0, inf), for the Hertz spring",
        )?;
        pair::require(
            "effective_radius",
            pair.effective_radius,
            "(0, inf), for the Hertz spring",
        )
    }
    const EXPONENT: f64 = 1.5;
    #[inline(always)]
    fn mean_force(k: f64, a: f64, b: f64) -> f64 {
        k * super::integration::mean_power_3_2(a, b)
    }
}

/// The SI law: a dashpot given as b at `reference_speed`, or as q.
pub fn compose(spec: &NormalSpec) -> Result<NormalLaw> {
    Ok(match spec.damping {
        NormalDamping::Elastic => NormalLaw::HertzElastic(spec.compose(HertzSpring, NoDamping)),
        NormalDamping::Normalised(b) => NormalLaw::HertzDashpot(spec.compose(
            HertzSpring,
            ViscousDamping {
                coefficient: ViscousCoefficient::HertzNormalised {
                    b,
                    reference_speed: positive("reference_speed", spec.value(id::REFERENCE_SPEED))?,
                },
            },
        )),
        NormalDamping::Coefficient(q) => NormalLaw::HertzDashpot(spec.compose(
            HertzSpring,
            ViscousDamping {
                coefficient: ViscousCoefficient::Physical(non_negative("damping_coefficient", q)?),
            },
        )),
    })
}

/// The Hertz scales δ0 = (m* v0²/k)^{2/5}, t0 = δ0/v0 (paper eqs. 7–8).
pub fn time_scale(k: f64, m: f64, v0: f64) -> f64 {
    (m * v0 * v0 / k).powf(0.4) / v0
}

/// b = q t0/m* and t0.
pub fn normalise(k: f64, q: f64, m: f64, v0: f64) -> (f64, f64) {
    let t0 = time_scale(k, m, v0);
    (q * t0 / m, t0)
}

/// Normalised Hertz spring: φ_s = ξ^{3/2}, shared by the Hertz-spring models.
#[inline]
pub fn spring(xi: f64) -> f64 {
    let x = xi.max(0.0);
    x * x.sqrt()
}

/// The normalised form φ = ξ^{3/2} + b ξ'.
pub struct Form;

impl NormalisedForm for Form {
    const SMOOTH_AT_TOUCH: bool = false;
    /// Elastic: the leapfrog's error is limited by the touch, where the
    /// force is not smooth (ξ^{3/2}): O(dt^{5/2}).
    const ELASTIC_VERLET_ORDER: f64 = 2.5;
    #[inline]
    fn force(b: f64, xi: f64, v: f64) -> f64 {
        spring(xi) + b * v
    }
    #[inline]
    fn dforce_t(b: f64, xi: f64, v: f64) -> f64 {
        1.5 * xi.max(0.0).sqrt() * v - b * Self::force(b, xi, v)
    }
    #[inline]
    fn force_s(b: f64, s: f64, v: f64) -> f64 {
        let s2 = s * s;
        s2 * s2 * s2 + b * v
    }
    #[inline]
    fn dforce_s(b: f64, s: f64, v: f64) -> f64 {
        1.5 * s * s * v - b * Self::force_s(b, s, v)
    }
    #[inline]
    fn spring_stiffness(xi: f64) -> f64 {
        1.5 * xi.max(0.0).sqrt()
    }
    #[inline]
    fn energy(xi: f64) -> f64 {
        let x = xi.max(0.0);
        0.4 * x * x * x.sqrt()
    }
    /// ½ = (2/5) ξ^{5/2}.
    fn elastic_max_overlap() -> f64 {
        1.25f64.powf(0.4)
    }
    fn frozen_coefficients(b: f64, x: f64) -> (f64, f64) {
        (1.5 * x.sqrt(), b)
    }
    /// b > 0: {ξ' ≥ −cξ, ξ ≤ ξ1} for some c < b with c(b − c) > ξ1^{1/2}
    /// is invariant: on the line d(ξ' + cξ)/dτ = (b − c)cξ − ξ^{3/2} > 0.
    fn sticks(b: f64, xi: f64, v: f64) -> bool {
        let c = (-v / xi).max(0.5 * b);
        b > 0.0 && c < b && c * (b - c) > xi.sqrt()
    }
    /// Only the elastic case has a closed form (e = 1).
    fn restitution(_separation: Separation, b: f64) -> Option<f64> {
        (b == 0.0).then_some(1.0)
    }
}
