//! Bad input in a deck stops LIGGGHTS through error->all / error->one with a
//! message naming the parameter: exit status 1, no signal, no crash.
#![cfg(demcontact_host = "liggghts")]

#[path = "liggghts/harness.rs"]
mod harness;

#[path = "hosts/messages.rs"]
mod messages;

use harness::{run, scratch, text, Host};

/// Two spheres about to touch; `{prelude}`, `{model}`, `{e}`, `{dt}`,
/// `{materials}` and `{wall}` are replaced per case.
const DECK: &str = "\
{prelude}
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box
create_box 1 box
neighbor 0.002 bin
neigh_modify delay 0
{materials}
pair_style gran model {model}
pair_coeff * *
timestep {dt}
{wall}
create_atoms 1 single -0.00502 0 0 units box
create_atoms 1 single 0.00502 0 0 units box
set group all diameter 0.01 density 2500
set atom 1 vx 1.0
set atom 2 vx -1.0
{after}
fix integr all nve/sphere
run 200
";

const MATERIALS: [&str; 4] = [
    "fix m1 all property/global youngsModulus peratomtype {young}",
    "fix m2 all property/global poissonsRatio peratomtype 0.45",
    "fix m3 all property/global coefficientRestitution peratomtypepair 1 {e}",
    "fix m4 all property/global coefficientFriction peratomtypepair 1 {mu}",
];

struct Deck {
    prelude: &'static str,
    model: &'static str,
    young: &'static str,
    e: &'static str,
    mu: &'static str,
    dt: &'static str,
    skip_material: Option<usize>,
    wall: &'static str,
    after: &'static str,
}

const OK: Deck = Deck {
    prelude: "",
    model: "demcontact tangential history",
    young: "5.e6",
    e: "0.5",
    mu: "0.5",
    dt: "1e-6",
    skip_material: None,
    wall: "",
    after: "",
};

fn render(d: &Deck) -> String {
    let materials: Vec<String> = MATERIALS
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != d.skip_material)
        .map(|(_, m)| m.replace("{e}", d.e).replace("{young}", d.young).replace("{mu}", d.mu))
        .collect();
    DECK.replace("{prelude}", d.prelude)
        .replace("{materials}", &materials.join("\n"))
        .replace("{model}", d.model)
        .replace("{dt}", d.dt)
        .replace("{wall}", d.wall)
        .replace("{after}", d.after)
}

/// Runs the deck with the launcher; returns (exit code, output).
fn outcome(d: &Deck, tag: &str) -> (Option<i32>, String) {
    let dir = scratch(tag);
    let path = dir.join("deck.in");
    std::fs::write(&path, render(d)).unwrap();
    let out = run(Host::Launcher, &dir, &path, &[]);
    let _ = std::fs::remove_dir_all(&dir);
    (out.status.code(), text(&out))
}

/// The deck must stop with exit status 1 and an ERROR line containing all
/// of `words`.
fn fails_naming(d: &Deck, tag: &str, words: &[&str]) {
    let (code, t) = outcome(d, tag);
    assert_eq!(
        code,
        Some(1),
        "{tag}: expected exit status 1 (error->all), got {code:?}:\n{t}"
    );
    let line = t
        .lines()
        .find(|l| l.starts_with("ERROR"))
        .unwrap_or_else(|| panic!("{tag}: no ERROR line:\n{t}"));
    for w in words {
        assert!(line.contains(w), "{tag}: '{w}' missing in: {line}");
    }
}

#[test]
fn the_valid_deck_runs() {
    let (code, t) = outcome(&OK, "ok");
    assert_eq!(code, Some(0), "{t}");
    assert!(!t.contains("ERROR"), "{t}");
}

