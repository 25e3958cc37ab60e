//! The paper's 4-DOF rotor linearised about steady rotation theta = Omega t, psi = X = Y = 0.
//!
//! The unbalance enters as forcing only: the mass-matrix couplings of eq (11)-(17) between
//! the rotations and X, Y (of order m_u |e|, with sin and cos of theta) and Q_X, Q_Y are left
//! out of the matrices, whose coefficients would otherwise depend on theta. What remains is
//! constant at a speed:
//!
//! - rotations (theta, psi): M = [[J_M + J_D', J_D'], [J_D', J_D']], J_D' = J_D + m_u |e|^2,
//!   K_psipsi = k_T - m_u |e|^2 Omega^2 in the paper's formulation (its softening; k_T in the
//!   exact-rotation one), C_psipsi; theta has no stiffness (the free rotation, a rigid-body
//!   mode) and the drive and load torques are taken as independent of the state;
//! - lateral (X, Y): m = M + m_u, K = [[k, k_XY], [-k_XY, k]], C = [[c, C_XY], [-C_XY, c]]
//!   with eq (25)'s k_XY = c lambda Omega, C_XY = 2 m_f lambda Omega;
//! - no gyroscopic term (the Jeffcott disk does not tilt).
//!
//! Only the active DOFs are kept: theta is prescribed under a `prescribed-speed` drive, psi in
//! the lateral model. The rhs of [`crate::model::RotorSystem`] differentiated at that state
//! gives the same matrix ([`PaperLinear::state_matrix`], checked in the tests).

use super::system::LinearRotor;
use crate::model::{Dof, EquationsOfMotion, Formulation};
use faer::{c64, Mat};

/// The 4-DOF rotor linearised about steady rotation.
#[derive(Debug, Clone)]
pub struct PaperLinear {
    eom: EquationsOfMotion,
    /// The active coordinates, indices into [theta, psi, X, Y].
    active: Vec<Dof>,
}

impl PaperLinear {
    /// The linearisation of `eom`.
    pub fn new(eom: &EquationsOfMotion) -> Self {
        let on = eom.active_dofs();
        let active = [Dof::Theta, Dof::Psi, Dof::X, Dof::Y]
            .into_iter()
            .filter(|d| on[*d as usize])
            .collect();
        Self {
            eom: eom.clone(),
            active,
        }
    }

    /// The active coordinates, in order.
    pub fn active(&self) -> &[Dof] {
        &self.active
    }

    /// The equations linearised.
    pub fn equations(&self) -> &EquationsOfMotion {
        &self.eom
    }

    /// The full 4 x 4 (M, C, K) at speed `omega_rad_s` over [theta, psi, X, Y].
    fn full(&self, omega_rad_s: f64) -> [[[f64; 4]; 4]; 3] {
        let p = &self.eom.params;
        let e2 = p.eccentricity_sq();
        let j_dp = p.disk_inertia_kg_m2 + p.unbalance_mass_kg * e2;
        let ml = p.lateral_mass_kg();
        let mut m = [[0.0; 4]; 4];
        m[0][0] = p.motor_inertia_kg_m2 + j_dp;
        m[0][1] = j_dp;
        m[1][0] = j_dp;
        m[1][1] = j_dp;
        m[2][2] = ml;
        m[3][3] = ml;
        let (k_xy, c_xy) = match &p.cross_coupling {
            Some(cc) => (
                cc.stiffness_n_per_m(p.lateral_damping_n_s_per_m, omega_rad_s),
                cc.damping_n_s_per_m(omega_rad_s),
            ),
            None => (0.0, 0.0),
        };
        let (k, c) = (p.lateral_stiffness_n_per_m, p.lateral_damping_n_s_per_m);
        let mut kk = [[0.0; 4]; 4];
        kk[1][1] = match p.formulation {
            Formulation::Paper => {
                p.torsional_stiffness_nm_per_rad
                    - p.unbalance_mass_kg * e2 * omega_rad_s * omega_rad_s
            }
            Formulation::ExactRotation => p.torsional_stiffness_nm_per_rad,
        };
        kk[2][2] = k;
        kk[3][3] = k;
        kk[2][3] = k_xy;
        kk[3][2] = -k_xy;
        let mut cc = [[0.0; 4]; 4];
        cc[1][1] = p.torsional_damping_nm_s_per_rad;
        cc[2][2] = c;
        cc[3][3] = c;
        cc[2][3] = c_xy;
        cc[3][2] = -c_xy;
        [m, cc, kk]
    }

