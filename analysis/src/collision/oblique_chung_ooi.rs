//! The benchmark tests of Chung & Ooi (2011, "Benchmark tests for verifying
//! discrete element modelling codes at particle impact level", Granular
//! Matter 13:643–656), Tests 1–8, as cases the core, the report and the hosts'
//! tests share: the paper's materials and impacts, the law (Hertz normal
//! force, Mindlin tangential spring, Coulomb slider, force separation), the
//! core's prediction of a host's rebound in the host scheme, and the
//! references.
//!
//! # Geometry
//! - On a plane ([`Other::Plane`]): the sphere above z = 0, centre velocity
//!   (v_t, 0, −v_n), spin (0, ω, 0). The plane is rigid: E* = E/(1 − ν²),
//!   G* = G/(2 − ν), G = E/(2(1 + ν)) (Mindlin 1949).
//! - Two spheres ([`Other::Sphere`]): sphere 1 at −x, sphere 2 at +x, touching
//!   at the origin, normal n = −x (from 2 to 1), tangential motion along y,
//!   spins about z; the pair from [`Pair::from_bodies`].
//!
//! # References
//! - Tests 1 and 2 (elastic, head-on): Hertz's closed forms of the impact,
//!   δ_m = (15 m* v_n²/(16 E* √R*))^{2/5}, F_m = (4/3) E* √R* δ_m^{3/2},
//!   t_c = 2 (δ_m/v_n) ∫₀¹ du/√(1 − u^{5/2}) = 2.943 28 δ_m/v_n, e = 1
//!   ([`Hertz`]).
//! - Test 3 (damped, head-on): the restitution the damping was calibrated
//!   for (`DampingSpec::Restitution`), checked by the continuous solver
//!   (`demcontact::host_step::reference`).
//! - Tests 4–6 (oblique, spinning, on the plane): the continuous law without
//!   the host scheme ([`super::oblique_reference::WallReference`]), lever arm R;
//!   in gross sliding also rigid-body theory (tests/chung_ooi.rs).
//! - Tests 7–8 (two spheres): [`super::oblique_reference::PairReference`], the
//!   same continuous law for the pair with lever arms R_i, R_j and the normal
//!   of the touch ([`SpherePair::equivalent_wall`]).
//!
//! The host scheme at [`DEFAULT_DIVISIONS`] steps per contact differs from
//! these by the scheme's error (first order in dt for the default end-point
//! tangential increment in the sticking regimes, second order in the normal
//! and sliding parts; docs/physics.md, "Order in dt") and, for the core's
//! contact point in the middle of the overlap (lever arm R − δ/2,
//! [`oblique::solve_host`], [`oblique::solve_pair`]), by O(δ_m/R) in the spin;
//! for two spheres also by the turn of the normal, O(|V_t| t_c/(R_1 + R_2)).

use super::leapfrog::{self, FixedStep};
use super::oblique::{self, Oblique, SpherePair};
use super::oblique_reference::{PairReference, WallReference};
use super::{reference, Collision};
use demcontact::error::Result;
use demcontact::law::{DampingSpec, Law, LawConfig, NormalModel, Separation, TangentialModel};
use demcontact::pair::{Body, Pair};
use nalgebra::Vector3;

/// Steps per Hertz contact time of the tables and the host runs (dt = t_c/100).
pub const DEFAULT_DIVISIONS: f64 = 100.0;
/// RK4 steps per phase of the continuous references (tests/tangential_order.rs:
/// 2000 and 4000 agree to 6e-12 of the rebound spin).
pub const REFERENCE_STEPS: usize = 2000;
/// The touch phase of every run: the first contact step sees δ = (1 − 0.3) v_n dt.
pub const PHASE: f64 = 0.3;

/// An isotropic elastic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    pub name: &'static str,
    /// E \[Pa\]
    pub young: f64,
    /// ν
    pub poisson: f64,
    /// ρ \[kg/m³\]
    pub density: f64,
}

const fn material(name: &'static str, young: f64, poisson: f64, density: f64) -> Material {
    Material {
        name,
        young,
        poisson,
        density,
    }
}

