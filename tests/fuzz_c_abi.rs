//! Fuzz harness of the C ABI: every function of
//! include/demcontact.h, called from Rust through its `extern "C"`
//! definition, with random, extreme and adversarial values (NaN, ±inf, ±0,
//! subnormals, ±DBL_MAX, huge and tiny physical values, random bit
//! patterns, NULL pointers, unknown enumerators), mixed with sane calls so
//! that the success paths (engaged, sliding, released contacts with
//! tangential history) are exercised as much as the refusals.
//!
//! Asserted for every call: it returns within [`BOUND`] (a watchdog thread
//! aborts the process on a hang and names the call); the status is one of
//! the header's and never `DC_INTERNAL` (a caught panic); the message is
//! NUL-terminated UTF-8, empty on `DC_OK`, and otherwise names a parameter
//! of the call (every `name = value` in it is an input of that function,
//! never an internal such as "t = NaN"); after `DC_OK` every output and the
//! state are finite and in range; after an error the outputs and the state
//! are as they were (the force of `dc_law_evaluate` zeroed, as the header
//! says); and for `dc_law_evaluate` the force invariants: F_n ≥ 0 under the
//! force criterion, |F_t| ≤ μ max(F_n, 0), F_t in the tangent plane and
//! F = F_n n + F_t to round-off. `dc_law_evaluate_batch` is compared with
//! one `dc_law_evaluate` per contact, bitwise.
//!
//! Deterministic: seed `DEMCONTACT_FUZZ_SEED` (default below), number of
//! calls `DEMCONTACT_FUZZ_CALLS` (default 1e5; `1e7` is the long mode),
//! `DEMCONTACT_FUZZ_TRACE=i` prints call i's arguments before running it.
//! The counts (calls per function, statuses, time) are printed; docs/c_abi.md
//! has them with the command.

// `!(x <= bound)` on purpose: a NaN must fail the check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod common;

use common::c_abi::{force_bits, garbage_force};
use demcontact::ffi::*;
use nalgebra::Vector3;
use std::ffi::CStr;
use std::ptr::{null, null_mut};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

const EPS: f64 = f64::EPSILON;
/// The smallest subnormal, 2^-1074: the spacing of doubles in gradual underflow.
const TINY: f64 = 5e-324;

/// Wall-clock bound of one call. The slowest functions run the reference
/// collision solver (Hertz + dashpot restitution and calibration): a few ms.
const BOUND: Duration = Duration::from_secs(5);

/// SplitMix64 (Steele, Lea & Flood 2014): a small, full-period generator.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.uniform() < p
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// 10^U(lo, hi).
    fn decades(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(self.range(lo, hi))
    }
    fn unit_vector(&mut self) -> Vector3<f64> {
        loop {
            let v = Vector3::new(self.range(-1.0, 1.0), self.range(-1.0, 1.0), self.range(-1.0, 1.0));
            let n2 = v.norm_squared();
            if n2 > 1e-4 && n2 <= 1.0 {
                return v / n2.sqrt();
            }
        }
    }
}

/// Values that break arithmetic: NaNs, infinities, signed zeros,
/// subnormals, the extremes of f64, and overflow/underflow thresholds of
/// squares and products (1.3e154 squared overflows, 1e-154 underflows).
const SPECIAL: [f64; 26] = [
    f64::NAN,
    -f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1.3e-320,
    f64::MAX,
    -f64::MAX,
    f64::EPSILON,
    1.0,
    -1.0,
    1e300,
    -1e300,
    1e-300,
    -1e-300,
    1.3e154,
    1e154,
    1e-154,
    1e-45,
    0.5,
    2.0,
];

/// A value for a parameter whose physical values are around `typical`.
fn value(r: &mut Rng, typical: f64) -> f64 {
    let u = r.uniform();
    if u < 0.55 {
        typical * r.decades(-1.0, 1.0)
    } else if u < 0.65 {
        typical * r.decades(-8.0, 8.0)
    } else if u < 0.82 {
        SPECIAL[r.below(SPECIAL.len())]
    } else if u < 0.95 {
        // any magnitude, either sign, subnormals included
        let m = r.decades(-323.0, 308.0);
        if r.chance(0.5) {
            m
        } else {
            -m
        }
    } else {
        f64::from_bits(r.next_u64())
    }
}

/// An enumerator: mostly valid (0..count), sometimes anything.
fn choice(r: &mut Rng, count: i32) -> i32 {
    if r.chance(0.93) {
        r.below(count as usize) as i32
    } else {
        [-1, count, count + 1, 100, i32::MIN, i32::MAX][r.below(6)]
    }
}

/// The functions of the header.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fun {
    Version,
    VersionNumber,
    StatusName,
    ConfigDefault,
    LawNew,
    LawFree,
    NormalisedDamping,
    PairCheck,
    PairFromSpheres,
    Evaluate,
    EvaluateBatch,
    StableTimestep,
    Calibrate,
    Restitution,
}

/// (function, name, weight in the mix of calls).
const FUNS: [(Fun, &str, u32); 14] = [
    (Fun::Version, "dc_version", 5),
    (Fun::VersionNumber, "dc_version_number", 5),
    (Fun::StatusName, "dc_status_name", 10),
    (Fun::ConfigDefault, "dc_law_config_default", 10),
    (Fun::LawNew, "dc_law_new", 40),
    (Fun::LawFree, "dc_law_free", 0), // called for every law the pool drops, and with NULL
    (Fun::NormalisedDamping, "dc_law_normalised_damping", 20),
    (Fun::PairCheck, "dc_pair_check", 60),
    (Fun::PairFromSpheres, "dc_pair_from_spheres", 60),
    (Fun::Evaluate, "dc_law_evaluate", 560),
    (Fun::EvaluateBatch, "dc_law_evaluate_batch", 80),
    (Fun::StableTimestep, "dc_law_stable_timestep", 60),
    (Fun::Calibrate, "dc_calibrate", 45),
    (Fun::Restitution, "dc_restitution", 45),
];

const STATUS_NAMES: [&str; 6] = [
    "DC_OK",
    "DC_INVALID_ARGUMENT",
    "DC_NULL_POINTER",
    "DC_NO_SOLUTION",
    "DC_UNSTABLE",
    "DC_INTERNAL",
];

const PAIR_FIELDS: [&str; 5] = [
    "effective_mass",
    "effective_radius",
    "effective_young",
    "effective_shear",
    "friction",
];

/// The parameter names a message of `f` may contain: its arguments, their
/// fields, and the config fields of a law.
fn names(f: Fun) -> Vec<&'static str> {
    let mut v: Vec<&'static str> = match f {
        Fun::LawNew => vec![
            "config",
            "law",
            "normal_model",
            "separation",
            "damping_kind",
            "tangential_model",
            "damping_value",
            "damping",
            "restitution",
            "damping_coefficient",
            "normal_stiffness",
            "reference_speed",
            "tangential_stiffness",
            "tangential_damping_ratio",
            "tangential_increment",
        ],
        Fun::NormalisedDamping => vec!["law", "damping", "damping_kind"],
        Fun::PairCheck => vec!["law", "pair"],
        Fun::PairFromSpheres => vec![
            "pair",
            "young_i",
            "poisson_i",
            "radius_i",
            "mass_i",
            "young_j",
            "poisson_j",
            "radius_j",
            "mass_j",
        ],
        Fun::Evaluate | Fun::EvaluateBatch => vec![
            "law",
            "pair",
            "contact",
            "state",
            "force",
            "overlap",
            "dt",
            "|relative_velocity|",
            "|state.tangential_force|",
            "relative_velocity[0]",
            "relative_velocity[1]",
            "relative_velocity[2]",
            "|normal|",
            "state.tangential_force",
            "state.previous_overlap_rate",
            "state.previous_normal_force",
            "state.previous_reach",
            "state.previous_slip_velocity[0]",
            "state.previous_slip_velocity[1]",
            "state.previous_slip_velocity[2]",
            "n",
            "pair_per_contact",
            "pairs",
            "contacts",
            "states",
            "forces",
        ],
        Fun::StableTimestep => vec!["law", "pair", "dt", "max_impact_speed"],
        Fun::Calibrate => vec!["damping", "normal_model", "separation", "restitution"],
        Fun::Restitution => vec!["restitution", "normal_model", "separation", "damping"],
        _ => vec![],
    };
    if matches!(
        f,
        Fun::PairCheck | Fun::PairFromSpheres | Fun::Evaluate | Fun::EvaluateBatch | Fun::StableTimestep
    ) {
        v.extend(PAIR_FIELDS);
    }
    v
}

