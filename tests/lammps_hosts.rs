//! The same head-on collision in the three real hosts, each with the
//! demcontact law: LAMMPS (`pair_style demcontact`), LIGGGHTS (`pair_style
//! gran model demcontact`) and YADE (`Law2_ScGeom_DemContactPhys_DemContact`),
//! at the same dt and initial gap. The three integrate the same leapfrog
//! (force from x_n and v_{n-1/2}; LAMMPS's velocity Verlet and YADE's
//! NewtonIntegrator visit the same positions) over the same
//! `dc_law_evaluate`, so their restitutions agree with each other and with
//! the core's fixed-step prediction (from each host's own masses) to 1e-9
//! (relative): what differs is the rounding of the per-body positions, the
//! hosts' mass formulas and the 15-17 digits they print, all far below it.
//! The table of docs/lammps.md ("The same collision in three hosts") is
//! checked against what the hosts give (to its 10 printed decimals), and
//! printed for updating it.
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;

#[path = "hosts/cases.rs"]
mod cases;

use cases::{contact_time, fixed_step, Case, FRICTION, LINEAR_K, POISSON, YOUNG};
use demcontact::{NormalModel, Pair, Separation};
use harness::workspace;
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

const LAWS: [(NormalModel, Separation); 4] = [
    (NormalModel::Tsuji, Separation::Force),
    (NormalModel::Tsuji, Separation::Overlap),
    (NormalModel::Hertz, Separation::Force),
    (NormalModel::Hertz, Separation::Overlap),
];
const REQUESTS: [f64; 2] = [0.3, 0.7];
const BEGIN: &str = "<!-- three-hosts:begin -->";
const END: &str = "<!-- three-hosts:end -->";

/// The setup of the docs' comparison tables: dt = t_c/1300, gap = 17.3 v dt.
fn setup(c: &Case) -> (f64, f64, u64) {
    let tc = contact_time(&c.pair(), c.law, c.v);
    let dt = tc / 1300.0;
    let gap = 17.3 * c.v * dt;
    (dt, gap, ((gap / c.v + 3.0 * tc) / dt).ceil() as u64 + 10)
}

/// A host's restitution and the effective mass it used.
#[derive(Debug, Clone, Copy)]
struct Outcome {
    e: f64,
    meff: f64,
}

fn output(mut cmd: Command, what: &str) -> String {
    let out = cmd.output().unwrap_or_else(|e| panic!("cannot start {what}: {e}"));
    let t = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{what} failed:\n{t}");
    t
}

fn launcher(name: &str) -> std::path::PathBuf {
    let exe = workspace::build().join(name);
    assert!(exe.exists(), "{} not found", exe.display());
    exe
}

/// The two-sphere deck's `-var` values shared by LAMMPS's and LIGGGHTS's
/// tests/<host>/two_spheres.in.
fn deck_vars(c: &Case) -> Vec<(&'static str, String)> {
    let (dt, gap, steps) = setup(c);
    c.two_spheres_vars(1, gap, dt, steps)
}

fn from_result(r: &HashMap<String, f64>) -> Outcome {
    Outcome {
        e: (r["w2"] - r["w1"]) / (r["u1"] - r["u2"]),
        meff: r["m1"] * r["m2"] / (r["m1"] + r["m2"]),
    }
}

fn lammps(c: &Case, dir: &Path) -> Outcome {
    let mut vars = deck_vars(c);
    vars.push(("style", format!("demcontact {} tangential mindlin", c.law_keywords())));
    let out = harness::run(harness::Host::Launcher, dir, &vars);
    let t = harness::text(dir, &out);
    assert!(out.status.success() && !t.contains("ERROR"), "LAMMPS {c:?}:\n{t}");
    from_result(&harness::result(&t))
}

