//! Eq (10)-(21): mass matrix, speed-dependent torsional stiffness, nonlinear inertial vector,
//! generalised forces, and their solution for the accelerations.

use super::drive::{Drive, DriveInput, DrivePhase, InitialOrbit, LoadTorque};
use super::parameters::{ModelKind, RotorParameters};
use super::rub::{ContactForce, ContactKinematics};

/// How the torsional rotation of the unbalance is written (erratum 6 of CONVENTIONS.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// The paper's linearised A(psi) of eq (4), with the "softening" k_T - m_u e^2 theta'^2,
    /// Q_theta and the (1 + psi^2) in m_thetatheta. The default.
    #[default]
    Paper,
    /// An exact rotation A(theta + psi): the softening and Q_theta vanish and the unbalance
    /// force carries (theta' + psi')^2.
    ExactRotation,
}

/// Index of each generalised coordinate in `q = [theta, psi, X, Y]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    /// Rigid-body rotation theta (rad).
    Theta = 0,
    /// Torsional deformation psi (rad).
    Psi = 1,
    /// Lateral deflection X (m).
    X = 2,
    /// Lateral deflection Y (m).
    Y = 3,
}

/// The forces that act at one instant, besides the accelerations they produce.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GeneralizedForces {
    /// Accelerations q'' = [theta'', psi'', X'', Y''].
    pub accelerations: [f64; 4],
    /// Motor torque (N m): the drive's, or for a prescribed rotation the torque it takes.
    pub motor_torque_nm: f64,
    /// Load torque (N m), opposing positive rotation; 0 without a load.
    pub load_torque_nm: f64,
    /// Rub contact forces (zero when the contact is open).
    pub contact: ContactForce,
    /// Cross-coupled stiffness k_XY = -k_YX (N/m) at this speed.
    pub cross_stiffness_n_per_m: f64,
    /// The full Tam model's fluid stiffness m_f lambda^2 Omega^2 (N/m), which softens both
    /// lateral rows; 0 otherwise.
    pub fluid_stiffness_n_per_m: f64,
}

/// The terms of the equations that no state changes, formed once per system instead of at
/// every evaluation ([`EquationsOfMotion::invariants`]), and whether the case uses none of
/// the optional forces, so that their branches and zero terms drop out of the right-hand
/// side at compile time. Each is formed by the expression the evaluation used to write out,
/// so the accelerations are the same to the bit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Invariants {
    /// The paper's formulation, isotropic supports, no cross coupling, no gravity, no side
    /// load and no load torque.
    pub(crate) plain: bool,
    /// Which of theta and psi are degrees of freedom ([`EquationsOfMotion::active_dofs`]).
    theta_free: bool,
    psi_free: bool,
    /// m_u e^2 (kg m^2) and 2 m_u e^2.
    mu_e2: f64,
    two_mu_e2: f64,
    /// 2 m_u (kg).
    two_mu: f64,
    /// J_M + J_D and J_D + m_u e^2 (kg m^2).
    j_md: f64,
    j_dp: f64,
    /// The lateral rows' mass and its inverse (kg, 1/kg).
    m_l: f64,
    inv_ml: f64,
}

/// The equations of motion of one rotor with one drive.
#[derive(Debug, Clone, PartialEq)]
pub struct EquationsOfMotion {
    /// Physical parameters.
    pub params: RotorParameters,
    /// The drive.
    pub drive: Drive,
    /// A load torque on the rotor (on the theta row, like the motor's), if any.
    pub load: Option<LoadTorque>,
    /// Where the lateral motion starts.
    pub initial_orbit: InitialOrbit,
}

impl EquationsOfMotion {
    /// Which coordinates are degrees of freedom (the others are prescribed).
    #[inline]
    pub fn active_dofs(&self) -> [bool; 4] {
        [
            !matches!(self.drive, Drive::PrescribedSpeed { .. }),
            self.params.kind == ModelKind::LateralTorsional,
            true,
            true,
        ]
    }

