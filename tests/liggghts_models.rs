//! `model demcontact` with LIGGGHTS's own rolling-friction (cdt, epsd,
//! epsd2, epsd3) and cohesion (sjkr, sjkr2) models, in the real LIGGGHTS:
//! the rolling torque equals the built-in `model hertz`'s for the same normal
//! force and LIGGGHTS's formula with our normal force; a cohesive pair settles
//! at, escapes with and is pulled off at the closed forms of the cohesion
//! model added on top of our spring–dashpot; combinations that are not
//! supported stop LIGGGHTS naming them in the deck's words.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use harness::{deck, run, run_ok, scratch, table, text, vars, Host};
use std::f64::consts::PI;
use std::path::Path;

const YOUNG: f64 = 5e6;
const POISSON: f64 = 0.45;
const R: f64 = 0.005;
const RHO: f64 = 2500.0;
const G: f64 = 9.81;

fn mass() -> f64 {
    RHO * 4.0 / 3.0 * PI * R.powi(3)
}

/// E* of two bodies of the same material (sphere–sphere and sphere–wall:
/// LIGGGHTS's wall has the material of its type, here the spheres').
fn e_star() -> f64 {
    YOUNG / (2.0 * (1.0 - POISSON * POISSON))
}

// ---- rolling friction ----------------------------------------------------------

/// A sphere spinning about y at rest on the floor (tests/liggghts/rolling_wall.in):
/// rows (step, omega_y, torque_y, z).
fn rolling(dir: &Path, model: &str, name: &str, z0: f64, w0: f64, steps: f64) -> Vec<Vec<f64>> {
    let out = dir.join(format!("{name}.txt"));
    let mut v = vars(&[
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", 0.5),
        ("mur", 0.1),
        ("etar", 0.3),
        ("kr", 2.25),
        ("r", R),
        ("rho", RHO),
        ("z0", z0),
        ("w0", w0),
        ("dt", 1e-6),
        ("steps", steps),
    ]);
    v.push(("model", model.to_string()));
    v.push(("out", out.display().to_string()));
    run_ok(Host::Launcher, dir, &deck("rolling_wall.in"), &v);
    table(&out)
}

