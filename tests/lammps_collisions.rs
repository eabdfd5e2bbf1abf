//! Head-on collisions in the real LAMMPS (Debian's 29 Sep 2021 build) with
//! `pair_style demcontact`, against the core's predictions.
//!
//! - LAMMPS's restitution equals the core's fixed-step (host-identical)
//!   prediction for the same pair, dt and initial gap to 1e-9 (relative):
//!   `fix nve/sphere` with a pair force is the same leapfrog as the core's
//!   fixed-step solver (force from x_n and v_{n-1/2}) over the same
//!   `dc_law_evaluate`; what differs is the rounding of the per-body vs.
//!   relative update and the 17 digits printed, both far below 1e-9.
//! - With `separation force` the normal force on the spheres is never
//!   attractive; with `separation overlap` and damping it is (the artefact
//!   the force criterion removes), which shows the check can fail.
//! - The same run under `mpirun -np 2` (one sphere per rank), and through the
//!   deck-level python registration in the stock `lmp`, gives the same
//!   numbers to the last digit.
//! - Bad keywords stop LAMMPS with the core's message naming the keyword.
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/workspace.rs"]
mod workspace;

use demcontact::collision::fixed_step::{self, FixedStep};
use demcontact::collision::Collision;
use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const YOUNG: f64 = 5e6;
const POISSON: f64 = 0.45;
const FRICTION: f64 = 0.5;
/// Linear spring stiffness used for `law linear` [N/m].
const LINEAR_K: f64 = 2e4;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Host {
    Launcher,
    MpiLauncher,
    /// Stock `lmp` with the deck-level python registration.
    StockPython,
}