    /// The terms no state changes (see [`Invariants`]).
    pub fn invariants(&self) -> Invariants {
        let p = &self.params;
        let mu_ = p.unbalance_mass_kg;
        let mu_e2 = mu_ * p.eccentricity_sq();
        let [theta_free, psi_free, _, _] = self.active_dofs();
        let m_l = p.lateral_rows_mass_kg();
        Invariants {
            plain: p.formulation == Formulation::Paper
                && p.supports.is_none()
                && p.cross_coupling.is_none()
                && p.gravity_m_s2.is_none()
                && p.side_load_n.is_none()
                && self.load.is_none(),
            theta_free,
            psi_free,
            mu_e2,
            two_mu_e2: 2.0 * mu_ * p.eccentricity_sq(),
            two_mu: 2.0 * mu_,
            j_md: p.motor_inertia_kg_m2 + p.disk_inertia_kg_m2,
            j_dp: p.disk_inertia_kg_m2 + mu_e2,
            m_l,
            inv_ml: 1.0 / m_l,
        }
    }

    /// Mass matrix M(q) of eq (11)-(17) (or its exact-rotation counterpart), symmetric.
    pub fn mass_matrix(&self, theta: f64, psi: f64) -> [[f64; 4]; 4] {
        self.mass_matrix_of(&self.invariants(), theta, psi)
    }

    /// [`Self::mass_matrix`] with the invariants formed once by the caller (`inv` must be
    /// `self.invariants()`).
    #[inline]
    pub(crate) fn mass_matrix_of(&self, inv: &Invariants, theta: f64, psi: f64) -> [[f64; 4]; 4] {
        let sc = super::trig::sin_cos(self.unbalance_angle(theta, psi));
        self.mass_matrix_with(inv, psi, sc)
    }

    /// The angle whose sine and cosine place the unbalance: theta for the paper's
    /// formulation, theta + psi for the exact rotation.
    #[inline]
    fn unbalance_angle(&self, theta: f64, psi: f64) -> f64 {
        match self.params.formulation {
            Formulation::Paper => theta,
            Formulation::ExactRotation => theta + psi,
        }
    }

    /// Mass matrix from psi and the sine and cosine of [`Self::unbalance_angle`].
    #[inline(always)]
    fn mass_matrix_with(&self, inv: &Invariants, psi: f64, (s, c): (f64, f64)) -> [[f64; 4]; 4] {
        let p = &self.params;
        let mu_ = p.unbalance_mass_kg;
        let [ex, ey] = p.eccentricity_m;
        let j_dp = inv.j_dp;
        let (m_tt, m_tx, m_ty, m_px, m_py) = match p.formulation {
            Formulation::Paper => {
                let a = ex - psi * ey;
                let b = ex * psi + ey;
                (
                    inv.j_md + inv.mu_e2 * (1.0 + psi * psi),
                    -mu_ * (a * s + b * c),
                    mu_ * (a * c - b * s),
                    -mu_ * (ex * s + ey * c),
                    mu_ * (ex * c - ey * s),
                )
            }
            Formulation::ExactRotation => {
                let mx = -mu_ * (ex * s + ey * c);
                let my = mu_ * (ex * c - ey * s);
                (p.motor_inertia_kg_m2 + j_dp, mx, my, mx, my)
            }
        };
        let m_l = inv.m_l;
        [
            [m_tt, j_dp, m_tx, m_ty],
            [j_dp, j_dp, m_px, m_py],
            [m_tx, m_px, m_l, 0.0],
            [m_ty, m_py, 0.0, m_l],
        ]
    }

    /// Kinetic energy 0.5 q'^T M(q) q' (eq 8) (J).
    pub fn kinetic_energy_j(&self, q: &[f64; 4], qd: &[f64; 4]) -> f64 {
        let m = self.mass_matrix(q[0], q[1]);
        let mut t = 0.0;
        for i in 0..4 {
            for j in 0..4 {
                t += qd[i] * m[i][j] * qd[j];
            }
        }
        0.5 * t
    }

    /// Shaft strain energy of eq (9) (J), with anisotropic supports 0.5 (k_XX X^2 + k_YY Y^2)
    /// for the lateral part.
    pub fn strain_energy_j(&self, q: &[f64; 4]) -> f64 {
        let p = &self.params;
        let lateral = match &p.supports {
            None => 0.5 * p.lateral_stiffness_n_per_m * (q[2] * q[2] + q[3] * q[3]),
            Some(s) => 0.5 * (s.kxx_n_per_m * q[2] * q[2] + s.kyy_n_per_m * q[3] * q[3]),
        };
        lateral + 0.5 * p.torsional_stiffness_nm_per_rad * q[1] * q[1]
    }

