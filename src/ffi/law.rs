//! Laws: `dc_law_config` and the parameter values (`dc_values`) they are
//! built from, the opaque `dc_law`, its calibration, time step and
//! properties.

use super::args::{non_null, non_null_mut};
pub use super::contact::dc_law;
use super::errors::{dc_dialect, dc_error, dc_status, fail, render_into, DC_OK};
use super::names::{dc_integration, dc_normal_model, dc_separation, dc_tangential_model};
use super::names::{DC_TANGENTIAL_LINEAR, DC_TANGENTIAL_MINDLIN, DC_TANGENTIAL_NONE};
use super::parameters::dc_values;
use super::{dc_pair, dc_stiffness};
use crate::error::{shown, Error};
use crate::host_step::step_report::{self, StepReport};
use crate::law::{DampingSpec, Integration, Law, LawConfig, NormalModel, Separation, TangentialModel};
use crate::parameter::table::{Quantity, Shown};
use crate::parameter::{id, words::Dialect};
use std::ffi::c_char;

pub type dc_damping_kind = i32;
pub const DC_DAMPING_NONE: dc_damping_kind = 0;
pub const DC_DAMPING_NORMALISED: dc_damping_kind = 1;
pub const DC_DAMPING_RESTITUTION: dc_damping_kind = 2;
pub const DC_DAMPING_COEFFICIENT: dc_damping_kind = 3;

/// `dc_law_config`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct dc_law_config {
    pub normal_model: dc_normal_model,
    pub separation: dc_separation,
    pub damping_kind: dc_damping_kind,
    pub tangential_model: dc_tangential_model,
    pub damping_value: f64,
    pub normal_stiffness: f64,
    pub reference_speed: f64,
    pub tangential_stiffness: f64,
    pub tangential_damping_ratio: f64,
    pub contact_time: f64,
    pub tangential_restitution: f64,
    pub integration: dc_integration,
    /// The tangential spring's step (the table's `tangential_increment`, by
    /// index): 0 end_point (first order, the default), 1 drift_mean (second
    /// order).
    pub tangential_increment: i32,
}

pub(crate) fn normal_model(v: dc_normal_model) -> Result<NormalModel, Error> {
    match usize::try_from(v).ok().and_then(NormalModel::from_index) {
        Some(m) => Ok(m),
        None => Err(Error::InvalidChoice {
            parameter: "normal_model",
            value: v as i64,
            // From the registry, not a list kept here: the count and the names.
            allowed: "0 to dc_normal_model_count() - 1 (the DC_NORMAL_* constants; dc_normal_model_name names them)",
        }),
    }
}

pub(crate) fn separation(v: dc_separation) -> Result<Separation, Error> {
    match usize::try_from(v).ok().and_then(Separation::from_index) {
        Some(s) => Ok(s),
        None => Err(Error::InvalidChoice {
            parameter: "separation",
            value: v as i64,
            allowed: "0 to dc_separation_count() - 1 (the DC_SEPARATION_* constants; dc_separation_name names them)",
        }),
    }
}

fn integration(v: dc_integration) -> Result<Integration, Error> {
    match usize::try_from(v).ok().and_then(Integration::from_index) {
        Some(s) => Ok(s),
        None => Err(Error::InvalidChoice {
            parameter: "integration",
            value: v as i64,
            allowed: "0 to dc_integration_count() - 1 (the DC_INTEGRATION_* constants; dc_integration_name names them)",
        }),
    }
}

