//! `demcontact calibrate`: damping from a requested restitution.

use super::args::CalibrateArgs;
use super::error::CliError;
use super::table::{fmt_sig, json_f64};
use demcontact::calibration;
use demcontact::{NormalModel, Separation};
use demcontact_analysis::collision::{reference, Collision};
use serde_json::json;
use std::fmt::Write as _;

/// `demcontact calibrate`.
pub fn run(args: &CalibrateArgs) -> Result<String, CliError> {
    let model: NormalModel = args.model;
    let separation: Separation = args.separation;
    let e = args.restitution;
    // every step works from the damping calibrated for --restitution
    let flag = |e| CliError::core(e, "--restitution");
    let damping = calibration::calibrate(model, separation, e).map_err(flag)?;
    // Independent check: the reference collision solver with this damping.
    let unit = Collision::normalised(model, separation, damping).map_err(flag)?;
    let check = reference::solve(&unit).map_err(flag)?.restitution;
    // The paper's point (Fig. 6): the same damping under the other criterion.
    let other = separation.other();
    // A damping beyond the other criterion's verified range has no e there:
    // said so, not an error of the request (which the criterion asked for meets).
    let e_other = calibration::restitution(model, other, damping);
    let other_name = other.name();
    let (symbol, meaning) = (model.damping_symbol(), model.damping_meaning());
    if args.json {
        let mut j = json!({
            "model": model.name(),
            "separation": separation.name(),
            "restitution": json_f64(e),
            "damping": json_f64(damping),
            "damping_symbol": symbol,
            "damping_meaning": meaning,
            "reference_restitution": json_f64(check),
            "other_separation": other_name,
            "other_separation_restitution": e_other.as_ref().map_or(serde_json::Value::Null, |x| json_f64(*x)),
        });
        if let Err(why) = &e_other {
            j["other_separation_outside"] = json!(why.to_string());
        }
        if model == NormalModel::Tsuji {
            // Tsuji et al. (1992) wrote alpha with the particle mass; for two equal
            // spheres m* = m/2, so alpha(particle mass) = alpha(m*) / sqrt(2).
            j["damping_particle_mass_equal_spheres"] = json_f64(damping / 2f64.sqrt());
        }
        return Ok(serde_json::to_string_pretty(&j).unwrap_or_default() + "\n");
    }
    let mut s = String::new();
    let g = |x: f64| fmt_sig(x, 15);
    let _ = writeln!(s, "{symbol} = {}", g(damping));
    let _ = writeln!(s, "  meaning: {meaning}");
    if model == NormalModel::Tsuji {
        let _ = writeln!(
            s,
            "  Tsuji's own convention (particle mass, two equal spheres): alpha = {}",
            g(damping / 2f64.sqrt())
        );
    }
    let _ = writeln!(s, "  reference solver with this damping: e = {}", g(check));
    let _ = match &e_other {
        Ok(x) => writeln!(
            s,
            "  the same damping under the {other_name} criterion gives e = {}",
            fmt_sig(*x, 6)
        ),
        Err(why) => writeln!(
            s,
            "  the same damping is outside the {other_name} criterion's verified range, which gives no e: {why}"
        ),
    };
    Ok(s)
}
