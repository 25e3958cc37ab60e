//! Checks of the equations of motion against linear closed forms: the natural frequencies
//! at rest from the Jacobian of the right-hand side, and the growth rate of the free
//! whirl on cross-coupled bearings (eq 25) from its characteristic equation.

use super::{builtin, case_of, eigen, CheckRow};
use crate::case::{DriveProfile, ModelName};
use crate::model::{state, ModelKind, RotorSystem};
use crate::simulate::{self, MemorySink, RunControl};
use crate::units::{rad_s_to_rpm, rpm_to_rad_s};

/// -d(q'')/dq at rest (no drive torque, no speed), by central differences of the
/// right-hand side, on the free coordinates `free`. The equations are linear there, so the
/// differences are exact up to rounding.
fn stiffness_over_mass(sys: &RotorSystem, free: &[usize]) -> Vec<Vec<f64>> {
    let steps = [1e-6, 1e-6, 1e-7, 1e-7];
    let accel = |y: &[f64; state::LEN]| {
        let mut d = [0.0; state::LEN];
        ode::OdeSystem::rhs(sys, 0.0, y, &mut d);
        d
    };
    free.iter()
        .map(|&i| {
            free.iter()
                .map(|&j| {
                    let (mut up, mut down) = ([0.0; state::LEN], [0.0; state::LEN]);
                    up[j] = steps[j];
                    down[j] = -steps[j];
                    -(accel(&up)[4 + i] - accel(&down)[4 + i]) / (2.0 * steps[j])
                })
                .collect()
        })
        .collect()
}

/// The natural frequencies of the model linearised at rest, from its own right-hand side,
/// against omega_L = sqrt(k / (M + m_u)) and omega_T = sqrt(k_T / J_red).
///
/// The eigenvalues of A = -d(q'')/dq are omega^2. K = M A must come out symmetric (the
/// restoring forces at rest are conservative); its eigenproblem K v = omega^2 M v is then
/// the symmetric one, whose eigenvalues are those of A whatever M is used.
pub fn eigenfrequencies() -> Vec<CheckRow> {
    let mut rows = Vec::new();
    for name in ["fig5-lateral", "fig8-torsion-stiff"] {
        let mut f = builtin(name);
        f.drive.profile = DriveProfile::ConstantTorque;
        f.drive.torque_nm = Some(0.0);
        f.drive.initial_speed_rpm = 0.0;
        let case = case_of(&f);
        let sys = RotorSystem::new(case.eom.clone(), 3.0);
        let p = &case.eom.params;
        let free: Vec<usize> = match p.kind {
            ModelKind::Lateral => vec![0, 2, 3],
            ModelKind::LateralTorsional => vec![0, 1, 2, 3],
        };
        let a = stiffness_over_mass(&sys, &free);
        let m4 = case.eom.mass_matrix(0.0, 0.0);
        let m: Vec<Vec<f64>> = free
            .iter()
            .map(|&i| free.iter().map(|&j| m4[i][j]).collect())
            .collect();
        let n = free.len();
        let k: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| (0..n).map(|l| m[i][l] * a[l][j]).sum())
                    .collect()
            })
            .collect();
        let k_norm = k.iter().flatten().fold(0.0f64, |acc, v| acc.max(v.abs()));
        let asymmetry = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .map(|(i, j)| (k[i][j] - k[j][i]).abs())
            .fold(0.0, f64::max)
            / k_norm;
        rows.push(CheckRow::new(
            format!("{name}: stiffness M (-dq''/dq) at rest from the right-hand side, asymmetry"),
            "a symmetric (conservative) stiffness",
            1e-7,
            asymmetry,
        ));
        let k_sym: Vec<Vec<f64>> = (0..n)
            .map(|i| (0..n).map(|j| 0.5 * (k[i][j] + k[j][i])).collect())
            .collect();
        let omegas: Vec<f64> = eigen::generalized_eigenvalues(&k_sym, &m)
            .into_iter()
            .map(|l| l.max(0.0).sqrt())
            .collect();
        let w_l = p.lateral_natural_frequency_rad_s();
        // Ascending: the rigid rotation (0), then the two lateral modes, then torsion.
        for (idx, what) in [(1, "first lateral"), (2, "second lateral")] {
            rows.push(CheckRow::new(
                format!(
                    "{name}: {what} natural frequency at rest from the right-hand side ({:.4} rad/s), relative difference",
                    omegas[idx]
                ),
                format!("omega_L = sqrt(k / (M + m_u)) = {w_l:.4} rad/s"),
                1e-6,
                (omegas[idx] - w_l).abs() / w_l,
            ));
        }
        if p.kind == ModelKind::LateralTorsional {
            let w_t = p.torsional_natural_frequency_rad_s();
            rows.push(CheckRow::new(
                format!("{name}: torsional natural frequency at rest from the right-hand side ({:.4} rad/s), relative difference", omegas[3]),
                format!("omega_T = sqrt(k_T / J_red) = {w_t:.4} rad/s"),
                1e-6,
                (omegas[3] - w_t).abs() / w_t,
            ));
        }
        rows.push(CheckRow::new(
            format!("{name}: rigid-body rotation frequency at rest (rad/s)"),
            "0 (free rotation)",
            1e-3,
            omegas[0],
        ));
    }
    rows
}

