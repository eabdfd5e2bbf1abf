//! Head-on collisions in real YADE (Debian's yade-double) with the demcontact
//! law, against the core's own prediction:
//!
//! - YADE's restitution equals the core's fixed-step prediction
//!   (`collision::fixed_step::solve`, the host scheme, at the same dt and
//!   initial gap) to 1e-9 relative, and so do the peak force and the number
//!   of steps with force;
//! - YADE's restitution equals the core's reference value
//!   (`collision::reference::solve`, = the requested e: exact calibration)
//!   within the discretisation error of that dt, measured over the touch
//!   phase, and that error shrinks with dt;
//! - with separation='force' no attractive force ever acts;
//! - pair constants built by the shim equal the core's;
//! - the same cases with -j 1 and -j 2 give identical results.
//!
//! Needs `cargo test -p demcontact-yade` (YADE 2023.02a installed).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::collision::fixed_step::{self, FixedStep};
use demcontact_analysis::collision::{reference, Collision, Outcome};
use serde_json::{json, Value};

const YOUNG: f64 = 5e6;
const POISSON: f64 = 0.45;
const FRICTION_ANGLE: f64 = 0.46;

fn model(s: &str) -> NormalModel {
    match s {
        "linear" => NormalModel::Linear,
        "hertz" => NormalModel::Hertz,
        _ => NormalModel::Tsuji,
    }
}

fn separation(s: &str) -> Separation {
    if s == "force" {
        Separation::Force
    } else {
        Separation::Overlap
    }
}

fn f(c: &Value, k: &str) -> f64 {
    c[k].as_f64().unwrap_or_else(|| panic!("case has no {k}: {c}"))
}

/// The value of a MatchMaker's matches for the case's two materials (ids 0
/// and 1), as YADE's MatchMaker gives it (either order).
fn matched(c: &Value, key: &str) -> Option<f64> {
    c[key].as_array().map(|ms| {
        let m = ms
            .iter()
            .find(|m| {
                let ids = (m[0].as_f64().unwrap(), m[1].as_f64().unwrap());
                ids == (0.0, 1.0) || ids == (1.0, 0.0)
            })
            .unwrap_or_else(|| panic!("{key} has no match for materials 0, 1 in {c}"));
        m[2].as_f64().unwrap()
    })
}

/// The requested e of a case's pair: the Ip2's MatchMaker (`enMatch`), else
/// the mean of the two bodies' en, where a DemContactMat (`matEn1`/`matEn2`)
/// or a ViscElMat (`vEn`) has its own and a FrictMat the Ip2's.
fn pair_en(c: &Value) -> f64 {
    if let Some(e) = matched(c, "enMatch") {
        return e;
    }
    let en = c["vEn"].as_f64().unwrap_or(f(c, "en"));
    0.5 * (c["matEn1"].as_f64().unwrap_or(en) + c["matEn2"].as_f64().unwrap_or(en))
}

/// The pair's friction: tan of the Ip2's frictAngle MatchMaker (`frictMatch`),
/// else of the materials' common friction angle.
fn pair_friction(c: &Value) -> f64 {
    matched(c, "frictMatch").unwrap_or(FRICTION_ANGLE).tan()
}

/// The law and pair of one case, built by the core alone.
fn law_and_pair(c: &Value) -> (Law, Pair) {
    let mut cfg = LawConfig::new(
        model(c["law"].as_str().unwrap()),
        separation(c["separation"].as_str().unwrap()),
        DampingSpec::Restitution(pair_en(c)),
    );
    if let Some(k) = c["kn"].as_f64() {
        cfg = cfg.with_stiffness(k);
    }
    if let Some(v) = c["referenceSpeed"].as_f64() {
        cfg = cfg.with_reference_speed(v);
    }
    if let Some(tc) = c["tc"].as_f64() {
        cfg = cfg.with_contact_time(tc);
    }
    if let Some(et) = c["et"].as_f64() {
        cfg = cfg.with_tangential_restitution(et);
    }
    let law = Law::new(&cfg).unwrap();
    let r2 = f(c, "r2");
    let rho2 = c["density2"].as_f64().unwrap_or(2500.0);
    let b2 = Body::sphere(YOUNG, POISSON, r2, rho2);
    let b1 = match c["kind"].as_str().unwrap() {
        "spheres" => Body::sphere(YOUNG, POISSON, f(c, "r1"), c["density1"].as_f64().unwrap_or(2500.0)),
        // a sphere YADE does not move: its own radius, infinite mass
        "fixedsphere" => Body {
            mass: f64::INFINITY,
            ..Body::sphere(YOUNG, POISSON, f(c, "r1"), 2500.0)
        },
        _ => Body::wall(YOUNG, POISSON),
    };
    // i = body 2, j = body 1 (YADE's normal points from 1 to 2)
    let pair = Pair::from_bodies(&b2, &b1, pair_friction(c)).unwrap();
    (law, pair)
}

