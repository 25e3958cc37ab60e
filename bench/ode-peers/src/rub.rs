//! The Jeffcott rotor with rub of `crates/ode`'s benchmark (2 s, 16.47 kg, 5e5 N/m, clearance
//! 2.6e-5 m, contact 5e8 N/m, friction 0.2, kicked at 0.004 m/s): the same right-hand side
//! (`crates/ode/tests/harness/jeffcott.rs`) in every solver, the contact force law switched at
//! every located onset and release and the integration restarted there, the radius sampled on
//! the 1 ms grid from each solver's dense output.
//!
//! How each solver finds the contact changes (the switching function is g = R - clearance):
//! - `ode` DOP853: its own event location (sign changes at the step ends and a search of the
//!   dense output inside each step), then `Integrator::restart` (the crate's benchmark loop).
//! - `differential-equations` DOP853: its own `Event` API, terminal after one event, onsets
//!   looked for as rising crossings while open and releases as falling ones while closed; it
//!   compares g at the step ends only and locates the root by Brent-Dekker on its dense output.
//!   The bench then starts a new solve at the event's time and state with the other force law.
//!   As it misses contacts that begin and end between two step ends, it runs twice: without a
//!   step limit and with the largest limit of 2, 1.5, 1, 0.5, 0.3 ms that finds all 14 (1 ms).
//! - diffsol Tsit45: its root function (any sign change at step ends, located by its Illinois
//!   search on the interpolant); at `RootFound` the bench moves the state back to the root
//!   (`state_mut_back`), switches the force law and replaces the stored derivative by the new
//!   law's right-hand side (the first stage of the next step), and steps on. (At the clearance
//!   both laws give the same derivative, as the contact force starts from zero, so this and
//!   the cut of grid points past an event matter to rounding only here; they keep the loops
//!   right for force laws that jump.)
//!
//! Error: the largest |R - R_ref| on the grid over the reference R_max, the reference `ode`
//! DOP853 at rtol 1e-13. atol = rtol * 1e-6 (m and m/s) for all, as the crate's benchmark
//! (rtol 1e-8, atol 1e-14).

use crate::common::{grid, max_err, medians, write, Row, Stopwatch, DT_OUT};
use crate::jeffcott::{run, Jeffcott};
use differential_equations::prelude::*;
use diffsol::{NalgebraMat, NalgebraVec, OdeBuilder, OdeSolverMethod, OdeSolverStopReason, Vector};
use std::cell::Cell;
use std::path::Path;

const END: f64 = 2.0;
/// The step limit with which `differential-equations` finds all 14 contacts at every rtol from
/// 1e-6 to 1e-10 (without one it finds 5 to 12; with 1.5 ms, 13 at rtol 1e-9).
const DE_H_MAX: f64 = 1e-3;

/// What one solve gives: R on the grid, the contact onset times, rhs calls, accepted steps.
struct RubRun {
    radius: Vec<f64>,
    onsets: Vec<f64>,
    rhs_calls: u64,
    steps: u64,
}

fn atol_for(rtol: f64) -> f64 {
    rtol * 1e-6
}

/// The two force laws (open and closed), as the peers see them.
fn laws() -> (Jeffcott, Jeffcott) {
    let open = Jeffcott::benchmark();
    let mut closed = Jeffcott::benchmark();
    closed.in_contact = true;
    (open, closed)
}

fn run_ode(rtol: f64) -> RubRun {
    let opts = ode::Options {
        rtol,
        atol: ode::AbsTol::Scalar(atol_for(rtol)),
        ..ode::Options::default()
    };
    let mut sys = Jeffcott::benchmark();
    let out = run(&mut sys, ode::Method::Dop853, opts, END, DT_OUT).expect("ode run");
    RubRun {
        radius: out.radius_on_grid,
        onsets: out.onsets,
        rhs_calls: out.stats.rhs_calls,
        steps: out.stats.accepted,
    }
}

/// The Jeffcott right-hand side for `differential-equations`.
struct DeJeffcott<'a>(&'a Jeffcott);
impl ODE<f64, [f64; 4]> for DeJeffcott<'_> {
    fn diff(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        ode::OdeSystem::rhs(self.0, t, y, dydt)
    }
}

