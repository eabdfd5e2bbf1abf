//! `fix wall/gran model demcontact` on LIGGGHTS's primitive walls (zplane,
//! xplane, zcylinder) and on a mesh wall (fix mesh/surface), with
//! LIGGGHTS's own `model hertz` as the control:
//!
//! - LIGGGHTS's walls act on both sides (the distance to a plane, a
//!   cylinder's surface or a triangle is unsigned): a sphere beyond the wall
//!   is in contact when it overlaps the wall from that side, and pushed
//!   away from it. Nothing pulls it in: at rest out of contact it stays at
//!   rest, bit for bit; touching from beyond it is pushed out the far side
//!   (`separation overlap`: the same trajectory as `hertz`, the same model;
//!   `separation force`: never a force towards the wall); an impact from
//!   beyond bounces with the restitution of the same impact from the near
//!   side.
//! - The one warning for an impact faster than `max_impact_speed`, from a
//!   wall as from the pair style.
//! - Contacts whose overlap reached R* (cpp/demcontact_validity.hpp) are
//!   counted, over all ranks and once per pair under `mpirun`, and warned
//!   once at the end of each run with the count and the largest overlap/R*.
//! - A steel deck (E = 2e11 Pa) needs LIGGGHTS's `hard_particles yes`; the
//!   shim's message names it.
//! - Hostile wall decks in every wall kind: an omitted keyword of the wall's
//!   law is named as missing, a friction with the wall's `tangential off`
//!   names `tangential history`; and two spheres at rest out of contact
//!   (the pair's far side) feel no force.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{deck, root, run, run_ok, scratch, table, text, vars, Host};
use std::collections::HashMap;
use std::path::Path;

/// Sphere radius [m], density 2500 kg/m^3, E = 5 MPa, nu = 0.45, e = 0.5
/// (tests/liggghts/far_side.in).
const R: f64 = 0.002;
/// Gap between the sphere and the wall at the start [m] (inside the
/// neighbour skin of 2 mm, so the wall sees the sphere).
const GAP: f64 = 0.0005;
/// The gap of the 1 m/s impacts: GAP and 0.37 of a step, so that the touch
/// falls inside a step (a touch on a step's boundary would start the
/// contact a step early or late with the positions' rounding, which differs
/// between the two sides of the cylinder: e within 2e-6, not 1e-12).
const IMPACT_GAP: f64 = GAP + 0.37 * DT;
/// About t_c/1170 for the 1 m/s impact (t_c = 5.9e-4 s, the Hertz contact
/// time 2.87 (m^2/(R E*^2 v))^(1/5) of this sphere on a wall of the same
/// material, E* = E/(2(1 - nu^2))).
const DT: f64 = 5e-7;
/// 1.5 ms: the approach (0.5 ms) and the contact, with room.
const STEPS: u64 = 3000;
/// Radius of the cylinder wall [m].
const CYLINDER: f64 = 0.01;
/// Centre of the floor mesh tests/liggghts/floor.stl in x and y [m].
const MESH_MID: f64 = 0.0123;

#[derive(Clone, Copy, Debug)]
enum Wall {
    ZPlane,
    XPlane,
    ZCylinder,
    Mesh,
}

const WALLS: [Wall; 4] = [Wall::ZPlane, Wall::XPlane, Wall::ZCylinder, Wall::Mesh];

#[derive(Clone, Copy, Debug, PartialEq)]
enum Side {
    Near,
    /// Below a plane or the mesh, outside the cylinder.
    Far,
}

