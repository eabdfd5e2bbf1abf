//! The time-step report of Ip2_FrictMat_FrictMat_DemContactPhys in the real
//! YADE: printed for the first interaction of each pair of materials (the
//! first step of tests/yade/step_report.py, two interactions of the same
//! two materials: one line), its numbers the core's prediction for that
//! interaction's pair as the CLI's `demcontact accuracy` computes it
//! (tests/hosts/step_report.rs: contact time, steps per contact, worst |Δe|
//! over 8 touch phases for both integrations, the dt for |Δe| <= 1e-3, the
//! stable step, each to the 4 digits printed), and `stepReport=False`
//! silencing it.
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

#[path = "hosts/step_report.rs"]
mod step_report;

use common::{run_yade, scratch, script};
use demcontact::{DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use serde_json::json;

const DT: f64 = 2e-6;

/// Runs the cases; the stdout of each ("CASE k" to the next marker) and
/// the results.
fn run(dir: &std::path::Path, cases: &serde_json::Value) -> (Vec<String>, serde_json::Value) {
    let input = dir.join("cases.json");
    let output = dir.join("results.json");
    std::fs::write(&input, serde_json::to_string_pretty(cases).unwrap()).unwrap();
    assert!(script("step_report.py").exists());
    let (stdout, _) = run_yade(
        dir,
        1,
        "step_report.py",
        &[input.to_str().unwrap(), output.to_str().unwrap()],
    );
    let mut parts = Vec::new();
    let mut current: Option<String> = None;
    for l in stdout.lines() {
        if l.starts_with("CASE ") {
            if let Some(c) = current.take() {
                parts.push(c);
            }
            current = Some(String::new());
        } else if let Some(c) = current.as_mut() {
            c.push_str(l);
            c.push('\n');
        }
    }
    (
        parts,
        serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap(),
    )
}

fn law(model: NormalModel, separation: Separation, e: f64, integration: Integration) -> Law {
    let mut c = LawConfig::new(model, separation, DampingSpec::Restitution(e))
        .with_tangential(TangentialModel::Mindlin, 0.0)
        .with_integration(integration);
    if model == NormalModel::Hertz {
        c = c.with_reference_speed(1.0);
    }
    Law::new(&c).unwrap()
}

fn pair_of(r: &serde_json::Value) -> Pair {
    let p = &r["pair"];
    let f = |k: &str| p[k].as_f64().unwrap();
    Pair {
        effective_mass: f("effectiveMass"),
        effective_radius: f("effectiveRadius"),
        effective_young: f("effectiveYoung"),
        effective_shear: f("effectiveShear"),
        friction: f("friction"),
    }
}

#[test]
fn the_ip2_prints_the_cores_numbers_once_per_pair_of_materials() {
    let dir = scratch("step_report");
    let cases = [
        (NormalModel::Hertz, Separation::Force, 0.5, Integration::Point),
        (NormalModel::Tsuji, Separation::Overlap, 0.3, Integration::StepAverage),
    ];
    let input: Vec<serde_json::Value> = cases
        .iter()
        .map(|(m, s, e, i)| {
            json!({"law": m.name(), "separation": s.name(), "en": e, "integration": i.name(),
                   "referenceSpeed": 1.0, "dt": DT})
        })
        .map(|mut v| {
            if v["law"] != "hertz" {
                v.as_object_mut().unwrap().remove("referenceSpeed");
            }
            v
        })
        .collect();
    let (parts, results) = run(&dir, &serde_json::Value::Array(input));
    for (k, (m, s, e, i)) in cases.iter().enumerate() {
        let r = &results[k];
        assert_eq!(r["real"], json!([true, true]), "{r}");
        let lines = step_report::lines(&parts[k]);
        assert_eq!(
            lines.len(),
            1,
            "two interactions of one pair of materials, one report:\n{}",
            parts[k]
        );
        assert!(
            lines[0].starts_with(
                "demcontact: Ip2_FrictMat_FrictMat_DemContactPhys: time step of contacts between materials \
                 O.materials[0] (FrictMat) and O.materials[1] (FrictMat): "
            ),
            "{}",
            lines[0]
        );
        let p = step_report::parse(lines[0], "O.dt", "Ip2_FrictMat_FrictMat_DemContactPhys.maxImpactSpeed");
        assert_eq!(p.integration, i.name(), "{}", lines[0]);
        let q = step_report::check(
            &p,
            &law(*m, *s, *e, *i),
            &pair_of(r),
            DT,
            step_report::default_max_impact_speed(),
        );
        eprintln!("{m:?} {s:?} {i:?}: {}\n  predicted {q:?}", lines[0]);
    }
}

#[test]
fn step_report_false_silences_it() {
    let dir = scratch("step_report_silent");
    let input = json!([{"law": "tsuji", "separation": "force", "en": 0.5, "stepReport": false, "dt": DT}]);
    let (parts, results) = run(&dir, &input);
    assert_eq!(results[0]["stepReport"], json!(false));
    assert_eq!(results[0]["real"], json!([true, true]));
    assert!(
        step_report::lines(&parts[0]).is_empty(),
        "stepReport=False still printed:\n{}",
        parts[0]
    );
}
