//! Two-body head-on collisions: a reference solver accurate to near machine
//! precision ([`reference`](mod@reference)) and the fixed-step scheme DEM hosts use
//! ([`fixed_step`]), both reporting an [`Outcome`]. Oblique impacts of a
//! sphere on a wall with rotation, in the same host scheme: [`oblique`], with
//! Maw, Barber & Fawcett's theory and the no-slip limits in [`mbf`], and the
//! continuous oblique impact without the host scheme in [`oblique_reference`];
//! Chung & Ooi's benchmark Tests 1–8 on them in [`oblique_chung_ooi`].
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
pub mod fixed_step;
pub mod leapfrog;
pub mod mbf;
pub mod oblique;
pub mod oblique_chung_ooi;
pub mod oblique_reference;
pub mod reference;
pub mod rk4;

/// The collision, its normalised form and what the solvers report are the
/// core's (`demcontact::host_step`), where the hosts' time-step report
/// (`dc_law_step_report`) runs them.
pub use demcontact::host_step::{hertz_dashpot_restitution, Collision, Model, Normalised, Outcome, Sample, Scales};
