//! Two-body head-on collisions: a reference solver accurate to near machine
//! precision ([`reference`](mod@reference)) and the fixed-step scheme DEM hosts use
//! ([`fixed_step`]), both reporting an [`Outcome`]. Oblique impacts of a
//! sphere on a wall with rotation, in the same host scheme: [`oblique`], with
//! Maw, Barber & Fawcett's theory and the no-slip limits in [`mbf`].
//!
//! # Setting
//! Two bodies approach head-on with normal relative speed v0 > 0 (for a
//! sphere–wall contact the pair's m* is the sphere mass). The relative motion
//! obeys m* δ'' = −F_n(δ, δ') while the contact is engaged (δ overlap, δ' its
//! rate, F_n repulsive when positive; docs/physics.md, paper eq. 1). At first touch
//! δ = 0, δ' = v0. The contact ends per the law's separation criterion:
//! overlap (δ returns to 0) or force (F_n returns to 0; Zhang & Whiten 1996).
//! Restitution e = −δ'(end)/v0.
//!
//! # Normalised units
//! Time t0, overlap δ0 = v0 t0, force m* v0/t0, impulse m* v0 (docs/physics.md):
//! - linear: t0 = sqrt(m*/k); ξ'' + 2a ξ' + ξ = 0, a = q/(2 sqrt(m* k)) (paper eq. 2);
//! - hertz: δ0 = (m* v0²/k)^{2/5}, t0 = δ0/v0 (paper eqs. 7–8);
//!   ξ'' + b ξ' + ξ^{3/2} = 0 with b = q t0/m*;
//! - tsuji: same scales; ξ'' + α ξ^{1/4} ξ' + ξ^{3/2} = 0 (paper eq. 9), α in
//!   the m* convention.
//!
//! [`Collision::normalised`] builds the collision with m* = k = v0 = 1 (and
//! R* = 1, E* = 3/4 so that the Hertz k = 4/3 E* sqrt(R*) = 1), in which
//! every reported quantity is already normalised.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod fixed_step;
pub mod mbf;
pub mod oblique;
pub(crate) mod ode;
pub mod reference;
pub mod rk4;

use crate::error::{positive, Error, Result};
use crate::law::{DampingSpec, Law, LawConfig, LawKind, NormalModel, Separation};
use crate::normal::{Damping, Spring};
use crate::pair::Pair;
use serde::Serialize;

pub use reference::hertz_dashpot_restitution;

/// A two-body head-on collision: law, pair and normal approach speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collision {
    pub law: Law,
    pub pair: Pair,
    /// Normal relative approach speed v0 > 0 at first touch \[m/s\].
    pub impact_speed: f64,
}

/// The collision in normalised form: the model's dimensionless damping at
/// this impact speed and the unit scales.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Normalised {
    pub model: Model,
    pub separation: Criterion,
    pub scales: Scales,
}

/// Normal force model in normalised units, with its dimensionless damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "model", rename_all = "lowercase")]
pub enum Model {
    /// φ = ξ + 2a ξ' (paper eq. 2).
    Linear { a: f64 },
    /// φ = ξ^{3/2} + b ξ', b = q t0/m*.
    Hertz { b: f64 },
    /// φ = ξ^{3/2} + α ξ^{1/4} ξ' (paper eq. 9).
    Tsuji { alpha: f64 },
}

