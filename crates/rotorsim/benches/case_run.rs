//! Benchmark: one paper case run (records discarded), for profiling and side-by-side timing.
//!
//! `BENCH_CASE=fig8-torsion-stiff BENCH_REPEATS=9 cargo bench -p rotorsim --bench case_run`
//! prints the median solver time and the run's step statistics. With `BENCH_REPEATS=1` it is
//! small enough to run under `valgrind --tool=callgrind`. `BENCH_ROWS=0` runs with a sink that
//! keeps no rows (a sweep's), so that no grid row is formed.

use rotorsim::case::{paper_case, Case};
use rotorsim::simulate::{self, RecordSink, RunControl};
use std::hint::black_box;
use std::time::Instant;

/// Discards the records (the run's own cost is measured, not the disk's). `rows`: whether the
/// grid rows are still formed (as for a file), or the sink says it keeps none (as a sweep's).
struct Discard {
    rows: bool,
}
impl RecordSink for Discard {
    fn wants_rows(&self) -> bool {
        self.rows
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        black_box(row);
        Ok(())
    }
    fn contact(&mut self, c: &rotorsim::simulate::ContactRecord) -> std::io::Result<()> {
        black_box(c);
        Ok(())
    }
}

fn main() {
    let name = std::env::var("BENCH_CASE").unwrap_or_else(|_| "fig8-torsion-stiff".into());
    let repeats: usize = std::env::var("BENCH_REPEATS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(9);
    let case = Case::from_file(&paper_case(&name).expect("case"), "bench").expect("valid");
    let rows = std::env::var("BENCH_ROWS").map_or(true, |v| v != "0");
    let mut times = Vec::new();
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        let r = simulate::run(&case, &mut Discard { rows }, RunControl::default()).expect("run");
        times.push(start.elapsed().as_secs_f64());
        last = Some(r.summary);
    }
    times.sort_by(f64::total_cmp);
    if let Some(s) = last {
        println!(
            "run/{name} (rows {}): median {:.2} ms over {} runs (to t = {:.2} s, {}; {} steps, {} rejected, {} rhs calls, {} events)",
            if rows { "formed" } else { "not formed" },
            times[times.len() / 2] * 1e3,
            times.len(),
            s.stop_time_s,
            s.outcome,
            s.solver.steps,
            s.solver.rejected,
            s.solver.rhs_calls,
            s.solver.events,
        );
    }
}
