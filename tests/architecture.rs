//! ARCHITECTURE.md against the code: the layers it lists are the ones the
//! `use` lines of the core (src/) and of the analysis (analysis/src/) obey,
//! every file of both is in a layer, the core names nothing of the packages
//! built on it, every test source of tests/ is a target of one package, and
//! every `file:name` it cites on the path of a contact exists (a renamed
//! function fails here until the map follows).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn architecture() -> String {
    fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).unwrap()
}

/// The core's source directory and the analysis package's.
fn core_src() -> PathBuf {
    Path::new(ROOT).join("src")
}
fn analysis_src() -> PathBuf {
    Path::new(ROOT).join("analysis/src")
}

/// The core's ```layers block: module paths (relative to src/, without .rs
/// or /mod.rs), lower index = lower layer (used by those after it).
fn layers() -> Vec<Vec<String>> {
    layers_of("```layers\n")
}

/// The analysis package's block, ```layers analysis (paths relative to
/// analysis/src/; the whole core is below its first layer).
fn analysis_layers() -> Vec<Vec<String>> {
    layers_of("```layers analysis\n")
}

fn layers_of(fence: &str) -> Vec<Vec<String>> {
    let text = architecture();
    let start = text
        .find(fence)
        .unwrap_or_else(|| panic!("ARCHITECTURE.md has a {} block", fence.trim()))
        + fence.len();
    let end = start + text[start..].find("```").unwrap();
    text[start..end]
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect()
}

/// Every .rs file under a library's source directory but lib.rs.
fn library_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            library_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") && !p.ends_with("lib.rs") {
            out.push(p);
        }
    }
}

/// Module path of a file: `model/hertz`, `model` for model/mod.rs.
fn module_of(file: &Path) -> Vec<String> {
    let src = [core_src(), analysis_src()]
        .into_iter()
        .find(|s| file.starts_with(s))
        .expect("a file of src/ or analysis/src/");
    let rel = file.strip_prefix(src).unwrap();
    let mut parts: Vec<String> = rel.iter().map(|s| s.to_string_lossy().into_owned()).collect();
    let last = parts.pop().unwrap();
    let stem = last.trim_end_matches(".rs");
    if stem != "mod" {
        parts.push(stem.to_string());
    }
    parts
}

/// The layer of a module path: that of the longest listed prefix.
fn layer_of(module: &[String], layers: &[Vec<String>]) -> Option<(usize, String)> {
    let mut best: Option<(usize, String)> = None;
    for (i, layer) in layers.iter().enumerate() {
        for entry in layer {
            let e: Vec<&str> = entry.split('/').collect();
            if module.len() >= e.len()
                && module.iter().zip(&e).all(|(a, b)| a == b)
                && best.as_ref().map_or(true, |(_, b)| b.split('/').count() < e.len())
            {
                best = Some((i, entry.clone()));
            }
        }
    }
    best
}

/// Source without comments (line comments, doc comments, block comments).
fn strip_comments(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find(['/']) {
        out.push_str(&rest[..i]);
        let r = &rest[i..];
        if r.starts_with("//") {
            rest = r.find('\n').map_or("", |j| &r[j..]);
        } else if r.starts_with("/*") {
            rest = r.find("*/").map_or("", |j| &r[j + 2..]);
        } else {
            out.push('/');
            rest = &r[1..];
        }
    }
    out.push_str(rest);
    out
}

