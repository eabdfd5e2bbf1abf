//! Contact state in the real LAMMPS: an oblique collision with spin (the
//! tangential spring's state matters) continues bitwise across
//! `write_restart`/`read_restart` in a new process, and under `mpirun -np 2`
//! equals the serial run to the last digit while the pair moves from one
//! rank to the other during the contact (LAMMPS carries each atom's
//! neighbour history with it; the copy re-stored from the other atom is the
//! pair's transfer_history: the tangential force on i negated, the step
//! average's rate, force and reach kept). Both with `integration point`
//! and `step_average`.
//! `write_data ... pair ij` + `read_data` keep the pair coefficients; LAMMPS
//! writes no contact history to a data file, so a run continued from one
//! equals the uninterrupted run bitwise exactly where the history is empty
//! or unused: written before the contact, or mid-contact without friction
//! (the normal law keeps no state). `compute pair/local` reports the force
//! each contact was given.
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/workspace.rs"]
mod workspace;

use std::path::{Path, PathBuf};
use std::process::Command;

fn deck(name: &str) -> PathBuf {
    workspace::root().join("tests/lammps").join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-state-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `input` with `vars` on `np` ranks; returns the RESULT line and the
/// whole output.
fn run(np: u32, dir: &Path, input: &str, vars: &[(&str, String)]) -> (String, String) {
    let launcher = env!("CARGO_BIN_EXE_demcontact-lammps");
    let mut cmd = Command::new("mpirun");
    cmd.args(["-np", &np.to_string(), "--oversubscribe"])
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .env("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
        .arg(launcher)
        .current_dir(dir)
        .arg("-in")
        .arg(deck(input))
        .args(["-echo", "none", "-log", "none"])
        .arg("-var")
        .arg("register")
        .arg(deck("registered.in"))
        .args(["-var", "px", &np.to_string()]);
    for (k, v) in vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    let out = cmd.output().expect("mpirun not found");
    let t = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{input} failed:\n{t}");
    let line = t
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT in:\n{t}"))
        .to_string();
    (line, t)
}

fn vars(first: u32, second: u32, restart: u32, drift: f64, integration: &str) -> Vec<(&'static str, String)> {
    vec![
        ("first", first.to_string()),
        ("second", second.to_string()),
        ("restart", restart.to_string()),
        ("out", "state".into()),
        ("drift", drift.to_string()),
        ("integration", integration.to_string()),
    ]
}

/// The uninterrupted run of `first` + `second` steps and the one continued
/// by continue_data.in from the data file written after `first` steps (the
/// pair style's `tangential` model; `write_data ... pair ij`, or `pair ii`
/// if `per_type`), as RESULT lines; asserts that writing the data file did
/// not change the run and that it holds the coefficients as pair_coeff words.
fn data_continuation(tag: &str, first: u32, tangential: &str, per_type: bool) -> (String, String) {
    let dir = scratch(tag);
    let mut v = vars(first, 1000, 0, 0.0, "point");
    v.push(("tangential", tangential.into()));
    let (whole, _) = run(1, &dir, "oblique.in", &v);
    v.push(("data", "1".into()));
    v.push(("data_pair", if per_type { "ii" } else { "ij" }.into()));
    let (written, _) = run(1, &dir, "oblique.in", &v);
    assert_eq!(written, whole, "writing the data file changed the run");
    let data = std::fs::read_to_string(dir.join("state.data")).unwrap();
    let (section, line) = if per_type {
        ("Pair Coeffs", "1")
    } else {
        ("PairIJ Coeffs", "1 1")
    };
    let coeffs = data
        .split(&format!("\n{section}"))
        .nth(1)
        .unwrap_or_else(|| panic!("no {section} in the data file:\n{data}"));
    // oblique.in is frictionless with tangential none (friction 0 there)
    let mu = if tangential == "none" {
        "0"
    } else {
        "0.29999999999999999"
    };
    let words =
        format!("\n{line} youngs_modulus 5000000 poisson_ratio 0.45000000000000001 restitution 0.5 friction {mu}\n");
    assert!(coeffs.contains(&words), "{coeffs}");
    let (continued, _) = run(
        1,
        &dir,
        "continue_data.in",
        &[
            ("out", "state".into()),
            ("second", "1000".into()),
            ("tangential", tangential.into()),
        ],
    );
    let _ = std::fs::remove_dir_all(&dir);
    (whole, continued)
}

#[test]
fn write_data_continues_bitwise_where_no_history_is_lost() {
    // before the contact (touch at about step 460), with friction and spin
    let (whole, continued) = data_continuation("data-before", 300, "mindlin", false);
    assert_eq!(continued, whole, "continued from write_data before the contact");
    // the per-type coefficients (write_data's default, pair ii) are all a
    // single type has
    let (_, per_type) = data_continuation("data-ii", 300, "mindlin", true);
    assert_eq!(per_type, whole, "continued from write_data ... pair ii");
    let spin: f64 = whole.split_whitespace().nth(3).unwrap().parse().unwrap();
    assert!((spin - 30.0).abs() > 1.0, "the tangential force did not act: {whole}");
    // mid-contact (step 700 of 460-1020), frictionless: the normal force
    // depends on the overlap and its rate only
    let (whole, continued) = data_continuation("data-mid", 700, "none", false);
    assert_eq!(continued, whole, "frictionless, continued from write_data mid-contact");
    // ... and with friction the tangential spring's state is lost there,
    // which the comparison sees (it could fail)
    let (whole, continued) = data_continuation("data-mid-friction", 700, "mindlin", false);
    assert_ne!(
        continued, whole,
        "continued mid-contact with friction equals the uninterrupted run: the check is blind"
    );
}

/// Both integrations: the step average's state (last rate, normal force
/// and reach) must survive restarts and rank changes too, and keep its sign
/// when LAMMPS re-stores a pair from the other atom (transfer_history).
const INTEGRATIONS: [&str; 2] = ["point", "step_average"];

#[test]
fn restart_continues_bitwise_mid_contact() {
    for integration in INTEGRATIONS {
        let dir = scratch(&format!("restart-{integration}"));
        // the spheres touch at about step 460 and part at about 1020: stop in the middle
        let (whole, _) = run(1, &dir, "oblique.in", &vars(700, 1000, 0, 0.0, integration));
        let (first, _) = run(1, &dir, "oblique.in", &vars(700, 1000, 1, 0.0, integration));
        assert_eq!(first, whole, "{integration}: writing the restart changed the run");
        let (continued, _) = run(
            1,
            &dir,
            "continue.in",
            &[("out", "state".into()), ("second", "1000".into())],
        );
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(
            continued, whole,
            "{integration}: the run continued from the restart differs"
        );
        // the tangential force acted (the check is not vacuous): sphere 1's
        // spin is no longer its initial 30 rad/s
        let spin: f64 = whole.split_whitespace().nth(3).unwrap().parse().unwrap();
        assert!((spin - 30.0).abs() > 1.0, "{whole}");
    }
}

#[test]
fn mpi_equals_serial_while_the_pair_changes_rank() {
    // Sphere 1 crosses x = 0 (the ranks' boundary) after about 5.05 mm /
    // (0.5 + drift) of travel; the spheres touch at about step 460 (0.92 ms)
    // and part at about 1020 (2.04 ms): the pair changes rank before the
    // contact, in its middle, near its force-free end and after it.
    for integration in INTEGRATIONS {
        for drift in [8.0, 3.1, 2.0, 1.6] {
            let dir = scratch(&format!("mpi{drift}-{integration}"));
            let (serial, _) = run(1, &dir, "oblique.in", &vars(300, 1500, 0, drift, integration));
            let (mpi, out) = run(2, &dir, "oblique.in", &vars(300, 1500, 0, drift, integration));
            let _ = std::fs::remove_dir_all(&dir);
            assert_eq!(mpi, serial, "{integration}, drift {drift} m/s");
            // both spheres end on one rank: the pair did change rank
            let nlocal: Vec<&str> = out
                .lines()
                .rev()
                .find(|l| l.starts_with("Nlocal:"))
                .unwrap()
                .split_whitespace()
                .collect();
            assert_eq!(
                nlocal.get(3..7),
                Some(&["2", "max", "0", "min"][..]),
                "drift {drift}: {nlocal:?}"
            );
        }
    }
}

/// Atom sorting re-stores a pair from the other atom: with sphere 2 below
/// and to the right of sphere 1 (dy < 0), the spatial sort puts sphere 1
/// first while both sit in one y bin and sphere 2 first otherwise, so a
/// pair drifting in y through the 6 mm sort bins swaps its roles at the
/// neighbour-list builds during the contact, and each swap takes its state
/// from FixNeighHistory's copy stored for the other atom (transfer_history).
/// The collision is the same, bit for bit, as without sorting: with the
/// step average, the rate, force and reach must keep their sign in that
/// copy (LAMMPS's default transfer negates them: measured, that run ends
/// with sphere 1's vx -0.14451 instead of -0.14194 m/s, while the point
/// law, whose state is only the tangential force, is unchanged). With a
/// damped tangential spring (ratio 0.3) the dashpot's last slip velocity is
/// in the state too, and must be negated in that copy like the tangential
/// force (measured with it kept instead: the point law's run ends with
/// sphere 1's vx -0.12537 instead of -0.12696 m/s).
#[test]
fn atom_sorting_mid_contact_keeps_the_state() {
    for integration in INTEGRATIONS {
        for tdamp in ["0", "0.3"] {
            let dir = scratch(&format!("sort-{integration}-{tdamp}"));
            let with = |sort: &str| {
                let mut v = vars(300, 1500, 0, 0.0, integration);
                v.extend([
                    ("dy", "-0.004".to_string()),
                    ("ydrift", "5".to_string()),
                    ("sort", sort.to_string()),
                    ("tdamp", tdamp.to_string()),
                    ("tinc", "drift_mean".to_string()),
                ]);
                v
            };
            let (unsorted, _) = run(1, &dir, "oblique.in", &with("0 0.0"));
            let (sorted, _) = run(1, &dir, "oblique.in", &with("1 0.006"));
            let _ = std::fs::remove_dir_all(&dir);
            assert_eq!(
                sorted, unsorted,
                "{integration}, tangential_damping_ratio {tdamp}: sorting changed the collision"
            );
        }
    }
}

/// The rows of each snapshot of a LAMMPS dump file (`dump local` or `dump
/// custom`), by time step.
fn dump_rows(path: &Path) -> std::collections::BTreeMap<u64, Vec<Vec<f64>>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut out = std::collections::BTreeMap::new();
    let mut lines = text.lines();
    while let Some(l) = lines.next() {
        assert_eq!(l, "ITEM: TIMESTEP", "{}", path.display());
        let step: u64 = lines.next().unwrap().trim().parse().unwrap();
        lines.next(); // ITEM: NUMBER OF ...
        let n: usize = lines.next().unwrap().trim().parse().unwrap();
        for _ in 0..4 {
            lines.next(); // ITEM: BOX BOUNDS and its three lines
        }
        lines.next(); // ITEM: ENTRIES ... | ITEM: ATOMS ...
        let rows = (0..n)
            .map(|_| {
                lines
                    .next()
                    .unwrap()
                    .split_whitespace()
                    .map(|w| w.parse().unwrap())
                    .collect()
            })
            .collect();
        out.insert(step, rows);
    }
    out
}

/// `compute pair/local` reports the force the pair style applied to each
/// contact: on every step of an oblique collision with spin and friction,
/// its normal part (fx, fy, fz = d F_n / r) plus its tangential force
/// (p1-p3) equals the force LAMMPS's atom carries (the contact is its only
/// force) to round-off. The applied force is F_n n + F_t, summed in the core;
/// pair/local rebuilds it as d (F_n / r) + F_t: n = d / r and d F_n / r
/// differ by at most two roundings of F_n, the sum adds one, so every
/// component agrees to 3 ulp of |F| (checked: 4 eps |F|). A force recomputed
/// at the end of the step (from the velocities after the step's second half
/// kick, as LAMMPS's own granular styles do) misses by the damping force's
/// change over half a step: up to 2.0e-3 |F| here (measured with the record
/// switched off).
#[test]
fn pair_local_gives_the_applied_force() {
    let dir = scratch("local");
    let mut v = vars(300, 1000, 0, 0.0, "point");
    v.push(("local", "1".into()));
    run(1, &dir, "oblique.in", &v);
    let local = dump_rows(&dir.join("state.local"));
    let atoms = dump_rows(&dir.join("state.atoms"));
    let _ = std::fs::remove_dir_all(&dir);
    let (mut contacts, mut released, mut worst, mut tangential): (u32, u32, f64, f64) = (0, 0, 0.0, 0.0);
    for (step, rows) in &local {
        let f = &atoms[step];
        assert!(rows.len() <= 1, "step {step}: {rows:?}");
        let Some(r) = rows.first() else {
            // no contact: no force on either atom
            assert!(f.iter().all(|a| a[1..].iter().all(|&x| x == 0.0)), "step {step}: {f:?}");
            continue;
        };
        contacts += 1;
        // r: patom1 patom2 dist fx fy fz p1 p2 p3 p5 p6
        // overlapping; the force criterion releases a contact whose F_s + F_d
        // is not positive (F_n = 0, never attractive)
        assert!(
            r[9] >= 0.0 && r[10] > 0.0,
            "step {step}: normal force and overlap {r:?}"
        );
        let on = |id: f64| f.iter().find(|a| a[0] == id).unwrap();
        let (fi, fj) = (on(r[0]), on(r[1]));
        let reported: Vec<f64> = (0..3).map(|k| r[3 + k] + r[6 + k]).collect();
        let size = (0..3).map(|k| fi[1 + k] * fi[1 + k]).sum::<f64>().sqrt();
        released += (r[9] == 0.0) as u32;
        if size == 0.0 {
            assert!(reported.iter().all(|&x| x == 0.0), "step {step}: {r:?}");
            continue;
        }
        for k in 0..3 {
            let diff = (reported[k] - fi[1 + k]).abs();
            worst = worst.max(diff / size);
            assert!(
                diff <= 4.0 * f64::EPSILON * size,
                "step {step}: pair/local {reported:?}, applied {:?}",
                &fi[1..]
            );
            assert_eq!(fj[1 + k], -fi[1 + k], "step {step}: action and reaction");
        }
        tangential = tangential.max((r[6] * r[6] + r[7] * r[7] + r[8] * r[8]).sqrt() / size);
    }
    eprintln!("{contacts} contact steps ({released} released), worst |pair/local - applied| / |F| = {worst:e}, largest |F_t|/|F| {tangential:e}");
    assert!(contacts > 400, "{contacts} contact steps");
    assert!(tangential > 0.05, "the tangential force hardly acted: {tangential}");
}
