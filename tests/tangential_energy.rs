//! Energy of the incremental tangential spring (docs/physics.md, "Tangential
//! spring"): the per-contact history is the elastic spring force F_s,
//! advanced by ΔF_s = −k_t(δ) v_t dt and scaled by k_t(δ)/k_t(δ_prev) only
//! while unloading (Di Renzo & Di Maio 2005, Chem. Eng. Sci. 60:1303;
//! Thornton et al. 2013, Powder Technol. 233:30).
//!
//! 1. Quasi-static paths (the closed loop of docs/physics.md, "Tangential spring", random closed paths,
//!    through `Law::evaluate` and the C ABI): the work the contact does on
//!    the particles over a closed path is ≤ round-off; the total form
//!    F_t = −k_t(δ) ξ, evaluated along the same paths, creates
//!    (k_t(δ2) − k_t(δ1)) s²/2 on the loop.
//! 2. Elastic oblique impacts with spin (host scheme,
//!    `collision::oblique`): the kinetic energy after the contact exceeds the
//!    energy before by no more than the integrator's error, which vanishes
//!    with dt.
//! 3. Maw, Barber & Fawcett (1976): gross sliding and the small-angle limit.

use demcontact::ffi::{
    dc_error, dc_law, dc_law_config, dc_law_config_default, dc_law_evaluate, dc_law_free, dc_law_new, DC_DAMPING_NONE,
    DC_NORMAL_HERTZ, DC_OK, DC_SEPARATION_FORCE, DC_TANGENTIAL_MINDLIN,
};
use demcontact::law::{FLAG_ENGAGED, FLAG_SLIDING};
use demcontact::{
    Body, Contact, ContactForce, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation,
    TangentialModel,
};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::mbf;
use demcontact_analysis::collision::oblique::{self, Mbf, Oblique, ObliqueOutcome};
use demcontact_analysis::collision::{reference, Collision};
use nalgebra::Vector3;

const EPS: f64 = f64::EPSILON;

/// The glass bead of the ratchet case on a wall of the same material: R = 2 mm,
/// E = 5 MPa, ν = 0.45, ρ = 2500 kg/m³.
fn bead_on_wall(friction: f64) -> Pair {
    let bead = Body::sphere(5e6, 0.45, 0.002, 2500.0);
    Pair::from_bodies(&bead, &Body::wall(5e6, 0.45), friction).unwrap()
}

fn law(normal: NormalModel, tangential: TangentialModel) -> Law {
    let mut config = LawConfig::new(normal, Separation::Force, DampingSpec::None).with_tangential(tangential, 0.0);
    if normal == NormalModel::Linear {
        config = config.with_stiffness(2e3);
    }
    Law::new(&config).unwrap()
}

/// Mindlin's no-slip stiffness k_t = 8 G* sqrt(R* δ) (docs/physics.md,
/// "Tangential spring"; Mindlin 1949).
fn kt_mindlin(p: &Pair, delta: f64) -> f64 {
    8.0 * p.effective_shear * (p.effective_radius * delta).sqrt()
}

/// Neumaier's compensated sum: its error is at most 2 ε Σ|terms| (plus
/// O(n ε²)), whatever the number of terms, so the round-off bounds below
/// need no factor of the path length.
#[derive(Default, Clone, Copy)]
struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    fn add(&mut self, x: f64) {
        let t = self.s + x;
        if self.s.abs() >= x.abs() {
            self.c += (self.s - t) + x;
        } else {
            self.c += (x - t) + self.s;
        }
        self.s = t;
    }
    fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// A contact driven along a quasi-static path of (δ, u) points, u the
/// tangential relative displacement of i against j at the contact point,
/// normal +z. Every step moves δ only (a "normal" step) or u only (a
/// "tangential" step); a step of the law that moves both is a normal step
/// followed by a tangential one at the new δ (src/tangential.rs: scale, then
/// increment), so such staircases are what the law does with any path.
///
/// Work on the particles: the force on i is F_t, on j −F_t, so the contact's
/// power on the pair is F_t · u'. A normal step does no tangential work. In a
/// tangential step δ and so k_t are fixed, and the law's force is linear in
/// u along the step, F(u) = F_prev − k_t (u − u_prev) (the old total form:
/// −k_t u, linear too); the trapezoid ½ (F_prev + F_new) · Δu is then the
/// exact integral ∫ F · du of the step. The normal force is memoryless,
/// F_n(δ), so its work over a closed δ path is zero and it is left out.
struct Walker<F: FnMut(&Contact) -> ContactForce> {
    eval: F,
    pair: Pair,
    delta: f64,
    /// Tangential force after the last step.
    force: Vector3<f64>,
    dt: f64,
    work: Sum,
    /// Σ |F̄| |Δu| over tangential steps + Σ U over normal steps: the size of
    /// the terms the round-off bound is made of.
    scale: f64,
    sliding: bool,
    /// The stiffness used for the stored energy U = |F|²/(2 k_t).
    stiffness: fn(&Pair, f64) -> f64,
}