    fn restrict(&self, a: &[[f64; 4]; 4]) -> Mat<f64> {
        let n = self.active.len();
        Mat::from_fn(n, n, |i, j| {
            a[self.active[i] as usize][self.active[j] as usize]
        })
    }

    fn position(&self, d: Dof) -> Option<usize> {
        self.active.iter().position(|&a| a == d)
    }

    /// The first-order state matrix A = [[0, I], [-M^-1 K, -M^-1 C]] at `omega_rad_s` over
    /// (q, q') of the active coordinates: the Jacobian of the equations of motion at steady
    /// rotation without the unbalance's theta-dependent terms.
    pub fn state_matrix(&self, omega_rad_s: f64) -> Mat<f64> {
        use faer::linalg::solvers::Solve;
        let [m, c, k] = self.full(omega_rad_s);
        let (m, c, k) = (self.restrict(&m), self.restrict(&c), self.restrict(&k));
        let n = m.nrows();
        let llt = match m.llt(faer::Side::Lower) {
            Ok(l) => l,
            Err(_) => panic!("the 4-DOF mass matrix is positive definite"),
        };
        let (mk, mc) = (llt.solve(&k), llt.solve(&c));
        Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => f64::from(u8::from(j - n == i)),
            (false, true) => -mk[(i - n, j)],
            (false, false) => -mc[(i - n, j - n)],
        })
    }
}

impl LinearRotor for PaperLinear {
    fn dofs(&self) -> usize {
        self.active.len()
    }
    fn mass(&self) -> Mat<f64> {
        self.restrict(&self.full(0.0)[0])
    }
    fn gyroscopic(&self) -> Mat<f64> {
        Mat::zeros(self.active.len(), self.active.len())
    }
    fn stiffness(&self, omega_rad_s: f64) -> Mat<f64> {
        self.restrict(&self.full(omega_rad_s)[2])
    }
    fn damping(&self, omega_rad_s: f64) -> Mat<f64> {
        self.restrict(&self.full(omega_rad_s)[1])
    }
    fn is_torsional(&self, i: usize) -> bool {
        matches!(self.active[i], Dof::Theta | Dof::Psi)
    }
    fn stations(&self) -> Vec<(usize, usize)> {
        match (self.position(Dof::X), self.position(Dof::Y)) {
            (Some(x), Some(y)) => vec![(x, y)],
            _ => vec![],
        }
    }
    fn whirl_pairs(&self) -> Vec<(usize, usize, f64)> {
        self.stations()
            .into_iter()
            .map(|(x, y)| (x, y, 1.0))
            .collect()
    }
    fn unbalance_force(&self, omega_rad_s: f64) -> Vec<c64> {
        let p = &self.eom.params;
        let [ex, ey] = p.eccentricity_m;
        let a = c64::new(ex, ey) * (p.unbalance_mass_kg * omega_rad_s * omega_rad_s);
        let mut f = vec![c64::new(0.0, 0.0); self.active.len()];
        if let (Some(x), Some(y)) = (self.position(Dof::X), self.position(Dof::Y)) {
            f[x] = a;
            f[y] = c64::new(a.im, -a.re);
        }
        f
    }
    fn station_positions_m(&self) -> Vec<f64> {
        vec![0.0]
    }
}
