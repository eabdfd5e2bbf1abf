//! Head-on collisions in the real LIGGGHTS (pair_style gran and fix
//! wall/gran with `model demcontact`) against the core's predictions.
//!
//! - LIGGGHTS's restitution equals the core's fixed-step (host-identical)
//!   prediction for the same pair, dt and initial gap to 1e-9 (relative):
//!   both run the same leapfrog (force from x_n and v_{n-1/2}) over the same
//!   `Law::evaluate`; the only differences are floating-point rounding of the
//!   per-body vs. relative update and the 15 significant digits LIGGGHTS
//!   prints, both far below 1e-9.
//! - It is within the fixed-step discretisation error of the core's
//!   reference (near machine precision) value.
//! - With `separation force` the normal force on the spheres is never
//!   attractive (force of every step); with `separation overlap` and damping
//!   it is (the artefact the paper removes), which shows the check can fail.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

#[path = "hosts/cases.rs"]
mod cases;

use cases::{contact_time, fixed_step, Case, FRICTION, POISSON, YOUNG};
use demcontact::{Law, NormalModel, Pair, Separation};
use demcontact_analysis::collision::fixed_step::{self as fixed, FixedStep};
use demcontact_analysis::collision::{reference, Collision};
use harness::{deck, run_ok, scratch, table, vars, Host};
use std::collections::HashMap;

/// The `model ...` arguments of pair_style gran / fix wall/gran.
fn model_args(c: &Case) -> String {
    format!("demcontact tangential history {}", c.law_keywords())
}

/// The core's reference restitution and its fixed-step discretisation error
/// at this dt: the worst |e_fixed-step − e_reference| over 16 touch phases
/// and the phase of this run (the error depends on where in a step the touch
/// falls).
fn reference_and_error(law: &Law, pair: &Pair, v0: f64, gap: f64, dt: f64) -> (f64, f64) {
    let c = Collision::new(*law, *pair, v0).unwrap();
    let e_ref = reference::solve(&c).unwrap().restitution;
    let mut gaps: Vec<f64> = (0..16).map(|j| (j as f64 + 0.5) / 16.0 * v0 * dt).collect();
    gaps.push(gap);
    let err = gaps
        .iter()
        .map(|&g| {
            let o = fixed::solve(&c, &FixedStep { dt, initial_gap: g }).unwrap();
            (o.restitution - e_ref).abs()
        })
        .fold(0.0, f64::max);
    (e_ref, err)
}

/// Number of steps that covers the approach and the contact (3 elastic
/// contact times: a loose upper bound for any damping that separates).
fn steps(pair: &Pair, law: NormalModel, v0: f64, gap: f64, dt: f64) -> u64 {
    ((gap / v0 + 3.0 * contact_time(pair, law, v0)) / dt).ceil() as u64 + 10
}

struct Measured {
    e: f64,
    pair: Pair,
    v0: f64,
    /// Normal force on sphere 1 of every step (positive = repulsive).
    forces: Vec<f64>,
}

/// Runs the two-sphere deck; returns LIGGGHTS's restitution and the pair.
fn collide(host: Host, c: &Case, gap: f64, dt: f64, tag: &str) -> Measured {
    let dir = scratch(tag);
    let pair0 = c.pair();
    let px = match host {
        Host::MpiLauncher(n) | Host::MpiPreload(n) => n,
        _ => 1,
    };
    let mut v = c.two_spheres_vars(px as usize, gap, dt, steps(&pair0, c.law, c.v, gap, dt));
    v.push(("model", model_args(c)));
    let (r, out) = run_ok(host, &dir, &deck("two_spheres.in"), &v);
    if px == 2 {
        // LIGGGHTS's end-of-run statistics: one sphere on each rank
        let nlocal = out.lines().find(|l| l.starts_with("Nlocal:")).unwrap_or("");
        let w: Vec<&str> = nlocal.split_whitespace().collect();
        assert_eq!(w.get(1..7), Some(&["1", "ave", "1", "max", "1", "min"][..]), "{nlocal}");
    }
    let (m1, m2) = (r["m1"], r["m2"]);
    let v0 = r["u1"] - r["u2"];
    // the masses LIGGGHTS computed from diameter and density
    let pair = Pair {
        effective_mass: m1 * m2 / (m1 + m2),
        ..pair0
    };
    // sphere 1 is on the left: a repulsive force on it points to -x
    let forces = table(&dir.join("pair.forces")).iter().map(|row| -row[2]).collect();
    let _ = std::fs::remove_dir_all(&dir);
    Measured {
        e: (r["w2"] - r["w1"]) / v0,
        pair,
        v0,
        forces,
    }
}

