//! The paper cases' outputs are bit-identical to those of the version recorded in
//! `tests/golden/paper_outputs.json`: a guard for refactors that must not move results.
//!
//! Each case runs through the binary as a user would; `timeseries.csv` and `contacts.csv` are
//! compared by a 64-bit FNV-1a digest of their bytes, `summary.json` field by field (without
//! the wall time). A change that is meant to move results (a new method, different rounding)
//! re-records the file with `ROTORSIM_BLESS_GOLDEN=1 cargo test --release -p rotorsim-cli
//! --test integration paper_outputs_unchanged` and says why in its commit.

use std::path::{Path, PathBuf};
use std::process::Command;

const CASES: [&str; 7] = [
    "fig5-lateral",
    "fig6-lateral-rub",
    "fig7-torsion-tuned",
    "fig8-torsion-stiff",
    "fig9-torsion-stiff-rub",
    "fig10-cross-coupled",
    "fig11-cross-coupled-rub",
];

fn fnv1a(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn run_case(case: &str, dir: &Path) -> serde_json::Value {
    let status = Command::new(env!("CARGO_BIN_EXE_rotorsim"))
        .args(["run", "--quiet", "--force", "--paper-case", case, "-o"])
        .arg(dir)
        .status()
        .expect("runs");
    assert!(status.success(), "{case}: {status}");
    let read = |f: &str| std::fs::read(dir.join(f)).expect(f);
    let mut summary: serde_json::Value =
        serde_json::from_slice(&read("summary.json")).expect("summary json");
    if let Some(m) = summary.as_object_mut() {
        m.remove("wall_time_s");
        m.remove("version");
    }
    serde_json::json!({
        "timeseries_csv_fnv1a": fnv1a(&read("timeseries.csv")),
        "contacts_csv_fnv1a": fnv1a(&read("contacts.csv")),
        "summary": summary,
    })
}

/// Every value recorded in `golden` must be in `now` unchanged; keys added since (new
/// outputs) are allowed, since they move no recorded result.
fn compare(path: &str, golden: &serde_json::Value, now: &serde_json::Value, out: &mut Vec<String>) {
    match (golden.as_object(), now.as_object()) {
        (Some(g), Some(n)) => {
            for (key, value) in g {
                let here = format!("{path}.{key}");
                match n.get(key) {
                    Some(v) => compare(&here, value, v, out),
                    None => out.push(format!("{here} {value} -> missing")),
                }
            }
        }
        _ if golden != now => out.push(format!("{path} {golden} -> {now}")),
        _ => {}
    }
}

#[test]
fn paper_case_outputs_are_bit_identical_to_the_recorded_version() {
    let golden_path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/golden/paper_outputs.json");
    let base = std::env::temp_dir().join(format!("rotorsim-golden-{}", std::process::id()));
    let now: serde_json::Map<String, serde_json::Value> = CASES
        .iter()
        .map(|c| (c.to_string(), run_case(c, &base.join(c))))
        .collect();
    let _ = std::fs::remove_dir_all(&base);
    if std::env::var_os("ROTORSIM_BLESS_GOLDEN").is_some() {
        let text = serde_json::to_string_pretty(&now).expect("json");
        std::fs::write(&golden_path, text + "\n").expect("write golden");
        return;
    }
    let golden: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&golden_path).expect("golden file"))
            .expect("golden json");
    let mut differences = Vec::new();
    for case in CASES {
        let (a, b) = (&golden[case], &now[case]);
        for key in ["timeseries_csv_fnv1a", "contacts_csv_fnv1a"] {
            if a[key] != b[key] {
                differences.push(format!("{case}: {key} {} -> {}", a[key], b[key]));
            }
        }
        compare(
            &format!("{case}: summary"),
            &a["summary"],
            &b["summary"],
            &mut differences,
        );
    }
    assert!(
        differences.is_empty(),
        "outputs moved:\n{}",
        differences.join("\n")
    );
}

/// The bound on re-rounding the solver's arithmetic (issue 21): against the outputs recorded
/// before any re-rounding (`tests/golden/paper_outputs_before_rerounding.json`, the golden file
/// as it stood until the sine's Estrin scheme and the determinant's reciprocal), every paper
/// case keeps its outcome and contact count; the cases without rub keep their headline
/// summaries and event times (R_max, its time and speed, psi_max, the final speed, the stop
/// time, the motor's work and the kinetic energy) within 1e-9 relative; the rub cases keep
/// their first contact's time and speed within 1e-9 relative (their later contacts, like a
/// tolerance change's, may move). Seen red with fig8 run at rtol 1e-8 (psi_max 2.3e-9 off).
#[test]
fn paper_summaries_stay_within_1e_9_of_the_outputs_before_rerounding() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden/paper_outputs_before_rerounding.json");
    let reference: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(&path).expect("reference file"))
            .expect("reference json");
    let base = std::env::temp_dir().join(format!("rotorsim-rerounding-{}", std::process::id()));
    let mut differences = Vec::new();
    for case in CASES {
        let now = run_case(case, &base.join(case));
        let (a, b) = (&reference[case]["summary"], &now["summary"]);
        for key in ["outcome", "contact_count"] {
            if a[key] != b[key] {
                differences.push(format!("{case}: {key} {} -> {}", a[key], b[key]));
            }
        }
        let rub = case.contains("rub");
        let keys: &[&str] = if rub {
            &["first_contact_time_s", "first_contact_speed_rpm"]
        } else {
            &[
                "r_max_m",
                "t_at_r_max_s",
                "speed_at_r_max_rpm",
                "psi_max_abs_rad",
                "final_speed_rpm",
                "stop_time_s",
            ]
        };
        let mut fields: Vec<(String, &serde_json::Value, &serde_json::Value)> = keys
            .iter()
            .map(|k| (k.to_string(), &a[*k], &b[*k]))
            .collect();
        if !rub {
            for k in ["motor_work_j", "kinetic_j"] {
                fields.push((format!("energy.{k}"), &a["energy"][k], &b["energy"][k]));
            }
        }
        for (key, x, y) in fields {
            let close = match (x.as_f64(), y.as_f64()) {
                (Some(x), Some(y)) => (x - y).abs() <= 1e-9 * x.abs(),
                _ => x == y,
            };
            if !close {
                differences.push(format!("{case}: {key} {x} -> {y}"));
            }
        }
    }
    let _ = std::fs::remove_dir_all(&base);
    assert!(
        differences.is_empty(),
        "moved beyond 1e-9:\n{}",
        differences.join("\n")
    );
}
