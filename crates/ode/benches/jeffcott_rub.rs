//! Benchmark: a damped Jeffcott rotor with rub over 2 s, rtol 1e-8, output every 1 ms.
//!
//! Run with `cargo bench -p ode --bench jeffcott_rub`. Prints the median wall time of repeated
//! runs for each method, with the step statistics of one run.

#[path = "../tests/harness/jeffcott.rs"]
mod jeffcott;

use jeffcott::{run, Jeffcott};
use ode::{Method, Options};
use std::time::Instant;

fn main() {
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    for method in [Method::Dop853, Method::Dopri5, Method::AdamsPece] {
        let opts = Options {
            rtol: 1e-8,
            atol: ode::AbsTol::Scalar(1e-14),
            ..Options::default()
        };
        let mut sys = Jeffcott::benchmark();
        let mut times = Vec::with_capacity(repeats);
        let mut last = None;
        for _ in 0..repeats {
            let start = Instant::now();
            let out = run(&mut sys, method, opts.clone(), 2.0, 1e-3).expect("benchmark run");
            times.push(start.elapsed().as_secs_f64());
            last = Some(out);
        }
        times.sort_by(f64::total_cmp);
        let median = times[times.len() / 2];
        if let Some(out) = last {
            println!(
                "jeffcott_rub/{method:?}: median {:.3} ms over {repeats} runs; contacts {}, steps {}, rejected {}, rhs calls {}, R(2 s) = {:.6e} m",
                median * 1e3,
                out.onsets.len(),
                out.stats.accepted,
                out.stats.rejected,
                out.stats.rhs_calls,
                out.y[0].hypot(out.y[1]),
            );
        }
    }
}
