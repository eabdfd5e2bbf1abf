//! Loaded contacts in the real LIGGGHTS with `model demcontact` (force-based
//! separation without memory, docs/physics.md "Separation"): contacts that stay loaded,
//! unload and reload over many cycles, where a separation rule with memory
//! ratchets.
//!
//! - The ratchet scene (`demcontact_analysis::scene::cyclic_load_on_wall`): a glass
//!   bead pressed on a primitive wall by P (1 + 0.95 sin ωt), P = 100 m g,
//!   e = 0.1, ω = 0.5 ω0 (Tsuji) and ω0 (linear), for Tsuji and linear laws under both separation
//!   criteria. LIGGGHTS's overlap history equals the core's prediction (same
//!   leapfrog, same dt and start) cycle by cycle, and the late maximum
//!   overlap stays below 3 δ_s, which the old reference-overlap rule breaks
//!   within a few cycles (the core's run of that rule is checked too, so the
//!   bound can fail).
//! - A vibrated bed (floor mesh moved by `fix move/mesh wiggle`, periodic in
//!   x and y, gravity, friction): the mean overlap over all contacts under
//!   the force criterion stays at the level of the same deck run with the
//!   overlap criterion and does not grow from window to window.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::scene::{self, CyclicLoad, CyclicResult, Rule};
use harness::{deck, run_ok, scratch, table, vars, Host};

const YOUNG: f64 = 5e6;
const POISSON: f64 = 0.45;
const G: f64 = 9.81;

// ---------------------------------------------------------------------------
// 1. The ratchet scene

/// The glass bead of the ratchet case (docs/physics.md, "Loaded contacts").
const BEAD_RADIUS: f64 = 0.002;
const BEAD_DENSITY: f64 = 2500.0;
const BEAD_RESTITUTION: f64 = 0.1;
/// Load amplitude as a fraction of P.
const LOAD_AMPLITUDE: f64 = 0.95;
/// Cycles of the load: as many as in the core's ratchet test, tests/loaded_contacts.rs (cheap: 40,000 steps of one
/// sphere). The core's per-cycle maxima are periodic from cycle 11 on
/// (checked below), so 50 would do; the old rule grows by 0.6–0.7 δ_s per
/// cycle, is past 3 δ_s in cycle 4 and at 124–143 δ_s by the end.
const CYCLES: usize = 200;
/// Steps per period 2π/ω0 (dt = T0/200: a well resolved oscillation; the
/// comparison with the core does not depend on it).
const STEPS_PER_PERIOD: usize = 200;
/// The late maximum overlap may not exceed this multiple of δ_s.
const LATE_BOUND: f64 = 3.0;
/// Cycles over which the late maximum is taken.
const LATE_CYCLES: usize = 20;

fn bead_pair() -> Pair {
    Pair::from_bodies(
        &Body::sphere(YOUNG, POISSON, BEAD_RADIUS, BEAD_DENSITY),
        &Body::wall(YOUNG, POISSON),
        0.0,
    )
    .unwrap()
}

/// P = 100 m g [N].
fn mean_load(pair: &Pair) -> f64 {
    100.0 * pair.effective_mass * G
}

fn law_name(m: NormalModel) -> &'static str {
    match m {
        NormalModel::Linear => "linear",
        NormalModel::Hertz => "hertz",
        NormalModel::Tsuji => "tsuji",
        NormalModel::Viscoelastic => "viscoelastic",
    }
}

fn sep_name(s: Separation) -> &'static str {
    match s {
        Separation::Force => "force",
        Separation::Overlap => "overlap",
    }
}

/// One law of the ratchet scene (frictionless: the bead moves along the
/// normal only). `law linear` gets k = P/δ_s with δ_s the Hertz static
/// overlap under P, so both laws carry P at the same overlap.
struct RatchetCase {
    law: Law,
    model: NormalModel,
    separation: Separation,
    /// Linear stiffness [N/m] (law linear only).
    stiffness: f64,
    /// ω/ω0 of the load.
    frequency_ratio: f64,
}

