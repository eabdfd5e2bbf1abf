//! C ABI (`include/demcontact.h`): opaque law handles, host-owned state,
//! status codes with a message, panics caught at the boundary.
//!
//! Every function is `extern "C"` and validates its pointers. No panic
//! crosses into the host; per function:
//!
//! | function | how |
//! |---|---|
//! | `dc_law_new`, `dc_law_normalised_damping`, `dc_pair_check`, `dc_pair_from_spheres`, `dc_law_evaluate_batch`, `dc_law_stable_timestep`, `dc_law_stiffness`, `dc_law_normal_force_parts`, `dc_calibrate`, `dc_restitution` | whole body in [`guard`] (`catch_unwind`): a panic becomes `DC_INTERNAL` and a message |
//! | `dc_law_free` | the drop in `catch_unwind` |
//! | `dc_law_evaluate` | the hot path cannot panic (see the function); its error path, which formats and allocates the message, runs in [`guard`] |
//! | `dc_version`, `dc_version_number`, `dc_status_name`, `dc_law_config_default` | cannot panic: a constant, a match on the status, one struct store (the version number is computed at compile time) |
//! | `dc_normal_model_count`, `dc_normal_model_name` and the same for `dc_tangential_model`, `dc_separation`, `dc_integration` | cannot panic: a constant, a bounds-checked `get` on a static table |
//! | `dc_normal_model_from_name` and the same for `dc_tangential_model`, `dc_separation`, `dc_integration` | whole body in [`guard`] |
//!
//! `tests/c_abi.rs` checks the "cannot panic" rows in the built library's
//! machine code (nothing reachable from them outside [`guard`] calls a
//! panic, unwinding, allocation or lock routine). Since Rust 1.81 (`rust-version`) a panic
//! that did reach an `extern "C"` boundary would abort the process instead
//! of unwinding into C (undefined behaviour before). There is no global
//! mutable state: messages go to the caller's `dc_error`.

#![allow(non_camel_case_types)]
#![allow(clippy::missing_safety_doc)]

use crate::error::{shown, Error};
use crate::law::{
    Contact, ContactForce, ContactLaw, ContactState, ContactStiffness, DampingSpec, Integration, Law, LawConfig,
    NormalModel, Separation, TangentialModel,
};
use crate::model::{Composed, Damping, HeldBy, Spring};
use crate::pair::{Body, Pair};
use crate::tangential::{HeldByOption, Tangential};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

pub type dc_status = i32;
pub const DC_OK: dc_status = 0;
pub const DC_INVALID_ARGUMENT: dc_status = 1;
pub const DC_NULL_POINTER: dc_status = 2;
pub const DC_NO_SOLUTION: dc_status = 3;
pub const DC_UNSTABLE: dc_status = 4;
pub const DC_INTERNAL: dc_status = 5;

pub const DC_ERROR_MESSAGE_CAPACITY: usize = 256;

/// `dc_error`: a message buffer owned by the caller.
#[repr(C)]
pub struct dc_error {
    pub message: [c_char; DC_ERROR_MESSAGE_CAPACITY],
}

pub type dc_normal_model = i32;
/// `DC_NORMAL_*`: from the model registry (src/model/mod.rs).
pub use crate::model::c_constants::*;

pub type dc_separation = i32;
pub const DC_SEPARATION_OVERLAP: dc_separation = 0;
pub const DC_SEPARATION_FORCE: dc_separation = 1;

pub type dc_integration = i32;
pub const DC_INTEGRATION_POINT: dc_integration = 0;
pub const DC_INTEGRATION_STEP_AVERAGE: dc_integration = 1;

pub type dc_damping_kind = i32;
pub const DC_DAMPING_NONE: dc_damping_kind = 0;
pub const DC_DAMPING_NORMALISED: dc_damping_kind = 1;
pub const DC_DAMPING_RESTITUTION: dc_damping_kind = 2;
pub const DC_DAMPING_COEFFICIENT: dc_damping_kind = 3;

pub type dc_tangential_model = i32;
pub const DC_TANGENTIAL_NONE: dc_tangential_model = 0;
pub const DC_TANGENTIAL_LINEAR: dc_tangential_model = 1;
pub const DC_TANGENTIAL_MINDLIN: dc_tangential_model = 2;

pub const DC_CONTACT_STATE_DOUBLES: usize = crate::law::CONTACT_STATE_DOUBLES;
pub const DC_FLAG_ENGAGED: u32 = crate::law::FLAG_ENGAGED;
pub const DC_FLAG_SLIDING: u32 = crate::law::FLAG_SLIDING;
pub const DC_FLAG_RELEASED: u32 = crate::law::FLAG_RELEASED;

