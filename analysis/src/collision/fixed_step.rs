//! The host scheme of [`super::leapfrog`] as the tools use it: a run refused
//! at run time (it gained energy: [`super::leapfrog`], "Energy") carries a
//! verified accurate dt from [`super::dt_advice::advise_dt`] in its message.
//! The advisor runs the unadvised scheme, so this layer sits above
//! [`super::dt_advice`].

pub use super::leapfrog::*;

use super::dt_advice::{advise_dt, Integrator};
use super::{Collision, Outcome};
use demcontact::error::{Error, Result};

/// Tolerance on |e − e_exact| of the dt advised when a run is refused
/// ([`super::dt_advice::advise_dt`]), and the touch phases it fits with (it
/// verifies with 4× as many, each at 8 end phases).
pub const ADVICE_TOLERANCE: f64 = 1e-2;
const ADVICE_PHASES: usize = 4;

/// The host scheme (module docs of [`super::leapfrog`]) for `c`, through
/// `Law::evaluate` in 3D; a run refused at run time carries a verified
/// accurate dt ([`super::dt_advice::advise_dt`]) in its message.
pub fn solve(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    advised(c, solve_unadvised(c, step))
}

/// [`solve`] with the history of every force evaluation.
pub fn solve_with_history(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    advised(c, solve_unadvised_with_history(c, step))
}

/// Replaces the [`REDUCE_DT`] end of a run-time refusal with the advice.
fn advised(c: &Collision, r: Result<Outcome>) -> Result<Outcome> {
    match r {
        Err(Error::Unstable { dt, limit, reason }) if reason.ends_with(REDUCE_DT) => Err(Error::Unstable {
            dt,
            limit,
            reason: reason.trim_end_matches(REDUCE_DT).to_string() + &advice(c, dt),
        }),
        other => other,
    }
}

/// The advice appended to a run-time refusal: the accurate dt of
/// [`super::dt_advice::advise_dt`] (which never returns a dt whose checked
/// runs are refused) and the contact time in steps of the refused dt.
fn advice(c: &Collision, dt: f64) -> String {
    match advise_dt(c, Integrator::Verlet, ADVICE_TOLERANCE, ADVICE_PHASES) {
        Ok(a) => {
            let tc = a.dt / a.dt_over_contact_time;
            format!(
                "; use dt <= {:e} s: there |e - e_exact| <= {ADVICE_TOLERANCE} at all {} touch x 8 end phases \
                 checked (accuracy::advise_dt); the contact lasts {tc:e} s = {:.3} dt",
                a.dt,
                a.verification_phases,
                tc / dt
            )
        }
        Err(e) => format!("; reduce dt (the dt advisor found none: {e})"),
    }
}
