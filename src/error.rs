//! Errors of the core. Every error names the parameter and the allowed range,
//! so hosts can pass the message on to the user unchanged.

use crate::parameter::table::{RuleError, Shown};
use std::fmt;

/// Result alias of the core.
pub type Result<T> = std::result::Result<T, Error>;

/// An error of the core. The variants used on the per-contact path carry only
/// `&'static str` and numbers, so raising them never allocates.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A real parameter is NaN, infinite where it must be finite, or out of range.
    InvalidParameter {
        parameter: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// A real parameter outside a range that depends on other parameters
    /// (e.g. the verified damping range of a model and criterion).
    OutOfRange {
        parameter: &'static str,
        value: f64,
        allowed: String,
    },
    /// An enumerated parameter (model, criterion, ...) has an unknown value.
    InvalidChoice {
        parameter: &'static str,
        value: i64,
        allowed: &'static str,
    },
    /// A name (of a model, criterion, ...) that is not one of the allowed names.
    UnknownName {
        parameter: String,
        value: String,
        allowed: String,
    },
    /// A required pointer was NULL (C ABI only).
    NullPointer { parameter: &'static str },
    /// The request is valid but cannot be met (e.g. no damping gives the
    /// requested restitution).
    NoSolution(String),
    /// The time step does not give a usable run of the explicit integrator:
    /// either dt ≥ `limit`, its stability limit (allowed range (0, limit)),
    /// or dt < `limit` and the run itself failed (it gained energy, or
    /// reached a locally unstable state; `reason` has the measured numbers
    /// and the advice). The message says which, so it never tells a dt below
    /// the limit that it "must be below" it.
    Unstable { dt: f64, limit: f64, reason: String },
    /// An error of one contact of a batch.
    AtContact { index: usize, error: Box<Error> },
    /// An error of one body's values (0: body i, 1: body j).
    AtBody { body: usize, error: Box<Error> },
    /// A parameter rule broken (a value out of its range, a parameter
    /// missing, not read by the law, or given with its alternative), as data
    /// (`crate::parameter`), with its message in the core's words.
    Rule { error: RuleError, message: String },
    /// No stable time step exists for a contact: the law's limit for the
    /// pair's R* and m* hit at `max_impact_speed` is `limit`, not finite and
    /// > 0 (a speed or pair constants out of the range the law resolves).
    NoStableStep {
        limit: f64,
        effective_radius: f64,
        effective_mass: f64,
        max_impact_speed: f64,
    },
    /// A host's time step `dt` that is not finite and > 0, whatever the
    /// law ([`time_step`]).
    InvalidTimeStep { dt: f64 },
    /// A host's time step above the stable step of a contact: `dt` against
    /// `limit` for the pair's R* and m* hit at up to `max_impact_speed`.
    TimeStep {
        dt: f64,
        limit: f64,
        effective_radius: f64,
        effective_mass: f64,
        max_impact_speed: f64,
    },
}

impl Error {
    /// [`Error::InvalidParameter`]: `parameter` = `value` is outside `allowed`.
    pub fn invalid(parameter: &'static str, value: f64, allowed: &'static str) -> Error {
        Error::InvalidParameter {
            parameter,
            value,
            allowed,
        }
    }
}

/// `x` as the messages write it ([`Shown`]: short for tiny and huge values).
pub(crate) fn shown(x: f64) -> impl fmt::Display {
    Shown(x)
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = {} is invalid: allowed range {allowed}", Shown(*value)),
            Error::OutOfRange {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = {} is invalid: allowed range {allowed}", Shown(*value)),
            Error::InvalidChoice {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = {value} is invalid: allowed values {allowed}"),
            Error::UnknownName {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = \"{value}\" is invalid: allowed names {allowed}"),
            Error::NullPointer { parameter } => write!(f, "{parameter} is a NULL pointer"),
            Error::NoSolution(msg) => write!(f, "no solution: {msg}"),
            Error::AtContact { index, error } => write!(f, "contact {index}: {error}"),
            Error::AtBody { body, error } => write!(f, "body {}: {error}", if *body == 0 { "i" } else { "j" }),
            Error::Rule { message, .. } => f.write_str(message),
            Error::NoStableStep {
                limit,
                effective_radius,
                effective_mass,
                max_impact_speed,
            } => write!(
                f,
                "no solution: max_impact_speed = {} m/s, effective_radius = {} m, effective_mass = {} kg: the stable \
                 time step is {limit:e} s, not finite and > 0 (a speed or pair constants out of the range the law \
                 resolves)",
                Shown(*max_impact_speed),
                Shown(*effective_radius),
                Shown(*effective_mass)
            ),
            Error::InvalidTimeStep { dt } => {
                write!(f, "dt = {}: the time step must be finite and > 0", Shown(*dt))
            }
            Error::TimeStep {
                dt,
                limit,
                effective_radius,
                effective_mass,
                max_impact_speed,
            } => write!(
                f,
                "dt = {} s is too large for a stable integration (R* = {} m, m* = {} kg, impacts up to \
                 max_impact_speed = {} m/s): the limit is {} s",
                Shown(*dt),
                Shown(*effective_radius),
                Shown(*effective_mass),
                Shown(*max_impact_speed),
                Shown(*limit)
            ),
            Error::Unstable { dt, limit, reason } => {
                if dt < limit {
                    write!(
                        f,
                        "dt = {dt:e} s is numerically unstable for this run although below the stability limit \
                         {limit:e} s: {reason}"
                    )
                } else {
                    write!(
                        f,
                        "dt = {dt:e} s is unstable: it must be below {limit:e} s, allowed range (0, {limit:e}) s \
                         ({reason})"
                    )
                }
            }
        }
    }
}

impl std::error::Error for Error {}

/// Checks that `value` is finite and `> 0` (else [`Error::invalid`] naming
/// `parameter` and the range). Public for the analysis package.
#[inline]
pub fn positive(parameter: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(parameter, value, "(0, inf)"))
    }
}