impl RatchetCase {
    fn new(model: NormalModel, separation: Separation) -> RatchetCase {
        let pair = bead_pair();
        let p = mean_load(&pair);
        let tsuji = Law::new(&LawConfig::new(
            NormalModel::Tsuji,
            separation,
            DampingSpec::Restitution(BEAD_RESTITUTION),
        ))
        .unwrap();
        let hertz_static = scene::static_overlap(&tsuji, &pair, p).unwrap();
        let stiffness = if model == NormalModel::Linear {
            p / hertz_static
        } else {
            0.0
        };
        let mut c = LawConfig::new(model, separation, DampingSpec::Restitution(BEAD_RESTITUTION));
        if model == NormalModel::Linear {
            c = c.with_stiffness(stiffness);
        }
        RatchetCase {
            law: Law::new(&c).unwrap(),
            model,
            separation,
            stiffness,
            // the ratchet cases: where the old rule ratcheted most
            frequency_ratio: if model == NormalModel::Linear { 1.0 } else { 0.5 },
        }
    }

    /// Options of `fix wall/gran model demcontact ... primitive ... <opts>`.
    fn wall_options(&self) -> String {
        let mut s = format!("law {} separation {}", law_name(self.model), sep_name(self.separation));
        if self.model == NormalModel::Linear {
            s += &format!(" stiffness {:e}", self.stiffness);
        }
        s
    }

    fn name(&self) -> String {
        format!("{}/{}", law_name(self.model), sep_name(self.separation))
    }
}

fn cyclic_load(pair: &Pair, frequency_ratio: f64) -> CyclicLoad {
    CyclicLoad {
        mean_load: mean_load(pair),
        amplitude: LOAD_AMPLITUDE,
        frequency_ratio,
        cycles: CYCLES,
        steps_per_period: STEPS_PER_PERIOD,
    }
}

/// Steps per load cycle, as `cyclic_load_on_wall` counts them.
fn steps_per_cycle(core: &CyclicResult, load: &CyclicLoad) -> usize {
    let omega = load.frequency_ratio * core.natural_frequency;
    (2.0 * std::f64::consts::PI / omega / core.dt).round().max(1.0) as usize
}

/// LIGGGHTS's run of the scene the core ran: same dt, start (at rest at the
/// static overlap) and load. Returns the overlap of steps 1..=N, the mass
/// LIGGGHTS gave the bead and the output.
fn ratchet_in_liggghts(host: Host, case: &RatchetCase, core: &CyclicResult, tag: &str) -> (Vec<f64>, f64, String) {
    let pair = bead_pair();
    let load = cyclic_load(&pair, case.frequency_ratio);
    let spc = steps_per_cycle(core, &load);
    let dir = scratch(tag);
    let px = match host {
        Host::MpiLauncher(n) | Host::MpiPreload(n) => n,
        _ => 1,
    };
    // the load as the core applies it: F_z = -P + (-0.95 P) sin(ω t)
    let mut v = vars(&[
        ("px", px as f64),
        ("r", BEAD_RADIUS),
        ("rho", BEAD_DENSITY),
        ("young", YOUNG),
        ("poisson", POISSON),
        ("e", BEAD_RESTITUTION),
        ("z0", BEAD_RADIUS - core.static_overlap),
        ("fmean", -load.mean_load),
        ("famp", -load.amplitude * load.mean_load),
        ("omega", load.frequency_ratio * core.natural_frequency),
        ("dt", core.dt),
        ("steps", (CYCLES * spc) as f64),
    ]);
    v.push(("model", "demcontact".to_string()));
    v.push(("wallopts", case.wall_options()));
    v.push(("out", "overlap".into()));
    let (r, out) = run_ok(host, &dir, &deck("cyclic_wall.in"), &v);
    let rows = table(&dir.join("overlap"));
    let _ = std::fs::remove_dir_all(&dir);
    // one row per step, steps 1..=N (fix print at the end of each step)
    assert_eq!(rows.len(), CYCLES * spc, "{}: rows", case.name());
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0], (k + 1) as f64, "{}: step column", case.name());
    }
    (rows.iter().map(|row| row[1]).collect(), r["m1"], out)
}

fn max_per_cycle(overlaps: &[f64], spc: usize) -> Vec<f64> {
    overlaps
        .chunks(spc)
        .map(|c| c.iter().cloned().fold(f64::NEG_INFINITY, f64::max))
        .collect()
}

