//! Tangential ingredients: a spring with a Coulomb slider (Cundall & Strack
//! 1979) with per-contact history, or nothing.
//!
//! The spring is incremental (docs/physics.md, "Tangential spring"): the
//! history is the elastic spring force F_s itself, advanced by
//! ΔF_s = −k_t(δ) v_t dt, and scaled by k_t(δ)/k_t(δ_prev) only while the
//! contact unloads (Di Renzo & Di Maio 2005; Thornton et al. 2013). The
//! total form F_t = −k_t(δ) ξ would create (k_t(δ2) − k_t(δ1)) s²/2 of energy
//! on a closed loop (shear at δ1, load to δ2, shear back, unload); the
//! incremental form never increases the stored energy |F_s|²/(2 k_t) without
//! work, since loading keeps F_s as k_t grows and unloading shrinks it with
//! k_t.

use crate::error::{non_negative, positive, Error, Result};
use crate::pair::{self, Pair};
use crate::parameter::table::{id, Read, Values};
use nalgebra::Vector3;

/// The tangential models by name (C ABI order, `dc_tangential_model`), with
/// the parameters each reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TangentialKind {
    /// Frictionless.
    None = 0,
    /// A constant k_t (given, as a ratio of the normal stiffness, or from a
    /// tangential restitution).
    Linear = 1,
    /// Mindlin's k_t = 8 G* sqrt(R* δ).
    Mindlin = 2,
}

impl TangentialKind {
    pub const ALL: &'static [TangentialKind] = &[TangentialKind::None, TangentialKind::Linear, TangentialKind::Mindlin];
    pub const NAMES: &'static [&'static str] = &["none", "linear", "mindlin"];
    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
    pub fn index(self) -> usize {
        self as usize
    }
    /// The parameters the model reads (`crate::parameter`): the friction
    /// (the pair's Coulomb limit), the dashpot ratio, and the stiffness's
    /// own inputs.
    pub fn reads(self) -> &'static [Read] {
        const LINEAR: &[Read] = &[
            Read::optional(id::FRICTION),
            Read::optional(id::TANGENTIAL_DAMPING_RATIO),
            Read::one_of(
                id::TANGENTIAL_STIFFNESS,
                &[id::TANGENTIAL_RESTITUTION, id::TANGENTIAL_STIFFNESS_RATIO],
            ),
            // e_t sets the spring and the dashpot over the contact time
            Read::one_of(
                id::TANGENTIAL_RESTITUTION,
                &[id::TANGENTIAL_STIFFNESS, id::TANGENTIAL_STIFFNESS_RATIO],
            )
            .excluding(&[id::TANGENTIAL_DAMPING_RATIO])
            .requiring(id::CONTACT_TIME),
            // k_t = κ k_n of a given constant normal stiffness
            Read::one_of(
                id::TANGENTIAL_STIFFNESS_RATIO,
                &[id::TANGENTIAL_STIFFNESS, id::TANGENTIAL_RESTITUTION],
            )
            .requiring(id::NORMAL_STIFFNESS),
            // the second-order form: the touch step's part of the drift and
            // the dashpot at the step's time
            Read::optional(id::TANGENTIAL_INCREMENT),
        ];
        const MINDLIN: &[Read] = &[
            Read::optional(id::FRICTION),
            Read::optional(id::TANGENTIAL_DAMPING_RATIO),
            // G* of k_t = 8 G* a: the pair's own, or mixed from the bodies'
            // E and ν (docs/physics.md, "Convention")
            Read::optional(id::EFFECTIVE_SHEAR_MODULUS),
            Read::always(id::YOUNG).unless(id::EFFECTIVE_SHEAR_MODULUS),
            Read::always(id::POISSON).unless(id::EFFECTIVE_SHEAR_MODULUS),
            // the second-order form: the drift's mean k_t (k_t grows with the
            // overlap) and the dashpot at the step's time
            Read::optional(id::TANGENTIAL_INCREMENT),
        ];
        match self {
            TangentialKind::None => &[],
            TangentialKind::Linear => LINEAR,
            TangentialKind::Mindlin => MINDLIN,
        }
    }

    /// The spring of this model from the law's resolved values (every rule
    /// of [`Self::reads`] already checked, `crate::parameter::resolve`):
    /// `None` for a frictionless law. The model's parameters are read here
    /// and nowhere else.
    pub fn spring(self, values: &Values) -> Result<Option<CoulombSpring>> {
        let v = |p| values.get(p).unwrap_or(0.0);
        let damping_ratio = non_negative("tangential_damping_ratio", v(id::TANGENTIAL_DAMPING_RATIO))?;
        let increment = values
            .get(id::TANGENTIAL_INCREMENT)
            .map_or(TangentialIncrement::EndPoint, |k| TangentialIncrement::ALL[k as usize]);
        let restitution = v(id::TANGENTIAL_RESTITUTION);
        if restitution != 0.0 && self != TangentialKind::Linear {
            return Err(Error::OutOfRange {
                parameter: "tangential_restitution",
                value: restitution,
                allowed: format!(
                    "0 (not given) with tangential_model {} (it sets the linear tangential spring)",
                    self.name()
                ),
            });
        }
        let stiffness = match self {
            TangentialKind::None => return Ok(None),
            TangentialKind::Linear if restitution != 0.0 => return from_restitution(values, increment).map(Some),
            TangentialKind::Linear if values.has(id::TANGENTIAL_STIFFNESS_RATIO) => {
                let ratio = positive("tangential_stiffness_ratio", v(id::TANGENTIAL_STIFFNESS_RATIO))?;
                let normal = positive("normal_stiffness", v(id::NORMAL_STIFFNESS))?;
                TangentialStiffness::Linear(positive("tangential_stiffness", ratio * normal)?)
            }
            TangentialKind::Linear => {
                TangentialStiffness::Linear(positive("tangential_stiffness", v(id::TANGENTIAL_STIFFNESS))?)
            }
            TangentialKind::Mindlin => TangentialStiffness::Mindlin,
        };
        Ok(Some(CoulombSpring {
            stiffness,
            damping_ratio,
            increment,
        }))
    }
}

