//! How the law is evaluated once a host step: at the point (x_n, ẋ_{n−1/2})
//! or as the average of the force over the step (docs/physics.md,
//! "Step-averaged force").
//!
//! Hosts integrate with a leapfrog: the force of step n is evaluated once
//! from the overlap δ_n and the half-step rate ẋ_{n−1/2}, and that force
//! acts over [t_n − dt/2, t_n + dt/2]. The point evaluation has two first
//! order errors: the dashpot sees a rate half a step old, and the touch and
//! the release fall inside a step, where the force is not smooth. The step
//! average removes both:
//!
//! - the rate of the step is the mean of the half-step rates around it,
//!   w = (ẋ_{n−1/2} + ẋ_{n+1/2})/2, with ẋ_{n+1/2} from this contact's force
//!   taken implicitly (trapezoidal damping) and the rest of the relative
//!   acceleration (gravity, other contacts) G from the last step:
//!   m* ẍ = −F + G, G_{n−1} = m* (ẋ_{n−1/2} − ẋ_{n−3/2})/dt + F_{n−1}, so
//!   w (1 + c_v dt/2m*) = ẋ_{n−1/2} + (dt/2m*)(G_{n−1} − F_s(δ_n)), c_v the
//!   dashpot's viscosity at δ_n ([`step_rate`]). At rest G = F_s exactly and
//!   w = 0; for an isolated pair G = 0 and the damping is the trapezoidal
//!   rule, stable for every damping below the undamped limit ω dt < 2
//!   (the point scheme's limit shrinks with the damping);
//! - the overlap moves linearly at that rate through the step,
//!   δ(t) = δ_n + w (t − t_n), and the force returned is
//!   (1/dt) ∫ max(0, F(δ(t), w)) dt (force criterion) or (1/dt) ∫ F dt over
//!   δ(t) > 0 (overlap criterion) over the step, in closed form: for
//!   F = k δ^p + c δ^q w the mean of δ^p over [a, b] is a divided
//!   difference that the parts evaluate without cancellation
//!   ([`mean_power_3_2`] and the others: square roots only);
//! - the first step of a contact integrates from the touch the last step's
//!   motion implies, and a step after which the host will not call the
//!   contact again (the next overlap, predicted with this force and G, is
//!   ≤ 0) up to the exit.
//!
//! At rest (w = 0) the step average is the point force, bit for bit.

use super::parts::{Damping, Spring};
use super::separation::Separation;
use crate::error::{Error, Result};
use crate::pair::Pair;
use serde::Serialize;

/// How a host step evaluates the law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Integration {
    /// F(δ_n, ẋ_{n−1/2}): what every host's built-in law does.
    #[default]
    Point = 0,
    /// The force averaged over the step (module docs).
    StepAverage = 1,
}

impl Integration {
    /// Every mode, in C ABI order.
    pub const ALL: &'static [Integration] = &[Integration::Point, Integration::StepAverage];
    /// Every mode's name, in C ABI order.
    pub const NAMES: &'static [&'static str] = &["point", "step_average"];
    /// The names NUL-terminated, for the C ABI (`dc_integration_name`).
    pub const C_NAMES: &'static [&'static [u8]] = &[
        &super::nul_terminated::<{ Integration::NAMES[0].len() + 1 }>(Integration::NAMES[0]),
        &super::nul_terminated::<{ Integration::NAMES[1].len() + 1 }>(Integration::NAMES[1]),
    ];

    /// The name ("point", "step_average").
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
    /// What the mode means, for help texts.
    pub fn meaning(self) -> &'static str {
        match self {
            Integration::Point => "the force at the step's overlap and half-step rate (the hosts' own laws)",
            Integration::StepAverage => {
                "the force averaged over the step, with the rate extrapolated to the step's time \
                 (second order in dt, independent of the touch phase)"
            }
        }
    }
    /// Index in the C ABI (`dc_integration`).
    pub fn index(self) -> usize {
        self as usize
    }
    /// The mode of C ABI index `i`.
    pub fn from_index(i: usize) -> Option<Integration> {
        Self::ALL.get(i).copied()
    }
    /// "point, step_average": the allowed names, for messages.
    pub fn allowed() -> String {
        Self::NAMES.join(", ")
    }
    /// Doubles of `dc_contact_state` a law with this mode reads and writes
    /// beyond the tangential spring (see `ContactState`; a tangential
    /// dashpot adds its last slip velocity, and in point mode
    /// `previous_reach` as the fresh-contact marker).
    pub fn state_doubles(self) -> usize {
        match self {
            Integration::Point => 0,
            Integration::StepAverage => 2,
        }
    }
}

