//! The linear spring–dashpot, F = k δ + q δ' (Cundall & Strack 1979; paper
//! eq. 1), and everything about it.
//!
//! Normalised (t0 = sqrt(m*/k), δ0 = v0 t0): ξ'' + 2a ξ' + ξ = 0, ξ(0) = 0,
//! ξ'(0) = 1, a = q/(2 sqrt(m* k)) (paper eq. 2), ω = sqrt(1 − a²).
//!
//! Restitution in closed form (docs/physics.md, "Calibration"):
//! - overlap criterion: ξ returns to 0 at ωτ = π (paper eq. 10), so
//!   e_x = exp(−π a/ω) for a < 1 and e_x = 0 (the particles stick) for a ≥ 1;
//!   inverse a = −ln e / sqrt(π² + ln² e).
//! - force criterion: φ = ξ + 2a ξ' returns to 0 at ωτ_f = 2 arccos a, where
//!   ξ' = −exp(−a τ_f), so e_f = exp(−2a arccos(a)/ω) (Schwager & Pöschel
//!   2008); for a > 1, with W = sqrt(a² − 1), e_f = exp(−2a arccosh(a)/W);
//!   at a = 1, e_f = e^{−2}. e_f falls monotonically from 1 (a = 0) to 0.
//!
//! Contact time in closed form (docs/physics.md, "The linear spring from a
//! contact time"), in units of t0:
//! - overlap criterion: τ_x = π/ω (paper eq. 10; a < 1);
//! - force criterion: τ_f = 2 arccos(a)/ω for a < 1, 2 arccosh(a)/W for
//!   a > 1, 2 at a = 1, i.e. τ_f = 2 h(a) with h below.
//!
//! So a contact time t_c requested with the restitution fixes the spring per
//! unit mass: ω0² = k/m* = (τ(a)/t_c)², a calibrated from e for the same
//! criterion ([`ContactTimeSpring`]; YADE's ViscElMat parameterisation, whose
//! k = m* (π² + ln² e)/t_c² is the overlap case).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::parts::{NoDamping, Spring, SpringAt, ViscousCoefficient, ViscousDamping};
use super::{ModelInfo, NormalDamping, NormalLaw, NormalSpec, NormalisedForm, Separation};
use crate::error::{non_negative, positive, restitution as check_e, Error, Result};
use crate::pair::{self, Pair};
use crate::parameter::table::{id, Read};
use std::f64::consts::PI;

pub const INFO: ModelInfo = ModelInfo {
    name: "linear",
    formula: "F = k d + q d' (Cundall & Strack 1979; Zhang & Whiten eq. 1)",
    damping_symbol: "a",
    damping_letter: "a",
    damping_meaning: "a = q / (2 sqrt(m* k)) (Zhang & Whiten eq. 2)",
    stress_strain_exponent: 1.0,
    damping_label: "a",
    material_spring: false,
    accepts_coefficient: true,
    damping_speed_exponent: 0.0,
    first_order_restitution: None,
    published_restitution: &[],
    reads: &[
        Read::one_of(id::NORMAL_STIFFNESS, &[id::CONTACT_TIME]),
        // a contact time sets the spring per unit mass with a calibrated e
        Read::one_of(id::CONTACT_TIME, &[id::NORMAL_STIFFNESS]).excluding(&[id::DAMPING_COEFFICIENT]),
        Read::one_of(id::DAMPING_COEFFICIENT, &[id::RESTITUTION, id::NORMALISED_DAMPING]),
    ],
    // [overlap, force]: e0 = 1/(4a²) = 2.5e-13 at a = 1e6 (docs/physics.md,
    // "The overdamped limit").
    max_damping: [1e6, 1e6],
};

/// Linear spring F = k x (Cundall & Strack 1979; paper eq. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSpring {
    /// k [N/m]
    pub stiffness: f64,
}

impl Spring for LinearSpring {
    #[inline(always)]
    fn at(&self, pair: &Pair, x: f64) -> SpringAt {
        SpringAt {
            overlap: x,
            force: self.stiffness * x,
            secant_stiffness: self.stiffness,
            contact_radius: (pair.effective_radius * x).sqrt(),
        }
    }
    #[inline(always)]
    fn constant(&self, _pair: &Pair) -> f64 {
        self.stiffness
    }
    #[inline(always)]
    fn force(k: f64, x: f64) -> f64 {
        k * x
    }
    #[inline(always)]
    fn stiffness(k: f64, _x: f64) -> f64 {
        k
    }
    fn elastic_max_overlap(k: f64, m: f64, v: f64) -> f64 {
        v * (m / k).sqrt()
    }
    /// k comes from the config; R* only feeds the contact radius, which
    /// only a Mindlin tangential stiffness uses (and checks).
    fn check_pair(&self, _pair: &Pair) -> Result<()> {
        Ok(())
    }
    const EXPONENT: f64 = 1.0;
    #[inline(always)]
    fn mean_force(k: f64, a: f64, b: f64) -> f64 {
        k * super::integration::mean_power_1(a, b)
    }
}

