//! The normal contact models, one file per model, and their registry.
//!
//! A model file (`linear.rs`, `hertz.rs`, `tsuji.rs`) holds everything about
//! one normal model: its SI force (spring and damper, composed into a
//! [`NormalLaw`] from a [`NormalSpec`]), its normalised form used by the
//! dynamics with the derivatives the solvers need, its sticking certificate,
//! its closed-form calibration where one exists, its name, damping symbol and
//! meaning, stress–strain exponent, stability data and parameter rules (with
//! their messages). Everything else derives from the one row per model in
//! [`registry!`] below: [`NormalModel`] (names, `FromStr`/`Display`, the C
//! ABI index), the normalised [`Model`], the SI [`NormalLaw`] and its
//! dispatch. Adding a model is one file plus one row.
//!
//! Notation (docs/physics.md): loading overlap ξ ≥ 0 in units of δ0 = v0 t0,
//! its rate ξ' (> 0 approaching) in units of v0, time τ in units of t0, force
//! φ in units of m* v0/t0; ξ'' = −φ during contact.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod hertz;
mod hertz_power_form;
pub mod integration;
pub mod linear;
pub mod parts;
pub mod separation;
pub mod tsuji;
pub mod viscoelastic;

pub use integration::Integration;
pub use parts::{Damping, NoDamping, Spring, SpringAt, ViscousCoefficient, ViscousDamping};
pub use separation::Separation;

use crate::error::{Error, Result};
use crate::pair::Pair;
use crate::parameter::table::{Parameter, Values};
use serde::Serialize;

/// The normal part of a law's configuration, with the damping resolved (a
/// requested restitution already calibrated to a normalised damping).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalSpec {
    pub damping: NormalDamping,
    /// The separation criterion (kept with the normal parts: the hot path
    /// reads all three from one place).
    pub separation: Separation,
    /// How a host step evaluates the force (with the criterion, for the same reason).
    pub integration: Integration,
    /// The law's resolved parameter values (`crate::parameter::resolve`):
    /// each model reads its own parameters from them ([`NormalSpec::value`]).
    pub values: Values,
}

impl NormalSpec {
    /// The value of parameter `p`, 0 where it is not given (every model's
    /// "not given": a rule of the parameter table has already refused a
    /// missing required one).
    pub fn value(&self, p: Parameter) -> f64 {
        self.values.get(p).unwrap_or(0.0)
    }
    /// The composed normal part of a law: spring, damper and criterion.
    pub fn compose<S: Spring, D: Damping>(&self, spring: S, damping: D) -> Composed<S, D> {
        Composed {
            spring,
            damping,
            separation: self.separation,
            integration: self.integration,
        }
    }
}

/// Spring, damper and separation criterion of one composition (the payload
/// of a [`NormalLaw`] variant).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Composed<S, D> {
    pub spring: S,
    pub damping: D,
    pub separation: Separation,
    pub integration: Integration,
}

/// A composition that exactly one variant of [`NormalLaw`] holds (each
/// registry row's (spring, damper) pair is its own type). The C ABI stores,
/// with each law, the entry point monomorphised for its composition and
/// gets the parts back with this, without a second match.
pub trait HeldBy: Sized {
    /// The composition `n` holds.
    ///
    /// # Safety
    /// `n` must be the variant that holds `Self` (undefined behaviour
    /// otherwise): take `Self` from a [`dispatch_normal`] of the same `n`.
    unsafe fn held_by(n: &NormalLaw) -> &Self;
}

/// The damping of a [`NormalSpec`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NormalDamping {
    /// Elastic, e = 1.
    Elastic,
    /// The model's dimensionless damping (its [`NormalModel::damping_symbol`]).
    Normalised(f64),
    /// A physical dashpot coefficient [N s/m], for the models that have one.
    Coefficient(f64),
}