fn cases() -> Vec<Case> {
    let base = Case {
        law: NormalModel::Tsuji,
        separation: Separation::Force,
        e: 0.5,
        v: 1.0,
        r1: 0.005,
        r2: 0.005,
        rho1: 2500.0,
        rho2: 2500.0,
        v_ref: 1.0,
    };
    let mut out = Vec::new();
    for law in [NormalModel::Linear, NormalModel::Hertz, NormalModel::Tsuji] {
        for separation in [Separation::Overlap, Separation::Force] {
            // equal spheres, three requests and speeds
            for (e, v) in [(0.1, 0.3), (0.5, 1.0), (0.9, 3.0)] {
                out.push(Case {
                    law,
                    separation,
                    e,
                    v,
                    v_ref: v,
                    ..base
                });
            }
            // unequal sizes and densities
            out.push(Case {
                law,
                separation,
                e: 0.3,
                v: 0.7,
                v_ref: 0.7,
                r1: 0.004,
                r2: 0.007,
                rho1: 7800.0,
                rho2: 2500.0,
            });
        }
    }
    // Hertz + dashpot away from its calibration speed: e differs from the
    // request, LIGGGHTS still equals the core.
    out.push(Case {
        law: NormalModel::Hertz,
        separation: Separation::Force,
        e: 0.5,
        v: 2.0,
        v_ref: 0.5,
        ..base
    });
    out
}

/// dt: the elastic contact resolved by 400 steps.
fn dt_for(c: &Case) -> f64 {
    let pair = c.pair();
    contact_time(&pair, c.law, c.v) / 400.0
}

#[test]
fn two_sphere_restitution_equals_the_core_fixed_step_prediction() {
    let mut report = Vec::new();
    for (i, c) in cases().iter().enumerate() {
        let dt = dt_for(c);
        // a gap that is not a whole number of steps: arbitrary touch phase
        let gap = 37.3 * c.v * dt;
        let m = collide(Host::Launcher, c, gap, dt, &format!("pp{i}"));
        report.push(check_against_core(c, &m, gap, dt));
    }
    eprintln!("{}", report.join("\n"));
}

/// The checks of one LIGGGHTS collision against the core: e equals the
/// fixed-step (host-identical) prediction to 1e-9 and the reference within
/// the error bound the core reports for this dt (below 2e-3 at t_c/400 for
/// every case here); the normal force is never attractive under the force
/// criterion and is, as the core predicts, under the overlap criterion.
/// Returns the report line.
fn check_against_core(c: &Case, m: &Measured, gap: f64, dt: f64) -> String {
    let law = c.law();
    let (e_fs, attracts) = fixed_step(&law, &m.pair, m.v0, gap, dt);
    let (e_ref, err) = reference_and_error(&law, &m.pair, m.v0, gap, dt);
    let rel = (m.e - e_fs).abs() / e_fs;
    let line = format!(
        "{c:?}: liggghts {:.12} fixed-step {:.12} (rel {rel:.1e}) reference {:.12} (error bound {err:.1e})",
        m.e, e_fs, e_ref
    );
    assert!(rel < 1e-9, "{line}");
    assert!((m.e - e_ref).abs() <= err, "{line}");
    assert!(err < 2e-3, "{line}");
    let lmin = m.forces.iter().cloned().fold(f64::INFINITY, f64::min);
    match c.separation {
        Separation::Force => assert!(lmin >= 0.0, "{c:?}: attractive force {lmin} N in LIGGGHTS"),
        Separation::Overlap => {
            assert!(lmin < 0.0, "{c:?}: no attraction under the overlap criterion?");
            assert!(attracts, "{c:?}: the core predicts no attraction");
        }
    }
    line
}