/// With coefficientFriction 0 (and, for hertz, no tangential model) the
/// rolling model gives the only torque. The
/// sphere starts at its static overlap delta_s (m g = 4/3 E* sqrt(R) delta^{3/2},
/// so the normal force of both laws is m g and stays so: the torques and
/// the spin are about y, nothing moves the sphere vertically). Then:
/// - for each of cdt, epsd, epsd2, epsd3 the torque of every step equals
///   the built-in `model hertz`'s in the same deck (both set sidata.kn to
///   the Hertz secant 4/3 E* sqrt(R delta), kt to Mindlin's
///   8 G* sqrt(R delta) and Fn to m g), to 1e-9 of the largest torque (the
///   two laws differ by roundoff in the vertical force balance, ~1e-16 m g);
/// - cdt's torque is LIGGGHTS's formula mu_r (kn delta) R = mu_r m g R
///   (docs of `rolling_friction cdt`), against the spin, from the first step,
///   and the spin falls linearly at mu_r m g R / I (I = 2/5 m R^2);
/// - epsd2's torque, once the rolling spring is fully mobilised, is its
///   limit mu_r |Fn| R with our Fn = m g.
#[test]
fn rolling_torque_equals_the_built_in_hertz_for_the_same_normal_force() {
    let dir = scratch("rolling");
    let m = mass();
    let k = 4.0 / 3.0 * e_star() * R.sqrt();
    let delta_s = (m * G / k).powf(2.0 / 3.0);
    let z0 = R - delta_s;
    let limit = 0.1 * m * G * R; // mu_r m g R
    let inertia = 0.4 * m * R * R;
    let (w0, steps) = (10.0, 4000.0);
    for model in ["cdt", "epsd", "epsd2", "epsd3"] {
        // epsd2 needs our `tangential history` (its stiffness is k_t); the
        // built-in hertz sets k_t without it. Without tangential models on
        // the hertz side: LIGGGHTS's `tangential history` adds its
        // tangential dashpot, unlimited by mu = 0, in the setup pass.
        let ours_model = if model == "epsd2" {
            format!("demcontact tangential history rolling_friction {model}")
        } else {
            format!("demcontact rolling_friction {model}")
        };
        let ours = rolling(&dir, &ours_model, &format!("{model}-demcontact"), z0, w0, steps);
        let hertz = rolling(
            &dir,
            &format!("hertz rolling_friction {model}"),
            &format!("{model}-hertz"),
            z0,
            w0,
            steps,
        );
        assert_eq!(ours.len(), steps as usize);
        assert_eq!(hertz.len(), ours.len());
        let largest = ours.iter().map(|r| r[2].abs()).fold(0.0, f64::max);
        assert!(
            largest > 0.5 * limit,
            "{model}: torque {largest} against mu_r m g R = {limit}"
        );
        for (a, b) in ours.iter().zip(&hertz) {
            assert!(
                (a[2] - b[2]).abs() <= 1e-9 * largest,
                "{model} step {}: torque {} (demcontact) against {} (hertz)",
                a[0],
                a[2],
                b[2]
            );
            assert!(
                (a[3] - z0).abs() <= 1e-9 * delta_s,
                "{model}: the sphere moved vertically: z {}",
                a[3]
            );
        }
        match model {
            "cdt" => {
                for r in &ours {
                    assert!(
                        (r[2] + limit).abs() <= 1e-9 * limit,
                        "cdt step {}: torque {}",
                        r[0],
                        r[2]
                    );
                    let w = w0 - limit / inertia * r[0] * 1e-6;
                    assert!(
                        (r[1] - w).abs() <= 1e-9 * w0,
                        "cdt step {}: omega {} against {w}",
                        r[0],
                        r[1]
                    );
                }
            }
            "epsd2" => {
                let mobilised: Vec<&Vec<f64>> = ours.iter().filter(|r| r[2].abs() >= 0.999 * limit).collect();
                assert!(mobilised.len() > ours.len() / 2, "epsd2 was not mobilised");
                for r in mobilised {
                    assert!(
                        (r[2].abs() - limit).abs() <= 1e-9 * limit,
                        "epsd2 step {}: torque {}",
                        r[0],
                        r[2]
                    );
                }
            }
            _ => {}
        }
    }
}

/// A released contact (force criterion: overlapping, F_s + F_d <= 0) carries
/// no force, and no rolling torque either: the shim gives the rolling model
/// k_n = k_t = 0 for it. A spinning sphere dropped 1 mm onto the floor
/// (e = 0.3, cdt, frictionless): in every step with overlap its torque is
/// either cdt's mu_r (k_n delta) R with the Hertz secant k_n (to 1e-9), or 0,
/// and 0 in some steps while the sphere still overlaps the floor (the
/// release before the overlap closes); with `separation overlap` the
/// contact is never released and the torque is never 0 in contact.
#[test]
fn a_released_contact_carries_no_rolling_torque() {
    let dir = scratch("released");
    let k = 4.0 / 3.0 * e_star() * R.sqrt();
    let mut released = Vec::new();
    for (sep, name) in [("force", "drop-force"), ("overlap", "drop-overlap")] {
        let out = dir.join(format!("{name}.txt"));
        let mut v = vars(&[
            ("young", YOUNG),
            ("poisson", POISSON),
            ("e", 0.3),
            ("mur", 0.1),
            ("etar", 0.0),
            ("kr", 2.25),
            ("r", R),
            ("rho", RHO),
            ("z0", R + 1e-3),
            ("w0", 10.0),
            ("dt", 1e-6),
            ("steps", 20000.0),
        ]);
        v.push(("model", "demcontact rolling_friction cdt".to_string()));
        v.push(("keywords", format!("separation {sep}")));
        v.push(("out", out.display().to_string()));
        run_ok(Host::Launcher, &dir, &deck("rolling_wall.in"), &v);
        let rows = table(&out);
        let mut touching = 0;
        let mut zero = 0;
        // a row's torque is that of the step's force pass, at the row's
        // position (velocity Verlet: drift, force, kick, then the print)
        for w in &rows {
            let delta = R - w[3];
            let torque = w[2];
            if delta <= 0.0 {
                continue;
            }
            touching += 1;
            let cdt = 0.1 * k * delta.powf(1.5) * R;
            if torque == 0.0 {
                zero += 1;
            } else {
                assert!(
                    (torque.abs() - cdt).abs() <= 1e-9 * cdt,
                    "{sep} step {}: torque {torque} against mu_r k_n delta R = {cdt}",
                    w[0]
                );
            }
        }
        assert!(
            touching > 100,
            "{sep}: the sphere did not land ({touching} steps in contact)"
        );
        released.push(zero);
    }
    assert!(released[0] > 0, "separation force: no released step");
    assert_eq!(released[1], 0, "separation overlap: a step in contact without torque");
}