impl dc_law_config {
    /// The Rust configuration this C configuration describes.
    pub fn to_config(&self) -> Result<LawConfig, Error> {
        let damping = match self.damping_kind {
            DC_DAMPING_NONE => DampingSpec::None,
            DC_DAMPING_NORMALISED => DampingSpec::Normalised(self.damping_value),
            DC_DAMPING_RESTITUTION => DampingSpec::Restitution(self.damping_value),
            DC_DAMPING_COEFFICIENT => DampingSpec::Coefficient(self.damping_value),
            v => {
                return Err(Error::InvalidChoice {
                    parameter: "damping_kind",
                    value: v as i64,
                    allowed: "DC_DAMPING_NONE (0), _NORMALISED (1), _RESTITUTION (2), _COEFFICIENT (3)",
                })
            }
        };
        let tangential = match self.tangential_model {
            DC_TANGENTIAL_NONE => TangentialModel::None,
            DC_TANGENTIAL_LINEAR => TangentialModel::Linear {
                stiffness: self.tangential_stiffness,
            },
            DC_TANGENTIAL_MINDLIN => TangentialModel::Mindlin,
            v => {
                return Err(Error::InvalidChoice {
                    parameter: "tangential_model",
                    value: v as i64,
                    allowed: "DC_TANGENTIAL_NONE (0), _LINEAR (1), _MINDLIN (2)",
                })
            }
        };
        Ok(LawConfig {
            normal: normal_model(self.normal_model)?,
            separation: separation(self.separation)?,
            damping,
            normal_stiffness: self.normal_stiffness,
            reference_speed: self.reference_speed,
            tangential,
            tangential_damping_ratio: self.tangential_damping_ratio,
            contact_time: self.contact_time,
            tangential_restitution: self.tangential_restitution,
            integration: integration(self.integration)?,
            tangential_increment: match usize::try_from(self.tangential_increment)
                .ok()
                .and_then(|k| crate::law::TangentialIncrement::ALL.get(k))
            {
                Some(k) => *k,
                None => {
                    return Err(Error::InvalidChoice {
                        parameter: "tangential_increment",
                        value: i64::from(self.tangential_increment),
                        allowed: "0 (end_point) or 1 (drift_mean): the choices of DC_PARAMETER_TANGENTIAL_INCREMENT",
                    })
                }
            },
        })
    }
}

impl From<&LawConfig> for dc_law_config {
    /// The C configuration of a Rust one (the inverse of
    /// [`dc_law_config::to_config`]); fields the config does not use are 0.
    fn from(c: &LawConfig) -> Self {
        let (damping_kind, damping_value) = match c.damping {
            DampingSpec::None => (DC_DAMPING_NONE, 0.0),
            DampingSpec::Normalised(d) => (DC_DAMPING_NORMALISED, d),
            DampingSpec::Restitution(e) => (DC_DAMPING_RESTITUTION, e),
            DampingSpec::Coefficient(q) => (DC_DAMPING_COEFFICIENT, q),
        };
        let (tangential_model, tangential_stiffness) = match c.tangential {
            TangentialModel::None => (DC_TANGENTIAL_NONE, 0.0),
            TangentialModel::Linear { stiffness } => (DC_TANGENTIAL_LINEAR, stiffness),
            TangentialModel::Mindlin => (DC_TANGENTIAL_MINDLIN, 0.0),
        };
        dc_law_config {
            normal_model: c.normal.index() as dc_normal_model,
            separation: c.separation.index() as dc_separation,
            damping_kind,
            tangential_model,
            damping_value,
            normal_stiffness: c.normal_stiffness,
            reference_speed: c.reference_speed,
            tangential_stiffness,
            tangential_damping_ratio: c.tangential_damping_ratio,
            contact_time: c.contact_time,
            tangential_restitution: c.tangential_restitution,
            integration: c.integration.index() as dc_integration,
            tangential_increment: c.tangential_increment.index() as i32,
        }
    }
}

/// A `NoSolution` of a calibration or solver behind the C ABI, named by
/// the input it was asked for. The solver's own words follow, unless they
/// are about its internals (`name = value` of its variables, which mean
/// nothing to the caller): then what failed is said in the caller's terms.
pub(crate) fn naming(parameter: &'static str, value: f64) -> impl FnOnce(Error) -> Error {
    move |e| match e {
        Error::NoSolution(why) => {
            let why = if why.contains(" = ") {
                "the reference collision solver found no end of the contact for it (its state is not finite or it \
                 did not converge)"
                    .to_string()
            } else {
                why
            };
            Error::NoSolution(format!("{parameter} = {}: {why}", shown(value)))
        }
        // The verified damping range (and the e it reaches), under the C
        // name; another parameter's range (e.g. normal_stiffness with
        // contact_time) keeps its name.
        Error::OutOfRange {
            parameter: "damping" | "restitution",
            value,
            allowed,
        } => Error::OutOfRange {
            parameter,
            value,
            allowed,
        },
        Error::Rule { error, message } => {
            // a restitution no damping gives: the rule's words alone (the
            // calibration's own, which the Rust message keeps, name its
            // variables)
            let message = if error.rule == crate::parameter::Rule::NoDamping {
                crate::parameter::words::Dialect::CORE.rule(&error)
            } else {
                message
            };
            // the table's name of the damping (restitution,
            // normalised_damping, damping_coefficient) is the C config's
            // damping_value
            let name = error.parameter.info().name;
            let message = match message.strip_prefix(name) {
                Some(rest) if parameter == "damping_value" && DAMPING.contains(&error.parameter) => {
                    format!("{parameter}{rest} ({name})")
                }
                _ => message,
            };
            Error::Rule { error, message }
        }
        e => e,
    }
}