/// Bound on |LIGGGHTS − core| of a per-cycle maximum overlap [m]. Both run
/// the same leapfrog over the same `Law::evaluate`; what differs is
/// rounding: LIGGGHTS kicks the velocity in two half steps (the core in
/// one), takes the load's time as t = n dt (the core sums dt) and prints 15
/// digits (1e-15 δ_s). The scene is strongly damped (e = 0.1: a disturbance
/// decays by a factor 0.025 per period), so per-step rounding (1e-16) does
/// not accumulate; the core's summed time does: after N steps its error is
/// at most u dt N²/2 (u = 1.1e-16), which shifts the load, hence the
/// periodic response, by that time, and a sampled maximum by at most
/// max |δ'| times it. Twice that bound (the overlap rate taken from
/// LIGGGHTS's history) plus the printed digits: 1.6e-9 to 4.5e-9 δ_s for
/// these cases at N = 40,000 (observed differences: 3e-12 to 1.4e-11 δ_s).
fn core_agreement(overlaps: &[f64], dt: f64, static_overlap: f64) -> f64 {
    let n = overlaps.len() as f64;
    let max_rate = overlaps
        .windows(2)
        .map(|w| (w[1] - w[0]).abs() / dt)
        .fold(0.0, f64::max);
    let time_error = 0.5 * f64::EPSILON * dt * n * n / 2.0;
    2.0 * max_rate * time_error + 1e-14 * static_overlap
}

/// The ratchet scene for one law: LIGGGHTS against the core, and the bound.
/// Returns the report line.
fn check_ratchet(case: &RatchetCase, tag: &str) -> String {
    let pair = bead_pair();
    let load = cyclic_load(&pair, case.frequency_ratio);
    let core = scene::cyclic_load_on_wall(&case.law, &pair, &load, Rule::Law).unwrap();
    let ds = core.static_overlap;
    let spc = steps_per_cycle(&core, &load);
    let (overlaps, m1, _) = ratchet_in_liggghts(Host::Launcher, case, &core, tag);
    // LIGGGHTS's mass (printed to 15 digits) is the core's
    assert!(
        (m1 - pair.effective_mass).abs() <= 1e-14 * pair.effective_mass,
        "mass: LIGGGHTS {m1:e}, core {:e}",
        pair.effective_mass
    );
    let lig = max_per_cycle(&overlaps, spc);
    assert_eq!(lig.len(), core.max_overlap_per_cycle.len());
    let worst = lig
        .iter()
        .zip(&core.max_overlap_per_cycle)
        .map(|(a, b)| (a - b).abs() / ds)
        .fold(0.0, f64::max);
    let bound = core_agreement(&overlaps, core.dt, ds) / ds;
    let late_lig = lig[CYCLES - LATE_CYCLES..].iter().cloned().fold(0.0, f64::max) / ds;
    let late_core = core.late_max_ratio(LATE_CYCLES);
    // the core's maxima have settled: periodic from cycle 11 on, so the
    // bound over the last cycles holds for any longer run
    let settled = core.max_overlap_per_cycle[10..]
        .iter()
        .map(|&m| (m - core.max_overlap_per_cycle[CYCLES - 1]).abs() / ds)
        .fold(0.0, f64::max);
    let line = format!(
        "{}: δ_s {ds:.6e} m, max overlap per cycle / δ_s: cycle 1 {:.6}, late LIGGGHTS {late_lig:.6} core \
         {late_core:.6}; max |LIGGGHTS − core| over {CYCLES} cycles {worst:.1e} δ_s (bound {bound:.1e}); core's maxima from cycle \
         11 on within {settled:.1e} δ_s of the last",
        case.name(),
        lig[0] / ds,
    );
    assert!(worst <= bound, "{line}");
    assert!(late_lig <= LATE_BOUND, "{line}");
    assert!(settled <= 1e-6, "{line}");
    line
}