/// The tangential spring and dashpot of a tangential restitution e_t
/// (`crate::law::LawConfig::tangential_restitution`; Pournin et al. 2001,
/// with the factor 2 of the dashpot that YADE's ViscElMat corrects): the
/// contact point of two solid spheres in sticking contact moves as a mass
/// m_t = (2/7) m* (translation and rotation, Schäfer, Dippel & Wolf 1996);
/// a damped oscillator of that mass whose half period is t_c and whose
/// velocity ratio over it is e_t has ζ = −ln e_t/sqrt(π² + ln² e_t) and
/// ω = sqrt(π² + ln² e_t)/t_c, so k_t = m_t ω² = (2/7) m* (π² + ln² e_t)/t_c²
/// and γ_t = 2 ζ sqrt(m_t k_t), i.e. the ratio ζ sqrt(2/7) of the core's
/// γ_t = 2 ratio sqrt(m* k_t).
fn from_restitution(values: &Values, increment: TangentialIncrement) -> Result<CoulombSpring> {
    let v = |p| values.get(p).unwrap_or(0.0);
    let et = v(id::TANGENTIAL_RESTITUTION);
    if !(et > 0.0 && et <= 1.0) {
        return Err(Error::invalid("tangential_restitution", et, "(0, 1]"));
    }
    if v(id::CONTACT_TIME) == 0.0 {
        return Err(Error::OutOfRange {
            parameter: "tangential_restitution",
            value: et,
            allowed: "0 (not given) without contact_time (the tangential spring's half period is the contact time)"
                .to_string(),
        });
    }
    let tc = positive("contact_time", v(id::CONTACT_TIME))?;
    for (p, what) in [
        (id::TANGENTIAL_STIFFNESS, "spring"),
        (id::TANGENTIAL_DAMPING_RATIO, "dashpot"),
    ] {
        if v(p) != 0.0 {
            return Err(Error::OutOfRange {
                parameter: p.name(),
                value: v(p),
                allowed: format!("0 (not given) with tangential_restitution, which sets the tangential {what}"),
            });
        }
    }
    let (ln, pi2) = (et.ln(), std::f64::consts::PI * std::f64::consts::PI);
    let per_mass = 2.0 / 7.0 * (pi2 + ln * ln) / (tc * tc);
    if !(per_mass.is_finite() && per_mass > 0.0) {
        return Err(Error::NoSolution(format!(
            "contact_time = {}, tangential_restitution = {}: the tangential spring per unit mass {} is not finite \
             and > 0",
            crate::error::shown(tc),
            crate::error::shown(et),
            crate::error::shown(per_mass)
        )));
    }
    Ok(CoulombSpring {
        stiffness: TangentialStiffness::PerMass(per_mass),
        damping_ratio: (2.0f64 / 7.0).sqrt() * -ln / (pi2 + ln * ln).sqrt(),
        increment,
    })
}

/// What a tangential model returns for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TangentialResult {
    pub force: Vector3<f64>,
    pub sliding: bool,
    /// k_t of this step (its sign is checked by the caller: a negative
    /// G* would make the spring drive the slip).
    pub stiffness: f64,
}

/// Inputs of one tangential evaluation.
#[derive(Debug, Clone, Copy)]
pub struct TangentialInput<'a> {
    pub pair: &'a Pair,
    /// Hertz contact radius a = sqrt(R* δ) at the overlap δ > 0.
    pub contact_radius: f64,
    /// Overlap δ > 0 [m].
    pub overlap: f64,
    /// Overlap rate δ' (> 0 approaching) [m/s].
    pub overlap_rate: f64,
    /// Current normal force F_n (may be < 0 under the overlap criterion).
    pub normal_force: f64,
    /// Unit normal from j to i.
    pub normal: Vector3<f64>,
    /// Tangential relative velocity at the contact point: the velocity of
    /// the host's drift that ended at this step (v_{n−1/2} under the
    /// leapfrog), the rate of the spring's increment.
    pub tangential_velocity: Vector3<f64>,
    /// The slip velocity the dashpot reads, at the step's time t_n: with a
    /// dashpot, extrapolated from the last two slip velocities
    /// (docs/physics.md, "Order in dt"; `ContactLaw::step`), else
    /// `tangential_velocity`.
    pub dashpot_velocity: Vector3<f64>,
    pub dt: f64,
}