/// How a law evaluates a host step, as a part of the composed law: the
/// [`Integration`] itself (chosen at run time, for the paths that are not
/// per contact), or [`PointEvaluation`] and [`StepAveraged`] (chosen once
/// per law, at compile time: the hot path's parts, `crate::law::
/// dispatch_hot_parts`). Both run the same code, so they give the same
/// result bit for bit.
pub trait Evaluation: Copy + Send + Sync + 'static {
    /// [`Integration::StepAverage`].
    fn step_average(&self) -> bool;
}

impl Evaluation for Integration {
    #[inline(always)]
    fn step_average(&self) -> bool {
        *self == Integration::StepAverage
    }
}

/// [`Integration::Point`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PointEvaluation;

/// [`Integration::StepAverage`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StepAveraged;

impl Evaluation for PointEvaluation {
    #[inline(always)]
    fn step_average(&self) -> bool {
        false
    }
}

impl Evaluation for StepAveraged {
    #[inline(always)]
    fn step_average(&self) -> bool {
        true
    }
}

/// Runs `$body` with `$e` bound to the [`Evaluation`] type of the
/// [`Integration`] `$mode` (one arm per mode).
macro_rules! dispatch_evaluation {
    ($mode:expr, $e:ident => $body:expr) => {
        match $mode {
            $crate::model::Integration::Point => {
                let $e = $crate::model::integration::PointEvaluation;
                $body
            }
            $crate::model::Integration::StepAverage => {
                let $e = $crate::model::integration::StepAveraged;
                $body
            }
        }
    };
}
pub(crate) use dispatch_evaluation;

impl std::fmt::Display for Integration {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Integration {
    type Err = Error;
    /// An unknown name is an error listing the allowed names.
    fn from_str(s: &str) -> Result<Integration> {
        Self::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| super::unknown_name("integration", s, &Self::allowed()))
    }
}

// ---------------------------------------------------------------------------
// Means of powers over an overlap interval [a, b] (a, b ≥ 0, either order,
// not both 0): (1/(b − a)) ∫_a^b x^p dx, written as a ratio of sums of
// products of roots so that nothing cancels when a and b are close; a = b
// gives a^p exactly as the point formula computes it.

/// Mean of x over [a, b].
#[inline(always)]
pub fn mean_power_1(a: f64, b: f64) -> f64 {
    0.5 * (a + b)
}

/// Mean of x^{3/2} over [a, b]: with u = √a, v = √b,
/// (2/5)(u⁵ − v⁵)/(u² − v²) = (2/5)(u⁴ + u³v + u²v² + uv³ + v⁴)/(u + v).
#[inline(always)]
pub fn mean_power_3_2(a: f64, b: f64) -> f64 {
    let (u, v) = (a.sqrt(), b.sqrt());
    mean_power_3_2_roots(u, v)
}

/// [`mean_power_3_2`] from the roots u = √a, v = √b.
#[inline(always)]
pub fn mean_power_3_2_roots(u: f64, v: f64) -> f64 {
    let (u2, v2, uv) = (u * u, v * v, u * v);
    0.4 * (u2 * u2 + uv * (u2 + uv + v2) + v2 * v2) / (u + v)
}

/// Mean of x^{1/2} over [a, b] from u = √a, v = √b:
/// (2/3)(u³ − v³)/(u² − v²) = (2/3)(u² + uv + v²)/(u + v).
#[inline(always)]
pub fn mean_power_1_2_roots(u: f64, v: f64) -> f64 {
    (2.0 / 3.0) * (u * u + u * v + v * v) / (u + v)
}

/// Mean of x^{1/4} over [a, b] from r = a^{1/4}, s = b^{1/4}:
/// (4/5)(r⁵ − s⁵)/(r⁴ − s⁴) = (4/5)(r⁴ + r³s + r²s² + rs³ + s⁴)/((r + s)(r² + s²)).
#[inline(always)]
pub fn mean_power_1_4_roots(r: f64, s: f64) -> f64 {
    let (r2, s2, rs) = (r * r, s * s, r * s);
    0.8 * (r2 * r2 + rs * (r2 + rs + s2) + s2 * s2) / ((r + s) * (r2 + s2))
}

/// What the step average reads besides the spring and damper.
#[derive(Debug, Clone, Copy)]
pub struct StepInput {
    /// δ_n > 0 [m].
    pub overlap: f64,
    /// ẋ_{n−1/2} [m/s] (> 0 approaching).
    pub rate: f64,
    /// ẋ_{n−3/2} [m/s], when known.
    pub previous_rate: f64,
    /// F_{n−1} [N], the normal force this contact returned on the last step, when known.
    pub previous_force: f64,
    /// None for a fresh contact; else the part of this step [steps, 0 to
    /// 1/2] that the last step's force already covered.
    pub reach: Option<f64>,
    /// dt [s].
    pub dt: f64,
}

