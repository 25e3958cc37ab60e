//! The static correction of the modal reduction (docs/fe_transient.md, "Static correction"):
//! the dropped modes respond quasi-statically, q_res = R f with R = K^-1 - Phi Omega^-2 Phi^T
//! their residual flexibility, to the disks' centrifugal unbalance loads and to the stators'
//! normal forces.
//!
//! - At a stator's node the residual compliance rho (the isotropic part of R's lateral block
//!   there) is in series with the contact spring: the contact law acts on the node's motion
//!   without its own residual, a, with the stiffness k_s / (1 + rho k_s). Its force is then
//!   k_s times the true penetration a - Delta - rho F_N, its potential 1/2 k_eff (a - Delta)^2
//!   is the spring's and the residual's strain energy together, and the contact opens where the
//!   true penetration is zero: the event function and the energy audit stay exact.
//! - The disks' centrifugal loads u S^2 (cos a, sin a) move every node by R f_u: the contact
//!   law and the probes see that shift. It moves with the rotor's angle, so the contact force
//!   works on it: F_N n . d/dt(R f_u), integrated in its own audit slot.
//! - The shaft's own linear forces that are not in the symmetric stiffness the modes diagonalise
//!   -- the bearings' skew (cross-coupled) stiffness, the damping and the gyroscopic moments,
//!   -K_a q - C q' - theta' G q' -- move every node by R times them, evaluated with the modes'
//!   motion (a linear map of eta and eta' precomputed per node); the contact law and the probes
//!   see that shift too, and the contact force's work on its rate enters the same slot.
//! - The probes' positions add the residual of every closed stator's normal force.

use super::equations::NodeMotion;
use super::equations::SharedMotions;
use super::runs::Runs;
use super::{FeTransient, Site};
use crate::model::ContactForce;

/// The residual flexibility between one node's (x, y) and another's (m/N), row-major
/// [[xx, xy], [yx, yy]].
pub(crate) type Block = [[f64; 2]; 2];

/// The residual flexibility blocks the correction needs.
#[derive(Debug, Clone)]
pub(crate) struct StaticCorrection {
    /// Per stator s and unbalanced disk d: R between s's node and d's node, at s * n_u + d.
    pub(crate) stator_unbalance: Vec<Block>,
    /// Per probe p and unbalanced disk d, at p * n_u + d.
    pub(crate) probe_unbalance: Vec<Block>,
    /// Per probe p and stator s, at p * n_s + s; rho I where the probe is s's own node.
    pub(crate) probe_stator: Vec<Block>,
    /// Per stator: its node's residual compliance rho (m/N), in series with the contact.
    pub(crate) compliance_m_per_n: Vec<f64>,
    /// Per stator, then per probe: the rows (each m long) mapping eta, eta' and theta' eta'
    /// to the node's residual x and y under -K_a q - C q' - theta' G q', in the order
    /// [x from eta, y from eta, x from eta', y from eta', x from theta' eta', y from
    /// theta' eta'] (6 m per node).
    pub(crate) stator_linear: Vec<Runs>,
    pub(crate) probe_linear: Vec<Runs>,
    /// Per stator, then per probe, and per speed-dependent bearing b: R between the node and
    /// b's, at site * n_b + b (the shift of b's load on the kept motion, residual_feedback.rs).
    pub(crate) stator_bearing: Vec<Block>,
    pub(crate) probe_bearing: Vec<Block>,
}

/// The shaft's linear forces outside the modes' symmetric stiffness, on the physical DOFs
/// (each nq x nq, row-major): the skew stiffness K_a, the damping C and the gyroscopic G.
pub(crate) struct LinearForces<'a> {
    pub(crate) skew: &'a [f64],
    pub(crate) damping: &'a [f64],
    pub(crate) gyroscopic: &'a [f64],
}

/// The six rows of one node (see `StaticCorrection::stator_linear`).
pub(crate) fn linear_rows(basis: &super::Basis, site: &Site, forces: &LinearForces) -> Vec<f64> {
    let (nq, m) = (basis.nq(), basis.m);
    let mut out = Vec::with_capacity(6 * m);
    let mut per_matrix = |a: &[f64]| {
        for t in [site.ix, site.iy] {
            // v = -A^T R_t,: ; row = v^T Phi.
            let rt: Vec<f64> = (0..nq).map(|i| basis.residual_flexibility(t, i)).collect();
            let mut row = vec![0.0; m];
            for j in 0..nq {
                let v: f64 = -(0..nq).map(|i| rt[i] * a[i * nq + j]).sum::<f64>();
                if v != 0.0 {
                    for (r, p) in row.iter_mut().zip(basis.row(j)) {
                        *r += v * p;
                    }
                }
            }
            out.push(row);
        }
    };
    per_matrix(forces.skew);
    per_matrix(forces.damping);
    per_matrix(forces.gyroscopic);
    out.into_iter().flatten().collect()
}

