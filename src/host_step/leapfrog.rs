//! Fixed-step collision integrators, without the dt advice of a refused run
//! (which `demcontact_analysis::collision::fixed_step` adds on top).
//!
//! # The host scheme ([`solve_unadvised`])
//! Exactly what LIGGGHTS (`fix nve/sphere`) and YADE (`NewtonIntegrator`) do
//! for one pair: velocity Verlet / leapfrog in which the force of step n is
//! evaluated once, from the position x_n and the *half-step* velocity
//! v_{n−1/2} (the velocity the host holds when its pair loop runs), through the
//! same [`Law::evaluate`](crate::law::Law::evaluate) (3D, host-owned
//! [`ContactState`]) the hosts call:
//!
//! ```text
//! F_n       = F(δ_n, δ'_{n−1/2})     only when δ_n > 0 (the host's neighbour test)
//! δ'_{n+1/2} = δ'_{n−1/2} − dt F_n / m*
//! δ_{n+1}   = δ_n + dt δ'_{n+1/2}
//! ```
//! starting from a gap g0 ≥ 0 (δ_0 = −g0) with δ'_{−1/2} = v0. Contact end is
//! checked once per step: the collision is over at the first step with
//! δ_n ≤ 0 after the touch (the host drops the pair; under the force
//! criterion the law has already released it and no force acted since). Then
//! e = −δ'_{n−1/2}/v0. The contact time is the number of steps on which the
//! law reported an engaged contact, times dt (what a host user counts).
//! Times are measured from the exact touch time g0/v0.
//!
//! # Sticking (overlap criterion, overdamped)
//! A host would step such a pair for ever while δ creeps to 0. The scheme
//! stops at the first step with an attractive force (F_n < 0, i.e. past the
//! force zero) at which the continuous-time certificate
//! [`Model::sticks`](super::Model::sticks) holds for the discrete state, or once sqrt(δ'² + 2U) < 1e-12 v0,
//! and reports what the host would see in the end: e = 0, contact time and
//! attractive duration ∞, final overlap 0 (the limit), and the attractive
//! impulse so far plus the momentum still left, m*|δ'_{n+1/2}| (the sum of
//! all later attractive impulses, since δ' → 0). That remainder is exact
//! when the later discrete forces stay attractive, as they do for the
//! continuous flow (reference solver, "Sticking") and, for the linear law, when
//! both eigenvalues of the step are positive (dt < t0/(2a)); the tests
//! continue the recurrence by hand to check it.
//!
//! # Stability of the host scheme
//! For ξ'' + 2a ξ' + ξ = 0 (normalised, h = dt/t0) one step maps
//! (ξ_n, ξ'_{n−1/2}) with the matrix [[1 − h², h(1 − 2ah)], [−h, 1 − 2ah]]:
//! characteristic polynomial z² − (2 − h² − 2ah) z + (1 − 2ah). The Jury
//! conditions give |1 − 2ah| < 1 ⇔ h < 1/a, and 2 − h² − 2ah > −(2 − 2ah)
//! ⇔ h² + 4ah − 4 < 0 ⇔ h < 2(sqrt(1 + a²) − a). The second is always the
//! smaller, so the scheme is stable iff
//!
//! ```text
//! dt < 2 t0 (sqrt(1 + a²) − a) = 2 / (sqrt(k/m* + (q/2m*)²) + q/2m*)
//! ```
//!
//! (a = 0: the classical dt < 2 sqrt(m*/k); a ≫ 1: dt < t0/a = m*/q, the
//! explicit-dashpot limit). The force criterion's clamp changes nothing
//! before the release, and after it the pair flies apart force-free
//! (docs/physics.md, "Separation"), so the limit holds for both criteria.
//! For Hertz and Tsuji the same bound is applied with the tangent stiffness
//! 3/2 k δ^{1/2} and the dashpot viscosity at the largest overlap the
//! scheme visits: the elastic maximum, or the first two force evaluations
//! once v0 dt is comparable to it. This is
//! [`Law::stable_timestep`](crate::law::Law::stable_timestep) (docs there),
//! which [`solve_unadvised`] checks before it starts: dt ≥ limit is refused with
//! [`Error::Unstable`] "it must be below <limit>", the number checked.
//!
//! # Energy: what a run may gain
//! Stability is about the growth of errors over many steps; a collision
//! near the limit is over in two or three steps, where the scheme can be
//! stable and still create energy. By hand (tests/solver_fixed_step.rs,
//! `damped_runs_gain_energy_below_the_stability_limit`; touch phases sampled,
//! dt in steps of 1/2000 of the limit) a damped law's e first exceeds 1 at
//! 0.53 of the limit for linear a = 0.05, 0.75 (a = 0.2), 0.82 (a = 0.57),
//! 0.9905 (a = 5) and 0.9995 (a = 20), and at 0.91 for Tsuji with
//! α = 0.5708 (e = 0.5, force criterion). Strong damping: the first gain is
//! the one-step exit: the first evaluation at δ_1 = v0 dt (touch on a step
//! boundary) leaves δ'_{3/2} = v0 (1 − h(h + 2a)), so e = h(h + 2a) − 1 > 1
//! for h > sqrt(a² + 2) − a. Tsuji at 0.9 of the former limit
//! J(x_el) = 1.2676 t0 likewise has one force evaluation,
//! φ(1.1408, 1) = 1.8085, and leaves with e = 1.1408 · 1.8085 − 1 = 1.063.
//! Weak damping: the gain starts where the leapfrog's energy band (below:
//! e up to (1 − (ω dt/2)²)^{−1/2} ≈ 1 + (ω dt)²/8) exceeds the loss
//! 1 − e ≈ πa, dt ≈ sqrt(8πa) t0 (measured 0.051 t0 for a = 1e-4, 0.160 t0
//! for 1e-3). So every run is checked:
//!
//! - Elastic linear spring, exactly: the scheme conserves
//!   E_n = ½ m* δ'_{n−1/2} δ'_{n+1/2} + ½ k δ_n², and with the synchronous
//!   rate v̄_n = (δ'_{n−1/2} + δ'_{n+1/2})/2,
//!   E_n = ½ m* v̄_n² + ½ k δ_n² (1 − q), q = (ω dt/2)², ω² = k/m*. The first
//!   evaluation at δ_1 ∈ (0, v0 dt] gives
//!   E_1 = ½ m* v0² − ½ k δ_1 (v0 dt − δ_1) ∈ [½ m* v0² (1 − q), ½ m* v0²],
//!   and the last one likewise with the exit rate. Hence, for every step,
//!   H_n = ½ m* v̄_n² + U(δ_n) ≤ ½ m* v0² G and e² ∈ [1 − q, G], with
//!   G = 1/(1 − q) (bounded for ω dt < 2, O((ω dt)²) for small steps).
//! - Hertz spring: no exact invariant; the same band with ω² = 3/2 k δ^{1/2}/m*
//!   at the largest overlap of the run holds with room: by hand over dt up
//!   to the limit and 64 touch phases, at most 22 % of G − 1 at the exit and
//!   38 % during the contact (the Hertz spring is softer than its tangent at
//!   the largest overlap everywhere below it; tests/solver_fixed_step.rs,
//!   `elastic_energy_stays_in_the_leapfrog_band`, which also finds the
//!   linear band sharp).
//! - The run is refused ([`Error::Unstable`], with the measured numbers and
//!   a verified accurate dt from `demcontact_analysis::accuracy::advise_dt`) when
//!   ω dt ≥ 2 at an overlap it visits; when H_n > ½ m* v0² G during the
//!   contact; at the end, for a dissipative law (damping > 0), when e > 1:
//!   the kinetic energy after exceeds the kinetic energy before; for an
//!   elastic law, when e² > G. Every comparison allows for the run's
//!   round-off, [`roundoff`]. The message then says "numerically unstable
//!   although below the stability limit <limit>", never "must be below" a
//!   dt it was given.
//!
//! Below the energy threshold a near-limit run is stable but inaccurate: the
//! dashpot factor 1 − q dt/m* = 1 − 2ah of the explicit step is negative for
//! dt > m*/q = t0/(2a) (the velocity is reversed, not damped), so linear
//! a = 5 (force criterion) at 0.98 of the limit gives e = 0.978 (exact
//! 0.0093). That is a host's genuine, passive result: it is returned, and
//! the output carries the reference and the error.
//!
//! # A more accurate alternative ([`solve_rk4`])
//! Classical RK4 started exactly at the touch (no phase-of-touch error), with
//! the non-smooth ends of Hertz/Tsuji regularised (ξ = s⁴) and events located
//! by cubic Hermite interpolation: fourth order for every model and
//! criterion. See [`super::rk4`].

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::{Collision, Outcome, Sample};
use crate::error::{non_negative, positive, Error, Result};
use crate::law::{Contact, ContactState, FLAG_ENGAGED};
use crate::model::Separation;
use nalgebra::Vector3;