/// The step-averaged normal force (module docs): F ≥ 0 under the force
/// criterion (0: released for the whole step), of either sign under the
/// overlap criterion; and the part of the next step [steps] that it covers. `k`, `c`: the spring constant and dashpot coefficient
/// of the pair; `spring_force`: F_s(δ_n) as the spring part computed it,
/// the result when the overlap does not move (w = 0), so that rest is the
/// point force exactly.
#[inline(always)]
pub fn step_average<S: Spring, D: Damping>(
    pair: &Pair,
    separation: Separation,
    k: f64,
    c: f64,
    spring_force: f64,
    input: &StepInput,
) -> (f64, f64) {
    let StepInput {
        overlap,
        rate,
        dt,
        reach,
        ..
    } = *input;
    let w = step_rate::<D>(pair, c, spring_force, input);
    if w == 0.0 {
        return (spring_force, 0.0);
    }
    let mut t_lo = -0.5 * dt;
    if let Some(covered) = reach {
        // the last step's force already covered the start of this one
        t_lo += covered * dt;
    } else if rate > 0.0 && overlap < rate * dt {
        // first step: from the touch the motion of the last step implies
        t_lo = -overlap / rate;
    }
    let mut t_hi = 0.5 * dt;
    if w < 0.0 && overlap + w * dt <= 0.0 {
        // The overlap reaches 0 within dt: the host may drop the contact
        // after this step (it does when δ_{n+1} ≤ 0), so this force carries
        // the impulse up to the exit; if the host calls the contact again,
        // that step starts where this one ended (`reach`).
        t_hi = t_hi.max(overlap / -w);
    }
    if !(t_lo < t_hi) {
        return (0.0, 0.0);
    }
    let force = mean_over::<S, D>(separation, k, c, overlap, w, t_lo, t_hi) / dt;
    (force, (t_hi - 0.5 * dt) / dt)
}

/// ∫ F dt over [t_n + t_lo, t_n + t_hi] (t_lo < t_hi) with δ = δ_n + w t
/// (w ≠ 0), over the times where the force acts: δ > 0, and under the force
/// criterion F > 0 (receding: δ above the force zero
/// δ_0 = (c|w|/k)^{1/(p−q)}, since F/δ^q = k δ^{p−q} − c|w| increases with δ).
#[inline(always)]
fn mean_over<S: Spring, D: Damping>(
    separation: Separation,
    k: f64,
    c: f64,
    overlap: f64,
    w: f64,
    mut t_lo: f64,
    mut t_hi: f64,
) -> f64 {
    let (a, b) = (overlap + w * t_lo, overlap + w * t_hi);
    let (lower, upper) = if w > 0.0 { (a, b) } else { (b, a) };
    let mut floor = 0.0;
    if D::ACTIVE && separation == Separation::Force && w < 0.0 {
        let x = lower.max(0.0);
        if !(x > 0.0 && S::force(k, x) + D::force(c, x, w) > 0.0) {
            floor = zero_force_overlap::<S, D>(k, c, -w);
        }
    }
    if !(upper > floor) {
        return 0.0;
    }
    let (mut x0, mut x1) = (a, b);
    if lower < floor {
        if w > 0.0 {
            t_lo = (floor - overlap) / w;
            x0 = floor;
        } else {
            t_hi = (overlap - floor) / -w;
            x1 = floor;
        }
    }
    (t_hi - t_lo) * (S::mean_force(k, x0, x1) + D::mean_force(c, x0, x1, w))
}

/// The step's rate w (module docs). A fresh contact's G is unknown: if it
/// touched during the last step it takes G = 0 (a collision: the contact
/// force dominates), else (made overlapping, or its history lost) its
/// half-step rate, so that at rest it gets the point force.
#[inline(always)]
pub fn step_rate<D: Damping>(pair: &Pair, c: f64, spring_force: f64, input: &StepInput) -> f64 {
    let rest = match input.reach {
        Some(_) => (input.rate - input.previous_rate) * pair.effective_mass / input.dt + input.previous_force,
        None if input.overlap < input.rate * input.dt => 0.0,
        None => return input.rate,
    };
    let half = 0.5 * input.dt / pair.effective_mass;
    let drive = input.rate + half * (rest - spring_force);
    if D::ACTIVE {
        drive / (1.0 + half * D::viscosity(c, input.overlap))
    } else {
        drive
    }
}

/// δ_0 with F_s(δ_0) + F_d(δ_0, −speed) = 0: k δ^p = c δ^q speed.
#[inline(always)]
fn zero_force_overlap<S: Spring, D: Damping>(k: f64, c: f64, speed: f64) -> f64 {
    let ratio = c * speed / k;
    let inverse = 1.0 / (S::EXPONENT - D::EXPONENT);
    if inverse == 1.0 {
        ratio
    } else {
        ratio.powf(inverse)
    }
}