fn liggghts(c: &Case, dir: &Path) -> Outcome {
    let mut cmd = Command::new(launcher("demcontact-liggghts"));
    cmd.current_dir(dir)
        .arg("-in")
        .arg(workspace::root().join("tests/liggghts/two_spheres.in"))
        .args(["-echo", "none", "-log", "none"]);
    let mut vars = deck_vars(c);
    vars.push(("model", format!("demcontact tangential history {}", c.law_keywords())));
    for (k, v) in &vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    from_result(&harness::result(&output(cmd, "LIGGGHTS")))
}

/// All cases in one YADE process (tests/yade/collision.py).
fn yade(cases: &[Case], dir: &Path) -> Vec<Outcome> {
    let list: Vec<String> = cases
        .iter()
        .map(|c| {
            let (dt, gap, _) = setup(c);
            // the law's own parameter, as in the decks (Case::law_keywords)
            let own = match c.law {
                NormalModel::Linear => format!("\"kn\": {LINEAR_K:e}, "),
                NormalModel::Hertz | NormalModel::Viscoelastic => format!("\"referenceSpeed\": {:e}, ", c.v_ref),
                NormalModel::Tsuji => String::new(),
            };
            format!(
                "{{\"kind\": \"spheres\", \"law\": \"{}\", \"separation\": \"{}\", \"en\": {:e}, {own}\
                 \"speed\": {:e}, \"r1\": {:e}, \"r2\": {:e}, \"density1\": {:e}, \"density2\": {:e}, \
                 \"young\": {YOUNG:e}, \"poisson\": {POISSON:e}, \"frictionAngle\": {:e}, \"gap\": {gap:e}, \
                 \"dt\": {dt:e}, \"tangential\": \"mindlin\"}}",
                c.law.name(),
                c.separation.name(),
                c.e,
                c.v,
                c.r1,
                c.r2,
                c.rho1,
                c.rho2,
                FRICTION.atan()
            )
        })
        .collect();
    let (input, results) = (dir.join("cases.json"), dir.join("results.json"));
    std::fs::write(&input, format!("[{}]", list.join(",\n"))).unwrap();
    let mut cmd = Command::new(launcher("demcontact-yade"));
    cmd.current_dir(dir)
        .args(["-n", "-x"])
        .arg(workspace::root().join("tests/yade/collision.py"))
        .arg(&input)
        .arg(&results);
    output(cmd, "YADE");
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&results).unwrap()).unwrap();
    r.as_array()
        .unwrap()
        .iter()
        .map(|x| {
            assert_eq!(x["nErrors"], 0, "{x}");
            let (m1, m2) = (x["mass1"].as_f64().unwrap(), x["mass2"].as_f64().unwrap());
            Outcome {
                e: x["e"].as_f64().unwrap(),
                meff: m1 * m2 / (m1 + m2),
            }
        })
        .collect()
}

/// The core's fixed-step restitution for the host's own masses.
fn predicted(c: &Case, o: &Outcome) -> f64 {
    let (dt, gap, _) = setup(c);
    let pair = Pair {
        effective_mass: o.meff,
        ..c.pair()
    };
    fixed_step(&c.law(), &pair, c.v, gap, dt).0
}

/// The docs' table: (law, criterion) → e → [LAMMPS, LIGGGHTS, YADE].
fn doc_table(doc: &str) -> Vec<Vec<[f64; 3]>> {
    let a = doc.find(BEGIN).expect("docs/lammps.md has no three-hosts table") + BEGIN.len();
    let b = doc
        .find(END)
        .expect("docs/lammps.md has no end of the three-hosts table");
    doc[a..b]
        .lines()
        .filter(|l| l.starts_with("| 0."))
        .map(|l| {
            l.split('|')
                .skip(2)
                .filter(|cell| cell.contains('/'))
                .map(|cell| {
                    let v: Vec<f64> = cell
                        .split('(')
                        .next()
                        .unwrap()
                        .split('/')
                        .map(|w| w.trim().parse().unwrap())
                        .collect();
                    [v[0], v[1], v[2]]
                })
                .collect()
        })
        .collect()
}