/// `dc_law_config`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct dc_law_config {
    pub normal_model: dc_normal_model,
    pub separation: dc_separation,
    pub damping_kind: dc_damping_kind,
    pub tangential_model: dc_tangential_model,
    pub damping_value: f64,
    pub normal_stiffness: f64,
    pub reference_speed: f64,
    pub tangential_stiffness: f64,
    pub tangential_damping_ratio: f64,
    pub contact_time: f64,
    pub tangential_restitution: f64,
    pub integration: dc_integration,
}

pub type dc_pair = Pair;
pub type dc_contact = Contact;
pub type dc_contact_state = ContactState;
pub type dc_force = ContactForce;
pub type dc_stiffness = ContactStiffness;

/// `dc_law`: the opaque handle.
pub struct dc_law {
    law: Law,
    /// Entry point of [`dc_law_evaluate`] for this law's parts.
    evaluate: EvaluateFn,
}

impl dc_law {
    fn new(law: Law) -> dc_law {
        let evaluate = crate::law::dispatch_parts!(&law, n, t => entry_point(n, t));
        dc_law { law, evaluate }
    }
}

const _: () = assert!(std::mem::size_of::<ContactState>() == DC_CONTACT_STATE_DOUBLES * 8);

fn normal_model(v: dc_normal_model) -> Result<NormalModel, Error> {
    match usize::try_from(v).ok().and_then(NormalModel::from_index) {
        Some(m) => Ok(m),
        None => Err(Error::InvalidChoice {
            parameter: "normal_model",
            value: v as i64,
            // From the registry, not a list kept here: the count and the names.
            allowed: "0 to dc_normal_model_count() - 1 (the DC_NORMAL_* constants; dc_normal_model_name names them)",
        }),
    }
}

fn separation(v: dc_separation) -> Result<Separation, Error> {
    match usize::try_from(v).ok().and_then(Separation::from_index) {
        Some(s) => Ok(s),
        None => Err(Error::InvalidChoice {
            parameter: "separation",
            value: v as i64,
            allowed: "0 to dc_separation_count() - 1 (the DC_SEPARATION_* constants; dc_separation_name names them)",
        }),
    }
}

fn integration(v: dc_integration) -> Result<Integration, Error> {
    match usize::try_from(v).ok().and_then(Integration::from_index) {
        Some(s) => Ok(s),
        None => Err(Error::InvalidChoice {
            parameter: "integration",
            value: v as i64,
            allowed: "0 to dc_integration_count() - 1 (the DC_INTEGRATION_* constants; dc_integration_name names them)",
        }),
    }
}

impl dc_law_config {
    /// The Rust configuration this C configuration describes.
    pub fn to_config(&self) -> Result<LawConfig, Error> {
        let damping = match self.damping_kind {
            DC_DAMPING_NONE => DampingSpec::None,
            DC_DAMPING_NORMALISED => DampingSpec::Normalised(self.damping_value),
            DC_DAMPING_RESTITUTION => DampingSpec::Restitution(self.damping_value),
            DC_DAMPING_COEFFICIENT => DampingSpec::Coefficient(self.damping_value),
            v => {
                return Err(Error::InvalidChoice {
                    parameter: "damping_kind",
                    value: v as i64,
                    allowed: "DC_DAMPING_NONE (0), _NORMALISED (1), _RESTITUTION (2), _COEFFICIENT (3)",
                })
            }
        };
        let tangential = match self.tangential_model {
            DC_TANGENTIAL_NONE => TangentialModel::None,
            DC_TANGENTIAL_LINEAR => TangentialModel::Linear {
                stiffness: self.tangential_stiffness,
            },
            DC_TANGENTIAL_MINDLIN => TangentialModel::Mindlin,
            v => {
                return Err(Error::InvalidChoice {
                    parameter: "tangential_model",
                    value: v as i64,
                    allowed: "DC_TANGENTIAL_NONE (0), _LINEAR (1), _MINDLIN (2)",
                })
            }
        };
        Ok(LawConfig {
            normal: normal_model(self.normal_model)?,
            separation: separation(self.separation)?,
            damping,
            normal_stiffness: self.normal_stiffness,
            reference_speed: self.reference_speed,
            tangential,
            tangential_damping_ratio: self.tangential_damping_ratio,
            contact_time: self.contact_time,
            tangential_restitution: self.tangential_restitution,
            integration: integration(self.integration)?,
            // not a C ABI choice: the first-order increment
            tangential_increment: crate::law::TangentialIncrement::EndPoint,
        })
    }
}

