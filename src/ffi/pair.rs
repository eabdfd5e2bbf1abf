//! Pair constants: from two spheres, from two bodies' parameter values, and
//! checked against a law.

use super::args::{non_null, non_null_mut};
use super::dc_pair;
use super::errors::dc_error;
use super::law::dc_law;
use super::parameters::dc_values;
use crate::error::Error;
use crate::pair::{Body, Pair};

export! {
    /// The pair fields the law reads, and only those ([`crate::Law::check_pair`]).
    guarded fn dc_pair_check(law: *const dc_law, pair: *const dc_pair, err: *mut dc_error) [err] {
        let law = &non_null(law, "law")?.law;
        law.check_pair(non_null(pair, "pair")?)
    }
}

export! {
    guarded fn dc_pair_from_spheres(
        young_i: f64,
        poisson_i: f64,
        radius_i: f64,
        mass_i: f64,
        young_j: f64,
        poisson_j: f64,
        radius_j: f64,
        mass_j: f64,
        friction: f64,
        pair: *mut dc_pair,
        err: *mut dc_error
    ) [err] {
        let out = non_null_mut(pair, "pair")?;
        let i = Body {
            young: young_i,
            poisson: poisson_i,
            radius: radius_i,
            mass: mass_i,
        };
        let j = Body {
            young: young_j,
            poisson: poisson_j,
            radius: radius_j,
            mass: mass_j,
        };
        *out = Pair::from_bodies(&i, &j, friction)?;
        Ok(())
    }
}

export! {
    /// `dc_pair_from_values`: the material part of a law's pairs from two
    /// bodies' values ([`crate::Law::pair`]); an error names the body in
    /// `err->body` (1 for i, 2 for j).
    guarded fn dc_pair_from_values(
        law: *const dc_law,
        body_i: *const dc_values,
        body_j: *const dc_values,
        pair: *mut dc_pair,
        err: *mut dc_error
    ) [err] {
        let law = &non_null(law, "law")?.law;
        let (i, j) = (non_null(body_i, "body_i")?, non_null(body_j, "body_j")?);
        let out = non_null_mut(pair, "pair")?;
        *out = law.pair([i, j]).map_err(|(k, e)| Error::AtBody {
            body: k,
            error: Box::new(e),
        })?;
        Ok(())
    }
}
