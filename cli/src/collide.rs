//! `demcontact collide`: one head-on collision through the library's solvers.

use super::args::{CollideArgs, IntegratorArg, LawArgs, PhysicalArgs};
use super::error::CliError;
use super::table::{fmt_sig, json_f64};
use demcontact::{Body, DampingSpec, Law, LawConfig, NormalModel, Pair};
use demcontact_analysis::collision::{fixed_step, reference, Collision, Outcome};
use serde_json::{json, Map, Value};
use std::fmt::Write as _;

/// The pair of a physical collision: two equal spheres, or a sphere and a wall.
fn physical_pair(model: NormalModel, p: &PhysicalArgs) -> Result<Pair, CliError> {
    let need = |name: &str, v: Option<f64>| {
        v.ok_or_else(|| {
            CliError::usage(format!(
                "--{name} is required with physical parameters for --model {}: give {} (or none of them for normalised units)",
                model.name(),
                required_list(model)
            ))
        })
    };
    let mass = |radius: Option<f64>| -> Result<f64, CliError> {
        match (p.mass, p.density, radius) {
            (Some(m), _, _) => Ok(m),
            (None, Some(rho), Some(r)) => Ok(rho * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3)),
            (None, Some(_), None) => Err(CliError::usage("--density needs --radius (sphere mass = ρ 4/3 π R³)")),
            (None, None, _) => Err(CliError::usage(format!(
                "--mass or --density is required with physical parameters for --model {}: give {}",
                model.name(),
                required_list(model)
            ))),
        }
    };
    match model.info().material_spring {
        false => {
            for (name, v) in [("young", p.young), ("poisson", p.poisson)] {
                if v.is_some() {
                    return Err(CliError::usage(format!(
                        "--{name} does not apply to --model {} (its spring is --stiffness k)",
                        model.name()
                    )));
                }
            }
            need("stiffness", p.stiffness)?;
            let m = mass(p.radius)?;
            // The linear law uses only m*; radius and elastic constants are not
            // used by it, so the pair carries R* from --radius if given and unit
            // values otherwise (they enter no reported quantity).
            let r = p.radius.unwrap_or(1.0);
            let (m_eff, r_eff) = if p.wall { (m, r) } else { (m / 2.0, r / 2.0) };
            Ok(Pair {
                effective_mass: m_eff,
                effective_radius: r_eff,
                effective_young: 1.0,
                effective_shear: 1.0,
                friction: 0.0,
            })
        }
        true => {
            if p.stiffness.is_some() {
                return Err(CliError::usage(format!(
                    "--stiffness does not apply to --model {}: its k = 4/3 E* sqrt(R*) comes from --young, --poisson and --radius",
                    model.name()
                )));
            }
            let young = need("young", p.young)?;
            let poisson = need("poisson", p.poisson)?;
            let radius = need("radius", p.radius)?;
            let m = mass(Some(radius))?;
            let sphere = Body {
                young,
                poisson,
                radius,
                mass: m,
            };
            let other = if p.wall { Body::wall(young, poisson) } else { sphere };
            Pair::from_bodies(&sphere, &other, 0.0).map_err(|e| CliError::core(e, "--young"))
        }
    }
}

fn required_list(m: NormalModel) -> &'static str {
    if m.info().material_spring {
        "--young, --poisson, --radius, --speed and --density (or --mass)"
    } else {
        "--stiffness, --speed and --mass (or --radius and --density)"
    }
}

/// The flag the damping of `args` comes from.
pub fn damping_flag(args: &LawArgs) -> &'static str {
    if args.restitution.is_some() {
        "--restitution"
    } else {
        "--damping"
    }
}

/// The law of `args` with stiffness/reference speed for the given units.
pub fn law(args: &LawArgs, stiffness: f64, speed: f64) -> Result<Law, CliError> {
    let spec = match (args.damping, args.restitution) {
        (Some(d), None) => DampingSpec::Normalised(d),
        (None, Some(e)) => DampingSpec::Restitution(e),
        _ => return Err(CliError::usage("give exactly one of --damping and --restitution")),
    };
    // The linear spring's k; a normalised damping (and a requested e) refers
    // to the impact speed where the model's damping depends on it. Parameters
    // a model does not read are ignored.
    let config = LawConfig::new(args.model, args.separation, spec)
        .with_stiffness(stiffness)
        .with_reference_speed(speed)
        .with_integration(args.integration);
    Law::new(&config).map_err(|e| CliError::core(e, damping_flag(args)))
}

/// The collision described by `args`, and whether it is in physical units.
pub fn collision(args: &LawArgs, p: &PhysicalArgs) -> Result<(Collision, bool), CliError> {
    let flag = damping_flag(args);
    if !p.any() {
        let unit = Collision::normalised(args.model, args.separation, 0.0).map_err(|e| CliError::core(e, flag))?;
        let law = law(args, 1.0, 1.0)?;
        let c = Collision::new(law, unit.pair, 1.0).map_err(|e| CliError::core(e, flag))?;
        return Ok((c, false));
    }
    let pair = physical_pair(args.model, p)?;
    let speed = p.speed.ok_or_else(|| {
        CliError::usage(format!(
            "--speed is required with physical parameters: give {}",
            required_list(args.model)
        ))
    })?;
    let law = law(args, p.stiffness.unwrap_or(0.0), speed)?;
    let c = Collision::new(law, pair, speed).map_err(|e| CliError::core(e, "--speed"))?;
    Ok((c, true))
}