/// A complex number (re, im), for the roots of the whirl's characteristic equation.
#[derive(Debug, Clone, Copy)]
struct Complex(f64, f64);

impl Complex {
    fn mul(self, o: Self) -> Self {
        Self(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn sqrt(self) -> Self {
        let r = self.0.hypot(self.1);
        let re = (0.5 * (r + self.0)).sqrt();
        let im = (0.5 * (r - self.0)).sqrt().copysign(self.1);
        Self(re, im)
    }
}

/// Speed (rad/s) at which eq (25)'s whirl loses stability:
/// Omega_th = sqrt(k / (m - 2 m_f)) / lambda (docs/conventions.md derives it).
pub fn cross_coupled_onset_rad_s(k: f64, m: f64, lambda: f64, fluid_mass_kg: f64) -> f64 {
    (k / (m - 2.0 * fluid_mass_kg)).sqrt() / lambda
}

/// The least stable root s of m s^2 + (c - i c_XY) s + (k - i k_XY) = 0, the characteristic
/// equation of z = X + i Y on eq (25)'s bearing at speed `omega_rad_s`.
fn whirl_root(
    m: f64,
    c: f64,
    k: f64,
    lambda: f64,
    fluid_mass_kg: f64,
    omega_rad_s: f64,
) -> (f64, f64) {
    let b = Complex(c, -2.0 * fluid_mass_kg * lambda * omega_rad_s);
    let k_c = Complex(k, -c * lambda * omega_rad_s);
    let b2 = b.mul(b);
    let disc = Complex(b2.0 - 4.0 * m * k_c.0, b2.1 - 4.0 * m * k_c.1).sqrt();
    let roots = [
        ((-b.0 + disc.0) / (2.0 * m), (-b.1 + disc.1) / (2.0 * m)),
        ((-b.0 - disc.0) / (2.0 * m), (-b.1 - disc.1) / (2.0 * m)),
    ];
    if roots[0].0 >= roots[1].0 {
        roots[0]
    } else {
        roots[1]
    }
}

/// The free whirl of the fig10 rotor (lateral model, no unbalance, speed prescribed) started
/// on its least stable eigenvector, so that R(t) = R0 exp(sigma t) exactly: the measured
/// sigma against the root of the characteristic equation, below, at and above the onset.
pub fn cross_coupled_growth_rates() -> Vec<CheckRow> {
    let base = {
        let mut f = builtin("fig10-cross-coupled");
        f.model = ModelName::Lateral;
        f.rotor.unbalance_mass_kg = 0.0;
        f.drive.profile = DriveProfile::PrescribedSpeed;
        f.drive.ramp_time_s = 0.0;
        f.solver.end_time_s = 1.0;
        f.solver.rtol = 1e-11;
        f
    };
    let case = case_of(&base);
    let p = &case.eom.params;
    let cc = match p.cross_coupling {
        Some(cc) => cc,
        None => panic!("fig10 has cross-coupled bearings"),
    };
    let (m, c, k) = (
        p.lateral_mass_kg(),
        p.lateral_damping_n_s_per_m,
        p.lateral_stiffness_n_per_m,
    );
    let onset = cross_coupled_onset_rad_s(k, m, cc.lambda, cc.fluid_mass_kg);
    let decay_scale = c / (2.0 * m);
    let mut rows = Vec::new();
    for (label, omega) in [
        ("10 000 rpm", rpm_to_rad_s(10_000.0)),
        ("the onset", onset),
        ("1.2 x the onset", 1.2 * onset),
    ] {
        let (sigma, nu) = whirl_root(m, c, k, cc.lambda, cc.fluid_mass_kg, omega);
        let mut f = base.clone();
        f.drive.target_speed_rpm = rad_s_to_rpm(omega);
        f.drive.initial_speed_rpm = f.drive.target_speed_rpm;
        let case = case_of(&f);
        let r0 = 1e-6;
        let mut y0 = RotorSystem::new(case.eom.clone(), 3.0).initial_state();
        y0[state::X] = r0;
        y0[state::X_DOT] = sigma * r0;
        y0[state::Y_DOT] = nu * r0;
        let mut sink = MemorySink::default();
        let control = RunControl {
            initial_state: Some(y0.to_vec()),
            ..RunControl::default()
        };
        let s = match simulate::run(&case, &mut sink, control) {
            Ok(r) => r.summary,
            Err(e) => panic!("memory sink cannot fail: {e}"),
        };
        let last = sink
            .samples()
            .last()
            .map_or((f64::NAN, f64::NAN), |r| (r.t_s, r.r_m));
        let measured = (last.1 / r0).ln() / last.0;
        rows.push(CheckRow::new(
            format!(
                "cross-coupled whirl at {label} ({:.1} rpm, {}): growth rate {measured:.6e} 1/s, difference / (c / 2m)",
                rad_s_to_rpm(omega),
                s.outcome
            ),
            format!(
                "root of m s^2 + (c - i c_XY) s + (k - i k_XY) = 0: sigma = {sigma:.6e} 1/s (onset {:.2} rpm)",
                rad_s_to_rpm(onset)
            ),
            1e-6,
            (measured - sigma).abs() / decay_scale,
        ));
    }
    rows
}
