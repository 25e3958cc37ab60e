//! The `rotorsim` binary end to end: exit statuses, partial results on faults and on
//! interruption, and refusal to overwrite another case's results.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("valid JSON")
}

/// Rows of timeseries.csv, each checked to have every column and only finite numbers.
fn rows(dir: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(dir.join("timeseries.csv")).expect("timeseries.csv");
    let mut lines = text.lines();
    let header = lines.next().expect("header");
    let columns = header.split(',').count();
    assert_eq!(columns, 14);
    assert!(text.ends_with('\n'), "last row incomplete");
    lines
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().expect("number")).collect();
            assert_eq!(v.len(), columns, "short row {l:?}");
            assert!(v.iter().all(|x| x.is_finite()), "non-finite row {l:?}");
            v
        })
        .collect()
}

#[test]
fn bad_override_exits_2_with_one_line() {
    let out = bin()
        .args(["run", "--quiet", "--set", "stator.clearance_m=0"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("stator.clearance_m") && err.contains("> 0"),
        "{err}"
    );
}

#[test]
fn forced_solver_failure_exits_1_and_keeps_finite_data() {
    let dir = temp("failure");
    // An absurdly stiff stator with a small step budget: the contact needs more steps than
    // allowed, and the run must stop cleanly with what it computed.
    let out = bin()
        .args(["run", "--quiet", "-o"])
        .arg(&dir)
        .args([
            "--set",
            "stator.stiffness_n_per_m=1e16",
            "--set",
            "solver.max_steps=12000",
            "--set",
            "solver.end_time_s=6",
        ])
        .output()
        .expect("runs");
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let s = summary(&dir);
    assert_eq!(s["outcome"], "solver-failure");
    assert!(
        s["outcome_description"]
            .as_str()
            .unwrap_or("")
            .contains("steps"),
        "{}",
        s["outcome_description"]
    );
    let stop = s["stop_time_s"].as_f64().expect("stop time");
    let data = rows(&dir);
    let last = data.last().expect("rows")[0];
    assert!(
        last <= stop && stop - last < 1e-3 + 1e-12,
        "last row {last} vs stop {stop}"
    );
    assert!(s["final_state"]
        .as_array()
        .expect("state")
        .iter()
        .all(|v| v.as_f64().is_some_and(f64::is_finite)));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn wall_clock_limit_stops_with_partial_results() {
    let dir = temp("wall");
    let out = bin()
        .args([
            "run",
            "--quiet",
            "--paper-case",
            "fig8-torsion-stiff",
            "--max-wall-s",
            "0.3",
            "-o",
        ])
        .arg(&dir)
        .args([
            "--set",
            "solver.end_time_s=2000",
            "--set",
            "drive.ramp_time_s=2000",
        ])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(1));
    let s = summary(&dir);
    assert_eq!(s["outcome"], "wall-clock-limit");
    let stop = s["stop_time_s"].as_f64().expect("stop");
    let last = rows(&dir).last().expect("rows")[0];
    assert!(last <= stop && stop - last < 1e-3 + 1e-12);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Starts a long fig8 run into `dir` and returns once it is streaming rows.
fn spawn_streaming_run(dir: &Path) -> std::process::Child {
    let child = bin()
        .args(["run", "--quiet", "--paper-case", "fig8-torsion-stiff", "-o"])
        .arg(dir)
        .args([
            "--set",
            "solver.end_time_s=5000",
            "--set",
            "drive.ramp_time_s=5000",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("starts");
    let started = Instant::now();
    let tmp = dir.join("timeseries.csv.tmp");
    while std::fs::metadata(&tmp).map_or(0, |m| m.len()) < 200_000 {
        assert!(
            started.elapsed() < Duration::from_secs(30),
            "the run never started writing"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    child
}

#[test]
fn sigint_finishes_the_step_and_writes_a_consistent_partial_result() {
    let dir = temp("sigint");
    let mut child = spawn_streaming_run(&dir);
    let tmp = dir.join("timeseries.csv.tmp");
    assert!(
        !dir.join("timeseries.csv").exists(),
        "no final name before the run ends"
    );
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(killed.success());
    let status = child.wait().expect("exits");
    assert_eq!(status.code(), Some(130));
    let s = summary(&dir);
    assert_eq!(s["outcome"], "interrupted");
    let stop = s["stop_time_s"].as_f64().expect("stop");
    assert!(stop > 0.0 && stop < 5000.0);
    let data = rows(&dir);
    let last = data.last().expect("rows")[0];
    assert!(
        last <= stop && stop - last < 1e-3 + 1e-12,
        "last row {last} vs stop {stop}"
    );
    assert_eq!(s["samples"].as_u64(), Some(data.len() as u64));
    assert!(!tmp.exists(), "temporary file left behind");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn refuses_to_overwrite_another_cases_results_without_force() {
    let dir = temp("overwrite");
    let ok = bin()
        .args(["run", "--quiet", "--set", "solver.end_time_s=0.1", "-o"])
        .arg(&dir)
        .status()
        .expect("runs");
    assert!(ok.success());
    let out = bin()
        .args([
            "run",
            "--quiet",
            "--paper-case",
            "fig5-lateral",
            "--set",
            "solver.end_time_s=0.1",
            "-o",
        ])
        .arg(&dir)
        .output()
        .expect("runs");
    assert_ne!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));
    let forced = bin()
        .args([
            "run",
            "--quiet",
            "--force",
            "--paper-case",
            "fig5-lateral",
            "--set",
            "solver.end_time_s=0.1",
            "-o",
        ])
        .arg(&dir)
        .status()
        .expect("runs");
    assert!(forced.success());
    assert_eq!(summary(&dir)["case"], "fig5-lateral");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Waits up to `deadline` for `child` to exit; kills it and fails if it does not.
fn exit_within(child: &mut std::process::Child, deadline: Duration, what: &str) -> i32 {
    let since = Instant::now();
    loop {
        if let Some(s) = child.try_wait().expect("status") {
            return s.code().unwrap_or(-1);
        }
        if since.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("still running {deadline:?} after {what}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn second_sigint_exits_at_once_without_a_truncated_final_file() {
    let dir = temp("sigint2");
    std::fs::create_dir_all(&dir).expect("dir");
    // The graceful finish after the first signal writes case.toml through case.toml.tmp; made
    // a FIFO with no reader, that open blocks for ever where no flag can be polled (as a
    // stalled file system would). Only the second signal can end the process then.
    let fifo = dir.join("case.toml.tmp");
    assert!(Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo")
        .success());
    let mut child = spawn_streaming_run(&dir);
    let pid = child.id().to_string();
    let sigint = || {
        assert!(Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .expect("kill")
            .success());
    };
    sigint();
    // The first signal ends the integration; the time series gets its final name, then the
    // finish blocks on the FIFO.
    let started = Instant::now();
    while !dir.join("timeseries.csv").exists() {
        assert!(
            started.elapsed() < Duration::from_secs(10),
            "the run did not stop after the first SIGINT"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(Duration::from_millis(300));
    assert!(
        child.try_wait().expect("status").is_none(),
        "the graceful finish was expected to block on the FIFO"
    );
    sigint();
    assert_eq!(
        exit_within(&mut child, Duration::from_secs(5), "the second SIGINT"),
        130
    );
    // Every file under a final name is complete; the unfinished ones have none.
    assert!(!rows(&dir).is_empty());
    assert!(!dir.join("summary.json").exists());
    assert!(!dir.join("case.toml").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// A closed stdout (`rotorsim run | head`) ends the printing, not the command: no panic, exit
/// 0, and the run's files complete. Seen failing (a "failed printing to stdout: Broken pipe"
/// panic, exit 101) with the console summary printed by `println!`.
#[test]
fn closed_stdout_is_not_a_crash() {
    let dir = temp("closed-stdout");
    let mut child = bin()
        .args([
            "run",
            "--paper-case",
            "fig8-torsion-stiff",
            "--set",
            "solver.end_time_s=0.5",
            "-o",
        ])
        .arg(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    drop(child.stdout.take());
    let out = child.wait_with_output().expect("wait");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "status {:?}, stderr {stderr}",
        out.status
    );
    assert!(!stderr.contains("panicked"), "stderr {stderr}");
    assert_eq!(summary(&dir)["outcome"], "completed");
    assert_eq!(rows(&dir).len(), 501);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn negative_counts_and_speeds_are_refused_by_name() {
    let rotor = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/rotors/two-disk.toml"
    );
    for (args, flag) in [
        (
            vec!["modes", rotor, "--speed-rpm", "-100"],
            "--speed-rpm = -100",
        ),
        (
            vec!["modes", rotor, "--plot-modes", "-1"],
            "--plot-modes = -1",
        ),
        (
            vec!["campbell", rotor, "--to-rpm", "3000", "--modes", "-3"],
            "--modes = -3",
        ),
        (
            vec!["critical-speeds", rotor, "--count", "0"],
            "--count = 0",
        ),
    ] {
        let out = bin().args(&args).output().expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
}

#[test]
fn unbalance_response_marks_the_onset_at_the_closed_form() {
    // fig10's cross-coupled film goes unstable at sqrt(k / (m - 2 m_f)) / lambda.
    let dir = temp("unbalance-fig10");
    let out = bin()
        .args(["unbalance-response", "--paper-case", "fig10-cross-coupled"])
        .args(["--to-rpm", "30000", "--steps", "600", "-o"])
        .arg(&dir)
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(dir.join("unbalance_response.json")).expect("json");
    let json: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    let onset_rpm = json["response"]["onset_of_instability_rpm"]
        .as_f64()
        .expect("an onset");
    let case = rotorsim::case::Case::from_file(
        &rotorsim::case::paper_case("fig10-cross-coupled").expect("built in"),
        "built-in",
    )
    .expect("valid");
    let p = &case.eom.params;
    let cc = p.cross_coupling.expect("cross-coupled");
    let exact = rotorsim::units::rad_s_to_rpm(rotorsim::verify::cross_coupled_onset_rad_s(
        p.lateral_stiffness_n_per_m,
        p.lateral_mass_kg(),
        cc.lambda,
        cc.fluid_mass_kg,
    ));
    assert!(
        (onset_rpm - exact).abs() / exact < 1e-7,
        "{onset_rpm} vs {exact}"
    );
    assert!(stdout.contains("onset of instability"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn check_warns_of_a_rotor_without_bearings_and_an_unwatched_stator() {
    let dir = temp("check-warnings");
    std::fs::create_dir_all(&dir).expect("folder");
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/rotors/two-disk-rub.toml"
    ))
    .expect("example");
    let check = |text: &str, name: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).expect("writes");
        let out = bin().arg("check").arg(&path).output().expect("runs");
        assert_eq!(out.status.code(), Some(0), "{name}");
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    // The example as it stands: no warning (its probes default to the disks and the stator).
    assert!(!check(&base, "as-is.toml").contains("warning"));
    // A probe elsewhere than the stator's node 4.
    let err = check(&format!("{base}\n[[probe]]\nnode = 8\n"), "probe.toml");
    assert!(
        err.contains("stator[0] at node 4") && err.contains("probe"),
        "{err}"
    );
    // Every bearing removed.
    let mut unheld = String::new();
    let mut skipping = false;
    for line in base.lines() {
        if line.starts_with("[[") || line.starts_with('[') {
            skipping = line.trim() == "[[bearing]]";
        }
        if !skipping {
            unheld.push_str(line);
            unheld.push('\n');
        }
    }
    let err = check(&unheld, "unheld.toml");
    assert!(err.contains("no [[bearing]]"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_printed_cases_of_every_model_pass_check() {
    let dir = temp("print-default");
    std::fs::create_dir_all(&dir).expect("folder");
    for model in ["finite-element", "lateral-torsional"] {
        let out = bin()
            .args(["case", "--print-default", "--model", model])
            .output()
            .expect("runs");
        assert!(out.status.success(), "{model}");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains(&format!("model = \"{model}\"")), "{model}");
        let path = dir.join(format!("{model}.toml"));
        std::fs::write(&path, text.as_bytes()).expect("writes");
        let check = bin().arg("check").arg(&path).output().expect("runs");
        let err = String::from_utf8_lossy(&check.stderr);
        assert_eq!(check.status.code(), Some(0), "{model}: {err}");
        assert!(!err.contains("warning"), "{model}: {err}");
    }
    let out = bin()
        .args(["case", "--print-default", "--model", "finite_element"])
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("did you mean \"finite-element\""), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
