//! Loaded contacts in real YADE (force-based separation without
//! memory). The old force criterion kept a release overlap δ_r and
//! re-engaged on δ − δ_r, so a contact under a cyclic load sank a little
//! more every cycle (a ratchet). Here, with the memoryless law:
//!
//! - a bead pressed on a wall by P (1 + 0.95 sin ωt) (the ratchet scene of
//!   `demcontact_analysis::scene::cyclic_load_on_wall`, run in YADE with a ForceEngine
//!   updated every step) keeps a late per-cycle maximum overlap ≤ 3 δ_s for
//!   Tsuji and linear laws, force and overlap criterion, and YADE's per-cycle
//!   maxima equal the core's prediction at the same dt and start;
//! - a vibrated bed (floor driven by HarmonicMotionEngine) keeps its mean
//!   overlap / R* at the level of the overlap criterion's run of the same
//!   scene, and it does not grow with time.
//!
//! Needs `cargo test -p demcontact-yade` (YADE 2023.02a installed).
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::scene::{cyclic_load_on_wall, static_overlap, CyclicLoad, CyclicResult, Rule};
use serde_json::{json, Value};

const YOUNG: f64 = 5e6;
const POISSON: f64 = 0.45;
const FRICTION_ANGLE: f64 = 0.46;
const DENSITY: f64 = 2500.0;
const G: f64 = 9.81;

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("no number {k} in {v}"))
}

// ---- 1. the ratchet scene ----------------------------------------------------

/// Glass bead R = 2 mm on a wall of the same material.
const BEAD_RADIUS: f64 = 2e-3;
const EN: f64 = 0.1;
const AMPLITUDE: f64 = 0.95;
/// Steps per period 2π/ω0; the load runs at ω = ω0, so also per load cycle.
const STEPS_PER_PERIOD: usize = 100;
/// Load cycles run in YADE, and the late cycles the bound is checked on.
/// The memoryless laws reach their periodic state within about 10 cycles
/// (checked below on the core against 200 cycles), so 40 cycles show the
/// late maximum of a 200-cycle run.
const CYCLES: usize = 40;
const LATE: usize = 10;
const LONG_CYCLES: usize = 200;

fn bead_pair() -> Pair {
    let bead = Body::sphere(YOUNG, POISSON, BEAD_RADIUS, DENSITY);
    // i = the bead (YADE's body 2), j = the wall (body 1)
    Pair::from_bodies(&bead, &Body::wall(YOUNG, POISSON), FRICTION_ANGLE.tan()).unwrap()
}

/// P = 100 m g.
fn mean_load(pair: &Pair) -> f64 {
    100.0 * pair.effective_mass * G
}

/// The linear law's stiffness: the secant P/δ_s of Hertz under P.
fn linear_stiffness(pair: &Pair) -> f64 {
    let hertz = Law::new(&LawConfig::new(
        NormalModel::Tsuji,
        Separation::Force,
        DampingSpec::None,
    ))
    .unwrap();
    mean_load(pair) / static_overlap(&hertz, pair, mean_load(pair)).unwrap()
}

struct WallCase {
    law: &'static str,
    separation: &'static str,
}

const WALL_CASES: [WallCase; 4] = [
    WallCase {
        law: "tsuji",
        separation: "force",
    },
    WallCase {
        law: "linear",
        separation: "force",
    },
    WallCase {
        law: "tsuji",
        separation: "overlap",
    },
    WallCase {
        law: "linear",
        separation: "overlap",
    },
];

fn wall_law(c: &WallCase, pair: &Pair) -> Law {
    let model = if c.law == "linear" {
        NormalModel::Linear
    } else {
        NormalModel::Tsuji
    };
    let sep = if c.separation == "force" {
        Separation::Force
    } else {
        Separation::Overlap
    };
    let mut cfg = LawConfig::new(model, sep, DampingSpec::Restitution(EN));
    if model == NormalModel::Linear {
        cfg = cfg.with_stiffness(linear_stiffness(pair));
    }
    Law::new(&cfg).unwrap()
}

