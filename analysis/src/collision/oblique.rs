//! Oblique impacts of a sphere on a flat wall: translation and rotation
//! integrated with the host scheme through [`Law::evaluate`], and the
//! normalisation of Maw, Barber & Fawcett (1976, Wear 38:101).
//!
//! # Setting
//! The wall is the plane z = 0 with unit normal n = +z (from the wall j to
//! the sphere i); the sphere has mass m = m*, radius R = R* (the pair of a
//! sphere and a wall) and the moment of inertia of a solid sphere,
//! I = (2/5) m R². Its centre is at height z, so the overlap is δ = R − z.
//! The contact point lies at r = −R n from the centre; its velocity, the
//! relative velocity the law sees, is v_c = v + ω × r, and the force F on the
//! sphere acts there: torque T = r × F. The contact's power on the sphere is
//! then F·v + T·ω = F·(v + ω × r) = F·v_c, the power the law's energy
//! statements are about (docs/physics.md, "Tangential spring"). The core puts
//! the contact point in the middle of the overlap, at R − δ/2 from the centre
//! ([`demcontact::pair::lever_arm`]; docs/physics.md, "Contact point and lever
//! arms"), and every host's shim uses that arm ([`solve_host`], [`Arm`]). The
//! lever arm R of [`solve`] makes the effective mass of the contact point's
//! tangential motion exactly m/(1 + m R²/I) = (2/7) m, the value Maw et al.'s
//! normalisation is written with (its closed forms hold to round-off with it);
//! the two differ by O(δ/R) in the spin (Test 4 of Chung & Ooi: 1.0e-3 at 45°,
//! 9.1e-3 at 5°, where the contact sticks part of the time), and
//! the power identity above holds for any arm used both in v_c and in T.
//!
//! # The host scheme ([`solve`])
//! As [`super::fixed_step`], now for translation and rotation (LIGGGHTS
//! `fix nve/sphere`, YADE `NewtonIntegrator`): the force of step k is
//! evaluated once, from the position x_k and the half-step velocities
//! v_{k−1/2}, ω_{k−1/2}, then
//!
//! ```text
//! v_{k+1/2} = v_{k−1/2} + dt F_k / m
//! ω_{k+1/2} = ω_{k−1/2} + dt T_k / I
//! x_{k+1}   = x_k + dt v_{k+1/2}
//! ```
//!
//! The pair is evaluated only while δ_k > 0 (the host's neighbour test); the
//! impact is over at the first step with δ_k ≤ 0 after the touch. Before and
//! after the contact no force acts, so the half-step velocities are the
//! free-flight velocities and the kinetic energies ½ m |v|² + ½ I |ω|² are
//! exact for the discrete motion.
//!
//! # Normalisation (Maw, Barber & Fawcett 1976; Thornton et al. 2013)
//! With c the tangential velocity of the contact point and v_n the normal
//! approach speed, Ψ = κ c / v_n, κ = 4 G*/(μ E*) (= 2(1 − ν)/(μ(2 − ν)) for
//! elastically similar bodies, Maw et al.'s normalisation). κ is the
//! threshold of sliding at the start of the contact: the spring k_t = 8 G* a
//! (Mindlin 1949) loads faster than the Coulomb limit μ F_n grows
//! (dF_n/dt = 2 E* a δ', Hertz) iff 8 G* a c ≥ 2 μ E* a δ', i.e. iff
//! κ c/δ' ≥ 1. With λ = 1 + m R²/I (7/2 for a solid sphere) the parameter of
//! the impact is χ = λ 2 G*/E* (= λ (1 − ν)/(2 − ν), Maw et al.'s χ); the
//! no-slip tangential frequency is ω_t² = λ k_t/m = 2χ ω_n² with
//! ω_n² = 2 E* a/m the normal one.
//!
//! Gross sliding throughout the contact (closed form). The tangential
//! impulse is then μ times the normal impulse, μ (1 + e) m v_n, and changes
//! the contact-point velocity by −λ μ (1 + e) v_n (Δv = J/m, Δω R = J R²/I),
//! so
//!
//! ```text
//! Ψ2 = Ψ1 − λ μ κ (1 + e) = Ψ1 − 2χ (1 + e)      (= Ψ1 − 4χ for e = 1)
//! ```
//!
//! with Ψ2 = κ c_out/v_n (v_n the approach speed). Sliding throughout needs
//! the sliding condition all through the contact while c falls as
//! c(t) = c_in − λ μ (v_n − δ'(t)): in units of y = δ'/v_n ∈ [−1, 1],
//! Ψ(y) = Ψ1 − 2χ(1 − y). While loading (y > 0) both Maw et al.'s theory and
//! the spring–slider need Ψ ≥ y. While unloading Maw et al.'s theory needs
//! Ψ ≥ y, hence gross sliding for Ψ1 ≥ 4χ − 1 (the end y = −1 binds when
//! 2χ > 1). The incremental spring of this crate scales F_s with a/a_prev
//! while unloading, so it keeps sliding iff 8 G* a c ≥ μ (dF_n/dt − F_n
//! a'/a) = μ (4/3) E* a δ', i.e. Ψ ≥ (2/3) y: it slides throughout for
//! Ψ1 ≥ 4χ − 2/3 ([`Mbf::spring_gross_sliding_from`]).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::leapfrog::{FixedStep, MAX_STEPS};
use demcontact::error::{non_negative, positive, Error, Result};
use demcontact::law::{Contact, ContactForce, ContactState, Law, FLAG_ENGAGED, FLAG_SLIDING};
use demcontact::pair::{lever_arm, Pair};
use nalgebra::Vector3;

