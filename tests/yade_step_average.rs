//! `integration='step_average'` in real YADE (Debian's yade-double), against
//! the core (the step-averaged force): head-on collisions at t_c/30 and t_c/100 (the step
//! average also at t_c/50) equal the core's host-identical prediction to
//! 1e-9, and the step average meets the targets on e
//! (tests/hosts/step_average.rs says what is checked). One YADE process runs
//! every case (tests/yade/collision.py). The table of docs/yade.md
//! ("Step-averaged force") is printed with `-- --nocapture`, with YADE's
//! built-in MindlinPhys and ViscElPhys at the same steps.
#![cfg(demcontact_host = "yade")]
// `!(x <= t)` on purpose: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[path = "yade/common.rs"]
mod common;
#[path = "hosts/step_average.rs"]
mod step_average;

use demcontact::{Integration, NormalModel};
use serde_json::{json, Value};
use step_average::*;

/// YADE's case for `collision.py`: body 1 and body 2 (the wall is body 1).
fn case(m: NormalModel, g: Geometry, integration: Integration, dt: f64) -> Value {
    let ((r1, rho1), other) = g.bodies();
    let mut c = match other {
        Some((r2, rho2)) => json!({
            "kind": "spheres", "r1": r1, "density1": rho1, "r2": r2, "density2": rho2,
        }),
        None => json!({"kind": "wall", "r1": r1, "r2": r1, "density2": rho1}),
    };
    for (k, v) in [
        ("law", json!(law_name(m))),
        ("separation", json!("force")),
        ("integration", json!(integration.name())),
        ("en", json!(E)),
        ("speed", json!(SPEED)),
        ("gap", json!(gap(dt))),
        ("dt", json!(dt)),
        ("young", json!(YOUNG)),
        ("poisson", json!(POISSON)),
        ("frictionAngle", json!(FRICTION.atan())),
        ("tangential", json!("mindlin")),
    ] {
        c[k] = v;
    }
    match m {
        NormalModel::Linear => c["kn"] = json!(LINEAR_K),
        NormalModel::Hertz => c["referenceSpeed"] = json!(SPEED),
        _ => {}
    }
    c
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"))
}

#[test]
fn yade_collisions_match_the_core_and_the_targets() {
    let mut cases = Vec::new();
    let mut meta = Vec::new();
    for m in LAWS {
        for g in GEOMETRIES {
            let tc = contact_time(m, &g.pair());
            for integration in INTEGRATIONS {
                for &n in steps_per_contact(integration) {
                    cases.push(case(m, g, integration, tc / n));
                    meta.push((m, g, integration, n));
                }
            }
        }
    }
    // YADE's own laws at the Tsuji case's steps (two equal spheres)
    let tc = contact_time(NormalModel::Tsuji, &Geometry::Equal.pair());
    let builtin = ["mindlin", "viscel"];
    for model in builtin {
        for n in [30.0, 100.0] {
            let mut c = case(NormalModel::Tsuji, Geometry::Equal, Integration::Point, tc / n);
            c["model"] = json!(model);
            cases.push(c);
        }
    }
    let dir = common::scratch("step_average");
    let results = common::run_cases(&dir, 1, "collision.py", &Value::Array(cases.clone()));
    let results = results.as_array().unwrap();
    assert_eq!(results.len(), cases.len());

    let mut failures = Vec::new();
    let mut report = Vec::new();
    let mut rows = Vec::new();
    let mut at = Vec::new();
    for (r, &(m, g, integration, n)) in results.iter().zip(&meta) {
        let c = &r["case"];
        assert_eq!(r["nErrors"].as_i64(), Some(0), "law errors in {c}");
        if f(r, "min_force") < 0.0 {
            failures.push(format!("attractive force {} N in {c}", f(r, "min_force")));
        }
        let check = Check {
            host: "YADE",
            law: m,
            geometry: g,
            integration,
            steps_per_contact: n,
            dt: f(c, "dt"),
            gap: f(c, "gap"),
            pair: g.pair(),
            v0: SPEED,
            e: f(r, "e"),
        };
        report.push(check.run(&mut failures));
        // the peak force, too, is the core's
        let pred = predict(m, integration, &g.pair(), SPEED, f(c, "gap"), f(c, "dt"));
        let peak = f(r, "max_force");
        if !((peak - pred.peak_force).abs() <= 1e-9 * pred.peak_force) {
            failures.push(format!("peak force: YADE {peak} vs core {} in {c}", pred.peak_force));
        }
        if g == Geometry::Equal {
            at.push(f(r, "e"));
            if n == 100.0 {
                rows.push((
                    format!(
                        "demcontact `law='{}', integration='{}'`",
                        law_name(m),
                        integration.name()
                    ),
                    at[0],
                    at[at.len() - 1],
                ));
                at.clear();
            }
        }
    }
    for (k, model) in builtin.iter().enumerate() {
        let (a, b) = (&results[meta.len() + 2 * k], &results[meta.len() + 2 * k + 1]);
        let label = if *model == "mindlin" {
            "YADE `Ip2_FrictMat_FrictMat_MindlinPhys(en=0.5)` (built-in)"
        } else {
            "YADE `ViscElMat(en=0.5)` (built-in)"
        };
        rows.push((label.to_string(), f(a, "e"), f(b, "e")));
    }
    step_average::conclude("YADE", &report, &rows, &failures);
}