// The materials of the paper's Table 1, by test (Test 6's nylon excepted).
/// Test 1 (Sect. 3.1): glass spheres.
pub const GLASS: Material = material("glass", 4.8e10, 0.20, 2800.0);
/// Test 1: limestone spheres.
pub const LIMESTONE: Material = material("limestone", 2.0e10, 0.25, 2500.0);
/// Test 2 (Sect. 3.2): aluminium alloy.
pub const AL_ALLOY_TEST2: Material = material("Al alloy", 7.0e10, 0.30, 2699.0);
/// Test 2: magnesium alloy.
pub const MG_ALLOY: Material = material("Mg alloy", 4.0e10, 0.35, 1800.0);
/// Tests 3 and 4 (Sects. 3.3, 3.4): aluminium oxide (alumina).
pub const ALUMINA: Material = material("alumina", 3.8e11, 0.23, 4000.0);
/// Test 3: cast iron.
pub const CAST_IRON: Material = material("cast iron", 1.0e11, 0.25, 7000.0);
/// Test 5 (Sect. 3.5): steel.
pub const STEEL: Material = material("steel", 2.08e11, 0.30, 7850.0);
/// Test 5: polyethylene.
pub const POLYETHYLENE: Material = material("polyethylene", 1.0e9, 0.40, 1400.0);
/// Tests 6–8 (Sects. 3.6–3.8): aluminium alloy.
pub const AL_ALLOY: Material = material("Al alloy", 7.0e10, 0.33, 2700.0);
/// Test 6: the second, soft material of the spin sweep, nylon (values
/// chosen here for a polymer sphere, not checked against the paper's table;
/// PySPH's implementation of Chung & Ooi's Test 8 takes the same E, ν and ρ
/// for its nylon, github.com/dineshadepu/pysph,
/// pysph/examples/dem/discontinuous_dem/chung_test_8.py).
pub const NYLON: Material = material("nylon", 2.5e9, 0.40, 1000.0);
/// Test 7: copper.
pub const COPPER: Material = material("copper", 1.2e11, 0.35, 8900.0);

/// The other body of an impact (module docs, "Geometry").
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Other {
    /// The rigid plane z = 0.
    Plane,
    /// A second sphere at +x.
    Sphere {
        material: Material,
        radius: f64,
        velocity: Vector3<f64>,
        spin: Vector3<f64>,
    },
}

/// One impact of the suite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// The paper's test number, 1–8.
    pub test: u8,
    /// Sphere 1.
    pub material: Material,
    pub radius: f64,
    pub friction: f64,
    /// The restitution the normal damping is calibrated for (1: elastic).
    pub restitution: f64,
    /// Sphere 1's centre velocity and spin before the contact.
    pub velocity: Vector3<f64>,
    pub spin: Vector3<f64>,
    pub other: Other,
}

fn plane(test: u8, material: Material, radius: f64, friction: f64, velocity: Vector3<f64>, spin: Vector3<f64>) -> Case {
    Case {
        test,
        material,
        radius,
        friction,
        restitution: 1.0,
        velocity,
        spin,
        other: Other::Plane,
    }
}

