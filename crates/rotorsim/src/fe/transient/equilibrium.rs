//! Where a start-up under gravity begins: the rotor's static equilibrium at the initial speed,
//! the shaft's sag with each force element's force at the journal's position (a fluid film's
//! journal where its film carries its share of the weight) and the shaft's twist under their
//! drag torques, rather than the undeflected rotor dropped at t = 0 (whose fall would ring
//! the lightly damped modes for seconds).
//!
//! Solved in the reduced coordinates by Newton's method on the static residual
//! R(eta) = g_r - (K_sym + K_skew) eta + Phi^T (F(q) + K0 q) at zero velocity, with the
//! Jacobian of the linear analyses (each element's stiffness at the initial speed) held fixed.

use super::FeTransient;
use crate::elements::linear_force_n;
use faer::linalg::solvers::Solve;
use faer::Mat;

impl FeTransient {
    /// The reduced coordinates of the static equilibrium at the initial speed; `None`
    /// without gravity, or when Newton's method does not settle (the run then starts at rest).
    pub(crate) fn static_equilibrium(&self) -> Option<Vec<f64>> {
        let g = self.gravity_r.as_ref()?;
        let m = self.basis.m;
        let w = self.drive.initial_speed_rad_s();
        // A = K_sym + K_skew + sum over called elements of Phi^T (K(w) - K0) Phi.
        let mut a = Mat::<f64>::zeros(m, m);
        let (mut e, mut col) = (vec![0.0; m], vec![0.0; m]);
        for j in 0..m {
            e.fill(0.0);
            e[j] = 1.0;
            self.stiff_r.mul(&e, &mut col);
            for i in 0..m {
                a[(i, j)] = col[i];
            }
            if !self.skew_r.is_zero() {
                self.skew_r.mul(&e, &mut col);
                for i in 0..m {
                    a[(i, j)] += col[i];
                }
            }
        }
        for el in &self.called_elements {
            let (k, k0) = (el.element.coefficients(w).stiffness(), el.rest.stiffness());
            let rows = [self.basis.row(el.site.ix), self.basis.row(el.site.iy)];
            for (p, rp) in rows.iter().enumerate() {
                for (q, rq) in rows.iter().enumerate() {
                    let d = k[p][q] - k0[p][q];
                    for i in 0..m {
                        for j in 0..m {
                            a[(i, j)] += rp[i] * d * rq[j];
                        }
                    }
                }
            }
        }
        let lu = a.partial_piv_lu();
        let mut y = vec![0.0; self.dimension_of_state()];
        y[m + 1] = w;
        let scale = g.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        let mut r = vec![0.0; m];
        for _ in 0..50 {
            self.static_residual(&y, w, g, &mut r, &mut col);
            if r.iter().fold(0.0f64, |s, v| s.max(v.abs())) <= 1e-13 * scale {
                return Some(y[1..=m].to_vec());
            }
            let rhs = Mat::<f64>::from_fn(m, 1, |i, _| r[i]);
            let step = lu.solve(&rhs);
            for i in 0..m {
                y[1 + i] += step[(i, 0)];
            }
            if !y.iter().all(|v| v.is_finite()) {
                return None;
            }
        }
        None
    }

    /// R(eta) at the state `y` (its eta, zero velocity) into `r`.
    fn static_residual(&self, y: &[f64], w: f64, g: &[f64], r: &mut [f64], tmp: &mut [f64]) {
        let m = self.basis.m;
        let eta = &y[1..=m];
        r.copy_from_slice(g);
        self.stiff_r.mul(eta, tmp);
        r.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
        if !self.skew_r.is_zero() {
            self.skew_r.mul(eta, tmp);
            r.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
        }
        for el in &self.called_elements {
            let s = self.station(y, &el.site);
            let f = el.element.force_n(&s, w);
            let f0 = linear_force_n(&el.rest, &s);
            self.basis.add_row(el.site.ix, f[0] - f0[0], r);
            self.basis.add_row(el.site.iy, f[1] - f0[1], r);
            // A drag torque twists the shaft: the node's torsion row (the theta row, the
            // drive's, is not among the coordinates).
            if let Some(ip) = el.site.ipsi {
                self.basis.add_row(ip, -el.element.drag_torque_nm(&s), r);
            }
        }
    }

    fn dimension_of_state(&self) -> usize {
        self.layout.len
    }
}