/// The table's parameters that a `dc_law_config` gives as `damping_value`.
const DAMPING: [crate::parameter::Parameter; 3] = [
    crate::parameter::id::RESTITUTION,
    crate::parameter::id::NORMALISED_DAMPING,
    crate::parameter::id::DAMPING_COEFFICIENT,
];

/// A law for the C ABI: a calibrated damping that is not finite (e.g. for
/// a subnormal e) would make every contact fail, so it is refused here,
/// naming the request.
fn handle(law: Law, parameter: &'static str, value: f64) -> Result<*mut dc_law, Error> {
    if let Some(d) = law.normalised_damping() {
        if !d.is_finite() {
            return Err(Error::NoSolution(format!(
                "{parameter} = {}: the calibrated damping is {d}, not finite",
                shown(value)
            )));
        }
    }
    Ok(Box::into_raw(Box::new(dc_law::new(law))))
}

export! {
    total unsafe fn dc_law_config_default(config: *mut dc_law_config) -> () [or ()] {
        if let Some(c) = config.as_mut() {
            // The Rust default is the one definition of the defaults.
            *c = dc_law_config::from(&LawConfig::default());
        }
    }
}

export! {
    guarded fn dc_law_new(config: *const dc_law_config, law: *mut *mut dc_law, err: *mut dc_error) [err] {
        let out = non_null_mut(law, "law")?;
        *out = std::ptr::null_mut();
        let config = non_null(config, "config")?;
        let cfg = config.to_config()?;
        let l = Law::new(&cfg).map_err(naming("damping_value", config.damping_value))?;
        *out = handle(l, "damping_value", config.damping_value)?;
        Ok(())
    }
}

export! {
    /// The law of parameter values, every rule of the parameter table
    /// checked (`crate::parameter`).
    guarded fn dc_law_from_values(values: *const dc_values, law: *mut *mut dc_law, err: *mut dc_error) [err] {
        let out = non_null_mut(law, "law")?;
        *out = std::ptr::null_mut();
        let v = non_null(values, "values")?;
        let e = v.get(crate::parameter::id::RESTITUTION).unwrap_or(f64::NAN);
        let l = Law::from_values(v).map_err(naming("restitution", e))?;
        *out = handle(l, "restitution", e)?;
        Ok(())
    }
}

export! {
    /// The parameter values a configuration gives (`LawConfig::values`: the
    /// choices, the damping as the parameter of its kind, each number that
    /// is not 0 and that the composition reads): for a host that keeps a
    /// law's configuration (an archive) and builds the law again from values.
    guarded fn dc_values_of_config(config: *const dc_law_config, values: *mut dc_values, err: *mut dc_error) [err] {
        let out = non_null_mut(values, "values")?;
        let cfg = non_null(config, "config")?.to_config()?;
        *out = cfg.values();
        Ok(())
    }
}

export! {
    /// The configuration a law was composed from (after the parameter
    /// rules: the tangential model a friction switched on, the elastic form
    /// of e = 1), e.g. for a host to recognise a law it has already built.
    guarded fn dc_law_get_config(law: *const dc_law, config: *mut dc_law_config, err: *mut dc_error) [err] {
        let law = &non_null(law, "law")?.law;
        *non_null_mut(config, "config")? = dc_law_config::from(law.config());
        Ok(())
    }
}

export! {
    total unsafe fn dc_law_free(law: *mut dc_law) -> () [or ()] {
        if !law.is_null() {
            drop(Box::from_raw(law));
        }
    }
}

