//! Work-precision benchmark (issue 21): `ode` DOP853 against the `differential-equations` crate's
//! DOP853 and diffsol's explicit Runge-Kutta (Tsit45) on rotorsim's fig8 start-up (20 s, no
//! rub), each with its dense output on the 1 ms grid, at several tolerances. The error is the
//! largest |R(t) - R_ref(t)| on the grid relative to the reference R_max, the reference `ode`
//! DOP853 at rtol 1e-13. Every solver gets the same per-component atol (rotorsim's, scaled with
//! rtol) and the same right-hand side; no switching functions (the peers would not use them).
//!
//! `cargo run --release -p ode-peers -- [repeats] [out.csv]` prints one row per solver and
//! tolerance and writes the CSV and an SVG plot beside it.

use differential_equations::prelude::*;
use diffsol::matrix::DenseMatrix;
use diffsol::{NalgebraMat, OdeBuilder, OdeSolverMethod};
use rotorsim::case::{paper_case, Case};
use rotorsim::model::{state, RotorSystem};
use std::time::Instant;

const N: usize = state::LEN;
const END: f64 = 20.0;
const DT: f64 = 1e-3;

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
    let mut grid = ode::UniformGrid::new(0.0, DT, END).expect("grid");
    let mut out = Vec::with_capacity((END / DT) as usize + 1);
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
        .even(DT)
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

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn max_err(r: &[f64], reference: &[f64], r_max: f64) -> f64 {
    if r.len() != reference.len() {
        return f64::NAN;
    }
    r.iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / r_max
}

fn main() {
    let mut args = std::env::args().skip(1);
    let repeats: usize = args.next().and_then(|s| s.parse().ok()).unwrap_or(5);
    let csv_path = args
        .next()
        .unwrap_or_else(|| "out/ode-peers/fig8.csv".into());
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
    let times: Vec<f64> = (0..=((END / DT).round() as usize))
        .map(|i| i as f64 * DT)
        .collect();
    let (reference, _) = run_ode(&sys, &y0, 1e-13, &atol_for(1e-13));
    let r_max = reference.iter().copied().fold(0.0, f64::max);
    let mut rows = Vec::new();
    println!("solver, rtol, median time ms, max |R - R_ref| / R_max, rhs calls");
    for rtol in [1e-7, 1e-8, 1e-9, 1e-10, 1e-11] {
        let atol = atol_for(rtol);
        // One repeat of each solver in turn, so that load changes hit all three alike.
        let (mut t_ode, mut t_de, mut t_ds) = (Vec::new(), Vec::new(), Vec::new());
        let mut last = (Vec::new(), 0, Vec::new(), 0, Vec::new());
        for _ in 0..repeats {
            let s = Instant::now();
            let (a, ca) = run_ode(&sys, &y0, rtol, &atol);
            t_ode.push(s.elapsed().as_secs_f64());
            let s = Instant::now();
            let (b, cb) = run_de(&sys, &y0, rtol, &atol);
            t_de.push(s.elapsed().as_secs_f64());
            let s = Instant::now();
            let c = run_diffsol(&sys, &y0, rtol, &atol, &times);
            t_ds.push(s.elapsed().as_secs_f64());
            last = (a, ca, b, cb, c);
        }
        let (a, ca, b, cb, c) = last;
        for (name, t, r, calls) in [
            ("ode DOP853", t_ode, a, ca.to_string()),
            ("differential-equations DOP853", t_de, b, cb.to_string()),
            ("diffsol Tsit45", t_ds, c, "-".to_string()),
        ] {
            let (ms, err) = (median(t) * 1e3, max_err(&r, &reference, r_max));
            println!("{name}, {rtol:e}, {ms:.2}, {err:.2e}, {calls}");
            rows.push((name, rtol, ms, err));
        }
    }
    let path = std::path::Path::new(&csv_path);
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).expect("output folder");
    }
    let mut csv = String::from("solver,rtol,median_time_ms,max_rel_error_r\n");
    for (name, rtol, ms, err) in &rows {
        csv.push_str(&format!("{name},{rtol:e},{ms},{err:e}\n"));
    }
    std::fs::write(path, csv).expect("write csv");
    std::fs::write(path.with_extension("svg"), svg(&rows)).expect("write svg");
    println!(
        "wrote {} and {}",
        path.display(),
        path.with_extension("svg").display()
    );
}

/// A log-log work-precision diagram (error against time), one polyline per solver.
fn svg(rows: &[(&str, f64, f64, f64)]) -> String {
    let (w, h, m) = (640.0, 420.0, 60.0);
    let lx = |v: f64| v.log10();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(_, _, ms, err) in rows {
        if err.is_finite() && err > 0.0 {
            x0 = x0.min(lx(ms));
            x1 = x1.max(lx(ms));
            y0 = y0.min(lx(err));
            y1 = y1.max(lx(err));
        }
    }
    let (x0, x1, y0, y1) = (x0.floor(), x1.ceil(), y0.floor(), y1.ceil());
    let px = |v: f64| m + (lx(v) - x0) / (x1 - x0).max(1e-9) * (w - 2.0 * m);
    let py = |v: f64| h - m - (lx(v) - y0) / (y1 - y0).max(1e-9) * (h - 2.0 * m);
    let mut s = format!(
        "<svg xmlns='http://www.w3.org/2000/svg' width='{w}' height='{h}' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
    );
    s += &format!(
        "<rect x='{m}' y='{m}' width='{}' height='{}' fill='none' stroke='black'/>\n",
        w - 2.0 * m,
        h - 2.0 * m
    );
    for e in (x0 as i32)..=(x1 as i32) {
        let x = px(10f64.powi(e));
        s += &format!(
            "<text x='{x}' y='{}' text-anchor='middle'>1e{e} ms</text>\n",
            h - m + 16.0
        );
    }
    for e in (y0 as i32)..=(y1 as i32) {
        let y = py(10f64.powi(e));
        s += &format!(
            "<text x='{}' y='{y}' text-anchor='end'>1e{e}</text>\n",
            m - 4.0
        );
    }
    s += &format!(
        "<text x='{}' y='{}' text-anchor='middle'>median solver time (fig8, 20 s)</text>\n",
        w / 2.0,
        h - 12.0
    );
    s += &format!("<text x='{}' y='20' text-anchor='middle'>max |R - R_ref| / R_max on the 1 ms grid</text>\n", w / 2.0);
    let colours = ["#d62728", "#1f77b4", "#2ca02c"];
    let mut names: Vec<&str> = Vec::new();
    for &(n, ..) in rows {
        if !names.contains(&n) {
            names.push(n);
        }
    }
    for (i, name) in names.iter().enumerate() {
        let pts: Vec<String> = rows
            .iter()
            .filter(|r| r.0 == *name && r.3.is_finite() && r.3 > 0.0)
            .map(|r| format!("{:.1},{:.1}", px(r.2), py(r.3)))
            .collect();
        let c = colours[i % colours.len()];
        s += &format!(
            "<polyline points='{}' fill='none' stroke='{c}' stroke-width='2'/>\n",
            pts.join(" ")
        );
        for p in &pts {
            let (x, y) = p.split_once(',').unwrap_or(("0", "0"));
            s += &format!("<circle cx='{x}' cy='{y}' r='3' fill='{c}'/>\n");
        }
        s += &format!(
            "<text x='{}' y='{}' fill='{c}'>{name}</text>\n",
            w - m - 200.0,
            m + 16.0 + 16.0 * i as f64
        );
    }
    s + "</svg>\n"
}