/// Linear spring whose constant is set per unit mass, k = m* ω0², from a
/// requested contact time t_c: ω0 = τ(a)/t_c with τ the contact time in
/// units of t0 = sqrt(m*/k) under the law's separation criterion
/// ([`contact_time`]), so every pair, whatever its m*, is in contact for
/// t_c with the calibrated restitution (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactTimeSpring {
    /// ω0² = k/m* [1/s²]
    pub omega2: f64,
}

impl Spring for ContactTimeSpring {
    #[inline(always)]
    fn at(&self, pair: &Pair, x: f64) -> SpringAt {
        let k = self.constant(pair);
        SpringAt {
            overlap: x,
            force: k * x,
            secant_stiffness: k,
            contact_radius: (pair.effective_radius * x).sqrt(),
        }
    }
    #[inline(always)]
    fn constant(&self, pair: &Pair) -> f64 {
        self.omega2 * pair.effective_mass
    }
    #[inline(always)]
    fn force(k: f64, x: f64) -> f64 {
        k * x
    }
    #[inline(always)]
    fn stiffness(k: f64, _x: f64) -> f64 {
        k
    }
    fn elastic_max_overlap(k: f64, m: f64, v: f64) -> f64 {
        v * (m / k).sqrt()
    }
    /// k = m* ω0²: the spring reads m*.
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        pair::require(
            "effective_mass",
            pair.effective_mass,
            "(0, inf), for the spring from the contact time",
        )
    }
    const EXPONENT: f64 = 1.0;
    #[inline(always)]
    fn mean_force(k: f64, a: f64, b: f64) -> f64 {
        k * super::integration::mean_power_1(a, b)
    }
}

/// Contact time τ in units of t0 = sqrt(m*/k) of the linear spring–dashpot
/// with normalised damping `a` under `separation` (module docs): π/sqrt(1 −
/// a²) (overlap, a < 1) or 2 h(a) (force). `None` under the overlap
/// criterion for a ≥ 1, where the contact never ends.
pub fn contact_time(separation: Separation, a: f64) -> Option<f64> {
    match separation {
        Separation::Overlap => (a < 1.0).then(|| PI / ((1.0 - a) * (1.0 + a)).sqrt()),
        Separation::Force => Some(2.0 * h(a)),
    }
}

/// ω0² = (τ(a)/t_c)² of the spring from the contact time `tc` (module
/// docs); errors name `contact_time` or the damping.
pub fn contact_time_omega2(separation: Separation, a: f64, tc: f64) -> Result<f64> {
    let tc = positive("contact_time", tc)?;
    let tau = contact_time(separation, a).ok_or_else(|| Error::OutOfRange {
        parameter: "damping",
        value: a,
        allowed: "[0, 1) with contact_time under the overlap criterion (a >= 1 never ends the contact)".to_string(),
    })?;
    let w = tau / tc;
    let omega2 = w * w;
    if omega2.is_finite() && omega2 > 0.0 {
        Ok(omega2)
    } else {
        Err(Error::NoSolution(format!(
            "contact_time = {}: the spring constant per unit mass (tau/contact_time)^2 = {} is not finite and > 0",
            crate::error::shown(tc),
            crate::error::shown(omega2)
        )))
    }
}

/// The SI law: k from the config (`normal_stiffness`), or per unit mass from
/// `contact_time` ([`ContactTimeSpring`]; the two are exclusive), a dashpot
/// given as a or (with `normal_stiffness`) as q.
pub fn compose(spec: &NormalSpec) -> Result<NormalLaw> {
    let coefficient = match spec.damping {
        NormalDamping::Elastic => None,
        NormalDamping::Normalised(a) => Some(ViscousCoefficient::LinearNormalised(a)),
        NormalDamping::Coefficient(q) => Some(ViscousCoefficient::Physical(non_negative("damping_coefficient", q)?)),
    };
    if spec.value(id::CONTACT_TIME) != 0.0 {
        if spec.value(id::NORMAL_STIFFNESS) != 0.0 {
            return Err(Error::OutOfRange {
                parameter: "normal_stiffness",
                value: spec.value(id::NORMAL_STIFFNESS),
                allowed: "0 (not given) with contact_time, which sets the stiffness".to_string(),
            });
        }
        let a = match coefficient {
            None => 0.0,
            Some(ViscousCoefficient::LinearNormalised(a)) => a,
            Some(_) => {
                return Err(Error::OutOfRange {
                    parameter: "contact_time",
                    value: spec.value(id::CONTACT_TIME),
                    allowed: "0 (not given) with a dashpot coefficient (request a restitution instead)".to_string(),
                })
            }
        };
        let spring = ContactTimeSpring {
            omega2: contact_time_omega2(spec.separation, a, spec.value(id::CONTACT_TIME))?,
        };
        return Ok(match coefficient {
            None => NormalLaw::LinearTimedElastic(spec.compose(spring, NoDamping)),
            Some(coefficient) => NormalLaw::LinearTimedDashpot(spec.compose(spring, ViscousDamping { coefficient })),
        });
    }
    let spring = LinearSpring {
        stiffness: positive("normal_stiffness", spec.value(id::NORMAL_STIFFNESS))?,
    };
    Ok(match coefficient {
        None => NormalLaw::LinearElastic(spec.compose(spring, NoDamping)),
        Some(coefficient) => NormalLaw::LinearDashpot(spec.compose(spring, ViscousDamping { coefficient })),
    })
}

