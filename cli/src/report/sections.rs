//! The sections of the report. Every number comes from a library call made here;
//! nothing is hard-coded.

use super::doc::Doc;
use super::plot::{Legend, Plot, Series};
use super::{Progress, Resolution};
use crate::table::{num, Table};
use demcontact::calibration;
use demcontact::{NormalModel, Separation};
use demcontact_analysis::collision::{reference, Outcome};

type R = Result<(), String>;

const SEPARATIONS: [Separation; 2] = [Separation::Overlap, Separation::Force];
const MODELS: &[NormalModel] = NormalModel::ALL;

/// Restitutions of the calibration table.
const E_TABLE: [f64; 9] = [0.01, 0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 0.99];
/// Dampings of the force–time figures (the values of the paper's Figs. 2 and 3).
const A_FIG2: [f64; 4] = [0.0, 0.3, 0.7, 1.5];
const ALPHA_FIG3: [f64; 4] = [0.0, 0.5, 1.0, 1.5];
/// Damping ranges of the e(damping) figure: the paper's 0–1.8 for the linear
/// model; 0–4 for Tsuji so that α = √5 (overlap criterion sticks) is inside.
const LINEAR_MAX: f64 = 1.8;
const TSUJI_MAX: f64 = 4.0;

fn damping_symbol(m: NormalModel) -> &'static str {
    m.info().damping_letter
}

fn lib<T>(r: demcontact::Result<T>, what: &str) -> Result<T, String> {
    r.map_err(|e| format!("{what}: {e}"))
}

fn solve(model: NormalModel, sep: Separation, damping: f64, samples: usize) -> Result<Outcome, String> {
    lib(
        reference::solve_normalised(model.normalised(damping), sep, samples),
        &format!("reference solver ({}, {}, damping {damping})", model.name(), sep.name()),
    )
}

fn grid(max: f64, n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n).map(|i| max * i as f64 / (n - 1) as f64).collect()
}

/// Total work units (progress bar length).
pub fn work_units(res: &Resolution) -> u64 {
    let fig6 = 4 * res.curve_points as u64 + 4 * res.check_points as u64;
    let curves = 2 * 4 * 2 + 3;
    let calibration = (E_TABLE.len() * MODELS.len() * 2) as u64;
    fig6 + curves
        + calibration
        + super::sections_tail::work_units(res)
        + super::loaded_section::work_units()
        + super::speed_section::work_units()
        + super::chung_ooi_section::work_units()
}

/// Writes the whole report.
pub fn write_all(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    intro(doc);
    fig6(doc, res, p)?;
    force_curves(doc, res, p)?;
    calibration_tables(doc, p)?;
    super::sections_tail::write(doc, res, p)?;
    super::loaded_section::write(doc, res, p)?;
    super::speed_section::write(doc, res, p)?;
    super::chung_ooi_section::write(doc, res, p)?;
    Ok(())
}

fn intro(doc: &mut Doc) {
    doc.heading(1, "demcontact report");
    doc.para(
        "Contact laws for the discrete element method after Zhang & Whiten (1996), *The calculation \
         of contact forces between particles using spring and damping models*, Powder Technol. 88, \
         59–64 (\"the paper\"). Everything below is computed by the `demcontact` library when this \
         report is generated.",
    );
    doc.para(
        "**Conventions.** Overlap δ > 0 in contact, δ' > 0 while approaching; the normal force F is \
         **repulsive when positive** (the paper plots f = x'' = −F, so its curves are mirrored). \
         Normalised units: linear model t0 = sqrt(m*/k), δ0 = v0 t0, φ = F/(k δ0) = ξ + 2a ξ' \
         (paper eq. 2); Hertz/Tsuji δ0 = (m* v0²/k)^{2/5}, t0 = δ0/v0 (eqs. 7–8), \
         φ = ξ^{3/2} + α ξ^{1/4} ξ' (eq. 9) or ξ^{3/2} + b ξ' (Hertz spring with a constant dashpot). \
         α uses the effective mass m*; Tsuji et al. (1992) used the particle mass, α_Tsuji = α/√2 for \
         two equal spheres.",
    );
    doc.para(
        "**Separation criteria.** *overlap*: the contact ends when δ returns to 0 (most DEM codes); \
         *force*: it ends when F returns to 0 (the paper's recommendation, sec. 5). The coefficient of \
         restitution is e = −δ'(end)/v0.",
    );
    doc.summary_here();
}