impl<F: FnMut(&Contact) -> ContactForce> Walker<F> {
    /// A fresh contact at overlap `delta` (first evaluation, at rest).
    fn new(pair: Pair, delta: f64, stiffness: fn(&Pair, f64) -> f64, eval: F) -> Self {
        let mut w = Walker {
            eval,
            pair,
            delta,
            force: Vector3::zeros(),
            dt: 1e-6,
            work: Sum::default(),
            scale: 0.0,
            sliding: false,
            stiffness,
        };
        w.step(delta, Vector3::zeros());
        w
    }

    fn step(&mut self, delta: f64, vt: Vector3<f64>) -> Vector3<f64> {
        let rate = (delta - self.delta) / self.dt;
        let c = Contact {
            overlap: delta,
            normal: Vector3::z(),
            relative_velocity: Vector3::new(vt.x, vt.y, -rate),
            dt: self.dt,
        };
        let f = (self.eval)(&c);
        self.sliding |= f.flags & FLAG_SLIDING != 0;
        self.delta = delta;
        f.tangential_force
    }

    /// Stored elastic energy |F|²/(2 k_t(δ)) (0 out of contact).
    fn energy(&self) -> f64 {
        if self.delta > 0.0 {
            self.force.norm_squared() / (2.0 * (self.stiffness)(&self.pair, self.delta))
        } else {
            0.0
        }
    }

    /// To overlap `target` in `n` equal normal steps.
    fn normal_to(&mut self, target: f64, n: usize) {
        let start = self.delta;
        for k in 1..=n {
            self.scale += self.energy();
            let d = if k == n {
                target
            } else {
                start + (target - start) * k as f64 / n as f64
            };
            self.force = self.step(d, Vector3::zeros());
        }
    }

    /// Tangential displacement `by` in `n` equal steps at fixed δ.
    fn shear_by(&mut self, by: Vector3<f64>, n: usize) {
        let v = by / (n as f64 * self.dt);
        let du = v * self.dt; // the displacement the law sees: v dt
        for _ in 0..n {
            let f = self.step(self.delta, v);
            let mean = (self.force + f) * 0.5;
            self.work.add(mean.dot(&du));
            self.scale += mean.norm() * du.norm();
            self.force = f;
        }
    }

    /// W + U − (round-off bound): ≤ 0 for a contact that creates no energy.
    ///
    /// Per step the law and the work term round a few times, each a relative
    /// ε of that step's terms: a tangential step computes k_t (a sqrt and
    /// three products), k_t dt, its product with v, one subtraction per
    /// component, then the trapezoid (a sum, a dot product); with exact
    /// increments W_step = −ΔU exactly, so the identity fails by at most
    /// ~8 ε |F̄| |Δu|. A normal step keeps F (loading: U can only fall, since
    /// k_t is monotone in δ also in floating point) or scales it by
    /// sqrt(δ/δ_prev), δ_prev = δ − δ' dt with δ' = Δδ/dt rounded: ~4 ε
    /// relative on F, 8 ε on U. The stored energy at the end adds ~4 ε U.
    /// The compensated sum adds 2 ε Σ |W_step|. 16 ε times those terms bounds
    /// it all with a factor 2 to spare.
    fn excess(&self) -> (f64, f64) {
        let bound = 16.0 * EPS * (self.scale + self.energy());
        (self.work.value() + self.energy(), bound)
    }
}

fn law_eval(law: Law, pair: Pair) -> impl FnMut(&Contact) -> ContactForce {
    let mut state = ContactState::default();
    move |c| law.evaluate(&pair, c, &mut state).unwrap()
}

/// The old total form F_t = −k_t(δ) ξ, ξ = ∫ v_t dt (no slider: these paths
/// never reach the Coulomb limit), as a reference that creates energy.
fn total_form(pair: Pair) -> impl FnMut(&Contact) -> ContactForce {
    let mut xi = Vector3::zeros();
    move |c| {
        let vt = c.relative_velocity - c.normal * c.relative_velocity.dot(&c.normal);
        xi += vt * c.dt;
        let ft = -xi * kt_mindlin(&pair, c.overlap);
        ContactForce {
            force: ft,
            tangential_force: ft,
            normal_force: 0.0,
            flags: FLAG_ENGAGED,
            reserved: 0,
        }
    }
}

/// The closed loop: shear by s at δ1, load to δ2, shear back by s,
/// unload to δ1, `n` steps per leg.
fn closed_loop<F: FnMut(&Contact) -> ContactForce>(w: &mut Walker<F>, d1: f64, d2: f64, s: f64, n: usize) {
    w.shear_by(Vector3::new(s, 0.0, 0.0), n);
    w.normal_to(d2, n);
    w.shear_by(Vector3::new(-s, 0.0, 0.0), n);
    w.normal_to(d1, n);
}

/// δ1, δ2, s of the loop: the glass bead, no slip at μ = 0.5.
const LOOP: (f64, f64, f64) = (5e-7, 5e-6, 2e-7);

