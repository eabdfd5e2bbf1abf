//! Report section 8: restitution against impact speed for the models whose
//! normalised damping depends on it (`ModelInfo::damping_speed_exponent`),
//! for both criteria, each law calibrated to e = 0.6 at its reference
//! speed, with the first-order expansion 1 − C1 d where the model file
//! states C1 (`ModelInfo::first_order_restitution`) and the published forms
//! of e(d) it gives (`ModelInfo::published_restitution`), each beside the
//! reference solver's e of its criterion. Generic over the registry: a new
//! model appears here by its row.

use super::doc::Doc;
use super::{Progress, Resolution};
use crate::table::{num, sci, Table};
use demcontact::{calibration, NormalModel, Separation};

const E_REF: f64 = 0.6;
const SPEEDS: [f64; 9] = [1e-4, 1e-3, 1e-2, 0.1, 0.3, 1.0, 3.0, 10.0, 100.0];

fn models() -> Vec<NormalModel> {
    NormalModel::ALL
        .iter()
        .copied()
        .filter(|m| m.info().damping_speed_exponent != 0.0)
        .collect()
}

pub fn work_units() -> u64 {
    models().len() as u64
}

pub fn write(doc: &mut Doc, _res: &Resolution, p: &Progress) -> Result<(), String> {
    p.section("restitution against impact speed");
    doc.heading(2, "8. Restitution against impact speed");
    doc.para(
        "Models whose dimensionless damping depends on the impact speed v (d ∝ v^p): the law is calibrated to \
         e = 0.6 at its reference speed v_ref under each criterion, and e(v) follows from d(v) = d_ref (v/v_ref)^p \
         and the reference solver. Where the model file states the first-order constant C1 of e = 1 − C1 d + O(d²), \
         it is shown for comparison (docs/physics.md, \"Normal models\"), and so are the published forms of e(d) it \
         gives, each with the reference solver's e minus the published value under the criterion it describes \
         (docs/physics.md, \"Viscoelastic Hertz against the published e(v)\").",
    );
    for model in models() {
        let info = model.info();
        let p_exp = info.damping_speed_exponent;
        let d_ref: Vec<f64> = Separation::ALL
            .iter()
            .map(|&s| calibration::calibrate(model, s, E_REF).map_err(|e| e.to_string()))
            .collect::<Result<_, _>>()?;
        let mut headers = vec!["v/v_ref".to_string()];
        for s in Separation::ALL {
            headers.push(format!("{} ({s})", info.damping_letter));
            headers.push(format!("e ({s})"));
        }
        if info.first_order_restitution.is_some() {
            headers.push("1 − C1 d (force)".into());
        }
        for p in info.published_restitution {
            headers.push(format!("{} ({})", p.form, p.separation));
            headers.push("solver − it".into());
        }
        let h: Vec<&str> = headers.iter().map(|s| s.as_str()).collect();
        let mut t = Table::new(format!("e(v) of the {} model, e = {E_REF} at v_ref", model.name()), &h);
        for v in SPEEDS {
            let mut row = vec![sci(v, 2)];
            let mut d_force = 0.0;
            let mut solved = Vec::new();
            for (i, &s) in Separation::ALL.iter().enumerate() {
                let d = d_ref[i] * v.powf(p_exp);
                let e = calibration::restitution(model, s, d).map_err(|e| e.to_string())?;
                row.push(num(d, 5));
                row.push(num(e, 6));
                if s == Separation::Force {
                    d_force = d;
                }
                solved.push((s, d, e));
            }
            if let Some(c1) = info.first_order_restitution {
                row.push(num(1.0 - c1 * d_force, 6));
            }
            for p in info.published_restitution {
                let &(_, d, e) = solved
                    .iter()
                    .find(|(s, ..)| *s == p.separation)
                    .expect("every criterion is solved");
                let value = (p.restitution)(d);
                row.push(num(value, 6));
                row.push(sci(e - value, 2));
            }
            t.push(row);
        }
        t.note(format!("{}: {}", model.name(), info.formula));
        for p in info.published_restitution {
            t.note(format!("{} ({} criterion): {}", p.form, p.separation, p.source));
        }
        doc.table(&t);
        p.tick();
    }
    Ok(())
}
