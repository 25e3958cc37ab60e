//! An estimate of the modal reduction's error that a run reports (docs/fe_transient.md,
//! "The reduction's error estimate"): the reduced model's steady unbalance response at the
//! probes against the full model's, over the speeds the run passed through.
//!
//! The reduced model is the run's own equations (basis, static correction, feedback) under a
//! prescribed constant speed, without stators or load torque. Its right-hand side is affine
//! in the kept coordinates (eta, eta') at a fixed rotor angle, and its unbalance forcing is
//! harmonic in the angle, so its steady state at speed w solves (i w I - A) Z = b - i c,
//! A the Jacobian by central differences (exact for the affine part; the bilinear terms of
//! the node spins vanish at eta' = 0), b and c the right-hand side at rest at the angles 0
//! and pi/2. The probes' positions are affine in the state in the same way. The full model's
//! response is `linear::response_at` (matched to ROSS). What differs besides the reduction is
//! of first order in the unbalance u (its mass coupling and the angle's torsional share,
//! which the full model's linear response leaves out): 1e-6 on the rotors of the tests.

use super::{FeTransient, TransientError, TransientSpec};
use crate::fe::{dof, FeRotor, RotorDescription};
use crate::interface::Model;
use crate::linear::response_at;
use crate::model::{Drive, SpeedProfile};
use faer::{c64, Mat};
use ode::OdeSystem;
use serde::Serialize;

/// The default tolerance a run's estimate is checked against (`solver.reduction_tolerance`).
pub const DEFAULT_REDUCTION_TOLERANCE: f64 = 1e-4;

/// The reduction's estimated error.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReductionError {
    /// The largest difference between the reduced and the full model's steady unbalance
    /// response at a probe over the speeds checked, relative to that probe's largest
    /// amplitude over them (-): the worst probe's.
    pub relative_error: f64,
    /// That probe's name.
    pub probe: String,
    /// The speed of that probe's largest difference (rpm).
    pub speed_rpm: f64,
    /// The speeds checked (rpm), increasing.
    pub speeds_rpm: Vec<f64>,
    /// The tolerance it was checked against (-).
    pub tolerance: f64,
    /// Whether the estimate exceeds it.
    pub exceeds_tolerance: bool,
}

/// The linear model of `spec` the estimate solves: the same rotor and reduction under a
/// prescribed constant speed, without stators or load, recording the nodes `spec` records.
pub fn linear_model(spec: &TransientSpec) -> Result<FeTransient, TransientError> {
    let mut linear = spec.clone();
    linear.probe_nodes = spec.resolved_probe_nodes();
    linear.stators.clear();
    linear.load = None;
    linear.drive = Drive::PrescribedSpeed {
        profile: SpeedProfile::Ramp {
            initial_rad_s: 1.0,
            target_rad_s: 1.0,
            ramp_time_s: 0.0,
        },
    };
    FeTransient::new(linear)
}

/// The estimate for `spec` at `speeds_rad_s` (each > 0), checked against `tolerance`.
pub fn estimate(
    spec: &TransientSpec,
    speeds_rad_s: &[f64],
    tolerance: f64,
) -> Result<ReductionError, String> {
    if spec.rotor.force_elements().any(|e| !e.is_linear()) {
        return Err("the rotor has nonlinear force elements (a fluid film), which the linear estimate would see linearised about the centre, not about the run's equilibrium: compare a run with solver.reduction = \"none\"".into());
    }
    let model = linear_model(spec).map_err(|e| e.to_string())?;
    reduction_error(&model, &spec.rotor, speeds_rad_s, tolerance)
}

