//! Stiff and extreme cases: a table of collisions over many decades of
//! stiffness, mass, speed and damping, each solved by the reference solver
//! and by the host scheme, and checked.
//!
//! Every row either carries finite results that were checked, or a clear
//! error. Checks per row:
//! - reference e against the expected value: the requested e (damping from
//!   a restitution, calibrated for model and criterion) or the closed form
//!   (linear: docs/physics.md; Tsuji: e_linear(α/√5); Hertz + dashpot: the
//!   solver's own e(b), so only the sticking/monotonicity is checked);
//! - host scheme (leapfrog, [`crate::collision::fixed_step::solve`]) at
//!   dt = min(0.01 t_c, 0.01 t0, 0.5 dt_stable): |e − e_ref| ≤ 0.01 (the
//!   O(dt) error bound of the scheme at that step, see [`crate::accuracy`];
//!   a pair that barely separates, e_ref < 0.01, may stick in the host scheme);
//! - independent cross-check of the reference by the fourth-order RK4
//!   alternative ([`crate::collision::rk4`]) at dt/t0 ≤ 0.005:
//!   |e_rk4 − e_ref| ≤ 1e-7 + 1e-5 e (its O(dt⁴) error is ~1e-10 there), and
//!   the same sticking verdict;
//! - the host scheme at 1.5 dt_stable must be refused with `Error::Unstable`;
//! - every number finite (contact time ∞ only for a sticking pair).
//!
//! Invalid inputs (e = 0, negative stiffness, NaN speed, ...) are in the
//! table as rows that must be rejected with an error naming the parameter.

// Negated comparisons are deliberate: NaN must fail every check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::collision::fixed_step::{self, FixedStep};
use crate::collision::{reference, Collision, Model};
use demcontact::error::{Error, Result};
use demcontact::law::{DampingSpec, Law, LawConfig, NormalModel, Separation};
use demcontact::pair::{Body, Pair};
use serde::Serialize;

/// How a case specifies the damping.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(tag = "kind", content = "value", rename_all = "lowercase")]
pub enum DampingCase {
    /// Requested coefficient of restitution e.
    Restitution(f64),
    /// Normalised damping (a, α or b at the reference speed).
    Normalised(f64),
}

/// One extreme case (SI). Body i is a sphere; body j is a sphere of the same
/// material and radius whose mass is `mass_ratio` times body i's (density
/// scaled), or a wall when `mass_ratio` is infinite.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Case {
    pub label: String,
    pub model: &'static str,
    pub separation: Separation,
    pub young: f64,
    pub poisson: f64,
    pub radius: f64,
    pub density: f64,
    pub mass_ratio: f64,
    /// Linear spring stiffness k \[N/m\] (linear model only).
    pub stiffness: f64,
    pub impact_speed: f64,
    pub damping: DampingCase,
    /// The case is invalid on purpose and must be rejected.
    pub must_fail: bool,
}

/// Results of one solver on a case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Solved {
    pub restitution: f64,
    pub separated: bool,
    pub contact_time: f64,
    pub peak_force: f64,
    pub max_overlap: f64,
    pub steps: u64,
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    pub case: Case,
    /// m* \[kg\], spring constant (N/m or N/m^{3/2}), t0 \[s\].
    pub effective_mass: f64,
    pub spring_constant: f64,
    pub time_scale: f64,
    /// Dimensionless damping at this impact speed (a, b or α).
    pub normalised_damping: f64,
    /// Stability limit of the host scheme \[s\].
    pub stable_dt: f64,
    pub reference: Option<Solved>,
    /// Expected e (requested or closed form), if known independently.
    pub expected_restitution: Option<f64>,
    /// |e_ref − e_expected|.
    pub reference_error: Option<f64>,
    /// Host-scheme step \[s\] and result.
    pub verlet_dt: f64,
    pub verlet: Option<Solved>,
    /// |e_verlet − e_ref|.
    pub verlet_error: Option<f64>,
    /// Independent cross-check: the fourth-order RK4 alternative at
    /// dt/t0 = min(0.005, 0.005 t_c/t0, limit/4); |e_rk4 − e_ref|.
    pub rk4_dt: f64,
    pub rk4_error: Option<f64>,
    /// Largest overlap / R* (Hertz theory needs ≪ 1; reported, not checked).
    pub overlap_over_radius: f64,
    /// The step 1.5 dt_stable was refused as unstable.
    pub unstable_detected: bool,
    /// "ok", or the error message (for a `must_fail` case: the rejection).
    pub status: String,
    /// All checks passed (for a `must_fail` case: it was rejected).
    pub ok: bool,
}

