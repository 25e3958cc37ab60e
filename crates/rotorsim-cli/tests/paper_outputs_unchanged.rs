//! The paper cases' outputs are bit-identical to those of the version recorded in
//! `tests/golden/paper_outputs.json`: a guard for refactors that must not move results.
//!
//! Each case runs through the binary as a user would; `timeseries.csv` and `contacts.csv` are
//! compared by a 64-bit FNV-1a digest of their bytes, `summary.json` field by field (without
//! the wall time). A change that is meant to move results (a new method, different rounding)
//! re-records the file with `ROTORSIM_BLESS_GOLDEN=1 cargo test --release -p rotorsim-cli
//! --test paper_outputs_unchanged` and says why in its commit.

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
