//! Report sections 4 to 6: integrator accuracy (work–precision), the
//! stiff/extreme table (`demcontact_analysis::accuracy`, `demcontact_analysis::stability`) and
//! the oblique impacts (`super::oblique_section`).

use super::doc::Doc;
use super::plot::{Axis, Legend, Plot, Series};
use super::{Progress, Resolution};
use crate::accuracy::{advice_table, convergence_table, orders_table};
use demcontact::{calibration, NormalModel, Separation};
use demcontact_analysis::accuracy::{self, Convergence, DtAdvice, Integrator};
use demcontact_analysis::collision::Collision;

type R = Result<(), String>;

const MODELS: &[NormalModel] = NormalModel::ALL;
const SEPARATIONS: [Separation; 2] = [Separation::Overlap, Separation::Force];
const INTEGRATORS: [Integrator; 3] = Integrator::ALL;
/// Restitution of the accuracy study (damping calibrated per model and criterion).
const E_STUDY: f64 = 0.5;
/// Tolerances of the dt advisor table.
const TOLERANCES: [f64; 3] = [1e-2, 1e-3, 1e-4];

struct Grid {
    points: usize,
    phases: usize,
}

fn grid(res: &Resolution) -> Grid {
    if res.quick {
        Grid { points: 6, phases: 2 }
    } else {
        Grid { points: 24, phases: 16 }
    }
}

fn lib<T>(r: demcontact::Result<T>, what: &str) -> Result<T, String> {
    r.map_err(|e| format!("{what}: {e}"))
}

pub fn work_units(res: &Resolution) -> u64 {
    let studies = (MODELS.len() * SEPARATIONS.len() * INTEGRATORS.len()) as u64;
    let advice = (MODELS.len() * SEPARATIONS.len() * TOLERANCES.len()) as u64;
    studies + advice + super::stability_section::work_units() + super::oblique_section::work_units(res)
}

pub fn write(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    accuracy_section(doc, res, p)?;
    super::stability_section::write(doc, res, p)?;
    super::oblique_section::write(doc, res, p)?;
    Ok(())
}

fn integrator_label(i: Integrator) -> &'static str {
    match i {
        Integrator::Verlet => "Verlet (host), point",
        Integrator::StepAverage => "Verlet (host), step average",
        Integrator::Rk4 => "RK4",
    }
}

fn accuracy_section(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    p.section("integrator accuracy (work-precision)");
    let g = grid(res);
    accuracy_intro(doc, &g);
    let studies = studies(&g, p)?;
    work_precision_figure(doc, &studies)?;
    error_vs_dt_figure(doc, &studies)?;
    orders(doc, &studies);
    let rows = advisor_table(doc, &g, p)?;
    host_scheme_finding(doc, &studies, &rows);
    step_average_finding(doc, &studies);
    error_tables(doc, &studies);
    Ok(())
}

/// The heading and what the studies run.
fn accuracy_intro(doc: &mut Doc, g: &Grid) {
    doc.heading(2, "4. Error of fixed-step integration against dt and CPU time");
    doc.para(&format!(
        "Each model and criterion with the damping calibrated for e = {E_STUDY}, integrated with the host scheme \
         (velocity Verlet, the force evaluated once per step from the half-step velocity, the contact end checked \
         once per step: what LIGGGHTS and YADE do), with the host scheme and the law's step-averaged force \
         (`integration step_average`: docs/physics.md, \"Step-averaged force\") and with the RK4 alternative (touch-aligned start, contact end \
         located inside the step), against the reference solution. dt/t0 runs from 0.1 down by √2 over {} steps; \
         the host scheme is run at {} touch phases per dt and the worst error is shown (the error of a host \
         depends on where in a step the first touch falls). CPU time is per collision, measured on this machine \
         (the fastest of at least {} timed runs, repeated until they add up to {} ms; accuracy module docs).",
        g.points,
        g.phases,
        accuracy::TIMING_MIN_REPEATS,
        accuracy::TIMING_MIN_TOTAL * 1e3
    ));
}

/// Every model × criterion × integrator with the damping calibrated for [`E_STUDY`].
fn studies(g: &Grid, p: &Progress) -> Result<Vec<Convergence>, String> {
    let dts = accuracy::dt_grid(0.1, 2f64.sqrt(), g.points);
    let mut studies: Vec<Convergence> = Vec::new();
    for &model in MODELS {
        for sep in SEPARATIONS {
            let d = lib(calibration::calibrate(model, sep, E_STUDY), "calibrate")?;
            for integ in INTEGRATORS {
                // The library times every point repeatedly (fastest run kept).
                let c = lib(
                    accuracy::convergence(model, sep, d, integ, &dts, g.phases),
                    "accuracy study",
                )?;
                studies.push(c);
                p.tick();
            }
        }
    }
    Ok(studies)
}

