//! Continuous references for the oblique impacts of [`super::oblique`]: the
//! same contact law (elastic Hertz normal force, the incremental tangential
//! spring with its dashpot and Coulomb slider, docs/physics.md, "Tangential
//! spring"), integrated as an ODE without the host scheme, so that the host
//! scheme's error can be measured against it.
//!
//! # The continuous law
//! With k_t(δ) the spring's stiffness, v_t the tangential velocity of the
//! contact point and F_s the elastic spring force (the history):
//!
//! ```text
//! loading   (δ' > 0):  dF_s/dt = −k_t v_t                      (Mindlin & Deresiewicz 1953)
//! unloading (δ' < 0):  dF_s/dt = F_s (dk_t/dδ) δ'/k_t − k_t v_t,  i.e. d(F_s/k_t)/dt = −v_t
//! F_t = F_s − γ_t v_t,  γ_t = 2 ζ_t sqrt(m* k_t);   |F_t| ≤ μ F_n (Coulomb slider)
//! ```
//!
//! While the slider is active,
//! F_t = μ F_n F̂_t and F_s = F_t + γ_t v_t; it stays active while the rate at
//! which the sticking law would move F_t outwards exceeds the rate of the
//! limit, s·dF_t/dt|_stick ≥ μ dF_n/dt (s = ±1, the direction of F_t).
//!
//! # Integration
//! Classical RK4 with a fixed step per phase, each smooth piece of the motion
//! integrated on its own: every switch (stick to slip, slip to stick,
//! loading to unloading) is located inside its step by the Illinois variant
//! of regula falsi on fresh RK4 steps, and the integration restarts there.
//! The ends are not smooth in time (a = sqrt(R* δ) ∝ sqrt(t) at the touch,
//! δ^{3/2} of the normal force, δ^{1/4} of a Mindlin dashpot); as for the
//! head-on reference (`demcontact::dynamics::reference`, "The non-smooth ends"),
//! the first and the last part of the contact (δ below half its elastic
//! maximum) are integrated in σ = δ^{1/4}, in which every term is a
//! polynomial times smooth functions of the state: dt/dσ = 4σ³/δ',
//! a = sqrt(R*) σ², F_n = k σ⁶. While unloading the spring's state is
//! F_s/k_t, whose rate −v_t has no 1/δ. So the method keeps its fourth order
//! on every piece; [`WallReference::solve`] takes the number of steps per
//! phase, and tests compare two counts for the error
//! (tests/tangential_order.rs: 2000 and 4000 steps agree to 6e-12 of the
//! rebound spin).
//!
//! Scope: an elastic Hertz normal force (restitution 1, either separation
//! criterion, which then agree); any tangential spring of the crate. The
//! wall's contact is planar (the tangential force stays on the line of the
//! contact point's first tangential velocity, so its slider is exact in one
//! dimension).

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::oblique::{Oblique, SpherePair};
use demcontact::error::{positive, Error, Result};
use demcontact::law::{DampingSpec, Law, NormalModel};
use demcontact::pair::Pair;
use demcontact::tangential::{CoulombSpring, Tangential, TangentialStiffness};
use nalgebra::Vector3;

