//! Oblique impacts in real YADE (Debian's yade-double) against the core's
//! host-scheme prediction: Chung & Ooi (2011, Granular Matter 13:643) Test 4,
//! an alumina sphere (R = 2.5 mm, E = 3.8e11 Pa, ν = 0.23, ρ = 4000 kg/m³,
//! μ = 0.092) hitting a plane elastically at 3.9 m/s at 5°, 10° and 45° from
//! the normal (Hertz + Mindlin), on a Wall, a Facet and a Box.
//!
//! The rebound (tangential restitution e_t of the contact point and spin)
//! equals `collision::oblique::solve_host`, the host scheme with the core's
//! contact point in the middle of the overlap (lever arm R − δ/2,
//! docs/physics.md, "Contact point and lever arms"), at the same dt and
//! touch phase, to 1e-9 relative. YADE's own contact point of a Wall lies on
//! the plane (lever R − δ), which moved the spin by about 1e-3 against the
//! other hosts (the same impacts in tests/liggghts_oblique.rs and
//! tests/lammps_oblique.rs); the shim takes the core's point for every
//! geometry, so the Wall, the Facet and the Box give the same rebound.
//!
//! The plane is rigid in YADE's way: its FrictMat has E = 1e20 Pa (the
//! prediction uses the pair YADE built, checked against the core's mix).
//!
//! Needs `cargo test -p demcontact-yade` (YADE 2023.02a installed).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::oblique::{self, Oblique};
use nalgebra::Vector3;
use serde_json::{json, Value};

const RADIUS: f64 = 2.5e-3;
const YOUNG: f64 = 3.8e11;
const POISSON: f64 = 0.23;
const DENSITY: f64 = 4000.0;
const FRICTION: f64 = 0.092;
const SPEED: f64 = 3.9;
/// The plane's Young's modulus: rigid to 1e-8 of E* (the prediction uses
/// the same pair, so it need not be exactly rigid).
const WALL_YOUNG: f64 = 1e20;
const ANGLES: [f64; 3] = [5.0, 10.0, 45.0];
/// Touch phases: the part of a step between the last free step and the
/// touch. Away from 0 and 1, where the rounding of x decides which step is
/// the first in contact.
const PHASES: [f64; 2] = [0.3, 0.7];
/// Steps per contact (about 300 at t_c/300).
const DIVISIONS: f64 = 300.0;

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"))
}

fn vec3(v: &Value) -> Vector3<f64> {
    let a = v.as_array().unwrap();
    Vector3::new(a[0].as_f64().unwrap(), a[1].as_f64().unwrap(), a[2].as_f64().unwrap())
}

fn law() -> Law {
    Law::new(
        &LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
            .with_tangential(TangentialModel::Mindlin, 0.0),
    )
    .unwrap()
}

/// The core's pair of the sphere (i) and the plane (j).
fn core_pair() -> Pair {
    let sphere = Body::sphere(YOUNG, POISSON, RADIUS, DENSITY);
    Pair::from_bodies(&sphere, &Body::wall(WALL_YOUNG, POISSON), FRICTION).unwrap()
}

/// Hertz contact time of the elastic impact, 2.87 (m²/(R E*² v))^{1/5}
/// (docs/physics.md, "Time step"): it sets dt only.
fn contact_time(p: &Pair, vn: f64) -> f64 {
    2.87 * (p.effective_mass.powi(2) / (p.effective_radius * p.effective_young.powi(2) * vn)).powf(0.2)
}

fn cases() -> Vec<Value> {
    let p = core_pair();
    let mut v = Vec::new();
    for kind in ["wall", "facet", "box"] {
        for deg in ANGLES {
            let theta = f64::to_radians(deg);
            let vn = SPEED * theta.cos();
            let dt = contact_time(&p, vn) / DIVISIONS;
            for phase in PHASES {
                v.push(json!({
                    "kind": kind, "young": YOUNG, "poisson": POISSON, "density": DENSITY,
                    "frictionAngle": FRICTION.atan(), "wallYoung": WALL_YOUNG, "radius": RADIUS,
                    "speed": SPEED, "theta": theta, "gap": phase * vn * dt, "dt": dt,
                    "law": "hertz", "separation": "force", "en": 1.0, "tangential": "mindlin",
                }));
            }
        }
    }
    v
}

