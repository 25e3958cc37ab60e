//! Benchmark: the 100-speed Campbell diagram (0 to 10 000 rpm, 8 tracked modes, 1X and 2X
//! crossings located to 1e-10) of the 50-element rotor of
//! `validation/fe_rotors/fifty_elements.toml` (255 DOFs, 510 states): at full order (the
//! lowest 16 modes by shift-invert Arnoldi, `Spectrum::Auto`) and on the modal basis of its
//! 40 lowest undamped modes at rest. Medians of `BENCH_REPEATS` runs (default 5), wall and
//! CPU time of this thread.
//!
//! Run with `cargo bench -p rotorsim --bench campbell`; `bench/campbell_vs_ross.sh` times
//! ROSS's `run_campbell` on the same rotor in the same run.

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::FeRotor;
use rotorsim::linear::{self, CampbellOptions, Spectrum};
use std::time::Instant;

/// CPU time of the calling thread (s).
fn cpu_s() -> f64 {
    let text = std::fs::read_to_string("/proc/thread-self/stat").unwrap_or_default();
    // Fields after the parenthesised name: utime and stime are the 12th and 13th.
    let rest = text.rsplit(')').next().unwrap_or("");
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = |i: usize| {
        f.get(i)
            .and_then(|v| v.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    (ticks(11) + ticks(12)) / 100.0
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation/fe_rotors/fifty_elements.toml");
    let rotor = match load_any_case_file(&path) {
        Ok(AnyCaseFile::FiniteElement(cf)) => match FeCase::from_file(&cf, "fifty_elements") {
            Ok(c) => FeRotor::new(c.rotor),
            Err(e) => panic!("{e}"),
        },
        Ok(_) => panic!("not a finite-element case"),
        Err(e) => panic!("{e}"),
    };
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5)
        .max(1);
    let top = 10_000.0 * std::f64::consts::PI / 30.0;
    let mut out = serde_json::Map::new();
    for (label, spectrum) in [
        ("full_order", Spectrum::Auto),
        ("modal_basis_40", Spectrum::ModalBasis(40)),
    ] {
        let (mut wall, mut cpu) = (Vec::new(), Vec::new());
        let mut crit = 0;
        let mut used = spectrum;
        for _ in 0..repeats {
            let mut opts = CampbellOptions::up_to(top, 100);
            opts.spectrum = spectrum;
            let (t0, c0) = (Instant::now(), cpu_s());
            let res = match linear::campbell(&rotor, &opts) {
                Ok(r) => r,
                Err(e) => panic!("{e}"),
            };
            wall.push(t0.elapsed().as_secs_f64());
            cpu.push(cpu_s() - c0);
            crit = res.critical_speeds.len();
            used = res.spectrum;
        }
        out.insert(
            label.into(),
            serde_json::json!({
                "spectrum": format!("{used:?}"),
                "median_wall_s": median(wall),
                "median_cpu_s": median(cpu),
                "critical_speeds": crit,
                "repeats": repeats,
            }),
        );
    }
    out.insert("dofs".into(), rotor.dofs().into());
    println!("{}", serde_json::Value::Object(out));
}