/// What a model file provides about its normalised form (module docs for the
/// notation). `d` is the model's dimensionless damping.
pub trait NormalisedForm {
    /// φ(ξ, ξ') for ξ ≥ 0 (a negative ξ is clamped to 0).
    fn force(d: f64, xi: f64, v: f64) -> f64;
    /// φ in the time phase of the reference solver, where a smooth model may
    /// be evaluated at slightly negative ξ inside a step.
    fn force_t(d: f64, xi: f64, v: f64) -> f64 {
        Self::force(d, xi, v)
    }
    /// dφ/dτ along the flow (ξ'' = −φ), from (ξ, ξ').
    fn dforce_t(d: f64, xi: f64, v: f64) -> f64;
    /// φ at ξ = s⁴ (the start and exit phases of the non-smooth models).
    fn force_s(d: f64, s: f64, v: f64) -> f64;
    /// φ at ξ = s⁴ divided by the power of s it has as a factor (so that
    /// its sign at s = 0 is the sign φ takes just inside the contact): the
    /// event function of the force zero in the exit phase, which would
    /// otherwise also vanish at the end point s = 0.
    fn force_s_reduced(d: f64, s: f64, v: f64) -> f64 {
        Self::force_s(d, s, v)
    }
    /// A positive multiple of dφ/dτ at ξ = s⁴, smooth at s = 0.
    fn dforce_s(d: f64, s: f64, v: f64) -> f64;
    /// Tangent stiffness of the spring dφ_spring/dξ.
    fn spring_stiffness(xi: f64) -> f64;
    /// Elastic energy U(ξ) = ∫0^ξ φ_spring.
    fn energy(xi: f64) -> f64;
    /// Largest overlap of the undamped collision (½ = U(ξ_max)).
    fn elastic_max_overlap() -> f64;
    /// The frozen coefficients at overlap `x`: (tangent stiffness, dashpot
    /// viscosity dφ/dξ'), for a-priori stability limits.
    fn frozen_coefficients(d: f64, x: f64) -> (f64, f64);
    /// Rigorous certificate, on the way out (ξ > 0, ξ' < 0), that the state
    /// lies in an invariant region from which ξ = 0 is never reached: the
    /// bodies stick under the overlap criterion.
    fn sticks(d: f64, xi: f64, v: f64) -> bool;
    /// The force is smooth at ξ = 0 (the solvers need no s = ξ^{1/4} phases).
    const SMOOTH_AT_TOUCH: bool;
    /// Order in dt of the host scheme's error in e for an elastic contact
    /// (a damped one is first order: the lagged dashpot velocity).
    const ELASTIC_VERLET_ORDER: f64;
    /// e(d) in closed form, where one exists.
    fn restitution(_separation: Separation, _d: f64) -> Option<f64> {
        None
    }
    /// d(e) in closed form, where one exists (`e` already checked in (0, 1)).
    fn damping(_separation: Separation, _e: f64) -> Option<Result<f64>> {
        None
    }
}

/// A published closed form of e(d) for a model (a series or an approximant),
/// which the report and the tests compare with the reference solver.
#[derive(Debug, Clone, Copy)]
pub struct PublishedRestitution {
    /// Authors, year, journal and equation.
    pub source: &'static str,
    /// What the form is (for table notes).
    pub form: &'static str,
    /// The criterion it describes.
    pub separation: Separation,
    /// e at the normalised damping d.
    pub restitution: fn(f64) -> f64,
    /// A bound on how far the printed coefficients' rounding moves e at d (a
    /// unit of each one's last printed digit: printed figures may be
    /// truncated, as Ramírez et al.'s C1 = 1.1534489 is printed 1.15344).
    pub rounding: fn(f64) -> f64,
}

/// Two entries are the same form when they name the same source, form and
/// criterion (function addresses are not comparable).
impl PartialEq for PublishedRestitution {
    fn eq(&self, other: &Self) -> bool {
        (self.source, self.form, self.separation) == (other.source, other.form, other.separation)
    }
}

