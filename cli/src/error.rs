//! The error of a CLI command, and the one place where the core's parameter
//! names become the CLI's flags.

use demcontact::Error;

/// An error of a command: a message for stderr and the process exit code
/// (2 = bad argument, as clap's own parse errors; 1 = run-time failure).
#[derive(Debug)]
pub struct CliError {
    pub message: String,
    pub code: i32,
}

impl CliError {
    /// A bad argument or combination of arguments (exit code 2).
    pub fn usage(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            code: 2,
        }
    }
    /// A failure that is not the user's input (I/O, ...; exit code 1).
    pub fn runtime(message: impl Into<String>) -> CliError {
        CliError {
            message: message.into(),
            code: 1,
        }
    }
    /// A core error met while using the value of `flag` (e.g. the damping
    /// calibrated from `--restitution`): the message names the flag of the
    /// core parameter it names ([`FLAGS`]), else `flag`, and keeps the
    /// core's text (parameter, value, allowed range). A time step refused by
    /// the core is `--dt`'s.
    pub fn core(e: Error, flag: &'static str) -> CliError {
        CliError::core_dt(e, flag, "--dt")
    }
    /// [`CliError::core`] where the time steps come from `dt_flag` (the grid
    /// of `accuracy`, from `--largest-dt`).
    pub fn core_dt(e: Error, flag: &'static str, dt_flag: &'static str) -> CliError {
        let named = match &e {
            Error::InvalidParameter { parameter, .. } | Error::InvalidChoice { parameter, .. } => {
                if *parameter == "dt" {
                    dt_flag
                } else {
                    flag_of(parameter).unwrap_or(flag)
                }
            }
            Error::Unstable { .. } => dt_flag,
            _ => flag,
        };
        CliError::usage(format!("{named}: {e}"))
    }
}

/// The CLI flag that gives each parameter the core names in its messages.
/// (Pair constants are the flags they are made from: both bodies carry the
/// same --young, --poisson, --radius and mass.)
pub const FLAGS: &[(&str, &str)] = &[
    ("restitution", "--restitution"),
    ("damping", "--damping"),
    ("normal_stiffness", "--stiffness"),
    ("reference_speed", "--speed"),
    ("impact_speed", "--speed"),
    ("tolerance", "--target-error"),
    ("young_i", "--young"),
    ("young_j", "--young"),
    ("effective_young", "--young"),
    ("poisson_i", "--poisson"),
    ("poisson_j", "--poisson"),
    ("radius_i", "--radius"),
    ("radius_j", "--radius"),
    ("effective_radius", "--radius"),
    ("mass_i", "--mass"),
    ("mass_j", "--mass"),
    ("effective_mass", "--mass"),
    ("dt", "--dt"),
];

/// The flag of a core parameter name ([`FLAGS`]).
pub fn flag_of(parameter: &str) -> Option<&'static str> {
    FLAGS.iter().find(|(p, _)| *p == parameter).map(|(_, f)| *f)
}

/// Errors of the library met outside a flag's use (the report, the stability
/// table): exit code 2 with the library's message, prefixed with the flag of
/// the parameter it names, if any.
impl From<Error> for CliError {
    fn from(e: Error) -> CliError {
        let flag = match &e {
            Error::InvalidParameter { parameter, .. } => flag_of(parameter),
            _ => None,
        };
        match flag {
            Some(f) => CliError::usage(format!("{f}: {e}")),
            None => CliError::usage(e.to_string()),
        }
    }
}
