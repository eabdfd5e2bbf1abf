//! Viscoelastic Hertz (Kuwabara & Kono 1987; Brilliantov, Spahn, Hertzsch &
//! Pöschel 1996, Phys. Rev. E 53:5382), F = k δ^{3/2} + (3/2) A k δ^{1/2} δ',
//! k = 4/3 E* sqrt(R*), with the dissipative constant A [s] of the material
//! (docs/physics.md, "Viscoelastic Hertz"), and everything about it.
//!
//! Normalised (Hertz scales δ0 = (m* v0²/k)^{2/5}, t0 = δ0/v0):
//! ξ'' + d ξ^{1/2} ξ' + ξ^{3/2} = 0 with d = (3/2) A/t0 = (3/2) A (k/m*)^{2/5} v0^{1/5}:
//! the damping grows with the impact speed, so e falls with v0 (e → 1 as
//! v0 → 0). A requested e is met at the config's `reference_speed`; the
//! law then follows e(v) of the material.
//!
//! To first order in d both criteria lose the energy d ∫ ξ^{1/2} ξ'² dτ of
//! the elastic collision, so e = 1 − C1 d + O(d²) with
//! C1 = 2 ∫0^{ξ_max} ξ^{1/2} (1 − 0.8 ξ^{5/2})^{1/2} dξ = (4/5) 1.25^{3/5} B(3/5, 3/2)
//! = 1.15344 (Schwager & Pöschel's expansion in (3/2) A ρ^{2/5} v^{1/5},
//! ρ = k/m*; tests). The criteria share the d² term and differ from order
//! d^{5/2} on (the force criterion ends the contact before ξ = 0: Schwager &
//! Pöschel 2008, "delayed recovery"; e_force − e_overlap = (4/15) d^{5/2} to
//! leading order). No closed form for e(d): calibrated numerically
//! (`crate::calibration`).
//!
//! Published forms ([`PUBLISHED`], docs/physics.md, "Viscoelastic Hertz
//! against the published e(v)"), in v* = √d (Müller & Pöschel's
//! v* = β^{1/2} v^{1/10}, β = (3/2) A ρ^{2/5}, is exactly √d here):
//! - overlap criterion: Ramírez, Pöschel, Brilliantov & Schwager 1999, Phys.
//!   Rev. E 60:4465, eq. 6: e = 1 − C1 d + C2 d², C1 = 1.15344, C2 = 0.79826;
//! - force criterion: Müller & Pöschel 2011, Phys. Rev. E 84:021302, the
//!   Padé approximants [1/4] and [3/6] in v* of Schwager & Pöschel 2008's
//!   series.
//!
//! Near ξ = 0 the damper d ξ^{1/2} ξ' is weaker than the spring's pull-back
//! on the phase plane (du/dξ = d ξ^{1/2} − ξ^{3/2}/u for u = −ξ' > 0 admits no
//! invariant region u ≤ c ξ^p with p ≥ 1), so the solver has no sticking
//! certificate for this law: under the overlap criterion a contact that does
//! not separate is caught only by the energy fallback of the reference
//! solver.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::hertz::{self, HertzSpring};
use super::hertz_power_form::hertz_power_damper_form;
use super::parts::{Damping, SpringAt};
use super::{ModelInfo, NormalDamping, NormalLaw, NormalSpec, NormalisedForm, PublishedRestitution, Separation};
use crate::error::{non_negative, positive, Result};
use crate::pair::{self, Pair};
use crate::parameter::table::{id, Read};

pub const INFO: ModelInfo = ModelInfo {
    name: "viscoelastic",
    formula: "F = k d^1.5 + 1.5 A k d^0.5 d' (Kuwabara & Kono 1987; Brilliantov et al. 1996)",
    damping_symbol: "d",
    damping_letter: "d",
    damping_meaning:
        "d = 1.5 A / t0 at the impact speed v0 (A [s] the dissipative constant, t0 from Zhang & Whiten eqs. 7-8)",
    stress_strain_exponent: 1.5,
    damping_label: "d = 1.5 A/t0",
    material_spring: true,
    accepts_coefficient: true,
    damping_speed_exponent: 0.2,
    // (4/5) 1.25^{3/5} B(3/5, 3/2) (module docs; Schwager & Pöschel's first
    // expansion constant, 1.15344); tests/viscoelastic.rs recomputes it from
    // the elastic trajectory.
    first_order_restitution: Some(1.153_448_858_095_288),
    published_restitution: PUBLISHED,
    reads: &[
        // E* of the Hertz spring: the pair's own, or mixed from the bodies'
        // E and ν (docs/physics.md, "Convention")
        Read::optional(id::EFFECTIVE_MODULUS),
        Read::always(id::YOUNG).unless(id::EFFECTIVE_MODULUS),
        Read::always(id::POISSON).unless(id::EFFECTIVE_MODULUS),
        // the normalised damping d refers to an impact speed
        Read::damped(id::REFERENCE_SPEED),
        Read::one_of(id::DAMPING_COEFFICIENT, &[id::RESTITUTION, id::NORMALISED_DAMPING]),
    ],
    // [overlap, force]: force e0 = (3/2)^{2/3} d^{-5/3} = 6.1e-14 at d = 1e8;
    // overlap: the creep's cost grows like d^{5/3}, e(100) = 5.2e-10
    // (docs/physics.md, "The overdamped limit").
    max_damping: [100.0, 1e8],
};

