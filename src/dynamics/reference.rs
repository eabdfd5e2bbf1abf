//! Reference solver: the head-on collision integrated to near machine
//! precision in normalised units (see [`super`]); `demcontact_analysis::collision::reference`
//! scales it to SI.
//!
//! # Method
//! Gragg–Bulirsch–Stoer extrapolation (order up to 20, relative tolerance 3e-15; see
//! `ode.rs`) with event location by re-integration (no interpolation error):
//! force zero (F falling through 0: force-criterion end, start of attraction),
//! force rising through 0 (end of attraction), ξ' = 0 (largest overlap),
//! dφ/dτ = 0 (peak force), ξ = 0 (overlap-criterion end).
//!
//! # The non-smooth ends of Hertz and Tsuji
//! φ = ξ^{3/2} (+ α ξ^{1/4} ξ') is not smooth at ξ = 0 (all derivatives of
//! ξ^{1/4} blow up), so no high-order method converges at its order near
//! touch and near the overlap-criterion end. There the solver changes the
//! independent variable to s with ξ = s⁴ (so ξ^{1/4} = s, ξ^{3/2} = s⁶):
//! dτ/ds = 4s³/ξ', dξ'/ds = −4s³ φ(s⁴, ξ')/ξ', which is smooth (polynomial in
//! s) as long as ξ' is away from 0. Phases:
//! 1. start, s from 0 until ξ = 1/2 or ξ' = 1/2 (whichever first);
//! 2. time τ, until ξ falls below half its value at the switch (after the
//!    largest overlap), or the force criterion ends the contact;
//! 3. s from s_exit down to 0 (ξ = 0: overlap-criterion end).
//!    The linear model is smooth and uses phase 2 only.
//!
//! The phase sequence is `phase::run_phases`, shared with the RK4 solver; this
//! solver's phases (`ReferencePhases`) run GBS through one phase runner (in
//! `solve_inner`), with the phase's variable, events and end from `phase.rs`.
//!
//! # Sticking
//! Under the overlap criterion an overdamped contact never reaches ξ = 0
//! (linear a ≥ 1, Tsuji α ≥ √5, Hertz with b ≥ b* ≈ 1.12799): the bodies
//! creep together towards ξ = 0, a stiff problem for any explicit method.
//!
//! Attraction in a sticking contact. On the way out (ξ' < 0) the set
//! {ξ' < 0, φ < 0} is never left while ξ > 0: at φ = 0, dφ/dτ is 1·ξ'
//! (linear), (3/2) ξ^{1/2} ξ' (Hertz), −(5/4) ξ^{7/4}/α (Tsuji), all < 0, and
//! ξ' cannot reach 0 with φ < 0 (there φ = spring > 0). So once the force
//! has fallen through 0 (at τ_f, the force-criterion release) it stays
//! attractive for ever, and since ξ' → 0 the attractive impulse is exactly
//! ∫_{τ_f}^∞ −φ dτ = ξ'(∞) − ξ'(τ_f) = |ξ'(τ_f)|: all the rebound momentum
//! left at the force zero (m* v0 e_force in SI, e_force the force-criterion
//! restitution at the same damping) is removed by attraction, over an
//! infinite attractive duration (ξ only tends to 0). For the linear model with
//! a > 1 this is the closed form ξ = e^{−aτ} sinh(Wτ)/W (tests).
//!
//! The solver therefore integrates past the force zero, and stops as soon as
//! the force is attractive and the state lies in an invariant region from
//! which ξ = 0 cannot be reached ([`Model::sticks`], a rigorous
//! certificate): e = 0, `separated = false`, contact time and attractive
//! duration ∞, attractive impulse |ξ'(τ_f)|, final overlap 0 (the limit).
//! With a history it continues further, until ξ ≤ 1e-3 of the largest
//! overlap or τ = 20 (whichever first), so that the creeping tail can be drawn. As a fallback the
//! energy E = ξ'²/2 + U(ξ) never increases
//! (dE/dτ = −(dashpot) ξ'² ≤ 0), and every later speed is at most sqrt(2E); so
//! once sqrt(2E) < 1.5e-15 the solver also stops with e = 0 (error < 1.5e-15,
//! also in the attractive impulse). Under the force
//! criterion F always returns to 0 (at the extremum of ξ' on the way back),
//! so every force-criterion contact separates.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::ode::{integrate, Gbs, State, Stop};
use super::phase::{force_event, run_phases, End, Event, Phases, Rhs, Variable};
use super::{Outcome, Sample, Tally};
use crate::error::{non_negative, Error, Result};
use crate::model::{Model, Separation};

