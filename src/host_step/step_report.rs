//! What a host's time step costs, in the numbers a host prints once per
//! kind of contact at the start of a run (`dc_law_step_report`): the
//! contact time t_c of the exact collision at the impact speed the host's
//! time-step check assumes (`max_impact_speed`), the steps per contact
//! t_c/dt, the worst error |Δe| over touch phases of the host scheme at
//! this dt for the law's integration and for the other one (point,
//! step_average), and the dt at which the law's integration meets
//! |Δe| ≤ [`TOLERANCE`].
//!
//! Every number is the one the CLI's `demcontact accuracy` prints for the
//! same collision: t_c is the reference solver's ([`super::reference`]),
//! |Δe| is [`errors_at`] over [`PHASES`] touch phases (the CLI's default
//! `--phases`; the column "max |Δe|" of its study at dt/t0 =
//! `dt / time_scale` with `--damping normalised_damping`), and the advised
//! dt is [`advise_dt`] at [`TOLERANCE`] with [`PHASES`] (its
//! `--target-error 1e-3`). The error is that of the normal restitution of a
//! head-on impact at that speed (the tangential part is not run).
//!
//! # Cost
//! The error at dt runs the host scheme 2 × [`PHASES`] times, t_c/dt steps
//! each; the advisor runs it at the steps it fits and verifies (module docs
//! of [`super::dt_advice`]). A host calls this once per kind of contact when
//! a run starts, never per contact: about a millisecond at t_c/dt ~ 100,
//! 2 × 8 × t_c/dt force evaluations more for a smaller dt.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::dt_advice::{advise_dt, errors_at, Integrator, Reference};
use super::{reference, Collision};
use crate::error::{positive, Error, Result};
use crate::law::{Integration, Law};
use crate::pair::Pair;

/// The bound on |Δe| of the advised time step (the CLI's
/// `--target-error 1e-3`).
pub const TOLERANCE: f64 = 1e-3;
/// Touch phases of the error at the host's dt, and of the advisor's fit
/// (the CLI's default `--phases`).
pub const PHASES: usize = 8;
/// Steps per contact above which the error at the host's dt is not run
/// (NaN): 2 × [`PHASES`] runs of that many steps would cost the host more
/// than a fraction of a second at its start (about 30 ns per force
/// evaluation). The advised dt says what such a step meets.
pub const MAX_RUN_STEPS: f64 = 1e5;

/// The numbers of a host's time-step report (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// The impact speed v0 of the report \[m/s\] (the time-step check's).
    pub impact_speed: f64,
    /// The host's time step \[s\].
    pub dt: f64,
    /// Contact time t_c of the exact collision at v0 \[s\] (∞ when the
    /// contact sticks, overlap criterion overdamped).
    pub contact_time: f64,
    /// t_c / dt.
    pub steps_per_contact: f64,
    /// The law's integration.
    pub integration: Integration,
    /// Worst |e − e_exact| over [`PHASES`] touch phases at dt with the
    /// law's integration (∞: a run at dt gains energy and is refused; NaN:
    /// not run, t_c/dt > [`MAX_RUN_STEPS`]).
    pub error: f64,
    /// The same with the other integration.
    pub error_other: f64,
    /// The largest dt \[s\] at which the law's integration meets
    /// |Δe| ≤ [`TOLERANCE`] (NaN: the advisor found none above 1e-7 t0).
    pub advised_dt: f64,
    /// Stable step of the host scheme at v0 \[s\] (`Law::stable_timestep`).
    pub stable_dt: f64,
    /// The model's dimensionless damping at v0 (the CLI's `--damping`).
    pub normalised_damping: f64,
    /// The collision's time scale t0 \[s\] (dt/t0 is the CLI's `--largest-dt`).
    pub time_scale: f64,
}

/// The other integration of a report.
pub fn other(integration: Integration) -> Integration {
    match integration {
        Integration::Point => Integration::StepAverage,
        Integration::StepAverage => Integration::Point,
    }
}

fn integrator(integration: Integration) -> Integrator {
    match integration {
        Integration::Point => Integrator::Verlet,
        Integration::StepAverage => Integrator::StepAverage,
    }
}