fn deck(name: &str) -> PathBuf {
    workspace::root().join("tests/lammps").join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(host: Host, dir: &Path, vars: &[(&str, String)]) -> Output {
    run_deck(host, dir, "two_spheres.in", vars)
}

fn run_deck(host: Host, dir: &Path, input: &str, vars: &[(&str, String)]) -> Output {
    let launcher = env!("CARGO_BIN_EXE_demcontact-lammps");
    let mut cmd = match host {
        Host::Launcher => {
            let mut c = Command::new(launcher);
            c.arg("-var").arg("register").arg(deck("registered.in"));
            c
        }
        Host::MpiLauncher => {
            let mut c = Command::new("mpirun");
            c.args(["-np", "2", "--oversubscribe"])
                .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
                .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
                .env("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
                .arg(launcher);
            c.arg("-var").arg("register").arg(deck("registered.in"));
            c
        }
        Host::StockPython => {
            let lib = workspace::build().join("libdemcontact_lammps.so");
            assert!(lib.exists(), "{} not found", lib.display());
            let mut c = Command::new("lmp");
            c.arg("-var").arg("demcontact_lib").arg(lib);
            c.arg("-var").arg("register").arg(deck("register.in"));
            c
        }
    };
    cmd.current_dir(dir)
        .arg("-in")
        .arg(deck(input))
        .args(["-echo", "none", "-log", "none", "-screen", "none"]);
    for (k, v) in vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    // -screen none: LAMMPS's messages go to stdout only where they are
    // errors; RESULT comes from `print`, which also honours -screen, so
    // the deck's output is read from its log instead.
    cmd.arg("-log").arg(dir.join("log.lammps"));
    cmd.output().unwrap_or_else(|e| panic!("cannot start {host:?}: {e}"))
}

fn text(dir: &Path, out: &Output) -> String {
    let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
    format!(
        "{}{}{log}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

fn result(text: &str) -> HashMap<String, f64> {
    let line = text
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT line in:\n{text}"));
    let w: Vec<&str> = line.split_whitespace().skip(1).collect();
    w.chunks(2).map(|c| (c[0].to_string(), c[1].parse().unwrap())).collect()
}

#[derive(Debug, Clone, Copy)]
struct Case {
    law: NormalModel,
    separation: Separation,
    e: f64,
    v: f64,
    r1: f64,
    r2: f64,
    rho1: f64,
    rho2: f64,
}

impl Case {
    fn style(&self) -> String {
        format!("demcontact {}", self.law_keywords())
    }

    /// The law keywords of pair_style and the wall fix.
    fn law_keywords(&self) -> String {
        let mut s = format!(
            "law {} separation {} tangential mindlin",
            self.law.name(),
            self.separation.name()
        );
        match self.law {
            NormalModel::Linear => s += &format!(" stiffness {LINEAR_K:e}"),
            NormalModel::Hertz | NormalModel::Viscoelastic => s += &format!(" reference_speed {:e}", self.v),
            NormalModel::Tsuji => {}
        }
        s
    }

    fn law(&self) -> Law {
        let mut c = LawConfig::new(self.law, self.separation, DampingSpec::Restitution(self.e))
            .with_tangential(TangentialModel::Mindlin, 0.0);
        match self.law {
            NormalModel::Linear => c = c.with_stiffness(LINEAR_K),
            NormalModel::Hertz | NormalModel::Viscoelastic => c = c.with_reference_speed(self.v),
            NormalModel::Tsuji => {}
        }
        Law::new(&c).unwrap()
    }

    fn pair(&self) -> Pair {
        Pair::from_bodies(
            &Body::sphere(YOUNG, POISSON, self.r1, self.rho1),
            &Body::sphere(YOUNG, POISSON, self.r2, self.rho2),
            FRICTION,
        )
        .unwrap()
    }

    /// dt resolving the elastic contact by about 200 steps, and the number
    /// of steps covering the approach and three contact times.
    fn steps(&self, gap: f64) -> (f64, u64) {
        let p = self.pair();
        let m = p.effective_mass;
        let tc = match self.law {
            NormalModel::Linear => std::f64::consts::PI * (m / LINEAR_K).sqrt(),
            _ => {
                let k = 4.0 / 3.0 * p.effective_young * p.effective_radius.sqrt();
                3.21807 * (m * self.v * self.v / k).powf(0.4) / self.v
            }
        };
        let dt = tc / 200.0;
        (dt, ((gap / self.v + 3.0 * tc) / dt).ceil() as u64 + 10)
    }
}

struct Measured {
    e: f64,
    m1: f64,
    m2: f64,
    /// Normal force on sphere 1 of every step (positive = repulsive).
    forces: Vec<f64>,
    raw: String,
}

fn collide(host: Host, c: &Case, tag: &str) -> Measured {
    let dir = scratch(tag);
    let gap = 0.37 * c.v * c.steps(0.0).0;
    let (dt, steps) = c.steps(gap);
    let px = if host == Host::MpiLauncher { 2 } else { 1 };
    let f = |x: f64| format!("{x:e}");
    let vars: Vec<(&str, String)> = vec![
        ("style", c.style()),
        ("px", px.to_string()),
        ("r1", f(c.r1)),
        ("r2", f(c.r2)),
        ("rho1", f(c.rho1)),
        ("rho2", f(c.rho2)),
        ("young", f(YOUNG)),
        ("poisson", f(POISSON)),
        ("e", f(c.e)),
        ("mu", f(FRICTION)),
        ("v", f(c.v)),
        ("gap", f(gap)),
        ("dt", f(dt)),
        ("steps", steps.to_string()),
        ("out", "pair".into()),
    ];
    let out = run(host, &dir, &vars);
    let t = text(&dir, &out);
    assert!(out.status.success() && !t.contains("ERROR"), "{host:?} failed:\n{t}");
    let r = result(&t);
    let forces: Vec<f64> = std::fs::read_to_string(dir.join("pair.forces"))
        .unwrap()
        .lines()
        .filter_map(|l| l.trim().parse::<f64>().ok())
        .map(|fx| -fx)
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    let v0 = r["u1"] - r["u2"];
    Measured {
        e: (r["w2"] - r["w1"]) / v0,
        m1: r["m1"],
        m2: r["m2"],
        forces,
        raw: t.lines().filter(|l| l.starts_with("RESULT")).collect(),
    }
}

fn predicted(c: &Case, m: &Measured) -> (f64, bool) {
    let pair = Pair {
        effective_mass: m.m1 * m.m2 / (m.m1 + m.m2),
        ..c.pair()
    };
    let (dt, _) = c.steps(0.0);
    let gap = 0.37 * c.v * dt;
    let col = Collision::new(c.law(), pair, c.v).unwrap();
    let o = fixed_step::solve(&col, &FixedStep { dt, initial_gap: gap }).unwrap();
    assert!(o.separated);
    (o.restitution, o.attractive_duration > 0.0)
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
    };
    let mut out = Vec::new();
    for &law in NormalModel::ALL {
        for separation in [Separation::Overlap, Separation::Force] {
            for (e, v) in [(0.1, 0.3), (0.5, 1.0), (0.9, 3.0)] {
                out.push(Case {
                    law,
                    separation,
                    e,
                    v,
                    ..base
                });
            }
            out.push(Case {
                law,
                separation,
                e: 0.3,
                v: 0.7,
                r1: 0.004,
                r2: 0.007,
                rho1: 7800.0,
                rho2: 2500.0,
            });
        }
    }
    out
}

#[test]
fn restitution_equals_the_cores_fixed_step_prediction() {
    let mut worst: f64 = 0.0;
    for (k, c) in cases().iter().enumerate() {
        let m = collide(Host::Launcher, c, &format!("case{k}"));
        let (e_pred, attractive) = predicted(c, &m);
        let rel = (m.e - e_pred).abs() / e_pred;
        worst = worst.max(rel);
        assert!(
            rel < 1e-9,
            "{c:?}: LAMMPS e = {}, core fixed-step {e_pred} (rel {rel:e})",
            m.e
        );
        let min_force = m.forces.iter().cloned().fold(f64::INFINITY, f64::min);
        match c.separation {
            Separation::Force => assert!(min_force >= 0.0, "{c:?}: attractive force {min_force}"),
            Separation::Overlap => {
                assert_eq!(
                    min_force < 0.0,
                    attractive,
                    "{c:?}: attraction in LAMMPS {min_force} vs core"
                )
            }
        }
    }
    eprintln!(
        "{} cases, worst relative difference from the core {worst:e}",
        cases().len()
    );
}

/// One sphere against a wall of `fix wall/gran/demcontact`, head-on: the
/// plane `xplane 0.0 NULL` (`cylinder` None; R* = r) or the inside of
/// `zcylinder R` (R* = r R/(R − r), a concave Hertz contact). LAMMPS's e
/// equals the core's fixed-step prediction for that sphere–wall pair (m* = m,
/// E* from the same material on both sides) to 1e-9, and the wall never
/// pulls under the force criterion. Returns the worst relative difference.
fn wall_cases(cylinder: Option<f64>) -> f64 {
    let mut worst: f64 = 0.0;
    for (k, c) in cases().iter().filter(|c| c.r1 == c.r2).enumerate() {
        let plane = Pair::from_bodies(
            &Body::sphere(YOUNG, POISSON, c.r1, c.rho1),
            &Body::wall(YOUNG, POISSON),
            FRICTION,
        )
        .unwrap();
        let wall_pair = Pair {
            effective_radius: match cylinder {
                None => c.r1,
                Some(big) => c.r1 * big / (big - c.r1),
            },
            ..plane
        };
        // the two-sphere dt of this case (about 200 steps per contact of two
        // spheres; the wall contact, with twice the m*, lasts longer), and
        // steps for the approach and 6 two-sphere contact times
        let (dt, _) = c.steps(0.0);
        let gap = 0.61 * c.v * dt;
        let steps = ((gap / c.v) / dt).ceil() as u64 + 6 * 200 + 10;
        let dir = scratch(&format!("wall{k}-{}", cylinder.unwrap_or(0.0)));
        let f = |x: f64| format!("{x:e}");
        let mut vars: Vec<(&str, String)> = vec![
            ("law", c.law_keywords()),
            ("r", f(c.r1)),
            ("rho", f(c.rho1)),
            ("young", f(YOUNG)),
            ("poisson", f(POISSON)),
            ("e", f(c.e)),
            ("mu", f(FRICTION)),
            ("v", f(c.v)),
            ("gap", f(gap)),
            ("dt", f(dt)),
            ("steps", steps.to_string()),
            ("out", "wall".into()),
        ];
        if let Some(big) = cylinder {
            vars.push(("cylinder", f(big)));
        }
        let out = run_deck(Host::Launcher, &dir, "sphere_wall.in", &vars);
        let t = text(&dir, &out);
        assert!(out.status.success() && !t.contains("ERROR"), "{c:?} failed:\n{t}");
        let r = result(&t);
        let forces: Vec<f64> = std::fs::read_to_string(dir.join("wall.forces"))
            .unwrap()
            .lines()
            .filter_map(|l| l.trim().parse::<f64>().ok())
            .collect();
        let _ = std::fs::remove_dir_all(&dir);
        let e = -r["w1"] / r["u1"];
        let pair = Pair {
            effective_mass: r["m1"],
            ..wall_pair
        };
        let col = Collision::new(c.law(), pair, c.v).unwrap();
        let o = fixed_step::solve(&col, &FixedStep { dt, initial_gap: gap }).unwrap();
        assert!(o.separated);
        let rel = (e - o.restitution).abs() / o.restitution;
        worst = worst.max(rel);
        assert!(
            rel < 1e-9,
            "{c:?} {cylinder:?}: LAMMPS wall e = {e}, core fixed-step {} (rel {rel:e})",
            o.restitution
        );
        // the wall pushes the sphere back, against its approach velocity u1
        let repulsive = |fx: f64| -fx * r["u1"].signum();
        let min_force = forces.iter().map(|&fx| repulsive(fx)).fold(f64::INFINITY, f64::min);
        match c.separation {
            Separation::Force => assert!(min_force >= 0.0, "{c:?}: attractive wall force {min_force}"),
            Separation::Overlap => assert_eq!(min_force < 0.0, o.attractive_duration > 0.0, "{c:?}"),
        }
    }
    worst
}

#[test]
fn sphere_wall_restitution_equals_the_cores_fixed_step_prediction() {
    eprintln!(
        "sphere-plane: worst relative difference from the core {:e}",
        wall_cases(None)
    );
}

/// R = 5 cm for spheres of r = 5 mm: R* = 5.56 mm. The calibrated e does not
/// depend on R*, but the fixed-step error does (through the contact time):
/// predicting with the plane's R* = r instead misses LAMMPS's e by up to
/// 2.2e-3 (measured), far above the 1e-9 checked.
#[test]
fn sphere_inside_a_cylinder_uses_the_concave_contact_radius() {
    eprintln!(
        "sphere-cylinder: worst relative difference from the core {:e}",
        wall_cases(Some(0.05))
    );
}

#[test]
fn mpi_and_the_stock_lmp_give_the_same_digits() {
    let c = Case {
        law: NormalModel::Tsuji,
        separation: Separation::Force,
        e: 0.5,
        v: 1.0,
        r1: 0.004,
        r2: 0.007,
        rho1: 7800.0,
        rho2: 2500.0,
    };
    let serial = collide(Host::Launcher, &c, "serial");
    let mpi = collide(Host::MpiLauncher, &c, "mpi");
    let stock = collide(Host::StockPython, &c, "stock");
    assert_eq!(serial.raw, mpi.raw);
    assert_eq!(serial.raw, stock.raw);
    assert!((serial.e - predicted(&c, &serial).0).abs() < 1e-9);
}

#[test]
fn bad_keywords_stop_with_messages_naming_them() {
    let base = Case {
        law: NormalModel::Tsuji,
        separation: Separation::Force,
        e: 0.5,
        v: 1.0,
        r1: 0.005,
        r2: 0.005,
        rho1: 2500.0,
        rho2: 2500.0,
    };
    let (dt, _) = base.steps(0.0);
    let bad: &[(&str, &str, &str)] = &[
        (
            "style",
            "demcontact law foo",
            "law foo is not one of 'linear', 'hertz', 'tsuji'",
        ),
        (
            "style",
            "demcontact separation sideways",
            "separation sideways is not one of",
        ),
        (
            "style",
            "demcontact integration midpoint",
            "integration = \"midpoint\" is invalid: allowed names point, step_average",
        ),
        (
            "style",
            "demcontact max_impact_speed 0",
            "max_impact_speed = 0 is invalid: allowed range (0, inf)",
        ),
        ("style", "demcontact law linear", "stiffness = 0 is invalid"),
        (
            "style",
            "demcontact stiffness 5",
            "stiffness = 5 is not a parameter of law tsuji",
        ),
        ("style", "demcontact colour red", "unknown keyword colour"),
        ("e", "1.5", "restitution = 1.5 is invalid: allowed range (0, 1]"),
        ("poisson", "0.7", "poisson_ratio"),
        ("mu", "-0.5", "friction = -0.5 is invalid"),
        ("dt", "1e-2", "is above the stable step"),
    ];
    for (k, (var, value, expect)) in bad.iter().enumerate() {
        let dir = scratch(&format!("bad{k}"));
        let mut vars: Vec<(&str, String)> = vec![
            ("style", base.style()),
            ("px", "1".into()),
            ("r1", "0.005".into()),
            ("r2", "0.005".into()),
            ("rho1", "2500".into()),
            ("rho2", "2500".into()),
            ("young", "5e6".into()),
            ("poisson", "0.45".into()),
            ("e", "0.5".into()),
            ("mu", "0.5".into()),
            ("v", "1".into()),
            ("gap", "1e-4".into()),
            ("dt", format!("{dt:e}")),
            ("steps", "10".into()),
            ("out", "pair".into()),
        ];
        for v in vars.iter_mut() {
            if v.0 == *var {
                v.1 = value.to_string();
            }
        }
        let out = run(Host::Launcher, &dir, &vars);
        let t = text(&dir, &out);
        let _ = std::fs::remove_dir_all(&dir);
        assert!(
            !out.status.success() || t.contains("ERROR"),
            "{var} {value} accepted:\n{t}"
        );
        let line = t.lines().find(|l| l.contains("ERROR")).unwrap_or("");
        assert!(
            line.contains("pair_style demcontact") && line.contains(expect),
            "{var} {value}: {line}"
        );
    }
}

/// The wall fix's own keywords (geometry and motion) stop LAMMPS with a
/// message naming them; its law and material keywords are the core's
/// (checked through pair_style above and the same host layer).
#[test]
fn bad_wall_keywords_stop_with_messages_naming_them() {
    let bad: &[(&str, &str, &str)] = &[
        ("extra", "wiggle q 1 1", "wiggle dim q is not x, y or z"),
        ("extra", "wiggle x 1e-5 0.01 shear y 1", "wiggle and shear together"),
        ("extra", "shear x 1", "moves a"),
        ("extra", "wiggle x 1e-5 0", "wiggle period must be finite and > 0"),
        ("extra", "bogus 1", "unknown keyword bogus after the wall"),
        ("cylinder", "-0.05", "zcylinder radius = -0.05 must be finite and > 0"),
    ];
    for (k, (var, value, expect)) in bad.iter().enumerate() {
        let dir = scratch(&format!("badwall{k}"));
        let mut vars: Vec<(&str, String)> = vec![
            ("law", "law tsuji separation force tangential mindlin".into()),
            ("r", "0.005".into()),
            ("rho", "2500".into()),
            ("young", "5e6".into()),
            ("poisson", "0.45".into()),
            ("e", "0.5".into()),
            ("mu", "0.5".into()),
            ("v", "1".into()),
            ("gap", "1e-5".into()),
            ("dt", "1e-6".into()),
            ("steps", "10".into()),
            ("out", "wall".into()),
        ];
        match vars.iter_mut().find(|v| v.0 == *var) {
            Some(v) => v.1 = value.to_string(),
            None => vars.push((var, value.to_string())),
        }
        let out = run_deck(Host::Launcher, &dir, "sphere_wall.in", &vars);
        let t = text(&dir, &out);
        let _ = std::fs::remove_dir_all(&dir);
        let line = t.lines().find(|l| l.contains("ERROR")).unwrap_or("");
        assert!(
            !out.status.success() || !line.is_empty(),
            "{var} {value} accepted:\n{t}"
        );
        assert!(line.contains(expect), "{var} {value}: {line}");
    }
}
