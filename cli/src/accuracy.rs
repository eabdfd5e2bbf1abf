//! `demcontact accuracy`: error of the fixed-step integrators against dt and CPU
//! time (from `demcontact_analysis::accuracy`), and the dt advisor.

use super::args::{AccuracyArgs, IntegratorChoice, TableFormat};
use super::error::CliError;
use super::table::{num, sci, Table};
use demcontact::{calibration, NormalModel, Separation};
use demcontact_analysis::accuracy::{self, Convergence, DtAdvice, Integrator};
use demcontact_analysis::collision::{reference, Collision};
use serde_json::json;

/// Integrators selected by `--integrator`.
pub fn integrators(choice: IntegratorChoice) -> Vec<Integrator> {
    match choice {
        IntegratorChoice::Verlet => vec![Integrator::Verlet],
        IntegratorChoice::Rk4 => vec![Integrator::Rk4],
        IntegratorChoice::StepAverage => vec![Integrator::StepAverage],
        IntegratorChoice::Both => vec![Integrator::Verlet, Integrator::Rk4],
        IntegratorChoice::All => Integrator::ALL.to_vec(),
    }
}

/// One convergence study as a table: errors and cost against dt.
pub fn convergence_table(c: &Convergence) -> Table {
    let mut t = Table::new(
        format!(
            "{} {}, {} separation, damping {:.6} (e = {:.4}): error against dt",
            c.integrator.name(),
            c.model,
            c.separation.name(),
            c.damping,
            c.reference.restitution
        ),
        &[
            "dt/t0",
            "dt/tc",
            "max |Δe|",
            "mean |Δe|",
            "max rel. err. tc",
            "max rel. err. F_peak",
            "force evals",
            "CPU µs",
        ],
    );
    for p in &c.points {
        t.push(vec![
            sci(p.dt, 3),
            sci(p.dt_over_contact_time, 3),
            sci(p.error_restitution, 3),
            sci(p.mean_error_restitution, 3),
            sci(p.error_contact_time, 3),
            sci(p.error_peak_force, 3),
            num(p.force_evaluations, 4),
            num(p.cpu_seconds * 1e6, 3),
        ]);
    }
    t.note(format!(
        "Max and mean over {} touch phase(s) per dt. Observed orders: e {:.2} (expected {:.2}), contact time {:.2}, peak force {:.2}.",
        c.phases, c.order_restitution, c.expected_order_restitution, c.order_contact_time, c.order_peak_force
    ));
    t
}

/// Observed against expected orders of every study.
pub fn orders_table(studies: &[Convergence]) -> Table {
    let mut t = Table::new(
        "Observed order of convergence (slope of log error against log dt)",
        &[
            "model",
            "separation",
            "integrator",
            "damping",
            "e",
            "order e",
            "expected",
            "order tc",
            "order F_peak",
        ],
    );
    for c in studies {
        t.push(vec![
            c.model.into(),
            c.separation.name().into(),
            c.integrator.name().into(),
            num(c.damping, 5),
            num(c.reference.restitution, 4),
            num(c.order_restitution, 3),
            num(c.expected_order_restitution, 3),
            num(c.order_contact_time, 3),
            num(c.order_peak_force, 3),
        ]);
    }
    t
}

/// The dt advisor's answers as a table.
pub fn advice_table(rows: &[(String, DtAdvice)], physical: bool) -> Table {
    let mut t = Table::new(
        "Largest dt meeting the requested error in e (dt advisor)",
        &[
            "case",
            "integrator",
            "tolerance |Δe|",
            if physical { "dt [s]" } else { "dt/t0" },
            "dt/tc",
            "verified |Δe|",
            if physical { "stable dt [s]" } else { "stable dt/t0" },
        ],
    );
    for (case, a) in rows {
        t.push(vec![
            case.clone().into(),
            a.integrator.name().into(),
            sci(a.tolerance, 2),
            sci(if physical { a.dt } else { a.dt_normalised }, 4),
            sci(a.dt_over_contact_time, 3),
            sci(a.verified_error, 3),
            sci(a.stable_dt, 4),
        ]);
    }
    t.note(
        "The error of a host oscillates with dt and with the touch phase; the advisor fits the worst-phase \
         envelope and verifies the answer at dt, 0.9 dt and 0.8 dt with 4× as many phases.",
    );
    t
}