export! {
    guarded fn dc_law_normalised_damping(law: *const dc_law, damping: *mut f64, err: *mut dc_error) [err] {
        let law = &non_null(law, "law")?.law;
        let out = non_null_mut(damping, "damping")?;
        *out = law.normalised_damping().ok_or_else(|| {
            Error::NoSolution(format!(
                "damping_kind = {DC_DAMPING_COEFFICIENT} (DC_DAMPING_COEFFICIENT): the law has a physical dashpot \
                 coefficient, its normalised damping depends on the pair"
            ))
        })?;
        Ok(())
    }
}

export! {
    /// `dc_law_stiffness`: the contact's stiffnesses at `overlap` (see
    /// [`Law::stiffness`]). A host calls it per contact and step (YADE's
    /// time steppers read kn and ks, LIGGGHTS's rolling models kn and kt),
    /// so it is kept lean as `dc_law_evaluate` is: pointer checks, the two
    /// stiffnesses and the check of the result; the error is built and
    /// formatted only on the error path, inside `fail`. It cannot panic:
    /// null tests, loads, `f64` arithmetic and `sqrt`.
    hot fn dc_law_stiffness(
        law: *const dc_law,
        pair: *const dc_pair,
        overlap: f64,
        stiffness: *mut dc_stiffness,
        err: *mut dc_error
    ) -> dc_status {
        if law.is_null() || pair.is_null() || stiffness.is_null() {
            let parameter = if law.is_null() {
                "law"
            } else if pair.is_null() {
                "pair"
            } else {
                "stiffness"
            };
            return fail(err, || Error::NullPointer { parameter });
        }
        let (law, pair) = (&(*law).law, &*pair);
        match law.stiffness_if_valid(pair, overlap) {
            Some(k) => {
                *stiffness = k;
                DC_OK
            }
            None => fail(err, || match law.stiffness(pair, overlap) {
                Err(e) => e,
                Ok(_) => Error::NoSolution("the stiffnesses were refused, then accepted".into()),
            }),
        }
    }
}

export! {
    guarded fn dc_law_stable_timestep(
        law: *const dc_law,
        pair: *const dc_pair,
        max_impact_speed: f64,
        dt: *mut f64,
        err: *mut dc_error
    ) [err] {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let out = non_null_mut(dt, "dt")?;
        let limit = law.stable_timestep(pair, max_impact_speed)?;
        // An infinite limit (a Hertz stiffness at the vanishing overlap of a
        // tiny speed) or 0 (a stiffness or mass ratio that overflows) is no
        // time step: named by the speed and the pair field that scale it.
        if !(limit.is_finite() && limit > 0.0) {
            return Err(Error::NoStableStep {
                limit,
                effective_radius: pair.effective_radius,
                effective_mass: pair.effective_mass,
                max_impact_speed,
            });
        }
        *out = limit;
        Ok(())
    }
}

export! {
    /// `dc_law_check_timestep`: a host's time step against the stable step
    /// of the law's contacts of `pair` at the law's `max_impact_speed`
    /// ([`Law::check_timestep`]), or at `max_impact_speed` if it is not 0:
    /// `DC_UNSTABLE` with the numbers as data.
    guarded fn dc_law_check_timestep(
        law: *const dc_law,
        pair: *const dc_pair,
        dt: f64,
        max_impact_speed: f64,
        err: *mut dc_error
    ) [err] {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        if max_impact_speed == 0.0 {
            law.check_timestep(pair, dt)
        } else {
            law.check_timestep_at(pair, dt, max_impact_speed)
        }
    }
}

export! {
    /// `dc_check_timestep`: a host's time step, whatever the law: finite and
    /// > 0, else DC_INVALID_ARGUMENT with rule DC_RULE_TIME_STEP_VALUE and
    /// dt in `value` (`crate::error::time_step`), which `dc_error_render`
    /// names with the dialect's name of the time step.
    guarded fn dc_check_timestep(dt: f64, err: *mut dc_error) [err] {
        crate::error::time_step(dt)?;
        Ok(())
    }
}

export! {
    /// `dc_law_max_impact_speed`: the speed the law's time-step check
    /// assumes (NaN for a NULL law).
    total unsafe fn dc_law_max_impact_speed(law: *const dc_law) -> f64 [or f64::NAN] {
        law.as_ref().map_or(f64::NAN, |l| l.law.max_impact_speed())
    }
}