/// Static facts of a model (names, symbols, rules), one per model file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    /// Name in the CLI, JSON, the host decks and the C ABI.
    pub name: &'static str,
    /// The SI force law, for help texts and the report.
    pub formula: &'static str,
    /// ASCII symbol of the dimensionless damping ("a", "b", "alpha").
    pub damping_symbol: &'static str,
    /// The symbol as printed in the report ("a", "b", "α").
    pub damping_letter: &'static str,
    /// What the dimensionless damping is.
    pub damping_meaning: &'static str,
    /// Exponent p of the elastic force F_s ∝ δ^p.
    pub stress_strain_exponent: f64,
    /// The damping as labelled in text output ("alpha (m* convention)").
    pub damping_label: &'static str,
    /// The spring constant comes from the materials (E*, R*: Hertz), not
    /// from the config's `normal_stiffness` (linear).
    pub material_spring: bool,
    /// Whether a physical dashpot coefficient can be given.
    pub accepts_coefficient: bool,
    /// p in d ∝ v0^p: how the dimensionless damping of a given SI law
    /// depends on the impact speed (0: e independent of the speed).
    pub damping_speed_exponent: f64,
    /// C1 of e = 1 − C1 d + O(d²), where the model file states it.
    pub first_order_restitution: Option<f64>,
    /// Published closed forms of e(d), where the model file gives them.
    pub published_restitution: &'static [PublishedRestitution],
    /// Largest dimensionless damping, per separation criterion (overlap,
    /// force), within which the reference solver is verified to converge to
    /// its accuracy (tests/solver_range.rs); every layer refuses a larger one
    /// (docs/physics.md, "The overdamped limit").
    pub max_damping: [f64; 2],
    /// The parameters the model reads and how (`crate::parameter`): its
    /// spring's and damper's inputs beyond the pair's m* and R*.
    pub reads: &'static [crate::parameter::table::Read],
}

