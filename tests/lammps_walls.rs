//! The side of a wall of `fix wall/gran/demcontact` that acts, against
//! LAMMPS's own `fix wall/gran` (Debian's 29 Sep 2021 build) as control.
//!
//! A wall acts on one side only: a plane on the side between lo and hi, the
//! zcylinder on its inside. A sphere whose centre is beyond a wall is not in
//! contact with it and keeps no contact state:
//! - at rest 3r beyond a wall it stays at rest bit for bit, as under LAMMPS's
//!   own wall, for every wall kind and motion of the fix, and its wall state
//!   is zero (without the rule, the fix took r + distance for the overlap
//!   and pulled such a sphere towards the wall: on this deck, zplane NULL 20
//!   and a sphere at z = 21 had vz = -1.76 m/s after 10 steps of 1 ms);
//! - with its centre within r beyond a wall it is not in contact either;
//!   there LAMMPS's own fix wall/gran, a sheet that pushes a sphere within r
//!   of it away on the side of its centre, pushes it outwards (measured here,
//!   the one place where the two differ, docs/lammps.md);
//! - a sphere in contact (a tangential spring in its state) moved beyond the
//!   wall has a zero wall state one step later.
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;

use harness::{result, run_deck, scratch, text, Host};
use std::collections::HashMap;

/// The sphere's radius in tests/lammps/wall_side.in.
const R: f64 = 0.5;

#[derive(Clone, Debug)]
struct Scene {
    wall: String,
    extra: String,
    x: [f64; 3],
    v: [f64; 3],
    w: [f64; 3],
    mu: f64,
    dt: f64,
    steps: u64,
    /// Wall state columns printed after the run (demcontact only).
    ncols: usize,
    /// Moved there after the run, for one more step.
    teleport: Option<[f64; 3]>,
}

impl Scene {
    fn at_rest(wall: &str, extra: &str, x: [f64; 3]) -> Scene {
        Scene {
            wall: wall.into(),
            extra: extra.into(),
            x,
            v: [0.0; 3],
            w: [0.0; 3],
            mu: 0.3,
            dt: 1e-3,
            steps: 50,
            ncols: 0,
            teleport: None,
        }
    }
}

struct Outcome {
    x: [f64; 3],
    v: [f64; 3],
    w: [f64; 3],
    state: Vec<f64>,
}

#[derive(Clone, Copy, PartialEq, Debug)]
enum Style {
    DemContact,
    Lammps,
}

fn run_scene(style: Style, s: &Scene, tag: &str) -> Outcome {
    let dir = scratch(tag);
    let n = |x: f64| format!("{x:e}");
    let mut lines = vec![
        format!("variable wall string \"{}\"", s.wall),
        format!("variable extra string \"{}\"", s.extra),
        format!("variable mu string {}", n(s.mu)),
        format!("variable dt string {}", n(s.dt)),
        format!("variable steps string {}", s.steps),
        format!(
            "variable ncols string {}",
            if style == Style::DemContact { s.ncols } else { 0 }
        ),
        format!("variable teleport string {}", s.teleport.is_some() as u8),
    ];
    for (names, vals) in [
        (["x", "y", "z"], s.x),
        (["vx", "vy", "vz"], s.v),
        (["wx", "wy", "wz"], s.w),
    ] {
        for (k, v) in names.iter().zip(vals) {
            lines.push(format!("variable {k} string {}", n(v)));
        }
    }
    let t = s.teleport.unwrap_or([0.0; 3]);
    for (k, v) in ["tx", "ty", "tz"].iter().zip(t) {
        lines.push(format!("variable {k} string {}", n(v)));
    }
    let scene = dir.join("scene.in");
    std::fs::write(&scene, lines.join("\n") + "\n").unwrap();
    let style_name = match style {
        Style::DemContact => "demcontact",
        Style::Lammps => "lammps",
    };
    let out = run_deck(
        Host::Launcher,
        &dir,
        "wall_side.in",
        &[("style", style_name.into()), ("scene", scene.display().to_string())],
    );
    let t = text(&dir, &out);
    assert!(
        out.status.success() && !t.contains("ERROR"),
        "{style:?} {s:?} failed:\n{t}"
    );
    let r: HashMap<String, f64> = result(&t);
    let state = t
        .lines()
        .filter(|l| l.starts_with("STATE "))
        .map(|l| l.split_whitespace().nth(2).unwrap().parse().unwrap())
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    let g = |k: [&str; 3]| [r[k[0]], r[k[1]], r[k[2]]];
    Outcome {
        x: g(["x", "y", "z"]),
        v: g(["vx", "vy", "vz"]),
        w: g(["wx", "wy", "wz"]),
        state,
    }
}