/// Parameters of the host-like fixed-step integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedStep {
    /// Time step \[s\].
    pub dt: f64,
    /// Gap at the first step, g0 ≥ 0 \[m\]: the touch happens at t = g0/v0, at
    /// the phase frac(g0/(v0 dt)) of a step.
    pub initial_gap: f64,
}

/// Steps after which a collision that neither separates nor sticks is an error.
pub const MAX_STEPS: u64 = 50_000_000;
/// Residual speed (relative to v0) below which a creeping overlap-criterion
/// contact is reported as stuck.
const STICK_SPEED: f64 = 1e-12;

pub use crate::dynamics::rk4::roundoff;

/// Raw result of a host-like run (SI).
#[derive(Debug, Clone, Default)]
struct Stats {
    restitution: f64,
    separated: bool,
    engaged_steps: u64,
    evaluations: u64,
    peak: f64,
    peak_t: f64,
    attr_impulse: f64,
    attr_steps: u64,
    /// Stuck: the force stays attractive for ever (infinite attractive duration).
    attr_forever: bool,
    max_overlap: f64,
    final_overlap: f64,
    history: Option<Vec<Sample>>,
}

/// What [`leapfrog`] needs to know about the physics besides the force.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    /// m* \[kg\].
    mass: f64,
    /// v0 \[m/s\].
    impact_speed: f64,
    /// Stability limit \[s\] quoted in errors (the number [`check_step`] used).
    stable_dt: f64,
    /// The law dissipates (damping > 0): e ≤ 1 up to round-off.
    damped: bool,
    /// Overlap criterion: stop as stuck when the force is attractive and the
    /// sticking certificate holds, or when sqrt(δ'² + 2U(δ)) < 1e-12 v0
    /// (U = `energy(δ)`, elastic energy per unit mass \[m²/s²\]).
    stick: bool,
}

