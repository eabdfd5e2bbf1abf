//! The core's host-identical prediction for head-on pairs of equal spheres
//! (`collision::fixed_step::solve`, the scheme LIGGGHTS runs: the force at
//! the step's overlap and half-step velocity, or its step average), for the
//! time-to-solution benchmark (bench/liggghts/time_to_solution.sh), which
//! compares it with the e the host gives for a few pairs. The law is built
//! as tests/hosts/step_average.rs builds it (force criterion, Mindlin
//! tangential spring, which carries no force head-on).
//!
//!   cargo run --release --example host_prediction -- LAW INTEGRATION E YOUNG POISSON \
//!       RADIUS DENSITY SPEED DT GAP...
//!
//! LAW tsuji|hertz|linear (linear: stiffness 2e4 N/m, as the benchmark's deck;
//! hertz: reference speed = SPEED), INTEGRATION point|step_average; prints
//! one line per GAP (initial surface gap [m]): the gap and e.
use demcontact::{Body, DampingSpec, Integration, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
use demcontact_analysis::collision::fixed_step::{self, FixedStep};
use demcontact_analysis::collision::Collision;

/// Spring stiffness of `law linear` in the benchmark's deck [N/m].
const LINEAR_K: f64 = 2e4;

fn main() {
    if let Err(e) = run() {
        eprintln!("host_prediction: {e}");
        std::process::exit(2);
    }
}

fn number(args: &[String], i: usize, name: &str) -> Result<f64, String> {
    let s = args.get(i).ok_or(format!("missing {name}"))?;
    s.parse::<f64>()
        .map_err(|_| format!("{name} must be a number, got {s:?}"))
}

fn run() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: host_prediction LAW INTEGRATION E YOUNG POISSON RADIUS DENSITY SPEED DT GAP...";
    if args.len() < 10 {
        return Err(usage.into());
    }
    let law = *NormalModel::ALL.iter().find(|m| m.name() == args[0]).ok_or(format!(
        "LAW must be one of {:?}",
        NormalModel::ALL.iter().map(|m| m.name()).collect::<Vec<_>>()
    ))?;
    let integration = *Integration::ALL
        .iter()
        .find(|i| i.name() == args[1])
        .ok_or(format!("INTEGRATION must be one of {:?}", Integration::NAMES))?;
    let e = number(&args, 2, "E")?;
    let young = number(&args, 3, "YOUNG")?;
    let poisson = number(&args, 4, "POISSON")?;
    let radius = number(&args, 5, "RADIUS")?;
    let density = number(&args, 6, "DENSITY")?;
    let speed = number(&args, 7, "SPEED")?;
    let dt = number(&args, 8, "DT")?;
    let mut config = LawConfig::new(law, Separation::Force, DampingSpec::Restitution(e))
        .with_tangential(TangentialModel::Mindlin, 0.0)
        .with_integration(integration);
    match law {
        NormalModel::Linear => config = config.with_stiffness(LINEAR_K),
        NormalModel::Hertz | NormalModel::Viscoelastic => config = config.with_reference_speed(speed),
        NormalModel::Tsuji => {}
    }
    let law = Law::new(&config).map_err(|e| e.to_string())?;
    let body = Body::sphere(young, poisson, radius, density);
    let pair = Pair::from_bodies(&body, &body, 0.5).map_err(|e| e.to_string())?;
    let c = Collision::new(law, pair, speed).map_err(|e| e.to_string())?;
    for i in 9..args.len() {
        let gap = number(&args, i, "GAP")?;
        let o = fixed_step::solve(&c, &FixedStep { dt, initial_gap: gap }).map_err(|e| e.to_string())?;
        if !o.separated {
            return Err(format!("no separation at gap {gap:e}"));
        }
        println!("{gap:.17e} {:.17e}", o.restitution);
    }
    Ok(())
}
