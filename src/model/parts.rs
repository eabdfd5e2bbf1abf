//! The parts a normal model file composes: the spring and damper traits, and
//! the dampers shared by several models (none, constant dashpot). Each part is a
//! small unit with one job (LAMMPS `gran_sub_mod_normal`/`_damping` style),
//! composed into a `ContactLaw` (src/law.rs).
//!
//! Notation (see docs/physics.md): loading overlap `x ≥ 0`, its rate
//! `xdot` (> 0 approaching), effective mass m*, normal force F_n repulsive
//! when positive.

use crate::error::Result;
use crate::pair::{self, Pair};

/// A spring evaluated at one overlap: what the damper and the tangential
/// part reuse, so that a contact takes as few square roots as possible.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpringAt {
    /// Loading overlap x.
    pub overlap: f64,
    /// Elastic force F_s(x).
    pub force: f64,
    /// Secant stiffness κ = F_s/x (k for linear, k sqrt(x) for Hertz).
    pub secant_stiffness: f64,
    /// Hertz contact radius a = sqrt(R* x).
    pub contact_radius: f64,
}

/// The elastic part F_s(x).
pub trait Spring: Copy + Send + Sync + 'static {
    /// The spring at overlap `x ≥ 0` (hot path).
    fn at(&self, pair: &Pair, x: f64) -> SpringAt;
    /// Spring constant of the pair: N/m (linear) or N/m^{3/2} (Hertz).
    fn constant(&self, pair: &Pair) -> f64;
    /// Elastic force at overlap `x ≥ 0` for spring constant `k`.
    fn force(k: f64, x: f64) -> f64;
    /// Tangent stiffness dF_s/dx at overlap `x`.
    fn stiffness(k: f64, x: f64) -> f64;
    /// Largest overlap of an undamped impact at speed `v` with mass `m`
    /// (energy balance ½ m v² = ∫ F_s dx).
    fn elastic_max_overlap(k: f64, m: f64, v: f64) -> f64;
    /// Checks the pair fields the spring reads (see [`crate::law::ContactLaw::check_pair`]).
    fn check_pair(&self, pair: &Pair) -> Result<()>;
    /// p of F_s = k x^p.
    const EXPONENT: f64;
    /// Mean of F_s over the overlaps [a, b] (a, b ≥ 0, either order, a ≠ b
    /// or both > 0), in closed form (`super::integration`).
    fn mean_force(k: f64, a: f64, b: f64) -> f64;
}

/// The dissipative part F_d(x, xdot) = c g(x) xdot with a pair coefficient c.
pub trait Damping: Copy + Send + Sync + 'static {
    /// Dashpot coefficient of the pair, given the spring constant `k`.
    fn coefficient(&self, pair: &Pair, k: f64) -> f64;
    /// Damping force for coefficient `c`.
    fn force(c: f64, x: f64, xdot: f64) -> f64;
    /// dF_d/dxdot at overlap `x` (the dashpot's effective viscosity).
    fn viscosity(c: f64, x: f64) -> f64;
    /// Checks the pair fields the damper reads (see [`crate::law::ContactLaw::check_pair`]).
    fn check_pair(&self, pair: &Pair) -> Result<()>;
    /// The damper dissipates (false only for [`NoDamping`]).
    const ACTIVE: bool = true;
    /// q of F_d = c x^q xdot.
    const EXPONENT: f64;
    /// Mean of F_d over the overlaps [a, b] at the constant rate `xdot`
    /// (as [`Spring::mean_force`]).
    fn mean_force(c: f64, a: f64, b: f64, xdot: f64) -> f64;
    /// Damping force on the hot path, from the spring already evaluated
    /// (`k` is the spring constant; unused values are optimised away).
    #[inline(always)]
    fn force_at(&self, pair: &Pair, k: f64, spring: &SpringAt, xdot: f64) -> f64 {
        Self::force(self.coefficient(pair, k), spring.overlap, xdot)
    }
}

/// No damping: elastic contact, e = 1. Costs nothing.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NoDamping;

impl Damping for NoDamping {
    #[inline(always)]
    fn coefficient(&self, _pair: &Pair, _k: f64) -> f64 {
        0.0
    }
    #[inline(always)]
    fn force(_c: f64, _x: f64, _xdot: f64) -> f64 {
        0.0
    }
    #[inline(always)]
    fn viscosity(_c: f64, _x: f64) -> f64 {
        0.0
    }
    fn check_pair(&self, _pair: &Pair) -> Result<()> {
        Ok(())
    }
    const ACTIVE: bool = false;
    const EXPONENT: f64 = 0.0;
    #[inline(always)]
    fn mean_force(_c: f64, _a: f64, _b: f64, _xdot: f64) -> f64 {
        0.0
    }
}

