//! Chung & Ooi (2011, Granular Matter 13:643) Test 4 for the host tests of
//! oblique impacts (tests/yade_oblique.rs, tests/lammps_oblique.rs,
//! tests/liggghts_oblique.rs): an alumina sphere (R = 2.5 mm, E = 3.8e11 Pa,
//! ν = 0.23, ρ = 4000 kg/m³, μ = 0.092) hitting a rigid plane elastically
//! at 3.9 m/s at 5°, 10° and 45° from the normal, Hertz + Mindlin; the core's
//! prediction of a host's rebound, `collision::oblique::solve_host` (the host
//! scheme with the core's contact point, lever arm R − δ/2; docs/physics.md,
//! "Contact point and lever arms"), at the host's dt and touch phase.
#![allow(dead_code)]

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::oblique::{self, Oblique, ObliqueOutcome};
use nalgebra::Vector3;

pub const RADIUS: f64 = 2.5e-3;
pub const YOUNG: f64 = 3.8e11;
pub const POISSON: f64 = 0.23;
pub const DENSITY: f64 = 4000.0;
pub const FRICTION: f64 = 0.092;
pub const SPEED: f64 = 3.9;
/// A rigid plane's Young's modulus where a host mixes E* from the two
/// bodies' E and ν (LIGGGHTS, YADE): E* is then E/(1 − ν²) to 1e-8, and the
/// prediction takes the host's pair.
pub const WALL_YOUNG: f64 = 1e20;
pub const ANGLES: [f64; 3] = [5.0, 10.0, 45.0];
/// Touch phases (the part of a step between the last free step and the
/// touch), away from 0 and 1, where the rounding of x decides which step is
/// the first in contact.
pub const PHASES: [f64; 2] = [0.3, 0.7];
/// Steps per contact.
pub const DIVISIONS: f64 = 300.0;
/// The acceptance bound of a host against the core's prediction: the host's
/// arithmetic differs from the prediction's by round-off only (the same
/// law, the same scheme: force from x_n and v_{n−1/2}).
pub const TOLERANCE: f64 = 1e-9;

/// Test 4's law: elastic Hertz, force separation, Mindlin.
pub fn law() -> Law {
    Law::new(
        &LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
            .with_tangential(TangentialModel::Mindlin, 0.0),
    )
    .unwrap()
}

/// The sphere's body.
pub fn sphere() -> Body {
    Body::sphere(YOUNG, POISSON, RADIUS, DENSITY)
}

/// The pair of the sphere (i) and a plane of Young's modulus `wall_young`
/// and the sphere's ν (j).
pub fn pair_with(wall_young: f64) -> Pair {
    Pair::from_bodies(&sphere(), &Body::wall(wall_young, POISSON), FRICTION).unwrap()
}

/// The pair on a rigid plane: E* = E/(1 − ν²), G* = G/(2 − ν), G = E/(2(1 + ν)).
pub fn rigid_pair() -> Pair {
    let s = sphere();
    let g = YOUNG / (2.0 * (1.0 + POISSON));
    Pair {
        effective_mass: s.mass,
        effective_radius: RADIUS,
        effective_young: YOUNG / (1.0 - POISSON * POISSON),
        effective_shear: g / (2.0 - POISSON),
        friction: FRICTION,
    }
}

/// Hertz contact time of the elastic impact, 2.87 (m²/(R E*² v_n))^{1/5}
/// (docs/physics.md, "Time step"): it sets dt only.
pub fn contact_time(p: &Pair, vn: f64) -> f64 {
    2.87 * (p.effective_mass.powi(2) / (p.effective_radius * p.effective_young.powi(2) * vn)).powf(0.2)
}

/// One impact: incidence θ [rad], the time step, the gap before the touch.
#[derive(Debug, Clone, Copy)]
pub struct Impact {
    pub theta: f64,
    pub dt: f64,
    pub gap: f64,
}

impl Impact {
    /// The centre's velocity before the contact (x tangential, −z normal).
    pub fn velocity(&self) -> Vector3<f64> {
        Vector3::new(SPEED * self.theta.sin(), 0.0, -SPEED * self.theta.cos())
    }
}