// ---- cohesion --------------------------------------------------------------------

/// The cohesion models' contact area between two equal spheres of radius R
/// at overlap delta (LIGGGHTS's docs of `cohesion sjkr` / `sjkr2`): sjkr the
/// circle where the spheres intersect, pi a^2 with a^2 = R delta - delta^2/4
/// (distance 2R - delta); sjkr2 2 pi (2 R*) delta = 4 pi R* delta = 2 pi R delta.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Cohesion {
    Sjkr,
    Sjkr2,
}

impl Cohesion {
    fn name(self) -> &'static str {
        match self {
            Cohesion::Sjkr => "sjkr",
            Cohesion::Sjkr2 => "sjkr2",
        }
    }
    fn area(self, d: f64) -> f64 {
        match self {
            Cohesion::Sjkr => PI * (R * d - d * d / 4.0),
            Cohesion::Sjkr2 => 2.0 * PI * R * d,
        }
    }
    /// Integral of the area from 0 to d.
    fn area_integral(self, d: f64) -> f64 {
        match self {
            Cohesion::Sjkr => PI * (R * d * d / 2.0 - d.powi(3) / 12.0),
            Cohesion::Sjkr2 => PI * R * d * d,
        }
    }
}

/// Cohesion energy density [J/m^3]: the equilibrium overlap is about
/// 1e-5 m (sjkr2) and 2e-6 m (sjkr) with these spheres.
const KC: f64 = 2e4;

/// The Hertz spring of two of the spheres: k delta^{3/2}, k = 4/3 E* sqrt(R*).
fn spring(d: f64) -> f64 {
    4.0 / 3.0 * e_star() * (R / 2.0).sqrt() * d.max(0.0).powf(1.5)
}
fn spring_energy(d: f64) -> f64 {
    0.4 * 4.0 / 3.0 * e_star() * (R / 2.0).sqrt() * d.powf(2.5)
}

/// The net attraction of a resting contact: cohesion minus spring.
fn attraction(c: Cohesion, d: f64) -> f64 {
    KC * c.area(d) - spring(d)
}

/// The equilibrium overlap (attraction = 0, the stable root > 0), by bisection
/// to machine precision: the attraction is > 0 below it and < 0 above it.
fn equilibrium(c: Cohesion) -> f64 {
    bisect(|d| attraction(c, d), 1e-12, 1e-3)
}