/// Energy below which a creeping overlap-criterion contact is declared stuck
/// (final speed ≤ sqrt(2E) ≈ 1.4e-15 v0).
const STICK_ENERGY: f64 = 1e-30;
/// ξ and ξ' at which the start phase switches from s to τ.
const SWITCH: f64 = 0.5;
/// Normalised time after which integration gives up (never reached in practice).
const T_END: f64 = 1e15;
/// A sticking contact's history runs until ξ ≤ this fraction of the largest
/// overlap, or until τ = [`HISTORY_TAIL_TIME`], whichever comes first.
const HISTORY_TAIL: f64 = 1e-3;
/// Normalised time that ends a sticking contact's history (bounds the cost of
/// the stiff creeping tail: ~a² steps to reach ξ ≤ 1e-3 ξ_max for large a).
const HISTORY_TAIL_TIME: f64 = 20.0;

/// Restitution of the normalised Hertz spring with a constant dashpot,
/// ξ'' + b ξ' + ξ^{3/2} = 0, ξ(0) = 0, ξ'(0) = 1 (b = q t0/m*), for the
/// given separation criterion. No closed form exists; accuracy ~1e-14
/// (checked against the Tsuji/linear closed forms with the same solver).
pub fn hertz_dashpot_restitution(b: f64, separation: Separation) -> Result<f64> {
    let b = non_negative("damping", b)?;
    restitution_normalised(Model::Hertz { b }, separation)
}

struct Tracker {
    model: Model,
    tally: Tally,
    record: Option<Vec<(Variable, f64, State)>>,
}

impl Tracker {
    fn see(&mut self, t: f64, xi: f64, v: f64) {
        let phi = self.model.force(xi, v);
        let tally = &mut self.tally;
        if phi > tally.peak {
            tally.peak = phi;
            tally.peak_t = t;
        }
        if xi > tally.max_x {
            tally.max_x = xi;
        }
    }
}

/// Reference solution in normalised units; `samples > 0` adds a history of at
/// least that many points.
pub fn solve_normalised(model: Model, separation: Separation, samples: usize) -> Result<Outcome> {
    solve_inner(model, separation, samples, SWITCH, false).map_err(|e| named(model, e))
}

/// A solver failure names the model and its damping (the input at fault).
fn named(model: Model, e: Error) -> Error {
    match e {
        Error::NoSolution(m) if !m.contains("(normalised)") => Error::NoSolution(format!(
            "{m} (the {} model with damping {} = {:e}, normalised)",
            model.normal_model().name(),
            model.normal_model().damping_symbol(),
            model.damping()
        )),
        e => e,
    }
}

/// The restitution alone (normalised), as fast as the solver can certify it:
/// under the overlap criterion a sticking contact stops as soon as its state
/// is in the invariant region of [`Model::sticks`], without waiting for the
/// force zero (so the attractive impulse of the outcome is not computed).
/// What calibration runs on.
pub fn restitution_normalised(model: Model, separation: Separation) -> Result<f64> {
    Ok(solve_inner(model, separation, 0, SWITCH, true)
        .map_err(|e| named(model, e))?
        .restitution)
}

/// Work limit of one reference solve: accepted and rejected GBS steps over
/// all phases. A normal collision takes a few hundred; a contact whose time
/// scales are far apart (heavy overdamping) would need ever more, and ends
/// with an error instead (every call returns in bounded time).
const MAX_TOTAL_STEPS: u64 = 400_000;
/// Limit on the integration restarts (events) of one solve: a force that
/// stays within round-off of zero could otherwise fire events without end.
const MAX_EVENTS: u32 = 10_000;

