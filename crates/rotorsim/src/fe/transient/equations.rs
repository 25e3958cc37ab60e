//! The right-hand side: Lagrange's equations of docs/fe_transient.md in the reduced
//! coordinates, solved for the accelerations with the state-dependent mass matrix.

use super::{FeTransient, Site};
use crate::model::{ContactForce, DriveInput};

/// The physical quantities of one evaluation, for the records.
#[derive(Debug, Clone, Default)]
pub struct Forces {
    /// Motor torque on theta (N m).
    pub motor_torque_nm: f64,
    /// The contact at each stator (zero when open).
    pub contacts: Vec<ContactForce>,
}

#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Motion of a node: x, y, psi and their rates (psi 0 at the reference).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct NodeMotion {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) psi: f64,
    pub(crate) xd: f64,
    pub(crate) yd: f64,
    pub(crate) psid: f64,
}

impl FeTransient {
    /// Splits the state into (theta, eta, theta', eta').
    #[inline]
    pub(crate) fn split<'a>(&self, y: &'a [f64]) -> (f64, &'a [f64], f64, &'a [f64]) {
        let m = self.basis.m;
        (y[0], &y[1..=m], y[m + 1], &y[m + 2..2 * m + 2])
    }

    pub(crate) fn node_motion(&self, y: &[f64], s: &Site) -> NodeMotion {
        let (_, eta, _, etad) = self.split(y);
        let (rx, ry) = (self.basis.row(s.ix), self.basis.row(s.iy));
        let (psi, psid) = s.ipsi.map_or((0.0, 0.0), |i| {
            let r = self.basis.row(i);
            (dot(r, eta), dot(r, etad))
        });
        NodeMotion {
            x: dot(rx, eta),
            y: dot(ry, eta),
            psi,
            xd: dot(rx, etad),
            yd: dot(ry, etad),
            psid,
        }
    }

    pub(crate) fn motor_torque(&self, t: f64, theta: f64, w: f64) -> f64 {
        self.drive
            .motor_torque_nm(
                DriveInput {
                    t_s: t,
                    angle_rad: theta,
                    speed_rad_s: w,
                },
                self.drive_phase,
            )
            .unwrap_or(0.0)
    }

    /// Evaluates the forces and, if `d` is given, the state derivative.
    pub(crate) fn evaluate(&self, t: f64, y: &[f64], d: Option<&mut [f64]>) -> Forces {
        let m = self.basis.m;
        let (theta, eta, w, etad) = self.split(y);
        let dim = m + 1;
        let want = d.is_some();
        // Mass matrix A (dim x dim) and generalized forces r.
        let mut a = vec![0.0; if want { dim * dim } else { 0 }];
        let mut r = vec![0.0; dim];
        let mut p_bearing = 0.0;
        let mut p_cross = 0.0;
        let mut p_friction = 0.0;
        let mut p_contact = 0.0;
        if want {
            a[0] = self.j_total;
            for i in 0..m {
                a[1 + i] = self.coupling_r[i];
                a[(1 + i) * dim] = self.coupling_r[i];
                for j in 0..m {
                    a[(1 + i) * dim + 1 + j] = self.mass_r[i * m + j];
                }
            }
            // Linear shaft: -K eta - K_skew eta - C eta'.
            for i in 0..m {
                let (ks, kk, cl, ct) = (
                    &self.stiff_r[i * m..(i + 1) * m],
                    &self.skew_r[i * m..(i + 1) * m],
                    &self.damp_lat_r[i * m..(i + 1) * m],
                    &self.damp_tor_r[i * m..(i + 1) * m],
                );
                r[1 + i] = -dot(ks, eta) - dot(kk, eta) - dot(cl, etad) - dot(ct, etad);
            }
        }
        let motor = self.motor_torque(t, theta, w);
        r[0] += motor;
        // Projects a physical force on q position i into r.
        let add = |r: &mut [f64], i: usize, f: f64| {
            for (rj, p) in r[1..].iter_mut().zip(self.basis.row(i)) {
                *rj += p * f;
            }
        };
        if want {
            // Unbalance: exact rotation at a = theta + psi + phase, spin S = theta' + psi'.
            for u in &self.unbalances {
                let nm = self.node_motion(y, &u.site);
                let spin = w + nm.psid;
                let (sn, cs) = (theta + nm.psi + u.phase_rad).sin_cos();
                let c = u.u_kg_m * spin * spin;
                add(&mut r, u.site.ix, c * cs);
                add(&mut r, u.site.iy, c * sn);
                // Mass coupling vector d (x: -u sin a, y: u cos a) with theta and psi.
                let (rx, ry) = (self.basis.row(u.site.ix), self.basis.row(u.site.iy));
                let dvec: Vec<f64> = rx
                    .iter()
                    .zip(ry)
                    .map(|(px, py)| -u.u_kg_m * sn * px + u.u_kg_m * cs * py)
                    .collect();
                for j in 0..m {
                    a[1 + j] += dvec[j];
                    a[(1 + j) * dim] += dvec[j];
                }
                if let Some(ip) = u.site.ipsi {
                    let pr = self.basis.row(ip);
                    for i in 0..m {
                        for j in 0..m {
                            a[(1 + i) * dim + 1 + j] += pr[i] * dvec[j] + dvec[i] * pr[j];
                        }
                    }
                }
            }
            // Gyroscopic moments at each node's spin, in the skew form
            // f_i = -1/2 sum_j G_ij (Omega_i + Omega_j) v_j, which does no work.
            if !self.gyro.is_empty() {
                let nt = self.gyro_dofs.len();
                let mut v = vec![0.0; nt];
                let mut om = vec![0.0; nt];
                for (c, &(i, ip)) in self.gyro_dofs.iter().enumerate() {
                    v[c] = dot(self.basis.row(i), etad);
                    om[c] = w + ip.map_or(0.0, |p| dot(self.basis.row(p), etad));
                }
                let mut f = vec![0.0; nt];
                for &(ci, cj, g) in &self.gyro {
                    f[ci] -= 0.5 * g * (om[ci] + om[cj]) * v[cj];
                }
                for (c, &(i, _)) in self.gyro_dofs.iter().enumerate() {
                    add(&mut r, i, f[c]);
                }
            }
            // Speed-dependent bearings at the current speed: all of their stiffness force is
            // audited as bearing work, their damping as bearing dissipation.
            for sb in &self.speed_bearings {
                let nm = self.node_motion(y, &sb.site);
                let c = sb.bearing.coefficients(w);
                let (k, cc) = (c.stiffness(), c.damping());
                let (q, qd) = ([nm.x, nm.y], [nm.xd, nm.yd]);
                let mut fk = [0.0; 2];
                let mut fc = [0.0; 2];
                for i in 0..2 {
                    fk[i] = -(k[i][0] * q[0] + k[i][1] * q[1]);
                    fc[i] = -(cc[i][0] * qd[0] + cc[i][1] * qd[1]);
                }
                add(&mut r, sb.site.ix, fk[0] + fc[0]);
                add(&mut r, sb.site.iy, fk[1] + fc[1]);
                p_cross += fk[0] * qd[0] + fk[1] * qd[1];
                p_bearing -= fc[0] * qd[0] + fc[1] * qd[1];
            }
        }
        // Rub at each closed stator: normal and friction force at the node, friction torque
        // on the node's absolute angle theta + psi (the theta row and the psi row).
        let mut contacts = vec![ContactForce::default(); self.fe_stators.len()];
        for (k, st) in self.fe_stators.iter().enumerate() {
            if !self.closed[k] {
                continue;
            }
            let site = &self.stator_sites[k];
            let kin = self.stator_kinematics(y, k);
            if kin.r <= 0.0 {
                continue;
            }
            let cf = ContactForce::closed(&st.stator, st.contact_radius_m, &kin);
            if want {
                add(&mut r, site.ix, cf.fx_n);
                add(&mut r, site.iy, cf.fy_n);
                r[0] += cf.friction_torque_nm;
                if let Some(ip) = site.ipsi {
                    add(&mut r, ip, cf.friction_torque_nm);
                }
                p_friction += cf.friction_power_w(&kin);
                p_contact += cf.damping_dissipation_w();
            }
            contacts[k] = cf;
        }
        if let Some(d) = d {
            solve_spd(&mut a, &mut r, dim);
            d[0] = w;
            d[1..=m].copy_from_slice(etad);
            d[m + 1..2 * m + 2].copy_from_slice(&r);
            let quad = |mat: &[f64], u: &[f64], v: &[f64]| -> f64 {
                (0..m)
                    .map(|i| u[i] * dot(&mat[i * m..(i + 1) * m], v))
                    .sum()
            };
            let au = 2 * m + 2;
            d[au] = motor * w;
            d[au + 1] = quad(&self.damp_lat_r, etad, etad) + p_bearing;
            d[au + 2] = quad(&self.damp_tor_r, etad, etad);
            d[au + 3] = -quad(&self.skew_r, etad, eta) + p_cross;
            d[au + 4] = p_friction;
            if let Some(i) = self.contact_dissipation_index() {
                d[i] = p_contact;
            }
        }
        Forces {
            motor_torque_nm: motor,
            contacts,
        }
    }

    /// Kinetic energy T = 1/2 J theta'^2 + theta' b.eta' + 1/2 eta' M eta' + the unbalance
    /// coupling sum u S (y' cos a - x' sin a) (J); returns (T, T of the deflections alone).
    pub(crate) fn kinetic_energy_j(&self, y: &[f64]) -> (f64, f64) {
        let m = self.basis.m;
        let (theta, _, w, etad) = self.split(y);
        let deflection: f64 = 0.5
            * (0..m)
                .map(|i| etad[i] * dot(&self.mass_r[i * m..(i + 1) * m], etad))
                .sum::<f64>();
        let mut t = 0.5 * self.j_total * w * w + w * dot(&self.coupling_r, etad) + deflection;
        for u in &self.unbalances {
            let nm = self.node_motion(y, &u.site);
            let (sn, cs) = (theta + nm.psi + u.phase_rad).sin_cos();
            t += u.u_kg_m * (w + nm.psid) * (nm.yd * cs - nm.xd * sn);
        }
        (t, deflection)
    }

    /// Strain energy 1/2 eta' K eta plus the closed contacts' springs (J).
    pub(crate) fn strain_energy_j(&self, y: &[f64]) -> f64 {
        let m = self.basis.m;
        let (_, eta, _, _) = self.split(y);
        let mut v: f64 = 0.5
            * (0..m)
                .map(|i| eta[i] * dot(&self.stiff_r[i * m..(i + 1) * m], eta))
                .sum::<f64>();
        for (k, st) in self.fe_stators.iter().enumerate() {
            if self.closed[k] {
                v += ContactForce::strain_energy_j(&st.stator, self.stator_kinematics(y, k).r);
            }
        }
        v
    }
}

/// Solves A x = r in place (x into r) for the symmetric positive definite mass matrix A.
fn solve_spd(a: &mut [f64], r: &mut [f64], n: usize) {
    for j in 0..n {
        let mut dj = a[j * n + j];
        for k in 0..j {
            dj -= a[j * n + k] * a[j * n + k];
        }
        let dj = dj.sqrt();
        a[j * n + j] = dj;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= a[i * n + k] * a[j * n + k];
            }
            a[i * n + j] = s / dj;
        }
    }
    for i in 0..n {
        let mut s = r[i];
        for k in 0..i {
            s -= a[i * n + k] * r[k];
        }
        r[i] = s / a[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = r[i];
        for k in i + 1..n {
            s -= a[k * n + i] * r[k];
        }
        r[i] = s / a[i * n + i];
    }
}
