//! Per-step overhead on a state of 100 components (issue 21): a damped chain of 50 masses
//! (1 kg each, springs of 1e4 N/m between neighbours and to the walls at both ends, a damper of
//! 0.5 N s/m from each mass to the ground), the first mass forced by 1 N sin(50 rad/s t), from
//! rest, 10 s. Natural frequencies 6.2 to 200 rad/s. No output but the final state (no grid,
//! no events), so what is timed is the stepping: the same right-hand side in every solver,
//! the same rtol and atol (atol = rtol * 1e-5 m and m/s).
//!
//! The right-hand side is timed alone (median of 7 x 200 000 calls); the overhead per step is
//! (median solve CPU time - rhs calls * rhs CPU time) / accepted steps, and per stage it is that over
//! the rhs calls per accepted step (DOP853 takes 12 calls a step, DOPRI5 and Tsit45 6, Adams
//! PECE 2: per stage is the fairer per-unit comparison of the arithmetic, per step of the cost
//! at equal step counts). The solvers: `ode`'s DOP853, DOPRI5 and Adams PECE,
//! `differential-equations`' DOP853 and DOPRI5, diffsol's Tsit45; the final-state error against
//! CPU time goes to a CSV and a work-precision diagram.

use crate::common::{max_err, median, medians, write_labelled, Row, Stopwatch};
use differential_equations::prelude::*;
use diffsol::{NalgebraMat, NalgebraVec, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, Vector};
use std::cell::Cell;
use std::hint::black_box;
use std::path::Path;

const MASSES: usize = 50;
const N: usize = 2 * MASSES;
const END: f64 = 10.0;
const MASS_KG: f64 = 1.0;
const K_N_PER_M: f64 = 1e4;
const C_N_S_PER_M: f64 = 0.5;
const FORCE_N: f64 = 1.0;
const FORCE_RAD_S: f64 = 50.0;

/// The chain's right-hand side: y = (x_0..x_49, v_0..v_49). `calls` counts evaluations (the
/// same cheap counter in every solver).
struct Chain {
    calls: Cell<u64>,
}

impl Chain {
    fn new() -> Self {
        Self {
            calls: Cell::new(0),
        }
    }

    fn eval(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.calls.set(self.calls.get() + 1);
        let (x, v) = y.split_at(MASSES);
        let (dx, dv) = d.split_at_mut(MASSES);
        dx.copy_from_slice(v);
        for i in 0..MASSES {
            let left = if i == 0 { 0.0 } else { x[i - 1] };
            let right = if i + 1 == MASSES { 0.0 } else { x[i + 1] };
            let spring = K_N_PER_M * (left - 2.0 * x[i] + right);
            dv[i] = (spring - C_N_S_PER_M * v[i]) / MASS_KG;
        }
        dv[0] += FORCE_N * (FORCE_RAD_S * t).sin() / MASS_KG;
    }
}

impl ode::OdeSystem for Chain {
    fn dimension(&self) -> usize {
        N
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.eval(t, y, d)
    }
}

impl ODE<f64, [f64; N]> for Chain {
    fn diff(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        self.eval(t, y, dydt)
    }
}

/// Final state, rhs calls, accepted steps, rejected steps.
struct ChainRun {
    y: Vec<f64>,
    rhs_calls: u64,
    steps: u64,
    rejected: u64,
}

fn atol_for(rtol: f64) -> f64 {
    rtol * 1e-5
}

fn run_ode(method: ode::Method, rtol: f64) -> ChainRun {
    let sys = Chain::new();
    let opts = ode::Options {
        rtol,
        atol: ode::AbsTol::Scalar(atol_for(rtol)),
        ..ode::Options::default()
    };
    let mut integ = ode::Integrator::new(&sys, method, opts, 0.0, &[0.0; N]).expect("start");
    // No dense output is asked for before the end.
    integ.set_next_output_time(END);
    while !matches!(
        integ.step(&sys, END).expect("step"),
        ode::StepOutcome::Stopped { .. }
    ) {}
    let s = integ.stats();
    ChainRun {
        y: integ.y().to_vec(),
        rhs_calls: sys.calls.get(),
        steps: s.accepted,
        rejected: s.rejected,
    }
}

