//! What the three hosts' step-average tests share (host part):
//! the head-on collisions they run, the core's host-identical prediction
//! for each, and the targets on the achieved restitution.
//!
//! Cases: Tsuji, linear and Hertz (+ constant dashpot) under the force
//! criterion, e = 0.5 requested, 1 m/s; two equal spheres, two unequal ones
//! (sizes and densities), a sphere on a flat wall; dt = t_c/30 and t_c/100
//! (and t_c/50 for the step average), t_c the contact time of the collision itself (the core's
//! reference solution: what "steps per contact" counts, as in
//! `demcontact accuracy`); `integration point` and `step_average`.
//!
//! Checks, per host run:
//! - the host's e equals the core's fixed-step prediction (the host scheme,
//!   `collision::fixed_step::solve`, same law, pair, dt and initial gap) to
//!   1e-9 relative, the tolerance of the existing host tests (rounding of the
//!   per-body update and the digits the host prints are far below it);
//! - with step_average, |e − e_requested| is within the targets:
//!   5e-4 at t_c/50 and 1e-4 at t_c/100, for the host's touch phase and for
//!   the worst of 16 touch phases of the same prediction (t_c/30: reported,
//!   no target).
#![allow(dead_code)]
// `!(x <= t)` on purpose: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use demcontact::{Body, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use demcontact_analysis::collision::fixed_step::{self, FixedStep};
use demcontact_analysis::collision::{reference, Collision, Outcome};

pub const YOUNG: f64 = 5e6;
pub const POISSON: f64 = 0.45;
pub const FRICTION: f64 = 0.5;
/// Spring stiffness of `law linear` [N/m].
pub const LINEAR_K: f64 = 2e4;
/// Requested restitution and impact speed [m/s] (Hertz: also its
/// reference speed, where the request holds).
pub const E: f64 = 0.5;
pub const SPEED: f64 = 1.0;

pub const LAWS: [NormalModel; 3] = [NormalModel::Tsuji, NormalModel::Linear, NormalModel::Hertz];
pub const INTEGRATIONS: [Integration; 2] = [Integration::Point, Integration::StepAverage];
/// Steps per contact: t_c/30 and t_c/100 for both integrations, t_c/50 (a
/// target) for the step average.
pub fn steps_per_contact(integration: Integration) -> &'static [f64] {
    match integration {
        Integration::Point => &[30.0, 100.0],
        Integration::StepAverage => &[30.0, 50.0, 100.0],
    }
}

/// The target on |e − e_requested| at `steps` per contact, if any.
pub fn target(steps: f64) -> Option<f64> {
    if steps == 50.0 {
        Some(5e-4)
    } else if steps == 100.0 {
        Some(1e-4)
    } else {
        None
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Geometry {
    /// Two spheres R = 5 mm, 2500 kg/m^3.
    Equal,
    /// R = 4 mm, 7800 kg/m^3 against R = 7 mm, 2500 kg/m^3.
    Unequal,
    /// A sphere R = 5 mm, 2500 kg/m^3 on a flat immovable wall.
    Wall,
}

pub const GEOMETRIES: [Geometry; 3] = [Geometry::Equal, Geometry::Unequal, Geometry::Wall];

impl Geometry {
    /// (radius, density) of body 1 and of body 2 (None: the wall).
    pub fn bodies(self) -> ((f64, f64), Option<(f64, f64)>) {
        match self {
            Geometry::Equal => ((0.005, 2500.0), Some((0.005, 2500.0))),
            Geometry::Unequal => ((0.004, 7800.0), Some((0.007, 2500.0))),
            Geometry::Wall => ((0.005, 2500.0), None),
        }
    }
    /// The core's pair (masses from radius and density).
    pub fn pair(self) -> Pair {
        let ((r1, rho1), other) = self.bodies();
        let b1 = Body::sphere(YOUNG, POISSON, r1, rho1);
        let b2 = match other {
            Some((r2, rho2)) => Body::sphere(YOUNG, POISSON, r2, rho2),
            None => Body::wall(YOUNG, POISSON),
        };
        Pair::from_bodies(&b1, &b2, FRICTION).unwrap()
    }
    pub fn name(self) -> &'static str {
        match self {
            Geometry::Equal => "equal spheres",
            Geometry::Unequal => "unequal spheres",
            Geometry::Wall => "sphere-wall",
        }
    }
}

pub fn law_name(m: NormalModel) -> &'static str {
    m.name()
}

/// The law every host builds for `law` (force criterion, e = 0.5, Mindlin
/// tangential spring: head-on, it carries no force).
pub fn law(law: NormalModel, integration: Integration) -> Law {
    let mut c = LawConfig::new(law, Separation::Force, DampingSpec::Restitution(E))
        .with_tangential(TangentialModel::Mindlin, 0.0)
        .with_integration(integration);
    match law {
        NormalModel::Linear => c = c.with_stiffness(LINEAR_K),
        NormalModel::Hertz | NormalModel::Viscoelastic => c = c.with_reference_speed(SPEED),
        NormalModel::Tsuji => {}
    }
    Law::new(&c).unwrap()
}

