//! Report section 5: the stiff/extreme table from `demcontact::stability`.

use super::doc::Doc;
use super::{Progress, Resolution};
use crate::cli::stability::stability_table;
use demcontact::stability;

pub fn work_units() -> u64 {
    stability::cases().len() as u64
}

pub fn write(doc: &mut Doc, _res: &Resolution, p: &Progress) -> Result<(), String> {
    p.section("stiff and extreme cases");
    doc.heading(2, "5. Stiff and extreme cases");
    doc.para(
        "Steel spheres from 1 µm to 1 m, soft spheres, impact speeds from 1e-6 to 1e3 m/s, mass ratios up to 1e6 \
         and walls, damping from 0 to 50 (overdamped) and e from 0.01 to 1, each solved by the reference solver and \
         by the host scheme; invalid inputs must be rejected. The full table is the same with every case (no \
         `--quick` subset): `demcontact stability --format markdown`.",
    );
    let mut rows = Vec::new();
    for case in stability::cases() {
        rows.push(stability::run(&case));
        p.tick();
    }
    doc.table(&stability_table(&rows));
    Ok(())
}
