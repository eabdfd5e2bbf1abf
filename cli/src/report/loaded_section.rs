//! Report section 7: loaded contacts, and why the force criterion is
//! memoryless (docs/physics.md, "Separation" and "Loaded
//! contacts"). Every number comes from `demcontact_analysis::scene`: the ratchet
//! (a bead pressed on a wall by a cyclic load that never pulls) and the
//! kicked prestress (a bead squeezed between two walls and kicked), each
//! with the overlap criterion, the memoryless force criterion of the law and
//! the reference-overlap rule it replaced. tests/loaded_contacts.rs checks
//! the same scenes.

use super::doc::Doc;
use super::plot::{Axis, Legend, Plot, Series};
use super::{Progress, Resolution};
use crate::table::{num, Table};
use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair, Separation};
use demcontact_analysis::scene::{
    cyclic_load_on_wall, kicked_prestress, static_overlap, CyclicLoad, CyclicResult, Prestress, Rule,
};

type R = Result<(), String>;

/// Gravity [m/s²] for the loads m g.
const G: f64 = 9.81;
/// Steady load P of the ratchet in weights of the bead.
const LOAD_IN_WEIGHTS: f64 = 100.0;
/// Load amplitude as a fraction of P: the load never pulls.
const AMPLITUDE: f64 = 0.95;
/// Restitution of the ratchet.
const E_RATCHET: f64 = 0.1;
const CYCLES: usize = 200;
/// The two laws and their load frequency ω/ω0.
const LAWS: [(NormalModel, f64); 2] = [(NormalModel::Tsuji, 0.5), (NormalModel::Linear, 1.0)];
/// Prestress: overlap with each wall [m], restitutions, kicks [m/s].
const PRELOAD_OVERLAP: f64 = 1e-6;
const E_PRESTRESS: [f64; 2] = [0.1, 0.5];
const KICKS: [f64; 2] = [0.01, 0.1];

/// How a contact computes its normal force.
#[derive(Clone, Copy)]
struct Variant {
    separation: Separation,
    rule: Rule,
    label: &'static str,
}

const VARIANTS: [Variant; 3] = [
    Variant {
        separation: Separation::Overlap,
        rule: Rule::Law,
        label: "overlap criterion",
    },
    Variant {
        separation: Separation::Force,
        rule: Rule::Law,
        label: "force criterion, memoryless (the law)",
    },
    Variant {
        separation: Separation::Force,
        rule: Rule::ReferenceOverlap,
        label: "old rule: re-engage on δ − δ_r",
    },
];

/// Steps per period 2π/ω0: the ratchet at N and 2N (dt check), the prestress.
struct Steps {
    ratchet: usize,
    prestress: usize,
    prestress_periods: usize,
}

fn steps(res: &Resolution) -> Steps {
    if res.quick {
        Steps {
            ratchet: 100,
            prestress: 100,
            prestress_periods: 100,
        }
    } else {
        Steps {
            ratchet: 200,
            prestress: 200,
            prestress_periods: 200,
        }
    }
}

fn lib<T>(r: demcontact::Result<T>, what: &str) -> Result<T, String> {
    r.map_err(|e| format!("{what}: {e}"))
}

pub fn work_units() -> u64 {
    (LAWS.len() * VARIANTS.len() * 2 + LAWS.len() * E_PRESTRESS.len() * KICKS.len() * VARIANTS.len()) as u64
}

/// Glass-like bead (R = 2 mm, E = 5 MPa, ν = 0.45, ρ = 2500) and
/// its pair with a wall of the same material.
fn bead_on_wall() -> Result<(Body, Pair), String> {
    let bead = Body::sphere(5e6, 0.45, 0.002, 2500.0);
    let pair = lib(Pair::from_bodies(&bead, &Body::wall(5e6, 0.45), 0.0), "pair")?;
    Ok((bead, pair))
}

/// The law for a model and criterion with restitution `e`; the linear law's
/// stiffness is `k` (the Hertz secant stiffness P/δ_s at the ratchet's load).
fn law(model: NormalModel, separation: Separation, e: f64, k: f64) -> Result<Law, String> {
    lib(
        Law::new(&LawConfig::new(model, separation, DampingSpec::Restitution(e)).with_stiffness(k)),
        "law",
    )
}

fn law_label(model: NormalModel, ratio: f64) -> String {
    format!("{}, ω = {ratio} ω0", model.name())
}

