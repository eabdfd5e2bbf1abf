//! demcontact: DEM contact laws (work in progress; see issue 2).
