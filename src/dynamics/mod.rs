//! The normalised dynamics of a head-on collision, independent of the SI
//! law: m* δ'' = −F_n in the units of [`crate::model`] (ξ'' = −φ(ξ, ξ'),
//! ξ(0) = 0, ξ'(0) = 1), solved near machine precision ([`reference`](mod@reference))
//! or by fixed-step RK4 ([`rk4`]), with the result of a run ([`Outcome`]);
//! `phase.rs` holds what both solvers share about one phase (variable,
//! named events, the force events' effect).
//! The analysis package (`demcontact_analysis::collision`) puts the SI law,
//! pair and impact speed on top.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub(crate) mod ode;
pub(crate) mod phase;
pub mod reference;
pub mod rk4;

use crate::model::{Model, Separation};
use serde::Serialize;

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
    /// The model's name ([`NormalModel::name`]).
    pub model: &'static str,
    pub separation: Separation,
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
        separation: Separation,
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
            model: model.normal_model().name(),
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
    pub fn scaled(mut self, s: &Scales) -> Outcome {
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