impl Wall {
    fn definition(self) -> &'static str {
        match self {
            Wall::ZPlane => "primitive type 1 zplane 0.0",
            Wall::XPlane => "primitive type 1 xplane 0.0",
            Wall::ZCylinder => "primitive type 1 zcylinder 0.01 0.0 0.0",
            Wall::Mesh => "mesh n_meshes 1 meshes floor",
        }
    }
    /// The axis along which the sphere moves (and which is printed).
    fn axis(self) -> &'static str {
        match self {
            Wall::XPlane | Wall::ZCylinder => "x",
            Wall::ZPlane | Wall::Mesh => "z",
        }
    }
    /// Unit direction pointing away from the wall on `side`, along the axis.
    fn away(self, side: Side) -> f64 {
        match (self, side) {
            (Wall::ZCylinder, Side::Far) | (Wall::ZPlane | Wall::XPlane | Wall::Mesh, Side::Near) => 1.0,
            _ => -1.0,
        }
    }
    /// The wall's coordinate along the axis, where the sphere meets it.
    fn surface(self) -> f64 {
        match self {
            Wall::ZCylinder => CYLINDER,
            _ => 0.0,
        }
    }
    /// Distance of the sphere's centre from the wall along its normal, the
    /// sphere at `p` on the axis.
    fn distance(self, side: Side, p: f64) -> f64 {
        self.away(side) * (p - self.surface())
    }
}

/// Runs tests/liggghts/far_side.in; `clearance` is the distance of the
/// sphere's surface from the wall (negative: overlap), `speed` the speed
/// towards the wall. Returns the RESULT values and the rows of steps
/// 1..STEPS (position, velocity, force along the axis).
fn far_side(
    wall: Wall,
    side: Side,
    model: &str,
    wall_options: &str,
    clearance: f64,
    speed: f64,
    tag: &str,
) -> (HashMap<String, f64>, Vec<Vec<f64>>, String) {
    let dir = scratch(tag);
    let s = wall.away(side);
    let p = wall.surface() + s * (R + clearance);
    let u = -s * speed;
    let (mut x, y, mut z) = match wall {
        Wall::Mesh => (MESH_MID, MESH_MID, 0.0),
        _ => (0.0, 0.0, 0.0),
    };
    let (mut vx, mut vz) = (0.0, 0.0);
    match wall.axis() {
        "x" => {
            x = p;
            vx = u;
        }
        _ => {
            z = p;
            vz = u;
        }
    }
    let mut v = vars(&[
        ("mesh", if matches!(wall, Wall::Mesh) { 1.0 } else { 0.0 }),
        ("young", 5e6),
        ("r", R),
        ("x", x),
        ("y", y),
        ("z", z),
        ("vx", vx),
        ("vy", 0.0),
        ("vz", vz),
        ("dt", DT),
        ("steps", STEPS as f64),
    ]);
    v.push(("prelude", String::new()));
    v.push(("model", model.to_string()));
    v.push(("wall", format!("{} {}", wall.definition(), wall_options)));
    v.push(("axis", wall.axis().to_string()));
    v.push(("floor", root().join("tests/liggghts/floor.stl").display().to_string()));
    v.push(("out", dir.join("run").display().to_string()));
    let (r, t) = run_ok(Host::Launcher, &dir, &deck("far_side.in"), &v);
    let rows = steps(&dir.join("run.forces"));
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(rows.len() as u64, STEPS, "{tag}: one row per step");
    (r, rows, t)
}

/// The rows of a `fix print` file whose first column is the step, for
/// steps 1.. (without the step column).
fn steps(path: &Path) -> Vec<Vec<f64>> {
    table(path)
        .into_iter()
        .filter(|r| r[0] >= 1.0)
        .map(|r| r[1..].to_vec())
        .collect()
}

const HERTZ: &str = "hertz tangential history";
const DEMCONTACT: &str = "demcontact tangential history";

/// The models compared: LIGGGHTS's hertz, demcontact's default (Tsuji,
/// force separation), and demcontact's Tsuji law with the overlap criterion
/// (LIGGGHTS's hertz model, docs/liggghts.md).
const MODELS: [(&str, &str); 3] = [
    (HERTZ, ""),
    (DEMCONTACT, ""),
    (DEMCONTACT, "law tsuji separation overlap"),
];