fn cyclic(law: &Law, pair: &Pair, cycles: usize, rule: Rule) -> CyclicResult {
    let load = CyclicLoad {
        mean_load: mean_load(pair),
        amplitude: AMPLITUDE,
        frequency_ratio: 1.0,
        cycles,
        steps_per_period: STEPS_PER_PERIOD,
    };
    cyclic_load_on_wall(law, pair, &load, rule).unwrap()
}

#[test]
fn yade_cyclic_load_on_wall_does_not_ratchet() {
    let pair = bead_pair();
    let p = mean_load(&pair);
    let mut cases = Vec::new();
    let mut predictions = Vec::new();
    for c in &WALL_CASES {
        let law = wall_law(c, &pair);
        let core = cyclic(&law, &pair, CYCLES, Rule::Law);
        let ds = core.static_overlap;
        // The core's run has settled. The transient decays by orders of
        // magnitude per cycle at e = 0.1; what is left comes from rounding,
        // mainly of the accumulated time t += dt (hosts and core alike): the
        // load's phase on the step grid drifts by at most n ulp(t)/2, i.e.
        // ω n ulp(t)/2 ≈ 3e-9 rad after the 20000 steps of 200 cycles
        // (1.4e-10 rad over 10 cycles), which moves the overlap by at most
        // that many δ_s times 0.95. So: the per-cycle maxima of the last LATE
        // cycles agree to 1e-9 δ_s (measured ≤ 5e-14), and the late maximum
        // of a 200-cycle run equals this one's to 1e-8 δ_s (measured 5e-12).
        let m = &core.max_overlap_per_cycle;
        let wobble = m[CYCLES - LATE..]
            .windows(2)
            .map(|w| (w[1] - w[0]).abs())
            .fold(0.0, f64::max);
        assert!(
            wobble <= 1e-9 * ds,
            "{} {}: core maxima still change by {:e} δ_s per cycle",
            c.law,
            c.separation,
            wobble / ds
        );
        eprintln!(
            "{} {}: core per-cycle maxima change by at most {:.1e} δ_s over the last {LATE} cycles",
            c.law,
            c.separation,
            wobble / ds
        );
        let long = cyclic(&law, &pair, LONG_CYCLES, Rule::Law);
        eprintln!(
            "{} {}: core late max after {LONG_CYCLES} cycles - after {CYCLES}: {:.1e} δ_s",
            c.law,
            c.separation,
            long.late_max_ratio(LATE) - core.late_max_ratio(LATE)
        );
        assert!(
            (long.late_max_ratio(LATE) - core.late_max_ratio(LATE)).abs() <= 1e-8,
            "{} {}: late max after {LONG_CYCLES} cycles {} vs after {CYCLES} {}",
            c.law,
            c.separation,
            long.late_max_ratio(LATE),
            core.late_max_ratio(LATE)
        );
        // The bound can fail: the old reference-overlap rule (force
        // criterion) in the same scene sinks far below 3 δ_s already in
        // these cycles, and keeps sinking.
        if c.separation == "force" {
            let old = cyclic(&law, &pair, CYCLES, Rule::ReferenceOverlap);
            let old_long = cyclic(&law, &pair, LONG_CYCLES, Rule::ReferenceOverlap);
            assert!(
                old.late_max_ratio(LATE) > 3.0 && old_long.late_max_ratio(LATE) > 3.0 * old.late_max_ratio(LATE),
                "{}: reference-overlap rule {} δ_s after {CYCLES} cycles, {} after {LONG_CYCLES}",
                c.law,
                old.late_max_ratio(LATE),
                old_long.late_max_ratio(LATE)
            );
            eprintln!(
                "old rule, {} force: late max {:.2} δ_s after {CYCLES} cycles, {:.1} after {LONG_CYCLES}",
                c.law,
                old.late_max_ratio(LATE),
                old_long.late_max_ratio(LATE)
            );
        }
        let omega = core.natural_frequency; // ω = ω0
        let steps_per_cycle = (2.0 * std::f64::consts::PI / omega / core.dt).round() as usize;
        assert_eq!(steps_per_cycle, STEPS_PER_PERIOD);
        let mut case = json!({
            "law": c.law, "separation": c.separation, "en": EN,
            "radius": BEAD_RADIUS, "density": DENSITY, "young": YOUNG, "poisson": POISSON,
            "meanLoad": p, "amplitude": AMPLITUDE, "omega": omega, "dt": core.dt,
            "staticOverlap": ds, "stepsPerCycle": steps_per_cycle, "cycles": CYCLES,
        });
        if c.law == "linear" {
            case["kn"] = json!(linear_stiffness(&pair));
        }
        cases.push(case);
        predictions.push(core);
    }

    let dir = common::scratch("cyclic-wall");
    let results = common::run_cases(&dir, 1, "cyclic_wall.py", &Value::Array(cases));
    let results = results.as_array().unwrap();
    assert_eq!(results.len(), WALL_CASES.len());
    let mut failures = Vec::new();
    for ((c, r), core) in WALL_CASES.iter().zip(results).zip(&predictions) {
        let name = format!("{} {}", c.law, c.separation);
        let dt = core.dt;
        assert_eq!(r["nErrors"], 0, "{name}: law errors");
        // the same bead: YADE's mass and the shim's pair constants are the core's
        let ph = &r["pair"];
        for (k, want) in [
            ("effectiveMass", pair.effective_mass),
            ("effectiveRadius", pair.effective_radius),
            ("effectiveYoung", pair.effective_young),
            ("effectiveShear", pair.effective_shear),
        ] {
            assert!(
                (f(ph, k) - want).abs() <= 1e-13 * want,
                "{name}: {k} YADE {} core {want}",
                f(ph, k)
            );
        }
        // the load acts in the step it is computed for: set at iterations
        // 0, 1, 2 with scene time 0, dt, 2 dt, and every step's impulse
        // m Δv / dt equals load + the law's force to rounding (a load one
        // step late would be off by about 0.95 ω0 dt P = 6 % of P)
        let calls = r["loadCalls"].as_array().unwrap();
        for (n, call) in calls.iter().enumerate() {
            assert_eq!(call[0].as_u64(), Some(n as u64), "{name}: load call {n}: {call}");
            let t = call[1].as_f64().unwrap();
            assert!(
                (t - n as f64 * dt).abs() <= 1e-15 * dt * n as f64,
                "{name}: load call {n}: {call}"
            );
        }
        assert!(
            f(r, "impulseError") < 1e-12,
            "{name}: step impulse differs from load + contact force by {:e} P",
            f(r, "impulseError")
        );
        assert_eq!(r["steps"].as_u64(), Some((CYCLES * STEPS_PER_PERIOD) as u64), "{name}");
        let maxima: Vec<f64> = r["maxima"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(maxima.len(), CYCLES, "{name}");
        let ds = core.static_overlap;
        // same scheme, same arithmetic: see AGREEMENT
        let diff = maxima
            .iter()
            .zip(&core.max_overlap_per_cycle)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        if diff > AGREEMENT * ds {
            failures.push(format!(
                "{name}: per-cycle max overlap YADE vs core differs by {:e} δ_s",
                diff / ds
            ));
        }
        let late = maxima[CYCLES - LATE..].iter().fold(0.0f64, |a, &b| a.max(b)) / ds;
        if late.is_nan() || late > 3.0 {
            failures.push(format!("{name}: late max overlap {late} δ_s > 3 δ_s (ratchet)"));
        }
        if c.separation == "force" && f(r, "minFn") < 0.0 {
            failures.push(format!("{name}: attractive force {} N", f(r, "minFn")));
        }
        eprintln!(
            "{name}: late max {late:.6} δ_s (core {:.6}), first cycle {:.6}, |YADE - core| ≤ {:.1e} δ_s, \
             impulse error {:.1e} P, released steps {}, separated steps {}",
            core.late_max_ratio(LATE),
            maxima[0] / ds,
            diff / ds,
            f(r, "impulseError"),
            r["releasedSteps"],
            r["separatedSteps"]
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Tolerance of YADE's per-cycle maxima against the core's, in δ_s. Both
/// runs are the same scheme on the same inputs (`cyclic_wall.py` evaluates
/// the load as the core does; the shim passes the core the same overlap
/// and velocity); the one difference is the velocity update, dt (F/m) in
/// YADE's NewtonIntegrator against (dt F)/m in the core, at most one
/// rounding of each step's velocity change. With e = 0.1 the motion is
/// strongly damped and such differences are not amplified, so the overlaps
/// stay within a few units in the last place of the bead's position
/// (1 ulp of z ≈ 2 mm is 4.3e-19 m = 7.5e-15 δ_s). 1e-12 δ_s is about 130
/// ulp, and 1e12 times below the margin of the 3 δ_s bound. Measured:
/// identical in the force-criterion cases, ≤ 3.8e-15 δ_s (half an ulp) with
/// the overlap criterion.
const AGREEMENT: f64 = 1e-12;

// ---- 2. the vibrated bed -----------------------------------------------------

const BED_SPHERES: u64 = 250;
const BED_RADII: (f64, f64) = (1.8e-3, 2.2e-3);
/// Inner side of the square box: about 6 diameters, so the bed is about 6
/// layers deep and most contacts are persistent and cyclically loaded.
const BED_BOX: f64 = 0.024;
const BED_EN: f64 = 0.3;
/// Γ = A ω² / g at f = 40 Hz (A = 0.23 mm, about 0.12 R): the bed leaves
/// the floor for part of each cycle, its contacts are loaded and unloaded
/// every cycle.
const BED_GAMMA: f64 = 1.5;
const BED_FREQUENCY: f64 = 40.0;
const BED_CYCLES: usize = 30;
const BED_SAMPLES_PER_CYCLE: usize = 20;
/// Cycles left out after the start of the vibration (the floor starts
/// moving and every contact's physics is re-made).
const BED_TRANSIENT: usize = 2;
/// Cycles per time window: an even number, since the bed's motion has
/// intermittent period doubling (the per-cycle means alternate by up to a
/// third at Γ = 1.5 and 2).
const BED_WINDOW: usize = 4;
/// Window means of a vibrated bed wander with its slow rearrangements.
/// Measured here with these parameters (4 seeds, 30 cycles, 4-cycle
/// windows): window standard deviation 2.5–3.3 % of the run's mean with the
/// force criterion, 1.3–2.3 % with the overlap criterion; force windows
/// between 0.92 and 1.09 of the overlap run's mean; last / first window
/// 0.96–1.01 (force), 0.95–1.02 (overlap); a 60-cycle run (dt = 0.1 of the
/// stable step) had a 4-cycle excursion to 1.11 of its first window. So:
/// every force window within ±15 % of the overlap run's mean (≈ 5 window
/// standard deviations),
/// and the last force window at most 15 % above the first (the ratio of two
/// windows has a standard deviation of about 4.3 %: 3.5 of them). A ratchet
/// accumulates overlap every cycle: the single contact of the wall test
/// sinks 4.4–4.6-fold from cycle 6 to cycle 30 with the old rule.
const BED_LEVEL: f64 = 0.15;
const BED_GROWTH: f64 = 0.15;

fn window_means(samples: &[Value]) -> Vec<f64> {
    let per_window = BED_WINDOW * BED_SAMPLES_PER_CYCLE;
    samples[BED_TRANSIENT * BED_SAMPLES_PER_CYCLE..]
        .chunks_exact(per_window)
        .map(|w| w.iter().map(|s| f(s, "mean")).sum::<f64>() / per_window as f64)
        .collect()
}

#[test]
fn yade_vibrated_bed_mean_overlap_does_not_grow() {
    // The step: 0.15 of the core's stable leapfrog step for the smallest
    // sphere pair at 1 m/s impacts (about 7x the impact speeds here), which
    // leaves room for the several contacts of a sphere in the bed.
    let law = Law::new(
        &LawConfig::new(NormalModel::Tsuji, Separation::Force, DampingSpec::Restitution(BED_EN))
            .with_tangential(demcontact::TangentialModel::Mindlin, 0.0),
    )
    .unwrap();
    let small = Body::sphere(YOUNG, POISSON, BED_RADII.0, DENSITY);
    let smallest = Pair::from_bodies(&small, &small, FRICTION_ANGLE.tan()).unwrap();
    let dt0 = 0.15 * law.stable_timestep(&smallest, 1.0).unwrap();
    let config = json!({
        "n": BED_SPHERES, "seed": 15485863, "radiusMin": BED_RADII.0, "radiusMax": BED_RADII.1,
        "box": BED_BOX, "young": YOUNG, "poisson": POISSON, "density": DENSITY,
        "frictionAngle": FRICTION_ANGLE, "en": BED_EN, "dt0": dt0, "settleTime": 0.15,
        "frequency": BED_FREQUENCY, "gamma": BED_GAMMA, "cycles": BED_CYCLES,
        "samplesPerCycle": BED_SAMPLES_PER_CYCLE, "separations": ["force", "overlap"],
    });
    let dir = common::scratch("vibrated-bed");
    let r = common::run_cases(&dir, 1, "vibrated_bed.py", &config);
    assert_eq!(r["nErrors"], 0, "law errors");
    assert_eq!(r["n"].as_u64(), Some(BED_SPHERES));
    let dt = f(&r, "dt");
    assert!(dt <= dt0 && dt > 0.9 * dt0, "dt {dt} vs dt0 {dt0}");
    let steps_per_cycle = r["stepsPerCycle"].as_u64().unwrap() as usize;
    let amplitude = f(&r, "amplitude");
    let omega = 2.0 * std::f64::consts::PI * BED_FREQUENCY;
    assert!((amplitude * omega * omega / G - BED_GAMMA).abs() < 1e-12);
    let mut means = std::collections::BTreeMap::new();
    for sep in ["force", "overlap"] {
        let run = &r["runs"][sep];
        assert_eq!(run["nan"], 0, "{sep}: NaN positions or velocities");
        assert_eq!(run["escaped"], 0, "{sep}: spheres left the box");
        assert_eq!(
            run["iterations"].as_u64(),
            Some((BED_CYCLES * steps_per_cycle) as u64),
            "{sep}"
        );
        let samples = run["samples"].as_array().unwrap();
        assert_eq!(samples.len(), BED_CYCLES * BED_SAMPLES_PER_CYCLE, "{sep}");
        // HarmonicMotionEngine drove the floor: z_floor = A (cos ω(t - t0) - 1)
        // in [-2A, 0]; at 1160 steps per cycle the sampled extremes are
        // within 1e-4 of it (velocity held over each step, phases sampled)
        let floor: Vec<f64> = samples.iter().map(|s| f(s, "floor")).collect();
        let lowest = floor.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        let highest = floor.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b));
        assert!(
            (lowest + 2.0 * amplitude).abs() < 1e-3 * amplitude && highest.abs() < 1e-3 * amplitude,
            "{sep}: floor between {lowest} and {highest}, expected [-{}, 0]",
            2.0 * amplitude
        );
        if sep == "force" {
            let attractive: u64 = samples.iter().map(|s| s["attractive"].as_u64().unwrap()).sum();
            assert_eq!(attractive, 0, "attractive contacts with separation='force'");
        }
        let w = window_means(samples);
        let run_mean = w.iter().sum::<f64>() / w.len() as f64;
        let released: f64 = samples
            .iter()
            .map(|s| f(s, "released") / f(s, "n").max(1.0))
            .sum::<f64>()
            / samples.len() as f64;
        let largest = samples.iter().map(|s| f(s, "max")).fold(0.0, f64::max);
        eprintln!(
            "{sep}: mean overlap / R* per {BED_WINDOW}-cycle window {:?}, run mean {run_mean:.5}, \
             largest {largest:.4}, force-released {:.1} % of the contacts on average",
            w.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>(),
            100.0 * released
        );
        means.insert(sep, (w, run_mean));
    }
    let (force_windows, force_mean) = &means["force"];
    let (_, overlap_mean) = &means["overlap"];
    for (k, x) in force_windows.iter().enumerate() {
        assert!(
            (x / overlap_mean - 1.0).abs() <= BED_LEVEL,
            "force window {k}: mean overlap / R* {x} is {:.3} of the overlap criterion's {overlap_mean}",
            x / overlap_mean
        );
    }
    let (first, last) = (force_windows[0], *force_windows.last().unwrap());
    assert!(
        last <= (1.0 + BED_GROWTH) * first,
        "mean overlap / R* grew from {first} (cycles {BED_TRANSIENT}..{}) to {last} (last {BED_WINDOW} cycles)",
        BED_TRANSIENT + BED_WINDOW
    );
    eprintln!(
        "force / overlap run mean {:.3}; last / first force window {:.3}",
        force_mean / overlap_mean,
        last / first
    );
}
