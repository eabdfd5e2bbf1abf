//! `integration step_average` in the real LAMMPS (Debian's 29 Sep 2021
//! build; `pair_style demcontact` and `fix wall/gran/demcontact`), against
//! the core (the step-averaged force): head-on collisions at t_c/30 and t_c/100 (the step
//! average also at t_c/50) equal the core's host-identical prediction to
//! 1e-9, and the step average meets the issue's targets on e
//! (tests/hosts/step_average.rs says what is checked). The table of
//! docs/lammps.md ("Step-averaged force") is printed with `-- --nocapture`,
//! with LAMMPS's built-in `pair_style granular ... damping tsuji` at the
//! same steps.
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/step_average.rs"]
mod step_average;
#[path = "hosts/workspace.rs"]
mod workspace;

use demcontact::{Integration, NormalModel, Pair};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use step_average::*;

fn deck(name: &str) -> PathBuf {
    workspace::root().join("tests/lammps").join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-sa-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `input` through the launcher; returns the RESULT values and the
/// normal force on atom 1 of every step (x component as printed).
fn run(dir: &Path, input: &str, vars: &[(&str, String)]) -> (HashMap<String, f64>, Vec<f64>) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_demcontact-lammps"));
    cmd.current_dir(dir)
        .arg("-in")
        .arg(deck(input))
        .args(["-echo", "none", "-screen", "none", "-log"])
        .arg(dir.join("log.lammps"))
        .arg("-var")
        .arg("register")
        .arg(deck("registered.in"));
    for (k, v) in vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    let out = cmd.output().expect("cannot start demcontact-lammps");
    let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
    let t = format!(
        "{}{}{log}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{input} failed:\n{t}");
    let line = t
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT in:\n{t}"));
    let w: Vec<&str> = line.split_whitespace().skip(1).collect();
    let r = w.chunks(2).map(|c| (c[0].to_string(), c[1].parse().unwrap())).collect();
    let forces = std::fs::read_to_string(dir.join("sa.forces"))
        .unwrap()
        .lines()
        .filter_map(|l| l.trim().parse::<f64>().ok())
        .collect();
    (r, forces)
}

/// The law keywords of pair_style and the wall fix.
fn keywords(m: NormalModel, integration: Integration) -> String {
    let mut s = format!(
        "law {} separation force tangential mindlin integration {}",
        m.name(),
        integration.name()
    );
    match m {
        NormalModel::Linear => s += &format!(" stiffness {LINEAR_K:e}"),
        NormalModel::Hertz => s += &format!(" reference_speed {SPEED:e}"),
        _ => {}
    }
    s
}

struct Run {
    e: f64,
    pair: Pair,
    v0: f64,
    /// Normal force on atom 1, repulsive > 0.
    forces: Vec<f64>,
}

/// One collision; `style` None: LAMMPS's built-in granular style (two
/// spheres only) with `coeff`.
fn collide(g: Geometry, law: &str, builtin: Option<&str>, dt: f64, tc: f64, tag: &str) -> Run {
    let dir = scratch(tag);
    let f = |x: f64| format!("{x:e}");
    let gap = gap(dt);
    let ((r1, rho1), other) = g.bodies();
    let mut v: Vec<(&str, String)> = vec![
        ("young", f(YOUNG)),
        ("poisson", f(POISSON)),
        ("e", f(E)),
        ("mu", f(FRICTION)),
        ("v", f(SPEED)),
        ("gap", f(gap)),
        ("dt", f(dt)),
        ("steps", steps(gap, tc, dt).to_string()),
        ("out", "sa".into()),
    ];
    let pair0 = g.pair();
    let run = match other {
        Some((r2, rho2)) => {
            v.extend([
                ("px", "1".to_string()),
                ("r1", f(r1)),
                ("r2", f(r2)),
                ("rho1", f(rho1)),
                ("rho2", f(rho2)),
            ]);
            match builtin {
                Some(coeff) => {
                    v.push(("style", "granular".into()));
                    v.push(("builtin", "1".into()));
                    v.push(("coeff", coeff.into()));
                }
                None => v.push(("style", format!("demcontact {law}"))),
            }
            let (r, fx) = run(&dir, "two_spheres.in", &v);
            let v0 = r["u1"] - r["u2"];
            Run {
                e: (r["w2"] - r["w1"]) / v0,
                pair: Pair {
                    effective_mass: r["m1"] * r["m2"] / (r["m1"] + r["m2"]),
                    ..pair0
                },
                v0,
                // atom 1 is on the left: repulsion points to -x
                forces: fx.iter().map(|x| -x).collect(),
            }
        }
        None => {
            v.extend([("r", f(r1)), ("rho", f(rho1)), ("law", law.to_string())]);
            let (r, fx) = run(&dir, "sphere_wall.in", &v);
            Run {
                e: r["w1"] / -r["u1"],
                pair: Pair {
                    effective_mass: r["m1"],
                    ..pair0
                },
                v0: -r["u1"],
                forces: fx,
            }
        }
    };
    let _ = std::fs::remove_dir_all(&dir);
    run
}

#[test]
fn lammps_collisions_match_the_core_and_the_targets() {
    let mut failures = Vec::new();
    let mut report = Vec::new();
    let mut rows = Vec::new();
    for m in LAWS {
        for g in GEOMETRIES {
            let tc = contact_time(m, &g.pair());
            for integration in INTEGRATIONS {
                let mut at = Vec::new();
                for &n in steps_per_contact(integration) {
                    let dt = tc / n;
                    let tag = format!("{}-{g:?}-{}-{n}", m.name(), integration.name());
                    let run = collide(g, &keywords(m, integration), None, dt, tc, &tag);
                    let lmin = run.forces.iter().cloned().fold(f64::INFINITY, f64::min);
                    if lmin < 0.0 {
                        failures.push(format!("{tag}: attractive force {lmin} N"));
                    }
                    let check = Check {
                        host: "LAMMPS",
                        law: m,
                        geometry: g,
                        integration,
                        steps_per_contact: n,
                        dt,
                        gap: gap(dt),
                        pair: run.pair,
                        v0: run.v0,
                        e: run.e,
                    };
                    report.push(check.run(&mut failures));
                    at.push(run.e);
                }
                if g == Geometry::Equal {
                    rows.push((
                        format!("demcontact `law {} integration {}`", m.name(), integration.name()),
                        at[0],
                        at[at.len() - 1],
                    ));
                }
            }
            if g == Geometry::Equal && m == NormalModel::Tsuji {
                let coeff = format!(
                    "hertz/material {YOUNG:e} {E:e} {POISSON:e} damping tsuji tangential mindlin NULL 0.0 {FRICTION:e}"
                );
                let at: Vec<f64> = [30.0, 100.0]
                    .iter()
                    .map(|&n| collide(g, "", Some(&coeff), tc / n, tc, &format!("builtin-{n}")).e)
                    .collect();
                rows.push((
                    "LAMMPS `granular hertz/material ... damping tsuji` (built-in)".into(),
                    at[0],
                    at[1],
                ));
            }
        }
    }
    step_average::conclude("LAMMPS", &report, &rows, &failures);
}
