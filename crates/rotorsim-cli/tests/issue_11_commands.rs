//! Issue 11: `steady`, `bifurcation`, `waterfall` and `paper` validate like `run`, exit with
//! its statuses, and finish cleanly on SIGINT or SIGTERM; output errors are printed once.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-cmd-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run(args: &[&str]) -> (Option<i32>, String) {
    let out: Output = bin().args(args).output().expect("runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Every file under `dir`, recursively.
fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(files(&p));
            } else {
                out.push(p);
            }
        }
    }
    out
}

#[test]
fn analysis_commands_refuse_a_non_finite_section_angle() {
    let dir = temp("nan");
    let d = dir.to_str().expect("path");
    for args in [
        vec![
            "steady",
            "--speed-rpm",
            "1663",
            "--section-rad",
            "nan",
            "-o",
            d,
        ],
        vec![
            "steady",
            "--speed-rpm",
            "1663",
            "--section-rad",
            "inf",
            "-o",
            d,
        ],
    ] {
        let (code, err) = run(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains("--section-rad") && err.contains("finite"),
            "{err}"
        );
    }
    assert!(!dir.exists(), "nothing written for bad input");
}

#[test]
fn negative_numbers_are_values_refused_by_name() {
    for (args, flag) in [
        (vec!["steady", "--speed-rpm", "-100"], "--speed-rpm"),
        (
            vec!["steady", "--speed-rpm", "1663", "--revs", "-3"],
            "--revs",
        ),
        (
            vec![
                "bifurcation",
                "--from",
                "-100",
                "--to",
                "200",
                "--steps",
                "3",
            ],
            "--from",
        ),
        (vec!["run", "--max-wall-s", "-1"], "--max-wall-s"),
        (vec!["paper", "--end-time-s", "-1"], "--end-time-s"),
    ] {
        let (code, err) = run(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(flag) && err.contains("-"), "{args:?}: {err}");
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
    }
}