impl From<&LawConfig> for dc_law_config {
    /// The C configuration of a Rust one (the inverse of
    /// [`dc_law_config::to_config`]); fields the config does not use are 0.
    fn from(c: &LawConfig) -> Self {
        let (damping_kind, damping_value) = match c.damping {
            DampingSpec::None => (DC_DAMPING_NONE, 0.0),
            DampingSpec::Normalised(d) => (DC_DAMPING_NORMALISED, d),
            DampingSpec::Restitution(e) => (DC_DAMPING_RESTITUTION, e),
            DampingSpec::Coefficient(q) => (DC_DAMPING_COEFFICIENT, q),
        };
        let (tangential_model, tangential_stiffness) = match c.tangential {
            TangentialModel::None => (DC_TANGENTIAL_NONE, 0.0),
            TangentialModel::Linear { stiffness } => (DC_TANGENTIAL_LINEAR, stiffness),
            TangentialModel::Mindlin => (DC_TANGENTIAL_MINDLIN, 0.0),
        };
        dc_law_config {
            normal_model: c.normal.index() as dc_normal_model,
            separation: c.separation.index() as dc_separation,
            damping_kind,
            tangential_model,
            damping_value,
            normal_stiffness: c.normal_stiffness,
            reference_speed: c.reference_speed,
            tangential_stiffness,
            tangential_damping_ratio: c.tangential_damping_ratio,
            contact_time: c.contact_time,
            tangential_restitution: c.tangential_restitution,
            integration: c.integration.index() as dc_integration,
        }
    }
}

fn status_of(e: &Error) -> dc_status {
    match e {
        Error::InvalidParameter { .. }
        | Error::OutOfRange { .. }
        | Error::InvalidChoice { .. }
        | Error::UnknownName { .. } => DC_INVALID_ARGUMENT,
        Error::NullPointer { .. } => DC_NULL_POINTER,
        Error::NoSolution(_) => DC_NO_SOLUTION,
        Error::Unstable { .. } => DC_UNSTABLE,
        Error::AtContact { error, .. } => status_of(error),
    }
}

/// Writes `msg` (truncated on a char boundary) into `err` if it is not NULL.
unsafe fn write_message(err: *mut dc_error, msg: &str) {
    if err.is_null() {
        return;
    }
    let buf = &mut (*err).message;
    let mut n = msg.len().min(DC_ERROR_MESSAGE_CAPACITY - 1);
    while !msg.is_char_boundary(n) {
        n -= 1;
    }
    for (dst, &src) in buf.iter_mut().zip(msg.as_bytes()[..n].iter()) {
        *dst = src as c_char;
    }
    buf[n] = 0;
}

/// Runs `body`, turning errors and panics into a status and a message.
unsafe fn guard(err: *mut dc_error, body: impl FnOnce() -> Result<(), Error>) -> dc_status {
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => {
            write_message(err, "");
            DC_OK
        }
        Ok(Err(e)) => {
            write_message(err, &e.to_string());
            status_of(&e)
        }
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            write_message(err, &format!("internal error (please report): {what}"));
            DC_INTERNAL
        }
    }
}

/// A `NoSolution` of a calibration or solver behind the C ABI, named by
/// the input it was asked for. The solver's own words follow, unless they
/// are about its internals (`name = value` of its variables, which mean
/// nothing to the caller): then what failed is said in the caller's terms.
fn naming(parameter: &'static str, value: f64) -> impl FnOnce(Error) -> Error {
    move |e| match e {
        Error::NoSolution(why) => {
            let why = if why.contains(" = ") {
                "the reference collision solver found no end of the contact for it (its state is not finite or it \
                 did not converge)"
                    .to_string()
            } else {
                why
            };
            Error::NoSolution(format!("{parameter} = {}: {why}", shown(value)))
        }
        // The verified damping range (and the e it reaches), under the C
        // name; another parameter's range (e.g. normal_stiffness with
        // contact_time) keeps its name.
        Error::OutOfRange {
            parameter: "damping" | "restitution",
            value,
            allowed,
        } => Error::OutOfRange {
            parameter,
            value,
            allowed,
        },
        e => e,
    }
}

#[inline]
fn non_null<'a, T>(p: *const T, parameter: &'static str) -> Result<&'a T, Error> {
    // SAFETY: the caller passes a valid pointer or NULL, as documented.
    unsafe { p.as_ref() }.ok_or(Error::NullPointer { parameter })
}