#[test]
fn restitution_is_the_same_for_all_ways_of_loading_and_two_mpi_ranks() {
    let c = Case {
        law: NormalModel::Tsuji,
        separation: Separation::Force,
        e: 0.4,
        v: 1.2,
        r1: 0.004,
        r2: 0.006,
        rho1: 2500.0,
        rho2: 4000.0,
        v_ref: 1.2,
    };
    let dt = dt_for(&c);
    let gap = 21.7 * c.v * dt;
    let one = collide(Host::Launcher, &c, gap, dt, "one");
    let mut got: HashMap<&str, f64> = HashMap::new();
    got.insert("preload", collide(Host::Preload, &c, gap, dt, "pre").e);
    got.insert("embedded", collide(Host::Embedded, &c, gap, dt, "emb").e);
    got.insert("mpi2-launcher", collide(Host::MpiLauncher(2), &c, gap, dt, "mpi2").e);
    got.insert("mpi2-preload", collide(Host::MpiPreload(2), &c, gap, dt, "mpi2p").e);
    for (k, e) in got {
        // Same arithmetic on each rank (each rank evaluates the pair from its
        // own atom's side; the law is odd in (n, v)): identical to 1e-12.
        assert!(
            (e - one.e).abs() <= 1e-12 * one.e,
            "{k}: e = {e:.15}, one rank launcher: {:.15}",
            one.e
        );
    }
}

/// Runs the sphere–wall deck (fix wall/gran with model demcontact).
fn hit_wall(c: &Case, gap: f64, dt: f64, tag: &str) -> Measured {
    let dir = scratch(tag);
    let pair0 = c.wall_pair();
    let mut v = vars(&[
        ("r", c.r1),
        ("rho", c.rho1),
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", c.e),
        ("mu", FRICTION),
        ("v", c.v),
        ("gap", gap),
        ("dt", dt),
        ("steps", steps(&pair0, c.law, c.v, gap, dt) as f64),
    ]);
    // pair style and wall: the same model; the wall's model options follow
    // its primitive definition
    let args = model_args(c);
    let (head, opts) = args.split_at(args.find(" law ").unwrap());
    v.push(("model", args.clone()));
    v.push(("wallmodel", head.to_string()));
    v.push(("wallopts", opts.trim().to_string()));
    v.push(("out", "wall".into()));
    let (r, _) = run_ok(Host::Launcher, &dir, &deck("sphere_wall.in"), &v);
    let pair = Pair {
        effective_mass: r["m1"],
        ..pair0
    };
    // the wall is at x = 0, the sphere at x > 0: repulsion is along +x
    let forces = table(&dir.join("wall.forces")).iter().map(|row| row[1]).collect();
    let _ = std::fs::remove_dir_all(&dir);
    Measured {
        e: r["w1"] / -r["u1"],
        pair,
        v0: -r["u1"],
        forces,
    }
}

#[test]
fn sphere_wall_restitution_equals_the_core_fixed_step_prediction() {
    let mut report = Vec::new();
    for (i, c) in cases().iter().filter(|c| c.r1 == c.r2).enumerate() {
        let pair = c.wall_pair();
        let dt = contact_time(&pair, c.law, c.v) / 400.0;
        let gap = 13.9 * c.v * dt;
        let m = hit_wall(c, gap, dt, &format!("w{i}"));
        report.push(format!("wall: {}", check_against_core(c, &m, gap, dt)));
    }
    eprintln!("{}", report.join("\n"));
}