/// The estimate of `model` (made by [`linear_model`] from `rotor`, perhaps changed after) at
/// `speeds_rad_s` (each > 0), checked against `tolerance`; zero for the full order.
pub fn reduction_error(
    model: &FeTransient,
    rotor: &RotorDescription,
    speeds_rad_s: &[f64],
    tolerance: f64,
) -> Result<ReductionError, String> {
    if !matches!(model.drive, Drive::PrescribedSpeed { .. }) || !model.fe_stators.is_empty() {
        return Err("the estimate needs the linear model (linear_model)".into());
    }
    let full = FeRotor::new(rotor.clone());
    let nodes: Vec<usize> = model.probe_sites.iter().map(|s| s.node).collect();
    let (mut diff, mut amp) = (vec![0.0_f64; nodes.len()], vec![0.0_f64; nodes.len()]);
    let mut at_speed = vec![0.0; nodes.len()];
    for &w in speeds_rad_s {
        if !(w.is_finite() && w > 0.0) {
            return Err(format!("speed {w} rad/s: must be finite and > 0"));
        }
        let q = response_at(&full, w).map_err(|e| e.to_string())?;
        let reduced = if model.basis.m == model.basis.nq() {
            None
        } else {
            Some(steady_response(model, w)?)
        };
        for (p, &node) in nodes.iter().enumerate() {
            let qx = q[dof::index(node, dof::X)];
            let qy = q[dof::index(node, dof::Y)];
            amp[p] = amp[p].max(qx.norm().max(qy.norm()));
            if let Some(r) = &reduced {
                let d = (r[p].0 - qx).norm().max((r[p].1 - qy).norm());
                if d > diff[p] {
                    diff[p] = d;
                    at_speed[p] = w;
                }
            }
        }
    }
    let mut worst = (0.0, 0);
    for p in 0..nodes.len() {
        let e = if amp[p] > 0.0 { diff[p] / amp[p] } else { 0.0 };
        if e > worst.0 {
            worst = (e, p);
        }
    }
    let (relative_error, p) = worst;
    Ok(ReductionError {
        relative_error,
        probe: model.probes()[p].label.clone(),
        speed_rpm: crate::units::rad_s_to_rpm(at_speed[p]),
        speeds_rpm: speeds_rad_s
            .iter()
            .map(|&w| crate::units::rad_s_to_rpm(w))
            .collect(),
        tolerance,
        exceeds_tolerance: relative_error > tolerance,
    })
}

/// The reduced model's steady response at speed `w`: per probe its complex x and y
/// amplitudes (x(t) = Re(X e^{i w t}), the rotor angle w t).
fn steady_response(model: &FeTransient, w: f64) -> Result<Vec<(c64, c64)>, String> {
    let m = model.basis.m;
    let n = 2 * m;
    let mut y0 = vec![0.0; model.dimension()];
    y0[m + 1] = w;
    // The state's kept coordinates: eta at 1..=m, eta' at m + 2..2m + 2.
    let index = |k: usize| if k < m { 1 + k } else { m + 2 + (k - m) };
    let mut d = vec![0.0; y0.len()];
    let mut rates = |y: &[f64]| -> Vec<f64> {
        model.rhs(0.0, y, &mut d);
        (0..n).map(|k| d[index(k)]).collect()
    };
    let probes = |y: &[f64]| -> Vec<(f64, f64)> {
        (0..model.probe_sites.len())
            .map(|p| {
                let s = model.probe(y, p);
                (s.x_m, s.y_m)
            })
            .collect()
    };
    // The forcing at the angles 0 and pi/2.
    let mut y90 = y0.clone();
    y90[0] = std::f64::consts::FRAC_PI_2;
    let (b, c) = (rates(&y0), rates(&y90));
    let (pb, pc) = (probes(&y0), probes(&y90));
    // The Jacobians of the rates and the probes' positions, by central differences.
    let h = 1e-7;
    let mut a = Mat::<c64>::zeros(n, n);
    let mut dp = vec![vec![(0.0, 0.0); n]; pb.len()];
    for k in 0..n {
        let (mut up, mut down) = (y0.clone(), y0.clone());
        up[index(k)] += h;
        down[index(k)] -= h;
        let (fu, fd) = (rates(&up), rates(&down));
        for i in 0..n {
            let jik = (fu[i] - fd[i]) / (2.0 * h);
            let diag = if i == k {
                c64::new(0.0, w)
            } else {
                c64::new(0.0, 0.0)
            };
            a[(i, k)] = diag - c64::new(jik, 0.0);
        }
        let (pu, pd) = (probes(&up), probes(&down));
        for (p, dpp) in dp.iter_mut().enumerate() {
            dpp[k] = (
                (pu[p].0 - pd[p].0) / (2.0 * h),
                (pu[p].1 - pd[p].1) / (2.0 * h),
            );
        }
    }
    let rhs = Mat::<c64>::from_fn(n, 1, |i, _| c64::new(b[i], -c[i]));
    let z = {
        use faer::linalg::solvers::Solve;
        a.partial_piv_lu().solve(&rhs)
    };
    let z: Vec<c64> = (0..n).map(|i| z[(i, 0)]).collect();
    if z.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
        return Err(format!(
            "the reduced model has no steady response at {w} rad/s"
        ));
    }
    Ok((0..pb.len())
        .map(|p| {
            let mut x = c64::new(pb[p].0, -pc[p].0);
            let mut y = c64::new(pb[p].1, -pc[p].1);
            for k in 0..n {
                x += z[k] * dp[p][k].0;
                y += z[k] * dp[p][k].1;
            }
            (x, y)
        })
        .collect())
}