/// Paper Fig. 6: contact time and restitution against damping, both criteria.
fn fig6(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    p.section("restitution and contact time vs damping (Fig. 6)");
    doc.heading(2, "1. Restitution and contact time against damping (paper Fig. 6)");
    let mut time_plots = Vec::new();
    let mut e_plots = Vec::new();
    let mut max_dev: f64 = 0.0;
    let mut stuck_note = Vec::new();
    for (model, max, label) in [
        (NormalModel::Linear, LINEAR_MAX, "linear, eq. 2"),
        (NormalModel::Tsuji, TSUJI_MAX, "Tsuji, eq. 9"),
    ] {
        let sym = damping_symbol(model);
        let mut tp = Plot::new(
            format!("Contact time ({label})"),
            format!("normalised damping {sym}"),
            "normalised contact time t/t0",
        );
        let mut ep = Plot::new(
            format!("Restitution ({label})"),
            format!("normalised damping {sym}"),
            "coefficient of restitution e",
        );
        ep.y_range = Some((0.0, 1.02));
        tp.y_range = Some((0.0, if model == NormalModel::Linear { 8.0 } else { 10.0 }));
        tp.legend = Legend::UpperLeft;
        for (ci, sep) in SEPARATIONS.into_iter().enumerate() {
            let name = match sep {
                Separation::Overlap => "overlap: x = 0",
                Separation::Force => "force: f = 0",
            };
            let ds = grid(max, res.curve_points);
            let mut e_curve = Vec::with_capacity(ds.len());
            let mut t_curve = Vec::with_capacity(ds.len());
            let mut first_stuck = None;
            for &d in &ds {
                e_curve.push((d, lib(calibration::restitution(model, sep, d), "restitution")?));
                let o = solve(model, sep, d, 0)?;
                if o.separated {
                    t_curve.push((d, o.contact_time));
                } else if first_stuck.is_none() {
                    first_stuck = Some(d);
                }
                p.tick();
            }
            if let Some(d) = first_stuck {
                stuck_note.push(format!(
                    "{}, overlap criterion: the bodies stick (e = 0, infinite contact time) from {sym} = {d:.3} of the grid on.",
                    model.name()
                ));
            }
            // Independent check of the closed form: the reference solver at a few points.
            let mut checks = Vec::new();
            for &d in &grid(max, res.check_points) {
                let o = solve(model, sep, d, 0)?;
                let closed = lib(calibration::restitution(model, sep, d), "restitution")?;
                max_dev = max_dev.max((o.restitution - closed).abs());
                checks.push((d, o.restitution));
                p.tick();
            }
            ep.series
                .push(Series::line(format!("{name} (closed form)"), e_curve, ci));
            ep.series
                .push(Series::line(format!("{name}, reference solver"), checks, ci).markers_only());
            tp.series.push(Series::line(name, t_curve, ci));
        }
        time_plots.push(tp);
        e_plots.push(ep);
    }
    let plots: Vec<Plot> = time_plots.into_iter().chain(e_plots).collect();
    doc.figure(
        "fig6_restitution_vs_damping.svg",
        "Paper Fig. 6. Top: normalised contact time against damping, (a) linear, (b) Tsuji. \
         Bottom: coefficient of restitution, (c) linear, (d) Tsuji. Lines: closed forms of \
         `calibration::restitution`; dots: the reference collision solver.",
        &plots,
        2,
        (620, 430),
    )?;
    doc.para(&format!(
        "The two criteria give very different e for the same damping, most for strong damping: \
         a damping calibrated with one criterion and simulated with the other gives the wrong e \
         (paper sec. 5). Largest difference between the closed forms and the reference solver over \
         the dots: {max_dev:.1e}. The closed forms for Tsuji are those of the linear model at a = α/√5 \
         (docs/physics.md); the Tsuji dots, integrated from eq. 9 itself, check that mapping. {}",
        stuck_note.join(" ")
    ));

    let (eo, ef) = (
        lib(
            calibration::restitution(NormalModel::Linear, Separation::Overlap, 0.5),
            "restitution",
        )?,
        lib(
            calibration::restitution(NormalModel::Linear, Separation::Force, 0.5),
            "restitution",
        )?,
    );
    doc.finding(format!(
        "The separation criterion changes e for the same damping (paper Fig. 6): the linear law with a = 0.5 gives \
         e = {eo:.3} when the contact ends at δ = 0 and e = {ef:.3} when it ends at F = 0 (Figure 1, Table 1)."
    ));

    // The same in numbers.
    let mut t = Table::new(
        "Restitution e against damping (closed forms; paper Fig. 6c, 6d)",
        &[
            "damping",
            "linear, overlap",
            "linear, force",
            "Tsuji, overlap",
            "Tsuji, force",
        ],
    );
    for d in [0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0, 1.5, 2.0, 3.0] {
        let mut row = vec![num(d, 2)];
        for model in [NormalModel::Linear, NormalModel::Tsuji] {
            for sep in SEPARATIONS {
                row.push(num(lib(calibration::restitution(model, sep, d), "restitution")?, 6));
            }
        }
        t.push(row);
    }
    t.note("damping = a for the linear columns, α for the Tsuji columns.");
    doc.table(&t);
    Ok(())
}

