//! Each host doc's parameter table is the core's table in that host's names
//! (`demcontact parameters --host H`, from src/parameter/table.rs): a row
//! added, renamed or re-ranged in the table fails here until the doc
//! follows. The table sits between `<!-- parameters --host H -->` and
//! `<!-- /parameters -->`.

use std::process::Command;

fn generated(host: &str) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_demcontact"))
        .args(["parameters", "--host", host])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

fn in_doc(doc: &str, host: &str) -> String {
    let text = std::fs::read_to_string(format!("{}/../docs/{doc}", env!("CARGO_MANIFEST_DIR"))).unwrap(); // cli/../docs
    let open = format!("<!-- parameters --host {host} -->\n");
    let start = text.find(&open).unwrap_or_else(|| panic!("docs/{doc} has no {open:?}")) + open.len();
    let end = start + text[start..].find("<!-- /parameters -->").expect("the closing marker");
    text[start..end].to_string()
}

#[test]
fn every_host_doc_carries_the_cores_parameter_table() {
    for (doc, host) in [
        ("lammps.md", "lammps"),
        ("liggghts.md", "liggghts"),
        ("yade.md", "yade"),
    ] {
        let table = generated(host);
        assert!(table.lines().count() > 5, "{host}: {table}");
        assert_eq!(
            in_doc(doc, host).trim(),
            table.trim(),
            "docs/{doc} vs demcontact parameters --host {host} (rewrite the docs' tables with `cargo run --release -- parameters --write-docs docs`)"
        );
    }
}

/// The table speaks each host's own names: LAMMPS's deck keywords, YADE's
/// attributes, LIGGGHTS's property names.
#[test]
fn the_tables_use_each_hosts_names() {
    let lammps = generated("lammps");
    assert!(
        lammps.contains("| `stiffness` |") && lammps.contains("| `youngs_modulus` |"),
        "{lammps}"
    );
    let yade = generated("yade");
    assert!(yade.contains("| `kn` |") && yade.contains("| `tc` |"), "{yade}");
    let liggghts = generated("liggghts");
    assert!(
        liggghts.contains("| `coefficientRestitution` |") && liggghts.contains("| `youngsModulus` |"),
        "{liggghts}"
    );
}

/// `parameters --write-docs DIR` rewrites each doc's table from the core's
/// and nothing else: a copy of the docs whose tables are stale comes back
/// equal to the repository's, and a second run changes nothing.
#[test]
fn write_docs_restores_each_docs_table_and_leaves_the_rest() {
    let dir = std::env::temp_dir().join(format!("demcontact-doc-parameters-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let docs = format!("{}/../docs", env!("CARGO_MANIFEST_DIR"));
    let mut originals = Vec::new();
    for (doc, host) in [
        ("lammps.md", "lammps"),
        ("liggghts.md", "liggghts"),
        ("yade.md", "yade"),
    ] {
        let text = std::fs::read_to_string(format!("{docs}/{doc}")).unwrap();
        let stale = text.replace(&in_doc(doc, host), "| a stale table |\n");
        assert_ne!(stale, text);
        std::fs::write(dir.join(doc), stale).unwrap();
        originals.push((doc, text));
    }
    let run = || {
        let out = Command::new(env!("CARGO_BIN_EXE_demcontact"))
            .args(["parameters", "--write-docs"])
            .arg(&dir)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        String::from_utf8(out.stdout).unwrap()
    };
    let first = run();
    assert_eq!(first.matches("updated").count(), 3, "{first}");
    for (doc, text) in &originals {
        assert_eq!(&std::fs::read_to_string(dir.join(doc)).unwrap(), text, "{doc}");
    }
    let second = run();
    assert_eq!(second.matches("unchanged").count(), 3, "{second}");
    std::fs::remove_dir_all(&dir).unwrap();
}
