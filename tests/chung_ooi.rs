//! Chung & Ooi (2011, Granular Matter 13:643) Test 4 in the core: an
//! aluminium-oxide sphere (R = 2.5 mm, E = 3.8e11 Pa, ν = 0.23,
//! ρ = 4000 kg/m³, μ = 0.092, the paper's Table 1) hitting a rigid plane
//! elastically at 3.9 m/s at incidence θ from the normal, Hertz and Mindlin
//! springs, with the host scheme (`collision::oblique`). The regimes are
//! those of Maw, Barber & Fawcett (1976) in their normalisation
//! Ψ1 = κ tan θ, κ = 4 G*/(μ E*) (`collision::oblique`, module docs):
//! - Ψ1 ≤ 1: the contact sticks at the touch (Mindlin & Deresiewicz's
//!   no-slip start), Ψ1 > 1: it slides from the touch;
//! - Ψ1 ≥ 4χ − 2/3 (the spring–slider's bound; the theory's is 4χ − 1):
//!   gross sliding throughout, where rigid-body theory holds exactly:
//!   e_t = 1 − λ μ (1 + e_n)/tan θ and ω = (5/2) μ (1 + e_n) v_n/R
//!   (λ = 7/2, a solid sphere).
//!
//! The order in dt and the errors against the continuous law are in
//! tests/tangential_order.rs.

use demcontact::{
    DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation, TangentialIncrement, TangentialModel,
};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::oblique::{self, Mbf, Oblique, ObliqueOutcome};
use demcontact_analysis::collision::oblique_reference::WallReference;
use nalgebra::Vector3;

/// Test 4's sphere on a rigid plane: E* = E/(1 − ν²), G* = G/(2 − ν).
fn alumina() -> Pair {
    let (e, nu, r, rho, mu) = (3.8e11, 0.23, 2.5e-3, 4000.0, 0.092);
    let m = rho * 4.0 / 3.0 * std::f64::consts::PI * r * r * r;
    let g = e / (2.0 * (1.0 + nu));
    Pair {
        effective_mass: m,
        effective_radius: r,
        effective_young: e / (1.0 - nu * nu),
        effective_shear: g / (2.0 - nu),
        friction: mu,
    }
}

const SPEED: f64 = 3.9;
const PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];
const INCREMENTS: [TangentialIncrement; 2] = [TangentialIncrement::EndPoint, TangentialIncrement::DriftMean];

fn law(increment: TangentialIncrement, integration: Integration) -> Law {
    let config = LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None)
        .with_tangential(TangentialModel::Mindlin, 0.0)
        .with_integration(integration)
        .with_tangential_increment(increment);
    Law::new(&config).unwrap()
}

/// Incidence θ [rad] at speed 3.9 m/s, no spin.
fn at_angle(law: Law, theta: f64) -> Oblique {
    let (s, c) = theta.sin_cos();
    Oblique::new(
        law,
        alumina(),
        SPEED * c,
        Vector3::new(SPEED * s, 0.0, 0.0),
        Vector3::zeros(),
    )
    .unwrap()
}

/// Contact time of the elastic impact (continuous law).
fn contact_time(o: &Oblique) -> f64 {
    WallReference::solve(o, 200).unwrap().contact_time
}

fn impacts(o: &Oblique, divisions: f64) -> impl Iterator<Item = ObliqueOutcome> + '_ {
    let dt = contact_time(o) / divisions;
    PHASES.into_iter().map(move |phase| {
        oblique::solve(
            o,
            &FixedStep {
                dt,
                initial_gap: phase * o.normal_speed() * dt,
            },
        )
        .unwrap()
    })
}