/// Step 1 of the increment (docs/physics.md, "Tangential spring"): rotates
/// a vector `f` stored in the last step's tangent plane (the spring force;
/// the dashpot's previous slip velocity) into the plane normal to the unit
/// `n`, keeping its length (the contact frame turns with the particles):
/// project, then rescale by 1/sqrt(1 − ε), ε = (f·n)²/|f|². For ε ≤ 1e-10
/// (a frame rotation below 1e-5 rad in one step, the usual case) the rescale
/// changes the length by less than 5e-11 and its division and square root
/// are skipped. The rescale also multiplies the projection's round-off along
/// n (ε |f|) by the same factor, so that branch projects once more: f stays
/// in the tangent plane to round-off of |f| however far the frame turned.
#[inline(always)]
pub(crate) fn rotate_into_plane(f: &mut Vector3<f64>, n: &Vector3<f64>) {
    let n = *n;
    let along = f.dot(&n);
    let length2 = f.norm_squared();
    *f -= n * along;
    if along * along > 1e-10 * length2 {
        let projected2 = f.norm_squared();
        if projected2 > 0.0 {
            *f *= (length2 / projected2).sqrt();
            *f -= n * f.dot(&n);
        }
    }
}

/// The tangential part of a law.
pub trait Tangential: Copy + Send + Sync + 'static {
    /// True if the model has friction (and so uses the history).
    const ACTIVE: bool;
    /// Advances the elastic spring force `spring` (the history) and returns
    /// the tangential force on i.
    fn force(&self, input: &TangentialInput<'_>, spring: &mut Vector3<f64>) -> TangentialResult;
    /// Spring stiffness k_t at contact radius a = sqrt(R* x).
    fn stiffness(&self, pair: &Pair, contact_radius: f64) -> f64;
    /// Dashpot ratio of critical damping.
    fn damping_ratio(&self) -> f64;
    /// The dashpot reads the slip velocity extrapolated to the step's time
    /// (`input.dashpot_velocity`, the last step's slip velocity kept in the
    /// state): a dashpot with the second-order increment
    /// ([`TangentialIncrement::DriftMean`]; docs/physics.md, "Order in
    /// dt"). The first-order form reads the drift's own slip velocity, as
    /// the hosts' own laws do.
    fn dashpot_at_step_time(&self) -> bool {
        false
    }
    /// Checks the pair fields the model reads (see [`crate::law::ContactLaw::check_pair`]).
    fn check_pair(&self, pair: &Pair) -> Result<()>;
}

/// Frictionless: no tangential force, no history work.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Frictionless;

impl Tangential for Frictionless {
    const ACTIVE: bool = false;
    #[inline(always)]
    fn force(&self, _input: &TangentialInput<'_>, _spring: &mut Vector3<f64>) -> TangentialResult {
        TangentialResult {
            force: Vector3::zeros(),
            sliding: false,
            stiffness: 0.0,
        }
    }
    fn stiffness(&self, _pair: &Pair, _contact_radius: f64) -> f64 {
        0.0
    }
    fn damping_ratio(&self) -> f64 {
        0.0
    }
    fn check_pair(&self, _pair: &Pair) -> Result<()> {
        Ok(())
    }
}

/// Tangential spring stiffness law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TangentialStiffness {
    /// Mindlin (1949) no-slip stiffness k_t = 8 G* sqrt(R* δ).
    Mindlin,
    /// Constant k_t [N/m].
    Linear(f64),
    /// Per unit mass, k_t = κ m* [κ in 1/s²] (from a contact time and a
    /// tangential restitution, `crate::law::LawConfig::tangential_restitution`).
    PerMass(f64),
}

/// The stiffness of the spring's loading increment ΔF_s = −k v_t dt
/// (docs/physics.md, "Tangential spring", "Order in dt").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TangentialIncrement {
    /// k = k_t(δ), the stiffness at the end of the host's drift: first order
    /// in dt while a contact sticks during loading.
    #[default]
    EndPoint,
    /// While loading (δ' > 0), k is the exact mean of k_t over the drift from
    /// δ − δ' dt to δ, and only its part inside the contact counts (on the
    /// touch step, a fraction δ/(δ' dt)): second order in dt.
    DriftMean,
}

impl TangentialIncrement {
    /// The names of the parameter table's `tangential_increment`, by index.
    pub const NAMES: &'static [&'static str] = &["end_point", "drift_mean"];
    /// [`Self::NAMES`], NUL-terminated (the C ABI's choice names).
    pub const C_NAMES: &'static [&'static [u8]] = &[b"end_point\0", b"drift_mean\0"];
    pub const ALL: [TangentialIncrement; 2] = [TangentialIncrement::EndPoint, TangentialIncrement::DriftMean];
    pub fn index(self) -> usize {
        self as usize
    }
}

/// The stiffness law of a tangential spring: the [`TangentialStiffness`]
/// itself (chosen at run time), or one of [`MindlinStiffness`],
/// [`ConstantStiffness`] and [`PerMassStiffness`] (chosen once per law, at
/// compile time: the hot path's parts, `crate::law::dispatch_hot_parts`).
/// Both run the same code ([`CoulombSpringOf`]), so they give the same
/// result bit for bit.
pub trait StiffnessLaw: Copy + Send + Sync + 'static {
    /// k_t = 8 G* a grows with the overlap: unloading scales the spring with
    /// it, and the drift mean averages a.
    fn mindlin(&self) -> bool;
    /// k_t = κ m* reads m*.
    fn per_mass(&self) -> bool;
    /// k_t at contact radius `a`.
    fn stiffness(&self, pair: &Pair, contact_radius: f64) -> f64;
}

