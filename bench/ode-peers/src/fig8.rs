//! fig8 (issue 21): `ode` DOP853 against the `differential-equations` crate's DOP853 and
//! diffsol's explicit Runge-Kutta (Tsit45) on rotorsim's fig8 start-up (20 s, no rub), each
//! with its dense output on the 1 ms grid, at several tolerances. The error is the largest
//! |R(t) - R_ref(t)| on the grid relative to the reference R_max, the reference `ode` DOP853 at
//! rtol 1e-13. Every solver gets the same per-component atol (rotorsim's, scaled with rtol) and
//! the same right-hand side; no switching functions (the peers would not use them).

use crate::common::{grid, max_err, medians, write, Row, Stopwatch, DT_OUT};
use differential_equations::prelude::*;
use diffsol::matrix::DenseMatrix;
use diffsol::{NalgebraMat, OdeBuilder, OdeSolverMethod};
use rotorsim::case::{paper_case, Case};
use rotorsim::model::{state, RotorSystem};
use std::path::Path;

const N: usize = state::LEN;
const END: f64 = 20.0;

/// The rotor's right-hand side alone, for `ode` (no switching functions).
struct Plain<'a>(&'a RotorSystem);
impl ode::OdeSystem for Plain<'_> {
    fn dimension(&self) -> usize {
        N
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        ode::OdeSystem::rhs(self.0, t, y, d)
    }
    fn coupled_dimension(&self) -> usize {
        ode::OdeSystem::coupled_dimension(self.0)
    }
}

/// The same for `differential-equations`.
struct DeSys<'a>(&'a RotorSystem);
impl ODE<f64, [f64; N]> for DeSys<'_> {
    fn diff(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        ode::OdeSystem::rhs(self.0, t, y, dydt)
    }
}

fn radius(y: &[f64]) -> f64 {
    y[state::X].hypot(y[state::Y])
}

/// R on the grid with `ode` DOP853.
fn run_ode(sys: &RotorSystem, y0: &[f64], rtol: f64, atol: &[f64]) -> (Vec<f64>, u64) {
    let opts = ode::Options {
        rtol,
        atol: ode::AbsTol::PerComponent(atol.to_vec()),
        ..ode::Options::default()
    };
    let p = Plain(sys);
    let mut integ = ode::Integrator::new(&p, ode::Method::Dop853, opts, 0.0, y0).expect("start");
    let mut grid = ode::UniformGrid::new(0.0, DT_OUT, END).expect("grid");
    let mut out = Vec::with_capacity((END / DT_OUT) as usize + 1);
    let mut buf = [0.0; N];
    loop {
        let s = integ.step(&p, END).expect("step");
        while let Some(tg) = grid.next_up_to(integ.t()) {
            integ.dense(tg, &mut buf).expect("dense");
            out.push(radius(&buf));
        }
        if matches!(s, ode::StepOutcome::Stopped { .. }) {
            break;
        }
    }
    (out, integ.stats().rhs_calls)
}

/// R on the grid with `differential-equations` DOP853 (its `even` output is its dense output).
fn run_de(sys: &RotorSystem, y0: &[f64], rtol: f64, atol: &[f64]) -> (Vec<f64>, u64) {
    let mut y = [0.0; N];
    y.copy_from_slice(y0);
    let de = DeSys(sys);
    let sol = IVP::ode(&de, 0.0, END, y)
        .method(
            ExplicitRungeKutta::dop853()
                .rtol(rtol)
                .atol(atol.to_vec())
                .max_steps(100_000_000),
        )
        .even(DT_OUT)
        .solve()
        .expect("differential-equations solve");
    let r = sol.y.iter().map(|y| radius(y)).collect();
    (r, sol.evals.function as u64)
}

/// R on the grid with diffsol Tsit45 (`solve_dense` interpolates its steps).
fn run_diffsol(sys: &RotorSystem, y0: &[f64], rtol: f64, atol: &[f64], times: &[f64]) -> Vec<f64> {
    let y0 = y0.to_vec();
    let problem = OdeBuilder::<NalgebraMat<f64>>::new()
        .rtol(rtol)
        .atol(atol.iter().copied())
        .rhs(|x, _p, t, d| ode::OdeSystem::rhs(sys, t, x, d))
        .init(move |_p, _t, y| y.copy_from_slice(&y0), N)
        .build()
        .expect("diffsol problem");
    let mut solver = problem.tsit45().expect("diffsol tsit45");
    solver.config_mut().maximum_number_timesteps = 100_000_000;
    let (ys, _) = solver.solve_dense(times).expect("diffsol solve");
    (0..times.len())
        .map(|j| ys.get_index(state::X, j).hypot(ys.get_index(state::Y, j)))
        .collect()
}

/// Runs the fig8 diagram with `repeats` interleaved repeats and writes `csv_path` and its SVG.
pub fn main(repeats: usize, csv_path: &Path) {
    let case = Case::from_file(&paper_case("fig8-torsion-stiff").expect("case"), "bench")
        .expect("valid case");
    let sys = RotorSystem::new(case.eom.clone(), case.stop.runaway_clearance_multiple);
    let y0 = sys.initial_state();
    let atol_for = |rtol: f64| {
        let mut c = case.clone();
        c.solver.rtol = rtol;
        match c.ode_options().atol {
            ode::AbsTol::PerComponent(v) => v,
            ode::AbsTol::Scalar(a) => vec![a; N],
        }
    };
    let times = grid(END);
    let (reference, _) = run_ode(&sys, &y0, 1e-13, &atol_for(1e-13));
    let r_max = reference.iter().copied().fold(0.0, f64::max);
    let mut rows = Vec::new();
    println!("solver, rtol, median CPU ms, median wall ms, max |R - R_ref| / R_max, rhs calls");
    for rtol in [1e-7, 1e-8, 1e-9, 1e-10, 1e-11] {
        let atol = atol_for(rtol);
        // One repeat of each solver in turn, so that load changes hit all three alike.
        let (mut t_ode, mut t_de, mut t_ds) = (Vec::new(), Vec::new(), Vec::new());
        let mut last = (Vec::new(), 0, Vec::new(), 0, Vec::new());
        for _ in 0..repeats {
            let s = Stopwatch::start();
            let (a, ca) = run_ode(&sys, &y0, rtol, &atol);
            t_ode.push(s.read());
            let s = Stopwatch::start();
            let (b, cb) = run_de(&sys, &y0, rtol, &atol);
            t_de.push(s.read());
            let s = Stopwatch::start();
            let c = run_diffsol(&sys, &y0, rtol, &atol, &times);
            t_ds.push(s.read());
            last = (a, ca, b, cb, c);
        }
        let (a, ca, b, cb, c) = last;
        for (name, t, r, calls) in [
            ("ode DOP853", t_ode, a, ca.to_string()),
            ("differential-equations DOP853", t_de, b, cb.to_string()),
            ("diffsol Tsit45", t_ds, c, "-".to_string()),
        ] {
            let ((cpu, wall), err) = (medians(&t), max_err(&r, &reference, r_max));
            let (ms, wall_ms) = (cpu * 1e3, wall * 1e3);
            println!("{name}, {rtol:e}, {ms:.2}, {wall_ms:.2}, {err:.2e}, {calls}");
            rows.push(Row {
                solver: name,
                rtol,
                ms,
                wall_ms,
                err,
            });
        }
    }
    write(csv_path, &rows, "fig8, 20 s");
}