pub(crate) fn block(basis: &super::Basis, a: &Site, b: &Site) -> Block {
    let r = |i, j| basis.residual_flexibility(i, j);
    [
        [r(a.ix, b.ix), r(a.ix, b.iy)],
        [r(a.iy, b.ix), r(a.iy, b.iy)],
    ]
}

impl StaticCorrection {
    /// The blocks for the given sites; `None` when the basis carries no residual.
    pub(crate) fn new(
        basis: &super::Basis,
        unbalances: &[Site],
        stators: &[Site],
        probes: &[Site],
        bearings: &[Site],
        forces: &LinearForces,
    ) -> Option<Self> {
        if !basis.corrected() {
            return None;
        }
        let compliance_m_per_n: Vec<f64> = stators
            .iter()
            .map(|s| {
                let b = block(basis, s, s);
                0.5 * (b[0][0] + b[1][1])
            })
            .collect();
        let pairs = |targets: &[Site], sources: &[Site]| -> Vec<Block> {
            targets
                .iter()
                .flat_map(|t| sources.iter().map(move |s| block(basis, t, s)))
                .collect()
        };
        let mut probe_stator = pairs(probes, stators);
        for (p, ps) in probes.iter().enumerate() {
            for (s, ss) in stators.iter().enumerate() {
                if ps.node == ss.node {
                    let rho = compliance_m_per_n[s];
                    probe_stator[p * stators.len() + s] = [[rho, 0.0], [0.0, rho]];
                }
            }
        }
        // Each node's six rows, as runs of nonzeros.
        let linear_runs = |sites: &[Site]| -> Vec<Runs> {
            sites
                .iter()
                .flat_map(|s| {
                    linear_rows(basis, s, forces)
                        .chunks(basis.m)
                        .map(Runs::new)
                        .collect::<Vec<_>>()
                })
                .collect()
        };
        Some(Self {
            stator_unbalance: pairs(stators, unbalances),
            probe_unbalance: pairs(probes, unbalances),
            probe_stator,
            compliance_m_per_n,
            stator_linear: linear_runs(stators),
            probe_linear: linear_runs(probes),
            stator_bearing: pairs(stators, bearings),
            probe_bearing: pairs(probes, bearings),
        })
    }
}

#[inline]
pub(crate) fn apply(b: &Block, f: [f64; 2]) -> [f64; 2] {
    [
        b[0][0] * f[0] + b[0][1] * f[1],
        b[1][0] * f[0] + b[1][1] * f[1],
    ]
}

impl FeTransient {
    /// The shift R f_u of a node by the disks' centrifugal loads f_u = u S^2 (cos a, sin a)
    /// (`blocks` its R against each unbalanced disk), and its rate u S^3 (-sin a, cos a)
    /// through R with the disks' angular acceleration left out (of relative size S'/S^2).
    pub(crate) fn unbalance_shift(
        &self,
        y: &[f64],
        blocks: &[Block],
        shared: &SharedMotions,
    ) -> ([f64; 2], [f64; 2]) {
        let (theta, w) = (y[0], y[self.basis.m + 1]);
        let (mut dq, mut dqd) = ([0.0; 2], [0.0; 2]);
        let motions = shared.as_slice();
        for (k, ((u, b), nm)) in self.unbalances.iter().zip(blocks).zip(motions).enumerate() {
            let spin = w + nm.psid;
            let (sn, cs) = self.unbalance_sin_cos(k, theta + nm.psi + u.phase_rad);
            let f = u.u_kg_m * spin * spin;
            let s = apply(b, [f * cs, f * sn]);
            let r = apply(b, [-f * spin * sn, f * spin * cs]);
            for i in 0..2 {
                dq[i] += s[i];
                dqd[i] += r[i];
            }
        }
        (dq, dqd)
    }