#[test]
fn closed_loop_creates_no_energy_unlike_the_total_form() {
    let p = bead_on_wall(0.5);
    let (d1, d2, s) = LOOP;
    let (k1, k2) = (kt_mindlin(&p, d1), kt_mindlin(&p, d2));
    // Total form: +k1 s²/2 spent shearing at δ1, k2 s²/2 returned at δ2.
    let gain = (k2 - k1) * s * s / 2.0;
    println!("closed loop (δ1 = {d1:e} m, δ2 = {d2:e} m, s = {s:e} m): total form gains (k2 − k1) s²/2 = {gain:.3e} J");

    let mut old = Walker::new(p, d1, kt_mindlin, total_form(p));
    closed_loop(&mut old, d1, d2, s, 50);
    let (w_old, bound_old) = old.excess();
    assert!(
        (w_old - gain).abs() <= bound_old,
        "total form: {w_old:e} vs {gain:e} ± {bound_old:e}"
    );

    let law = law(NormalModel::Hertz, TangentialModel::Mindlin);
    let mut inc = Walker::new(p, d1, kt_mindlin, law_eval(law, p));
    closed_loop(&mut inc, d1, d2, s, 50);
    assert!(!inc.sliding, "the loop must stay below the Coulomb limit");
    let (excess, bound) = inc.excess();
    println!("incremental: W + U = {excess:.3e} J (bound {bound:.1e} J)");
    assert!(
        gain > 1e6 * bound,
        "the bound must be able to see the total form's gain"
    );
    assert!(excess <= bound, "incremental spring created {excess:e} J > {bound:e} J");
    // The discrete path of the incremental law in closed form: W = k1 s²/2
    // (shear at δ1) − k1 s² + k2 s²/2 (back at δ2, from F = −k1 s) negated,
    // i.e. W = −(k2 − k1) s²/2, and F = (k2 − k1) s k1/k2 left after the
    // unloading scale k1/k2.
    let w = inc.work.value();
    assert!((w + gain).abs() <= bound, "W = {w:e}, expected {:e}", -gain);
    let f_left = (k2 - k1) * s * k1 / k2;
    assert!(
        (inc.force.x - f_left).abs() <= 1e-13 * f_left,
        "{} vs {f_left}",
        inc.force.x
    );
    // Unloaded to zero, the spring goes with the contact: W ≤ round-off.
    inc.normal_to(d1 / 2.0, 10);
    inc.normal_to(0.0, 1);
    let (excess, bound) = inc.excess();
    assert!(inc.work.value() <= bound && excess <= bound, "{excess:e} {bound:e}");
}

#[test]
fn closed_loop_through_the_c_abi_is_the_rust_loop() {
    let p = bead_on_wall(0.5);
    let (d1, d2, s) = LOOP;
    let mut config: dc_law_config = unsafe { std::mem::zeroed() };
    unsafe { dc_law_config_default(&mut config) };
    config.normal_model = DC_NORMAL_HERTZ;
    config.separation = DC_SEPARATION_FORCE;
    config.damping_kind = DC_DAMPING_NONE;
    config.tangential_model = DC_TANGENTIAL_MINDLIN;
    let mut handle: *mut dc_law = std::ptr::null_mut();
    let mut err: dc_error = unsafe { std::mem::zeroed() };
    assert_eq!(unsafe { dc_law_new(&config, &mut handle, &mut err) }, DC_OK);
    let mut state = ContactState::default();
    let c_eval = |c: &Contact| {
        let mut f = ContactForce::default();
        let mut e: dc_error = unsafe { std::mem::zeroed() };
        let status = unsafe { dc_law_evaluate(handle, &p, c, &mut state, &mut f, &mut e) };
        assert_eq!(status, DC_OK);
        f
    };
    let mut via_c = Walker::new(p, d1, kt_mindlin, c_eval);
    closed_loop(&mut via_c, d1, d2, s, 50);
    let (excess, bound) = via_c.excess();
    assert!(excess <= bound, "C ABI: created {excess:e} J > {bound:e} J");

    let law = Law::new(&config.to_config().unwrap()).unwrap();
    let mut via_rust = Walker::new(p, d1, kt_mindlin, law_eval(law, p));
    closed_loop(&mut via_rust, d1, d2, s, 50);
    assert_eq!(via_c.work.value(), via_rust.work.value());
    assert_eq!(via_c.force, via_rust.force);
    unsafe { dc_law_free(handle) };
}

/// xorshift64* (Vigna 2016): deterministic, no dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn steps(&mut self) -> usize {
        1 + (self.next() * 20.0) as usize
    }
}

/// A random closed path: from a fresh contact at δ0, `moves` random normal
/// and tangential moves (each in 1–20 steps), then back to u = 0 and δ0.
/// Returns (W + U, bound) at δ0 and after unloading to zero.
fn random_path<F: FnMut(&Contact) -> ContactForce>(
    rng: &mut Rng,
    pair: Pair,
    stiffness: fn(&Pair, f64) -> f64,
    eval: F,
) -> ((f64, f64), (f64, f64), bool) {
    let d0 = 10f64.powf(rng.range(-7.0, -5.0));
    let mut w = Walker::new(pair, d0, stiffness, eval);
    let mut u = Vector3::zeros();
    for _ in 0..12 {
        if rng.next() < 0.5 {
            let d = (w.delta * rng.range(-1.0, 1.0).exp()).clamp(1e-8, 5e-5);
            let n = rng.steps();
            w.normal_to(d, n);
        } else {
            let size = 0.05 * d0 * rng.next();
            let angle = rng.range(0.0, std::f64::consts::TAU);
            let du = Vector3::new(angle.cos(), angle.sin(), 0.0) * size;
            let n = rng.steps();
            w.shear_by(du, n);
            u += du;
        }
    }
    let n = rng.steps();
    w.shear_by(-u, n);
    let n = rng.steps();
    w.normal_to(d0, n);
    let closed = w.excess();
    w.normal_to(0.0, 1);
    (closed, w.excess(), w.sliding)
}

