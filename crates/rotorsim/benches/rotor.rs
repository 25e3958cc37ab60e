//! Benchmarks: the right-hand side of the lateral-torsional model, and full paper-case runs.
//!
//! Run with `cargo bench -p rotorsim --bench rotor`. Prints medians of repeated runs.

use ode::OdeSystem;
use rotorsim::case::{paper_case, Case, PAPER_CASES};
use rotorsim::model::{state, RotorSystem};
use rotorsim::simulate::{self, RecordSink, RunControl};
use std::hint::black_box;
use std::time::Instant;

/// Discards the records (the run's own cost is measured, not the disk's).
struct Discard;
impl RecordSink for Discard {
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        black_box(row);
        Ok(())
    }
    fn contact(&mut self, c: &rotorsim::simulate::ContactRecord) -> std::io::Result<()> {
        black_box(c);
        Ok(())
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let case = Case::from_file(
        &paper_case("fig11-cross-coupled-rub").expect("case"),
        "bench",
    )
    .expect("valid");
    let sys = {
        let mut s = RotorSystem::new(case.eom.clone(), 3.0);
        s.contact_closed = true;
        s
    };
    let mut y = [0.0; state::LEN];
    y[state::THETA] = std::env::var("BENCH_THETA")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1.3);
    y[state::PSI] = 2e-4;
    y[state::X] = 1.8e-5;
    y[state::Y] = -0.4e-5;
    y[state::THETA_DOT] = 300.0;
    y[state::X_DOT] = 1e-3;
    let mut d = [0.0; state::LEN];
    let calls = 2_000_000;
    let mut per_call = Vec::new();
    for _ in 0..7 {
        let start = Instant::now();
        for i in 0..calls {
            y[state::THETA] += 1e-6 * (i & 7) as f64;
            sys.rhs(black_box(0.5), black_box(&y), &mut d);
            black_box(&d);
        }
        per_call.push(start.elapsed().as_secs_f64() / calls as f64);
    }
    println!(
        "rhs/lateral-torsional (contact closed, cross-coupled): median {:.1} ns per call",
        median(per_call) * 1e9
    );

    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(15);
    for (name, _) in PAPER_CASES {
        let case = Case::from_file(&paper_case(name).expect("case"), "bench").expect("valid");
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..repeats {
            let start = Instant::now();
            let r = simulate::run(&case, &mut Discard, RunControl::default()).expect("run");
            times.push(start.elapsed().as_secs_f64());
            last = Some(r.summary);
        }
        if let Some(s) = last {
            println!(
                "run/{name}: median {:.1} ms over {repeats} runs (to t = {:.2} s, {}; {} steps, {} rhs calls)",
                median(times) * 1e3,
                s.stop_time_s,
                s.outcome,
                s.solver.steps,
                s.solver.rhs_calls
            );
        }
    }
}