/// The contact time of the collision [s] (the core's reference solution;
/// the same for both integrations: it is the law's, not the scheme's).
pub fn contact_time(m: NormalModel, pair: &Pair) -> f64 {
    let c = Collision::new(law(m, Integration::Point), *pair, SPEED).unwrap();
    reference::solve(&c).unwrap().contact_time
}

/// The core's host-identical prediction.
pub fn predict(m: NormalModel, integration: Integration, pair: &Pair, v0: f64, gap: f64, dt: f64) -> Outcome {
    let c = Collision::new(law(m, integration), *pair, v0).unwrap();
    let o = fixed_step::solve(&c, &FixedStep { dt, initial_gap: gap }).unwrap();
    assert!(o.separated, "{m:?} {integration:?}: no separation at dt {dt}");
    o
}

/// max |e − E| of the prediction over 16 touch phases (k + 1/2)/16 of a step.
pub fn worst_over_phases(m: NormalModel, integration: Integration, pair: &Pair, dt: f64) -> f64 {
    (0..16)
        .map(|k| {
            let gap = (3.0 + (k as f64 + 0.5) / 16.0) * SPEED * dt;
            (predict(m, integration, pair, SPEED, gap, dt).restitution - E).abs()
        })
        .fold(0.0, f64::max)
}

/// Steps that cover the approach over `gap` and the contact (3 t_c).
pub fn steps(gap: f64, tc: f64, dt: f64) -> u64 {
    ((gap / SPEED + 3.0 * tc) / dt).ceil() as u64 + 10
}

/// The initial gap of a host run: 7.3 steps of approach, a touch inside a
/// step (a touch on a step boundary is ill-conditioned: rounding decides
/// which step is the first contact step).
pub fn gap(dt: f64) -> f64 {
    7.3 * SPEED * dt
}

/// One host run of a case, checked against the core. Returns the report
/// line; failures are pushed to `failures`.
pub struct Check<'a> {
    pub host: &'a str,
    pub law: NormalModel,
    pub geometry: Geometry,
    pub integration: Integration,
    pub steps_per_contact: f64,
    pub dt: f64,
    pub gap: f64,
    /// The pair with the masses the host computed.
    pub pair: Pair,
    /// The impact speed the host had at the start.
    pub v0: f64,
    /// The host's restitution.
    pub e: f64,
}

impl Check<'_> {
    pub fn run(&self, failures: &mut Vec<String>) -> String {
        let pred = predict(self.law, self.integration, &self.pair, self.v0, self.gap, self.dt);
        let rel = (self.e - pred.restitution).abs() / pred.restitution;
        let worst = worst_over_phases(self.law, self.integration, &self.pair, self.dt);
        let what = format!(
            "{} {} {} {} t_c/{}",
            self.host,
            law_name(self.law),
            self.geometry.name(),
            self.integration.name(),
            self.steps_per_contact
        );
        let line = format!(
            "{what}: e {:.12} core {:.12} (rel {rel:.1e}); |e - {E}| {:.2e}, worst of 16 phases {worst:.2e}",
            self.e,
            pred.restitution,
            (self.e - E).abs()
        );
        if !(rel < 1e-9) {
            failures.push(format!("{line}: host differs from the core's prediction"));
        }
        if self.integration == Integration::StepAverage {
            if let Some(t) = target(self.steps_per_contact) {
                if !((self.e - E).abs() <= t) {
                    failures.push(format!("{line}: |e - {E}| above the target {t:e}"));
                }
                if !(worst <= t) {
                    failures.push(format!("{line}: worst phase above the target {t:e}"));
                }
            }
        }
        line
    }
}

/// The end of a host's step-average test: prints its report and its docs
/// table (`table`), then fails with every failure it collected.
pub fn conclude(host: &str, report: &[String], rows: &[(String, f64, f64)], failures: &[String]) {
    eprintln!("{}", report.join("\n"));
    eprintln!(
        "{}",
        table(
            &format!(
                "{host}, two equal spheres R = 5 mm, 2500 kg/m^3, E = 5 MPa, nu = 0.45, 1 m/s, \
                 requested e = {E}, force criterion; t_c = the collision's contact time"
            ),
            rows
        )
    );
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// The host table of docs (requested e against achieved e at t_c/30 and
/// t_c/100): rows of (label, e at t_c/30, e at t_c/100).
pub fn table(title: &str, rows: &[(String, f64, f64)]) -> String {
    let mut s = format!("{title}\n\n| law | e at t_c/30 (e - {E}) | e at t_c/100 (e - {E}) |\n|---|---|---|\n");
    for (label, a, b) in rows {
        s += &format!("| {label} | {a:.6} ({:+.1e}) | {b:.6} ({:+.1e}) |\n", a - E, b - E);
    }
    s
}