/// The root of `f` in (lo, hi) with f(lo) > 0 > f(hi).
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    assert!(f(lo) > 0.0 && f(hi) < 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// The pull-off force: the largest attraction, at the overlap where
/// d/d delta (kc A - F_s) = 0 (one maximum in (0, delta_eq): kc A is concave
/// or linear, F_s convex), found by bisection on the derivative's sign.
fn pull_off(c: Cohesion) -> (f64, f64) {
    let eq = equilibrium(c);
    let h = |d: f64| 1e-7 * d;
    let slope = |d: f64| attraction(c, d + h(d)) - attraction(c, d - h(d));
    let d = bisect(slope, 1e-3 * eq, eq);
    (d, attraction(c, d))
}

struct Pair {
    rows: Vec<Vec<f64>>,
}

impl Pair {
    fn overlap(r: &[f64]) -> f64 {
        2.0 * R - (r[2] - r[1])
    }
    fn last(&self) -> &Vec<f64> {
        self.rows.last().unwrap()
    }
}

/// tests/liggghts/cohesive_pair.in.
#[allow(clippy::too_many_arguments)]
fn cohesive_pair(
    dir: &Path,
    model: &str,
    name: &str,
    e: f64,
    delta0: f64,
    v0: f64,
    pull: f64,
    nramp: f64,
    dt: f64,
    steps: f64,
    every: f64,
) -> Pair {
    let out = dir.join(format!("{name}.txt"));
    let mut v = vars(&[
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", e),
        ("kc", KC),
        ("r", R),
        ("rho", RHO),
        ("delta0", delta0),
        ("v0", v0),
        ("pull", pull),
        ("nramp", nramp),
        ("dt", dt),
        ("steps", steps),
        ("every", every),
    ]);
    v.push(("model", model.to_string()));
    v.push(("out", out.display().to_string()));
    run_ok(Host::Launcher, dir, &deck("cohesive_pair.in"), &v);
    Pair { rows: table(&out) }
}

/// From twice its equilibrium overlap, at rest, a cohesive pair (e = 0.5)
/// settles at the overlap where the spring balances the cohesion,
/// 4/3 E* sqrt(R*) delta^{3/2} = kc A(delta), for `separation force` and
/// `overlap`: within 1e-6 of delta_eq after 40 periods of the contact's
/// oscillation (e = 0.5 takes off about half the amplitude per period: the
/// rest is far below that). With `separation overlap` demcontact's law is
/// LIGGGHTS's `hertz` (docs/liggghts.md), and the two give the same
/// trajectory with the cohesion on top, to 1e-9 of the overlap at every
/// printed step: the cohesion is added as LIGGGHTS adds it to its own Hertz.
#[test]
fn a_cohesive_pair_settles_at_the_closed_form_overlap() {
    let dir = scratch("settle");
    for c in [Cohesion::Sjkr, Cohesion::Sjkr2] {
        let eq = equilibrium(c);
        let coh = c.name();
        let run =
            |model: &str, name: &str| cohesive_pair(&dir, model, name, 0.5, 2.0 * eq, 0.0, 0.0, 1.0, 2e-6, 2e5, 100.0);
        let force = run(&format!("demcontact cohesion {coh}"), &format!("{coh}-force"));
        let overlap = run(
            &format!("demcontact cohesion {coh} separation overlap"),
            &format!("{coh}-overlap"),
        );
        let hertz = run(&format!("hertz cohesion {coh}"), &format!("{coh}-hertz"));
        for (what, p) in [("force", &force), ("overlap", &overlap), ("hertz", &hertz)] {
            let d = Pair::overlap(p.last());
            assert!(
                (d - eq).abs() <= 1e-6 * eq,
                "{coh} {what}: settled at {d:e} m against the closed form {eq:e} m"
            );
        }
        for (a, b) in overlap.rows.iter().zip(&hertz.rows) {
            let (da, db) = (Pair::overlap(a), Pair::overlap(b));
            assert!(
                (da - db).abs() <= 1e-9 * eq,
                "{coh} step {}: overlap {da:e} (demcontact, separation overlap) against {db:e} (hertz)",
                a[0]
            );
        }
    }
}

/// The same run in Rust: LIGGGHTS's velocity Verlet (nve/sphere: half kick,
/// drift, force, half kick; the force of step 0 from the setup) on the two
/// spheres with the elastic Hertz spring and the cohesion of `c` in closed
/// form (e = 1: no damping force, so the force criterion never releases a
/// spring F_s >= 0). Returns the relative velocity after `steps`.
fn replica(c: Cohesion, delta0: f64, v0: f64, dt: f64, steps: usize) -> f64 {
    let m = mass();
    let (mut x1, mut x2) = (-(R - 0.5 * delta0), R - 0.5 * delta0);
    let (mut v1, mut v2) = (-0.5 * v0, 0.5 * v0);
    let force = |x1: f64, x2: f64| {
        let d = 2.0 * R - (x2 - x1);
        if d > 0.0 {
            spring(d) - KC * c.area(d)
        } else {
            0.0
        }
    };
    let mut f = force(x1, x2); // on sphere 2, along +x
    for _ in 0..steps {
        v1 -= 0.5 * dt * f / m;
        v2 += 0.5 * dt * f / m;
        x1 += dt * v1;
        x2 += dt * v2;
        f = force(x1, x2);
        v1 -= 0.5 * dt * f / m;
        v2 += 0.5 * dt * f / m;
    }
    v2 - v1
}

/// Pull-off energy. An elastic pair (e = 1) at its equilibrium overlap,
/// moving apart at v0, must do the work of adhesion
/// W = kc \int_0^{delta_eq} A - \int_0^{delta_eq} F_s = kc I_A(delta_eq) - 2/5 k delta_eq^{5/2}
/// to separate: at v0 = sqrt(2) v_c (1/2 m* v_c^2 = W, m* = m/2) it leaves
/// with v_f = sqrt(v0^2 - 2 W/m*) = v_c, at 0.9 v_c it stays in contact for
/// good. LIGGGHTS equals the replica of its step with the closed-form forces
/// to 1e-10 of v_f, and the closed form within twice the replica's
/// integration error (the replica at dt against dt/4: a second-order
/// scheme's error at dt is 16/15 of that difference).
#[test]
fn a_cohesive_pair_separates_with_the_closed_form_pull_off_energy() {
    let dir = scratch("escape");
    let m_eff = 0.5 * mass();
    let (dt, steps) = (1e-6, 20000usize);
    for c in [Cohesion::Sjkr, Cohesion::Sjkr2] {
        let eq = equilibrium(c);
        let work = KC * c.area_integral(eq) - spring_energy(eq);
        assert!(work > 0.0);
        let vc = (2.0 * work / m_eff).sqrt();
        let coh = c.name();
        let model = format!("demcontact cohesion {coh}");
        let v0 = 2f64.sqrt() * vc;
        let p = cohesive_pair(
            &dir,
            &model,
            &format!("{coh}-escape"),
            1.0,
            eq,
            v0,
            0.0,
            1.0,
            dt,
            steps as f64,
            10.0,
        );
        let last = p.last();
        let vf = last[4] - last[3];
        assert!(Pair::overlap(last) < 0.0, "{coh}: the pair did not separate");
        let here = replica(c, eq, v0, dt, steps);
        let fine = replica(c, eq, v0, dt / 4.0, 4 * steps);
        assert!(
            (vf - here).abs() <= 1e-10 * vc,
            "{coh}: LIGGGHTS {vf} against its replica {here}"
        );
        let bound = 2.0 * 16.0 / 15.0 * (here - fine).abs();
        assert!(
            bound < 1e-3 * vc,
            "{coh}: the step is too coarse to test the closed form: bound {bound:e}"
        );
        assert!(
            (vf - vc).abs() <= bound,
            "{coh}: separates at {vf} m/s against the closed form {vc} m/s (bound {bound:e})"
        );
        let held = cohesive_pair(
            &dir,
            &model,
            &format!("{coh}-held"),
            1.0,
            eq,
            0.9 * vc,
            0.0,
            1.0,
            dt,
            steps as f64,
            1.0,
        );
        for r in &held.rows {
            assert!(Pair::overlap(r) > 0.0, "{coh} at 0.9 v_c: separated at step {}", r[0]);
        }
    }
}

/// Pull-off force. A pair at rest at its equilibrium overlap (e = 0.5) is
/// pulled apart by +-F, ramped in over 40 periods of its oscillation and
/// then held: F = 0.95 f_max (f_max = the largest attraction
/// kc A(delta) - F_s(delta), at its maximum delta_m) holds, and the pair
/// settles at the overlap of the stable branch where the attraction equals
/// F (closed form, to 1e-6); F = 1.05 f_max pulls it off. The ramp is slow
/// (the response lags the load by a fraction of a percent of its amplitude)
/// and the damping strong, so 5 % on either side of f_max is decided by the
/// statics alone.
#[test]
fn a_cohesive_pair_is_pulled_off_at_the_closed_form_force() {
    let dir = scratch("pull");
    let (dt, ramp, steps) = (2e-6, 2e5, 3e5);
    for c in [Cohesion::Sjkr, Cohesion::Sjkr2] {
        let eq = equilibrium(c);
        let (dm, fmax) = pull_off(c);
        assert!(dm > 0.0 && dm < eq && fmax > 0.0);
        let coh = c.name();
        let model = format!("demcontact cohesion {coh}");
        let hold = 0.95 * fmax;
        let p = cohesive_pair(
            &dir,
            &model,
            &format!("{coh}-hold"),
            0.5,
            eq,
            0.0,
            hold,
            ramp,
            dt,
            steps,
            100.0,
        );
        for r in &p.rows {
            assert!(
                Pair::overlap(r) > 0.0,
                "{coh}: 0.95 f_max separated the pair at step {}",
                r[0]
            );
        }
        let expect = bisect(|d| attraction(c, d) - hold, dm, eq);
        let d = Pair::overlap(p.last());
        assert!(
            (d - expect).abs() <= 1e-6 * expect,
            "{coh}: held at {d:e} m against the closed form {expect:e} m"
        );
        let p = cohesive_pair(
            &dir,
            &model,
            &format!("{coh}-off"),
            0.5,
            eq,
            0.0,
            1.05 * fmax,
            ramp,
            dt,
            steps,
            100.0,
        );
        let last = p.last();
        assert!(
            Pair::overlap(last) < 0.0 && last[4] > last[3],
            "{coh}: 1.05 f_max did not pull the pair off"
        );
    }
}

// ---- combinations ------------------------------------------------------------------

/// Every model LIGGGHTS has that `model demcontact` does not combine with is
/// refused at the pair_style (and fix wall/gran) line, naming it in the
/// deck's words with the supported choices; `tangential_reduce on` is refused
/// with `tangential history` (our Coulomb limit uses our normal force).
#[test]
fn unsupported_combinations_are_refused_in_the_decks_words() {
    let dir = scratch("refused");
    let cases = [
        (
            "demcontact tangential history cohesion washino/capillary/viscous",
            "cohesion washino/capillary/viscous is not supported with model demcontact (supported: off, sjkr, sjkr2)",
        ),
        (
            "demcontact tangential history cohesion easo/capillary/viscous",
            "cohesion easo/capillary/viscous is not supported with model demcontact (supported: off, sjkr, sjkr2)",
        ),
        (
            "demcontact tangential history rolling_friction luding",
            "rolling_friction luding is not supported with model demcontact (supported: off, cdt, epsd, epsd2, epsd3)",
        ),
        (
            "demcontact tangential no_history",
            "tangential no_history is not supported with model demcontact (supported: off, history)",
        ),
        (
            "demcontact tangential history surface multicontact",
            "surface multicontact is not supported with model demcontact (supported: default)",
        ),
        (
            "demcontact rolling_friction epsd2",
            "rolling_friction epsd2 is not supported with model demcontact without 'tangential history'",
        ),
        (
            "demcontact tangential history cohesion sjkr|tangential_reduce on",
            "cohesion sjkr with tangential_reduce on is not supported with model demcontact tangential history (supported: off)",
        ),
    ];
    // "models|keywords": a wall takes its keywords after the wall's definition
    let lines = |model: &str, wall: &str| {
        let (models, keywords) = model.split_once('|').unwrap_or((model, ""));
        (
            format!("pair_style gran model {models} {keywords}"),
            format!("fix w all wall/gran model {models} primitive type 1 {wall} {keywords}"),
        )
    };
    for (k, (model, expect)) in cases.iter().enumerate() {
        let (pair_line, wall_line) = lines(model, "zplane 0.0");
        for (what, line) in [("pair", pair_line), ("wall", wall_line)] {
            let path = dir.join(format!("refused-{k}-{what}.in"));
            let pair = if what == "pair" {
                line.clone()
            } else {
                "pair_style gran model demcontact tangential history".to_string()
            };
            let wall = if what == "wall" { line } else { String::new() };
            std::fs::write(&path, refused_deck(&pair, &wall)).unwrap();
            let out = run(Host::Launcher, &dir, &path, &[]);
            let t = text(&out);
            let prefix = if what == "pair" {
                "pair_style gran"
            } else {
                "fix wall/gran"
            };
            assert_eq!(out.status.code(), Some(1), "{model} ({what}):\n{t}");
            assert!(
                t.contains(&format!("ERROR: {prefix} model demcontact: {expect}")),
                "{model} ({what}):\n{t}"
            );
            assert!(!t.contains(" id "), "{model} ({what}): internal ids in\n{t}");
        }
    }
    // every supported combination runs (pair and wall)
    for model in [
        "demcontact cohesion sjkr",
        "demcontact tangential history cohesion sjkr2 rolling_friction epsd2",
        "demcontact rolling_friction cdt",
        "demcontact cohesion sjkr2 rolling_friction epsd",
        "demcontact tangential history cohesion sjkr rolling_friction epsd3",
        "demcontact cohesion sjkr|tangential_reduce on",
    ] {
        let path = dir.join("supported.in");
        let (pair, wall) = lines(model, "zplane -0.00505");
        std::fs::write(&path, refused_deck(&pair, &wall)).unwrap();
        let out = run(Host::Launcher, &dir, &path, &[]);
        let t = text(&out);
        assert!(out.status.success() && !t.contains("ERROR"), "{model}:\n{t}");
    }
}

/// Two spheres colliding, the second resting near the floor, with every
/// property the cohesion and rolling models read.
fn refused_deck(pair: &str, wall: &str) -> String {
    // a friction only where a tangential model reads it (beside `tangential
    // off` a friction > 0 is refused, which is not what these decks test)
    let mu = if pair.contains("tangential history") || wall.contains("tangential history") {
        0.5
    } else {
        0.0
    };
    format!(
        "\
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 {mu}
fix m5 all property/global cohesionEnergyDensity peratomtypepair 1 3000
fix m6 all property/global coefficientRollingFriction peratomtypepair 1 0.1
fix m7 all property/global coefficientRollingViscousDamping peratomtypepair 1 0.1
fix m8 all property/global rollingStiffness scalar 2.25
{pair}
pair_coeff * *
timestep 1e-6
{wall}
create_atoms 1 single -0.00502 0 0 units box
create_atoms 1 single 0.00502 0 0 units box
set group all diameter 0.01 density 2500
set atom 1 vx 1.0 omegay 5.0
set atom 2 vx -1.0 vz -0.5
fix integr all nve/sphere
run 2000
"
    )
}
