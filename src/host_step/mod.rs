//! Two-body head-on collisions in SI units, the pair of what a host step
//! predicts and what the exact contact does: the reference solver accurate
//! to near machine precision ([`reference`](mod@reference)) and the
//! fixed-step scheme DEM hosts use ([`leapfrog`]), both reporting an
//! [`Outcome`]; the error of the host scheme over touch phases at one time
//! step and the dt advisor built on it ([`dt_advice`]); and what a host
//! prints about its time step at the start of a run ([`step_report`]). The
//! hosts reach the last through the C ABI (`dc_law_step_report`); the
//! analysis package builds its studies on the rest.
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

pub mod dt_advice;
pub mod leapfrog;
pub mod reference;
pub mod rk4;
pub mod step_report;

pub use crate::dynamics::{Outcome, Sample, Scales};
use crate::error::{positive, Error, Result};
use crate::law::{DampingSpec, Law, LawConfig};
pub use crate::model::Model;
use crate::model::{NormalModel, Separation};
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
    pub separation: Separation,
    pub scales: Scales,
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
        // k = 1 for the linear spring; the reference speed v0 = 1 for the
        // models whose normalised damping refers to one. Parameters a model
        // does not read are ignored.
        let config = LawConfig::new(model, separation, spec)
            .with_stiffness(1.0)
            .with_reference_speed(1.0);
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
        crate::model::spring_and_dashpot(self.law.normal(), &self.pair)
    }

    /// Normalised model and scales (module docs).
    pub fn normalise(&self) -> Result<Normalised> {
        let m = self.pair.effective_mass;
        let v0 = self.impact_speed;
        let (k, c) = self.spring_and_dashpot();
        let (model, t0) = self.law.normal_model().normalise(k, c, m, v0);
        let d = model.damping();
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::invalid("damping", d, "[0, inf) after normalisation"));
        }
        Ok(Normalised {
            model,
            separation: self.law.separation(),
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
