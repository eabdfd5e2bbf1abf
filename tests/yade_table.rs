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

/// A pair's own E* and G* (the core's effective_modulus and
/// effective_shear_modulus rows, where the table has them), set on the Ip2
/// by their YADE names: the interaction's pair takes them instead of the mix
/// of the materials' E and nu, and the Hertz spring force at the same
/// overlap scales with E* (F_s = 4/3 E* sqrt(R*) delta^(3/2),
/// docs/physics.md): its ratio to the mixed pair's is the ratio of the E*.
#[test]
fn yade_pair_moduli_rows_act() {
    use demcontact::parameter::Parameter;
    let (Some(e), Some(g)) = (
        Parameter::from_name("effective_modulus"),
        Parameter::from_name("effective_shear_modulus"),
    ) else {
        return; // the table has no such rows
    };
    let (e_name, g_name) = (
        e.info().host_name(Host::Yade).unwrap(),
        g.info().host_name(Host::Yade).unwrap(),
    );
    let dir = common::scratch("pair_row");
    let out = dir.join("results.json");
    common::run_yade(
        &dir,
        1,
        "pair_row.py",
        &[out.to_str().unwrap(), e_name, "2e6", g_name, "7e5"],
    );
    let r: Value = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let (m, c) = (&r["mixed"], &r["given"]);
    let f = |v: &Value, k: &str| v[k].as_f64().unwrap();
    assert_eq!(f(c, "effectiveYoung"), 2e6, "{c}");
    assert_eq!(f(c, "effectiveShear"), 7e5, "{c}");
    // E* of two equal materials: E / (2 (1 - nu^2))
    let mixed = 5e6 / (2.0 * (1.0 - 0.45 * 0.45));
    assert!((f(m, "effectiveYoung") - mixed).abs() <= 1e-12 * mixed, "{m}");
    assert_eq!(f(m, "overlap"), f(c, "overlap"));
    let ratio = f(c, "Fn") / f(m, "Fn");
    assert!(
        (ratio - 2e6 / mixed).abs() <= 1e-12,
        "Fn ratio {ratio} against {}",
        2e6 / mixed
    );
}
