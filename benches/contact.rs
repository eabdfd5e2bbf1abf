//! Cost of one contact evaluation (ns): Rust call, C ABI single call (through
//! a function pointer, so nothing is inlined across the boundary), and the C
//! ABI batch call. `cargo bench --bench contact`; results in BENCHMARKS.md.

use demcontact::ffi::{self, dc_contact, dc_contact_state, dc_error, dc_force, dc_law};
use demcontact::{
    Contact, ContactForce, ContactState, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation,
    TangentialModel,
};
use nalgebra::Vector3;
use std::hint::black_box;
use std::time::Instant;

const N: usize = 4096;

/// A spread of realistic contacts: overlaps 1e-6..1e-4 m, mixed rates and
/// tangential velocities (deterministic LCG, no dependency).
fn contacts() -> Vec<Contact> {
    let mut s: u64 = 15485863;
    let mut rnd = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..N)
        .map(|_| {
            let n = Vector3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize();
            Contact {
                overlap: 1e-6 + 1e-4 * rnd(),
                normal: n,
                relative_velocity: Vector3::new(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5) * 0.2,
                dt: 2e-5,
            }
        })
        .collect()
}

/// Best of 7 samples of `reps` passes over the contacts, ns per contact.
/// Every pass starts from the same per-contact states (`start`, copied in
/// untimed), so all three columns evaluate the same mix of sticking,
/// sliding and released contacts.
fn time_ns(reps: usize, start: &[ContactState], mut f: impl FnMut(&mut [ContactState])) -> f64 {
    let mut states = start.to_vec();
    f(&mut states); // warm up
    let mut best = f64::INFINITY;
    for _ in 0..7 {
        let mut elapsed = 0.0;
        for _ in 0..reps {
            states.copy_from_slice(start);
            let t = Instant::now();
            f(&mut states);
            elapsed += t.elapsed().as_secs_f64();
        }
        best = best.min(elapsed * 1e9 / (reps * N) as f64);
    }
    best
}

fn main() {
    let bead = demcontact::Body::sphere(5e6, 0.45, 0.002, 2500.0);
    let pair = Pair::from_bodies(&bead, &bead, 0.5).unwrap();
    let cs = contacts();
    println!(
        "| law | Rust `Law::evaluate` | C ABI `dc_law_evaluate` | C ABI `dc_law_evaluate_batch` | contacts sliding / released |"
    );
    println!("|---|---|---|---|---|");
    let cases = [
        ("tsuji, force, frictionless", NormalModel::Tsuji, TangentialModel::None),
        (
            "tsuji, force, Mindlin friction",
            NormalModel::Tsuji,
            TangentialModel::Mindlin,
        ),
        ("hertz elastic, frictionless", NormalModel::Hertz, TangentialModel::None),
        (
            "linear, force, frictionless",
            NormalModel::Linear,
            TangentialModel::None,
        ),
    ];
    for (name, model, tangential, integration) in cases
        .iter()
        .flat_map(|&(n, m, t)| [Integration::Point, Integration::StepAverage].map(move |i| (n, m, t, i)))
    {
        let name = format!("{name}, {integration}");
        let damping = if model == NormalModel::Hertz {
            DampingSpec::None
        } else {
            DampingSpec::Restitution(0.5)
        };
        let cfg = LawConfig::new(model, Separation::Force, damping)
            .with_stiffness(1e3)
            .with_tangential(tangential, 0.0)
            .with_integration(integration);
        let law = Law::new(&cfg).unwrap();
        // States after 5 steps of each contact from first touch: a mix of
        // sticking, sliding (Mindlin) and force-released contacts.
        let mut start = vec![ContactState::default(); N];
        for _ in 0..5 {
            for i in 0..N {
                law.evaluate(&pair, &cs[i], &mut start[i]).unwrap();
            }
        }
        let mut forces = vec![ContactForce::default(); N];
        let rust = time_ns(50, &start, |states| {
            for i in 0..N {
                forces[i] = law.evaluate(black_box(&pair), &cs[i], &mut states[i]).unwrap();
            }
            black_box(&forces);
        });
        let handle: *mut dc_law = {
            let c_cfg = ffi::dc_law_config {
                normal_model: model as i32,
                separation: ffi::DC_SEPARATION_FORCE,
                damping_kind: if model == NormalModel::Hertz {
                    ffi::DC_DAMPING_NONE
                } else {
                    ffi::DC_DAMPING_RESTITUTION
                },
                tangential_model: if tangential == TangentialModel::None { 0 } else { 2 },
                damping_value: 0.5,
                normal_stiffness: 1e3,
                reference_speed: 0.0,
                tangential_stiffness: 0.0,
                tangential_damping_ratio: 0.0,
                contact_time: 0.0,
                tangential_restitution: 0.0,
                integration: integration as i32,
                tangential_increment: 0,
            };
            let mut h = std::ptr::null_mut();
            assert_eq!(unsafe { ffi::dc_law_new(&c_cfg, &mut h, std::ptr::null_mut()) }, 0);
            h
        };
        let single: unsafe extern "C" fn(
            *const dc_law,
            *const Pair,
            *const dc_contact,
            *mut dc_contact_state,
            *mut dc_force,
            *mut dc_error,
        ) -> i32 = black_box(ffi::dc_law_evaluate);
        let c_single = time_ns(50, &start, |states| {
            for i in 0..N {
                unsafe {
                    single(
                        handle,
                        &pair,
                        &cs[i],
                        &mut states[i],
                        &mut forces[i],
                        std::ptr::null_mut(),
                    )
                };
            }
            black_box(&forces);
        });
        let batch = black_box(ffi::dc_law_evaluate_batch);
        let c_batch = time_ns(50, &start, |states| {
            let mut done = 0usize;
            unsafe {
                batch(
                    handle,
                    N,
                    &pair,
                    0,
                    cs.as_ptr(),
                    states.as_mut_ptr(),
                    forces.as_mut_ptr(),
                    &mut done,
                    std::ptr::null_mut(),
                )
            };
            black_box(&forces);
        });
        unsafe { ffi::dc_law_free(handle) };
        let (mut sliding, mut released) = (0, 0);
        let mut states = start.clone();
        for i in 0..N {
            let f = law.evaluate(&pair, &cs[i], &mut states[i]).unwrap();
            sliding += (f.flags & demcontact::law::FLAG_SLIDING != 0) as usize;
            released += (f.flags & demcontact::law::FLAG_RELEASED != 0) as usize;
        }
        let pct = |k: usize| 100.0 * k as f64 / N as f64;
        println!(
            "| {name} | {rust:.1} ns | {c_single:.1} ns | {c_batch:.1} ns | {:.0} % / {:.0} % |",
            pct(sliding),
            pct(released)
        );
    }
}
