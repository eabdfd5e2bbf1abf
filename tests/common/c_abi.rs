//! Calling the C ABI from Rust (`demcontact::ffi`, the exported functions):
//! error buffers and messages, an owned law handle, the glass-bead pair,
//! a contact with approach and slip, and bit patterns for "unchanged".

use demcontact::ffi::*;
use nalgebra::Vector3;
use std::ffi::CStr;
use std::ptr::null_mut;

/// An empty message buffer.
pub fn error() -> dc_error {
    dc_error::EMPTY
}

/// The NUL-terminated message in `e`.
pub fn message(e: &dc_error) -> String {
    unsafe { CStr::from_ptr(e.message.as_ptr()) }
        .to_string_lossy()
        .into_owned()
}

/// Owns a `dc_law`.
pub struct Handle(pub *mut dc_law);

impl Handle {
    /// `dc_law_new(config)`, which must succeed (`what` names the case).
    pub fn new(config: &dc_law_config, what: &str) -> Handle {
        let mut h = null_mut();
        let mut err = error();
        let s = unsafe { dc_law_new(config, &mut h, &mut err) };
        assert_eq!(s, DC_OK, "{what}: {}", message(&err));
        Handle(h)
    }
}

impl Drop for Handle {
    fn drop(&mut self) {
        unsafe { dc_law_free(self.0) };
    }
}

/// A pair whose every field is a recognisable non-physical value.
pub fn sentinel_pair() -> dc_pair {
    dc_pair {
        effective_mass: 1234.5,
        effective_radius: 2345.5,
        effective_young: 3456.5,
        effective_shear: 4567.5,
        friction: 5678.5,
    }
}

/// Two glass beads, r = 5 mm, E = 5 MPa, ν = 0.45, ρ = 2500 kg/m³, μ = 0.5,
/// by `dc_pair_from_spheres`.
pub fn glass_pair() -> dc_pair {
    let r = 0.005;
    let m = 2500.0 * 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
    let mut p = sentinel_pair();
    let mut err = error();
    let s = unsafe { dc_pair_from_spheres(5e6, 0.45, r, m, 5e6, 0.45, r, m, 0.5, &mut p, &mut err) };
    assert_eq!(s, DC_OK, "{}", message(&err));
    p
}

/// Unit normal n (j → i) and a unit tangent t ⊥ n.
pub const N: [f64; 3] = [1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0];
pub const T: [f64; 3] = [2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0];

/// A contact along [`N`] with overlap `overlap`, approach speed `vn` and
/// slip `vt` along [`T`], time step `dt`.
pub fn contact_along_n(overlap: f64, vn: f64, vt: f64, dt: f64) -> dc_contact {
    let n = Vector3::from(N);
    dc_contact {
        overlap,
        normal: n,
        relative_velocity: n * -vn + Vector3::from(T) * vt,
        dt,
    }
}

/// The bits of a state, to compare "unchanged" exactly (NaN included).
pub fn bits(s: &dc_contact_state) -> [u64; 3] {
    [0, 1, 2].map(|k| s.tangential_force[k].to_bits())
}

/// The bits of every field of a force, padding included.
pub fn force_bits(f: &dc_force) -> Vec<u64> {
    let mut b: Vec<u64> = f
        .force
        .iter()
        .chain(f.tangential_force.iter())
        .map(|x| x.to_bits())
        .collect();
    b.push(f.normal_force.to_bits());
    b.push(((f.flags as u64) << 32) | f.reserved as u64);
    b
}

/// A force filled with a pattern, to see what a call writes.
pub fn garbage_force() -> dc_force {
    let g = Vector3::new(-7.25, 8.5, 9.75);
    dc_force {
        force: g,
        tangential_force: g,
        normal_force: 11.5,
        flags: 0xdead,
        reserved: 0xbeef,
    }
}
