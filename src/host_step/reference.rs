//! The reference solver ([`crate::dynamics::reference`]) for a collision in
//! SI units: normalise, solve, scale back.

pub use crate::dynamics::reference::*;

use super::{Collision, Outcome};
use crate::error::Result;

/// Reference solution of a collision (SI).
pub fn solve(c: &Collision) -> Result<Outcome> {
    let n = c.normalise()?;
    Ok(solve_normalised(n.model, n.separation, 0)?.scaled(&n.scales))
}

/// Reference solution with a history of at least `samples` points (SI).
pub fn solve_with_history(c: &Collision, samples: usize) -> Result<Outcome> {
    let n = c.normalise()?;
    Ok(solve_normalised(n.model, n.separation, samples.max(2))?.scaled(&n.scales))
}
