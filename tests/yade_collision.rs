//! Head-on collisions in real YADE (Debian's yade-double) with the demcontact
//! law, against the core's own prediction:
//!
//! - YADE's restitution equals the fixed-step prediction (the same leapfrog,
//!   the same dt and initial gap) to 1e-9 relative, and so does the number of
//!   steps in contact;
//! - YADE's restitution equals the requested e within the discretisation
//!   error of that dt (estimated from the same scheme at dt/2);
//! - with separation='force' no attractive force ever acts;
//! - pair constants built by the shim equal the core's;
//! - the same cases with -j 1 and -j 2 give identical results.
//!
//! Needs `cargo test --features yade` (YADE 2023.02a installed).
#![cfg(feature = "yade")]

#[path = "yade/common.rs"]
mod common;

use demcontact::{Body, Contact, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use nalgebra::Vector3;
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

/// The law and pair of one case, built by the core alone.
fn law_and_pair(c: &Value) -> (Law, Pair, f64, f64) {
    let mut cfg = LawConfig::new(
        model(c["law"].as_str().unwrap()),
        separation(c["separation"].as_str().unwrap()),
        DampingSpec::Restitution(f(c, "en")),
    );
    if let Some(k) = c["kn"].as_f64() {
        cfg = cfg.with_stiffness(k);
    }
    let law = Law::new(&cfg).unwrap();
    let r2 = f(c, "r2");
    let rho2 = c["density2"].as_f64().unwrap_or(2500.0);
    let b2 = Body::sphere(YOUNG, POISSON, r2, rho2);
    let (b1, m1) = if c["kind"] == "spheres" {
        let b = Body::sphere(YOUNG, POISSON, f(c, "r1"), c["density1"].as_f64().unwrap_or(2500.0));
        (b, b.mass)
    } else {
        (Body::wall(YOUNG, POISSON), f64::INFINITY)
    };
    // i = body 2, j = body 1 (YADE's normal points from 1 to 2)
    let pair = Pair::from_bodies(&b2, &b1, FRICTION_ANGLE.tan()).unwrap();
    (law, pair, m1, b2.mass)
}

struct Prediction {
    e: f64,
    /// Steps with a non-zero force.
    force_steps: usize,
}

/// Fixed-step prediction of one case: YADE's scheme, written out. Step n:
/// overlap from x_n, relative velocity v_{n-1/2}; the interaction becomes
/// real when the overlap is >= 0 and is erased when it is <= 0 again; then
/// v_{n+1/2} = v_{n-1/2} + F/m dt, x_{n+1} = x_n + v_{n+1/2} dt.
fn predict(c: &Value, dt: f64) -> Prediction {
    let (law, pair, m1, m2) = law_and_pair(c);
    let speed = f(c, "speed");
    let gap = f(c, "gap");
    let r2 = f(c, "r2");
    let spheres = c["kind"] == "spheres";
    let r1 = if spheres { f(c, "r1") } else { 0.0 };
    let (mut x1, mut x2, mut v1, mut v2) = if spheres {
        (0.0, r1 + r2 + gap, 0.5 * speed, -0.5 * speed)
    } else {
        (0.0, r2 + gap, 0.0, -speed)
    };
    let v_before = v2 - v1;
    let mut real = false;
    let mut touched = false;
    let mut force_steps = 0;
    let mut state = ContactState::default();
    for _ in 0..10_000_000 {
        let delta = r1 + r2 - (x2 - x1);
        let mut force = 0.0;
        if !real && delta >= 0.0 {
            real = true;
            touched = true;
            state = ContactState::default();
        }
        if real {
            if delta <= 0.0 {
                real = false;
            } else {
                let contact = Contact {
                    overlap: delta,
                    normal: Vector3::new(1.0, 0.0, 0.0),
                    relative_velocity: Vector3::new(v2 - v1, 0.0, 0.0),
                    dt,
                };
                force = law.evaluate(&pair, &contact, &mut state).unwrap().force.x;
                if force != 0.0 {
                    force_steps += 1;
                }
            }
        }
        if !real && touched && v2 - v1 > 0.0 {
            break;
        }
        if m1.is_finite() {
            v1 -= force / m1 * dt;
        }
        v2 += force / m2 * dt;
        x1 += v1 * dt;
        x2 += v2 * dt;
    }
    Prediction {
        e: -(v2 - v1) / v_before,
        force_steps,
    }
}

fn cases() -> Vec<Value> {
    let mut v = Vec::new();
    // R = 5 mm glass-like beads, E = 5 MPa: contact times ~1 ms; dt = 1 us
    // gives 700..2500 steps per contact.
    for law in ["linear", "tsuji"] {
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
    ] {
        let mut c = json!({
            "kind": kind, "law": law, "separation": sep, "en": en, "speed": 0.8,
            "r1": 5e-3, "r2": 4e-3, "density2": 2500.0, "gap": 2e-5, "dt": 1e-6, "tangential": "mindlin",
        });
        if law == "linear" {
            c["kn"] = json!(2e4);
        }
        v.push(c);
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
        let (_, pair, _, _) = law_and_pair(c);
        let p = &r["pair"];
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
        let pred = predict(c, dt);
        let rel = (e_yade - pred.e).abs() / pred.e;
        if rel > 1e-9 {
            failures.push(format!(
                "e: YADE {e_yade} vs fixed-step {} (rel {rel:e}) in {c}",
                pred.e
            ));
        }
        let steps = r["force_steps"].as_u64().unwrap() as usize;
        if steps != pred.force_steps {
            failures.push(format!(
                "steps with force: YADE {steps} vs fixed-step {} in {c}",
                pred.force_steps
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
        let en = f(c, "en");
        let band = |step: f64| {
            (0..8)
                .map(|k| {
                    let mut shifted = c.clone();
                    shifted["gap"] = json!(f(c, "gap") + k as f64 / 8.0 * f(c, "speed") * step);
                    (predict(&shifted, step).e - en).abs()
                })
                .fold(0.0, f64::max)
        };
        let (band_dt, band_quarter) = (band(dt), band(dt / 4.0));
        if (e_yade - en).abs() > band_dt * (1.0 + 1e-9) {
            failures.push(format!(
                "e: YADE {e_yade} vs requested {en}: error {:e} outside the dt band {band_dt:e} in {c}",
                (e_yade - en).abs()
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
            (e_yade - en).abs()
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