/// The modules a file names: `crate::a::b` paths (also inside `use
/// crate::{a, b::c}`) and `super::x` paths, resolved to module paths of
/// src/ (as long a prefix as is a file).
fn uses(file: &Path, modules: &[Vec<String>]) -> Vec<Vec<String>> {
    let text = strip_comments(&fs::read_to_string(file).unwrap());
    // test modules may reach anywhere
    let text = text.split("#[cfg(test)]").next().unwrap();
    let here = module_of(file);
    let mut paths: Vec<Vec<String>> = Vec::new();
    let ident = |s: &str| {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect::<String>()
    };
    for (prefix, base) in [
        ("crate::", Vec::new()),
        // `super::` names the parent of the file's module: `model` from
        // model/hertz.rs (module model/hertz) and the root from model/mod.rs
        // (module model)
        ("super::", {
            let mut b = here.clone();
            b.pop();
            b
        }),
    ] {
        for (i, _) in text.match_indices(prefix) {
            if i > 0 && text[..i].ends_with(|c: char| c.is_alphanumeric() || c == '_' || c == ':') {
                continue;
            }
            let rest = &text[i + prefix.len()..];
            let heads: Vec<String> = if let Some(r) = rest.strip_prefix('{') {
                // use crate::{a, b::c, ...}: each item's path (one level deep)
                let inner = &r[..r.find('}').unwrap_or(r.len())];
                inner.split(',').map(|s| s.trim().to_string()).collect()
            } else {
                vec![rest.to_string()]
            };
            for h in heads {
                let mut path = base.clone();
                for seg in h.split("::") {
                    let id = ident(seg.trim());
                    if id.is_empty() {
                        break;
                    }
                    path.push(id);
                }
                // the longest prefix that is a module
                while !path.is_empty() && !modules.contains(&path) {
                    path.pop();
                }
                if !path.is_empty() && path != here {
                    paths.push(path);
                }
            }
        }
    }
    paths.sort();
    paths.dedup();
    paths
}

/// The uses of the files under `src` against `layers`: (number of uses
/// found, the files with a use of a later layer and what they use).
fn uses_against(src: &Path, layers: &[Vec<String>]) -> (usize, BTreeMap<String, Vec<String>>) {
    let mut files = Vec::new();
    library_files(src, &mut files);
    files.sort();
    let modules: Vec<Vec<String>> = files.iter().map(|f| module_of(f)).collect();
    let mut edges = 0;
    let mut wrong: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for f in &files {
        let m = module_of(f);
        let (lf, ef) =
            layer_of(&m, layers).unwrap_or_else(|| panic!("{} is in no layer of ARCHITECTURE.md", m.join("/")));
        for u in uses(f, &modules) {
            let (lu, eu) = layer_of(&u, layers).unwrap_or_else(|| panic!("{} is in no layer", u.join("/")));
            edges += 1;
            if lu > lf {
                wrong
                    .entry(format!("{} (layer {ef})", m.join("/")))
                    .or_default()
                    .push(format!("{} (layer {eu})", u.join("/")));
            }
        }
    }
    (edges, wrong)
}

#[test]
fn the_core_uses_only_its_own_layer_and_those_below() {
    let (edges, wrong) = uses_against(&core_src(), &layers());
    assert!(edges > 40, "only {edges} uses found: the scan is broken");
    assert!(
        wrong.is_empty(),
        "uses against the layers of ARCHITECTURE.md: {wrong:#?}"
    );
}

#[test]
fn the_analysis_uses_only_its_own_layer_and_those_below() {
    let layers = analysis_layers();
    let (edges, wrong) = uses_against(&analysis_src(), &layers);
    // (the host scheme and the dt advisor are the core's, src/host_step/:
    // the analysis's collision/ re-exports them, with no use of its own)
    assert!(edges > 8, "only {edges} uses found: the scan is broken");
    assert!(
        wrong.is_empty(),
        "uses against the analysis layers of ARCHITECTURE.md: {wrong:#?}"
    );
    // The host scheme's collision modules are below the accuracy study: no
    // file of collision/ may use accuracy (the dt advisor they word their
    // refusals with is collision/dt_advice, below collision/fixed_step).
    let at = |m: &str| {
        let path: Vec<String> = m.split('/').map(str::to_string).collect();
        layer_of(&path, &layers).unwrap().0
    };
    assert!(at("accuracy") > at("collision/fixed_step"));
    assert!(at("collision/dt_advice") < at("collision/fixed_step"));
    let mut files = Vec::new();
    library_files(&analysis_src().join("collision"), &mut files);
    let modules = [vec!["accuracy".to_string()]];
    for f in &files {
        assert!(
            uses(f, &modules).is_empty(),
            "{} uses accuracy: the collision layers are below it",
            f.display()
        );
    }
}

