//! `rotorsim sweep` and `rotorsim merge` end to end: exit statuses, shards merged, resume,
//! a changed sweep file refused, SIGINT keeping the finished rows.

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-sweep-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temporary folder");
    d
}

const SWEEP: &str = r#"
[base]
paper_case = "fig9-torsion-stiff-rub"
set = { "solver.end_time_s" = 0.1 }
[[parameter]]
key = "stator.clearance_m"
values = [1.5e-5, 1.7e-5]
[[parameter]]
key = "stator.friction_coefficient"
values = [0.1, 0.2, 0.3]
"#;

fn status(args: &[&str], dir: &Path) -> (i32, String) {
    let out = bin()
        .args(args)
        .current_dir(dir)
        .output()
        .expect("rotorsim runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The CSV without its wall_time_s column.
fn physics(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).expect("sweep.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let wall = header
        .iter()
        .position(|h| *h == "wall_time_s")
        .expect("wall_time_s column");
    // No text field of this sweep holds a comma outside quotes before wall_time_s, the last column.
    assert_eq!(wall, header.len() - 1);
    text.lines()
        .map(|l| l.rsplit_once(',').map_or(l, |(a, _)| a).to_string())
        .collect()
}

#[test]
fn sweep_shards_merge_resume_and_refuse_a_changed_file() {
    let dir = temp("shards");
    std::fs::write(dir.join("s.toml"), SWEEP).expect("write the sweep file");
    assert_eq!(status(&["sweep", "s.toml", "-o", "whole", "-q"], &dir).0, 0);
    for k in ["1/2", "2/2"] {
        let out = format!("shard-{}", &k[..1]);
        assert_eq!(
            status(&["sweep", "s.toml", "-o", &out, "--shard", k, "-q"], &dir).0,
            0
        );
    }
    let (code, err) = status(&["merge", "shard-1", "-o", "merged"], &dir);
    assert_eq!(code, 2, "a shard left out: {err}");
    assert!(err.contains("missing"), "{err}");
    assert_eq!(
        status(&["merge", "shard-1", "shard-2", "-o", "merged"], &dir).0,
        0
    );
    assert_eq!(
        physics(&dir.join("merged/sweep.csv")),
        physics(&dir.join("whole/sweep.csv"))
    );
    assert!(dir.join("merged/sweep.parquet").exists());

    // Run again: nothing to do. Changed: refused with status 2 until --force.
    assert_eq!(status(&["sweep", "s.toml", "-o", "whole", "-q"], &dir).0, 0);
    std::fs::write(dir.join("s.toml"), SWEEP.replace("0.3]", "0.4]")).expect("change it");
    let (code, err) = status(&["sweep", "s.toml", "-o", "whole", "-q"], &dir);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("changed"), "{err}");
    assert_eq!(
        status(&["sweep", "s.toml", "-o", "whole", "-q", "--force"], &dir).0,
        0
    );

    // Bad input: status 2, naming the field.
    std::fs::write(
        dir.join("bad.toml"),
        "[base]\npaper_case = \"fig9-torsion-stiff-rub\"\n[[parameter]]\nkey = \"a\"\nfrom = 1.0\n",
    )
    .expect("write");
    let (code, err) = status(&["sweep", "bad.toml", "-o", "bad"], &dir);
    assert_eq!(code, 2);
    assert!(err.contains("parameter[0].to"), "{err}");
    assert_eq!(status(&["sweep", "s.toml", "--shard", "0/2"], &dir).0, 2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn sigint_keeps_the_finished_rows_and_a_rerun_resumes() {
    let dir = temp("sigint");
    // 48 full fig8 start-ups (20 s each, about 50 ms of CPU): SIGINT lands mid-sweep.
    let text = "[base]\npaper_case = \"fig8-torsion-stiff\"\n[[parameter]]\nkey = \"rotor.lateral_damping_ratio\"\nfrom = 0.01\nto = 0.03\nsteps = 48\n";
    std::fs::write(dir.join("s.toml"), text).expect("write the sweep file");
    let mut child = bin()
        .args(["sweep", "s.toml", "-o", "out", "-q", "-j", "1"])
        .current_dir(&dir)
        .spawn()
        .expect("spawn");
    let runs = dir.join("out/runs");
    let started = std::time::Instant::now();
    while std::fs::read_dir(&runs).map_or(0, |d| d.count()) < 1 && started.elapsed().as_secs() < 60
    {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let pid = child.id().to_string();
    assert!(Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .expect("kill")
        .success());
    let code = child.wait().expect("wait").code();
    let done = std::fs::read_dir(&runs).map_or(0, |d| {
        d.filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "csv"))
        })
        .count()
    });
    if code == Some(0) {
        eprintln!("the sweep finished before SIGINT arrived: nothing to check about interruption");
        return;
    }
    assert_eq!(code, Some(130));
    assert!((1..48).contains(&done), "{done} rows kept");
    assert!(
        !dir.join("out/sweep.csv").exists(),
        "no table from an interrupted sweep"
    );
    let out = bin()
        .args(["sweep", "s.toml", "-o", "out"])
        .current_dir(&dir)
        .output()
        .expect("resume");
    assert_eq!(out.status.code(), Some(0));
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains(&format!("{done} already done")), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_misspelt_key_is_refused_before_any_point_runs() {
    let dir = temp("typo");
    let text = SWEEP.replace("stator.clearance_m", "stator.clearence_m");
    std::fs::write(dir.join("typo.toml"), text).expect("writes");
    let (code, err) = status(&["sweep", "typo.toml", "-o", "out", "-q"], &dir);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("stator.clearence_m"), "{err}");
    assert!(
        err.contains("nearest valid key is `stator.clearance_m`"),
        "{err}"
    );
    assert!(
        !dir.join("out").join("runs").exists(),
        "no point ran: {err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A column of a CSV without quoted commas, by header name.
fn csv_column(path: &Path, name: &str) -> Vec<String> {
    let text = std::fs::read_to_string(path).expect("csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let at = header.iter().position(|h| *h == name).expect(name);
    lines
        .map(|l| l.split(',').nth(at).expect("cell").to_string())
        .collect()
}

#[test]
fn a_finite_element_sweep_runs_in_shards_and_merges_to_the_runs_rows() {
    let dir = temp("fe");
    let rotor =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/jeffcott-fe-rub.toml");
    std::fs::write(
        dir.join("fe.toml"),
        format!(
            "[base]\ncase = {:?}\nset = {{ \"solver.end_time_s\" = 4.0 }}\n[[parameter]]\nkey = \"stator[0].clearance_m\"\nvalues = [1.6e-5, 1.7e-5]\n",
            rotor.display().to_string()
        ),
    )
    .expect("sweep file");
    for k in ["1/2", "2/2"] {
        let out = format!("s{}", &k[..1]);
        let (code, err) = status(&["sweep", "fe.toml", "--shard", k, "-q", "-o", &out], &dir);
        assert_eq!(code, 0, "{err}");
    }
    let (code, err) = status(&["merge", "s1", "s2", "-o", "all"], &dir);
    assert_eq!(code, 0, "{err}");
    let r_max = csv_column(&dir.join("all/sweep.csv"), "r_max_m");
    assert_eq!(
        csv_column(&dir.join("all/sweep.csv"), "outcome"),
        ["completed", "completed"]
    );
    // Each row is `rotorsim run` of the base with the row's value set.
    for (i, clearance) in ["1.6e-5", "1.7e-5"].into_iter().enumerate() {
        let out = format!("run{i}");
        let set = format!("stator[0].clearance_m={clearance}");
        let (code, err) = status(
            &[
                "run",
                &rotor.display().to_string(),
                "--set",
                "solver.end_time_s=4.0",
                "--set",
                &set,
                "-q",
                "-o",
                &out,
            ],
            &dir,
        );
        assert_eq!(code, 0, "{err}");
        let summary: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.join(&out).join("summary.json")).expect("summary"),
        )
        .expect("json");
        let direct = summary["r_max_m"].as_f64().expect("r_max_m");
        let row: f64 = r_max[i].parse().expect("a number");
        assert!(
            (row - direct).abs() <= 1e-15 * direct,
            "run {i}: sweep {row} vs run {direct}"
        );
        assert!(row > 1.6e-5, "the rotor reaches the stator by 4 s");
    }
    // A misspelt key of a finite-element case is refused before anything runs.
    std::fs::write(
        dir.join("typo.toml"),
        format!(
            "[base]\ncase = {:?}\n[[parameter]]\nkey = \"stator[0].clearence_m\"\nvalues = [1.6e-5]\n",
            rotor.display().to_string()
        ),
    )
    .expect("sweep file");
    let (code, err) = status(&["sweep", "typo.toml", "-q", "-o", "typo"], &dir);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("`stator[0].clearance_m`"), "{err}");
    assert!(!dir.join("typo/runs").exists(), "no point ran");
    let _ = std::fs::remove_dir_all(&dir);
}
