//! `demcontact calibrate`: damping from a requested restitution.

use super::args::{CalibrateArgs, SeparationArg};
use super::table::{fmt_sig, json_f64};
use super::CliError;
use demcontact::calibration;
use demcontact::collision::{reference, Collision};
use demcontact::{NormalModel, Separation};
use serde_json::json;
use std::fmt::Write as _;

/// `demcontact calibrate`.
pub fn run(args: &CalibrateArgs) -> Result<String, CliError> {
    let model: NormalModel = args.model.into();
    let separation: Separation = args.separation.into();
    let e = args.restitution;
    let damping = calibration::calibrate(model, separation, e)?;
    // Independent check: the reference collision solver with this damping.
    let check = reference::solve(&Collision::normalised(model, separation, damping)?)?.restitution;
    // The paper's point (Fig. 6): the same damping under the other criterion.
    let other = match args.separation {
        SeparationArg::Overlap => Separation::Force,
        SeparationArg::Force => Separation::Overlap,
    };
    let e_other = calibration::restitution(model, other, damping)?;
    let other_name = match other {
        Separation::Overlap => "overlap",
        Separation::Force => "force",
    };
    let (symbol, meaning) = match model {
        NormalModel::Linear => ("a", "a = q / (2 sqrt(m* k)) (Zhang & Whiten eq. 2)"),
        NormalModel::Hertz => (
            "b",
            "b = q t0 / m* at the impact speed v0 (t0 from Zhang & Whiten eqs. 7-8)",
        ),
        NormalModel::Tsuji => (
            "alpha",
            "alpha in F = k d^1.5 + alpha sqrt(m* k) d^0.25 d' (Zhang & Whiten eq. 6), m* convention",
        ),
    };
    if args.json {
        let mut j = json!({
            "model": demcontact::collision::model_name(model),
            "separation": match separation { Separation::Overlap => "overlap", Separation::Force => "force" },
            "restitution": json_f64(e),
            "damping": json_f64(damping),
            "damping_symbol": symbol,
            "damping_meaning": meaning,
            "reference_restitution": json_f64(check),
            "other_separation": other_name,
            "other_separation_restitution": json_f64(e_other),
        });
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
    let _ = writeln!(
        s,
        "  the same damping under the {other_name} criterion gives e = {}",
        fmt_sig(e_other, 6)
    );
    Ok(s)
}