#[test]
fn sliding_regime_meets_rigid_body_theory() {
    let p = alumina();
    let (mu, radius) = (p.friction, p.effective_radius);
    for increment in INCREMENTS {
        for integration in [Integration::Point, Integration::StepAverage] {
            for deg in [35.0f64, 45.0, 55.0, 65.0, 75.0, 85.0] {
                let o = at_angle(law(increment, integration), deg.to_radians());
                let c_in = o.velocity.x;
                let vn = o.normal_speed();
                for divisions in [100.0, 1000.0] {
                    for out in impacts(&o, divisions) {
                        assert_eq!(out.sliding_steps, out.engaged_steps, "θ = {deg}°");
                        let en = out.velocity.z / vn;
                        let et = o.contact_velocity(&out.velocity, &out.spin).x / c_in;
                        let spin = out.spin.y;
                        // With the discrete e_n the identity is exact up to
                        // the round-off of the sums of the impulses.
                        let theory = |en: f64| 1.0 - 3.5 * mu * (1.0 + en) * vn / c_in;
                        let spin_theory = |en: f64| 2.5 * mu * (1.0 + en) * vn / radius;
                        assert!((et - theory(en)).abs() < 1e-12, "θ = {deg}°: {et} vs {}", theory(en));
                        assert!((spin / spin_theory(en) - 1.0).abs() < 1e-12);
                        // Against e_n = 1, the host scheme's normal error
                        // enters as 3.5 μ |1 − e_n| v_n/c_in: |1 − e_n| ≤ 6e-5
                        // at t_c/100 (Test 2), ≤ 1e-7 at t_c/1000.
                        let bound = if divisions == 100.0 { 6e-5 } else { 1e-7 };
                        assert!((1.0 - en).abs() < bound, "θ = {deg}°, t_c/{divisions}: e_n {en}");
                        assert!((et - theory(1.0)).abs() <= 3.5 * mu * bound * vn / c_in);
                        if divisions == 1000.0 {
                            // Chung & Ooi's rigid-body line to 1e-6
                            assert!((et - theory(1.0)).abs() < 1e-6, "θ = {deg}°");
                        }
                    }
                }
            }
        }
    }
}

/// At the touch the drift-mean increment meets the no-slip start of
/// Mindlin & Deresiewicz exactly: its first increment is
/// −v_t (2/3) 8 G* a δ/δ', against μ F_n = μ (4/3) E* a δ, a ratio Ψ1 at
/// every dt and touch phase; the end-point increment's ratio is
/// (3/2) Ψ1 δ' dt/δ ≥ (3/2) Ψ1, so it slides from the touch already for
/// Ψ1 > 2/3. Point evaluation: the step average's F_n of the touch step is
/// the mean over the step's part in contact, not μ F_n(δ).
#[test]
fn touch_sticks_below_psi_one() {
    let p = alumina();
    let mbf = Mbf::of(&p).unwrap();
    let integration = Integration::Point;
    for psi in [0.6, 0.95, 1.05] {
        let theta = (psi / mbf.kappa).atan();
        for increment in INCREMENTS {
            let o = at_angle(law(increment, integration), theta);
            for divisions in [30.0, 100.0, 1000.0] {
                let dt = contact_time(&o) / divisions;
                for phase in PHASES {
                    // the first step sees δ = (1 − phase) v_n dt, δ' = v_n
                    let ratio = match increment {
                        TangentialIncrement::DriftMean => psi,
                        TangentialIncrement::EndPoint => 1.5 * psi / (1.0 - phase),
                    };
                    let sticks = ratio <= 1.0;
                    // the first contact step alone: a one-step law call
                    let mut state = demcontact::ContactState::default();
                    let vn = o.normal_speed();
                    let delta = (1.0 - phase) * vn * dt;
                    let contact = demcontact::Contact {
                        overlap: delta,
                        normal: Vector3::z(),
                        relative_velocity: o.velocity,
                        dt,
                    };
                    let f = o.law.evaluate(&p, &contact, &mut state).unwrap();
                    let slides = f.flags & demcontact::law::FLAG_SLIDING != 0;
                    assert_eq!(
                        !slides,
                        sticks,
                        "{integration:?} {increment:?} Ψ1 = {psi}, t_c/{divisions}, phase {phase}: F_t {:e}, F_n {:e}",
                        f.tangential_force.norm(),
                        f.normal_force
                    );
                }
            }
        }
    }
}

