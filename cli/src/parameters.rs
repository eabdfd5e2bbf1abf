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

pub fn run(a: &ParametersArgs) -> String {
    let host = match a.host.as_str() {
        "liggghts" => Host::Liggghts,
        "yade" => Host::Yade,
        "lammps" => Host::Lammps,
        _ => Host::Core,
    };
    table(host)
}
