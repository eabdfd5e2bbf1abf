//! A loaded contact in the real LAMMPS: a sphere resting on a floor
//! (`fix wall/gran/demcontact`) that then vibrates vertically (`wiggle z A
//! period`, accelerations below g, so the sphere never leaves it).
//!
//! - The shim: every step's position, velocity and force equal a replica of
//!   LAMMPS's velocity-Verlet step (`fix nve/sphere`) with the wall's motion
//!   A (1 − cos ωt) and the core's `Law::evaluate` to 1e-9 (relative to m g):
//!   the same operations in the same order, so only rounding differs.
//! - The physics: the contact force follows the quasi-static law
//!   m (g + A ω² cos ωt) of a sphere riding the floor, to the dynamic
//!   correction of a contact spring driven far below its natural frequency
//!   (bounded below; the transient of the switch-on is damped out first).
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/workspace.rs"]
mod workspace;

use demcontact::{Body, Contact, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use nalgebra::Vector3;
use std::process::Command;

const G: f64 = 9.81;

struct Run {
    m: f64,
    /// z, vz at the end of the resting phase (and fz, which the setup pass
    /// of the next run recomputes)
    start: [f64; 3],
    /// z, vz, fz of the setup pass and of every vibrated step
    steps: Vec<[f64; 3]>,
}

fn vibrate(law: &str, vars: &[(&str, String)]) -> Run {
    let root = workspace::root();
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-loaded-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_demcontact-lammps"));
    cmd.current_dir(&dir)
        .arg("-in")
        .arg(root.join("tests/lammps/vibrated.in"))
        .args(["-echo", "none", "-log", "none"])
        .arg("-var")
        .arg("register")
        .arg(root.join("tests/lammps/registered.in"))
        .args(["-var", "law", law, "-var", "out", "vib"]);
    for (k, v) in vars {
        cmd.arg("-var").arg(k).arg(v);
    }
    let out = cmd.output().expect("cannot start demcontact-lammps");
    let t = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{law}:\n{t}");
    let line = t
        .lines()
        .find(|l| l.starts_with("START "))
        .unwrap_or_else(|| panic!("no START:\n{t}"));
    let w: Vec<f64> = line.split_whitespace().skip(1).filter_map(|x| x.parse().ok()).collect();
    let steps = std::fs::read_to_string(dir.join("vib.steps"))
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    Run {
        m: w[0],
        start: [w[1], w[2], w[3]],
        steps,
    }
}

#[test]
fn a_sphere_on_a_vibrated_floor() {
    let (r, rho, young, poisson, e) = (0.005, 2500.0, 5e6, 0.45, 0.5);
    let (amplitude, period) = (2e-5, 0.02);
    let omega = 2.0 * std::f64::consts::PI / period;
    // peak floor acceleration A ω² = 2 m/s² < g: the sphere stays on it
    assert!(amplitude * omega * omega < 0.5 * G);
    let dt = 2e-6;
    // 40 ms at rest, then 6 periods
    let (settle, steps) = (20_000, 60_000);
    for (name, model) in [
        ("tsuji", NormalModel::Tsuji),
        ("viscoelastic reference_speed 0.1", NormalModel::Viscoelastic),
    ] {
        // frictionless: a given friction with tangential none is refused
        let keywords = format!("law {name} separation force tangential none");
        let f = |x: f64| format!("{x:e}");
        let run = vibrate(
            &keywords,
            &[
                ("mu", "0".into()),
                ("r", f(r)),
                ("rho", f(rho)),
                ("young", f(young)),
                ("poisson", f(poisson)),
                ("e", f(e)),
                ("A", f(amplitude)),
                ("period", f(period)),
                ("dt", f(dt)),
                ("settle", settle.to_string()),
                ("steps", steps.to_string()),
            ],
        );
        let mut config = LawConfig::new(model, Separation::Force, DampingSpec::Restitution(e));
        if model == NormalModel::Viscoelastic {
            config = config.with_reference_speed(0.1);
        }
        let law = Law::new(&config).unwrap();
        let pair = Pair {
            effective_mass: run.m,
            ..Pair::from_bodies(&Body::sphere(young, poisson, r, rho), &Body::wall(young, poisson), 0.5).unwrap()
        };
        let weight = run.m * G;
        // the replica of LAMMPS's step: half kick, drift, force at the new
        // position with the half-step velocity, half kick
        let (mut z, mut v) = (run.start[0], run.start[1]);
        let mut state = ContactState::default();
        // `run` starts with LAMMPS's setup force pass: the force at x_n with
        // the full-step velocity v_n (the wall at rest at t = 0)
        let setup = Contact {
            overlap: r - z,
            normal: Vector3::new(0.0, 0.0, 1.0),
            relative_velocity: Vector3::new(0.0, 0.0, v),
            dt,
        };
        let mut fz = law.evaluate(&pair, &setup, &mut state.clone()).unwrap().force.z - weight;
        // fix print writes the setup pass first, then every step
        let mut worst_replica = (run.steps[0][2] - fz).abs() / weight;
        let mut worst_quasi_static: f64 = 0.0;
        for (n, lammps) in run.steps[1..].iter().enumerate() {
            let dtf = 0.5 * dt;
            v += dtf * fz / run.m;
            z += dt * v;
            let t = (n + 1) as f64 * dt;
            let wall = amplitude * (1.0 - (omega * t).cos());
            let vwall = amplitude * omega * (omega * t).sin();
            let contact = Contact {
                overlap: r - (z - wall),
                normal: Vector3::new(0.0, 0.0, 1.0),
                relative_velocity: Vector3::new(0.0, 0.0, v - vwall),
                dt,
            };
            let force = law.evaluate(&pair, &contact, &mut state).unwrap();
            fz = force.force.z - weight;
            v += dtf * fz / run.m;
            worst_replica = worst_replica.max((lammps[2] - fz).abs() / weight);
            assert!(
                (lammps[0] - z).abs() <= 1e-12 * r,
                "{name}: step {n}: z {} vs {z}",
                lammps[0]
            );
            // after three periods (the switch-on transient, which decays in
            // about 1/(ζ ω_n) = 5 ms, is gone)
            if t > 3.0 * period {
                let quasi = weight + run.m * amplitude * omega * omega * (omega * t).cos();
                worst_quasi_static = worst_quasi_static.max((force.normal_force - quasi).abs() / weight);
            }
        }
        assert!(
            worst_replica < 1e-9,
            "{name}: LAMMPS's force differs from the replica by {worst_replica:e} m g"
        );
        // A mass on a spring–dashpot driven through its base at ω below the
        // natural frequency ω_n (the spring's stiffness at the static
        // overlap; the damper's coefficient there) transmits m ω² A T e^{-iφ}
        // with T e^{-iφ} − 1 = r² / (1 − r² + 2iζr), r = ω/ω_n, so its force
        // departs from the quasi-static m (g + A ω² cos ωt) by at most
        // r² / (1 − r²) of the oscillating part, whatever the damping ζ. The
        // overlap swings by about 13 % of the static overlap here: the
        // law's curvature adds a second-order part, allowed as 25 % more.
        let k = 4.0 / 3.0 * pair.effective_young * r.sqrt();
        let delta0 = (weight / k).powf(2.0 / 3.0);
        let omega_n = (1.5 * k * delta0.sqrt() / run.m).sqrt();
        let ratio = (omega / omega_n).powi(2);
        let bound = amplitude * omega * omega / G * ratio / (1.0 - ratio);
        assert!(
            worst_quasi_static < 1.25 * bound,
            "{name}: force off the quasi-static m (g + A w^2 cos wt) by {worst_quasi_static:e} m g (bound {bound:e})"
        );
        eprintln!("{name}: replica {worst_replica:e} m g; quasi-static {worst_quasi_static:e} m g (bound {bound:e}, w/w_n = {:.3})", omega / omega_n);
    }
}

/// A sphere resting on a floor that starts to move along x at V (`shear x
/// V`): friction drags it, it slides, then rolls. Angular momentum about the
/// contact point is conserved while the floor's force acts there (lever arm
/// c = r − δ/2, the shim's contact point), so rolling sets in at
/// v = V / (1 + m c²/I) = V / (1 + 5/2 (c/r)²), with ω_y = (v − V)/c. After
/// that the tangential spring (Mindlin, undamped) keeps the sphere
/// oscillating about that state; the mean over a window of N oscillation
/// periods differs from it by at most the oscillation's half range / (π N).
#[test]
fn a_sphere_dragged_by_a_sheared_floor_rolls_at_the_momentum_balance() {
    let (r, rho, young, poisson, e, mu, speed, dt) = (0.005, 2500.0, 5e6, 0.45, 0.5, 0.5, 0.1, 2e-6);
    let root = workspace::root();
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-sheared-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let f = |x: f64| format!("{x:e}");
    let out = Command::new(env!("CARGO_BIN_EXE_demcontact-lammps"))
        .current_dir(&dir)
        .arg("-in")
        .arg(root.join("tests/lammps/sheared.in"))
        .args(["-echo", "none", "-log", "none"])
        .arg("-var")
        .arg("register")
        .arg(root.join("tests/lammps/registered.in"))
        .args([
            "-var",
            "law",
            "law tsuji separation force tangential mindlin",
            "-var",
            "out",
            "sh",
        ])
        .args(["-var", "r", &f(r), "-var", "rho", &f(rho), "-var", "young", &f(young)])
        .args(["-var", "poisson", &f(poisson), "-var", "e", &f(e), "-var", "mu", &f(mu)])
        .args([
            "-var",
            "v",
            &f(speed),
            "-var",
            "dt",
            &f(dt),
            "-var",
            "settle",
            "20000",
            "-var",
            "steps",
            "100000",
        ])
        .output()
        .expect("cannot start demcontact-lammps");
    let t = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{t}");
    let rows: Vec<(f64, f64)> = std::fs::read_to_string(dir.join("sh.steps"))
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    // static overlap under the weight (Hertz, sphere on a plane of the same material)
    let pair = Pair::from_bodies(&Body::sphere(young, poisson, r, rho), &Body::wall(young, poisson), mu).unwrap();
    let m = pair.effective_mass;
    let k = 4.0 / 3.0 * pair.effective_young * r.sqrt();
    let delta = (m * G / k).powf(2.0 / 3.0);
    let c = r - 0.5 * delta;
    let rolling = speed / (1.0 + 2.5 * (c / r).powi(2));
    // the tangential oscillation about the rolling state: k_t = 8 G* sqrt(R δ)
    // on the effective mass (2/7) m of a sphere's contact point
    let kt = 8.0 * pair.effective_shear * (r * delta).sqrt();
    let period = 2.0 * std::f64::consts::PI * (2.0 / 7.0 * m / kt).sqrt();
    // the last 60 % of the sheared run (sliding ends after V (2/7) / (μ g) = 6 ms)
    let window = &rows[rows.len() * 2 / 5..];
    let periods = window.len() as f64 * dt / period;
    let mean = |g: &dyn Fn(&(f64, f64)) -> f64| window.iter().map(g).sum::<f64>() / window.len() as f64;
    let half_range = |g: &dyn Fn(&(f64, f64)) -> f64| {
        let (lo, hi) = window
            .iter()
            .map(g)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        0.5 * (hi - lo)
    };
    let v = |s: &(f64, f64)| s.0;
    let slip = |s: &(f64, f64)| s.0 - s.1 * c - speed;
    let (mv, hv) = (mean(&v), half_range(&v));
    assert!(periods > 20.0, "{periods} periods");
    assert!(
        (mv - rolling).abs() <= hv / (std::f64::consts::PI * periods),
        "mean v {mv} against the momentum balance {rolling} (bound {:e})",
        hv / (std::f64::consts::PI * periods)
    );
    // rolling without slip: the contact point moves with the floor on average
    let (ms, hs) = (mean(&slip), half_range(&slip));
    assert!(
        ms.abs() <= hs / (std::f64::consts::PI * periods),
        "mean slip velocity {ms} (half range {hs})"
    );
    // the plane's lever arm r instead of c would be off by more than the bound
    let with_r = speed / 3.5;
    assert!((with_r - rolling).abs() > hv / (std::f64::consts::PI * periods));
    eprintln!("rolling at {mv} (momentum balance {rolling}, {periods:.1} periods, half range {hv:e})");
}