#[test]
fn lammps_liggghts_and_yade_agree_on_the_same_collision() {
    let dir = std::env::temp_dir().join(format!("demcontact-three-hosts-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let cases: Vec<Case> = REQUESTS
        .iter()
        .flat_map(|&e| LAWS.iter().map(move |&(law, sep)| Case::equal(law, sep, e, 1.0)))
        .collect();
    let in_yade = yade(&cases, &dir);
    let mut worst: f64 = 0.0;
    let mut rows = Vec::new();
    let mut measured: Vec<Vec<[f64; 3]>> = Vec::new();
    for (k, e) in REQUESTS.iter().enumerate() {
        let mut cells = Vec::new();
        let mut row = Vec::new();
        for (l, c) in cases[k * LAWS.len()..(k + 1) * LAWS.len()].iter().enumerate() {
            let hosts = [lammps(c, &dir), liggghts(c, &dir), in_yade[k * LAWS.len() + l]];
            let mut spread: f64 = 0.0;
            for (name, o) in ["LAMMPS", "LIGGGHTS", "YADE"].iter().zip(&hosts) {
                let p = predicted(c, o);
                let rel = (o.e - p).abs() / p;
                assert!(
                    rel < 1e-9,
                    "{name} {c:?}: e = {}, core fixed-step {p} (rel {rel:e})",
                    o.e
                );
                for other in &hosts {
                    spread = spread.max((o.e - other.e).abs() / other.e);
                }
                worst = worst.max(rel);
            }
            assert!(spread < 1e-9, "{c:?}: {hosts:?}");
            worst = worst.max(spread);
            cells.push(format!(
                "{:.10} / {:.10} / {:.10} ({spread:.0e})",
                hosts[0].e, hosts[1].e, hosts[2].e
            ));
            row.push([hosts[0].e, hosts[1].e, hosts[2].e]);
        }
        rows.push(format!("| {e:.1} | {} |", cells.join(" | ")));
        measured.push(row);
    }
    let _ = std::fs::remove_dir_all(&dir);
    let c = Case::equal(NormalModel::Tsuji, Separation::Force, 0.5, 1.0);
    let (dt, _, _) = setup(&c);
    let table = [
        format!(
            "LAMMPS e / LIGGGHTS e / YADE e (largest relative difference between them), demcontact law \
             in all three, tangential Mindlin spring; two spheres R = 5 mm, rho = 2500 kg/m^3, E = 5 MPa, \
             nu = 0.45, head-on at 1 m/s, dt = t_c/1300 = {dt:.4e} s, gap = 17.3 v dt. Measured by \
             tests/lammps_hosts.rs; largest difference between the hosts or from the core's fixed-step \
             prediction {worst:.1e}."
        ),
        String::new(),
        format!(
            "| requested e | {} |",
            LAWS.iter()
                .map(|(l, s)| format!("{}, {}", l.name(), s.name()))
                .collect::<Vec<_>>()
                .join(" | ")
        ),
        format!("|---|{}", "---|".repeat(LAWS.len())),
    ]
    .into_iter()
    .chain(rows)
    .collect::<Vec<_>>()
    .join("\n");
    eprintln!("{table}");
    let doc = std::fs::read_to_string(workspace::root().join("docs/lammps.md")).unwrap();
    let documented = doc_table(&doc);
    assert_eq!(
        documented.len(),
        measured.len(),
        "docs/lammps.md's table, now:\n{table}"
    );
    for (drow, mrow) in documented.iter().zip(&measured) {
        assert_eq!(drow.len(), mrow.len(), "docs/lammps.md's table, now:\n{table}");
        for (d, m) in drow.iter().zip(mrow) {
            for k in 0..3 {
                // 10 decimals printed: 5e-11 of rounding
                assert!((d[k] - m[k]).abs() <= 1e-10, "docs/lammps.md's table, now:\n{table}");
            }
        }
    }
}
