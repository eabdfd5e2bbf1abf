//! The warnings of `pair_style demcontact` and `fix wall/gran/demcontact`
//! in the real LAMMPS (Debian's 29 Sep 2021 build), docs/lammps.md,
//! *Warnings*:
//! - contacts whose overlap reached R* (outside every law's validity) are
//!   counted, and each run ends with one warning giving their count and the
//!   largest overlap/R* (no refusal: the run goes on), in the pair style
//!   (a pair split between two MPI ranks counted once) and the wall fix;
//! - the first impact faster than max_impact_speed (the speed the time-step
//!   check assumed) is warned once, in the pair style and the wall fix;
//! - LAMMPS's own `fix wall/gran` or `wall/gran/region` beside
//!   `pair_style demcontact`, or the wall fix beside another pair style,
//!   is a deck with two contact laws: warned once at init, naming the other.
//!
//! The spheres: r = 0.5 m, 1000 kg/m^3, E = 1e5 Pa, nu = 0.3, dt = 1 ms
//! (the Hertz contact time at 10 m/s is about 0.3 s).
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;

use harness::{run_deck, scratch, text, Host};

const LAW: &str = "law tsuji tangential mindlin";
const MATERIAL: &str = "youngs_modulus 1e5 poisson_ratio 0.3 restitution 0.5 friction 0.3";

fn pair_style() -> String {
    format!("pair_style demcontact {LAW}\npair_coeff * * {MATERIAL}\n")
}

fn wall_fix(wall: &str) -> String {
    format!("fix wall all wall/gran/demcontact {LAW} {MATERIAL} {wall}\n")
}

/// `create_atoms` of a sphere at `x` with velocity `v`.
fn sphere(x: [f64; 3], v: [f64; 3]) -> String {
    format!(
        "create_atoms 1 single {} {} {} units box\nset atom $(count(all)) diameter 1.0 density 1000.0\n\
         set atom $(count(all)) vx {} vy {} vz {}\n",
        x[0], x[1], x[2], v[0], v[1], v[2]
    )
}

/// Runs tests/lammps/warnings.in with `scene`; its output and its WARNING
/// lines.
fn run_scene(host: Host, scene: &str, tag: &str) -> (String, Vec<String>) {
    let dir = scratch(&format!("warn-{tag}"));
    let file = dir.join("scene.in");
    std::fs::write(&file, scene).unwrap();
    let out = run_deck(host, &dir, "warnings.in", &[("scene", file.display().to_string())]);
    let t = text(&dir, &out);
    assert!(
        out.status.success() && !t.contains("ERROR"),
        "{tag} failed:\n{scene}\n{t}"
    );
    let _ = std::fs::remove_dir_all(&dir);
    // stdout and the log repeat rank 0's warnings: one of each
    let mut w: Vec<String> = Vec::new();
    for l in t.lines().filter(|l| l.contains("WARNING")) {
        let l = l.trim().to_string();
        if !w.contains(&l) {
            w.push(l);
        }
    }
    (t, w)
}

/// The warnings of `text` that contain `what`.
fn with<'a>(w: &'a [String], what: &str) -> Vec<&'a String> {
    w.iter().filter(|l| l.contains(what)).collect()
}

/// Two spheres with centres 0.7 m apart: overlap 0.3 m, R* = r/2 = 0.25 m,
/// overlap/R* = 1.2 at the start; the repulsion (about 6 kN on 524 kg)
/// parts them by about 1 mm in 10 steps, so the overlap stays above R* for
/// every force call of both runs: the setup call and one per step, 11 and
/// 6. Each run warns once with its own count; the run is not refused. With
/// the spheres on two MPI ranks (x = -0.35 and 0.35, the box split at 0)
/// the pair is computed on both, and counted once. The same spheres 0.8 m
/// apart (overlap/R* = 0.8) give no warning.
#[test]
fn deep_pair_overlaps_are_counted_and_warned_once_per_run() {
    let scene = |gap: f64| {
        format!(
            "{}{}{}run 10\nrun 5\n",
            pair_style(),
            sphere([-gap / 2.0, 0.0, 0.0], [0.0; 3]),
            sphere([gap / 2.0, 0.0, 0.0], [0.0; 3])
        )
    };
    for host in [Host::Launcher, Host::MpiLauncher] {
        let (t, w) = run_scene(host, &scene(0.7), &format!("deep-pair-{host:?}"));
        let deep = with(&w, "overlap of at least the effective radius");
        assert_eq!(deep.len(), 2, "{host:?}: one warning per run:\n{t}");
        for (l, n) in deep.iter().zip([11, 6]) {
            assert!(
                l.contains("pair_style demcontact: ") && l.contains(&format!(": {n} contact steps had")),
                "{host:?}: {n} contact steps expected: {l}"
            );
        }
        assert!(deep[0].contains("largest overlap/R* = 1.2)"), "{}", deep[0]);
        let (_, w) = run_scene(host, &scene(0.8), &format!("shallow-pair-{host:?}"));
        assert!(
            with(&w, "demcontact").is_empty(),
            "{host:?}: overlap/R* = 0.8 warned: {w:?}"
        );
    }
}