/// What every part of the section shares: the bead on the wall, the load P
/// of the ratchet and the linear law's stiffness (the Hertz secant P/δ_s).
struct Setup {
    st: Steps,
    bead: Body,
    pair: Pair,
    load: f64,
    k_linear: f64,
}

impl Setup {
    fn new(res: &Resolution) -> Result<Setup, String> {
        let st = steps(res);
        let (bead, pair) = bead_on_wall()?;
        let load = LOAD_IN_WEIGHTS * bead.mass * G;
        let hertz = lib(
            Law::new(&LawConfig::new(
                NormalModel::Hertz,
                Separation::Force,
                DampingSpec::None,
            )),
            "law",
        )?;
        let k_linear = load / lib(static_overlap(&hertz, &pair, load), "static overlap")?;
        Ok(Setup {
            st,
            bead,
            pair,
            load,
            k_linear,
        })
    }
}

/// One ratchet run: a law (model, load frequency) with a variant.
struct RatchetRun {
    model: NormalModel,
    ratio: f64,
    /// Index into [`VARIANTS`].
    variant: usize,
    damping: f64,
    /// Peak overlap of the first cycle, of the last 20 (N and 2N steps), over δ_s.
    first: f64,
    late: f64,
    late_fine: f64,
    /// The late peak over R*.
    per_radius: f64,
    /// (cycle, peak overlap / δ_s).
    peaks: Vec<(f64, f64)>,
}

/// The ratchet's runs, law by law and variant by variant.
struct Ratchet {
    runs: Vec<RatchetRun>,
    /// Per law: the quasi-static peak δ(1.95 P)/δ_s.
    quasi_static: Vec<f64>,
    /// Largest change of the law's late peaks between cycles 81–100 and 181–200.
    steady: f64,
    /// The old rule's peak in cycle 100, over δ_s.
    old_at_100: Vec<f64>,
}

impl Ratchet {
    /// (late peak / δ_s, late peak / R*) of a model with variant `vi`.
    fn late(&self, m: NormalModel, vi: usize) -> (f64, f64) {
        self.runs
            .iter()
            .find(|x| x.model == m && x.variant == vi)
            .map_or((f64::NAN, f64::NAN), |x| (x.late, x.per_radius))
    }
}

/// The kicked prestress's verdicts.
struct Prestressed {
    /// Largest |F/F_p − 1| of the law's criteria.
    worst_memoryless: f64,
    /// Smallest F/F_p of the old rule.
    worst_old: f64,
    /// Its table's number.
    table: usize,
}

pub fn write(doc: &mut Doc, res: &Resolution, p: &Progress) -> R {
    p.section("loaded contacts (ratchet, prestress)");
    let s = Setup::new(res)?;
    intro(doc, &s);
    let r = ratchet(&s, p)?;
    let figure = ratchet_figure(doc, &r)?;
    let ratchet_table = ratchet_table(doc, &s, &r);
    let pre = prestress_table(doc, &s, p)?;
    why_the_old_rule_fails(doc, &r, &pre, figure, ratchet_table);
    finding(doc, &r, &pre, figure, ratchet_table);
    Ok(())
}

/// The heading and the set-up of the section.
fn intro(doc: &mut Doc, s: &Setup) {
    let bead = &s.bead;
    doc.heading(2, "7. Loaded contacts: why the force criterion is memoryless");
    doc.para(&format!(
        "Under the force criterion a pair is released when F_s + F_d returns to zero, while it may still \
         overlap. In a packing such a pair is pressed together again, and the law must say what force it then \
         carries. The rule this project used first kept the overlap at the release, δ_r, and re-engaged on the \
         loading overlap δ − δ_r (so that the spring starts from zero). This section shows what that rule does to \
         contacts that stay loaded, and why the law is now memoryless: F_n = max(0, F_s(δ) + F_d(δ, δ')) on the \
         full overlap, which for a binary collision ends the contact exactly at the force zero (docs/physics.md, \
         \"Separation\"). Scenes (`demcontact_analysis::scene`): bodies on one line, integrated with the hosts' leapfrog \
         (force from z_n and v_{{n−1/2}}); a glass-like bead of R = {} mm, E = 5 MPa, ν = 0.45, ρ = 2500 kg/m³ on \
         a wall of the same material.",
        bead.radius * 1e3
    ));
}