/// Events after which the sticking certificate alone ends a run: in a
/// creeping contact whose force is within round-off of zero (heavy
/// overdamping: φ = ξ^{3/2} + b ξ' with both terms ≫ φ), the sign of φ is
/// noise and the attraction events fire and clear without end. The
/// attractive impulse is then the (round-off small) momentum left at the stop.
const CHATTER_EVENTS: u32 = 64;

/// The error when a solve exceeds its work limits.
fn too_much_work(model: Model, what: &str) -> Error {
    Error::NoSolution(format!(
        "reference solver: {what} for the {} model with damping {} = {:e} (normalised); \
         the contact's time scales are too far apart for the reference solver",
        model.normal_model().name(),
        model.normal_model().damping_symbol(),
        model.damping()
    ))
}

/// [`solve_normalised`] with the s ↔ τ switch at ξ = `switch` or ξ' = `switch`;
/// `restitution_only`: see [`restitution_normalised`].
fn solve_inner(
    model: Model,
    separation: Separation,
    samples: usize,
    switch: f64,
    restitution_only: bool,
) -> Result<Outcome> {
    model.normal_model().check_damping(separation, model.damping())?;
    let events = std::cell::Cell::new(0u32);
    // Counts the work of each integration call against the limits.
    let budget = |steps: u64| -> Result<()> {
        events.set(events.get() + 1);
        if steps > MAX_TOTAL_STEPS {
            return Err(too_much_work(model, &format!("more than {MAX_TOTAL_STEPS} steps")));
        }
        if events.get() > MAX_EVENTS {
            return Err(too_much_work(model, &format!("more than {MAX_EVENTS} events")));
        }
        Ok(())
    };
    let gbs = Gbs::default();
    let rhs = Rhs { model };
    let mut tr = Tracker {
        model,
        tally: Tally::new(f64::NEG_INFINITY),
        record: if samples > 0 { Some(Vec::new()) } else { None },
    };
    tr.see(0.0, 0.0, 1.0);
    let overlap = separation == Separation::Overlap;
    let want = tr.record.is_some();
    // Stuck: certificate once the force is attractive (and, with a history,
    // once ξ ≤ `tail` or τ ≥ HISTORY_TAIL_TIME), or the energy fallback.
    let stuck = |t: f64, xi: f64, v: f64, attracting: bool, tail: f64| {
        overlap
            && v < 0.0
            && (((attracting || restitution_only || events.get() > CHATTER_EVENTS)
                && (xi <= tail || t >= HISTORY_TAIL_TIME)
                && model.sticks(xi, v))
                || 0.5 * v * v + model.energy(xi) < STICK_ENERGY)
    };
    let tail = |tr: &Tracker| {
        if want {
            HISTORY_TAIL * tr.tally.max_x
        } else {
            f64::INFINITY
        }
    };

    // The outcome of a run that ended with `end`.
    let finish = |mut tr: Tracker, end: End| -> Result<Outcome> {
        let (t, xi, v, separated) = match end {
            End::Separated(t, xi, v) => (t, xi, v, true),
            End::Stuck(t, xi, v) => (t, xi, v, false),
            End::Switch(..) => return Err(Error::NoSolution("the contact neither ended nor stuck".into())),
        };
        let o = Outcome::of_run("reference", model, separation, tr.tally, t, xi, v, separated);
        Ok(with_history(o, rhs, &gbs, tr.record.take(), samples))
    };

    // One phase (the phase runner of this solver): GBS in `var` from (x0, y0)
    // towards x_end with the phase's events, until a force event ends the
    // contact, the bodies stick, the switch fires, or x_end is reached (then
    // `at_end`).
    let run = |var: Variable,
               events: &[Event],
               switch: &dyn Fn(f64, &State) -> f64,
               (x0, y0): (f64, State),
               x_end: f64,
               h0: f64,
               at_end: AtEnd|
     -> Result<End> {
        let mut buf: Vec<(f64, State)> = Vec::new();
        if want {
            buf.push((x0, y0));
        }
        let flush = |tr: &mut Tracker, buf: &mut Vec<(f64, State)>| {
            if let Some(r) = tr.record.as_mut() {
                r.extend(buf.drain(..).map(|(x, y)| (var, x, y)));
            }
        };
        let f = |x: f64, y: &State| var.f(&rhs, x, y);
        let g = |i: usize, x: f64, y: &State| events[i].g(&rhs, var, x, y, switch);
        let (mut x, mut y, mut h) = (x0, y0, h0);
        loop {
            let (attracting, tl) = (tr.tally.attraction.is_some(), tail(&tr));
            let stop = |x: f64, y: &State| {
                let (t, xi, v) = var.physical(x, y);
                stuck(t, xi, v, attracting, tl)
            };
            let r = integrate(
                &gbs,
                &f,
                x,
                y,
                x_end,
                h,
                &g,
                events.len(),
                &stop,
                want.then_some(&mut buf),
            )?;
            tr.tally.steps += r.steps as u64;
            budget(tr.tally.steps)?;
            x = r.t;
            y = r.y;
            h = r.h;
            let (t, xi, v) = var.physical(x, &y);
            tr.see(t, xi, v);
            let end = match r.stop {
                Stop::Event(_) => {
                    let fired = |e: Event| events.iter().position(|&x| x == e).is_some_and(|i| r.has_fired(i));
                    let mut end = None;
                    for e in Event::ALL.into_iter().filter(|&e| fired(e)) {
                        end = match e {
                            Event::Switch => Some(End::Switch(x, y)),
                            _ => force_event(&mut tr.tally, overlap, e, t, xi, v),
                        };
                        if end.is_some() {
                            break;
                        }
                    }
                    // Events end a step before the stop test: check it here too
                    // (a force within round-off of zero fires one every step).
                    end.or_else(|| {
                        stuck(t, xi, v, tr.tally.attraction.is_some(), tail(&tr)).then_some(End::Stuck(t, xi, v))
                    })
                }
                Stop::Predicate => Some(End::Stuck(t, xi, v)),
                Stop::End => Some(match at_end {
                    AtEnd::Switch => End::Switch(x, y),
                    AtEnd::Separated => End::Separated(t, xi, v),
                    AtEnd::Fail => {
                        return Err(Error::NoSolution(format!(
                            "reference solver: no separation before normalised time {T_END:e}"
                        )))
                    }
                }),
            };
            if let Some(end) = end {
                flush(&mut tr, &mut buf);
                return Ok(end);
            }
        }
    };
    let end = run_phases(model, &mut ReferencePhases { run, switch })?;
    finish(tr, end)
}

