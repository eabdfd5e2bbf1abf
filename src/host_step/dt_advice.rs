//! The error of the host scheme's runs over touch phases at one time step,
//! and the dt advisor built on it: the largest dt at which a collision meets
//! a tolerance on |e − e_exact| whatever the touch phase. Both work in
//! normalised units (m* = k = v0 = 1, see [`crate::host_step`]);
//! [`advise_dt`] converts back to seconds. `demcontact_analysis::collision::fixed_step` words its
//! run-time refusals with the advice, and `demcontact_analysis::accuracy` builds its
//! convergence studies on [`errors_at`]; this file uses only the unadvised
//! scheme ([`super::leapfrog`]) and the reference solver.
//!
//! # Touch phase
//! A host's first force evaluation happens at δ_1 ∈ (0, v0 dt]: the touch
//! falls at a phase θ ∈ [0, 1) of a step, and the error depends on θ (and,
//! through t_c/dt, on the phase of the end). Every error here is taken over
//! `phases` touch phases θ_j = (j + 1/2)/P (initial gap g0 = θ_j v0 dt): the
//! worst |error| (what a user must expect) and the phase mean. Since the end
//! phase is θ + t_c/dt (mod 1), sampling the touch phase uniformly samples
//! the end phase uniformly too, which makes the phase *mean* a smooth
//! function of dt: observed orders are fitted to it.
//!
//! # CPU time
//! A single collision of the host scheme takes microseconds, the scale of the
//! clock's resolution and of scheduling noise on a shared machine, so one
//! timing is not a measurement. `demcontact_analysis::accuracy::convergence` times each point (all its touch
//! phases together) at least [`TIMING_MIN_REPEATS`] times and until the timed
//! runs add up to [`TIMING_MIN_TOTAL`] (at most [`TIMING_MAX_REPEATS`] runs),
//! and reports the fastest run per collision (`cpu_seconds`, with
//! `timing_repeats`). The minimum estimates the undisturbed cost; noise only
//! ever adds time. The errors come from the first run (the runs are
//! deterministic). The dt advisor needs no timings and does not repeat.
//!
//! # dt advisor
//! The error of a host at one dt depends on two phases: where in a step the
//! touch falls (set by the initial gap: sampled directly) and where the end
//! falls, frac(θ + t_c/dt), which makes the worst-phase error oscillate with
//! dt (by a factor ~2 for the linear dashpot). The advisor therefore works
//! with the *envelope* Ê(dt): the worst error over P touch phases and K end
//! phases, the latter swept by dt (1 − k/K · dt/t_c), k < K, a change of dt
//! by less than dt/t_c that shifts t_c/dt by k/K. Ê is smooth and grows like
//! C dt^p. The advisor (1) fits C, p to Ê on a geometric grid, (2) takes
//! dt = (tol/C)^{1/p}, (3) verifies Ê(dt) ≤ tol with 4P touch × 8 end
//! phases, shrinking dt by 0.9 until it holds; a dt at which a checked run
//! is refused (it gains energy, `demcontact_analysis::collision::fixed_step`, "Energy")
//! fails, and refused points are left out of the fit. Any dt' ≤ dt then meets the
//! tolerance up to the sampling of the phases (tested against 97 other
//! phases at dt, 0.95 dt and 0.85 dt to within 10 %).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::leapfrog::{self, FixedStep};
use super::{reference, Collision, Outcome};
use crate::error::{Error, Result};
use crate::model::NormalModel;
use serde::Serialize;
use std::time::Instant;

/// Fixed-step integrator of a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// The host scheme (`demcontact_analysis::collision::fixed_step::solve`) with the law evaluated at the point.
    Verlet,
    /// RK4 with touch-aligned start and event interpolation ([`super::leapfrog::solve_rk4`]).
    Rk4,
    /// The host scheme with the step-averaged force
    /// ([`crate::law::Integration::StepAverage`]).
    StepAverage,
}