fn axis_name(a: usize) -> &'static str {
    ["x", "y", "z"][a]
}

/// Unit vector along axis `a` times `s`.
fn along(a: usize, s: f64) -> [f64; 3] {
    let mut v = [0.0; 3];
    v[a] = s;
    v
}

/// Every wall kind of the fix with a sphere beyond it (centre on the far
/// side, 3r from the wall), and every motion of that wall: (tag, wall,
/// motion, position).
fn beyond_cases() -> Vec<(String, String, String, [f64; 3])> {
    let mut out = Vec::new();
    for a in 0..3 {
        let name = axis_name(a);
        let tangential = axis_name((a + 1) % 3);
        // the normal wiggle moves the wall by up to 2 A = 0.4 m towards +a:
        // it never reaches a sphere 1.5 m beyond
        let motions = [
            String::new(),
            format!("wiggle {name} 0.2 0.05"),
            format!("wiggle {tangential} 0.2 0.05"),
            format!("shear {tangential} 1.0"),
        ];
        for (m, motion) in motions.iter().enumerate() {
            out.push((
                format!("{name}lo{m}"),
                format!("{name}plane 0.0 NULL"),
                motion.clone(),
                along(a, -3.0 * R),
            ));
            out.push((
                format!("{name}hi{m}"),
                format!("{name}plane NULL 0.0"),
                motion.clone(),
                along(a, 3.0 * R),
            ));
            out.push((
                format!("{name}lohi-lo{m}"),
                format!("{name}plane -2.0 2.0"),
                motion.clone(),
                along(a, -2.0 - 3.0 * R),
            ));
            out.push((
                format!("{name}lohi-hi{m}"),
                format!("{name}plane -2.0 2.0"),
                motion.clone(),
                along(a, 2.0 + 3.0 * R),
            ));
        }
    }
    for (m, motion) in ["", "wiggle z 0.2 0.05", "shear z 1.0"].iter().enumerate() {
        out.push((
            format!("cyl-x{m}"),
            "zcylinder 3.0".into(),
            motion.to_string(),
            [3.0 + 3.0 * R, 0.0, 0.0],
        ));
        let d = (3.0 + 3.0 * R) / 2f64.sqrt();
        out.push((
            format!("cyl-xy{m}"),
            "zcylinder 3.0".into(),
            motion.to_string(),
            [-d, d, 1.0],
        ));
    }
    out
}