/// Force–time curves of paper Figs. 2 and 3 (and 5).
fn force_curves(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    p.section("force-time curves (Figs. 2, 3)");
    doc.heading(2, "2. Overlap, rate and force against time (paper Figs. 2, 3, 5)");
    let t_max = 5.0;
    for (figure, model, values, label) in [
        (2, NormalModel::Linear, A_FIG2, "linear spring-dashpot"),
        (3, NormalModel::Tsuji, ALPHA_FIG3, "Hertz with Tsuji damping"),
    ] {
        let sym = damping_symbol(model);
        let mut px = Plot::new(format!("Overlap ({label})"), "normalised time t/t0", "overlap ξ = δ/δ0");
        let mut pv = Plot::new(
            format!("Overlap rate ({label})"),
            "normalised time t/t0",
            "rate ξ' = δ'/v0",
        );
        let mut pf = Plot::new(
            format!("Normal force ({label})"),
            "normalised time t/t0",
            "force φ (repulsive > 0)",
        );
        for pl in [&mut px, &mut pv, &mut pf] {
            pl.zero_line = true;
            // Room on the right for the legend (the curves are cut at t_max).
            pl.x_range = Some((0.0, t_max + 1.6));
        }
        let (mut rx, mut rv, mut rf) = (Vec::new(), Vec::new(), Vec::new());
        let mut jump_note = Vec::new();
        let mut stuck = Vec::new();
        for (i, &d) in values.iter().enumerate() {
            let o = solve(model, Separation::Overlap, d, res.history_samples)?;
            p.tick();
            if let Some(first) = o.history.as_deref().and_then(|h| h.first()) {
                jump_note.push(format!("{sym} = {d}: φ(0) = {:.4}", first.normal_force));
            }
            if !o.separated {
                // Overdamped: the bodies never separate; the reference history runs on
                // past the force zero until δ ≤ 1e-3 of its largest value.
                stuck.push(format!(
                    "{sym} = {d} (attractive impulse {:.4} m* v0)",
                    o.attractive_impulse
                ));
            }
            let h = o.history.as_deref().unwrap_or(&[]);
            let keep = |f: &dyn Fn(&demcontact_analysis::collision::Sample) -> f64| -> Vec<(f64, f64)> {
                h.iter().filter(|s| s.t <= t_max).map(|s| (s.t, f(s))).collect()
            };
            let name = format!("{sym} = {d}");
            px.series.push(Series::line(name.clone(), keep(&|s| s.overlap), i));
            pv.series.push(Series::line(name.clone(), keep(&|s| s.overlap_rate), i));
            pf.series.push(Series::line(name, keep(&|s| s.normal_force), i));
            // Where the force criterion releases the contact (F = 0).
            let f = solve(model, Separation::Force, d, 0)?;
            p.tick();
            if d > 0.0 && f.contact_time <= t_max {
                rx.push((f.contact_time, f.final_overlap));
                rv.push((f.contact_time, -f.restitution));
                rf.push((f.contact_time, 0.0));
            }
        }
        for (pl, pts) in [(&mut px, rx), (&mut pv, rv), (&mut pf, rf)] {
            pl.series
                .push(Series::line("force criterion ends (F = 0)", pts, 7).markers_only());
        }
        pv.legend = Legend::LowerRight;
        doc.figure(
            &format!("fig{}_{}_force_time.svg", figure, model.name()),
            &format!(
                "Paper Fig. {}: {label}, overlap criterion (lines run until δ = 0, or to the plot's end when the bodies stick); black dots mark where \
                 the force criterion ends the contact. (a) overlap, (b) overlap rate, (c) normal force.",
                figure
            ),
            &[px, pv, pf],
            3,
            (520, 400),
        )?;
        doc.para(&format!(
            "Initial force at touch: {} (paper eq. 5: φ(0) = 2a for the linear dashpot; zero for Tsuji). \
             Under the overlap criterion the force turns attractive (φ < 0) before δ returns to 0.{}",
            jump_note.join(", "),
            if stuck.is_empty() {
                String::new()
            } else {
                format!(
                    " With {} the overlap never returns to 0 (overdamped: under the overlap criterion the bodies \
                     stick, e = 0): after the force zero the force stays attractive while the overlap creeps \
                     towards 0, and the attraction removes all the rebound momentum left at the force zero \
                     (an infinite attractive duration).",
                    stuck.join(", ")
                )
            }
        ));
    }

    // Same e, three models: the jump of the linear dashpot against Tsuji's smooth start.
    let e = 0.5;
    let mut pf = Plot::new(
        format!("Force at the same e = {e} (force criterion)"),
        "normalised time t/t0 (each model's own t0)",
        "force φ (repulsive > 0)",
    );
    pf.zero_line = true;
    let mut notes = Vec::new();
    for (i, model) in MODELS.iter().copied().enumerate() {
        let d = lib(calibration::calibrate(model, Separation::Force, e), "calibrate")?;
        let o = solve(model, Separation::Force, d, res.history_samples)?;
        p.tick();
        let h = o.history.as_deref().unwrap_or(&[]);
        pf.series.push(Series::line(
            format!("{} ({} = {d:.4})", model.name(), damping_symbol(model)),
            h.iter().map(|s| (s.t, s.normal_force)).collect(),
            i,
        ));
        notes.push(format!(
            "{}: contact time {:.4} t0, peak force {:.4} at t = {:.4} t0",
            model.name(),
            o.contact_time,
            o.peak_force,
            o.peak_force_time
        ));
    }
    doc.figure(
        "same_restitution_force_time.svg",
        &format!(
            "Normal force of the three models calibrated to the same e = {e} under the force criterion: \
             the linear dashpot jumps to 2a at touch, the constant dashpot on a Hertz spring jumps to b, \
             Tsuji's force starts from zero (paper sec. 3)."
        ),
        &[pf],
        1,
        (760, 440),
    )?;
    doc.para(&notes.join("; "));

    let lin = solve(NormalModel::Linear, Separation::Overlap, 0.7, 2)?;
    let tsu = solve(NormalModel::Tsuji, Separation::Overlap, 1.0, 2)?;
    let first = |o: &Outcome| {
        o.history
            .as_deref()
            .and_then(|h| h.first())
            .map_or(f64::NAN, |s| s.normal_force)
    };
    doc.finding(format!(
        "The linear dashpot's force jumps to φ(0) = {:.3} at touch for a = 0.7 (paper eq. 5: 2a) and, when the \
         contact lasts until δ = 0, pulls the particles together with an impulse of {:.3} m* v0 (paper eq. 11); \
         Tsuji's force (α = 1) starts from φ(0) = {} (Figures 2–4).",
        first(&lin),
        lin.attractive_impulse,
        crate::table::fmt_sig(first(&tsu), 3)
    ));
    Ok(())
}