/// The reference solver's phases ([`Phases`]): `run` is `solve_inner`'s phase
/// runner (GBS in a variable with a phase's events, its switch function,
/// start, interval end, first step and the meaning of reaching that end).
struct ReferencePhases<R> {
    run: R,
    /// ξ and ξ' at which the start phase switches to time.
    switch: f64,
}

impl<R> Phases for ReferencePhases<R>
where
    R: FnMut(Variable, &[Event], &dyn Fn(f64, &State) -> f64, (f64, State), f64, f64, AtEnd) -> Result<End>,
{
    /// s from 0 until ξ' = `switch` (the switch event) or ξ = `switch` (the
    /// end of the interval, s = switch^{1/4}).
    fn start(&mut self) -> Result<End> {
        let switch = self.switch;
        let sw = move |_: f64, y: &State| y[1] - switch;
        let s_end = switch.sqrt().sqrt();
        (self.run)(
            Variable::S,
            &[Event::Switch, Event::PeakForce],
            &sw,
            (0.0, [0.0, 1.0]),
            s_end,
            0.05,
            AtEnd::Switch,
        )
    }

    fn time(&mut self, t: f64, y: State, xi_exit: f64) -> Result<End> {
        let exit = move |_: f64, y: &State| y[0] - xi_exit;
        (self.run)(
            Variable::T,
            &[
                Event::ForceFalls,
                Event::MaxOverlap,
                Event::PeakForce,
                Event::ForceRises,
                Event::Switch,
            ],
            &exit,
            (t, y),
            T_END,
            0.1,
            AtEnd::Fail,
        )
    }

    fn exit(&mut self, s_exit: f64, t: f64, v: f64) -> Result<End> {
        let never = |_: f64, _: &State| 1.0;
        (self.run)(
            Variable::S,
            &[Event::ForceFalls, Event::PeakForce, Event::ForceRises],
            &never,
            (s_exit, [t, v]),
            0.0,
            -0.1 * s_exit,
            AtEnd::Separated,
        )
    }
}

