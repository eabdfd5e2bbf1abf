//! Command-line arguments (clap derive). Parse errors name the flag and exit with code 2.

use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use clap::{ArgGroup, Args, Parser, Subcommand, ValueEnum};
use demcontact::{Integration, NormalModel, Separation};
use std::path::PathBuf;

/// DEM contact laws done right: collide two particles, calibrate damping,
/// measure integrator accuracy and stability, write the full report.
#[derive(Debug, Parser)]
#[command(name = "demcontact", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// One head-on collision of two spheres (or a sphere and a wall): restitution,
    /// contact time, peak force, attraction.
    Collide(CollideArgs),
    /// The normalised damping (a, b or alpha) that gives a requested restitution.
    Calibrate(CalibrateArgs),
    /// Error of the fixed-step integrators in e, contact time and peak force against
    /// dt and CPU time; the largest dt that meets a requested error.
    Accuracy(AccuracyArgs),
    /// Stiff and extreme cases: every case gives finite results or a clear error.
    Stability(StabilityArgs),
    /// Everything in one folder: report.md with tables and SVG plots.
    Report(ReportArgs),
    /// The parameter table in a host's names, as Markdown (the host docs'
    /// parameter tables are this output).
    Parameters(ParametersArgs),
}

/// The `--model` values: the registry's names (src/model/mod.rs), each with
/// its force law as help.
pub fn model_parser() -> impl TypedValueParser<Value = NormalModel> {
    PossibleValuesParser::new(
        NormalModel::ALL
            .iter()
            .map(|m| PossibleValue::new(m.name()).help(m.info().formula)),
    )
    .map(|name| name.parse::<NormalModel>().expect("a name of the registry"))
}

/// The `--integration` values.
pub fn integration_parser() -> impl TypedValueParser<Value = Integration> {
    PossibleValuesParser::new(
        Integration::ALL
            .iter()
            .map(|s| PossibleValue::new(s.name()).help(s.meaning())),
    )
    .map(|name| name.parse::<Integration>().expect("a name of the registry"))
}

/// The `--separation` values.
pub fn separation_parser() -> impl TypedValueParser<Value = Separation> {
    PossibleValuesParser::new(
        Separation::ALL
            .iter()
            .map(|s| PossibleValue::new(s.name()).help(s.meaning())),
    )
    .map(|name| name.parse::<Separation>().expect("a name of the registry"))
}

/// Integrator of the collision.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Adaptive high-order integration with event location (near machine precision)
    Reference,
    /// Velocity Verlet with a fixed step, as DEM hosts do (force once per step,
    /// contact end checked once per step)
    Verlet,
    /// Classical RK4 with a fixed step, contact end located inside the step
    /// (the more accurate alternative a host cannot use)
    Rk4,
}

/// Text format of tables.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TableFormat {
    /// Aligned plain text
    Text,
    /// Markdown table
    Markdown,
    /// JSON
    Json,
}

/// Model, criterion and damping of a law.
#[derive(Debug, Clone, Args)]
#[command(group(ArgGroup::new("damping_spec").required(true).args(["damping", "restitution"])))]
pub struct LawArgs {
    /// Normal model
    #[arg(long, value_parser = model_parser())]
    pub model: NormalModel,
    /// Separation criterion
    #[arg(long, value_parser = separation_parser())]
    pub separation: Separation,
    /// Normalised damping: a = q/(2 sqrt(m* k)) (linear), α (tsuji, m* convention) or
    /// b = q t0/m* (hertz); >= 0
    #[arg(long, value_name = "A", value_parser = damping, allow_hyphen_values = true)]
    pub damping: Option<f64>,
    /// Requested coefficient of restitution e in (0, 1]; the damping is calibrated
    /// exactly for the model and the separation criterion
    #[arg(long, value_name = "E", value_parser = restitution, allow_hyphen_values = true)]
    pub restitution: Option<f64>,
    /// How the host scheme (--integrator verlet) evaluates the law once a step
    #[arg(long, value_parser = integration_parser(), default_value = "point")]
    pub integration: Integration,
}

