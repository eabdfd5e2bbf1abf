//! The short subset of the shipped-tutorial regression suite
//! (scripts/host-examples.sh liggghts, tests/examples/liggghts/examples.py):
//! liggghts-doc's `cohesion` and `packing` tutorials, shortened, with
//! `model hertz` -> `model demcontact`, against the built-in law: they run,
//! and the bed's centre height and the number of particles stay within the
//! stated floor of the built-in law's (`--floors-only`: the tolerance without
//! the second-seed run, never wider than the full script's, which adds the
//! built-in law's seed-to-seed scatter). About 35 s of CPU. The whole suite,
//! with the table of docs/liggghts.md, is the script.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{launcher, root, scratch};
use std::process::Command;

#[test]
fn shipped_tutorials_with_model_demcontact_match_the_built_in_hertz() {
    let dir = scratch("examples");
    let out = Command::new("python3")
        .arg(root().join("tests/examples/liggghts/examples.py"))
        .arg("--launcher")
        .arg(launcher())
        .args(["--only", "cohesion,packing", "--floors-only", "--scratch"])
        .arg(&dir)
        .output()
        .expect("python3 not found");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "{text}");
    assert!(text.contains("4 passed, 0 failed"), "{text}");
}
