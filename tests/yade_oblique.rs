//! Oblique impacts in real YADE (Debian's yade-double) against the core's
//! host-scheme prediction (tests/hosts/oblique.rs): Chung & Ooi Test 4 at 5°,
//! 10° and 45° on a Wall, a Facet and a Box.
//!
//! The rebound (tangential restitution e_t of the contact point and spin)
//! equals `collision::oblique::solve_host`, the host scheme with the core's
//! contact point in the middle of the overlap (lever arm R − δ/2,
//! docs/physics.md, "Contact point and lever arms"), at the same dt and
//! touch phase, to 1e-9 relative. YADE's own contact point of a Wall lies on
//! the plane (lever R − δ; its Facet and Box put it in the middle of the
//! overlap), which gave a Wall another rebound spin than the other hosts;
//! the shim takes the core's point for every geometry, so the Wall, the
//! Facet and the Box give the same rebound, that of tests/lammps_oblique.rs
//! and tests/liggghts_oblique.rs.
//!
//! The plane is rigid in YADE's way, a FrictMat with E = 1e20 Pa (the
//! prediction takes the pair YADE built, checked against the core's mix).
//!
//! And Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`), on a Wall
//! and between two spheres, against the core's prediction and the
//! references (`yade_runs_chung_and_ooi_tests_1_to_8`).
//!
//! Needs `cargo test -p demcontact-yade` (YADE 2023.02a installed).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;
#[path = "hosts/oblique.rs"]
mod oblique;

use demcontact::{Body, Pair};
use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, Other, Rebound};
use nalgebra::Vector3;
use oblique::{Impact, DENSITY, FRICTION, POISSON, RADIUS, SPEED, TOLERANCE, WALL_YOUNG, YOUNG};
use serde_json::{json, Value};

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"))
}

fn vec3(v: &Value) -> Vector3<f64> {
    let a = v.as_array().unwrap();
    Vector3::new(a[0].as_f64().unwrap(), a[1].as_f64().unwrap(), a[2].as_f64().unwrap())
}

fn cases() -> Vec<Value> {
    let mut v = Vec::new();
    for kind in ["wall", "facet", "box"] {
        for i in oblique::impacts(&oblique::pair_with(WALL_YOUNG)) {
            v.push(json!({
                "kind": kind, "young": YOUNG, "poisson": POISSON, "density": DENSITY,
                "frictionAngle": FRICTION.atan(), "wallYoung": WALL_YOUNG, "radius": RADIUS,
                "speed": SPEED, "theta": i.theta, "gap": i.gap, "dt": i.dt,
                "law": "hertz", "separation": "force", "en": 1.0, "tangential": "mindlin",
            }));
        }
    }
    v
}

/// The pair YADE built (DemContactPhys's effective constants, as the script
/// wrote them).
fn pair_of(yp: &Value) -> Pair {
    Pair {
        effective_mass: f(yp, "effectiveMass"),
        effective_radius: f(yp, "effectiveRadius"),
        effective_young: f(yp, "effectiveYoung"),
        effective_shear: f(yp, "effectiveShear"),
        friction: f(yp, "friction"),
    }
}

#[test]
fn yade_oblique_rebound_matches_the_cores_contact_point() {
    let dir = common::scratch("oblique");
    let results = common::run_cases(&dir, 1, "oblique.py", &Value::Array(cases()));
    let core = oblique::pair_with(WALL_YOUNG);
    let (mut worst, mut report) = ((0.0f64, 0.0f64), Vec::new());
    for r in results.as_array().unwrap() {
        let c = &r["case"];
        let kind = c["kind"].as_str().unwrap();
        assert_eq!(r["nErrors"].as_i64(), Some(0), "{kind}: the law reported errors");
        // the pair YADE built is the core's mix of the sphere and the plane
        let pair = pair_of(&r["pair"]);
        for (name, y, k) in [
            ("m*", pair.effective_mass, core.effective_mass),
            ("R*", pair.effective_radius, core.effective_radius),
            ("E*", pair.effective_young, core.effective_young),
            ("G*", pair.effective_shear, core.effective_shear),
            ("mu", pair.friction, core.friction),
        ] {
            assert!((y / k - 1.0).abs() < 1e-14, "{kind}: {name} {y} vs the core's {k}");
        }
        // the sphere is body 2, refR2 its radius, in every geometry
        let g = &r["geom"];
        assert_eq!(f(g, "refR2"), RADIUS, "{kind}");
        assert_eq!(g["id2"].as_i64(), Some(1), "{kind}: the sphere is body 2");
        let (cp, delta) = (vec3(&g["contactPoint"]).z, f(g, "penetrationDepth"));
        // YADE's own contact point: on the plane for a Wall (R − δ from the
        // centre), in the middle of the overlap for a Facet and a Box
        let plane_side = if kind == "wall" { 0.0 } else { -0.5 * delta };
        assert!(
            (cp - plane_side).abs() < 1e-6 * delta,
            "{kind}: contact point z = {cp}, δ = {delta}"
        );
        let impact = Impact {
            theta: f(c, "theta"),
            dt: f(c, "dt"),
            gap: f(c, "gap"),
        };
        let o = oblique::oblique(pair, vec3(&r["before"]["vel"]), vec3(&r["before"]["angVel"]));
        assert_eq!(
            r["contact_steps"].as_u64().unwrap(),
            oblique::predict(&o, &impact).engaged_steps,
            "{kind}: steps in contact"
        );
        let (line, det, dw) = oblique::compare(kind, &o, &impact, &vec3(&r["vel"]), &vec3(&r["angVel"]));
        report.push(line);
        worst = (worst.0.max(det), worst.1.max(dw));
    }
    println!("{}", report.join("\n"));
    println!(
        "YADE worst relative difference: e_t {:.1e}, spin {:.1e}",
        worst.0, worst.1
    );
    assert!(worst.0 < TOLERANCE && worst.1 < TOLERANCE, "{}", report.join("\n"));
}

/// Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`): sphere–plane
/// cases on a Wall and on a Box of E = 1e20 Pa (the prediction takes the pair
/// YADE built),
/// two spheres through Ig2_Sphere_Sphere_ScGeom (tests/yade/chung_ooi.py),
/// at t_c/100: the rebound equals the core's prediction to 1e-9 and meets the
/// reference within the scheme's error (tests/hosts/oblique.rs).
#[test]
fn yade_runs_chung_and_ooi_tests_1_to_8() {
    // every plane case on a Wall and on a Box
    let mut cases = Vec::new();
    for case in suite::cases() {
        match case.other {
            Other::Plane => cases.extend([(case, "wall"), (case, "box")]),
            Other::Sphere { .. } => cases.push((case, "pair")),
        }
    }
    let v3 = |v: Vector3<f64>| json!([v.x, v.y, v.z]);
    let mut input = Vec::new();
    for (case, kind) in &cases {
        let (step, steps) = oblique::suite_step(case);
        let (p1, p2) = oblique::suite_start(case, &step);
        let m = case.material;
        let vn = case.normal_speed();
        let mut c = json!({
            "kind": kind, "young": m.young, "poisson": m.poisson, "density": m.density,
            "frictionAngle": case.friction.atan(), "wallYoung": WALL_YOUNG,
            "r1": case.radius, "pos1": v3(p1), "vel1": v3(case.velocity), "angVel1": v3(case.spin),
            "dt": step.dt, "steps": steps, "en": case.restitution,
            "referenceSpeed": if case.restitution < 1.0 { vn } else { 0.0 }, "maxImpactSpeed": 1.5 * vn,
        });
        if let Other::Sphere {
            material,
            radius,
            velocity,
            spin,
        } = case.other
        {
            assert_eq!(material, m, "one material");
            c["r2"] = json!(radius);
            c["pos2"] = v3(p2);
            c["vel2"] = v3(velocity);
            c["angVel2"] = v3(spin);
        }
        input.push(c);
    }
    let dir = common::scratch("chung_ooi");
    let results = common::run_cases(&dir, 1, "chung_ooi.py", &Value::Array(input));
    let mut tally = oblique::SuiteTally::default();
    for ((case, kind), r) in cases.iter().zip(results.as_array().unwrap()) {
        assert_eq!(
            r["nErrors"].as_i64(),
            Some(0),
            "{}: the law reported errors",
            case.describe()
        );
        let pair = pair_of(&r["pair"]);
        let (step, _) = oblique::suite_step(case);
        let (vel, spin) = (&r["vel"], &r["angVel"]);
        let rebound = match case.other {
            Other::Plane => {
                // the pair YADE built is the core's mix of the sphere and the plane
                let core = Pair::from_bodies(
                    &case.sphere(),
                    &Body::wall(WALL_YOUNG, case.material.poisson),
                    case.friction,
                )
                .unwrap();
                for (name, y, k) in [
                    ("m*", pair.effective_mass, core.effective_mass),
                    ("R*", pair.effective_radius, core.effective_radius),
                    ("E*", pair.effective_young, core.effective_young),
                    ("G*", pair.effective_shear, core.effective_shear),
                    ("mu", pair.friction, core.friction),
                ] {
                    assert!(
                        (y - k).abs() <= 1e-14 * k,
                        "{}: {name} {y} vs the core's {k}",
                        case.describe()
                    );
                }
                Rebound {
                    velocity: vec3(&vel[0]),
                    spin_1: vec3(&spin[0]),
                    spin_2: Vector3::zeros(),
                }
            }
            Other::Sphere { .. } => {
                let core = case.pair().unwrap();
                assert!(
                    (pair.effective_mass / core.effective_mass - 1.0).abs() < 1e-14,
                    "{}",
                    case.describe()
                );
                Rebound {
                    velocity: vec3(&vel[0]) - vec3(&vel[1]),
                    spin_1: vec3(&spin[0]),
                    spin_2: vec3(&spin[1]),
                }
            }
        };
        tally.add(
            case,
            oblique::suite_compare(&format!("YADE {kind}"), case, pair, &step, &rebound),
        );
    }
    tally.check("YADE");
}