/// The registry: one row per normal model. A row names the variant, its C
/// ABI index and constant, the model file, the field name of its dimensionless damping in
/// [`Model`], and the SI compositions ([`NormalLaw`] variants: spring and
/// damper types) the model file composes.
macro_rules! registry {
    ($d:tt; $(
        $(#[$doc:meta])*
        $Variant:ident = $index:literal, $cname:ident => $module:ident, $field:ident,
            [ $( $Law:ident($S:ty, $D:ty) ),+ $(,)? ]
    );+ $(;)?) => {
        /// The C ABI's `dc_normal_model` constants (`DC_NORMAL_*`), one per row.
        pub mod c_constants {
            $( $(#[$doc])* pub const $cname: i32 = $index; )+
        }

        /// Normal force model (one row of the registry in `src/model/mod.rs`).
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum NormalModel {
            $( $(#[$doc])* $Variant = $index ),+
        }

        impl NormalModel {
            /// Every model, in C ABI order.
            pub const ALL: &'static [NormalModel] = &[$(NormalModel::$Variant),+];
            /// Every model's name, in C ABI order.
            pub const NAMES: &'static [&'static str] = &[$($module::INFO.name),+];
            /// The names NUL-terminated, for the C ABI (`dc_normal_model_name`).
            pub const C_NAMES: &'static [&'static [u8]] =
                &[$(&nul_terminated::<{ $module::INFO.name.len() + 1 }>($module::INFO.name)),+];

            /// Static facts of the model.
            pub const fn info(self) -> &'static ModelInfo {
                match self { $(NormalModel::$Variant => &$module::INFO),+ }
            }
            /// The normalised collision of this model with dimensionless damping `d`.
            pub fn normalised(self, d: f64) -> Model {
                match self { $(NormalModel::$Variant => Model::$Variant { $field: d }),+ }
            }
            /// The SI normal law of this model for `spec` (the parameter
            /// rules of the model file apply).
            pub fn compose(self, spec: &NormalSpec) -> Result<NormalLaw> {
                match self { $(NormalModel::$Variant => $module::compose(spec)),+ }
            }
            /// Dimensionless damping and time scale t0 [s] of a collision with
            /// spring constant `k`, dashpot coefficient `c` (as the model's
            /// damper defines it), effective mass `m` and impact speed `v0`.
            pub fn normalise(self, k: f64, c: f64, m: f64, v0: f64) -> (Model, f64) {
                match self {
                    $(NormalModel::$Variant => {
                        let (d, t0) = $module::normalise(k, c, m, v0);
                        (Model::$Variant { $field: d }, t0)
                    }),+
                }
            }
            /// e(d) in closed form, where the model has one.
            pub fn closed_form_restitution(self, separation: Separation, d: f64) -> Option<f64> {
                match self {
                    $(NormalModel::$Variant =>
                        <$module::Form as NormalisedForm>::restitution(separation, d)),+
                }
            }
            /// d(e) in closed form, where the model has one.
            pub fn closed_form_damping(self, separation: Separation, e: f64) -> Option<Result<f64>> {
                match self {
                    $(NormalModel::$Variant =>
                        <$module::Form as NormalisedForm>::damping(separation, e)),+
                }
            }
            /// See [`NormalisedForm::ELASTIC_VERLET_ORDER`].
            pub fn elastic_verlet_order(self) -> f64 {
                match self {
                    $(NormalModel::$Variant =>
                        <$module::Form as NormalisedForm>::ELASTIC_VERLET_ORDER),+
                }
            }
        }

        /// A normal model in normalised units with its dimensionless damping
        /// (module docs; serialised as `{"model": name, symbol: value}`).
        #[derive(Debug, Clone, Copy, PartialEq, Serialize)]
        #[serde(tag = "model", rename_all = "lowercase")]
        pub enum Model {
            $( $(#[$doc])* $Variant { $field: f64 } ),+
        }

        impl Model {
            /// The dimensionless damping.
            pub fn damping(&self) -> f64 {
                match *self { $(Model::$Variant { $field } => $field),+ }
            }
            /// The [`NormalModel`] this is a normalisation of.
            pub fn normal_model(&self) -> NormalModel {
                match self { $(Model::$Variant { .. } => NormalModel::$Variant),+ }
            }
            /// Normalised force φ(ξ, ξ') for ξ ≥ 0 (negative ξ is clamped to 0).
            #[inline]
            pub fn force(&self, xi: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::force($field, xi, v)),+ }
            }
            /// [`NormalisedForm::force_t`].
            #[inline]
            pub fn force_t(&self, xi: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::force_t($field, xi, v)),+ }
            }
            /// [`NormalisedForm::dforce_t`].
            #[inline]
            pub fn dforce_t(&self, xi: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::dforce_t($field, xi, v)),+ }
            }
            /// [`NormalisedForm::force_s`].
            #[inline]
            pub fn force_s(&self, s: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::force_s($field, s, v)),+ }
            }
            /// [`NormalisedForm::force_s_reduced`].
            #[inline]
            pub fn force_s_reduced(&self, s: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::force_s_reduced($field, s, v)),+ }
            }
            /// [`NormalisedForm::dforce_s`].
            #[inline]
            pub fn dforce_s(&self, s: f64, v: f64) -> f64 {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::dforce_s($field, s, v)),+ }
            }
            /// Normalised tangent stiffness of the spring dφ_spring/dξ.
            #[inline]
            pub fn spring_stiffness(&self, xi: f64) -> f64 {
                match *self { $(Model::$Variant { .. } =>
                    <$module::Form as NormalisedForm>::spring_stiffness(xi)),+ }
            }
            /// Normalised elastic energy U(ξ) = ∫0^ξ φ_spring.
            #[inline]
            pub fn energy(&self, xi: f64) -> f64 {
                match *self { $(Model::$Variant { .. } =>
                    <$module::Form as NormalisedForm>::energy(xi)),+ }
            }
            /// Largest overlap of the undamped collision.
            pub fn elastic_max_overlap(&self) -> f64 {
                match *self { $(Model::$Variant { .. } =>
                    <$module::Form as NormalisedForm>::elastic_max_overlap()),+ }
            }
            /// (tangent stiffness, dashpot viscosity) frozen at overlap `x`.
            pub fn frozen_coefficients(&self, x: f64) -> (f64, f64) {
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::frozen_coefficients($field, x)),+ }
            }
            /// Sticking certificate for the overlap criterion (see
            /// [`NormalisedForm::sticks`] and the model files).
            pub fn sticks(&self, xi: f64, v: f64) -> bool {
                if !(xi > 0.0 && v < 0.0) {
                    return false;
                }
                match *self { $(Model::$Variant { $field } =>
                    <$module::Form as NormalisedForm>::sticks($field, xi, v)),+ }
            }
            /// The force is smooth at ξ = 0.
            pub fn smooth_at_touch(&self) -> bool {
                match *self { $(Model::$Variant { .. } =>
                    <$module::Form as NormalisedForm>::SMOOTH_AT_TOUCH),+ }
            }
        }

        /// The SI normal part of a law: spring and damper of one composition
        /// (each model file composes its own variants).
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub enum NormalLaw {
            $( $( $Law(Composed<$S, $D>) ),+ ),+
        }

        impl NormalLaw {
            /// The model this composition belongs to.
            pub fn model(&self) -> NormalModel {
                match self { $( $( NormalLaw::$Law(..) => NormalModel::$Variant ),+ ),+ }
            }
        }

        $( $(
            impl HeldBy for Composed<$S, $D> {
                #[inline(always)]
                unsafe fn held_by(n: &NormalLaw) -> &Self {
                    match n {
                        NormalLaw::$Law(c) => c,
                        // SAFETY: the caller's contract (see `HeldBy`).
                        #[allow(unreachable_patterns)]
                        _ => unsafe { std::hint::unreachable_unchecked() },
                    }
                }
            }
        )+ )+

        /// Runs `$body` with `$c` bound to the [`Composed`] parts (concrete
        /// types) of a [`NormalLaw`]: one match, monomorphised bodies.
        macro_rules! dispatch_normal {
            ($d n:expr, $d c:ident => $d body:expr) => {
                match $d n {
                    $( $( $crate::model::NormalLaw::$Law($d c) => $d body ),+ ),+
                }
            };
        }
        pub(crate) use dispatch_normal;
    };
}

