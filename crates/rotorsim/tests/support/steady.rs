//! The steady orbit of a finite-element rotor at a constant prescribed speed against the
//! linear unbalance response (itself matched to ROSS).

#![allow(dead_code)]

use super::rotors;
use rotorsim::fe::transient::{FeTransient, Reduction, TransientSpec};
use rotorsim::fe::{FeRotor, RotorDescription};
use rotorsim::linear::{unbalance_response, UnbalanceOptions};
use rotorsim::model::{Drive, SpeedProfile};
use rotorsim::simulate::{run_model, MemorySink, RunControl};

/// A steady-orbit comparison: the rotor, its speed, the nodes compared, how long the run
/// lasts and over how much of its end the orbit is compared.
pub struct SteadyRun<'a> {
    pub rotor: &'a RotorDescription,
    pub rpm: f64,
    pub nodes: &'a [usize],
    pub end_time_s: f64,
    pub window_s: f64,
}

/// The orbit of a run at a constant prescribed speed: the recorded times and, per node, its
/// x and y (m); and the run's steps.
pub type Orbits = (Vec<f64>, Vec<(Vec<f64>, Vec<f64>)>, u64);

/// The [`Orbits`] of `run`; `configure` may change the model before the run.
pub fn steady_orbits(
    run: &SteadyRun,
    reduction: Reduction,
    configure: impl FnOnce(FeTransient) -> FeTransient,
) -> Orbits {
    let w = rotorsim::units::rpm_to_rad_s(run.rpm);
    let model = FeTransient::new(TransientSpec {
        rotor: run.rotor.clone(),
        stators: Vec::new(),
        probe_nodes: run.nodes.to_vec(),
        drive: Drive::PrescribedSpeed {
            profile: SpeedProfile::Ramp {
                initial_rad_s: w,
                target_rad_s: w,
                ramp_time_s: 0.0,
            },
        },
        load: None,
        reduction,
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    })
    .expect("model");
    let mut model = configure(model);
    let settings = rotors::settings(&model, "steady-orbit", 1e-10, run.end_time_s);
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    assert_eq!(r.summary.outcome, "completed");
    let column = |name: String| sink.column(&name).expect("column").to_vec();
    let orbits = run
        .nodes
        .iter()
        .map(|node| {
            (
                column(format!("x_node{node}_m")),
                column(format!("y_node{node}_m")),
            )
        })
        .collect();
    (column("t_s".into()), orbits, r.summary.solver.steps)
}

/// The worst difference, over the last `window_s` of the run, between two runs' orbits at
/// each node (recorded on the same times), relative to the node's largest linear
/// unbalance-response amplitude.
pub fn orbit_difference(run: &SteadyRun, a: &Orbits, b: &Orbits) -> f64 {
    let linear = linear_response(run);
    let mut worst_all: f64 = 0.0;
    for (p, ((xa, ya), (xb, yb))) in a.1.iter().zip(&b.1).enumerate() {
        let lr = &linear.probes[p];
        let amplitude = lr.x_amplitude_m[0].max(lr.y_amplitude_m[0]);
        let mut worst: f64 = 0.0;
        for k in 0..a.0.len().min(b.0.len()) {
            if a.0[k] < run.end_time_s - run.window_s {
                continue;
            }
            worst = worst.max((xa[k] - xb[k]).abs().max((ya[k] - yb[k]).abs()));
        }
        worst_all = worst_all.max(worst / amplitude);
    }
    worst_all
}

fn linear_response(run: &SteadyRun) -> rotorsim::linear::UnbalanceResponse {
    unbalance_response(
        &FeRotor::new(run.rotor.clone()),
        &UnbalanceOptions {
            speeds_rad_s: vec![rotorsim::units::rpm_to_rad_s(run.rpm)],
            probes: run.nodes.to_vec(),
            operating_rad_s: None,
            stability_speeds: 0,
        },
    )
    .expect("linear response")
}

/// The worst difference, over the last `window_s` of the run at a constant prescribed speed,
/// between the orbit at the nodes and the linear unbalance response (K - w^2 M + i w (C +
/// w G)) Q = F, x(t) = Re(Q_x e^{i w t}), theta = w t, relative to each node's largest
/// amplitude; and the run's steps. `configure` may change the model before the run.
pub fn steady_orbit_error(
    run: &SteadyRun,
    reduction: Reduction,
    configure: impl FnOnce(FeTransient) -> FeTransient,
) -> (f64, u64) {
    let w = rotorsim::units::rpm_to_rad_s(run.rpm);
    let linear = linear_response(run);
    let (t, orbits, steps) = steady_orbits(run, reduction, configure);
    let mut worst_all: f64 = 0.0;
    for (lr, (xs, ys)) in linear.probes.iter().zip(&orbits) {
        let (ax, px, ay, py) = (
            lr.x_amplitude_m[0],
            lr.x_phase_rad[0],
            lr.y_amplitude_m[0],
            lr.y_phase_rad[0],
        );
        let mut worst: f64 = 0.0;
        for k in 0..t.len() {
            if t[k] < run.end_time_s - run.window_s {
                continue;
            }
            let (xl, yl) = (ax * (w * t[k] + px).cos(), ay * (w * t[k] + py).cos());
            worst = worst.max((xs[k] - xl).abs().max((ys[k] - yl).abs()));
        }
        worst_all = worst_all.max(worst / ax.max(ay));
    }
    (worst_all, steps)
}
