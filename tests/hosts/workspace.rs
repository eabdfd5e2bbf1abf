//! The one build every host test runs against: `cargo build -p
//! demcontact-liggghts -p demcontact-yade -p demcontact-lammps --lib --bins`
//! (every plugin library and launcher, with the core they link, whose
//! libdemcontact.so/.a this build writes to deps/), in the target directory
//! and profile of the test binary. `cargo test` builds no cdylib, so the
//! build is run here once per test binary; it selects the same packages as
//! `cargo test -p demcontact-liggghts -p demcontact-yade -p demcontact-lammps`
//! (scripts/test.sh), so the core is built once for all, with the same features. Since every
//! host has its own library, no build in the same directory can replace one
//! host's library with another's.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Once;

/// The repository root (the plugin packages live one level below).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("a plugin package lives in the repository")
        .to_path_buf()
}

/// target/<profile>/ after the build with every host plugin. The
/// cross-language LTO build of the LIGGGHTS plugin (docs/liggghts.md,
/// *Speed*) builds that plugin only.
pub fn build() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().to_path_buf();
    static BUILD: Once = Once::new();
    BUILD.call_once(|| {
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Command::new(cargo);
        cmd.current_dir(root())
            .arg("build")
            .args(if cfg!(demcontact_lto) {
                &["-p", "demcontact-liggghts"][..]
            } else {
                &[
                    "-p",
                    "demcontact-liggghts",
                    "-p",
                    "demcontact-yade",
                    "-p",
                    "demcontact-lammps",
                ][..]
            })
            .args(["--lib", "--bins", "--target-dir"])
            .arg(dir.parent().unwrap());
        if dir.file_name().unwrap() == "release" {
            cmd.arg("--release");
        }
        assert!(
            cmd.status().unwrap().success(),
            "cargo build -p demcontact-liggghts -p demcontact-yade -p demcontact-lammps --lib --bins failed"
        );
    });
    dir
}

fn ldd(path: &Path) -> String {
    let out = Command::new("ldd").arg(path).output().expect("ldd not found");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The core libraries of the workspace build need no host: libdemcontact.so
/// depends on no LIGGGHTS, YADE, MPI or Python library and leaves no such
/// symbol undefined, and a plain C program (examples/c/collide.c) links
/// and runs against libdemcontact.so and against libdemcontact.a, as does
/// the C++ example against libdemcontact.so. (The static library of the
/// cross-language LTO build holds LLVM bitcode, for clang only: not checked
/// there; docs/liggghts.md.)
pub fn core_links_into_plain_programs() {
    // the core as the plugins link it, with all its crate types
    let dir = build().join("deps");
    let so = dir.join("libdemcontact.so");
    let a = dir.join("libdemcontact.a");
    assert!(
        so.exists() && a.exists(),
        "{} has no libdemcontact.so/.a",
        dir.display()
    );
    let deps = ldd(&so);
    for host in ["liggghts", "yade", "libmpi", "python", "boost"] {
        assert!(!deps.contains(host), "libdemcontact.so needs {host}:\n{deps}");
    }
    let mut libs = vec![&so];
    if !cfg!(demcontact_lto) {
        libs.push(&a);
    }
    for lib in libs {
        let out = Command::new("nm").arg("-u").arg(lib).output().expect("nm not found");
        let undefined = String::from_utf8_lossy(&out.stdout);
        for host in ["LAMMPS", "LIGGGHTS", "yade", "demcontact_liggghts", "MPI_"] {
            assert!(
                !undefined.contains(host),
                "{} leaves {host} symbols undefined",
                lib.display()
            );
        }
    }
    let out_dir = dir.join("plain-programs");
    std::fs::create_dir_all(&out_dir).unwrap();
    let cases: [(&str, &str, &[&str]); 3] = [
        ("cc", "examples/c/collide.c", &["-std=c99", "-ldemcontact"]),
        // static: the library's own system dependencies, nothing of a host
        (
            "cc",
            "examples/c/collide.c",
            &["-std=c99", "-l:libdemcontact.a", "-lpthread", "-ldl"],
        ),
        (
            "c++",
            "examples/cpp/collide.cpp",
            &["-std=c++11", "-pthread", "-ldemcontact"],
        ),
    ];
    for (k, (compiler, source, flags)) in cases.iter().enumerate() {
        if cfg!(demcontact_lto) && flags.contains(&"-l:libdemcontact.a") {
            continue;
        }
        let exe = out_dir.join(format!("plain-{k}"));
        let (libflags, std) = (&flags[1..], flags[0]);
        let status = Command::new(compiler)
            .args(["-O1", "-Wall", std])
            .arg(root().join(source))
            .arg(format!("-I{}", root().join("include").display()))
            .arg(format!("-I{}", root().join("cpp").display()))
            .arg(format!("-L{}", dir.display()))
            .arg(format!("-Wl,-rpath,{}", dir.display()))
            .arg("-o")
            .arg(&exe)
            .args(libflags)
            .arg("-lm")
            .status()
            .expect("compiler not found");
        assert!(status.success(), "{compiler} {source} {libflags:?} does not link");
        let out = Command::new(&exe).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && text.contains("failures 0"),
            "{source} {libflags:?}:\n{text}"
        );
    }
}
