//! The `demcontact` command line: argument definitions, commands, output.

pub mod args;
pub mod table;
