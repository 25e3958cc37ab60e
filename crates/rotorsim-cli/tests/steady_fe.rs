//! `rotorsim steady` on a finite-element rotor: the 1X amplitude at the probe named by
//! `--probe-node` is the linear unbalance response there (`rotorsim unbalance-response`,
//! matched to ROSS), and a node without a probe is refused by name.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-steady-fe-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temporary folder");
    d
}

fn two_disk() -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors/two-disk.toml")
        .display()
        .to_string()
}

#[test]
fn steady_at_a_named_probe_is_the_unbalance_response_there() {
    let dir = temp("probe");
    let out = bin()
        .args([
            "steady",
            &two_disk(),
            "--speed-rpm",
            "3000",
            "--discard-revs",
            "300",
            "--revs",
            "20",
            "--probe-node",
            "8",
            "-o",
        ])
        .arg(dir.join("steady"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let steady: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("steady/steady.json")).expect("steady.json"),
    )
    .expect("json");
    assert_eq!(steady["probe"], "node8");
    assert_eq!(steady["response"]["kind"], "periodic");
    assert_eq!(steady["response"]["n"], 1);
    let one_x = steady["orders"][0][1].as_f64().expect("1X");
    let out = bin()
        .args([
            "unbalance-response",
            &two_disk(),
            "--to-rpm",
            "3000",
            "--steps",
            "2",
            "-o",
        ])
        .arg(dir.join("ur"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = std::fs::read_to_string(dir.join("ur/unbalance_response.csv")).expect("csv");
    let linear: f64 = table
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect::<Vec<_>>())
        .find(|r| r[1] == "8" && (r[0].parse::<f64>().expect("speed") - 3000.0).abs() < 1e-9)
        .map(|r| r[2].parse().expect("amplitude"))
        .expect("node 8 at 3000 rpm");
    assert!(
        (one_x - linear).abs() < 1e-5 * linear,
        "1X {one_x:e} against the linear {linear:e}"
    );
    // A node no probe reports is refused with the probed nodes.
    let out = bin()
        .args([
            "steady",
            &two_disk(),
            "--speed-rpm",
            "3000",
            "--probe-node",
            "5",
            "-o",
        ])
        .arg(dir.join("bad"))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--probe-node") && err.contains("[4, 8]"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn waterfall_of_a_finite_element_start_up_at_a_named_probe() {
    let dir = temp("waterfall");
    let ramp = [
        "--set",
        "solver.end_time_s=3.0",
        "--set",
        "drive.profile=\"ramp\"",
        "--set",
        "drive.target_speed_rpm=3000.0",
        "--set",
        "drive.ramp_time_s=3.0",
    ];
    let out = bin()
        .args(["waterfall", &two_disk(), "--probe-node", "8"])
        .args(ramp)
        .arg("-o")
        .arg(dir.join("w"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("at node8"));
    // The last window's strongest line is the forward 1X (speed / 60 within two bins of 2 Hz).
    let text = std::fs::read_to_string(dir.join("w/waterfall.csv")).expect("waterfall.csv");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    let last = rows.last().expect("rows")[0];
    let window: Vec<&Vec<f64>> = rows
        .iter()
        .filter(|r| r[0].to_bits() == last.to_bits())
        .collect();
    let peak = window
        .iter()
        .max_by(|a, b| a[3].total_cmp(&b[3]))
        .expect("a spectrum");
    assert!(
        (peak[2] - peak[1] / 60.0).abs() <= 4.0,
        "peak {} Hz at {} rpm",
        peak[2],
        peak[1]
    );
    let out = bin()
        .args(["waterfall", &two_disk(), "--probe-node", "6"])
        .args(ramp)
        .arg("-o")
        .arg(dir.join("bad"))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("[4, 8]"));
    assert!(!dir.join("bad/waterfall.csv").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_finite_element_speed_bifurcation_sits_on_the_unbalance_response() {
    let dir = temp("bifurcation");
    let out = bin()
        .args([
            "bifurcation",
            &two_disk(),
            "--from",
            "1000",
            "--to",
            "3000",
            "--steps",
            "2",
        ])
        .args([
            "--discard-revs",
            "300",
            "--revs",
            "10",
            "--probe-node",
            "8",
            "-o",
        ])
        .arg(dir.join("b"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = bin()
        .args([
            "unbalance-response",
            &two_disk(),
            "--to-rpm",
            "3000",
            "--steps",
            "3",
            "-o",
        ])
        .arg(dir.join("ur"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let linear: Vec<Vec<f64>> = std::fs::read_to_string(dir.join("ur/unbalance_response.csv"))
        .expect("csv")
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .filter(|r: &Vec<f64>| r[1].to_bits() == 8.0f64.to_bits())
        .collect();
    let text = std::fs::read_to_string(dir.join("b/bifurcation.csv")).expect("bifurcation.csv");
    let mut seen = 0;
    for line in text.lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        let rpm: f64 = c[0].parse().expect("speed");
        let (x, y): (f64, f64) = (c[1].parse().expect("x"), c[2].parse().expect("y"));
        assert_eq!(c[3], "period-1", "{line}");
        // At the section (angle 0) the orbit x = |Q_x| cos(arg Q_x), y likewise, at node 8.
        let l = linear
            .iter()
            .find(|r| (r[0] - rpm).abs() < 1e-6)
            .expect("the speed in the linear table");
        let (xl, yl) = (l[2] * l[3].cos(), l[4] * l[5].cos());
        let err = (x - xl).abs().max((y - yl).abs()) / l[6];
        assert!(
            err < 1e-5,
            "{rpm} rpm: section ({x:e}, {y:e}) vs ({xl:e}, {yl:e}): {err:.1e}"
        );
        seen += 1;
    }
    assert_eq!(seen, 30, "3 speeds of 10 section points each");
    // Continuation starts a point from the previous one's 4-DOF state: refused in words.
    let out = bin()
        .args([
            "bifurcation",
            &two_disk(),
            "--from",
            "1000",
            "--to",
            "3000",
            "--continue",
            "-o",
        ])
        .arg(dir.join("c"))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--continue"));
    let _ = std::fs::remove_dir_all(&dir);
}