/// Every case of Tests 1–8, a few per test (the sweeps' ends and middle).
pub fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    let z = Vector3::zeros();
    // Test 1 (Sect. 3.1): two identical spheres, R = 0.01 m, head-on at
    // 10 m/s each; elastic.
    for m in [GLASS, LIMESTONE] {
        let other = Other::Sphere {
            material: m,
            radius: 0.01,
            velocity: Vector3::new(-10.0, 0.0, 0.0),
            spin: z,
        };
        v.push(Case {
            other,
            ..plane(1, m, 0.01, 0.35, Vector3::new(10.0, 0.0, 0.0), z)
        });
    }
    // Test 2 (Sect. 3.2): a sphere of R = 0.1 m on the rigid plane at 0.2 m/s.
    for m in [AL_ALLOY_TEST2, MG_ALLOY] {
        v.push(plane(2, m, 0.1, 0.0, Vector3::new(0.0, 0.0, -0.2), z));
    }
    // Test 3 (Sect. 3.3): R = 2.5 mm on the plane at 3.9 m/s, e from 0.2 to 0.8.
    for m in [ALUMINA, CAST_IRON] {
        for e in [0.2, 0.5, 0.8] {
            v.push(Case {
                restitution: e,
                ..plane(3, m, 2.5e-3, 0.0, Vector3::new(0.0, 0.0, -3.9), z)
            });
        }
    }
    // Test 4 (Sect. 3.4, Table 1): alumina, μ = 0.092, 3.9 m/s at θ from the
    // normal (the full sweep in tests/chung_ooi.rs and tests/*_oblique.rs).
    for deg in [5.0f64, 45.0] {
        let (s, c) = deg.to_radians().sin_cos();
        v.push(plane(
            4,
            ALUMINA,
            2.5e-3,
            0.092,
            Vector3::new(3.9 * s, 0.0, -3.9 * c),
            z,
        ));
    }
    // Test 5 (Sect. 3.5): R = 10 µm, μ = 0.3, v_n = 5 m/s, tangential
    // velocities from 0.1 to 70 m/s; here 0.5, 5 and 30 m/s.
    for m in [STEEL, POLYETHYLENE] {
        for vt in [0.5, 5.0, 30.0] {
            v.push(plane(5, m, 1e-5, 0.3, Vector3::new(vt, 0.0, -5.0), z));
        }
    }
    // Test 6 (Sect. 3.6): R = 0.1 m, μ = 0.4, v_n = 0.2 m/s, spins from
    // 0.175 to 21 rad/s; here 0.5, 5 and 21 rad/s.
    for m in [AL_ALLOY, NYLON] {
        for w in [0.5, 5.0, 21.0] {
            v.push(plane(
                6,
                m,
                0.1,
                0.4,
                Vector3::new(0.0, 0.0, -0.2),
                Vector3::new(0.0, w, 0.0),
            ));
        }
    }
    // Test 7 (Sect. 3.7): two identical spheres, R = 0.1 m, μ = 0.4,
    // head-on at 0.2 m/s each, both spinning at ω about the same axis (their
    // surfaces slide at 2 ω R), ω from 0.175 to 22 rad/s; here 0.5, 5, 21.
    for m in [AL_ALLOY, COPPER] {
        for w in [0.5, 5.0, 21.0] {
            let spin = Vector3::new(0.0, 0.0, w);
            let other = Other::Sphere {
                material: m,
                radius: 0.1,
                velocity: Vector3::new(-0.2, 0.0, 0.0),
                spin,
            };
            v.push(Case {
                other,
                ..plane(7, m, 0.1, 0.4, Vector3::new(0.2, 0.0, 0.0), spin)
            });
        }
    }
    // Test 8 (Sect. 3.8): two spheres of different sizes with a tangential
    // velocity; the sizes, R = 0.1 m hitting R = 0.05 m at rest, both Al
    // alloy, μ = 0.4 and v_n = 0.2 m/s as in Test 7, are chosen here (a radius
    // ratio of 2), with tangential velocities 0.02, 0.2 and 1 m/s.
    for vt in [0.02, 0.2, 1.0] {
        let other = Other::Sphere {
            material: AL_ALLOY,
            radius: 0.05,
            velocity: z,
            spin: z,
        };
        v.push(Case {
            other,
            ..plane(8, AL_ALLOY, 0.1, 0.4, Vector3::new(0.2, vt, 0.0), z)
        });
    }
    v
}

/// The cases of test `test`.
pub fn cases_of(test: u8) -> Vec<Case> {
    cases().into_iter().filter(|c| c.test == test).collect()
}

/// Hertz's closed forms of an elastic head-on impact (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hertz {
    pub max_overlap: f64,
    pub peak_force: f64,
    pub contact_time: f64,
}

/// 2 ∫₀¹ du/√(1 − u^{5/2}) = (4/5) B(2/5, 1/2) = (4/5) Γ(2/5) Γ(1/2)/Γ(9/10).
pub const HERTZ_TIME: f64 = 2.943_275_184_324_705;

