//! `integration step_average` in the real LIGGGHTS (pair_style gran and fix
//! wall/gran with `model demcontact`), against the core (the step-averaged force): head-on
//! collisions at t_c/30 and t_c/100 (the step average also at t_c/50) equal
//! the core's host-identical prediction to 1e-9, and the step average meets
//! the issue's targets on e (tests/hosts/step_average.rs says what is
//! checked). The table of docs/liggghts.md ("Step-averaged force") is printed
//! by `two_spheres_and_wall_match_the_core_and_the_targets`
//! (`-- --nocapture`), with LIGGGHTS's built-in `model hertz` at the same
//! steps.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;
#[path = "hosts/step_average.rs"]
mod step_average;

use demcontact::{Integration, NormalModel, Pair};
use harness::{deck, run_ok, scratch, table, vars, Host};
use step_average::*;

/// `model ...` arguments: (pair style / whole wall model, the law's options).
fn model_args(m: NormalModel, integration: Integration) -> (String, String) {
    let mut opts = format!(
        "law {} separation force integration {}",
        law_name(m),
        integration.name()
    );
    match m {
        NormalModel::Linear => opts += &format!(" stiffness {LINEAR_K:e}"),
        NormalModel::Hertz => opts += &format!(" reference_speed {SPEED:e}"),
        _ => {}
    }
    ("demcontact tangential history".to_string(), opts)
}

struct Run {
    e: f64,
    pair: Pair,
    v0: f64,
    /// The normal force on sphere 1 of every step (repulsive > 0).
    forces: Vec<f64>,
}

/// One collision in LIGGGHTS; `model` is the whole model string of the
/// pair style (and the wall: head, options).
fn collide(g: Geometry, head: &str, opts: &str, dt: f64, gap: f64, tc: f64, tag: &str) -> Run {
    let dir = scratch(tag);
    let ((r1, rho1), other) = g.bodies();
    let pair0 = g.pair();
    let mut v = vars(&[
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", E),
        ("mu", FRICTION),
        ("v", SPEED),
        ("gap", gap),
        ("dt", dt),
        ("steps", steps(gap, tc, dt) as f64),
    ]);
    let model = format!("{head} {opts}");
    let run = match other {
        Some((r2, rho2)) => {
            v.extend(vars(&[
                ("px", 1.0),
                ("r1", r1),
                ("r2", r2),
                ("rho1", rho1),
                ("rho2", rho2),
            ]));
            v.push(("model", model));
            v.push(("out", "pair".into()));
            let (r, _) = run_ok(Host::Launcher, &dir, &deck("two_spheres.in"), &v);
            let (m1, m2) = (r["m1"], r["m2"]);
            let v0 = r["u1"] - r["u2"];
            Run {
                e: (r["w2"] - r["w1"]) / v0,
                pair: Pair {
                    effective_mass: m1 * m2 / (m1 + m2),
                    ..pair0
                },
                v0,
                // sphere 1 is on the left: repulsion on it points to -x
                forces: table(&dir.join("pair.forces")).iter().map(|row| -row[2]).collect(),
            }
        }
        None => {
            v.extend(vars(&[("r", r1), ("rho", rho1)]));
            v.push(("model", model));
            v.push(("wallmodel", head.to_string()));
            v.push(("wallopts", opts.to_string()));
            v.push(("out", "wall".into()));
            let (r, _) = run_ok(Host::Launcher, &dir, &deck("sphere_wall.in"), &v);
            Run {
                e: r["w1"] / -r["u1"],
                pair: Pair {
                    effective_mass: r["m1"],
                    ..pair0
                },
                v0: -r["u1"],
                forces: table(&dir.join("wall.forces")).iter().map(|row| row[1]).collect(),
            }
        }
    };
    let _ = std::fs::remove_dir_all(&dir);
    run
}

