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
//! ([`Error::Unstable`]). At run time a runaway (|δ'| > 10 v0 or δ > 10 times
//! the elastic largest overlap) is also reported as [`Error::Unstable`].
//!
//! # A more accurate alternative ([`solve_rk4`])
//! Classical RK4 on (δ, δ') with the law's loading force, started exactly at
//! the touch (so no phase-of-touch error), with the contact end (δ = 0 or
//! F = 0), the start/end of attraction, the largest overlap and the peak force
//! located inside a step by cubic Hermite interpolation of δ (from δ, δ') and
//! of δ' (from δ', δ''). A host cannot do this (it has many contacts per step);
//! it shows what a higher-order scheme would buy per force evaluation.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::{model_name, Collision, Criterion, Model, Outcome, Sample};
use crate::error::{non_negative, positive, Error, Result};
use crate::law::{Contact, ContactState, NormalModel, FLAG_ENGAGED};
use nalgebra::Vector3;

/// Parameters of the host-like fixed-step integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedStep {
    /// Time step [s].
    pub dt: f64,
    /// Gap at the first step, g0 ≥ 0 [m]: the touch happens at t = g0/v0, at
    /// the phase frac(g0/(v0 dt)) of a step.
    pub initial_gap: f64,
}

/// Steps after which a collision that neither separates nor sticks is an error.
pub const MAX_STEPS: u64 = 50_000_000;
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
    max_overlap: f64,
    final_overlap: f64,
    history: Option<Vec<Sample>>,
}

/// What [`leapfrog`] needs to know about the physics besides the force.
#[derive(Debug, Clone, Copy)]
struct Bounds {
    /// m* [kg].
    mass: f64,
    /// v0 [m/s].
    impact_speed: f64,
    /// Runaway detection: an overlap above this is reported as unstable [m].
    max_overlap: f64,
    /// Stability limit [s] quoted in errors.
    stable_dt: f64,
    /// Overlap criterion: stop as stuck when sqrt(δ'² + 2U(δ)) < 1e-12 v0
    /// (U = `energy(δ)`, elastic energy per unit mass [m²/s²]).
    stick: bool,
}

/// The host scheme over any force closure `force(δ, δ'_{n−1/2}) → (F_n, engaged)`,
/// called only when δ > 0; `reset()` semantics are the closure's (a fresh
/// closure is a fresh contact). `energy(δ)` is the elastic energy per unit
/// mass for the stick test. Returns the raw statistics.
fn leapfrog<F, U>(step: &FixedStep, b: &Bounds, mut force: F, energy: U, history: bool) -> Result<Stats>
where
    F: FnMut(f64, f64) -> Result<(f64, bool)>,
    U: Fn(f64) -> f64,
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
        reason: format!("runaway at run time: {what} = {value:e}"),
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
            if b.stick && u < 0.0 && u * u + 2.0 * energy(delta) < (STICK_SPEED * v0).powi(2) {
                s.final_overlap = delta;
                s.separated = false;
                s.restitution = 0.0;
                return Ok(s);
            }
        } else if touched {
            s.separated = true;
            s.restitution = -u / v0;
            s.final_overlap = 0.0;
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

/// Largest stable dt [s] of the host scheme for this collision (module docs).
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
    let s = leapfrog(step, &bounds, force, energy, history)?;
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
        attractive_duration: s.attr_steps as f64 * dt,
        max_overlap: s.max_overlap,
        final_overlap: s.final_overlap,
        steps: s.evaluations,
        history: s.history,
    })
}

// ---------------------------------------------------------------------------
// RK4 with touch-aligned start and event interpolation.

/// Cubic Hermite interpolation on [0, 1] of a function with values p0, p1
/// and derivatives (per unit θ) m0, m1.
#[inline]
fn hermite(p0: f64, m0: f64, p1: f64, m1: f64, th: f64) -> f64 {
    let t2 = th * th;
    let t3 = t2 * th;
    (2.0 * t3 - 3.0 * t2 + 1.0) * p0 + (t3 - 2.0 * t2 + th) * m0 + (-2.0 * t3 + 3.0 * t2) * p1 + (t3 - t2) * m1
}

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