/// Calibration tables: e → damping for every model and criterion; the
/// β formula of the hosts with an attraction clamp.
fn calibration_tables(doc: &mut Doc, p: &Progress) -> R {
    p.section("calibration");
    doc.heading(2, "3. Calibration: damping from a requested restitution");
    let mut t = Table::new(
        "Normalised damping for a requested e (a: linear, b: Hertz + dashpot at v0 = 1, α: Tsuji)",
        &[
            "e",
            "a overlap",
            "a force",
            "b overlap",
            "b force",
            "α overlap",
            "α force",
        ],
    );
    let mut worst_round: f64 = 0.0;
    let mut worst_ref: f64 = 0.0;
    for e in E_TABLE {
        let mut row = vec![num(e, 2)];
        for &model in MODELS {
            for sep in SEPARATIONS {
                let d = lib(calibration::calibrate(model, sep, e), "calibrate")?;
                let back = lib(calibration::restitution(model, sep, d), "restitution")?;
                worst_round = worst_round.max((back - e).abs() / e);
                let o = solve(model, sep, d, 0)?;
                // An independent check for the closed forms (linear, Tsuji); the Hertz
                // dashpot's calibration is itself built on the reference solver.
                if model != NormalModel::Hertz {
                    worst_ref = worst_ref.max((o.restitution - e).abs() / e);
                }
                row.push(num(d, 8));
                p.tick();
            }
        }
        t.push(row);
    }
    t.note(format!(
        "Round trip e → damping → e (`calibration::calibrate`, then `calibration::restitution`): largest relative \
         error {worst_round:.1e} over the table. Linear and Tsuji use closed forms, which the reference collision \
         solver run with each damping reproduces to {worst_ref:.1e} (relative); the Hertz dashpot has no closed \
         form and is calibrated on the reference solver itself."
    ));
    doc.table(&t);
    doc.finding(format!(
        "Calibration e → damping is exact for every model and criterion: round trips over e in [0.01, 0.99] agree \
         to {worst_round:.0e}, and for the closed forms (linear, Tsuji) the reference solver run with the calibrated \
         damping gives e to {worst_ref:.0e} (Table 2)."
    ));

    // The hosts' β formula with a clamp on attraction.
    let mut t = Table::new(
        "What the hosts' β formula gives when attraction is clamped (Tsuji-type damping)",
        &[
            "requested e",
            "α from β (= overlap calibration)",
            "e obtained with clamp",
            "α for the force criterion",
        ],
    );
    for e in [0.01, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9] {
        let a_overlap = lib(
            calibration::calibrate(NormalModel::Tsuji, Separation::Overlap, e),
            "calibrate",
        )?;
        let e_clamp = lib(
            calibration::restitution(NormalModel::Tsuji, Separation::Force, a_overlap),
            "restitution",
        )?;
        let a_force = lib(
            calibration::calibrate(NormalModel::Tsuji, Separation::Force, e),
            "calibrate",
        )?;
        t.push(vec![num(e, 2), num(a_overlap, 6), num(e_clamp, 4), num(a_force, 6)]);
        if e == 0.1 {
            doc.finding(format!(
                "A host that sets Tsuji-type damping from the β formula (exact only under the overlap criterion) and \
                 clamps attraction, as LIGGGHTS, LAMMPS and YADE allow, gets e = {e_clamp:.3} when it asks for e = 0.1; \
                 the force-criterion calibration needs α = {a_force:.4} instead of {a_overlap:.4} (Table 3)."
            ));
        }
    }
    t.note(
        "LIGGGHTS `model hertz` and YADE compute the damping from β = ln e / sqrt(ln²e + π²), \
         which for Tsuji-type damping is α = √5 |β|: exact under the overlap criterion. With attraction \
         clamped (LIGGGHTS `limitForce`, LAMMPS `limit_damping`, YADE) no force acts after F = 0, which \
         is the force criterion (the bodies then move apart at constant speed, and k δ^{3/2} + c δ^{1/4} δ' stays \
         negative, so the clamp holds the force at zero until δ = 0): they leave with the larger e of the third \
         column.",
    );
    doc.table(&t);
    Ok(())
}