#[test]
fn cyclic_load_on_a_wall_does_not_ratchet() {
    let mut report = Vec::new();
    for (i, (model, separation)) in [
        (NormalModel::Tsuji, Separation::Force),
        (NormalModel::Linear, Separation::Force),
        (NormalModel::Tsuji, Separation::Overlap),
        (NormalModel::Linear, Separation::Overlap),
    ]
    .into_iter()
    .enumerate()
    {
        let case = RatchetCase::new(model, separation);
        report.push(check_ratchet(&case, &format!("ratchet{i}")));
        if separation == Separation::Force {
            // the bound can fail: the old reference-overlap rule, same scene
            let pair = bead_pair();
            let old = scene::cyclic_load_on_wall(
                &case.law,
                &pair,
                &cyclic_load(&pair, case.frequency_ratio),
                Rule::ReferenceOverlap,
            )
            .unwrap();
            let ratio = old.late_max_ratio(LATE_CYCLES);
            let first_past = old
                .max_overlap_per_cycle
                .iter()
                .position(|&m| m > LATE_BOUND * old.static_overlap)
                .map_or(0, |k| k + 1);
            report.push(format!(
                "{} with the old reference-overlap rule (core): late max {ratio:.1} δ_s, past {LATE_BOUND} δ_s \
                 in cycle {first_past}",
                case.name()
            ));
            assert!(ratio > LATE_BOUND, "{}", report.last().unwrap());
        }
    }
    eprintln!("{}", report.join("\n"));
}

/// The ratchet deck on two MPI ranks (the bead on rank 1, the wall on
/// both): the same overlap history as on one rank.
#[test]
fn cyclic_load_on_two_mpi_ranks_gives_the_same_history() {
    let case = RatchetCase::new(NormalModel::Tsuji, Separation::Force);
    let pair = bead_pair();
    let core =
        scene::cyclic_load_on_wall(&case.law, &pair, &cyclic_load(&pair, case.frequency_ratio), Rule::Law).unwrap();
    let (one, _, _) = ratchet_in_liggghts(Host::Launcher, &case, &core, "mpi1");
    let (two, _, out) = ratchet_in_liggghts(Host::MpiLauncher(2), &case, &core, "mpi2");
    assert!(out.contains("2 by 1 by 1 MPI processor grid"), "{out}");
    let worst = one.iter().zip(&two).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / core.static_overlap;
    eprintln!(
        "two ranks against one: max |Δδ| = {worst:e} δ_s over {} steps",
        one.len()
    );
    // the same arithmetic on the rank that owns the bead: identical to the
    // 15 printed digits
    assert!(worst <= 1e-14, "two ranks differ from one by {worst:e} δ_s");
}

// ---------------------------------------------------------------------------
// 2. A vibrated bed

/// Spheres of the bed (R = 2 mm, ρ = 2500 kg/m³: the bead of the ratchet).
const BED_SPHERES: usize = 300;
const BED_RESTITUTION: f64 = 0.1;
const BED_FRICTION: f64 = 0.5;
/// Floor motion: 50 Hz, Γ = A ω² / g = 2. The bed bounces with twice the
/// floor's period (period doubling) and is in flight for about 30 % of the
/// time: every contact of the bed unloads and reloads, but the bed is not
/// thrown far (its top rises by 0.5–1.5 mm).
const SHAKE_PERIOD: f64 = 0.02;
const SHAKE_GAMMA: f64 = 2.0;
/// Time steps per shaking period: dt = 25 µs, 0.099 of the Rayleigh time
/// π R sqrt(ρ/G) / (0.1631 ν + 0.8766) = 252 µs.
const STEPS_PER_SHAKE: usize = 800;
/// Samples per shaking period (every 20 steps).
const SAMPLES_PER_SHAKE: usize = 40;
/// Settling before the shaking: 0.2 s (the bed is at rest by then).
const SETTLE_STEPS: usize = 8000;
/// Shaking cycles; windows of the mean overlap: the first 10 cycles are the
/// start-up (the bed goes from rest to its periodic bouncing and compacts),
/// then an early (10–30) and a late (30–50) window.
const SHAKE_CYCLES: usize = 50;
const EARLY: (usize, usize) = (10, 30);
const LATE: (usize, usize) = (30, 50);
/// Tolerances on ratios of window means (see `vibrated_bed_does_not_ratchet`):
/// 3 standard deviations of the ratio between equivalent runs, rounded up.
const BED_LEVEL_TOLERANCE: f64 = 0.09;
const BED_GROWTH_TOLERANCE: f64 = 0.05;