impl Integrator {
    /// Every integrator, in the order a study runs them.
    pub const ALL: [Integrator; 3] = [Integrator::Verlet, Integrator::StepAverage, Integrator::Rk4];
    pub fn name(&self) -> &'static str {
        match self {
            Integrator::Verlet => "verlet",
            Integrator::Rk4 => "rk4",
            Integrator::StepAverage => "step_average",
        }
    }
    /// The collision `c` as this integrator runs it (the law with the
    /// step-averaged force for [`Integrator::StepAverage`]).
    pub fn prepare(&self, c: &Collision) -> Result<Collision> {
        let integration = match self {
            Integrator::StepAverage => crate::law::Integration::StepAverage,
            _ => crate::law::Integration::Point,
        };
        Ok(Collision {
            law: crate::law::Law::new(&c.law.config().with_integration(integration))?,
            ..*c
        })
    }
}

/// Reference values (normalised) a study compares against.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Reference {
    pub restitution: f64,
    pub contact_time: f64,
    pub peak_force: f64,
}

/// Errors at one time step (normalised units; worst over touch phases).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ErrorPoint {
    /// dt / t0.
    pub dt: f64,
    /// dt / (reference contact time).
    pub dt_over_contact_time: f64,
    /// max over phases of |e − e_ref|.
    pub error_restitution: f64,
    /// mean over phases of |e − e_ref|.
    pub mean_error_restitution: f64,
    /// mean over phases of e − e_ref (signed; smooth in dt, used for orders).
    pub mean_signed_error_restitution: f64,
    /// max over phases of |t_c − t_c,ref| / t_c,ref.
    pub error_contact_time: f64,
    /// max over phases of |F_peak − F_peak,ref| / F_peak,ref.
    pub error_peak_force: f64,
    /// Force evaluations per collision (phase mean; RK4: 4 per step).
    pub force_evaluations: f64,
    /// CPU time per collision \[s\]: the fastest of `timing_repeats` timed
    /// runs over all touch phases, divided by the number of phases (wall
    /// clock, `Instant`; see [`TIMING_MIN_TOTAL`]).
    pub cpu_seconds: f64,
    /// Timed runs behind `cpu_seconds` (≥ [`TIMING_MIN_REPEATS`] in a
    /// `demcontact_analysis::accuracy::convergence` study).
    pub timing_repeats: u32,
}

/// CPU timings: every point is timed at least this many times and the fastest
/// run is kept (the minimum is the least disturbed by other processes,
/// interrupts and frequency changes; the errors are deterministic and come
/// from the first run).
pub const TIMING_MIN_REPEATS: u32 = 2;
/// ... and is repeated until the timed runs add up to at least this time
/// \[s\] (microsecond runs are otherwise at the clock's resolution and
/// scheduling noise), at most [`TIMING_MAX_REPEATS`] times. So timing costs a
/// point about max(2 runs, 2 ms): runs of milliseconds, whose relative noise
/// is small, are timed only twice (this keeps the test suite fast).
pub const TIMING_MIN_TOTAL: f64 = 2e-3;
/// Upper bound on the timed runs of one point.
pub const TIMING_MAX_REPEATS: u32 = 1000;

/// Theoretical order of the error in e (`demcontact_analysis::accuracy`, "Theoretical
/// orders of the host scheme").
pub fn expected_order(model: NormalModel, damping: f64, integrator: Integrator) -> f64 {
    match integrator {
        Integrator::Verlet => {
            if damping > 0.0 {
                1.0
            } else {
                model.elastic_verlet_order()
            }
        }
        Integrator::Rk4 => 4.0,
        // docs/physics.md, "Step-averaged force"
        Integrator::StepAverage => 2.0,
    }
}

/// Least-squares slope of log(error) against log(dt), over the points whose
/// error is finite and above `floor` (the reference's own accuracy). NaN
/// with fewer than two such points.
pub fn observed_order(dts: &[f64], errors: &[f64], floor: f64) -> f64 {
    let pts: Vec<(f64, f64)> = dts
        .iter()
        .zip(errors)
        .filter(|(d, e)| **e > floor && e.is_finite() && **d > 0.0)
        .map(|(d, e)| (d.ln(), e.ln()))
        .collect();
    let n = pts.len() as f64;
    if pts.len() < 2 {
        return f64::NAN;
    }
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / n;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// Geometric grid of `n` time steps from `largest` down by `ratio` (normalised).
pub fn dt_grid(largest: f64, ratio: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| largest * ratio.powi(-(i as i32))).collect()
}

