//! The right-hand side: Lagrange's equations of docs/fe_transient.md in the reduced
//! coordinates, solved for the accelerations with the state-dependent mass matrix.

use super::mass::MassScratch;
use super::residual_feedback::BearingCoefficients;
use super::{FeTransient, FeedbackScratch, Site};
use crate::model::{ContactForce, ContactKinematics, Drive, DriveInput};
use std::cell::{Cell, OnceCell};

/// a . b over the shorter length, in four interleaved partial sums (independent chains that
/// the processor overlaps; the modal rows are short, so one chain's add latency would bound it).
#[inline]
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let tail: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
    (acc[0] + acc[2]) + (acc[1] + acc[3]) + tail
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

/// What the functions of one state share, computed once: the unbalanced disks' node motions
/// (the modes' motion), read by every residual shift, contact kinematics and probe of that
/// state (a probe or a stator at a disk's node takes that disk's motion instead of
/// recomputing it), and each stator's contact kinematics once asked for (the probes' contact
/// residual and the switching functions ask again). Made by [`FeTransient::shared_motions`] for
/// one state and used with that state only.
#[derive(Debug, Clone)]
pub(crate) struct SharedMotions {
    inline: [NodeMotion; Self::INLINE],
    heap: Vec<NodeMotion>,
    len: usize,
    stators: [Cell<Option<ContactKinematics>>; Self::INLINE],
    bearings: OnceCell<BearingState>,
}

/// The speed-dependent bearings at one state, the first [`SharedMotions::INLINE`] of them:
/// their loads on the kept motion (residual_feedback.rs).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct BearingState {
    pub(crate) loads: [[f64; 2]; SharedMotions::INLINE],
}

impl SharedMotions {
    /// Disks, and stators, held without allocating.
    const INLINE: usize = 4;

    /// Stator `k`'s kinematics at this state: remembered after the first call of `compute`
    /// (the first `INLINE` stators), else computed each time.
    #[inline]
    pub(crate) fn stator(
        &self,
        k: usize,
        compute: impl FnOnce() -> ContactKinematics,
    ) -> ContactKinematics {
        let Some(cell) = self.stators.get(k) else {
            return compute();
        };
        if let Some(kin) = cell.get() {
            return kin;
        }
        let kin = compute();
        cell.set(Some(kin));
        kin
    }

    /// The speed-dependent bearings' state: remembered after the first call of `compute`.
    #[inline]
    pub(crate) fn bearings(&self, compute: impl FnOnce() -> BearingState) -> &BearingState {
        self.bearings.get_or_init(compute)
    }

    /// The motions, one per unbalanced disk.
    #[inline]
    pub(crate) fn as_slice(&self) -> &[NodeMotion] {
        if self.len <= Self::INLINE {
            &self.inline[..self.len]
        } else {
            &self.heap
        }
    }
}

impl FeTransient {
    /// What the functions of state `y` share: its disks' node motions now, its stators'
    /// kinematics when first asked for.
    #[inline]
    pub(crate) fn shared_motions(&self, y: &[f64]) -> SharedMotions {
        let len = self.unbalances.len();
        let mut d = SharedMotions {
            inline: [NodeMotion::default(); SharedMotions::INLINE],
            heap: Vec::new(),
            len,
            stators: Default::default(),
            bearings: OnceCell::new(),
        };
        if len <= SharedMotions::INLINE {
            for (o, u) in d.inline.iter_mut().zip(&self.unbalances) {
                *o = self.node_motion(y, &u.site);
            }
        } else {
            d.heap = self
                .unbalances
                .iter()
                .map(|u| self.node_motion(y, &u.site))
                .collect();
        }
        d
    }