    /// Potential of the external loads (J): gravity g along -Y on the disk and the
    /// unbalance, g ((M + m_u) Y + m_u y_e) with y_e the unbalance's Y in the disk frame
    /// rotated (eq 2 with erratum 1), minus the side load's F . (X, Y). 0 without either.
    pub fn external_potential_j(&self, q: &[f64; 4]) -> f64 {
        let p = &self.params;
        let mut v = 0.0;
        if let Some(g) = p.gravity_m_s2 {
            let (s, c) = super::trig::sin_cos(self.unbalance_angle(q[0], q[1]));
            let [ex, ey] = p.eccentricity_m;
            let y_e = match p.formulation {
                // A(theta) A(psi) e with the linearised A(psi): (a, b) = (ex - psi ey, ex psi + ey).
                Formulation::Paper => (ex - q[1] * ey) * s + (ex * q[1] + ey) * c,
                Formulation::ExactRotation => ex * s + ey * c,
            };
            v += g * (p.lateral_mass_kg() * q[3] + p.unbalance_mass_kg * y_e);
        }
        if let Some([fx, fy]) = p.side_load_n {
            v -= fx * q[2] + fy * q[3];
        }
        v
    }

    /// Right-hand side of eq (10) without the inertia term: F - C q' - K q - Q, for the
    /// contact forces `contact` and motor torque `motor` (0 for a prescribed rotation).
    pub fn force_vector(
        &self,
        q: &[f64; 4],
        qd: &[f64; 4],
        motor_torque_nm: f64,
        contact: &ContactForce,
    ) -> ([f64; 4], f64) {
        let sc = super::trig::sin_cos(self.unbalance_angle(q[0], q[1]));
        let inv = self.invariants();
        let (b, k_xy, _) = if inv.plain {
            self.force_vector_with::<true>(&inv, q, qd, motor_torque_nm, contact, sc)
        } else {
            self.force_vector_with::<false>(&inv, q, qd, motor_torque_nm, contact, sc)
        };
        (b, k_xy)
    }

    /// [`Self::force_vector`] with the invariants formed; `PLAIN` is `inv.plain` known at
    /// compile time. Returns the force vector, k_XY and the fluid's stiffness.
    #[inline(always)]
    fn force_vector_with<const PLAIN: bool>(
        &self,
        inv: &Invariants,
        q: &[f64; 4],
        qd: &[f64; 4],
        motor_torque_nm: f64,
        contact: &ContactForce,
        (s, c): (f64, f64),
    ) -> ([f64; 4], f64, f64) {
        let p = &self.params;
        let [_, psi, x, y] = *q;
        let [w, psid, xd, yd] = *qd;
        let mu_ = p.unbalance_mass_kg;
        let [ex, ey] = p.eccentricity_m;
        let formulation = if PLAIN {
            Formulation::Paper
        } else {
            p.formulation
        };
        let (q_theta, k_psipsi, q_x, q_y) = match formulation {
            Formulation::Paper => {
                let a = ex - psi * ey;
                let b = ex * psi + ey;
                let two_mu = inv.two_mu;
                (
                    inv.two_mu_e2 * psi * psid * w,
                    p.torsional_stiffness_nm_per_rad - inv.mu_e2 * w * w,
                    two_mu * w * psid * (ey * s - ex * c) - mu_ * w * w * (a * c - b * s),
                    -two_mu * w * psid * (ex * s + ey * c) - mu_ * w * w * (a * s + b * c),
                )
            }
            Formulation::ExactRotation => {
                let wd = w + psid;
                (
                    0.0,
                    p.torsional_stiffness_nm_per_rad,
                    -mu_ * wd * wd * (ex * c - ey * s),
                    -mu_ * wd * wd * (ex * s + ey * c),
                )
            }
        };
        let t_f = contact.friction_torque_nm;
        let torsion = [
            motor_torque_nm + t_f - q_theta,
            t_f - p.torsional_damping_nm_s_per_rad * psid - k_psipsi * psi,
        ];
        if PLAIN {
            // Isotropic supports and no cross coupling: the k_XY and c_XY terms, zero, are
            // left out (adding a zero changes no bit of a nonzero sum).
            let (k, c) = (p.lateral_stiffness_n_per_m, p.lateral_damping_n_s_per_m);
            return (
                [
                    torsion[0],
                    torsion[1],
                    contact.fx_n - c * xd - k * x - q_x,
                    contact.fy_n - c * yd - k * y - q_y,
                ],
                0.0,
                0.0,
            );
        }
        let (k_xy, c_xy) = match &p.cross_coupling {
            Some(cc) => (
                cc.stiffness_n_per_m(p.lateral_damping_n_s_per_m, w),
                cc.damping_n_s_per_m(w),
            ),
            None => (0.0, 0.0),
        };
        let (kx, ky, cx, cy) = p.support_coefficients();
        // The full Tam/Muszynska film softens both rows by m_f lambda^2 Omega^2.
        let (kx, ky, k_f) = match (&p.cross_coupling, p.fluid_inertia) {
            (Some(cc), true) => {
                let k_f = cc.fluid_mass_kg * (cc.lambda * w) * (cc.lambda * w);
                (kx - k_f, ky - k_f, k_f)
            }
            _ => (kx, ky, 0.0),
        };
        (
            [
                torsion[0],
                torsion[1],
                contact.fx_n - cx * xd - c_xy * yd - kx * x - k_xy * y - q_x,
                contact.fy_n + c_xy * xd - cy * yd + k_xy * x - ky * y - q_y,
            ],
            k_xy,
            k_f,
        )
    }