#[test]
fn steady_and_bifurcation_exit_1_after_a_solver_failure() {
    let dir = temp("fail");
    let d = dir.to_str().expect("path");
    let few_steps = ["--set", "solver.max_steps=50"];
    let steady = [
        &[
            "steady",
            "--speed-rpm",
            "1663",
            "--discard-revs",
            "2",
            "--revs",
            "2",
            "-o",
            d,
        ][..],
        &few_steps,
    ]
    .concat();
    let (code, err) = run(&steady);
    assert_eq!(code, Some(1), "steady: {err}");
    let json = std::fs::read_to_string(dir.join("steady.json")).expect("steady.json");
    assert!(json.contains("solver-failure"), "{json}");
    let sweep = [
        &[
            "bifurcation",
            "--from",
            "1500",
            "--to",
            "1600",
            "--steps",
            "2",
            "--discard-revs",
            "2",
            "--revs",
            "2",
            "--force",
            "-o",
            d,
        ][..],
        &few_steps,
    ]
    .concat();
    let (code, err) = run(&sweep);
    assert_eq!(code, Some(1), "bifurcation: {err}");
    let waterfall = [&["waterfall", "-o", d][..], &few_steps].concat();
    let (code, err) = run(&waterfall);
    assert_ne!(code, Some(0), "waterfall: {err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn waterfall_shorter_than_one_window_is_refused() {
    let dir = temp("short");
    let d = dir.to_str().expect("path");
    let (code, err) = run(&["waterfall", "--set", "solver.end_time_s=0.2", "-o", d]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("solver.end_time_s") && err.contains("window"),
        "{err}"
    );
    assert!(!dir.join("waterfall.csv").exists());
}

#[test]
fn an_unwritable_output_folder_is_named_once_with_its_error_once() {
    let dir = temp("unwritable");
    std::fs::create_dir_all(&dir).expect("dir");
    let blocker = dir.join("a-file");
    std::fs::write(&blocker, "not a folder").expect("file");
    let target = blocker.join("sub");
    let t = target.to_str().expect("path");
    for args in [
        vec!["run", "--quiet", "-o", t],
        vec!["waterfall", "--set", "solver.end_time_s=0.6", "-o", t],
    ] {
        let (code, err) = run(&args);
        assert_eq!(code, Some(1), "{args:?}: {err}");
        assert!(err.contains(t), "{err}");
        assert_eq!(err.matches("os error").count(), 1, "{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_two_readme_sweeps_write_separate_folders_and_refuse_to_mix() {
    let cwd = temp("sweeps");
    std::fs::create_dir_all(&cwd).expect("dir");
    let short = ["--discard-revs", "1", "--revs", "4", "--steps", "2"];
    let speed = [
        &["bifurcation", "--from", "1400", "--to", "1500"][..],
        &short,
    ]
    .concat();
    let clearance = [
        &[
            "bifurcation",
            "--param",
            "clearance",
            "--speed-rpm",
            "1663",
            "--from",
            "1.2e-5",
            "--to",
            "2.4e-5",
        ][..],
        &short,
    ]
    .concat();
    for args in [&speed, &clearance] {
        let out = bin().args(args).current_dir(&cwd).output().expect("runs");
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let folders: Vec<PathBuf> = std::fs::read_dir(cwd.join("out"))
        .expect("out")
        .flatten()
        .map(|e| e.path())
        .collect();
    assert_eq!(folders.len(), 2, "{folders:?}");
    // Into the speed sweep's folder, the clearance sweep needs --force.
    let speed_dir = folders
        .iter()
        .find(|f| f.to_string_lossy().contains("speed"))
        .expect("a folder named by the parameter")
        .clone();
    let into = [&clearance[..], &["-o", speed_dir.to_str().expect("path")]].concat();
    let out = bin().args(&into).current_dir(&cwd).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--force"));
    let forced = [&into[..], &["--force"]].concat();
    let out = bin()
        .args(&forced)
        .current_dir(&cwd)
        .output()
        .expect("runs");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let _ = std::fs::remove_dir_all(&cwd);
}

/// Starts `args`, waits `after`, sends `signal`, and checks a clean end: status 130 within
/// 5 s, a message, no temporary file left in `dir`.
fn interrupt(args: &[&str], dir: &Path, after: Duration, signal: &str) {
    let deadline = Duration::from_secs(5);
    let mut child = bin()
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    std::thread::sleep(after);
    assert!(
        child.try_wait().expect("status").is_none(),
        "{args:?} ended before the signal"
    );
    let sent = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(sent.success());
    let signalled = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("status") {
            break s;
        }
        if signalled.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{args:?} still running {deadline:?} after {signal}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut err)
        .expect("stderr");
    assert_eq!(status.code(), Some(130), "{args:?} after {signal}: {err}");
    assert!(err.contains("interrupted"), "{err}");
    let tmp: Vec<PathBuf> = files(dir)
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "tmp"))
        .collect();
    assert!(tmp.is_empty(), "temporary files left: {tmp:?}");
}

#[test]
fn steady_bifurcation_and_waterfall_end_cleanly_on_sigint_and_sigterm() {
    let dir = temp("interrupt");
    let d = dir.to_str().expect("path");
    let long_steady = ["steady", "--speed-rpm", "1663", "--revs", "100000", "-o", d];
    let long_sweep = [
        "bifurcation",
        "--from",
        "1400",
        "--to",
        "2200",
        "--steps",
        "8",
        "--revs",
        "100000",
        "--force",
        "-o",
        d,
    ];
    let long_waterfall = [
        "waterfall",
        "--paper-case",
        "fig8-torsion-stiff",
        "--set",
        "solver.end_time_s=5000",
        "--set",
        "drive.ramp_time_s=5000",
        "-o",
        d,
    ];
    for signal in ["-INT", "-TERM"] {
        for args in [&long_steady[..], &long_sweep[..], &long_waterfall[..]] {
            interrupt(args, &dir, Duration::from_millis(700), signal);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// User CPU time (s) used so far by process `pid`, from /proc; None once it is gone. The
/// system time is left out: writing the outputs costs the same run 0.2 to 1.3 s of it from
/// one run to the next, more than the margin below.
fn cpu_s(pid: u32) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()?;
    Some(ticks / 100.0) // USER_HZ, 100 on Linux
}

#[test]
fn steady_lyapunov_ends_at_once_on_sigint_while_the_exponent_is_integrated() {
    let dir = temp("lyapunov");
    let d = dir.to_str().expect("path");
    let plain = [
        "steady",
        "--speed-rpm",
        "1663",
        "--discard-revs",
        "1",
        "--revs",
        "20000",
        "-o",
        d,
    ];
    // The CPU time of the same run without the exponent, outputs included (CPU time, not wall
    // time, so that other tests running alongside do not shift it). Once the run with
    // --lyapunov has used more, it is integrating the exponent (about as long again: 2 s of
    // user time at 20 000 revolutions, well beyond the 0.3 s margin; at 10 000 the run once
    // ended inside that margin, before the signal).
    let mut child = bin()
        .args(plain)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("starts");
    let mut plain_cpu = 0.0;
    while child.try_wait().expect("status").is_none() {
        plain_cpu = cpu_s(child.id()).unwrap_or(plain_cpu);
        std::thread::sleep(Duration::from_millis(10));
    }
    let _ = std::fs::remove_dir_all(&dir);
    let with_exponent = [&plain[..], &["--lyapunov"]].concat();
    let mut child = bin()
        .args(&with_exponent)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("starts");
    while cpu_s(child.id()).unwrap_or(0.0) < plain_cpu + 0.3 {
        assert!(
            child.try_wait().expect("status").is_none(),
            "ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .expect("kill")
        .success());
    let signalled = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().expect("status") {
            break s;
        }
        if signalled.elapsed() > Duration::from_secs(1) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("still integrating the exponent 1 s after SIGINT");
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let mut err = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("stderr"), &mut err)
        .expect("stderr");
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(
        files(&dir).is_empty(),
        "steady writes nothing when interrupted"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn paper_ends_cleanly_on_sigterm_with_valid_partial_runs() {
    let dir = temp("paper");
    let d = dir.to_str().expect("path");
    interrupt(
        &["paper", "--end-time-s", "2000", "-o", d],
        &dir,
        Duration::from_millis(1500),
        "-TERM",
    );
    // Each case written so far is complete and says it was interrupted.
    for f in files(&dir) {
        if f.file_name().is_some_and(|n| n == "summary.json") {
            let text = std::fs::read_to_string(&f).expect("summary");
            assert!(text.contains("\"interrupted\""), "{}: {text}", f.display());
        }
    }
    assert!(
        !dir.join("report.html").exists(),
        "no report from interrupted runs"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