/// Floor below which errors are not used for orders (reference accuracy).
pub const FLOOR: f64 = 1e-12;

fn one(c: &Collision, integrator: Integrator, dt: f64, theta: f64) -> Result<Outcome> {
    match integrator {
        Integrator::Verlet | Integrator::StepAverage => leapfrog::solve_unadvised(
            c,
            &FixedStep {
                dt,
                initial_gap: theta * dt * c.impact_speed,
            },
        ),
        Integrator::Rk4 => leapfrog::solve_rk4(c, dt),
    }
}

/// Errors at one dt over `phases` touch phases (normalised collision `c`);
/// `timed`: repeat for the CPU time (module constants), else one run is timed.
pub fn errors_at(
    c: &Collision,
    r: &Reference,
    integrator: Integrator,
    dt: f64,
    phases: usize,
    timed: bool,
) -> Result<ErrorPoint> {
    let phases = if integrator == Integrator::Rk4 {
        1
    } else {
        phases.max(1)
    };
    let prepared = integrator.prepare(c)?;
    let c = &prepared;
    let (mut we, mut me, mut wt, mut wp, mut evals) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut ms = 0.0f64;
    let theta = |j: usize| (j as f64 + 0.5) / phases as f64;
    let start = Instant::now();
    for j in 0..phases {
        let o = one(c, integrator, dt, theta(j))?;
        let de = (o.restitution - r.restitution).abs();
        we = we.max(de);
        me += de / phases as f64;
        ms += (o.restitution - r.restitution) / phases as f64;
        if o.separated && r.contact_time.is_finite() {
            wt = wt.max((o.contact_time - r.contact_time).abs() / r.contact_time);
        }
        wp = wp.max((o.peak_force - r.peak_force).abs() / r.peak_force);
        evals += o.steps as f64 * if integrator == Integrator::Rk4 { 4.0 } else { 1.0 } / phases as f64;
    }
    // Timing (module constants): the first run plus repeats, fastest kept.
    let first = start.elapsed().as_secs_f64();
    let (mut best, mut total, mut repeats) = (first, first, 1u32);
    while timed && (repeats < TIMING_MIN_REPEATS || (total < TIMING_MIN_TOTAL && repeats < TIMING_MAX_REPEATS)) {
        let t = Instant::now();
        for j in 0..phases {
            std::hint::black_box(one(c, integrator, std::hint::black_box(dt), theta(j))?);
        }
        let e = t.elapsed().as_secs_f64();
        best = best.min(e);
        total += e;
        repeats += 1;
    }
    let cpu = best / phases as f64;
    Ok(ErrorPoint {
        dt,
        dt_over_contact_time: dt / r.contact_time,
        error_restitution: we,
        mean_error_restitution: me,
        mean_signed_error_restitution: ms,
        error_contact_time: wt,
        error_peak_force: wp,
        force_evaluations: evals,
        cpu_seconds: cpu,
        timing_repeats: repeats,
    })
}

/// The dt advisor's answer.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DtAdvice {
    pub integrator: Integrator,
    /// Requested bound on |e − e_exact|.
    pub tolerance: f64,
    /// Recommended time step \[s\] (physical collision) and dt/t0.
    pub dt: f64,
    pub dt_normalised: f64,
    /// dt / contact time.
    pub dt_over_contact_time: f64,
    /// Error envelope at dt: worst |e − e_exact| over the verification touch
    /// phases × 8 end phases.
    pub verified_error: f64,
    /// Touch phases used in the verification (each at 8 end phases).
    pub verification_phases: usize,
    /// Envelope fit E = C (dt/t0)^p used for the first guess.
    pub fit_constant: f64,
    pub fit_order: f64,
    /// Stability limit of the host scheme \[s\].
    pub stable_dt: f64,
}

