//! The default modal reduction of the finite-element transient on a rotor with cross-coupled
//! bearings (docs/fe_transient.md, "Feedback of the dropped modes"): the steady orbit of a run
//! at a constant prescribed speed against the linear unbalance response of the full model
//! (itself matched to ROSS), and the error estimate a run reports against that difference.

use super::CheckRow;
use crate::case::{parse_fe_case_text, FeCase, FeRun};
use crate::fe::transient::{estimate_reduction_error, FeTransient, DEFAULT_REDUCTION_TOLERANCE};
use crate::fe::{dof, BearingLaw, FeRotor};
use crate::linear::response_at;
use crate::model::{Drive, SpeedProfile};
use crate::simulate::{run_model, MemorySink, RunControl};
use crate::units::rpm_to_rad_s;

const TWO_DISK: &str = include_str!("../../../../examples/rotors/two-disk.toml");

/// The speed (rpm), the run's length and the window at its end compared (s), and the nodes.
const RPM: f64 = 3000.0;
const END_TIME_S: f64 = 2.0;
const WINDOW_S: f64 = 0.2;
const NODES: [usize; 3] = [2, 4, 8];

/// The two-disk example at the case file's reduction, its bearings' damping raised tenfold
/// (so that the start transient dies within a second) and cross-coupled, kxy = -kyx = 0.2 kxx,
/// run at a constant prescribed 3000 rpm.
fn cross_coupled_run() -> Result<FeRun, String> {
    let mut case = parse_fe_case_text(TWO_DISK, "two-disk.toml")
        .and_then(|cf| FeCase::from_file(&cf, "two-disk.toml"))
        .map_err(|e| e.to_string())?;
    for b in &mut case.rotor.bearings {
        if let BearingLaw::Constant(c) = &mut b.law {
            c.cxx *= 10.0;
            c.cyy *= 10.0;
            c.kxy = 0.2 * c.kxx;
            c.kyx = -0.2 * c.kxx;
        }
    }
    let mut run = FeRun::from_case(&case).map_err(|e| e.to_string())?;
    let w = rpm_to_rad_s(RPM);
    run.spec.rotor = case.rotor.clone();
    run.spec.probe_nodes = NODES.to_vec();
    run.spec.stators.clear();
    run.spec.load = None;
    run.spec.drive = Drive::PrescribedSpeed {
        profile: SpeedProfile::Ramp {
            initial_rad_s: w,
            target_rad_s: w,
            ramp_time_s: 0.0,
        },
    };
    run.settings.end_time_s = END_TIME_S;
    run.settings.output_step_s = 1e-3;
    run.settings.options.rtol = 1e-10;
    Ok(run)
}

/// The worst difference over the window between the run's orbit at each node and the full
/// model's steady response, relative to that node's amplitude.
fn steady_orbit_error(run: &mut FeRun) -> Result<f64, String> {
    let mut model: FeTransient = run.model().map_err(|e| e.to_string())?;
    let mut sink = MemorySink::default();
    let result = run_model(&mut model, &run.settings, &mut sink, RunControl::default())
        .map_err(|e| e.to_string())?;
    if result.summary.outcome != "completed" {
        return Err(format!("the run ended {}", result.summary.outcome));
    }
    let w = rpm_to_rad_s(RPM);
    let q = response_at(&FeRotor::new(run.spec.rotor.clone()), w).map_err(|e| e.to_string())?;
    let column = |name: String| {
        sink.column(&name)
            .ok_or_else(|| format!("no column {name}"))
    };
    let t = column("t_s".into())?;
    let mut worst: f64 = 0.0;
    for node in NODES {
        let (qx, qy) = (q[dof::index(node, dof::X)], q[dof::index(node, dof::Y)]);
        let (xs, ys) = (
            column(format!("x_node{node}_m"))?,
            column(format!("y_node{node}_m"))?,
        );
        let mut diff: f64 = 0.0;
        for (k, &tk) in t.iter().enumerate() {
            if tk < END_TIME_S - WINDOW_S {
                continue;
            }
            let (c, s) = ((w * tk).cos(), (w * tk).sin());
            let xl = qx.re * c - qx.im * s;
            let yl = qy.re * c - qy.im * s;
            diff = diff.max((xs[k] - xl).abs().max((ys[k] - yl).abs()));
        }
        worst = worst.max(diff / qx.norm().max(qy.norm()));
    }
    Ok(worst)
}

/// Two rows: the default reduction's steady orbit against the full model's response (within
/// the 1e-4 a run's estimate is checked against; measured 1.45e-5, 1.1e-3 without the dropped
/// modes' feedback), and the run's estimate within 3x of that measured error.
pub fn rows() -> Vec<CheckRow> {
    let outcome = cross_coupled_run().and_then(|mut run| {
        let measured = steady_orbit_error(&mut run)?;
        let estimate =
            estimate_reduction_error(&run.spec, &[rpm_to_rad_s(RPM)], run.reduction_tolerance)?;
        Ok((measured, estimate.relative_error))
    });
    let (measured, estimate) = outcome.unwrap_or((f64::NAN, f64::NAN));
    vec![
        CheckRow::new(
            "FE two-disk, cross-coupled bearings (kxy = -kyx = 0.2 kxx), default reduction: \
             steady orbit at 3000 rpm, worst of nodes 2, 4, 8 relative to the amplitude",
            "linear unbalance response of the full model (K - w^2 M + i w (C + w G)) Q = F",
            DEFAULT_REDUCTION_TOLERANCE,
            measured,
        ),
        CheckRow::new(
            "FE two-disk, cross-coupled: the run's reduction error estimate over the measured \
             error, |log10 ratio|",
            "the steady orbit's measured error (row above), within 3x",
            3f64.log10(),
            (estimate / measured).log10().abs(),
        ),
    ]
}
