//! Oblique impacts in the real LAMMPS (Debian's 29 Sep 2021) on a plane of
//! `fix wall/gran/demcontact`, against the core's host-scheme prediction
//! (tests/hosts/oblique.rs): Chung & Ooi Test 4 at 5°, 10° and 45°.
//!
//! The rebound (tangential restitution e_t of the contact point and spin)
//! equals `collision::oblique::solve_host`, the host scheme with the core's
//! contact point in the middle of the overlap (lever arm R − δ/2,
//! docs/physics.md, "Contact point and lever arms"), at the same dt and
//! touch phase, to 1e-9 relative: the same rebound as YADE's and LIGGGHTS's
//! (tests/yade_oblique.rs, tests/liggghts_oblique.rs). LAMMPS's own
//! `fix wall/gran` takes the lever arm R.
//!
//! The plane is rigid in LAMMPS's way for this fix: the wall contact's own
//! E* = E/(1 − ν²) and G* = G/(2 − ν) (`effective_modulus`,
//! `effective_shear_modulus`; the fix's E and ν are otherwise both the
//! wall's and the sphere's, docs/lammps.md, "Walls").
//!
//! And Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`), on the
//! wall and between two spheres, against the core's prediction and the
//! references (`lammps_runs_chung_and_ooi_tests_1_to_8`).
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;
#[path = "hosts/oblique.rs"]
mod oblique;

use demcontact::Pair;
use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, Other};
use harness::{run_deck, scratch, text, Host};
use nalgebra::Vector3;
use oblique::{DENSITY, FRICTION, POISSON, RADIUS, TOLERANCE, YOUNG};
use std::collections::HashMap;

/// The last `RESULT` line (the deck's fix print also prints at step 0).
fn last_result(text: &str) -> HashMap<String, f64> {
    let line = text
        .lines()
        .rfind(|l| l.starts_with("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT line in:\n{text}"));
    let w: Vec<&str> = line.split_whitespace().skip(1).collect();
    w.chunks(2).map(|c| (c[0].to_string(), c[1].parse().unwrap())).collect()
}

#[test]
fn lammps_oblique_rebound_matches_the_cores_contact_point() {
    let rigid = oblique::rigid_pair();
    let (mut worst, mut report) = ((0.0f64, 0.0f64), Vec::new());
    for (k, impact) in oblique::impacts(&rigid).iter().enumerate() {
        let dir = scratch(&format!("oblique{k}"));
        let v0 = impact.velocity();
        let vn = -v0.z;
        // the approach, the contact (about DIVISIONS steps) and a margin
        let steps = (impact.gap / (vn * impact.dt)).ceil() as u64 + 2 * oblique::DIVISIONS as u64;
        let f = |x: f64| format!("{x:e}");
        let vars: Vec<(&str, String)> = vec![
            ("r", f(RADIUS)),
            ("rho", f(DENSITY)),
            ("young", f(YOUNG)),
            ("poisson", f(POISSON)),
            ("mu", f(FRICTION)),
            ("estar", f(rigid.effective_young)),
            ("gstar", f(rigid.effective_shear)),
            ("z1", f(RADIUS + impact.gap)),
            ("vx", f(v0.x)),
            ("vz", f(v0.z)),
            ("dt", f(impact.dt)),
            ("steps", steps.to_string()),
        ];
        let out = run_deck(Host::Launcher, &dir, "oblique_wall.in", &vars);
        let t = text(&dir, &out);
        assert!(out.status.success() && !t.contains("ERROR"), "impact {k} failed:\n{t}");
        let r = last_result(&t);
        let _ = std::fs::remove_dir_all(&dir);
        assert!(
            r["vz"] > 0.0,
            "impact {k}: the sphere has not rebounded after {steps} steps"
        );
        let pair = Pair {
            effective_mass: r["m"],
            ..rigid
        };
        assert!((pair.effective_mass / rigid.effective_mass - 1.0).abs() < 1e-14);
        let o = oblique::oblique(pair, v0, Vector3::zeros());
        let (line, det, dw) = oblique::compare(
            "LAMMPS wall",
            &o,
            impact,
            &Vector3::new(r["vx"], 0.0, r["vz"]),
            &Vector3::new(0.0, r["wy"], 0.0),
        );
        report.push(line);
        worst = (worst.0.max(det), worst.1.max(dw));
    }
    println!("{}", report.join("\n"));
    println!(
        "LAMMPS worst relative difference: e_t {:.1e}, spin {:.1e}",
        worst.0, worst.1
    );
    assert!(worst.0 < TOLERANCE && worst.1 < TOLERANCE, "{}", report.join("\n"));
}

/// Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`): sphere–plane
/// cases on `fix wall/gran/demcontact` (tests/lammps/chung_ooi_wall.in), two
/// spheres with `pair_style demcontact` (tests/lammps/chung_ooi_pair.in), at
/// t_c/100: the rebound equals the core's prediction to 1e-9 and meets the
/// reference within the scheme's error (tests/hosts/oblique.rs).
#[test]
fn lammps_runs_chung_and_ooi_tests_1_to_8() {
    let mut tally = oblique::SuiteTally::default();
    for (k, case) in suite::cases().iter().enumerate() {
        let dir = scratch(&format!("chung-ooi{k}"));
        let (step, steps) = oblique::suite_step(case);
        let (deck, mut vars) = oblique::suite_vars(case, &step, steps);
        let pair = case.pair().unwrap();
        if matches!(case.other, Other::Plane) {
            // the wall fix's own E* and G*: the rigid plane's of the case
            let f = |x: f64| format!("{x:e}");
            vars.extend([("estar", f(pair.effective_young)), ("gstar", f(pair.effective_shear))]);
        }
        let out = run_deck(Host::Launcher, &dir, deck, &vars);
        let t = text(&dir, &out);
        assert!(
            out.status.success() && !t.contains("ERROR"),
            "{} failed:\n{t}",
            case.describe()
        );
        let r = last_result(&t);
        let _ = std::fs::remove_dir_all(&dir);
        let (rebound, host_pair) = oblique::suite_rebound(case, &r, pair);
        tally.add(case, oblique::suite_compare("LAMMPS", case, host_pair, &step, &rebound));
    }
    tally.check("LAMMPS");
}
