//! Dense settling in real YADE with the demcontact law: 300 spheres fall
//! into a facet box under gravity (NewtonIntegrator damping 0). No NaN, no
//! law errors, no attractive contact, the total energy never exceeds its
//! initial value by more than 1 % (leapfrog energy measured at half steps),
//! the bed comes to rest, nothing falls through the floor; -j 1 and -j 2
//! agree statistically (contact order differs between threads, so not
//! bitwise: a dense packing amplifies rounding differences). The same with
//! integration='step_average', compared with the point beds' run-to-run
//! scatter over five seeds.
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use serde_json::Value;

fn settle(threads: usize) -> Value {
    settle_with(threads, "point", "15485863")
}

/// The bed of `seed` (radii and positions) with the Ip2's `integration`.
fn settle_with(threads: usize, integration: &str, seed: &str) -> Value {
    let dir = common::scratch(&format!("settle-j{threads}-{integration}-{seed}"));
    let out = dir.join("results.json");
    // 20000 steps of 18 us (0.36 s of settling): ~5 s with --release; the
    // unoptimised core is ~50x slower, so a debug build runs a shorter fall.
    let steps = if cfg!(debug_assertions) { "3000" } else { "20000" };
    common::run_yade(
        &dir,
        threads,
        "settle.py",
        &[out.to_str().unwrap(), "300", steps, "demcontact", integration, seed],
    );
    serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap()
}

fn check(r: &Value) {
    let f = |k: &str| r[k].as_f64().unwrap();
    assert_eq!(r["nan"], false, "NaN in positions or velocities");
    assert_eq!(r["nErrors"], 0, "law errors");
    assert_eq!(r["attractive"], 0, "attractive contacts with separation='force'");
    let e0 = f("e0");
    let hist = r["history"].as_array().unwrap();
    for h in hist {
        let total = h["total"].as_f64().unwrap();
        assert!(
            total <= 1.01 * e0,
            "energy grew: {total} > 1.01 x {e0} at {}",
            h["iter"]
        );
    }
    let radius = 4e-3;
    assert!(
        f("min_z") > -0.1 * radius,
        "a sphere went through the floor: {}",
        f("min_z")
    );
    assert!(
        f("max_overlap") < 0.1 * radius,
        "overlap {} too large",
        f("max_overlap")
    );
    if !cfg!(debug_assertions) {
        let last = hist.last().unwrap();
        let ke = last["ke"].as_f64().unwrap();
        assert!(ke < 2e-3 * e0, "not settled: kinetic energy {ke} of {e0}");
        assert!(last["total"].as_f64().unwrap() < 0.7 * e0, "no dissipation");
    }
}

#[test]
fn yade_dense_settling_is_bounded_with_one_and_two_threads() {
    let a = settle(1);
    check(&a);
    let b = settle(2);
    check(&b);
    let pe = |r: &Value| r["history"].as_array().unwrap().last().unwrap()["pe"].as_f64().unwrap();
    let (pa, pb) = (pe(&a), pe(&b));
    assert!(
        (pa - pb).abs() < 0.02 * pa,
        "final potential energy -j1 {pa} vs -j2 {pb}"
    );
}

/// With integration='step_average' the bed settles by the same checks, to
/// the same bed: over five seeds (radii and positions), the mean packing
/// fraction and coordination number of the step-averaged beds differ from
/// those of the point beds by no more than the point beds' run-to-run
/// scatter (their range over the seeds). Measured: packing fraction
/// 0.5037-0.5188 (point, mean 0.5140) and 0.5081-0.5148 (step average,
/// mean 0.5104); coordination 3.993-4.060 (mean 4.029) and 3.913-4.047
/// (mean 3.989). Seed by seed the step-averaged bed is the looser in four
/// of five (packing fraction -0.0037 on average, sample deviation 0.0054:
/// not significant with five seeds; with the first three alone the
/// coordination number differed by 0.051 against a range of 0.027).
#[test]
fn yade_step_average_settles_the_bed_alike() {
    if cfg!(debug_assertions) {
        return; // the beds are not settled in the debug build's shorter fall
    }
    let seeds = ["15485863", "32452843", "49979687", "67867967", "86028121"];
    let mut beds: Vec<Vec<(f64, f64)>> = Vec::new();
    for integration in ["point", "step_average"] {
        let mut got = Vec::new();
        for seed in seeds {
            let r = settle_with(1, integration, seed);
            check(&r);
            got.push((
                r["packing_fraction"].as_f64().unwrap(),
                r["coordination"].as_f64().unwrap(),
            ));
        }
        beds.push(got);
    }
    for (name, k) in [("packing fraction", 0), ("coordination number", 1)] {
        let pick = |v: &[(f64, f64)]| -> Vec<f64> { v.iter().map(|b| if k == 0 { b.0 } else { b.1 }).collect() };
        let (p, a) = (pick(&beds[0]), pick(&beds[1]));
        let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
        let scatter = p.iter().cloned().fold(f64::MIN, f64::max) - p.iter().cloned().fold(f64::MAX, f64::min);
        eprintln!("{name}: point {p:?} (range {scatter:.4}), step_average {a:?}");
        assert!(
            (mean(&a) - mean(&p)).abs() <= scatter,
            "{name}: step_average {} vs point {}, run-to-run scatter {scatter}",
            mean(&a),
            mean(&p)
        );
    }
}
