//! A step of the loaded-contacts scene (`scene::Column::step`) allocates
//! nothing: it is the hosts' per-step loop, and a host's loop must not.
//! Counted by a global allocator, on this test's thread only.

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::scene::{Column, Load, Member, Rule};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counter is a const-initialised
// thread-local Cell, which does not allocate.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|a| a.set(a.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|a| a.set(a.get() + 1));
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(|a| a.get())
}

#[test]
fn column_steps_allocate_nothing() {
    let bead = Body::sphere(5e6, 0.45, 0.002, 2500.0);
    let wall = Pair::from_bodies(&bead, &Body::wall(5e6, 0.45), 0.0).unwrap();
    let beads = Pair::from_bodies(&bead, &bead, 0.0).unwrap();
    for rule in [Rule::Law, Rule::ReferenceOverlap] {
        let law = Law::new(&LawConfig::new(
            NormalModel::Tsuji,
            Separation::Force,
            DampingSpec::Restitution(0.5),
        ))
        .unwrap();
        // Both contacts start overlapping by 1 µm, under gravity and a
        // sinusoidal push on the lower bead.
        let (r, m) = (bead.radius, bead.mass);
        let mut lower = Member::sphere(r, m, r - 1e-6);
        lower.load = Load::Sinusoid {
            mean: -m * 9.81,
            amplitude: m * 5.0,
            omega: 300.0,
        };
        let mut upper = Member::sphere(r, m, 3.0 * r - 2e-6);
        upper.load = Load::Constant(-m * 9.81);
        let mut column = Column::new(
            vec![Member::wall(0.0), lower, upper],
            vec![law; 2],
            vec![wall, beads],
            rule,
        )
        .unwrap();
        let mut engaged = [false; 2];
        let before = allocations();
        for _ in 0..2000 {
            column.step(1e-6).unwrap();
            for (e, c) in engaged.iter_mut().zip(&column.contacts) {
                *e |= c.normal_force > 0.0;
            }
        }
        assert_eq!(allocations() - before, 0, "{rule:?}: allocations in 2000 steps");
        // The steps did something: both contacts carried force.
        assert_eq!(engaged, [true; 2], "{rule:?}");
    }
}