    /// The residual shift of a node (its six rows `rows`) under -K_a q - C q' - theta' G q'
    /// with the modes' motion.
    fn linear_shift(&self, y: &[f64], rows: &[Runs]) -> [f64; 2] {
        let (_, eta, w, etad) = self.split(y);
        [
            rows[0].dot(eta) + rows[2].dot(etad) + w * rows[4].dot(etad),
            rows[1].dot(eta) + rows[3].dot(etad) + w * rows[5].dot(etad),
        ]
    }

    /// Stator `k`'s node without its own contact residual (the motion its contact law sees):
    /// the modes' motion plus the unbalance loads' residual shift. The velocity is the modes'
    /// alone, so that the friction's and the contact damping's power computed from it is the
    /// power they deliver to the modes (the shift's rate enters only the audit slot of
    /// [`Self::residual_work_power_w`]).
    pub(crate) fn stator_node_motion(
        &self,
        y: &[f64],
        k: usize,
        shared: &SharedMotions,
    ) -> NodeMotion {
        let mut nm = self.site_motion(y, &self.stator_sites[k], self.stator_disk[k], shared);
        if let Some(c) = &self.correction {
            let nu = self.unbalances.len();
            let blocks = &c.stator_unbalance[k * nu..(k + 1) * nu];
            let (dq, _) = self.unbalance_shift(y, blocks, shared);
            let dl = self.linear_shift(y, &c.stator_linear[6 * k..6 * (k + 1)]);
            let nb = self.speed_bearings.len();
            let db = self.bearing_shift(
                y,
                None,
                &c.stator_bearing[k * nb..(k + 1) * nb],
                Some(shared),
            );
            nm.x += dq[0] + dl[0] + db[0];
            nm.y += dq[1] + dl[1] + db[1];
        }
        nm
    }

    /// The residual shift of a node (`blocks` its R against each speed-dependent bearing)
    /// under the speed-dependent bearings' loads on the kept motion (residual_feedback.rs),
    /// or with the accelerations `eta_dd` its rate; zero without those bearings' feedback.
    /// The loads at `y` are taken from `shared` (made from `y`) where given.
    pub(crate) fn bearing_shift(
        &self,
        y: &[f64],
        eta_dd: Option<&[f64]>,
        blocks: &[Block],
        shared: Option<&SharedMotions>,
    ) -> [f64; 2] {
        let mut out = [0.0; 2];
        let Some(fb) = &self.feedback else {
            return out;
        };
        if blocks.is_empty() {
            return out;
        }
        if let (None, Some(shared)) = (eta_dd, shared) {
            if let Some(state) = self.bearing_state(y, shared) {
                for (b, p) in blocks.iter().zip(&state.loads) {
                    let d = apply(b, *p);
                    out[0] += d[0];
                    out[1] += d[1];
                }
                return out;
            }
        }
        let (_, eta, w, etad) = self.split(y);
        let coefficients = |i: usize| self.speed_bearings[i].excess(w);
        fb.bearing_loads(&self.basis, (eta, etad), eta_dd, coefficients, |i, p| {
            let d = apply(&blocks[i], p);
            out[0] += d[0];
            out[1] += d[1];
        });
        out
    }

    /// Probe `p`'s motion: the modes' motion, and with the static correction the unbalance
    /// loads' residual shift (and its rate) and the residual of each closed stator's normal
    /// force (its rate left out).
    pub(crate) fn probe_motion(&self, y: &[f64], p: usize, shared: &SharedMotions) -> NodeMotion {
        let mut nm = self.site_motion(y, &self.probe_sites[p], self.probe_disk[p], shared);
        let Some(c) = &self.correction else {
            return nm;
        };
        let (nu, ns) = (self.unbalances.len(), self.fe_stators.len());
        let blocks = &c.probe_unbalance[p * nu..(p + 1) * nu];
        let (dq, dqd) = self.unbalance_shift(y, blocks, shared);
        let dl = self.linear_shift(y, &c.probe_linear[6 * p..6 * (p + 1)]);
        let nb = self.speed_bearings.len();
        let db = self.bearing_shift(
            y,
            None,
            &c.probe_bearing[p * nb..(p + 1) * nb],
            Some(shared),
        );
        nm.x += dq[0] + dl[0] + db[0];
        nm.y += dq[1] + dl[1] + db[1];
        nm.xd += dqd[0];
        nm.yd += dqd[1];
        for (s, st) in self.fe_stators.iter().enumerate() {
            if !self.closed[s] {
                continue;
            }
            let kin = self.stator_kinematics(y, s, shared);
            if kin.r > 0.0 {
                let f = ContactForce::closed(&st.stator, st.contact_radius_m, &kin).normal_n;
                let d = apply(
                    &c.probe_stator[p * ns + s],
                    [-f * kin.x / kin.r, -f * kin.y / kin.r],
                );
                nm.x += d[0];
                nm.y += d[1];
            }
        }
        nm
    }

