//! Fixed-step collision integrators.
//!
//! # The host scheme ([`solve`])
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
//! explicit-dashpot limit). For Hertz and Tsuji the same bound is applied with
//! the tangent stiffness 3/2 k δ^{1/2} and the dashpot viscosity at the
//! largest (elastic) overlap, where both are largest: this is
//! [`Law::stable_timestep`](crate::law::Law::stable_timestep) (the lead's
//! `leapfrog_limit`), which [`solve`] checks before it starts
//! ([`Error::Unstable`]). At run time a runaway (|δ'| > 10 v0, δ > 10 times
//! the elastic largest overlap, or the energy ½δ'² + U(δ) above 4 times the
//! impact energy) and a restitution above [`MAX_RESTITUTION`] (energy created
//! by a step too close to the limit) are also reported as [`Error::Unstable`].
//!
//! # A more accurate alternative ([`solve_rk4`])
//! Classical RK4 started exactly at the touch (no phase-of-touch error), with
//! the non-smooth ends of Hertz/Tsuji regularised (ξ = s⁴) and events located
//! by cubic Hermite interpolation: fourth order for every model and
//! criterion. See [`super::rk4`].

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::{model_name, Collision, Criterion, Outcome, Sample};
use crate::error::{non_negative, positive, Error, Result};
use crate::law::{Contact, ContactState, FLAG_ENGAGED};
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
/// Largest restitution accepted from the host scheme: a passive law has
/// e ≤ 1, the leapfrog adds O(dt²); more than this is garbage from a step
/// too close to the stability limit and is reported as `Error::Unstable`.
pub const MAX_RESTITUTION: f64 = 1.1;
/// Residual speed (relative to v0) below which a creeping overlap-criterion
/// contact is reported as stuck.
const STICK_SPEED: f64 = 1e-12;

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
    /// Runaway detection: an overlap above this is reported as unstable \[m\].
    max_overlap: f64,
    /// Stability limit \[s\] quoted in errors.
    stable_dt: f64,
    /// Overlap criterion: stop as stuck when the force is attractive and the
    /// sticking certificate holds, or when sqrt(δ'² + 2U(δ)) < 1e-12 v0
    /// (U = `energy(δ)`, elastic energy per unit mass \[m²/s²\]).
    stick: bool,
}