/// Every impact of the tests: ANGLES × PHASES at t_c/DIVISIONS of `pair`.
pub fn impacts(pair: &Pair) -> Vec<Impact> {
    let mut v = Vec::new();
    for deg in ANGLES {
        let theta = deg.to_radians();
        let vn = SPEED * theta.cos();
        let dt = contact_time(pair, vn) / DIVISIONS;
        for phase in PHASES {
            v.push(Impact {
                theta,
                dt,
                gap: phase * vn * dt,
            });
        }
    }
    v
}

/// The impact with the host's pair and start velocity and spin.
pub fn oblique(pair: Pair, velocity: Vector3<f64>, spin: Vector3<f64>) -> Oblique {
    Oblique::new(
        law(),
        pair,
        -velocity.z,
        Vector3::new(velocity.x, velocity.y, 0.0),
        spin,
    )
    .unwrap()
}

/// The core's prediction of the host's rebound.
pub fn predict(o: &Oblique, impact: &Impact) -> ObliqueOutcome {
    oblique::solve_host(
        o,
        &FixedStep {
            dt: impact.dt,
            initial_gap: impact.gap,
        },
    )
    .unwrap()
}

/// The same with the lever arm R (`oblique::solve`): what the contact point
/// changes.
pub fn predict_with_radius_arm(o: &Oblique, impact: &Impact) -> ObliqueOutcome {
    oblique::solve(
        o,
        &FixedStep {
            dt: impact.dt,
            initial_gap: impact.gap,
        },
    )
    .unwrap()
}

/// e_t = c_out/c_in of the contact point's tangential velocity v_x − R ω_y
/// (the rigid sphere's, before and after the contact), and the spin ω_y.
pub fn rebound(o: &Oblique, velocity: &Vector3<f64>, spin: &Vector3<f64>) -> (f64, f64) {
    let c_in = o.contact_velocity(&o.velocity, &o.spin).x;
    (o.contact_velocity(velocity, spin).x / c_in, spin.y)
}

/// A host's rebound against the prediction: one line of the report and the
/// relative differences of e_t and the spin.
pub fn compare(
    what: &str,
    o: &Oblique,
    impact: &Impact,
    velocity: &Vector3<f64>,
    spin: &Vector3<f64>,
) -> (String, f64, f64) {
    let predicted = predict(o, impact);
    let (et, w) = rebound(o, velocity, spin);
    let (et_core, w_core) = rebound(o, &predicted.velocity, &predicted.spin);
    let (det, dw) = ((et / et_core - 1.0).abs(), (w / w_core - 1.0).abs());
    let radius_arm = predict_with_radius_arm(o, impact);
    let (_, w_r) = rebound(o, &radius_arm.velocity, &radius_arm.spin);
    let line = format!(
        "{what} {:.0}° gap {:.3e}: e_t {et:.12} (core {et_core:.12}, {det:.1e}), spin {w:.9} (core {w_core:.9}, {dw:.1e}); lever R: spin {:+.2e}",
        impact.theta.to_degrees(),
        impact.gap,
        w_r / w_core - 1.0
    );
    (line, det, dw)
}

// Chung & Ooi's Tests 1–8 (`collision::oblique_chung_ooi`) in a host: the
// host's rebound against the core's host-scheme prediction (TOLERANCE) and
// against the reference (the scheme's error and the contact point's, as the
// core's rows: `oblique_chung_ooi::rows`).

use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, Case, Other, Rebound};

/// The law's keywords of a case beyond law, separation and tangential, as
/// LAMMPS and LIGGGHTS name them: the time-step check's impact speed, and
/// the speed a damped Hertz law's e is calibrated at.
pub fn suite_keywords(case: &Case) -> String {
    let vn = case.normal_speed();
    let mut k = format!("max_impact_speed {:e}", 1.5 * vn);
    if case.restitution < 1.0 {
        k += &format!(" reference_speed {vn:e}");
    }
    k
}