impl StiffnessLaw for TangentialStiffness {
    #[inline(always)]
    fn mindlin(&self) -> bool {
        matches!(self, TangentialStiffness::Mindlin)
    }
    #[inline(always)]
    fn per_mass(&self) -> bool {
        matches!(self, TangentialStiffness::PerMass(_))
    }
    #[inline(always)]
    fn stiffness(&self, pair: &Pair, contact_radius: f64) -> f64 {
        match *self {
            TangentialStiffness::Mindlin => MindlinStiffness.stiffness(pair, contact_radius),
            TangentialStiffness::Linear(kt) => ConstantStiffness(kt).stiffness(pair, contact_radius),
            TangentialStiffness::PerMass(kappa) => PerMassStiffness(kappa).stiffness(pair, contact_radius),
        }
    }
}

/// A stiffness law fixed as a type, taken from the law's
/// [`TangentialStiffness`].
pub trait FixedStiffness: StiffnessLaw {
    /// The law `s` holds.
    ///
    /// # Safety
    /// `s` must be this type's variant (undefined behaviour otherwise).
    unsafe fn held_by(s: &TangentialStiffness) -> Self;
}

/// Mindlin (1949): k_t = 8 G* sqrt(R* δ) ([`TangentialStiffness::Mindlin`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MindlinStiffness;

/// A constant k_t [N/m] ([`TangentialStiffness::Linear`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantStiffness(pub f64);

/// k_t = κ m* [κ in 1/s²] ([`TangentialStiffness::PerMass`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PerMassStiffness(pub f64);

impl StiffnessLaw for MindlinStiffness {
    #[inline(always)]
    fn mindlin(&self) -> bool {
        true
    }
    #[inline(always)]
    fn per_mass(&self) -> bool {
        false
    }
    #[inline(always)]
    fn stiffness(&self, pair: &Pair, contact_radius: f64) -> f64 {
        8.0 * pair.effective_shear * contact_radius
    }
}

impl StiffnessLaw for ConstantStiffness {
    #[inline(always)]
    fn mindlin(&self) -> bool {
        false
    }
    #[inline(always)]
    fn per_mass(&self) -> bool {
        false
    }
    #[inline(always)]
    fn stiffness(&self, _pair: &Pair, _contact_radius: f64) -> f64 {
        self.0
    }
}

impl StiffnessLaw for PerMassStiffness {
    #[inline(always)]
    fn mindlin(&self) -> bool {
        false
    }
    #[inline(always)]
    fn per_mass(&self) -> bool {
        true
    }
    #[inline(always)]
    fn stiffness(&self, pair: &Pair, _contact_radius: f64) -> f64 {
        self.0 * pair.effective_mass
    }
}

impl FixedStiffness for MindlinStiffness {
    #[inline(always)]
    unsafe fn held_by(_s: &TangentialStiffness) -> Self {
        MindlinStiffness
    }
}

impl FixedStiffness for ConstantStiffness {
    #[inline(always)]
    unsafe fn held_by(s: &TangentialStiffness) -> Self {
        match *s {
            TangentialStiffness::Linear(kt) => ConstantStiffness(kt),
            // SAFETY: the caller's contract.
            _ => unsafe { std::hint::unreachable_unchecked() },
        }
    }
}

impl FixedStiffness for PerMassStiffness {
    #[inline(always)]
    unsafe fn held_by(s: &TangentialStiffness) -> Self {
        match *s {
            TangentialStiffness::PerMass(kappa) => PerMassStiffness(kappa),
            // SAFETY: the caller's contract.
            _ => unsafe { std::hint::unreachable_unchecked() },
        }
    }
}

/// The loading increment of a tangential spring: the
/// [`TangentialIncrement`] itself (run time) or [`EndPoint`] and
/// [`DriftMean`] (compile time), as for [`StiffnessLaw`].
pub trait IncrementLaw: Copy + Send + Sync + 'static {
    /// [`TangentialIncrement::DriftMean`].
    fn drift_mean(&self) -> bool;
}

impl IncrementLaw for TangentialIncrement {
    #[inline(always)]
    fn drift_mean(&self) -> bool {
        *self == TangentialIncrement::DriftMean
    }
}

/// [`TangentialIncrement::EndPoint`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EndPoint;

/// [`TangentialIncrement::DriftMean`] as a type.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriftMean;

impl IncrementLaw for EndPoint {
    #[inline(always)]
    fn drift_mean(&self) -> bool {
        false
    }
}

impl IncrementLaw for DriftMean {
    #[inline(always)]
    fn drift_mean(&self) -> bool {
        true
    }
}

/// Incremental spring + optional dashpot + Coulomb slider |F_t| ≤ μ max(F_n, 0),
/// with the stiffness law `K` and the increment `I` as run-time values
/// ([`CoulombSpring`], what a law keeps) or as types (the hot path's parts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoulombSpringOf<K, I> {
    pub stiffness: K,
    /// γ_t = 2 ratio sqrt(m* k_t); 0 = undamped.
    pub damping_ratio: f64,
    /// The loading increment's stiffness.
    pub increment: I,
}

/// The tangential spring a law keeps: its stiffness law and increment as
/// values.
pub type CoulombSpring = CoulombSpringOf<TangentialStiffness, TangentialIncrement>;

impl<K: StiffnessLaw, I: IncrementLaw> Tangential for CoulombSpringOf<K, I> {
    const ACTIVE: bool = true;

