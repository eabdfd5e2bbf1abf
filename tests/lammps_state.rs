//! Contact state in the real LAMMPS: an oblique collision with spin (the
//! tangential spring's state matters) continues bitwise across
//! `write_restart`/`read_restart` in a new process, and under `mpirun -np 2`
//! equals the serial run to the last digit while the pair moves from one
//! rank to the other during the contact (LAMMPS carries each atom's
//! neighbour history with it; the copy re-stored from the other atom is the
//! pair's transfer_history: the tangential force on i negated, the step
//! average's rate, force and reach kept). Both with `integration point`
//! and `step_average`.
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
/// law, whose state is only the tangential force, is unchanged).
#[test]
fn atom_sorting_mid_contact_keeps_the_state() {
    for integration in INTEGRATIONS {
        let dir = scratch(&format!("sort-{integration}"));
        let with = |sort: &str| {
            let mut v = vars(300, 1500, 0, 0.0, integration);
            v.extend([
                ("dy", "-0.004".to_string()),
                ("ydrift", "5".to_string()),
                ("sort", sort.to_string()),
            ]);
            v
        };
        let (unsorted, _) = run(1, &dir, "oblique.in", &with("0 0.0"));
        let (sorted, _) = run(1, &dir, "oblique.in", &with("1 0.006"));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(sorted, unsorted, "{integration}: sorting changed the collision");
    }
}
