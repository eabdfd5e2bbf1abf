//! The Ip2's attributes are the core's parameter table: every row with a
//! YADE name and law or pair scope (`demcontact::parameter::TABLE`) is an
//! attribute of `Ip2_FrictMat_FrictMat_DemContactPhys` under that name,
//! documented by the row's meaning, taking each of its names (a name row) or
//! a number inside its range and a MatchMaker (a number row), read back and
//! kept by O.save/O.load, and refusing a value outside the range with the
//! core's words (tests/yade/table.py sets them from Python).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use demcontact::parameter::{choices, Host, Quantity, Scope, TABLE};
use serde_json::{json, Value};

/// The rows the Ip2 offers, with values inside and outside each range.
fn rows() -> Vec<Value> {
    let mut out = Vec::new();
    for row in TABLE.iter() {
        let Some(yade) = row.host_name(Host::Yade) else {
            continue;
        };
        if !matches!(row.scope, Scope::Law | Scope::Pair) {
            continue;
        }
        if row.quantity == Quantity::Name {
            let names = choices(row.choices);
            out.push(
                json!({"yade": yade, "core": row.name, "meaning": row.meaning, "kind": "name",
                            "valid": names, "invalid": ["no_such_name"], "allowed": names.join(", ")}),
            );
            continue;
        }
        let r = row.range;
        let mut valid: Vec<f64> = [0.5, 1.0, 2.0].into_iter().filter(|x| r.contains(*x)).take(1).collect();
        if r.high_closed && r.high.is_finite() && valid.first() != Some(&r.high) {
            valid.push(r.high);
        }
        assert!(!valid.is_empty(), "{}: no test value in {}", row.name, r);
        let mut invalid = Vec::new();
        if r.low.is_finite() {
            invalid.push(r.low - 1.0);
        }
        if r.high.is_finite() {
            invalid.push(r.high + 1.0);
        }
        out.push(
            json!({"yade": yade, "core": row.name, "meaning": row.meaning, "kind": "number",
                        "valid": valid, "invalid": invalid, "allowed": r.to_string()}),
        );
    }
    out
}

#[test]
fn yade_ip2_attributes_are_the_core_table() {
    let rows = rows();
    // the table has law and pair rows YADE names: names and numbers
    assert!(rows.iter().any(|r| r["kind"] == "name") && rows.iter().any(|r| r["kind"] == "number"));
    let dir = common::scratch("table");
    let input = dir.join("rows.json");
    let output = dir.join("results.json");
    std::fs::write(&input, serde_json::to_string(&rows).unwrap()).unwrap();
    common::run_yade(
        &dir,
        1,
        "table.py",
        &[input.to_str().unwrap(), output.to_str().unwrap()],
    );
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&output).unwrap()).unwrap();
    for row in &rows {
        let key = row["yade"].as_str().unwrap();
        let c = &r[key];
        assert_eq!(c["has"], true, "{key}: no attribute");
        let meaning = row["meaning"].as_str().unwrap();
        assert!(
            c["doc"].as_str().unwrap().contains(meaning),
            "{key}: docstring {} lacks {meaning:?}",
            c["doc"]
        );
        for s in c["valid"].as_array().unwrap() {
            assert!(s["raised"].is_null(), "{key}: {s}");
            assert_eq!(s["value"], s["given"], "{key}: read back");
            assert!(s["loaded"]["raised"].is_null(), "{key}: O.load: {s}");
            assert_eq!(s["loaded"]["value"], s["given"], "{key}: after O.save/O.load");
        }
        for b in c["invalid"].as_array().unwrap() {
            assert_eq!(b["raised"], "ValueError", "{key}: {b}");
            let msg = b["message"].as_str().unwrap();
            let attribute = format!("Ip2_FrictMat_FrictMat_DemContactPhys.{key} = ");
            let allowed = format!(
                "allowed {} {}",
                if row["kind"] == "name" { "names" } else { "range" },
                row["allowed"].as_str().unwrap()
            );
            assert!(
                msg.contains(&attribute) && msg.contains("is invalid") && msg.contains(&allowed),
                "{key}: {msg:?} lacks {attribute:?} or {allowed:?}"
            );
            assert_eq!(b["kept"], true, "{key}: a refused value changed the attribute: {b}");
        }
    }
}
