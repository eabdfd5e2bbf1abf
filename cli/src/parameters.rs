//! `demcontact parameters --host H`: the core's parameter table
//! (src/parameter/table.rs) in a host's names, as the Markdown table its doc
//! carries (docs/lammps.md, docs/liggghts.md, docs/yade.md; tests/doc_parameters.rs
//! keeps them equal).

use super::args::ParametersArgs;
use demcontact::parameter::words::Dialect;
use demcontact::parameter::{Host, Scope};

/// The table of every parameter a law, a pair and a body take, in `host`'s
/// names.
pub fn table(host: Host) -> String {
    Dialect::of_host(host).markdown_table(&[Scope::Law, Scope::Pair, Scope::Body])
}

/// The host docs that carry a parameter table, with their host.
pub const DOCS: [(&str, Host); 3] = [
    ("lammps.md", Host::Lammps),
    ("liggghts.md", Host::Liggghts),
    ("yade.md", Host::Yade),
];

/// `text` with the table between the markers of `host` replaced by `table`.
pub fn with_table(text: &str, host: Host, table: &str) -> Result<String, String> {
    let open = format!("<!-- parameters --host {} -->\n", host.name());
    let start = text.find(&open).ok_or_else(|| format!("no {open:?} marker"))? + open.len();
    let end = start
        + text[start..]
            .find("<!-- /parameters -->")
            .ok_or_else(|| "no closing <!-- /parameters --> marker".to_string())?;
    Ok(format!("{}{}{}", &text[..start], table, &text[end..]))
}

/// Rewrites the parameter table of every host doc in `dir`.
fn write_docs(dir: &std::path::Path) -> Result<String, String> {
    let mut said = String::new();
    for (doc, host) in DOCS {
        let path = dir.join(doc);
        let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let new = with_table(&text, host, &table(host)).map_err(|e| format!("{}: {e}", path.display()))?;
        let changed = new != text;
        if changed {
            std::fs::write(&path, new).map_err(|e| format!("{}: {e}", path.display()))?;
        }
        said += &format!(
            "{}: {}\n",
            path.display(),
            if changed { "updated" } else { "unchanged" }
        );
    }
    Ok(said)
}

pub fn run(a: &ParametersArgs) -> Result<String, String> {
    if let Some(dir) = &a.write_docs {
        return write_docs(dir);
    }
    let host = match a.host.as_str() {
        "liggghts" => Host::Liggghts,
        "yade" => Host::Yade,
        "lammps" => Host::Lammps,
        _ => Host::Core,
    };
    Ok(table(host))
}
