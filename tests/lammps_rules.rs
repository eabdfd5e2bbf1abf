//! The parameter rules in LAMMPS's words (docs/lammps.md, "Deck syntax"): a
//! given friction always acts or the deck is refused naming the keyword;
//! an omitted parameter is named as omitted, and only what the law reads is
//! asked for; messages speak the deck's units. Each against the real
//! launcher, in the pair style and the wall fix.
#![cfg(demcontact_host = "lammps")]

#[path = "lammps/harness.rs"]
mod harness;

use harness::{result, run_deck, scratch, text, Host};

const G: f64 = 9.81;

/// `slide.in` with `law` (pair style and wall keywords) and friction `mu`:
/// the LAMMPS output.
fn slide(tag: &str, law: &str, mu: f64, extra: &[(&'static str, String)]) -> (bool, String) {
    let dir = scratch(tag);
    let mut vars: Vec<(&str, String)> = vec![("law", law.to_string()), ("mu", format!("{mu}")), ("dt", "1e-6".into())];
    for (k, v) in extra {
        match vars.iter_mut().find(|x| x.0 == *k) {
            Some(x) => x.1 = v.clone(),
            None => vars.push((k, v.clone())),
        }
    }
    let out = run_deck(Host::Launcher, &dir, "slide.in", &vars);
    let t = text(&dir, &out);
    let _ = std::fs::remove_dir_all(&dir);
    (out.status.success() && !t.contains("ERROR"), t)
}

fn error_line(t: &str) -> String {
    t.lines().find(|l| l.contains("ERROR")).unwrap_or("").to_string()
}

/// A sphere sliding on the floor with friction 0.5 and no `tangential`
/// keyword slows as Coulomb friction says: v = v0 - mu g t while it slides
/// (it rolls from t = 2 v0 / (7 mu g) = 58 ms; the run is 50 ms), the same
/// to the last bit as with `tangential mindlin` named. Tolerance: the
/// Mindlin spring's stick phase before sliding lasts a few of its periods,
/// about 1e-4 s here, delaying the deceleration by mu g 1e-4 = 5e-4 m/s;
/// 2e-3 is four of those, and 0.245 (the whole effect) is 120 times more.
#[test]
fn a_given_friction_acts_without_a_tangential_keyword() {
    let (ok, plain) = slide("plain", "law tsuji separation force", 0.5, &[]);
    assert!(ok, "{plain}");
    let (ok, named) = slide("named", "law tsuji separation force tangential mindlin", 0.5, &[]);
    assert!(ok, "{named}");
    let (vx, vx_named) = (result(&plain)["vx"], result(&named)["vx"]);
    assert_eq!(
        vx.to_bits(),
        vx_named.to_bits(),
        "no keyword: vx = {vx}, tangential mindlin: {vx_named}"
    );
    let coulomb = 1.0 - 0.5 * G * 0.05;
    assert!(
        (vx - coulomb).abs() < 2e-3,
        "vx = {vx}, Coulomb sliding gives {coulomb}"
    );
    // friction 0: frictionless, the sphere keeps its speed
    let (ok, free) = slide("free", "law tsuji separation force", 0.0, &[]);
    assert!(ok, "{free}");
    assert!((result(&free)["vx"] - 1.0).abs() < 1e-12, "{free}");
}

/// `tangential none` with a friction > 0 is refused, in the pair style and
/// in the wall fix, naming the keyword to change.
#[test]
fn a_friction_with_tangential_none_is_refused_naming_the_keyword() {
    let (ok, t) = slide("none", "law tsuji separation force tangential none", 0.5, &[]);
    assert!(!ok, "accepted:\n{t}");
    let line = error_line(&t);
    // the wall fix, made at its line, speaks first
    assert!(
        (line.contains("pair_style demcontact") || line.contains("fix wall/gran/demcontact"))
            && line.contains("friction = 0.5 is given but tangential none makes the contacts frictionless")
            && line.contains("tangential mindlin"),
        "{line}"
    );
    // the wall fix on its own deck (sphere_wall.in): refused at its line
    let dir = scratch("wallnone");
    let out = run_deck(
        Host::Launcher,
        &dir,
        "sphere_wall.in",
        &[
            ("law", "law tsuji separation force tangential none".into()),
            ("r", "0.005".into()),
            ("rho", "2500".into()),
            ("young", "5e6".into()),
            ("wall_young", "5e6".into()),
            ("poisson", "0.45".into()),
            ("e", "0.5".into()),
            ("mu", "0.5".into()),
            ("v", "1".into()),
            ("gap", "1e-5".into()),
            ("dt", "1e-6".into()),
            ("steps", "10".into()),
            ("out", "wall".into()),
        ],
    );
    let t = text(&dir, &out);
    let _ = std::fs::remove_dir_all(&dir);
    let line = error_line(&t);
    assert!(line.contains("friction = 0.5 is given but tangential none"), "{line}");
}

/// An omitted parameter is named as omitted, with where to write it, and a
/// law asks only for what it reads.
#[test]
fn an_omitted_parameter_is_named_and_only_what_the_law_reads_is_needed() {
    // law linear without stiffness
    let (ok, t) = slide("nok", "law linear separation force tangential mindlin", 0.5, &[]);
    assert!(!ok, "accepted:\n{t}");
    let line = error_line(&t);
    assert!(
        line.contains("law linear needs stiffness") && line.contains("(pair_style demcontact ... stiffness K)"),
        "{line}"
    );
    assert!(!line.contains("= 0"), "an omitted stiffness shown as a zero: {line}");
    // law hertz at e < 1 needs its reference speed; named, not as a zero
    let (ok, t) = slide("nov", "law hertz separation force tangential mindlin", 0.5, &[]);
    assert!(!ok, "accepted:\n{t}");
    let line = error_line(&t);
    assert!(
        line.contains("needs reference_speed") && !line.contains("= 0"),
        "{line}"
    );
    // a parameter the law does not read is refused
    let (ok, t) = slide("unused", "law tsuji separation force reference_speed 1", 0.5, &[]);
    assert!(!ok, "accepted:\n{t}");
    assert!(
        error_line(&t).contains("reference_speed = 1 is not used by law tsuji"),
        "{t}"
    );
    // law linear with tangential linear reads no Young's modulus nor
    // Poisson's ratio: a deck without them runs (the slide deck gives them;
    // the check is that a linear law accepts a pair without them)
    let dir = scratch("linear");
    std::fs::write(
        dir.join("linear.in"),
        "include ${register}\nunits si\natom_style sphere\nboundary f f f\nnewton off\ncomm_modify vel yes\n\
         region box block -0.05 0.05 -0.05 0.05 -0.05 0.05 units box\ncreate_box 1 box\n\
         pair_style demcontact law linear stiffness 1000 tangential linear tangential_stiffness 800\n\
         pair_coeff * * restitution 0.5 friction 0.3\ntimestep 1e-5\n\
         create_atoms 1 single -0.0051 0 0 units box\ncreate_atoms 1 single 0.0051 0 0 units box\n\
         set group all diameter 0.01 density 2500\nvelocity all set 0.1 0.05 0 units box\n\
         fix integr all nve/sphere\nrun 100\nprint \"RESULT done 1\"\n",
    )
    .unwrap();
    let out = run_deck(Host::Launcher, &dir, dir.join("linear.in").to_str().unwrap(), &[]);
    let t = text(&dir, &out);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(out.status.success() && !t.contains("ERROR"), "{t}");
}

/// The time-step refusal speaks the deck's units: SI names its units, an
/// LJ deck gets numbers only.
#[test]
fn messages_speak_the_decks_units() {
    let (ok, si) = slide("si", "law tsuji separation force", 0.5, &[("dt", "1e-2".into())]);
    assert!(!ok, "accepted:\n{si}");
    let line = error_line(&si);
    assert!(
        line.contains("timestep = 0.01 s is too large") && line.contains(" kg") && line.contains(" m/s"),
        "{line}"
    );
    let (ok, lj) = slide(
        "lj",
        "law tsuji separation force",
        0.5,
        &[("dt", "1e-2".into()), ("units", "lj".into())],
    );
    assert!(!ok, "accepted:\n{lj}");
    let line = error_line(&lj);
    assert!(line.contains("timestep = 0.01 is too large"), "{line}");
    for unit in [" s ", " s)", " m,", " kg", " m/s"] {
        assert!(!line.contains(unit), "an LJ deck told {unit:?}: {line}");
    }
}
