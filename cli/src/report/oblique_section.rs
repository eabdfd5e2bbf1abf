//! Report section 6: elastic oblique impacts against Maw, Barber & Fawcett
//! (1976) and the energy of the tangential spring, from
//! `demcontact_analysis::collision::{oblique, mbf}` and `Law::evaluate`.

use super::doc::Doc;
use super::plot::{Legend, Plot, Series};
use super::{Progress, Resolution};
use crate::table::{num, sci, Table};
use demcontact::{
    Body, Contact, ContactState, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel,
};
use demcontact_analysis::collision::fixed_step::FixedStep;
use demcontact_analysis::collision::mbf;
use demcontact_analysis::collision::oblique::{self, Mbf, Oblique};
use demcontact_analysis::collision::{reference, Collision};
use nalgebra::Vector3;

type R = Result<(), String>;

/// The glass-like bead of the loaded-contact section on a wall of the same material.
const BEAD: (f64, f64, f64, f64) = (5e6, 0.45, 0.002, 2500.0);
const FRICTION: f64 = 0.5;
/// Constant tangential stiffness of the linear k_t law [N/m] (about the
/// Mindlin k_t at a third of the bead's largest overlap at 1 m/s).
const LINEAR_KT: f64 = 300.0;
/// Incidence angles [deg] and spins ω R/v_n (about y, in the plane of
/// incidence; about x, out of it) of the energy grid; every spin also has
/// ω_z R/v_n = 0.3.
const THETAS: [f64; 8] = [0.0, 5.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0];
const SPINS_Y: [f64; 6] = [-2.0, -0.5, 0.0, 0.5, 1.0, 2.0];
const SPINS_X: [f64; 2] = [0.0, 1.0];
const PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];

struct Grid {
    /// Ψ1 points of the comparison.
    points: usize,
    /// Host scheme step: dt = t_c/steps.
    steps: usize,
    theory: mbf::Resolution,
    /// Coarser theory, for its discretisation error.
    check: mbf::Resolution,
    /// dt = t_c/level of the energy table.
    levels: &'static [usize],
}

fn grid(res: &Resolution) -> Grid {
    if res.quick {
        Grid {
            points: 17,
            steps: 500,
            theory: mbf::Resolution {
                elements: 250,
                steps: 1000,
            },
            check: mbf::Resolution {
                elements: 125,
                steps: 500,
            },
            levels: &[50, 100],
        }
    } else {
        Grid {
            points: 41,
            steps: 2000,
            theory: mbf::Resolution {
                elements: 1000,
                steps: 4000,
            },
            check: mbf::Resolution {
                elements: 500,
                steps: 2000,
            },
            levels: &[50, 100, 200, 400],
        }
    }
}

fn lib<T>(r: demcontact::Result<T>, what: &str) -> Result<T, String> {
    r.map_err(|e| format!("{what}: {e}"))
}

pub fn work_units(res: &Resolution) -> u64 {
    let g = grid(res);
    (g.points + g.levels.len()) as u64
}

fn law(tangential: TangentialModel) -> Result<Law, String> {
    let config =
        LawConfig::new(NormalModel::Hertz, Separation::Force, DampingSpec::None).with_tangential(tangential, 0.0);
    lib(Law::new(&config), "law")
}

/// Work of the tangential force on the particles over the closed shear–load loop
/// (shear by s at δ1, load to δ2, shear back, unload to δ1; 50 steps a leg),
/// by the trapezoid rule on each shear step (exact: at fixed δ the force is
/// linear in the displacement), and the spring force left.
fn closed_loop(law: &Law, pair: &Pair, d1: f64, d2: f64, s: f64) -> Result<(f64, f64), String> {
    let dt = 1e-6;
    let n = 50;
    let mut state = ContactState::default();
    let mut delta = d1;
    let mut force = 0.0;
    let mut work = 0.0;
    let mut eval = |d: f64, vt: f64, delta: &mut f64| -> Result<f64, String> {
        let c = Contact {
            overlap: d,
            normal: Vector3::z(),
            relative_velocity: Vector3::new(vt, 0.0, -(d - *delta) / dt),
            dt,
        };
        *delta = d;
        Ok(lib(law.evaluate(pair, &c, &mut state), "closed loop")?
            .tangential_force
            .x)
    };
    eval(d1, 0.0, &mut delta)?;
    for (leg, to) in [(s, d2), (-s, d1)] {
        let v = leg / (n as f64 * dt);
        for _ in 0..n {
            let f = eval(delta, v, &mut delta)?;
            work += 0.5 * (force + f) * v * dt;
            force = f;
        }
        let from = delta;
        for k in 1..=n {
            force = eval(from + (to - from) * k as f64 / n as f64, 0.0, &mut delta)?;
        }
    }
    Ok((work, force))
}