/// A wall acts on the side of its centre only, so a wall's overlap r - gap
/// is at most r = R* of a plane (inside the zcylinder R* = rR/(R - r) > r
/// is never reached): a sphere with its centre on the plane z = 0 (gap 0,
/// overlap/R* = 1) reaches it at the setup call; the push moves it off at
/// once, so the run of 3 steps counts 1. With the centre 0.01 m above the
/// plane (overlap/R* = 0.98) there is no warning.
#[test]
fn a_wall_contact_at_r_star_is_counted_and_warned_at_the_end_of_the_run() {
    for (z, expect) in [(0.0, Some(1)), (0.01, None)] {
        let scene = format!(
            "{}{}run 3\n",
            wall_fix("zplane 0.0 NULL"),
            sphere([0.0, 0.0, z], [0.0; 3])
        );
        let (t, w) = run_scene(Host::Launcher, &scene, &format!("deep-wall-{z}"));
        let deep = with(&w, "overlap of at least the effective radius");
        match expect {
            Some(n) => {
                assert_eq!(deep.len(), 1, "{t}");
                assert!(
                    deep[0].contains(&format!("fix wall/gran/demcontact wall: {n} contact step had"))
                        && deep[0].contains("largest overlap/R* = 1)"),
                    "{}",
                    deep[0]
                );
            }
            None => assert!(with(&w, "demcontact").is_empty(), "z = {z}: {w:?}"),
        }
    }
}

/// Two pairs of spheres meeting head on at a relative speed of 12 m/s,
/// above the default max_impact_speed of 10 m/s: one warning, naming the
/// speed (exactly 12: no force acts before the contact), the first pair and
/// the step (1: the gap of 1 cm closes by 1.2 cm a step). At 8 m/s there is
/// none.
#[test]
fn a_pair_impact_above_max_impact_speed_is_warned_once() {
    for (v, warned) in [(6.0, true), (4.0, false)] {
        let mut scene = pair_style();
        for y in [0.0, 3.0] {
            scene += &sphere([-0.505, y, 0.0], [v, 0.0, 0.0]);
            scene += &sphere([0.505, y, 0.0], [-v, 0.0, 0.0]);
        }
        scene += "run 20\n";
        let (t, w) = run_scene(Host::Launcher, &scene, &format!("impact-pair-{v}"));
        let impact = with(&w, "exceeds max_impact_speed");
        if warned {
            assert_eq!(impact.len(), 1, "warned once:\n{t}");
            assert!(
                impact[0].contains("pair_style demcontact: an impact at 12 m/s (atoms 1 and 2 at step 1)")
                    && impact[0].contains("max_impact_speed = 10 m/s"),
                "{}",
                impact[0]
            );
        } else {
            assert!(impact.is_empty(), "{v} m/s: {impact:?}");
        }
    }
}

/// A sphere hitting the plane z = 0 at 12 m/s (above max_impact_speed =
/// 10 m/s) at step 1, then another at 12 m/s at step 2: one warning, with
/// the speed, the atom and the step. With max_impact_speed 15 on the wall
/// fix, none.
#[test]
fn a_wall_impact_above_max_impact_speed_is_warned_once() {
    for (limit, warned) in [("", true), (" max_impact_speed 15", false)] {
        let scene = format!(
            "fix wall all wall/gran/demcontact {LAW}{limit} {MATERIAL} zplane 0.0 NULL\n{}{}run 20\n",
            sphere([0.0, 0.0, 0.51], [0.0, 0.0, -12.0]),
            sphere([3.0, 0.0, 0.52], [0.0, 0.0, -12.0])
        );
        let (t, w) = run_scene(Host::Launcher, &scene, &format!("impact-wall-{warned}"));
        let impact = with(&w, "exceeds max_impact_speed");
        if warned {
            assert_eq!(impact.len(), 1, "warned once:\n{t}");
            assert!(
                impact[0].contains("fix wall/gran/demcontact: an impact at 12 m/s (atom 1 with wall 0 at step 1)"),
                "{}",
                impact[0]
            );
        } else {
            assert!(impact.is_empty(), "{impact:?}");
        }
    }
}

/// `pair_style demcontact` beside LAMMPS's own `fix wall/gran` or `fix
/// wall/gran/region` warns once at init (two runs), naming the fix; the
/// wall fix beside `pair_style gran/hooke/history` warns once, naming the
/// pair style. The pair style with the wall fix warns of nothing.
#[test]
fn a_deck_with_two_contact_laws_is_warned_once_at_init() {
    let hooke = "hooke/history 2000 NULL 50 NULL 0.5 0";
    let spheres = sphere([0.0, 0.0, 1.0], [0.0; 3]) + &sphere([0.0, 0.0, 2.5], [0.0; 3]);
    let cases: Vec<(&str, String, Option<&str>)> = vec![
        (
            "wall/gran",
            format!("{}fix lmpwall all wall/gran {hooke} zplane 0.0 NULL\n", pair_style()),
            Some("fix lmpwall (wall/gran) computes its wall contacts with LAMMPS's own granular model"),
        ),
        (
            "wall/gran/region",
            format!(
                "{}region inner block -4 4 -4 4 -4 4 units box\nfix lmpregion all wall/gran/region {hooke} region inner\n",
                pair_style()
            ),
            Some("fix lmpregion (wall/gran/region) computes its wall contacts"),
        ),
        (
            "gran/hooke/history",
            format!("pair_style gran/{hooke}\npair_coeff * *\n{}", wall_fix("zplane 0.0 NULL")),
            Some("fix wall/gran/demcontact wall: pair_style gran/hooke/history computes the contacts between the particles with its own law"),
        ),
        ("one-law", format!("{}{}", pair_style(), wall_fix("zplane 0.0 NULL")), None),
    ];
    for (tag, deck, expect) in cases {
        let scene = format!("{deck}{spheres}run 5\nrun 5\n");
        let (t, w) = run_scene(Host::Launcher, &scene, &tag.replace('/', "-"));
        let two = with(&w, "the deck runs two contact laws");
        match expect {
            Some(what) => {
                assert_eq!(two.len(), 1, "{tag}: warned once:\n{t}");
                assert!(two[0].contains(what), "{tag}: {}", two[0]);
            }
            None => assert!(with(&w, "demcontact").is_empty(), "{tag}: {w:?}"),
        }
    }
}