/// I/(m R²) of a solid sphere.
pub const SOLID_SPHERE: f64 = 0.4;

/// A sphere approaching a flat wall (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Oblique {
    pub law: Law,
    /// Sphere–wall pair: m* is the sphere's mass, R* its radius.
    pub pair: Pair,
    /// Centre velocity before the contact \[m/s\]; its z component is the
    /// approach, −v_n < 0.
    pub velocity: Vector3<f64>,
    /// Angular velocity before the contact \[rad/s\].
    pub spin: Vector3<f64>,
}

/// Result of an oblique impact (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObliqueOutcome {
    /// Centre velocity after the contact.
    pub velocity: Vector3<f64>,
    /// Angular velocity after the contact.
    pub spin: Vector3<f64>,
    /// ½ m |v|² + ½ I |ω|² before the contact \[J\].
    pub energy_before: f64,
    /// The same after the contact \[J\].
    pub energy_after: f64,
    /// Σ F_n dt \[N s\].
    pub normal_impulse: f64,
    /// Σ F_t dt \[N s\].
    pub tangential_impulse: Vector3<f64>,
    /// Steps on which the law reported an engaged contact.
    pub engaged_steps: u64,
    /// Engaged steps on which the Coulomb limit was active.
    pub sliding_steps: u64,
    /// Largest overlap \[m\].
    pub max_overlap: f64,
}

/// Wall normal (from the wall to the sphere).
const NORMAL: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);

impl Oblique {
    /// A sphere approaching the wall with normal speed `normal_speed` > 0,
    /// tangential centre velocity `tangential` (its z component is ignored)
    /// and spin `spin`.
    pub fn new(law: Law, pair: Pair, normal_speed: f64, tangential: Vector3<f64>, spin: Vector3<f64>) -> Result<Self> {
        pair.check()?;
        positive("normal_speed", normal_speed)?;
        if !(tangential.iter().chain(spin.iter()).all(|x| x.is_finite())) {
            return Err(Error::invalid(
                "velocity",
                tangential.norm() + spin.norm(),
                "finite components",
            ));
        }
        Ok(Oblique {
            law,
            pair,
            velocity: Vector3::new(tangential.x, tangential.y, -normal_speed),
            spin,
        })
    }

    /// The impact of normalised incidence Ψ1 (module docs) without spin: the
    /// centre moves along +x with c = v_t = Ψ1 v_n/κ.
    pub fn at_psi(law: Law, pair: Pair, normal_speed: f64, psi1: f64) -> Result<Self> {
        let mbf = Mbf::of(&pair)?;
        non_negative("psi1", psi1)?;
        let c = psi1 * normal_speed / mbf.kappa;
        Oblique::new(law, pair, normal_speed, Vector3::new(c, 0.0, 0.0), Vector3::zeros())
    }

    /// Normal approach speed v_n \[m/s\].
    pub fn normal_speed(&self) -> f64 {
        -self.velocity.z
    }

    /// Moment of inertia I = (2/5) m R² \[kg m²\].
    pub fn inertia(&self) -> f64 {
        SOLID_SPHERE * self.pair.effective_mass * self.pair.effective_radius.powi(2)
    }

