//! Report sections 4 and 5: integrator accuracy (work–precision) and the
//! stiff/extreme table, from `demcontact::accuracy` and `demcontact::stability`.

use super::doc::Doc;
use super::{Progress, Resolution};

pub fn work_units(_res: &Resolution) -> u64 {
    0
}

pub fn write(_doc: &mut Doc, _res: &Resolution, _p: &Progress) -> Result<(), String> {
    Ok(())
}
