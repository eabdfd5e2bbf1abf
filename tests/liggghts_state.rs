//! No host operation loses contact state: a settling bed run
//! straight through equals, bit for bit, the same bed run in two parts with
//! `reset_timestep 0`, or `write_restart` / `read_restart` in a new process,
//! in between; LIGGGHTS's built-in `model hertz` is run the same way as the
//! reference of what the host itself preserves. Neighbour-list rebuilds in
//! the middle of a frictional contact (every step against only when needed)
//! leave its result unchanged, and rank migration is covered by
//! liggghts_collisions.rs (`oblique_collision_migrating_between_ranks_...`)
//! and liggghts_step_average.rs. Each with `integration point` (the
//! default) and `step_average` (whose history also holds the last rate,
//! normal force and reach).
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{deck, run_ok, scratch, vars, Host};
use std::collections::BTreeMap;
use std::path::Path;

const OURS: &str = "demcontact tangential history";
/// The step average keeps the last rate, force and reach in the history too.
const OURS_STEP_AVERAGE: &str = "demcontact tangential history integration step_average";
const BUILTIN: &str = "hertz tangential history";
/// Settling for 1500 steps (0.03 s: the lattice has fallen and the bed is
/// in dense, frictional contact), then 1500 more.
const FIRST: &str = "1500";
const SECOND: &str = "1500";

/// id -> x y z vx vy vz omegax omegay omegaz, as bit patterns.
fn final_state(dir: &Path) -> BTreeMap<u64, Vec<u64>> {
    let text = std::fs::read_to_string(dir.join("final.dump")).expect("no final.dump");
    let rows: Vec<&str> = text.lines().collect();
    let start = rows
        .iter()
        .position(|l| l.starts_with("ITEM: ATOMS"))
        .expect("no ITEM: ATOMS in final.dump")
        + 1;
    rows[start..]
        .iter()
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            let values = w[1..].iter().map(|v| v.parse::<f64>().unwrap().to_bits()).collect();
            (w[0].parse().unwrap(), values)
        })
        .collect()
}

fn common(model: &str, part: &str, between: &str) -> Vec<(&'static str, String)> {
    let mut v = vars(&[]);
    v.push(("model", model.to_string()));
    // fix wall/gran takes the model's options after the primitive
    match model.find(" integration ") {
        Some(at) => {
            v.push(("wallmodel", model[..at].to_string()));
            v.push(("wallopts", model[at + 1..].to_string()));
        }
        None => v.push(("wallmodel", model.to_string())),
    }
    v.push(("first", FIRST.into()));
    v.push(("second", SECOND.into()));
    v.push(("part", part.into()));
    v.push(("between", between.into()));
    v
}