impl Hertz {
    pub fn of(pair: &Pair, vn: f64) -> Hertz {
        let (m, r, e) = (pair.effective_mass, pair.effective_radius, pair.effective_young);
        let dm = (15.0 * m * vn * vn / (16.0 * e * r.sqrt())).powf(0.4);
        Hertz {
            max_overlap: dm,
            peak_force: 4.0 / 3.0 * e * r.sqrt() * dm.powf(1.5),
            contact_time: HERTZ_TIME * dm / vn,
        }
    }
}

/// A rebound: the relative centre velocity (sphere 1 minus the other body)
/// and both spins (the plane's is 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rebound {
    pub velocity: Vector3<f64>,
    pub spin_1: Vector3<f64>,
    pub spin_2: Vector3<f64>,
}

impl Case {
    /// The law: Hertz, force separation, elastic or with the constant
    /// dashpot calibrated to [`Case::restitution`] at the case's impact speed
    /// (the Hertz dashpot's e depends on the speed), Mindlin's spring
    /// without dashpot.
    pub fn law(&self) -> Result<Law> {
        let config = if self.restitution < 1.0 {
            LawConfig::new(
                NormalModel::Hertz,
                Separation::Force,
                DampingSpec::Restitution(self.restitution),
            )
            .with_reference_speed(self.normal_speed())
        } else {
            LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
        };
        Law::new(&config.with_tangential(TangentialModel::Mindlin, 0.0))
    }

    /// Sphere 1's body.
    pub fn sphere(&self) -> Body {
        let m = self.material;
        Body::sphere(m.young, m.poisson, self.radius, m.density)
    }

    /// Sphere 2's body, if any.
    pub fn second(&self) -> Option<Body> {
        match self.other {
            Other::Plane => None,
            Other::Sphere {
                material: m, radius, ..
            } => Some(Body::sphere(m.young, m.poisson, radius, m.density)),
        }
    }

    /// The pair: on the plane the rigid plane's E* = E/(1 − ν²), G* = G/(2 − ν);
    /// of two spheres [`Pair::from_bodies`].
    pub fn pair(&self) -> Result<Pair> {
        let s = self.sphere();
        match self.second() {
            None => {
                let (e, nu) = (self.material.young, self.material.poisson);
                Ok(Pair {
                    effective_mass: s.mass,
                    effective_radius: self.radius,
                    effective_young: e / (1.0 - nu * nu),
                    effective_shear: e / (2.0 * (1.0 + nu)) / (2.0 - nu),
                    friction: self.friction,
                })
            }
            Some(b) => Pair::from_bodies(&s, &b, self.friction),
        }
    }

    /// The unit normal at the touch, from the other body to sphere 1.
    pub fn normal(&self) -> Vector3<f64> {
        match self.other {
            Other::Plane => Vector3::z(),
            Other::Sphere { .. } => -Vector3::x(),
        }
    }

    /// Relative centre velocity before the contact.
    pub fn relative_velocity(&self) -> Vector3<f64> {
        match self.other {
            Other::Plane => self.velocity,
            Other::Sphere { velocity, .. } => self.velocity - velocity,
        }
    }

    /// Normal approach speed v_n.
    pub fn normal_speed(&self) -> f64 {
        -self.relative_velocity().dot(&self.normal())
    }

    /// Hertz's closed forms for `pair` at the case's v_n.
    pub fn hertz(&self, pair: &Pair) -> Hertz {
        Hertz::of(pair, self.normal_speed())
    }

    /// The step of `divisions` steps per Hertz contact time, with the gap
    /// before the touch of [`PHASE`].
    pub fn step(&self, pair: &Pair, divisions: f64) -> FixedStep {
        let dt = self.hertz(pair).contact_time / divisions;
        FixedStep {
            dt,
            initial_gap: PHASE * self.normal_speed() * dt,
        }
    }

    /// The impact on the plane with `pair` (a host's pair).
    pub fn oblique(&self, pair: Pair) -> Result<Oblique> {
        let v = self.velocity;
        Oblique::new(self.law()?, pair, -v.z, Vector3::new(v.x, v.y, 0.0), self.spin)
    }