    /// Kinetic energy ½ m |v|² + ½ I |ω|² of the sphere with velocity `v` and spin `w`.
    pub fn kinetic_energy(&self, v: &Vector3<f64>, w: &Vector3<f64>) -> f64 {
        0.5 * self.pair.effective_mass * v.norm_squared() + 0.5 * self.inertia() * w.norm_squared()
    }

    /// Tangential velocity of the contact point, v + ω × (−R n) minus its
    /// normal part (module docs).
    pub fn contact_velocity(&self, v: &Vector3<f64>, w: &Vector3<f64>) -> Vector3<f64> {
        let vc = v + w.cross(&(NORMAL * -self.pair.effective_radius));
        vc - NORMAL * vc.dot(&NORMAL)
    }
}

/// Where the contact point lies on the sphere's radius towards the wall:
/// the distance from the centre, the lever arm of the torque and of the
/// contact point's velocity (the power identity of the module docs holds
/// for either).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Arm {
    /// R: the arm Maw, Barber & Fawcett's normalisation is written with
    /// (the tangential mass exactly (2/7) m; module docs). [`solve`].
    Radius,
    /// The core's contact point in the middle of the overlap,
    /// [`demcontact::pair::lever_arm`] = R − δ/2 at each step's overlap
    /// (docs/physics.md, "Contact point and lever arms"): what every host's
    /// shim applies. [`solve_host`].
    ContactPoint,
}

/// The host scheme (module docs) through [`Law::evaluate`] with a fresh
/// [`ContactState`], lever arm R ([`Arm::Radius`]).
pub fn solve(o: &Oblique, step: &FixedStep) -> Result<ObliqueOutcome> {
    let mut state = ContactState::default();
    let (law, pair) = (o.law, o.pair);
    solve_with_arm(o, step, Arm::Radius, |c: &Contact| law.evaluate(&pair, c, &mut state))
}

/// The host scheme as the hosts run it: [`solve`] with the core's contact
/// point ([`Arm::ContactPoint`]), the prediction a host's rebound (velocity
/// and spin) is compared with at the same dt and touch phase.
pub fn solve_host(o: &Oblique, step: &FixedStep) -> Result<ObliqueOutcome> {
    let mut state = ContactState::default();
    let (law, pair) = (o.law, o.pair);
    solve_with_arm(o, step, Arm::ContactPoint, |c: &Contact| {
        law.evaluate(&pair, c, &mut state)
    })
}

/// The host scheme (module docs) with any contact law `force(contact)`, called
/// only while δ > 0 (a fresh closure is a fresh contact). The time step is
/// checked against the stability limit of `o.law`
/// ([`Law::stable_timestep`]).
pub fn solve_with<F>(o: &Oblique, step: &FixedStep, force: F) -> Result<ObliqueOutcome>
where
    F: FnMut(&Contact) -> Result<ContactForce>,
{
    solve_with_arm(o, step, Arm::Radius, force)
}