/// A sphere at rest beyond the wall, out of contact but inside the
/// neighbour skin (the wall checks it every step): no force, and position
/// and velocity exactly as they were after 3000 steps, for each wall and
/// model. A wall that pulled spheres in from its far side would move it.
#[test]
fn a_sphere_at_rest_beyond_a_wall_stays_at_rest() {
    for wall in WALLS {
        for (model, opts) in MODELS {
            let tag = format!("rest-{wall:?}-{}{}", &model[..5], opts.len());
            let (r, rows, t) = far_side(wall, Side::Far, model, opts, GAP, 0.0, &tag);
            let s = Wall::away(wall, Side::Far);
            let p0 = wall.surface() + s * (R + GAP);
            for row in &rows {
                assert_eq!(row[2], 0.0, "{tag}: force on a sphere out of contact: {row:?}");
                assert_eq!(row[1], 0.0, "{tag}: the sphere moved: {row:?}");
                assert_eq!(row[0], p0, "{tag}: the sphere moved: {row:?}");
            }
            for k in ["vx", "vy", "vz"] {
                assert_eq!(r[k], 0.0, "{tag}: {k}\n{t}");
            }
        }
    }
}

/// A sphere at rest that overlaps the wall from beyond (by 2 % of its
/// radius) is pushed out on its own side, away from the wall, for every
/// model: hertz (the control) and demcontact with either criterion; it ends
/// out of contact, moving away. demcontact's Tsuji law with the overlap
/// criterion is LIGGGHTS's hertz model: every step's force equals hertz's
/// to 1e-9 of the largest (both evaluate the same formula on the same
/// state; observed: rounding). With the force criterion the force never
/// points towards the wall.
#[test]
fn a_sphere_touching_a_wall_from_beyond_is_pushed_away_as_by_hertz() {
    for wall in WALLS {
        let s = wall.away(Side::Far);
        let mut runs = Vec::new();
        for (model, opts) in MODELS {
            let tag = format!("touch-{wall:?}-{}{}", &model[..5], opts.len());
            let (r, rows, t) = far_side(wall, Side::Far, model, opts, -0.02 * R, 0.0, &tag);
            let last = rows.last().unwrap();
            assert!(
                wall.distance(Side::Far, last[0]) > R && s * last[1] > 0.0,
                "{tag}: the sphere must leave the wall on its own side, moving away: {last:?}\n{t}"
            );
            assert!(
                s * rows[0][2] > 0.0,
                "{tag}: the first force must push away: {:?}",
                rows[0]
            );
            let _ = r;
            runs.push(rows);
        }
        let (hertz, force, overlap) = (&runs[0], &runs[1], &runs[2]);
        for (k, row) in force.iter().enumerate() {
            assert!(
                s * row[2] >= 0.0,
                "{wall:?}: demcontact separation force pulls towards the wall at step {k}: {row:?}"
            );
        }
        let peak = hertz.iter().map(|r| r[2].abs()).fold(0.0, f64::max);
        for (k, (h, o)) in hertz.iter().zip(overlap).enumerate() {
            assert!(
                (h[2] - o[2]).abs() <= 1e-9 * peak,
                "{wall:?}: step {k}: demcontact separation overlap {o:?} against hertz {h:?}"
            );
        }
        let (uh, uo) = (hertz.last().unwrap()[1], overlap.last().unwrap()[1]);
        assert!(
            (uh - uo).abs() <= 1e-9 * uh.abs(),
            "{wall:?}: final speed {uo} against hertz's {uh}"
        );
    }
}

