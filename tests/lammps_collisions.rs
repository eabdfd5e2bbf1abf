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

#[path = "lammps/harness.rs"]
mod harness;

#[path = "hosts/cases.rs"]
mod cases;

use cases::{contact_time, fixed_step, Case, FRICTION, POISSON, YOUNG};
use demcontact::{NormalModel, Pair, Separation};
use demcontact_analysis::collision::fixed_step::{self as fixed, FixedStep};
use demcontact_analysis::collision::Collision;
use harness::{result, run, run_deck, scratch, text, Host};

/// `pair_style demcontact` with the case's law and the Mindlin tangential
/// spring.
fn style(c: &Case) -> String {
    format!("demcontact {}", law_keywords(c))
}

/// The law keywords of pair_style and the wall fix.
fn law_keywords(c: &Case) -> String {
    format!("{} tangential mindlin", c.law_keywords())
}

/// dt resolving the elastic contact by about 200 steps, and the number of
/// steps covering the approach and three contact times.
fn steps(c: &Case, gap: f64) -> (f64, u64) {
    let tc = contact_time(&c.pair(), c.law, c.v);
    let dt = tc / 200.0;
    (dt, ((gap / c.v + 3.0 * tc) / dt).ceil() as u64 + 10)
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
    collide_with(host, c, tag, &[("style", style(c))])
}