/// [`solve_with`] with the lever arm `arm`.
pub fn solve_with_arm<F>(o: &Oblique, step: &FixedStep, arm: Arm, mut force: F) -> Result<ObliqueOutcome>
where
    F: FnMut(&Contact) -> Result<ContactForce>,
{
    let dt = positive("dt", step.dt)?;
    non_negative("initial_gap", step.initial_gap)?;
    let vn = positive("normal_speed", o.normal_speed())?;
    if step.initial_gap > 1e6 * vn * dt {
        return Err(Error::invalid("initial_gap", step.initial_gap, "[0, 1e6 v_n dt]"));
    }
    let limit = o.law.stable_timestep(&o.pair, vn)?;
    if !(dt < limit) {
        return Err(Error::Unstable {
            dt,
            limit,
            reason: "leapfrog with the force from x_n and v_{n-1/2}: normal and tangential (2/7 m*) limits".into(),
        });
    }
    let m = o.pair.effective_mass;
    let radius = o.pair.effective_radius;
    let inertia = o.inertia();
    let mut z = radius + step.initial_gap;
    let (mut v, mut w) = (o.velocity, o.spin);
    let mut out = ObliqueOutcome {
        velocity: v,
        spin: w,
        energy_before: o.kinetic_energy(&v, &w),
        energy_after: f64::NAN,
        normal_impulse: 0.0,
        tangential_impulse: Vector3::zeros(),
        engaged_steps: 0,
        sliding_steps: 0,
        max_overlap: 0.0,
    };
    let mut touched = false;
    let mut steps: u64 = 0;
    loop {
        let delta = radius - z;
        if delta > 0.0 {
            touched = true;
            let arm = NORMAL
                * -match arm {
                    Arm::Radius => radius,
                    Arm::ContactPoint => lever_arm(radius, delta),
                };
            let contact = Contact {
                overlap: delta,
                normal: NORMAL,
                relative_velocity: v + w.cross(&arm),
                dt,
            };
            let f = force(&contact)?;
            if f.flags & FLAG_ENGAGED != 0 {
                out.engaged_steps += 1;
                if f.flags & FLAG_SLIDING != 0 {
                    out.sliding_steps += 1;
                }
            }
            out.normal_impulse += f.normal_force * dt;
            out.tangential_impulse += f.tangential_force * dt;
            out.max_overlap = out.max_overlap.max(delta);
            v += f.force * (dt / m);
            w += arm.cross(&f.force) * (dt / inertia);
            if !(v.norm() <= 10.0 * o.velocity.norm() + 10.0 * radius * o.spin.norm()) {
                return Err(Error::Unstable {
                    dt,
                    limit,
                    reason: format!("runaway at run time: |v| = {:e} m/s", v.norm()),
                });
            }
        } else if touched {
            out.velocity = v;
            out.spin = w;
            out.energy_after = o.kinetic_energy(&v, &w);
            return Ok(out);
        }
        z += dt * v.z;
        steps += 1;
        if steps > MAX_STEPS {
            return Err(Error::NoSolution(format!(
                "oblique impact (dt = {dt:e} s) did not end within {MAX_STEPS} steps"
            )));
        }
    }
}

/// Two free solid spheres i and j meeting obliquely, with spins: the
/// relative motion of [`solve_pair`] (host scheme). The contact point lies in
/// the middle of the overlap, at the arms r_i = −(R_i − δ/2) n from i's
/// centre and r_j = (R_j − δ/2) n from j's (n from j to i), used both in the
/// contact velocity v_c = v_i + ω_i × r_i − v_j − ω_j × r_j and in the
/// torques, so that the contact's power on the pair is F·v_c. The normal
/// turns during the contact (the centres' relative tangential motion
/// rotates the line of centres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpherePair {
    pub law: Law,
    /// m*, R* of the two spheres (from [`Pair::from_bodies`]).
    pub pair: Pair,
    pub mass_i: f64,
    pub radius_i: f64,
    pub mass_j: f64,
    pub radius_j: f64,
    /// Unit normal (from j to i) at the touch.
    pub normal: Vector3<f64>,
    /// v_i − v_j of the centres before the contact \[m/s\]; its component
    /// along `normal` is the approach, −v_n < 0.
    pub relative_velocity: Vector3<f64>,
    pub spin_i: Vector3<f64>,
    pub spin_j: Vector3<f64>,
}

/// Result of a two-sphere impact (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairOutcome {
    /// v_i − v_j after the contact.
    pub relative_velocity: Vector3<f64>,
    pub spin_i: Vector3<f64>,
    pub spin_j: Vector3<f64>,
    /// Kinetic energy in the centre-of-mass frame before and after \[J\].
    pub energy_before: f64,
    pub energy_after: f64,
    pub engaged_steps: u64,
    pub sliding_steps: u64,
}

impl SpherePair {
    /// Spheres `i` and `j` ([`Body::sphere`](demcontact::pair::Body::sphere))
    /// with friction μ, touching along `normal` with centre velocity
    /// difference `relative_velocity` and spins `spins` (ω_i, ω_j).
    pub fn new(
        law: Law,
        (i, j): (&demcontact::pair::Body, &demcontact::pair::Body),
        friction: f64,
        normal: Vector3<f64>,
        relative_velocity: Vector3<f64>,
        (spin_i, spin_j): (Vector3<f64>, Vector3<f64>),
    ) -> Result<Self> {
        let pair = Pair::from_bodies(i, j, friction)?;
        if !(i.radius.is_finite() && j.radius.is_finite() && i.mass.is_finite() && j.mass.is_finite()) {
            return Err(Error::invalid("radius_j", j.radius, "(0, inf): two spheres"));
        }
        let len = normal.norm();
        if !(len > 0.0 && len.is_finite()) {
            return Err(Error::invalid("normal", len, "a finite non-zero vector"));
        }
        let n = normal / len;
        let all = relative_velocity.iter().chain(spin_i.iter()).chain(spin_j.iter());
        if !all.into_iter().all(|x| x.is_finite()) {
            return Err(Error::invalid(
                "relative_velocity",
                relative_velocity.norm(),
                "finite components",
            ));
        }
        positive("normal_speed", -relative_velocity.dot(&n))?;
        Ok(SpherePair {
            law,
            pair,
            mass_i: i.mass,
            radius_i: i.radius,
            mass_j: j.mass,
            radius_j: j.radius,
            normal: n,
            relative_velocity,
            spin_i,
            spin_j,
        })
    }