/// Physical parameters of the colliding pair. With none of them the collision runs in
/// normalised units (m* = k = v0 = 1). Each lies in [`PHYSICAL_RANGE`].
#[derive(Debug, Clone, Default, Args)]
pub struct PhysicalArgs {
    /// Young's modulus E [Pa] of both bodies (hertz, tsuji), in [1e-20, 1e20]
    #[arg(long, value_name = "PA", value_parser = physical, allow_hyphen_values = true)]
    pub young: Option<f64>,
    /// Poisson's ratio ν of both bodies, in (-1, 0.5] (hertz, tsuji)
    #[arg(long, value_name = "NU", value_parser = poisson, allow_hyphen_values = true)]
    pub poisson: Option<f64>,
    /// Sphere radius R [m], in [1e-20, 1e20]
    #[arg(long, value_name = "M", value_parser = physical, allow_hyphen_values = true)]
    pub radius: Option<f64>,
    /// Density ρ [kg/m³] (sphere mass = ρ 4/3 π R³), in [1e-20, 1e20]
    #[arg(long, value_name = "KG_M3", value_parser = physical, allow_hyphen_values = true, conflicts_with = "mass")]
    pub density: Option<f64>,
    /// Sphere mass m [kg] (instead of --density), in [1e-20, 1e20]
    #[arg(long, value_name = "KG", value_parser = physical, allow_hyphen_values = true)]
    pub mass: Option<f64>,
    /// Linear spring stiffness k [N/m] (linear), in [1e-20, 1e20]
    #[arg(long, value_name = "N_M", value_parser = physical, allow_hyphen_values = true)]
    pub stiffness: Option<f64>,
    /// Impact speed v0 [m/s]: normal relative velocity before the contact, in [1e-20, 1e20]
    #[arg(long, value_name = "M_S", value_parser = physical, allow_hyphen_values = true)]
    pub speed: Option<f64>,
    /// A sphere against a rigid flat wall of the same material, instead of two equal spheres
    #[arg(long)]
    pub wall: bool,
}

impl PhysicalArgs {
    /// True when any physical parameter was given.
    pub fn any(&self) -> bool {
        self.young.is_some()
            || self.poisson.is_some()
            || self.radius.is_some()
            || self.density.is_some()
            || self.mass.is_some()
            || self.stiffness.is_some()
            || self.speed.is_some()
            || self.wall
    }
}

#[derive(Debug, Clone, Args)]
pub struct CollideArgs {
    #[command(flatten)]
    pub law: LawArgs,
    #[command(flatten)]
    pub physical: PhysicalArgs,
    /// Integrator (default: reference; `--dt` alone selects verlet)
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// Time step of the verlet/rk4 integrator, > 0 (seconds, or t0 in normalised units)
    #[arg(long, value_name = "DT", value_parser = positive, allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Write the force/overlap/velocity history as CSV to this file
    #[arg(long, value_name = "FILE")]
    pub history: Option<PathBuf>,
    /// Print JSON instead of text
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Args)]
pub struct CalibrateArgs {
    /// Normal model
    #[arg(long, value_parser = model_parser())]
    pub model: NormalModel,
    /// Separation criterion
    #[arg(long, value_parser = separation_parser())]
    pub separation: Separation,
    /// Requested coefficient of restitution e in (0, 1]
    #[arg(long, value_name = "E", value_parser = restitution, allow_hyphen_values = true)]
    pub restitution: f64,
    /// Print JSON instead of text
    #[arg(long)]
    pub json: bool,
}