/// The host scheme over any force closure `force(δ, δ'_{n−1/2}) → (F_n, engaged)`,
/// called only when δ > 0 (a fresh closure is a fresh contact).
/// `energy(δ)` is the elastic energy per unit mass, `omega2(δ)` the
/// spring's tangent stiffness over m* \[1/s²\] (module docs, "Energy") and
/// `sticks(δ, δ')` the sticking certificate for the overlap-criterion stick
/// test (the continuous-time certificate [`Model::sticks`] applied to the
/// discrete state: a host would see such a pair creep together for ever).
/// Run-time failures are [`Error::Unstable`] without advice ([`run`] adds it).
fn leapfrog<F, U, W, S>(
    step: &FixedStep,
    b: &Bounds,
    mut force: F,
    energy: U,
    omega2: W,
    sticks: S,
    history: bool,
) -> Result<Stats>
where
    F: FnMut(f64, f64) -> Result<(f64, bool)>,
    U: Fn(f64) -> f64,
    W: Fn(f64) -> f64,
    S: Fn(f64, f64) -> bool,
{
    let dt = step.dt;
    let v0 = b.impact_speed;
    let inv_m = 1.0 / b.mass;
    let e_in = 0.5 * v0 * v0;
    let t_touch = step.initial_gap / v0;
    let mut delta = -step.initial_gap;
    let mut u = v0;
    let mut n: u64 = 0;
    let mut touched = false;
    // Σ |F| dt / (m* v0), for the round-off allowance.
    let mut impulse = 0.0f64;
    // (ω dt)² at the largest overlap so far, and G = 1/(1 − (ω dt/2)²).
    let mut wdt2 = 0.0f64;
    let mut s = Stats {
        peak: f64::NEG_INFINITY,
        history: if history { Some(Vec::new()) } else { None },
        ..Default::default()
    };
    let unstable = |reason: String| Error::Unstable {
        dt,
        limit: b.stable_dt,
        reason,
    };
    let band = |wdt2: f64| 1.0 / (1.0 - 0.25 * wdt2);
    loop {
        if delta > 0.0 {
            touched = true;
            let (f, engaged) = force(delta, u)?;
            s.evaluations += 1;
            let t = n as f64 * dt - t_touch;
            if engaged {
                s.engaged_steps += 1;
            }
            if f > s.peak {
                s.peak = f;
                s.peak_t = t;
            }
            if f < 0.0 {
                s.attr_impulse -= f * dt;
                s.attr_steps += 1;
            }
            if delta > s.max_overlap {
                s.max_overlap = delta;
                wdt2 = omega2(delta) * dt * dt;
                if !(wdt2 < 4.0) {
                    return Err(unstable(format!(
                        "the run reached overlap {delta:e} m, where the spring's tangent stiffness gives \
                         omega dt = {:.6} >= 2 (omega = sqrt(k_t/m*)): the step is unstable there",
                        wdt2.sqrt()
                    )));
                }
            }
            if let Some(h) = s.history.as_mut() {
                h.push(Sample {
                    t,
                    overlap: delta,
                    overlap_rate: u,
                    normal_force: f,
                });
            }
            let u_old = u;
            u -= dt * f * inv_m;
            impulse += (dt * f * inv_m).abs() / v0;
            // Energy with the synchronous rate (module docs, "Energy"): the
            // elastic scheme keeps it below ½ m* v0² G; so must a passive law.
            let ubar = 0.5 * (u_old + u);
            let ratio = (0.5 * ubar * ubar + energy(delta)) / e_in;
            let g = band(wdt2);
            let eps = roundoff(s.evaluations, impulse);
            if !(ratio <= g * (1.0 + eps)) {
                return Err(unstable(format!(
                    "the energy grew during the contact: ½ m* v² + U(overlap) reached {ratio:.6} x the impact \
                     energy at force evaluation {}, above the elastic leapfrog's bound 1/(1 - (omega dt/2)^2) = \
                     {g:.6} (omega dt = {:.6} at the largest overlap so far)",
                    s.evaluations,
                    wdt2.sqrt()
                )));
            }
            // Stuck: the certificate once the force has turned attractive (the
            // continuous flow then stays attractive for ever, see the reference
            // solver), or the energy floor. The attraction then removes all the
            // momentum left, m*|δ'_{n+1/2}|, over an infinite time.
            if b.stick
                && u < 0.0
                && ((f < 0.0 && sticks(delta, u)) || u * u + 2.0 * energy(delta) < (STICK_SPEED * v0).powi(2))
            {
                s.attr_impulse += -u * b.mass;
                s.attr_forever = true;
                s.final_overlap = 0.0;
                s.separated = false;
                s.restitution = 0.0;
                return Ok(s);
            }
        } else if touched {
            s.separated = true;
            s.restitution = -u / v0;
            s.final_overlap = 0.0;
            let e2 = s.restitution * s.restitution;
            let eps = roundoff(s.evaluations, impulse);
            if b.damped && !(s.restitution <= 1.0 + eps) {
                return Err(unstable(format!(
                    "the run gained energy: e = {} > 1 for a dissipative law (kinetic energy after/before = \
                     {e2:.6}, round-off allowance {eps:.1e}) in {} force evaluation(s)",
                    s.restitution, s.evaluations
                )));
            }
            let g = band(wdt2);
            if !b.damped && !(e2 <= g * (1.0 + eps)) {
                return Err(unstable(format!(
                    "the run gained more energy than the elastic leapfrog's error allows: kinetic energy \
                     after/before = e^2 = {e2:.6} > 1/(1 - (omega dt/2)^2) = {g:.6} (omega dt = {:.6} at the \
                     largest overlap)",
                    wdt2.sqrt()
                )));
            }
            return Ok(s);
        }
        delta += dt * u;
        n += 1;
        if n > MAX_STEPS {
            return Err(Error::NoSolution(format!(
                "fixed-step collision (dt = {dt:e} s) neither separated nor stuck within {MAX_STEPS} steps"
            )));
        }
    }
}