/// The core is what hosts load: none of its code names the packages built
/// on it, its package has no CLI feature and none of the CLI's or the
/// analysis's dependencies, and it has no binary.
#[test]
fn the_core_carries_neither_the_analysis_nor_the_cli() {
    let mut files = Vec::new();
    library_files(&core_src(), &mut files);
    for f in &files {
        let text = strip_comments(&fs::read_to_string(f).unwrap());
        assert!(
            !text.contains("demcontact_analysis"),
            "{} names the analysis package",
            f.display()
        );
    }
    let lib = fs::read_to_string(core_src().join("lib.rs")).unwrap();
    for m in ["collision", "accuracy", "stability", "scene", "cli"] {
        assert!(!lib.contains(&format!("mod {m};")), "src/lib.rs declares mod {m}");
    }
    assert!(!core_src().join("main.rs").exists(), "the core has no binary");
    let manifest = fs::read_to_string(Path::new(ROOT).join("Cargo.toml")).unwrap();
    let deps = |section: &str| -> Vec<String> {
        let Some(at) = manifest.find(&format!("\n[{section}]\n")) else {
            return Vec::new();
        };
        let body = &manifest[at + section.len() + 4..];
        let body = &body[..body.find("\n[").unwrap_or(body.len())];
        body.lines()
            .filter(|l| !l.trim_start().starts_with('#'))
            .filter_map(|l| l.split_once('=').map(|(k, _)| k.trim().to_string()))
            .collect()
    };
    for dep in deps("dependencies") {
        assert!(
            ["nalgebra", "serde"].contains(&dep.as_str()),
            "the core depends on {dep}: hosts load what it depends on"
        );
    }
    assert!(
        !deps("features").contains(&"cli".to_string()),
        "the core has a cli feature"
    );
}

/// tests/ holds the test sources of every package: each tests/NAME.rs is a
/// [[test]] target (path = "tests/NAME.rs" or "../tests/NAME.rs") of exactly
/// one package, so none is left out of the suite.
#[test]
fn every_test_source_is_a_target_of_one_package() {
    let manifests = [
        "Cargo.toml",
        "analysis/Cargo.toml",
        "cli/Cargo.toml",
        "liggghts-plugin/Cargo.toml",
        "yade-plugin/Cargo.toml",
        "lammps-plugin/Cargo.toml",
    ];
    let texts: Vec<(&str, String)> = manifests
        .iter()
        .filter_map(|m| fs::read_to_string(Path::new(ROOT).join(m)).ok().map(|t| (*m, t)))
        .collect();
    let mut n = 0;
    for e in fs::read_dir(Path::new(ROOT).join("tests")).unwrap() {
        let p = e.unwrap().path();
        if !p.extension().is_some_and(|x| x == "rs") {
            continue;
        }
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        let owners: Vec<&str> = texts
            .iter()
            .filter(|(m, t)| {
                let path = if *m == "Cargo.toml" {
                    format!("tests/{name}")
                } else {
                    format!("../tests/{name}")
                };
                t.contains(&format!("path = \"{path}\""))
            })
            .map(|(m, _)| *m)
            .collect();
        assert_eq!(
            owners.len(),
            1,
            "tests/{name} is a [[test]] of {owners:?}, not of exactly one package"
        );
        n += 1;
    }
    assert!(n > 40, "only {n} test sources found");
}

