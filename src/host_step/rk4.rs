//! The RK4 alternative ([`crate::dynamics::rk4`]) for a collision in SI
//! units.

pub use crate::dynamics::rk4::*;

use super::{Collision, Outcome};
use crate::error::{positive, Error, Result};

/// RK4 alternative for collision `c` with time step `dt` \[s\] (module docs).
pub fn solve(c: &Collision, dt: f64) -> Result<Outcome> {
    positive("dt", dt)?;
    let n = c.normalise()?;
    let t0 = n.scales.time;
    match solve_normalised(n.model, n.separation, dt / t0) {
        Ok(mut o) => {
            o.model = c.law.normal_model().name();
            Ok(o.scaled(&n.scales))
        }
        // Quote dt and the limit in seconds.
        Err(Error::Unstable { limit, reason, .. }) => Err(Error::Unstable {
            dt,
            limit: limit * t0,
            reason: reason.replace(" (normalised units: dt/t0)", ""),
        }),
        Err(e) => Err(e),
    }
}
