//! Effective constants of a contacting pair.

use crate::error::{positive, Error, Result};

/// Physical constants of one contacting pair (SI units). Hosts compute them
/// from their own material data; for a sphere–wall contact use the sphere's
/// mass and radius. Layout is `dc_pair` of `include/demcontact.h`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair {
    /// m* = m_i m_j / (m_i + m_j) [kg]
    pub effective_mass: f64,
    /// R* = R_i R_j / (R_i + R_j) [m]
    pub effective_radius: f64,
    /// 1/E* = (1-ν_i²)/E_i + (1-ν_j²)/E_j [Pa] (Hertz 1882)
    pub effective_young: f64,
    /// 1/G* = (2-ν_i)/G_i + (2-ν_j)/G_j, G = E/(2(1+ν)) [Pa] (Mindlin 1949)
    pub effective_shear: f64,
    /// Coulomb friction coefficient μ ≥ 0.
    pub friction: f64,
}

/// One body of a pair: elastic constants, radius and mass. A flat wall is
/// `radius = mass = f64::INFINITY`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    pub young: f64,
    pub poisson: f64,
    pub radius: f64,
    pub mass: f64,
}

impl Body {
    /// A solid sphere of the given density.
    pub fn sphere(young: f64, poisson: f64, radius: f64, density: f64) -> Body {
        let mass = density * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
        Body {
            young,
            poisson,
            radius,
            mass,
        }
    }

    /// A rigid-mass flat wall with the given elastic constants.
    pub fn wall(young: f64, poisson: f64) -> Body {
        Body {
            young,
            poisson,
            radius: f64::INFINITY,
            mass: f64::INFINITY,
        }
    }

    fn check(
        &self,
        young: &'static str,
        poisson: &'static str,
        radius: &'static str,
        mass: &'static str,
    ) -> Result<()> {
        positive(young, self.young)?;
        if !(self.poisson > -1.0 && self.poisson <= 0.5) {
            return Err(Error::invalid(poisson, self.poisson, "(-1, 0.5]"));
        }
        if !(self.radius > 0.0) || self.radius.is_nan() {
            return Err(Error::invalid(radius, self.radius, "(0, inf]"));
        }
        if !(self.mass > 0.0) || self.mass.is_nan() {
            return Err(Error::invalid(mass, self.mass, "(0, inf]"));
        }
        Ok(())
    }
}

/// 1/(1/a + 1/b): effective value of two moduli "in series" (infinite
/// values allowed for a rigid body).
#[inline]
fn series(a: f64, b: f64) -> f64 {
    1.0 / (1.0 / a + 1.0 / b)
}

/// R* = R_i R_j/(R_i + R_j) of two bodies in contact: a flat wall is
/// `radius_j = inf` (R* = R_i exactly), the inside of a cylinder or sphere
/// of radius R is `radius_j = −R` (a concave surface, R* = R_i R/(R − R_i)).
/// The C ABI's `dc_pair_set_bodies` (include/demcontact.h) is the same
/// formula, checked against this one bit for bit (tests/c_abi.rs).
#[inline]
pub fn effective_radius(radius_i: f64, radius_j: f64) -> f64 {
    if radius_j.is_infinite() {
        radius_i
    } else if radius_i.is_infinite() {
        radius_j
    } else {
        radius_i * radius_j / (radius_i + radius_j)
    }
}

/// m* = m_i m_j/(m_i + m_j); an immovable body (mass inf) leaves the other's.
#[inline]
pub fn effective_mass(mass_i: f64, mass_j: f64) -> f64 {
    if mass_j.is_infinite() {
        mass_i
    } else if mass_i.is_infinite() {
        mass_j
    } else {
        mass_i * mass_j / (mass_i + mass_j)
    }
}

/// The lever arm of a body in a contact: the distance from its centre to the
/// contact point, which lies in the middle of the overlap on the line of
/// centres, L = R − δ/2 (docs/physics.md, "Contact point and lever arms").
/// For two spheres at distance R_i + R_j − δ the overlap spans R_i − δ .. R_i
/// from the centre of i, so L_i = R_i − δ/2 and L_j = R_j − δ/2; a sphere on a
/// flat wall (radius_j = inf) has L_i = R_i − δ/2, half way between its
/// undeformed surface and the plane, and the wall L_j = inf (its torque, if a
/// host wants one, is the moment of the force about its own reference point).
/// The torque of the tangential force F_t (on i; −F_t on j) is
/// −L_i (n × F_t) on i and −L_j (n × F_t) on j, and the contact point's
/// velocity, which the law reads, is taken with the same arms, so that the
/// contact's power F·v_c is the power of the force and its torques.
/// The C ABI's `dc_lever_arm` (include/demcontact.h, inline) is the same
/// expression, checked against this one bit for bit (tests/c_abi.rs).
#[inline]
pub fn lever_arm(radius: f64, overlap: f64) -> f64 {
    radius - 0.5 * overlap
}