#[test]
fn missing_material_fixes_are_named() {
    for (i, name) in [
        (0, "youngsModulus"),
        (1, "poissonsRatio"),
        (2, "coefficientRestitution"),
        (3, "coefficientFriction"),
    ] {
        let d = Deck {
            skip_material: Some(i),
            ..OK
        };
        fails_naming(&d, &format!("missing-{name}"), &[name]);
    }
    // LIGGGHTS's own tangential models require the friction: the core's
    // table says so for LIGGGHTS, in its words (history, not mindlin)
    let d = Deck {
        skip_material: Some(3),
        ..OK
    };
    fails_naming(
        &d,
        "missing-friction-words",
        &[
            "tangential history needs coefficientFriction for atom types 1 and 1",
            "peratomtypepair N MU",
        ],
    );
}

#[test]
fn restitution_outside_zero_one_is_refused() {
    for e in ["0", "-0.2", "1.5"] {
        let d = Deck { e, ..OK };
        fails_naming(&d, &format!("e{e}"), &["coefficientRestitution", "(0, 1]"]);
    }
    // e = 1 (elastic) is allowed
    let (code, t) = outcome(&Deck { e: "1", ..OK }, "e1");
    assert_eq!(code, Some(0), "{t}");
}

#[test]
fn unknown_keywords_and_options_are_named() {
    let cases: [(&str, &[&str]); 9] = [
        ("demcontact tangential history lw tsuji", &["lw"]),
        ("demcontact tangential history law tsuij", &["law", "tsuij"]),
        (
            "demcontact tangential history separation never",
            &["separation", "never"],
        ),
        (
            "demcontact tangential history integration midpoint",
            &["integration", "midpoint"],
        ),
        ("demcontact tangential history law linear", &["law linear", "stiffness"]),
        (
            "demcontact tangential history law hertz",
            &["law hertz", "reference_speed"],
        ),
        (
            "demcontact tangential history max_impact_speed 0",
            &["max_impact_speed"],
        ),
        // a parameter the law does not read (dc_law_info), in the deck's names
        (
            "demcontact tangential history stiffness 2e4",
            &[
                "stiffness = 20000 is not used by law tsuji",
                "(it applies to law linear)",
            ],
        ),
        (
            "demcontact tangential history law linear stiffness 2e4 reference_speed 1",
            &["reference_speed = 1 is not used by law linear", "hertz"],
        ),
    ];
    for (i, (model, words)) in cases.iter().enumerate() {
        fails_naming(&Deck { model, ..OK }, &format!("kw{i}"), words);
    }
}

#[test]
fn unsupported_model_combinations_are_refused() {
    // (tests/liggghts_models.rs has every refused model and its message)
    for (i, (model, named)) in [
        ("demcontact tangential no_history", "tangential no_history"),
        (
            "demcontact tangential history cohesion washino/capillary/viscous",
            "cohesion washino/capillary/viscous",
        ),
        (
            "demcontact tangential history rolling_friction luding",
            "rolling_friction luding",
        ),
    ]
    .iter()
    .enumerate()
    {
        fails_naming(
            &Deck { model, ..OK },
            &format!("combo{i}"),
            &["model demcontact", named, "is not supported", "supported:"],
        );
    }
}

#[test]
fn a_timestep_too_large_for_a_stable_integration_is_refused() {
    // R = 5 mm, E = 5e6: the leapfrog limit at 10 m/s is about 2e-4 s.
    fails_naming(
        &Deck { dt: "5e-4", ..OK },
        "dt",
        &["timestep", "max_impact_speed", "limit"],
    );
    // The limit depends on the largest impact speed the user declares
    // (Hertz stiffness grows with the overlap): 3e-4 s is refused for the
    // default 10 m/s (limit 2.5e-4 s) and accepted for 0.1 m/s (6.4e-4 s).
    fails_naming(&Deck { dt: "3e-4", ..OK }, "dt-default", &["timestep"]);
    let d = Deck {
        dt: "3e-4",
        model: "demcontact tangential history max_impact_speed 0.1",
        ..OK
    };
    let (code, t) = outcome(&d, "dt-slow");
    assert_eq!(code, Some(0), "{t}");
}

