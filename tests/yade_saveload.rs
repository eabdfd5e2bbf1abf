//! O.save / O.load with the demcontact classes in real YADE: the Ip2's
//! attributes and an interaction's DemContactPhys (pair constants, contact
//! history, the tangential dashpot's last slip velocity, and with
//! integration='step_average' its last rate, force and reach) survive XML and gzipped binary archives, and a collision continued
//! after loading ends exactly (bitwise) as the uninterrupted one.
#![cfg(demcontact_host = "yade")]

#[path = "yade/common.rs"]
mod common;

#[test]
fn yade_save_load_keeps_law_and_contact_state() {
    for integration in ["point", "step_average"] {
        save_load(integration);
    }
}

fn save_load(integration: &str) {
    let dir = common::scratch(&format!("saveload-{integration}"));
    let out = dir.join("results.json");
    common::run_yade(&dir, 1, "saveload.py", &[out.to_str().unwrap(), integration]);
    let r: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out).unwrap()).unwrap();
    assert_eq!(r["nErrors"], 0);
    assert_eq!(r["ip2"]["integration"], integration);
    let before = &r["before"];
    // the step average's state, mid-contact: the last rate, force and reach
    // (1 + the part of the step the last force covered); a point law keeps
    // none, but its tangential dashpot (tangentialDamping 0.1) marks the
    // contact as not fresh with a reach of 1
    let rate = before["previousOverlapRate"].as_f64().unwrap();
    let force = before["previousNormalForce"].as_f64().unwrap();
    let reach = before["previousReach"].as_f64().unwrap();
    if integration == "step_average" {
        assert!(rate != 0.0 && force > 0.0 && (1.0..=1.5).contains(&reach), "{before}");
    } else {
        assert!(rate == 0.0 && force == 0.0 && reach == 1.0, "{before}");
    }
    // the dashpot's last slip velocity (the oblique approach slips along y)
    assert!(
        before["previousSlipVelocity"][1].as_f64().unwrap().abs() > 1e-6,
        "{before}"
    );
    // mid-contact, engaged, with a tangential history: the state is not trivial
    assert_eq!(before["flags"], 1, "{before}");
    assert_eq!(r["material"]["cls"], "DemContactMat");
    assert_eq!(r["material"]["en"], 0.4);
    assert_eq!(r["ip2"]["en"]["algo"], "min", "{}", r["ip2"]);
    assert_eq!(before["en"], 0.4, "the MatchMaker's e: {before}");
    assert_eq!(before["tangensOfFrictionAngle"], 0.46f64.tan(), "{before}");
    assert!(before["fn"].as_f64().unwrap() > 0.0);
    assert!(
        before["tangentialSpringForce"][1].as_f64().unwrap().abs() > 1e-7,
        "{before}"
    );
    // the spring force is the core's history of the force on i = body 2, as
    // shearForce is (they differ by the tangential dashpot)
    assert!(
        before["tangentialSpringForce"][1].as_f64().unwrap() * before["shearForce"][1].as_f64().unwrap() > 0.0,
        "tangentialSpringForce and shearForce point opposite ways: {before}"
    );
    for f in ["scene.xml", "scene.yade.gz"] {
        let l = &r[f];
        assert_eq!(l["ip2_class"], "Ip2_FrictMat_FrictMat_DemContactPhys", "{f}");
        assert_eq!(l["law_class"], "Law2_ScGeom_DemContactPhys_DemContact", "{f}");
        assert_eq!(l["phys_class"], "DemContactPhys", "{f}");
        assert_eq!(l["ip2"], r["ip2"], "{f}: Ip2 attributes");
        assert_eq!(l["material"], r["material"], "{f}: DemContactMat attributes");
        assert_eq!(&l["phys"], before, "{f}: DemContactPhys after loading");
        assert_eq!(
            l["end"], r["reference"],
            "{f}: continued collision differs from the uninterrupted one"
        );
    }
}