/// A sphere at rest beyond a wall is not in contact: after 50 steps its
/// position, velocity and spin are those it started with, bit for bit, as
/// under LAMMPS's own `fix wall/gran` on the same deck, and the fix holds no
/// contact state for it.
#[test]
fn a_sphere_beyond_any_wall_stays_at_rest_bit_for_bit() {
    let mut failures = Vec::new();
    let cases = beyond_cases();
    for (tag, wall, motion, x) in &cases {
        let mut s = Scene::at_rest(wall, motion, *x);
        s.ncols = if wall.contains("-2.0 2.0") { 12 } else { 6 };
        let ours = run_scene(Style::DemContact, &s, &format!("beyond-{tag}"));
        let theirs = run_scene(Style::Lammps, &s, &format!("beyond-lmp-{tag}"));
        let start = (s.x, [0.0; 3], [0.0; 3]);
        if (theirs.x, theirs.v, theirs.w) != start {
            failures.push(format!(
                "{tag}: LAMMPS's own wall moved the sphere: {:?} {:?}",
                theirs.x, theirs.v
            ));
        }
        if (ours.x, ours.v, ours.w) != (theirs.x, theirs.v, theirs.w) {
            failures.push(format!(
                "{wall} {motion}: sphere at {x:?} beyond the wall: x {:?} v {:?} w {:?} (LAMMPS's own wall: x {:?} v {:?})",
                ours.x, ours.v, ours.w, theirs.x, theirs.v
            ));
        }
        if ours.state.len() != s.ncols || ours.state.iter().any(|&c| c != 0.0) {
            failures.push(format!(
                "{wall} {motion}: wall state of a sphere beyond it {:?}",
                ours.state
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// The case as it was reported: `zplane NULL 20.0` and a sphere of r = 0.5
/// at rest at z = 21. After 10 steps of 1 ms it is at rest where it was, as
/// under LAMMPS's own wall (the fix without the side rule gave it
/// vz = -1.76 m/s here).
#[test]
fn a_sphere_above_a_zplane_hi_stays_at_rest() {
    let mut s = Scene::at_rest("zplane NULL 20.0", "", [0.0, 0.0, 21.0]);
    s.steps = 10;
    s.ncols = 6;
    let ours = run_scene(Style::DemContact, &s, "reported");
    let theirs = run_scene(Style::Lammps, &s, "reported-lmp");
    for o in [&ours, &theirs] {
        assert_eq!(
            (o.x, o.v, o.w),
            (s.x, [0.0; 3], [0.0; 3]),
            "the sphere beyond zplane hi moved"
        );
    }
    assert_eq!(ours.state, vec![0.0; 6], "wall state of a sphere beyond the wall");
}

/// A sphere at rest with its centre 0.2 m (less than r = 0.5 m) beyond a
/// wall: not in contact with it (at rest bit for bit, zero wall state), for
/// every wall kind. LAMMPS's own fix wall/gran, a sheet, pushes the same
/// sphere outwards (checked, so that the difference docs/lammps.md states
/// stays true).
#[test]
fn a_sphere_straddling_a_wall_from_beyond_is_not_in_contact() {
    let d = 0.2;
    let mut cases: Vec<(String, String, [f64; 3], usize)> = Vec::new();
    for a in 0..3 {
        let name = axis_name(a);
        cases.push((format!("{name}lo"), format!("{name}plane 0.0 NULL"), along(a, -d), 6));
        cases.push((format!("{name}hi"), format!("{name}plane NULL 0.0"), along(a, d), 6));
        cases.push((
            format!("{name}lohi-lo"),
            format!("{name}plane -2.0 2.0"),
            along(a, -2.0 - d),
            12,
        ));
        cases.push((
            format!("{name}lohi-hi"),
            format!("{name}plane -2.0 2.0"),
            along(a, 2.0 + d),
            12,
        ));
    }
    let e = (3.0 + d) / 2f64.sqrt();
    cases.push(("cyl-x".into(), "zcylinder 3.0".into(), [3.0 + d, 0.0, 0.0], 6));
    cases.push(("cyl-xy".into(), "zcylinder 3.0".into(), [-e, e, 1.0], 6));
    let mut failures = Vec::new();
    for (tag, wall, x, ncols) in &cases {
        let mut s = Scene::at_rest(wall, "", *x);
        s.ncols = *ncols;
        let ours = run_scene(Style::DemContact, &s, &format!("straddle-{tag}"));
        let theirs = run_scene(Style::Lammps, &s, &format!("straddle-lmp-{tag}"));
        if (ours.x, ours.v, ours.w) != (s.x, [0.0; 3], [0.0; 3]) {
            failures.push(format!("{wall}: sphere at {x:?} moved: x {:?} v {:?}", ours.x, ours.v));
        }
        if ours.state.len() != *ncols || ours.state.iter().any(|&c| c != 0.0) {
            failures.push(format!("{wall}: sphere at {x:?} has wall state {:?}", ours.state));
        }
        // LAMMPS pushes it away from the wall, outwards: its distance from
        // the wall (|x_a| - 2 or |x_a| for a plane, r_xy - 3 for the
        // cylinder) grows
        let away = |p: [f64; 3]| -> f64 {
            if wall.starts_with("zcyl") {
                p[0].hypot(p[1])
            } else {
                p.iter().map(|c| c.abs()).fold(0.0, f64::max)
            }
        };
        if away(theirs.x).partial_cmp(&away(s.x)) != Some(std::cmp::Ordering::Greater) {
            failures.push(format!(
                "{wall}: LAMMPS's own wall did not push the sphere at {x:?} outwards: x {:?}",
                theirs.x
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

/// (wall, state columns, the sphere's start, its velocity, where it is moved)
type MovedCase = (&'static str, usize, [f64; 3], [f64; 3], [f64; 3]);

/// A sphere in a frictional contact with a wall (a tangential spring in its
/// state), moved beyond the wall (its centre 0.2 m < r past it): one step
/// later its wall state is zero, for
/// a plane's lo and hi and for both walls of a channel, and the cylinder.
#[test]
fn a_sphere_moved_beyond_a_wall_has_no_wall_state() {
    let mut failures = Vec::new();
    // (wall, columns, the sphere's start, its velocity, where it is moved)
    let cases: Vec<MovedCase> = vec![
        (
            "zplane 0.0 NULL",
            6,
            [0.0, 0.0, R + 0.01],
            [0.5, 0.0, -1.0],
            [0.0, 0.0, -0.2],
        ),
        (
            "zplane NULL 0.0",
            6,
            [0.0, 0.0, -R - 0.01],
            [0.5, 0.0, 1.0],
            [0.0, 0.0, 0.2],
        ),
        (
            "zplane -2.0 2.0",
            12,
            [0.0, 0.0, -2.0 + R + 0.01],
            [0.5, 0.0, -1.0],
            [0.0, 0.0, -2.2],
        ),
        (
            "zplane -2.0 2.0",
            12,
            [0.0, 0.0, 2.0 - R - 0.01],
            [0.5, 0.0, 1.0],
            [0.0, 0.0, 2.2],
        ),
        (
            "zcylinder 3.0",
            6,
            [3.0 - R - 0.01, 0.0, 0.0],
            [1.0, 0.0, 0.5],
            [3.2, 0.0, 0.0],
        ),
    ];
    for (k, (wall, ncols, x, v, to)) in cases.into_iter().enumerate() {
        // mid-contact after 200 steps (the contact starts at step 10 and
        // lasts about 500)
        let s = Scene {
            wall: wall.into(),
            extra: String::new(),
            x,
            v,
            w: [0.0; 3],
            mu: 0.3,
            dt: 1e-3,
            steps: 200,
            ncols,
            teleport: None,
        };
        let during = run_scene(Style::DemContact, &s, &format!("state-{k}"));
        if during.state.iter().all(|&c| c == 0.0) {
            failures.push(format!(
                "{wall}: no tangential spring mid-contact {:?}: the check cannot fail",
                during.state
            ));
        }
        let moved = run_scene(
            Style::DemContact,
            &Scene {
                teleport: Some(to),
                ..s.clone()
            },
            &format!("moved-{k}"),
        );
        if moved.state.len() != ncols || moved.state.iter().any(|&c| c != 0.0) {
            failures.push(format!(
                "{wall}: moved to {to:?} beyond the wall, its wall state is {:?}",
                moved.state
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
