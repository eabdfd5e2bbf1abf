//! Contact state in the real LAMMPS: an oblique collision with spin (the
//! tangential spring's state matters) continues bitwise across
//! `write_restart`/`read_restart` in a new process, and under `mpirun -np 2`
//! equals the serial run to the last digit while the pair moves from one
//! rank to the other during the contact (LAMMPS carries each atom's
//! neighbour history with it and negates the copy re-stored from the other
//! atom, which is right for the state: the tangential force on i).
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

fn vars(first: u32, second: u32, restart: u32, drift: f64) -> Vec<(&'static str, String)> {
    vec![
        ("first", first.to_string()),
        ("second", second.to_string()),
        ("restart", restart.to_string()),
        ("out", "state".into()),
        ("drift", drift.to_string()),
    ]
}

#[test]
fn restart_continues_bitwise_mid_contact() {
    let dir = scratch("restart");
    // the spheres touch at about step 460 and part at about 1020: stop in the middle
    let (whole, _) = run(1, &dir, "oblique.in", &vars(700, 1000, 0, 0.0));
    let (first, _) = run(1, &dir, "oblique.in", &vars(700, 1000, 1, 0.0));
    assert_eq!(first, whole, "writing the restart changed the run");
    let (continued, _) = run(
        1,
        &dir,
        "continue.in",
        &[("out", "state".into()), ("second", "1000".into())],
    );
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(continued, whole, "the run continued from the restart differs");
    // the tangential force acted (the check is not vacuous): sphere 1's
    // spin is no longer its initial 30 rad/s
    let spin: f64 = whole.split_whitespace().nth(3).unwrap().parse().unwrap();
    assert!((spin - 30.0).abs() > 1.0, "{whole}");
}

#[test]
fn mpi_equals_serial_while_the_pair_changes_rank() {
    // Sphere 1 crosses x = 0 (the ranks' boundary) after about 5.05 mm /
    // (0.5 + drift) of travel; the spheres touch at about step 460 (0.92 ms)
    // and part at about 1020 (2.04 ms): the pair changes rank before the
    // contact, in its middle, near its force-free end and after it.
    for drift in [8.0, 3.1, 2.0, 1.6] {
        let dir = scratch(&format!("mpi{drift}"));
        let (serial, _) = run(1, &dir, "oblique.in", &vars(300, 1500, 0, drift));
        let (mpi, out) = run(2, &dir, "oblique.in", &vars(300, 1500, 0, drift));
        let _ = std::fs::remove_dir_all(&dir);
        assert_eq!(mpi, serial, "drift {drift} m/s");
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
