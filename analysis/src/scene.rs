//! Loaded contacts: spheres and walls on one vertical line, under external
//! loads, integrated with the hosts' own scheme (docs/physics.md, "Loaded
//! contacts"). Free collisions cannot show what a separation rule does to a
//! contact that is loaded, confined or re-approached over many cycles; these
//! scenes can: a bead pressed on a wall by a cyclic load, a bead squeezed
//! between two fixed walls and kicked, a resting stack.
//!
//! Bodies are listed from the bottom up; each touches only its neighbours.
//! A wall has radius 0 and sits at its surface; a sphere sits at its centre.
//! The overlap of the pair (lower j, upper i) is δ = r_j + r_i − (z_i − z_j),
//! its normal is +z (from j to i).
//!
//! Scheme (LIGGGHTS `nve/sphere`, YADE `NewtonIntegrator`; as in
//! [`crate::collision::fixed_step`]): the force at step n is taken from the
//! positions z_n and the velocities v_{n−1/2}, then
//! v_{n+1/2} = v_{n−1/2} + dt F_n/m and z_{n+1} = z_n + dt v_{n+1/2}.

use demcontact::error::{positive, Error, Result};
use demcontact::law::{Contact, ContactState, Law, Separation, FLAG_RELEASED};
use demcontact::pair::Pair;
use nalgebra::Vector3;

/// An external force along +z on one body [N], at time t.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Load {
    None,
    Constant(f64),
    /// mean + amplitude sin(ω t).
    Sinusoid {
        mean: f64,
        amplitude: f64,
        omega: f64,
    },
}

impl Load {
    pub fn at(&self, t: f64) -> f64 {
        match *self {
            Load::None => 0.0,
            Load::Constant(f) => f,
            Load::Sinusoid { mean, amplitude, omega } => mean + amplitude * (omega * t).sin(),
        }
    }
}

/// One body of a column.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Member {
    /// Sphere radius [m]; 0 for a wall.
    pub radius: f64,
    /// Mass [kg]; ignored for a fixed body.
    pub mass: f64,
    /// Held in place (walls, fixed spheres).
    pub fixed: bool,
    /// Sphere centre or wall surface [m].
    pub z: f64,
    /// Velocity v_{n−1/2} [m/s].
    pub v: f64,
    pub load: Load,
}

impl Member {
    pub fn wall(z: f64) -> Member {
        Member {
            radius: 0.0,
            mass: f64::INFINITY,
            fixed: true,
            z,
            v: 0.0,
            load: Load::None,
        }
    }
    pub fn sphere(radius: f64, mass: f64, z: f64) -> Member {
        Member {
            radius,
            mass,
            fixed: false,
            z,
            v: 0.0,
            load: Load::None,
        }
    }
}

/// How the normal force of a contact is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// The law as it is ([`Law::evaluate`]).
    Law,
    /// The reference-overlap rule this project used before the memoryless
    /// force criterion, kept only to show why it was replaced
    /// (docs/physics.md, "Separation"): on force release keep δ_r = δ
    /// (following the overlap down while released) and re-engage on the
    /// loading overlap δ − δ_r. Force criterion only; a law with the overlap
    /// criterion runs as [`Rule::Law`].
    ReferenceOverlap,
}

/// One contact of the last step.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactRecord {
    pub overlap: f64,
    /// F_n, repulsive > 0 [N].
    pub normal_force: f64,
    /// Overlapping but force-free.
    pub released: bool,
}

/// A column of bodies with one law per contact.
#[derive(Debug, Clone)]
pub struct Column {
    pub members: Vec<Member>,
    /// `laws[c]`, `pairs[c]`: contact c between members c and c + 1.
    pub laws: Vec<Law>,
    pub pairs: Vec<Pair>,
    pub rule: Rule,
    pub time: f64,
    pub contacts: Vec<ContactRecord>,
    states: Vec<ContactState>,
    reference_overlaps: Vec<f64>,
    /// Net force on each member in the current step (kept so that a step
    /// does not allocate).
    force: Vec<f64>,
}

impl Column {
    pub fn new(members: Vec<Member>, laws: Vec<Law>, pairs: Vec<Pair>, rule: Rule) -> Result<Column> {
        let n = members.len();
        if n < 2 || laws.len() != n - 1 || pairs.len() != n - 1 {
            return Err(Error::invalid(
                "members",
                n as f64,
                "at least 2, with one law and one pair per neighbouring pair",
            ));
        }
        for m in &members {
            if !m.fixed {
                positive("mass", m.mass)?;
            }
        }
        for p in &pairs {
            p.check()?;
        }
        if rule == Rule::ReferenceOverlap
            && laws
                .iter()
                .any(|l| l.config().tangential != demcontact::law::TangentialModel::None)
        {
            return Err(Error::invalid(
                "rule",
                1.0,
                "the reference-overlap rule is normal-only (frictionless laws)",
            ));
        }
        Ok(Column {
            members,
            laws,
            pairs,
            rule,
            time: 0.0,
            contacts: vec![ContactRecord::default(); n - 1],
            states: vec![ContactState::default(); n - 1],
            reference_overlaps: vec![0.0; n - 1],
            force: vec![0.0; n],
        })
    }