fn solved(o: &crate::collision::Outcome) -> Solved {
    Solved {
        restitution: o.restitution,
        separated: o.separated,
        contact_time: o.contact_time,
        peak_force: o.peak_force,
        max_overlap: o.max_overlap,
        steps: o.steps,
    }
}

/// The collision of a case (errors name the offending parameter).
pub fn collision(case: &Case) -> Result<Collision> {
    let model: NormalModel = case.model.parse()?;
    let sep = case.separation;
    let bi = Body::sphere(case.young, case.poisson, case.radius, case.density);
    let bj = if case.mass_ratio.is_infinite() {
        Body::wall(case.young, case.poisson)
    } else {
        Body {
            mass: bi.mass * case.mass_ratio,
            ..bi
        }
    };
    let pair = Pair::from_bodies(&bi, &bj, 0.0)?;
    let spec = match case.damping {
        DampingCase::Restitution(e) => DampingSpec::Restitution(e),
        DampingCase::Normalised(0.0) => DampingSpec::None,
        DampingCase::Normalised(d) => DampingSpec::Normalised(d),
    };
    // Parameters a model does not read are ignored: the linear spring's k,
    // and the reference speed of a normalised damping given at the impact speed.
    let config = LawConfig::new(model, sep, spec)
        .with_stiffness(case.stiffness)
        .with_reference_speed(case.impact_speed);
    let law = Law::new(&config)?;
    Collision::new(law, pair, case.impact_speed)
}

/// Expected e independent of the reference solver, if there is one.
fn expected(case: &Case, m: &Model, sep: Separation) -> Option<f64> {
    match case.damping {
        DampingCase::Restitution(e) => Some(e),
        DampingCase::Normalised(_) => m.normal_model().closed_form_restitution(sep, m.damping()),
    }
}

fn run_checked(case: &Case) -> Result<Row> {
    let c = collision(case)?;
    let n = c.normalise()?;
    let (k, _) = c.spring_and_dashpot();
    let stable = fixed_step::stable_timestep(&c)?;
    let r = reference::solve(&c)?;
    let exp = expected(case, &n.model, n.separation);
    // Requested e: calibration (1e-12) + solver (1e-13); closed forms: solver only.
    let ref_err = exp.map(|e| (r.restitution - e).abs());
    let t0 = n.scales.time;
    let mut dt = (0.01 * t0).min(0.5 * stable);
    if r.separated {
        dt = dt.min(0.01 * r.contact_time);
    }
    let v = fixed_step::solve(
        &c,
        &FixedStep {
            dt,
            initial_gap: 0.37 * dt * c.impact_speed,
        },
    )?;
    let v_err = (v.restitution - r.restitution).abs();
    // Independent check of the reference (no closed form for Hertz + dashpot).
    let tcn = if r.separated { r.contact_time / t0 } else { 1.0 };
    let xm = n.model.elastic_max_overlap();
    let (w2, g) = n.model.frozen_coefficients(xm);
    let h4 = 0.005f64.min(0.005 * tcn).min(0.25 * fixed_step::rk4_limit(w2, g));
    let k4 = crate::collision::rk4::solve_normalised(n.model, n.separation, h4)?;
    let rk4_err = (k4.restitution - r.restitution).abs();
    let unstable = matches!(
        fixed_step::solve(
            &c,
            &FixedStep {
                dt: 1.5 * stable,
                initial_gap: 0.0
            }
        ),
        Err(Error::Unstable { .. })
    );
    let finite = |s: &Solved| {
        s.restitution.is_finite()
            && s.peak_force.is_finite()
            && s.max_overlap.is_finite()
            && (s.contact_time.is_finite() || !s.separated)
    };
    let (rs, vs) = (solved(&r), solved(&v));
    let mut problems = Vec::new();
    if !finite(&rs) {
        problems.push("reference result not finite".to_string());
    }
    if !finite(&vs) {
        problems.push("host-scheme result not finite".to_string());
    }
    if let Some(e) = ref_err {
        if !(e <= 1e-10) {
            problems.push(format!("reference e off the expected value by {e:e}"));
        }
    }
    // (A pair that barely separates, e_ref < 0.01, may stick in the host
    // scheme, whose half-step dashpot damps more: covered by |Δe| ≤ 0.01.)
    if !(rk4_err <= 1e-7 + 1e-5 * r.restitution) || k4.separated != r.separated {
        problems.push(format!("RK4 cross-check off the reference by {rk4_err:e}"));
    }
    if !(v_err <= 0.01) {
        problems.push(format!("host scheme e off the reference by {v_err:e}"));
    }
    if !unstable {
        problems.push("1.5 x stable dt was not refused".to_string());
    }
    let ok = problems.is_empty();
    Ok(Row {
        case: case.clone(),
        effective_mass: c.pair.effective_mass,
        spring_constant: k,
        time_scale: t0,
        normalised_damping: n.model.damping(),
        stable_dt: stable,
        reference: Some(rs),
        expected_restitution: exp,
        reference_error: ref_err,
        verlet_dt: dt,
        verlet: Some(vs),
        verlet_error: Some(v_err),
        rk4_dt: h4 * t0,
        rk4_error: Some(rk4_err),
        overlap_over_radius: r.max_overlap / c.pair.effective_radius,
        unstable_detected: unstable,
        status: if ok { "ok".into() } else { problems.join("; ") },
        ok,
    })
}