/// Integrators of an accuracy study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorChoice {
    /// The host scheme (velocity Verlet, force once per step)
    Verlet,
    /// Fixed-step RK4 with the contact end located inside the step
    Rk4,
    /// The host scheme with the step-averaged force (the law's integration step_average)
    StepAverage,
    /// Verlet and RK4
    Both,
    /// Verlet, step average and RK4
    All,
}

#[derive(Debug, Clone, Args)]
pub struct AccuracyArgs {
    /// Normal model (default: all)
    #[arg(long, value_parser = model_parser())]
    pub model: Option<NormalModel>,
    /// Separation criterion (default: both)
    #[arg(long, value_parser = separation_parser())]
    pub separation: Option<Separation>,
    /// Restitution e in (0, 1] the damping is calibrated for, per model and criterion
    #[arg(long, value_name = "E", value_parser = restitution, allow_hyphen_values = true, default_value_t = 0.5)]
    pub restitution: f64,
    /// Normalised damping (a, b or α) instead of --restitution, >= 0
    #[arg(long, value_name = "A", value_parser = damping, allow_hyphen_values = true)]
    pub damping: Option<f64>,
    /// Integrators to study
    #[arg(long, value_enum, default_value_t = IntegratorChoice::Both)]
    pub integrator: IntegratorChoice,
    /// Number of time steps, from --largest-dt down by a factor sqrt(2) each
    #[arg(long, value_name = "N", default_value_t = 14, value_parser = points, allow_hyphen_values = true)]
    pub points: u32,
    /// Largest normalised time step dt/t0 of the study, > 0
    #[arg(long, value_name = "DT", value_parser = positive, allow_hyphen_values = true, default_value_t = 0.1)]
    pub largest_dt: f64,
    /// Touch phases per dt for the host scheme (the error depends on where in a step the touch falls)
    #[arg(long, value_name = "P", default_value_t = 8, value_parser = phases, allow_hyphen_values = true)]
    pub phases: u32,
    /// dt advisor: the largest dt whose error in e stays below ERR, in [1e-10, 1)
    /// (needs --model and --separation; with physical parameters dt is in seconds)
    #[arg(long, value_name = "ERR", value_parser = target_error, allow_hyphen_values = true)]
    pub target_error: Option<f64>,
    #[command(flatten)]
    pub physical: PhysicalArgs,
    /// Output format
    #[arg(long, value_enum, default_value_t = TableFormat::Text)]
    pub format: TableFormat,
    /// Same as --format json
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Args)]
pub struct StabilityArgs {
    /// Output format
    #[arg(long, value_enum, default_value_t = TableFormat::Text)]
    pub format: TableFormat,
    /// Same as --format json
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Clone, Args)]
pub struct ReportArgs {
    /// Output folder (created if missing)
    #[arg(long, value_name = "DIR", default_value = "report")]
    pub out: PathBuf,
    /// Coarser grids and fewer integrator runs (seconds instead of a minute); for tests
    #[arg(long)]
    pub quick: bool,
    /// No progress bar
    #[arg(long)]
    pub no_progress: bool,
}

// Value parsers: clap prefixes their messages with the flag ("invalid
// value 'x' for '--speed <M_S>': ..."); each message states the allowed
// range. Where the range is the core's rule (restitution, damping, poisson,
// tolerance) the parser checks only that the text is a finite number and the
// core checks the range (its message is mapped to the flag, src/cli/error.rs).

/// A finite number, or a message with the flag's allowed range.
fn number(s: &str, allowed: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("{s} is not finite: allowed range {allowed}")),
        Err(_) => Err(format!("'{s}' is not a number: allowed range {allowed}")),
    }
}

/// A whole number in [lo, hi].
fn count(s: &str, lo: u32, hi: u32) -> Result<u32, String> {
    match s.trim().parse::<u32>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(format!(
            "'{s}' is out of range: allowed range: whole numbers in [{lo}, {hi}]"
        )),
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = number(s, "(0, inf)")?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{s} is out of range: allowed range (0, inf)"))
    }
}