/// A message buffer filled with 0x55, to see whether and what a call writes
/// (common::c_abi::error is empty).
fn error() -> dc_error {
    let mut e = dc_error::EMPTY;
    e.message = [0x55; DC_ERROR_MESSAGE_CAPACITY];
    e
}

/// The message, if it is NUL-terminated UTF-8 within the buffer.
fn message(e: &dc_error) -> Result<String, String> {
    let bytes: Vec<u8> = e.message.iter().map(|&c| c as u8).collect();
    let end = bytes.iter().position(|&b| b == 0).ok_or("message not NUL-terminated")?;
    String::from_utf8(bytes[..end].to_vec()).map_err(|_| "message not UTF-8".into())
}

/// The words written as `word = ` in `msg` (a truncated last one excluded).
fn assigned_names(msg: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut rest = msg;
    let mut offset = 0;
    while let Some(p) = rest.find(" = ") {
        let at = offset + p;
        let start = msg[..at].rfind([' ', '(', ',', ':']).map_or(0, |s| s + 1);
        out.push(&msg[start..at]);
        offset = at + 3;
        rest = &msg[offset..];
    }
    out
}

/// A message of function `f` names one of its parameters, and every
/// `name = ` in it is one.
fn check_names(f: Fun, msg: &str) -> Result<(), String> {
    let allowed = names(f);
    let assigned = assigned_names(msg);
    for a in &assigned {
        if !allowed.contains(a) {
            return Err(format!("message {msg:?} names {a:?}, not a parameter of {f:?}"));
        }
    }
    let null = allowed.iter().any(|n| msg.contains(&format!("{n} is a NULL pointer")));
    // a missing parameter: "normal_model linear needs normal_stiffness"
    let needs = allowed.iter().any(|n| msg.contains(&format!(" needs {n}")));
    if assigned.is_empty() && !null && !needs {
        return Err(format!("message {msg:?} names no parameter"));
    }
    Ok(())
}

#[derive(Default, Clone)]
struct Counts {
    /// Calls by status (void functions count under DC_OK).
    status: [u64; 6],
    seconds: f64,
    max_seconds: f64,
}

/// What the evaluation calls saw (to show that the success paths ran).
#[derive(Default)]
struct Paths {
    outside: u64,
    engaged: u64,
    sliding: u64,
    released: u64,
}

/// A law of the pool with the config it was built from.
struct PoolLaw {
    law: *mut dc_law,
    config: dc_law_config,
}

/// A contact in progress: its law (index into the pool), pair and state.
struct Slot {
    law: usize,
    pair: dc_pair,
    state: dc_contact_state,
}

struct Watch {
    /// call index + 1 while a call runs, else 0
    running: AtomicU64,
    /// start of the running call, µs since the harness started
    since: AtomicU64,
    done: AtomicBool,
}

struct Fuzz {
    r: Rng,
    /// Draws added after the counts of docs/c_abi.md were taken (refused
    /// `pair_per_contact` values): a stream of their own, so that `r` and
    /// every call it drives stay as they were for a given seed.
    extra: Rng,
    counts: Vec<Counts>,
    failures: Vec<String>,
    failure_count: u64,
    kinds: std::collections::BTreeMap<String, u64>,
    paths: Paths,
    laws: Vec<PoolLaw>,
    slots: Vec<Slot>,
    call: u64,
    trace: Option<u64>,
    watch: Arc<Watch>,
    epoch: Instant,
}

fn bits3(v: &Vector3<f64>) -> [u64; 3] {
    [v.x.to_bits(), v.y.to_bits(), v.z.to_bits()]
}

/// |v| without overflow or underflow of the squares.
fn norm(v: &Vector3<f64>) -> f64 {
    let m = v.amax();
    if m > 0.0 && m.is_finite() {
        m * (v / m).norm()
    } else {
        m
    }
}

fn finite3(v: &Vector3<f64>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A sane law: every model, criterion, damping kind and tangential model,
/// physical parameters. Hertz with a requested restitution is calibrated by
/// the reference solver (milliseconds), so it is drawn less often.
fn sane_config(r: &mut Rng) -> dc_law_config {
    let normal = r.below(dc_normal_model_count() as usize) as i32;
    let separation = r.below(2) as i32;
    let mut damping_kind = match r.below(4) {
        0 => DC_DAMPING_NONE,
        1 => DC_DAMPING_NORMALISED,
        2 => DC_DAMPING_RESTITUTION,
        _ => DC_DAMPING_COEFFICIENT,
    };
    if normal == DC_NORMAL_TSUJI && damping_kind == DC_DAMPING_COEFFICIENT {
        damping_kind = DC_DAMPING_RESTITUTION;
    }
    // (so is the viscoelastic model's)
    if (normal == DC_NORMAL_HERTZ || normal == DC_NORMAL_VISCOELASTIC)
        && damping_kind == DC_DAMPING_RESTITUTION
        && r.chance(0.8)
    {
        damping_kind = DC_DAMPING_NORMALISED;
    }
    let damping_value = match damping_kind {
        DC_DAMPING_NORMALISED => r.range(0.0, 1.0),
        DC_DAMPING_RESTITUTION => r.range(0.05, 1.0),
        DC_DAMPING_COEFFICIENT => r.decades(-6.0, 1.0),
        _ => 0.0,
    };
    let tangential = r.below(3) as i32;
    dc_law_config {
        normal_model: normal,
        separation,
        damping_kind,
        tangential_model: tangential,
        damping_value,
        normal_stiffness: r.decades(1.0, 7.0),
        reference_speed: r.decades(-2.0, 1.0),
        tangential_stiffness: r.decades(1.0, 7.0),
        tangential_damping_ratio: if r.chance(0.5) { 0.0 } else { r.range(0.0, 1.0) },
        contact_time: 0.0,
        tangential_restitution: 0.0,
        integration: r.below(2) as i32,
        tangential_increment: r.below(2) as i32,
    }
}

/// Anything: enumerators and values from the adversarial generators.
fn wild_config(r: &mut Rng) -> dc_law_config {
    let mut c = sane_config(r);
    if r.chance(0.3) {
        c.normal_model = choice(r, dc_normal_model_count() as i32);
    }
    if r.chance(0.3) {
        c.separation = choice(r, 2);
    }
    if r.chance(0.3) {
        c.damping_kind = choice(r, 4);
    }
    if r.chance(0.3) {
        c.tangential_model = choice(r, 3);
    }
    if r.chance(0.3) {
        c.tangential_increment = choice(r, 2);
    }
    let fields: [&mut f64; 5] = [
        &mut c.damping_value,
        &mut c.normal_stiffness,
        &mut c.reference_speed,
        &mut c.tangential_stiffness,
        &mut c.tangential_damping_ratio,
    ];
    let typical = [0.5, 1e4, 1.0, 1e4, 0.3];
    for (f, t) in fields.into_iter().zip(typical) {
        if r.chance(0.35) {
            *f = value(r, t);
        }
    }
    c
}

/// Physical spheres (E, ν, R, m): glass beads to steel balls, mm to m.
fn sane_body(r: &mut Rng) -> [f64; 4] {
    let radius = r.decades(-4.0, -0.5);
    let density = r.decades(2.5, 4.0);
    [
        r.decades(5.0, 11.0),
        r.range(-0.5, 0.5),
        radius,
        density * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3),
    ]
}