#[test]
fn two_spheres_and_wall_match_the_core_and_the_targets() {
    let mut failures = Vec::new();
    let mut report = Vec::new();
    let mut rows = Vec::new();
    for m in LAWS {
        for g in GEOMETRIES {
            let pair = g.pair();
            let tc = contact_time(m, &pair);
            for integration in INTEGRATIONS {
                let mut at = Vec::new();
                for &n in steps_per_contact(integration) {
                    let dt = tc / n;
                    let gap = gap(dt);
                    let (head, opts) = model_args(m, integration);
                    let tag = format!("sa-{}-{g:?}-{}-{n}", law_name(m), integration.name());
                    let run = collide(g, &head, &opts, dt, gap, tc, &tag);
                    // force criterion: never attractive, also averaged
                    let lmin = run.forces.iter().cloned().fold(f64::INFINITY, f64::min);
                    if lmin < 0.0 {
                        failures.push(format!("{tag}: attractive force {lmin} N"));
                    }
                    let check = Check {
                        host: "LIGGGHTS",
                        law: m,
                        geometry: g,
                        integration,
                        steps_per_contact: n,
                        dt,
                        gap,
                        pair: run.pair,
                        v0: run.v0,
                        e: run.e,
                    };
                    report.push(check.run(&mut failures));
                    at.push(run.e);
                }
                if g == Geometry::Equal {
                    rows.push((
                        format!("demcontact `law {} integration {}`", law_name(m), integration.name()),
                        at[0],
                        at[at.len() - 1],
                    ));
                }
            }
            if g == Geometry::Equal && m == NormalModel::Tsuji {
                // LIGGGHTS's own Tsuji-type law at the same steps (the β
                // formula, overlap criterion)
                let at: Vec<f64> = [30.0, 100.0]
                    .iter()
                    .map(|&n| {
                        let dt = tc / n;
                        let tag = format!("sa-builtin-{n}");
                        collide(g, "hertz tangential history", "", dt, gap(dt), tc, &tag).e
                    })
                    .collect();
                rows.push(("LIGGGHTS `model hertz` (built-in)".into(), at[0], at[1]));
            }
        }
    }
    step_average::conclude("LIGGGHTS", &report, &rows, &failures);
}

/// The step average's history under MPI: an oblique, frictional collision
/// with spin whose pair drifts across the boundary between two ranks
/// (sphere 1 migrates mid-contact, its history travelling with it, and the
/// pair is evaluated from the other atom's side after it: the rate, force
/// and reach keep their sign, the tangential force flips), and the stock
/// binary with the plugin preloaded: velocities and spins after the
/// collision equal the one-rank launcher's to rounding (1e-12 of their
/// scale, as liggghts_collisions.rs's point-integration test).
#[test]
fn step_average_migrating_between_ranks_matches_one_rank() {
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
            ("e", E),
            ("mu", FRICTION),
            ("v", 1.0),
            ("gap", 1e-4),
            // about 40 steps per contact (t_c = 0.6 ms)
            ("dt", 1.5e-5),
            ("steps", 200.0),
            // sphere 1 (centre at -5.05 mm) crosses x = 0 mid-contact
            ("drift", 10.0),
            ("dy", 0.004),
            ("spin", 50.0),
        ]);
        v.push((
            "model",
            "demcontact tangential history integration step_average".to_string(),
        ));
        v.push(("out", "oblique".into()));
        let (r, out) = run_ok(host, &dir, &deck("two_spheres.in"), &v);
        let _ = std::fs::remove_dir_all(&dir);
        (r, out)
    };
    let (one, _) = run_with(Host::Launcher, 1.0, "sa-obl1");
    // frictional and damped: spins and the normal velocity changed
    assert!((one["wz1"] - 50.0).abs() > 1.0 && one["wz2"].abs() > 1.0, "{one:?}");
    assert!(one["w1"] < 0.0 && one["w2"] > 0.0, "{one:?}");
    for host in [Host::MpiLauncher(2), Host::MpiPreload(2), Host::Preload] {
        let px = if host == Host::Preload { 1.0 } else { 2.0 };
        let (two, out) = run_with(host, px, &format!("sa-obl{host:?}").replace(['(', ')'], ""));
        if px == 2.0 {
            // both spheres end on one rank (they started on two)
            let nlocal = out.lines().find(|l| l.starts_with("Nlocal:")).unwrap_or("");
            let w: Vec<&str> = nlocal.split_whitespace().collect();
            assert_eq!(w.get(1..7), Some(&["1", "ave", "2", "max", "0", "min"][..]), "{nlocal}");
        }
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