/// The published forms of e(d) (module docs), as printed.
pub const PUBLISHED: &[PublishedRestitution] = &[
    PublishedRestitution {
        source: "Ramírez, Pöschel, Brilliantov & Schwager 1999, Phys. Rev. E 60:4465, eq. 6",
        form: "1 − C1 d + C2 d², C1 = 1.15344, C2 = 0.79826",
        separation: Separation::Overlap,
        restitution: ramirez_series,
        rounding: ramirez_rounding,
    },
    PublishedRestitution {
        source: "Müller & Pöschel 2011, Phys. Rev. E 84:021302",
        form: "Padé [1/4] in v* = √d",
        separation: Separation::Force,
        restitution: muller_poschel_pade_1_4,
        rounding: muller_poschel_rounding_1_4,
    },
    PublishedRestitution {
        source: "Müller & Pöschel 2011, Phys. Rev. E 84:021302",
        form: "Padé [3/6] in v* = √d",
        separation: Separation::Force,
        restitution: muller_poschel_pade_3_6,
        rounding: muller_poschel_rounding_3_6,
    },
];

/// Ramírez et al.'s C1, C2 as printed (five decimals, truncated: C1 is
/// 1.1534489, `INFO.first_order_restitution`).
const RAMIREZ: [f64; 2] = [1.15344, 0.79826];

fn ramirez_series(d: f64) -> f64 {
    1.0 - RAMIREZ[0] * d + RAMIREZ[1] * d * d
}

fn ramirez_rounding(d: f64) -> f64 {
    1e-5 * (d + d * d)
}

/// Numerator and denominator coefficients (ascending powers of v*) of
/// Müller & Pöschel's approximants, as printed, and a unit of each one's
/// last printed digit.
pub const PADE_1_4: ([f64; 2], [f64; 5]) = ([1.0, 0.501086], [1.0, 0.501086, 1.15345, 0.577977, 0.532178]);
pub const PADE_1_4_ROUNDING: ([f64; 2], [f64; 5]) = ([0.0, 1e-6], [0.0, 1e-6, 1e-5, 1e-6, 1e-6]);
pub const PADE_3_6: ([f64; 4], [f64; 7]) = (
    [1.0, 1.07232, 0.574198, 0.141552],
    [1.0, 1.07232, 1.72765, 1.37842, 1.19449, 0.467273, 0.235585],
);
pub const PADE_3_6_ROUNDING: ([f64; 4], [f64; 7]) =
    ([0.0, 1e-5, 1e-6, 1e-6], [0.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-6, 1e-6]);

/// Σ c_k x^k (Horner).
fn polynomial(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |s, &ck| s * x + ck)
}

/// P(v*)/Q(v*) at v* = √d, and the bound (Σ|δp_k| v*^k + e Σ|δq_k| v*^k)/Q
/// that the coefficients' rounding δ puts on it (first order in δ).
fn pade(p: &[f64], q: &[f64], dp: &[f64], dq: &[f64], d: f64) -> (f64, f64) {
    let x = d.max(0.0).sqrt();
    let (num, den) = (polynomial(p, x), polynomial(q, x));
    let e = num / den;
    (e, (polynomial(dp, x) + e.abs() * polynomial(dq, x)) / den)
}

fn muller_poschel_pade_1_4(d: f64) -> f64 {
    pade(&PADE_1_4.0, &PADE_1_4.1, &PADE_1_4_ROUNDING.0, &PADE_1_4_ROUNDING.1, d).0
}

fn muller_poschel_rounding_1_4(d: f64) -> f64 {
    pade(&PADE_1_4.0, &PADE_1_4.1, &PADE_1_4_ROUNDING.0, &PADE_1_4_ROUNDING.1, d).1
}