#[inline]
fn non_null_mut<'a, T>(p: *mut T, parameter: &'static str) -> Result<&'a mut T, Error> {
    // SAFETY: as above.
    unsafe { p.as_mut() }.ok_or(Error::NullPointer { parameter })
}

static VERSION: &[u8] = concat!(env!("CARGO_PKG_VERSION"), "\0").as_bytes();

#[no_mangle]
pub extern "C" fn dc_version() -> *const c_char {
    VERSION.as_ptr() as *const c_char
}

/// Decimal digits of a version component, evaluated at compile time: a
/// component that is not a number below `limit` fails the build (100 for
/// minor and patch, 429496 for the major, so the sum fits in a u32).
const fn version_part(s: &str, limit: u32) -> u32 {
    let b = s.as_bytes();
    assert!(!b.is_empty(), "empty version component");
    let mut v = 0u32;
    let mut i = 0;
    while i < b.len() {
        assert!(b[i].is_ascii_digit(), "version component is not a number");
        v = v * 10 + (b[i] - b'0') as u32;
        assert!(
            v < limit,
            "version component too large for MAJOR*10000 + MINOR*100 + PATCH"
        );
        i += 1;
    }
    v
}

/// The header's `DC_VERSION_*`: Cargo.toml's version.
pub const DC_VERSION_MAJOR: u32 = version_part(env!("CARGO_PKG_VERSION_MAJOR"), 429496);
pub const DC_VERSION_MINOR: u32 = version_part(env!("CARGO_PKG_VERSION_MINOR"), 100);
pub const DC_VERSION_PATCH: u32 = version_part(env!("CARGO_PKG_VERSION_PATCH"), 100);

const VERSION_NUMBER: u32 = DC_VERSION_MAJOR * 10000 + DC_VERSION_MINOR * 100 + DC_VERSION_PATCH;

#[no_mangle]
pub extern "C" fn dc_version_number() -> u32 {
    VERSION_NUMBER
}

#[no_mangle]
pub extern "C" fn dc_status_name(status: dc_status) -> *const c_char {
    let s: &'static [u8] = match status {
        DC_OK => b"DC_OK\0",
        DC_INVALID_ARGUMENT => b"DC_INVALID_ARGUMENT\0",
        DC_NULL_POINTER => b"DC_NULL_POINTER\0",
        DC_NO_SOLUTION => b"DC_NO_SOLUTION\0",
        DC_UNSTABLE => b"DC_UNSTABLE\0",
        DC_INTERNAL => b"DC_INTERNAL\0",
        _ => b"DC_UNKNOWN_STATUS\0",
    };
    s.as_ptr() as *const c_char
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_config_default(config: *mut dc_law_config) {
    if let Some(c) = config.as_mut() {
        // The Rust default is the one definition of the defaults.
        *c = dc_law_config::from(&LawConfig::default());
    }
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_new(
    config: *const dc_law_config,
    law: *mut *mut dc_law,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(law, "law")?;
        *out = std::ptr::null_mut();
        let config = non_null(config, "config")?;
        let cfg = config.to_config()?;
        let law = Law::new(&cfg).map_err(naming("damping_value", config.damping_value))?;
        // A calibrated damping that is not finite (e.g. for a subnormal e)
        // would make every contact fail: refused here, naming the request.
        if let Some(d) = law.normalised_damping() {
            if !d.is_finite() {
                return Err(Error::NoSolution(format!(
                    "damping_value = {}: the calibrated damping is {d}, not finite",
                    shown(config.damping_value)
                )));
            }
        }
        *out = Box::into_raw(Box::new(dc_law::new(law)));
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_free(law: *mut dc_law) {
    if !law.is_null() {
        let _ = catch_unwind(AssertUnwindSafe(|| drop(Box::from_raw(law))));
    }
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_normalised_damping(
    law: *const dc_law,
    damping: *mut f64,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let law = &non_null(law, "law")?.law;
        let out = non_null_mut(damping, "damping")?;
        *out = law.normalised_damping().ok_or_else(|| {
            Error::NoSolution(format!(
                "damping_kind = {DC_DAMPING_COEFFICIENT} (DC_DAMPING_COEFFICIENT): the law has a physical dashpot \
                 coefficient, its normalised damping depends on the pair"
            ))
        })?;
        Ok(())
    })
}

/// The pair fields the law reads, and only those ([`Law::check_pair`]).
#[no_mangle]
pub unsafe extern "C" fn dc_pair_check(law: *const dc_law, pair: *const dc_pair, err: *mut dc_error) -> dc_status {
    guard(err, || {
        let law = &non_null(law, "law")?.law;
        law.check_pair(non_null(pair, "pair")?)
    })
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn dc_pair_from_spheres(
    young_i: f64,
    poisson_i: f64,
    radius_i: f64,
    mass_i: f64,
    young_j: f64,
    poisson_j: f64,
    radius_j: f64,
    mass_j: f64,
    friction: f64,
    pair: *mut dc_pair,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(pair, "pair")?;
        let i = Body {
            young: young_i,
            poisson: poisson_i,
            radius: radius_i,
            mass: mass_i,
        };
        let j = Body {
            young: young_j,
            poisson: poisson_j,
            radius: radius_j,
            mass: mass_j,
        };
        *out = Pair::from_bodies(&i, &j, friction)?;
        Ok(())
    })
}