fn sane_pair(r: &mut Rng) -> dc_pair {
    let i = sane_body(r);
    let j = if r.chance(0.2) {
        [i[0], i[1], f64::INFINITY, f64::INFINITY]
    } else {
        sane_body(r)
    };
    let mut p = dc_pair {
        effective_mass: 0.0,
        effective_radius: 0.0,
        effective_young: 0.0,
        effective_shear: 0.0,
        friction: 0.0,
    };
    let mu = if r.chance(0.1) { 0.0 } else { r.range(0.0, 1.0) };
    let s = unsafe { dc_pair_from_spheres(i[0], i[1], i[2], i[3], j[0], j[1], j[2], j[3], mu, &mut p, null_mut()) };
    assert_eq!(s, DC_OK, "a sane pair was refused: {i:?} {j:?} {mu}");
    p
}

/// A pair with some fields from the adversarial generator.
fn wild_pair(r: &mut Rng) -> dc_pair {
    let mut p = sane_pair(r);
    let fields = [
        &mut p.effective_mass,
        &mut p.effective_radius,
        &mut p.effective_young,
        &mut p.effective_shear,
        &mut p.friction,
    ];
    let all = r.chance(0.2);
    for f in fields {
        if all || r.chance(0.25) {
            let t = *f;
            *f = value(r, if t > 0.0 { t } else { 0.5 });
        }
    }
    p
}

/// Tangential stiffness k_t and dashpot γ_t of a law at overlap δ
/// (header: k_t = tangential_stiffness or 8 G* sqrt(R* δ); γ_t = 2 ratio
/// sqrt(m* k_t)), for the round-off bound of the tangent-plane check.
fn kt_gamma(c: &dc_law_config, p: &dc_pair, delta: f64) -> (f64, f64) {
    let kt = match c.tangential_model {
        DC_TANGENTIAL_LINEAR => c.tangential_stiffness,
        DC_TANGENTIAL_MINDLIN => 8.0 * p.effective_shear * (p.effective_radius * delta).sqrt(),
        _ => 0.0,
    };
    let gamma = if c.tangential_damping_ratio > 0.0 {
        2.0 * c.tangential_damping_ratio * (p.effective_mass * kt).sqrt()
    } else {
        0.0
    };
    (kt.abs(), gamma.abs())
}

impl Fuzz {
    fn new(seed: u64, trace: Option<u64>, watch: Arc<Watch>) -> Fuzz {
        let mut f = Fuzz {
            r: Rng(seed),
            extra: Rng(seed ^ 0x9e37_79b9_7f4a_7c15),
            counts: vec![Counts::default(); FUNS.len()],
            failures: Vec::new(),
            failure_count: 0,
            kinds: Default::default(),
            paths: Paths::default(),
            laws: Vec::new(),
            slots: Vec::new(),
            call: 0,
            trace,
            watch,
            epoch: Instant::now(),
        };
        // A pool of sane laws of every kind, then contacts on them.
        while f.laws.len() < 24 {
            let c = sane_config(&mut f.r);
            let mut h = null_mut();
            if unsafe { dc_law_new(&c, &mut h, null_mut()) } == DC_OK {
                f.laws.push(PoolLaw { law: h, config: c });
            }
        }
        for _ in 0..64 {
            let law = f.r.below(f.laws.len());
            let pair = sane_pair(&mut f.r);
            f.slots.push(Slot {
                law,
                pair,
                state: dc_contact_state::default(),
            });
        }
        f
    }

    fn fail(&mut self, fun: Fun, what: String) {
        self.failure_count += 1;
        // The kind of failure: its first words, numbers masked.
        let head: String = what
            .split([':', '='])
            .next()
            .unwrap_or("")
            .chars()
            .take(60)
            .map(|c| if c.is_ascii_digit() { '#' } else { c })
            .collect();
        *self
            .kinds
            .entry(format!("{}: {head}", FUNS[fun as usize].1))
            .or_insert(0) += 1;
        if self.failures.len() < 40 {
            self.failures
                .push(format!("call {} ({}): {what}", self.call, FUNS[fun as usize].1));
        }
    }

    /// Runs one call under the clock and the watchdog.
    fn timed<R>(&mut self, fun: Fun, describe: impl Fn() -> String, call: impl FnOnce() -> R) -> R {
        if self.trace == Some(self.call) {
            eprintln!("call {} ({}): {}", self.call, FUNS[fun as usize].1, describe());
        }
        let start = Instant::now();
        self.watch
            .since
            .store((start - self.epoch).as_micros() as u64, Ordering::Relaxed);
        self.watch.running.store(self.call + 1, Ordering::Release);
        let out = call();
        let elapsed = start.elapsed();
        self.watch.running.store(0, Ordering::Release);
        let c = &mut self.counts[fun as usize];
        c.seconds += elapsed.as_secs_f64();
        c.max_seconds = c.max_seconds.max(elapsed.as_secs_f64());
        if elapsed > BOUND {
            let d = describe();
            self.fail(fun, format!("took {elapsed:?} (bound {BOUND:?}): {d}"));
        }
        out
    }

    /// Status and message checks common to every fallible call.
    fn check_status(
        &mut self,
        fun: Fun,
        status: dc_status,
        err: &dc_error,
        err_given: bool,
        describe: &dyn Fn() -> String,
    ) {
        if !(0..=5).contains(&status) {
            self.fail(fun, format!("status {status} is not a dc_status: {}", describe()));
            return;
        }
        self.counts[fun as usize].status[status as usize] += 1;
        if status == DC_INTERNAL {
            let m = message(err).unwrap_or_default();
            self.fail(fun, format!("DC_INTERNAL (a panic): {m:?}: {}", describe()));
        }
        if !err_given {
            return;
        }
        if fun == Fun::Evaluate && status == DC_OK {
            // The per-contact path does not write *err on DC_OK (header).
            if err.message.iter().any(|&c| c as u8 != 0x55) {
                self.fail(fun, format!("DC_OK wrote *err: {}", describe()));
            }
            return;
        }
        match message(err) {
            Err(e) => self.fail(fun, format!("{e}: {}", describe())),
            Ok(m) => {
                if status == DC_OK {
                    if !m.is_empty() {
                        self.fail(fun, format!("DC_OK with message {m:?}: {}", describe()));
                    }
                } else if let Err(e) = check_names(fun, m.strip_prefix_contact()) {
                    self.fail(fun, format!("{} {e}: {}", STATUS_NAMES[status as usize], describe()));
                }
            }
        }
    }

    fn maybe_err(&mut self) -> bool {
        !self.r.chance(0.05)
    }

    fn pick_law(&mut self) -> usize {
        self.r.below(self.laws.len())
    }