/// Runs one case (never panics: a panic would be a bug and is reported as such).
pub fn run(case: &Case) -> Row {
    let result = std::panic::catch_unwind(|| run_checked(case));
    let failed = |status: String, ok: bool| Row {
        case: case.clone(),
        effective_mass: f64::NAN,
        spring_constant: f64::NAN,
        time_scale: f64::NAN,
        normalised_damping: f64::NAN,
        stable_dt: f64::NAN,
        reference: None,
        expected_restitution: None,
        reference_error: None,
        verlet_dt: f64::NAN,
        verlet: None,
        verlet_error: None,
        rk4_dt: f64::NAN,
        rk4_error: None,
        overlap_over_radius: f64::NAN,
        unstable_detected: false,
        status,
        ok,
    };
    match result {
        Ok(Ok(row)) => {
            if case.must_fail {
                let mut row = row;
                row.status = format!("accepted an invalid case ({})", row.status);
                row.ok = false;
                row
            } else {
                row
            }
        }
        Ok(Err(e)) => {
            let msg = e.to_string();
            failed(format!("error: {msg}"), case.must_fail)
        }
        Err(_) => failed("PANIC (bug)".into(), false),
    }
}

/// The standard table's cases.
pub fn cases() -> Vec<Case> {
    let mut out = Vec::new();
    // Steel: E = 210 GPa, ν = 0.3, ρ = 7800; glass-like soft material; rubber.
    let steel = (210e9, 0.3, 7800.0);
    let soft = (5e6, 0.45, 1000.0);
    let case = |label: String,
                model: &'static str,
                sep: Separation,
                mat: (f64, f64, f64),
                radius: f64,
                mass_ratio: f64,
                stiffness: f64,
                v: f64,
                damping: DampingCase| Case {
        label,
        model,
        separation: sep,
        young: mat.0,
        poisson: mat.1,
        radius,
        density: mat.2,
        mass_ratio,
        stiffness,
        impact_speed: v,
        damping,
        must_fail: false,
    };
    for sep in [Separation::Overlap, Separation::Force] {
        // Stiffness over decades: steel spheres from 1 µm to 1 m, Tsuji, e = 0.5.
        for &r in &[1e-6, 1e-4, 1e-2, 1.0] {
            for &v in &[1e-6, 1.0, 1e3] {
                out.push(case(
                    format!("steel R={r:e} m v={v:e} m/s"),
                    "tsuji",
                    sep,
                    steel,
                    r,
                    1.0,
                    0.0,
                    v,
                    DampingCase::Restitution(0.5),
                ));
            }
        }
        // Hertz + dashpot at micrometre steel, requested e at the impact speed.
        for &e in &[0.01, 0.5, 1.0] {
            out.push(case(
                format!("hertz steel R=1e-6 m e={e}"),
                "hertz",
                sep,
                steel,
                1e-6,
                1.0,
                0.0,
                1.0,
                DampingCase::Restitution(e),
            ));
        }
        // Linear: stiffness 1e-2 .. 1e12 N/m, normalised damping 0 .. 50 (overdamped).
        for &k in &[1e-2, 1e4, 1e12] {
            for &a in &[0.0, 0.3, 0.99, 1.0, 5.0, 50.0] {
                out.push(case(
                    format!("linear k={k:e} N/m a={a}"),
                    "linear",
                    sep,
                    soft,
                    1e-3,
                    1.0,
                    k,
                    0.1,
                    DampingCase::Normalised(a),
                ));
            }
        }
        // Tsuji damping α 0 .. 50 (α = √5·a), soft material.
        for &alpha in &[0.0, 1.0, 5f64.sqrt(), 10.0, 50.0] {
            out.push(case(
                format!("tsuji soft alpha={alpha:.4}"),
                "tsuji",
                sep,
                soft,
                1e-3,
                1.0,
                0.0,
                0.5,
                DampingCase::Normalised(alpha),
            ));
        }
        // Hertz dashpot b 0 .. 50.
        for &b in &[0.3, 3.0, 50.0] {
            out.push(case(
                format!("hertz soft b={b}"),
                "hertz",
                sep,
                soft,
                1e-3,
                1.0,
                0.0,
                0.5,
                DampingCase::Normalised(b),
            ));
        }
        // Mass ratios up to 1e6 and a wall; e from 0.01 to 1.
        for &ratio in &[1e-6, 1.0, 1e6, f64::INFINITY] {
            for &e in &[0.01, 0.3, 0.99, 1.0] {
                out.push(case(
                    format!("tsuji mass ratio {ratio:e} e={e}"),
                    "tsuji",
                    sep,
                    steel,
                    1e-2,
                    ratio,
                    0.0,
                    2.0,
                    DampingCase::Restitution(e),
                ));
            }
        }
        // Linear, requested e, extreme speeds.
        for &v in &[1e-6, 1e3] {
            for &e in &[0.01, 0.9] {
                out.push(case(
                    format!("linear k=1e6 v={v:e} e={e}"),
                    "linear",
                    sep,
                    steel,
                    1e-3,
                    1.0,
                    1e6,
                    v,
                    DampingCase::Restitution(e),
                ));
            }
        }
    }
    // Invalid inputs that must be rejected with a clear error.
    let bad = |label: &str, mut c: Case| {
        c.label = label.to_string();
        c.must_fail = true;
        c
    };
    let base = case(
        String::new(),
        "linear",
        Separation::Force,
        steel,
        1e-3,
        1.0,
        1e6,
        1.0,
        DampingCase::Restitution(0.5),
    );
    out.push(bad(
        "invalid: e = 0",
        Case {
            damping: DampingCase::Restitution(0.0),
            ..base.clone()
        },
    ));
    out.push(bad(
        "invalid: e = 1.5",
        Case {
            damping: DampingCase::Restitution(1.5),
            ..base.clone()
        },
    ));
    out.push(bad(
        "invalid: negative stiffness",
        Case {
            stiffness: -1.0,
            ..base.clone()
        },
    ));
    out.push(bad(
        "invalid: NaN impact speed",
        Case {
            impact_speed: f64::NAN,
            ..base.clone()
        },
    ));
    out.push(bad(
        "invalid: zero radius",
        Case {
            radius: 0.0,
            model: "tsuji",
            ..base.clone()
        },
    ));
    out.push(bad(
        "invalid: negative damping",
        Case {
            damping: DampingCase::Normalised(-0.1),
            ..base
        },
    ));
    out
}

/// Runs every case of [`cases`].
pub fn table() -> Vec<Row> {
    cases().iter().map(run).collect()
}
