//! Dense cases in the real LIGGGHTS with `model demcontact`: a sphere
//! squeezed between two others, and 288 spheres settling in a walled box
//! (the benchmark deck at small scale), each with `integration point` and
//! `step_average` (the bed's packing fraction and coordination number
//! compared with the run-to-run scatter). No NaN, no lost atoms, no sphere
//! pushed through another or through the floor, and the mechanical energy
//! never exceeds its initial value (the law is dissipative: kinetic +
//! potential energy can only fall, up to the leapfrog's bounded O(dt²)
//! energy error of the contacts in progress).
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{deck, run, scratch, text, Host};

/// The `ENERGY ...` lines of a run: numbers after the tag.
fn energy_lines(out: &str) -> Vec<Vec<f64>> {
    out.lines()
        .filter(|l| l.starts_with("ENERGY "))
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|w| w.parse::<f64>().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

fn run_deck(name: &str, vars: &[(&str, &str)]) -> Vec<Vec<f64>> {
    let dir = scratch(name);
    let v: Vec<(&str, String)> = vars.iter().map(|(k, v)| (*k, v.to_string())).collect();
    let out = run(Host::Launcher, &dir, &deck(name), &v);
    let t = text(&out);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(out.status.success() && !t.contains("ERROR"), "{name}:\n{t}");
    let rows = energy_lines(&t);
    assert!(rows.len() > 10, "{name}: no energy output:\n{t}");
    for r in &rows {
        assert!(r.iter().all(|x| x.is_finite()), "{name}: non-finite value in {r:?}");
    }
    rows
}

#[test]
fn a_sphere_squeezed_between_two_others() {
    for model in [
        "demcontact tangential history",
        "demcontact tangential history separation overlap",
        "demcontact tangential history law linear stiffness 2e4",
        "demcontact tangential history integration step_average",
        "demcontact tangential history law linear stiffness 2e4 integration step_average",
    ] {
        // columns: step, ke, rke, x2-x1, x3-x2 (2R = 0.01 m)
        let rows = run_deck(
            "squeeze.in",
            &[("model", model), ("v", "1.0"), ("dt", "1e-6"), ("steps", "6000")],
        );
        let e0 = rows[0][1] + rows[0][2];
        for r in &rows {
            let e = r[1] + r[2];
            // kinetic energy (translation + rotation) never above the start
            assert!(e <= e0 * (1.0 + 1e-9), "{model}: energy {e} > {e0} at step {}", r[0]);
            // overlaps stay small: no sphere is pushed through another
            assert!(r[3] > 0.0095 && r[4] > 0.0095, "{model}: overlap > 5 % of 2R: {r:?}");
        }
        let last = rows.last().unwrap();
        // all three apart again, energy dissipated but not all of it
        assert!(
            last[3] > 0.01 && last[4] > 0.01,
            "{model}: still in contact at the end: {last:?}"
        );
        let e1 = last[1] + last[2];
        assert!(e1 < 0.9 * e0 && e1 > 0.0, "{model}: e0 {e0}, e1 {e1}");
    }
}

/// What settle_small.in prints at the end: (centre-of-mass height [m],
/// sphere-sphere contacts counted at both spheres).
fn packing(out: &str) -> (f64, f64) {
    let line = out
        .lines()
        .rfind(|l| l.starts_with("PACKING "))
        .unwrap_or_else(|| panic!("no PACKING line:\n{out}"));
    let w: Vec<f64> = line.split_whitespace().skip(2).map(|w| w.parse().unwrap()).collect();
    (w[0], w[1])
}

/// The settle_small.in bed with `opts` (model options) from the random
/// displacement of `seed`: its energy rows and the (packing fraction,
/// coordination number) at the end.
fn settle(opts: &str, seed: &str) -> (Vec<Vec<f64>>, (f64, f64)) {
    let model = format!("demcontact tangential history {opts}");
    let dir = scratch(&format!("settle-{seed}-{}", opts.replace(' ', "-")));
    let v: Vec<(&str, String)> = vec![
        ("model", model.clone()),
        ("wallopts", opts.to_string()),
        ("steps", "12000".into()),
        ("seed", seed.into()),
    ];
    let out = run(Host::Launcher, &dir, &deck("settle_small.in"), &v);
    let t = text(&out);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(out.status.success() && !t.contains("ERROR"), "{model}:\n{t}");
    let rows = energy_lines(&t);
    assert!(rows.len() > 10, "{model}: no energy output:\n{t}");
    // 288 spheres d = 4 mm in the 24.6 mm square box: packing fraction
    // N V / (A H) with the bed's height H = 2 z_cm (uniform density from 0
    // to H); coordination number 2 (contacts) / N
    let (zcm, contacts) = packing(&t);
    let (n, r, side) = (288.0, 0.002, 0.0246);
    let phi = n * 4.0 / 3.0 * std::f64::consts::PI * r * r * r / (side * side * 2.0 * zcm);
    (rows, (phi, contacts / n))
}

/// The energy checks of a settling bed.
fn check_settling(label: &str, rows: &[Vec<f64>]) {
    let total = |r: &Vec<f64>| r[1] + r[2] + r[3];
    let e0 = total(&rows[0]);
    let last = rows.last().unwrap();
    let dissipated = e0 - total(last);
    assert!(
        dissipated > 0.0,
        "{label}: no energy dissipated: {e0} -> {}",
        total(last)
    );
    for r in rows {
        assert!(r.iter().all(|x| x.is_finite()), "{label}: non-finite value in {r:?}");
        assert_eq!(r[5], 288.0, "{label}: atoms lost: {r:?}");
        // mechanical energy bounded by its initial value (tolerance: 1 % of
        // the energy dissipated, for the elastic energy the leapfrog
        // misestimates in contacts that are in progress)
        assert!(
            total(r) <= e0 + 0.01 * dissipated,
            "{label}: energy above its initial value at step {}: {} > {e0}",
            r[0],
            total(r)
        );
        // no sphere (R = 2 mm) sinks through the floor: overlap < 5 % of R
        assert!(r[4] > 0.0019, "{label}: zmin {} at step {}", r[4], r[0]);
    }
    // settled (0.24 s of settling): less than 0.1 % of the dissipated energy
    // is left as kinetic energy
    assert!(
        last[1] + last[2] < 1e-3 * dissipated,
        "{label}: not settled: ke {} rke {} (dissipated {dissipated})",
        last[1],
        last[2]
    );
}

/// The bed settles with both integrations (the energy checks above), and
/// the step average gives the same bed: over three seeds of the initial
/// displacements, the mean packing fraction and coordination number of the
/// step-averaged beds differ from those of the point beds by no more than
/// the point beds' run-to-run scatter (their range over the seeds).
/// Measured (0.24 s of settling): packing fraction 0.5031-0.5035 (point)
/// and 0.5032-0.5034 (step average), coordination 3.93-4.02 and 3.96-3.99.
#[test]
fn spheres_settling_in_a_box() {
    let seeds = ["15485863", "32452843", "49979687"];
    let mut beds = Vec::new();
    for opts in ["integration point", "integration step_average"] {
        let mut got = Vec::new();
        for seed in seeds {
            let (rows, bed) = settle(opts, seed);
            check_settling(&format!("{opts}, seed {seed}"), &rows);
            got.push(bed);
        }
        beds.push(got);
    }
    let stats = |v: &[(f64, f64)], f: fn(&(f64, f64)) -> f64| {
        let x: Vec<f64> = v.iter().map(f).collect();
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let range = x.iter().cloned().fold(f64::MIN, f64::max) - x.iter().cloned().fold(f64::MAX, f64::min);
        (mean, range)
    };
    for (name, f) in [
        ("packing fraction", (|b: &(f64, f64)| b.0) as fn(&(f64, f64)) -> f64),
        ("coordination number", |b: &(f64, f64)| b.1),
    ] {
        let (point, scatter) = stats(&beds[0], f);
        let (averaged, _) = stats(&beds[1], f);
        eprintln!(
            "{name}: point {point:.4} (range over seeds {scatter:.4}: {:?}), step_average {averaged:.4} ({:?})",
            beds[0].iter().map(f).collect::<Vec<_>>(),
            beds[1].iter().map(f).collect::<Vec<_>>()
        );
        assert!(
            (averaged - point).abs() <= scatter,
            "{name}: step_average {averaged} vs point {point}, run-to-run scatter {scatter}"
        );
    }
}