/// What every part of the section shares: the bead on the wall, its laws,
/// Maw et al.'s normalisation, the contact time and the comparison's step.
struct Setup {
    g: Grid,
    pair: Pair,
    mindlin: Law,
    frictionless: Law,
    m: Mbf,
    tc: f64,
    dt: f64,
}

impl Setup {
    fn new(res: &Resolution) -> Result<Setup, String> {
        let g = grid(res);
        let (young, nu, radius, density) = BEAD;
        let bead = Body::sphere(young, nu, radius, density);
        let pair = lib(Pair::from_bodies(&bead, &Body::wall(young, nu), FRICTION), "bead pair")?;
        let mindlin = law(TangentialModel::Mindlin)?;
        let frictionless = law(TangentialModel::None)?;
        let m = lib(Mbf::of(&pair), "normalisation")?;
        let tc = lib(
            reference::solve(&lib(Collision::new(frictionless, pair, 1.0), "collision")?),
            "reference",
        )?
        .contact_time;
        let dt = tc / g.steps as f64;
        Ok(Setup {
            g,
            pair,
            mindlin,
            frictionless,
            m,
            tc,
            dt,
        })
    }

    /// The oblique impact `o` with law `l` in the host scheme at `dt`, the
    /// touch at `phase` of a step.
    fn run(&self, l: &Law, o: &Oblique, dt: f64, phase: f64) -> Result<oblique::ObliqueOutcome, String> {
        lib(
            oblique::solve(
                &Oblique { law: *l, ..*o },
                &FixedStep {
                    dt,
                    initial_gap: phase * dt,
                },
            ),
            "oblique impact",
        )
    }

    /// The model's Ψ2 at incidence `psi1` (Mindlin spring, host scheme at `dt`).
    fn model_psi2(&self, psi1: f64, dt: f64) -> Result<f64, String> {
        let o = lib(Oblique::at_psi(self.mindlin, self.pair, 1.0, psi1), "impact")?;
        Ok(self.m.psi2(&o, &self.run(&self.mindlin, &o, dt, 0.0)?))
    }
}

/// Ψ2 against Ψ1 of the model and of Maw et al.'s theory, and what the
/// section compares of them.
struct Comparison {
    psi_max: f64,
    model: Vec<(f64, f64)>,
    theory: Vec<(f64, f64)>,
    resolution_error: f64,
    spring_from: f64,
    mbf_from: f64,
    worst: f64,
    worst_at: f64,
    model_line: f64,
    theory_line: f64,
    small: f64,
    coarse: usize,
    r_model: f64,
    r_coarse: f64,
    r_spring: f64,
    r_mbf: f64,
    r_mbf_check: f64,
}

pub fn write(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    p.section("oblique impacts (Maw, Barber & Fawcett)");
    let s = Setup::new(res)?;
    intro(doc, &s);
    let c = compare(&s, p)?;
    psi_figure(doc, &s, &c)?;
    comparison_table(doc, &s, &c);
    comparison_text(doc, &s, &c);
    let finest = energy_table(doc, &s, p)?;
    let total_gain = closed_loop_text(doc, &s)?;
    finding(doc, &s, &c, finest, total_gain);
    Ok(())
}