/// g = R - clearance in the direction that ends the current mode, terminal after one.
struct Gap {
    clearance: f64,
    direction: CrossingDirection,
}
impl Event<f64, [f64; 4]> for Gap {
    fn config(&self) -> EventConfig {
        EventConfig::new(self.direction, Some(1))
    }
    fn event(&self, _t: f64, y: &[f64; 4]) -> f64 {
        y[0].hypot(y[1]) - self.clearance
    }
}

/// `h_max`: the step limit (infinite: none).
fn run_de(rtol: f64, times: &[f64], h_max: f64) -> RubRun {
    let (open, closed) = laws();
    let mut t0 = 0.0;
    let mut y = Jeffcott::kicked_start();
    let mut in_contact = false;
    let mut next = 0; // index of the next grid time to fill
    let mut out = RubRun {
        radius: Vec::with_capacity(times.len()),
        onsets: Vec::new(),
        rhs_calls: 0,
        steps: 0,
    };
    loop {
        let law = if in_contact { &closed } else { &open };
        let gap = Gap {
            clearance: law.clearance,
            direction: if in_contact {
                CrossingDirection::Negative
            } else {
                CrossingDirection::Positive
            },
        };
        let sys = DeJeffcott(law);
        let sol = IVP::ode(&sys, t0, END, y)
            .method(
                ExplicitRungeKutta::dop853()
                    .rtol(rtol)
                    .atol(atol_for(rtol))
                    .max_steps(100_000_000)
                    .h_max(h_max),
            )
            .t_eval(&times[next..])
            .event(&gap)
            .solve()
            .expect("differential-equations solve");
        out.rhs_calls += sol.evals.function as u64;
        out.steps += sol.steps.accepted as u64;
        // On an event the last point is the event; grid points past it belong to the next law.
        // An event located at the end time itself ends the run like no event.
        let event = matches!(sol.status, Status::Interrupted) && sol.t[sol.t.len() - 1] < END;
        let (t_cut, n) = if event {
            (sol.t[sol.t.len() - 1], sol.t.len() - 1)
        } else {
            (f64::INFINITY, sol.t.len())
        };
        for k in 0..n {
            if next < times.len() && sol.t[k] == times[next] && sol.t[k] < t_cut {
                out.radius.push(sol.y[k][0].hypot(sol.y[k][1]));
                next += 1;
            }
        }
        if !event {
            break;
        }
        t0 = t_cut;
        y = sol.y[sol.y.len() - 1];
        in_contact = !in_contact;
        if in_contact {
            out.onsets.push(t0);
        }
    }
    out
}

fn run_diffsol(rtol: f64, times: &[f64]) -> RubRun {
    let (open, closed) = laws();
    let in_contact = Cell::new(false);
    let calls = Cell::new(0u64);
    let clearance = open.clearance;
    let law = |c: bool| if c { &closed } else { &open };
    let y0 = Jeffcott::kicked_start();
    let problem = OdeBuilder::<NalgebraMat<f64>>::new()
        .rtol(rtol)
        .atol([atol_for(rtol); 4])
        .rhs(|x, _p, t, d| {
            calls.set(calls.get() + 1);
            ode::OdeSystem::rhs(law(in_contact.get()), t, x, d)
        })
        .root(move |x, _p, _t, g| g[0] = x[0].hypot(x[1]) - clearance, 1)
        .init(move |_p, _t, y| y.copy_from_slice(&y0), 4)
        .build()
        .expect("diffsol problem");
    let mut solver = problem.tsit45().expect("diffsol tsit45");
    solver.config_mut().maximum_number_timesteps = 100_000_000;
    solver.set_stop_time(END).expect("stop time");
    let mut buf = solver.state().y.clone();
    let mut out = RubRun {
        radius: Vec::with_capacity(times.len()),
        onsets: Vec::new(),
        rhs_calls: 0,
        steps: 0,
    };
    let mut next = 0;
    let mut fill = |solver: &dyn Fn(f64, &mut NalgebraVec<f64>), up_to: f64, r: &mut Vec<f64>| {
        while next < times.len() && times[next] <= up_to {
            solver(times[next], &mut buf);
            r.push(buf.get_index(0).hypot(buf.get_index(1)));
            next += 1;
        }
    };
    loop {
        let reason = solver.step().expect("diffsol step");
        out.steps += 1;
        let interp = |t: f64, y: &mut NalgebraVec<f64>| {
            solver.interpolate_inplace(t, y).expect("inside the step")
        };
        match reason {
            OdeSolverStopReason::InternalTimestep => {
                let t = solver.state().t;
                fill(&interp, t, &mut out.radius);
            }
            OdeSolverStopReason::TstopReached => {
                fill(&interp, END, &mut out.radius);
                break;
            }
            OdeSolverStopReason::RootFound(t_root, _) => {
                fill(&interp, t_root, &mut out.radius);
                solver.state_mut_back(t_root).expect("back to the root");
                in_contact.set(!in_contact.get());
                if in_contact.get() {
                    out.onsets.push(t_root);
                }
                // The stored derivative is the old law's; the next step starts from it.
                let state = solver.state_mut();
                let y: [f64; 4] = std::array::from_fn(|i| state.y.get_index(i));
                let mut d = [0.0; 4];
                ode::OdeSystem::rhs(law(in_contact.get()), t_root, &y, &mut d);
                for (i, v) in d.into_iter().enumerate() {
                    state.dy.set_index(i, v);
                }
            }
        }
    }
    out.rhs_calls = calls.get();
    out
}