#[test]
fn random_closed_paths_create_no_energy() {
    // μ large: no slip, the spring alone.
    let p = bead_on_wall(1e6);
    let kt_linear = |_: &Pair, _: f64| 300.0;
    let mindlin = law(NormalModel::Hertz, TangentialModel::Mindlin);
    let linear = law(NormalModel::Hertz, TangentialModel::Linear { stiffness: 300.0 });
    let (mut worst, mut old_gains, mut old_worst) = (f64::NEG_INFINITY, 0, 0.0f64);
    const PATHS: u64 = 2000;
    for seed in 1..=PATHS {
        for (model, stiffness) in [(mindlin, kt_mindlin as fn(&Pair, f64) -> f64), (linear, kt_linear)] {
            let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ seed);
            let (closed, unloaded, sliding) = random_path(&mut rng, p, stiffness, law_eval(model, p));
            assert!(!sliding, "seed {seed}: the path reached the Coulomb limit");
            for (what, (excess, bound)) in [("closed", closed), ("unloaded", unloaded)] {
                assert!(
                    excess <= bound,
                    "seed {seed}, {:?}, {what}: created {excess:e} J > round-off {bound:e} J",
                    model.config().tangential
                );
                worst = worst.max(excess / bound);
            }
        }
        // The same path with the total form (same seed, same moves).
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ seed);
        let ((excess, bound), _, _) = random_path(&mut rng, p, kt_mindlin, total_form(p));
        if excess > bound {
            old_gains += 1;
            old_worst = old_worst.max(excess / bound);
        }
    }
    println!(
        "{PATHS} paths per law: largest (W + U)/bound of the incremental spring {worst:.2e}; \
         the total form created energy on {old_gains} paths, up to {old_worst:.1e} bounds"
    );
    // The check can fail: the total form fails it on many of the same paths.
    assert!(old_gains > PATHS / 10, "{old_gains}");
}

/// Hertz contact time of the bead's normal impact at `speed` (reference solver).
fn contact_time(law: Law, pair: Pair, speed: f64) -> f64 {
    let frictionless = Law::new(&LawConfig {
        tangential: TangentialModel::None,
        ..*law.config()
    })
    .unwrap();
    reference::solve(&Collision::new(frictionless, pair, speed).unwrap())
        .unwrap()
        .contact_time
}

/// The old total form with Coulomb slider (Cundall & Strack: ξ reset to the
/// capped force) for the host-scheme impacts.
fn total_form_slider(law: Law, pair: Pair) -> impl FnMut(&Contact) -> demcontact::Result<ContactForce> {
    let mut xi = Vector3::zeros();
    move |c| {
        let n = c.normal;
        let vn = c.relative_velocity.dot(&n);
        let vt = c.relative_velocity - n * vn;
        let fnorm = law.normal_force(&pair, c.overlap, -vn).max(0.0);
        xi += vt * c.dt;
        let kt = kt_mindlin(&pair, c.overlap);
        let mut ft = -xi * kt;
        let limit = pair.friction * fnorm;
        let mut flags = FLAG_ENGAGED;
        if ft.norm() > limit {
            ft *= limit / ft.norm();
            xi = -ft / kt;
            flags |= FLAG_SLIDING;
        }
        Ok(ContactForce {
            force: n * fnorm + ft,
            tangential_force: ft,
            normal_force: fnorm,
            flags,
            reserved: 0,
        })
    }
}

/// Tolerance of the host scheme's energy, relative to the impact energy:
/// (ω_max dt)²/2, ω_max = 2/dt_stable the largest frequency of the contact
/// (normal and tangential, `Law::stable_timestep`). For a linear contact
/// x'' = −ω² x⁺ the scheme (force from x_n, v_{n+1/2} = v_{n−1/2} − dt ω² x_n⁺)
/// conserves E_n = v_{n+1/2}² + ω² x_n⁺ x_{n+1}⁺ exactly while in contact
/// (E_n − E_{n−1} = (v_{n+1/2} − v_{n−1/2} + dt ω² x_n)(v_{n+1/2} + v_{n−1/2})
/// = 0), and out of contact E_n is the kinetic energy. At the step that
/// enters the contact (x_{n−1} ≤ 0 < x_n) the same algebra gives
/// E_n − E_{n−1} = ω² x_n x_{n−1}, with x_n − x_{n−1} = v dt, so
/// |ΔE| ≤ ω² (v dt)²/4; likewise at the step that leaves. Two events:
/// (ω dt)²/2 relative to v². Hertz and Mindlin stiffnesses are smaller at
/// the events than at the largest overlap, where ω_max is taken.
fn energy_tolerance(law: &Law, pair: &Pair, dt: f64) -> f64 {
    let w = 2.0 / law.stable_timestep(pair, 1.0).unwrap();
    0.5 * (w * dt).powi(2)
}

