//! The normalised form shared by the Hertz spring with a power-law damper
//! (`tsuji.rs`, `viscoelastic.rs`): one macro, so the two models state only
//! what differs (their damper's power, their sticking certificate and
//! closed-form restitution).

/// The [`NormalisedForm`](super::NormalisedForm) methods that a Hertz spring
/// with the power-law damper `HertzPowerDamper<M>` shares with every such
/// model: the force and its derivatives are the damper's, the spring's
/// stiffness, energy and elastic peak are the Hertz spring's. A model adds
/// its own `sticks` and `restitution`.
macro_rules! hertz_power_damper_form {
    ($M:literal) => {
        const SMOOTH_AT_TOUCH: bool = false;
        /// As the Hertz spring's (the touch limits it).
        const ELASTIC_VERLET_ORDER: f64 = 2.5;
        #[inline]
        fn force(d: f64, xi: f64, v: f64) -> f64 {
            $crate::model::parts::HertzPowerDamper::<$M>::force(d, xi, v)
        }
        #[inline]
        fn dforce_t(d: f64, xi: f64, v: f64) -> f64 {
            $crate::model::parts::HertzPowerDamper::<$M>::dforce_t(d, xi, v)
        }
        #[inline]
        fn force_s(d: f64, s: f64, v: f64) -> f64 {
            $crate::model::parts::HertzPowerDamper::<$M>::force_s(d, s, v)
        }
        /// φ/s^M = s^{6−M} + D ξ'.
        #[inline]
        fn force_s_reduced(d: f64, s: f64, v: f64) -> f64 {
            $crate::model::parts::HertzPowerDamper::<$M>::force_s_reduced(d, s, v)
        }
        /// s^{4−M} dφ/dτ (smooth at s = 0).
        #[inline]
        fn dforce_s(d: f64, s: f64, v: f64) -> f64 {
            $crate::model::parts::HertzPowerDamper::<$M>::dforce_s(d, s, v)
        }
        #[inline]
        fn spring_stiffness(xi: f64) -> f64 {
            <$crate::model::hertz::Form as $crate::model::NormalisedForm>::spring_stiffness(xi)
        }
        #[inline]
        fn energy(xi: f64) -> f64 {
            <$crate::model::hertz::Form as $crate::model::NormalisedForm>::energy(xi)
        }
        fn elastic_max_overlap() -> f64 {
            <$crate::model::hertz::Form as $crate::model::NormalisedForm>::elastic_max_overlap()
        }
        fn frozen_coefficients(d: f64, x: f64) -> (f64, f64) {
            $crate::model::parts::HertzPowerDamper::<$M>::frozen_coefficients(d, x)
        }
    };
}
pub(crate) use hertz_power_damper_form;