/// The run of the vibrated bed deck: mean overlap / R* over all contacts
/// (sphere–sphere R* = R/2, sphere–floor R* = R) of each shaking cycle, as
/// sums (overlap / R*, contacts) so that windows weigh contacts equally.
struct BedRun {
    /// Σ δ/R* and number of contacts over the samples of each cycle.
    cycles: Vec<(f64, f64)>,
    /// Samples without a floor contact, per cycle.
    airborne: Vec<usize>,
    /// dt / Rayleigh time.
    dt_rayleigh: f64,
    /// Highest top of the bed while shaken [m].
    top: f64,
    /// Mean overlap / R* of the settled bed at rest.
    rest: f64,
}

impl BedRun {
    fn window(&self, (from, to): (usize, usize)) -> f64 {
        let (s, n) = self.cycles[from..to]
            .iter()
            .fold((0.0, 0.0), |(s, n), &(a, b)| (s + a, n + b));
        s / n
    }
}

/// Contacts of a sample from the sum and the average of their overlaps
/// (LIGGGHTS's compute reduce gives both; the average of no contacts is 0).
fn contacts(sum: f64, ave: f64) -> f64 {
    if ave > 0.0 {
        (sum / ave).round()
    } else {
        0.0
    }
}

fn vibrated_bed(separation: Separation, tag: &str) -> BedRun {
    let r = BEAD_RADIUS;
    let omega = 2.0 * std::f64::consts::PI / SHAKE_PERIOD;
    let amp = SHAKE_GAMMA * G / (omega * omega);
    let dt = SHAKE_PERIOD / STEPS_PER_SHAKE as f64;
    let every = STEPS_PER_SHAKE / SAMPLES_PER_SHAKE;
    let dir = scratch(tag);
    let mut v = vars(&[
        ("n", BED_SPHERES as f64),
        ("seed", 32452867.0),
        ("e", BED_RESTITUTION),
        ("mu", BED_FRICTION),
        ("dt", dt),
        ("settle", SETTLE_STEPS as f64),
        ("amp", amp),
        ("period", SHAKE_PERIOD),
        ("shake", (SHAKE_CYCLES * STEPS_PER_SHAKE) as f64),
        ("every", every as f64),
    ]);
    v.push(("model", "demcontact tangential history".into()));
    v.push(("opts", format!("separation {}", sep_name(separation))));
    v.push(("floor", deck("floor.stl").display().to_string()));
    v.push(("out", "bed".into()));
    let (res, out) = run_ok(Host::Launcher, &dir, &deck("vibrated_bed.in"), &v);
    let rows = table(&dir.join("bed"));
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(res["atoms"], BED_SPHERES as f64, "{out}");
    assert_eq!(rows.len(), SHAKE_CYCLES * SAMPLES_PER_SHAKE, "samples");
    let rest: Vec<f64> = out
        .lines()
        .find(|l| l.starts_with("REST "))
        .unwrap_or_else(|| panic!("no REST line:\n{out}"))
        .split_whitespace()
        .skip(1)
        .map(|w| w.parse().unwrap())
        .collect();
    assert_eq!(rest[5], BED_SPHERES as f64, "atoms lost while settling");
    let rest = (rest[1] / (r / 2.0) + rest[3] / r) / (contacts(rest[1], rest[0]) + contacts(rest[3], rest[2]));
    let mut cycles = vec![(0.0, 0.0); SHAKE_CYCLES];
    let mut airborne = vec![0; SHAKE_CYCLES];
    let mut top = 0.0f64;
    let t0 = SETTLE_STEPS as f64 * dt;
    for (k, row) in rows.iter().enumerate() {
        // columns: t, pair ave, pair sum, wall ave, wall sum, top
        assert!(row.iter().all(|x| x.is_finite()), "{row:?}");
        let expected_t = t0 + ((k + 1) * every) as f64 * dt;
        assert!((row[0] - expected_t).abs() < 1e-3 * dt, "time {} at sample {k}", row[0]);
        let c = k / SAMPLES_PER_SHAKE;
        let walls = contacts(row[4], row[3]);
        cycles[c].0 += row[2] / (r / 2.0) + row[4] / r;
        cycles[c].1 += contacts(row[2], row[1]) + walls;
        if walls == 0.0 {
            airborne[c] += 1;
        }
        top = top.max(row[5]);
    }
    let shear = YOUNG / (2.0 * (1.0 + POISSON));
    let rayleigh = std::f64::consts::PI * r * (BEAD_DENSITY / shear).sqrt() / (0.1631 * POISSON + 0.8766);
    BedRun {
        cycles,
        airborne,
        dt_rayleigh: dt / rayleigh,
        top,
        rest,
    }
}