    #[inline(always)]
    fn force(&self, input: &TangentialInput<'_>, spring: &mut Vector3<f64>) -> TangentialResult {
        rotate_into_plane(spring, &input.normal);
        let kt = self.stiffness(input.pair, input.contact_radius);
        if self.increment.drift_mean() {
            return self.drift_mean(input, spring, kt);
        }
        // Unloading (δ' < 0) at an overlap-dependent k_t: F_s scales with
        // k_t(δ)/k_t(δ_prev), δ_prev = δ − δ' dt the overlap of the previous
        // step (docs/physics.md, "Tangential spring"). For Mindlin the ratio
        // is a(δ)/a(δ_prev) = sqrt(δ/δ_prev) ≤ 1. Written without a branch on
        // the sign of δ': δ_prev = δ − min(δ', 0) dt makes the ratio exactly 1
        // while loading, and a resting contact's δ' changes sign every few
        // steps, so a branch there is mispredicted about once per call.
        if self.stiffness.mindlin() {
            let previous = input.overlap - input.overlap_rate.min(0.0) * input.dt;
            *spring *= (input.overlap / previous).sqrt();
        }
        *spring -= input.tangential_velocity * (kt * input.dt);
        self.dashpot_and_slider(input, spring, kt)
    }

    #[inline(always)]
    fn stiffness(&self, pair: &Pair, contact_radius: f64) -> f64 {
        self.stiffness.stiffness(pair, contact_radius)
    }

    fn damping_ratio(&self) -> f64 {
        self.damping_ratio
    }

    #[inline(always)]
    fn dashpot_at_step_time(&self) -> bool {
        self.damping_ratio > 0.0 && self.increment.drift_mean()
    }

    /// μ always; G* and R* for the Mindlin stiffness; m* for the spring per
    /// unit mass and for the dashpot.
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        let mu = pair.friction;
        if !(mu.is_finite() && mu >= 0.0) {
            return Err(Error::invalid("friction", mu, "[0, inf), for the Coulomb slider"));
        }
        if self.stiffness.mindlin() {
            const WHY: &str = "(0, inf), for the Mindlin tangential stiffness";
            pair::require("effective_shear", pair.effective_shear, WHY)?;
            pair::require("effective_radius", pair.effective_radius, WHY)?;
        }
        if self.stiffness.per_mass() {
            pair::require(
                "effective_mass",
                pair.effective_mass,
                "(0, inf), for the tangential spring per unit mass",
            )?;
        }
        if self.damping_ratio > 0.0 {
            pair::require(
                "effective_mass",
                pair.effective_mass,
                "(0, inf), for the tangential dashpot",
            )?;
        }
        Ok(())
    }
}

impl<K: StiffnessLaw, I: IncrementLaw> CoulombSpringOf<K, I> {
    /// Steps 3 and 4 of the increment (docs/physics.md, "Tangential
    /// spring"): the dashpot and the Coulomb slider on the advanced spring
    /// force `spring`, with k_t = `kt` of this step.
    #[inline(always)]
    fn dashpot_and_slider(&self, input: &TangentialInput<'_>, spring: &mut Vector3<f64>, kt: f64) -> TangentialResult {
        let vt = input.dashpot_velocity;
        let gamma = if self.damping_ratio > 0.0 {
            2.0 * self.damping_ratio * (input.pair.effective_mass * kt).sqrt()
        } else {
            0.0
        };
        let mut force = *spring - vt * gamma;
        let limit = input.pair.friction * input.normal_force.max(0.0);
        let f2 = force.norm_squared();
        let sliding = f2 > limit * limit;
        if sliding {
            // Slide: cap |F_t| at the Coulomb limit and keep the spring at the
            // force that, with the dashpot, gives the capped force.
            force *= if f2 > 0.0 { limit / f2.sqrt() } else { 0.0 };
            *spring = force + vt * gamma;
        }
        TangentialResult {
            force,
            sliding,
            stiffness: kt,
        }
    }

    /// The spring's update along the host's drift
    /// ([`TangentialIncrement::DriftMean`]; docs/physics.md, "Order in dt"),
    /// after the frame rotation. The host's drift moved δ linearly from
    /// δ_p = δ − δ' dt to δ at the slip velocity v_t, so the continuous law
    /// dF_s/dt = −k_t(δ) v_t (loading) gives exactly
    /// ΔF_s = −v_t ∫ k_t(δ(s)) ds over the part of the drift with δ(s) > 0:
    /// - constant k_t: k_t dt f, f = min(1, δ/(δ' dt)) the part of the
    ///   drift inside the contact (1 except on the touch step);
    /// - Mindlin, k_t = 8 G* a, a = sqrt(R* δ): the mean of a over the drift,
    ///   (2/3)(a³ − a_p³)/(a² − a_p²) = (2/3)(a² + a a_p + a_p²)/(a + a_p),
    ///   a_p = sqrt(R* max(δ_p, 0)), times f.
    ///
    /// While unloading (δ' < 0), d(F_s/k_t)/dt = −v_t is integrated exactly
    /// along the drift as in the first-order form: F_s scales with
    /// k_t(δ)/k_t(δ_p) (= a/a_p), then ΔF_s = −k_t(δ) v_t dt. At rest
    /// (δ' = 0) both reduce to k_t(δ). The square root of a_p replaces the
    /// one of the first-order form's scaling.
    #[inline(always)]
    fn drift_mean(&self, input: &TangentialInput<'_>, spring: &mut Vector3<f64>, kt: f64) -> TangentialResult {
        let (delta, rate, dt) = (input.overlap, input.overlap_rate, input.dt);
        let step = rate * dt;
        let k = if self.stiffness.mindlin() {
            let a = input.contact_radius;
            let ap = (input.pair.effective_radius * (delta - step).max(0.0)).sqrt();
            if rate < 0.0 {
                *spring *= a / ap;
                kt
            } else {
                let mean = 2.0 / 3.0 * (a * a + a * ap + ap * ap) / (a + ap);
                let k = 8.0 * input.pair.effective_shear * mean;
                if step > delta {
                    k * (delta / step)
                } else {
                    k
                }
            }
        } else if step > delta {
            kt * (delta / step)
        } else {
            kt
        };
        *spring -= input.tangential_velocity * (k * dt);
        self.dashpot_and_slider(input, spring, kt)
    }
}