fn muller_poschel_pade_3_6(d: f64) -> f64 {
    pade(&PADE_3_6.0, &PADE_3_6.1, &PADE_3_6_ROUNDING.0, &PADE_3_6_ROUNDING.1, d).0
}

fn muller_poschel_rounding_3_6(d: f64) -> f64 {
    pade(&PADE_3_6.0, &PADE_3_6.1, &PADE_3_6_ROUNDING.0, &PADE_3_6_ROUNDING.1, d).1
}

/// How the dissipative constant A is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum DissipativeConstant {
    /// A [s] given directly (a material property).
    Physical(f64),
    /// d = (3/2) A/t0 at the reference impact speed: A depends on the pair's
    /// k and m* through t0.
    Normalised { d: f64, reference_speed: f64 },
}

/// The viscoelastic damper F_d = (3/2) A k δ^{1/2} δ'.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViscoelasticDamping {
    pub constant: DissipativeConstant,
}

impl Damping for ViscoelasticDamping {
    /// c = (3/2) A k, with A = (2/3) d t0(v_ref) for a normalised d, i.e.
    /// c = d k t0 = d (k³ m*² / v_ref)^{1/5}.
    #[inline(always)]
    fn coefficient(&self, pair: &Pair, k: f64) -> f64 {
        match self.constant {
            DissipativeConstant::Physical(a) => 1.5 * a * k,
            DissipativeConstant::Normalised { d, reference_speed } => {
                let m = pair.effective_mass;
                d * (k.powi(3) * m * m / reference_speed).powf(0.2)
            }
        }
    }
    #[inline(always)]
    fn force(c: f64, x: f64, xdot: f64) -> f64 {
        c * x.sqrt() * xdot
    }
    #[inline(always)]
    fn viscosity(c: f64, x: f64) -> f64 {
        c * x.sqrt()
    }
    const EXPONENT: f64 = 0.5;
    #[inline(always)]
    fn mean_force(c: f64, a: f64, b: f64, xdot: f64) -> f64 {
        c * super::integration::mean_power_1_2_roots(a.sqrt(), b.sqrt()) * xdot
    }
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        match self.constant {
            DissipativeConstant::Physical(_) => Ok(()),
            DissipativeConstant::Normalised { .. } => pair::require(
                "effective_mass",
                pair.effective_mass,
                "(0, inf), for the normalised viscoelastic damping",
            ),
        }
    }
    /// c δ^{1/2} = c κ/k with the spring's secant stiffness κ = k δ^{1/2}.
    #[inline(always)]
    fn force_at(&self, pair: &Pair, k: f64, spring: &SpringAt, xdot: f64) -> f64 {
        match self.constant {
            DissipativeConstant::Physical(a) => 1.5 * a * spring.secant_stiffness * xdot,
            DissipativeConstant::Normalised { .. } => self.coefficient(pair, k) * spring.overlap.sqrt() * xdot,
        }
    }
}

/// The SI law: A given as d at `reference_speed`, or directly [s].
pub fn compose(spec: &NormalSpec) -> Result<NormalLaw> {
    let constant = match spec.damping {
        NormalDamping::Elastic => DissipativeConstant::Physical(0.0),
        NormalDamping::Normalised(d) => DissipativeConstant::Normalised {
            d,
            reference_speed: positive("reference_speed", spec.value(id::REFERENCE_SPEED))?,
        },
        NormalDamping::Coefficient(a) => DissipativeConstant::Physical(non_negative("damping_coefficient", a)?),
    };
    Ok(NormalLaw::ViscoelasticDamped(
        spec.compose(HertzSpring, ViscoelasticDamping { constant }),
    ))
}

/// d = c/(k t0) = (3/2) A/t0, Hertz t0.
pub fn normalise(k: f64, c: f64, m: f64, v0: f64) -> (f64, f64) {
    let t0 = hertz::time_scale(k, m, v0);
    (c / (k * t0), t0)
}

/// The normalised form φ = ξ^{3/2} + d ξ^{1/2} ξ'.
pub struct Form;

impl NormalisedForm for Form {
    hertz_power_damper_form!(2);
    /// No certificate (module docs).
    fn sticks(_d: f64, _xi: f64, _v: f64) -> bool {
        false
    }
    /// Only the elastic case has a closed form (e = 1).
    fn restitution(_separation: Separation, d: f64) -> Option<f64> {
        (d == 0.0).then_some(1.0)
    }
}