/// The report of `law`'s contacts of `pair` at the host's step `dt`, hit
/// at `impact_speed` (module docs).
pub fn step_report(law: &Law, pair: &Pair, dt: f64, impact_speed: f64) -> Result<StepReport> {
    positive("dt", dt)?;
    positive("max_impact_speed", impact_speed)?;
    let c = Collision::new(*law, *pair, impact_speed)?;
    let nrm = c.normalise()?;
    let t0 = nrm.scales.time;
    let damping = nrm.model.damping();
    let unit = Collision::normalised(nrm.model.normal_model(), nrm.separation, damping)?;
    let r = reference::solve(&unit)?;
    let reference = Reference {
        restitution: r.restitution,
        contact_time: r.contact_time,
        peak_force: r.peak_force,
    };
    let chosen = law.config().integration;
    let run = !(r.contact_time / (dt / t0) > MAX_RUN_STEPS && r.contact_time.is_finite());
    let error_at = |integration: Integration| -> Result<f64> {
        if !run {
            return Ok(f64::NAN);
        }
        match errors_at(&unit, &reference, integrator(integration), dt / t0, PHASES, false) {
            Ok(p) => Ok(p.error_restitution),
            // a run at dt that gains energy meets no tolerance
            Err(Error::Unstable { .. }) => Ok(f64::INFINITY),
            Err(e) => Err(e),
        }
    };
    let error = error_at(chosen)?;
    let error_other = error_at(other(chosen))?;
    let advised_dt = match advise_dt(&c, integrator(chosen), TOLERANCE, PHASES) {
        Ok(a) => a.dt,
        Err(Error::NoSolution(_)) => f64::NAN,
        Err(e) => return Err(e),
    };
    let contact_time = r.contact_time * t0;
    Ok(StepReport {
        impact_speed,
        dt,
        contact_time,
        steps_per_contact: contact_time / dt,
        integration: chosen,
        error,
        error_other,
        advised_dt,
        stable_dt: law.stable_timestep(pair, impact_speed)?,
        normalised_damping: damping,
        time_scale: t0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::law::{DampingSpec, LawConfig};
    use crate::model::{NormalModel, Separation};

    /// The linear law's contact time is the closed form π t0/sqrt(1 − a²)
    /// (overlap criterion; docs/physics.md), a = 0.1 here; its error at
    /// t_c/dt = 50 is well above the advised tolerance, and the advised dt
    /// is below dt.
    #[test]
    fn linear_report() {
        let a = 0.1;
        let config =
            LawConfig::new(NormalModel::Linear, Separation::Overlap, DampingSpec::Normalised(a)).with_stiffness(1e4);
        let law = Law::new(&config).unwrap();
        let pair = Pair {
            effective_mass: 1e-3,
            effective_radius: 1e-3,
            effective_young: 1e9,
            effective_shear: 4e8,
            friction: 0.0,
        };
        let t0 = (1e-3f64 / 1e4).sqrt();
        let tc = std::f64::consts::PI * t0 / (1.0 - a * a).sqrt();
        let r = step_report(&law, &pair, tc / 50.0, 1.0).unwrap();
        assert!((r.contact_time - tc).abs() < 1e-12 * tc, "{r:?}");
        assert!((r.steps_per_contact - 50.0).abs() < 1e-9, "{r:?}");
        assert!(r.error > TOLERANCE && r.error.is_finite(), "{r:?}");
        assert!(r.advised_dt < r.dt, "{r:?}");
        assert_eq!(r.integration, Integration::Point);
        assert!((r.time_scale - t0).abs() < 1e-15, "{r:?}");
        // bad input names the parameter
        let e = step_report(&law, &pair, -1.0, 1.0).unwrap_err().to_string();
        assert!(e.contains("dt"), "{e}");
        let e = step_report(&law, &pair, 1e-4, 0.0).unwrap_err().to_string();
        assert!(e.contains("max_impact_speed"), "{e}");
        // beyond MAX_RUN_STEPS steps per contact the error is not run
        let r = step_report(&law, &pair, tc / 2e5, 1.0).unwrap();
        assert!(
            r.error.is_nan() && r.error_other.is_nan() && r.advised_dt > r.dt,
            "{r:?}"
        );
    }
}
