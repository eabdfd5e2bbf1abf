//! Oblique impacts in the real LIGGGHTS 3.8 on a plane of `fix wall/gran`
//! with `model demcontact` (a primitive zplane and a mesh), against the
//! core's host-scheme prediction (tests/hosts/oblique.rs): Chung & Ooi Test 4
//! at 5°, 10° and 45°.
//!
//! The rebound (tangential restitution e_t of the contact point and spin)
//! equals `collision::oblique::solve_host`, the host scheme with the core's
//! contact point in the middle of the overlap (lever arm R − δ/2,
//! docs/physics.md, "Contact point and lever arms"), at the same dt and
//! touch phase, to 1e-9 relative: the same rebound as YADE's and LAMMPS's
//! (tests/yade_oblique.rs, tests/lammps_oblique.rs). The shim applies
//! LIGGGHTS's own lever arm `cri`, which is the core's expression.
//!
//! The plane is rigid in LIGGGHTS's way: its atom type has E = 1e20 Pa
//! (with `hard_particles yes`); the prediction takes the core's mix of the
//! two types, which the shim uses.
//!
//! And Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`), on the
//! plane and between two spheres, against the core's prediction and the
//! references (`liggghts_runs_chung_and_ooi_tests_1_to_8`).
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;
#[path = "hosts/oblique.rs"]
mod oblique;

use demcontact::{Body, Pair};
use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, Other};
use harness::{deck, root, run_ok, scratch, vars, Host};
use nalgebra::Vector3;
use oblique::{DENSITY, FRICTION, POISSON, RADIUS, TOLERANCE, WALL_YOUNG, YOUNG};

#[test]
fn liggghts_oblique_rebound_matches_the_cores_contact_point() {
    let core = oblique::pair_with(WALL_YOUNG);
    let (mut worst, mut report) = ((0.0f64, 0.0f64), Vec::new());
    for mesh in [0.0, 1.0] {
        for (k, impact) in oblique::impacts(&core).iter().enumerate() {
            let dir = scratch(&format!("oblique{k}-{mesh}"));
            let v0 = impact.velocity();
            let vn = -v0.z;
            // the approach, the contact (about DIVISIONS steps) and a margin
            let steps = (impact.gap / (vn * impact.dt)).ceil() + 2.0 * oblique::DIVISIONS;
            let mut v = vars(&[
                ("r", RADIUS),
                ("rho", DENSITY),
                ("young", YOUNG),
                ("wall_young", WALL_YOUNG),
                ("poisson", POISSON),
                ("mu", FRICTION),
                // over the middle of the floor mesh (0 <= x, y <= 0.0246)
                ("x1", 0.012),
                ("y1", 0.012),
                ("z1", RADIUS + impact.gap),
                ("vx", v0.x),
                ("vz", v0.z),
                ("dt", impact.dt),
                ("steps", steps),
                ("mesh", mesh),
            ]);
            v.push(("floor", root().join("tests/liggghts/floor.stl").display().to_string()));
            let (r, _) = run_ok(Host::Launcher, &dir, &deck("oblique_wall.in"), &v);
            let _ = std::fs::remove_dir_all(&dir);
            assert!(
                r["vz"] > 0.0,
                "impact {k}: the sphere has not rebounded after {steps} steps"
            );
            // LIGGGHTS prints 15 digits: the mass to 1e-15
            assert!((r["m"] / core.effective_mass - 1.0).abs() < 1e-14);
            let pair = Pair {
                effective_mass: r["m"],
                ..core
            };
            let o = oblique::oblique(pair, v0, Vector3::zeros());
            let what = if mesh == 1.0 {
                "LIGGGHTS mesh"
            } else {
                "LIGGGHTS zplane"
            };
            let (line, det, dw) = oblique::compare(
                what,
                &o,
                impact,
                &Vector3::new(r["vx"], 0.0, r["vz"]),
                &Vector3::new(0.0, r["wy"], 0.0),
            );
            report.push(line);
            worst = (worst.0.max(det), worst.1.max(dw));
        }
    }
    println!("{}", report.join("\n"));
    println!(
        "LIGGGHTS worst relative difference: e_t {:.1e}, spin {:.1e}",
        worst.0, worst.1
    );
    assert!(worst.0 < TOLERANCE && worst.1 < TOLERANCE, "{}", report.join("\n"));
}

/// Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`): sphere–plane
/// cases on a primitive `fix wall/gran` zplane of E = 1e20 Pa
/// (tests/liggghts/chung_ooi_wall.in; the prediction takes the core's mix of
/// the two types, as the shim does), two spheres with `pair_style gran model
/// demcontact` (tests/liggghts/chung_ooi_pair.in), at t_c/100: the rebound
/// equals the core's prediction to 1e-9 and meets the reference within the
/// scheme's error (tests/hosts/oblique.rs).
#[test]
fn liggghts_runs_chung_and_ooi_tests_1_to_8() {
    let mut tally = oblique::SuiteTally::default();
    for (k, case) in suite::cases().iter().enumerate() {
        let dir = scratch(&format!("chung-ooi{k}"));
        let (step, steps) = oblique::suite_step(case);
        let (name, mut v) = oblique::suite_vars(case, &step, steps);
        if matches!(case.other, Other::Plane) {
            v.push(("wall_young", format!("{WALL_YOUNG:e}")));
        }
        let m = case.material;
        let (r, _) = run_ok(Host::Launcher, &dir, &deck(name), &v);
        let _ = std::fs::remove_dir_all(&dir);
        // LIGGGHTS prints 15 digits: the masses to 1e-15
        let core = Pair::from_bodies(&case.sphere(), &Body::wall(WALL_YOUNG, m.poisson), case.friction).unwrap();
        let (rebound, pair) = oblique::suite_rebound(case, &r, core);
        tally.add(case, oblique::suite_compare("LIGGGHTS", case, pair, &step, &rebound));
    }
    tally.check("LIGGGHTS");
}