/// The heading and the set-up of the section.
fn intro(doc: &mut Doc, s: &Setup) {
    let (young, nu, radius, density) = BEAD;
    let (g, tc, m) = (&s.g, s.tc, &s.m);
    let chi = m.chi;
    doc.heading(2, "6. Oblique elastic impacts and the energy of the tangential spring");
    doc.para(&format!(
        "A glass bead (R = {} mm, E = {} MPa, ν = {nu}, ρ = {density} kg/m³) hits a wall of the same \
         material at v_n = 1 m/s, elastic (e = 1), μ = {FRICTION}, with the Hertz normal spring and the \
         incremental Mindlin spring–slider (k_t = 8 G* sqrt(R* δ); the spring force is kept while loading and \
         scaled with k_t while unloading). Translation and rotation (I = 2/5 m R²) are integrated with the host \
         scheme (force from x_n and the half-step velocities, as LIGGGHTS nve/sphere and YADE NewtonIntegrator; \
         `collision::oblique`) at dt = t_c/{} (t_c = {:.3e} s). Maw, Barber & Fawcett's normalisation: \
         Ψ = κ c/v_n, c the contact-point tangential velocity, κ = 2(1 − ν)/(μ(2 − ν)) = {:.4}; \
         χ = (7/2)(1 − ν)/(2 − ν) = {chi:.4}.",
        radius * 1e3,
        young * 1e-6,
        g.steps,
        tc,
        m.kappa
    ));
}

/// The model's Ψ2(Ψ1) on the grid, the theory's, and their parts.
fn compare(s: &Setup, p: &Progress) -> Result<Comparison, String> {
    let (g, m, dt, tc, chi) = (&s.g, &s.m, s.dt, s.tc, s.m.chi);
    let model_psi2 = |psi1: f64, dt: f64| s.model_psi2(psi1, dt);
    // Ψ2 against Ψ1: the model, Maw et al.'s theory, its exact parts.
    let psi_max = (4.0 * chi + 3.0).ceil();
    let mut model = Vec::new();
    let mut theory = Vec::new();
    let mut resolution_error: f64 = 0.0;
    for i in 0..g.points {
        let psi1 = psi_max * i as f64 / (g.points - 1) as f64;
        model.push((psi1, model_psi2(psi1, dt)?));
        let t = lib(mbf::theory_psi2(chi, psi1, &g.theory), "MBF theory")?;
        let t_check = lib(mbf::theory_psi2(chi, psi1, &g.check), "MBF theory")?;
        resolution_error = resolution_error.max((t - t_check).abs());
        theory.push((psi1, t));
        p.tick();
    }
    let spring_from = m.spring_gross_sliding_from();
    let mbf_from = m.gross_sliding_from();
    // Intermediate range: below the spring–slider's gross sliding threshold.
    let (mut worst, mut worst_at) = (0.0f64, 0.0);
    for (a, b) in model.iter().zip(&theory) {
        if a.0 > 0.0 && a.0 < spring_from && (a.1 - b.1).abs() > worst {
            worst = (a.1 - b.1).abs();
            worst_at = a.0;
        }
    }
    let line_dev = |pts: &[(f64, f64)], from: f64| {
        pts.iter()
            .filter(|q| q.0 >= from)
            .map(|q| (q.1 - m.gross_sliding(q.0, 1.0)).abs())
            .fold(0.0, f64::max)
    };
    let (model_line, theory_line) = (line_dev(&model, spring_from), line_dev(&theory, mbf_from));
    // Small-angle limit: Ψ2/Ψ1, linear in Ψ1 while nothing slides.
    let small = 1e-3;
    let coarse = 100;
    let r_model = model_psi2(small, dt)? / small;
    let r_coarse = model_psi2(small, tc / coarse as f64)? / small;
    let r_spring = lib(mbf::spring_no_slip_ratio(chi, 16000), "spring no-slip")?;
    let r_mbf = lib(mbf::theory_no_slip_ratio(chi, &g.theory), "MBF no-slip")?;
    let r_mbf_check = lib(mbf::theory_no_slip_ratio(chi, &g.check), "MBF no-slip")?;

    Ok(Comparison {
        psi_max,
        model,
        theory,
        resolution_error,
        spring_from,
        mbf_from,
        worst,
        worst_at,
        model_line,
        theory_line,
        small,
        coarse,
        r_model,
        r_coarse,
        r_spring,
        r_mbf,
        r_mbf_check,
    })
}