#[test]
fn elastic_oblique_impacts_create_no_energy_beyond_the_integrator_error() {
    let laws = [
        (NormalModel::Hertz, TangentialModel::Linear { stiffness: 300.0 }),
        (NormalModel::Hertz, TangentialModel::Mindlin),
        (NormalModel::Linear, TangentialModel::Linear { stiffness: 300.0 }),
        (NormalModel::Linear, TangentialModel::Mindlin),
    ];
    // ν = 0.45 is the glass bead of the ratchet case; ν = 0.22 (a glass's Poisson ratio) is
    // where the total form gains energy in these impacts (its no-slip
    // response c_out/c_in exceeds 1 for small ν).
    let materials = [(0.45, 0.3), (0.45, 3.0), (0.22, 0.3), (0.22, 3.0)];
    let levels = [200usize, 400, 800];
    // Incidence θ (tan θ = v_t/v_n) and spins ω R/v_n: in the plane of
    // incidence (y, including rolling: θ = 45°, ω_y R = v_t), out of it (x:
    // the contact-point velocity turns during the contact) and about the
    // normal (z, no coupling).
    let thetas = [0.0f64, 5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0];
    let spins_y = [-2.0, -0.5, 0.0, 0.5, 1.0, 2.0];
    let spins_x = [0.0, 1.0];
    for (normal, tangential) in laws {
        let mut excess = vec![f64::NEG_INFINITY; levels.len()];
        let mut old_excess = vec![f64::NEG_INFINITY; levels.len()];
        let mut tols = vec![0.0; levels.len()];
        for (nu, mu) in materials {
            let bead = Body::sphere(5e6, nu, 0.002, 2500.0);
            let p = Pair::from_bodies(&bead, &Body::wall(5e6, nu), mu).unwrap();
            let l = law(normal, tangential);
            let frictionless = law(normal, TangentialModel::None);
            let tc = contact_time(l, p, 1.0);
            for (i, &n) in levels.iter().enumerate() {
                let dt = tc / n as f64;
                let tol = energy_tolerance(&l, &p, dt);
                tols[i] = f64::max(tols[i], tol);
                for theta in thetas {
                    for sy in spins_y {
                        for sx in spins_x {
                            for phase in [0.0, 0.5] {
                                let vt = Vector3::new(theta.to_radians().tan(), 0.0, 0.0);
                                let spin = Vector3::new(sx, sy, 0.3) / p.effective_radius;
                                let o = Oblique::new(l, p, 1.0, vt, spin).unwrap();
                                let step = FixedStep {
                                    dt,
                                    initial_gap: phase * dt,
                                };
                                let out = oblique::solve(&o, &step).unwrap();
                                let gain = out.energy_after / out.energy_before - 1.0;
                                assert!(
                                    gain <= tol,
                                    "{normal:?}/{tangential:?}, ν {nu}, μ {mu}, dt = t_c/{n}, θ {theta}, spin \
                                     ({sx}, {sy}): energy ×(1 + {gain:e}), tolerance {tol:e}"
                                );
                                // The normal motion does not see the tangential one (fixed
                                // wall normal): the frictionless twin has the same normal
                                // velocity, so the rest of the energy change is the
                                // tangential part's, which must not be positive either.
                                let twin = oblique::solve(&Oblique { law: frictionless, ..o }, &step).unwrap();
                                assert_eq!(out.velocity.z, twin.velocity.z);
                                let tangential_gain = (out.energy_after - twin.energy_after) / out.energy_before;
                                assert!(tangential_gain <= tol, "tangential part: {tangential_gain:e} > {tol:e}");
                                excess[i] = excess[i].max(gain);
                                if tangential == TangentialModel::Mindlin && normal == NormalModel::Hertz {
                                    let old = oblique::solve_with(&o, &step, total_form_slider(l, p)).unwrap();
                                    old_excess[i] = old_excess[i].max(old.energy_after / old.energy_before - 1.0);
                                }
                            }
                        }
                    }
                }
            }
        }
        for (i, n) in levels.iter().enumerate() {
            println!(
                "{normal:?} + {tangential:?}, dt = t_c/{n}: largest energy gain {:.3e} (tolerance {:.1e}){}",
                excess[i],
                tols[i],
                if old_excess[i].is_finite() {
                    format!("; total form {:.3e}", old_excess[i])
                } else {
                    String::new()
                }
            );
        }
        // The remaining error is the integrator's: it falls with dt (at least
        // first order over the factor 4; the leapfrog's is higher).
        let (first, last) = (excess[0], excess[levels.len() - 1]);
        assert!(last <= 0.25 * first.max(0.0) + 1e-15, "{excess:?}");
        if old_excess[0].is_finite() {
            // The check can fail: the total form's gain does not fall with dt.
            let finest = levels.len() - 1;
            assert!(old_excess[finest] > tols[finest], "{old_excess:?} vs {tols:?}");
        }
    }
}