fn models(m: Option<NormalModel>) -> Vec<NormalModel> {
    match m {
        Some(m) => vec![m],
        None => NormalModel::ALL.to_vec(),
    }
}

fn separations(s: Option<Separation>) -> Vec<Separation> {
    match s {
        Some(s) => vec![s],
        None => Separation::ALL.to_vec(),
    }
}

/// `demcontact accuracy`.
pub fn run(args: &AccuracyArgs) -> Result<String, CliError> {
    let format = if args.json { TableFormat::Json } else { args.format };
    if args.physical.any() && args.target_error.is_none() {
        return Err(CliError::usage(
            "physical parameters (--young, --speed, ...) apply to the dt advisor only: add --target-error ERR \
             (the error studies are in normalised units, valid for every pair)",
        ));
    }
    let e = args.restitution;
    let dts = accuracy::dt_grid(args.largest_dt, 2f64.sqrt(), args.points as usize);
    let flag = if args.damping.is_some() {
        "--damping"
    } else {
        "--restitution"
    };
    let mut studies = Vec::new();
    for model in models(args.model) {
        for sep in separations(args.separation) {
            let damping = match args.damping {
                Some(d) => d,
                None => calibration::calibrate(model, sep, e).map_err(|e| CliError::core(e, flag))?,
            };
            // the smallest step of the grid takes at most the solvers' number
            // of steps (refused before the study, not after hours)
            let unit = Collision::normalised(model, sep, damping).map_err(|e| CliError::core(e, flag))?;
            let r = reference::solve(&unit).map_err(|e| CliError::core(e, flag))?;
            let smallest = dts.iter().copied().fold(f64::INFINITY, f64::min);
            super::collide::check_step_count(r.contact_time, 1.0, smallest, false, "--largest-dt")?;
            for integ in integrators(args.integrator) {
                studies.push(
                    accuracy::convergence(model, sep, damping, integ, &dts, args.phases as usize)
                        .map_err(|e| CliError::core_dt(e, flag, "--largest-dt"))?,
                );
            }
        }
    }
    let mut advice = Vec::new();
    if let Some(tol) = args.target_error {
        let (model, sep) = match (args.model, args.separation) {
            (Some(m), Some(s)) => (m, s),
            _ => {
                return Err(CliError::usage(
                    "--target-error needs --model and --separation (the advice is for one law)",
                ))
            }
        };
        let law = super::args::LawArgs {
            model,
            separation: sep,
            damping: args.damping,
            restitution: if args.damping.is_some() { None } else { Some(e) },
            // the integrator chooses the mode (accuracy::Integrator::prepare)
            integration: demcontact::Integration::Point,
        };
        let (c, physical) = super::collide::collision(&law, &args.physical)?;
        for integ in integrators(args.integrator) {
            let a = accuracy::advise_dt(&c, integ, tol, args.phases as usize)
                .map_err(|e| CliError::core(e, "--target-error"))?;
            let case = format!("{} {}{}", model.name(), sep.name(), if physical { " (SI)" } else { "" });
            advice.push((case, a));
        }
        if physical {
            return Ok(render(&[], &advice, true, format));
        }
    }
    Ok(render(&studies, &advice, false, format))
}

fn render(studies: &[Convergence], advice: &[(String, DtAdvice)], physical: bool, format: TableFormat) -> String {
    match format {
        TableFormat::Json => {
            let j = json!({
                "studies": studies,
                "advice": advice.iter().map(|(c, a)| json!({"case": c, "advice": a})).collect::<Vec<_>>(),
            });
            serde_json::to_string_pretty(&j).unwrap_or_default() + "\n"
        }
        TableFormat::Text | TableFormat::Markdown => {
            let mut tables = Vec::new();
            if !studies.is_empty() {
                tables.push(orders_table(studies));
                tables.extend(studies.iter().map(convergence_table));
            }
            if !advice.is_empty() {
                tables.push(advice_table(advice, physical));
            }
            let render = |t: &Table| {
                if format == TableFormat::Markdown {
                    t.to_markdown()
                } else {
                    t.to_text()
                }
            };
            tables.iter().map(render).collect::<Vec<_>>().join("\n")
        }
    }
}
