//! The per-contact call: `dc_law_evaluate` (the hot path) and its batch
//! form.

use super::args::{non_null, non_null_mut};
use super::errors::{dc_error, dc_status, fail, DC_OK};
use super::{dc_contact, dc_contact_state, dc_force, dc_pair};
use crate::error::Error;
use crate::law::{Contact, ContactForce, ContactLaw, Law};
use crate::model::integration::Evaluation;
use crate::model::separation::Criterion;
use crate::model::{Composed, Damping, HeldBy, Spring};
use crate::pair::Pair;
use crate::tangential::{HeldByOption, Tangential};

/// `dc_law`: the opaque handle.
pub struct dc_law {
    pub(crate) law: Law,
    /// Entry point of `dc_law_evaluate` for this law's parts (each choice
    /// fixed for the law's life a type: `crate::law::dispatch_hot_parts`).
    /// The cross-language LTO build dispatches with a match instead.
    #[cfg_attr(demcontact_lto, allow(dead_code))]
    pub(crate) evaluate: EvaluateFn,
}

impl dc_law {
    pub(crate) fn new(law: Law) -> dc_law {
        let evaluate = crate::law::dispatch_hot_parts!(&law, n, t, e, c => entry_point(n, t, e, c));
        dc_law { law, evaluate }
    }
}

export! {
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
    hot fn dc_law_evaluate(
        law: *const dc_law,
        pair: *const dc_pair,
        contact: *const dc_contact,
        state: *mut dc_contact_state,
        force: *mut dc_force,
        err: *mut dc_error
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
        // (cfg, not cfg!: the ordinary build does not monomorphise the
        // dispatch it would not use)
        #[cfg(demcontact_lto)]
        {
            crate::law::dispatch_hot_parts!(&(*law).law, n, t, e, c => evaluate_parts(n, t, e, c, law, pair, contact, state, force, err))
        }
        #[cfg(not(demcontact_lto))]
        {
            // The entry point takes this function's six arguments in the same
            // registers: a jump, nothing saved or moved.
            ((*law).evaluate)(law, pair, contact, state, force, err)
        }
    }
}

/// A law's per-contact entry point: [`dc_law_evaluate`]'s arguments, checked.
pub(crate) type EvaluateFn = unsafe extern "C" fn(
    *const dc_law,
    *const dc_pair,
    *const dc_contact,
    *mut dc_contact_state,
    *mut dc_force,
    *mut dc_error,
) -> dc_status;

/// The entry point of the law whose parts are `_n`, `_t`, `_e` and `_c`
/// (types only).
pub(crate) fn entry_point<S, D, T, E, C>(_n: &Composed<S, D>, _t: &T, _e: E, _c: C) -> EvaluateFn
where
    S: Spring,
    D: Damping,
    T: Tangential + HeldByOption,
    E: Evaluation + Default,
    C: Criterion + Default,
    Composed<S, D>: HeldBy,
{
    evaluate_entry::<S, D, T, E, C>
}

/// [`dc_law_evaluate`] for one composed law, past the pointer checks: takes
/// the parts from `law` (no match: this entry point was chosen for them;
/// the criterion, the evaluation and the tangential part's choices are its
/// types).
#[inline(never)]
unsafe extern "C" fn evaluate_entry<S, D, T, E, C>(
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status
where
    S: Spring,
    D: Damping,
    T: Tangential + HeldByOption,
    E: Evaluation + Default,
    C: Criterion + Default,
    Composed<S, D>: HeldBy,
{
    let l = &(*law).law;
    // SAFETY: `dc_law::new` chose this entry point for these parts.
    let (n, t) = (Composed::<S, D>::held_by(&l.normal), T::held_by(&l.tangential));
    evaluate_parts(n, &t, E::default(), C::default(), law, pair, contact, state, force, err)
}

/// One contact step of the law of parts `n`, `t`. Hosts fill `pair` and
/// `contact` one double at a time just before the call; reading them back
/// with wider (vector) loads would stall on store forwarding, so each double
/// is read by itself. Nothing but the pointers is kept for the error path,
/// which reads the inputs again (they are `const`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn evaluate_parts<S: Spring, D: Damping, T: Tangential, E: Evaluation, C: Criterion>(
    n: &Composed<S, D>,
    t: &T,
    e: E,
    c: C,
    law: *const dc_law,
    pair: *const dc_pair,
    contact: *const dc_contact,
    state: *mut dc_contact_state,
    force: *mut dc_force,
    err: *mut dc_error,
) -> dc_status {
    let p = read_pair(pair);
    let k = read_contact(contact);
    if ContactLaw::from_parts(n, t, e, c).step(&p, &k, &mut *state, &mut *force) {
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

export! {
    guarded fn dc_law_evaluate_batch(
        law: *const dc_law,
        n: usize,
        pairs: *const dc_pair,
        pair_per_contact: usize,
        contacts: *const dc_contact,
        states: *mut dc_contact_state,
        forces: *mut dc_force,
        n_done: *mut usize,
        err: *mut dc_error
    ) [err] {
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
    }
}
