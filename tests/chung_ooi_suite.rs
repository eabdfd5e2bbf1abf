//! Chung & Ooi (2011, Granular Matter 13:643) Tests 1–8 in the core
//! (`collision::oblique_chung_ooi`: the paper's materials and impacts, Hertz
//! normal force and Mindlin spring, force separation): the host scheme at
//! t_c/100 against the references (Hertz's closed forms in Tests 1 and 2,
//! the calibrated restitution in Test 3, the continuous oblique law in Tests
//! 4–8, rigid-body theory in gross sliding), each within the scheme's error
//! at that dt and with that error's order (the bounds:
//! `oblique_chung_ooi::scheme_bound`, `geometry_bound`). Test 4's regimes
//! and its sweep in angle are in tests/chung_ooi.rs, its order in dt in
//! tests/tangential_order.rs; the hosts run the same cases in
//! tests/lammps_oblique.rs, tests/liggghts_oblique.rs and tests/yade_oblique.rs.

use demcontact_analysis::collision::fixed_step::{self, FixedStep};
use demcontact_analysis::collision::oblique::{self, Oblique};
use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, Hertz, Other, DEFAULT_DIVISIONS};
use demcontact_analysis::collision::{reference, Collision};

/// Every row of every test (the report's tables) within its bound at the
/// default dt.
#[test]
fn every_test_meets_its_reference_within_the_schemes_error() {
    let mut worst = [0.0f64; 9];
    for case in suite::cases() {
        for row in suite::rows(&case, DEFAULT_DIVISIONS).unwrap() {
            println!(
                "{} {}: reference {:.9e}, demcontact {:.9e}, error {:.2e} (bound {:.2e})",
                row.case, row.quantity, row.reference, row.value, row.error, row.bound
            );
            assert!(
                row.error <= row.bound,
                "{} {}: error {:e} > {:e}",
                row.case,
                row.quantity,
                row.error,
                row.bound
            );
            worst[case.test as usize] = worst[case.test as usize].max(row.error);
        }
    }
    for (t, w) in worst.iter().enumerate().skip(1) {
        println!("Test {t}: worst error against the reference {w:.2e}");
    }
}

/// The scheme alone (lever arm R, the touch's normal) against the continuous
/// references: within `scheme_bound` at t_c/100, and with the bound's order:
/// halving dt shrinks every error by at least 0.6 (first order: 0.5; measured
/// at most 0.55), the elastic e_n by at least 0.3 (second order: 0.25;
/// measured 0.18), down to the references' round-off (1e-10).
#[test]
fn the_scheme_converges_to_the_continuous_law_at_its_order() {
    for case in suite::cases() {
        let pair = case.pair().unwrap();
        let reference = case.quantities(&case.reference().unwrap());
        let errors = |d: f64| {
            let q = case.quantities(&case.scheme(&case.step(&pair, d)).unwrap());
            q.iter()
                .zip(reference.iter())
                .map(|(a, b)| suite::difference(a, b))
                .collect::<Vec<_>>()
        };
        let (coarse, fine) = (errors(DEFAULT_DIVISIONS), errors(2.0 * DEFAULT_DIVISIONS));
        for (k, q) in reference.iter().enumerate() {
            let bound = suite::scheme_bound(&case, q.name, 1.0 / DEFAULT_DIVISIONS);
            assert!(
                coarse[k] <= bound,
                "{} {}: {:e} > {bound:e}",
                case.describe(),
                q.name,
                coarse[k]
            );
            let ratio = if q.name == "e_n" && case.restitution == 1.0 {
                0.3
            } else {
                0.6
            };
            assert!(
                fine[k] <= ratio * coarse[k] + 1e-10,
                "{} {}: {:e} at t_c/100, {:e} at t_c/200",
                case.describe(),
                q.name,
                coarse[k],
                fine[k]
            );
        }
    }
}

/// Tests 1 and 2: the continuous solver meets Hertz's closed forms (t_c,
/// F_m, δ_m, e = 1) to its tolerance (3e-15 relative, with event location;
/// src/dynamics/reference.rs), which checks the closed forms' constants; the
/// plane's and the pair's host schemes give the head-on solver's e_n to the
/// round-off of their overlaps (the same normal motion; measured 1e-12 on
/// the plane of Test 2, R/δ_m = 2e3).
#[test]
fn hertz_closed_forms_of_tests_1_and_2() {
    for case in suite::cases().into_iter().filter(|c| c.test <= 2) {
        let pair = case.pair().unwrap();
        let hertz: Hertz = case.hertz(&pair);
        let c = Collision::new(case.law().unwrap(), pair, case.normal_speed()).unwrap();
        let r = reference::solve(&c).unwrap();
        for (name, a, b) in [
            ("t_c", r.contact_time, hertz.contact_time),
            ("F_m", r.peak_force, hertz.peak_force),
            ("δ_m", r.max_overlap, hertz.max_overlap),
            ("e", r.restitution, 1.0),
        ] {
            assert!(
                (a / b - 1.0).abs() < 1e-9,
                "{} {name}: {a:e} vs Hertz {b:e}",
                case.describe()
            );
        }
        let step = case.step(&pair, DEFAULT_DIVISIONS);
        let head_on = fixed_step::solve(&c, &step).unwrap().restitution;
        let e_n = case.quantities(&case.host_prediction(pair, &step).unwrap())[0].value;
        // the round-off of an overlap from a centre position of size L (R on
        // the plane, R_1 + R_2 for two spheres): 100 ε L/δ_m
        let l = match case.other {
            Other::Plane => case.radius,
            Other::Sphere { radius, .. } => case.radius + radius,
        };
        let tol = 100.0 * f64::EPSILON * l / hertz.max_overlap;
        assert!(
            (e_n / head_on - 1.0).abs() < tol,
            "{}: {e_n} vs {head_on}",
            case.describe()
        );
    }
}

