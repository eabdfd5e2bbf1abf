//! A dense bed in the real LAMMPS: 2000 spheres settling under gravity in a
//! box walled by `fix wall/gran/demcontact`, every sphere in contact with
//! several others at the end, for each law under the force criterion. No
//! NaN, no lost atoms, no sphere pushed through the floor, the mechanical
//! energy (kinetic + rotational + potential) never above its initial value
//! (the law dissipates; the leapfrog's energy error of the contacts in
//! progress is bounded by O(dt²), far below the tolerance used), and the bed
//! comes to rest (kinetic energy below 1e-3 of its peak after 0.32 s; the
//! viscoelastic law, whose e tends to 1 at low impact speed, is the slowest).
#![cfg(demcontact_host = "lammps")]

#[path = "hosts/workspace.rs"]
mod workspace;

use std::process::Command;

fn settle(style: &str, steps: u32) -> Vec<Vec<f64>> {
    let root = workspace::root();
    let dir = std::env::temp_dir().join(format!("demcontact-lammps-dense-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_demcontact-lammps"))
        .current_dir(&dir)
        .arg("-in")
        .arg(root.join("tests/lammps/settle.in"))
        .args(["-echo", "none", "-log", "none"])
        .arg("-var")
        .arg("register")
        .arg(root.join("tests/lammps/registered.in"))
        .args(["-var", "style", style, "-var", "steps", &steps.to_string()])
        .output()
        .expect("cannot start demcontact-lammps");
    let _ = std::fs::remove_dir_all(&dir);
    let t = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success() && !t.contains("ERROR"), "{style}:\n{t}");
    let rows: Vec<Vec<f64>> = t
        .lines()
        .filter(|l| l.starts_with("ENERGY "))
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|w| w.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert!(rows.len() > 10, "{style}: no energy output:\n{t}");
    rows
}

#[test]
fn a_bed_of_2000_spheres_settles_without_gaining_energy() {
    for law in [
        "tsuji",
        "hertz reference_speed 0.3",
        "linear stiffness 20000",
        "viscoelastic reference_speed 0.3",
    ] {
        let style = format!("law {law} separation force tangential mindlin");
        let rows = settle(&style, 16_000);
        // columns: step, ke, rke, pe, zmin, atoms
        let e0 = rows[0][1] + rows[0][2] + rows[0][3];
        let mut peak_ke: f64 = 0.0;
        for r in &rows {
            assert!(r.iter().all(|x| x.is_finite()), "{law}: {r:?}");
            assert_eq!(r[5], 2000.0, "{law}: atoms lost at step {}", r[0]);
            // no sphere (r = 2 mm) more than a tenth of its radius into the floor
            assert!(r[4] > 0.0018, "{law}: zmin {} at step {}", r[4], r[0]);
            let e = r[1] + r[2] + r[3];
            assert!(
                e <= e0 * (1.0 + 1e-9),
                "{law}: energy {e} above the initial {e0} at step {}",
                r[0]
            );
            peak_ke = peak_ke.max(r[1] + r[2]);
        }
        let last = rows.last().unwrap();
        assert!(
            last[1] + last[2] < 1e-3 * peak_ke,
            "{law}: not at rest: kinetic energy {} of a peak {peak_ke}",
            last[1] + last[2]
        );
        // the bed fell: potential energy well below the lattice's
        assert!(last[3] < 0.95 * rows[0][3], "{law}: {last:?}");
    }
}