/// The host scheme (module docs) for `c`, through `Law::evaluate` in 3D. A
/// run refused at run time ends its message with [`REDUCE_DT`];
/// `demcontact_analysis::collision::fixed_step::solve` replaces that with a verified accurate dt.
pub fn solve_unadvised(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    run(c, step, false)
}

/// [`solve_unadvised`] with the history of every force evaluation.
pub fn solve_unadvised_with_history(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    run(c, step, true)
}

/// The end of the message of a run refused at run time (see [`solve_unadvised`]).
pub const REDUCE_DT: &str = "; reduce dt (accuracy::advise_dt gives a verified one)";

/// Largest stable dt \[s\] of the host scheme for this collision (module docs).
pub fn stable_timestep(c: &Collision) -> Result<f64> {
    c.law.stable_timestep(&c.pair, c.impact_speed)
}

fn check_step(c: &Collision, step: &FixedStep) -> Result<f64> {
    positive("dt", step.dt)?;
    non_negative("initial_gap", step.initial_gap)?;
    if step.initial_gap > 1e6 * c.impact_speed * step.dt {
        return Err(Error::invalid("initial_gap", step.initial_gap, "[0, 1e6 v0 dt]"));
    }
    let limit = stable_timestep(c)?;
    if !(step.dt < limit) {
        return Err(Error::Unstable {
            dt: step.dt,
            limit,
            reason: "leapfrog with the force from x_n and v_{n-1/2}: dt < 2/(sqrt(k_t/m* + (c/2m*)^2) + c/2m*) \
                     with tangent stiffness k_t and dashpot viscosity c at the largest overlap the scheme \
                     visits"
                .into(),
        });
    }
    Ok(limit)
}