/// The core's collision of one case.
fn collision(c: &Value) -> Collision {
    let (law, pair) = law_and_pair(c);
    Collision::new(law, pair, f(c, "speed")).unwrap()
}

/// The core's fixed-step prediction (`collision::fixed_step::solve`: the
/// host scheme, force from x_n and v_{n-1/2}, see its module docs) at this
/// dt and initial gap.
fn predict(c: &Value, dt: f64, gap: f64) -> Outcome {
    fixed_step::solve(&collision(c), &FixedStep { dt, initial_gap: gap }).unwrap()
}

fn cases() -> Vec<Value> {
    let mut v = Vec::new();
    // R = 5 mm glass-like beads, E = 5 MPa: contact times ~1 ms; dt = 1 us
    // gives 700..2500 steps per contact. The gaps put the touch inside a step
    // (gap/(v dt) = 66.7, 13.3, 25.9 steps): a touch exactly at a step
    // boundary is ill-conditioned (rounding of x decides whether the first
    // contact step is n or n+1, which moves e by the first-step error).
    for law in ["linear", "hertz", "tsuji"] {
        for sep in ["overlap", "force"] {
            for (k, en) in [0.2, 0.5, 0.9].into_iter().enumerate() {
                for (l, speed) in [0.3, 1.5].into_iter().enumerate() {
                    let unequal = (k + l) % 2 == 1;
                    let mut c = json!({
                        "kind": "spheres", "law": law, "separation": sep, "en": en, "speed": speed,
                        "r1": 5e-3, "r2": if unequal { 3e-3 } else { 5e-3 },
                        "density1": 2500.0, "density2": if unequal { 7800.0 } else { 2500.0 },
                        "gap": 2e-5, "dt": 1e-6, "tangential": "mindlin",
                    });
                    if law == "linear" {
                        c["kn"] = json!(2e4);
                    }
                    if law == "hertz" {
                        // Hertz + constant dashpot: e depends on the speed;
                        // the core calibrates it at the impact speed
                        c["referenceSpeed"] = json!(speed);
                    }
                    v.push(c);
                }
            }
        }
    }
    for (kind, law, sep, en) in [
        ("wall", "tsuji", "force", 0.3),
        ("wall", "linear", "overlap", 0.6),
        ("facet", "tsuji", "overlap", 0.5),
        ("facet", "linear", "force", 0.4),
        ("wall", "hertz", "force", 0.5),
        ("fixedsphere", "tsuji", "force", 0.5),
        ("fixedsphere", "linear", "overlap", 0.3),
    ] {
        let mut c = json!({
            "kind": kind, "law": law, "separation": sep, "en": en, "speed": 0.8,
            "r1": 5e-3, "r2": 4e-3, "density2": 2500.0, "gap": 2.07e-5, "dt": 1e-6, "tangential": "mindlin",
        });
        if law == "linear" {
            c["kn"] = json!(2e4);
        }
        if law == "hertz" {
            c["referenceSpeed"] = json!(0.8);
        }
        v.push(c);
    }
    // per-material restitution: DemContactMat en 0.3 and 0.7 -> pair e 0.5;
    // a wall of plain FrictMat (the Ip2's en 0.9) and a DemContactMat sphere
    // of en 0.5 -> 0.7
    v.push(json!({
        "kind": "spheres", "law": "tsuji", "separation": "force", "en": 0.9, "matEn1": 0.3, "matEn2": 0.7,
        "speed": 1.5, "r1": 5e-3, "r2": 5e-3, "gap": 2e-5, "dt": 1e-6, "tangential": "mindlin",
    }));
    v.push(json!({
        "kind": "wall", "law": "tsuji", "separation": "force", "en": 0.9, "matEn2": 0.5,
        "speed": 0.8, "r1": 5e-3, "r2": 4e-3, "gap": 2.07e-5, "dt": 1e-6, "tangential": "mindlin",
    }));
    // per-pair values as MatchMakers, the DEM2020 benchmark's table (ids 0,
    // 1 for M1, M2; a steel wall 0 for a sphere 1): M1-M2 e 0.45, friction
    // 0.2; M1-steel e 0.4, friction 0.2
    let (f2, f3) = (0.2f64.atan(), 0.3f64.atan());
    v.push(json!({
        "kind": "spheres", "law": "tsuji", "separation": "force", "en": 0.9, "speed": 1.2, "r1": 5e-3, "r2": 4e-3,
        "gap": 2e-5, "dt": 1e-6, "tangential": "mindlin",
        "enMatch": [[0, 1, 0.45], [0, 0, 0.5], [1, 1, 0.4]], "frictMatch": [[0, 1, f2], [0, 0, f3], [1, 1, 0.4f64.atan()]],
    }));
    v.push(json!({
        "kind": "wall", "law": "tsuji", "separation": "overlap", "en": 0.9, "speed": 0.8, "r1": 5e-3, "r2": 4e-3,
        "gap": 2.07e-5, "dt": 1e-6, "tangential": "mindlin", "enMatch": [[1, 0, 0.4]], "frictMatch": [[0, 1, f2]],
    }));
    // YADE's ViscElMat parameterisation: both materials ViscElMat(tc, en, et);
    // the linear law with k from tc for the criterion (t_c = 1 ms: 1000 steps)
    for (kind, sep, en) in [
        ("spheres", "force", 0.3),
        ("spheres", "overlap", 0.6),
        ("wall", "force", 0.05),
    ] {
        v.push(json!({
            "kind": kind, "law": "linear", "separation": sep, "en": 0.9, "vEn": en, "tc": 1e-3, "et": 0.5,
            "speed": 0.7, "r1": 5e-3, "r2": 4e-3, "gap": 2.07e-5, "dt": 1e-6, "tangential": "linear",
        }));
    }
    v
}