/// The vibrated bed under the force criterion against the same deck under
/// the overlap criterion (the level), and against itself over time.
///
/// What is compared: the mean overlap / R* over all contacts of a window of
/// 20 cycles. The bed is chaotic, so a window mean is a random variable;
/// its spread between equivalent runs (other insertion seeds, i.e. other
/// packings) sets the tolerances. Measured with this deck over 8 seeds
/// (docs/liggghts.md): the force/overlap ratio of a window has a standard
/// deviation of 2.1 % (early) and 2.9 % (late), the late/early ratio of a
/// force run 1.6 %; the tolerances are 3 of these standard deviations,
/// rounded up. Both comparisons are one-sided, because that is the
/// direction of the failure:
/// - a ratchet (a contact that must be pushed deeper after each release to
///   carry the same load) raises the mean overlap from cycle to cycle;
/// - the memoryless force criterion needs *less* overlap than the overlap
///   criterion to carry the bed: over a cycle the contacts transmit the
///   weight's impulse; under the overlap criterion part of it is cancelled
///   by attractive (damping) forces, which the force criterion clips, so
///   the overlap criterion's springs must be pressed harder (measured over
///   the 8 seeds: force/overlap 0.93 ± 0.02 at e = 0.1), and the bed
///   compacts while shaken (late/early 0.965 ± 0.016).
///
/// With no ratchet and equal levels (ratios of 1) a false failure is a
/// 3-standard-deviation event.
#[test]
fn vibrated_bed_does_not_ratchet() {
    let force = vibrated_bed(Separation::Force, "bedforce");
    let overlap = vibrated_bed(Separation::Overlap, "bedoverlap");
    let mut report = Vec::new();
    for (name, run) in [("force", &force), ("overlap", &overlap)] {
        report.push(format!(
            "{name}: mean overlap / R* at rest {:.4} %, cycles 0–10 {:.4} %, {:?} {:.4} %, {:?} {:.4} %; top of the \
             bed ≤ {:.2} mm; airborne {:.0} % of the samples; dt = {:.3} Rayleigh times",
            100.0 * run.rest,
            100.0 * run.window((0, 10)),
            EARLY,
            100.0 * run.window(EARLY),
            LATE,
            100.0 * run.window(LATE),
            1e3 * run.top,
            100.0 * run.airborne[EARLY.0..].iter().sum::<usize>() as f64
                / ((SHAKE_CYCLES - EARLY.0) * SAMPLES_PER_SHAKE) as f64,
            run.dt_rayleigh,
        ));
    }
    let ratio_early = force.window(EARLY) / overlap.window(EARLY);
    let ratio_late = force.window(LATE) / overlap.window(LATE);
    let growth = force.window(LATE) / force.window(EARLY);
    report.push(format!(
        "force / overlap: early {ratio_early:.4}, late {ratio_late:.4}; force late / early {growth:.4}"
    ));
    let report = report.join("\n");
    eprintln!("{report}");
    for run in [&force, &overlap] {
        assert!(run.dt_rayleigh <= 0.1, "{report}");
        // shaken: the bed leaves the floor (Γ > 1) and lands on it again in
        // every two cycles (it bounces with twice the floor's period)
        for c in (EARLY.0..SHAKE_CYCLES).step_by(2) {
            let flight = run.airborne[c] + run.airborne[c + 1];
            assert!(
                flight > 0 && flight < 2 * SAMPLES_PER_SHAKE,
                "cycles {c}, {}: {flight} of {} samples airborne\n{report}",
                c + 1,
                2 * SAMPLES_PER_SHAKE
            );
        }
    }
    assert!(ratio_early <= 1.0 + BED_LEVEL_TOLERANCE, "{report}");
    assert!(ratio_late <= 1.0 + BED_LEVEL_TOLERANCE, "{report}");
    assert!(growth <= 1.0 + BED_GROWTH_TOLERANCE, "{report}");
}