impl Model {
    /// The dimensionless damping (a, b or α).
    pub fn damping(&self) -> f64 {
        match *self {
            Model::Linear { a } => a,
            Model::Hertz { b } => b,
            Model::Tsuji { alpha } => alpha,
        }
    }
    /// The [`NormalModel`] this is a normalisation of.
    pub fn normal_model(&self) -> NormalModel {
        match self {
            Model::Linear { .. } => NormalModel::Linear,
            Model::Hertz { .. } => NormalModel::Hertz,
            Model::Tsuji { .. } => NormalModel::Tsuji,
        }
    }
    /// Builds the model from a normal model and its dimensionless damping.
    pub fn new(model: NormalModel, damping: f64) -> Model {
        match model {
            NormalModel::Linear => Model::Linear { a: damping },
            NormalModel::Hertz => Model::Hertz { b: damping },
            NormalModel::Tsuji => Model::Tsuji { alpha: damping },
        }
    }
    /// Normalised force φ(ξ, ξ') for ξ ≥ 0 (negative ξ is clamped to 0).
    #[inline]
    pub fn force(&self, xi: f64, v: f64) -> f64 {
        let x = xi.max(0.0);
        match *self {
            Model::Linear { a } => x + 2.0 * a * v,
            Model::Hertz { b } => x * x.sqrt() + b * v,
            Model::Tsuji { alpha } => x * x.sqrt() + alpha * x.sqrt().sqrt() * v,
        }
    }
    /// Normalised tangent stiffness of the spring dφ_spring/dξ (ω² in units
    /// of 1/t0²): 1 (linear) or 3/2 ξ^{1/2} (Hertz, Tsuji).
    #[inline]
    pub fn spring_stiffness(&self, xi: f64) -> f64 {
        let x = xi.max(0.0);
        match self {
            Model::Linear { .. } => 1.0,
            _ => 1.5 * x.sqrt(),
        }
    }
    /// Normalised elastic energy U(ξ) = ∫0^ξ φ_spring.
    #[inline]
    pub fn energy(&self, xi: f64) -> f64 {
        let x = xi.max(0.0);
        match self {
            Model::Linear { .. } => 0.5 * x * x,
            _ => 0.4 * x * x * x.sqrt(),
        }
    }
    /// Sticking certificate for the overlap criterion, valid on the way out
    /// (ξ > 0, ξ' < 0): true when the state lies in a region the flow never
    /// leaves and in which ξ cannot reach 0 in finite time, so the bodies
    /// stick (e = 0 exactly). Regions (ξ' < 0 stays negative: at ξ' = 0,
    /// ξ'' = −spring < 0):
    /// - linear, a ≥ 1: {ξ' ≥ −c ξ}, c = a + sqrt(a² − 1); on its boundary
    ///   d(ξ' + cξ)/dτ = ξ(2ac − c² − 1) ≥ 0, and ξ' ≥ −cξ keeps ξ > 0.
    /// - tsuji, α² ≥ 5: {ξ' ≥ −c ξ^{5/4}}, c = (α + sqrt(α² − 5))/2.5; on the
    ///   boundary d(ξ' + cξ^{5/4})/dτ = ξ^{3/2}(αc − 1 − 1.25c²) ≥ 0, and
    ///   ∫dξ/ξ^{5/4} diverges at 0.
    /// - hertz, b > 0: {ξ' ≥ −cξ, ξ ≤ ξ1} for some c < b with
    ///   c(b − c) > ξ1^{1/2}: on the line d(ξ' + cξ)/dτ = (b − c)cξ − ξ^{3/2} > 0.
    ///
    /// The degenerate cases a = 1, α² = 5 have a boundary that is itself a
    /// trajectory (ξ = C e^{−τ} for a = 1), so the closed region is invariant.
    pub fn sticks(&self, xi: f64, v: f64) -> bool {
        if !(xi > 0.0 && v < 0.0) {
            return false;
        }
        match *self {
            Model::Linear { a } => a >= 1.0 && -v <= (a + (a * a - 1.0).sqrt()) * xi,
            Model::Tsuji { alpha } => {
                alpha * alpha >= 5.0 && -v <= (alpha + (alpha * alpha - 5.0).sqrt()) / 2.5 * xi * xi.sqrt().sqrt()
            }
            Model::Hertz { b } => {
                let c = (-v / xi).max(0.5 * b);
                b > 0.0 && c < b && c * (b - c) > xi.sqrt()
            }
        }
    }

    /// Largest overlap of the undamped collision, ξ_max = 1 (linear) or
    /// (5/4)^{2/5} (Hertz energy balance ½ = (2/5) ξ^{5/2}).
    pub fn elastic_max_overlap(&self) -> f64 {
        match self {
            Model::Linear { .. } => 1.0,
            _ => 1.25f64.powf(0.4),
        }
    }
}

/// Separation criterion (serialisable mirror of [`Separation`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Criterion {
    Overlap,
    Force,
}

impl From<Separation> for Criterion {
    fn from(s: Separation) -> Self {
        match s {
            Separation::Overlap => Criterion::Overlap,
            Separation::Force => Criterion::Force,
        }
    }
}

