//! The equations of motion: mass matrix properties and the residual of eq (10).

use ode::OdeSystem;
use rotorsim::case::{paper_case, Case};
use rotorsim::model::{state, Formulation, RotorSystem};

/// A small deterministic generator (xorshift), so that the "random" states are reproducible.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn system(case_name: &str, formulation: Formulation) -> RotorSystem {
    let file = paper_case(case_name).expect("built-in case");
    let mut case = Case::from_file(&file, "test").expect("valid");
    case.eom.params.formulation = formulation;
    // A heavy unbalance so that the coupling terms are not negligible.
    case.eom.params.unbalance_mass_kg = 0.5;
    case.eom.params.eccentricity_m = [0.12, 0.05];
    {
        let mut s = RotorSystem::new(case.eom, 3.0);
        s.contact_closed = true;
        s
    }
}

fn random_state(rng: &mut Rng) -> [f64; state::LEN] {
    let mut y = [0.0; state::LEN];
    y[state::THETA] = rng.uniform(-50.0, 50.0);
    y[state::PSI] = rng.uniform(-0.3, 0.3);
    y[state::X] = rng.uniform(-3e-5, 3e-5);
    y[state::Y] = rng.uniform(-3e-5, 3e-5);
    y[state::THETA_DOT] = rng.uniform(0.0, 1100.0);
    y[state::PSI_DOT] = rng.uniform(-5.0, 5.0);
    y[state::X_DOT] = rng.uniform(-0.02, 0.02);
    y[state::Y_DOT] = rng.uniform(-0.02, 0.02);
    y
}

#[test]
fn mass_matrix_is_symmetric_positive_definite_over_random_states() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for formulation in [Formulation::Paper, Formulation::ExactRotation] {
        let sys = system("fig9-torsion-stiff-rub", formulation);
        for _ in 0..1000 {
            let y = random_state(&mut rng);
            let m = sys.eom.mass_matrix(y[state::THETA], y[state::PSI]);
            for i in 0..4 {
                for j in 0..4 {
                    assert!((m[i][j] - m[j][i]).abs() <= 1e-15 * m[i][i].abs().max(1.0));
                }
            }
            // Positive definite: every leading principal minor is positive (Sylvester).
            let minors = leading_minors(&m);
            assert!(
                minors.iter().all(|&d| d > 0.0),
                "{formulation:?}: minors {minors:?}"
            );
        }
    }
}

fn leading_minors(m: &[[f64; 4]; 4]) -> [f64; 4] {
    let mut out = [0.0; 4];
    for n in 1..=4 {
        // Gaussian elimination without pivoting on the n x n block (SPD needs none).
        let mut a = *m;
        let mut det = 1.0;
        for k in 0..n {
            det *= a[k][k];
            for i in (k + 1)..n {
                let f = a[i][k] / a[k][k];
                for j in k..n {
                    a[i][j] -= f * a[k][j];
                }
            }
        }
        out[n - 1] = det;
    }
    out
}

