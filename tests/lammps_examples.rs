//! The short subset of the shipped-examples suite of LAMMPS
//! (`scripts/host-examples.sh lammps`, tests/examples/lammps/run.py; docs/lammps.md,
//! "The shipped examples"): four of Debian's lammps-examples decks, read at run
//! time, their law converted to demcontact's, against LAMMPS's own law run with
//! four seeds:
//!
//! - pour/in.pour.2d: gran/hertz/history as the viscoelastic law, planes
//!   through fix wall/gran/demcontact; the bed height;
//! - rigid/in.rigid.gravity: gran/hooke/history as the linear law on rigid
//!   bodies (the bodies' mass is the pair's m*), a plane floor whose LAMMPS
//!   contact sticks (e = 0, which demcontact cannot be given);
//! - multi/in.granular: pair granular hooke with its damping per type pair,
//!   under a barostat; the box area;
//! - granregion/in.granregion.box: gran/hooke, whose viscous no-history
//!   friction demcontact lacks (run frictionless, against LAMMPS's own law made
//!   frictionless as the reference), inside a rotating region wall that keeps
//!   LAMMPS's law.
//!
//! The script checks atoms, NaN, every word of the converted commands and the
//! observables within the LAMMPS runs' scatter, and exits non-zero on a
//! failure; this test also checks what the conversion recorded. About 20 s of
//! CPU for the 24 LAMMPS runs (measured 19.7 s; 67 s of wall time, two runs at
//! a time on a loaded 2-core machine).
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/workspace.rs"]
mod workspace;

use serde_json::Value;
use std::process::Command;

fn run_subset() -> Value {
    // the plugin library next to the launcher: the script calls the core's
    // dc_restitution through it
    workspace::build();
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-examples-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("results.json");
    let out = Command::new("python3")
        .arg(workspace::root().join("tests/examples/lammps/run.py"))
        .arg("--launcher")
        .arg(env!("CARGO_BIN_EXE_demcontact-lammps"))
        .args([
            "--only",
            "pour2d,rigid,granular,box",
            "--controls",
            "4",
            "--jobs",
            "2",
            "--scratch",
        ])
        .arg(&dir)
        .arg("--json")
        .arg(&json)
        .output()
        .expect("python3 not found");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    eprintln!("{text}");
    assert!(out.status.success(), "the examples failed:\n{text}");
    assert!(text.contains("4 decks passed, 0 failed"), "{text}");
    serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap()
}

fn deck<'a>(results: &'a Value, key: &str) -> &'a Value {
    results["results"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["key"] == key)
        .unwrap_or_else(|| panic!("no {key} in the results"))
}

/// The words of `deck`'s law commands with their fate, as "kind: words".
fn fates(deck: &Value) -> Vec<String> {
    deck["conversion"]["commands"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|c| c["words"].as_array().unwrap().iter())
        .map(|w| format!("{}: {}", w[0].as_str().unwrap(), w[1].as_str().unwrap()))
        .collect()
}

#[test]
fn shipped_granular_decks_run_with_demcontact_within_lammps_scatter() {
    let r = run_subset();
    for key in ["pour2d", "rigid", "granular", "box"] {
        let d = deck(&r, key);
        assert_eq!(d["failures"].as_array().unwrap().len(), 0, "{key}: {d}");
        // every atom kept, none lost, and at least one observable checked
        let atoms = &d["atoms"];
        assert!(
            atoms["control"]
                .as_array()
                .unwrap()
                .iter()
                .all(|a| a == &atoms["demcontact"]),
            "{key}: atoms {atoms}"
        );
        assert!(!d["checks"].as_array().unwrap().is_empty(), "{key}: nothing checked");
    }

    // gran/hooke: its friction is recorded as dropped and the reference runs
    // are LAMMPS's own law without it (xmu 0)
    let box_ = deck(&r, "box");
    let f = fates(box_);
    assert!(
        f.iter().any(|w| w == "dropped: 0.5"),
        "xmu not recorded as dropped: {f:?}"
    );
    let style = &box_["conversion"]["commands"][0];
    assert_eq!(
        style["ablated"],
        "pair_style hybrid gran/hooke 4000.0 NULL 100.0 NULL 0.0 1"
    );
    assert!(style["demcontact"].as_str().unwrap().contains("tangential none"));
    assert_eq!(box_["checks"][0]["against"], "reference");
    // the region wall keeps LAMMPS's law, and says so
    assert!(
        f.iter()
            .any(|w| w.starts_with("kept: fix container all wall/gran/region")),
        "{f:?}"
    );

    // the rigid floor's LAMMPS contact sticks (a = 1.209 > 1): restitution 0
    // cannot be given, so the workaround is recorded
    let rigid = deck(&r, "rigid");
    let notes = rigid["conversion"]["notes"].to_string();
    assert!(notes.contains("refuses restitution 0"), "{notes}");

    // pair granular hooke with mass_velocity damping: q = 0.5 m*, so each
    // type pair has its own e = exp(-pi a / sqrt(1 - a^2)), a = sqrt(m*)/4
    // (k = 1), under the overlap criterion
    let granular = deck(&r, "granular");
    for p in granular["conversion"]["pairs"].as_array().unwrap() {
        let m = p["m"].as_f64().unwrap();
        let a = 0.5 * m / (2.0 * m.sqrt());
        let e = if a < 1.0 {
            (-std::f64::consts::PI * a / (1.0 - a * a).sqrt()).exp()
        } else {
            1e-12
        };
        let got = p["restitution"].as_f64().unwrap();
        assert!(
            (got - e).abs() <= 1e-12 * e.max(1e-12),
            "pair {}: e {got}, closed form {e}",
            p["pair"]
        );
    }
    assert_eq!(granular["conversion"]["pairs"].as_array().unwrap().len(), 3);
}
