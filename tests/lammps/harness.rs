//! Running the real LAMMPS for the LAMMPS tests: the launcher (with
//! tests/lammps/registered.in), the launcher under `mpirun -np 2`, or the
//! stock `lmp` with the deck-level python registration
//! (tests/lammps/register.in), on a deck of tests/lammps/ with `-var`
//! pairs; its output and RESULT line. Every route runs the libraries of one
//! workspace build (tests/hosts/workspace.rs).
#![allow(dead_code)]

#[path = "../hosts/workspace.rs"]
pub mod workspace;

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Host {
    Launcher,
    MpiLauncher,
    /// Stock `lmp` with the deck-level python registration.
    StockPython,
}

/// A deck of tests/lammps/.
pub fn deck(name: &str) -> PathBuf {
    workspace::root().join("tests/lammps").join(name)
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs tests/lammps/two_spheres.in.
pub fn run(host: Host, dir: &Path, vars: &[(&str, String)]) -> Output {
    run_deck(host, dir, "two_spheres.in", vars)
}

/// Runs `input` (a deck of tests/lammps/) in `dir` with `-var` pairs.
pub fn run_deck(host: Host, dir: &Path, input: &str, vars: &[(&str, String)]) -> Output {
    let launcher = launcher();
    let mut cmd = match host {
        Host::Launcher => {
            let mut c = Command::new(launcher);
            c.arg("-var").arg("register").arg(deck("registered.in"));
            c
        }
        Host::MpiLauncher => {
            let mut c = Command::new("mpirun");
            c.args(["-np", "2", "--oversubscribe"])
                .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
                .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
                .env("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
                .arg(launcher);
            c.arg("-var").arg("register").arg(deck("registered.in"));
            c
        }
        Host::StockPython => {
            let lib = workspace::build().join("libdemcontact_lammps.so");
            assert!(lib.exists(), "{} not found", lib.display());
            let mut c = Command::new("lmp");
            c.arg("-var").arg("demcontact_lib").arg(lib);
            c.arg("-var").arg("register").arg(deck("register.in"));
            c
        }
    };
    cmd.current_dir(dir)
        .arg("-in")
        .arg(deck(input))
        .args(["-echo", "none", "-log", "none", "-screen", "none"]);
    for (k, v) in vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    // -screen none: LAMMPS's messages go to stdout only where they are
    // errors; RESULT comes from `print`, which also honours -screen, so
    // the deck's output is read from its log instead.
    cmd.arg("-log").arg(dir.join("log.lammps"));
    cmd.output().unwrap_or_else(|e| panic!("cannot start {host:?}: {e}"))
}

/// What LAMMPS printed and logged.
pub fn text(dir: &Path, out: &Output) -> String {
    let log = std::fs::read_to_string(dir.join("log.lammps")).unwrap_or_default();
    format!(
        "{}{}{log}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// The `RESULT key value ...` line of a deck.
pub fn result(text: &str) -> HashMap<String, f64> {
    let line = text
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .unwrap_or_else(|| panic!("no RESULT line in:\n{text}"));
    let w: Vec<&str> = line.split_whitespace().skip(1).collect();
    w.chunks(2).map(|c| (c[0].to_string(), c[1].parse().unwrap())).collect()
}

/// The `demcontact-lammps` launcher cargo built for this test.
pub fn launcher() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_demcontact-lammps"))
}