impl Pair {
    /// Effective constants of bodies i and j.
    pub fn from_bodies(i: &Body, j: &Body, friction: f64) -> Result<Pair> {
        i.check("young_i", "poisson_i", "radius_i", "mass_i")?;
        j.check("young_j", "poisson_j", "radius_j", "mass_j")?;
        if i.radius.is_infinite() && j.radius.is_infinite() {
            return Err(Error::invalid(
                "radius_i",
                i.radius,
                "(0, inf) when radius_j is infinite",
            ));
        }
        if i.mass.is_infinite() && j.mass.is_infinite() {
            return Err(Error::invalid("mass_i", i.mass, "(0, inf) when mass_j is infinite"));
        }
        let shear = |b: &Body| b.young / (2.0 * (1.0 + b.poisson));
        let pair = Pair {
            effective_mass: effective_mass(i.mass, j.mass),
            effective_radius: effective_radius(i.radius, j.radius),
            effective_young: series(
                i.young / (1.0 - i.poisson * i.poisson),
                j.young / (1.0 - j.poisson * j.poisson),
            ),
            effective_shear: series(shear(i) / (2.0 - i.poisson), shear(j) / (2.0 - j.poisson)),
            friction,
        };
        pair.check()?;
        Ok(pair)
    }

    /// The pair's R* and m* for a contact of bodies of these radii and masses
    /// ([`effective_radius`], [`effective_mass`]).
    #[inline]
    pub fn set_bodies(&mut self, radius_i: f64, mass_i: f64, radius_j: f64, mass_j: f64) {
        self.effective_radius = effective_radius(radius_i, radius_j);
        self.effective_mass = effective_mass(mass_i, mass_j);
    }

    /// The material part of a pair (E*, G*) of two bodies' elastic constants
    /// (E_i, ν_i, E_j, ν_j) and the friction μ, each only where `reads`
    /// says the law reads it (else 0: not read); m* and R* NaN (a contact's,
    /// [`Pair::set_bodies`]).
    pub fn of_materials(young: [f64; 2], poisson: [f64; 2], friction: f64, elastic: bool) -> Pair {
        let (mut e, mut g) = (0.0, 0.0);
        if elastic {
            let modulus = |k: usize| young[k] / (1.0 - poisson[k] * poisson[k]);
            let shear = |k: usize| young[k] / (2.0 * (1.0 + poisson[k])) / (2.0 - poisson[k]);
            e = series(modulus(0), modulus(1));
            g = series(shear(0), shear(1));
        }
        Pair {
            effective_mass: f64::NAN,
            effective_radius: f64::NAN,
            effective_young: e,
            effective_shear: g,
            friction,
        }
    }

    /// Checks every field: all finite and positive, friction ≥ 0. (What a
    /// particular law reads is checked by [`crate::Law::check_pair`].)
    pub fn check(&self) -> Result<()> {
        positive("effective_mass", self.effective_mass)?;
        positive("effective_radius", self.effective_radius)?;
        positive("effective_young", self.effective_young)?;
        positive("effective_shear", self.effective_shear)?;
        crate::error::non_negative("friction", self.friction)?;
        Ok(())
    }
}

/// `value` finite and `> 0`, else an error naming `parameter` with the
/// range and what needs it (`allowed`, e.g. "(0, inf), for the Hertz spring").
#[inline]
pub(crate) fn require(parameter: &'static str, value: f64, allowed: &'static str) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(parameter, value, allowed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn equal_spheres_halve_mass_and_radius() {
        let b = Body::sphere(5e6, 0.45, 0.005, 2500.0);
        let p = Pair::from_bodies(&b, &b, 0.5).unwrap();
        assert_relative_eq!(p.effective_mass, b.mass / 2.0, max_relative = 1e-15);
        assert_relative_eq!(p.effective_radius, 0.0025, max_relative = 1e-15);
        assert_relative_eq!(
            p.effective_young,
            5e6 / (2.0 * (1.0 - 0.45f64.powi(2))),
            max_relative = 1e-15
        );
        let g = 5e6 / (2.0 * 1.45);
        assert_relative_eq!(p.effective_shear, g / (2.0 * (2.0 - 0.45)), max_relative = 1e-15);
    }

    #[test]
    fn wall_keeps_sphere_mass_and_radius() {
        let b = Body::sphere(5e6, 0.45, 0.005, 2500.0);
        let p = Pair::from_bodies(&b, &Body::wall(5e6, 0.45), 0.5).unwrap();
        assert_eq!(p.effective_mass, b.mass);
        assert_eq!(p.effective_radius, b.radius);
    }

    #[test]
    fn bad_bodies_are_named() {
        let b = Body::sphere(5e6, 0.45, 0.005, 2500.0);
        let bad = Body { poisson: 0.7, ..b };
        let err = Pair::from_bodies(&b, &bad, 0.5).unwrap_err().to_string();
        assert!(err.contains("poisson_j") && err.contains("(-1, 0.5]"), "{err}");
        let err = Pair::from_bodies(&b, &b, -1.0).unwrap_err().to_string();
        assert!(err.contains("friction"), "{err}");
        let nan = Body { young: f64::NAN, ..b };
        assert!(Pair::from_bodies(&nan, &b, 0.1)
            .unwrap_err()
            .to_string()
            .contains("young_i"));
    }
}
