//! The `demcontact` command line: argument definitions, commands, output.

//! The report (`report/`) is part of the CLI: the library that hosts load
//! carries none of it.

pub mod accuracy;
pub mod args;
pub mod calibrate;
pub mod collide;
pub mod error;
pub mod parameters;
pub mod report;
pub mod stability;
pub mod table;

use args::{Cli, Command};
pub use error::CliError;

/// Runs a parsed command line; returns what to print on stdout.
pub fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Collide(a) => collide::run(a),
        Command::Calibrate(a) => calibrate::run(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Stability(a) => stability::run(a),
        Command::Report(a) => report::run(a),
        Command::Parameters(a) => Ok(parameters::run(a)),
    }
}