    /// The rim's kinematics at the contact point for state (q, q'), relative to the stator's
    /// centre.
    #[inline]
    pub fn contact_kinematics(&self, q: &[f64; 4], qd: &[f64; 4]) -> ContactKinematics {
        let (x, y) = match self.params.stator.and_then(|s| s.centre_offset_m) {
            Some([x0, y0]) => (q[2] - x0, q[3] - y0),
            None => (q[2], q[3]),
        };
        ContactKinematics {
            x,
            y,
            r: (x * x + y * y).sqrt(),
            x_dot: qd[2],
            y_dot: qd[3],
            spin_rad_s: qd[0] + qd[1],
        }
    }

    /// The rub contact's forces at state (q, q'): zero when the contact is open.
    #[inline(always)]
    fn contact_force(&self, q: &[f64; 4], qd: &[f64; 4], closed: bool) -> ContactForce {
        match (&self.params.stator, closed) {
            (Some(stator), true) => ContactForce::closed(
                stator,
                self.params.disk_radius_m,
                &self.contact_kinematics(q, qd),
            ),
            _ => ContactForce::default(),
        }
    }

    /// The drive's torque at time `t` and state (q, q') (N m); `None` for a prescribed
    /// rotation, whose torque follows from the accelerations.
    #[inline(always)]
    fn drive_torque_nm(
        &self,
        t: f64,
        q: &[f64; 4],
        qd: &[f64; 4],
        phase: DrivePhase,
    ) -> Option<f64> {
        let input = DriveInput {
            t_s: t,
            angle_rad: q[0],
            speed_rad_s: qd[0],
        };
        self.drive.motor_torque_nm(input, phase)
    }

    /// The contact forces and the motor torque at (t, q, q'), as [`Self::evaluate`] gives them,
    /// without solving for the accelerations unless the rotation is prescribed (its torque
    /// is the theta row's balance): for the output rows, which record only these.
    pub fn contact_and_motor_torque(
        &self,
        t: f64,
        q: &[f64; 4],
        qd: &[f64; 4],
        closed: bool,
        phase: DrivePhase,
    ) -> (ContactForce, f64) {
        match self.drive_torque_nm(t, q, qd, phase) {
            Some(tm) => (self.contact_force(q, qd, closed), tm),
            None => {
                let f = self.evaluate(t, q, qd, closed, phase);
                (f.contact, f.motor_torque_nm)
            }
        }
    }