/// How a constant-coefficient dashpot's q is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ViscousCoefficient {
    /// q [N s/m] given directly.
    Physical(f64),
    /// Linear spring: a = q / (2 sqrt(m* k)) (paper eq. 2).
    LinearNormalised(f64),
    /// Hertz spring: b = q t0 / m* with t0 = δ0/v_ref, δ0 = (m* v_ref²/k)^{2/5}
    /// (scales of paper eqs. 7–8), so q = b m*^{3/5} k^{2/5} v_ref^{1/5}.
    HertzNormalised { b: f64, reference_speed: f64 },
}

/// Constant dashpot F_d = q xdot (Cundall & Strack 1979; paper eq. 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViscousDamping {
    pub coefficient: ViscousCoefficient,
}

impl Damping for ViscousDamping {
    #[inline(always)]
    fn coefficient(&self, pair: &Pair, k: f64) -> f64 {
        match self.coefficient {
            ViscousCoefficient::Physical(q) => q,
            ViscousCoefficient::LinearNormalised(a) => 2.0 * a * (pair.effective_mass * k).sqrt(),
            ViscousCoefficient::HertzNormalised { b, reference_speed } => {
                let m = pair.effective_mass;
                b * (m.powi(3) * k.powi(2) * reference_speed).powf(0.2)
            }
        }
    }
    #[inline(always)]
    fn force(c: f64, _x: f64, xdot: f64) -> f64 {
        c * xdot
    }
    #[inline(always)]
    fn viscosity(c: f64, _x: f64) -> f64 {
        c
    }
    const EXPONENT: f64 = 0.0;
    #[inline(always)]
    fn mean_force(c: f64, _a: f64, _b: f64, xdot: f64) -> f64 {
        c * xdot
    }
    /// The normalised forms scale q with m* (a restitution request gives one
    /// of them, even for e = 1); a physical q reads nothing of the pair.
    fn check_pair(&self, pair: &Pair) -> Result<()> {
        match self.coefficient {
            ViscousCoefficient::Physical(_) => Ok(()),
            _ => pair::require(
                "effective_mass",
                pair.effective_mass,
                "(0, inf), for the normalised dashpot",
            ),
        }
    }
}

/// The normalised form φ = ξ^{3/2} + D ξ^q ξ' of a Hertz spring with a
/// power-law damper, q = M/4 (M = 1: Tsuji, `tsuji.rs`; M = 2: viscoelastic
/// Hertz, `viscoelastic.rs`), with the derivatives the solvers need (module
/// docs of `crate::model` for the notation; ξ = s⁴ in the s-forms).
pub struct HertzPowerDamper<const M: u32>;