/// Classical RK4 step of y' = f(x, y) from (x, y) with step h.
fn rk4<const N: usize>(f: &dyn Fn(f64, &[f64; N]) -> [f64; N], x: f64, y: &[f64; N], h: f64) -> [f64; N] {
    let add = |y: &[f64; N], k: &[f64; N], s: f64| {
        let mut out = *y;
        for i in 0..N {
            out[i] += s * k[i];
        }
        out
    };
    let k1 = f(x, y);
    let k2 = f(x + 0.5 * h, &add(y, &k1, 0.5 * h));
    let k3 = f(x + 0.5 * h, &add(y, &k2, 0.5 * h));
    let k4 = f(x + h, &add(y, &k3, h));
    let mut out = *y;
    for i in 0..N {
        out[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    out
}

/// An event function: the event fires when it falls through zero.
type EventFn<'a, const N: usize> = &'a dyn Fn(f64, &[f64; N]) -> f64;
/// An owned event function of the wall's state.
type WallEvent<'a> = Box<dyn Fn(f64, &[f64; 5]) -> f64 + 'a>;

/// Where [`run`] stopped: at `x_end`, or at event `event`.
struct Stop<const N: usize> {
    x: f64,
    y: [f64; N],
    event: Option<usize>,
    steps: u64,
}

/// Fixed steps `h` (signed) from (x0, y0) to `x_end`, the last step shortened
/// to land on it, or until the first event. An event is armed once its
/// function is > 0 (at the start or at a step end) and fires when it is ≤ 0
/// at a step end (but on the last step only when it is < 0 at `x_end`); it is
/// then located by regula falsi on fresh steps θh from the step's start, and the state returned is the one on the ≤ 0 side.
fn run<const N: usize>(
    f: &dyn Fn(f64, &[f64; N]) -> [f64; N],
    events: &[EventFn<'_, N>],
    (x0, y0): (f64, [f64; N]),
    x_end: f64,
    h: f64,
) -> Result<Stop<N>> {
    let mut armed: Vec<bool> = events.iter().map(|g| g(x0, &y0) > 0.0).collect();
    let (mut x, mut y) = (x0, y0);
    let mut steps = 0u64;
    loop {
        let last = (x_end - x) / h <= 1.0 + 1e-12;
        let step = if last { x_end - x } else { h };
        let y1 = rk4(f, x, &y, step);
        if !y1.iter().all(|v| v.is_finite()) {
            return Err(Error::NoSolution(format!(
                "oblique reference: the state is not finite at {x:e} (+ step {step:e})"
            )));
        }
        steps += 1;
        let mut first: Option<(f64, [f64; N], usize)> = None;
        for (i, g) in events.iter().enumerate() {
            let g1 = g(x + step, &y1);
            // At the end of the exit phase (σ = 0) every force and so every
            // event function is 0, or 0/0 for those with a 1/δ rate: that is
            // the contact's end, not an event (on the last step only g1 < 0
            // fires).
            let fires = !(g1 > 0.0) && (!last || g1 < 0.0);
            if armed[i] && fires {
                let (theta, ym) = locate(f, g, x, &y, step, g(x, &y), g1);
                if first.as_ref().map_or(true, |(t, _, _)| theta < *t) {
                    first = Some((theta, ym, i));
                }
            }
        }
        if let Some((theta, ym, i)) = first {
            return Ok(Stop {
                x: x + theta * step,
                y: ym,
                event: Some(i),
                steps,
            });
        }
        for (i, g) in events.iter().enumerate() {
            armed[i] |= g(x + step, &y1) > 0.0;
        }
        if last {
            return Ok(Stop {
                x: x_end,
                y: y1,
                event: None,
                steps,
            });
        }
        x += step;
        y = y1;
        if steps > 100_000_000 {
            return Err(Error::NoSolution("oblique reference: too many steps".into()));
        }
    }
}

/// The zero of `g` inside the step (x, y) → x + h, g = `g0` > 0 at its start
/// and `g1` ≤ 0 at its end: θ ∈ (0, 1] and the state there, on the ≤ 0 side.
fn locate<const N: usize>(
    f: &dyn Fn(f64, &[f64; N]) -> [f64; N],
    g: EventFn<'_, N>,
    x: f64,
    y: &[f64; N],
    h: f64,
    g0: f64,
    g1: f64,
) -> (f64, [f64; N]) {
    let (mut lo, mut glo, mut hi, mut ghi) = (0.0f64, g0, 1.0f64, g1);
    let mut best = (1.0, rk4(f, x, y, h));
    for _ in 0..200 {
        let mut theta = (lo * ghi - hi * glo) / (ghi - glo);
        if !(theta > lo && theta < hi) {
            theta = 0.5 * (lo + hi);
        }
        let ym = rk4(f, x, y, theta * h);
        let gm = g(x + theta * h, &ym);
        if !(gm > 0.0) {
            best = (theta, ym);
            hi = theta;
            ghi = gm;
            glo *= 0.5;
        } else {
            lo = theta;
            glo = gm;
            ghi *= 0.5;
        }
        if gm == 0.0 || hi - lo <= 4.0 * f64::EPSILON {
            break;
        }
    }
    best
}

/// The normal and tangential parts of a law, as the references evaluate them.
#[derive(Debug, Clone, Copy)]
struct Parts {
    /// Hertz k = 4/3 E* sqrt(R*).
    k: f64,
    spring: CoulombSpring,
    pair: Pair,
}

impl Parts {
    fn of(law: &Law, pair: &Pair) -> Result<Parts> {
        let c = law.config();
        if c.normal != NormalModel::Hertz || c.damping != DampingSpec::None {
            return Err(Error::invalid(
                "normal_model",
                c.normal.index() as f64,
                "hertz with damping none (the oblique references are elastic)",
            ));
        }
        let spring = law.tangential().ok_or_else(|| {
            Error::invalid(
                "tangential_model",
                0.0,
                "linear or mindlin (the oblique references are for the tangential spring)",
            )
        })?;
        law.check_pair(pair)?;
        let (k, _) = demcontact::model::spring_and_dashpot(law.normal(), pair);
        Ok(Parts { k, spring, pair: *pair })
    }
    /// k_t at contact radius a.
    fn kt(&self, a: f64) -> f64 {
        self.spring.stiffness(&self.pair, a)
    }
    /// (dk_t/dδ)/k_t at overlap δ: 1/(2δ) for Mindlin, 0 for a constant k_t.
    fn log_rate(&self, delta: f64) -> f64 {
        match self.spring.stiffness {
            TangentialStiffness::Mindlin => 0.5 / delta,
            _ => 0.0,
        }
    }
    /// γ_t at contact radius a.
    fn gamma(&self, a: f64) -> f64 {
        let zeta = self.spring.damping_ratio;
        if zeta > 0.0 {
            2.0 * zeta * (self.pair.effective_mass * self.kt(a)).sqrt()
        } else {
            0.0
        }
    }
    /// Largest elastic overlap at normal speed v (½ m v² = (2/5) k δ^{5/2}).
    fn max_overlap(&self, v: f64) -> f64 {
        (1.25 * self.pair.effective_mass * v * v / self.k).powf(0.4)
    }
    /// Hertz time scale t0 = δ0/v, δ0 = (m v²/k)^{2/5}; the contact lasts 3.218 t0.
    fn time_scale(&self, v: f64) -> f64 {
        (self.pair.effective_mass * v * v / self.k).powf(0.4) / v
    }
}

/// Which variable a phase runs in: σ = δ^{1/4} near the ends, else time.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Var {
    Sigma,
    Time,
}

/// The slider's state: sticking, or sliding with F_t along s ĉ (s = ±1).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Slider {
    Stick,
    Slide(f64),
}

/// Result of a reference solution (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferenceOutcome {
    /// Velocity of the sphere after the contact.
    pub velocity: Vector3<f64>,
    /// Spin of the sphere after the contact.
    pub spin: Vector3<f64>,
    /// Duration of the contact \[s\].
    pub contact_time: f64,
    /// Stick–slip transitions during the contact.
    pub transitions: u32,
    /// RK4 steps taken (events included).
    pub steps: u64,
}