    /// The two-sphere impact, `None` on the plane.
    pub fn sphere_pair(&self) -> Result<Option<SpherePair>> {
        let (b, spin_2) = match (self.second(), self.other) {
            (Some(b), Other::Sphere { spin, .. }) => (b, spin),
            _ => return Ok(None),
        };
        SpherePair::new(
            self.law()?,
            (&self.sphere(), &b),
            self.friction,
            self.normal(),
            self.relative_velocity(),
            (self.spin, spin_2),
        )
        .map(Some)
    }

    /// The core's prediction of a host's rebound: the host scheme with the
    /// core's contact point ([`oblique::solve_host`], [`oblique::solve_pair`])
    /// with `pair` (on the plane: the host's; two spheres: the case's) at `step`.
    pub fn host_prediction(&self, pair: Pair, step: &FixedStep) -> Result<Rebound> {
        match self.sphere_pair()? {
            None => {
                let out = oblique::solve_host(&self.oblique(pair)?, step)?;
                Ok(Rebound {
                    velocity: out.velocity,
                    spin_1: out.spin,
                    spin_2: Vector3::zeros(),
                })
            }
            Some(s) => {
                let out = oblique::solve_pair(&s, step)?;
                Ok(Rebound {
                    velocity: out.relative_velocity,
                    spin_1: out.spin_i,
                    spin_2: out.spin_j,
                })
            }
        }
    }

    /// The host scheme with the lever arm R and, for two spheres, the normal
    /// held at the touch ([`oblique::solve`] of the plane or of the
    /// equivalent wall): the scheme alone, without the contact point's
    /// geometry, the part of [`Case::host_prediction`] the references measure.
    pub fn scheme(&self, step: &FixedStep) -> Result<Rebound> {
        match self.sphere_pair()? {
            None => {
                let out = oblique::solve(&self.oblique(self.pair()?)?, step)?;
                Ok(Rebound {
                    velocity: out.velocity,
                    spin_1: out.spin,
                    spin_2: Vector3::zeros(),
                })
            }
            Some(s) => {
                let wall = s.equivalent_wall()?;
                let out = oblique::solve(&wall.oblique, step)?;
                let (velocity, spin_1, spin_2) = s.from_equivalent_wall(&wall, &out.velocity, &out.spin);
                Ok(Rebound {
                    velocity,
                    spin_1,
                    spin_2,
                })
            }
        }
    }

    /// The reference rebound (module docs, "References"): damped head-on
    /// impacts from the continuous solver's e, elastic ones from the
    /// continuous oblique law.
    pub fn reference(&self) -> Result<Rebound> {
        let pair = self.pair()?;
        if self.restitution < 1.0 {
            let e = reference::solve(&Collision::new(self.law()?, pair, self.normal_speed())?)?.restitution;
            let v = self.relative_velocity();
            let n = self.normal();
            return Ok(Rebound {
                velocity: v - n * ((1.0 + e) * v.dot(&n)),
                spin_1: self.spin,
                spin_2: self.spin_2(),
            });
        }
        match self.sphere_pair()? {
            None => {
                let r = WallReference::solve(&self.oblique(pair)?, REFERENCE_STEPS)?;
                Ok(Rebound {
                    velocity: r.velocity,
                    spin_1: r.spin,
                    spin_2: Vector3::zeros(),
                })
            }
            Some(s) => {
                let r = PairReference::solve(&s, REFERENCE_STEPS)?;
                Ok(Rebound {
                    velocity: r.relative_velocity,
                    spin_1: r.spin_i,
                    spin_2: r.spin_j,
                })
            }
        }
    }

    fn spin_2(&self) -> Vector3<f64> {
        match self.other {
            Other::Plane => Vector3::zeros(),
            Other::Sphere { spin, .. } => spin,
        }
    }

    /// Tangential velocity of the contact point of the rigid spheres, V + (R_1 ω_1 + R_2 ω_2) × (−n)
    /// (the plane: R_2 ω_2 = 0), without its normal part.
    pub fn contact_velocity(
        &self,
        velocity: &Vector3<f64>,
        spin_1: &Vector3<f64>,
        spin_2: &Vector3<f64>,
    ) -> Vector3<f64> {
        let n = self.normal();
        let r2 = match self.other {
            Other::Plane => 0.0,
            Other::Sphere { radius, .. } => radius,
        };
        let c = velocity + (spin_1 * self.radius + spin_2 * r2).cross(&-n);
        c - n * c.dot(&n)
    }