/// An impact at 1 m/s from beyond the wall bounces back on that side with
/// the restitution of the same impact from the near side (mirror images:
/// the same overlap and rate at every step; observed equal to the printed
/// digits, asserted to 1e-12), for demcontact and for hertz; demcontact's
/// (force criterion) is the requested 0.5 within the leapfrog's error at
/// t_c/1170 (below 2e-3: docs/liggghts.md, tests at t_c/400) and its force
/// never points towards the wall.
#[test]
fn an_impact_from_beyond_a_wall_bounces_as_from_the_near_side() {
    for wall in WALLS {
        for model in [HERTZ, DEMCONTACT] {
            let mut e = [0.0; 2];
            for (k, side) in [Side::Near, Side::Far].into_iter().enumerate() {
                let tag = format!("impact-{wall:?}-{side:?}-{}", &model[..5]);
                let (_, rows, t) = far_side(wall, side, model, "", IMPACT_GAP, 1.0, &tag);
                let s = wall.away(side);
                let last = rows.last().unwrap();
                assert!(
                    wall.distance(side, last[0]) > R && s * last[1] > 0.0,
                    "{tag}: the sphere must bounce back on its own side: {last:?}\n{t}"
                );
                if model == DEMCONTACT {
                    for row in &rows {
                        assert!(s * row[2] >= 0.0, "{tag}: force towards the wall: {row:?}");
                    }
                }
                e[k] = s * last[1];
            }
            println!("{wall:?} {model}: e near {:.15} far {:.15}", e[0], e[1]);
            assert!(
                (e[0] - e[1]).abs() <= 1e-12 * e[0],
                "{wall:?} {model}: e near {} against e far {}",
                e[0],
                e[1]
            );
            if model == DEMCONTACT {
                assert!((e[1] - 0.5).abs() < 2e-3, "{wall:?}: e = {}", e[1]);
            }
        }
    }
}

/// Runs a deck without a RESULT line that must succeed; returns its output.
fn run_clean(host: Host, dir: &Path, deck: &Path, vars: &[(&str, String)]) -> String {
    let out = run(host, dir, deck, vars);
    let t = text(&out);
    assert!(
        out.status.success() && !t.contains("ERROR"),
        "{host:?} failed ({:?}):\n{t}",
        out.status
    );
    t
}

/// Warnings of a run's output that contain `what`.
fn warnings<'a>(t: &'a str, what: &str) -> Vec<&'a str> {
    t.lines()
        .filter(|l| l.starts_with("WARNING") && l.contains(what))
        .collect()
}

/// Two spheres hitting a wall one after the other, both faster than the
/// wall's max_impact_speed = 0.5 m/s (2 and 1.5 m/s): one WARNING, naming
/// the wall, the speed of the first impact and the limit; a pair style's
/// warning is tested in tests/liggghts_errors.rs. Below the limit (the
/// default 10 m/s): none.
#[test]
fn a_wall_impact_beyond_max_impact_speed_warns_once() {
    for wall in [Wall::ZPlane, Wall::Mesh] {
        for (limit, expected) in [("max_impact_speed 0.5", 1), ("", 0)] {
            let dir = scratch(&format!("wall-impact-{wall:?}-{expected}"));
            let deck_text = format!(
                "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.03 0.03 -0.03 0.03 -0.03 0.03 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model {DEMCONTACT}
pair_coeff * *
timestep 2e-7
fix floor all mesh/surface file {floor} type 1
fix wall all wall/gran model {DEMCONTACT} {def} {limit}
create_atoms 1 single 0.006 0.006 0.0025 units box
create_atoms 1 single 0.018 0.018 0.0035 units box
set group all diameter 0.004 density 2500
set atom 1 vz -2.0
set atom 2 vz -1.5
fix integr all nve/sphere
run 8000
",
                floor = root().join("tests/liggghts/floor.stl").display(),
                def = wall.definition(),
            );
            let path = dir.join("deck.in");
            std::fs::write(&path, deck_text).unwrap();
            let t = run_clean(Host::Launcher, &dir, &path, &[]);
            let _ = std::fs::remove_dir_all(&dir);
            let w = warnings(&t, "exceeds max_impact_speed");
            assert_eq!(w.len(), expected, "{wall:?} {limit}:\n{t}");
            if expected == 1 {
                println!("{wall:?}: {}", w[0]);
                assert!(
                    w[0].contains("fix wall/gran model demcontact")
                        && w[0].contains("impact at 2 m/s")
                        && w[0].contains("wall type 1")
                        && w[0].contains("= 0.5 m/s"),
                    "{}",
                    w[0]
                );
            }
        }
    }
}