    /// The speed-dependent bearings' state at `y`, remembered in `shared` (made from `y`);
    /// `None` with more than [`SharedMotions::INLINE`] of them or without the feedback.
    #[inline]
    pub(crate) fn bearing_state<'s>(
        &self,
        y: &[f64],
        shared: &'s SharedMotions,
    ) -> Option<&'s BearingState> {
        let fb = self.feedback.as_ref()?;
        if self.speed_bearings.len() > SharedMotions::INLINE {
            return None;
        }
        Some(shared.bearings(|| {
            let (_, eta, w, etad) = self.split(y);
            let mut coefficients = [BearingCoefficients::default(); SharedMotions::INLINE];
            for (c, sb) in coefficients.iter_mut().zip(&self.speed_bearings) {
                *c = sb.excess(w);
            }
            let mut state = BearingState::default();
            fb.bearing_loads(
                &self.basis,
                (eta, etad),
                None,
                |i| coefficients[i],
                |i, p| state.loads[i] = p,
            );
            state
        }))
    }

    /// The modes' motion of `site`, taken from `shared` when the site is disk `disk`'s node.
    #[inline]
    pub(crate) fn site_motion(
        &self,
        y: &[f64],
        site: &Site,
        disk: Option<usize>,
        shared: &SharedMotions,
    ) -> NodeMotion {
        disk.map_or_else(|| self.node_motion(y, site), |d| shared.as_slice()[d])
    }

    /// Splits the state into (theta, eta, theta', eta').
    #[inline]
    pub(crate) fn split<'a>(&self, y: &'a [f64]) -> (f64, &'a [f64], f64, &'a [f64]) {
        let m = self.basis.m;
        (y[0], &y[1..=m], y[m + 1], &y[m + 2..2 * m + 2])
    }

    pub(crate) fn node_motion(&self, y: &[f64], s: &Site) -> NodeMotion {
        let (_, eta, _, etad) = self.split(y);
        let b = &self.basis;
        let (psi, psid) = s
            .ipsi
            .map_or((0.0, 0.0), |i| (b.row_dot(i, eta), b.row_dot(i, etad)));
        NodeMotion {
            x: b.row_dot(s.ix, eta),
            y: b.row_dot(s.iy, eta),
            psi,
            xd: b.row_dot(s.ix, etad),
            yd: b.row_dot(s.iy, etad),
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

    /// The state derivative `d` at (t, y), and the contact at each stator into `contacts` if
    /// given; returns the motor torque (N m): the drive's, or for a prescribed rotation the
    /// torque it takes (the theta row of the equations solved for it). No allocation: the
    /// scratch vectors live in the model.
    pub(crate) fn evaluate(
        &self,
        t: f64,
        y: &[f64],
        d: &mut [f64],
        mut contacts: Option<&mut [ContactForce]>,
    ) -> f64 {
        let m = self.basis.m;
        let (theta, eta, w, etad) = self.split(y);
        let mut guard = self.scratch.borrow_mut();
        let sc = &mut *guard;
        // Generalized forces: r[0] the theta row (motor and load added below), r[1..] the
        // reduced coordinates' rows.
        let r = &mut sc.r;
        r.fill(0.0);
        // Linear shaft: -K eta - K_skew eta - C_lat eta' - C_tor eta'.
        let tmp = &mut sc.tmp;
        let rq = &mut r[1..];
        self.stiff_r.mul(eta, tmp);
        rq.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
        let mut p_cross = 0.0;
        if !self.skew_r.is_zero() {
            self.skew_r.mul(eta, tmp);
            rq.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
            p_cross -= dot(etad, tmp);
        }
        if let Some(g) = &self.gravity_r {
            rq.iter_mut().zip(g).for_each(|(a, b)| *a += b);
        }
        self.damp_lat_r.mul(etad, tmp);
        rq.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
        let mut p_bearing = dot(etad, tmp);
        let mut p_torsion = 0.0;
        if !self.damp_tor_r.is_zero() {
            self.damp_tor_r.mul(etad, tmp);
            rq.iter_mut().zip(tmp.iter()).for_each(|(a, b)| *a -= b);
            p_torsion = dot(etad, tmp);
        }
        // Unbalance: exact rotation at a = theta + psi + phase, spin S = theta' + psi'; the
        // mass coupling D_i = u (-sin a e_x + cos a e_y) goes to the mass solve as its two
        // coefficients.
        let shared = self.shared_motions(y);
        for (k, (u, nm)) in self.unbalances.iter().zip(shared.as_slice()).enumerate() {
            let spin = w + nm.psid;
            let (sn, cs) = self.unbalance_sin_cos(k, theta + nm.psi + u.phase_rad);
            let c = u.u_kg_m * spin * spin;
            self.add(r, u.site.ix, c * cs);
            self.add(r, u.site.iy, c * sn);
            sc.coef[k] = (-u.u_kg_m * sn, u.u_kg_m * cs);
            sc.spins[k] = (spin, sn, cs);
        }
        // Gyroscopic moments at each node's spin, in the skew form
        // f_i = -1/2 sum_j G_ij (Omega_i + Omega_j) v_j, which does no work.
        self.gyro
            .add_force(&self.basis, w, etad, &mut r[1..], &mut sc.gyro);
        // Speed-dependent bearings at the current speed, beyond their coefficients at rest
        // (which are in the constant matrices): that stiffness force is audited as bearing
        // work, that damping as bearing dissipation.
        let fs = &mut sc.feedback;
        let bearings = self
            .speed_bearings
            .iter()
            .zip(fs.bearing_coefficients.iter_mut());
        for ((sb, kc), motion) in bearings.zip(fs.bearing_motions.iter_mut()) {
            let nm = self.node_motion(y, &sb.site);
            let (k, cc) = sb.excess(w);
            *kc = (k, cc);
            let (q, qd) = ([nm.x, nm.y], [nm.xd, nm.yd]);
            *motion = [q, qd];
            let mut fk = [0.0; 2];
            let mut fc = [0.0; 2];
            for i in 0..2 {
                fk[i] = -(k[i][0] * q[0] + k[i][1] * q[1]);
                fc[i] = -(cc[i][0] * qd[0] + cc[i][1] * qd[1]);
            }
            self.add(r, sb.site.ix, fk[0] + fc[0]);
            self.add(r, sb.site.iy, fk[1] + fc[1]);
            p_cross += fk[0] * qd[0] + fk[1] * qd[1];
            p_bearing -= fc[0] * qd[0] + fc[1] * qd[1];
        }
        // Force elements called on each call (elements.rs): their force beyond their
        // coefficients at rest.
        if !self.called_elements.is_empty() {
            let p = self.add_element_forces(y, w, r, &mut sc.element_powers);
            p_cross += p.bearing_work_w;
            p_bearing += p.bearing_dissipation_w;
        }
        // Rub at each closed stator: normal and friction force at the node, friction torque
        // on the node's absolute angle theta + psi (the theta row and the psi row).
        let mut p_friction = 0.0;
        let mut p_contact = 0.0;
        let mut p_ring = 0.0;
        for (k, st) in self.fe_stators.iter().enumerate() {
            let mut cf = ContactForce::default();
            sc.contact_el[k] = (0.0, 0.0, 0.0);
            let site = &self.stator_sites[k];
            if self.closed[k] {
                let kin = self.stator_kinematics(y, k, &shared);
                if kin.r > 0.0 {
                    cf = ContactForce::closed(&st.stator, st.contact_radius_m, &kin);
                    self.add(r, site.ix, cf.fx_n);
                    self.add(r, site.iy, cf.fy_n);
                    r[0] += cf.friction_torque_nm;
                    if let Some(ip) = site.ipsi {
                        self.add(r, ip, cf.friction_torque_nm);
                    }
                    p_friction += cf.friction_power_w(&kin);
                    p_contact += cf.damping_dissipation_w();
                    sc.contact_el[k] = (cf.normal_n - cf.damping_n, kin.x / kin.r, kin.y / kin.r);
                }
            }
            // A moving stator's ring takes -F_c (moving_stator.rs).
            p_ring += self.ring_rates(y, k, &cf, d);
            if let Some(c) = contacts.as_deref_mut() {
                c[k] = cf;
            }
        }
        let load = self.load.map_or(0.0, |l| l.torque_nm(w));
        r[0] -= load;
        let prescribed = self.prescribed_acceleration(t);
        // The dropped modes' feedback (residual_feedback.rs): its terms without accelerations
        // now, its acceleration terms after the solve, by one more solve with the same mass.
        let mut p_feedback = 0.0;
        if let Some(fb) = &self.feedback {
            p_feedback = fb.add_forces(
                &self.basis,
                (w, eta, etad),
                &sc.spins,
                (
                    &sc.feedback.bearing_coefficients,
                    &sc.feedback.bearing_motions,
                ),
                &mut sc.feedback.per_bearing,
                &mut r[1..],
                &mut sc.feedback.forces,
            );
        }
        let (theta_dd, motor) = match prescribed {
            None => {
                let motor = self.motor_torque(t, theta, w);
                r[0] += motor;
                self.solve_accelerations(w, etad, None, (&sc.coef, &sc.spins), r, &mut sc.mass);
                p_feedback += self.feedback_accelerations(
                    w,
                    etad,
                    r,
                    true,
                    (&mut sc.feedback, &sc.coef, &mut sc.mass),
                );
                (r[0], motor)
            }
            Some(a) => {
                // theta'' = a imposed: the coupling column c = b + sum D_i times a moves to
                // the right-hand side, the q rows are solved, and the theta row gives the
                // torque J a + c . eta'' - (friction - load).
                let c = &mut sc.tmp;
                c.copy_from_slice(&self.coupling_r);
                for (k, u) in self.unbalances.iter().enumerate() {
                    let (ds, dc) = sc.coef[k];
                    self.basis.add_row(u.site.ix, ds, c);
                    self.basis.add_row(u.site.iy, dc, c);
                }
                let rq = &mut r[1..];
                rq.iter_mut()
                    .zip(c.iter())
                    .for_each(|(ri, ci)| *ri -= ci * a);
                self.solve_accelerations(w, etad, Some(a), (&sc.coef, &sc.spins), rq, &mut sc.mass);
                p_feedback += self.feedback_accelerations(
                    w,
                    etad,
                    rq,
                    false,
                    (&mut sc.feedback, &sc.coef, &mut sc.mass),
                );
                let motor = self.j_total * a + dot(c, rq) - r[0];
                r[0] = a;
                (a, motor)
            }
        };
        d[0] = w;
        d[1..=m].copy_from_slice(etad);
        d[m + 1] = theta_dd;
        d[m + 2..2 * m + 2].copy_from_slice(&r[1..]);
        let au = self.audit_index();
        // The motor's and the load's work less the rigid spin's kinetic energy J theta''
        // theta' (booked apart in the last slot), so that every term of the balance is of
        // the vibration's size and the residual is not lost in the roundoff of 1/2 J theta'^2.
        let rigid = self.j_total * theta_dd * w;
        d[au] = (motor - load) * w - rigid;
        d[au + 1] = p_bearing;
        d[au + 2] = p_torsion;
        d[au + 3] = p_cross;
        d[au + 4] = p_friction;
        d[au + 5] = -load * w;
        d[au + 6] = rigid;
        if let Some(i) = self.contact_dissipation_index() {
            d[i] = p_contact;
        }
        if let Some(i) = self.ring_dissipation_index() {
            d[i] = p_ring;
        }
        let first = self.layout.element_terms;
        d[first..first + sc.element_powers.len()].copy_from_slice(&sc.element_powers);
        if let Some(i) = self.residual_work_index() {
            let p = self.residual_work_power_w(y, &d[m + 1..2 * m + 2], &sc.contact_el, &sc.spins);
            d[i] = p + self.gyro_residual_power_w() + p_feedback;
        }
        motor
    }

    /// sin and cos of unbalance `k`'s angle `a` (the 4-DOF model's fast kernel, a few ulp from
    /// the library's), remembered for the last angle: the right-hand side, the stators' and
    /// the probes' residual shifts and the switching functions all ask for it at the same
    /// state.
    #[inline]
    pub(crate) fn unbalance_sin_cos(&self, k: usize, a: f64) -> (f64, f64) {
        let cell = &self.unbalance_trig[k];
        let (last, sn, cs) = cell.get();
        if last.to_bits() == a.to_bits() {
            return (sn, cs);
        }
        let (sn, cs) = crate::model::trig::sin_cos(a);
        cell.set((a, sn, cs));
        (sn, cs)
    }

    /// The imposed theta'' of a prescribed rotation, `None` when theta is free.
    #[inline]
    fn prescribed_acceleration(&self, t: f64) -> Option<f64> {
        match &self.drive {
            Drive::PrescribedSpeed { profile } => {
                Some(profile.acceleration_in(t, self.drive_phase))
            }
            _ => None,
        }
    }

    /// Adds a physical force `f` on q position `i` into the reduced rows r[1..].
    #[inline]
    fn add(&self, r: &mut [f64], i: usize, f: f64) {
        self.basis.add_row(i, f, &mut r[1..]);
    }

    /// Kinetic energy T = 1/2 J theta'^2 + theta' b.eta' + 1/2 eta' M eta' + the unbalance
    /// coupling sum u S (y' cos a - x' sin a) (J); returns (T - 1/2 J theta'^2, T of the
    /// deflections alone): the kinetic energy less the rigid spin's, summed without it.
    pub(crate) fn kinetic_energy_j(&self, y: &[f64]) -> (f64, f64) {
        let m = self.basis.m;
        let (theta, _, w, etad) = self.split(y);
        let deflection: f64 = 0.5
            * (0..m)
                .map(|i| etad[i] * dot(&self.mass_r[i * m..(i + 1) * m], etad))
                .sum::<f64>();
        let deflection = deflection + self.gyro_residual_energy_j(w, etad);
        let mut t = w * dot(&self.coupling_r, etad) + deflection;
        let shared = self.shared_motions(y);
        for (k, (u, nm)) in self.unbalances.iter().zip(shared.as_slice()).enumerate() {
            let (sn, cs) = self.unbalance_sin_cos(k, theta + nm.psi + u.phase_rad);
            t += u.u_kg_m * (w + nm.psid) * (nm.yd * cs - nm.xd * sn);
        }
        (t, deflection)
    }

    /// Gravity's potential energy -f_g . q (J), 0 at the undeflected rotor; `None` without
    /// gravity.
    pub(crate) fn gravity_potential_j(&self, y: &[f64]) -> Option<f64> {
        let (_, eta, _, _) = self.split(y);
        self.gravity_r.as_ref().map(|g| -dot(g, eta))
    }

    /// Strain energy 1/2 eta^T K eta plus the closed contacts' springs and the force
    /// elements' own potential energy (J).
    pub(crate) fn strain_energy_j(&self, y: &[f64]) -> f64 {
        let (_, eta, _, _) = self.split(y);
        let mut v = 0.5 * self.stiff_r.quad(eta, eta);
        if !self.called_elements.is_empty() {
            v += self.element_strain_correction_j(y);
        }
        let shared = self.shared_motions(y);
        for (k, st) in self.fe_stators.iter().enumerate() {
            if self.closed[k] {
                let r = self.stator_kinematics(y, k, &shared).r;
                v += ContactForce::strain_energy_j(&st.stator, r);
            }
        }
        v
    }
}

impl FeTransient {
    /// The dropped modes' feedback through the accelerations (residual_feedback.rs): its
    /// forces on the accelerations `acc` just solved (theta'' first when `free`, else the
    /// kept rows only), solved with the same mass and added to them (one Neumann step).
    /// Returns the forces' power on eta' (W).
    fn feedback_accelerations(
        &self,
        w: f64,
        etad: &[f64],
        acc: &mut [f64],
        free: bool,
        (sc, coef, mass): (&mut FeedbackScratch, &[(f64, f64)], &mut MassScratch),
    ) -> f64 {
        let Some(fb) = &self.feedback else {
            return 0.0;
        };
        let f = &mut sc.forces;
        let eta_dd = if free { &acc[1..] } else { &acc[..] };
        let bc = &sc.bearing_coefficients;
        if !fb.acceleration_forces(&self.basis, w, eta_dd, bc, &mut sc.per_bearing, f) {
            return 0.0;
        }
        let x = &mut sc.solve[..acc.len()];
        if free {
            x[0] = 0.0;
            x[1..].copy_from_slice(f);
        } else {
            x.copy_from_slice(f);
        }
        self.mass.solve(coef, x, mass);
        acc.iter_mut().zip(x.iter()).for_each(|(a, b)| *a += b);
        dot(etad, f)
    }
}