/// The tangential part that a law's `Option<CoulombSpring>` holds, as the
/// hot path's type: [`Frictionless`] for `None`, a [`CoulombSpringOf`] of
/// fixed parts for `Some` (see [`crate::model::HeldBy`], its normal
/// counterpart).
pub trait HeldByOption: Sized {
    /// The part `t` holds.
    ///
    /// # Safety
    /// `t` must hold `Self`: `None` for [`Frictionless`], `Some` spring of
    /// this stiffness law and increment for a [`CoulombSpringOf`] (undefined
    /// behaviour otherwise): take `Self` from a [`dispatch_tangential`] of
    /// the same `t`.
    unsafe fn held_by(t: &Option<CoulombSpring>) -> Self;
}

impl HeldByOption for Frictionless {
    #[inline(always)]
    unsafe fn held_by(_t: &Option<CoulombSpring>) -> Self {
        Frictionless
    }
}

impl<K: FixedStiffness, I: IncrementLaw + Default> HeldByOption for CoulombSpringOf<K, I> {
    #[inline(always)]
    unsafe fn held_by(t: &Option<CoulombSpring>) -> Self {
        match t {
            Some(c) => CoulombSpringOf {
                // SAFETY: the caller's contract (the variant is K's).
                stiffness: unsafe { K::held_by(&c.stiffness) },
                damping_ratio: c.damping_ratio,
                increment: I::default(),
            },
            // SAFETY: the caller's contract.
            None => unsafe { std::hint::unreachable_unchecked() },
        }
    }
}