    /// Overlap of contact c.
    pub fn overlap(&self, c: usize) -> f64 {
        let (lo, hi) = (&self.members[c], &self.members[c + 1]);
        lo.radius + hi.radius - (hi.z - lo.z)
    }

    /// Advances one step of the hosts' scheme (module docs).
    pub fn step(&mut self, dt: f64) -> Result<()> {
        positive("dt", dt)?;
        let n = self.members.len();
        // (grows only if members were added after `new`)
        self.force.resize(n, 0.0);
        for (f, m) in self.force.iter_mut().zip(&self.members) {
            *f = m.load.at(self.time);
        }
        for c in 0..n - 1 {
            let delta = self.overlap(c);
            let rate = self.members[c].v - self.members[c + 1].v; // δ' = −(v_i − v_j)
                                                                  // the old rule only ever applied to the force criterion
            let legacy = self.rule == Rule::ReferenceOverlap && self.laws[c].separation() == Separation::Force;
            let record = if legacy {
                self.reference_overlap_force(c, delta, rate)
            } else {
                let contact = Contact {
                    overlap: delta,
                    normal: Vector3::z(),
                    relative_velocity: Vector3::new(0.0, 0.0, -rate),
                    dt,
                };
                let f = self.laws[c].evaluate(&self.pairs[c], &contact, &mut self.states[c])?;
                ContactRecord {
                    overlap: delta,
                    normal_force: f.normal_force,
                    released: f.flags & FLAG_RELEASED != 0,
                }
            };
            self.force[c + 1] += record.normal_force;
            self.force[c] -= record.normal_force;
            self.contacts[c] = record;
        }
        for (m, f) in self.members.iter_mut().zip(&self.force) {
            if !m.fixed {
                m.v += dt * f / m.mass;
                m.z += dt * m.v;
            }
        }
        self.time += dt;
        Ok(())
    }

    fn reference_overlap_force(&mut self, c: usize, delta: f64, rate: f64) -> ContactRecord {
        let r = &mut self.reference_overlaps[c];
        if !(delta > 0.0) {
            *r = 0.0;
            return ContactRecord::default();
        }
        let released = ContactRecord {
            overlap: delta,
            normal_force: 0.0,
            released: true,
        };
        let x = delta - *r;
        if !(x > 0.0) {
            *r = delta;
            return released;
        }
        let f = self.laws[c].normal_force(&self.pairs[c], x, rate);
        if !(f > 0.0) {
            *r = delta;
            return released;
        }
        ContactRecord {
            overlap: delta,
            normal_force: f,
            released: false,
        }
    }
}

/// The overlap x at which the law's elastic force equals `load` > 0
/// (F_s is increasing; bisection to the last bit).
pub fn static_overlap(law: &Law, pair: &Pair, load: f64) -> Result<f64> {
    positive("load", load)?;
    let spring = |x: f64| law.normal_force(pair, x, 0.0);
    let (mut lo, mut hi) = (0.0, pair.effective_radius);
    while spring(hi) < load {
        hi *= 2.0;
        if !hi.is_finite() {
            return Err(Error::NoSolution(format!("no overlap carries the load {load:e} N")));
        }
    }
    for _ in 0..2000 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if spring(mid) < load {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(hi)
}

/// Tangent stiffness dF_s/dx at overlap x (central difference, relative step
/// 1e-6: error O(1e-12) relative, enough to set a frequency).
pub fn tangent_stiffness(law: &Law, pair: &Pair, x: f64) -> f64 {
    let h = 1e-6 * x;
    (law.normal_force(pair, x + h, 0.0) - law.normal_force(pair, x - h, 0.0)) / (2.0 * h)
}

/// A bead on a fixed wall under a steady load plus a sinusoidal one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CyclicLoad {
    /// Steady load P pressing the bead on the wall [N].
    pub mean_load: f64,
    /// Load amplitude as a fraction of P (< 1 keeps the load compressive).
    pub amplitude: f64,
    /// Load frequency ω / ω0, with ω0 = sqrt(F_s'(δ_s)/m*) at the static
    /// overlap δ_s under P.
    pub frequency_ratio: f64,
    /// Load cycles to run.
    pub cycles: usize,
    /// Time steps per period 2π/ω0, rounded so that one load cycle 2π/ω is
    /// a whole number of steps (`round(steps_per_period / frequency_ratio)`).
    pub steps_per_period: usize,
}

