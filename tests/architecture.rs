//! ARCHITECTURE.md against the code: the layers it lists are the ones the
//! `use` lines of src/ obey, every file of src/ is in a layer, and every
//! `file:name` it cites on the path of a contact exists (a renamed function
//! fails here until the map follows).

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn architecture() -> String {
    fs::read_to_string(Path::new(ROOT).join("ARCHITECTURE.md")).unwrap()
}

/// The ```layers block: module paths (relative to src/, without .rs or
/// /mod.rs), lower index = lower layer (used by those after it).
fn layers() -> Vec<Vec<String>> {
    let text = architecture();
    let start = text.find("```layers\n").expect("ARCHITECTURE.md has a ```layers block") + 10;
    let end = start + text[start..].find("```").unwrap();
    text[start..end]
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(str::to_string).collect())
        .collect()
}

/// Every .rs file under src/ of the library (not the binary: main.rs, cli/).
fn library_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            if !p.ends_with("cli") {
                library_files(&p, out);
            }
        } else if p.extension().is_some_and(|x| x == "rs") && !p.ends_with("main.rs") && !p.ends_with("lib.rs") {
            out.push(p);
        }
    }
}

/// Module path of a file: `model/hertz`, `model` for model/mod.rs.
fn module_of(file: &Path) -> Vec<String> {
    let rel = file.strip_prefix(Path::new(ROOT).join("src")).unwrap();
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
    let is_mod = file.ends_with("mod.rs");
    let mut paths: Vec<Vec<String>> = Vec::new();
    let ident = |s: &str| {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect::<String>()
    };
    for (prefix, base) in [
        ("crate::", Vec::new()),
        ("super::", {
            let mut b = here.clone();
            if !is_mod {
                b.pop();
            }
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

#[test]
fn the_core_uses_only_its_own_layer_and_those_below() {
    let layers = layers();
    let mut files = Vec::new();
    library_files(&Path::new(ROOT).join("src"), &mut files);
    files.sort();
    let modules: Vec<Vec<String>> = files.iter().map(|f| module_of(f)).collect();
    let mut edges = 0;
    let mut wrong: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for f in &files {
        let m = module_of(f);
        let (lf, ef) =
            layer_of(&m, &layers).unwrap_or_else(|| panic!("{} is in no layer of ARCHITECTURE.md", m.join("/")));
        for u in uses(f, &modules) {
            let (lu, eu) = layer_of(&u, &layers).unwrap_or_else(|| panic!("{} is in no layer", u.join("/")));
            edges += 1;
            if lu > lf {
                wrong
                    .entry(format!("{} (layer {ef})", m.join("/")))
                    .or_default()
                    .push(format!("{} (layer {eu})", u.join("/")));
            }
        }
    }
    assert!(edges > 40, "only {edges} uses found: the scan is broken");
    assert!(
        wrong.is_empty(),
        "uses against the layers of ARCHITECTURE.md: {wrong:#?}"
    );
    // the binary is not part of the library
    let lib = fs::read_to_string(Path::new(ROOT).join("src/lib.rs")).unwrap();
    assert!(!lib.contains("mod cli"), "src/lib.rs must not contain the CLI");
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
    library_files(&Path::new(ROOT).join("src"), &mut files);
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