/// Largest |t - t_ref| over the onsets, or NaN when the counts differ.
fn onset_gap(a: &[f64], b: &[f64]) -> f64 {
    if a.len() != b.len() {
        return f64::NAN;
    }
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Runs the rub diagram with `repeats` interleaved repeats and writes `csv_path` and its SVG.
pub fn main(repeats: usize, csv_path: &Path) {
    let times = grid(END);
    let reference = run_ode(1e-13);
    let r_max = reference.radius.iter().copied().fold(0.0, f64::max);
    let check = run_ode(1e-12);
    println!(
        "rub reference (ode DOP853, rtol 1e-13): {} contacts, R_max {r_max:.6e} m; rtol 1e-12 differs by {:.1e} of R_max, onsets by {:.1e} s",
        reference.onsets.len(),
        max_err(&check.radius, &reference.radius, r_max),
        onset_gap(&check.onsets, &reference.onsets),
    );
    println!("solver, rtol, median CPU ms, median wall ms, max |R - R_ref| / R_max, rhs calls, steps, contacts, max |onset - ode onset| s, max |onset - ref onset| s");
    let mut rows = Vec::new();
    for rtol in [1e-6, 1e-7, 1e-8, 1e-9, 1e-10] {
        let solvers: [(&'static str, &dyn Fn() -> RubRun); 4] = [
            ("ode DOP853", &|| run_ode(rtol)),
            ("differential-equations DOP853", &|| {
                run_de(rtol, &times, f64::INFINITY)
            }),
            ("differential-equations DOP853, h_max 1 ms", &|| {
                run_de(rtol, &times, DE_H_MAX)
            }),
            ("diffsol Tsit45", &|| run_diffsol(rtol, &times)),
        ];
        let mut t: Vec<Vec<(f64, f64)>> = vec![Vec::new(); solvers.len()];
        let mut last: Vec<Option<RubRun>> = (0..solvers.len()).map(|_| None).collect();
        for _ in 0..repeats {
            for (i, (_, solve)) in solvers.iter().enumerate() {
                let s = Stopwatch::start();
                let r = solve();
                t[i].push(s.read());
                last[i] = Some(r);
            }
        }
        let ode_onsets = last[0].as_ref().map_or(Vec::new(), |r| r.onsets.clone());
        for ((name, _), (t, r)) in solvers.iter().zip(t.into_iter().zip(last)) {
            let Some(r) = r else { return };
            let name = *name;
            let ((cpu, wall), err) = (medians(&t), max_err(&r.radius, &reference.radius, r_max));
            let (ms, wall_ms) = (cpu * 1e3, wall * 1e3);
            println!(
                "{name}, {rtol:e}, {ms:.3}, {wall_ms:.3}, {err:.2e}, {}, {}, {}, {:.1e}, {:.1e}",
                r.rhs_calls,
                r.steps,
                r.onsets.len(),
                onset_gap(&r.onsets, &ode_onsets),
                onset_gap(&r.onsets, &reference.onsets),
            );
            rows.push(Row {
                solver: name,
                rtol,
                ms,
                wall_ms,
                err,
            });
        }
    }
    write(csv_path, &rows, "Jeffcott rub, 2 s");
}