    fn run(&mut self, calls: u64) {
        let total: u32 = FUNS.iter().map(|f| f.2).sum();
        for i in 0..calls {
            self.call = i;
            let mut w = self.r.below(total as usize) as u32;
            let mut fun = Fun::Evaluate;
            for (f, _, weight) in FUNS {
                if w < weight {
                    fun = f;
                    break;
                }
                w -= weight;
            }
            match fun {
                Fun::Version => self.version(),
                Fun::VersionNumber => self.version_number(),
                Fun::StatusName => self.status_name(),
                Fun::ConfigDefault => self.config_default(),
                Fun::LawNew => self.law_new(),
                Fun::LawFree => {}
                Fun::NormalisedDamping => self.normalised_damping(),
                Fun::PairCheck => self.pair_check(),
                Fun::PairFromSpheres => self.pair_from_spheres(),
                Fun::Evaluate => self.evaluate(),
                Fun::EvaluateBatch => self.evaluate_batch(),
                Fun::StableTimestep => self.stable_timestep(),
                Fun::Calibrate => self.calibrate(),
                Fun::Restitution => self.restitution(),
            }
        }
    }

    fn version(&mut self) {
        let p = self.timed(Fun::Version, String::new, || dc_version());
        self.counts[Fun::Version as usize].status[0] += 1;
        let s = unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("");
        if s != env!("CARGO_PKG_VERSION") {
            self.fail(Fun::Version, format!("{s:?}"));
        }
    }

    fn version_number(&mut self) {
        let v = self.timed(Fun::VersionNumber, String::new, || dc_version_number());
        self.counts[Fun::VersionNumber as usize].status[0] += 1;
        let part = |s: &str| s.parse::<u32>().unwrap();
        let want = part(env!("CARGO_PKG_VERSION_MAJOR")) * 10000
            + part(env!("CARGO_PKG_VERSION_MINOR")) * 100
            + part(env!("CARGO_PKG_VERSION_PATCH"));
        if v != want {
            self.fail(Fun::VersionNumber, format!("{v} != {want}"));
        }
    }

    fn status_name(&mut self) {
        let s = if self.r.chance(0.5) {
            self.r.below(8) as i32 - 1
        } else {
            self.r.next_u64() as i32
        };
        let p = self.timed(Fun::StatusName, || format!("status {s}"), || dc_status_name(s));
        self.counts[Fun::StatusName as usize].status[0] += 1;
        let name = unsafe { CStr::from_ptr(p) }.to_str().unwrap_or("");
        let want = if (0..6).contains(&s) {
            STATUS_NAMES[s as usize]
        } else {
            "DC_UNKNOWN_STATUS"
        };
        if name != want {
            self.fail(Fun::StatusName, format!("status {s}: {name:?}"));
        }
    }

    fn config_default(&mut self) {
        self.counts[Fun::ConfigDefault as usize].status[0] += 1;
        if self.r.chance(0.1) {
            self.timed(
                Fun::ConfigDefault,
                || "NULL".into(),
                || unsafe { dc_law_config_default(null_mut()) },
            );
            return;
        }
        let mut c = wild_config(&mut self.r);
        self.timed(Fun::ConfigDefault, String::new, || unsafe {
            dc_law_config_default(&mut c)
        });
        // The header: tsuji, force separation, elastic, no friction.
        let ok = c.normal_model == DC_NORMAL_TSUJI
            && c.separation == DC_SEPARATION_FORCE
            && c.damping_kind == DC_DAMPING_NONE
            && c.tangential_model == DC_TANGENTIAL_NONE;
        let mut h = null_mut();
        let s = unsafe { dc_law_new(&c, &mut h, null_mut()) };
        unsafe { dc_law_free(h) };
        if !ok || s != DC_OK {
            self.fail(Fun::ConfigDefault, format!("default {c:?}, dc_law_new: {s}"));
        }
    }

    /// Frees a law the pool drops (and sometimes NULL).
    fn free(&mut self, law: *mut dc_law) {
        self.timed(Fun::LawFree, String::new, || unsafe { dc_law_free(law) });
        self.counts[Fun::LawFree as usize].status[0] += 1;
    }