/// The range of every physical parameter (--young, --radius, --density,
/// --mass, --stiffness, --speed) in its SI unit: any combination of values in
/// it keeps the collision's mass ρ 4/3 π R³, its overlap, time and force
/// scales (docs/physics.md, "Normal models", normalised forms) and the
/// products that form them within about 1e±140, far from overflow (1e308)
/// and from the subnormals (below 1e-308); a value outside it is refused here
/// rather than ending in a non-finite scale.
pub const PHYSICAL_RANGE: (f64, f64) = (1e-20, 1e20);

/// A physical parameter: a finite number in [`PHYSICAL_RANGE`].
pub fn physical(s: &str) -> Result<f64, String> {
    let (lo, hi) = PHYSICAL_RANGE;
    let allowed = format!("[{lo:e}, {hi:e}] (keeps the collision's scales within double precision)");
    let v = number(s, &allowed)?;
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(format!("{s} is out of range: allowed range {allowed}"))
    }
}

/// A requested restitution (the range is the core's: (0, 1]).
pub fn restitution(s: &str) -> Result<f64, String> {
    number(s, "(0, 1]")
}

/// A normalised damping (the range is the core's: [0, inf)).
pub fn damping(s: &str) -> Result<f64, String> {
    number(s, "[0, inf)")
}

/// Poisson's ratio (the range is the core's: (-1, 0.5]).
pub fn poisson(s: &str) -> Result<f64, String> {
    number(s, "(-1, 0.5]")
}

/// The dt advisor's tolerance (the range is the core's: [1e-10, 1)).
pub fn target_error(s: &str) -> Result<f64, String> {
    number(s, "[1e-10, 1)")
}

/// Number of time steps of an accuracy study.
pub fn points(s: &str) -> Result<u32, String> {
    count(s, 1, 60)
}

/// Touch phases per time step of an accuracy study.
pub fn phases(s: &str) -> Result<u32, String> {
    count(s, 1, 1000)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn clap_definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn value_parsers() {
        assert_eq!(restitution("0.5"), Ok(0.5));
        for bad in ["NaN", "inf", "abc", ""] {
            assert!(restitution(bad).unwrap_err().contains("(0, 1]"), "{bad}");
            assert!(positive(bad).unwrap_err().contains("(0, inf)"), "{bad}");
        }
        assert!(positive("0").is_err());
        assert!(positive("-1").unwrap_err().contains("(0, inf)"));
        assert_eq!(positive("1e-3"), Ok(1e-3));
        assert_eq!(physical("1e20"), Ok(1e20));
        assert!(physical("1e21").unwrap_err().contains("[1e-20, 1e20]"));
        assert!(physical("1e-320").is_err());
        assert_eq!(points("60"), Ok(60));
        assert!(points("-1").unwrap_err().contains("[1, 60]"));
    }

    #[test]
    fn damping_and_restitution_exclude_each_other() {
        let r = Cli::try_parse_from([
            "demcontact",
            "collide",
            "--model",
            "linear",
            "--separation",
            "force",
            "--damping",
            "0.1",
            "--restitution",
            "0.5",
        ]);
        assert!(r.is_err());
        let r = Cli::try_parse_from(["demcontact", "collide", "--model", "linear", "--separation", "force"]);
        assert!(r.is_err());
    }
}

#[derive(Debug, Clone, Args)]
pub struct ParametersArgs {
    /// Whose names: core, liggghts, yade or lammps
    #[arg(long, value_name = "HOST", default_value = "core", value_parser = ["core", "liggghts", "yade", "lammps"])]
    pub host: String,
    /// Rewrite the parameter table of each host's doc in DIR (lammps.md,
    /// liggghts.md, yade.md, between their `<!-- parameters --host H -->`
    /// markers) instead of printing one table
    #[arg(long, value_name = "DIR")]
    pub write_docs: Option<std::path::PathBuf>,
}