    /// Index of the audit slot of the contact forces' work on the unbalance loads' residual
    /// shift, when there is one (a correction, a stator and an unbalance).
    pub(crate) fn residual_work_index(&self) -> Option<usize> {
        self.layout.residual_work
    }

    /// The power of the closed contacts' elastic normal forces on the rate of the residual
    /// shift at their nodes (W): F_N n . (R d/dt(u S^2 (cos a, sin a)) + d/dt(linear
    /// shift)), with d/dt(u S^2 (cos a, sin a)) = u (2 S S' (cos a, sin a) + S^3 (-sin a,
    /// cos a)), S' = theta'' + psi'', and the linear shift's rate from eta', eta'', theta'
    /// and theta''; `acc` the accelerations (theta'' then eta''), `y` the state.
    /// `contacts[k]` = (elastic normal force, n_x, n_y) of stator k (0 when open), `spins[d]`
    /// = (S, sin a, cos a) of unbalanced disk d.
    pub(crate) fn residual_work_power_w(
        &self,
        y: &[f64],
        acc: &[f64],
        contacts: &[(f64, f64, f64)],
        spins: &[(f64, f64, f64)],
    ) -> f64 {
        let Some(c) = &self.correction else {
            return 0.0;
        };
        let nu = self.unbalances.len();
        let mut p = 0.0;
        for (k, &(f, nx, ny)) in contacts.iter().enumerate() {
            if f == 0.0 {
                continue;
            }
            let mut rate = [0.0; 2];
            for (d, u) in self.unbalances.iter().enumerate() {
                let (s, sn, cs) = spins[d];
                let psi_dd = u
                    .site
                    .ipsi
                    .map_or(0.0, |i| self.basis.row_dot(i, &acc[1..]));
                let sd = acc[0] + psi_dd;
                let a = 2.0 * s * sd;
                let b = s * s * s;
                let load = [u.u_kg_m * (a * cs - b * sn), u.u_kg_m * (a * sn + b * cs)];
                let r = apply(&c.stator_unbalance[k * nu + d], load);
                rate[0] += r[0];
                rate[1] += r[1];
            }
            let (_, _, w, etad) = self.split(y);
            let rows = &c.stator_linear[6 * k..6 * (k + 1)];
            let d = |i: usize, v: &[f64]| rows[i].dot(v);
            let eta_dd = &acc[1..];
            for (i, r) in rate.iter_mut().enumerate() {
                *r +=
                    d(i, etad) + d(2 + i, eta_dd) + w * d(4 + i, eta_dd) + acc[0] * d(4 + i, etad);
            }
            let nb = self.speed_bearings.len();
            let blocks = &c.stator_bearing[k * nb..(k + 1) * nb];
            let db = self.bearing_shift(y, Some(eta_dd), blocks, None);
            rate[0] += db[0];
            rate[1] += db[1];
            p += f * (nx * rate[0] + ny * rate[1]);
        }
        p
    }
}

/// The damping's share of the correction, in the reduced mass (docs/fe_transient.md): the
/// dropped modes, driven quasi-statically by the damping force of the kept motion,
/// Omega_d^2 zeta = -Phi_d^T C Phi eta', push back on the kept modes with -Phi^T C Phi_d
/// zeta' = X^T X eta'', X = Omega_d^-1 Phi_d^T C Phi = Psi^T C Phi: the reduced mass becomes
/// M_r - X^T X. (The stiffness- and mass-proportional damping gives no X: Phi_d^T M Phi = 0.)
pub(crate) fn damping_mass_correction(basis: &super::Basis, damping: &[f64], mass_r: &mut [f64]) {
    for (o, c) in mass_r.iter_mut().zip(damping_mass(basis, damping)) {
        *o -= c;
    }
}