/// Runs the ratchet for every law and variant at N and 2N steps per period.
fn ratchet(s: &Setup, p: &Progress) -> Result<Ratchet, String> {
    let (st, pair, load) = (&s.st, s.pair, s.load);
    let mut runs = Vec::new();
    let mut quasi_static_per_law = Vec::new();
    let mut steady: f64 = 0.0;
    let mut old_at_100 = Vec::new();
    for (model, ratio) in LAWS {
        let mut quasi_static = 0.0;
        for (vi, v) in VARIANTS.iter().enumerate() {
            let l = law(model, v.separation, E_RATCHET, s.k_linear)?;
            let run = |n: usize| -> Result<CyclicResult, String> {
                lib(
                    cyclic_load_on_wall(
                        &l,
                        &pair,
                        &CyclicLoad {
                            mean_load: load,
                            amplitude: AMPLITUDE,
                            frequency_ratio: ratio,
                            cycles: CYCLES,
                            steps_per_period: n,
                        },
                        v.rule,
                    ),
                    "ratchet",
                )
            };
            let r = run(st.ratchet)?;
            p.tick();
            let fine = run(2 * st.ratchet)?;
            p.tick();
            let ds = r.static_overlap;
            quasi_static = lib(static_overlap(&l, &pair, (1.0 + AMPLITUDE) * load), "static overlap")? / ds;
            let ratio_late = r.late_max_ratio(20);
            let window =
                |from: usize, to: usize| r.max_overlap_per_cycle[from..to].iter().fold(0.0f64, |a, &b| a.max(b)) / ds;
            if v.rule == Rule::Law {
                steady = steady.max((window(80, 100) - ratio_late).abs() / ratio_late);
            } else {
                old_at_100.push(window(99, 100));
            }
            runs.push(RatchetRun {
                model,
                ratio,
                variant: vi,
                damping: l.normalised_damping().unwrap_or(f64::NAN),
                first: r.max_overlap_per_cycle[0] / ds,
                late: ratio_late,
                late_fine: fine.late_max_ratio(20),
                per_radius: ratio_late * ds / pair.effective_radius,
                peaks: r
                    .max_overlap_per_cycle
                    .iter()
                    .enumerate()
                    .map(|(c, &d)| ((c + 1) as f64, d / ds))
                    .collect(),
            });
        }
        quasi_static_per_law.push(quasi_static);
    }
    Ok(Ratchet {
        runs,
        quasi_static: quasi_static_per_law,
        steady,
        old_at_100,
    })
}

/// Figure: the peak overlap of every cycle, one panel per law; returns its number.
fn ratchet_figure(doc: &mut Doc, r: &Ratchet) -> Result<usize, String> {
    let mut plots = Vec::new();
    for (li, (model, ratio)) in LAWS.into_iter().enumerate() {
        let mut pl = Plot::new(
            law_label(model, ratio),
            "load cycle",
            "largest overlap in the cycle / δ_s",
        );
        pl.y_axis = Axis::Log;
        // A decade above the largest peak (the old rule's, ≈ 100 δ_s) for the legend.
        pl.y_range = Some((1.0, 1e3));
        pl.legend = Legend::UpperLeft;
        for run in r.runs.iter().filter(|x| x.model == model) {
            let v = VARIANTS[run.variant];
            let s = Series::line(v.label, run.peaks.clone(), run.variant);
            pl.series.push(if v.rule == Rule::ReferenceOverlap {
                s.dashed()
            } else {
                s
            });
        }
        let quasi_static = r.quasi_static[li];
        pl.series.push(
            Series::line(
                "quasi-static peak δ(1.95 P)/δ_s",
                vec![(1.0, quasi_static), (CYCLES as f64, quasi_static)],
                6,
            )
            .dotted(),
        );
        plots.push(pl);
    }
    doc.figure(
        "loaded_ratchet.svg",
        &format!(
            "The ratchet: largest overlap in each load cycle over the static overlap δ_s, for a bead pressed on a \
             wall by P (1 + {AMPLITUDE} sin ωt) (never pulling), e = {E_RATCHET}; (a) Tsuji at ω = 0.5 ω0, \
             (b) linear at resonance. With either criterion of the law the peak is steady from cycle to cycle; \
             with the old reference-overlap rule the bead sinks a little more in every cycle. Dotted: the \
             quasi-static peak under 1.95 P."
        ),
        &plots,
        2,
        (620, 440),
    )?;
    Ok(doc.figures().len())
}

