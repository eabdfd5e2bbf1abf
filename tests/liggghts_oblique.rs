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
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;
#[path = "hosts/oblique.rs"]
mod oblique;

use demcontact::Pair;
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