/// Eq (10) written term by term from the paper's printed entries (11)-(21) and (24), with no
/// use of the library's mass matrix or force vector: M q'' + C q' + K q + Q - F.
fn eq10_residual(sys: &RotorSystem, t: f64, y: &[f64], qdd: &[f64]) -> [f64; 4] {
    let p = &sys.eom.params;
    let (th, ps, x, yy) = (y[0], y[1], y[2], y[3]);
    let (thd, psd, xd, yd) = (y[4], y[5], y[6], y[7]);
    let (m_u, [ex, ey]) = (p.unbalance_mass_kg, p.eccentricity_m);
    let e2 = ex * ex + ey * ey;
    let (s, c) = th.sin_cos();
    let m_tt = p.motor_inertia_kg_m2 + p.disk_inertia_kg_m2 + m_u * e2 * (1.0 + ps * ps);
    let m_tp = p.disk_inertia_kg_m2 + m_u * e2;
    let m_tx = -m_u * ((ex - ps * ey) * s + (ex * ps + ey) * c);
    let m_ty = m_u * ((ex - ps * ey) * c - (ex * ps + ey) * s);
    let m_px = -m_u * (ex * s + ey * c);
    let m_py = m_u * (ex * c - ey * s);
    let m_xx = p.disk_mass_kg + m_u;
    let k_pp = p.torsional_stiffness_nm_per_rad - m_u * e2 * thd * thd;
    let q_t = 2.0 * m_u * e2 * ps * psd * thd;
    let q_x = 2.0 * m_u * thd * psd * (ey * s - ex * c)
        - m_u * thd * thd * ((ex - ps * ey) * c - (ex * ps + ey) * s);
    let q_y = -2.0 * m_u * thd * psd * (ex * s + ey * c)
        - m_u * thd * thd * ((ex - ps * ey) * s + (ex * ps + ey) * c);
    let cc = p.cross_coupling.expect("cross-coupled case");
    let d = p.lateral_damping_n_s_per_m;
    let (k_xy, c_xy) = (
        d * cc.lambda * thd,
        2.0 * cc.fluid_mass_kg * cc.lambda * thd,
    );
    let st = p.stator.expect("rub case");
    let r = x.hypot(yy);
    let fs = st.stiffness_n_per_m * (r - st.clearance_m) / r;
    let mu = st.friction_coefficient;
    let (f_x, f_y) = (fs * (-x + mu * yy), fs * (-mu * x - yy));
    let t_f = -p.disk_radius_m * mu * st.stiffness_n_per_m * (r - st.clearance_m);
    let t_m = sys
        .eom
        .drive
        .motor_torque_nm(drive_input(t, y), sys.drive_phase)
        .expect("torque drive");
    let k = p.lateral_stiffness_n_per_m;
    [
        m_tt * qdd[0] + m_tp * qdd[1] + m_tx * qdd[2] + m_ty * qdd[3] + q_t - (t_m + t_f),
        m_tp * qdd[0]
            + m_tp * qdd[1]
            + m_px * qdd[2]
            + m_py * qdd[3]
            + p.torsional_damping_nm_s_per_rad * psd
            + k_pp * ps
            - t_f,
        m_tx * qdd[0]
            + m_px * qdd[1]
            + m_xx * qdd[2]
            + d * xd
            + c_xy * yd
            + k * x
            + k_xy * yy
            + q_x
            - f_x,
        m_ty * qdd[0] + m_py * qdd[1] + m_xx * qdd[3] - c_xy * xd + d * yd - k_xy * x
            + k * yy
            + q_y
            - f_y,
    ]
}

#[test]
fn state_derivative_satisfies_eq10_term_by_term() {
    let mut rng = Rng(12345);
    let sys = system("fig11-cross-coupled-rub", Formulation::Paper);
    let mut d = [0.0; state::LEN];
    for _ in 0..1000 {
        let y = random_state(&mut rng);
        let t = rng.uniform(0.0, 19.0);
        sys.rhs(t, &y, &mut d);
        let res = eq10_residual(&sys, t, &y, &d[4..8]);
        // Scale: the largest force or torque term in each row.
        let f = sys.forces(t, &y);
        let scale = [
            sys.eom
                .drive
                .motor_torque_nm(drive_input(t, &y), sys.drive_phase)
                .unwrap_or(1.0)
                .abs()
                + f.contact.friction_torque_nm.abs()
                + 1.0,
            sys.eom.params.torsional_stiffness_nm_per_rad * y[state::PSI].abs() + 1.0,
            f.contact.normal_n.abs() + 5e5 * 3e-5 + 0.5 * 0.13 * 1100.0f64.powi(2),
            f.contact.normal_n.abs() + 5e5 * 3e-5 + 0.5 * 0.13 * 1100.0f64.powi(2),
        ];
        for i in 0..4 {
            assert!(
                res[i].abs() < 1e-12 * scale[i],
                "row {i}: residual {} (scale {})",
                res[i],
                scale[i]
            );
        }
        assert!(
            (d[state::THETA] - y[state::THETA_DOT]).abs() <= 0.0,
            "theta' is the speed"
        );
    }
}

/// What the drive sees at (t, y): the rotor angle and speed.
fn drive_input(t: f64, y: &[f64]) -> rotorsim::model::DriveInput {
    rotorsim::model::DriveInput {
        t_s: t,
        angle_rad: y[state::THETA],
        speed_rad_s: y[state::THETA_DOT],
    }
}
