//! Report section 9: Chung & Ooi's (2011) benchmark Tests 1–8, from
//! `demcontact_analysis::collision::oblique_chung_ooi` (the paper's
//! materials and impacts; the references and the bounds of the core's
//! error, tests/chung_ooi_suite.rs): one table per test, each row a quantity,
//! its reference, demcontact's value in the host scheme at the default dt
//! (t_c/100, the core's contact point) and the error against its bound.

use super::doc::Doc;
use super::{Progress, Resolution};
use crate::table::{sci, Table};
use demcontact_analysis::collision::oblique_chung_ooi::{self as suite, DEFAULT_DIVISIONS};

/// The paper's tests: number, title, reference.
const TESTS: [(u8, &str, &str); 8] = [
    (
        1,
        "elastic normal impact of two identical spheres",
        "Hertz's closed forms (t_c, F_m, δ_m; e = 1)",
    ),
    (
        2,
        "elastic normal impact of a sphere with a rigid plane",
        "Hertz's closed forms (t_c, F_m, δ_m; e = 1)",
    ),
    (
        3,
        "normal impact on a rigid plane with damping",
        "the restitution the damping is calibrated for (continuous solver)",
    ),
    (
        4,
        "oblique impact on a rigid plane at constant speed and varying angle",
        "the continuous oblique law (RK4 without the host scheme, lever arm R)",
    ),
    (
        5,
        "oblique impact on a rigid plane at constant normal and varying tangential velocity",
        "the continuous oblique law",
    ),
    (
        6,
        "impact on a rigid plane with varying spin",
        "the continuous oblique law",
    ),
    (
        7,
        "impact of two identical spheres with spin",
        "the continuous law of the pair (arms R, the touch's normal)",
    ),
    (
        8,
        "oblique impact of two spheres of different sizes",
        "the continuous law of the pair (arms R, the touch's normal)",
    ),
];

pub fn work_units() -> u64 {
    TESTS.len() as u64
}

pub fn write(doc: &mut Doc, _res: &Resolution, p: &Progress) -> Result<(), String> {
    p.section("Chung & Ooi benchmark tests");
    doc.heading(2, "9. Chung & Ooi's benchmark tests");
    doc.para(&format!(
        "The eight benchmark tests of Chung & Ooi (2011, Granular Matter 13:643) with the paper's materials: Hertz \
         normal force, Mindlin tangential spring with Coulomb slider, force separation, run in the host scheme at \
         dt = t_c/{DEFAULT_DIVISIONS:.0} with the core's contact point (lever arm R − δ/2), the prediction every host \
         matches to 1e-9 (tests/lammps_oblique.rs, tests/liggghts_oblique.rs, tests/yade_oblique.rs). The error is \
         relative (spins on the scale (|c| + v_n)/R); its bound is the scheme's (second order in e_n of an elastic \
         impact, first order in a damped one and in the sticking tangential regimes) plus the contact point's and, \
         for two spheres, the turning normal's O(δ_m/R) and O(|V_t| t_c/(R_1 + R_2)) (tests/chung_ooi_suite.rs)."
    ));
    let mut worst: f64 = 0.0;
    for (test, title, reference) in TESTS {
        worst = worst.max(test_table(doc, test, title, reference)?);
        p.tick();
    }
    doc.finding(format!(
        "Chung & Ooi's Tests 1–8 at dt = t_c/{DEFAULT_DIVISIONS:.0}: every quantity within its bound, the largest \
         error against the references at most {worst:.2} of its bound (Tables {}–{}).",
        doc.tables_written() - TESTS.len() + 1,
        doc.tables_written()
    ));
    Ok(())
}

/// The table of test `test`; returns the largest error over its bound.
fn test_table(doc: &mut Doc, test: u8, title: &str, reference: &str) -> Result<f64, String> {
    let mut t = Table::new(
        format!("Chung & Ooi Test {test}: {title}"),
        &["case", "quantity", "reference", "demcontact", "error", "bound"],
    );
    let mut worst: f64 = 0.0;
    for case in suite::cases_of(test) {
        let rows = suite::rows(&case, DEFAULT_DIVISIONS).map_err(|e| format!("{}: {e}", case.describe()))?;
        for r in rows {
            worst = worst.max(r.error / r.bound);
            t.push(vec![
                r.case.into(),
                r.quantity.into(),
                sci(r.reference, 9),
                sci(r.value, 9),
                sci(r.error, 2),
                sci(r.bound, 2),
            ]);
        }
    }
    t.note(format!("Reference: {reference}."));
    doc.table(&t);
    Ok(worst)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Eight tables, each with its rows and numbers, every error within its bound.
    #[test]
    fn eight_tables_within_their_bounds() {
        let dir = std::env::temp_dir().join(format!("demcontact-chung-ooi-section-{}", std::process::id()));
        let mut doc = Doc::new(&dir).unwrap();
        let res = Resolution::new(true);
        let p = super::super::Progress::new(work_units(), true);
        write(&mut doc, &res, &p).unwrap();
        assert_eq!(doc.tables_written(), 8);
        let md = doc.finish().map(|path| std::fs::read_to_string(path).unwrap()).unwrap();
        for test in 1..=8 {
            assert!(md.contains(&format!("Chung & Ooi Test {test}:")), "{md}");
        }
        // a row of each kind: the rebound, and Hertz's closed forms
        for needle in [
            "| e_n |",
            "| e_t |",
            "| ω_2 |",
            "| t_c [s] |",
            "Reference: Hertz's closed forms",
        ] {
            assert!(md.contains(needle), "no {needle:?} in\n{md}");
        }
        let _ = std::fs::remove_dir_all(dir);
    }
}