/// Cold path of the per-contact call: builds the error (`why`) and its
/// message inside [`guard`], so a panic there (there is none: the message
/// is a `Display` into a `String`) would still not reach the host.
#[cold]
#[inline(never)]
unsafe fn fail(err: *mut dc_error, why: impl FnOnce() -> Error) -> dc_status {
    guard(err, || Err(why()))
}

/// Per-contact entry point. Kept lean: pointer checks, then a tail call
/// through the law's own entry point (chosen once, in [`dc_law_new`]), no
/// message formatting unless there is an error.
///
/// Panics: the hot path *cannot* panic, so it has no `catch_unwind`.
/// Everything it runs outside [`fail`] is: null tests, the law's entry
/// point (one per normal composition × tangential part), loads and stores of `f64` through the
/// caller's pointers, `f64` arithmetic, comparisons and `sqrt` (which do
/// not panic: NaN and infinities are values), `powf` (libm) and fixed-size
/// `nalgebra::Vector3` operations (no indexing, no bounds checks, no
/// allocation, no `unwrap`). The error path (`failed`, then [`fail`])
/// formats the message inside [`guard`]. `tests/c_abi.rs` checks this in the built library's
/// machine code: nothing reachable from `dc_law_evaluate` or an entry point other than `fail`
/// panics, unwinds, allocates or locks (the one panic routine there,
/// `panic_cannot_unwind`, is the abort the compiler puts on the unwinding
/// path of an `extern "C"` function, reached only if a callee unwound).
///
/// Checked per call (`DC_INVALID_ARGUMENT`, state untouched, force zeroed):
/// see [`ContactLaw::step`] and the header.
// Cross-language LTO build (docs/liggghts.md, *Speed*): the linker inlines
// this call, law bodies included, into the LIGGGHTS shim, so there it
// dispatches with a match (a pointer call could not be inlined). rustc warns that
// `inline` is ignored on exported functions (Rust callers in other crates),
// but still gives the function LLVM's `alwaysinline`, which is what the
// link-time inliner reads; tests/liggghts_library.rs checks the result.
#[cfg_attr(demcontact_lto, allow(unused_attributes), inline(always))]
#[no_mangle]
pub unsafe extern "C" fn dc_law_evaluate(
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status {
    if law.is_null() || pair.is_null() || contact.is_null() || state.is_null() || force.is_null() {
        let which = if law.is_null() {
            "law"
        } else if pair.is_null() {
            "pair"
        } else if contact.is_null() {
            "contact"
        } else if state.is_null() {
            "state"
        } else {
            "force"
        };
        return fail(err, || Error::NullPointer { parameter: which });
    }
    if cfg!(demcontact_lto) {
        crate::law::dispatch_parts!(&(*law).law, n, t => evaluate_parts(n, t, law, pair, contact, state, force, err))
    } else {
        // The entry point takes this function's six arguments in the same
        // registers: a jump, nothing saved or moved.
        ((*law).evaluate)(law, pair, contact, state, force, err)
    }
}

/// A law's per-contact entry point: [`dc_law_evaluate`]'s arguments, checked.
type EvaluateFn = unsafe extern "C" fn(
    *const dc_law,
    *const dc_pair,
    *const dc_contact,
    *mut dc_contact_state,
    *mut dc_force,
    *mut dc_error,
) -> dc_status;

/// The entry point of the law whose parts are `_n` and `_t` (types only).
fn entry_point<S: Spring, D: Damping, T: Tangential + HeldByOption>(_n: &Composed<S, D>, _t: &T) -> EvaluateFn
where
    Composed<S, D>: HeldBy,
{
    evaluate_entry::<S, D, T>
}

/// [`dc_law_evaluate`] for one composed law, past the pointer checks: takes
/// the parts from `law` (no match: this entry point was chosen for them).
#[inline(never)]
unsafe extern "C" fn evaluate_entry<S: Spring, D: Damping, T: Tangential + HeldByOption>(
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status
where
    Composed<S, D>: HeldBy,
{
    let l = &(*law).law;
    // SAFETY: `dc_law::new` chose this entry point for these parts.
    let (n, t) = (Composed::<S, D>::held_by(&l.normal), T::held_by(&l.tangential));
    evaluate_parts(n, t, law, pair, contact, state, force, err)
}

/// One contact step of the law of parts `n`, `t`. Hosts fill `pair` and
/// `contact` one double at a time just before the call; reading them back
/// with wider (vector) loads would stall on store forwarding, so each double
/// is read by itself. Nothing but the pointers is kept for the error path,
/// which reads the inputs again (they are `const`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn evaluate_parts<S: Spring, D: Damping, T: Tangential>(
    n: &Composed<S, D>,
    t: &T,
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status {
    let p = read_pair(pair);
    let c = read_contact(contact);
    if ContactLaw::from_parts(n, t).step(&p, &c, &mut *state, &mut *force) {
        DC_OK
    } else {
        failed(law, pair, contact, state, force, err)
    }
}

/// Cold path of [`dc_law_evaluate`]: `step` left the state as it was;
/// zero the force and name what is wrong ([`ContactLaw::explain`]) in `err`.
#[cold]
#[inline(never)]
unsafe fn failed(
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status {
    *force = ContactForce::default();
    let (p, c) = (read_pair(pair), read_contact(contact));
    fail(err, || (*law).law.explain(&p, &c, &*state))
}

/// `N` doubles from `p`, each with its own 8-byte load.
#[inline(always)]
unsafe fn read_doubles<const N: usize>(p: *const f64) -> [f64; N] {
    let mut a = [0.0; N];
    for (k, x) in a.iter_mut().enumerate() {
        *x = p.add(k).read_volatile();
    }
    a
}

const _: () = assert!(std::mem::size_of::<Pair>() == 5 * 8 && std::mem::align_of::<Pair>() == 8);
const _: () = assert!(std::mem::size_of::<Contact>() == 8 * 8 && std::mem::align_of::<Contact>() == 8);

#[inline(always)]
unsafe fn read_pair(p: *const dc_pair) -> Pair {
    let [effective_mass, effective_radius, effective_young, effective_shear, friction] = read_doubles(p.cast());
    Pair {
        effective_mass,
        effective_radius,
        effective_young,
        effective_shear,
        friction,
    }
}

#[inline(always)]
unsafe fn read_contact(c: *const dc_contact) -> Contact {
    let [overlap, nx, ny, nz, vx, vy, vz, dt] = read_doubles(c.cast());
    Contact {
        overlap,
        normal: nalgebra::Vector3::new(nx, ny, nz),
        relative_velocity: nalgebra::Vector3::new(vx, vy, vz),
        dt,
    }
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn dc_law_evaluate_batch(
    law: *const dc_law,
    n: usize,
    pairs: *const dc_pair,
    pair_per_contact: usize,
    contacts: *const dc_contact,
    states: *mut dc_contact_state,
    forces: *mut dc_force,
    n_done: *mut usize,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        if let Some(d) = n_done.as_mut() {
            *d = 0;
        }
        let law = &non_null(law, "law")?.law;
        if n == 0 {
            return Ok(());
        }
        non_null(pairs, "pairs")?;
        non_null(contacts, "contacts")?;
        non_null_mut(states, "states")?;
        non_null_mut(forces, "forces")?;
        let pairs_len = match pair_per_contact {
            0 => 1,
            1 => n,
            v => {
                return Err(Error::InvalidChoice {
                    parameter: "pair_per_contact",
                    value: i64::try_from(v).unwrap_or(i64::MAX),
                    allowed: "0 (pairs[0] for every contact) or 1 (pairs[k] for contact k)",
                })
            }
        };
        let pairs = std::slice::from_raw_parts(pairs, pairs_len);
        let contacts = std::slice::from_raw_parts(contacts, n);
        let states = std::slice::from_raw_parts_mut(states, n);
        let forces = std::slice::from_raw_parts_mut(forces, n);
        match law.evaluate_batch(pairs, contacts, states, forces) {
            Ok(()) => {
                if let Some(d) = n_done.as_mut() {
                    *d = n;
                }
                Ok(())
            }
            Err((i, e)) => {
                if let Some(d) = n_done.as_mut() {
                    *d = i;
                }
                Err(Error::AtContact {
                    index: i,
                    error: Box::new(e),
                })
            }
        }
    })
}

/// `dc_law_stiffness`: the contact's stiffnesses at `overlap` (see
/// [`Law::stiffness`]); the whole body runs in [`guard`].
#[no_mangle]
pub unsafe extern "C" fn dc_law_stiffness(
    law: *const dc_law,
    pair: *const dc_pair,
    overlap: f64,
    stiffness: *mut dc_stiffness,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let out = non_null_mut(stiffness, "stiffness")?;
        *out = law.stiffness(pair, overlap)?;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_stable_timestep(
    law: *const dc_law,
    pair: *const dc_pair,
    max_impact_speed: f64,
    dt: *mut f64,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let out = non_null_mut(dt, "dt")?;
        let limit = law.stable_timestep(pair, max_impact_speed)?;
        // An infinite limit (a Hertz stiffness at the vanishing overlap of a
        // tiny speed) or 0 (a stiffness or mass ratio that overflows) is no
        // time step: named by the speed and the pair field that scale it.
        if !(limit.is_finite() && limit > 0.0) {
            return Err(Error::NoSolution(format!(
                "max_impact_speed = {}, effective_mass = {}: the stable time step is {limit:e} s, not finite and > 0 \
                 (a speed or pair constants out of the range the law resolves)",
                shown(max_impact_speed),
                shown(pair.effective_mass)
            )));
        }
        *out = limit;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_normal_force_parts(
    law: *const dc_law,
    pair: *const dc_pair,
    overlap: f64,
    overlap_rate: f64,
    spring_force: *mut f64,
    damping_force: *mut f64,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let spring = non_null_mut(spring_force, "spring_force")?;
        let damping = non_null_mut(damping_force, "damping_force")?;
        if !(overlap.is_finite() && overlap >= 0.0) {
            return Err(Error::invalid("overlap", overlap, "[0, inf)"));
        }
        if !overlap_rate.is_finite() {
            return Err(Error::invalid("overlap_rate", overlap_rate, "finite"));
        }
        law.check_pair(pair)?;
        let (fs, fd) = law.normal_force_parts(pair, overlap, overlap_rate);
        if !(fs.is_finite() && fd.is_finite()) {
            return Err(Error::NoSolution(format!(
                "overlap = {}, overlap_rate = {}: the normal force overflows (not finite)",
                shown(overlap),
                shown(overlap_rate)
            )));
        }
        *spring = fs;
        *damping = fd;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn dc_calibrate(
    model: dc_normal_model,
    separation_: dc_separation,
    restitution: f64,
    damping: *mut f64,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(damping, "damping")?;
        let d = crate::calibration::calibrate(normal_model(model)?, separation(separation_)?, restitution)
            .map_err(naming("restitution", restitution))?;
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::NoSolution(format!(
                "restitution = {}: the calibrated damping is {d}, not finite and >= 0",
                shown(restitution)
            )));
        }
        *out = d;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn dc_restitution(
    model: dc_normal_model,
    separation_: dc_separation,
    damping: f64,
    restitution: *mut f64,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(restitution, "restitution")?;
        let e = crate::calibration::restitution(normal_model(model)?, separation(separation_)?, damping)
            .map_err(naming("damping", damping))?;
        if !(e.is_finite() && (0.0..=1.0).contains(&e)) {
            return Err(Error::NoSolution(format!(
                "damping = {}: the restitution is {e}, not in [0, 1]",
                shown(damping)
            )));
        }
        *out = e;
        Ok(())
    })
}

// ---- Names of the C enumerations (from the registries: src/model/mod.rs,
// src/model/separation.rs, `TangentialModel::NAMES`) ----

const _: () = assert!(Separation::C_NAMES.len() == Separation::NAMES.len());
const _: () = assert!(Integration::C_NAMES.len() == Integration::NAMES.len());
const _: () = assert!(TangentialModel::C_NAMES.len() == TangentialModel::NAMES.len());

/// The static NUL-terminated name `i` of `names`, or NULL out of range.
fn name_of(names: &[&'static [u8]], i: i32) -> *const c_char {
    match usize::try_from(i).ok().and_then(|i| names.get(i)) {
        Some(n) => n.as_ptr() as *const c_char,
        None => std::ptr::null(),
    }
}

/// Reads the C string `name` for the `_from_name` functions (invalid UTF-8
/// is replaced, so it matches no name and the error shows it).
unsafe fn name_arg<'a>(name: *const c_char) -> Result<std::borrow::Cow<'a, str>, Error> {
    let name = non_null(name, "name")?;
    Ok(std::ffi::CStr::from_ptr(name).to_string_lossy())
}

/// Index of `name` in `names`, or the error listing them.
fn index_of(names: &[&str], parameter: &str, name: &str) -> Result<i32, Error> {
    names
        .iter()
        .position(|n| *n == name)
        .map(|i| i as i32)
        .ok_or_else(|| crate::model::unknown_name(parameter, name, &names.join(", ")))
}

/// The body of the `_from_name` functions: `name` looked up in `names`, the
/// index written to `out` (named `output` in a NULL error).
unsafe fn from_name(
    names: &[&str],
    parameter: &str,
    name: *const c_char,
    out: *mut i32,
    output: &'static str,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(out, output)?;
        *out = index_of(names, parameter, &name_arg(name)?)?;
        Ok(())
    })
}

#[no_mangle]
pub extern "C" fn dc_normal_model_count() -> u32 {
    NormalModel::ALL.len() as u32
}

#[no_mangle]
pub extern "C" fn dc_normal_model_name(model: dc_normal_model) -> *const c_char {
    name_of(NormalModel::C_NAMES, model)
}

#[no_mangle]
pub unsafe extern "C" fn dc_normal_model_from_name(
    name: *const c_char,
    model: *mut dc_normal_model,
    err: *mut dc_error,
) -> dc_status {
    from_name(NormalModel::NAMES, "normal_model", name, model, "model", err)
}

#[no_mangle]
pub extern "C" fn dc_tangential_model_count() -> u32 {
    TangentialModel::NAMES.len() as u32
}

#[no_mangle]
pub extern "C" fn dc_tangential_model_name(model: dc_tangential_model) -> *const c_char {
    name_of(TangentialModel::C_NAMES, model)
}

#[no_mangle]
pub unsafe extern "C" fn dc_tangential_model_from_name(
    name: *const c_char,
    model: *mut dc_tangential_model,
    err: *mut dc_error,
) -> dc_status {
    from_name(TangentialModel::NAMES, "tangential_model", name, model, "model", err)
}

#[no_mangle]
pub extern "C" fn dc_separation_count() -> u32 {
    Separation::ALL.len() as u32
}

#[no_mangle]
pub extern "C" fn dc_separation_name(separation: dc_separation) -> *const c_char {
    name_of(Separation::C_NAMES, separation)
}

#[no_mangle]
pub unsafe extern "C" fn dc_separation_from_name(
    name: *const c_char,
    separation: *mut dc_separation,
    err: *mut dc_error,
) -> dc_status {
    from_name(Separation::NAMES, "separation", name, separation, "separation", err)
}

#[no_mangle]
pub extern "C" fn dc_integration_count() -> u32 {
    Integration::ALL.len() as u32
}

#[no_mangle]
pub extern "C" fn dc_integration_name(integration: dc_integration) -> *const c_char {
    name_of(Integration::C_NAMES, integration)
}

#[no_mangle]
pub unsafe extern "C" fn dc_integration_from_name(
    name: *const c_char,
    integration: *mut dc_integration,
    err: *mut dc_error,
) -> dc_status {
    from_name(Integration::NAMES, "integration", name, integration, "integration", err)
}

/// `dc_model_info`: what hosts need to know about a normal model.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct dc_model_info {
    /// p of the elastic force F_s = k δ^p (LIGGGHTS's `stressStrainExponent`).
    pub stress_strain_exponent: f64,
    /// 1 if the model reads `dc_law_config::normal_stiffness`, else 0.
    pub uses_normal_stiffness: u32,
    /// 1 if the model reads `dc_law_config::reference_speed`, else 0.
    pub uses_reference_speed: u32,
}

/// The host-facing properties of `model`, from its registry row
/// (`ModelInfo` of its model file).
pub fn model_info(model: NormalModel) -> dc_model_info {
    let info = model.info();
    dc_model_info {
        stress_strain_exponent: info.stress_strain_exponent,
        uses_normal_stiffness: u32::from(!info.material_spring),
        uses_reference_speed: u32::from(info.damping_speed_exponent != 0.0),
    }
}

#[no_mangle]
pub unsafe extern "C" fn dc_law_info(
    model: dc_normal_model,
    info: *mut dc_model_info,
    err: *mut dc_error,
) -> dc_status {
    guard(err, || {
        let out = non_null_mut(info, "info")?;
        *out = model_info(normal_model(model)?);
        Ok(())
    })
}