    /// Whether the contact point slides tangentially at the touch.
    pub fn oblique_impact(&self) -> bool {
        self.contact_velocity(&self.relative_velocity(), &self.spin, &self.spin_2())
            .norm()
            > 0.0
    }

    /// The compared quantities of a rebound, each with the scale its
    /// differences are taken relative to: e_n = −V'·n/(V·n); with tangential
    /// motion e_t = c'·ĉ/|c| (c the contact point's tangential velocity before),
    /// and the spins' components on the axis n × ĉ (the axis the tangential
    /// force turns them about), on the scale (|c| + v_n)/R_1.
    pub fn quantities(&self, r: &Rebound) -> Vec<Quantity> {
        let n = self.normal();
        let vn = self.normal_speed();
        let mut q = vec![Quantity {
            name: "e_n",
            value: r.velocity.dot(&n) / vn,
            scale: 1.0,
        }];
        if self.oblique_impact() {
            let c = self.contact_velocity(&self.relative_velocity(), &self.spin, &self.spin_2());
            let chat = c / c.norm();
            let axis = n.cross(&chat);
            let scale = (c.norm() + vn) / self.radius;
            q.push(Quantity {
                name: "e_t",
                value: self.contact_velocity(&r.velocity, &r.spin_1, &r.spin_2).dot(&chat) / c.norm(),
                scale: 1.0,
            });
            q.push(Quantity {
                name: "ω_1",
                value: r.spin_1.dot(&axis),
                scale,
            });
            if self.second().is_some() {
                q.push(Quantity {
                    name: "ω_2",
                    value: r.spin_2.dot(&axis),
                    scale,
                });
            }
        }
        q
    }

    /// One line naming the case.
    pub fn describe(&self) -> String {
        let swept = match self.test {
            3 => format!("e = {}", self.restitution),
            4 => format!("θ = {:.0}°", (self.velocity.x / -self.velocity.z).atan().to_degrees()),
            5 => format!("v_t = {} m/s", self.velocity.x),
            6 => format!("ω = {} rad/s", self.spin.y),
            7 => format!("ω = {} rad/s", self.spin.z),
            8 => format!("v_t = {} m/s", self.velocity.y),
            _ => format!("v_n = {} m/s", self.normal_speed()),
        };
        format!("Test {} {} {swept}", self.test, self.material.name)
    }
}

/// A compared quantity: its value and the scale its differences are
/// relative to.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quantity {
    pub name: &'static str,
    pub value: f64,
    pub scale: f64,
}

/// The relative difference of `a` from `b` on their scale: |a − b|/max(|b|, scale).
pub fn difference(a: &Quantity, b: &Quantity) -> f64 {
    (a.value - b.value).abs() / b.value.abs().max(b.scale)
}

/// The host scheme's error bound for `quantity` at dt = `dt_over_tc` t_c
/// (against the continuous reference with the lever arm R): e_n of an
/// elastic impact is second order, 0.1 (dt/t_c)² (measured 6.0e-6 at t_c/100,
/// 1.1e-6 at t_c/200); of a damped one first order (point evaluation of the
/// dashpot; docs/physics.md, "Step-averaged force"), 0.2 dt/t_c (measured
/// 1.0e-3 at t_c/100 for e = 0.2); the tangential quantities first order
/// (the default end-point increment while the contact sticks; docs/physics.md,
/// "Order in dt"), 3 dt/t_c (measured 2.4e-2 at t_c/100, e_t of Test 6 in
/// nylon at 0.5 rad/s), second order where it slides throughout.
pub fn scheme_bound(case: &Case, quantity: &str, dt_over_tc: f64) -> f64 {
    match quantity {
        "e_n" if case.restitution < 1.0 => 0.2 * dt_over_tc,
        "e_n" => 0.1 * dt_over_tc * dt_over_tc,
        _ => 3.0 * dt_over_tc,
    }
}