/// The host scheme over any force closure `force(δ, δ'_{n−1/2}) → (F_n, engaged)`,
/// called only when δ > 0 (a fresh closure is a fresh contact).
/// `energy(δ)` is the elastic energy per unit mass and `sticks(δ, δ')` the
/// sticking certificate, both for the overlap-criterion stick test (the
/// continuous-time certificate [`Model::sticks`] applied to the discrete
/// state: a host would see such a pair creep together for ever).
fn leapfrog<F, U, S>(step: &FixedStep, b: &Bounds, mut force: F, energy: U, sticks: S, history: bool) -> Result<Stats>
where
    F: FnMut(f64, f64) -> Result<(f64, bool)>,
    U: Fn(f64) -> f64,
    S: Fn(f64, f64) -> bool,
{
    let dt = step.dt;
    let v0 = b.impact_speed;
    let inv_m = 1.0 / b.mass;
    let t_touch = step.initial_gap / v0;
    let mut delta = -step.initial_gap;
    let mut u = v0;
    let mut n: u64 = 0;
    let mut touched = false;
    let mut s = Stats {
        peak: f64::NEG_INFINITY,
        history: if history { Some(Vec::new()) } else { None },
        ..Default::default()
    };
    let runaway = |what: &str, value: f64| Error::Unstable {
        dt,
        limit: b.stable_dt,
        reason: format!("runaway at run time (dt too close to the stability limit): {what} = {value:e}"),
    };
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
            }
            if let Some(h) = s.history.as_mut() {
                h.push(Sample {
                    t,
                    overlap: delta,
                    overlap_rate: u,
                    normal_force: f,
                });
            }
            u -= dt * f * inv_m;
            if !(u.abs() <= 10.0 * v0) {
                return Err(runaway("|overlap rate|/v0", u.abs() / v0));
            }
            if !(delta <= 10.0 * b.max_overlap) {
                return Err(runaway("overlap/elastic maximum", delta / b.max_overlap));
            }
            // A passive law cannot raise the energy ½u² + U(δ) above ½v0²; the
            // leapfrog's own (bounded) energy error stays far below 4× for any
            // dt that gives a usable answer.
            let e2 = (u * u + 2.0 * energy(delta)) / (v0 * v0);
            if !(e2 <= 4.0) {
                return Err(runaway("energy/impact energy", e2));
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
            if !(s.restitution <= MAX_RESTITUTION) {
                return Err(Error::Unstable {
                    dt,
                    limit: b.stable_dt,
                    reason: format!(
                        "the scheme created energy: e = {} > {MAX_RESTITUTION} for a passive contact law",
                        s.restitution
                    ),
                });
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

/// The host scheme (module docs) for `c`, through `Law::evaluate` in 3D.
pub fn solve(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    run(c, step, false)
}

/// [`solve`] with the history of every force evaluation.
pub fn solve_with_history(c: &Collision, step: &FixedStep) -> Result<Outcome> {
    run(c, step, true)
}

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
                     with tangent stiffness k_t and dashpot viscosity c at the largest overlap"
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
    // Elastic energy per unit mass: U = v0² U_norm(δ/δ0).
    let energy = |delta: f64| sc.speed * sc.speed * model.energy(delta / sc.overlap);
    let bounds = Bounds {
        mass: c.pair.effective_mass,
        impact_speed: c.impact_speed,
        max_overlap: model.elastic_max_overlap() * sc.overlap,
        stable_dt: limit,
        stick: nrm.separation == Criterion::Overlap,
    };
    let sticks = |delta: f64, rate: f64| model.sticks(delta / sc.overlap, rate / sc.speed);
    let s = leapfrog(step, &bounds, force, energy, sticks, history)?;
    Ok(Outcome {
        integrator: "verlet",
        model: model_name(c.law.normal_model()),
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

/// Stability limit of classical RK4 for x'' + g x' + w2 x = 0: the largest h
/// with |R(hλ)| ≤ 1 for both roots λ, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24
/// (found by bisection along the ray; the RK4 region is star-shaped enough
/// along rays in the left half-plane for this to be the first exit).
pub fn rk4_limit(w2: f64, g: f64) -> f64 {
    let disc = 0.25 * g * g - w2;
    let roots: [(f64, f64); 2] = if disc >= 0.0 {
        let r = disc.sqrt();
        [(-0.5 * g + r, 0.0), (-0.5 * g - r, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [(-0.5 * g, r), (-0.5 * g, -r)]
    };
    let ok = |h: f64| {
        roots.iter().all(|&(re, im)| {
            // R(z) by Horner in complex arithmetic.
            let (zr, zi) = (h * re, h * im);
            let c = [1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0];
            let (mut pr, mut pi) = (c[0], 0.0);
            for &ck in &c[1..] {
                let (nr, ni) = (pr * zr - pi * zi + ck, pr * zi + pi * zr);
                pr = nr;
                pi = ni;
            }
            pr * pr + pi * pi <= 1.0 + 1e-12
        })
    };
    let lam = roots.iter().map(|&(r, i)| (r * r + i * i).sqrt()).fold(0.0, f64::max);
    if lam == 0.0 {
        return f64::INFINITY;
    }
    let (mut lo, mut hi) = (0.0, 4.0 / lam);
    if ok(hi) {
        return hi;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid
        } else {
            hi = mid
        }
    }
    lo
}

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
    /// run-time checks can catch it: energy/restitution, not returned as e.
    #[test]
    fn runaway_is_caught_at_run_time() {
        let step = FixedStep {
            dt: 2.5,
            initial_gap: 0.0,
        };
        let b = Bounds {
            mass: 1.0,
            impact_speed: 1.0,
            max_overlap: 1.0,
            stable_dt: 10.0,
            stick: false,
        };
        // One step: δ1 = 2.5, δ'_{3/2} = 1 − 2.5² = −5.25, δ2 < 0: e = 5.25.
        let r = leapfrog(&step, &b, |d, _| Ok((d, true)), |d| 0.5 * d * d, |_, _| false, false);
        match r {
            Err(Error::Unstable { dt, reason, .. }) => {
                assert_eq!(dt, 2.5);
                assert!(
                    reason.contains("runaway") || reason.contains("created energy"),
                    "{reason}"
                );
            }
            other => panic!("expected Unstable, got {other:?}"),
        }
    }
}