/// Table: the ratchet's peaks per law and variant; returns its number.
fn ratchet_table(doc: &mut Doc, s: &Setup, r: &Ratchet) -> usize {
    let (st, k_linear) = (&s.st, s.k_linear);
    let mut t = Table::new(
        format!(
            "The ratchet: largest overlap of a bead pressed on a wall by P (1 + {AMPLITUDE} sin ωt), P = \
             {LOAD_IN_WEIGHTS} m g, e = {E_RATCHET}, {CYCLES} cycles"
        ),
        &[
            "law",
            "rule",
            "damping",
            "first cycle δ/δ_s",
            &format!("last 20 cycles δ/δ_s (N = {})", st.ratchet),
            &format!("same, N = {}", 2 * st.ratchet),
            "last 20 cycles δ/R*",
        ],
    );
    for run in &r.runs {
        t.push(vec![
            law_label(run.model, run.ratio).into(),
            VARIANTS[run.variant].label.into(),
            num(run.damping, 4),
            num(run.first, 4),
            num(run.late, 4),
            num(run.late_fine, 4),
            num(run.per_radius, 3),
        ]);
    }
    t.note(format!(
        "δ_s: static overlap under P (Tsuji: Hertz spring, (P/k)^{{2/3}}); ω0 = sqrt(F_s'(δ_s)/m) at δ_s; the \
         linear law has the Hertz secant stiffness k = P/δ_s = {k_linear:.4e} N/m. e = {E_RATCHET} is calibrated \
         for each criterion (damping a for linear, α for Tsuji; the old rule uses the force calibration). N is \
         the number of time steps per 2π/ω0; the two columns agree to the scheme's first-order error (the \
         dashpot sees the half-step velocity), so the ratchet is no time-step artefact."
    ));
    doc.table(&t);
    doc.tables_written()
}

/// Table: the kicked prestress's final forces per law, e, kick and variant.
fn prestress_table(doc: &mut Doc, s: &Setup, p: &Progress) -> Result<Prestressed, String> {
    let (st, pair, k_linear) = (&s.st, s.pair, s.k_linear);
    // The kicked prestress.
    let mut t = Table::new(
        format!(
            "The kicked prestress: a bead squeezed between two walls (overlap {PRELOAD_OVERLAP:.0e} m each), \
             kicked along the line, final force over the preload F_s(δ_p) after {} periods",
            st.prestress_periods
        ),
        &[
            "law",
            "e",
            "kick [m/s]",
            VARIANTS[0].label,
            VARIANTS[1].label,
            VARIANTS[2].label,
        ],
    );
    let mut worst_memoryless: f64 = 0.0; // largest |F/F_p − 1| of the law's criteria
    let mut worst_old: f64 = f64::INFINITY;
    let mut worst_speed: f64 = 0.0;
    for (model, _) in LAWS {
        for e in E_PRESTRESS {
            for kick in KICKS {
                let mut row = vec![model.name().into(), num(e, 2), num(kick, 2)];
                for v in VARIANTS {
                    let l = law(model, v.separation, e, k_linear)?;
                    let r = lib(
                        kicked_prestress(
                            &l,
                            &pair,
                            &Prestress {
                                preload_overlap: PRELOAD_OVERLAP,
                                kick,
                                periods: st.prestress_periods,
                                steps_per_period: st.prestress,
                            },
                            v.rule,
                        ),
                        "prestress",
                    )?;
                    p.tick();
                    let kept = r.final_forces[0].min(r.final_forces[1]) / r.preload;
                    if v.rule == Rule::ReferenceOverlap {
                        worst_old = worst_old.min(kept);
                    } else {
                        worst_memoryless = worst_memoryless.max((kept - 1.0).abs());
                        worst_speed = worst_speed.max(r.final_speed / kick);
                    }
                    row.push(num(kept, 4));
                }
                t.push(row);
            }
        }
    }
    t.note(format!(
        "The smaller of the two contact forces at the end, over F_s(δ_p); the linear law has the stiffness of \
         the previous table. At rest the bead can only be where both contacts carry the same force; without memory \
         that is δ_1 = δ_2 = δ_p, the preload. The bead's speed at the end is below {worst_speed:.0e} of the kick \
         for the overlap and the memoryless force criterion (round-off). The old rule ends with δ_r > 0 kept from \
         the last release in some of the cases (not when the last bounce separates the surfaces, δ ≤ 0, which \
         resets δ_r)."
    ));
    doc.table(&t);
    Ok(Prestressed {
        worst_memoryless,
        worst_old,
        table: doc.tables_written(),
    })
}

