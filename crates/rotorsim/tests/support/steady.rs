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
    let linear = unbalance_response(
        &FeRotor::new(run.rotor.clone()),
        &UnbalanceOptions {
            speeds_rad_s: vec![w],
            probes: run.nodes.to_vec(),
            operating_rad_s: None,
            stability_speeds: 0,
        },
    )
    .expect("linear response");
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
    })
    .expect("model");
    let mut model = configure(model);
    let settings = rotors::settings(&model, "steady-orbit", 1e-10, run.end_time_s);
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    assert_eq!(r.summary.outcome, "completed");
    let t = sink.column("t_s").expect("t");
    let mut worst_all: f64 = 0.0;
    for (p, &node) in run.nodes.iter().enumerate() {
        let lr = &linear.probes[p];
        let (ax, px, ay, py) = (
            lr.x_amplitude_m[0],
            lr.x_phase_rad[0],
            lr.y_amplitude_m[0],
            lr.y_phase_rad[0],
        );
        let xs = sink.column(&format!("x_node{node}_m")).expect("x");
        let ys = sink.column(&format!("y_node{node}_m")).expect("y");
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
    (worst_all, r.summary.solver.steps)
}