    /// Accelerations and forces at time `t` for state (q, q'), with the contact `closed` or not,
    /// in drive `phase`.
    ///
    /// Prescribed coordinates take the drive's acceleration (theta) or stay at rest (psi in the
    /// lateral model). The lateral block of M is (M + m_u) I, so the free rotational
    /// coordinates solve the Schur complement (A - B B^T / m_l) q''_r = b_r - B b_l / m_l (at most
    /// 2 x 2, positive definite), and then q''_l = (b_l - B^T q''_r) / m_l.
    #[inline]
    pub fn evaluate(
        &self,
        t: f64,
        q: &[f64; 4],
        qd: &[f64; 4],
        closed: bool,
        phase: DrivePhase,
    ) -> GeneralizedForces {
        self.evaluate_with(&self.invariants(), t, q, qd, closed, phase)
    }

    /// [`Self::evaluate`] with the invariants formed once by the caller (`inv` must be
    /// `self.invariants()`): the right-hand side's form.
    #[inline(always)]
    pub(crate) fn evaluate_with(
        &self,
        inv: &Invariants,
        t: f64,
        q: &[f64; 4],
        qd: &[f64; 4],
        closed: bool,
        phase: DrivePhase,
    ) -> GeneralizedForces {
        if inv.plain {
            self.evaluate_sized::<true>(inv, t, q, qd, closed, phase)
        } else {
            self.evaluate_sized::<false>(inv, t, q, qd, closed, phase)
        }
    }

