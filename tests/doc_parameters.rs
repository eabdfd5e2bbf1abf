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
            "docs/{doc} vs demcontact parameters --host {host}"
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
