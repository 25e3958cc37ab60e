//! Issue 20's small things end to end: `cases` lists every built-in case and `--paper-case`
//! runs them (a `-scaled` variant with its clearance at the paper's ratio of the no-rub run's
//! R_max), `run --plot` draws the orbit from the dense output and says so, `plot` of the same
//! folder says it draws the 1 ms samples, the console prints no `0.0000e0` and `none` for the
//! lateral model's psi, and `plot SWEEPDIR` draws a heat map or says what is allowed.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-builtin-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn run(args: &[&str], out: &Path) -> String {
    let o = bin().args(args).arg("-o").arg(out).output().expect("runs");
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("read")).expect("json")
}

#[test]
fn cases_lists_the_variants_and_paper_case_runs_a_scaled_one_with_run_plot() {
    let listed = bin().arg("cases").output().expect("runs");
    let listed = String::from_utf8_lossy(&listed.stdout);
    for name in [
        "fig4-drive",
        "fig6-lateral-rub-scaled",
        "fig9-torsion-stiff-rub-scaled",
        "fig11-cross-coupled-rub-scaled",
    ] {
        assert!(
            listed
                .lines()
                .any(|l| l.split_whitespace().next() == Some(name)),
            "{name} not listed:\n{listed}"
        );
    }
    let base = temp("scaled");
    // The no-rub run the clearance is scaled from, at its full 20 s.
    run(
        &["run", "--quiet", "--paper-case", "fig8-torsion-stiff"],
        &base.join("fig8"),
    );
    let r_max = json(&base.join("fig8/summary.json"))["r_max_m"]
        .as_f64()
        .expect("r_max_m");
    let dir = base.join("scaled");
    let stdout = run(
        &[
            "run",
            "--paper-case",
            "fig9-torsion-stiff-rub-scaled",
            "--set",
            "solver.end_time_s=3.8",
            "--plot",
        ],
        &dir,
    );
    assert!(stdout.contains("plots "), "{stdout}");
    let case: toml::Value =
        toml::from_str(&std::fs::read_to_string(dir.join("case.toml")).expect("case.toml"))
            .expect("toml");
    let clearance = case["stator"]["clearance_m"].as_float().expect("clearance");
    let expected = 1.7 / 1.88 * r_max;
    assert!(
        (clearance - expected).abs() <= 1e-12 * expected,
        "clearance {clearance:e}, 1.7/1.88 of fig8's R_max {expected:e}"
    );
    let summary = json(&dir.join("summary.json"));
    assert_eq!(summary["case"], "fig9-torsion-stiff-rub-scaled");
    assert_eq!(summary["final_state_names"][2], "x_m");
    let svg = |d: &Path| std::fs::read_to_string(d.join("orbit.svg")).expect("orbit.svg");
    assert!(svg(&dir.join("plots")).contains("dense output every 100 µs"));
    let replot = base.join("replot");
    run(&["plot", dir.to_str().expect("utf-8")], &replot);
    assert!(svg(&replot).contains("orbit, 1 ms samples"));
    let _ = std::fs::remove_dir_all(&base);
}

#[test]
fn console_prints_plain_zeros_and_none_for_the_lateral_models_psi() {
    let dir = temp("lateral");
    let stdout = run(
        &[
            "run",
            "--paper-case",
            "fig5-lateral",
            "--set",
            "solver.end_time_s=1",
        ],
        &dir,
    );
    assert!(stdout.contains("psi_max   none"), "{stdout}");
    assert!(stdout.contains("contacts  0\n"), "{stdout}");
    assert!(
        !stdout.contains("0.0000e0") && !stdout.contains("-0.0"),
        "{stdout}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_of_a_sweep_folder_draws_a_heat_map_or_names_what_is_allowed() {
    let dir = temp("sweep");
    let sweep =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/sweeps/clearance-friction.toml");
    let o = bin()
        .arg("sweep")
        .arg(&sweep)
        .arg("-o")
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = bin()
        .args(["plot", "--scalar", "contact_count"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("plots/heat_map_contact_count.png").is_file());
    assert!(dir.join("plots/heat_map_contact_count.svg").is_file());
    let o = bin()
        .args(["plot", "--scalar", "rmax"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("rmax") && err.contains("r_max_m"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
