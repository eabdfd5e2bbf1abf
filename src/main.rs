//! `demcontact`: command-line front end of the contact-law core (see docs/cli.md).

// Work in progress: the commands are wired to the core as it lands.
#![allow(dead_code)]

mod cli;
mod report;

fn main() {}