fn in_one_process(model: &str, between: &str, tag: &str) -> BTreeMap<u64, Vec<u64>> {
    let dir = scratch(tag);
    run_ok(
        Host::Launcher,
        &dir,
        &deck("continuation.in"),
        &common(model, "0", between),
    );
    let s = final_state(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    s
}

fn through_a_restart(model: &str, tag: &str) -> BTreeMap<u64, Vec<u64>> {
    let dir = scratch(tag);
    run_ok(Host::Launcher, &dir, &deck("continuation.in"), &common(model, "1", ""));
    run_ok(Host::Launcher, &dir, &deck("continuation.in"), &common(model, "2", ""));
    let s = final_state(&dir);
    let _ = std::fs::remove_dir_all(&dir);
    s
}

/// Atoms whose final state differs in any bit.
fn differing(a: &BTreeMap<u64, Vec<u64>>, b: &BTreeMap<u64, Vec<u64>>) -> usize {
    assert_eq!(a.len(), 288, "atoms lost");
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    a.iter().filter(|(id, s)| b[*id] != **s).count()
}

/// An oblique, frictional collision with spin in two_spheres.in (the
/// tangential spring and the Coulomb slider carry history through the whole
/// contact): equal spheres r = 5 mm, ρ = 2500 kg/m³, E = 5 MPa, ν = 0.45,
/// e = 0.5, μ = 0.5, at 1 m/s from a gap of 0.1 mm, sphere 1 spinning at
/// 50 rad/s; `numbers` (dt, steps, the offset dy, ...) and `words` (the
/// output name, the neighbour or sort settings) complete the deck's variables.
/// The deck's results and LIGGGHTS's output.
fn oblique_collision(
    model: &str,
    tag: &str,
    numbers: &[(&'static str, f64)],
    words: &[(&'static str, &str)],
) -> (std::collections::HashMap<String, f64>, String) {
    let dir = scratch(tag);
    let mut v = vars(&[
        ("px", 1.0),
        ("r1", 0.005),
        ("r2", 0.005),
        ("rho1", 2500.0),
        ("rho2", 2500.0),
        ("young", 5e6),
        ("poisson", 0.45),
        ("e", 0.5),
        ("mu", 0.5),
        ("v", 1.0),
        ("gap", 1e-4),
        ("spin", 50.0),
    ]);
    v.extend(vars(numbers));
    v.push(("model", model.to_string()));
    v.extend(words.iter().map(|&(k, w)| (k, w.to_string())));
    let out = run_ok(Host::Launcher, &dir, &deck("two_spheres.in"), &v);
    let _ = std::fs::remove_dir_all(&dir);
    out
}

#[test]
fn reset_timestep_keeps_every_contact_bitwise_as_the_builtin_model_does() {
    for (model, tag) in [(BUILTIN, "hertz"), (OURS, "ours"), (OURS_STEP_AVERAGE, "ours-sa")] {
        let straight = in_one_process(model, "print no_operation", &format!("straight-{tag}"));
        let reset = in_one_process(model, "reset_timestep 0", &format!("reset-{tag}"));
        let n = differing(&straight, &reset);
        assert_eq!(n, 0, "{model}: {n} of 288 atoms differ after reset_timestep 0");
    }
}

#[test]
fn restart_keeps_every_contact_bitwise_as_the_builtin_model_does() {
    for (model, tag) in [(BUILTIN, "hertz"), (OURS, "ours"), (OURS_STEP_AVERAGE, "ours-sa")] {
        let straight = in_one_process(model, "print no_operation", &format!("rstraight-{tag}"));
        let restarted = through_a_restart(model, &format!("restart-{tag}"));
        let n = differing(&straight, &restarted);
        assert_eq!(
            n, 0,
            "{model}: {n} of 288 atoms differ after write_restart/read_restart"
        );
    }
}

/// An oblique, frictional collision with spin (the tangential spring and the
/// Coulomb slider carry history through the whole contact) with the
/// neighbour list rebuilt every step, against rebuilt only when an atom has
/// moved half the skin (not during this contact): the same result in all
/// 15 digits LIGGGHTS prints, since the history is carried over each rebuild
/// (a fresh history in the middle of the contact changes the spins in the
/// first digits).
#[test]
fn neighbour_list_rebuilds_keep_the_contact_history() {
    for (model, name) in [(OURS, "point"), (OURS_STEP_AVERAGE, "sa")] {
        let run_with = |neigh: &str, tag: &str| {
            oblique_collision(
                model,
                tag,
                &[("dt", 1e-6), ("steps", 3000.0), ("dy", 0.004)],
                &[("out", "oblique"), ("neigh", neigh)],
            )
        };
        let (every, out_every) = run_with("delay 0 every 1 check no", &format!("neigh-every-{name}"));
        let (needed, out_needed) = run_with("delay 0 every 1 check yes", &format!("neigh-needed-{name}"));
        let builds = |out: &str| -> u64 {
            out.lines()
                .find_map(|l| l.strip_prefix("Neighbor list builds = "))
                .and_then(|n| n.trim().parse().ok())
                .unwrap_or_else(|| panic!("no neighbour-list count in:\n{out}"))
        };
        assert!(builds(&out_every) >= 3000, "{out_every}");
        assert!(builds(&out_needed) <= 2, "{out_needed}");
        // friction acted: the spins changed
        assert!((every["wz1"] - 50.0).abs() > 1.0, "{every:?}");
        for k in ["w1", "w2", "vy1", "vy2", "wz1", "wz2"] {
            assert_eq!(
                every[k].to_bits(),
                needed[k].to_bits(),
                "{model} {k}: {every:?} vs {needed:?}"
            );
        }
    }
}

/// Atom sorting re-stores a pair from the other atom: with sphere 2 below
/// and to the right of sphere 1 (dy < 0), LIGGGHTS's spatial sort puts
/// sphere 1 first while both sit in one y bin and sphere 2 first otherwise,
/// so the pair, drifting in y through the 6 mm sort bins, swaps its roles at
/// the neighbour-list builds during the contact, and its history is then
/// the copy made for the other atom (negated where the newton flag is 1).
/// The collision is the same, bit for bit, as without sorting, for both
/// integrations: the step average's rate, force and reach must have flag 0
/// (measured with flag 1 for them: sphere 1 ends at vx -0.18561 instead of
/// -0.18731 m/s; the point law is unchanged, since only its tangential
/// force is in the history). With a damped tangential spring (ratio 0.3)
/// the dashpot's last slip velocity is in the history too, with flag 1
/// (measured with flag 0 for it: the point law's sphere 1 ends at
/// vx = -0.16325 instead of -0.16332 m/s, relative to the drift).
#[test]
fn atom_sorting_mid_contact_keeps_the_contact_history() {
    let damped = format!("{OURS} tangential_damping_ratio 0.3 tangential_increment drift_mean");
    let damped_step_average =
        format!("{OURS_STEP_AVERAGE} tangential_damping_ratio 0.3 tangential_increment drift_mean");
    for (model, name) in [
        (OURS, "point"),
        (OURS_STEP_AVERAGE, "sa"),
        (damped.as_str(), "damped-point"),
        (damped_step_average.as_str(), "damped-sa"),
    ] {
        let run_with = |sort: &str, tag: &str| {
            oblique_collision(
                model,
                tag,
                &[("dt", 2e-6), ("steps", 1500.0), ("dy", -0.004), ("ydrift", 10.0)],
                &[("out", "sorted"), ("sort", sort)],
            )
            .0
        };
        let unsorted = run_with("0 0.0", &format!("unsorted-{name}"));
        let sorted = run_with("1 0.006", &format!("sorted-{name}"));
        assert!((unsorted["wz1"] - 50.0).abs() > 1.0, "{unsorted:?}");
        for k in ["w1", "w2", "vy1", "vy2", "wz1", "wz2"] {
            assert_eq!(
                sorted[k].to_bits(),
                unsorted[k].to_bits(),
                "{model} {k}: sorted {sorted:?} vs unsorted {unsorted:?}"
            );
        }
    }
}