/// Why the old rule fails and what the design is, with the numbers.
fn why_the_old_rule_fails(doc: &mut Doc, r: &Ratchet, pre: &Prestressed, figure: usize, ratchet_table: usize) {
    let (steady, old_at_100) = (r.steady, &r.old_at_100);
    let (worst_old, worst_memoryless, prestress_table) = (pre.worst_old, pre.worst_memoryless, pre.table);
    let (t_over, t_force, t_old) = (
        r.late(NormalModel::Tsuji, 0),
        r.late(NormalModel::Tsuji, 1),
        r.late(NormalModel::Tsuji, 2),
    );
    let (l_over, l_force, l_old) = (
        r.late(NormalModel::Linear, 0),
        r.late(NormalModel::Linear, 1),
        r.late(NormalModel::Linear, 2),
    );
    doc.para(&format!(
        "**Why the old rule fails.** The load never pulls, but with e = {E_RATCHET} the damping makes F_s + F_d \
         negative while the bead moves away from the wall in each cycle: the contact is force-released at some \
         overlap δ, and the old rule stores δ_r = δ. When the load pushes again the spring is measured from δ_r, \
         not from zero, so the bead must sink by δ_r more before the spring carries the load: every cycle adds to \
         δ_r, and δ_r only comes down if the bead moves back out past it, which a load that never pulls does \
         not allow. After {CYCLES} cycles the Tsuji bead's peak \
         overlap is {:.1} δ_s ({:.2} R*) and the linear one's {:.0} δ_s ({:.2} R*), still growing (cycle 100: \
         {:.1} and {:.1} δ_s; Figure {figure}, Table {ratchet_table}); with either criterion of the law it stays \
         at {:.2} and {:.2} δ_s (force) and {:.2} and {:.2} δ_s (overlap), the same in every cycle (the peaks of \
         cycles 81–100 and 181–200 agree to {steady:.0e}). Confined between two walls and \
         kicked, a bead under the old rule comes to rest with δ_r > 0 left from its last release and keeps as \
         little as {:.1} % of its preload; with either criterion of the law it keeps all of it, to {:.0e} \
         (relative; Table {prestress_table}). **The design**: no state in the normal law. The force is evaluated on the full \
         overlap and only its attractive part removed; a release is then a property of the current δ and δ', \
         not of the history, so nothing can build up over cycles, and for a binary collision it ends the \
         contact exactly where the force criterion does, so every closed form and calibration of the force \
         criterion holds unchanged.",
        t_old.0,
        t_old.1,
        l_old.0,
        l_old.1,
        old_at_100.first().copied().unwrap_or(f64::NAN),
        old_at_100.get(1).copied().unwrap_or(f64::NAN),
        t_force.0,
        l_force.0,
        t_over.0,
        l_over.0,
        worst_old * 100.0,
        worst_memoryless
    ));
}

/// The section's finding.
fn finding(doc: &mut Doc, r: &Ratchet, pre: &Prestressed, figure: usize, ratchet_table: usize) {
    let (worst_old, worst_memoryless, prestress_table) = (pre.worst_old, pre.worst_memoryless, pre.table);
    let (t_force, t_old) = (r.late(NormalModel::Tsuji, 1), r.late(NormalModel::Tsuji, 2));
    let (l_force, l_old) = (r.late(NormalModel::Linear, 1), r.late(NormalModel::Linear, 2));
    doc.finding(format!(
        "Loaded contacts: a bead pressed on a wall by P (1 + {AMPLITUDE} sin ωt) with e = {E_RATCHET} \
         peaks at {:.2} δ_s (Tsuji) and {:.2} δ_s (linear) in every cycle with the memoryless force criterion; \
         the old reference-overlap rule sinks to {:.1} δ_s ({:.2} R*) and {:.0} δ_s in {CYCLES} cycles, and a \
         kicked pre-squeezed bead keeps as little as {:.1} % of its preload under it, against all of it (to \
         {:.0e}) with the law. This is why \
         the force criterion is memoryless (Figure {figure}, Tables {ratchet_table}–{prestress_table}).",
        t_force.0,
        l_force.0,
        t_old.0,
        t_old.1,
        l_old.0,
        worst_old * 100.0,
        worst_memoryless
    ));
}
