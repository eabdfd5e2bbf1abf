//! Accuracy of fixed-step collision integration: error in e, contact time
//! and peak force against the time step and against CPU time, observed
//! orders of convergence, and (re-exported from
//! [`crate::collision::dt_advice`], where the errors over touch phases and
//! the timing are) the dt advisor.
//!
//! Everything is computed in normalised units (m* = k = v0 = 1, see
//! [`crate::collision`]): the host's error at a given dt/t0 depends only on
//! the model, the criterion and the dimensionless damping, so one study
//! covers every physical pair; [`advise_dt`] converts back to seconds. Every
//! error is taken over touch phases ([`crate::collision::dt_advice`], "Touch
//! phase") and every point timed as described there ("CPU time").
//!
//! # Theoretical orders of the host scheme (error in e)
//! - Damped (a, b or α > 0): **1**. The dashpot force is taken with the
//!   half-step velocity v_{n−1/2} = v_n − (dt/2) v'_n, an O(dt) error on
//!   every step (local O(dt²), global O(dt)). On top of that, phase-dependent
//!   O(dt) terms from the force jump q v0 at touch (linear, Hertz dashpot,
//!   paper eq. 5) and from the attractive force still acting at δ = 0 under
//!   the overlap criterion (paper eq. 11); the Tsuji force starts as
//!   α δ^{1/4} δ', whose missed impulse over the first partial step is
//!   O(dt^{5/4}), and the force criterion ends at F = 0 (O(dt²)).
//! - Elastic: the leapfrog is symplectic: it conserves a modified energy
//!   H + dt² H₂ + ..., whose corrections involve derivatives of the force
//!   and vanish in free flight, so the exit speed equals the entry speed up
//!   to the errors made where the force is not smooth, at touch and at the
//!   end. Linear spring: F' jumps from 0 to k, **2**. Hertz: F ~ δ^{3/2}
//!   with F' continuous and F'' ~ δ^{−1/2}: **5/2** (the rectangle rule's
//!   error on a t^{3/2} onset over a partial step is O(dt^{5/2})).
//!
//! Contact time (steps × dt): order 1 (quantisation) in every case. Peak
//! force: 1 when damped (trajectory error; the sampled initial jump for a
//! linear dashpot with a > 1/2), 2 when elastic (sampling a smooth maximum).
//!
//! # The RK4 alternative ([`crate::collision::rk4`])
//! Starts at the touch, integrates the non-smooth ends of Hertz/Tsuji in
//! s = ξ^{1/4} (where the right-hand side is polynomial) and locates events
//! by Hermite interpolation: order **4** in e, contact time and peak force for
//! every model and criterion, with no phase dependence. (Without the change
//! of variable RK4 would be limited to 5/2 for Hertz, F ~ t^{3/2} at touch,
//! and 5/4 for Tsuji, F ~ α t^{1/4}.)

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub use crate::collision::dt_advice::{
    advise_dt, dt_grid, expected_order, observed_order, DtAdvice, ErrorPoint, Integrator, Reference,
    TIMING_MAX_REPEATS, TIMING_MIN_REPEATS, TIMING_MIN_TOTAL,
};
use crate::collision::dt_advice::{errors_at, FLOOR};
use crate::collision::{reference, Collision};
use demcontact::error::{positive, Error, Result};
use demcontact::model::{NormalModel, Separation};
use serde::Serialize;

/// Convergence study of one model, criterion, damping and integrator.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Convergence {
    pub model: &'static str,
    pub separation: Separation,
    /// Dimensionless damping (a, b or α).
    pub damping: f64,
    pub integrator: Integrator,
    pub reference: Reference,
    /// Touch phases per dt.
    pub phases: usize,
    pub points: Vec<ErrorPoint>,
    /// Observed orders (least-squares slopes of log error vs log dt). For e:
    /// damped, the phase mean of the signed error (the systematic O(dt) term
    /// of the lagged dashpot velocity dominates it, while the phase-dependent
    /// touch/end terms average out); elastic, the phase mean of |error| (the
    /// leapfrog conserves a modified energy, the leading O(dt²) term is
    /// phase-dependent with zero mean). Contact time and peak force: the
    /// worst-phase error (the contact time's quantisation error oscillates
    /// between 0 and dt with frac(t_c/dt), so its fitted order is noisy).
    pub order_restitution: f64,
    pub order_contact_time: f64,
    pub order_peak_force: f64,
    /// Theoretical order of the error in e (module docs).
    pub expected_order_restitution: f64,
}

/// Convergence study: errors at each normalised dt in `dts` (each below the
/// stability limit), `phases` touch phases per dt (Verlet; RK4 has none).
pub fn convergence(
    model: NormalModel,
    separation: Separation,
    damping: f64,
    integrator: Integrator,
    dts: &[f64],
    phases: usize,
) -> Result<Convergence> {
    if dts.is_empty() {
        return Err(Error::invalid("dts", 0.0, "at least one time step"));
    }
    for &dt in dts {
        positive("dt", dt)?;
    }
    let c = Collision::normalised(model, separation, damping)?;
    let refo = reference::solve(&c)?;
    if !refo.separated {
        return Err(Error::NoSolution(format!(
            "{} with {} separation and damping {damping} sticks (e = 0): no convergence study",
            model.name(),
            separation.name()
        )));
    }
    let r = Reference {
        restitution: refo.restitution,
        contact_time: refo.contact_time,
        peak_force: refo.peak_force,
    };
    let mut points = Vec::with_capacity(dts.len());
    for &dt in dts {
        points.push(errors_at(&c, &r, integrator, dt, phases, true)?);
    }
    let d: Vec<f64> = points.iter().map(|p| p.dt).collect();
    let col = |f: fn(&ErrorPoint) -> f64| points.iter().map(f).collect::<Vec<f64>>();
    Ok(Convergence {
        model: model.name(),
        separation,
        damping,
        integrator,
        reference: r,
        phases: if integrator == Integrator::Rk4 { 1 } else { phases },
        order_restitution: if damping > 0.0 {
            observed_order(&d, &col(|p| p.mean_signed_error_restitution.abs()), FLOOR)
        } else {
            observed_order(&d, &col(|p| p.mean_error_restitution), FLOOR)
        },
        order_contact_time: observed_order(&d, &col(|p| p.error_contact_time), FLOOR),
        order_peak_force: observed_order(&d, &col(|p| p.error_peak_force), FLOOR),
        expected_order_restitution: expected_order(model, damping, integrator),
        points,
    })
}

/// The standard study for the report: every model × criterion × integrator
/// with the damping calibrated for restitution `e` (exactly, per criterion),
/// dt/t0 from 0.1 down by 2^{1/2} over `points` steps, `phases` phases.
pub fn study(e: f64, points: usize, phases: usize) -> Result<Vec<Convergence>> {
    let mut out = Vec::new();
    for &model in NormalModel::ALL {
        for sep in [Separation::Overlap, Separation::Force] {
            let d = demcontact::calibration::calibrate(model, sep, e)?;
            for integ in Integrator::ALL {
                let dts = dt_grid(0.1, 2f64.sqrt(), points);
                out.push(convergence(model, sep, d, integ, &dts, phases)?);
            }
        }
    }
    Ok(out)
}