/// Runs the collision with the chosen integrator; `history` asks for samples;
/// `flag` is the flag of the damping (errors of the reference run are its).
pub fn run_collision(
    c: &Collision,
    integrator: IntegratorArg,
    dt: Option<f64>,
    history: bool,
    flag: &'static str,
) -> Result<Outcome, CliError> {
    match integrator {
        IntegratorArg::Reference => {
            if dt.is_some() {
                return Err(CliError::usage(
                    "--dt applies only to --integrator verlet or rk4 (the reference integrator is adaptive)",
                ));
            }
            if history {
                reference::solve_with_history(c, 400)
            } else {
                reference::solve(c)
            }
            .map_err(|e| CliError::core(e, flag))
        }
        IntegratorArg::Verlet | IntegratorArg::Rk4 => {
            let dt =
                dt.ok_or_else(|| CliError::usage("--dt is required with --integrator verlet or rk4: a time step > 0"))?;
            let dt_error = |e| CliError::core(e, "--dt");
            if integrator == IntegratorArg::Rk4 {
                return fixed_step::solve_rk4(c, dt).map_err(dt_error);
            }
            let step = fixed_step::FixedStep { dt, initial_gap: 0.0 };
            if history {
                fixed_step::solve_with_history(c, &step)
            } else {
                fixed_step::solve(c, &step)
            }
            .map_err(dt_error)
        }
    }
}

/// `demcontact collide`.
pub fn run(args: &CollideArgs) -> Result<String, CliError> {
    let (c, physical) = collision(&args.law, &args.physical)?;
    let integrator = args.integrator.unwrap_or(if args.dt.is_some() {
        IntegratorArg::Verlet
    } else {
        IntegratorArg::Reference
    });
    let flag = damping_flag(&args.law);
    let nrm = c.normalise().map_err(|e| CliError::core(e, flag))?;
    // The reference solution alongside a fixed-step run: its error at this
    // dt, and the contact time that bounds the number of steps.
    let reference = if integrator == IntegratorArg::Reference {
        None
    } else {
        Some(reference::solve(&c).map_err(|e| CliError::core(e, flag))?)
    };
    if let (Some(r), Some(dt)) = (&reference, args.dt) {
        check_step_count(r.contact_time, nrm.scales.time, dt, physical, "--dt")?;
    }
    let out = run_collision(&c, integrator, args.dt, args.history.is_some(), flag)?;
    if let (Some(path), Some(h)) = (&args.history, &out.history) {
        let mut csv = String::from("t,overlap,overlap_rate,normal_force\n");
        for s in h {
            let _ = writeln!(
                csv,
                "{:e},{:e},{:e},{:e}",
                s.t, s.overlap, s.overlap_rate, s.normal_force
            );
        }
        std::fs::write(path, csv)
            .map_err(|e| CliError::runtime(format!("cannot write --history {}: {e}", path.display())))?;
    }
    let stable_dt = fixed_step::stable_timestep(&c).ok();

    let mut j = match serde_json::to_value(&out) {
        Ok(Value::Object(m)) => m,
        _ => Map::new(),
    };
    j.remove("history");
    j.insert("units".into(), json!(if physical { "SI" } else { "normalised" }));
    j.insert("impact_speed".into(), json_f64(c.impact_speed));
    j.insert("effective_mass".into(), json_f64(c.pair.effective_mass));
    let (k, q) = c.spring_and_dashpot();
    j.insert("spring_constant".into(), json_f64(k));
    j.insert("dashpot_coefficient".into(), json_f64(q));
    if let Some(e) = args.law.restitution {
        j.insert("requested_restitution".into(), json_f64(e));
    }
    j.insert("scales".into(), serde_json::to_value(nrm.scales).unwrap_or(Value::Null));
    let s = nrm.scales;
    j.insert(
        "normalised".into(),
        json!({
            "contact_time": json_f64(out.contact_time / s.time),
            "peak_force": json_f64(out.peak_force / s.force),
            "peak_force_time": json_f64(out.peak_force_time / s.time),
            "attractive_impulse": json_f64(out.attractive_impulse / s.impulse),
            "attractive_duration": json_f64(out.attractive_duration / s.time),
            "max_overlap": json_f64(out.max_overlap / s.overlap),
            "final_overlap": json_f64(out.final_overlap / s.overlap),
        }),
    );
    if let Some(dt) = args.dt {
        j.insert("dt".into(), json_f64(dt));
        j.insert("dt_over_t0".into(), json_f64(dt / s.time));
    }
    j.insert("stable_dt".into(), stable_dt.map(json_f64).unwrap_or(Value::Null));
    if let Some(r) = &reference {
        let rel = |a: f64, b: f64| if b != 0.0 { (a - b) / b } else { a - b };
        j.insert(
            "reference".into(),
            json!({
                "restitution": json_f64(r.restitution),
                "contact_time": json_f64(r.contact_time),
                "peak_force": json_f64(r.peak_force),
                "error_restitution": json_f64(out.restitution - r.restitution),
                "relative_error_contact_time": json_f64(rel(out.contact_time, r.contact_time)),
                "relative_error_peak_force": json_f64(rel(out.peak_force, r.peak_force)),
            }),
        );
    }
    if let Some(p) = &args.history {
        j.insert("history_file".into(), json!(p.display().to_string()));
    }

    if args.json {
        return Ok(serde_json::to_string_pretty(&Value::Object(j)).unwrap_or_default() + "\n");
    }
    Ok(text(&out, &c, physical, stable_dt, reference.as_ref(), args))
}

