//! Two of the examples Debian's yade ships, with the smallest change a user
//! makes (the two functors), run by the examples suite
//! (tests/examples/yade/run.py, the subset of `scripts/host-examples.sh yade`
//! that fits the test suite's time): the installed script is modified at run
//! time, run with its own law and with demcontact, and checked.
//!
//! - simple-scene/2SpheresNormVisc.py plots `I.phys.Fn` and `I.phys.Fv`
//!   (ViscElPhys's spring and dashpot parts of the normal force): with
//!   demcontact they are there, and equal the closed form of the linear law
//!   from the contact time, k δ and q δ' with k = m* (τ/t_c)², q = 2a m* τ/t_c
//!   (a from en for the force criterion, τ = 2 h(a); docs/physics.md),
//!   computed here from the script's own record of δ and δ';
//! - ViscElMatchMaker.py gives en, et and frictAngle per material pair as
//!   MatchMakers on ViscElMat materials: each interaction has exactly its
//!   pair's values, and rebounds with its pair's en.
//!
//! Needs `cargo test -p demcontact-yade` (YADE 2023.02a and its examples installed).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use serde_json::Value;
use std::process::Command;

fn run_examples(only: &str) -> Value {
    common::plugin_library();
    let dir = common::scratch(&format!("examples-{only}"));
    let json = dir.join("results.json");
    let out = Command::new("python3")
        .arg(common::workspace::root().join("tests/examples/yade/run.py"))
        .arg(env!("CARGO_BIN_EXE_demcontact-yade"))
        .arg(&dir)
        .args(["--only", only, "--json"])
        .arg(&json)
        .output()
        .expect("python3 not found");
    let stdout = String::from_utf8_lossy(&out.stdout);
    eprintln!("{stdout}");
    assert!(
        out.status.success(),
        "examples {only} failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap()
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no {k} in {v}"))
}

/// h(a) of the linear law's force criterion (docs/physics.md): e_f =
/// exp(−2a h(a)), contact time 2 h(a) t0.
fn h(a: f64) -> f64 {
    if a < 1.0 {
        a.acos() / (1.0 - a * a).sqrt()
    } else if a > 1.0 {
        a.acosh() / (a * a - 1.0).sqrt()
    } else {
        1.0
    }
}

/// a of e under the force criterion, by bisection (2a h(a) increases).
fn a_of(e: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 100.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if 2.0 * mid * h(mid) < -e.ln() {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn yade_examples_read_fn_fv_and_take_matchmakers() {
    let results = run_examples("2spheres,viscelmm");
    let r = results.as_array().unwrap();
    assert_eq!(r.len(), 2);

    // --- 2SpheresNormVisc: Fn, Fv of the script's own plot data
    let d = &r[0]["demcontact"];
    let plot = &d["plot"];
    let (dt, tc, en, m) = (f(d, "dt"), f(d, "tc"), f(d, "en"), f(d, "mass"));
    // sphere 2 on a fixed sphere: m* = its mass; the law's defaults: force criterion
    let a = a_of(en);
    let w0 = 2.0 * h(a) / tc;
    let (k, q) = (m * w0 * w0, 2.0 * a * m * w0);
    let col = |name: &str| -> Vec<f64> {
        plot[name]
            .as_array()
            .unwrap_or_else(|| panic!("no {name} in the plot data"))
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    let (fnv, fvv, delta, ddot) = (col("Fn"), col("Fv"), col("delta"), col("deltaDot"));
    let peak = fnv.iter().cloned().fold(0.0, f64::max);
    let mut engaged = 0;
    for i in 0..fnv.len() {
        // recorded after the step: delta = gap after it, deltaDot = the
        // velocity that moved it there, so the law's overlap was
        // −delta + deltaDot dt, and its overlap rate the velocity before the
        // step, −(deltaDot − dt (F_n/m − g)) with F_n = max(0, Fn + Fv)
        let x = -delta[i] + ddot[i] * dt;
        let fnorm = (fnv[i] + fvv[i]).max(0.0);
        let rate = -(ddot[i] - dt * (fnorm / m - 9.81));
        if x <= 0.0 {
            continue;
        }
        engaged += 1;
        assert!(
            (fnv[i] - k * x).abs() <= 1e-9 * peak,
            "sample {i}: Fn {} vs k delta {}",
            fnv[i],
            k * x
        );
        assert!(
            (fvv[i] - q * rate).abs() <= 1e-9 * peak,
            "sample {i}: Fv {} vs q rate {}",
            fvv[i],
            q * rate
        );
    }
    // the contact lasts tc = 5000 steps, sampled every 100: the plot is not empty
    assert!(engaged >= 45, "{engaged} samples in contact");
    assert!(
        peak > 0.0 && fvv.iter().any(|&x| x < 0.0),
        "Fn {peak}, Fv never negative"
    );

    // --- ViscElMatchMaker: each pair's MatchMaker values, exactly
    let pairs = &r[1]["demcontact"]["pairs"];
    for (key, value) in [("0-1", 0.9), ("2-3", 0.5), ("4-5", 0.1)] {
        let p = &pairs[key];
        assert_eq!(f(p, "en"), value, "en of {key}");
        assert_eq!(f(p, "et"), value, "et of {key}");
        assert_eq!(f(p, "tc"), 1e-3, "tc of {key}");
    }
    // tan of the MatchMaker's angle (YADE's C++ tan and Rust's may differ in
    // the last bit; the run's own check compares with the built-in Ip2 exactly)
    for (key, angle) in [("0-1", 0.1f64), ("2-3", 0.2), ("4-5", 0.3)] {
        let mu = f(&pairs[key], "tangensOfFrictionAngle");
        assert!(
            (mu - angle.tan()).abs() <= 4.0 * f64::EPSILON * mu,
            "friction of {key}: {mu}"
        );
    }
}