#[test]
fn wall_errors_are_named_too() {
    let d = Deck {
        wall: "fix w all wall/gran model demcontact tangential history primitive type 1 zplane -0.02 law bogus",
        ..OK
    };
    fails_naming(&d, "wall-law", &["law", "bogus"]);
    let d = Deck {
        wall: "fix w all wall/gran model demcontact tangential history primitive type 1 zplane -0.02 \
               max_impact_speed 1e15",
        ..OK
    };
    fails_naming(&d, "wall-dt", &["fix wall/gran model demcontact", "timestep"]);
}

/// The law and the pair constants are built by the core from the deck's
/// values (dc_law_from_values, dc_pair_from_values in build_laws), which
/// refuses a negative friction coefficient or Young's modulus; the ERROR
/// line carries the core's message in the deck's names (parameter, type
/// pair and range).
#[test]
fn negative_friction_or_youngs_modulus_is_refused_with_the_cores_message() {
    fails_naming(
        &Deck { mu: "-0.5", ..OK },
        "mu-negative",
        &[
            "atom types 1 and 1",
            "coefficientFriction = -0.5 is invalid: allowed range [0, inf)",
        ],
    );
    let wall = "fix w all wall/gran model demcontact tangential history primitive type 1 zplane -0.02";
    fails_naming(
        &Deck { mu: "-0.5", wall, ..OK },
        "mu-negative-wall",
        &["coefficientFriction = -0.5 is invalid: allowed range [0, inf)"],
    );
    // LIGGGHTS's own check (E >= 5e6 in SI) is off with soft_particles; the
    // core still refuses E <= 0.
    fails_naming(
        &Deck {
            prelude: "soft_particles yes",
            young: "-5.e6",
            ..OK
        },
        "young-negative",
        &[
            "youngsModulus = -5000000",
            "atom types 1 and 1",
            "is invalid: allowed range (0, inf) Pa",
        ],
    );
    // ... and a soft but positive E runs
    let soft = Deck {
        prelude: "soft_particles yes",
        young: "1.e6",
        ..OK
    };
    let (code, t) = outcome(&soft, "young-soft");
    assert_eq!(code, Some(0), "{t}");
}

/// Time steps that are not a time step (LIGGGHTS itself takes
/// them), and a declared impact speed so small that the time-step check
/// would pass any step, are refused naming the deck parameter.
#[test]
fn nonsense_time_steps_and_impact_speeds_are_refused() {
    for (i, (dt, printed)) in [
        ("0", "timestep = 0: the time step must be finite and > 0"),
        ("-1e-6", "timestep = -1e-6: the time step must be finite and > 0"),
    ]
    .into_iter()
    .enumerate()
    {
        fails_naming(
            &Deck { dt, ..OK },
            &format!("dt-nonsense{i}"),
            &[printed, "finite and > 0"],
        );
    }
    fails_naming(
        &Deck {
            model: "demcontact tangential history max_impact_speed 1e-300",
            ..OK
        },
        "vmax-tiny",
        // the core refuses the limit it cannot give (0 s), naming the speed
        &["max_impact_speed = 1e-300", "stable time step"],
    );
}

/// A zero-diameter atom is named with its diameter, not through the pair
/// constant it would make (m* = NaN).
#[test]
fn a_zero_diameter_atom_is_named() {
    let d = Deck {
        after: "set atom 2 diameter 0",
        ..OK
    };
    fails_naming(&d, "diameter0", &["atom 2", "diameter 0", "must be finite and > 0"]);
    let (_, t) = outcome(&d, "diameter0-text");
    assert!(!t.contains("NaN") && !t.contains("effective_mass"), "{t}");
}