impl From<Criterion> for Separation {
    fn from(c: Criterion) -> Self {
        match c {
            Criterion::Overlap => Separation::Overlap,
            Criterion::Force => Separation::Force,
        }
    }
}

/// Unit scales of a collision (SI).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Scales {
    /// Time t0 \[s\].
    pub time: f64,
    /// Overlap δ0 = v0 t0 \[m\].
    pub overlap: f64,
    /// Force m* v0/t0 \[N\].
    pub force: f64,
    /// Impulse m* v0 \[N s\].
    pub impulse: f64,
    /// Speed v0 \[m/s\].
    pub speed: f64,
}

/// One point of a collision history (SI; t from first touch).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time since first touch \[s\].
    pub t: f64,
    /// δ \[m\].
    pub overlap: f64,
    /// δ' \[m/s\] (> 0 approaching).
    pub overlap_rate: f64,
    /// F_n \[N\] (> 0 repulsive).
    pub normal_force: f64,
}

/// Result of a collision (SI units; times measured from first touch).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Outcome {
    /// Which solver: "reference", "verlet" or "rk4".
    pub integrator: &'static str,
    /// "linear", "hertz" or "tsuji".
    pub model: &'static str,
    pub separation: Criterion,
    /// Dimensionless damping at this impact speed (a, b or α; see [`Model`]).
    pub damping: f64,
    /// e = −δ'(end)/v0; 0 when the bodies stick.
    pub restitution: f64,
    /// false when the bodies stick (overlap criterion with overdamping): then
    /// `restitution` = 0, `contact_time` = `attractive_duration` = ∞ (serialised
    /// as null), `final_overlap` = 0 (the limit: the overlap creeps to 0) and
    /// `attractive_impulse` = m* |δ'| at the force zero (see `attractive_impulse`).
    pub separated: bool,
    /// Duration of the contact \[s\]. Fixed-step: number of steps with an
    /// engaged contact times dt (what a host counts). ∞ (null) when stuck.
    #[serde(serialize_with = "finite_or_null")]
    pub contact_time: f64,
    /// Largest repulsive normal force \[N\] (the initial force 2a for a linear
    /// dashpot with a > 1/2, paper eq. 5).
    pub peak_force: f64,
    /// Time of the peak force \[s\].
    pub peak_force_time: f64,
    /// Impulse of the attractive normal force ∫ max(−F_n, 0) dt \[N s\]
    /// (nonzero only under the overlap criterion with damping). When the
    /// bodies stick it is the whole rebound momentum left at the force zero,
    /// m* |δ'(t_f)| = m* v0 e_force (e_force: the force-criterion restitution
    /// at the same damping), removed over an infinite time
    /// ([`reference`](mod@reference), "Sticking").
    pub attractive_impulse: f64,
    /// Total time during which F_n < 0 \[s\]; ∞ (null) when the bodies stick.
    #[serde(serialize_with = "finite_or_null")]
    pub attractive_duration: f64,
    /// Largest overlap \[m\].
    pub max_overlap: f64,
    /// Overlap left when the contact ends \[m\] (> 0 under the force
    /// criterion; 0, the limit, when the bodies stick).
    pub final_overlap: f64,
    /// Steps: accepted adaptive steps (reference) or force evaluations (fixed step).
    pub steps: u64,
    /// Force/overlap/rate history, if requested.
    pub history: Option<Vec<Sample>>,
}

/// Serialises a duration that may be infinite (a sticking contact) as null,
/// whatever the serialiser does with non-finite floats.
fn finite_or_null<S: serde::Serializer>(x: &f64, s: S) -> std::result::Result<S::Ok, S::Error> {
    if x.is_finite() {
        s.serialize_f64(*x)
    } else {
        s.serialize_none()
    }
}

/// What a continuous (normalised) solver tallies over a collision, shared by
/// the reference and RK4 solvers and turned into an [`Outcome`] by
/// [`Outcome::of_run`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tally {
    pub peak: f64,
    pub peak_t: f64,
    pub max_x: f64,
    /// (time, overlap rate) at the start of the attraction under way.
    pub attraction: Option<(f64, f64)>,
    pub attr_impulse: f64,
    pub attr_duration: f64,
    pub steps: u64,
}

