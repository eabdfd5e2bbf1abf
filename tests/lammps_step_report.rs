//! The time-step report of `pair_style demcontact` and `fix
//! wall/gran/demcontact` in the real LAMMPS: printed at `run` once per type
//! pair (and per wall fix), its numbers the core's prediction as the CLI's
//! `demcontact accuracy` computes it (tests/hosts/step_report.rs: contact
//! time, steps per contact, worst |Δe| over 8 touch phases for both
//! integrations, the dt for |Δe| <= 1e-3, each to the 4 digits printed),
//! and `step_report no` silencing it.
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;

#[path = "hosts/cases.rs"]
mod cases;

#[path = "hosts/step_report.rs"]
mod step_report;

use cases::{contact_time, Case, FRICTION, POISSON, YOUNG};
use demcontact::{Integration, Law, NormalModel, Pair, Separation};
use harness::{result, run, run_deck, scratch, text, Host};

/// dt of about 200 steps per contact at the case's speed.
fn dt_of(c: &Case) -> f64 {
    contact_time(&c.pair(), c.law, c.v) / 200.0
}

fn law_of(c: &Case, integration: Integration) -> Law {
    Law::new(&c.law().config().with_integration(integration)).unwrap()
}

/// two_spheres.in with `run 0` (init only) and `style`; LAMMPS's text.
fn two_spheres(c: &Case, style: &str, tag: &str) -> (String, bool) {
    let dir = scratch(tag);
    let mut vars = c.two_spheres_vars(1, 0.001, dt_of(c), 0);
    vars.push(("style", style.to_string()));
    let out = run(Host::Launcher, &dir, &vars);
    let t = text(&dir, &out);
    let _ = std::fs::remove_dir_all(&dir);
    (t, out.status.success())
}

#[test]
fn the_pair_style_prints_the_cores_numbers_at_run() {
    let cases = [
        (
            Case::equal(NormalModel::Hertz, Separation::Force, 0.5, 1.0),
            Integration::Point,
        ),
        (
            Case::equal(NormalModel::Linear, Separation::Overlap, 0.1, 0.3),
            Integration::Point,
        ),
        (
            Case::equal(NormalModel::Tsuji, Separation::Force, 0.3, 1.0),
            Integration::StepAverage,
        ),
    ];
    for (k, (c, integration)) in cases.iter().enumerate() {
        let style = format!(
            "demcontact {} tangential mindlin integration {}",
            c.law_keywords(),
            integration.name()
        );
        let (t, ok) = two_spheres(c, &style, &format!("report{k}"));
        assert!(ok && !t.contains("ERROR"), "{c:?}:\n{t}");
        let lines = step_report::lines(&t);
        assert_eq!(lines.len(), 1, "one type pair, one report:\n{t}");
        assert!(
            lines[0].starts_with("pair_style demcontact: time step of contacts between atom types 1 and 1: "),
            "{}",
            lines[0]
        );
        let p = step_report::parse(lines[0], "timestep", "max_impact_speed");
        assert_eq!(p.integration, integration.name(), "{}", lines[0]);
        let r = result(&t);
        let pair = Pair {
            effective_mass: r["m1"] * r["m2"] / (r["m1"] + r["m2"]),
            ..c.pair()
        };
        let q = step_report::check(
            &p,
            &law_of(c, *integration),
            &pair,
            dt_of(c),
            step_report::default_max_impact_speed(),
        );
        eprintln!("{c:?} {integration:?}: {}\n  predicted {q:?}", lines[0]);
    }
}

#[test]
fn step_report_no_silences_it_and_a_bad_value_is_refused() {
    let c = Case::equal(NormalModel::Hertz, Separation::Force, 0.5, 1.0);
    let style = format!("demcontact {} tangential mindlin step_report no", c.law_keywords());
    let (t, ok) = two_spheres(&c, &style, "silent");
    assert!(ok && !t.contains("ERROR"), "{t}");
    assert!(step_report::lines(&t).is_empty(), "step_report no still printed:\n{t}");
    let style = format!("demcontact {} step_report maybe", c.law_keywords());
    let (t, ok) = two_spheres(&c, &style, "bad");
    assert!(!ok, "{t}");
    assert!(
        t.contains("pair_style demcontact: step_report maybe is invalid: allowed yes"),
        "{t}"
    );
}

/// sphere_wall.in at `run 0`: the wall fix reports the wall contact (m* the
/// sphere's mass, R* its radius), and `step_report no` silences it.
#[test]
fn the_wall_fix_prints_the_cores_numbers_at_run() {
    let c = Case::equal(NormalModel::Tsuji, Separation::Overlap, 0.5, 1.0);
    let dt = dt_of(&c);
    let f = |x: f64| format!("{x:e}");
    let deck = |law: String, tag: &str| {
        let dir = scratch(tag);
        let vars: Vec<(&str, String)> = vec![
            ("law", law),
            ("r", f(c.r1)),
            ("rho", f(c.rho1)),
            ("young", f(YOUNG)),
            ("poisson", f(POISSON)),
            ("e", f(c.e)),
            ("mu", f(FRICTION)),
            ("v", f(c.v)),
            ("gap", f(0.001)),
            ("dt", f(dt)),
            ("steps", "0".into()),
            ("out", "wall".into()),
        ];
        let out = run_deck(Host::Launcher, &dir, "sphere_wall.in", &vars);
        let t = text(&dir, &out);
        let _ = std::fs::remove_dir_all(&dir);
        assert!(out.status.success() && !t.contains("ERROR"), "{t}");
        t
    };
    let t = deck(format!("{} tangential mindlin", c.law_keywords()), "wall");
    let walls: Vec<&str> = step_report::lines(&t)
        .into_iter()
        .filter(|l| {
            l.starts_with("fix wall/gran/demcontact wall: time step of the wall contact of the smallest atom: ")
        })
        .collect();
    assert_eq!(walls.len(), 1, "{t}");
    let r = result(&t);
    let pair = Pair {
        effective_mass: r["m1"],
        ..c.wall_pair()
    };
    let p = step_report::parse(walls[0], "timestep", "max_impact_speed");
    let q = step_report::check(&p, &c.law(), &pair, dt, step_report::default_max_impact_speed());
    eprintln!("wall: {}\n  predicted {q:?}", walls[0]);
    // the deck gives pair_style and the wall fix the same law words: both
    // take step_report (an unknown keyword would stop the fix) and both
    // are silent
    assert_eq!(
        step_report::lines(&t).len(),
        2,
        "the pair style's line and the fix's:\n{t}"
    );
    let t = deck(
        format!("{} tangential mindlin step_report no", c.law_keywords()),
        "wall-silent",
    );
    assert!(step_report::lines(&t).is_empty(), "{t}");
}