/// Envelope of the error in e at `dt`: the worst |e − e_ref| over `phases`
/// touch phases and `ends` end phases (∞ if a run is refused as unstable). The end phase frac(t_c/dt) is swept by
/// the steps dt (1 − k/ends · dt/t_c), k = 0..ends−1, which shift t_c/dt by
/// k/ends while changing dt itself by less than dt/t_c (relative).
fn envelope(c: &Collision, r: &Reference, integrator: Integrator, dt: f64, phases: usize, ends: usize) -> Result<f64> {
    let tc = if r.contact_time.is_finite() {
        r.contact_time
    } else {
        std::f64::consts::PI
    };
    let mut w = 0.0f64;
    for k in 0..ends {
        let d = dt * (1.0 - k as f64 / ends as f64 * (dt / tc).min(0.5));
        // Errors only: no repeated timing. A run the scheme refuses (it
        // gained energy: fixed_step, "Energy") meets no tolerance.
        match errors_at(c, r, integrator, d, phases, false) {
            Ok(p) => w = w.max(p.error_restitution),
            Err(Error::Unstable { .. }) => return Ok(f64::INFINITY),
            Err(e) => return Err(e),
        }
    }
    Ok(w)
}

/// Largest dt \[s\] for which `integrator` meets |e − e_exact| ≤ `tolerance`
/// for collision `c`, whatever the touch phase (module docs). `phases`
/// (≥ 4) is the number of touch phases per dt in the fit; the verification
/// uses 4× as many, each at 8 end phases.
pub fn advise_dt(c: &Collision, integrator: Integrator, tolerance: f64, phases: usize) -> Result<DtAdvice> {
    if !(1e-10..1.0).contains(&tolerance) {
        return Err(Error::invalid("tolerance", tolerance, "[1e-10, 1)"));
    }
    let phases = phases.max(4);
    let nrm = c.normalise()?;
    let t0 = nrm.scales.time;
    let cn = Collision::normalised(nrm.model.normal_model(), nrm.separation, nrm.model.damping())?;
    let refo = reference::solve(&cn)?;
    let r = Reference {
        restitution: refo.restitution,
        contact_time: refo.contact_time,
        peak_force: refo.peak_force,
    };
    let stable = leapfrog::stable_timestep(&cn)?;
    let tc = if refo.contact_time.is_finite() {
        refo.contact_time
    } else {
        std::f64::consts::PI
    };
    // Fit grid: from min(0.05 t_c, 0.5 stable) down by 2 over 5 points,
    // envelope over 4 end phases.
    let top = (0.05 * tc).min(0.5 * stable);
    let grid = dt_grid(top, 2.0, 5);
    let mut worst = Vec::with_capacity(grid.len());
    for &dt in &grid {
        worst.push(envelope(&cn, &r, integrator, dt, phases, 4)?);
    }
    let mut p = observed_order(&grid, &worst, FLOOR);
    if !(p.is_finite() && p > 0.5) {
        p = expected_order(nrm.model.normal_model(), nrm.model.damping(), integrator);
    }
    // C from the smallest dt with an error above the floor (closest to asymptotic).
    let (dref, eref) = grid
        .iter()
        .zip(&worst)
        .rev()
        .find(|(_, e)| **e > FLOOR && e.is_finite())
        .map(|(d, e)| (*d, *e))
        .unwrap_or((grid[grid.len() - 1], FLOOR));
    let cfit = eref / dref.powf(p);
    let mut dt = (tolerance / cfit).powf(1.0 / p).min(0.5 * stable).min(top * 4.0);
    let vphases = 4 * phases;
    for _ in 0..60 {
        let e = envelope(&cn, &r, integrator, dt, vphases, 8)?;
        if e <= tolerance {
            return Ok(DtAdvice {
                integrator,
                tolerance,
                dt: dt * t0,
                dt_normalised: dt,
                dt_over_contact_time: dt / tc,
                verified_error: e,
                verification_phases: vphases,
                fit_constant: cfit,
                fit_order: p,
                stable_dt: stable * t0,
            });
        }
        dt *= 0.9;
        if dt < 1e-7 {
            break;
        }
    }
    Err(Error::NoSolution(format!(
        "no time step above 1e-7 t0 meets |e error| <= {tolerance:e} with the {} integrator",
        integrator.name()
    )))
}