/// The bound of what the core's contact point and, for two spheres, the
/// turn of the normal change against the lever arm R and the normal of the
/// touch ([`Case::host_prediction`] against [`Case::scheme`]): the arm
/// R − δ/2 changes the torque and the contact point's velocity by at most
/// δ_m/(2 R_min) each, 2 δ_m/R_min together with the stick regimes' e_t,
/// a difference of comparable terms (measured 1.2 δ_m/R, Test 5 in
/// polyethylene at 0.5 m/s); the normal turns by φ = |V_t| t_c/(R_1 + R_2)
/// (|V_t| the larger of the centres' relative tangential speeds before and
/// after), which moves e_n and e_t by up to φ (1 + |V_t|/v_n) each; twice that
/// (measured 0.4 of it, Test 8 at 1 m/s).
pub fn geometry_bound(case: &Case, pair: &Pair, scheme: &Rebound) -> f64 {
    let hertz = case.hertz(pair);
    let mut r_min = case.radius;
    let mut turn = 0.0;
    if let Other::Sphere { radius, .. } = case.other {
        r_min = r_min.min(radius);
        let n = case.normal();
        let tangential = |v: &Vector3<f64>| (v - n * v.dot(&n)).norm();
        let vt = tangential(&case.relative_velocity()).max(tangential(&scheme.velocity));
        let phi = vt * hertz.contact_time / (case.radius + radius);
        turn = 2.0 * phi * (1.0 + vt / case.normal_speed());
    }
    if !case.oblique_impact() && turn == 0.0 {
        return 0.0;
    }
    2.0 * hertz.max_overlap / r_min + turn
}

/// One row of a table: a quantity, its reference, the core's value, the
/// error and its bound.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub case: String,
    pub quantity: String,
    pub reference: f64,
    pub value: f64,
    pub error: f64,
    /// [`scheme_bound`] + [`geometry_bound`]; for Hertz's t_c, F_m and δ_m the
    /// step (t_c) and the sampling of the largest step (F_m, δ_m) besides.
    pub bound: f64,
}

/// The rows of `case` at `divisions` steps per contact: the rebound
/// quantities of the core's host prediction (what a host running the
/// core's law gets) against the reference, and for the head-on elastic Tests
/// 1 and 2 Hertz's t_c, F_m and δ_m against the host scheme's (contact time:
/// engaged steps × dt, within a step of the continuous one; F_m and δ_m: the
/// largest of the steps, within (π²/8)(dt/t_c)² of the peak of a half sine
/// of period 2 t_c, plus the scheme's second-order error).
pub fn rows(case: &Case, divisions: f64) -> Result<Vec<Row>> {
    let pair = case.pair()?;
    let step = case.step(&pair, divisions);
    let (host, scheme, reference) = (
        case.host_prediction(pair, &step)?,
        case.scheme(&step)?,
        case.reference()?,
    );
    let geometry = geometry_bound(case, &pair, &scheme);
    let h = 1.0 / divisions;
    let mut rows = Vec::new();
    for (q, r) in case.quantities(&host).iter().zip(case.quantities(&reference).iter()) {
        rows.push(Row {
            case: case.describe(),
            quantity: q.name.to_string(),
            reference: r.value,
            value: q.value,
            error: difference(q, r),
            bound: scheme_bound(case, q.name, h) + geometry,
        });
    }
    if case.test <= 2 {
        let hertz = case.hertz(&pair);
        let out = leapfrog::solve_unadvised(&Collision::new(case.law()?, pair, case.normal_speed())?, &step)?;
        let sampled = std::f64::consts::PI.powi(2) / 8.0 * h * h + 0.1 * h * h;
        for (name, r, v, bound) in [
            ("t_c [s]", hertz.contact_time, out.contact_time, h),
            ("F_m [N]", hertz.peak_force, out.peak_force, sampled),
            ("δ_m [m]", hertz.max_overlap, out.max_overlap, sampled),
        ] {
            rows.push(Row {
                case: case.describe(),
                quantity: name.to_string(),
                reference: r,
                value: v,
                error: (v / r - 1.0).abs(),
                bound,
            });
        }
    }
    Ok(rows)
}
