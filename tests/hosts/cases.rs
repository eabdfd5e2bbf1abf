//! The head-on collision cases the host tests share (LIGGGHTS, LAMMPS and
//! the three-host comparison): one case's law and pair in the core's terms,
//! its law keywords (the same words in every deck: the core's names), its
//! elastic contact time, and the core's fixed-step (host-identical)
//! prediction, with which a host's restitution is compared.
#![allow(dead_code)]

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use demcontact_analysis::collision::fixed_step::{self, FixedStep};
use demcontact_analysis::collision::Collision;

pub const YOUNG: f64 = 5e6;
pub const POISSON: f64 = 0.45;
pub const FRICTION: f64 = 0.5;
/// Linear spring stiffness used for `law linear` [N/m].
pub const LINEAR_K: f64 = 2e4;

/// Two spheres (or a sphere and a wall) meeting head-on.
#[derive(Debug, Clone, Copy)]
pub struct Case {
    pub law: NormalModel,
    pub separation: Separation,
    /// Requested restitution.
    pub e: f64,
    /// Normal approach speed [m/s].
    pub v: f64,
    pub r1: f64,
    pub r2: f64,
    pub rho1: f64,
    pub rho2: f64,
    /// Hertz and viscoelastic laws: the speed at which e is calibrated
    /// (`reference_speed`).
    pub v_ref: f64,
}

impl Case {
    /// Equal glass-like spheres (r = 5 mm, 2500 kg/m^3) at `v`, e calibrated
    /// at `v`.
    pub fn equal(law: NormalModel, separation: Separation, e: f64, v: f64) -> Case {
        Case {
            law,
            separation,
            e,
            v,
            r1: 0.005,
            r2: 0.005,
            rho1: 2500.0,
            rho2: 2500.0,
            v_ref: v,
        }
    }

    /// The law's deck keywords, as LIGGGHTS's `model demcontact` options and
    /// LAMMPS's `pair_style demcontact` take them: `law L separation S`, and
    /// the law's own parameter (`stiffness`, `reference_speed`).
    pub fn law_keywords(&self) -> String {
        let mut s = format!("law {} separation {}", self.law.name(), self.separation.name());
        match self.law {
            NormalModel::Linear => s += &format!(" stiffness {LINEAR_K:e}"),
            NormalModel::Hertz | NormalModel::Viscoelastic => s += &format!(" reference_speed {:e}", self.v_ref),
            NormalModel::Tsuji => {}
        }
        s
    }

    /// The law of the case, with the Mindlin tangential spring the decks use.
    pub fn law(&self) -> Law {
        let mut c = LawConfig::new(self.law, self.separation, DampingSpec::Restitution(self.e))
            .with_tangential(TangentialModel::Mindlin, 0.0);
        match self.law {
            NormalModel::Linear => c = c.with_stiffness(LINEAR_K),
            NormalModel::Hertz | NormalModel::Viscoelastic => c = c.with_reference_speed(self.v_ref),
            NormalModel::Tsuji => {}
        }
        Law::new(&c).unwrap()
    }

    /// The two spheres' pair (m* from the nominal masses; a host's own
    /// masses replace it where they are known).
    pub fn pair(&self) -> Pair {
        Pair::from_bodies(
            &Body::sphere(YOUNG, POISSON, self.r1, self.rho1),
            &Body::sphere(YOUNG, POISSON, self.r2, self.rho2),
            FRICTION,
        )
        .unwrap()
    }

    /// Sphere 1 against a flat wall of the same material.
    pub fn wall_pair(&self) -> Pair {
        Pair::from_bodies(
            &Body::sphere(YOUNG, POISSON, self.r1, self.rho1),
            &Body::wall(YOUNG, POISSON),
            FRICTION,
        )
        .unwrap()
    }

    /// The `-var` values of the two-sphere deck, whose variables LAMMPS's and
    /// LIGGGHTS's tests/<host>/two_spheres.in share: the case's spheres and
    /// material, `px` ranks along x, the initial gap [m], the step [s] and
    /// the step count, and the output prefix `pair`. Whole numbers are
    /// written as integers (the decks' `processors` and `run` take them),
    /// the rest as Rust's shortest round-trip `{:e}`.
    pub fn two_spheres_vars(&self, px: usize, gap: f64, dt: f64, steps: u64) -> Vec<(&'static str, String)> {
        let f = |x: f64| {
            if x.fract() == 0.0 && x.abs() < 1e15 {
                format!("{}", x as i64)
            } else {
                format!("{x:e}")
            }
        };
        vec![
            ("px", px.to_string()),
            ("r1", f(self.r1)),
            ("r2", f(self.r2)),
            ("rho1", f(self.rho1)),
            ("rho2", f(self.rho2)),
            ("young", f(YOUNG)),
            ("poisson", f(POISSON)),
            ("e", f(self.e)),
            ("mu", f(FRICTION)),
            ("v", f(self.v)),
            ("gap", f(gap)),
            ("dt", f(dt)),
            ("steps", steps.to_string()),
            ("out", "pair".into()),
        ]
    }
}

/// Elastic contact time at `v0` (linear: π sqrt(m*/k); Hertz: 3.21807 t0,
/// t0 = (m* v0² / k)^{2/5} / v0, k = 4/3 E* sqrt(R*)) [s].
pub fn contact_time(pair: &Pair, law: NormalModel, v0: f64) -> f64 {
    let m = pair.effective_mass;
    match law {
        NormalModel::Linear => std::f64::consts::PI * (m / LINEAR_K).sqrt(),
        _ => {
            let k = 4.0 / 3.0 * pair.effective_young * pair.effective_radius.sqrt();
            3.21807 * (m * v0 * v0 / k).powf(0.4) / v0
        }
    }
}

/// The core's fixed-step (host-identical) prediction: restitution and
/// whether the normal force is attractive at some step.
pub fn fixed_step(law: &Law, pair: &Pair, v0: f64, gap: f64, dt: f64) -> (f64, bool) {
    let c = Collision::new(*law, *pair, v0).unwrap();
    let o = fixed_step::solve(&c, &FixedStep { dt, initial_gap: gap }).unwrap();
    assert!(o.separated);
    (o.restitution, o.attractive_duration > 0.0)
}