impl Tally {
    /// Nothing seen yet; `peak` is the force to beat.
    pub fn new(peak: f64) -> Tally {
        Tally {
            peak,
            peak_t: 0.0,
            max_x: 0.0,
            attraction: None,
            attr_impulse: 0.0,
            attr_duration: 0.0,
            steps: 0,
        }
    }
    pub fn attraction_starts(&mut self, t: f64, v: f64) {
        if self.attraction.is_none() {
            self.attraction = Some((t, v));
        }
    }
    pub fn attraction_ends(&mut self, t: f64, v: f64) {
        if let Some((t0, v0)) = self.attraction.take() {
            // v' = −φ, so the attractive impulse is the rise of ξ'.
            self.attr_impulse += v - v0;
            self.attr_duration += t - t0;
        }
    }
}

impl Outcome {
    /// The normalised outcome of a continuous solver's run that ended at time
    /// `t` with overlap `xi` and rate `v`: e = −v. Bodies that stick
    /// (`separated` false) get e = 0, an infinite contact time and the limit
    /// overlap 0; the force stays attractive from its zero on and removes all
    /// the momentum left there, over an infinite time (reference solver,
    /// "Sticking"; without an attraction start the rest is below 1.5e-15).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn of_run(
        integrator: &'static str,
        model: Model,
        separation: Criterion,
        mut tally: Tally,
        t: f64,
        xi: f64,
        v: f64,
        separated: bool,
    ) -> Outcome {
        if separated {
            tally.attraction_ends(t, v);
        } else {
            tally.attr_impulse += -tally.attraction.take().map_or(v, |(_, v0)| v0);
            tally.attr_duration = f64::INFINITY;
        }
        Outcome {
            integrator,
            model: model_name(model.normal_model()),
            separation,
            damping: model.damping(),
            restitution: if separated { -v } else { 0.0 },
            separated,
            contact_time: if separated { t } else { f64::INFINITY },
            peak_force: tally.peak,
            peak_force_time: tally.peak_t,
            attractive_impulse: tally.attr_impulse,
            attractive_duration: tally.attr_duration,
            max_overlap: tally.max_x,
            final_overlap: if separated { xi.max(0.0) } else { 0.0 },
            steps: tally.steps,
            history: None,
        }
    }

    /// Converts a normalised outcome into SI with the given scales.
    pub(crate) fn scaled(mut self, s: &Scales) -> Outcome {
        self.contact_time *= s.time;
        self.peak_force *= s.force;
        self.peak_force_time *= s.time;
        self.attractive_impulse *= s.impulse;
        self.attractive_duration *= s.time;
        self.max_overlap *= s.overlap;
        self.final_overlap *= s.overlap;
        if let Some(h) = self.history.as_mut() {
            for p in h.iter_mut() {
                p.t *= s.time;
                p.overlap *= s.overlap;
                p.overlap_rate *= s.speed;
                p.normal_force *= s.force;
            }
        }
        self
    }
}

/// Name of a normal model as used in the CLI and JSON.
pub fn model_name(m: NormalModel) -> &'static str {
    match m {
        NormalModel::Linear => "linear",
        NormalModel::Hertz => "hertz",
        NormalModel::Tsuji => "tsuji",
    }
}

impl Collision {
    /// A collision of `law` and `pair` at normal approach speed `impact_speed`.
    pub fn new(law: Law, pair: Pair, impact_speed: f64) -> Result<Collision> {
        pair.check()?;
        positive("impact_speed", impact_speed)?;
        let c = Collision {
            law,
            pair,
            impact_speed,
        };
        let n = c.normalise()?;
        if !n.scales.time.is_finite() || !(n.scales.time > 0.0) || !n.scales.force.is_finite() {
            return Err(Error::NoSolution(format!(
                "the collision scales are not finite (t0 = {:e} s, force scale = {:e} N)",
                n.scales.time, n.scales.force
            )));
        }
        Ok(c)
    }

