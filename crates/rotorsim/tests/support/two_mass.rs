//! Checks shared by the moving-stator tests: the two-mass chain's closed form, the period of a
//! sampled oscillation, and the energy audit's residual against the vibration scale.

#![allow(dead_code)]

use rotorsim::simulate::RunResult;

/// The chain ground -k1- m1 -k_c- m2 -k2- ground: M v'' + K v = 0 with M = diag(m1, m2),
/// K = [[k1 + k_c, -k_c], [-k_c, k_c + k2]]. det(K - w^2 M) = 0 gives
/// w^2 = (a + b -+ sqrt((a - b)^2 + 4 k_c^2 / (m1 m2))) / 2, a = (k1 + k_c) / m1,
/// b = (k_c + k2) / m2, each with the mode v = (1, (k1 + k_c - w^2 m1) / k_c).
/// Returns [(w^2, v_2)] for the two modes, lower first.
pub fn two_mass_modes(k1: f64, k_c: f64, k2: f64, m1: f64, m2: f64) -> [(f64, f64); 2] {
    let (a, b) = ((k1 + k_c) / m1, (k_c + k2) / m2);
    let root = ((a - b).powi(2) + 4.0 * k_c * k_c / (m1 * m2)).sqrt();
    [(a + b - root) / 2.0, (a + b + root) / 2.0].map(|w2| (w2, (k1 + k_c - w2 * m1) / k_c))
}

/// The mean period of `v(t)` from its rising zero crossings (linearly interpolated).
pub fn period(t: &[f64], v: &[f64]) -> f64 {
    let rising: Vec<f64> = (1..v.len())
        .filter(|&i| v[i - 1] < 0.0 && v[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]))
        .collect();
    assert!(rising.len() > 10, "{} crossings", rising.len());
    (rising[rising.len() - 1] - rising[0]) / (rising.len() - 1) as f64
}

/// The largest |x_s - v2 x| over the samples: how far the second mass is off the mode shape.
pub fn off_mode_shape(x: &[f64], xs: &[f64], xs_eq: f64, v2: f64) -> f64 {
    x.iter()
        .zip(xs)
        .map(|(xr, s)| (s - xs_eq - v2 * xr).abs())
        .fold(0.0, f64::max)
}

/// The run's energy residual is below `tol` of its vibration scale.
pub fn assert_audit_closes(r: &RunResult, tol: f64, what: &str) {
    let e = &r.summary.energy;
    assert!(
        e.residual_j.abs() < tol * e.vibration_scale_j,
        "{what}: residual {:e} J of {:e} J (tolerance {tol:e} of it)",
        e.residual_j,
        e.vibration_scale_j
    );
}