/// Ψ2 of the bead at incidence Ψ1 (no spin), host scheme at dt = t_c/n.
fn psi2(l: Law, p: Pair, psi1: f64, n: usize) -> (f64, ObliqueOutcome, f64) {
    let dt = contact_time(l, p, 1.0) / n as f64;
    let o = Oblique::at_psi(l, p, 1.0, psi1).unwrap();
    let out = oblique::solve(&o, &FixedStep { dt, initial_gap: 0.0 }).unwrap();
    (Mbf::of(&p).unwrap().psi2(&o, &out), out, dt)
}

#[test]
fn gross_sliding_range_is_the_closed_form() {
    let p = bead_on_wall(0.5);
    let l = law(NormalModel::Hertz, TangentialModel::Mindlin);
    let m = Mbf::of(&p).unwrap();
    let n = 400;
    let start = m.spring_gross_sliding_from();
    for psi1 in [start + 0.05, start + 0.5, start + 1.0, start + 3.0, 3.0 * start] {
        let (got, out, dt) = psi2(l, p, psi1, n);
        assert_eq!(
            out.sliding_steps, out.engaged_steps,
            "Ψ1 = {psi1}: not sliding throughout"
        );
        // Sliding at every step: J_t = μ J_n exactly, so Ψ2 = Ψ1 − 2χ(1 + e)
        // with the scheme's own e, up to the rounding of the ~n velocity
        // updates (ε each, relative to |c| ≤ (Ψ1 + 4χ)/κ).
        let e = out.velocity.z / 1.0;
        let round_off = 4.0 * out.engaged_steps as f64 * EPS * (psi1 + 4.0 * m.chi);
        assert!(
            (got - m.gross_sliding(psi1, e)).abs() <= round_off,
            "Ψ1 = {psi1}: {got} vs {} ± {round_off:e}",
            m.gross_sliding(psi1, e)
        );
        // Against the e = 1 closed form: 2χ |e − 1| ≤ 2χ |e² − 1|, and the
        // normal energy error |e² − 1| is within `energy_tolerance`.
        let tol = 2.0 * m.chi * energy_tolerance(&l, &p, dt) + round_off;
        assert!(
            (got - m.gross_sliding(psi1, 1.0)).abs() <= tol,
            "Ψ1 = {psi1}: {got} vs {} ± {tol:e}",
            m.gross_sliding(psi1, 1.0)
        );
    }
    // Below the spring–slider's threshold 4χ − 2/3 it sticks for a while and
    // leaves the line: the check can fail.
    let psi1 = m.gross_sliding_from() - 0.5;
    let (got, out, dt) = psi2(l, p, psi1, n);
    assert!(out.sliding_steps < out.engaged_steps);
    assert!(got - m.gross_sliding(psi1, 1.0) > 2.0 * m.chi * energy_tolerance(&l, &p, dt));
}

#[test]
fn small_angle_limit_is_the_no_slip_spring() {
    let p = bead_on_wall(0.5);
    let l = law(NormalModel::Hertz, TangentialModel::Mindlin);
    let m = Mbf::of(&p).unwrap();
    // The reference: the incremental spring's continuous no-slip limit
    // (RK4, collision::mbf); its own error from two step counts.
    let reference = mbf::spring_no_slip_ratio(m.chi, 16000).unwrap();
    let ref_error = (reference - mbf::spring_no_slip_ratio(m.chi, 8000).unwrap()).abs();
    let psi1 = 1e-3;
    let levels = [400usize, 800, 1600];
    let r: Vec<f64> = levels
        .iter()
        .map(|&n| {
            let (got, out, _) = psi2(l, p, psi1, n);
            assert_eq!(out.sliding_steps, 0, "Ψ1 = {psi1} must stick throughout");
            // no slip: the response is linear in the incidence
            let (twice, _, _) = psi2(l, p, 2.0 * psi1, n);
            assert!((twice / (2.0 * psi1) - got / psi1).abs() < 1e-9);
            got / psi1
        })
        .collect();
    // The host scheme is first order here: the spring increment of a step
    // uses k_t at the step's end (src/tangential.rs), an O(dt) error of the
    // response. With r(h) = r* + a h + b h² + O(h³) the extrapolations
    // R(h) = 2 r(h/2) − r(h) err by −b h²/2: R1 (from t_c/400) by four times
    // R2 (from t_c/800), so |R2 − r*| ≈ |R1 − R2|/3 (+ O(h³)).
    let r1 = 2.0 * r[1] - r[0];
    let r2 = 2.0 * r[2] - r[1];
    println!(
        "Ψ2/Ψ1 at Ψ1 = {psi1}: t_c/400 {:.6}, /800 {:.6}, /1600 {:.6}; extrapolated {r2:.6}; \
         no-slip spring (RK4) {reference:.6} ± {ref_error:.1e}",
        r[0], r[1], r[2]
    );
    assert!(
        (r2 - reference).abs() <= (r1 - r2).abs() + 2.0 * ref_error,
        "{r2} vs {reference}"
    );
    // first order: the error halves with dt (within 20 %)
    let (e1, e2) = (r[1] - reference, r[2] - reference);
    assert!(e1 * e2 > 0.0 && (e2 / e1 - 0.5).abs() < 0.1, "{e1:e} {e2:e}");
}