/// `differential-equations` with one of its explicit pairs (`dopri5: false` is its DOP853;
/// the two are different types, hence the macro).
fn run_de(dopri5: bool, rtol: f64) -> ChainRun {
    let sys = Chain::new();
    macro_rules! solve {
        ($pair:expr) => {
            IVP::ode(&sys, 0.0, END, [0.0; N])
                .method($pair.rtol(rtol).atol(atol_for(rtol)).max_steps(100_000_000))
                .t_eval([END])
                .solve()
                .expect("differential-equations solve")
        };
    }
    let sol = if dopri5 {
        solve!(ExplicitRungeKutta::dopri5())
    } else {
        solve!(ExplicitRungeKutta::dop853())
    };
    ChainRun {
        y: sol.y[sol.y.len() - 1].to_vec(),
        rhs_calls: sys.calls.get(),
        steps: sol.steps.accepted as u64,
        rejected: sol.steps.rejected as u64,
    }
}

fn run_diffsol(rtol: f64) -> ChainRun {
    let sys = Chain::new();
    let problem = OdeBuilder::<NalgebraMat<f64>>::new()
        .rtol(rtol)
        .atol([atol_for(rtol); N])
        .rhs(|x, _p, t, d| sys.eval(t, x, d))
        .init(|_p, _t, y| y.fill(0.0), N)
        .build()
        .expect("diffsol problem");
    let mut solver = problem.tsit45().expect("diffsol tsit45");
    solver.config_mut().maximum_number_timesteps = 100_000_000;
    solver.set_stop_time(END).expect("stop time");
    while !matches!(
        solver.step().expect("diffsol step"),
        OdeSolverStopReason::TstopReached
    ) {}
    let y: &NalgebraVec<f64> = solver.state().y;
    let stats = solver.get_statistics();
    ChainRun {
        y: (0..N).map(|i| y.get_index(i)).collect(),
        rhs_calls: sys.calls.get(),
        steps: stats.number_of_steps as u64,
        rejected: stats.number_of_error_test_failures as u64,
    }
}

/// The timing loop of [`rhs_seconds`] as an `ode::cpu` kernel, so that it can run compiled
/// for AVX2 as `ode` DOP853's stage kernels (into which the right-hand side inlines) run it.
struct RhsLoop<'a>(std::marker::PhantomData<&'a ()>);

impl<'a> ode::cpu::Kernel for RhsLoop<'a> {
    type Args = (&'a Chain, &'a [f64], &'a mut [f64], usize);
    type Output = ();
    #[inline(always)]
    fn run((sys, y, d, calls): Self::Args) {
        for k in 0..calls {
            sys.eval(black_box(k as f64 * 1e-6), black_box(y), black_box(&mut *d));
        }
    }
}

/// Median seconds per right-hand-side call on a state of the run's size, compiled for the
/// baseline (`vectorised` false, as the peers run it) or as `ode`'s AVX2 copies do.
fn rhs_seconds(vectorised: bool) -> f64 {
    let sys = Chain::new();
    let y: Vec<f64> = (0..N).map(|i| 1e-4 * (i as f64 * 0.37).sin()).collect();
    let mut d = vec![0.0; N];
    let calls = 200_000;
    let mut per = Vec::new();
    ode::cpu::set_vectorised(vectorised);
    for _ in 0..7 {
        let s = Stopwatch::start();
        ode::cpu::vectorised::<RhsLoop>((&sys, &y, &mut d, calls));
        per.push(s.read().0 / calls as f64);
    }
    ode::cpu::set_vectorised(true);
    median(per)
}

/// The solvers compared, in the table's order.
const SOLVERS: [&str; 7] = [
    "ode DOP853",
    "ode DOP853, baseline build",
    "ode DOPRI5",
    "ode Adams PECE",
    "differential-equations DOP853",
    "differential-equations DOPRI5",
    "diffsol Tsit45",
];

fn run(solver: usize, rtol: f64) -> ChainRun {
    match solver {
        0 => run_ode(ode::Method::Dop853, rtol),
        1 => {
            // Its kernels as the peers' are compiled: the x86-64 baseline, no AVX2 copies.
            ode::cpu::set_vectorised(false);
            let r = run_ode(ode::Method::Dop853, rtol);
            ode::cpu::set_vectorised(true);
            r
        }
        2 => run_ode(ode::Method::Dopri5, rtol),
        3 => run_ode(ode::Method::AdamsPece, rtol),
        4 => run_de(false, rtol),
        5 => run_de(true, rtol),
        _ => run_diffsol(rtol),
    }
}

/// One solve of `ode`'s `method` ("dop853", "dopri5" or "abm") at `rtol`, untimed, for a
/// profiler (`valgrind --tool=callgrind`): prints its steps, rhs calls and a digest of the
/// final state's bits (to see that a change leaves the result as it was).
pub fn once(method: &str, rtol: f64) -> Result<(), String> {
    let m = match method {
        "dop853" => ode::Method::Dop853,
        "dopri5" => ode::Method::Dopri5,
        "abm" => ode::Method::AdamsPece,
        _ => {
            return Err(format!(
                "method: got {method:?}, expected dop853, dopri5 or abm"
            ))
        }
    };
    let r = run_ode(m, rtol);
    // FNV-1a over the final state's bits: equal digests, the same result to the bit.
    let digest =
        r.y.iter()
            .flat_map(|v| v.to_bits().to_le_bytes())
            .fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
                (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
            });
    println!(
        "ode {method}, rtol {rtol:e}: {} steps ({} rejected), {} rhs calls, final state digest {digest:016x}",
        r.steps, r.rejected, r.rhs_calls
    );
    Ok(())
}