/// Runs `$body` with `$t` bound to a reference to the tangential part of a
/// law's `Option<CoulombSpring>` with its parts as types: [`Frictionless`]
/// for `None`, else the [`CoulombSpringOf`] of the spring's stiffness law
/// and increment (one arm each; the hot path's parts, chosen once per law).
macro_rules! dispatch_tangential {
    ($t_opt:expr, $t:ident => $body:expr) => {{
        use $crate::tangential::{
            ConstantStiffness, CoulombSpringOf, DriftMean, EndPoint, MindlinStiffness, PerMassStiffness,
            TangentialIncrement as Inc, TangentialStiffness as Stiff,
        };
        let t_opt: &Option<$crate::tangential::CoulombSpring> = $t_opt;
        match t_opt {
            None => {
                let $t = &$crate::tangential::Frictionless;
                $body
            }
            Some(c) => {
                let damping_ratio = c.damping_ratio;
                match (c.stiffness, c.increment) {
                    (Stiff::Mindlin, Inc::EndPoint) => {
                        let $t = &CoulombSpringOf {
                            stiffness: MindlinStiffness,
                            damping_ratio,
                            increment: EndPoint,
                        };
                        $body
                    }
                    (Stiff::Mindlin, Inc::DriftMean) => {
                        let $t = &CoulombSpringOf {
                            stiffness: MindlinStiffness,
                            damping_ratio,
                            increment: DriftMean,
                        };
                        $body
                    }
                    (Stiff::Linear(k), Inc::EndPoint) => {
                        let $t = &CoulombSpringOf {
                            stiffness: ConstantStiffness(k),
                            damping_ratio,
                            increment: EndPoint,
                        };
                        $body
                    }
                    (Stiff::Linear(k), Inc::DriftMean) => {
                        let $t = &CoulombSpringOf {
                            stiffness: ConstantStiffness(k),
                            damping_ratio,
                            increment: DriftMean,
                        };
                        $body
                    }
                    (Stiff::PerMass(k), Inc::EndPoint) => {
                        let $t = &CoulombSpringOf {
                            stiffness: PerMassStiffness(k),
                            damping_ratio,
                            increment: EndPoint,
                        };
                        $body
                    }
                    (Stiff::PerMass(k), Inc::DriftMean) => {
                        let $t = &CoulombSpringOf {
                            stiffness: PerMassStiffness(k),
                            damping_ratio,
                            increment: DriftMean,
                        };
                        $body
                    }
                }
            }
        }
    }};
}
pub(crate) use dispatch_tangential;

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn pair() -> Pair {
        Pair {
            effective_mass: 1.0,
            effective_radius: 1e-2,
            effective_young: 1e7,
            effective_shear: 3e6,
            friction: 0.5,
        }
    }

    fn input<'a>(pair: &'a Pair, fnorm: f64, vt: Vector3<f64>) -> TangentialInput<'a> {
        TangentialInput {
            pair,
            contact_radius: (pair.effective_radius * 1e-4).sqrt(),
            overlap: 1e-4,
            overlap_rate: 0.0,
            normal_force: fnorm,
            normal: Vector3::z(),
            tangential_velocity: vt,
            dashpot_velocity: vt,
            dt: 1e-3,
        }
    }

    #[test]
    fn sticking_spring_then_coulomb_limit() {
        let p = pair();
        let law = CoulombSpring {
            stiffness: TangentialStiffness::Linear(1000.0),
            damping_ratio: 0.0,
            increment: TangentialIncrement::EndPoint,
        };
        let mut xi = Vector3::zeros();
        let r = law.force(&input(&p, 10.0, Vector3::x()), &mut xi);
        assert!(!r.sliding);
        assert_relative_eq!(r.force.x, -1000.0 * 1e-3, max_relative = 1e-15);
        // Large displacement: force capped at μ F_n, spring reset to match.
        for _ in 0..100 {
            law.force(&input(&p, 10.0, Vector3::x()), &mut xi);
        }
        let r = law.force(&input(&p, 10.0, Vector3::x()), &mut xi);
        assert!(r.sliding);
        assert_relative_eq!(r.force.norm(), 5.0, max_relative = 1e-14);
        assert_relative_eq!(xi.x, -5.0, max_relative = 1e-14);
    }

    #[test]
    fn history_is_rotated_into_tangent_plane_keeping_length() {
        let p = pair();
        let law = CoulombSpring {
            stiffness: TangentialStiffness::Mindlin,
            damping_ratio: 0.0,
            increment: TangentialIncrement::EndPoint,
        };
        let mut xi = Vector3::new(1e-6, 0.0, 1e-6); // partly along the normal
        let len = xi.norm();
        let r = law.force(&input(&p, 1e6, Vector3::zeros()), &mut xi);
        assert_eq!(xi.z, 0.0);
        assert_relative_eq!(xi.norm(), len, max_relative = 1e-14);
        // the stored spring force is the force when the contact does not move
        assert_relative_eq!(r.force.x, len, max_relative = 1e-14);
    }

    #[test]
    fn small_frame_rotations_keep_the_length_too() {
        let p = pair();
        let law = CoulombSpring {
            stiffness: TangentialStiffness::Linear(1000.0),
            damping_ratio: 0.0,
            increment: TangentialIncrement::EndPoint,
        };
        // ε = (ξ·n)²/|ξ|² below, at and above the rescale threshold 1e-10.
        for tilt in [1e-7, 1e-5 * (1.0 + 1e-9), 1e-3] {
            let mut xi = Vector3::new(1e-4, 0.0, tilt * 1e-4);
            let len = xi.norm();
            law.force(&input(&p, 1e6, Vector3::zeros()), &mut xi);
            assert_eq!(xi.z, 0.0);
            // skipped rescale: relative length loss ε/2 ≤ 5e-11
            assert!(
                (xi.norm() - len).abs() <= 5.1e-11 * len,
                "tilt {tilt}: {} vs {len}",
                xi.norm()
            );
        }
    }

    #[test]
    fn mindlin_spring_force_scales_with_stiffness_only_while_unloading() {
        let p = pair();
        let law = CoulombSpring {
            stiffness: TangentialStiffness::Mindlin,
            damping_ratio: 0.0,
            increment: TangentialIncrement::EndPoint,
        };
        let f0 = Vector3::new(-2.0, 0.0, 0.0);
        // loading (δ' > 0): the stored force is kept as k_t grows
        let mut spring = f0;
        let mut i = input(&p, 1e6, Vector3::zeros());
        i.overlap_rate = 0.05;
        law.force(&i, &mut spring);
        assert_eq!(spring, f0);
        // unloading from δ_prev = δ − δ' dt: scaled by sqrt(δ/δ_prev)
        i.overlap_rate = -0.05;
        law.force(&i, &mut spring);
        let ratio = (1e-4f64 / (1e-4 + 0.05 * 1e-3)).sqrt();
        assert_relative_eq!(spring.x, -2.0 * ratio, max_relative = 1e-15);
    }

    #[test]
    fn no_tangential_force_without_compression() {
        let p = pair();
        let law = CoulombSpring {
            stiffness: TangentialStiffness::Linear(1000.0),
            damping_ratio: 0.2,
            increment: TangentialIncrement::EndPoint,
        };
        let mut xi = Vector3::new(1e-3, 0.0, 0.0);
        let r = law.force(&input(&p, -1.0, Vector3::x()), &mut xi);
        assert_eq!(r.force.norm(), 0.0);
    }

    fn spring(stiffness: TangentialStiffness, increment: TangentialIncrement) -> CoulombSpring {
        CoulombSpring {
            stiffness,
            damping_ratio: 0.0,
            increment,
        }
    }

    /// A sticking contact loaded at a constant rate from the touch, sheared
    /// at a constant speed, as the host's drift moves it: the first force
    /// evaluation at δ_1 = s δ' dt (s ∈ (0, 1], the touch phase), then
    /// δ_k = δ_1 + (k − 1) δ' dt. Returns F_s after `steps` steps and δ.
    fn load(law: &CoulombSpring, p: &Pair, phase: f64, dt: f64, steps: usize) -> (f64, f64) {
        let (rate, vt) = (0.05, 0.01);
        let mut xi = Vector3::zeros();
        let mut delta = phase * rate * dt;
        for _ in 0..steps {
            let mut i = input(p, 1e6, Vector3::new(vt, 0.0, 0.0));
            i.overlap = delta;
            i.contact_radius = (p.effective_radius * delta).sqrt();
            i.overlap_rate = rate;
            i.dt = dt;
            law.force(&i, &mut xi);
            delta += rate * dt;
        }
        (xi.x, delta - rate * dt)
    }

    #[test]
    fn drift_mean_loading_is_exact_along_the_drift() {
        // dF_s/dt = −k_t v_t along δ(t) = δ' t: F_s = −v_t ∫ k_t dt, for
        // Mindlin −v_t 8 G* sqrt(R*) (2/3) δ^{3/2}/δ', for a constant k_t
        // −k_t v_t δ/δ', whatever dt and the touch phase.
        let p = pair();
        let (rate, vt) = (0.05, 0.01);
        for phase in [1.0, 0.5, 0.1] {
            for (dt, steps) in [(1e-5, 7), (1e-6, 70), (1e-7, 700)] {
                let law = spring(TangentialStiffness::Mindlin, TangentialIncrement::DriftMean);
                let (fs, delta) = load(&law, &p, phase, dt, steps);
                let exact =
                    -vt * 8.0 * p.effective_shear * p.effective_radius.sqrt() * (2.0 / 3.0) * delta.powf(1.5) / rate;
                assert_relative_eq!(fs, exact, max_relative = 1e-12);
                let law = spring(TangentialStiffness::Linear(1000.0), TangentialIncrement::DriftMean);
                let (fs, delta) = load(&law, &p, phase, dt, steps);
                assert_relative_eq!(fs, -1000.0 * vt * delta / rate, max_relative = 1e-12);
            }
        }
        // The end-point stiffness is off by O(dt), about 3/(4N) after N
        // steps from a touch at the step's end: 9 % after 7, 1 % after 70.
        let law = spring(TangentialStiffness::Mindlin, TangentialIncrement::EndPoint);
        let exact = |delta: f64| {
            -vt * 8.0 * p.effective_shear * p.effective_radius.sqrt() * (2.0 / 3.0) * delta.powf(1.5) / rate
        };
        let (fs, delta) = load(&law, &p, 1.0, 1e-5, 7);
        assert!(fs / exact(delta) - 1.0 > 0.08, "{}", fs / exact(delta));
        let (fs, delta) = load(&law, &p, 1.0, 1e-6, 70);
        assert!(fs / exact(delta) - 1.0 > 0.009, "{}", fs / exact(delta));
    }

    #[test]
    fn drift_mean_unloading_and_rest_match_the_end_point_form() {
        let p = pair();
        let (a, b) = (
            spring(TangentialStiffness::Mindlin, TangentialIncrement::EndPoint),
            spring(TangentialStiffness::Mindlin, TangentialIncrement::DriftMean),
        );
        for rate in [-0.05, -1e-3, 0.0] {
            let mut i = input(&p, 1e6, Vector3::new(0.01, -0.02, 0.0));
            i.overlap_rate = rate;
            let (mut x, mut y) = (Vector3::new(-2.0, 1.0, 0.0), Vector3::new(-2.0, 1.0, 0.0));
            let (ra, rb) = (a.force(&i, &mut x), b.force(&i, &mut y));
            assert_relative_eq!(x, y, max_relative = 4e-16);
            assert_relative_eq!(ra.force, rb.force, max_relative = 4e-16);
            assert_eq!(ra.stiffness, rb.stiffness);
        }
    }

    #[test]
    fn drift_mean_closed_paths_return_no_energy() {
        // Polygons in (δ, ξ), traversed both ways with 50 steps per edge,
        // sticking: the work Σ F_t·v_t dt done on the particles is ≤ 0 (the
        // contact never gives back more than it took).
        let p = pair();
        let (d1, d2, s) = (5e-5, 2e-4, 2e-6);
        let polygons: [&[(f64, f64)]; 4] = [
            &[(d1, 0.0), (d1, s), (d2, s), (d2, 0.0)],
            &[(d1, 0.0), (d2, s), (d1, s)],
            &[(d1, 0.0), (d2, s), (d2, -s), (d1, 0.0)],
            &[(d1, 0.0), (d2, 0.0), (d2, s), (d1, s), (d1, -s), (d2, -s)],
        ];
        for increment in [TangentialIncrement::EndPoint, TangentialIncrement::DriftMean] {
            let law = spring(TangentialStiffness::Mindlin, increment);
            for poly in polygons {
                for reverse in [false, true] {
                    let mut pts: Vec<(f64, f64)> = poly.to_vec();
                    if reverse {
                        pts.reverse();
                    }
                    pts.push(pts[0]);
                    let (dt, n) = (1e-4, 50);
                    let mut xi = Vector3::zeros();
                    let mut work = 0.0;
                    let mut scale = 0.0f64;
                    for w in pts.windows(2) {
                        let ((da, sa), (db, sb)) = (w[0], w[1]);
                        let (rate, vt) = ((db - da) / (n as f64 * dt), (sb - sa) / (n as f64 * dt));
                        for k in 1..=n {
                            let delta = da + (db - da) * k as f64 / n as f64;
                            let mut i = input(&p, 1e6, Vector3::new(vt, 0.0, 0.0));
                            i.overlap = delta;
                            i.contact_radius = (p.effective_radius * delta).sqrt();
                            i.overlap_rate = rate;
                            i.dt = dt;
                            let r = law.force(&i, &mut xi);
                            assert!(!r.sliding);
                            work += r.force.x * vt * dt;
                            scale = scale.max(r.force.x.abs() * s);
                        }
                    }
                    assert!(
                        work <= 1e-12 * scale,
                        "{increment:?} {poly:?} reverse {reverse}: {work:e} of {scale:e}"
                    );
                }
            }
        }
    }
}