#[test]
fn mbf_no_slip_limit_is_the_shrinking_contact_superposition() {
    // Independent of the spring rows of collision::mbf: the no-slip force of
    // Mindlin & Deresiewicz for a growing then shrinking contact,
    // F(t) = −∫ 8 G* min_{[s,t]} a dξ(s), stepped directly: while loading
    // P = ∫ k_t dξ; while unloading F = −(P(s*) + k_t(t) (ξ(t) − ξ(s*))), s*
    // the loading time with a(s*) = a(t) (linear interpolation in δ).
    let chi = Mbf::of(&bead_on_wall(0.5)).unwrap().chi;
    let superposition = |steps: usize| -> f64 {
        let shear = chi * 0.75 / 7.0; // G* = χ E*/(2λ), E* = 3/4, λ = 7/2
        let dt = 3.2 / steps as f64;
        let (mut d, mut rate, mut c, mut xi, mut p) = (0.0f64, 1.0f64, 1.0f64, 0.0f64, 0.0f64);
        let mut history: Vec<(f64, f64, f64)> = Vec::new(); // (δ, ξ, P) while loading
        loop {
            d += dt * rate;
            if d <= 0.0 {
                return c;
            }
            let kt = 8.0 * shear * d.sqrt();
            xi += c * dt;
            let f = if rate > 0.0 {
                p += kt * c * dt;
                history.push((d, xi, p));
                -p
            } else {
                let j = history.partition_point(|h| h.0 <= d);
                let (xs, ps) = if j == 0 {
                    (0.0, 0.0)
                } else if j == history.len() {
                    (history[j - 1].1, history[j - 1].2)
                } else {
                    let (a, b) = (history[j - 1], history[j]);
                    let w = (d - a.0) / (b.0 - a.0);
                    (a.1 + w * (b.1 - a.1), a.2 + w * (b.2 - a.2))
                };
                -(ps + kt * (xi - xs))
            };
            rate -= dt * d * d.sqrt();
            c += dt * 3.5 * f;
        }
    };
    let s = [superposition(8000), superposition(16000)];
    let res = |e: usize, s: usize| mbf::Resolution { elements: e, steps: s };
    let t = [
        mbf::theory_no_slip_ratio(chi, &res(1000, 4000)).unwrap(),
        mbf::theory_no_slip_ratio(chi, &res(2000, 8000)).unwrap(),
    ];
    // both first order: extrapolate and compare within the last corrections
    let (se, te) = (2.0 * s[1] - s[0], 2.0 * t[1] - t[0]);
    println!("MBF no-slip Ψ2/Ψ1: superposition {s:?} -> {se:.5}; springs {t:?} -> {te:.5}");
    assert!(
        (se - te).abs() <= (s[1] - s[0]).abs() + (t[1] - t[0]).abs(),
        "{se} vs {te}"
    );
}

/// An elastic impact of two spheres i and j (host scheme: force from x_n and
/// v_{n−1/2}, then v, ω and x advanced, as `collision::oblique` for the
/// wall), with the contact point in the middle of the overlap: arms
/// r_i = −(R_i − δ/2) n and r_j = (R_j − δ/2) n, used both in the contact
/// velocity v_c = v_i + ω_i × r_i − v_j − ω_j × r_j and in the torques, so the
/// contact's power on the pair is F·v_c (docs/physics.md, "Tangential
/// spring"). The normal turns during the contact (the relative tangential
/// motion rotates the line of centres), so the spring's frame rotation runs
/// on every step. Starts touching along `n0`; returns (energy before,
/// energy after, steps in contact).
#[allow(clippy::too_many_arguments)]
fn two_sphere_impact(
    l: &Law,
    p: &Pair,
    (mi, ri, mj, rj): (f64, f64, f64, f64),
    n0: Vector3<f64>,
    vrel: Vector3<f64>,
    (wi0, wj0): (Vector3<f64>, Vector3<f64>),
    dt: f64,
) -> (f64, f64, u64) {
    let (ii, ij) = (0.4 * mi * ri * ri, 0.4 * mj * rj * rj);
    let (mut xi, mut xj) = (n0 * (ri + rj) * (1.0 - 1e-12), Vector3::zeros());
    // centre-of-mass frame
    let (mut vi, mut vj) = (vrel * (mj / (mi + mj)), -vrel * (mi / (mi + mj)));
    let (mut wi, mut wj) = (wi0, wj0);
    let energy = |vi: &Vector3<f64>, vj: &Vector3<f64>, wi: &Vector3<f64>, wj: &Vector3<f64>| {
        0.5 * (mi * vi.norm_squared() + mj * vj.norm_squared() + ii * wi.norm_squared() + ij * wj.norm_squared())
    };
    let before = energy(&vi, &vj, &wi, &wj);
    let mut state = ContactState::default();
    let mut steps = 0u64;
    loop {
        let d = xi - xj;
        let dist = d.norm();
        let delta = ri + rj - dist;
        if delta > 0.0 {
            steps += 1;
            let n = d / dist;
            let (ai, aj) = (-n * (ri - 0.5 * delta), n * (rj - 0.5 * delta));
            let vc = vi + wi.cross(&ai) - vj - wj.cross(&aj);
            let contact = Contact {
                overlap: delta,
                normal: n,
                relative_velocity: vc,
                dt,
            };
            let f = l.evaluate(p, &contact, &mut state).unwrap().force;
            vi += f * (dt / mi);
            vj -= f * (dt / mj);
            wi += ai.cross(&f) * (dt / ii);
            wj -= aj.cross(&f) * (dt / ij);
        } else if steps > 0 {
            return (before, energy(&vi, &vj, &wi, &wj), steps);
        }
        xi += vi * dt;
        xj += vj * dt;
        assert!(steps < 10_000_000, "the impact did not end");
    }
}