export! {
    guarded fn dc_law_normal_force_parts(
        law: *const dc_law,
        pair: *const dc_pair,
        overlap: f64,
        overlap_rate: f64,
        spring_force: *mut f64,
        damping_force: *mut f64,
        err: *mut dc_error
    ) [err] {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let spring = non_null_mut(spring_force, "spring_force")?;
        let damping = non_null_mut(damping_force, "damping_force")?;
        if !(overlap.is_finite() && overlap >= 0.0) {
            return Err(Error::invalid("overlap", overlap, "[0, inf)"));
        }
        if !overlap_rate.is_finite() {
            return Err(Error::invalid("overlap_rate", overlap_rate, "finite"));
        }
        law.check_pair(pair)?;
        let (fs, fd) = law.normal_force_parts(pair, overlap, overlap_rate);
        if !(fs.is_finite() && fd.is_finite()) {
            return Err(Error::NoSolution(format!(
                "overlap = {}, overlap_rate = {}: the normal force overflows (not finite)",
                shown(overlap),
                shown(overlap_rate)
            )));
        }
        *spring = fs;
        *damping = fd;
        Ok(())
    }
}

export! {
    guarded fn dc_calibrate(
        model: dc_normal_model,
        separation_: dc_separation,
        restitution: f64,
        damping: *mut f64,
        err: *mut dc_error
    ) [err] {
        let out = non_null_mut(damping, "damping")?;
        let d = crate::calibration::calibrate(normal_model(model)?, separation(separation_)?, restitution)
            .map_err(naming("restitution", restitution))?;
        if !(d.is_finite() && d >= 0.0) {
            return Err(Error::NoSolution(format!(
                "restitution = {}: the calibrated damping is {d}, not finite and >= 0",
                shown(restitution)
            )));
        }
        *out = d;
        Ok(())
    }
}

export! {
    guarded fn dc_restitution(
        model: dc_normal_model,
        separation_: dc_separation,
        damping: f64,
        restitution: *mut f64,
        err: *mut dc_error
    ) [err] {
        let out = non_null_mut(restitution, "restitution")?;
        let e = crate::calibration::restitution(normal_model(model)?, separation(separation_)?, damping)
            .map_err(naming("damping", damping))?;
        if !(e.is_finite() && (0.0..=1.0).contains(&e)) {
            return Err(Error::NoSolution(format!(
                "damping = {}: the restitution is {e}, not in [0, 1]",
                shown(damping)
            )));
        }
        *out = e;
        Ok(())
    }
}

/// `dc_model_info`: what hosts need to know about a normal model.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct dc_model_info {
    /// p of the elastic force F_s = k δ^p (LIGGGHTS's `stressStrainExponent`).
    pub stress_strain_exponent: f64,
    /// 1 if the model reads `dc_law_config::normal_stiffness`, else 0.
    pub uses_normal_stiffness: u32,
    /// 1 if the model reads `dc_law_config::reference_speed`, else 0.
    pub uses_reference_speed: u32,
}

/// The host-facing properties of `model`, from its registry row
/// (`ModelInfo` of its model file).
pub fn model_info(model: NormalModel) -> dc_model_info {
    let info = model.info();
    let reads = |p| info.reads.iter().any(|r| r.parameter == p);
    dc_model_info {
        stress_strain_exponent: info.stress_strain_exponent,
        uses_normal_stiffness: u32::from(reads(crate::parameter::id::NORMAL_STIFFNESS)),
        uses_reference_speed: u32::from(reads(crate::parameter::id::REFERENCE_SPEED)),
    }
}

export! {
    guarded fn dc_law_info(model: dc_normal_model, info: *mut dc_model_info, err: *mut dc_error) [err] {
        let out = non_null_mut(info, "info")?;
        *out = model_info(normal_model(model)?);
        Ok(())
    }
}

/// `dc_step_report`: what a host's time step costs (see
/// [`crate::host_step::step_report`]).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct dc_step_report {
    pub impact_speed: f64,
    pub dt: f64,
    pub contact_time: f64,
    pub steps_per_contact: f64,
    pub error: f64,
    pub error_other: f64,
    pub advised_dt: f64,
    pub tolerance: f64,
    pub stable_dt: f64,
    pub normalised_damping: f64,
    pub time_scale: f64,
    pub integration: dc_integration,
    pub other_integration: dc_integration,
    pub phases: u32,
    pub reserved: u32,
}

