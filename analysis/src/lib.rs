//! # demcontact-analysis
//!
//! The analysis of the contact laws of the core ([`demcontact`]): head-on
//! collisions with the reference solver in SI units and the fixed-step scheme
//! DEM hosts use, oblique impacts with rotation ([`collision`]), the error of
//! the host scheme against the time step and the dt advisor ([`accuracy`],
//! [`collision::dt_advice`]), the stiff and extreme cases table
//! ([`stability`]) and loaded contacts on a line ([`scene`]).
//!
//! Hosts load none of this: what a host asks of a law (its force, stable time
//! step, time-step check) is in the core and its C ABI.

// `!(x > 0.0)` is used on purpose: it is true for NaN, which must be refused.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod accuracy;
pub mod collision;
pub mod scene;
pub mod stability;