/// Psi^T A Phi (n_dropped x m, row-major) for a matrix A on the physical DOFs.
pub(crate) fn residual_projection(basis: &super::Basis, a: &[f64]) -> Vec<f64> {
    let (nq, m, nd) = (basis.nq(), basis.m, basis.n_dropped);
    let mut aphi = vec![0.0; nq * m];
    for i in 0..nq {
        for k in 0..nq {
            let v = a[i * nq + k];
            if v != 0.0 {
                for (o, p) in aphi[i * m..(i + 1) * m].iter_mut().zip(basis.row(k)) {
                    *o += v * p;
                }
            }
        }
    }
    let mut out = vec![0.0; nd * m];
    for i in 0..nq {
        let psi = &basis.residual[i * nd..(i + 1) * nd];
        for (r, &pr) in psi.iter().enumerate() {
            if pr != 0.0 {
                for (o, v) in out[r * m..(r + 1) * m]
                    .iter_mut()
                    .zip(&aphi[i * m..(i + 1) * m])
                {
                    *o += pr * v;
                }
            }
        }
    }
    out
}

/// X^T X of [`damping_mass_correction`] (m x m, row-major; zeros without the correction).
fn damping_mass(basis: &super::Basis, damping: &[f64]) -> Vec<f64> {
    let (m, nd) = (basis.m, basis.n_dropped);
    let mut out = vec![0.0; m * m];
    if nd == 0 {
        return out;
    }
    // X = Psi^T C Phi (nd x m).
    let x = residual_projection(basis, damping);
    for i in 0..m {
        for j in 0..m {
            out[i * m + j] = (0..nd).map(|a| x[a * m + i] * x[a * m + j]).sum();
        }
    }
    out
}

/// Re-diagonalises the kept modes against the corrected mass I - X^T X (their stiffness
/// Omega^2): Phi <- Phi V with V^T (I - X^T X) V = I and V^T Omega^2 V diagonal, so that the
/// reduced mass stays the identity (the arrowhead mass solve) and the stiffness diagonal.
/// The span of Phi, and so the residual flexibility, is unchanged.
pub(crate) fn rediagonalise(
    basis: &mut super::Basis,
    damping: &[f64],
) -> Result<(), super::TransientError> {
    if basis.n_dropped == 0 {
        return Ok(());
    }
    let m = basis.m;
    let xtx = damping_mass(basis, damping);
    let mut mass = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..m {
            mass[i * m + j] = f64::from(u8::from(i == j)) - xtx[i * m + j];
        }
    }
    let l =
        super::basis::cholesky(&mass, m).ok_or(super::TransientError::CorrectedMassNotDefinite)?;
    // A = L^-1 Omega^2 L^-T: column j of L^-T is the solution of L^T x = e_j.
    let mut linv_t = vec![0.0; m * m];
    for j in 0..m {
        let mut x = vec![0.0; m];
        x[j] = 1.0;
        for i in (0..m).rev() {
            let mut s = x[i];
            for k in i + 1..m {
                s -= l[k * m + i] * x[k];
            }
            x[i] = s / l[i * m + i];
        }
        for i in 0..m {
            linv_t[i * m + j] = x[i];
        }
    }
    let w2: Vec<f64> = basis.frequencies_rad_s.iter().map(|w| w * w).collect();
    let a: Vec<f64> = (0..m * m)
        .map(|ij| {
            let (i, j) = (ij / m, ij % m);
            (0..m)
                .map(|k| linv_t[k * m + i] * w2[k] * linv_t[k * m + j])
                .sum::<f64>()
        })
        .collect();
    // Per block, as the basis itself (blocks.rs): the bearing dampers couple no block with
    // another, so the re-diagonalised modes stay zero outside their block.
    let (s, u) = super::blocks::block_eigen(&a, m)
        .map_err(|_| super::TransientError::Basis(super::BasisError::Eigen))?;
    // V = L^-T U.
    let v: Vec<f64> = (0..m * m)
        .map(|ij| {
            let (i, j) = (ij / m, ij % m);
            (0..m).map(|k| linv_t[i * m + k] * u[(k, j)]).sum()
        })
        .collect();
    let nq = basis.nq();
    let mut phi = vec![0.0; nq * m];
    for r in 0..nq {
        let row = basis.row(r);
        for j in 0..m {
            phi[r * m + j] = (0..m).map(|k| row[k] * v[k * m + j]).sum();
        }
    }
    basis.set_modes(phi, (0..m).map(|i| s[i].max(0.0).sqrt()).collect());
    Ok(())
}