/// RK4 alternative (module docs): fixed step `dt`, start at the touch.
pub fn solve_rk4(c: &Collision, dt: f64) -> Result<Outcome> {
    positive("dt", dt)?;
    let nrm = c.normalise()?;
    let sc = nrm.scales;
    let model = nrm.model;
    let m = c.pair.effective_mass;
    let v0 = c.impact_speed;
    // Frozen-coefficient stability at the largest elastic overlap, as for the host scheme.
    let (k, q) = c.spring_and_dashpot();
    let xmax = model.elastic_max_overlap() * sc.overlap;
    let (kt, visc) = match model {
        Model::Linear { .. } => (k, q),
        Model::Hertz { .. } => (1.5 * k * xmax.sqrt(), q),
        Model::Tsuji { .. } => (1.5 * k * xmax.sqrt(), q * xmax.sqrt().sqrt()),
    };
    let limit = rk4_limit(kt / m, visc / m);
    if !(dt < limit) {
        return Err(Error::Unstable {
            dt,
            limit,
            reason: "classical RK4 with the tangent stiffness and dashpot viscosity at the largest overlap".into(),
        });
    }
    let linear = c.law.normal_model() == NormalModel::Linear;
    let overlap = nrm.separation == Criterion::Overlap;
    let (law, pair) = (&c.law, &c.pair);
    let force = |x: f64, u: f64| -> f64 { law.normal_force(pair, if linear { x } else { x.max(0.0) }, u) };
    let acc = |x: f64, u: f64| -> f64 { -force(x, u) / m };
    let mut t = 0.0;
    let (mut x, mut u) = (0.0f64, v0);
    let mut f = force(x, u);
    let mut peak = f;
    let mut peak_t = 0.0;
    let mut max_x = 0.0f64;
    let mut attr_start: Option<(f64, f64)> = None;
    let (mut attr_imp, mut attr_dur) = (0.0, 0.0);
    let mut prev: Option<(f64, f64, f64, f64)> = None; // previous step's (x, u, f) and t for peak refinement
    let mut steps: u64 = 0;
    loop {
        // One RK4 step.
        let k1 = (u, acc(x, u));
        let k2 = (u + 0.5 * dt * k1.1, acc(x + 0.5 * dt * k1.0, u + 0.5 * dt * k1.1));
        let k3 = (u + 0.5 * dt * k2.1, acc(x + 0.5 * dt * k2.0, u + 0.5 * dt * k2.1));
        let k4 = (u + dt * k3.1, acc(x + dt * k3.0, u + dt * k3.1));
        let x1 = x + dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        let u1 = u + dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        steps += 1;
        if !(u1.abs() <= 10.0 * v0 && x1 <= 10.0 * xmax) {
            return Err(Error::Unstable {
                dt,
                limit,
                reason: format!("runaway at run time: overlap {x1:e} m, rate {u1:e} m/s"),
            });
        }
        let f1 = force(x1, u1);
        let a0 = -f / m;
        let a1 = -f1 / m;
        // Interpolants on this step.
        let xi = |th: f64| hermite(x, dt * u, x1, dt * u1, th);
        let ui = |th: f64| hermite(u, dt * a0, u1, dt * a1, th);
        let fi = |th: f64| force(xi(th), ui(th));
        let root = |g: &dyn Fn(f64) -> f64| {
            // g(0) > 0 ≥ g(1): bisection to full precision.
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            for _ in 0..64 {
                let mid = 0.5 * (lo + hi);
                if g(mid) > 0.0 {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            0.5 * (lo + hi)
        };
        // Largest overlap: δ' changes sign.
        if u > 0.0 && u1 <= 0.0 {
            let th = root(&ui);
            max_x = max_x.max(xi(th));
        }
        // Peak force: maximise the interpolated force over the previous and this step.
        if let Some((xp, up, fp, tp)) = prev {
            if f >= fp && f > f1 && f > 0.0 {
                // Golden-section search on [tp, t + dt] through both steps' interpolants.
                let _ = (xp, up);
                let g = |tt: f64| -> f64 {
                    if tt <= t {
                        let th = (tt - tp) / dt;
                        let ap = -fp / m;
                        force(
                            hermite(xp, dt * up, x, dt * u, th),
                            hermite(up, dt * ap, u, dt * a0, th),
                        )
                    } else {
                        fi((tt - t) / dt)
                    }
                };
                let (mut a, mut b) = (tp, t + dt);
                let r = 0.5 * (5f64.sqrt() - 1.0);
                let (mut c1, mut c2) = (b - r * (b - a), a + r * (b - a));
                let (mut g1, mut g2) = (g(c1), g(c2));
                for _ in 0..80 {
                    if g1 > g2 {
                        b = c2;
                        c2 = c1;
                        g2 = g1;
                        c1 = b - r * (b - a);
                        g1 = g(c1);
                    } else {
                        a = c1;
                        c1 = c2;
                        g1 = g2;
                        c2 = a + r * (b - a);
                        g2 = g(c2);
                    }
                }
                let tt = 0.5 * (a + b);
                let gp = g(tt);
                if gp > peak {
                    peak = gp;
                    peak_t = tt;
                }
            }
        }
        // Force sign changes: attraction (overlap criterion) or the end (force criterion).
        if f > 0.0 && f1 <= 0.0 && (overlap || x1 > 0.0) {
            let th = root(&fi);
            if overlap {
                attr_start = Some((t + th * dt, ui(th)));
            } else {
                let te = t + th * dt;
                return Ok(rk4_outcome(
                    c,
                    &nrm,
                    -ui(th) / v0,
                    te,
                    peak,
                    peak_t,
                    0.0,
                    0.0,
                    max_x,
                    xi(th),
                    steps,
                ));
            }
        }
        if f < 0.0 && f1 >= 0.0 {
            if let Some((ts, us)) = attr_start.take() {
                let th = root(&|th: f64| -fi(th));
                attr_imp += m * (ui(th) - us);
                attr_dur += t + th * dt - ts;
            }
        }
        // Overlap returns to zero.
        if x > 0.0 && x1 <= 0.0 {
            let th = root(&xi);
            let (te, ue) = (t + th * dt, ui(th));
            if let Some((ts, us)) = attr_start.take() {
                attr_imp += m * (ue - us);
                attr_dur += te - ts;
            }
            return Ok(rk4_outcome(
                c,
                &nrm,
                -ue / v0,
                te,
                peak,
                peak_t,
                attr_imp,
                attr_dur,
                max_x,
                0.0,
                steps,
            ));
        }
        if overlap
            && u1 < 0.0
            && u1 * u1 + 2.0 * sc.speed * sc.speed * model.energy(x1 / sc.overlap) < (STICK_SPEED * v0).powi(2)
        {
            let mut o = rk4_outcome(
                c,
                &nrm,
                0.0,
                f64::INFINITY,
                peak,
                peak_t,
                attr_imp,
                attr_dur,
                max_x,
                x1,
                steps,
            );
            o.separated = false;
            return Ok(o);
        }
        if steps > MAX_STEPS {
            return Err(Error::NoSolution(format!(
                "RK4 collision (dt = {dt:e} s) neither separated nor stuck within {MAX_STEPS} steps"
            )));
        }
        if f1 > peak {
            peak = f1;
            peak_t = t + dt;
        }
        prev = Some((x, u, f, t));
        t += dt;
        x = x1;
        u = u1;
        f = f1;
    }
}

#[allow(clippy::too_many_arguments)]
fn rk4_outcome(
    c: &Collision,
    nrm: &super::Normalised,
    e: f64,
    tc: f64,
    peak: f64,
    peak_t: f64,
    attr_imp: f64,
    attr_dur: f64,
    max_x: f64,
    final_x: f64,
    steps: u64,
) -> Outcome {
    Outcome {
        integrator: "rk4",
        model: model_name(c.law.normal_model()),
        separation: nrm.separation,
        damping: nrm.model.damping(),
        restitution: e,
        separated: true,
        contact_time: tc,
        peak_force: peak,
        peak_force_time: peak_t,
        attractive_impulse: attr_imp,
        attractive_duration: attr_dur,
        max_overlap: max_x,
        final_overlap: final_x,
        steps,
        history: None,
    }
}