#[test]
fn the_scan_sees_a_use_against_the_layers() {
    // A check that could not fail would prove nothing: the scan finds
    // law.rs's use of calibration, and with the two layers swapped it is
    // against them.
    let mut layers = layers();
    let modules = [vec!["law".to_string()], vec!["calibration".to_string()]];
    let used = uses(&Path::new(ROOT).join("src/law.rs"), &modules);
    assert!(used.contains(&vec!["calibration".to_string()]), "{used:?}");
    let (c, l) = (
        layers
            .iter()
            .position(|x| x.contains(&"calibration".to_string()))
            .unwrap(),
        layers.iter().position(|x| x.contains(&"law".to_string())).unwrap(),
    );
    layers.swap(c, l);
    let (lc, _) = layer_of(&modules[1], &layers).unwrap();
    let (ll, _) = layer_of(&modules[0], &layers).unwrap();
    assert!(lc > ll);
    // and in the analysis: fixed_step's use of the dt advisor is seen, and
    // is against the layers once the advisor is listed above fixed_step
    let fixed = analysis_src().join("collision/fixed_step.rs");
    let modules = [
        vec!["collision".to_string(), "fixed_step".to_string()],
        vec!["collision".to_string(), "dt_advice".to_string()],
    ];
    let used = uses(&fixed, &modules);
    assert!(used.contains(&modules[1]), "{used:?}");
    let mut layers = analysis_layers();
    let a = layers
        .iter()
        .position(|x| x.contains(&"collision/dt_advice".to_string()))
        .unwrap();
    let f = layers
        .iter()
        .position(|x| x.contains(&"collision/fixed_step".to_string()))
        .unwrap();
    layers.swap(a, f);
    assert!(layer_of(&modules[1], &layers).unwrap().0 > layer_of(&modules[0], &layers).unwrap().0);
}

#[test]
fn every_name_on_the_path_of_a_contact_exists() {
    let text = architecture();
    let section = &text[text.find("## One contact, from a host to the core and back").unwrap()..];
    let mut checked = 0;
    for quoted in section.split('`').skip(1).step_by(2) {
        let Some((file, name)) = quoted.split_once(':') else {
            continue;
        };
        if !(file.ends_with(".rs") || file.ends_with(".h") || file.ends_with(".hpp") || file.ends_with(".cpp")) {
            continue;
        }
        let source = fs::read_to_string(Path::new(ROOT).join(file))
            .unwrap_or_else(|e| panic!("ARCHITECTURE.md cites {file}: {e}"));
        for part in name.split("::").filter(|p| !p.is_empty()) {
            let found = source.match_indices(part).any(|(i, _)| {
                let before = source[..i].chars().next_back();
                let after = source[i + part.len()..].chars().next();
                let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
                !word(before) && !word(after)
            });
            assert!(found, "ARCHITECTURE.md cites `{quoted}`, but {file} has no `{part}`");
        }
        checked += 1;
    }
    assert!(checked >= 25, "only {checked} file:name citations found");
}

/// Every export of the C ABI goes through the one boundary macro
/// (`export!` in src/ffi/mod.rs, with its panic guard): no file of src/
/// other than the macro's writes `#[no_mangle]`, and every `export!` item
/// has one of the macro's arms (guarded, total, hot).
#[test]
fn every_c_export_passes_the_boundary_macro() {
    let mut files = Vec::new();
    library_files(&core_src(), &mut files);
    // the analysis exports nothing: hosts do not load it
    library_files(&analysis_src(), &mut files);
    let mut exports = 0;
    for f in &files {
        let text = strip_comments(&fs::read_to_string(f).unwrap());
        let rel = f.strip_prefix(ROOT).unwrap().display().to_string();
        if rel != "src/ffi/mod.rs" {
            assert!(
                !text.contains("no_mangle"),
                "{rel}: #[no_mangle] outside export! (src/ffi/mod.rs)"
            );
            assert!(
                !text.contains("pub unsafe extern \"C\" fn") && !text.contains("pub extern \"C\" fn"),
                "{rel}: a public extern \"C\" fn outside export!"
            );
        }
        for (at, _) in text.match_indices("export! {") {
            let mut item = text[at + 9..].trim_start();
            // attributes (doc comments are stripped) before the arm's word
            while item.starts_with("#[") {
                let mut depth = 0;
                let end = item
                    .char_indices()
                    .find(|&(_, c)| {
                        depth += i32::from(c == '[') - i32::from(c == ']');
                        c == ']' && depth == 0
                    })
                    .map_or(item.len(), |(k, _)| k + 1);
                item = item[end..].trim_start();
            }
            let word = item.split_whitespace().next().unwrap_or("");
            assert!(
                ["guarded", "total", "hot"].contains(&word),
                "{rel}: an export! item starts with {word:?}, not an arm of the macro"
            );
            exports += 1;
        }
    }
    // the header check (tests/header.rs) matches the exports with the
    // header; here: the items written out are many, not none found
    assert!(exports > 20, "{exports} export! items found");
}