/// Gross sliding throughout from Ψ1 = 4χ − 2/3 on (the spring–slider's
/// bound): 2 % above it every step slides, 5 % below some steps stick.
#[test]
fn gross_sliding_bound_of_the_spring() {
    let mbf = Mbf::of(&alumina()).unwrap();
    let bound = mbf.spring_gross_sliding_from();
    for increment in INCREMENTS {
        for (factor, all_slide) in [(1.02, true), (0.95, false)] {
            let theta = (factor * bound / mbf.kappa).atan();
            let o = at_angle(law(increment, Integration::Point), theta);
            for out in impacts(&o, 1000.0) {
                assert_eq!(
                    out.sliding_steps == out.engaged_steps,
                    all_slide,
                    "{increment:?} Ψ1 = {factor} × {bound}: {} of {}",
                    out.sliding_steps,
                    out.engaged_steps
                );
            }
        }
    }
}

/// The core's contact point (`oblique::solve_host`, lever arm R − δ/2 at each
/// step; docs/physics.md, "Contact point and lever arms") against the lever
/// arm R of `oblique::solve`, in gross sliding, where the closed form is
/// exact: the normal motion is the same in both (the tangential part does
/// not act on it) and F_t = μ F_n on every step, so the spins are
/// Σ L_k μ F_n,k dt / I and their ratio is 1 − ⟨δ⟩/(2R), with ⟨δ⟩ the
/// force-weighted mean overlap. For the elastic Hertz impact
/// ⟨δ⟩ = ∫δ F dt/∫F dt = δ_m B(7/5, 1/2)/2 (u = (δ/δ_m)^{5/2},
/// δ'² = v_n²(1 − u)): 1 − 0.40878 δ_m/R, δ_m = (15 m v_n²/(16 E* √R))^{2/5}.
/// At t_c/1000 the discrete sums meet it to O(dt²) of the 1e-3 deficit.
#[test]
fn the_contact_point_shortens_the_lever_by_the_mean_half_overlap() {
    let p = alumina();
    // B(7/5, 1/2)/4 = Γ(7/5) Γ(1/2)/(4 Γ(19/10))
    let coefficient = 0.887_263_817_503_075 * std::f64::consts::PI.sqrt() / (4.0 * 0.961_765_831_907_387);
    for increment in INCREMENTS {
        for deg in [45.0f64, 65.0] {
            let o = at_angle(law(increment, Integration::Point), deg.to_radians());
            let vn = o.normal_speed();
            let delta_m =
                (15.0 * p.effective_mass * vn * vn / (16.0 * p.effective_young * p.effective_radius.sqrt())).powf(0.4);
            let expected = 1.0 - coefficient * delta_m / p.effective_radius;
            let dt = contact_time(&o) / 1000.0;
            for phase in PHASES {
                let step = FixedStep {
                    dt,
                    initial_gap: phase * vn * dt,
                };
                let (radius, host) = (
                    oblique::solve(&o, &step).unwrap(),
                    oblique::solve_host(&o, &step).unwrap(),
                );
                assert_eq!(host.sliding_steps, host.engaged_steps);
                assert_eq!(host.velocity.z, radius.velocity.z, "the normal motion is the same");
                let ratio = host.spin.y / radius.spin.y;
                assert!(
                    ((1.0 - ratio) / (1.0 - expected) - 1.0).abs() < 1e-3,
                    "θ = {deg}°, phase {phase}: spin ratio 1 − {:e}, closed form 1 − {:e}",
                    1.0 - ratio,
                    1.0 - expected
                );
                // the centre's tangential velocity does not see the arm
                assert!((host.velocity.x / radius.velocity.x - 1.0).abs() < 1e-13);
            }
        }
    }
}