/// Checks a host's time step `dt`: finite and `> 0` (else
/// [`Error::InvalidTimeStep`], which a host's words name by its own name of
/// the time step).
#[inline]
pub fn time_step(dt: f64) -> Result<f64> {
    if dt.is_finite() && dt > 0.0 {
        Ok(dt)
    } else {
        Err(Error::InvalidTimeStep { dt })
    }
}

/// Checks that `value` is finite and `>= 0` (else [`Error::invalid`]).
#[inline]
pub fn non_negative(parameter: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(parameter, value, "[0, inf)"))
    }
}

/// Checks a coefficient of restitution: `0 < e <= 1`.
#[inline]
pub(crate) fn restitution(value: f64) -> Result<f64> {
    if value > 0.0 && value <= 1.0 {
        Ok(value)
    } else {
        Err(Error::invalid("restitution", value, "(0, 1]"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_in_messages_stay_short() {
        let msg = |v: f64| Error::invalid("x", v, "(0, inf)").to_string();
        assert_eq!(msg(-1.5), "x = -1.5 is invalid: allowed range (0, inf)");
        assert_eq!(msg(-5e6), "x = -5000000 is invalid: allowed range (0, inf)");
        assert_eq!(msg(0.0), "x = 0 is invalid: allowed range (0, inf)");
        assert_eq!(msg(f64::NAN), "x = NaN is invalid: allowed range (0, inf)");
        assert_eq!(msg(f64::NEG_INFINITY), "x = -inf is invalid: allowed range (0, inf)");
        assert_eq!(
            msg(-f64::MIN_POSITIVE),
            "x = -2.2250738585072014e-308 is invalid: allowed range (0, inf)"
        );
        assert_eq!(msg(1e300), "x = 1e300 is invalid: allowed range (0, inf)");
        assert_eq!(msg(1e-5), "x = 1e-5 is invalid: allowed range (0, inf)");
    }
}