    /// [`Self::evaluate`] with `PLAIN` = `inv.plain` known at compile time, so that the plain
    /// case's evaluation holds no branch or term of the options it does not use.
    #[inline(always)]
    pub(crate) fn evaluate_sized<const PLAIN: bool>(
        &self,
        inv: &Invariants,
        t: f64,
        q: &[f64; 4],
        qd: &[f64; 4],
        closed: bool,
        phase: DrivePhase,
    ) -> GeneralizedForces {
        let p = &self.params;
        let contact = self.contact_force(q, qd, closed);
        let motor = self.drive_torque_nm(t, q, qd, phase);
        let load = if PLAIN { None } else { self.load };
        let load_torque_nm = load.map_or(0.0, |l| l.torque_nm(qd[0]));
        let sc = super::trig::sin_cos(self.unbalance_angle(q[0], q[1]));
        // The load acts on the theta row with the motor; without one the motor torque enters
        // untouched (not minus 0.0), so the paper's runs keep every bit.
        let net = match (motor, load.is_some()) {
            (Some(tm), true) => tm - load_torque_nm,
            (Some(tm), false) => tm,
            (None, true) => -load_torque_nm,
            (None, false) => 0.0,
        };
        let (mut b, k_xy, k_f) = self.force_vector_with::<PLAIN>(inv, q, qd, net, &contact, sc);
        let m = self.mass_matrix_with(inv, q[1], sc);
        if !PLAIN {
            // Gravity along -Y: -g dV/dq = -g sum m_k dy_k/dq_i, which is -g times the Y
            // column of the mass matrix for the rotations (the unbalance's m_u g e torque) and
            // -(M + m_u) g on Y (the fluid's m_f, if any, in m[3][3], has no weight).
            if let Some(g) = p.gravity_m_s2 {
                b[0] -= g * m[0][3];
                b[1] -= g * m[1][3];
                b[3] -= g * p.lateral_mass_kg();
            }
            if let Some([fx, fy]) = p.side_load_n {
                b[2] += fx;
                b[3] += fy;
            }
        }
        let (theta_free, psi_free) = (inv.theta_free, inv.psi_free);
        let mut qdd = [0.0; 4];
        if let Drive::PrescribedSpeed { profile } = &self.drive {
            qdd[0] = profile.acceleration_in(t, phase);
        }
        let inv_ml = inv.inv_ml;
        // Lateral right-hand sides with the prescribed rotational accelerations moved over.
        let bl = [b[2] - m[2][0] * qdd[0], b[3] - m[3][0] * qdd[0]];
        // Schur complement entries S_ij = A_ij - (B_i . B_j) / m_l for rotational rows i, j.
        let s_ij = |i: usize, j: usize| m[i][j] - (m[i][2] * m[j][2] + m[i][3] * m[j][3]) * inv_ml;
        let r_i = |i: usize, bi: f64| bi - (m[i][2] * bl[0] + m[i][3] * bl[1]) * inv_ml;
        match (theta_free, psi_free) {
            (true, true) => {
                let (s00, s01, s11) = (s_ij(0, 0), s_ij(0, 1), s_ij(1, 1));
                let (r0, r1) = (r_i(0, b[0]), r_i(1, b[1]));
                // The reciprocal depends on the positions only: off the chain from the
                // velocities to the accelerations, where a division would sit.
                let inv_det = 1.0 / (s00 * s11 - s01 * s01);
                qdd[0] = (s11 * r0 - s01 * r1) * inv_det;
                qdd[1] = (s00 * r1 - s01 * r0) * inv_det;
            }
            (true, false) => qdd[0] = r_i(0, b[0]) / s_ij(0, 0),
            (false, true) => qdd[1] = (r_i(1, b[1] - m[1][0] * qdd[0])) / s_ij(1, 1),
            (false, false) => {}
        }
        qdd[2] =
            (bl[0] - m[2][1] * qdd[1] - if theta_free { m[2][0] * qdd[0] } else { 0.0 }) * inv_ml;
        qdd[3] =
            (bl[1] - m[3][1] * qdd[1] - if theta_free { m[3][0] * qdd[0] } else { 0.0 }) * inv_ml;
        let motor_torque_nm = match motor {
            Some(tm) => tm,
            None => {
                // theta row of eq (10): M_theta . q'' + Q_theta = T_motor - T_L + T_F.
                let row: f64 = (0..4).map(|j| m[0][j] * qdd[j]).sum();
                row - b[0]
            }
        };
        GeneralizedForces {
            accelerations: qdd,
            motor_torque_nm,
            load_torque_nm,
            contact,
            cross_stiffness_n_per_m: k_xy,
            fluid_stiffness_n_per_m: k_f,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::drive::DrivePhase;
    use crate::case::{paper_case, Case};

    /// The plain evaluation (the optional forces' branches dropped at compile time) is the
    /// general one to the bit, with the contact open and closed and a heavy unbalance (seen
    /// red with the plain X row's damping and stiffness swapped, and with the contact force
    /// left out of its Y row).
    #[test]
    fn the_plain_evaluation_is_the_general_one() {
        let file = paper_case("fig9-torsion-stiff-rub").expect("case");
        let mut case = Case::from_file(&file, "test").expect("valid");
        case.eom.params.unbalance_mass_kg = 0.5;
        case.eom.params.eccentricity_m = [0.12, 0.05];
        let eom = case.eom;
        let inv = eom.invariants();
        assert!(inv.plain, "fig9 uses none of the optional forces");
        let mut random = crate::model::test_random::Xorshift::new(0x9e37_79b9_7f4a_7c15u64);
        let mut uniform = |lo: f64, hi: f64| random.uniform(lo, hi);
        for i in 0..2000 {
            let q = [
                uniform(-50.0, 50.0),
                uniform(-0.3, 0.3),
                uniform(-3e-5, 3e-5),
                uniform(-3e-5, 3e-5),
            ];
            let qd = [
                uniform(0.0, 1100.0),
                uniform(-5.0, 5.0),
                uniform(-0.02, 0.02),
                uniform(-0.02, 0.02),
            ];
            let t = uniform(0.0, 20.0);
            let closed = i % 2 == 0;
            let phase = DrivePhase::Ramp;
            let a = eom.evaluate_sized::<true>(&inv, t, &q, &qd, closed, phase);
            let b = eom.evaluate_sized::<false>(&inv, t, &q, &qd, closed, phase);
            let bits = |f: &super::GeneralizedForces| {
                let mut v: Vec<u64> = f.accelerations.iter().map(|x| x.to_bits()).collect();
                v.push(f.motor_torque_nm.to_bits());
                v.push(f.contact.fx_n.to_bits());
                v.push(f.contact.friction_torque_nm.to_bits());
                v
            };
            assert_eq!(bits(&a), bits(&b), "state {q:?} {qd:?}, closed {closed}");
        }
    }
}