    /// The collision in normalised units: m* = v0 = 1, k = 1 (linear) or
    /// R* = 1, E* = 3/4 (Hertz/Tsuji, k = 1), with dimensionless damping
    /// `damping` (a, b or α) and the given separation criterion.
    pub fn normalised(model: NormalModel, separation: Separation, damping: f64) -> Result<Collision> {
        let spec = if damping == 0.0 {
            DampingSpec::None
        } else {
            DampingSpec::Normalised(damping)
        };
        let mut config = LawConfig::new(model, separation, spec);
        if model == NormalModel::Linear {
            config = config.with_stiffness(1.0);
        }
        if model == NormalModel::Hertz {
            config = config.with_reference_speed(1.0);
        }
        let law = Law::new(&config)?;
        let pair = Pair {
            effective_mass: 1.0,
            effective_radius: 1.0,
            effective_young: 0.75,
            effective_shear: 0.3,
            friction: 0.0,
        };
        Collision::new(law, pair, 1.0)
    }

    /// Spring constant k and dashpot coefficient of the law for this pair
    /// (q for linear/Hertz, α sqrt(m* k) for Tsuji).
    pub fn spring_and_dashpot(&self) -> (f64, f64) {
        macro_rules! kc {
            ($l:expr) => {{
                let k = $l.spring.constant(&self.pair);
                (k, $l.damping.coefficient(&self.pair, k))
            }};
        }
        match self.law.kind() {
            LawKind::Linear(l) => kc!(l),
            LawKind::LinearFriction(l) => kc!(l),
            LawKind::LinearElastic(l) => kc!(l),
            LawKind::LinearElasticFriction(l) => kc!(l),
            LawKind::Hertz(l) => kc!(l),
            LawKind::HertzFriction(l) => kc!(l),
            LawKind::HertzElastic(l) => kc!(l),
            LawKind::HertzElasticFriction(l) => kc!(l),
            LawKind::Tsuji(l) => kc!(l),
            LawKind::TsujiFriction(l) => kc!(l),
        }
    }

    /// Normalised model and scales (module docs).
    pub fn normalise(&self) -> Result<Normalised> {
        let m = self.pair.effective_mass;
        let v0 = self.impact_speed;
        let (k, c) = self.spring_and_dashpot();
        let (model, t0) = match self.law.normal_model() {
            NormalModel::Linear => {
                let t0 = (m / k).sqrt();
                (
                    Model::Linear {
                        a: c / (2.0 * (m * k).sqrt()),
                    },
                    t0,
                )
            }
            NormalModel::Hertz | NormalModel::Tsuji => {
                let delta0 = (m * v0 * v0 / k).powf(0.4);
                let t0 = delta0 / v0;
                if self.law.normal_model() == NormalModel::Hertz {
                    (Model::Hertz { b: c * t0 / m }, t0)
                } else {
                    (
                        Model::Tsuji {
                            alpha: c / (m * k).sqrt(),
                        },
                        t0,
                    )
                }
            }
        };
        let d = model.damping();
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::invalid("damping", d, "[0, inf) after normalisation"));
        }
        Ok(Normalised {
            model,
            separation: self.law.separation().into(),
            scales: Scales {
                time: t0,
                overlap: v0 * t0,
                force: m * v0 / t0,
                impulse: m * v0,
                speed: v0,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalised_collision_has_unit_scales() {
        for model in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
            let c = Collision::normalised(model, Separation::Force, 0.3).unwrap();
            let n = c.normalise().unwrap();
            assert!((n.model.damping() - 0.3).abs() < 1e-15, "{model:?}: {:?}", n.model);
            for s in [n.scales.time, n.scales.overlap, n.scales.force, n.scales.impulse] {
                assert!((s - 1.0).abs() < 1e-15, "{model:?}: {:?}", n.scales);
            }
            // The law's force equals the normalised model's force.
            let (x, v) = (0.37, -0.21);
            let f = c.law.normal_force(&c.pair, x, v);
            assert!((f - n.model.force(x, v)).abs() < 1e-15, "{model:?}");
        }
    }

    #[test]
    fn hertz_damping_scales_with_speed() {
        // b = q t0/m* with t0 ∝ v0^{-1/5}: b(v0) = b_ref (v0/v_ref)^{-1/5}.
        let c = Collision::normalised(NormalModel::Hertz, Separation::Overlap, 0.4).unwrap();
        let c2 = Collision::new(c.law, c.pair, 32.0).unwrap();
        let b = c2.normalise().unwrap().model.damping();
        assert!((b - 0.4 * 32f64.powf(-0.2)).abs() < 1e-15);
    }
}