/// Figure: Ψ2 against Ψ1, the model's dots on the theory's line.
fn psi_figure(doc: &mut Doc, s: &Setup, c: &Comparison) -> R {
    let (g, m, chi) = (&s.g, &s.m, s.m.chi);
    let Comparison {
        psi_max,
        ref model,
        ref theory,
        mbf_from,
        r_spring,
        r_mbf,
        ..
    } = *c;
    let small_end = 1.5;
    let plot = {
        let mut pl = Plot::new(
            "Elastic oblique impact: tangential rebound",
            "normalised incidence Ψ1 = κ c_in / v_n",
            "normalised rebound Ψ2 = κ c_out / v_n",
        );
        pl.legend = Legend::UpperLeft;
        pl.zero_line = true;
        pl.series.push(Series::line(
            "Maw, Barber & Fawcett theory (MDR springs)",
            theory.clone(),
            0,
        ));
        pl.series.push(
            Series::line(
                format!("model: incremental Mindlin spring, host scheme, dt = t_c/{}", g.steps),
                model.clone(),
                1,
            )
            .markers_only(),
        );
        pl.series.push(
            Series::line(
                "gross sliding throughout: Ψ2 = Ψ1 − 4χ",
                vec![
                    (mbf_from, m.gross_sliding(mbf_from, 1.0)),
                    (psi_max, m.gross_sliding(psi_max, 1.0)),
                ],
                7,
            )
            .dashed(),
        );
        pl.series.push(
            Series::line(
                format!("no slip, Maw et al. (Mindlin–Deresiewicz): Ψ2 = {r_mbf:.4} Ψ1"),
                vec![(0.0, 0.0), (small_end, r_mbf * small_end)],
                0,
            )
            .dotted(),
        );
        pl.series.push(
            Series::line(
                format!("no slip, incremental spring: Ψ2 = {r_spring:.4} Ψ1"),
                vec![(0.0, 0.0), (small_end, r_spring * small_end)],
                1,
            )
            .dotted(),
        );
        pl
    };
    doc.figure(
        "oblique_mbf.svg",
        &format!(
            "Normalised tangential rebound Ψ2 against incidence Ψ1 of the elastic bead (χ = {chi:.3}). Line: \
             Maw, Barber & Fawcett's partial-slip theory, computed with the method of dimensionality reduction \
             ({} springs, {} steps per contact; `collision::mbf`). Dots: the contact law in the host scheme. \
             Dashed: gross sliding throughout, exact for Ψ1 ≥ 4χ − 1 (theory) and Ψ1 ≥ 4χ − 2/3 (spring–slider). \
             Dotted: the two no-slip limits Ψ1 → 0.",
            g.theory.elements, g.theory.steps
        ),
        &[plot],
        1,
        (900, 600),
    )?;
    Ok(())
}

/// Table: the model against Maw, Barber & Fawcett by range.
fn comparison_table(doc: &mut Doc, s: &Setup, c: &Comparison) {
    let g = &s.g;
    let Comparison {
        resolution_error,
        spring_from,
        mbf_from,
        worst,
        worst_at,
        model_line,
        theory_line,
        small,
        coarse,
        r_model,
        r_coarse,
        r_spring,
        r_mbf,
        r_mbf_check,
        ..
    } = *c;
    let mut t = Table::new(
        "Elastic oblique impact of the bead: the model against Maw, Barber & Fawcett",
        &["range", "quantity", "model", "MBF theory"],
    );
    t.push(vec![
        "gross sliding".into(),
        "slides throughout from Ψ1 =".into(),
        num(spring_from, 4),
        num(mbf_from, 4),
    ]);
    t.push(vec![
        "gross sliding".into(),
        "largest |Ψ2 − (Ψ1 − 4χ)| there".into(),
        sci(model_line, 2),
        sci(theory_line, 2),
    ]);
    t.push(vec![
        "intermediate".into(),
        format!("largest |Ψ2(model) − Ψ2(theory)|, 0 < Ψ1 < {spring_from:.3} (at Ψ1 = {worst_at:.2})").into(),
        num(worst, 3),
        "—".into(),
    ]);
    t.push(vec![
        "small angle".into(),
        format!("Ψ2/Ψ1 at Ψ1 = {small}, dt = t_c/{}", g.steps).into(),
        num(r_model, 5),
        "—".into(),
    ]);
    t.push(vec![
        "small angle".into(),
        format!("Ψ2/Ψ1 at Ψ1 = {small}, dt = t_c/{coarse}").into(),
        num(r_coarse, 5),
        "—".into(),
    ]);
    t.push(vec![
        "small angle".into(),
        "no-slip limit Ψ2/Ψ1 (spring: RK4; theory: springs, finer / coarser)".into(),
        num(r_spring, 5),
        format!("{r_mbf:.5} / {r_mbf_check:.5}").into(),
    ]);
    t.note(format!(
        "The theory's discretisation error: largest difference between {}×{} and {}×{} springs×steps over the \
         Ψ1 grid, {resolution_error:.1e} (the no-slip ratio converges at first order, see the last row).",
        g.theory.elements, g.theory.steps, g.check.elements, g.check.steps
    ));
    doc.table(&t);
}