/// What the end of a phase's interval means.
#[derive(Clone, Copy)]
enum AtEnd {
    /// On to the next phase (the start phase at s_sw).
    Switch,
    /// The contact is over (the exit phase at s = 0).
    Separated,
    /// The contact did not end (the time phase at [`T_END`]).
    Fail,
}

/// Fills the history: every accepted step end, each interval subdivided by
/// fresh GBS steps so that there are at least `samples` points.
fn with_history(
    mut o: Outcome,
    rhs: Rhs,
    gbs: &Gbs,
    record: Option<Vec<(Variable, f64, State)>>,
    samples: usize,
) -> Outcome {
    let Some(rec) = record else { return o };
    let m = samples.div_ceil(rec.len().max(1)) + 1;
    let mut out = Vec::with_capacity(rec.len() * m);
    let mut push = |var: Variable, x: f64, y: &State| {
        let (t, xi, v) = var.physical(x, y);
        out.push(Sample {
            t,
            overlap: xi,
            overlap_rate: v,
            normal_force: rhs.model.force(xi, v),
        });
    };
    for w in rec.windows(2) {
        let (p0, x0, y0) = w[0];
        let (p1, x1, _) = w[1];
        push(p0, x0, &y0);
        if p0 != p1 || x1 == x0 {
            continue;
        }
        for j in 1..m {
            let dx = (x1 - x0) * j as f64 / m as f64;
            let y = match p0 {
                Variable::T => gbs.step_exact(&|_t: f64, y: &State| rhs.f_t(y), x0, &y0, dx),
                Variable::S => gbs.step_exact(&|s: f64, y: &State| rhs.f_s(s, y), x0, &y0, dx),
            };
            if let Ok(y) = y {
                push(p0, x0 + dx, &y);
            }
        }
    }
    if let Some(&(p, x, y)) = rec.last() {
        push(p, x, &y);
    }
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    out.dedup_by(|a, b| a.t == b.t);
    o.history = Some(out);
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The result must not depend on where the solver switches between the
    /// s and τ formulations: an independent check of the Hertz/Tsuji phases
    /// at the 1e-13 level (different step sequences and event phases).
    #[test]
    fn switch_point_does_not_matter() {
        for model in [
            Model::Hertz { b: 0.0 },
            Model::Hertz { b: 0.4 },
            Model::Hertz { b: 1.0 },
            Model::Tsuji { alpha: 0.8 },
        ] {
            for sep in [Separation::Overlap, Separation::Force] {
                let a = solve_inner(model, sep, 0, 0.5, false).unwrap();
                for sw in [0.2, 0.8] {
                    let b = solve_inner(model, sep, 0, sw, false).unwrap();
                    let (de, dt, dp) = (
                        (a.restitution - b.restitution).abs(),
                        (a.contact_time - b.contact_time).abs() / a.contact_time,
                        (a.peak_force - b.peak_force).abs() / a.peak_force,
                    );
                    // The end time is conditioned by the exit speed e (a state error ε
                    // moves it by ε/e).
                    assert!(
                        de < 3e-14 && dt < 3e-14 / a.restitution.min(1.0) && dp < 1e-13,
                        "{model:?} {sep:?} {sw}: {de:e} {dt:e} {dp:e}"
                    );
                }
            }
        }
    }

    #[test]
    fn history_is_consistent() {
        let o = solve_normalised(Model::Tsuji { alpha: 1.0 }, Separation::Overlap, 400).unwrap();
        let h = o.history.as_ref().unwrap();
        assert!(h.len() >= 400, "{}", h.len());
        assert!(h.windows(2).all(|w| w[1].t > w[0].t));
        assert_eq!(h[0].t, 0.0);
        assert!((h.last().unwrap().t - o.contact_time).abs() < 1e-15 * o.contact_time);
        let peak = h.iter().map(|p| p.normal_force).fold(f64::MIN, f64::max);
        assert!(peak <= o.peak_force * (1.0 + 1e-14) && peak > 0.99 * o.peak_force);
        // Attractive force appears before the end under the overlap criterion.
        assert!(h.iter().any(|p| p.normal_force < 0.0));
    }
}