impl<const M: u32> HertzPowerDamper<M> {
    /// q of the damper ξ^q.
    const Q: f64 = M as f64 / 4.0;
    /// ξ^q (x ≥ 0).
    #[inline(always)]
    fn power(x: f64) -> f64 {
        match M {
            1 => x.sqrt().sqrt(),
            _ => x.sqrt(),
        }
    }
    /// ξ^{1−q} from w = ξ^q.
    #[inline(always)]
    fn complement(w: f64) -> f64 {
        match M {
            1 => w * w * w,
            _ => w,
        }
    }
    /// s^M.
    #[inline(always)]
    fn s_power(s: f64) -> f64 {
        match M {
            1 => s,
            _ => s * s,
        }
    }
    /// φ(ξ, ξ') for ξ ≥ 0 (a negative ξ is clamped to 0).
    #[inline]
    pub fn force(d: f64, xi: f64, v: f64) -> f64 {
        let x = xi.max(0.0);
        x * x.sqrt() + d * Self::power(x) * v
    }
    /// dφ/dτ = (3/2) ξ^{1/2} ξ' + D (q ξ'²/ξ^{1−q} − ξ^q φ) along ξ'' = −φ.
    #[inline]
    pub fn dforce_t(d: f64, xi: f64, v: f64) -> f64 {
        let x = xi.max(0.0);
        let w = Self::power(x);
        let phi = Self::force(d, xi, v);
        1.5 * x.sqrt() * v + d * (Self::Q * v * v / Self::complement(w) - w * phi)
    }
    /// s^{6−M}: the spring's s⁶ over the damper's s^M.
    #[inline(always)]
    fn s_reduced_spring(s: f64) -> f64 {
        let s2 = s * s;
        match M {
            1 => s2 * s2 * s,
            _ => s2 * s2,
        }
    }
    /// φ at ξ = s⁴: s⁶ + D s^M ξ'.
    #[inline]
    pub fn force_s(d: f64, s: f64, v: f64) -> f64 {
        let s2 = s * s;
        s2 * s2 * s2 + d * Self::s_power(s) * v
    }
    /// φ/s^M = s^{6−M} + D ξ' (its sign at s = 0 is that just inside).
    #[inline]
    pub fn force_s_reduced(d: f64, s: f64, v: f64) -> f64 {
        Self::s_reduced_spring(s) + d * v
    }
    /// s^{4−M} dφ/dτ = (3/2) s^{6−M} ξ' + D (q ξ'² − s⁴ φ), smooth at s = 0.
    #[inline]
    pub fn dforce_s(d: f64, s: f64, v: f64) -> f64 {
        let phi = Self::force_s(d, s, v);
        let s2 = s * s;
        1.5 * Self::s_reduced_spring(s) * v + d * (Self::Q * v * v - s2 * s2 * phi)
    }
    /// (tangent stiffness (3/2) ξ^{1/2}, dashpot viscosity D ξ^q) at `x`.
    pub fn frozen_coefficients(d: f64, x: f64) -> (f64, f64) {
        (1.5 * x.sqrt(), d * Self::power(x))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{hertz::HertzSpring, linear::LinearSpring, tsuji::TsujiDamping};
    use approx::assert_relative_eq;

    fn pair() -> Pair {
        Pair {
            effective_mass: 2.0,
            effective_radius: 0.01,
            effective_young: 1e7,
            effective_shear: 4e6,
            friction: 0.3,
        }
    }

    #[test]
    fn hertz_constant_and_energy() {
        let k = HertzSpring.constant(&pair());
        assert_relative_eq!(k, 4.0 / 3.0 * 1e7 * 0.1, max_relative = 1e-15);
        // ∫0^xm k x^{3/2} dx = ½ m v²
        let xm = HertzSpring::elastic_max_overlap(k, 2.0, 0.5);
        assert_relative_eq!(0.4 * k * xm.powf(2.5), 0.25, max_relative = 1e-13);
    }

    #[test]
    fn linear_normalised_damping_is_paper_eq2() {
        let d = ViscousDamping {
            coefficient: ViscousCoefficient::LinearNormalised(0.3),
        };
        let q = d.coefficient(&pair(), 100.0);
        assert_relative_eq!(q / (2.0 * (2.0f64 * 100.0).sqrt()), 0.3, max_relative = 1e-15);
    }

    #[test]
    fn hertz_normalised_damping_matches_scales() {
        let (m, k, v, b) = (2.0, 1234.0, 0.7, 0.4);
        let d = ViscousDamping {
            coefficient: ViscousCoefficient::HertzNormalised { b, reference_speed: v },
        };
        let q = d.coefficient(
            &Pair {
                effective_mass: m,
                ..pair()
            },
            k,
        );
        let delta0 = (m * v * v / k).powf(0.4);
        let t0 = delta0 / v;
        assert_relative_eq!(q * t0 / m, b, max_relative = 1e-14);
    }

    #[test]
    fn hot_path_forms_equal_the_textbook_forms() {
        let p = pair();
        let k = HertzSpring.constant(&p);
        for &x in &[1e-9, 1e-5, 3e-3, 0.2] {
            let at = HertzSpring.at(&p, x);
            assert_relative_eq!(at.force, HertzSpring::force(k, x), max_relative = 1e-15);
            assert_relative_eq!(at.contact_radius, (p.effective_radius * x).sqrt(), max_relative = 1e-15);
            let t = TsujiDamping { alpha: 0.7 };
            let c = t.coefficient(&p, k);
            assert_relative_eq!(
                t.force_at(&p, k, &at, 0.3),
                TsujiDamping::force(c, x, 0.3),
                max_relative = 1e-14
            );
            let l = LinearSpring { stiffness: 50.0 };
            let v = ViscousDamping {
                coefficient: ViscousCoefficient::LinearNormalised(0.2),
            };
            let lat = l.at(&p, x);
            assert_eq!(lat.force, 50.0 * x);
            let c = v.coefficient(&p, 50.0);
            assert_eq!(v.force_at(&p, 50.0, &lat, 0.3), ViscousDamping::force(c, x, 0.3));
        }
    }

    #[test]
    fn tsuji_force_starts_from_zero() {
        let c = TsujiDamping { alpha: 1.0 }.coefficient(&pair(), 1e5);
        assert_eq!(TsujiDamping::force(c, 0.0, 3.0), 0.0);
        assert_relative_eq!(TsujiDamping::force(c, 16.0, 3.0), c * 2.0 * 3.0, max_relative = 1e-15);
    }
}
