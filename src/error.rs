//! Errors of the core. Every error names the parameter and the allowed range,
//! so hosts can pass the message on to the user unchanged.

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
    /// An enumerated parameter (model, criterion, ...) has an unknown value.
    InvalidChoice {
        parameter: &'static str,
        value: i64,
        allowed: &'static str,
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
}

impl Error {
    pub(crate) fn invalid(parameter: &'static str, value: f64, allowed: &'static str) -> Error {
        Error::InvalidParameter {
            parameter,
            value,
            allowed,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = {value} is invalid: allowed range {allowed}"),
            Error::InvalidChoice {
                parameter,
                value,
                allowed,
            } => write!(f, "{parameter} = {value} is invalid: allowed values {allowed}"),
            Error::NullPointer { parameter } => write!(f, "{parameter} is a NULL pointer"),
            Error::NoSolution(msg) => write!(f, "no solution: {msg}"),
            Error::AtContact { index, error } => write!(f, "contact {index}: {error}"),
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

/// Checks that `value` is finite and `> 0`.
#[inline]
pub(crate) fn positive(parameter: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::invalid(parameter, value, "(0, inf)"))
    }
}

/// Checks that `value` is finite and `>= 0`.
#[inline]
pub(crate) fn non_negative(parameter: &'static str, value: f64) -> Result<f64> {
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
