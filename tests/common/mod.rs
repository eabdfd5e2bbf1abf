//! The one module of helpers shared by the core's test targets: each
//! `tests/NAME.rs` that needs them says `mod common;` and uses
//! `common::c_abi` (calling the C ABI from Rust) or `common::cli` (running
//! the `demcontact` binary, in the test targets of the
//! demcontact-cli package). A helper used by one target stays in that
//! target. (The host tests' helpers are tests/liggghts/harness.rs and
//! tests/yade/common.rs, with tests/hosts/workspace.rs.)

#![allow(dead_code)]

pub mod c_abi;
pub mod cli;