/// a = q/(2 sqrt(m* k)) and t0 = sqrt(m*/k) (paper eq. 2).
pub fn normalise(k: f64, q: f64, m: f64, _v0: f64) -> (f64, f64) {
    (q / (2.0 * (m * k).sqrt()), (m / k).sqrt())
}

/// The normalised form φ = ξ + 2a ξ'.
pub struct Form;

impl NormalisedForm for Form {
    const SMOOTH_AT_TOUCH: bool = true;
    /// Elastic: the leapfrog's O(dt²) (a smooth force).
    const ELASTIC_VERLET_ORDER: f64 = 2.0;
    #[inline]
    fn force(a: f64, xi: f64, v: f64) -> f64 {
        xi.max(0.0) + 2.0 * a * v
    }
    /// Unclamped: the linear force is smooth through ξ = 0.
    #[inline]
    fn force_t(a: f64, xi: f64, v: f64) -> f64 {
        xi + 2.0 * a * v
    }
    #[inline]
    fn dforce_t(a: f64, xi: f64, v: f64) -> f64 {
        v - 2.0 * a * Self::force_t(a, xi, v)
    }
    #[inline]
    fn force_s(a: f64, s: f64, v: f64) -> f64 {
        let s2 = s * s;
        s2 * s2 + 2.0 * a * v
    }
    #[inline]
    fn dforce_s(a: f64, s: f64, v: f64) -> f64 {
        v - 2.0 * a * Self::force_s(a, s, v)
    }
    #[inline]
    fn spring_stiffness(_xi: f64) -> f64 {
        1.0
    }
    #[inline]
    fn energy(xi: f64) -> f64 {
        let x = xi.max(0.0);
        0.5 * x * x
    }
    fn elastic_max_overlap() -> f64 {
        1.0
    }
    fn frozen_coefficients(a: f64, _x: f64) -> (f64, f64) {
        (1.0, 2.0 * a)
    }
    /// a ≥ 1: the region {ξ' ≥ −c ξ}, c = a + sqrt(a² − 1), is invariant (on
    /// its boundary d(ξ' + cξ)/dτ = ξ(2ac − c² − 1) ≥ 0, ξ' < 0 stays
    /// negative since ξ'' = −ξ < 0 at ξ' = 0) and keeps ξ > 0. At a = 1 the
    /// boundary is itself a trajectory (ξ = C e^{−τ}), so the closed region is
    /// invariant.
    fn sticks(a: f64, xi: f64, v: f64) -> bool {
        a >= 1.0 && -v <= (a + (a * a - 1.0).sqrt()) * xi
    }
    fn restitution(separation: Separation, a: f64) -> Option<f64> {
        Some(linear_restitution(separation, a))
    }
    fn damping(separation: Separation, e: f64) -> Option<Result<f64>> {
        Some(linear_damping(separation, e))
    }
}

/// h(a) = arccos(a)/sqrt(1 − a²) (a < 1), arccosh(a)/sqrt(a² − 1) (a > 1).
/// 1 − a and a − 1 are exact near 1, so both branches are accurate to a few
/// ulp; within 1e-6 of a = 1 the series 1 + ε/3 + 2ε²/15 (ε = 1 − a) is used.
/// Above 1e150 the square root is taken factor by factor ((a − 1)(a + 1)
/// would overflow).
fn h(a: f64) -> f64 {
    let eps = 1.0 - a;
    if eps.abs() < 1e-6 {
        1.0 + eps / 3.0 + 2.0 * eps * eps / 15.0
    } else if a < 1.0 {
        a.acos() / (eps * (1.0 + a)).sqrt()
    } else if a < 1e150 {
        a.acosh() / ((a - 1.0) * (a + 1.0)).sqrt()
    } else {
        a.acosh() / ((a - 1.0).sqrt() * (a + 1.0).sqrt())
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