/// An impact faster than the speed the time-step check assumed is reported
/// once, with its speed: the two spheres meet at 2 m/s, above a declared
/// max_impact_speed of 0.5 m/s.
#[test]
fn an_impact_beyond_max_impact_speed_warns_once_with_the_speed() {
    let d = Deck {
        model: "demcontact tangential history max_impact_speed 0.5",
        ..OK
    };
    let (code, t) = outcome(&d, "fast-impact");
    assert_eq!(code, Some(0), "{t}");
    let warnings: Vec<&str> = t.lines().filter(|l| l.contains("exceeds max_impact_speed")).collect();
    assert_eq!(warnings.len(), 1, "{t}");
    assert!(
        warnings[0].starts_with("WARNING")
            && warnings[0].contains("impact at 2 m/s")
            && warnings[0].contains("= 0.5 m/s"),
        "{}",
        warnings[0]
    );
    // below the default 10 m/s (the valid deck): no warning
    let (_, t) = outcome(&OK, "slow-impact");
    assert!(!t.contains("exceeds max_impact_speed"), "{t}");
}

/// The law's keywords are checked by the core's rules (cpp/demcontact_host.hpp),
/// not by the shim: the ERROR line carries the core's message with the
/// deck's keyword for the core's parameter name (tests/yade_errors.rs checks
/// the same values in YADE's attribute names).
#[test]
fn parameter_messages_are_the_cores() {
    use demcontact::{DampingSpec, Law, LawConfig, NormalModel, Pair, Separation, TangentialModel};
    let e = |e: f64| DampingSpec::Restitution(e);
    let core = |c: LawConfig| Law::new(&c).expect_err("the core refuses it").to_string();
    let linear = LawConfig::new(NormalModel::Linear, Separation::Force, e(0.5));
    let hertz = LawConfig::new(NormalModel::Hertz, Separation::Force, e(0.5));
    let tsuji = LawConfig::new(NormalModel::Tsuji, Separation::Force, e(0.5));
    let unit = Pair {
        effective_mass: 1.0,
        effective_radius: 1.0,
        effective_young: 1.0,
        effective_shear: 1.0,
        friction: 0.0,
    };
    let speed = |v: f64| {
        let law = Law::new(&linear.with_stiffness(1.0)).unwrap();
        law.stable_timestep(&unit, v).expect_err("refused").to_string()
    };
    // (keywords, e, deck keyword, core parameter, core message)
    let cases = [
        (
            "law linear stiffness -1",
            "0.5",
            "stiffness",
            "normal_stiffness",
            core(linear.with_stiffness(-1.0)),
        ),
        (
            "law hertz reference_speed -1",
            "0.5",
            "reference_speed",
            "reference_speed",
            core(hertz.with_reference_speed(-1.0)),
        ),
        (
            "tangential_damping_ratio -0.5",
            "0.5",
            "tangential_damping_ratio",
            "tangential_damping_ratio",
            core(tsuji.with_tangential(TangentialModel::Mindlin, -0.5)),
        ),
        (
            "max_impact_speed -1",
            "0.5",
            "max_impact_speed",
            "max_impact_speed",
            speed(-1.0),
        ),
        (
            "max_impact_speed 0",
            "0.5",
            "max_impact_speed",
            "max_impact_speed",
            speed(0.0),
        ),
        (
            "",
            "1.5",
            "coefficientRestitution",
            "restitution",
            core(LawConfig::new(NormalModel::Tsuji, Separation::Force, e(1.5))),
        ),
    ];
    for (i, (keywords, e, keyword, parameter, core)) in cases.into_iter().enumerate() {
        let tail = core
            .strip_prefix(&format!("{parameter} = "))
            .unwrap_or_else(|| panic!("the core's message {core:?} does not start with {parameter}"));
        let model = format!("demcontact tangential history {keywords}");
        let d = Deck {
            model: Box::leak(model.into_boxed_str()),
            e,
            ..OK
        };
        fails_naming(&d, &format!("rule{i}"), &[&format!("{keyword} = {tail}")]);
    }
}

