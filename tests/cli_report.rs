//! `demcontact report --quick --out DIR`: report.md and every SVG it links.

mod common;

#[test]
fn report_writes_markdown_and_figures() {
    let dir = common::cli::temp_dir("report");
    let out = dir.join("nested").join("report");
    let stdout = common::cli::ok(&["report", "--quick", "--no-progress", "--out", out.to_str().unwrap()]);
    assert!(stdout.contains("report.md"), "{stdout}");
    let md = std::fs::read_to_string(out.join("report.md")).expect("report.md written");

    // Every linked figure exists and is an SVG with axis labels in it.
    let links: Vec<&str> = md
        .split("](")
        .skip(1)
        .filter_map(|s| s.split(')').next())
        .filter(|l| l.ends_with(".svg"))
        .collect();
    for expected in [
        "fig6_restitution_vs_damping.svg",
        "fig2_linear_force_time.svg",
        "fig3_tsuji_force_time.svg",
        "same_restitution_force_time.svg",
        "work_precision.svg",
        "error_vs_dt.svg",
        "oblique_mbf.svg",
        "loaded_ratchet.svg",
    ] {
        assert!(
            links.contains(&expected),
            "report.md does not link {expected}: {links:?}"
        );
    }
    for l in &links {
        let svg = std::fs::read_to_string(out.join(l)).unwrap_or_else(|e| panic!("{l}: {e}"));
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{l} is not an SVG"
        );
        assert!(svg.contains("<text"), "{l} has no text (axis labels)");
        assert!(!svg.contains("NaN"), "{l} contains NaN coordinates");
    }

    // The sections and tables are there, with numbers and no NaN.
    for needle in [
        "# demcontact report",
        "Fig. 6",
        "Figs. 2, 3",
        "Calibration",
        "| e | a overlap | a force |",
        "Round trip",
        "Observed order of convergence",
        "dt advisor",
        "Stiff and extreme cases",
        "0 failed",
        "Maw, Barber & Fawcett",
        "largest relative energy gain",
        "Loaded contacts: why the force criterion is memoryless",
        "The kicked prestress",
        "old rule: re-engage on δ − δ_r",
    ] {
        assert!(md.contains(needle), "report.md lacks {needle:?}");
    }
    // No table cell is NaN (a case label or an error message may say "NaN").
    for line in md.lines().filter(|l| l.starts_with('|')) {
        assert!(line.split('|').all(|c| c.trim() != "NaN"), "{line}");
    }

    // Running again into the same folder overwrites it.
    common::cli::ok(&["report", "--quick", "--no-progress", "--out", out.to_str().unwrap()]);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn report_into_a_file_is_an_error() {
    let dir = common::cli::temp_dir("report-file");
    let file = dir.join("plain-file");
    std::fs::write(&file, "x").unwrap();
    let out = common::cli::run(&["report", "--quick", "--no-progress", "--out", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("--out"), "{err}");
    let _ = std::fs::remove_dir_all(dir);
}