/// What the comparison shows, in words.
fn comparison_text(doc: &mut Doc, s: &Setup, c: &Comparison) {
    let g = &s.g;
    let Comparison {
        spring_from,
        mbf_from,
        worst,
        worst_at,
        model_line,
        small,
        coarse,
        r_model,
        r_coarse,
        r_spring,
        r_mbf,
        r_mbf_check,
        ..
    } = *c;
    doc.para(&format!(
        "What is compared. Two parts of Maw et al.'s theory are exact in closed form or nearly so: gross \
         sliding throughout the contact (tangential impulse μ(1 + e) m v_n, hence Ψ2 = Ψ1 − 2χ(1 + e) = Ψ1 − 4χ; \
         `collision::oblique` derives it and the thresholds), which the model reproduces to {model_line:.1e} \
         from its threshold 4χ − 2/3 = {spring_from:.3} on (the theory slides throughout from 4χ − 1 = \
         {mbf_from:.3}); and the no-slip limit Ψ1 → 0. There the model is its own spring without slider (nothing \
         slides at Ψ1 = {small}), which it matches: {r_model:.5} at dt = t_c/{} against {r_spring:.5} for the \
         continuous spring. The host scheme converges at first order here ({r_coarse:.5} at t_c/{coarse}): the \
         spring increment of a step uses k_t at the step's end. But the spring's no-slip limit is not Maw et \
         al.'s: without slip, a tangential displacement made at contact radius a keeps its stiffness 8 G* a until \
         the contact shrinks below a (Mindlin & Deresiewicz; the springs of the method of dimensionality \
         reduction), whereas the incremental spring scales all of its force with k_t while unloading. The \
         theory's no-slip ratio is {r_mbf:.4} (first-order discretisation; the extrapolation of the two \
         resolutions gives {:.4}), the spring's {r_spring:.4}: the spring–slider returns more tangential motion at \
         small angles than the theory. In the intermediate range (partial slip, which the spring–slider does not \
         model) the largest difference is {worst:.3} in Ψ2, at Ψ1 = {worst_at:.2}.",
        g.steps,
        2.0 * r_mbf - r_mbf_check
    ));
}

