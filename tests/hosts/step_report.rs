//! The time-step report every host prints at the start of a run (the core's
//! `dc_law_step_report` through demcontact::host::step_report): the line
//! parsed back into numbers, and those numbers predicted the way the CLI's
//! `demcontact accuracy` computes them (the analysis's reference solver,
//! its convergence study at the host's dt/t0 with the CLI's 8 touch phases,
//! and its dt advisor at --target-error 1e-3), compared at the printed
//! precision.
#![allow(dead_code)]

use demcontact::{Integration, Law, Pair};
use demcontact_analysis::accuracy::{self, Integrator};
use demcontact_analysis::collision::{reference, Collision};

/// The numbers of one printed report.
#[derive(Debug, Clone, PartialEq)]
pub struct Printed {
    pub dt: f64,
    pub contact_time: f64,
    pub steps: f64,
    pub speed: f64,
    pub error: f64,
    pub integration: String,
    pub error_other: f64,
    pub other: String,
    pub advised_dt: f64,
    pub stable_dt: f64,
}

/// The speed a deck or script that leaves max_impact_speed unset checks
/// at: the core's table default.
pub fn default_max_impact_speed() -> f64 {
    demcontact::parameter::default_value(demcontact::parameter::id::MAX_IMPACT_SPEED)
}

/// The lines of `text` that are time-step reports ("time step of ...").
pub fn lines(text: &str) -> Vec<&str> {
    text.lines()
        .filter(|l| l.contains("time step of ") && l.contains("contact time t_c"))
        .collect()
}

/// The first number at the start of `s` (after spaces).
fn number(s: &str) -> f64 {
    let s = s.trim_start();
    let end = s
        .find(|c: char| c.is_whitespace() || c == ',' || c == ';' || c == ')')
        .unwrap_or(s.len());
    s[..end].parse().unwrap_or_else(|_| panic!("no number at {s:?}"))
}

/// What follows `key` in `line`.
fn after<'a>(line: &'a str, key: &str) -> &'a str {
    let at = line.find(key).unwrap_or_else(|| panic!("no {key:?} in {line:?}"));
    &line[at + key.len()..]
}

/// The integration named in "(integration point)" or "(...integration='point')".
fn integration_word(s: &str) -> String {
    let inner = &s[s.find('(').unwrap() + 1..s.find(')').unwrap()];
    inner.rsplit([' ', '=']).next().unwrap().trim_matches('\'').to_string()
}

/// Parses one report line (`time_step`: the host's name of its step,
/// "timestep" or "O.dt"; `speed`: its name of max_impact_speed).
pub fn parse(line: &str, time_step: &str, speed: &str) -> Printed {
    let dt = number(after(line, &format!(": {time_step} = ")));
    let tc = number(after(line, "contact time t_c "));
    let steps = number(after(after(line, "contact time t_c "), " = "));
    let v = number(after(line, &format!(" at {speed} = ")));
    let worst = after(line, "touch phases ");
    let error = number(worst);
    let integration = integration_word(worst);
    let rest = &worst[worst.find("), ").unwrap() + 3..];
    let error_other = number(rest);
    let other = integration_word(rest);
    let advised_dt = number(after(after(line, " needs "), "<= "));
    let stable_dt = number(after(line, "; stable below "));
    Printed {
        dt,
        contact_time: tc,
        steps,
        speed: v,
        error,
        integration,
        error_other,
        other,
        advised_dt,
        stable_dt,
    }
}

/// The prediction of a report, by the CLI's route.
#[derive(Debug, Clone, PartialEq)]
pub struct Predicted {
    pub contact_time: f64,
    pub steps: f64,
    pub error_point: f64,
    pub error_step_average: f64,
    pub advised_dt: f64,
}

/// The report's numbers for `law`'s contact of `pair` at `dt`, hit at `v`:
/// t_c of the reference solver, the worst |Δe| of `accuracy::convergence`
/// at dt/t0 for both integrations (8 phases, the CLI's default) and
/// `accuracy::advise_dt` at 1e-3 for the law's integration.
pub fn predict(law: &Law, pair: &Pair, dt: f64, v: f64) -> Predicted {
    let c = Collision::new(*law, *pair, v).unwrap();
    let n = c.normalise().unwrap();
    let t0 = n.scales.time;
    let tc = reference::solve(&c).unwrap().contact_time;
    let model = n.model.normal_model();
    let worst = |i: Integrator| {
        accuracy::convergence(model, n.separation, n.model.damping(), i, &[dt / t0], 8)
            .map(|s| s.points[0].error_restitution)
            .unwrap_or(f64::INFINITY)
    };
    let chosen = match law.config().integration {
        Integration::Point => Integrator::Verlet,
        Integration::StepAverage => Integrator::StepAverage,
    };
    Predicted {
        contact_time: tc,
        steps: tc / dt,
        error_point: worst(Integrator::Verlet),
        error_step_average: worst(Integrator::StepAverage),
        advised_dt: accuracy::advise_dt(&c, chosen, 1e-3, 8).unwrap().dt,
    }
}

/// `printed` (4 significant digits: within 5e-4 relative, plus the
/// rounding of the host's own copy of its inputs, 1e-9) against `exact`.
pub fn close(what: &str, printed: f64, exact: f64) {
    assert!(
        (printed - exact).abs() <= 5.001e-4 * exact.abs() + 1e-300,
        "{what}: printed {printed:e}, predicted {exact:e}"
    );
}

/// Every number of `p` against the prediction for `law` and `pair`.
pub fn check(p: &Printed, law: &Law, pair: &Pair, dt: f64, v: f64) -> Predicted {
    close("timestep", p.dt, dt);
    close("max_impact_speed", p.speed, v);
    let q = predict(law, pair, dt, v);
    close("contact time", p.contact_time, q.contact_time);
    assert!(
        (p.steps - q.steps).abs() <= 0.05 + 5e-4 * q.steps,
        "steps: {p:?} against {q:?}"
    );
    let (point, average) = match p.integration.as_str() {
        "point" => (p.error, p.error_other),
        "step_average" => (p.error_other, p.error),
        other => panic!("integration {other}"),
    };
    close("|Δe| point", point, q.error_point);
    close("|Δe| step_average", average, q.error_step_average);
    close("advised dt", p.advised_dt, q.advised_dt);
    close("stable dt", p.stable_dt, law.stable_timestep(pair, v).unwrap());
    q
}