/// Two spheres created overlapping by 6 mm (R = 5 mm, R* = 2.5 mm:
/// overlap/R* = 2.4) fly apart. Steps 1..N whose overlap (from the printed
/// positions, those the force of the step is computed at) reached R* are
/// the count of the one WARNING at the end of the first run, with the
/// largest overlap/R* to its 4 printed digits; the second run has no such
/// contact and no warning. On two ranks, the spheres on different ranks
/// (the pair is evaluated on both): the same count, not twice it.
/// LIGGGHTS's hertz says nothing (the control: the warning is the
/// shim's).
#[test]
fn contacts_beyond_r_star_are_counted_and_warned_once_per_run() {
    let deck_text = |model: &str| {
        format!(
            "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
processors ${{px}} 1 1
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model {model}
pair_coeff * *
timestep 1e-6
create_atoms 1 single -0.002 0 0 units box
create_atoms 1 single 0.002 0 0 units box
set group all diameter 0.01 density 2500
fix integr all nve/sphere
variable n equal step
variable d equal x[2]-x[1]
fix sep all print 1 \"${{n}} ${{d}}\" file sep.txt screen no title none
run 300
unfix sep
run 300
"
        )
    };
    let r_star = 0.0025;
    let mut counts = Vec::new();
    for (host, px) in [(Host::Launcher, 1.0), (Host::MpiLauncher(2), 2.0)] {
        let dir = scratch(&format!("deep-{px}"));
        let path = dir.join("deck.in");
        std::fs::write(&path, deck_text(DEMCONTACT)).unwrap();
        let t = run_clean(host, &dir, &path, &vars(&[("px", px)]));
        let sep = steps(&dir.join("sep.txt"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(sep.len(), 300);
        let deep: Vec<f64> = sep
            .iter()
            .map(|r| (2.0 * 0.005 - r[0]) / r_star)
            .filter(|&ratio| ratio >= 1.0)
            .collect();
        assert!(deep.len() > 1, "the spheres start 2.4 R* deep: {deep:?}");
        let worst = deep.iter().cloned().fold(0.0, f64::max);
        let w = warnings(&t, "effective radius R*");
        assert_eq!(w.len(), 1, "{host:?}: one warning (first run only):\n{t}");
        assert!(
            w[0].contains("pair_style gran model demcontact")
                && w[0].contains(&format!("{} contact steps", deep.len())),
            "{host:?}: expected {} contact steps: {}",
            deep.len(),
            w[0]
        );
        let printed: f64 = w[0]
            .split("overlap/R* = ")
            .nth(1)
            .and_then(|s| s.split(')').next())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("no ratio in {}", w[0]));
        assert!(
            (printed - worst).abs() <= 5e-4 * worst,
            "{host:?}: {printed} against {worst}"
        );
        // at the end of the first run (before its timing summary)
        let first_loop = t.find("Loop time").unwrap();
        let at = t.find(w[0]).unwrap();
        assert!(at < first_loop, "{host:?}: warned at the wrong time:\n{t}");
        println!(
            "{host:?}: {} contact steps at overlap >= R*, largest overlap/R* {worst:.6}: {}",
            deep.len(),
            w[0]
        );
        counts.push(deep.len());
    }
    assert_eq!(counts[0], counts[1]);
    let dir = scratch("deep-hertz");
    let path = dir.join("deck.in");
    std::fs::write(&path, deck_text(HERTZ)).unwrap();
    let t = run_clean(Host::Launcher, &dir, &path, &vars(&[("px", 1.0)]));
    let _ = std::fs::remove_dir_all(&dir);
    assert!(warnings(&t, "effective radius R*").is_empty(), "{t}");
}

/// A steel deck (E = 2e11 Pa, above LIGGGHTS's 1e9 Pa for SI units):
/// without `hard_particles yes` it stops with the shim's message naming the
/// type, the value and the keyword (before LIGGGHTS's own, which names
/// neither type nor value); with it, a steel sphere bounces off a steel
/// wall with the requested e = 0.5 within the leapfrog's error.
#[test]
fn a_steel_deck_needs_hard_particles_and_the_message_says_so() {
    // steel's modulus (R = 2 mm, 2500 kg/m^3 kept): the Hertz contact time
    // at 1 m/s is about 8.5e-6 s, so dt = 2e-8 s is t_c/425
    let dir = scratch("steel");
    let base = |prelude: &str| {
        let mut v = vars(&[
            ("mesh", 0.0),
            ("young", 2e11),
            ("r", R),
            ("x", 0.0),
            ("y", 0.0),
            ("z", R + 2e-5),
            ("vx", 0.0),
            ("vy", 0.0),
            ("vz", -1.0),
            ("dt", 2e-8),
            ("steps", 3000.0),
        ]);
        v.push(("prelude", prelude.to_string()));
        v.push(("model", DEMCONTACT.to_string()));
        v.push(("wall", Wall::ZPlane.definition().to_string()));
        v.push(("axis", "z".to_string()));
        v.push(("floor", String::from("none")));
        v.push(("out", dir.join("run").display().to_string()));
        v
    };
    let out = run(Host::Launcher, &dir, &deck("far_side.in"), &base(""));
    let t = text(&out);
    assert_eq!(out.status.code(), Some(1), "{t}");
    let line = t
        .lines()
        .find(|l| l.starts_with("ERROR"))
        .unwrap_or_else(|| panic!("{t}"));
    for w in [
        "pair_style gran model demcontact",
        "youngsModulus of atom type 1 = 2e+11",
        "hard_particles yes",
    ] {
        assert!(line.contains(w), "'{w}' missing in: {line}");
    }
    let (r, t) = run_ok(Host::Launcher, &dir, &deck("far_side.in"), &base("hard_particles yes"));
    let rows = steps(&dir.join("run.forces"));
    let _ = std::fs::remove_dir_all(&dir);
    let last = rows.last().unwrap();
    assert!(last[0] > R, "the sphere must have left the wall: {last:?}\n{t}");
    println!("steel on steel, hard_particles yes: e = {}; without: {line}", r["vz"]);
    assert!((r["vz"] - 0.5).abs() < 2e-3, "steel on steel: e = {}", r["vz"]);
    assert!(!Path::new(&dir).exists());
}

/// LIGGGHTS's wall distance is unsigned, so a wall contact's overlap is at
/// most the sphere's radius R = R* and reaches it only with the centre on
/// the wall's surface, where LIGGGHTS's contact normal is the zero distance
/// vector over its length, 0/0. There hertz (the control) turns the sphere's
/// position into NaN without a word on a primitive wall; demcontact stops
/// with a message naming the atom, the wall and the cause (error->one: the
/// text is read unbuffered, as MPI_Abort drops buffered output). On a mesh
/// hertz stops with LIGGGHTS's "Internal error" (tri_mesh_I.h), demcontact
/// with its message.
#[test]
fn a_centre_on_the_wall_surface_is_named_not_turned_into_nan() {
    for wall in WALLS {
        for model in [HERTZ, DEMCONTACT] {
            let dir = scratch(&format!("centre-{wall:?}-{}", &model[..5]));
            let on = wall.surface();
            let (x, y, z) = match wall {
                Wall::Mesh => (MESH_MID, MESH_MID, 0.0),
                Wall::XPlane | Wall::ZCylinder => (on, 0.0, 0.0),
                Wall::ZPlane => (0.0, 0.0, 0.0),
            };
            let mut v = vars(&[
                ("mesh", if matches!(wall, Wall::Mesh) { 1.0 } else { 0.0 }),
                ("young", 5e6),
                ("r", R),
                ("x", x),
                ("y", y),
                ("z", z),
                ("vx", 0.0),
                ("vy", 0.0),
                ("vz", 0.0),
                ("dt", DT),
                ("steps", 10.0),
            ]);
            v.push(("prelude", String::new()));
            v.push(("model", model.to_string()));
            v.push(("wall", wall.definition().to_string()));
            v.push(("axis", wall.axis().to_string()));
            v.push(("floor", root().join("tests/liggghts/floor.stl").display().to_string()));
            v.push(("out", dir.join("run").display().to_string()));
            let mut cmd = std::process::Command::new("stdbuf");
            cmd.current_dir(&dir)
                .args(["-o0", "-e0"])
                .arg(harness::launcher())
                .arg("-in")
                .arg(deck("far_side.in"))
                .args(["-echo", "none", "-log", "none"]);
            for (k, val) in &v {
                cmd.arg("-var").arg(k).arg(val);
            }
            let out = cmd.output().unwrap();
            let t = text(&out);
            let _ = std::fs::remove_dir_all(&dir);
            if matches!(wall, Wall::Mesh) && model == HERTZ {
                assert!(
                    !out.status.success() && t.contains("ERROR on proc 0: Internal error"),
                    "{t}"
                );
            } else if model == HERTZ {
                assert!(out.status.success(), "{wall:?} hertz:\n{t}");
                let r = harness::result(&t);
                let p = if wall.axis() == "x" { r["x"] } else { r["z"] };
                assert!(p.is_nan(), "{wall:?}: LIGGGHTS's hertz gave {p}");
            } else {
                assert!(!out.status.success(), "{wall:?}: {t}");
                let line = t
                    .lines()
                    .find(|l| l.starts_with("ERROR"))
                    .unwrap_or_else(|| panic!("{t}"));
                for w in [
                    "fix wall/gran model demcontact",
                    "atom 1",
                    "centre on the surface of wall type 1",
                ] {
                    assert!(line.contains(w), "'{w}' missing in: {line}");
                }
                assert!(!line.contains("NaN"), "{line}");
            }
        }
    }
}

/// tests/liggghts/far_side.in with the wall's model `wall_model` (the pair
/// style keeps `pair_model`), a sphere at rest out of contact; returns
/// (exit code, first ERROR line, output).
fn wall_deck(
    wall: Wall,
    pair_model: &str,
    wall_model: &str,
    wall_options: &str,
    tag: &str,
) -> (Option<i32>, String, String) {
    let dir = scratch(tag);
    let text_of_deck = std::fs::read_to_string(deck("far_side.in")).unwrap().replace(
        "fix wall all wall/gran model ${model} ${wall}",
        "fix wall all wall/gran model ${wallmodel} ${wall}",
    );
    let path = dir.join("deck.in");
    std::fs::write(&path, text_of_deck).unwrap();
    let s = wall.away(Side::Near);
    let p = wall.surface() + s * (R + GAP);
    let (mut x, y, mut z) = match wall {
        Wall::Mesh => (MESH_MID, MESH_MID, 0.0),
        _ => (0.0, 0.0, 0.0),
    };
    match wall.axis() {
        "x" => x = p,
        _ => z = p,
    }
    let mut v = vars(&[
        ("mesh", if matches!(wall, Wall::Mesh) { 1.0 } else { 0.0 }),
        ("young", 5e6),
        ("r", R),
        ("x", x),
        ("y", y),
        ("z", z),
        ("vx", 0.0),
        ("vy", 0.0),
        ("vz", 0.0),
        ("dt", DT),
        ("steps", 10.0),
    ]);
    v.push(("prelude", String::new()));
    v.push(("model", pair_model.to_string()));
    v.push(("wallmodel", wall_model.to_string()));
    v.push(("wall", format!("{} {}", wall.definition(), wall_options)));
    v.push(("axis", wall.axis().to_string()));
    v.push(("floor", root().join("tests/liggghts/floor.stl").display().to_string()));
    v.push(("out", dir.join("run").display().to_string()));
    let out = run(Host::Launcher, &dir, &path, &v);
    let _ = std::fs::remove_dir_all(&dir);
    let t = text(&out);
    let line = t.lines().find(|l| l.starts_with("ERROR")).unwrap_or("").to_string();
    (out.status.code(), line, t)
}

/// Hostile wall decks, in every wall kind (zplane, xplane, zcylinder, the
/// mesh), the pair style valid (LIGGGHTS's own hertz, or demcontact), so
/// that the refusal is the wall's: a wall law that reads a keyword the wall
/// line omits is refused naming it as missing, with where it is written;
/// a wall without `tangential history` beside a coefficientFriction > 0 is
/// refused naming the keyword that makes the friction act. The same wall
/// with the keyword given runs (the refusals are about the omission).
#[test]
fn hostile_wall_decks_are_refused_naming_the_parameter_in_every_wall_kind() {
    for wall in WALLS {
        for pair in [HERTZ, DEMCONTACT] {
            let tag = format!("omitted-{wall:?}-{}", &pair[..5]);
            let (code, line, t) = wall_deck(wall, pair, DEMCONTACT, "law linear", &tag);
            assert_eq!(code, Some(1), "{tag}:\n{t}");
            for w in [
                "fix wall/gran model demcontact",
                "law linear",
                "needs stiffness",
                "wall/gran model demcontact ... stiffness K",
            ] {
                assert!(line.contains(w), "{tag}: '{w}' missing in: {line}");
            }
            assert!(!line.contains("stiffness = 0"), "{tag}: {line}");
            let (code, _, t) = wall_deck(
                wall,
                pair,
                DEMCONTACT,
                "law linear stiffness 2e4",
                &format!("{tag}-given"),
            );
            assert_eq!(code, Some(0), "{tag}, stiffness given:\n{t}");

            let tag = format!("friction-off-{wall:?}-{}", &pair[..5]);
            let (code, line, t) = wall_deck(wall, pair, "demcontact", "", &tag);
            assert_eq!(code, Some(1), "{tag}:\n{t}");
            for w in [
                "fix wall/gran model demcontact",
                "coefficientFriction = 0.5",
                "tangential off makes the contacts frictionless",
                "tangential history",
            ] {
                assert!(line.contains(w), "{tag}: '{w}' missing in: {line}");
            }
        }
    }
}

/// Two spheres at rest 0.5 mm apart (inside the neighbour skin of 2 mm:
/// the pair style sees them every step) feel no force and stay exactly
/// where they were over 3000 steps, for hertz and demcontact with either
/// criterion: the pair's counterpart of a sphere beyond a wall.
#[test]
fn spheres_at_rest_out_of_contact_stay_at_rest() {
    const PAIR_DECK: &str = "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.03 0.03 -0.03 0.03 -0.03 0.03 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model ${model}
pair_coeff * *
timestep 5e-7
create_atoms 1 single -0.00225 0 0 units box
create_atoms 1 single 0.00225 0 0 units box
set group all diameter 0.004 density 2500
fix integr all nve/sphere
variable n equal step
variable x1 equal x[1]
variable x2 equal x[2]
variable f1 equal fx[1]
variable f2 equal fx[2]
fix forces all print 1 \"${n} ${x1} ${x2} ${f1} ${f2}\" file ${out}.forces screen no title none
thermo 100000
run 3000
";
    for (model, opts) in MODELS {
        let tag = format!("pair-rest-{}{}", &model[..5], opts.len());
        let dir = scratch(&tag);
        let path = dir.join("deck.in");
        std::fs::write(&path, PAIR_DECK).unwrap();
        let v = vec![
            ("model", format!("{model} {opts}")),
            ("out", dir.join("run").display().to_string()),
        ];
        run_clean(Host::Launcher, &dir, &path, &v);
        let rows = steps(&dir.join("run.forces"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(rows.len(), 3000, "{tag}");
        for row in &rows {
            assert_eq!(
                row[..],
                [-0.00225, 0.00225, 0.0, 0.0],
                "{tag}: a sphere moved or felt a force: {row:?}"
            );
        }
    }
}
