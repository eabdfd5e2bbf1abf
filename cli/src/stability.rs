//! `demcontact stability`: the stiff/extreme table of `demcontact_analysis::stability`.

use super::args::{StabilityArgs, TableFormat};
use super::error::CliError;
use super::table::{num, sci, Cell, Table};
use demcontact_analysis::stability::{self, DampingCase, Row};
use serde_json::json;

/// A number, or "–" when absent or not finite (a rejected case has no results).
fn opt(x: Option<f64>, cell: fn(f64, usize) -> Cell, digits: usize) -> Cell {
    match x {
        Some(v) if v.is_finite() => cell(v, digits),
        _ => Cell {
            text: "–".into(),
            value: serde_json::Value::Null,
        },
    }
}

fn opt_sci(x: Option<f64>, digits: usize) -> Cell {
    opt(x, sci, digits)
}

fn damping_text(d: &DampingCase) -> String {
    match d {
        DampingCase::Restitution(e) => format!("e = {e}"),
        DampingCase::Normalised(a) => format!("damping {a}"),
    }
}

/// The table of rows: what was run, what came out, and whether every check passed.
pub fn stability_table(rows: &[Row]) -> Table {
    let mut t = Table::new(
        "Stiff and extreme cases: reference solver and host scheme",
        &[
            "case",
            "model",
            "separation",
            "damping",
            "t0 [s]",
            "e (reference)",
            "|Δe| vs expected",
            "host dt [s]",
            "|Δe| host",
            "|Δe| RK4",
            "stable dt [s]",
            "δmax/R*",
            "1.5 dt_stable refused",
            "status",
        ],
    );
    for r in rows {
        let sep = r.case.separation.name();
        t.push(vec![
            r.case.label.clone().into(),
            r.case.model.into(),
            sep.into(),
            damping_text(&r.case.damping).into(),
            opt_sci(Some(r.time_scale), 3),
            opt(r.reference.map(|s| s.restitution), num, 6),
            opt_sci(r.reference_error, 2),
            opt_sci(Some(r.verlet_dt), 3),
            opt_sci(r.verlet_error, 2),
            opt_sci(r.rk4_error, 2),
            opt_sci(Some(r.stable_dt), 3),
            opt_sci(Some(r.overlap_over_radius), 2),
            if r.reference.is_some() {
                r.unstable_detected.into()
            } else {
                opt(None, sci, 1)
            },
            (match (r.ok, r.status.as_str()) {
                (true, "ok") => "ok".to_string(),
                (true, s) => format!("ok, {s}"),
                (false, s) => format!("FAILED: {s}"),
            })
            .into(),
        ]);
    }
    let failed = rows.iter().filter(|r| !r.ok).count();
    let rejected = rows.iter().filter(|r| r.case.must_fail && r.ok).count();
    t.note(format!(
        "{} cases: {} passed every check ({rejected} of them invalid on purpose and rejected with an error naming the \
         parameter), {failed} failed. Checks (analysis/src/stability.rs): reference e against the requested or closed-form e, \
         the host scheme at dt = min(0.01 t_c, 0.01 t0, 0.5 dt_stable) within 0.01 of it, an independent RK4 \
         cross-check of the reference, the host scheme at 1.5 dt_stable refused as unstable, every number finite.",
        rows.len(),
        rows.len() - failed,
    ));
    t
}

/// `demcontact stability`.
pub fn run(args: &StabilityArgs) -> Result<String, CliError> {
    let format = if args.json { TableFormat::Json } else { args.format };
    let rows = stability::table();
    let out = match format {
        TableFormat::Json => {
            let failed = rows.iter().filter(|r| !r.ok).count();
            serde_json::to_string_pretty(&json!({ "rows": rows, "failed": failed })).unwrap_or_default() + "\n"
        }
        TableFormat::Markdown => stability_table(&rows).to_markdown(),
        TableFormat::Text => stability_table(&rows).to_text(),
    };
    Ok(out)
}