/// One run of a case: its step and the steps to run (the approach, about
/// `suite::DEFAULT_DIVISIONS` in contact, and as many again).
pub fn suite_step(case: &Case) -> (FixedStep, u64) {
    let step = case.step(&case.pair().unwrap(), suite::DEFAULT_DIVISIONS);
    let steps =
        (step.initial_gap / (case.normal_speed() * step.dt)).ceil() as u64 + 2 * suite::DEFAULT_DIVISIONS as u64;
    (step, steps)
}

/// Where the spheres start so that they touch at the origin after the gap
/// (module docs of `oblique_chung_ooi`, "Geometry"): sphere 1 (and sphere 2,
/// if any) centre positions.
pub fn suite_start(case: &Case, step: &FixedStep) -> (Vector3<f64>, Vector3<f64>) {
    let t = step.initial_gap / case.normal_speed();
    match case.other {
        Other::Plane => (
            Vector3::new(0.0, 0.0, case.radius) - case.velocity * t,
            Vector3::zeros(),
        ),
        Other::Sphere { radius, velocity, .. } => (
            Vector3::new(-case.radius, 0.0, 0.0) - case.velocity * t,
            Vector3::new(radius, 0.0, 0.0) - velocity * t,
        ),
    }
}

/// The deck of a case and its `-var` values, those that
/// tests/{lammps,liggghts}/chung_ooi_{wall,pair}.in share: the material, the
/// law's keywords, the step and step count, and the start (suite_start): r,
/// x1, z1, vx, vz, wy on the plane (the wall deck also takes the host's own
/// wall material, which the caller adds); r1, r2, x1, y1, x2, y2, vx1, vy1,
/// wz1, vx2, vy2, wz2 for two spheres of one material.
pub fn suite_vars(case: &Case, step: &FixedStep, steps: u64) -> (&'static str, Vec<(&'static str, String)>) {
    let (p1, p2) = suite_start(case, step);
    let f = |x: f64| format!("{x:e}");
    let m = case.material;
    let mut vars: Vec<(&'static str, String)> = vec![
        ("rho", f(m.density)),
        ("young", f(m.young)),
        ("poisson", f(m.poisson)),
        ("mu", f(case.friction)),
        ("e", f(case.restitution)),
        ("keywords", suite_keywords(case)),
        ("dt", f(step.dt)),
        ("steps", steps.to_string()),
    ];
    match case.other {
        Other::Plane => {
            vars.extend([
                ("r", f(case.radius)),
                ("x1", f(p1.x)),
                ("z1", f(p1.z)),
                ("vx", f(case.velocity.x)),
                ("vz", f(case.velocity.z)),
                ("wy", f(case.spin.y)),
            ]);
            ("chung_ooi_wall.in", vars)
        }
        Other::Sphere {
            material,
            radius,
            velocity,
            spin,
        } => {
            assert_eq!(material, m, "one atom type: one material");
            vars.extend([
                ("r1", f(case.radius)),
                ("r2", f(radius)),
                ("x1", f(p1.x)),
                ("y1", f(p1.y)),
                ("x2", f(p2.x)),
                ("y2", f(p2.y)),
                ("vx1", f(case.velocity.x)),
                ("vy1", f(case.velocity.y)),
                ("wz1", f(case.spin.z)),
                ("vx2", f(velocity.x)),
                ("vy2", f(velocity.y)),
                ("wz2", f(spin.z)),
            ]);
            ("chung_ooi_pair.in", vars)
        }
    }
}