/// Regression: "no elastic collision, oblique or spinning, gains energy beyond
/// round-off as dt → 0, for every tangential model". Two unequal glass
/// spheres (R 2 and 3 mm), every normal model (elastic), both separation
/// criteria, no / constant / Mindlin tangential stiffness, incidence
/// θ = 0–85° in two directions of the tangent plane, spins in and out of
/// the plane of incidence and about the normal: the energy after the impact
/// exceeds the energy before by no more than the scheme's error
/// (`energy_tolerance`) plus round-off (4 ε per step), and the largest gain
/// falls at least 4× when dt falls 4× (the scheme is second order in the
/// energy). (The total form F_t = −k_t(δ) ξ gained up to 2.2 % on the wall
/// impacts above, independent of dt: the 0.44 % of docs/physics.md is that form.)
#[test]
fn elastic_two_sphere_impacts_with_spin_create_no_energy_for_every_law() {
    let (ri, rj) = (0.002, 0.003);
    let normals = [NormalModel::Hertz, NormalModel::Tsuji, NormalModel::Linear];
    let separations = [Separation::Force, Separation::Overlap];
    let tangentials = [
        TangentialModel::None,
        TangentialModel::Linear { stiffness: 300.0 },
        TangentialModel::Mindlin,
    ];
    let levels = [200usize, 400, 800];
    let thetas = [0.0f64, 10.0, 30.0, 50.0, 70.0, 85.0];
    let spins = [
        Vector3::new(0.0, 0.0, 0.0),
        Vector3::new(0.0, 2.0, 0.0),
        Vector3::new(0.0, -2.0, 0.0),
        Vector3::new(1.5, 0.0, 0.5),
        Vector3::new(-1.0, 1.0, 2.0),
    ];
    let n0 = Vector3::new(0.3, -0.4, 1.0).normalize();
    let t1 = n0.cross(&Vector3::x()).normalize();
    let t2 = n0.cross(&t1);
    for normal in normals {
        for separation in separations {
            for tangential in tangentials {
                let mut config = LawConfig::new(normal, separation, DampingSpec::None).with_tangential(tangential, 0.0);
                if normal == NormalModel::Linear {
                    config = config.with_stiffness(2e3);
                }
                let l = Law::new(&config).unwrap();
                let mut worst = vec![f64::NEG_INFINITY; levels.len()];
                for (nu, mu) in [(0.22, 0.3), (0.45, 3.0)] {
                    let (bi, bj) = (Body::sphere(5e6, nu, ri, 2500.0), Body::sphere(5e6, nu, rj, 2500.0));
                    let p = Pair::from_bodies(&bi, &bj, mu).unwrap();
                    let tc = contact_time(l, p, 1.0);
                    for (k, &n) in levels.iter().enumerate() {
                        let dt = tc / n as f64;
                        let tol = energy_tolerance(&l, &p, dt);
                        for theta in thetas {
                            for azimuth in [0.0f64, 1.0] {
                                let t = t1 * azimuth.cos() + t2 * azimuth.sin();
                                let vrel = -n0 + t * theta.to_radians().tan();
                                for s in spins {
                                    let (wi, wj) = (s / ri, s * (-0.5 / rj));
                                    let (before, after, steps) =
                                        two_sphere_impact(&l, &p, (bi.mass, ri, bj.mass, rj), n0, vrel, (wi, wj), dt);
                                    let gain = after / before - 1.0;
                                    let round_off = 4.0 * EPS * steps as f64;
                                    assert!(
                                        gain <= tol + round_off,
                                        "{normal:?}/{separation:?}/{tangential:?}, ν {nu}, μ {mu}, dt = t_c/{n}, θ \
                                         {theta}, azimuth {azimuth}, spin {s:?}: energy ×(1 + {gain:e}), tolerance \
                                         {tol:e}"
                                    );
                                    worst[k] = worst[k].max(gain);
                                }
                            }
                        }
                    }
                }
                println!(
                    "{normal:?}/{separation:?}/{tangential:?}: largest energy gain at t_c/{levels:?}: {w:?}",
                    w = worst.iter().map(|g| format!("{g:.3e}")).collect::<Vec<_>>()
                );
                let (first, last) = (worst[0], worst[levels.len() - 1]);
                assert!(last <= 0.25 * first.max(0.0) + 1e-13, "{worst:?}");
            }
        }
    }
}