registry! { $;
    /// F = k δ + q δ' (Cundall & Strack 1979; paper eq. 1).
    Linear = 0, DC_NORMAL_LINEAR => linear, a, [
        LinearDashpot(linear::LinearSpring, ViscousDamping),
        LinearElastic(linear::LinearSpring, NoDamping),
        LinearTimedDashpot(linear::ContactTimeSpring, ViscousDamping),
        LinearTimedElastic(linear::ContactTimeSpring, NoDamping),
    ];
    /// F = k δ^{3/2} + q δ' (Hertz spring, constant dashpot).
    Hertz = 1, DC_NORMAL_HERTZ => hertz, b, [
        HertzDashpot(hertz::HertzSpring, ViscousDamping),
        HertzElastic(hertz::HertzSpring, NoDamping),
    ];
    /// F = k δ^{3/2} + α sqrt(m* k) δ^{1/4} δ' (Tsuji et al. 1992; paper eq. 6).
    Tsuji = 2, DC_NORMAL_TSUJI => tsuji, alpha, [
        TsujiDamped(hertz::HertzSpring, tsuji::TsujiDamping),
    ];
    /// F = k δ^{3/2} + (3/2) A k δ^{1/2} δ' (Kuwabara & Kono 1987; Brilliantov et al. 1996).
    Viscoelastic = 3, DC_NORMAL_VISCOELASTIC => viscoelastic, d, [
        ViscoelasticDamped(hertz::HertzSpring, viscoelastic::ViscoelasticDamping),
    ];
}

impl NormalModel {
    /// The name ("linear", "hertz", ...).
    pub fn name(self) -> &'static str {
        self.info().name
    }
    /// ASCII symbol of the dimensionless damping ("a", "b", "alpha").
    pub fn damping_symbol(self) -> &'static str {
        self.info().damping_symbol
    }
    /// What the dimensionless damping means.
    pub fn damping_meaning(self) -> &'static str {
        self.info().damping_meaning
    }
    /// Exponent p of the elastic force F_s ∝ δ^p.
    pub fn stress_strain_exponent(self) -> f64 {
        self.info().stress_strain_exponent
    }
    /// Index in the C ABI (`dc_normal_model`).
    pub fn index(self) -> usize {
        self as usize
    }
    /// The model of C ABI index `i`.
    pub fn from_index(i: usize) -> Option<NormalModel> {
        Self::ALL.get(i).copied()
    }
    /// "linear, hertz, tsuji": the allowed names, for messages.
    pub fn allowed() -> String {
        Self::NAMES.join(", ")
    }
    /// The largest dimensionless damping of the verified range
    /// ([`ModelInfo::max_damping`]).
    pub fn max_damping(self, separation: Separation) -> f64 {
        self.info().max_damping[separation.index()]
    }
    /// The verified range of the damping, for messages: "[0, 1e6] (b of the
    /// hertz model under the force criterion)".
    pub fn damping_range(self, separation: Separation) -> String {
        format!(
            "[0, {:e}] ({} of the {} model under the {} criterion: the range within which the reference solver is \
             verified)",
            self.max_damping(separation),
            self.damping_symbol(),
            self.name(),
            separation.name()
        )
    }
    /// `d` if it is a dimensionless damping of the verified range, else an
    /// error naming `damping` and the range.
    pub fn check_damping(self, separation: Separation, d: f64) -> Result<f64> {
        if d >= 0.0 && d <= self.max_damping(separation) {
            Ok(d)
        } else {
            Err(Error::OutOfRange {
                parameter: "damping",
                value: d,
                allowed: self.damping_range(separation),
            })
        }
    }
}

