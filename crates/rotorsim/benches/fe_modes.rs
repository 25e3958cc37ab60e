//! Benchmark: damped modes of the 50-element rotor of `validation/fe_rotors/fifty_elements.toml`
//! at 10 000 rpm (assembly at that speed plus the eigen-solve with shapes), median of repeats.
//!
//! Run with `cargo bench -p rotorsim --bench fe_modes`; `bench/fe_modes_vs_ross.sh` times ROSS's
//! `run_modal` on the same rotor in the same run and prints the ratio.

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::{self, FeRotor};
use std::time::Instant;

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
    let omega = 10_000.0 * std::f64::consts::PI / 30.0;
    let mut times = Vec::new();
    let mut count = 0;
    for _ in 0..9 {
        let t0 = Instant::now();
        let res = match fe::modes(&rotor, omega) {
            Ok(r) => r,
            Err(e) => panic!("{e}"),
        };
        times.push(t0.elapsed().as_secs_f64());
        count = res.modes.len();
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{{\"rotorsim_modes_50_elements_median_s\": {}, \"dofs\": {}, \"modes\": {count}}}",
        times[times.len() / 2],
        rotor.dofs()
    );
}