    /// Kinetic energy in the centre-of-mass frame, ½ m* |V|² + ½ I_i |ω_i|² + ½ I_j |ω_j|².
    pub fn kinetic_energy(&self, v: &Vector3<f64>, wi: &Vector3<f64>, wj: &Vector3<f64>) -> f64 {
        let (ii, ij) = (
            SOLID_SPHERE * self.mass_i * self.radius_i.powi(2),
            SOLID_SPHERE * self.mass_j * self.radius_j.powi(2),
        );
        0.5 * (self.pair.effective_mass * v.norm_squared() + ii * wi.norm_squared() + ij * wj.norm_squared())
    }
}

/// The sphere–wall impact a two-sphere impact is, and the way back
/// ([`SpherePair::equivalent_wall`], [`SpherePair::from_equivalent_wall`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquivalentWall {
    /// The sphere of mass m*, radius R* on the plane z = 0.
    pub oblique: Oblique,
    /// Rows e1, e2, n: the pair's frame (n the normal at the touch) onto
    /// the wall's (x, y, z).
    pub frame: nalgebra::Matrix3<f64>,
}

impl SpherePair {
    /// The sphere–wall impact with the same contact law and contact
    /// velocity: mass m*, radius R*, the relative centre velocity V and the
    /// spin ω_eq = (R_i ω_i + R_j ω_j)/R*, in the frame where the touch's
    /// normal n is +z. With the lever arms R_i, R_j and the normal held at
    /// its touch direction the two are the same motion: the contact velocity
    /// V + (R_i ω_i + R_j ω_j) × (−n) is the wall's v + ω_eq × (−R* n), and
    /// under a force F at the contact point d(R_i ω_i + R_j ω_j)/dt =
    /// (R_i²/I_i + R_j²/I_j) (−n × F) = (5/2)(1/m_i + 1/m_j)(−n × F) =
    /// (5/2)/m* (−n × F), the wall sphere's R* dω_eq/dt = R*²/I (−n × F) with
    /// I = (2/5) m* R² (λ = 1 + m* R*²/I = 7/2 for any two solid spheres). What
    /// the host scheme of [`solve_pair`] adds to it is the contact point's
    /// arms R − δ/2 and the turn of the normal: O(δ/R) and O(|V_t| t_c/(R_i + R_j)).
    pub fn equivalent_wall(&self) -> Result<EquivalentWall> {
        let n = self.normal;
        // e1 along the tangential contact velocity (any perpendicular if none)
        let vc = self.relative_velocity - (self.spin_i * self.radius_i + self.spin_j * self.radius_j).cross(&n);
        let vt = vc - n * vc.dot(&n);
        let e1 = if vt.norm() > 1e-300 {
            vt.normalize()
        } else {
            let a = if n.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
            (a - n * a.dot(&n)).normalize()
        };
        let e2 = n.cross(&e1);
        let frame = nalgebra::Matrix3::from_rows(&[e1.transpose(), e2.transpose(), n.transpose()]);
        let v = frame * self.relative_velocity;
        let spin = frame * (self.spin_i * self.radius_i + self.spin_j * self.radius_j) / self.pair.effective_radius;
        Ok(EquivalentWall {
            oblique: Oblique::new(self.law, self.pair, -v.z, Vector3::new(v.x, v.y, 0.0), spin)?,
            frame,
        })
    }