/// The continuous oblique impact of a sphere on a wall ([`Oblique`]).
pub struct WallReference;

impl WallReference {
    /// Solves `o` (elastic Hertz, any tangential spring; module docs) with
    /// `steps` RK4 steps per phase.
    pub fn solve(o: &Oblique, steps: usize) -> Result<ReferenceOutcome> {
        if steps < 10 {
            return Err(Error::invalid("steps", steps as f64, "[10, inf)"));
        }
        let p = Parts::of(&o.law, &o.pair)?;
        let m = o.pair.effective_mass;
        let radius = o.pair.effective_radius;
        let inertia = o.inertia();
        let lambda = 1.0 + m * radius * radius / inertia;
        let mu = o.pair.friction;
        let vn = positive("normal_speed", o.normal_speed())?;
        let c0v = o.contact_velocity(&o.velocity, &o.spin);
        let c0 = c0v.norm();
        let dir = if c0 > 0.0 { c0v / c0 } else { Vector3::x() };
        let sqrt_r = radius.sqrt();
        let sigma_sw = (0.5 * p.max_overlap(vn)).sqrt().sqrt();
        let h_time = 3.2 * p.time_scale(vn) / steps as f64;

        // y = [t, δ, δ', J, S]: J the tangential impulse along ĉ, S the spring
        // state (F_s loading, F_s/k_t unloading; unused while sliding).
        type Y = [f64; 5];
        // (δ, a) of a point of a phase.
        let geometry = |var: Var, x: f64, y: &Y| -> (f64, f64) {
            match var {
                Var::Sigma => (x * x * x * x, sqrt_r * x * x),
                Var::Time => {
                    let d = y[1].max(0.0);
                    (d, (radius * d).sqrt())
                }
            }
        };
        // (F_n, F_t, F_s, c, k_t, γ) at a point, for the slider state and loading flag.
        let forces = |var: Var, x: f64, y: &Y, slider: Slider, unloading: bool| {
            let (d, a) = geometry(var, x, y);
            let fnorm = p.k * d * d.sqrt();
            let c = c0 + lambda * y[3] / m;
            let kt = p.kt(a);
            let gamma = p.gamma(a);
            let (ft, fs) = match slider {
                Slider::Stick => {
                    let fs = if unloading { y[4] * kt } else { y[4] };
                    (fs - gamma * c, fs)
                }
                Slider::Slide(s) => {
                    let ft = s * mu * fnorm;
                    (ft, ft + gamma * c)
                }
            };
            (fnorm, ft, fs, c, kt, gamma, d)
        };
        let rhs = |var: Var, slider: Slider, unloading: bool| {
            move |x: f64, y: &Y| -> Y {
                let (fnorm, ft, _, c, kt, _, _) = forces(var, x, y, slider, unloading);
                let ds = match slider {
                    Slider::Stick if unloading => -c,
                    Slider::Stick => -kt * c,
                    Slider::Slide(_) => 0.0,
                };
                let rate = [1.0, y[2], -fnorm / m, ft, ds];
                match var {
                    Var::Time => rate,
                    Var::Sigma => {
                        let w = 4.0 * x * x * x / y[2];
                        rate.map(|r| r * w)
                    }
                }
            }
        };
        // μF_n − |F_t| (sticking: falls through 0 at the slip).
        let slip = |var: Var, unloading: bool| {
            move |x: f64, y: &Y| -> f64 {
                let (fnorm, ft, ..) = forces(var, x, y, Slider::Stick, unloading);
                mu * fnorm - ft.abs()
            }
        };
        // s dF_t/dt|_stick − μ dF_n/dt (sliding: falls through 0 when it sticks).
        let grip = |var: Var, s: f64, unloading: bool| {
            move |x: f64, y: &Y| -> f64 {
                let (_, ft, fs, c, kt, gamma, d) = forces(var, x, y, Slider::Slide(s), unloading);
                let rate = y[2];
                let spring_rate = if unloading {
                    fs * p.log_rate(d) * rate - kt * c
                } else {
                    -kt * c
                };
                let dashpot_rate = gamma * 0.5 * p.log_rate(d) * rate * c + gamma * lambda * ft / m;
                s * (spring_rate - dashpot_rate) - mu * 1.5 * p.k * d.sqrt() * rate
            }
        };

        // The slider at the touch (σ → 0): F_s ≈ −k_t c t against μ F_n.
        let mut slider = if c0 == 0.0 {
            Slider::Stick
        } else {
            let slides = p.spring.damping_ratio > 0.0
                || match p.spring.stiffness {
                    TangentialStiffness::Mindlin => {
                        4.0 * o.pair.effective_shear * c0 / (mu * o.pair.effective_young * vn) > 1.0
                    }
                    _ => true,
                };
            if slides {
                Slider::Slide(-1.0)
            } else {
                Slider::Stick
            }
        };
        let mut unloading = false;
        let mut var = Var::Sigma;
        let (mut x, mut y): (f64, Y) = (0.0, [0.0, 0.0, vn, 0.0, 0.0]);
        let mut transitions = 0u32;
        let mut total_steps = 0u64;
        // Phases: touch in σ up to σ_sw, time until δ falls through σ_sw⁴,
        // exit in σ down to 0.
        let mut exiting = false;
        loop {
            let f = rhs(var, slider, unloading);
            let slider_event: WallEvent<'_> = match slider {
                Slider::Stick => Box::new(slip(var, unloading)),
                Slider::Slide(s) => Box::new(grip(var, s, unloading)),
            };
            let delta_sw = sigma_sw.powi(4);
            let phase_event: WallEvent<'_> = match (var, unloading) {
                (Var::Time, false) => Box::new(|_: f64, y: &Y| y[2]),
                (Var::Time, true) => Box::new(move |_: f64, y: &Y| y[1] - delta_sw),
                _ => Box::new(|_: f64, _: &Y| 1.0),
            };
            let events: [EventFn<'_, 5>; 2] = [&*slider_event, &*phase_event];
            let (x_end, h) = match (var, exiting) {
                (Var::Sigma, false) => (sigma_sw, sigma_sw / steps as f64),
                (Var::Sigma, true) => (0.0, -sigma_sw / steps as f64),
                (Var::Time, _) => (f64::INFINITY, h_time),
            };
            let stop = run(&f, &events, (x, y), x_end, h)?;
            total_steps += stop.steps;
            x = stop.x;
            y = stop.y;
            let (fnorm, ft, fs, _, kt, _, d) = forces(var, x, &y, slider, unloading);
            match stop.event {
                Some(0) => {
                    transitions += 1;
                    slider = match slider {
                        Slider::Stick => Slider::Slide(if ft >= 0.0 { 1.0 } else { -1.0 }),
                        Slider::Slide(_) => {
                            y[4] = if unloading { fs / kt } else { fs };
                            Slider::Stick
                        }
                    };
                    let _ = fnorm;
                }
                Some(_) => {
                    if !unloading {
                        // largest overlap: on to unloading
                        unloading = true;
                        if slider == Slider::Stick {
                            y[4] = fs / kt;
                        }
                    } else {
                        // δ fell through σ_sw⁴: the exit phase, in σ
                        let sigma = d.sqrt().sqrt();
                        y[1] = d;
                        x = sigma;
                        var = Var::Sigma;
                        exiting = true;
                    }
                }
                None => match (var, exiting) {
                    (Var::Sigma, false) => {
                        // the touch phase is over: on in time
                        let t = y[0];
                        y[1] = x.powi(4);
                        x = t;
                        var = Var::Time;
                    }
                    (Var::Sigma, true) => break,
                    (Var::Time, _) => unreachable!("the time phase ends by an event"),
                },
            }
        }
        let jt = dir * y[3];
        let jn = m * (vn - y[2]);
        let arm = Vector3::new(0.0, 0.0, -radius);
        Ok(ReferenceOutcome {
            velocity: o.velocity + (jt + Vector3::z() * jn) / m,
            spin: o.spin + arm.cross(&jt) / inertia,
            contact_time: y[0],
            transitions,
            steps: total_steps,
        })
    }
}

/// Result of [`PairReference::solve`] (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairReferenceOutcome {
    /// v_i − v_j after the contact.
    pub relative_velocity: Vector3<f64>,
    pub spin_i: Vector3<f64>,
    pub spin_j: Vector3<f64>,
    /// Duration of the contact \[s\].
    pub contact_time: f64,
}

/// The continuous two-sphere impact with the lever arms R_i, R_j and the
/// normal of the touch: [`WallReference`] of the equivalent wall impact
/// ([`SpherePair::equivalent_wall`], where the identity is derived), mapped
/// back.
pub struct PairReference;

impl PairReference {
    /// Solves `s` (elastic Hertz, any tangential spring) with `steps` RK4
    /// steps per phase.
    pub fn solve(s: &SpherePair, steps: usize) -> Result<PairReferenceOutcome> {
        let wall = s.equivalent_wall()?;
        let r = WallReference::solve(&wall.oblique, steps)?;
        let (relative_velocity, spin_i, spin_j) = s.from_equivalent_wall(&wall, &r.velocity, &r.spin);
        Ok(PairReferenceOutcome {
            relative_velocity,
            spin_i,
            spin_j,
            contact_time: r.contact_time,
        })
    }
}
