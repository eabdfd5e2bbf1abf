//! The interaction loop in real YADE: an error that leaves a contact without
//! its force stops the run with a Python exception; periodic cells (a
//! contact across the boundary of a sheared cell against YADE's own
//! CundallStrack law, and the periodic simple-shear example against YADE's
//! own Hertz-Mindlin law); fixed walls of density 0; kn, ks for YADE's
//! GlobalStiffnessTimeStepper; Wall, Facet and Box on their far side, and
//! overlaps of at least R* counted and warned once per run.
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

use serde_json::Value;
use std::sync::OnceLock;

/// tests/yade/loop.py, run once for the tests of this file: (results, stderr).
fn loop_results() -> &'static (Value, String) {
    static RESULTS: OnceLock<(Value, String)> = OnceLock::new();
    RESULTS.get_or_init(|| {
        let dir = common::scratch("loop");
        let out = dir.join("results.json");
        let (_, stderr) = common::run_yade(&dir, 1, "loop.py", &[out.to_str().unwrap()]);
        let r = serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        (r, stderr)
    })
}

fn vector(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap_or_else(|| panic!("not a vector: {v}"));
    [a[0].as_f64().unwrap(), a[1].as_f64().unwrap(), a[2].as_f64().unwrap()]
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn assert_raised(case: &Value, kind: &str, words: &[&str]) {
    assert_eq!(case["raised"], kind, "{case}");
    let msg = case["message"].as_str().unwrap();
    for w in words {
        assert!(msg.contains(w), "{w:?} missing in {msg:?}");
    }
}

/// test/mindlin.py's material (Poisson's ratio 0.6), met by the Ip2 inside
/// the loop: O.run raises ValueError naming the material and poisson after
/// the first step, with no force applied (it used to print once and run on
/// with zero force: the sphere sank into the fixed one). Corrected, the
/// same scene runs on with its force.
#[test]
fn yade_invalid_material_in_the_loop_raises() {
    let (r, stderr) = loop_results();
    let c = &r["mindlin_poisson"];
    assert_raised(
        c,
        "ValueError",
        &[
            "O.materials[0] (FrictMat 'Friction')",
            "poisson",
            "0.6 is invalid: allowed range (-1, 0.5]",
            "the run stops after iteration 0",
        ],
    );
    assert_eq!(c["iter"], 1, "the run was not stopped: {c}");
    assert_eq!(c["newErrors"], 1, "{c}");
    assert_eq!(vector(&c["force"]), [0.0; 3], "{c}");
    // printed when found, before the run returned
    let msg = c["message"].as_str().unwrap();
    let first = stderr.find(msg).unwrap_or_else(|| panic!("not printed: {stderr}"));
    assert!(first < stderr.find("loop.py: dt begin").unwrap(), "{stderr}");
    let fixed = &r["mindlin_poisson_corrected"];
    assert!(fixed["raised"].is_null(), "{fixed}");
    assert_eq!(fixed["iter"], 100, "{fixed}");
    // the moving sphere is pushed back (-x) by the fixed one
    assert!(vector(&fixed["force"])[0] < 0.0, "{fixed}");
    assert!(fixed["fn"].as_f64().unwrap() > 0.0, "{fixed}");
}

/// O.dt above the pair's stable step (5 P-wave steps; the limit at 10 m/s is
/// 0.93 of one here): ValueError naming O.dt and the limit, the run stopped
/// after the step; with a valid O.dt the scene goes on with its force.
#[test]
fn yade_too_large_time_step_raises() {
    let (r, _) = loop_results();
    let c = &r["dt_too_large"];
    assert_raised(
        c,
        "ValueError",
        &[
            "O.dt = ",
            "is too large",
            "the limit is",
            "maxImpactSpeed = 10",
            "no force applied",
        ],
    );
    assert_eq!(c["iter"], 1, "{c}");
    assert_eq!(vector(&c["force"]), [0.0; 3], "{c}");
    let fixed = &r["dt_corrected"];
    assert!(fixed["raised"].is_null(), "{fixed}");
    assert_eq!(fixed["iter"], 51, "{fixed}");
    assert!(vector(&fixed["force"])[0] < 0.0, "{fixed}");
}

/// O.dt raised above the pair's stable step after the interaction was made
/// (from 0.2 to 5 P-wave steps; the limit at 10 m/s is 0.93 of one): the
/// Law2 checks it on every step, so the next step raises ValueError naming
/// O.dt and the limit, with no force and the run stopped after it; with O.dt
/// corrected the contact is made again, with its force.
#[test]
fn yade_time_step_raised_after_the_contact_was_made_raises() {
    let (r, _) = loop_results();
    let before = &r["dt_raised_before"];
    assert!(before["raised"].is_null(), "{before}");
    let c = &r["dt_raised"];
    assert_raised(
        c,
        "ValueError",
        &[
            "Law2_ScGeom_DemContactPhys_DemContact (bodies 0, 1)",
            "O.dt = ",
            "is too large",
            "the limit is",
            "maxImpactSpeed = 10",
            "raised after the interaction was made",
            "no force applied",
            "the run stops after iteration 20",
        ],
    );
    assert_eq!(c["iter"], 21, "{c}");
    assert_eq!(vector(&c["force"]), [0.0; 3], "{c}");
    let fixed = &r["dt_raised_corrected"];
    assert!(fixed["raised"].is_null(), "{fixed}");
    assert_eq!(fixed["iter"], 31, "{fixed}");
    assert!(vector(&fixed["force"])[0] < 0.0, "{fixed}");
}

/// clumps/triax-basic-with-clumps.py's stepping on two touching spheres:
/// the contact is made at O.dt = 1e-8 s, then GlobalStiffnessTimeStepper,
/// from the near-zero tangent stiffness of a Hertz contact at first touch,
/// raises O.dt by orders of magnitude (YADE's own Hertz-Mindlin as well: the
/// control's O.dt ends far above the contact's time scale). The run stops
/// with ValueError naming O.dt and the limit, instead of flying apart.
#[test]
fn yade_time_stepper_raising_dt_stops_the_run() {
    let (r, _) = loop_results();
    let control = &r["dt_stepper_control"];
    assert!(control["raised"].is_null(), "{control}");
    let c = &r["dt_stepper"];
    assert_raised(
        c,
        "ValueError",
        &["O.dt = ", "is too large", "the limit is", "raised after"],
    );
    let limit: f64 = {
        let msg = c["message"].as_str().unwrap();
        let tail = &msg[msg.find("the limit is ").unwrap() + "the limit is ".len()..];
        tail.split(' ').next().unwrap().parse().unwrap()
    };
    // the stepper raised O.dt above the limit, which the first step's 1e-8 s
    // was within; the control's stepper takes a step as far above it
    assert!(c["dt0"].as_f64().unwrap() < limit, "{c}");
    assert!(c["dt"].as_f64().unwrap() > limit, "{c}");
    assert!(control["dt"].as_f64().unwrap() > limit, "{control}");
    assert!(c["iter"].as_i64().unwrap() < 20, "{c}");
}

/// A run started without waiting raises from O.wait(); O.step() raises too.
#[test]
fn yade_error_of_an_unwaited_run_raises_from_wait_and_step() {
    let (r, _) = loop_results();
    for case in ["no_wait", "step"] {
        let c = &r[case];
        assert_raised(c, "ValueError", &["poisson", "0.6 is invalid"]);
        assert_eq!(c["iter"], 1, "{case}: {c}");
    }
}

/// The example itself, as a user runs it (no try): YADE prints the
/// traceback with the ValueError and exits non-zero; the script's line
/// after O.run is never reached.
#[test]
fn yade_mindlin_example_stops_with_the_exception() {
    let dir = common::scratch("mindlin");
    let out = common::yade_command()
        .current_dir(&dir)
        .args(["-n", "-x"])
        .arg(common::script("mindlin.py"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "exit {}:\n{stdout}\n{stderr}", out.status);
    assert!(
        stderr.contains("ValueError: Ip2_FrictMat_FrictMat_DemContactPhys") && stderr.contains("poisson"),
        "{stderr}"
    );
    assert!(!stdout.contains("the run was not stopped"), "{stdout}");
}

/// A moving body of density 0 (mass 0 enters m*): ValueError naming the
/// body, its material and state.mass.
#[test]
fn yade_moving_body_without_mass_raises() {
    let (r, _) = loop_results();
    let c = &r["massless_moving"];
    assert_raised(
        c,
        "ValueError",
        &[
            "O.bodies[0]",
            "'wall'",
            "density = 0",
            "state.mass = 0 must be finite and > 0",
            "fixed=True",
        ],
    );
    assert_eq!(c["iter"], 1, "{c}");
}

/// The triax tutorial's fixed walls of density 0 (refused before with
/// "density = 0 must be finite and > 0"): accepted, and the sphere's
/// contact with the floor has m* = the sphere's mass, and the settled
/// sphere's weight m g on the floor.
#[test]
fn yade_fixed_walls_of_density_zero() {
    let (r, _) = loop_results();
    assert!(r["density0_ip2"]["raised"].is_null(), "{}", r["density0_ip2"]);
    let c = &r["density0_fixed"];
    assert!(c["raised"].is_null(), "{c}");
    assert_eq!(c["wallMass"], 0.0, "{c}");
    assert_eq!(c["contacts"], 1, "{c}");
    let m = c["sphereMass"].as_f64().unwrap();
    assert_eq!(c["effectiveMass"].as_f64().unwrap(), m, "{c}");
    // 0.2 s after the drop (e = 0.3) the sphere rests: the floor carries
    // m g (the remaining rebound motion is below 1e-9 of it)
    let f = vector(&c["floorForce"]);
    assert!((f[2] + m * 9.81).abs() < 1e-9 * m * 9.81, "{c}");
    assert!(norm(vector(&c["sphereVel"])) < 1e-9, "{c}");
}

/// A contact across the boundary of a periodic cell under simple shear
/// (velGrad L_xy = 2/s; the pair's cellDist (0, 1, 0)): demcontact's linear
/// springs with YADE's FrictPhys stiffnesses (kn = E R, ks = nu E R, no
/// damping) against YADE's own Law2_ScGeom_FrictPhys_CundallStrack, every
/// step for the whole contact. Both take the image's position hSize cellDist
/// and velocity velGrad hSize cellDist (which is 0.2 m/s here: leaving it out
/// changes the tangential force at the first step it acts), so the forces,
/// torques and the body's motion agree to round-off (1e-9 relative: the two
/// laws rotate the tangential spring in different arithmetic).
#[test]
fn yade_periodic_contact_against_cundall_strack() {
    let (r, _) = loop_results();
    let ours = r["periodic_demcontact"].as_array().unwrap();
    let theirs = r["periodic_control"].as_array().unwrap();
    assert!(
        theirs.len() > 40,
        "the control's contact is too short: {}",
        theirs.len()
    );
    assert_eq!(ours.len(), theirs.len(), "contact durations differ");
    let mut largest_shear = 0.0f64;
    for (k, (a, b)) in ours.iter().zip(theirs).enumerate() {
        assert!(a["raised"].is_null(), "step {k}: {a}");
        assert_eq!(a["cellDist"], serde_json::json!([0, 1, 0]), "step {k}");
        let scale = norm(vector(&b["normalForce"]));
        for key in ["normalForce", "shearForce"] {
            let (x, y) = (vector(&a[key]), vector(&b[key]));
            for i in 0..3 {
                assert!(
                    (x[i] - y[i]).abs() <= 1e-9 * scale,
                    "step {k} {key}: demcontact {x:?}, CundallStrack {y:?}"
                );
            }
        }
        largest_shear = largest_shear.max(norm(vector(&b["shearForce"])));
        let torque_scale = scale * 5e-3;
        for key in ["torque1", "torque2"] {
            let (x, y) = (vector(&a[key]), vector(&b[key]));
            for i in 0..3 {
                assert!(
                    (x[i] - y[i]).abs() <= 1e-9 * torque_scale,
                    "step {k} {key}: demcontact {x:?}, CundallStrack {y:?}"
                );
            }
        }
        for key in ["pos2", "vel2", "angVel2"] {
            let (x, y) = (vector(&a[key]), vector(&b[key]));
            let s = norm(y).max(1e-3);
            for i in 0..3 {
                assert!((x[i] - y[i]).abs() <= 1e-9 * s, "step {k} {key}: {x:?} vs {y:?}");
            }
        }
    }
    // the shear acts (the tangential force grows to 3.7e-4 of the peak
    // normal force in this short contact; without the image's velocity it
    // would have the other sign)
    let peak = theirs
        .iter()
        .map(|b| norm(vector(&b["normalForce"])))
        .fold(0.0, f64::max);
    assert!(
        largest_shear > 1e-4 * peak,
        "no tangential force: {largest_shear} against {peak}"
    );
}

/// kn, ks of DemContactPhys are the contact's tangent stiffnesses: at the
/// same overlap as YADE's Law2_ScGeom_MindlinPhys_Mindlin (whose kn =
/// 2 E* sqrt(R* delta) = dF_n/d delta of Hertz, ks = 8 G* sqrt(R* delta)),
/// equal to round-off (they were 0).
#[test]
fn yade_kn_ks_are_the_tangent_stiffnesses() {
    let (r, _) = loop_results();
    let (a, b) = (&r["stiffness_demcontact"], &r["stiffness_control"]);
    assert_eq!(a["overlap"], b["overlap"], "not the same overlap: {a} {b}");
    for key in ["kn", "ks"] {
        let (x, y) = (a[key].as_f64().unwrap(), b[key].as_f64().unwrap());
        assert!(
            y > 0.0 && (x - y).abs() <= 1e-12 * y,
            "{key}: demcontact {x}, Mindlin {y}"
        );
    }
}

fn stepper(law: &str) -> Value {
    let dir = common::scratch(&format!("stepper-{law}"));
    let out = dir.join("results.json");
    common::run_yade(&dir, 1, "stepper.py", &[out.to_str().unwrap(), law]);
    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
}

fn mean_tail(v: &Value, n: usize) -> f64 {
    let a: Vec<f64> = v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let tail = &a[a.len() - n..];
    tail.iter().sum::<f64>() / n as f64
}

/// GlobalStiffnessTimeStepper on a settled bed of 125 spheres in fixed
/// walls (density 0): with demcontact it adapts O.dt from the contacts' kn,
/// ks, to within 15 % of the step it takes with YADE's own Hertz-Mindlin
/// law. Justification: the stepper's step is proportional to
/// (sum of k)^(-1/2) per body, with k = 2 E* sqrt(R* delta) in both laws
/// (kn_ks test above), so it differs only through the two beds' overlaps
/// (delta^(-1/4)) and contact counts; the two settled beds differ by about
/// 1 % in both, and the control's own step varies by 7 % over its last
/// updates (measured: demcontact 2.89e-4 s, control 2.80e-4 to 2.93e-4 s).
/// It must leave the settling step (0.2 P-wave steps) by more than 5x: with
/// kn = ks = 0 it had nothing to adapt to.
#[test]
fn yade_global_stiffness_time_stepper_adapts() {
    let control = std::thread::spawn(|| stepper("control"));
    let ours = stepper("demcontact");
    let theirs = control.join().unwrap();
    let (a, b) = (mean_tail(&ours["dt"], 10), mean_tail(&theirs["dt"], 10));
    let settled = ours["settledDt"].as_f64().unwrap();
    assert!(a > 5.0 * settled, "the stepper did not adapt: {a} from {settled}");
    assert!(
        (a / b - 1.0).abs() < 0.15,
        "stepper's O.dt: demcontact {a}, Mindlin {b}"
    );
    let (na, nb) = (ours["contacts"].as_f64().unwrap(), theirs["contacts"].as_f64().unwrap());
    assert!((na / nb - 1.0).abs() < 0.1, "contacts {na} vs {nb}");
}

fn shear(law: &str) -> Value {
    let dir = common::scratch(&format!("periodic-shear-{law}"));
    let out = dir.join("results.json");
    common::run_yade(&dir, 1, "periodic_shear.py", &[out.to_str().unwrap(), law]);
    serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap()
}

/// periodic-simple-shear.py (300 spheres, compacted to 10 kPa, then sheared
/// at constant pressure): with demcontact the packing carries the
/// confinement and a shear stress comparable to YADE's own Hertz-Mindlin
/// law's (it used to run with zero stress after counting "periodic cells are
/// not supported"). Tolerances: the compaction is stress-controlled to 2 %
/// (relStressTol); the shear stress after 5000 steps (strain 0.02) at least
/// 0.1 p and within 0.1 p = 1000 Pa of the control's: the size of the
/// stresses this 300-sphere packing carries where nothing controls them
/// (sigma_xz at compaction: 600 Pa with Mindlin, 700 Pa with demcontact).
/// Measured: tau_xy = 2337 Pa (demcontact) against 1929 Pa.
#[test]
fn yade_periodic_simple_shear_against_mindlin() {
    let control = std::thread::spawn(|| shear("control"));
    let ours = shear("demcontact");
    let theirs = control.join().unwrap();
    for r in [&ours, &theirs] {
        assert_eq!(r["compacted"], true, "{r}");
    }
    assert_eq!(ours["nErrors"], 0, "{ours}");
    let s = |r: &Value, i: usize, j: usize, key: &str| r[key][i][j].as_f64().unwrap();
    for i in 0..3 {
        let p = s(&ours, i, i, "stressCompacted");
        assert!((p + 1e4).abs() < 0.03e4, "sigma_{i}{i} = {p} at compaction");
    }
    let (a, b) = (s(&ours, 0, 1, "stressSheared"), s(&theirs, 0, 1, "stressSheared"));
    assert!(a > 0.1e4, "no shear stress: {a}");
    assert!((a - b).abs() < 0.1e4, "shear stress: demcontact {a}, Mindlin {b}");
    let (ga, gb) = (
        ours["shearStrain"].as_f64().unwrap(),
        theirs["shearStrain"].as_f64().unwrap(),
    );
    assert!(ga > 0.01 && (ga / gb - 1.0).abs() < 0.05, "shear strain {ga} vs {gb}");
}

/// Wall (one-sided, sense = 1), Facet and Box: a sphere at rest 1.5 R
/// beyond the far side has no interaction and stays at rest, as with YADE's
/// own law; a sphere within R behind a two-sided Wall or a Facet is pushed
/// away on its own side (-z), and one within R behind a one-sided Wall is
/// pushed through to the wall's side (+z), as YADE's own law does with the
/// same geometry.
#[test]
fn yade_walls_far_side_as_the_hosts_own_law() {
    let (r, _) = loop_results();
    for kind in ["far_wall", "far_facet", "far_box"] {
        for law in ["demcontact", "control"] {
            let c = &r[format!("{kind}_{law}").as_str()];
            assert!(c["raised"].is_null(), "{kind} {law}: {c}");
            assert_eq!(c["interactions"], 0, "{kind} {law}: {c}");
            assert_eq!(vector(&c["vel"]), [0.0; 3], "{kind} {law}: {c}");
        }
    }
    for (kind, sign) in [
        ("near_back_wall", -1.0),
        ("near_back_facet", -1.0),
        ("back_one_sided_wall", 1.0),
    ] {
        for law in ["demcontact", "control"] {
            let c = &r[format!("{kind}_{law}").as_str()];
            let v = vector(&c["vel"]);
            assert!(v[2] * sign > 0.1, "{kind} {law}: {c}");
            assert_eq!(c["deepOverlaps"], 0, "{kind} {law}: {c}");
        }
    }
}

/// Overlaps of at least R*: a sphere whose centre is inside a Box (overlap
/// R + 1 mm, YADE's Box geometry) and two spheres overlapping by 1.2 R*:
/// counted in deepOverlaps (every contact step: 150 of the box's 200 steps
/// before it is out to below R, all 5 of the pair's) and warned once per
/// run on stderr with the count and the largest overlap/R*; none for the
/// other scenes.
#[test]
fn yade_deep_overlaps_counted_and_warned_once_per_run() {
    let (r, stderr) = loop_results();
    let b = &r["deep_box"];
    let n = b["deepOverlaps"].as_u64().unwrap();
    assert!(n > 0 && n <= 200, "{b}");
    let p = &r["deep_pair"];
    assert_eq!(p["deepOverlaps"], 5, "{p}");
    assert!((p["deepOverlapWorst"].as_f64().unwrap() - 1.2).abs() < 1e-9, "{p}");
    let warnings: Vec<&str> = stderr.lines().filter(|l| l.contains("effective radius R*")).collect();
    assert_eq!(warnings.len(), 2, "one warning per run with deep contacts: {stderr}");
    let between = |text: &str, begin: &str, end: &str| -> String {
        let s = text.find(begin).unwrap_or_else(|| panic!("marker {begin}"));
        let e = s + text[s..].find(end).unwrap_or_else(|| panic!("marker {end}"));
        text[s..e].to_string()
    };
    let box_run = between(
        stderr,
        "walls box demcontact -0.001 begin",
        "walls box demcontact -0.001 end",
    );
    assert!(
        box_run.contains(&format!(
            "WARNING: demcontact: Law2_ScGeom_DemContactPhys_DemContact: {n} contact steps"
        )) && box_run.contains("largest overlap/R* = 1.2"),
        "{box_run}"
    );
    let pair_run = between(stderr, "deep pair begin", "deep pair end");
    assert!(
        pair_run
            .contains("5 contact steps had an overlap of at least the effective radius R* (largest overlap/R* = 1.2)")
            && pair_run.contains("the initial packing"),
        "{pair_run}"
    );
}

/// Contact counts, what is not the law's physics: a head-on collision with
/// the force criterion (e = 0.3) keeps its interaction with no force while
/// the spheres still overlap after the release (as YADE's own laws keep a
/// contact whose attraction they clamp), and no step leaves a real
/// interaction whose overlap is negative: the law has YADE erase it at the
/// first such step.
#[test]
fn yade_interaction_erased_when_the_overlap_ends() {
    let (r, _) = loop_results();
    let rec = r["release"].as_array().unwrap();
    let real: Vec<&Value> = rec.iter().filter(|x| x[0] == true).collect();
    assert!(real.len() > 100, "no contact: {}", rec.len());
    for x in &real {
        assert!(
            x[1].as_f64().unwrap() >= 0.0,
            "a real interaction with a negative overlap: {x}"
        );
    }
    let released = real.iter().filter(|x| x[2].as_f64().unwrap() == 0.0).count();
    assert!(released > 10, "no force-released steps: {released}");
    // the contact ended: the last step has no interaction
    assert_eq!(rec.last().unwrap()[0], false, "still in contact");
}

/// ViscElMat (t_c = 1 ms, e = 0.3): with the overlap criterion demcontact's
/// spring is YADE's own (Law2_ScGeom_ViscElPhys_Basic's closed form, k =
/// m* (pi^2 + ln^2 e)/t_c^2, Pournin et al. 2001) to round-off; with the
/// force criterion (the default) it is k = m* (tau(a)/t_c)^2 with tau(a) =
/// 2 arccos(a)/sqrt(1 - a^2) and a from e = exp(-a tau(a)) (the force
/// returns to zero at omega_d t = 2 arccos a, where the rebound speed is
/// e^(-a tau) of the impact's; docs/physics.md, "The linear spring from a
/// contact time"): 0.518 of YADE's for e = 0.3, the part of the larger
/// contact counts that docs/yade.md, "Contact counts", explains.
#[test]
fn yade_viscel_spring_by_criterion() {
    let (r, _) = loop_results();
    let k = &r["viscel_kn"];
    let (force, overlap, control) = (
        k["force"].as_f64().unwrap(),
        k["overlap"].as_f64().unwrap(),
        k["control"].as_f64().unwrap(),
    );
    assert!((overlap - control).abs() <= 1e-12 * control, "{k}");
    let e: f64 = 0.3;
    let tau = |a: f64| 2.0 * a.acos() / (1.0 - a * a).sqrt();
    let (mut lo, mut hi) = (0.0f64, 1.0 - 1e-15);
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if (-m * tau(m)).exp() > e {
            lo = m
        } else {
            hi = m
        }
    }
    let ratio = (tau(lo) / (std::f64::consts::PI.powi(2) + e.ln().powi(2)).sqrt()).powi(2);
    assert!(
        (force / control - ratio).abs() <= 1e-9 * ratio,
        "{k}: closed form {ratio}"
    );
}

/// A given friction is never ignored (every host's rule): the Ip2's
/// tangential='none' beside materials with frictionAngle > 0 stops the run
/// with a ValueError naming the attribute to change; frictionAngle 0 runs.
#[test]
fn yade_tangential_none_with_a_friction_raises() {
    let (r, _) = loop_results();
    let c = &r["tangential_none_friction"];
    assert_raised(
        c,
        "ValueError",
        &[
            "Ip2_FrictMat_FrictMat_DemContactPhys.tangential='none' makes the contacts frictionless",
            "the friction tan(frictionAngle) = 0.546",
            "tangential='mindlin'",
            "or give the materials frictionAngle = 0",
        ],
    );
    let ok = &r["tangential_none_frictionless"];
    assert!(ok["raised"].is_null(), "{ok}");
    assert_eq!(ok["iter"], 10, "{ok}");
}