impl From<&StepReport> for dc_step_report {
    fn from(r: &StepReport) -> Self {
        dc_step_report {
            impact_speed: r.impact_speed,
            dt: r.dt,
            contact_time: r.contact_time,
            steps_per_contact: r.steps_per_contact,
            error: r.error,
            error_other: r.error_other,
            advised_dt: r.advised_dt,
            tolerance: step_report::TOLERANCE,
            stable_dt: r.stable_dt,
            normalised_damping: r.normalised_damping,
            time_scale: r.time_scale,
            integration: r.integration as dc_integration,
            other_integration: step_report::other(r.integration) as dc_integration,
            phases: step_report::PHASES as u32,
            reserved: 0,
        }
    }
}

export! {
    /// `dc_law_step_report`: the numbers of a host's time-step report for
    /// `law`'s contacts of `pair` at the host's `dt`, hit at
    /// `max_impact_speed` (0: the law's own).
    guarded fn dc_law_step_report(
        law: *const dc_law,
        pair: *const dc_pair,
        dt: f64,
        max_impact_speed: f64,
        report: *mut dc_step_report,
        err: *mut dc_error
    ) [err] {
        let law = &non_null(law, "law")?.law;
        let pair = non_null(pair, "pair")?;
        let out = non_null_mut(report, "report")?;
        let speed = if max_impact_speed == 0.0 { law.max_impact_speed() } else { max_impact_speed };
        law.check_pair(pair)?;
        crate::pair::require("effective_mass", pair.effective_mass, "(0, inf), for the time-step report")?;
        *out = dc_step_report::from(&step_report::step_report(law, pair, dt, speed)?);
        Ok(())
    }
}

/// The line of a host's time-step report in the dialect `d`, about
/// `subject` ("contacts between atom types 1 and 2"; "" for none): the
/// numbers of `r` with 4 significant digits in the host's names and units.
pub fn step_report_line(r: &dc_step_report, d: &Dialect<'_>, subject: &str) -> String {
    let time = |t: f64| d.figure(t, Quantity::Time);
    // the host's own inputs as it gave them
    let given = |x: f64, q: Quantity| {
        let unit = d.units.of(q);
        if unit.is_empty() {
            format!("{}", Shown(x))
        } else {
            format!("{} {unit}", Shown(x))
        }
    };
    let integration = |i: dc_integration| d.setting(id::INTEGRATION, f64::from(i));
    let error = |e: f64| {
        if e.is_finite() {
            format!("{e:.3e}")
        } else if e.is_nan() {
            format!(
                "not run (t_c/dt > {})",
                Shown(crate::host_step::step_report::MAX_RUN_STEPS)
            )
        } else {
            "inf (a run gains energy)".to_string()
        }
    };
    let about = if subject.is_empty() {
        String::new()
    } else {
        format!(" of {subject}")
    };
    let contact = if r.contact_time.is_finite() {
        format!("{} = {:.1} steps", time(r.contact_time), r.steps_per_contact)
    } else {
        "inf (the contact sticks)".to_string()
    };
    let advice = if r.advised_dt.is_finite() {
        format!("{} <= {}", d.time_step, time(r.advised_dt))
    } else {
        "a step below 1e-7 t0 (none found above)".to_string()
    };
    format!(
        "time step{about}: {} = {}, contact time t_c {contact} at {} = {}; worst |Δe| over {} touch phases {} ({}), \
         {} ({}); |Δe| <= {} ({}) needs {advice}; stable below {}",
        d.time_step,
        given(r.dt, Quantity::Time),
        d.name(id::MAX_IMPACT_SPEED),
        given(r.impact_speed, Quantity::Speed),
        r.phases,
        error(r.error),
        integration(r.integration),
        error(r.error_other),
        integration(r.other_integration),
        crate::error::shown(r.tolerance),
        integration(r.integration),
        time(r.stable_dt),
    )
}

export! {
    /// `dc_step_report_render`: the line of a host's time-step report in
    /// the host's words.
    guarded fn dc_step_report_render(
        report: *const dc_step_report,
        dialect: *const dc_dialect,
        subject: *const c_char,
        out: *mut c_char,
        capacity: usize,
        err: *mut dc_error
    ) [err] {
        let r = non_null(report, "report")?;
        render_into(dialect, subject, out, capacity, |d, s| step_report_line(r, d, s))
    }
}