/// The rebound a host's deck printed (the `RESULT` variables that
/// tests/{lammps,liggghts}/chung_ooi_{wall,pair}.in share: m, vx, vz, wy on
/// the plane; m1, m2, vx1, vy1, wz1, vx2, vy2, wz2 for two spheres), and the
/// pair the core's prediction takes: `wall_pair` with the host's mass (the
/// host's m of the sphere, to the digits it prints), or the two spheres' own
/// pair. The host's masses are checked against the case's to 1e-14.
pub fn suite_rebound(case: &Case, r: &std::collections::HashMap<String, f64>, wall_pair: Pair) -> (Rebound, Pair) {
    match case.sphere_pair().unwrap() {
        None => {
            assert!((r["m"] / wall_pair.effective_mass - 1.0).abs() < 1e-14, "{r:?}");
            (
                Rebound {
                    velocity: Vector3::new(r["vx"], 0.0, r["vz"]),
                    spin_1: Vector3::new(0.0, r["wy"], 0.0),
                    spin_2: Vector3::zeros(),
                },
                Pair {
                    effective_mass: r["m"],
                    ..wall_pair
                },
            )
        }
        Some(s) => {
            assert!(
                (r["m1"] / s.mass_i - 1.0).abs() < 1e-14 && (r["m2"] / s.mass_j - 1.0).abs() < 1e-14,
                "{r:?}"
            );
            (
                Rebound {
                    velocity: Vector3::new(r["vx1"] - r["vx2"], r["vy1"] - r["vy2"], 0.0),
                    spin_1: Vector3::new(0.0, 0.0, r["wz1"]),
                    spin_2: Vector3::new(0.0, 0.0, r["wz2"]),
                },
                s.pair,
            )
        }
    }
}

/// A host's rebound of `case` against the core: (the report's line, the
/// worst difference from the core's prediction with the host's pair `pair`,
/// the worst difference from the reference, the same over its bound).
pub fn suite_compare(
    host: &str,
    case: &Case,
    pair: Pair,
    step: &FixedStep,
    rebound: &Rebound,
) -> (String, f64, f64, f64) {
    let core = case.host_prediction(pair, step).unwrap();
    let reference = case.reference().unwrap();
    let scheme = case.scheme(step).unwrap();
    let geometry = suite::geometry_bound(case, &pair, &scheme);
    let h = step.dt / case.hertz(&pair).contact_time;
    let (q, qc, qr) = (
        case.quantities(rebound),
        case.quantities(&core),
        case.quantities(&reference),
    );
    let (mut worst_core, mut worst_reference, mut worst_bound) = (0.0f64, 0.0f64, 0.0f64);
    let mut line = format!("{host} {}:", case.describe());
    for k in 0..q.len() {
        let (dc, dr) = (suite::difference(&q[k], &qc[k]), suite::difference(&q[k], &qr[k]));
        let bound = suite::scheme_bound(case, q[k].name, h) + geometry;
        worst_core = worst_core.max(dc);
        worst_reference = worst_reference.max(dr);
        worst_bound = worst_bound.max(dr / bound);
        line += &format!(
            " {} {:.12} (core {dc:.1e}, reference {:.9} {dr:.1e} of {bound:.1e});",
            q[k].name, q[k].value, qr[k].value
        );
    }
    (line, worst_core, worst_reference, worst_bound)
}

/// Per test, the worst differences from the core and from the reference
/// (relative, and over its bound) of a host's runs, printed as a table.
#[derive(Debug, Default)]
pub struct SuiteTally {
    lines: Vec<String>,
    core: [f64; 9],
    reference: [f64; 9],
    bound: [f64; 9],
}

impl SuiteTally {
    pub fn add(&mut self, case: &Case, (line, core, reference, bound): (String, f64, f64, f64)) {
        let t = case.test as usize;
        self.core[t] = self.core[t].max(core);
        self.reference[t] = self.reference[t].max(reference);
        self.bound[t] = self.bound[t].max(bound);
        self.lines.push(line);
    }

    /// Prints the runs and the table, and checks every run: within
    /// TOLERANCE of the core, within its bound of the reference.
    pub fn check(&self, host: &str) {
        println!("{}", self.lines.join("\n"));
        println!(
            "{host}: test, worst relative difference from the core, from the reference, from the reference / bound"
        );
        for t in 1..9 {
            println!(
                "{host} Test {t}: {:.1e} {:.2e} {:.2}",
                self.core[t], self.reference[t], self.bound[t]
            );
        }
        for t in 1..9 {
            assert!(
                self.core[t] < TOLERANCE,
                "{host} Test {t}: {:e} from the core\n{}",
                self.core[t],
                self.lines.join("\n")
            );
            assert!(
                self.bound[t] <= 1.0,
                "{host} Test {t}: {} of the bound\n{}",
                self.bound[t],
                self.lines.join("\n")
            );
        }
    }
}