    /// The pair's rebound from the equivalent wall's (`velocity`, `spin` in
    /// the wall's frame): V' = Qᵀ v', and the spin change Δω_eq shared as the
    /// angular impulse is, Δω_i = (m*/m_i)(R*/R_i) Δω_eq (so that
    /// R_i Δω_i + R_j Δω_j = R* Δω_eq).
    pub fn from_equivalent_wall(
        &self,
        wall: &EquivalentWall,
        velocity: &Vector3<f64>,
        spin: &Vector3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
        let back = wall.frame.transpose();
        let dw = back * (spin - wall.oblique.spin);
        let (m, r) = (self.pair.effective_mass, self.pair.effective_radius);
        (
            back * velocity,
            self.spin_i + dw * (m / self.mass_i * r / self.radius_i),
            self.spin_j + dw * (m / self.mass_j * r / self.radius_j),
        )
    }
}

/// The host scheme ([`SpherePair`]; module docs, "The host scheme") for two
/// spheres, through [`Law::evaluate`] with a fresh state: the relative
/// position d = x_i − x_j and velocity V, and both spins, stepped by the
/// leapfrog with the force from d_k and the half-step velocities. The touch
/// happens along `normal` at t = g0/v_n (g0 = `initial_gap`): the spheres
/// start at d = (R_i + R_j) n − V g0/v_n.
pub fn solve_pair(s: &SpherePair, step: &FixedStep) -> Result<PairOutcome> {
    let dt = positive("dt", step.dt)?;
    non_negative("initial_gap", step.initial_gap)?;
    let vn = positive("normal_speed", -s.relative_velocity.dot(&s.normal))?;
    let limit = s.law.stable_timestep(&s.pair, vn)?;
    if !(dt < limit) {
        return Err(Error::Unstable {
            dt,
            limit,
            reason: "leapfrog with the force from x_n and v_{n-1/2}: normal and tangential (2/7 m*) limits".into(),
        });
    }
    let (mi, ri, mj, rj) = (s.mass_i, s.radius_i, s.mass_j, s.radius_j);
    let (ii, ij) = (SOLID_SPHERE * mi * ri * ri, SOLID_SPHERE * mj * rj * rj);
    let m = s.pair.effective_mass;
    let mut d = s.normal * (ri + rj) - s.relative_velocity * (step.initial_gap / vn);
    let (mut v, mut wi, mut wj) = (s.relative_velocity, s.spin_i, s.spin_j);
    let mut state = ContactState::default();
    let mut out = PairOutcome {
        relative_velocity: v,
        spin_i: wi,
        spin_j: wj,
        energy_before: s.kinetic_energy(&v, &wi, &wj),
        energy_after: f64::NAN,
        engaged_steps: 0,
        sliding_steps: 0,
    };
    let mut touched = false;
    let mut steps = 0u64;
    loop {
        let dist = d.norm();
        let delta = ri + rj - dist;
        if delta > 0.0 {
            touched = true;
            let n = d / dist;
            // the core's contact point (docs/physics.md, "Contact point and lever arms")
            let (ai, aj) = (n * -lever_arm(ri, delta), n * lever_arm(rj, delta));
            let contact = Contact {
                overlap: delta,
                normal: n,
                relative_velocity: v + wi.cross(&ai) - wj.cross(&aj),
                dt,
            };
            let f = s.law.evaluate(&s.pair, &contact, &mut state)?;
            if f.flags & FLAG_ENGAGED != 0 {
                out.engaged_steps += 1;
                if f.flags & FLAG_SLIDING != 0 {
                    out.sliding_steps += 1;
                }
            }
            v += f.force * (dt / m);
            wi += ai.cross(&f.force) * (dt / ii);
            wj -= aj.cross(&f.force) * (dt / ij);
        } else if touched {
            out.relative_velocity = v;
            out.spin_i = wi;
            out.spin_j = wj;
            out.energy_after = s.kinetic_energy(&v, &wi, &wj);
            return Ok(out);
        }
        d += v * dt;
        steps += 1;
        if steps > MAX_STEPS {
            return Err(Error::NoSolution(format!(
                "two-sphere impact (dt = {dt:e} s) did not end within {MAX_STEPS} steps"
            )));
        }
    }
}

/// Maw, Barber & Fawcett's normalisation of a sphere–wall pair (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mbf {
    /// κ = 4 G*/(μ E*): Ψ = κ c/v_n.
    pub kappa: f64,
    /// χ = (1 + m R²/I) 2 G*/E*.
    pub chi: f64,
}

impl Mbf {
    /// The normalisation of `pair` for a solid sphere; needs μ > 0.
    pub fn of(pair: &Pair) -> Result<Mbf> {
        pair.check()?;
        positive("friction", pair.friction)?;
        let g = pair.effective_shear / pair.effective_young;
        Ok(Mbf {
            kappa: 4.0 * g / pair.friction,
            chi: (1.0 + 1.0 / SOLID_SPHERE) * 2.0 * g,
        })
    }

