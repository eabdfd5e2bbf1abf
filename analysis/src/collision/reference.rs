//! The core's `demcontact::host_step::reference` (moved there so that the hosts' time-step
//! report can run it through the C ABI), under its analysis path.

pub use demcontact::host_step::reference::*;
