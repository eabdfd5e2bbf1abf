//! Bad input in real YADE: every bad parameter raises a Python exception
//! naming it (YADE keeps running), errors found inside the interaction loop
//! stop the run and are raised when it returns (never crashing YADE; more
//! in tests/yade_loop.rs), and the ABI self-check refuses to run
//! (RuntimeError saying why) when a probe does not match.
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

#[path = "hosts/messages.rs"]
mod messages;

use serde_json::Value;

fn load(path: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn yade_bad_parameters_raise_naming_the_parameter() {
    let dir = common::scratch("errors");
    let out = dir.join("results.json");
    let (_, stderr) = common::run_yade(&dir, 1, "errors.py", &[out.to_str().unwrap()]);
    let r = load(&out);
    // (case, exception type, words the message must contain)
    let expect: &[(&str, &str, &[&str])] = &[
        (
            "law",
            "ValueError",
            &[".law", "foo", "allowed names linear, hertz, tsuji"],
        ),
        ("separation", "ValueError", &[".separation", "sometimes"]),
        // the core's message, its parameter in the attribute's name
        (
            "integration",
            "ValueError",
            &[
                "Ip2_FrictMat_FrictMat_DemContactPhys.integration = \"midpoint\" is invalid",
                "allowed names point, step_average",
            ],
        ),
        ("tangential", "ValueError", &[".tangential", "sticky"]),
        ("en_zero", "ValueError", &[".en = 0", "(0, 1]"]),
        ("en_above_one", "ValueError", &[".en = 1.5", "(0, 1]"]),
        ("en_negative", "ValueError", &[".en = -0.2"]),
        ("en_nan", "ValueError", &[".en = NaN"]),
        ("kn_negative", "ValueError", &[".kn = -1"]),
        // omitted, named as omitted with its alternative (never "kn = 0")
        (
            "kn_missing",
            "ValueError",
            &["law='linear' needs Ip2_FrictMat_FrictMat_DemContactPhys.kn (or Ip2_FrictMat_FrictMat_DemContactPhys.tc)", "(0, inf)"],
        ),
        ("ks_nan", "ValueError", &[".ks = NaN"]),
        ("positional", "ValueError", &["keyword"]),
        ("material_en", "ValueError", &["DemContactMat.en = 1.5", "(0, 1]"]),
        ("unknown_attribute", "AttributeError", &["colour"]),
        // FrictMat's frictionAngle given to the Ip2: what to write instead
        (
            "friction_angle_keyword",
            "AttributeError",
            &["no attribute 'frictionAngle'", "Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle", "FrictMat.frictionAngle"],
        ),
        (
            "friction_angle_set",
            "AttributeError",
            &["no attribute 'frictionAngle'", "Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle"],
        ),
        (
            "friction_angle_get",
            "AttributeError",
            &["no attribute 'frictionAngle'", "Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle"],
        ),
        (
            "en_string",
            "TypeError",
            &[".en: got a str", "a number or a MatchMaker"],
        ),
        (
            "en_match_bad",
            "ValueError",
            &[".en: MatchMaker match (1, 1, 1.5)", ".en = 1.5", "(0, 1]"],
        ),
        (
            "en_match_zero",
            "ValueError",
            &[".en: MatchMaker algo = 'zero'", ".en = 0", "(0, 1]"],
        ),
        (
            "frict_match_bad",
            "ValueError",
            &[
                ".frictAngle: MatchMaker match (0, 0, -0.3)",
                "friction = -0.309",
                "[0, inf)",
            ],
        ),
        (
            "kn_match_bad",
            "ValueError",
            &[".kn: MatchMaker match (0, 0, -5)", ".kn = -5", "(0, inf)"],
        ),
        ("tc_negative", "ValueError", &[".tc = -1", "(0, inf)"]),
        ("tc_nan", "ValueError", &[".tc = NaN"]),
        // the core's rule: a contact time makes the law linear
        (
            "tc_with_tsuji",
            "ValueError",
            &[
                "Ip2_FrictMat_FrictMat_DemContactPhys.tc = 0.001 is the contact time",
                ".law = 'linear' (the default when Ip2_FrictMat_FrictMat_DemContactPhys.tc is given), not 'tsuji'",
            ],
        ),
        (
            "tc_with_kn",
            "ValueError",
            &[
                ".kn = 10000",
                "cannot be given with Ip2_FrictMat_FrictMat_DemContactPhys.tc",
            ],
        ),
        ("et_above_one", "ValueError", &[".et = 1.5", "(0, 1]"]),
        (
            "et_with_mindlin",
            "ValueError",
            &[
                "Ip2_FrictMat_FrictMat_DemContactPhys.et = 0.5 is the tangential restitution",
                ".tangential = 'linear' (the default when Ip2_FrictMat_FrictMat_DemContactPhys.et is given), \
                 not 'mindlin'",
            ],
        ),
        (
            "et_with_ks",
            "ValueError",
            &[
                ".ks = 100",
                "Ip2_FrictMat_FrictMat_DemContactPhys.et",
            ],
        ),
        (
            "viscel_tc_negative",
            "ValueError",
            &["O.materials[0] (ViscElMat).tc = -0.001", "(0, inf)"],
        ),
        (
            "viscel_en_above_one",
            "ValueError",
            &["O.materials[0] (ViscElMat).en = 1.2", "(0, 1]"],
        ),
        (
            "viscel_et_zero",
            "ValueError",
            &["O.materials[0] (ViscElMat).et = 0", "(0, 1]"],
        ),
        ("set_en", "ValueError", &[".en = 2"]),
        ("set_law", "ValueError", &[".law", "hooke"]),
        (
            "material_young_negative",
            "ValueError",
            &["O.materials[0] (FrictMat).young = -5000000 is invalid: allowed range (0, inf) Pa"],
        ),
        (
            "material_young_nan",
            "ValueError",
            &["O.materials[0] (FrictMat).young = NaN is invalid: allowed range (0, inf) Pa"],
        ),
        (
            "material_poisson_too_large",
            "ValueError",
            &["O.materials[0]", "poisson"],
        ),
        (
            "material_density_negative",
            "ValueError",
            &["O.materials[0]", "density"],
        ),
        (
            "material_friction_negative",
            "ValueError",
            &["O.materials[0] (FrictMat).frictionAngle = -0.3 (friction tan(-0.3)): friction = -0.30933624960962325 is \
               invalid: allowed range [0, inf)"],
        ),
        // the core's messages, passed on by the shim
        (
            "phys_friction_negative",
            "ValueError",
            &[
                "DemContactPhys.friction",
                "friction = -0.5 is invalid: allowed range [0, inf)",
            ],
        ),
        (
            "phys_young_nan",
            "ValueError",
            &[
                "DemContactPhys.effectiveYoung",
                "effective_young = NaN is invalid",
                "Hertz",
            ],
        ),
        (
            "phys_mass_zero",
            "ValueError",
            &[
                "DemContactPhys.effectiveMass",
                "effective_mass = 0 is invalid",
                "(0, inf)",
            ],
        ),
    ];
    for (case, kind, words) in expect {
        let c = &r[*case];
        assert_eq!(c["raised"], *kind, "{case}: {c}");
        let msg = c["message"].as_str().unwrap();
        for w in *words {
            assert!(msg.contains(w), "{case}: message {msg:?} lacks {w:?}");
        }
    }
    assert!(r["valid"]["raised"].is_null(), "a valid Ip2 raised: {}", r["valid"]);
    for valid in ["en_match_valid", "tc_valid"] {
        assert!(r[valid]["raised"].is_null(), "{valid} raised: {}", r[valid]);
    }
    // ViscElMat's tc: the time-step check of the linear law from the contact time
    let big = &r["viscel_dt_too_large"];
    assert_eq!(big["newErrors"], 1, "{big}");
    assert_eq!(big["raised"], "ValueError", "{big}");
    assert_eq!(
        big["message"],
        big["lastError"].as_str().unwrap().to_string() + " (the run stops after iteration 0)"
    );
    assert!(
        big["lastError"]
            .as_str()
            .unwrap()
            .contains("O.dt = 0.0006 s is too large"),
        "{big}"
    );
    assert_eq!(big["force"], serde_json::json!([0.0, 0.0, 0.0]), "{big}");
    // the core's composition rules for a pair of materials, found when the
    // Ip2 builds it: the run stops, no force
    for (case, words) in [
        (
            "pair_friction_ignored",
            &[
                "the friction tan(frictionAngle) = 0.49",
                "for this pair of materials is given but Ip2_FrictMat_FrictMat_DemContactPhys.tangential='none' \
                 makes the contacts frictionless",
                "or give the materials frictionAngle = 0 (or Ip2_FrictMat_FrictMat_DemContactPhys.frictAngle = 0)",
            ][..],
        ),
        (
            "pair_viscel_tc_tsuji",
            &[
                "Ip2_FrictMat_FrictMat_DemContactPhys.tc = 0.001 for this pair of materials (tc, et: the mean of \
                 the two ViscElMat's) is the contact time",
                "not 'tsuji'",
            ][..],
        ),
        (
            "pair_viscel_et_mindlin",
            &[
                "Ip2_FrictMat_FrictMat_DemContactPhys.et = 0.5 for this pair of materials",
                ".tangential = 'linear' (the default when Ip2_FrictMat_FrictMat_DemContactPhys.et is given), \
                 not 'mindlin'",
            ][..],
        ),
        // one material's tc: no mean to take (YADE's ViscElMat rule, the core's give_mean)
        (
            "pair_viscel_one_sided",
            &[
                "tc = 0.001 is given by one body of the pair only (O.materials[0] (ViscElMat), not \
                 O.materials[1]): the pair takes the mean of its two bodies' tc; give tc to both, or set the \
                 pair's own Ip2_FrictMat_FrictMat_DemContactPhys.tc (DC_INVALID_ARGUMENT)",
            ][..],
        ),
    ] {
        let c = &r[case];
        assert_eq!(c["raised"], "ValueError", "{case}: {c}");
        assert_eq!(c["newErrors"], 1, "{case}: {c}");
        assert_eq!(c["force"], serde_json::json!([0.0, 0.0, 0.0]), "{case}: {c}");
        let msg = c["lastError"].as_str().unwrap();
        for w in words {
            assert!(msg.contains(w), "{case}: message {msg:?} lacks {w:?}");
        }
    }
    // frictionless materials with tangential='none'; ViscElMat tc and et
    // (no law named): the linear law with the linear tangential spring
    for case in ["pair_friction_zero", "pair_viscel_linear"] {
        let c = &r[case];
        assert!(c["raised"].is_null() && c["newErrors"] == 0, "{case}: {c}");
    }
    assert_eq!(
        (
            r["pair_viscel_linear"]["tc"].as_f64(),
            r["pair_viscel_linear"]["et"].as_f64()
        ),
        (Some(1e-3), Some(0.5))
    );
    let fine = &r["viscel_dt_fine"];
    assert_eq!(fine["newErrors"], 0, "{fine}");
    assert!(fine["raised"].is_null(), "{fine}");
    assert!(fine["force"][0].as_f64().unwrap() > 0.0, "{fine}");
    assert_eq!(r["en_after_failed_set"], 0.5, "a failed set changed en");
    assert_eq!(r["law_after_failed_set"], "tsuji", "a failed set changed law");
    let l = &r["in_loop"];
    assert!(l["nErrors"].as_i64().unwrap() >= 1, "{l}");
    assert_eq!(l["raised"], "ValueError", "{l}");
    assert_eq!(l["iter"], 1, "the run was not stopped: {l}");
    assert!(l["lastError"].as_str().unwrap().contains("young"), "{l}");
    assert_eq!(
        l["force"],
        serde_json::json!([0.0, 0.0, 0.0]),
        "force applied despite the error: {l}"
    );
    // a negative friction coefficient met by the Ip2 inside the loop
    let l = &r["in_loop_friction"];
    assert!(l["newErrors"].as_i64().unwrap() >= 1, "{l}");
    assert_eq!(l["raised"], "ValueError", "{l}");
    assert_eq!(l["iter"], 1, "the run was not stopped: {l}");
    let msg = l["lastError"].as_str().unwrap();
    assert!(
        msg.contains("Ip2_FrictMat_FrictMat_DemContactPhys")
            && msg.contains("friction = -0.3")
            && msg.contains("is invalid: allowed range [0, inf)"),
        "{l}"
    );
    assert_eq!(l["force"], serde_json::json!([0.0, 0.0, 0.0]), "{l}");
    // failed sets keep the old values; a valid one is taken
    let mu = r["phys_friction_before"].as_f64().unwrap();
    assert!((mu - 0.46f64.tan()).abs() < 1e-15, "{mu}");
    assert_eq!(r["phys_friction_after"], r["phys_friction_before"]);
    assert!(r["phys_young_after"].as_f64().unwrap() > 0.0);
    assert!(
        r["phys_friction_zero"]["raised"].is_null(),
        "{}",
        r["phys_friction_zero"]
    );
    assert_eq!(r["phys_friction_set"], 0.0);
    // the bad-input sweep in YADE: the time-step check (LIGGGHTS's, per new
    // interaction), a DemContactMat with a bad en in a saved file, a
    // foreign Law2, and restitutions no damping reaches (messages name the
    // attribute and no internal)
    // R = 5 mm, E = 5 MPa: the stable step at 10 m/s is about 2e-4 s
    let big = &r["dt_too_large"];
    assert_eq!(big["newErrors"], 1, "{big}");
    assert_eq!(big["raised"], "ValueError", "{big}");
    assert_eq!(big["iter"], 1, "{big}");
    let msg = big["lastError"].as_str().unwrap();
    for w in [
        "O.dt = 0.001",
        "maxImpactSpeed = 10",
        "the limit is",
        "no force applied",
    ] {
        assert!(msg.contains(w), "{w:?} missing in {msg}");
    }
    assert_eq!(big["force"], serde_json::json!([0.0, 0.0, 0.0]), "{big}");
    for ok in ["dt_fine", "dt_slow_impacts"] {
        assert_eq!(r[ok]["newErrors"], 0, "{ok}: {}", r[ok]);
        assert!(r[ok]["raised"].is_null(), "{ok}: {}", r[ok]);
        assert!(r[ok]["force"][0].as_f64().unwrap() != 0.0, "{ok}: no force: {}", r[ok]);
    }
    let tiny = &r["dt_tiny_speed"];
    assert_eq!(tiny["newErrors"], 1, "{tiny}");
    assert_eq!(tiny["raised"], "ValueError", "{tiny}");
    assert!(
        tiny["lastError"].as_str().unwrap().contains("maxImpactSpeed = 1e-300"),
        "{tiny}"
    );
    // a time step that is no time step: YADE's name of it (the core's
    // rule, DC_RULE_TIME_STEP_VALUE), not the core's `dt`
    for (case, shown) in [("dt_zero", "0"), ("dt_nan", "NaN")] {
        let c = &r[case];
        assert_eq!(c["newErrors"], 1, "{case}: {c}");
        assert_eq!(c["raised"], "ValueError", "{case}: {c}");
        let msg = c["lastError"].as_str().unwrap();
        assert!(
            msg.contains(&format!(
                "Ip2_FrictMat_FrictMat_DemContactPhys (bodies 0, 1): O.dt = {shown}: the time step must be finite and > 0 (no force applied)"
            )),
            "{case}: {msg}"
        );
    }
    // the step kept when the interaction was made (2.5e-4 s, m* = 6.5e-4
    // kg), below O.dt = 3e-4 s, after m* was raised 100 times (which raises
    // the core's step now, ~ m*^(2/5)): the core's time-step refusal
    // against the kept step (DC_RULE_TIME_STEP), in YADE's names and units
    let kept = &r["dt_above_kept_step"];
    assert_eq!(kept["newErrors"], 1, "{kept}");
    assert_eq!(kept["raised"], "ValueError", "{kept}");
    let msg = kept["lastError"].as_str().unwrap();
    let m = 100.0 * r["kept_mass"].as_f64().unwrap();
    assert!(
        msg.starts_with(&format!(
            "Law2_ScGeom_DemContactPhys_DemContact (bodies 0, 1): O.dt = 0.0003 s is too large for a stable \
             integration of this contact (R* = 0.0025 m, m* = {m} kg, impacts up to \
             Ip2_FrictMat_FrictMat_DemContactPhys.maxImpactSpeed = 10 m/s): the limit is 0.000253"
        )) && msg.contains(" s (O.dt was raised after the interaction was made"),
        "{msg}"
    );
    let neg = &r["max_impact_speed_negative"];
    assert_eq!(neg["raised"], "ValueError", "{neg}");
    assert!(
        neg["message"].as_str().unwrap().contains(".maxImpactSpeed = -1"),
        "{neg}"
    );
    assert_eq!(r["saved_has_en"], true);
    let loaded = &r["material_en_loaded"];
    assert!(loaded["raised"].is_string(), "en = -3 loaded: {loaded}");
    let msg = loaded["message"].as_str().unwrap();
    assert!(msg.contains("DemContactMat.en = -3") && msg.contains("(0, 1]"), "{msg}");
    // an unknown law name in a saved Ip2: the Ip2's attribute, not the
    // core's parameter name
    assert_eq!(r["saved_has_law"], true);
    let loaded = &r["ip2_law_loaded"];
    assert!(loaded["raised"].is_string(), "law 'sticky' loaded: {loaded}");
    let msg = loaded["message"].as_str().unwrap();
    assert!(
        msg.contains("Ip2_FrictMat_FrictMat_DemContactPhys (loaded): Ip2_FrictMat_FrictMat_DemContactPhys.law = ")
            && msg.contains("sticky")
            && msg.contains("allowed names")
            && !msg.contains("normal_model"),
        "{msg}"
    );
    for case in ["en_no_solution", "en_no_solution_tsuji"] {
        let c = &r[case];
        if c["raised"].is_null() {
            continue; // the core reached it
        }
        let msg = c["message"].as_str().unwrap();
        assert!(msg.contains(".en = 1e-300"), "{case}: {msg}");
        assert!(!msg.contains("NaN") && !msg.contains("t = "), "{case}: {msg}");
    }
    // a foreign Law2 on a one-contact scene: refused the step after the
    // interaction was made (iteration 0), the run stopped after iteration 1,
    // RuntimeError (no input of the Ip2 is at fault)
    let foreign = &r["foreign_law2"];
    assert_eq!(foreign["newErrors"], 1, "{foreign}");
    assert_eq!(foreign["raised"], "RuntimeError", "{foreign}");
    assert_eq!(foreign["iter"], 2, "the run was not stopped: {foreign}");
    let msg = foreign["message"].as_str().unwrap();
    assert!(msg.starts_with(foreign["lastError"].as_str().unwrap()), "{foreign}");
    for w in [
        "DemContactPhys (bodies 0, 1)",
        "Law2_ScGeom_DemContactPhys_DemContact",
        "no demcontact force",
        "the run stops after iteration 1",
    ] {
        assert!(msg.contains(w), "{w:?} missing in {msg}");
    }
    assert!(
        stderr.contains(msg),
        "the refusal is not printed (a previous error was): {stderr}"
    );
    parameter_messages_are_the_cores(&r);
    let own = &r["own_law2"];
    assert_eq!(own["newErrors"], 0, "{own}");
    assert!(own["raised"].is_null(), "{own}");
    assert_eq!(own["iter"], 400, "{own}");
    // an impact beyond maxImpactSpeed: one warning with the speed, between
    // the markers of its scene; none for the default 10 m/s
    let warnings: Vec<&str> = stderr.lines().filter(|l| l.contains("exceeds")).collect();
    assert_eq!(warnings.len(), 1, "{stderr}");
    let w = warnings[0];
    for word in [
        "WARNING",
        "an impact at 2 m/s",
        "Ip2_FrictMat_FrictMat_DemContactPhys.maxImpactSpeed = 0.5 m/s",
        "warned once",
    ] {
        assert!(w.contains(word), "{word:?} missing in {w}");
    }
    let fast = &stderr[stderr.find("impacts {'maxImpactSpeed': 0.5} begin").expect("marker")..];
    assert!(
        fast.find(w).unwrap() < fast.find("impacts {'maxImpactSpeed': 0.5} end").unwrap(),
        "{stderr}"
    );
}

/// The Ip2's attributes for the law's parameters are checked by the core's
/// rules (cpp/demcontact_host.hpp), not by the shim: the message is the
/// core's, with the attribute's name for the core's parameter name
/// (tests/liggghts_errors.rs checks the same for the deck's keywords).
/// (Called with the results of errors.py.)
fn parameter_messages_are_the_cores(r: &Value) {
    use demcontact::{DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
    let e = |e: f64| DampingSpec::Restitution(e);
    let core = |c: LawConfig| Law::new(&c).expect_err("the core refuses it").to_string();
    let linear = LawConfig::new(NormalModel::Linear, Separation::Force, e(0.5));
    let hertz = LawConfig::new(NormalModel::Hertz, Separation::Force, e(0.5));
    let tsuji = LawConfig::new(NormalModel::Tsuji, Separation::Force, e(0.5));
    let speed = Law::new(&linear.with_stiffness(1.0))
        .unwrap()
        .stable_timestep(
            &Pair {
                effective_mass: 1.0,
                effective_radius: 1.0,
                effective_young: 1.0,
                effective_shear: 1.0,
                friction: 0.0,
            },
            f64::NAN,
        )
        .expect_err("NaN speed refused")
        .to_string();
    // (case, attribute, core parameter, core message)
    let cases = [
        (
            "kn_negative",
            "kn",
            "normal_stiffness",
            core(linear.with_stiffness(-1.0)),
        ),
        (
            "rule_kn_unused",
            "kn",
            "normal_stiffness",
            core(linear.with_stiffness(-1.0)),
        ),
        (
            "rule_ks",
            "ks",
            "tangential_stiffness",
            core(tsuji.with_tangential(TangentialModel::Linear { stiffness: -1.0 }, 0.0)),
        ),
        (
            "rule_reference_speed",
            "referenceSpeed",
            "reference_speed",
            core(hertz.with_reference_speed(-1.0)),
        ),
        (
            "rule_reference_speed_unused",
            "referenceSpeed",
            "reference_speed",
            core(hertz.with_reference_speed(f64::INFINITY)),
        ),
        (
            "rule_tangential_damping",
            "tangentialDamping",
            "tangential_damping_ratio",
            core(tsuji.with_tangential(TangentialModel::Mindlin, -0.5)),
        ),
        ("rule_max_impact_speed_nan", "maxImpactSpeed", "max_impact_speed", speed),
        (
            "en_above_one",
            "en",
            "restitution",
            core(LawConfig::new(NormalModel::Tsuji, Separation::Force, e(1.5))),
        ),
    ];
    for (case, attribute, parameter, core) in cases {
        let c = &r[case];
        assert_eq!(c["raised"], "ValueError", "{case}: {c}");
        let msg = c["message"].as_str().unwrap();
        let tail = core
            .strip_prefix(&format!("{parameter} = "))
            .unwrap_or_else(|| panic!("{case}: the core's message {core:?} does not start with {parameter}"));
        let expected = format!("Ip2_FrictMat_FrictMat_DemContactPhys.{attribute} = {tail}");
        assert!(msg.contains(&expected), "{case}: {msg:?} lacks {expected:?}");
    }
}

#[test]
fn yade_self_check_passes_on_this_yade() {
    let dir = common::scratch("selfcheck");
    let out = dir.join("results.json");
    common::run_yade(&dir, 1, "selfcheck.py", &[out.to_str().unwrap()]);
    let r = load(&out);
    assert_eq!(r["constructed"], true, "{r}");
    let report = r["report"].as_object().unwrap();
    for probe in [
        "version",
        "Real",
        "OPENMP",
        "FrictMat",
        "State",
        "Sphere",
        "Body",
        "DemContactPhys",
        "Interaction",
        "ScGeom",
        "Scene",
    ] {
        assert_eq!(report[probe], "ok", "probe {probe}: {}", report[probe]);
    }
    assert_eq!(report["ok"], true);
    // the core's version, which the plugin links
    assert_eq!(r["version"], demcontact::VERSION);
}

#[test]
fn yade_self_check_refuses_with_a_python_exception() {
    // Fault injection into one probe (the only way to present a mismatching
    // YADE here): the classes must refuse with RuntimeError naming the probe,
    // and YADE must go on (the script catches it and finishes normally).
    for probe in ["version", "State", "Interaction"] {
        let dir = common::scratch(&format!("selfcheck-fault-{probe}"));
        let out = dir.join("results.json");
        let status = common::yade_command()
            .current_dir(&dir)
            .env("DEMCONTACT_YADE_SELFCHECK_FAULT", probe)
            .args(["-n", "-x"])
            .arg(common::script("selfcheck.py"))
            .arg(&out)
            .output()
            .unwrap();
        assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
        let r = load(&out);
        assert_eq!(r["constructed"], false, "{probe}: {r}");
        assert_eq!(r["raised"], "RuntimeError", "{probe}: {r}");
        let msg = r["message"].as_str().unwrap();
        assert!(msg.contains("refuses to run") && msg.contains(probe), "{probe}: {msg}");
    }
}

/// A run once counted 192,994 NO_SOLUTION messages that named no parameter and
/// 847 that showed an internal "t = NaN". A sweep (tests/yade/sweep.py) of
/// bad and extreme en, kn, ks, referenceSpeed, tangentialDamping,
/// maxImpactSpeed, DemContactMat.en over every law and criterion, and of
/// extreme speeds, time steps, impact speeds and moduli inside the loop:
/// every message that reaches the user names a parameter (`name = value`)
/// and none shows the solvers' internals.
#[test]
fn yade_messages_name_a_parameter_sweep() {
    let dir = common::scratch("sweep");
    let out = dir.join("results.json");
    common::run_yade(&dir, 1, "sweep.py", &[out.to_str().unwrap()]);
    let r = load(&out);
    let cases = r.as_array().unwrap();
    let refused = messages::check_sweep(
        cases.len(),
        cases
            .iter()
            .filter_map(|c| c["message"].as_str().map(|m| (c["case"].to_string(), m.to_string()))),
    );
    assert!(
        cases.len() > 200 && refused > 100,
        "{} cases, {refused} refused",
        cases.len()
    );
}