fn run(c: &Collision, step: &FixedStep, history: bool) -> Result<Outcome> {
    let limit = check_step(c, step)?;
    let nrm = c.normalise()?;
    let sc = nrm.scales;
    let model = nrm.model;
    let n = Vector3::new(1.0, 0.0, 0.0);
    let mut state = ContactState::default();
    let (law, pair, dt) = (&c.law, &c.pair, step.dt);
    let force = |delta: f64, rate: f64| -> Result<(f64, bool)> {
        let contact = Contact {
            overlap: delta,
            normal: n,
            relative_velocity: n * (-rate),
            dt,
        };
        let f = law.evaluate(pair, &contact, &mut state)?;
        Ok((f.normal_force, f.flags & FLAG_ENGAGED != 0))
    };
    // Elastic energy per unit mass: U = v0² U_norm(δ/δ0); tangent stiffness
    // over m*: ω² = φ'_spring(δ/δ0)/t0².
    let energy = |delta: f64| sc.speed * sc.speed * model.energy(delta / sc.overlap);
    let omega2 = |delta: f64| model.spring_stiffness(delta / sc.overlap) / (sc.time * sc.time);
    let bounds = Bounds {
        mass: c.pair.effective_mass,
        impact_speed: c.impact_speed,
        stable_dt: limit,
        damped: model.damping() > 0.0,
        stick: nrm.separation == Separation::Overlap,
    };
    let sticks = |delta: f64, rate: f64| model.sticks(delta / sc.overlap, rate / sc.speed);
    let s = match leapfrog(step, &bounds, force, energy, omega2, sticks, history) {
        Ok(s) => s,
        Err(Error::Unstable { dt, limit, reason }) => {
            return Err(Error::Unstable {
                dt,
                limit,
                reason: reason + REDUCE_DT,
            });
        }
        Err(e) => return Err(e),
    };
    Ok(Outcome {
        integrator: "verlet",
        model: c.law.normal_model().name(),
        separation: nrm.separation,
        damping: model.damping(),
        restitution: s.restitution,
        separated: s.separated,
        contact_time: if s.separated {
            s.engaged_steps as f64 * dt
        } else {
            f64::INFINITY
        },
        peak_force: s.peak,
        peak_force_time: s.peak_t,
        attractive_impulse: s.attr_impulse,
        attractive_duration: if s.attr_forever {
            f64::INFINITY
        } else {
            s.attr_steps as f64 * dt
        },
        max_overlap: s.max_overlap,
        final_overlap: s.final_overlap,
        steps: s.evaluations,
        history: s.history,
    })
}

