//! `demcontact`: command-line front end of the contact-law core and its
//! analysis (see docs/cli.md): argument definitions, commands, output, and
//! the report (`report/`). Neither the library hosts load nor the analysis
//! library carries any of it.

mod accuracy;
mod args;
mod calibrate;
mod collide;
mod error;
mod parameters;
mod report;
mod stability;
mod table;

use args::{Cli, Command};
use clap::Parser;
use error::CliError;
use std::io::Write;

/// Runs a parsed command line; returns what to print on stdout.
fn run(cli: &Cli) -> Result<String, CliError> {
    match &cli.command {
        Command::Collide(a) => collide::run(a),
        Command::Calibrate(a) => calibrate::run(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Stability(a) => stability::run(a),
        Command::Report(a) => report::run(a),
        Command::Parameters(a) => parameters::run(a).map_err(CliError::runtime),
    }
}

fn main() {
    let args = args::Cli::parse(); // parse errors: message naming the flag, exit 2
    match run(&args) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            // A closed pipe (e.g. `| head`) is not an error of ours.
            let _ = stdout.write_all(out.as_bytes());
            let _ = stdout.flush();
        }
        Err(e) => {
            eprintln!("error: {}", e.message);
            std::process::exit(e.code);
        }
    }
}
