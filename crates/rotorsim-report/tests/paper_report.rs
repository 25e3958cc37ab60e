//! `rotorsim paper` on a shortened end time produces every plot and the report, and the
//! report's table holds the paper's figures and rotorsim's.

use rotorsim_report::paper::{run_paper, PaperOptions};

#[test]
fn shortened_paper_run_writes_every_figure_and_the_report() {
    let dir = std::env::temp_dir().join(format!("rotorsim-paper-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let opts = PaperOptions {
        out_dir: dir.clone(),
        end_time_s: Some(4.0),
        ..PaperOptions::default()
    };
    let summary = run_paper(&opts).expect("paper run");
    // Fig. 4 (3 panels: torque, speed, speed deficit) + lateral cases (a, b) + lateral-torsional cases (a, b, c):
    // fig5, fig6, fig6-scaled: 3 x 2; fig7..fig11 and two scaled: 7 x 3.
    assert_eq!(summary.figures.len(), 3 + 3 * 2 + 7 * 3);
    for png in &summary.figures {
        let bytes = std::fs::read(png).expect("figure written");
        assert!(
            bytes.starts_with(b"\x89PNG\r\n\x1a\n") && bytes.len() > 5000,
            "{}",
            png.display()
        );
        assert!(
            png.with_extension("svg").exists(),
            "{} has no SVG",
            png.display()
        );
    }
    let md = std::fs::read_to_string(&summary.markdown).expect("report.md");
    // The report must show what the runs computed: each case's R_max and contact count as its
    // summary.json has them, and both friction laws on the rub cases.
    for case in [
        "fig5-lateral",
        "fig8-torsion-stiff",
        "fig9-torsion-stiff-rub",
        "fig11-cross-coupled-rub-scaled",
    ] {
        let text = std::fs::read_to_string(dir.join(case).join("summary.json")).expect("summary");
        let s: serde_json::Value = serde_json::from_str(&text).expect("json");
        let r_max = format!("{:.4e}", s["r_max_m"].as_f64().expect("r_max"));
        let row = md
            .lines()
            .find(|l| l.starts_with(&format!("| {case} |")))
            .unwrap_or_else(|| panic!("no outcome row for {case}"));
        assert!(row.contains(&r_max), "{case}: R_max {r_max} not in {row}");
        let contacts = format!("| {} |", s["contact_count"].as_u64().expect("count"));
        assert!(row.contains(&contacts), "{case}: {contacts} not in {row}");
    }
    let laws: Vec<&str> = md
        .lines()
        .filter(|l| l.starts_with("| fig9-torsion-stiff-rub | "))
        .filter(|l| l.contains("| paper |") || l.contains("| sliding |"))
        .collect();
    assert_eq!(laws.len(), 4, "friction-law rows: {laws:?}");
    let html = std::fs::read_to_string(&summary.html).expect("report.html");
    assert!(
        html.contains("data:image/png;base64,") && !html.contains("(image "),
        "images not embedded"
    );
    assert!(
        !html.contains("http://") && !html.contains("https://"),
        "the report must not need the network"
    );
    for case in [
        "fig5-lateral",
        "fig9-torsion-stiff-rub",
        "fig11-cross-coupled-rub-scaled",
    ] {
        assert!(
            dir.join(case).join("summary.json").exists(),
            "{case} results"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