// ---------------------------------------------------------------------------
// RK4 alternative (implemented in `rk4.rs`).

pub use crate::dynamics::rk4::rk4_limit;

/// RK4 alternative (module docs, [`super::rk4`]): fixed step `dt` \[s\],
/// start at the touch, regularised ends for Hertz/Tsuji, Hermite events.
pub fn solve_rk4(c: &Collision, dt: f64) -> Result<Outcome> {
    super::rk4::solve(c, dt)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The run-time checks: a linear spring k = m = 1 stepped at h = 2.5 > 2
    /// (unstable) with a deliberately wrong claimed limit, so that only the
    /// run-time checks can catch it: ω dt = 2.5 ≥ 2 at the first overlap.
    /// At h = 1.9 (stable, G = 1/(1 − 0.95²) = 10.3) the elastic run is
    /// accepted and e² stays in the band [1 − q, G] (module docs); the same
    /// step with a dissipative flag is refused when e > 1.
    #[test]
    fn run_time_checks() {
        let b = |damped: bool| Bounds {
            mass: 1.0,
            impact_speed: 1.0,
            stable_dt: 10.0,
            damped,
            stick: false,
        };
        let at = |dt: f64, damped: bool| {
            leapfrog(
                &FixedStep { dt, initial_gap: 0.0 },
                &b(damped),
                |d, _| Ok((d, true)),
                |d| 0.5 * d * d,
                |_| 1.0,
                |_, _| false,
                false,
            )
        };
        match at(2.5, false) {
            Err(Error::Unstable { dt, reason, .. }) => {
                assert_eq!(dt, 2.5);
                assert!(reason.contains("omega dt = 2.5"), "{reason}");
            }
            other => panic!("expected Unstable, got {other:?}"),
        }
        // h = 1.9: δ1 = 1.9, δ'_{3/2} = 1 − 1.9² = −2.61, δ2 < 0: e = 2.61,
        // e² = 6.81 < G = 10.26 (elastic: accepted).
        let o = at(1.9, false).unwrap();
        assert!((o.restitution - 2.61).abs() < 1e-12, "{}", o.restitution);
        let q = 0.25 * 1.9f64 * 1.9;
        assert!(o.restitution.powi(2) <= 1.0 / (1.0 - q));
        match at(1.9, true) {
            Err(Error::Unstable { reason, .. }) => assert!(reason.contains("gained energy"), "{reason}"),
            other => panic!("expected Unstable, got {other:?}"),
        }
    }
}
