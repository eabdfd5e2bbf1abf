//! The time-step report of `pair_style gran model demcontact` and `fix
//! wall/gran model demcontact` in the real LIGGGHTS: printed at `run` once
//! per type pair (the wall's: per atom type) beside the time-step check,
//! its numbers the core's prediction as the CLI's `demcontact accuracy`
//! computes it (tests/hosts/step_report.rs: contact time, steps per
//! contact, worst |Δe| over 8 touch phases for both integrations, the dt
//! for |Δe| <= 1e-3, the stable step, each to the 4 digits printed), and
//! `step_report off` silencing it.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

#[path = "hosts/cases.rs"]
mod cases;

#[path = "hosts/step_report.rs"]
mod step_report;

use cases::{contact_time, Case, FRICTION, POISSON, YOUNG};
use demcontact::{Integration, Law, NormalModel, Pair, Separation};
use harness::{deck, run, run_ok, scratch, text, vars, Host};

fn dt_of(c: &Case) -> f64 {
    contact_time(&c.pair(), c.law, c.v) / 200.0
}

fn model_args(c: &Case, integration: Integration, extra: &str) -> String {
    format!(
        "demcontact tangential history {} integration {}{extra}",
        c.law_keywords(),
        integration.name()
    )
}

fn two_spheres_vars(c: &Case, model: String) -> Vec<(&'static str, String)> {
    let mut v = c.two_spheres_vars(1, 0.001, dt_of(c), 0);
    v.push(("model", model));
    v
}

#[test]
fn the_pair_style_prints_the_cores_numbers_at_run() {
    let cases = [
        (
            Case::equal(NormalModel::Hertz, Separation::Force, 0.5, 1.0),
            Integration::Point,
        ),
        (
            Case::equal(NormalModel::Tsuji, Separation::Overlap, 0.3, 1.0),
            Integration::StepAverage,
        ),
    ];
    for (k, (c, integration)) in cases.iter().enumerate() {
        let dir = scratch(&format!("report{k}"));
        let (r, t) = run_ok(
            Host::Launcher,
            &dir,
            &deck("two_spheres.in"),
            &two_spheres_vars(c, model_args(c, *integration, "")),
        );
        let _ = std::fs::remove_dir_all(&dir);
        let lines = step_report::lines(&t);
        assert_eq!(lines.len(), 1, "one type pair, one report:\n{t}");
        assert!(
            lines[0]
                .starts_with("pair_style gran model demcontact: time step of contacts between atom types 1 and 1: "),
            "{}",
            lines[0]
        );
        let p = step_report::parse(lines[0], "timestep", "max_impact_speed");
        assert_eq!(p.integration, integration.name(), "{}", lines[0]);
        let pair = Pair {
            effective_mass: r["m1"] * r["m2"] / (r["m1"] + r["m2"]),
            ..c.pair()
        };
        let law = Law::new(&c.law().config().with_integration(*integration)).unwrap();
        let q = step_report::check(&p, &law, &pair, dt_of(c), step_report::default_max_impact_speed());
        eprintln!("{c:?} {integration:?}: {}\n  predicted {q:?}", lines[0]);
    }
}

#[test]
fn step_report_off_silences_it_and_a_bad_value_is_refused() {
    let c = Case::equal(NormalModel::Hertz, Separation::Force, 0.5, 1.0);
    let dir = scratch("silent");
    let (_, t) = run_ok(
        Host::Launcher,
        &dir,
        &deck("two_spheres.in"),
        &two_spheres_vars(&c, model_args(&c, Integration::Point, " step_report off")),
    );
    assert!(step_report::lines(&t).is_empty(), "step_report off still printed:\n{t}");
    let out = run(
        Host::Launcher,
        &dir,
        &deck("two_spheres.in"),
        &two_spheres_vars(&c, model_args(&c, Integration::Point, " step_report maybe")),
    );
    let t = text(&out);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(!out.status.success() || t.contains("ERROR"), "{t}");
    assert!(t.contains("step_report"), "the refusal names the keyword:\n{t}");
}

/// sphere_wall.in at `run 0`: the wall's line for atom type 1 (m* the
/// sphere's mass, R* its radius: a flat, immovable wall).
#[test]
fn the_wall_prints_the_cores_numbers_at_run() {
    let c = Case::equal(NormalModel::Hertz, Separation::Overlap, 0.5, 1.0);
    let dt = dt_of(&c);
    let dir = scratch("wall");
    let mut v = vars(&[
        ("r", c.r1),
        ("rho", c.rho1),
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", c.e),
        ("mu", FRICTION),
        ("v", c.v),
        ("gap", 0.001),
        ("dt", dt),
        ("steps", 0.0),
    ]);
    let args = model_args(&c, Integration::Point, "");
    let (head, opts) = args.split_at(args.find(" law ").unwrap());
    v.push(("model", args.clone()));
    v.push(("wallmodel", head.to_string()));
    v.push(("wallopts", opts.trim().to_string()));
    v.push(("out", "wall".into()));
    let (r, t) = run_ok(Host::Launcher, &dir, &deck("sphere_wall.in"), &v);
    let _ = std::fs::remove_dir_all(&dir);
    let walls: Vec<&str> = step_report::lines(&t)
        .into_iter()
        .filter(|l| {
            l.starts_with("fix wall/gran model demcontact: time step of contacts between atom types 1 and 1 (wall): ")
        })
        .collect();
    assert_eq!(walls.len(), 1, "{t}");
    let pair = Pair {
        effective_mass: r["m1"],
        ..c.wall_pair()
    };
    let p = step_report::parse(walls[0], "timestep", "max_impact_speed");
    let q = step_report::check(&p, &c.law(), &pair, dt, step_report::default_max_impact_speed());
    eprintln!("wall: {}\n  predicted {q:?}", walls[0]);
}