/// A fixed-step run of a contact lasting `contact_time` (or, if it never
/// ends, a few `time_scale`s) with step `dt` takes at most the solvers'
/// [`fixed_step::MAX_STEPS`] steps: a smaller dt is refused before the run,
/// naming `flag` and the smallest dt allowed, instead of running that many
/// steps to fail.
pub fn check_step_count(
    contact_time: f64,
    time_scale: f64,
    dt: f64,
    physical: bool,
    flag: &'static str,
) -> Result<(), CliError> {
    let duration = if contact_time.is_finite() && contact_time > 0.0 {
        contact_time
    } else {
        time_scale
    };
    let max = fixed_step::MAX_STEPS as f64;
    if duration / dt <= max {
        return Ok(());
    }
    let unit = if physical { "s" } else { "t0" };
    Err(CliError::usage(format!(
        "{flag}: dt = {dt:e} {unit} is too small: the contact lasts {duration:e} {unit}, {:e} steps of it, more \
         than the {max:e} steps a fixed-step run may take: allowed range [{:e}, stability limit) {unit}",
        duration / dt,
        duration / max
    )))
}

fn text(
    o: &Outcome,
    c: &Collision,
    physical: bool,
    stable_dt: Option<f64>,
    reference: Option<&Outcome>,
    args: &CollideArgs,
) -> String {
    let (ut, uf, ui, ux) = if physical {
        (" s", " N", " N s", " m")
    } else {
        (" t0", " m* v0/t0", " m* v0", " v0 t0")
    };
    let sep = o.separation.name();
    let g = |x: f64| fmt_sig(x, 10);
    let mut s = String::new();
    let mut line = |k: &str, v: String| {
        let _ = writeln!(s, "{k:<22}{v}");
    };
    line("model", format!("{} (separation: {sep})", o.model));
    let dname = c.law.normal_model().info().damping_label;
    line("damping", format!("{} = {}", dname, g(o.damping)));
    if let Some(e) = args.law.restitution {
        line("requested e", g(e));
    }
    line(
        "integrator",
        match args.dt {
            Some(dt) => format!("{} (dt = {}{ut})", o.integrator, fmt_sig(dt, 6)),
            None => o.integrator.to_string(),
        },
    );
    line(
        "units",
        if physical {
            format!(
                "SI (v0 = {} m/s, m* = {} kg)",
                g(c.impact_speed),
                g(c.pair.effective_mass)
            )
        } else {
            "normalised (m* = k = v0 = 1)".into()
        },
    );
    if physical {
        if let Ok(n) = c.normalise() {
            line(
                "scales",
                format!(
                    "t0 = {} s, δ0 = {} m, force {} N",
                    fmt_sig(n.scales.time, 6),
                    fmt_sig(n.scales.overlap, 6),
                    fmt_sig(n.scales.force, 6)
                ),
            );
        }
    }
    line("restitution e", g(o.restitution));
    line(
        "separated",
        if o.separated {
            "yes".into()
        } else {
            "no: the bodies stick (overlap criterion, overdamped)".into()
        },
    );
    line("contact time", format!("{}{ut}", g(o.contact_time)));
    line(
        "peak force",
        format!("{}{uf} at t = {}{ut}", g(o.peak_force), g(o.peak_force_time)),
    );
    line("max overlap", format!("{}{ux}", g(o.max_overlap)));
    line("final overlap", format!("{}{ux}", g(o.final_overlap)));
    line(
        "attraction",
        format!(
            "impulse {}{ui} over {}{ut}",
            g(o.attractive_impulse),
            g(o.attractive_duration)
        ),
    );
    line("steps", o.steps.to_string());
    if let Some(dt) = stable_dt {
        line("stable dt", format!("{}{ut} (host scheme)", fmt_sig(dt, 6)));
    }
    if let Some(r) = reference {
        line(
            "reference",
            format!(
                "e = {}, contact time = {}{ut}, peak force = {}{uf}",
                g(r.restitution),
                g(r.contact_time),
                g(r.peak_force)
            ),
        );
        line("error in e", format!("{:+.3e}", o.restitution - r.restitution));
    }
    if let Some(p) = &args.history {
        line("history", format!("written to {}", p.display()));
    }
    s
}