fn run(threads: usize, dir: &std::path::Path) -> Vec<Value> {
    let r = common::run_cases(dir, threads, "collision.py", &Value::Array(cases()));
    r.as_array().unwrap().clone()
}

#[test]
fn yade_restitution_matches_core_prediction_and_request() {
    let dir = common::scratch("collision");
    let results = run(1, &dir);
    assert_eq!(results.len(), cases().len());
    let mut failures = Vec::new();
    for r in &results {
        let c = &r["case"];
        let dt = f(c, "dt");
        let e_yade = f(r, "e");
        assert_eq!(r["nErrors"].as_i64(), Some(0), "law errors in {c}");

        // pair constants: the shim's (from YADE's bodies) against the core's
        let (_, pair) = law_and_pair(c);
        let p = &r["pair"];
        // the interaction's per-pair values: en exactly the MatchMaker's or
        // the materials', friction tan of the MatchMaker's angle (as YADE's
        // own Ip2), tc and et the ViscElMat's
        assert_eq!(f(p, "en"), pair_en(c), "en of the interaction in {c}");
        // (tan in YADE's C++ and in Rust may differ in the last bit)
        let mu = f(p, "tangensOfFrictionAngle");
        assert!(
            (mu - pair.friction).abs() <= 4.0 * f64::EPSILON * pair.friction,
            "friction {mu} in {c}"
        );
        assert_eq!(f(p, "tc"), c["tc"].as_f64().unwrap_or(0.0), "tc in {c}");
        assert_eq!(f(p, "et"), c["et"].as_f64().unwrap_or(0.0), "et in {c}");
        if let Some(tc) = c["tc"].as_f64() {
            // the contact lasts tc (the reference solver's contact time is tc
            // to 1e-9: tests/contact_time.rs): YADE's steps with force (equal
            // to the core's fixed-step prediction, checked below) within the
            // scheme's first-order error, 2 steps at e = 0.05 (a = 2.4, the
            // dashpot's lagged velocity), and converging: at dt/4 the
            // fixed-step contact time is at least 2x closer to tc
            let steps = r["force_steps"].as_f64().unwrap();
            let err = (steps * dt - tc).abs();
            assert!(err <= 4.0 * dt, "{steps} steps of {dt} s for tc = {tc} in {c}");
            let quarter = (predict(c, dt / 4.0, f(c, "gap")).contact_time - tc).abs();
            assert!(
                quarter <= 0.5 * err.max(dt) * (1.0 + 1e-9),
                "contact time error {quarter:e} at dt/4 against {err:e} at dt in {c}"
            );
        }
        for (name, want) in [
            ("effectiveMass", pair.effective_mass),
            ("effectiveRadius", pair.effective_radius),
            ("effectiveYoung", pair.effective_young),
            ("effectiveShear", pair.effective_shear),
            ("friction", pair.friction),
        ] {
            let got = f(p, name);
            assert!(
                (got - want).abs() <= 1e-13 * want.abs(),
                "{name}: YADE {got} core {want} in {c}"
            );
        }

        // 1. the same scheme at the same dt and gap: 1e-9 relative
        let gap = f(c, "gap");
        let pred = predict(c, dt, gap);
        let rel = (e_yade - pred.restitution).abs() / pred.restitution;
        if rel > 1e-9 {
            failures.push(format!(
                "e: YADE {e_yade} vs fixed-step {} (rel {rel:e}) in {c}",
                pred.restitution
            ));
        }
        let steps = r["force_steps"].as_u64().unwrap();
        let engaged = (pred.contact_time / dt).round() as u64;
        if steps != engaged {
            failures.push(format!("steps with force: YADE {steps} vs fixed-step {engaged} in {c}"));
        }
        let peak = f(r, "max_force");
        if (peak - pred.peak_force).abs() > 1e-9 * pred.peak_force {
            failures.push(format!(
                "peak force: YADE {peak} vs fixed-step {} in {c}",
                pred.peak_force
            ));
        }

        // 2. the requested e within the discretisation error of dt. The
        // error of e is dominated by where the first and last contact steps
        // fall relative to touch and release (a phase that depends on the
        // gap), so it is not smooth in dt and Richardson extrapolation does
        // not apply. Its band at a given dt is measured over that phase:
        // the same scheme with the gap shifted by k/8 of a step. YADE's e
        // must lie in the band of its dt, and the band must shrink at least
        // 2x when dt is divided by 4 (first-order scheme: about 4x), i.e.
        // e -> en as dt -> 0 (the calibration is exact).
        let exact = reference::solve(&collision(c)).unwrap().restitution;
        let en = pair_en(c);
        assert!(
            (exact - en).abs() < 1e-9,
            "reference e {exact} != requested {en}: calibration not exact"
        );
        let band = |step: f64| {
            (0..8)
                .map(|k| (predict(c, step, gap + k as f64 / 8.0 * f(c, "speed") * step).restitution - exact).abs())
                .fold(0.0, f64::max)
        };
        let (band_dt, band_quarter) = (band(dt), band(dt / 4.0));
        if (e_yade - exact).abs() > band_dt * (1.0 + 1e-9) {
            failures.push(format!(
                "e: YADE {e_yade} vs reference {exact}: error {:e} outside the dt band {band_dt:e} in {c}",
                (e_yade - exact).abs()
            ));
        }
        if band_quarter > 0.5 * band_dt {
            failures.push(format!(
                "band at dt/4 {band_quarter:e} not < 0.5 x band at dt {band_dt:e} in {c}"
            ));
        }
        eprintln!(
            "{} {} e={en} v={}: YADE error {:.2e}, band(dt) {band_dt:.2e}, band(dt/4) {band_quarter:.2e}",
            c["law"],
            c["separation"],
            c["speed"],
            (e_yade - exact).abs()
        );

        // 3. force separation: never attractive
        let min_force = f(r, "min_force");
        if c["separation"] == "force" && min_force < 0.0 {
            failures.push(format!("attractive force {min_force} N with separation='force' in {c}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn yade_overlap_separation_attracts_force_separation_does_not() {
    // The point of the paper, seen in YADE: with damping, the overlap
    // criterion pulls the particles together before they separate.
    let dir = common::scratch("attraction");
    let cases = json!([
        {"kind": "spheres", "law": "tsuji", "separation": "overlap", "en": 0.3, "speed": 1.0,
         "r1": 5e-3, "r2": 5e-3, "gap": 1e-5, "dt": 1e-6},
        {"kind": "spheres", "law": "tsuji", "separation": "force", "en": 0.3, "speed": 1.0,
         "r1": 5e-3, "r2": 5e-3, "gap": 1e-5, "dt": 1e-6},
    ]);
    let r = common::run_cases(&dir, 1, "collision.py", &cases);
    let overlap_min = f(&r[0], "min_force");
    let force_min = f(&r[1], "min_force");
    let peak = f(&r[0], "max_force");
    assert!(
        overlap_min < -0.01 * peak,
        "overlap criterion: min force {overlap_min}, peak {peak}"
    );
    assert!(force_min >= 0.0, "force criterion: min force {force_min}");
}

#[test]
fn yade_threads_give_identical_collisions() {
    let dir1 = common::scratch("threads1");
    let dir2 = common::scratch("threads2");
    let a = run(1, &dir1);
    let b = run(2, &dir2);
    for (x, y) in a.iter().zip(&b) {
        for k in [
            "e",
            "force_steps",
            "contact_steps",
            "min_force",
            "max_force",
            "x1",
            "x2",
        ] {
            assert_eq!(x[k], y[k], "{k} differs between -j 1 and -j 2 in {}", x["case"]);
        }
    }
}