/// The collision of `c` with `style` (and the deck's other variables)
/// given by `with`.
fn collide_with(host: Host, c: &Case, tag: &str, with: &[(&'static str, String)]) -> Measured {
    let dir = scratch(tag);
    let gap = 0.37 * c.v * steps(c, 0.0).0;
    let (dt, steps) = steps(c, gap);
    let px = if host == Host::MpiLauncher { 2 } else { 1 };
    let mut vars = c.two_spheres_vars(px, gap, dt, steps);
    vars.extend_from_slice(with);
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
    let (dt, _) = steps(c, 0.0);
    let gap = 0.37 * c.v * dt;
    fixed_step(&c.law(), &pair, c.v, gap, dt)
}

fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    for &law in NormalModel::ALL {
        for separation in [Separation::Overlap, Separation::Force] {
            for (e, v) in [(0.1, 0.3), (0.5, 1.0), (0.9, 3.0)] {
                out.push(Case::equal(law, separation, e, v));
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
                v_ref: 0.7,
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

/// A sphere against a frozen one (`fix freeze`): the frozen atom is
/// immovable, so the pair's m* is the moving sphere's mass (R* that of the
/// two radii, the pair setter's branch for a frozen atom); LAMMPS's e equals
/// the core's fixed-step prediction for that pair to 1e-9, as for two free
/// spheres. The prediction with the two-sphere m* misses by far more (up to
/// 4.0e-3, measured: the test can fail).
#[test]
fn a_frozen_sphere_is_immovable() {
    // the largest difference of LAMMPS's e from the two-sphere m*'s prediction
    let mut apart: f64 = 0.0;
    for (k, c) in cases().iter().filter(|c| c.law == NormalModel::Tsuji).enumerate() {
        let m = collide_with(
            Host::Launcher,
            c,
            &format!("frozen{k}"),
            &[("style", style(c)), ("frozen", "1".into())],
        );
        let (dt, _) = steps(c, 0.0);
        let gap = 0.37 * c.v * dt;
        let frozen = Pair {
            effective_mass: m.m1,
            ..c.pair()
        };
        let (e_pred, _) = fixed_step(&c.law(), &frozen, c.v, gap, dt);
        let rel = (m.e - e_pred).abs() / e_pred;
        assert!(
            rel < 1e-9,
            "{c:?}: LAMMPS e = {}, core fixed-step {e_pred} (rel {rel:e})",
            m.e
        );
        let free = Pair {
            effective_mass: m.m1 * m.m2 / (m.m1 + m.m2),
            ..c.pair()
        };
        let (e_free, _) = fixed_step(&c.law(), &free, c.v, gap, dt);
        apart = apart.max((m.e - e_free).abs() / e_free);
    }
    // the calibrated e does not depend on m*, the fixed-step error does
    // (through the contact time): far above the 1e-9 checked
    assert!(apart > 1e-6, "no case tells the two m* apart ({apart:e})");
    eprintln!("frozen: the two-sphere m* would miss LAMMPS's e by up to {apart:e}");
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
        let plane = c.wall_pair();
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
        let (dt, _) = steps(c, 0.0);
        let gap = 0.61 * c.v * dt;
        let steps = ((gap / c.v) / dt).ceil() as u64 + 6 * 200 + 10;
        let dir = scratch(&format!("wall{k}-{}", cylinder.unwrap_or(0.0)));
        let f = |x: f64| format!("{x:e}");
        let mut vars: Vec<(&str, String)> = vec![
            ("law", law_keywords(c)),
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
        let o = fixed::solve(&col, &FixedStep { dt, initial_gap: gap }).unwrap();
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

/// LAMMPS's own `gran/hertz/history` is the core's viscoelastic Hertz law:
/// its normal force sqrt(R* δ) (k_n δ − m* γ_n v_n) is k δ^{3/2} + c δ^{1/2} δ'
/// with k = k_n sqrt(R*), k_n = 4/3 E*, and c = m* γ_n sqrt(R*) (Kuwabara &
/// Kono; docs/physics.md). With γ_n = d k t0 / (m* sqrt(R*)) from the core's
/// calibration d of `law viscoelastic` (d = c t0 sqrt(δ0) / m* = c / (k t0),
/// src/model/viscoelastic.rs) it gives the same collision as `pair_style
/// demcontact law viscoelastic`: under the overlap criterion without
/// `limit_damping`, under the force criterion (F_n = max(0, F_s + F_d)) with
/// it. Equal to 1e-9: the two evaluate equivalent formulas in a different
/// order (rounding only; observed: equal in all 17 digits printed); this is
/// the conversion of docs/lammps.md's gran/hertz/history rows.
#[test]
fn gran_hertz_history_is_the_viscoelastic_law() {
    for (k, (e, separation)) in [
        (0.3, Separation::Overlap),
        (0.7, Separation::Overlap),
        (0.3, Separation::Force),
    ]
    .into_iter()
    .enumerate()
    {
        let c = Case::equal(NormalModel::Viscoelastic, separation, e, 1.0);
        let ours = collide(Host::Launcher, &c, &format!("visco{k}"));
        let p = Pair {
            effective_mass: ours.m1 * ours.m2 / (ours.m1 + ours.m2),
            ..c.pair()
        };
        let d = demcontact::calibration::calibrate(c.law, separation, e).unwrap();
        let kn = 4.0 / 3.0 * p.effective_young;
        let spring = kn * p.effective_radius.sqrt();
        let t0 = (p.effective_mass * c.v * c.v / spring).powf(0.4) / c.v;
        let gamma_n = d * spring * t0 / (p.effective_mass * p.effective_radius.sqrt());
        let limit = if separation == Separation::Force {
            " limit_damping"
        } else {
            ""
        };
        let builtin = collide_with(
            Host::Launcher,
            &c,
            &format!("hh{k}"),
            &[
                (
                    "style",
                    format!("gran/hertz/history {kn:e} NULL {gamma_n:e} NULL {FRICTION:e} 1{limit}"),
                ),
                ("builtin", "2".into()),
            ],
        );
        let rel = (builtin.e - ours.e).abs() / ours.e;
        assert!(
            rel < 1e-9,
            "e = {e} {separation:?}: gran/hertz/history {}, demcontact viscoelastic {} (rel {rel:e})",
            builtin.e,
            ours.e
        );
        eprintln!(
            "e = {e} {separation:?}: gran/hertz/history {} (rel {rel:.1e})",
            builtin.e
        );
        let pull = builtin.forces.iter().cloned().fold(f64::INFINITY, f64::min);
        assert_eq!(
            pull < 0.0,
            separation == Separation::Overlap,
            "{separation:?}: least force {pull}"
        );
    }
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
        v_ref: 1.0,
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
    let base = Case::equal(NormalModel::Tsuji, Separation::Force, 0.5, 1.0);
    let (dt, _) = steps(&base, 0.0);
    let bad: &[(&str, &str, &str)] = &[
        (
            "style",
            "demcontact law foo",
            "law = \"foo\" is invalid: allowed names linear, hertz, tsuji",
        ),
        (
            "style",
            "demcontact separation sideways",
            "separation = \"sideways\" is invalid: allowed names overlap, force",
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
        ("style", "demcontact law linear", "law linear needs stiffness"),
        (
            "style",
            "demcontact stiffness 5",
            "stiffness = 5 is not used by law tsuji",
        ),
        ("style", "demcontact colour red", "unknown keyword colour"),
        ("e", "1.5", "restitution = 1.5 is invalid: allowed range (0, 1]"),
        ("poisson", "0.7", "poisson_ratio = 0.7 is invalid"),
        (
            "style",
            "demcontact tangential none",
            "friction = 0.5 is given but tangential none makes the contacts frictionless",
        ),
        ("mu", "-0.5", "friction = -0.5 is invalid"),
        (
            "dt",
            "1e-2",
            "timestep = 0.01 s is too large for a stable integration of contacts between atom types 1 and 1",
        ),
    ];
    for (k, (var, value, expect)) in bad.iter().enumerate() {
        let dir = scratch(&format!("bad{k}"));
        let mut vars: Vec<(&str, String)> = vec![
            ("style", style(&base)),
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
        // a wall 100 times stiffer than the spheres: the pair's check
        // passes (limit 2.5e-4 s), the wall's does not
        (
            "dt,wall_young",
            "1e-4,5e8",
            "timestep = 0.0001 s is too large for a stable integration of the wall contact",
        ),
        ("dt", "0", "timestep = 0: the time step must be finite and > 0"),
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
        // "a,b" sets variables a and b to the values "x,y"
        for (var, value) in var.split(',').zip(value.split(',')) {
            match vars.iter_mut().find(|v| v.0 == var) {
                Some(v) => v.1 = value.to_string(),
                None => vars.push((var, value.to_string())),
            }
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