/// The error a panel shows.
#[derive(Clone, Copy, PartialEq)]
enum Quantity {
    Restitution,
    ContactTime,
    PeakForce,
}

/// A panel: one model, x = CPU time or dt, y = one of the three errors.
fn panel(studies: &[Convergence], model: NormalModel, x_cpu: bool, q: Quantity) -> Plot {
    let name = model.name();
    let (what, y_label) = match q {
        Quantity::Restitution => ("error in e", "max |e - e_ref| over touch phases"),
        Quantity::ContactTime => ("error in contact time", "max relative error of t_c"),
        Quantity::PeakForce => ("error in peak force", "max relative error of F_peak"),
    };
    let mut pl = Plot::new(
        format!("{name}: {what}"),
        if x_cpu {
            "CPU time per collision [s]"
        } else {
            "time step dt/t0"
        },
        y_label,
    );
    pl.x_axis = Axis::Log;
    pl.y_axis = Axis::Log;
    // The empty corner: errors fall with cost and rise with dt.
    pl.legend = if x_cpu { Legend::UpperRight } else { Legend::LowerRight };
    for c in studies.iter().filter(|c| c.model == name) {
        let color = if c.separation == Separation::Overlap { 0 } else { 1 }
            + if c.integrator == Integrator::StepAverage { 2 } else { 0 };
        let pts = c
            .points
            .iter()
            .map(|p| {
                let y = match q {
                    Quantity::Restitution => p.error_restitution,
                    Quantity::ContactTime => p.error_contact_time,
                    Quantity::PeakForce => p.error_peak_force,
                };
                (if x_cpu { p.cpu_seconds } else { p.dt }, y)
            })
            .collect();
        let s = Series::line(
            format!("{}, {}", integrator_label(c.integrator), c.separation.name()),
            pts,
            color,
        )
        .with_markers();
        pl.series
            .push(if c.integrator == Integrator::Rk4 { s.dashed() } else { s });
    }
    pl
}

/// Figure: worst error in e against CPU time, one panel per model and a legend panel.
fn work_precision_figure(doc: &mut Doc, studies: &[Convergence]) -> R {
    let panel = |m: NormalModel, x_cpu: bool, q: Quantity| panel(studies, m, x_cpu, q);
    let mut wp: Vec<Plot> = MODELS.iter().map(|&m| panel(m, true, Quantity::Restitution)).collect();
    let shared = wp[0]
        .series
        .iter()
        .map(|s| Series {
            points: Vec::new(),
            ..s.clone()
        })
        .collect();
    for pl in wp.iter_mut() {
        pl.legend = Legend::Hidden;
    }
    wp.push(Plot::legend_panel("Integrator, separation", shared));
    doc.figure(
        "work_precision.svg",
        "Work–precision: worst error in e against CPU time per collision, host scheme (solid) and RK4 (dashed), \
         overlap (blue) and force (orange) criterion. Errors of zero (RK4 at the reference's precision) are not \
         drawn on the log axes.",
        &wp,
        2,
        (560, 420),
    )
}

/// Figure: the three errors against dt, one row per quantity.
fn error_vs_dt_figure(doc: &mut Doc, studies: &[Convergence]) -> R {
    let panel = |m: NormalModel, x_cpu: bool, q: Quantity| panel(studies, m, x_cpu, q);
    let ed: Vec<Plot> = [Quantity::Restitution, Quantity::ContactTime, Quantity::PeakForce]
        .into_iter()
        .flat_map(|q| MODELS.iter().map(move |&m| (m, q)))
        .map(|(m, q)| panel(m, false, q))
        .enumerate()
        // One legend (Hertz e panel, in its empty lower right corner) serves all nine panels.
        .map(|(i, mut pl)| {
            if i != 1 {
                pl.legend = Legend::Hidden;
            }
            pl
        })
        .collect();
    doc.figure(
        "error_vs_dt.svg",
        "Errors against the time step (same runs): restitution (top), contact time (middle; the host counts whole \
         steps), peak force (bottom). The slopes are the observed orders of the next table.",
        &ed,
        3,
        (520, 420),
    )
}

/// Table: the observed and expected orders of every study.
fn orders(doc: &mut Doc, studies: &[Convergence]) {
    let mut t = orders_table(studies);
    t.note(
        "Orders are least-squares slopes of log error against log dt (e: phase-mean error). The expected column \
         is `accuracy::expected_order`, derived in analysis/src/accuracy.rs: the host scheme sees the dashpot with the \
         half-step velocity and the force jump at touch (paper eq. 5), the RK4 alternative starts at the touch and \
         locates the contact end inside the step.",
    );
    doc.table(&t);
}