/// An oblique collision with spin (tangential spring and Coulomb slider
/// active) while the pair drifts across the boundary between two MPI ranks:
/// sphere 1 starts on rank 0 and migrates to rank 1 in the middle of the
/// contact, its contact history travelling with it. Velocities and spins
/// after the collision equal the one-rank run to rounding.
#[test]
fn oblique_collision_migrating_between_ranks_matches_one_rank() {
    let run_with = |host: Host, px: f64, tag: &str| {
        let dir = scratch(tag);
        let mut v = vars(&[
            ("px", px),
            ("r1", 0.005),
            ("r2", 0.005),
            ("rho1", 2500.0),
            ("rho2", 2500.0),
            ("young", YOUNG),
            ("poisson", POISSON),
            ("e", 0.5),
            ("mu", FRICTION),
            ("v", 1.0),
            ("gap", 1e-4),
            ("dt", 1e-6),
            ("steps", 3000.0),
            // the centre of mass moves 6 mm during the 0.6 ms contact:
            // sphere 1 (centre at -5.05 mm) crosses x = 0 mid-contact
            ("drift", 10.0),
            ("dy", 0.004),
            ("spin", 50.0),
        ]);
        v.push(("model", "demcontact tangential history".to_string()));
        v.push(("out", "oblique".into()));
        let (r, out) = run_ok(host, &dir, &deck("two_spheres.in"), &v);
        let _ = std::fs::remove_dir_all(&dir);
        (r, out)
    };
    let (one, _) = run_with(Host::Launcher, 1.0, "obl1");
    // the collision is oblique and frictional: spins change
    assert!((one["wz1"] - 50.0).abs() > 1.0 && one["wz2"].abs() > 1.0, "{one:?}");
    for host in [Host::MpiLauncher(2), Host::MpiPreload(2)] {
        let (two, out) = run_with(host, 2.0, &format!("obl{host:?}").replace(['(', ')'], ""));
        // at the end both spheres are on one rank (they started on two)
        let nlocal = out.lines().find(|l| l.starts_with("Nlocal:")).unwrap_or("");
        let w: Vec<&str> = nlocal.split_whitespace().collect();
        assert_eq!(w.get(1..7), Some(&["1", "ave", "2", "max", "0", "min"][..]), "{nlocal}");
        for k in ["w1", "w2", "vy1", "vy2", "wz1", "wz2"] {
            let scale = if k.starts_with('w') && k.len() == 3 { 50.0 } else { 1.0 };
            assert!(
                (two[k] - one[k]).abs() <= 1e-12 * scale,
                "{host:?} {k}: {} vs one rank {}",
                two[k],
                one[k]
            );
        }
    }
}

/// Cross-check against LIGGGHTS's own implementation: under the overlap
/// criterion, LIGGGHTS's `model hertz` (damping γ_n = 2 sqrt(5/6) |β|
/// sqrt(S_n m*), β = ln e / sqrt(ln² e + π²)) is the Tsuji law with
/// α = sqrt(5) |β| (physics notes), and the β formula is exact for it. So
/// `model demcontact law tsuji separation overlap`, whose α the core
/// calibrates numerically, must give the same restitution. The two differ
/// only by the calibration's accuracy (about 1e-12 in α) and the rounding of
/// different but equivalent formulas; 1e-9 leaves room for both (observed:
/// equal in all 15 digits LIGGGHTS prints).
#[test]
fn tsuji_overlap_equals_liggghts_builtin_hertz() {
    for (i, e) in [0.1, 0.5, 0.9].into_iter().enumerate() {
        let c = Case {
            law: NormalModel::Tsuji,
            separation: Separation::Overlap,
            e,
            v: 1.0,
            r1: 0.005,
            r2: 0.005,
            rho1: 2500.0,
            rho2: 2500.0,
            v_ref: 1.0,
        };
        let dt = dt_for(&c);
        let gap = 11.1 * c.v * dt;
        let ours = collide(Host::Launcher, &c, gap, dt, &format!("x{i}")).e;
        let builtin = {
            // the same deck with LIGGGHTS's model hertz (no tangential
            // motion in a head-on collision)
            let dir = scratch(&format!("h{i}"));
            let pair = c.pair();
            let mut v = vars(&[
                ("px", 1.0),
                ("r1", c.r1),
                ("r2", c.r2),
                ("rho1", c.rho1),
                ("rho2", c.rho2),
                ("young", YOUNG),
                ("poisson", POISSON),
                ("e", e),
                ("mu", FRICTION),
                ("v", c.v),
                ("gap", gap),
                ("dt", dt),
                ("steps", steps(&pair, c.law, c.v, gap, dt) as f64),
            ]);
            v.push(("model", "hertz tangential history".into()));
            v.push(("out", "hertz".into()));
            let (r, _) = run_ok(Host::Launcher, &dir, &deck("two_spheres.in"), &v);
            let _ = std::fs::remove_dir_all(&dir);
            (r["w2"] - r["w1"]) / (r["u1"] - r["u2"])
        };
        assert!(
            (ours - builtin).abs() < 1e-9,
            "e = {e}: demcontact tsuji/overlap {ours:.15}, LIGGGHTS hertz {builtin:.15}"
        );
    }
}
