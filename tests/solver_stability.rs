//! The stiff/extreme case table: no NaN, no panic, no silent wrong answer.

use demcontact_analysis::stability::{cases, run, table};

#[test]
fn extreme_table_is_finite_checked_or_clearly_rejected() {
    let start = std::time::Instant::now();
    let rows = table();
    assert_eq!(rows.len(), cases().len());
    let mut failures = Vec::new();
    for r in &rows {
        eprintln!(
            "{:<40} {:>7} {:>8} e_ref {:>10} e_verlet {:>10} dt/t0 {:>8} δ/R* {:>9} | {}",
            r.case.label,
            r.case.model,
            format!("{:?}", r.case.separation),
            r.reference.map(|s| format!("{:.6}", s.restitution)).unwrap_or_default(),
            r.verlet.map(|s| format!("{:.6}", s.restitution)).unwrap_or_default(),
            format!("{:.1e}", r.verlet_dt / r.time_scale),
            format!("{:.1e}", r.overlap_over_radius),
            r.status
        );
        if !r.ok {
            failures.push(format!("{}: {}", r.case.label, r.status));
        }
        assert!(!r.status.contains("PANIC"), "{}", r.case.label);
        if r.case.must_fail {
            // Rejected with a message naming a parameter and its range.
            assert!(
                r.status.starts_with("error:") && (r.status.contains("range") || r.status.contains("allowed")),
                "{}: {}",
                r.case.label,
                r.status
            );
        } else {
            for s in [r.reference.unwrap(), r.verlet.unwrap()] {
                assert!(s.restitution.is_finite() && s.peak_force.is_finite() && s.max_overlap.is_finite());
                assert!(s.contact_time.is_finite() || !s.separated);
                assert!(
                    (0.0..=1.0 + 1e-12).contains(&s.restitution) || s.restitution < 1.01,
                    "{}",
                    r.case.label
                );
            }
            assert!(r.unstable_detected, "{}", r.case.label);
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
    eprintln!("{} rows in {:.2} s", rows.len(), start.elapsed().as_secs_f64());
    // Serialisable for the CLI/report.
    let json = serde_json::to_string(&rows[0]).unwrap();
    assert!(json.contains("\"restitution\""));
    let _ = run(&cases()[0]);
}
