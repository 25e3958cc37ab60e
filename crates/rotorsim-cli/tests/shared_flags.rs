//! Flags that mean one thing on every command: `-j/--jobs` has one range on every command that
//! runs many points (`sweep`, `bifurcation`), a value out of range refused by name before
//! anything runs, and the results do not depend on the thread count (the points are
//! independent runs); `--steps` counts intervals, both ends included, in `bifurcation` as in
//! `campbell`.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-jobs-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

/// A four-point speed bifurcation of the default case (fig9) near its critical speed.
fn bifurcation(out: &std::path::Path, jobs: &str) -> std::process::Output {
    bin()
        .args([
            "bifurcation",
            "--from",
            "1500",
            "--to",
            "1800",
            "--steps",
            "4",
        ])
        .args([
            "--discard-revs",
            "20",
            "--revs",
            "20",
            "--force",
            "-j",
            jobs,
            "-o",
        ])
        .arg(out)
        .output()
        .expect("runs")
}

#[test]
fn bifurcation_points_are_the_same_on_one_thread_and_on_two() {
    let (one, two) = (temp("one"), temp("two"));
    for (dir, jobs) in [(&one, "1"), (&two, "2")] {
        let out = bifurcation(dir, jobs);
        assert!(
            out.status.success(),
            "-j {jobs}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let a = std::fs::read_to_string(one.join("bifurcation.csv")).expect("csv");
    let b = std::fs::read_to_string(two.join("bifurcation.csv")).expect("csv");
    assert!(a.lines().count() > 4 * 20, "{} rows", a.lines().count());
    assert_eq!(a, b);
}

#[test]
fn a_jobs_count_out_of_range_is_refused_by_name_on_every_command() {
    for jobs in ["0", "-2", "5000"] {
        let dir = temp(&format!("bad{jobs}"));
        let out = bifurcation(&dir, jobs);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "bifurcation -j {jobs}: {err}");
        assert!(
            err.contains(&format!("--jobs = {jobs}: must be 1 to 1024")),
            "{err}"
        );
        assert!(!dir.join("bifurcation.csv").exists());
        let sweep = bin()
            .args(["sweep", "no-such-sweep.toml", "-j", jobs, "-o"])
            .arg(&dir)
            .output()
            .expect("runs");
        let err = String::from_utf8_lossy(&sweep.stderr);
        assert_eq!(sweep.status.code(), Some(2), "sweep -j {jobs}: {err}");
        assert!(
            err.contains(&format!("--jobs = {jobs}: must be 1 to 1024")),
            "{err}"
        );
    }
}

#[test]
fn bifurcation_steps_count_intervals_with_both_ends_as_campbell_does() {
    let dir = temp("steps");
    let out = bifurcation(&dir, "2");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("note: --steps counts intervals (4 intervals, 5 values"),
        "{err}"
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("bifurcation.json")).expect("json"))
            .expect("parses");
    let values: Vec<f64> = doc["points"]
        .as_array()
        .expect("points")
        .iter()
        .map(|p| p["value"].as_f64().expect("value"))
        .collect();
    // --from 1500 --to 1800 --steps 4: 75 rpm apart, both ends included.
    let expected = [1500.0, 1575.0, 1650.0, 1725.0, 1800.0];
    assert_eq!(values.len(), expected.len(), "{values:?}");
    for (v, e) in values.iter().zip(expected) {
        assert!((v - e).abs() < 1e-9, "{values:?}");
    }
}

#[test]
fn campbell_of_the_four_dof_rotor_runs_with_its_defaults_and_finds_the_closed_form_criticals() {
    let dir = temp("campbell-4dof");
    let out = bin()
        .args([
            "campbell",
            "--paper-case",
            "fig9-torsion-stiff-rub",
            "--to-rpm",
            "5000",
            "-o",
        ])
        .arg(&dir)
        .output()
        .expect("runs");
    // The default --modes (8) is more than the 4-DOF rotor has: every mode is tracked.
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("campbell.json")).expect("campbell.json"),
    )
    .expect("json");
    let criticals = json["campbell"]["critical_speeds"]
        .as_array()
        .expect("list");
    let at = |kind: &str, whirl: &str| {
        criticals
            .iter()
            .find(|c| c["harmonic"] == 1 && c["kind"] == kind && c["whirl"] == whirl)
            .and_then(|c| c["speed_rad_s"].as_f64())
            .expect("a 1X critical")
    };
    // Table 1: k = 5e5 N/m, M + m_u = 16.4701 kg, zeta_l = 0.0175; the 1X line meets the
    // damped lateral frequency omega_n sqrt(1 - zeta^2).
    let (w_n, zeta) = ((5e5f64 / 16.4701).sqrt(), 0.0175f64);
    let expected = w_n * (1.0 - zeta * zeta).sqrt();
    let got = at("lateral", "forward");
    assert!(
        (got - expected).abs() < 1e-5 * expected,
        "{got} vs {expected}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn modes_of_the_four_dof_rotor_are_table_1s_lateral_and_torsional_modes() {
    let dir = temp("modes-4dof");
    let out = bin()
        .args([
            "modes",
            "--paper-case",
            "fig9-torsion-stiff-rub",
            "--speed-rpm",
            "1000",
            "-o",
        ])
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("modes.json")).expect("modes.json"))
            .expect("json");
    let modes = json["modes"].as_array().expect("modes");
    let find = |kind: &str, whirl: &str| {
        modes
            .iter()
            .find(|m| m["kind"] == kind && m["whirl"] == whirl)
            .expect("the mode")
    };
    // Table 1: omega_L = sqrt(k / (M + m_u)), zeta_l = 0.0175, for either whirl (no
    // gyroscopic coupling in the paper's rotor); the free rotation is the rigid-body pair.
    let w_l = (5e5f64 / 16.4701).sqrt();
    for whirl in ["forward", "backward"] {
        let m = find("lateral", whirl);
        let w = m["natural_frequency_rad_s"].as_f64().expect("frequency");
        assert!((w - w_l).abs() < 1e-6 * w_l, "{whirl}: {w} vs {w_l}");
        let zeta = m["damping_ratio"].as_f64().expect("zeta");
        assert!((zeta - 0.0175).abs() < 1e-9, "{zeta}");
    }
    // Torsion: 451.419 rad/s (docs/case-files.md, k_T / J_red), zeta_T = 1.23e-3.
    let t = find("torsional", "none");
    let w_t = t["natural_frequency_rad_s"].as_f64().expect("frequency");
    assert!((w_t - 451.419).abs() < 1e-3, "{w_t}");
    assert_eq!(json["rigid_body_modes"].as_array().map(Vec::len), Some(2));
    assert_eq!(modes.len(), 3);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn static_sag_of_the_four_dof_rotor_is_its_weight_over_the_shaft_stiffness() {
    let dir = temp("static-4dof");
    let out = bin()
        .args(["static", "--paper-case", "fig9-torsion-stiff-rub", "-o"])
        .arg(&dir)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("static.json")).expect("static.json"),
    )
    .expect("json");
    // Table 1: (M + m_u) g / k with g = 9.80665 m/s^2, k = 5e5 N/m, downwards.
    let expected = -16.4701 * 9.80665 / 5e5;
    let y = json["static"]["y_m"][0].as_f64().expect("y");
    assert!(
        (y - expected).abs() < 1e-9 * expected.abs(),
        "{y} vs {expected}"
    );
    let x = json["static"]["x_m"][0].as_f64().expect("x");
    assert!(x.abs() < 1e-15, "{x}");
    let _ = std::fs::remove_dir_all(&dir);
}