/// Table: the dt advisor for every model and criterion at each of [`TOLERANCES`].
fn advisor_table(doc: &mut Doc, g: &Grid, p: &Progress) -> Result<Vec<(String, DtAdvice)>, String> {
    // dt advisor.
    p.section("dt advisor");
    let mut rows = Vec::new();
    for &model in MODELS {
        for sep in SEPARATIONS {
            let c = lib(
                Collision::normalised(
                    model,
                    sep,
                    lib(calibration::calibrate(model, sep, E_STUDY), "calibrate")?,
                ),
                "collision",
            )?;
            for tol in TOLERANCES {
                let a = lib(accuracy::advise_dt(&c, Integrator::Verlet, tol, g.phases), "dt advisor")?;
                rows.push((format!("{} {}, e = {E_STUDY}", model.name(), sep.name()), a));
                p.tick();
            }
        }
    }
    doc.table(&advice_table(&rows, false));
    Ok(rows)
}

/// The study of `model` with the force criterion and `integ`.
fn study<'a>(studies: &'a [Convergence], model: &str, integ: Integrator) -> Option<&'a Convergence> {
    studies
        .iter()
        .find(|c| c.model == model && c.separation == Separation::Force && c.integrator == integ)
}

/// Finding: the host scheme's and RK4's orders and the dt a host needs.
fn host_scheme_finding(doc: &mut Doc, studies: &[Convergence], rows: &[(String, DtAdvice)]) {
    let tol = 1e-3;
    let pick = |case: &str| {
        rows.iter()
            .find(|(c, a)| c.starts_with(case) && a.tolerance == tol)
            .map_or(f64::NAN, |(_, a)| a.dt_over_contact_time)
    };
    let study = |model: &str, integ: Integrator| study(studies, model, integ);
    let order = |model: &str, integ: Integrator| study(model, integ).map_or(f64::NAN, |c| c.order_restitution);
    let expected =
        |model: &str, integ: Integrator| study(model, integ).map_or(f64::NAN, |c| c.expected_order_restitution);
    doc.finding(format!(
        "With damping the host scheme (velocity Verlet) converges in e with observed order {:.2} (Tsuji, force \
         criterion; theory {:.2}); the RK4 alternative reaches order {:.2} for the linear law and {:.2} for Tsuji, \
         at a cost per step of four force evaluations. For |Δe| ≤ {tol:.0e} at any touch phase a host needs \
         dt ≤ {:.1e} t_c (linear, force criterion) and dt ≤ {:.1e} t_c (Tsuji, force criterion), t_c the contact \
         time (Table 5, Figures 5–6).",
        order("tsuji", Integrator::Verlet),
        expected("tsuji", Integrator::Verlet),
        order("linear", Integrator::Rk4),
        order("tsuji", Integrator::Rk4),
        pick("linear force"),
        pick("tsuji force"),
    ));
}

/// Finding: the step-averaged force against the point force.
fn step_average_finding(doc: &mut Doc, studies: &[Convergence]) {
    let study = |model: &str, integ: Integrator| study(studies, model, integ);
    let order = |model: &str, integ: Integrator| study(model, integ).map_or(f64::NAN, |c| c.order_restitution);
    let expected =
        |model: &str, integ: Integrator| study(model, integ).map_or(f64::NAN, |c| c.expected_order_restitution);
    let worst_at = |model: &str, fraction: f64| {
        study(model, Integrator::StepAverage).map_or(f64::NAN, |c| {
            c.points
                .iter()
                .filter(|p| p.dt_over_contact_time <= fraction)
                .map(|p| p.error_restitution)
                .fold(f64::NAN, f64::max)
        })
    };
    let point_at = |model: &str, fraction: f64| {
        study(model, Integrator::Verlet).map_or(f64::NAN, |c| {
            c.points
                .iter()
                .filter(|p| p.dt_over_contact_time <= fraction)
                .map(|p| p.error_restitution)
                .fold(f64::NAN, f64::max)
        })
    };
    doc.finding(format!(
        "The same host scheme with the step-averaged force converges at order {:.2} (Tsuji, force criterion; \
         theory {:.2}): at dt ≤ t_c/50 its error in e is at most {:.1e} against {:.1e} with the point force, and \
         at dt ≤ t_c/100 {:.1e} against {:.1e}, for about the same CPU time per collision (Figures 5–6).",
        order("tsuji", Integrator::StepAverage),
        expected("tsuji", Integrator::StepAverage),
        worst_at("tsuji", 0.02),
        point_at("tsuji", 0.02),
        worst_at("tsuji", 0.01),
        point_at("tsuji", 0.01),
    ));
}

/// Appendix material: the full error table of every study.
fn error_tables(doc: &mut Doc, studies: &[Convergence]) {
    doc.heading(3, "Error tables of every study");
    for c in studies {
        doc.table(&convergence_table(c));
    }
}