    /// Ψ = κ c/v_n.
    pub fn psi(&self, contact_speed: f64, normal_speed: f64) -> f64 {
        self.kappa * contact_speed / normal_speed
    }

    /// Ψ2 under gross sliding throughout the contact: Ψ1 − 2χ(1 + e).
    pub fn gross_sliding(&self, psi1: f64, restitution: f64) -> f64 {
        psi1 - 2.0 * self.chi * (1.0 + restitution)
    }

    /// Ψ1 from which Maw et al.'s theory slides throughout an elastic
    /// contact: 4χ − 1 (module docs; needs 2χ > 1).
    pub fn gross_sliding_from(&self) -> f64 {
        4.0 * self.chi - 1.0
    }

    /// Ψ1 from which the incremental spring–slider slides throughout an
    /// elastic contact: 4χ − 2/3 (module docs; needs 2χ > 2/3).
    pub fn spring_gross_sliding_from(&self) -> f64 {
        4.0 * self.chi - 2.0 / 3.0
    }

    /// Ψ2 = κ (c_out · x̂)/v_n of an impact set up by [`Oblique::at_psi`]
    /// (incidence along +x).
    pub fn psi2(&self, o: &Oblique, out: &ObliqueOutcome) -> f64 {
        self.psi(o.contact_velocity(&out.velocity, &out.spin).x, o.normal_speed())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use demcontact::law::{DampingSpec, LawConfig, NormalModel, Separation, TangentialModel};
    use demcontact::pair::Body;

    fn bead() -> Pair {
        let b = Body::sphere(5e6, 0.45, 0.002, 2500.0);
        Pair::from_bodies(&b, &Body::wall(5e6, 0.45), 0.5).unwrap()
    }

    #[test]
    fn normalisation_of_similar_bodies_is_maw_et_al() {
        // κ = 2(1 − ν)/(μ(2 − ν)), χ = (7/2)(1 − ν)/(2 − ν) for equal ν.
        let m = Mbf::of(&bead()).unwrap();
        let nu: f64 = 0.45;
        assert!((m.kappa - 2.0 * (1.0 - nu) / (0.5 * (2.0 - nu))).abs() < 1e-15 * m.kappa);
        assert!((m.chi - 3.5 * (1.0 - nu) / (2.0 - nu)).abs() < 1e-15 * m.chi);
    }

    #[test]
    fn frictionless_impact_keeps_the_tangential_motion() {
        let law = Law::new(&LawConfig::new(
            NormalModel::Hertz,
            Separation::Force,
            DampingSpec::None,
        ))
        .unwrap();
        let p = bead();
        let o = Oblique::new(law, p, 1.0, Vector3::new(0.3, -0.2, 0.0), Vector3::new(5.0, 1.0, -2.0)).unwrap();
        let dt = 0.01 * law.stable_timestep(&p, 1.0).unwrap();
        let out = solve(&o, &FixedStep { dt, initial_gap: 0.0 }).unwrap();
        assert_eq!((out.velocity.x, out.velocity.y), (0.3, -0.2));
        assert_eq!(out.spin, o.spin);
        assert!((out.velocity.z - 1.0).abs() < 1e-3, "{}", out.velocity.z);
        assert_eq!(out.sliding_steps, 0);
    }

    #[test]
    fn rolling_sphere_feels_no_tangential_force() {
        // v + ω × (−R n) = 0: the contact point does not move tangentially.
        let config = LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
            .with_tangential(TangentialModel::Mindlin, 0.0);
        let law = Law::new(&config).unwrap();
        let p = bead();
        let v = 0.4;
        let o = Oblique::new(
            law,
            p,
            1.0,
            Vector3::new(v, 0.0, 0.0),
            Vector3::new(0.0, v / 0.002, 0.0),
        )
        .unwrap();
        assert!(o.contact_velocity(&o.velocity, &o.spin).norm() < 1e-15);
        let dt = 0.01 * law.stable_timestep(&p, 1.0).unwrap();
        let out = solve(&o, &FixedStep { dt, initial_gap: 0.0 }).unwrap();
        assert!(out.tangential_impulse.norm() < 1e-15, "{:?}", out.tangential_impulse);
    }
}
