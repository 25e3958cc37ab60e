//! Work-precision and per-step benchmarks (issue 21): `ode` DOP853 against the
//! `differential-equations` crate's DOP853 and diffsol's explicit Runge-Kutta (Tsit45).
//!
//! `cargo run --release -p ode-peers -- [fig8|rub|chain|all] [repeats] [out-dir]`
//! - `fig8`: rotorsim's fig8 start-up (20 s, no rub), error on the 1 ms grid against time at
//!   five tolerances; writes `out-dir/fig8.csv` and `fig8.svg`.
//! - `rub`: the Jeffcott rotor with rub of `crates/ode`'s benchmark (2 s, a restart at every
//!   contact change in every solver); writes `out-dir/rub.csv` and `rub.svg`.
//! - `chain`: a damped chain of 50 masses (100 states): time and overhead per step, `ode`'s
//!   DOPRI5 and Adams PECE and the other crate's DOPRI5 beside the DOP853s and Tsit45;
//!   writes `out-dir/chain.csv` and `chain.svg` (final-state error against time).
//! - `chain-once METHOD RTOL`: one untimed chain solve of `ode`'s `dop853`, `dopri5` or `abm`
//!   (default dop853, 1e-8), for a profiler.
//!
//! Defaults: `all`, 5 repeats, `out/ode-peers`. The solvers are interleaved repeat by repeat
//! so that load changes on a shared machine hit them alike; times are medians.

mod chain;
mod common;
mod fig8;
#[path = "../../../crates/ode/tests/harness/jeffcott.rs"]
mod jeffcott;
mod rub;

use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let which = args.next().unwrap_or_else(|| "all".into());
    if which == "chain-once" {
        let method = args.next().unwrap_or_else(|| "dop853".into());
        let rtol = match args.next().map(|s| s.parse::<f64>()) {
            None => 1e-8,
            Some(Ok(r)) if r > 0.0 && r < 1.0 => r,
            Some(_) => {
                eprintln!("rtol: expected a number in (0, 1)");
                std::process::exit(2);
            }
        };
        if let Err(e) = chain::once(&method, rtol) {
            eprintln!("{e}");
            std::process::exit(2);
        }
        return;
    }
    let repeats: usize = match args.next().map(|s| s.parse()) {
        None => 5,
        Some(Ok(n)) if n > 0 => n,
        Some(_) => {
            eprintln!("repeats: expected a positive integer");
            std::process::exit(2);
        }
    };
    let dir = PathBuf::from(args.next().unwrap_or_else(|| "out/ode-peers".into()));
    let all = which == "all";
    if !all && !["fig8", "rub", "chain"].contains(&which.as_str()) {
        eprintln!("benchmark: got {which:?}, expected fig8, rub, chain or all");
        std::process::exit(2);
    }
    if all || which == "rub" {
        rub::main(repeats, &dir.join("rub.csv"));
    }
    if all || which == "chain" {
        chain::main(repeats, &dir.join("chain.csv"));
    }
    if all || which == "fig8" {
        fig8::main(repeats, &dir.join("fig8.csv"));
    }
}