/// Test 3: the damping calibrated for e gives e in the continuous law to
/// the calibration's accuracy (1e-9).
#[test]
fn calibrated_restitution_of_test_3() {
    for case in suite::cases_of(3) {
        let c = Collision::new(case.law().unwrap(), case.pair().unwrap(), case.normal_speed()).unwrap();
        let e = reference::solve(&c).unwrap().restitution;
        assert!((e - case.restitution).abs() < 1e-9, "{}: e = {e}", case.describe());
    }
}

/// Gross sliding (every step sliding) in Tests 4–8: rigid-body theory holds
/// with the discrete e_n to round-off, c_out = c_in − λ μ (1 + e_n) v_n and
/// |Δω| = (5/2) μ (1 + e_n) v_n/R* of the (equivalent) wall sphere, λ = 7/2; for
/// two spheres through the equivalent wall, which is exact for their scheme
/// with the arms R and the touch's normal
/// (`oblique::SpherePair::equivalent_wall`).
#[test]
fn gross_sliding_meets_rigid_body_theory() {
    let mut sliding = 0;
    for case in suite::cases().into_iter().filter(|c| c.test >= 4) {
        let pair = case.pair().unwrap();
        let step = case.step(&pair, DEFAULT_DIVISIONS);
        let o: Oblique = match case.sphere_pair().unwrap() {
            None => case.oblique(pair).unwrap(),
            Some(s) => s.equivalent_wall().unwrap().oblique,
        };
        let out = oblique::solve(&o, &step).unwrap();
        if out.sliding_steps != out.engaged_steps {
            continue;
        }
        sliding += 1;
        let (vn, mu, r) = (o.normal_speed(), o.pair.friction, o.pair.effective_radius);
        let en = out.velocity.z / vn;
        let c_in = o.contact_velocity(&o.velocity, &o.spin);
        let c_out = o.contact_velocity(&out.velocity, &out.spin);
        let expected = c_in.norm() - 3.5 * mu * (1.0 + en) * vn;
        assert!(
            (c_out.dot(&c_in.normalize()) - expected).abs() < 1e-12 * c_in.norm(),
            "{}: c_out {c_out:?}, theory {expected}",
            case.describe()
        );
        let dw = (out.spin - o.spin).norm();
        assert!(
            (dw / (2.5 * mu * (1.0 + en) * vn / r) - 1.0).abs() < 1e-12,
            "{}",
            case.describe()
        );
        // and the second sphere of the pair gets its share of the impulse
        if let (Some(s), Other::Sphere { .. }) = (case.sphere_pair().unwrap(), case.other) {
            let wall = s.equivalent_wall().unwrap();
            let (_, wi, wj) = s.from_equivalent_wall(&wall, &out.velocity, &out.spin);
            let (ii, ij) = (0.4 * s.mass_i * s.radius_i.powi(2), 0.4 * s.mass_j * s.radius_j.powi(2));
            // equal and opposite angular impulses about the contact point: I Δω / R
            let (ji, jj) = ((wi - s.spin_i) * ii / s.radius_i, (wj - s.spin_j) * ij / s.radius_j);
            assert!(
                (ji - jj).norm() < 1e-12 * ji.norm(),
                "{}: {ji:?} vs {jj:?}",
                case.describe()
            );
        }
    }
    // Test 4 at 45°, 5 at 30 m/s, 6 and 7 at 21 rad/s, 8 at 1 m/s
    assert!(sliding >= 7, "{sliding} cases slide throughout");
}

/// The pair's scheme with the arms R and the touch's normal is the
/// equivalent wall's, step for step: a frictionless twin (no tangential
/// force, so neither arms nor turn act) of every pair gives the head-on e_n
/// from `solve_pair` and from the equivalent wall to the round-off of the
/// overlap (measured 5.7e-13 at R_1 + R_2 = 0.2 m, δ_m = 1e-4 m).
#[test]
fn a_pair_is_its_equivalent_wall_without_friction() {
    for case in suite::cases()
        .into_iter()
        .filter(|c| matches!(c.other, Other::Sphere { .. }))
    {
        let s = case.sphere_pair().unwrap().unwrap();
        let mut frictionless = s;
        frictionless.pair.friction = 0.0;
        frictionless.spin_i *= 0.0;
        frictionless.spin_j *= 0.0;
        let n = frictionless.normal;
        frictionless.relative_velocity = n * frictionless.relative_velocity.dot(&n);
        let step = FixedStep {
            dt: case.hertz(&s.pair).contact_time / DEFAULT_DIVISIONS,
            initial_gap: 0.0,
        };
        let pair = oblique::solve_pair(&frictionless, &step).unwrap();
        let wall = frictionless.equivalent_wall().unwrap();
        let out = oblique::solve(&wall.oblique, &step).unwrap();
        let (v, _, _) = frictionless.from_equivalent_wall(&wall, &out.velocity, &out.spin);
        // the round-off of an overlap from centre positions of size R_1 + R_2
        let r = s.radius_i + s.radius_j;
        let tol = 100.0 * f64::EPSILON * r / case.hertz(&s.pair).max_overlap;
        assert!(
            (pair.relative_velocity - v).norm() < tol * v.norm(),
            "{}: {:?} vs {v:?}",
            case.describe(),
            pair.relative_velocity
        );
    }
}