    fn law_new(&mut self) {
        let c = if self.r.chance(0.4) {
            sane_config(&mut self.r)
        } else {
            wild_config(&mut self.r)
        };
        // Hertz with a requested restitution calibrates with the reference
        // solver; keep those to a few per mille of the calls.
        let c = if c.normal_model == DC_NORMAL_HERTZ && c.damping_kind == DC_DAMPING_RESTITUTION && self.r.chance(0.7) {
            dc_law_config {
                damping_kind: DC_DAMPING_NORMALISED,
                ..c
            }
        } else {
            c
        };
        let null_config = self.r.chance(0.02);
        let null_out = self.r.chance(0.02);
        let err_given = self.maybe_err();
        let mut h: *mut dc_law = 0x1 as *mut dc_law; // sentinel: must become NULL or a law
        let mut err = error();
        let describe = || format!("config {c:?}, NULL config {null_config}, NULL law {null_out}");
        let s = self.timed(Fun::LawNew, describe, || unsafe {
            dc_law_new(
                if null_config { null() } else { &c },
                if null_out { null_mut() } else { &mut h },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::LawNew, s, &err, err_given, &describe);
        if null_config || null_out {
            if s != DC_NULL_POINTER {
                self.fail(Fun::LawNew, format!("status {s} with a NULL pointer: {}", describe()));
            }
            if null_out {
                return;
            }
        }
        if s != DC_OK {
            if !h.is_null() {
                self.fail(Fun::LawNew, format!("error {s} but *law is not NULL: {}", describe()));
            }
            return;
        }
        if h.is_null() || h as usize == 1 {
            self.fail(Fun::LawNew, format!("DC_OK without a law: {}", describe()));
            return;
        }
        // What a law promises: a finite normalised damping ≥ 0, or none (a
        // physical coefficient).
        let mut d = f64::NAN;
        let ds = unsafe { dc_law_normalised_damping(h, &mut d, null_mut()) };
        if ds == DC_OK && !(d.is_finite() && d >= 0.0) {
            self.fail(
                Fun::LawNew,
                format!("DC_OK with normalised damping {d:e}: {}", describe()),
            );
        }
        if ds != DC_OK && c.damping_kind != DC_DAMPING_COEFFICIENT {
            self.fail(Fun::LawNew, format!("no normalised damping ({ds}): {}", describe()));
        }
        // Replace a random law of the pool; its contacts restart.
        let k = self.pick_law();
        let old = std::mem::replace(&mut self.laws[k], PoolLaw { law: h, config: c });
        for s in self.slots.iter_mut().filter(|s| s.law == k) {
            s.state = dc_contact_state::default();
        }
        self.free(old.law);
        if self.r.chance(0.05) {
            self.free(null_mut());
        }
    }

    fn normalised_damping(&mut self) {
        let k = self.pick_law();
        let law = self.laws[k].law;
        let config = self.laws[k].config;
        let null_law = self.r.chance(0.05);
        let null_out = self.r.chance(0.05);
        let err_given = self.maybe_err();
        let mut d = 1234.5;
        let mut err = error();
        let describe = || format!("law {config:?}, NULL law {null_law}, NULL damping {null_out}");
        let s = self.timed(Fun::NormalisedDamping, describe, || unsafe {
            dc_law_normalised_damping(
                if null_law { null() } else { law },
                if null_out { null_mut() } else { &mut d },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::NormalisedDamping, s, &err, err_given, &describe);
        if (null_law || null_out) && s != DC_NULL_POINTER {
            self.fail(Fun::NormalisedDamping, format!("status {s} with NULL: {}", describe()));
        }
        if s == DC_OK && !(d.is_finite() && d >= 0.0) {
            self.fail(Fun::NormalisedDamping, format!("DC_OK with {d:e}: {}", describe()));
        }
        if s != DC_OK && d != 1234.5 {
            self.fail(Fun::NormalisedDamping, format!("error {s} wrote {d:e}: {}", describe()));
        }
    }

    fn pair_check(&mut self) {
        let k = self.pick_law();
        let law = self.laws[k].law;
        let config = self.laws[k].config;
        let p = if self.r.chance(0.3) {
            sane_pair(&mut self.r)
        } else {
            wild_pair(&mut self.r)
        };
        let null_law = self.r.chance(0.03);
        let null_pair = self.r.chance(0.03);
        let err_given = self.maybe_err();
        let mut err = error();
        let describe = || format!("law {config:?}, pair {p:?}, NULL law {null_law}, NULL pair {null_pair}");
        let s = self.timed(Fun::PairCheck, describe, || unsafe {
            dc_pair_check(
                if null_law { null() } else { law },
                if null_pair { null() } else { &p },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::PairCheck, s, &err, err_given, &describe);
        if (null_law || null_pair) && s != DC_NULL_POINTER {
            self.fail(Fun::PairCheck, format!("status {s} with NULL: {}", describe()));
        }
        if !(null_law || null_pair) && s != DC_OK && s != DC_INVALID_ARGUMENT {
            self.fail(Fun::PairCheck, format!("status {s}: {}", describe()));
        }
        // Every field of a pair that passes is finite and in range, or not
        // read by the law (the header's table).
        if s == DC_OK && !(p.friction.is_finite() && p.friction >= 0.0) && config.tangential_model != DC_TANGENTIAL_NONE
        {
            self.fail(
                Fun::PairCheck,
                format!("passed friction {}: {}", p.friction, describe()),
            );
        }
    }

    fn pair_from_spheres(&mut self) {
        let mut a = [0.0; 9];
        let sane = self.r.chance(0.3);
        let i = sane_body(&mut self.r);
        let j = sane_body(&mut self.r);
        a[..4].copy_from_slice(&i);
        a[4..8].copy_from_slice(&j);
        a[8] = self.r.range(0.0, 1.0);
        if self.r.chance(0.2) {
            a[6] = f64::INFINITY;
            a[7] = f64::INFINITY;
        }
        if !sane {
            let typical = a;
            for (x, t) in a.iter_mut().zip(typical) {
                if self.r.chance(0.3) {
                    *x = value(&mut self.r, if t.is_finite() { t } else { 1.0 });
                }
            }
        }
        let null_pair = self.r.chance(0.03);
        let err_given = self.maybe_err();
        let sentinel = dc_pair {
            effective_mass: 1234.5,
            effective_radius: 2345.5,
            effective_young: 3456.5,
            effective_shear: 4567.5,
            friction: 5678.5,
        };
        let mut p = sentinel;
        let mut err = error();
        let describe = || format!("{a:?}, NULL pair {null_pair}");
        let s = self.timed(Fun::PairFromSpheres, describe, || unsafe {
            dc_pair_from_spheres(
                a[0],
                a[1],
                a[2],
                a[3],
                a[4],
                a[5],
                a[6],
                a[7],
                a[8],
                if null_pair { null_mut() } else { &mut p },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::PairFromSpheres, s, &err, err_given, &describe);
        if null_pair && s != DC_NULL_POINTER {
            self.fail(Fun::PairFromSpheres, format!("status {s} with NULL: {}", describe()));
        }
        if s != DC_OK {
            if p != sentinel {
                self.fail(Fun::PairFromSpheres, format!("error {s} wrote {p:?}: {}", describe()));
            }
            return;
        }
        let fields = [
            p.effective_mass,
            p.effective_radius,
            p.effective_young,
            p.effective_shear,
        ];
        if !(fields.iter().all(|x| x.is_finite() && *x > 0.0) && p.friction.is_finite() && p.friction >= 0.0) {
            self.fail(Fun::PairFromSpheres, format!("DC_OK with {p:?}: {}", describe()));
        }
        // "A pair from here passes dc_pair_check for every law."
        for k in 0..self.laws.len() {
            let st = unsafe { dc_pair_check(self.laws[k].law, &p, null_mut()) };
            if st != DC_OK {
                let c = self.laws[k].config;
                self.fail(
                    Fun::PairFromSpheres,
                    format!("{p:?} fails dc_pair_check ({st}) for {c:?}"),
                );
            }
        }
    }

    /// A contact for `pair`: sane kinematics (overlaps 1e-7..1e-2 R*,
    /// speeds 1e-4..10 m/s, dt 1e-9..1e-4 s, unit normal) or some fields
    /// adversarial, including normals a little off unit length.
    fn contact(&mut self, pair: &dc_pair) -> dc_contact {
        let r = &mut self.r;
        let radius = if pair.effective_radius.is_finite() && pair.effective_radius > 0.0 {
            pair.effective_radius
        } else {
            1e-3
        };
        let overlap = if r.chance(0.1) {
            -radius * r.decades(-7.0, -2.0)
        } else {
            radius * r.decades(-7.0, -2.0)
        };
        let n = r.unit_vector();
        let speed = r.decades(-4.0, 1.0);
        let mut c = dc_contact {
            overlap,
            normal: n,
            relative_velocity: r.unit_vector() * speed,
            dt: r.decades(-9.0, -4.0),
        };
        if r.chance(0.5) {
            return c;
        }
        if r.chance(0.25) {
            c.overlap = value(r, overlap.abs());
        }
        if r.chance(0.25) {
            c.dt = value(r, c.dt);
        }
        for k in 0..3 {
            if r.chance(0.12) {
                c.relative_velocity[k] = value(r, speed);
            }
        }
        if r.chance(0.1) {
            // within or just outside the accepted 5e-7 of unit length
            c.normal *= 1.0 + r.range(-1e-6, 1e-6);
        }
        if r.chance(0.05) {
            c.normal[r.below(3)] = value(r, 0.5);
        }
        c
    }

    /// A state for a slot: its own history (most often), zero, or
    /// adversarial.
    fn state(&mut self, slot: usize) -> dc_contact_state {
        let own = self.slots[slot].state;
        let u = self.r.uniform();
        if u < 0.8 {
            own
        } else if u < 0.9 {
            dc_contact_state::default()
        } else {
            let scale = own.tangential_force.norm().max(1e-6);
            let mut s = dc_contact_state {
                tangential_force: self.r.unit_vector() * scale * self.r.decades(-3.0, 3.0),
                ..own
            };
            if self.r.chance(0.5) {
                s.tangential_force[self.r.below(3)] = value(&mut self.r, scale);
            }
            // the step average's history: a hostile rate, force or reach
            if self.r.chance(0.3) {
                let rate_scale = own.previous_overlap_rate.abs().max(1e-3);
                let force_scale = own.previous_normal_force.abs().max(1e-3);
                match self.r.below(3) {
                    0 => s.previous_overlap_rate = value(&mut self.r, rate_scale),
                    1 => s.previous_normal_force = value(&mut self.r, force_scale),
                    _ => s.previous_reach = value(&mut self.r, 1.0),
                }
            }
            // the tangential dashpot's history: a hostile last slip velocity
            if self.r.chance(0.2) {
                let scale = own.previous_slip_velocity.norm().max(1e-3);
                s.previous_slip_velocity[self.r.below(3)] = value(&mut self.r, scale);
            }
            s
        }
    }

    /// Checks one dc_law_evaluate result; `start` is the state before.
    #[allow(clippy::too_many_arguments)]
    fn check_evaluation(
        &mut self,
        fun: Fun,
        config: &dc_law_config,
        p: &dc_pair,
        c: &dc_contact,
        start: &dc_contact_state,
        s: dc_status,
        state: &dc_contact_state,
        f: &dc_force,
        describe: &dyn Fn() -> String,
    ) {
        if s != DC_OK {
            if bits3(&state.tangential_force) != bits3(&start.tangential_force) {
                self.fail(fun, format!("error {s} changed the state to {state:?}: {}", describe()));
            }
            if s != DC_NULL_POINTER && force_bits(f) != force_bits(&dc_force::default()) {
                self.fail(fun, format!("error {s} left the force {f:?}: {}", describe()));
            }
            return;
        }
        let bad = |what: &str| format!("DC_OK but {what}: force {f:?}, state {state:?}: {}", describe());
        if !(finite3(&f.force) && finite3(&f.tangential_force) && f.normal_force.is_finite()) {
            return self.fail(fun, bad("a non-finite force"));
        }
        let friction = config.tangential_model != DC_TANGENTIAL_NONE;
        // A frictionless law does not read the state in contact and leaves
        // it as it was; with friction it must be finite.
        if friction && !finite3(&state.tangential_force) {
            return self.fail(fun, bad("a non-finite state"));
        }
        if f.flags & !(DC_FLAG_ENGAGED | DC_FLAG_SLIDING | DC_FLAG_RELEASED) != 0 || f.reserved != 0 {
            return self.fail(fun, bad("unknown flags"));
        }
        // The kinematics that give DC_OK are the header's: finite δ, dt > 0,
        // finite velocity, unit normal in contact.
        let v = c.relative_velocity;
        if !(c.overlap.is_finite() && c.dt.is_finite() && c.dt > 0.0 && finite3(&v)) {
            return self.fail(fun, bad("accepted kinematics outside the header's ranges"));
        }
        if !(c.overlap > 0.0) {
            self.paths.outside += 1;
            if force_bits(f) != force_bits(&dc_force::default()) || state.tangential_force != Vector3::zeros() {
                self.fail(fun, bad("out of contact, not a zero force and a fresh state"));
            }
            return;
        }
        let n = c.normal;
        let eta = (n.norm_squared() - 1.0).abs();
        if !(eta < 1e-6) {
            return self.fail(fun, bad("accepted |normal| out of 1 within 5e-7"));
        }
        let force_criterion = config.separation == DC_SEPARATION_FORCE;
        let ft = f.tangential_force;
        let fnorm = f.normal_force;
        if f.flags & DC_FLAG_RELEASED != 0 {
            self.paths.released += 1;
            if !force_criterion || fnorm != 0.0 || f.force != Vector3::zeros() || ft != Vector3::zeros() {
                self.fail(fun, bad("released with a force"));
            }
            if state.tangential_force != Vector3::zeros() {
                self.fail(fun, bad("released with a tangential spring"));
            }
            return;
        }
        if f.flags & DC_FLAG_ENGAGED == 0 {
            return self.fail(fun, bad("in contact, neither engaged nor released"));
        }
        self.paths.engaged += 1;
        if f.flags & DC_FLAG_SLIDING != 0 {
            self.paths.sliding += 1;
        }
        // F_n ≥ 0 under the force criterion (max(0, F_s + F_d)).
        if force_criterion && !(fnorm > 0.0) {
            self.fail(fun, bad("F_n <= 0 engaged under the force criterion"));
        }
        // |F_t| ≤ μ max(F_n, 0): the slider scales F_t to the limit (two
        // roundings in the scale factor, three in |F_t|).
        let mu = p.friction;
        let limit = mu * fnorm.max(0.0);
        let t = norm(&ft);
        if !friction {
            if ft != Vector3::zeros() {
                self.fail(fun, bad("a tangential force without friction"));
            }
            if bits3(&state.tangential_force) != bits3(&start.tangential_force) {
                self.fail(fun, bad("a frictionless law changed the state in contact"));
            }
        } else if !(t <= limit * (1.0 + 8.0 * EPS) + 4.0 * (TINY / limit.abs()).min(TINY.sqrt())) {
            // The second term: the slider compares |F|² with (μ F_n)², which
            // in gradual underflow (|F| < 1.5e-154) are exact only to
            // 2^-1074, so |F| is resolved to min(2^-1074/μF_n, 2^-537).
            // Below 1e-161 N a force is indistinguishable from 0 there.
            self.fail(fun, bad(&format!("|F_t| = {t:e} > mu F_n = {limit:e}")));
        }
        if !friction {
            return;
        }
        // F_t in the tangent plane: the spring is projected (n-component
        // (F·n)(1 − |n|²) plus a few roundings of |F|), the velocity too,
        // then scaled by factors ≤ 1 (unloading, slider), so
        // |F_t·n| ≤ 8 (η + 4ε)(|F_s| + |v| (k_t dt + γ_t)) with η = ||n|² − 1|.
        // Plus a few units of the subnormal spacing for results in gradual
        // underflow.
        let (kt, gamma) = kt_gamma(config, p, c.overlap);
        let rate = kt * c.dt + gamma;
        let scale = norm(&start.tangential_force) + if rate > 0.0 { norm(&v) * rate } else { 0.0 } + t;
        let along = ft.dot(&n).abs();
        let bound = 8.0 * (eta + 4.0 * EPS) * scale + 16.0 * TINY;
        if !(along <= bound) {
            self.fail(fun, bad(&format!("F_t·n = {along:e} (|F_t| = {t:e}, bound {bound:e})")));
        }
        // F = F_n n + F_t: one multiply and one add per component.
        let sum = n * fnorm + ft;
        let diff = (f.force - sum).norm();
        if !(diff <= 4.0 * EPS * (fnorm.abs() * n.norm() + t)) {
            self.fail(fun, bad(&format!("F - (F_n n + F_t) = {diff:e}")));
        }
    }

    fn evaluate(&mut self) {
        let slot = self.r.below(self.slots.len());
        // Sometimes a new pair for the slot: sane, or adversarial.
        if self.r.chance(0.05) {
            self.slots[slot].pair = if self.r.chance(0.5) {
                sane_pair(&mut self.r)
            } else {
                wild_pair(&mut self.r)
            };
            self.slots[slot].state = dc_contact_state::default();
        }
        let k = self.slots[slot].law;
        let law = self.laws[k].law;
        let config = self.laws[k].config;
        let p = self.slots[slot].pair;
        let c = self.contact(&p);
        let start = self.state(slot);
        let nulls: [bool; 5] = std::array::from_fn(|_| self.r.chance(0.01));
        let err_given = self.maybe_err();
        let mut state = start;
        let mut f = garbage_force();
        let mut err = error();
        let describe = || format!("law {config:?}, pair {p:?}, contact {c:?}, state {start:?}, NULL {nulls:?}");
        let s = self.timed(Fun::Evaluate, describe, || unsafe {
            dc_law_evaluate(
                if nulls[0] { null() } else { law },
                if nulls[1] { null() } else { &p },
                if nulls[2] { null() } else { &c },
                if nulls[3] { null_mut() } else { &mut state },
                if nulls[4] { null_mut() } else { &mut f },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::Evaluate, s, &err, err_given, &describe);
        if nulls.iter().any(|&x| x) {
            if s != DC_NULL_POINTER {
                self.fail(Fun::Evaluate, format!("status {s} with NULL: {}", describe()));
            }
        } else if s != DC_OK && s != DC_INVALID_ARGUMENT && s != DC_NO_SOLUTION {
            self.fail(Fun::Evaluate, format!("status {s}: {}", describe()));
        }
        self.check_evaluation(Fun::Evaluate, &config, &p, &c, &start, s, &state, &f, &describe);
        if s == DC_OK {
            self.slots[slot].state = state;
        }
    }

    fn evaluate_batch(&mut self) {
        let k = self.pick_law();
        let law = self.laws[k].law;
        let config = self.laws[k].config;
        let n = [0, 1, 2, 3, 5, 8][self.r.below(6)];
        let per_contact = !self.r.chance(0.3);
        // Now and then a value that is neither 0 nor 1: refused.
        let pair_per_contact: usize = if self.extra.chance(0.03) {
            [2, 3, usize::MAX][self.extra.below(3)]
        } else {
            usize::from(per_contact)
        };
        let pairs: Vec<dc_pair> = (0..if per_contact { n.max(1) } else { 1 })
            .map(|_| {
                if self.r.chance(0.8) {
                    sane_pair(&mut self.r)
                } else {
                    wild_pair(&mut self.r)
                }
            })
            .collect();
        let contacts: Vec<dc_contact> = (0..n)
            .map(|i| {
                let p = pairs[if per_contact { i } else { 0 }];
                self.contact(&p)
            })
            .collect();
        let start: Vec<dc_contact_state> = (0..n)
            .map(|_| {
                let slot = self.r.below(self.slots.len());
                self.state(slot)
            })
            .collect();
        let nulls: [bool; 5] = std::array::from_fn(|_| self.r.chance(0.02));
        let null_done = self.r.chance(0.1);
        let err_given = self.maybe_err();
        let mut states = start.clone();
        let mut forces = vec![garbage_force(); n];
        let mut done = 12345usize;
        let mut err = error();
        let describe = || {
            format!(
                "law {config:?}, n {n}, pair_per_contact {pair_per_contact}, pairs {pairs:?}, contacts {contacts:?}, states {start:?}, NULL \
                 {nulls:?}"
            )
        };
        let s = self.timed(Fun::EvaluateBatch, describe, || unsafe {
            dc_law_evaluate_batch(
                if nulls[0] { null() } else { law },
                n,
                if nulls[1] { null() } else { pairs.as_ptr() },
                pair_per_contact,
                if nulls[2] { null() } else { contacts.as_ptr() },
                if nulls[3] { null_mut() } else { states.as_mut_ptr() },
                if nulls[4] { null_mut() } else { forces.as_mut_ptr() },
                if null_done { null_mut() } else { &mut done },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::EvaluateBatch, s, &err, err_given, &describe);
        let null_needed = nulls[0] || (n > 0 && nulls.iter().any(|&x| x));
        if null_needed {
            if s != DC_NULL_POINTER {
                self.fail(Fun::EvaluateBatch, format!("status {s} with NULL: {}", describe()));
            }
            if !null_done && done != 0 {
                self.fail(Fun::EvaluateBatch, format!("NULL: n_done {done}: {}", describe()));
            }
            if states
                .iter()
                .zip(&start)
                .any(|(a, b)| bits3(&a.tangential_force) != bits3(&b.tangential_force))
            {
                self.fail(Fun::EvaluateBatch, format!("NULL: states changed: {}", describe()));
            }
            return;
        }
        if pair_per_contact > 1 && n > 0 {
            let named = !err_given || message(&err).is_ok_and(|m| m.starts_with("pair_per_contact = "));
            let untouched = states
                .iter()
                .zip(&start)
                .all(|(a, b)| bits3(&a.tangential_force) == bits3(&b.tangential_force));
            if s != DC_INVALID_ARGUMENT || !named || !untouched || (!null_done && done != 0) {
                self.fail(
                    Fun::EvaluateBatch,
                    format!(
                        "pair_per_contact refused wrongly (status {s}, n_done {done}): {}",
                        describe()
                    ),
                );
            }
            return;
        }
        // The oracle: one dc_law_evaluate per contact, stopping at the first
        // failure; the batch must give the same bits.
        let mut first_bad = None;
        let mut single_msg = String::new();
        let mut single_status = DC_OK;
        for i in 0..n {
            let p = pairs[if per_contact { i } else { 0 }];
            let mut st = start[i];
            let mut f = garbage_force();
            let mut e = error();
            let si = unsafe { dc_law_evaluate(law, &p, &contacts[i], &mut st, &mut f, &mut e) };
            if si != DC_OK {
                first_bad = Some(i);
                single_status = si;
                single_msg = message(&e).unwrap_or_default();
                if bits3(&states[i].tangential_force) != bits3(&start[i].tangential_force)
                    || force_bits(&forces[i]) != force_bits(&dc_force::default())
                {
                    self.fail(
                        Fun::EvaluateBatch,
                        format!("contact {i} refused: state or force written: {}", describe()),
                    );
                }
                break;
            }
            if bits3(&st.tangential_force) != bits3(&states[i].tangential_force)
                || force_bits(&f) != force_bits(&forces[i])
            {
                self.fail(
                    Fun::EvaluateBatch,
                    format!("contact {i} differs from dc_law_evaluate: {}", describe()),
                );
            }
            let describe_i = || format!("contact {i} of batch: {}", describe());
            self.check_evaluation(
                Fun::EvaluateBatch,
                &config,
                &p,
                &contacts[i],
                &start[i],
                DC_OK,
                &states[i],
                &forces[i],
                &describe_i,
            );
        }
        let want_done = first_bad.unwrap_or(n);
        if s != single_status {
            self.fail(
                Fun::EvaluateBatch,
                format!("status {s}, one by one {single_status}: {}", describe()),
            );
        }
        if !null_done && done != want_done {
            self.fail(
                Fun::EvaluateBatch,
                format!("n_done {done}, want {want_done}: {}", describe()),
            );
        }
        for i in want_done + 1..n {
            if bits3(&states[i].tangential_force) != bits3(&start[i].tangential_force) {
                self.fail(
                    Fun::EvaluateBatch,
                    format!("state {i} after the failure changed: {}", describe()),
                );
            }
        }
        if let (Some(i), true) = (first_bad, err_given) {
            let m = message(&err).unwrap_or_default();
            let want = format!("contact {i}: {single_msg}");
            // the batch message is the single one behind "contact i: ",
            // truncated to the same buffer
            if !want.starts_with(&m) || m.is_empty() {
                self.fail(
                    Fun::EvaluateBatch,
                    format!("message {m:?}, want {want:?}: {}", describe()),
                );
            }
        }
    }

    fn stable_timestep(&mut self) {
        let k = self.pick_law();
        let law = self.laws[k].law;
        let config = self.laws[k].config;
        let p = if self.r.chance(0.5) {
            sane_pair(&mut self.r)
        } else {
            wild_pair(&mut self.r)
        };
        let v = value(&mut self.r, 1.0);
        let nulls: [bool; 3] = std::array::from_fn(|_| self.r.chance(0.03));
        let err_given = self.maybe_err();
        let mut dt = 1234.5;
        let mut err = error();
        let describe = || format!("law {config:?}, pair {p:?}, max_impact_speed {v:e}, NULL {nulls:?}");
        let s = self.timed(Fun::StableTimestep, describe, || unsafe {
            dc_law_stable_timestep(
                if nulls[0] { null() } else { law },
                if nulls[1] { null() } else { &p },
                v,
                if nulls[2] { null_mut() } else { &mut dt },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::StableTimestep, s, &err, err_given, &describe);
        if nulls.iter().any(|&x| x) && s != DC_NULL_POINTER {
            self.fail(Fun::StableTimestep, format!("status {s} with NULL: {}", describe()));
        }
        if s == DC_OK {
            if !(dt.is_finite() && dt > 0.0) {
                self.fail(Fun::StableTimestep, format!("DC_OK with dt = {dt:e}: {}", describe()));
            }
            if unsafe { dc_pair_check(law, &p, null_mut()) } != DC_OK {
                self.fail(
                    Fun::StableTimestep,
                    format!("DC_OK for a pair dc_pair_check refuses: {}", describe()),
                );
            }
        } else if dt != 1234.5 {
            self.fail(
                Fun::StableTimestep,
                format!("error {s} wrote dt = {dt:e}: {}", describe()),
            );
        }
    }

    /// The model of a calibration call: Hertz runs the reference solver, so
    /// it is drawn for one call in 30.
    fn solver_model(&mut self) -> i32 {
        if self.r.chance(0.03) {
            DC_NORMAL_HERTZ
        } else if self.r.chance(0.95) {
            [DC_NORMAL_LINEAR, DC_NORMAL_TSUJI][self.r.below(2)]
        } else {
            choice(&mut self.r, dc_normal_model_count() as i32)
        }
    }

    fn calibrate(&mut self) {
        let model = self.solver_model();
        let sep = choice(&mut self.r, 2);
        let e = if self.r.chance(0.5) {
            self.r.uniform()
        } else {
            value(&mut self.r, 0.5)
        };
        let null_out = self.r.chance(0.03);
        let err_given = self.maybe_err();
        let mut d = 1234.5;
        let mut err = error();
        let describe = || format!("model {model}, separation {sep}, restitution {e:e}, NULL {null_out}");
        let s = self.timed(Fun::Calibrate, describe, || unsafe {
            dc_calibrate(
                model,
                sep,
                e,
                if null_out { null_mut() } else { &mut d },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::Calibrate, s, &err, err_given, &describe);
        if null_out && s != DC_NULL_POINTER {
            self.fail(Fun::Calibrate, format!("status {s} with NULL: {}", describe()));
        }
        if s == DC_OK {
            if !(d.is_finite() && d >= 0.0) {
                self.fail(Fun::Calibrate, format!("DC_OK with damping {d:e}: {}", describe()));
            }
            if !(e > 0.0 && e <= 1.0) {
                self.fail(Fun::Calibrate, format!("DC_OK for restitution {e:e}: {}", describe()));
            }
        } else if d != 1234.5 {
            self.fail(Fun::Calibrate, format!("error {s} wrote {d:e}: {}", describe()));
        }
    }

    fn restitution(&mut self) {
        let model = self.solver_model();
        let sep = choice(&mut self.r, 2);
        let d = if self.r.chance(0.5) {
            self.r.range(0.0, 3.0)
        } else {
            value(&mut self.r, 0.5)
        };
        let null_out = self.r.chance(0.03);
        let err_given = self.maybe_err();
        let mut e = 1234.5;
        let mut err = error();
        let describe = || format!("model {model}, separation {sep}, damping {d:e}, NULL {null_out}");
        let s = self.timed(Fun::Restitution, describe, || unsafe {
            dc_restitution(
                model,
                sep,
                d,
                if null_out { null_mut() } else { &mut e },
                if err_given { &mut err } else { null_mut() },
            )
        });
        self.check_status(Fun::Restitution, s, &err, err_given, &describe);
        if null_out && s != DC_NULL_POINTER {
            self.fail(Fun::Restitution, format!("status {s} with NULL: {}", describe()));
        }
        if s == DC_OK {
            if !(e.is_finite() && (0.0..=1.0).contains(&e)) {
                self.fail(Fun::Restitution, format!("DC_OK with e = {e:e}: {}", describe()));
            }
        } else if e != 1234.5 {
            self.fail(Fun::Restitution, format!("error {s} wrote {e:e}: {}", describe()));
        }
    }

    fn report(&self, calls: u64, seconds: f64) -> String {
        let mut out = format!(
            "{calls} calls in {seconds:.2} s (seed {:#x})\n\n| function | calls | DC_OK | INVALID_ARGUMENT | NULL_POINTER | \
             NO_SOLUTION | UNSTABLE | INTERNAL | mean µs | max µs |\n|---|---|---|---|---|---|---|---|---|---|\n",
            seed()
        );
        for (i, (_, name, _)) in FUNS.iter().enumerate() {
            let c = &self.counts[i];
            let n: u64 = c.status.iter().sum();
            out += &format!(
                "| {name} | {n} | {} | {} | {} | {} | {} | {} | {:.2} | {:.0} |\n",
                c.status[0],
                c.status[1],
                c.status[2],
                c.status[3],
                c.status[4],
                c.status[5],
                if n > 0 { c.seconds / n as f64 * 1e6 } else { 0.0 },
                c.max_seconds * 1e6
            );
        }
        let p = &self.paths;
        out += &format!(
            "\nevaluations with DC_OK: {} out of contact, {} engaged ({} sliding), {} force-released\n",
            p.outside, p.engaged, p.sliding, p.released
        );
        out
    }
}

trait StripContact {
    fn strip_prefix_contact(&self) -> &str;
}

impl StripContact for String {
    /// A batch message "contact k: ..." without its prefix.
    fn strip_prefix_contact(&self) -> &str {
        if let Some(rest) = self.strip_prefix("contact ") {
            if let Some(p) = rest.find(": ") {
                if rest[..p].chars().all(|c| c.is_ascii_digit()) {
                    return &rest[p + 2..];
                }
            }
        }
        self
    }
}

impl Drop for Fuzz {
    fn drop(&mut self) {
        for l in &self.laws {
            unsafe { dc_law_free(l.law) };
        }
    }
}

fn env_number(name: &str) -> Option<u64> {
    std::env::var(name).ok().map(|s| {
        let s = s.trim();
        s.parse::<u64>()
            .ok()
            .or_else(|| s.parse::<f64>().ok().map(|x| x as u64))
            .or_else(|| u64::from_str_radix(s.trim_start_matches("0x"), 16).ok())
            .unwrap_or_else(|| panic!("{name} = {s:?} is not a number"))
    })
}

fn seed() -> u64 {
    env_number("DEMCONTACT_FUZZ_SEED").unwrap_or(0x13dc_f022)
}

#[test]
fn every_c_abi_function_survives_adversarial_calls() {
    let calls = env_number("DEMCONTACT_FUZZ_CALLS").unwrap_or(100_000);
    let watch = Arc::new(Watch {
        running: AtomicU64::new(0),
        since: AtomicU64::new(0),
        done: AtomicBool::new(false),
    });
    let mut fuzz = Fuzz::new(seed(), env_number("DEMCONTACT_FUZZ_TRACE"), watch.clone());
    let epoch = fuzz.epoch;
    let dog = {
        let watch = watch.clone();
        std::thread::spawn(move || {
            while !watch.done.load(Ordering::Acquire) {
                std::thread::sleep(Duration::from_millis(50));
                let call = watch.running.load(Ordering::Acquire);
                let since = Duration::from_micros(watch.since.load(Ordering::Relaxed));
                if call != 0 && epoch.elapsed().saturating_sub(since) > 2 * BOUND {
                    eprintln!(
                        "fuzz: call {} has not returned after {:?}: a hang. Rerun with DEMCONTACT_FUZZ_TRACE={} \
                         (and the same seed and count) for its arguments.",
                        call - 1,
                        2 * BOUND,
                        call - 1
                    );
                    std::process::abort();
                }
            }
        })
    };
    let t = Instant::now();
    fuzz.run(calls);
    let seconds = t.elapsed().as_secs_f64();
    watch.done.store(true, Ordering::Release);
    dog.join().unwrap();
    println!("{}", fuzz.report(calls, seconds));
    let kinds: Vec<String> = fuzz.kinds.iter().map(|(k, n)| format!("{n:8} {k}")).collect();
    assert!(
        fuzz.failures.is_empty(),
        "{} failed checks, by kind:\n{}\nthe first ones:\n{}",
        fuzz.failure_count,
        kinds.join("\n"),
        fuzz.failures.join("\n")
    );
    // The mix reaches the success paths, not only the refusals.
    let p = &fuzz.paths;
    assert!(p.engaged > calls / 20 && p.sliding > calls / 200 && p.released > calls / 1000 && p.outside > 0);
}
