//! Reference solver: the head-on collision integrated to near machine
//! precision in normalised units (see [`super`]), then scaled to SI.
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
use super::{Collision, Criterion, Model, Outcome, Sample, Tally};
use crate::error::{non_negative, Error, Result};
use crate::law::Separation;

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

/// Restitution of the normalised Hertz spring with a constant dashpot,
/// ξ'' + b ξ' + ξ^{3/2} = 0, ξ(0) = 0, ξ'(0) = 1 (b = q t0/m*), for the
/// given separation criterion. No closed form exists; accuracy ~1e-14
/// (checked against the Tsuji/linear closed forms with the same solver).
pub fn hertz_dashpot_restitution(b: f64, separation: Separation) -> Result<f64> {
    let b = non_negative("damping", b)?;
    Ok(solve_normalised(Model::Hertz { b }, separation.into(), 0)?.restitution)
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// s-variable, state (τ, ξ').
    S,
    /// time, state (ξ, ξ').
    T,
}

/// (τ, ξ, ξ') of a phase point.
fn physical(phase: Phase, x: f64, y: &State) -> (f64, f64, f64) {
    match phase {
        Phase::T => (x, y[0], y[1]),
        Phase::S => (y[0], (x * x) * (x * x), y[1]),
    }
}

struct Tracker {
    model: Model,
    tally: Tally,
    record: Option<Vec<(Phase, f64, State)>>,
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

/// Normalised right-hand sides and force derivatives of a model.
#[derive(Clone, Copy)]
pub(crate) struct Rhs {
    pub(crate) model: Model,
}

impl Rhs {
    /// φ in the time phase (unclamped for the linear model, which may be
    /// evaluated at slightly negative ξ inside a step).
    #[inline]
    pub(crate) fn phi_t(&self, y: &State) -> f64 {
        match self.model {
            Model::Linear { a } => y[0] + 2.0 * a * y[1],
            m => m.force(y[0], y[1]),
        }
    }
    #[inline]
    pub(crate) fn f_t(&self, y: &State) -> State {
        [y[1], -self.phi_t(y)]
    }
    /// dφ/dτ in the time phase.
    #[inline]
    pub(crate) fn dphi_t(&self, y: &State) -> f64 {
        let (x, v) = (y[0].max(0.0), y[1]);
        let phi = self.phi_t(y);
        match self.model {
            Model::Linear { a } => v - 2.0 * a * phi,
            Model::Hertz { b } => 1.5 * x.sqrt() * v - b * phi,
            Model::Tsuji { alpha } => {
                let q = x.sqrt().sqrt();
                1.5 * x.sqrt() * v + alpha * (0.25 * v * v / (q * q * q) - q * phi)
            }
        }
    }
    /// φ at ξ = s⁴.
    #[inline]
    pub(crate) fn phi_s(&self, s: f64, v: f64) -> f64 {
        let s2 = s * s;
        let s6 = s2 * s2 * s2;
        match self.model {
            Model::Linear { a } => s2 * s2 + 2.0 * a * v,
            Model::Hertz { b } => s6 + b * v,
            Model::Tsuji { alpha } => s6 + alpha * s * v,
        }
    }
    #[inline]
    pub(crate) fn f_s(&self, s: f64, y: &State) -> State {
        let w = 4.0 * s * s * s / y[1];
        [w, -w * self.phi_s(s, y[1])]
    }
    /// A positive multiple of dφ/dτ at ξ = s⁴ (s³ dφ/dτ for Tsuji, smooth at s = 0).
    #[inline]
    pub(crate) fn dphi_s(&self, s: f64, v: f64) -> f64 {
        let phi = self.phi_s(s, v);
        let s2 = s * s;
        match self.model {
            Model::Linear { a } => v - 2.0 * a * phi,
            Model::Hertz { b } => 1.5 * s2 * v - b * phi,
            Model::Tsuji { alpha } => 1.5 * s2 * s2 * s * v + alpha * (0.25 * v * v - s2 * s2 * phi),
        }
    }
}

/// Reference solution in normalised units; `samples > 0` adds a history of at
/// least that many points.
pub fn solve_normalised(model: Model, separation: Criterion, samples: usize) -> Result<Outcome> {
    solve_inner(model, separation, samples, SWITCH)
}

/// [`solve_normalised`] with the s ↔ τ switch at ξ = `switch` or ξ' = `switch`.
fn solve_inner(model: Model, separation: Criterion, samples: usize, switch: f64) -> Result<Outcome> {
    let d = model.damping();
    if !(d.is_finite() && d >= 0.0) {
        return Err(Error::invalid("damping", d, "[0, inf)"));
    }
    let gbs = Gbs::default();
    let rhs = Rhs { model };
    let mut tr = Tracker {
        model,
        tally: Tally::new(f64::NEG_INFINITY),
        record: if samples > 0 { Some(Vec::new()) } else { None },
    };
    tr.see(0.0, 0.0, 1.0);
    let overlap = separation == Criterion::Overlap;
    let want = tr.record.is_some();
    // Stuck: certificate once the force is attractive (and, with a history,
    // once ξ ≤ `tail` or τ ≥ HISTORY_TAIL_TIME), or the energy fallback.
    let stuck = |t: f64, xi: f64, v: f64, attracting: bool, tail: f64| {
        overlap
            && v < 0.0
            && ((attracting && (xi <= tail || t >= HISTORY_TAIL_TIME) && model.sticks(xi, v))
                || 0.5 * v * v + model.energy(xi) < STICK_ENERGY)
    };
    let tail = |tr: &Tracker| {
        if want {
            HISTORY_TAIL * tr.tally.max_x
        } else {
            f64::INFINITY
        }
    };

    let mut rec_t: Vec<(f64, State)> = Vec::new();
    let mut rec_s: Vec<(f64, State)> = Vec::new();
    macro_rules! flush {
        ($phase:expr, $buf:ident) => {
            if let Some(r) = tr.record.as_mut() {
                for (x, y) in $buf.drain(..) {
                    r.push(($phase, x, y));
                }
            }
        };
    }

    // ---- Phase 1: start in s (Hertz, Tsuji) ----
    let (mut t, mut y, xi_switch) = match model {
        Model::Linear { .. } => (0.0, [0.0, 1.0], 0.0),
        _ => {
            let s_end = switch.sqrt().sqrt();
            let f = |s: f64, y: &State| rhs.f_s(s, y);
            let g = |i: usize, s: f64, y: &State| match i {
                0 => y[1] - switch,
                _ => rhs.dphi_s(s, y[1]),
            };
            let mut s = 0.0;
            let mut ys: State = [0.0, 1.0];
            let mut h = 0.05;
            if want {
                rec_s.push((s, ys));
            }
            loop {
                let r = integrate(
                    &gbs,
                    &f,
                    s,
                    ys,
                    s_end,
                    h,
                    &g,
                    2,
                    &|_, _| false,
                    want.then_some(&mut rec_s),
                )?;
                tr.tally.steps += r.steps as u64;
                s = r.t;
                ys = r.y;
                h = r.h;
                let (tt, xi, v) = physical(Phase::S, s, &ys);
                tr.see(tt, xi, v);
                match r.stop {
                    Stop::Event(_) if r.fired & 1 == 0 => continue,
                    _ => break,
                }
            }
            flush!(Phase::S, rec_s);
            let (tt, xi, v) = physical(Phase::S, s, &ys);
            (tt, [xi, v], xi)
        }
    };

    // ---- Phase 2: time ----
    let linear = matches!(model, Model::Linear { .. });
    let xi_exit = 0.5 * xi_switch;
    let f = |_t: f64, y: &State| rhs.f_t(y);
    let g = |i: usize, _t: f64, y: &State| match i {
        0 => rhs.phi_t(y),
        1 => y[1],
        2 => rhs.dphi_t(y),
        3 => -rhs.phi_t(y),
        _ => y[0] - xi_exit,
    };
    let mut h = 0.1;
    if want {
        rec_t.push((t, y));
    }
    let finish = |tr: &Tracker, t: f64, xi: f64, v: f64, separated: bool| -> Outcome {
        Outcome::of_run("reference", model, separation, tr.tally, t, xi, v, separated)
    };
    let (t_exit, y_exit) = loop {
        let (attracting, tl) = (tr.tally.attraction.is_some(), tail(&tr));
        let r = integrate(
            &gbs,
            &f,
            t,
            y,
            T_END,
            h,
            &g,
            5,
            &|t, y: &State| stuck(t, y[0], y[1], attracting, tl),
            want.then_some(&mut rec_t),
        )?;
        tr.tally.steps += r.steps as u64;
        t = r.t;
        y = r.y;
        h = r.h;
        tr.see(t, y[0], y[1]);
        match r.stop {
            Stop::Event(_) => {
                if r.fired & 1 != 0 {
                    if overlap {
                        tr.tally.attraction_starts(t, y[1]);
                    } else {
                        flush!(Phase::T, rec_t);
                        let o = finish(&tr, t, y[0], y[1], true);
                        return Ok(with_history(o, rhs, &gbs, tr.record.take(), samples));
                    }
                }
                if r.fired & 8 != 0 {
                    tr.tally.attraction_ends(t, y[1]);
                }
                if r.fired & 16 != 0 {
                    if linear {
                        // ξ = 0: the overlap-criterion end (the force criterion
                        // ended earlier, at φ = 0 ≤ ξ).
                        flush!(Phase::T, rec_t);
                        let o = finish(&tr, t, 0.0, y[1], true);
                        return Ok(with_history(o, rhs, &gbs, tr.record.take(), samples));
                    }
                    break (t, y);
                }
            }
            Stop::Predicate => {
                flush!(Phase::T, rec_t);
                let o = finish(&tr, t, y[0], y[1], false);
                return Ok(with_history(o, rhs, &gbs, tr.record.take(), samples));
            }
            Stop::End => {
                return Err(Error::NoSolution(format!(
                    "reference solver: no separation before normalised time {T_END:e}"
                )))
            }
        }
    };
    flush!(Phase::T, rec_t);

    // ---- Phase 3: exit in s, from s_exit down to 0 ----
    let s_exit = y_exit[0].sqrt().sqrt();
    let f = |s: f64, y: &State| rhs.f_s(s, y);
    let g = |i: usize, s: f64, y: &State| match i {
        0 => rhs.phi_s(s, y[1]),
        1 => rhs.dphi_s(s, y[1]),
        _ => -rhs.phi_s(s, y[1]),
    };
    let mut s = s_exit;
    let mut ys: State = [t_exit, y_exit[1]];
    let mut h = -0.1 * s_exit;
    if want {
        rec_s.push((s, ys));
    }
    loop {
        let (attracting, tl) = (tr.tally.attraction.is_some(), tail(&tr));
        let stuck_s = |s: f64, y: &State| {
            let s2 = s * s;
            stuck(y[0], s2 * s2, y[1], attracting, tl)
        };
        let r = integrate(&gbs, &f, s, ys, 0.0, h, &g, 3, &stuck_s, want.then_some(&mut rec_s))?;
        tr.tally.steps += r.steps as u64;
        s = r.t;
        ys = r.y;
        h = r.h;
        let (tt, xi, v) = physical(Phase::S, s, &ys);
        tr.see(tt, xi, v);
        match r.stop {
            Stop::Event(_) => {
                if r.fired & 1 != 0 {
                    if overlap {
                        tr.tally.attraction_starts(tt, v);
                    } else {
                        break;
                    }
                }
                if r.fired & 4 != 0 {
                    tr.tally.attraction_ends(tt, v);
                }
            }
            Stop::End => break,
            Stop::Predicate => {
                flush!(Phase::S, rec_s);
                let o = finish(&tr, tt, xi, v, false);
                return Ok(with_history(o, rhs, &gbs, tr.record.take(), samples));
            }
        }
    }
    flush!(Phase::S, rec_s);
    let (tt, xi, v) = physical(Phase::S, s, &ys);
    let o = finish(&tr, tt, xi, v, true);
    Ok(with_history(o, rhs, &gbs, tr.record.take(), samples))
}

/// Fills the history: every accepted step end, each interval subdivided by
/// fresh GBS steps so that there are at least `samples` points.
fn with_history(
    mut o: Outcome,
    rhs: Rhs,
    gbs: &Gbs,
    record: Option<Vec<(Phase, f64, State)>>,
    samples: usize,
) -> Outcome {
    let Some(rec) = record else { return o };
    let m = samples.div_ceil(rec.len().max(1)) + 1;
    let mut out = Vec::with_capacity(rec.len() * m);
    let mut push = |phase: Phase, x: f64, y: &State| {
        let (t, xi, v) = physical(phase, x, y);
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
                Phase::T => gbs.step_exact(&|_t: f64, y: &State| rhs.f_t(y), x0, &y0, dx),
                Phase::S => gbs.step_exact(&|s: f64, y: &State| rhs.f_s(s, y), x0, &y0, dx),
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
            for sep in [Criterion::Overlap, Criterion::Force] {
                let a = solve_inner(model, sep, 0, 0.5).unwrap();
                for sw in [0.2, 0.8] {
                    let b = solve_inner(model, sep, 0, sw).unwrap();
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
        let o = solve_normalised(Model::Tsuji { alpha: 1.0 }, Criterion::Overlap, 400).unwrap();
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
