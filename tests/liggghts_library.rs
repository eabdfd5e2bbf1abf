//! How the plugin is built and linked: what libdemcontact_liggghts.so
//! exports, that the core libraries of the same build (all host plugins on)
//! need no host, and that the launcher takes LIGGGHTS's command line (deck on
//! stdin, -in, -var, -echo, -screen).
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{cdylib, launcher, scratch, workspace};
use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

fn ldd(path: &Path) -> String {
    let out = Command::new("ldd").arg(path).output().expect("ldd not found");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_library_exports_the_c_abi_and_the_registration_only() {
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(cdylib())
        .output()
        .expect("nm not found");
    let text = String::from_utf8_lossy(&out.stdout);
    let names: Vec<&str> = text.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
    assert!(names.contains(&"dc_law_evaluate"), "{names:?}");
    assert!(names.contains(&"demcontact_liggghts_register"), "{names:?}");
    // The shim's instances of LIGGGHTS's header templates are hidden: they
    // can never interpose on libliggghts's own (weak) instances.
    let others: Vec<&&str> = names
        .iter()
        .filter(|n| !n.starts_with("dc_") && **n != "demcontact_liggghts_register")
        .collect();
    assert!(others.is_empty(), "unexpected exports: {others:?}");
    // ...and it depends on LIGGGHTS and MPI itself (so LD_PRELOAD works).
    let deps = ldd(&cdylib());
    assert!(deps.contains("libliggghts.so") && deps.contains("libmpi.so"), "{deps}");
}

/// The cross-language LTO build (`RUSTFLAGS=-Clinker-plugin-lto`, the shim
/// compiled by clang as LLVM bitcode; docs/liggghts.md, *Speed*) exists to
/// inline the core into the shim's per-contact function: check that the
/// launcher and the library have no call to `dc_law_evaluate` left there.
/// The per-contact code is `NormalModel<42>::intersect<cohesion>` (one
/// instance with and one without LIGGGHTS's cohesion on top; their
/// `surfacesIntersect` only jumps to one of them).
#[cfg(demcontact_lto)]
#[test]
fn the_lto_build_inlines_the_core_into_the_shim() {
    const SHIM: &str = "<void LIGGGHTS::ContactModels::NormalModel<42>::intersect<";
    for exe in [launcher(), cdylib()] {
        let out = Command::new("objdump")
            .args(["-d", "-C", "--no-show-raw-insn"])
            .arg(&exe)
            .output()
            .expect("objdump not found");
        let text = String::from_utf8_lossy(&out.stdout);
        // each instance runs from its label line to the next blank line
        let mut bodies: Vec<Vec<&str>> = Vec::new();
        let mut lines = text.lines();
        while let Some(l) = lines.next() {
            if l.contains(SHIM) && l.ends_with(">:") {
                bodies.push(lines.by_ref().take_while(|l| !l.is_empty()).collect());
            }
        }
        assert!(
            bodies.len() == 2 && bodies.iter().all(|b| b.len() > 100),
            "{}: the shim's two intersect instances were not found ({} found)",
            exe.display(),
            bodies.len()
        );
        let calls: Vec<&&str> = bodies
            .iter()
            .flatten()
            .filter(|l| l.contains("call") && l.contains("<dc_law_evaluate"))
            .collect();
        assert!(
            calls.is_empty(),
            "{}: the core is called, not inlined: {calls:?}",
            exe.display()
        );
    }
}

#[test]
fn only_the_plugin_library_and_the_launcher_link_liggghts() {
    assert!(ldd(&launcher()).contains("libliggghts.so"));
    let dir = workspace::build();
    let core = dir.join("deps/libdemcontact.so");
    let this_test = std::env::current_exe().unwrap();
    for exe in [this_test.as_path(), core.as_path()] {
        let deps = ldd(exe);
        assert!(
            !deps.contains("liggghts") && !deps.contains("libmpi"),
            "{} needs LIGGGHTS/MPI:\n{deps}",
            exe.display()
        );
    }
    // the YADE plugin of the same build carries no LIGGGHTS either (the
    // cross-language LTO build has the LIGGGHTS plugin only)
    if !cfg!(demcontact_lto) {
        let yade = ldd(&dir.join("libdemcontact_yade.so"));
        assert!(!yade.contains("liggghts") && yade.contains("libyade.so"), "{yade}");
    }
}

/// Built with every host plugin, the core libraries still link into a plain
/// C/C++ program (they used to need YADE or LIGGGHTS symbols).
#[test]
fn the_core_of_a_build_with_all_hosts_links_into_plain_programs() {
    workspace::core_links_into_plain_programs();
}

#[test]
fn the_launcher_takes_liggghts_command_line() {
    let dir = scratch("cmdline");
    let deck = "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 box
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 ${e}
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model demcontact tangential history
pair_coeff * *
timestep 1e-6
create_atoms 1 single -0.0051 0 0 units box
create_atoms 1 single 0.0051 0 0 units box
set group all diameter 0.01 density 2500
set atom 1 vx 1.0
set atom 2 vx -1.0
fix integr all nve/sphere
run 2000
variable w equal vx[2]-vx[1]
print \"RESTITUTION ${w}\"
";
    // deck on stdin (no -in), a -var, output to a -screen file
    let mut child = Command::new(launcher())
        .current_dir(&dir)
        .args([
            "-var",
            "e",
            "0.5",
            "-echo",
            "none",
            "-log",
            "none",
            "-screen",
            "screen.txt",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(deck.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    let screen = std::fs::read_to_string(dir.join("screen.txt")).unwrap_or_default();
    assert!(
        out.status.success(),
        "{screen}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let line = screen
        .lines()
        .find(|l| l.starts_with("RESTITUTION "))
        .unwrap_or_else(|| panic!("no result in -screen file:\n{screen}"));
    let e: f64 = line[12..].trim().parse::<f64>().unwrap() / 2.0;
    // Tsuji, force separation, e = 0.5 requested; dt is about t_c/1100
    assert!((e - 0.5).abs() < 2e-3, "e = {e}");
    let _ = std::fs::remove_dir_all(&dir);
}