/// Prints the per-step overhead table, `repeats` interleaved repeats per tolerance, and writes
/// the work-precision rows (final-state error against CPU time) to `csv` and its diagram.
pub fn main(repeats: usize, csv: &Path) {
    let reference = run_ode(ode::Method::Dop853, 1e-13);
    let scale = reference.y.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let t_rhs = rhs_seconds(false);
    let t_rhs_avx2 = if ode::cpu::uses_avx2() {
        rhs_seconds(true)
    } else {
        t_rhs
    };
    println!(
        "chain of {MASSES} masses ({N} states), 10 s: rhs {:.1} ns CPU per call (median of 7 x 200 000), {:.1} ns compiled as ode's AVX2 copies run it",
        t_rhs * 1e9,
        t_rhs_avx2 * 1e9
    );
    println!("solver, rtol, median CPU ms, median wall ms, accepted steps, rejected, rhs calls, time per step us, overhead per step us, overhead per rhs call ns, final-state error / max |y|");
    let mut rows = Vec::new();
    for rtol in [1e-6, 1e-8, 1e-10] {
        let mut times = vec![Vec::new(); SOLVERS.len()];
        let mut last: Vec<Option<ChainRun>> = (0..SOLVERS.len()).map(|_| None).collect();
        for _ in 0..repeats {
            for (solver, t) in times.iter_mut().enumerate() {
                let s = Stopwatch::start();
                let r = run(solver, rtol);
                t.push(s.read());
                last[solver] = Some(r);
            }
        }
        for ((name, t), r) in SOLVERS.iter().zip(&times).zip(last) {
            let Some(r) = r else { return };
            let (total, wall) = medians(t);
            // ode DOP853's own row runs the right-hand side inside its AVX2 copies.
            let rhs = if *name == "ode DOP853" {
                t_rhs_avx2
            } else {
                t_rhs
            };
            let overhead = total - r.rhs_calls as f64 * rhs;
            let err = max_err(&r.y, &reference.y, scale);
            println!(
                "{name}, {rtol:e}, {:.2}, {:.2}, {}, {}, {}, {:.2}, {:.2}, {:.1}, {err:.1e}",
                total * 1e3,
                wall * 1e3,
                r.steps,
                r.rejected,
                r.rhs_calls,
                total / r.steps as f64 * 1e6,
                overhead / r.steps as f64 * 1e6,
                overhead / r.rhs_calls as f64 * 1e9,
            );
            rows.push(Row {
                solver: name,
                rtol,
                ms: total * 1e3,
                wall_ms: wall * 1e3,
                err,
            });
        }
    }
    write_labelled(
        csv,
        &rows,
        "chain of 50 masses, 10 s",
        "max |y - y_ref| / max |y_ref| at the end",
    );
}