/// Table: the largest energy gain of elastic oblique impacts with spin at
/// each dt; returns the gains at the finest dt (linear, Mindlin, frictionless).
fn energy_table(doc: &mut Doc, s: &Setup, p: &Progress) -> Result<[f64; 3], String> {
    let (g, pair, mindlin, frictionless, tc) = (&s.g, s.pair, s.mindlin, s.frictionless, s.tc);
    let radius = BEAD.2;
    let run = |l: &Law, o: &Oblique, dt: f64, phase: f64| s.run(l, o, dt, phase);
    // Energy of elastic oblique impacts with spin.
    p.section("energy of oblique impacts");
    let linear = law(TangentialModel::Linear { stiffness: LINEAR_KT })?;
    let mut e = Table::new(
        "Elastic oblique impacts with spin: largest relative energy gain (E_after − E_before)/E_before",
        &[
            "dt/t_c",
            "linear k_t",
            "Mindlin k_t",
            "frictionless (normal error alone)",
            "(ω_max dt)²/2",
        ],
    );
    let mut finest = [f64::NAN; 3];
    for &level in g.levels {
        let dt = tc / level as f64;
        let mut gain = [f64::NEG_INFINITY; 3];
        for theta in THETAS {
            for sy in SPINS_Y {
                for sx in SPINS_X {
                    let o = lib(
                        Oblique::new(
                            mindlin,
                            pair,
                            1.0,
                            Vector3::new(theta.to_radians().tan(), 0.0, 0.0),
                            Vector3::new(sx, sy, 0.3) / radius,
                        ),
                        "impact",
                    )?;
                    for phase in PHASES {
                        for (k, l) in [linear, mindlin, frictionless].iter().enumerate() {
                            let out = run(l, &o, dt, phase)?;
                            gain[k] = gain[k].max(out.energy_after / out.energy_before - 1.0);
                        }
                    }
                }
            }
        }
        let w = 2.0 / lib(mindlin.stable_timestep(&pair, 1.0), "stable dt")?;
        e.push(vec![
            num(1.0 / level as f64, 3),
            sci(gain[0], 2),
            sci(gain[1], 2),
            sci(gain[2], 2),
            sci(0.5 * (w * dt).powi(2), 2),
        ]);
        finest = gain;
        p.tick();
    }
    e.note(format!(
        "{} incidences (0° to 85°) × {} spins (in and out of the plane of incidence, rolling included, and about \
         the normal) × {} touch phases, μ = {FRICTION}, linear k_t = {LINEAR_KT} N/m. The last column is the \
         leapfrog's energy error bound for a linear contact of the stiffest frequency ω_max = 2/dt_stable \
         (tests/tangential_energy.rs).",
        THETAS.len(),
        SPINS_Y.len() * SPINS_X.len(),
        PHASES.len()
    ));
    doc.table(&e);

    Ok(finest)
}

/// The closed shear–load loop on the bead; returns what the total form would gain [J].
fn closed_loop_text(doc: &mut Doc, s: &Setup) -> Result<f64, String> {
    let (pair, mindlin) = (s.pair, s.mindlin);
    // The closed shear–load loop.
    let (d1, d2, s) = (5e-7, 5e-6, 2e-7);
    let kt = |d: f64| 8.0 * pair.effective_shear * (pair.effective_radius * d).sqrt();
    let total_gain = (kt(d2) - kt(d1)) * s * s / 2.0;
    let (work, left) = closed_loop(&mindlin, &pair, d1, d2, s)?;
    doc.para(&format!(
        "A closed shear–load loop on the bead (shear by s = {s:e} m at δ1 = {d1:e} m, load to δ2 = {d2:e} m, shear \
         back, unload to δ1): the total form F_t = −k_t(δ) ξ gains (k_t(δ2) − k_t(δ1)) s²/2 = {total_gain:.3e} J; \
         the incremental spring's work on the particles is {work:.3e} J (its closed form −(k_t(δ2) − k_t(δ1)) s²/2) \
         with {:.3e} J left in the spring, which the unloading releases without work. Over random closed \
         paths and in the impacts above no energy is created beyond round-off or the integrator's error \
         (tests/tangential_energy.rs).",
        left * left / (2.0 * kt(d1))
    ));
    Ok(total_gain)
}

/// The section's finding.
fn finding(doc: &mut Doc, s: &Setup, c: &Comparison, finest: [f64; 3], total_gain: f64) {
    let g = &s.g;
    let Comparison {
        model_line,
        worst,
        r_spring,
        r_mbf,
        ..
    } = *c;
    doc.finding(format!(
        "Tangential spring (incremental, Mindlin): no energy created; the largest energy gain of elastic oblique \
         impacts with spin is {:.1e} (Mindlin) at dt = t_c/{}, the normal integrator's own error ({:.1e}); the \
         total form would gain {total_gain:.2e} J on this loop. Against Maw, Barber & Fawcett: gross sliding \
         exact (to {model_line:.0e}), small-angle limit Ψ2/Ψ1 = {r_spring:.3} against the theory's {r_mbf:.3}, \
         largest difference {worst:.2} in Ψ2 in the partial-slip range (Figure {}, Tables {}–{}).",
        finest[1],
        g.levels[g.levels.len() - 1],
        finest[2],
        doc.figures().len(),
        doc.tables_written() - 1,
        doc.tables_written()
    ));
}