/// A sweep once counted 192,994 NO_SOLUTION messages that named no parameter and
/// 847 that showed an internal "t = NaN". A deck family over tiny
/// coefficients of restitution (every law and criterion), extreme
/// `stiffness`, `reference_speed` and `max_impact_speed`, extreme speeds and
/// a huge `youngsModulus`: no run ends by a signal, and every ERROR line of
/// the model (the messages of dc_* reaching the deck) names a parameter
/// (`name = value`) and shows none of the solvers' internals.
#[test]
fn messages_name_a_parameter_sweep() {
    fn leak(s: String) -> &'static str {
        Box::leak(s.into_boxed_str())
    }
    let mut decks: Vec<(String, Deck)> = Vec::new();
    let laws = [
        "law tsuji",
        "law hertz reference_speed 1",
        "law linear stiffness 2e4",
        "law viscoelastic reference_speed 1",
    ];
    for law in laws {
        for sep in ["force", "overlap"] {
            for e in ["1e-320", "1e-100", "1e-10"] {
                let model = leak(format!("demcontact tangential history {law} separation {sep}"));
                decks.push((format!("{law} {sep} e {e}"), Deck { model, e, ..OK }));
            }
        }
    }
    for kw in [
        "law hertz reference_speed 1e-300",
        "law hertz reference_speed 1e300",
        "law viscoelastic reference_speed 1e-300",
        "law viscoelastic reference_speed 1e300",
        "law linear stiffness 1e-300",
        "law linear stiffness 1e300",
        "max_impact_speed 1e300",
        "max_impact_speed 1e-100",
    ] {
        let model = leak(format!("demcontact tangential history {kw}"));
        decks.push((kw.to_string(), Deck { model, ..OK }));
    }
    for v in ["1e300", "1e150", "1e20"] {
        let after = leak(format!("set atom 1 vx {v}"));
        decks.push((format!("vx {v}"), Deck { after, ..OK }));
    }
    decks.push((
        "youngsModulus 1e300".into(),
        Deck {
            prelude: "soft_particles yes",
            young: "1.e300",
            ..OK
        },
    ));
    let mut refused = Vec::new();
    for (i, (case, d)) in decks.iter().enumerate() {
        let (code, t) = outcome(d, &format!("sweep{i}"));
        assert!(code.is_some(), "{case}: ended by a signal:\n{t}");
        if let Some(line) = t
            .lines()
            .find(|l| l.starts_with("ERROR") && l.contains("model demcontact"))
        {
            refused.push((case.clone(), line.to_string()));
        }
    }
    let refused = messages::check_sweep(decks.len(), refused);
    assert!(refused > 10, "{refused}");
}

/// A given friction is never ignored (every host's rule): `tangential off`
/// (the default) beside a coefficientFriction > 0 is refused, naming the
/// keyword that switches the friction on, in the pair style and in a wall;
/// a friction of 0 there runs.
#[test]
fn a_friction_with_tangential_off_is_refused_naming_tangential_history() {
    fails_naming(
        &Deck {
            model: "demcontact",
            ..OK
        },
        "friction-off",
        &[
            "pair_style gran model demcontact",
            "coefficientFriction = 0.5",
            "tangential off makes the contacts frictionless",
            "tangential history",
        ],
    );
    let (code, t) = outcome(
        &Deck {
            model: "demcontact",
            mu: "0",
            ..OK
        },
        "friction-off-zero",
    );
    assert_eq!(code, Some(0), "{t}");
    fails_naming(
        &Deck {
            wall: "fix w all wall/gran model demcontact primitive type 1 zplane -0.02",
            ..OK
        },
        "friction-off-wall",
        &[
            "fix wall/gran model demcontact",
            "coefficientFriction = 0.5",
            "tangential history",
        ],
    );
}

/// An omitted parameter is named as omitted, with where it is written,
/// never shown as a zero the deck did not write.
#[test]
fn an_omitted_parameter_is_named_as_omitted() {
    let d = Deck {
        model: "demcontact tangential history law linear",
        ..OK
    };
    fails_naming(
        &d,
        "no-stiffness",
        &[
            "law linear needs stiffness",
            "pair_style gran model demcontact ... stiffness K",
        ],
    );
    let (_, t) = outcome(&d, "no-stiffness-text");
    assert!(!t.contains("stiffness = 0"), "{t}");
    let d = Deck {
        model: "demcontact tangential history law hertz",
        ..OK
    };
    fails_naming(&d, "no-reference-speed", &["law hertz needs reference_speed"]);
}