impl std::fmt::Display for NormalModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for NormalModel {
    type Err = Error;
    /// An unknown name is an error listing the allowed names.
    fn from_str(s: &str) -> Result<NormalModel> {
        Self::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s)
            .ok_or_else(|| unknown_name("normal_model", s, &Self::allowed()))
    }
}

impl Serialize for NormalModel {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// `s` with a NUL appended, at compile time (`N` = length + 1; a NUL inside
/// `s` fails the build): the static names of the C ABI.
pub const fn nul_terminated<const N: usize>(s: &str) -> [u8; N] {
    let b = s.as_bytes();
    assert!(b.len() + 1 == N, "N must be the length + 1");
    let mut out = [0u8; N];
    let mut i = 0;
    while i < b.len() {
        assert!(b[i] != 0, "a name must not contain NUL");
        out[i] = b[i];
        i += 1;
    }
    out
}

/// The error for an unknown name: names the parameter and the allowed names.
pub fn unknown_name(parameter: &str, value: &str, allowed: &str) -> Error {
    Error::UnknownName {
        parameter: parameter.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

/// The spring constant of a normal law for a pair and its damper's
/// coefficient (q for a dashpot, α sqrt(m* k) for Tsuji; see the model files).
pub fn spring_and_dashpot(law: &NormalLaw, pair: &Pair) -> (f64, f64) {
    dispatch_normal!(law, c => {
        let k = c.spring.constant(pair);
        (k, c.damping.coefficient(pair, k))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_unknown_names_list_the_allowed_ones() {
        for &m in NormalModel::ALL {
            assert_eq!(m.name().parse::<NormalModel>().unwrap(), m);
            assert_eq!(NormalModel::from_index(m.index()), Some(m));
            assert_eq!(m.normalised(0.25).normal_model(), m);
            assert_eq!(m.normalised(0.25).damping(), 0.25);
        }
        let err = "hetz".parse::<NormalModel>().unwrap_err().to_string();
        assert!(
            err.contains("normal_model") && err.contains("linear, hertz, tsuji"),
            "{err}"
        );
        assert_eq!(NormalModel::from_index(NormalModel::ALL.len()), None);
    }

    #[test]
    fn the_normalised_forms_are_consistent() {
        // U' = spring force, spring stiffness = d(spring force)/dξ, the s-form
        // equals the τ-form at ξ = s⁴, and U(ξ_max) = 1/2.
        for &m in NormalModel::ALL {
            let model = m.normalised(0.3);
            let spring = |x: f64| m.normalised(0.0).force(x, 0.0);
            for &x in &[0.05, 0.4, 1.1] {
                let h = 1e-6 * x;
                let du = (model.energy(x + h) - model.energy(x - h)) / (2.0 * h);
                assert!((du - spring(x)).abs() < 1e-8 * spring(x), "{m}: U' at {x}");
                let ds = (spring(x + h) - spring(x - h)) / (2.0 * h);
                assert!((ds - model.spring_stiffness(x)).abs() < 1e-7 * ds, "{m}: k at {x}");
                let s = x.sqrt().sqrt();
                assert!(
                    (model.force_s(s, -0.2) - model.force(x, -0.2)).abs() < 1e-14,
                    "{m}: s-form"
                );
                // dφ/dτ along the flow: φ_ξ ξ' + φ_ξ' (−φ).
                let (v, hv) = (0.3, 1e-6);
                let phi_x = (model.force(x + h, v) - model.force(x - h, v)) / (2.0 * h);
                let phi_v = (model.force(x, v + hv) - model.force(x, v - hv)) / (2.0 * hv);
                let want = phi_x * v - phi_v * model.force(x, v);
                assert!(
                    (model.dforce_t(x, v) - want).abs() < 1e-7 * (1.0 + want.abs()),
                    "{m}: dφ/dτ"
                );
            }
            let xm = model.elastic_max_overlap();
            assert!((model.energy(xm) - 0.5).abs() < 1e-15, "{m}: ξ_max");
        }
    }
}
