//! Report section 5: the stiff/extreme table from `demcontact_analysis::stability`.

use super::doc::Doc;
use super::{Progress, Resolution};
use crate::stability::stability_table;
use demcontact_analysis::stability;

pub fn work_units() -> u64 {
    stability::cases().len() as u64
}

pub fn write(doc: &mut Doc, _res: &Resolution, p: &Progress) -> Result<(), String> {
    p.section("stiff and extreme cases");
    doc.heading(2, "5. Stiff and extreme cases");
    doc.para(
        "Steel spheres from 1 µm to 1 m, soft spheres, impact speeds from 1e-6 to 1e3 m/s, mass ratios up to 1e6 \
         and walls, damping from 0 to 50 (overdamped) and e from 0.01 to 1, each solved by the reference solver and \
         by the host scheme; invalid inputs must be rejected. This section always runs every case (also with \
         `--quick`); `demcontact stability --format markdown` prints the same table.",
    );
    let mut rows = Vec::new();
    for case in stability::cases() {
        rows.push(stability::run(&case));
        p.tick();
    }
    doc.table(&stability_table(&rows));
    let failed = rows.iter().filter(|r| !r.ok).count();
    let invalid = rows.iter().filter(|r| r.case.must_fail).count();
    let solved: Vec<_> = rows.iter().filter(|r| r.reference.is_some()).collect();
    let refused = solved.iter().filter(|r| r.unstable_detected).count();
    doc.finding(format!(
        "Stiff and extreme cases (steel spheres of 1 µm to 1 m, speeds 1e-6 to 1e3 m/s, mass ratios to 1e6, damping \
         to 50): {} of {} cases pass every check, {invalid} invalid inputs among them rejected with an error naming \
         the parameter; the host scheme refused dt = 1.5 dt_stable as unstable in {refused} of {} solved cases \
         (Table {}).",
        rows.len() - failed,
        rows.len(),
        solved.len(),
        doc.tables_written()
    ));
    Ok(())
}