/// e_t = c_out/c_in of the contact point's tangential velocity v_x − R ω_y
/// (the rigid sphere's, after the contact), and the spin ω_y.
fn rebound(o: &Oblique, velocity: &Vector3<f64>, spin: &Vector3<f64>) -> (f64, f64) {
    let c_in = o.contact_velocity(&o.velocity, &o.spin).x;
    (o.contact_velocity(velocity, spin).x / c_in, spin.y)
}

#[test]
fn yade_oblique_rebound_matches_the_cores_contact_point() {
    let dir = common::scratch("oblique");
    let results = common::run_cases(&dir, 1, "oblique.py", &Value::Array(cases()));
    let core = core_pair();
    let mut worst = (0.0f64, 0.0f64);
    let mut by_case = Vec::new();
    for r in results.as_array().unwrap() {
        let c = &r["case"];
        let kind = c["kind"].as_str().unwrap();
        let theta = f(c, "theta");
        assert_eq!(r["nErrors"].as_i64(), Some(0), "{kind}: the law reported errors");
        // the pair YADE built is the core's mix of the sphere and the plane
        let yp = &r["pair"];
        let pair = Pair {
            effective_mass: f(yp, "effectiveMass"),
            effective_radius: f(yp, "effectiveRadius"),
            effective_young: f(yp, "effectiveYoung"),
            effective_shear: f(yp, "effectiveShear"),
            friction: f(yp, "friction"),
        };
        for (name, y, k) in [
            ("m*", pair.effective_mass, core.effective_mass),
            ("R*", pair.effective_radius, core.effective_radius),
            ("E*", pair.effective_young, core.effective_young),
            ("G*", pair.effective_shear, core.effective_shear),
            ("mu", pair.friction, core.friction),
        ] {
            assert!((y / k - 1.0).abs() < 1e-14, "{kind}: {name} {y} vs the core's {k}");
        }
        // the sphere is body 2 with refR2 its radius, in every geometry
        let g = &r["geom"];
        assert_eq!(f(g, "refR2"), RADIUS, "{kind}");
        assert_eq!(g["id2"].as_i64(), Some(1), "{kind}: the sphere is body 2");
        if kind == "wall" {
            // YADE's own contact point of a Wall: on the plane, R − δ from
            // the centre (what the shim does not use)
            assert_eq!(vec3(&g["contactPoint"]).z, 0.0);
        }
        let vel_in = vec3(&r["before"]["vel"]);
        let o = Oblique::new(
            law(),
            pair,
            -vel_in.z,
            Vector3::new(vel_in.x, 0.0, 0.0),
            vec3(&r["before"]["angVel"]),
        )
        .unwrap();
        let step = FixedStep {
            dt: f(c, "dt"),
            initial_gap: f(c, "gap"),
        };
        let predicted = oblique::solve_host(&o, &step).unwrap();
        assert_eq!(
            r["contact_steps"].as_u64().unwrap(),
            predicted.engaged_steps,
            "{kind} θ = {theta}: steps in contact"
        );
        let (et, spin) = rebound(&o, &vec3(&r["vel"]), &vec3(&r["angVel"]));
        let (et_core, spin_core) = rebound(&o, &predicted.velocity, &predicted.spin);
        let (det, dspin) = ((et / et_core - 1.0).abs(), (spin / spin_core - 1.0).abs());
        // the lever arm R instead: what the contact point changes
        let radius_arm = oblique::solve(&o, &step).unwrap();
        let (_, spin_r) = rebound(&o, &radius_arm.velocity, &radius_arm.spin);
        by_case.push(format!(
            "{kind} {:.0}° gap {:.3e}: e_t {et:.12} (core {et_core:.12}, {det:.1e}), spin {spin:.9} (core {spin_core:.9}, {dspin:.1e}); lever R: spin {:+.2e}",
            theta.to_degrees(),
            f(c, "gap"),
            spin_r / spin_core - 1.0
        ));
        worst = (worst.0.max(det), worst.1.max(dspin));
    }
    println!("{}", by_case.join("\n"));
    println!("worst relative difference: e_t {:.1e}, spin {:.1e}", worst.0, worst.1);
    assert!(worst.0 < 1e-9 && worst.1 < 1e-9, "{}", by_case.join("\n"));
}