/// What [`cyclic_load_on_wall`] measured.
#[derive(Debug, Clone, PartialEq)]
pub struct CyclicResult {
    /// δ_s under the steady load [m].
    pub static_overlap: f64,
    /// ω0 [rad/s].
    pub natural_frequency: f64,
    pub dt: f64,
    /// Largest overlap in each load cycle [m].
    pub max_overlap_per_cycle: Vec<f64>,
}

impl CyclicResult {
    /// Largest overlap over the last `n` cycles, as a multiple of δ_s.
    pub fn late_max_ratio(&self, n: usize) -> f64 {
        let k = self.max_overlap_per_cycle.len().saturating_sub(n);
        self.max_overlap_per_cycle[k..].iter().fold(0.0f64, |a, &b| a.max(b)) / self.static_overlap
    }
}

/// The ratchet test: a bead of mass `pair.effective_mass` (sphere–wall
/// pair) starts at rest at its static overlap under P and is loaded by
/// P (1 + amplitude sin ωt) towards the wall.
pub fn cyclic_load_on_wall(law: &Law, pair: &Pair, load: &CyclicLoad, rule: Rule) -> Result<CyclicResult> {
    positive("mean_load", load.mean_load)?;
    if !(load.amplitude >= 0.0 && load.amplitude < 1.0) {
        return Err(Error::invalid("amplitude", load.amplitude, "[0, 1)"));
    }
    positive("frequency_ratio", load.frequency_ratio)?;
    let m = pair.effective_mass;
    let r = pair.effective_radius;
    let ds = static_overlap(law, pair, load.mean_load)?;
    let w0 = (tangent_stiffness(law, pair, ds) / m).sqrt();
    let omega = load.frequency_ratio * w0;
    let period = 2.0 * std::f64::consts::PI / omega;
    // A whole number of steps per load cycle, so that cycle k of the record
    // is exactly [kT, (k+1)T) and the load phase at its start is the same
    // in every cycle. (Taking dt = 2π/(ω0 N) and rounding T/dt instead let
    // the record's cycles drift against the load by up to half a step per
    // cycle when N/ratio is not an integer.)
    let steps_per_cycle = (load.steps_per_period.max(1) as f64 / load.frequency_ratio)
        .round()
        .max(1.0) as usize;
    let dt = period / steps_per_cycle as f64;
    let mut bead = Member::sphere(r, m, r - ds);
    bead.load = Load::Sinusoid {
        mean: -load.mean_load,
        amplitude: -load.amplitude * load.mean_load,
        omega,
    };
    let mut column = Column::new(vec![Member::wall(0.0), bead], vec![*law], vec![*pair], rule)?;
    let mut maxima = Vec::with_capacity(load.cycles);
    for _ in 0..load.cycles {
        let mut peak = f64::NEG_INFINITY;
        for _ in 0..steps_per_cycle {
            column.step(dt)?;
            peak = peak.max(column.overlap(0));
        }
        maxima.push(peak);
    }
    Ok(CyclicResult {
        static_overlap: ds,
        natural_frequency: w0,
        dt,
        max_overlap_per_cycle: maxima,
    })
}

/// A bead pre-squeezed between two fixed walls and kicked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Prestress {
    /// Overlap with each wall at rest [m].
    pub preload_overlap: f64,
    /// Initial speed of the bead along the line [m/s].
    pub kick: f64,
    /// Periods 2π/ω0 to run (ω0 of the bead between the two springs).
    pub periods: usize,
    pub steps_per_period: usize,
}

/// What [`kicked_prestress`] measured.
#[derive(Debug, Clone, PartialEq)]
pub struct PrestressResult {
    /// F_s(δ_p) [N].
    pub preload: f64,
    /// Normal forces of the lower and upper contact at the end [N].
    pub final_forces: [f64; 2],
    /// Bead speed at the end [m/s].
    pub final_speed: f64,
    pub dt: f64,
}

/// The lost-preload test (`pair` is the bead–wall pair, the same at both walls).
pub fn kicked_prestress(law: &Law, pair: &Pair, p: &Prestress, rule: Rule) -> Result<PrestressResult> {
    positive("preload_overlap", p.preload_overlap)?;
    let m = pair.effective_mass;
    let r = pair.effective_radius;
    let dp = p.preload_overlap;
    let w0 = (2.0 * tangent_stiffness(law, pair, dp) / m).sqrt();
    let dt = 2.0 * std::f64::consts::PI / w0 / p.steps_per_period.max(1) as f64;
    let mut bead = Member::sphere(r, m, r - dp);
    bead.v = p.kick;
    let top = Member::wall(2.0 * (r - dp));
    let mut column = Column::new(vec![Member::wall(0.0), bead, top], vec![*law; 2], vec![*pair; 2], rule)?;
    for _ in 0..p.periods * p.steps_per_period {
        column.step(dt)?;
    }
    Ok(PrestressResult {
        preload: law.normal_force(pair, dp, 0.0),
        final_forces: [column.contacts[0].normal_force, column.contacts[1].normal_force],
        final_speed: column.members[1].v.abs(),
        dt,
    })
}
