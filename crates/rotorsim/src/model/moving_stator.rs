//! A moving stator: the stator ring as a 2-DOF mass on a spring and a damper,
//! m_s s'' + C_s s' + K_s s = -F_c, s = (x_s, y_s) its centre's displacement and F_c the
//! contact force on the rotor, which now acts on the rotor's displacement relative to the stator (docs/contacts.md).
//!
//! [`MovingStatorSystem`] wraps the fixed-stator [`RotorSystem`] rather than editing it: the
//! inner system runs with its contact open (the paper's eq (10)-(21) without rub, unchanged),
//! and the contact force evaluated on the relative kinematics is added here, its rotor
//! accelerations by solving the free rows of the mass matrix M(q) dq'' = dF for the contact's
//! generalised force dF = [T_F, T_F, F_x, F_y] (eq (10) is linear in the forces). A case
//! without `stator.mass_kg` never builds this type, so its state keeps the 13 slots and its
//! arithmetic every bit.
//!
//! State: q, q' of the rotor (0..8), then x_s, y_s, x_s', y_s' (8..12), then the inner
//! system's audit integrals in its order (12..), then the stator damping's dissipation (last).

use super::drive::Drive;
use super::parameters::{ContactDamping, Stator};
use super::rub::{ContactForce, ContactKinematics, FrictionLaw};
use super::system::{state, RotorSystem, SwitchingFunction};
use crate::interface::{
    Column, EnergyLedger, EventRole, Model, ProbeInfo, ProbeState, StatorInfo, TermRole,
};
use ode::OdeSystem;

/// The support of a moving stator: its mass, and a spring and damper along x and y (no cross
/// terms) to the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StatorSupport {
    /// Stator mass m_s (kg), > 0.
    pub mass_kg: f64,
    /// Support stiffness k_sx (N/m), > 0.
    pub stiffness_x_n_per_m: f64,
    /// Support stiffness k_sy (N/m), > 0.
    pub stiffness_y_n_per_m: f64,
    /// Support damping c_sx (N s/m), >= 0.
    pub damping_x_n_s_per_m: f64,
    /// Support damping c_sy (N s/m), >= 0.
    pub damping_y_n_s_per_m: f64,
}

impl StatorSupport {
    /// Kinetic energy 0.5 m_s |s'|^2 (J).
    pub fn kinetic_energy_j(&self, xd: f64, yd: f64) -> f64 {
        0.5 * self.mass_kg * (xd * xd + yd * yd)
    }
    /// Strain energy 0.5 (k_sx x_s^2 + k_sy y_s^2) (J).
    pub fn strain_energy_j(&self, x: f64, y: f64) -> f64 {
        0.5 * (self.stiffness_x_n_per_m * x * x + self.stiffness_y_n_per_m * y * y)
    }
    /// Power dissipated by the support damping, c_sx x_s'^2 + c_sy y_s'^2 (W).
    pub fn dissipation_w(&self, xd: f64, yd: f64) -> f64 {
        self.damping_x_n_s_per_m * xd * xd + self.damping_y_n_s_per_m * yd * yd
    }
    /// The stiffer support's natural frequency sqrt(max k_s / m_s) (rad/s).
    pub fn natural_frequency_rad_s(&self) -> f64 {
        (self.stiffness_x_n_per_m.max(self.stiffness_y_n_per_m) / self.mass_kg).sqrt()
    }
}

/// Where the stator's coordinates sit in the state.
pub mod stator_state {
    /// Stator centre displacement x_s (m).
    pub const X: usize = 8;
    /// Stator centre displacement y_s (m).
    pub const Y: usize = 9;
    /// Its velocity x_s' (m/s).
    pub const X_DOT: usize = 10;
    /// Its velocity y_s' (m/s).
    pub const Y_DOT: usize = 11;
    /// The first energy-audit integral (the motor's work).
    pub const AUDIT: usize = 12;
}

/// Largest inner state: 13 slots, a load, contact dissipation, fluid stiffness work.
const INNER_MAX: usize = state::LEN + 3;

/// The components the switching functions read.
const SWITCHING_READS: [usize; 10] = [
    state::THETA,
    state::X,
    state::Y,
    state::PSI_DOT,
    state::X_DOT,
    state::Y_DOT,
    stator_state::X,
    stator_state::Y,
    stator_state::X_DOT,
    stator_state::Y_DOT,
];

/// The 4-DOF rotor rubbing a moving stator.
#[derive(Debug, Clone)]
pub struct MovingStatorSystem {
    /// The rotor with its own contact always open.
    inner: RotorSystem,
    /// The contact law (clearance, stiffness, friction, damping, offset).
    stator: Stator,
    /// The stator's mass, spring and damper.
    support: StatorSupport,
    /// Whether the contact is closed.
    closed: bool,
    /// Length of the inner state.
    inner_len: usize,
    /// The stator, as the driver sees it.
    stators: Vec<StatorInfo>,
}

impl MovingStatorSystem {
    /// The system of `inner` (whose parameters have a stator and its support) at t = 0.
    /// `None` if the parameters have no moving stator.
    pub fn new(inner: RotorSystem) -> Option<Self> {
        let p = &inner.eom.params;
        let (stator, support) = (p.stator?, p.stator_support?);
        let inner_len = inner.slots.len;
        let stators = Model::stators(&inner).to_vec();
        Some(Self {
            inner,
            stator,
            support,
            closed: false,
            inner_len,
            stators,
        })
    }

    /// The wrapped rotor.
    pub fn rotor(&self) -> &RotorSystem {
        &self.inner
    }

    /// Index of the stator damping's dissipation integral.
    pub fn stator_dissipation_index(&self) -> usize {
        self.inner_len + 4
    }

    /// The inner index of a component at `i` of this state (`i` < 8 or >= 12).
    fn outer(i: usize) -> usize {
        if i < state::MOTOR_WORK {
            i
        } else {
            i + 4
        }
    }

    /// The inner system's state: the rotor's coordinates and its audit integrals.
    fn inner_state(&self, y: &[f64]) -> [f64; INNER_MAX] {
        let mut yi = [0.0; INNER_MAX];
        for (i, v) in yi.iter_mut().enumerate().take(self.inner_len) {
            *v = y[Self::outer(i)];
        }
        yi
    }

    /// The rim's kinematics relative to the moving stator's centre (its rest position plus the
    /// offset, if any, plus its displacement).
    #[inline]
    pub fn kinematics(&self, y: &[f64]) -> ContactKinematics {
        let [x0, y0] = self.stator.centre_offset_m.unwrap_or([0.0, 0.0]);
        let x = y[state::X] - y[stator_state::X] - x0;
        let yy = y[state::Y] - y[stator_state::Y] - y0;
        ContactKinematics {
            x,
            y: yy,
            r: (x * x + yy * yy).sqrt(),
            x_dot: y[state::X_DOT] - y[stator_state::X_DOT],
            y_dot: y[state::Y_DOT] - y[stator_state::Y_DOT],
            spin_rad_s: y[state::THETA_DOT] + y[state::PSI_DOT],
        }
    }

    /// The contact force at state `y` in the current mode.
    fn contact(&self, y: &[f64]) -> (ContactForce, ContactKinematics) {
        let k = self.kinematics(y);
        if self.closed {
            let f = ContactForce::closed(&self.stator, self.inner.eom.params.disk_radius_m, &k);
            (f, k)
        } else {
            (ContactForce::default(), k)
        }
    }

    /// The contact's switching function on the relative kinematics: the penetration, or for a
    /// Kelvin-Voigt contact delta + min(0, (c / k_s) delta'), as for the fixed stator.
    pub fn contact_switching(&self, y: &[f64]) -> f64 {
        let k = self.kinematics(y);
        let delta = k.r - self.stator.clearance_m;
        match self.stator.contact_damping {
            ContactDamping::KelvinVoigt { damping_n_s_per_m } => {
                delta
                    + (damping_n_s_per_m / self.stator.stiffness_n_per_m * k.radius_rate_m_s())
                        .min(0.0)
            }
            _ => delta,
        }
    }

    /// The rotor's acceleration change from the contact's generalised force
    /// dF = [T_F, T_F, F_x, F_y]: M_ff dq''_f = dF_f over the free coordinates (the
    /// prescribed ones keep their acceleration), by Gaussian elimination with partial
    /// pivoting on the (at most 4 x 4, positive definite) block; and the motor torque's change
    /// for a prescribed rotation, M_theta . dq'' - T_F.
    fn contact_response(&self, y: &[f64], c: &ContactForce) -> ([f64; 4], f64) {
        let eom = &self.inner.eom;
        let m = self.inner.mass_matrix(y);
        let free = eom.active_dofs();
        let df = [c.friction_torque_nm, c.friction_torque_nm, c.fx_n, c.fy_n];
        let mut idx = [0usize; 4];
        let mut n = 0;
        for i in (0..4).filter(|&i| free[i]) {
            idx[n] = i;
            n += 1;
        }
        let idx = &idx[..n];
        let mut a = [[0.0; 5]; 4];
        for (r, &i) in idx.iter().enumerate() {
            for (s, &j) in idx.iter().enumerate() {
                a[r][s] = m[i][j];
            }
            a[r][n] = df[i];
        }
        for col in 0..n {
            let pivot = (col..n)
                .max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))
                .unwrap_or(col);
            a.swap(col, pivot);
            for r in col + 1..n {
                let f = a[r][col] / a[col][col];
                for s in col..=n {
                    a[r][s] -= f * a[col][s];
                }
            }
        }
        let mut x = [0.0; 4];
        for r in (0..n).rev() {
            let mut v = a[r][n];
            for s in r + 1..n {
                v -= a[r][s] * x[s];
            }
            x[r] = v / a[r][r];
        }
        let mut dq = [0.0; 4];
        for (r, &i) in idx.iter().enumerate() {
            dq[i] = x[r];
        }
        let motor = if matches!(eom.drive, Drive::PrescribedSpeed { .. }) {
            (0..4).map(|j| m[0][j] * dq[j]).sum::<f64>() - df[0]
        } else {
            0.0
        };
        (dq, motor)
    }

    /// The integrator options of the fixed-stator case (`rotor`, for the inner layout) made
    /// for this layout: the rotor's and its audit's absolute tolerances where they moved,
    /// 1e-6 m and 1e-6 m times the stator's natural frequency (or the rotor's, if higher)
    /// for the stator, 1e-6 J for its dissipation, all times rtol.
    pub fn ode_options(&self, rotor: &ode::Options) -> ode::Options {
        let rtol = rotor.rtol;
        let mut atol = vec![0.0; self.dimension()];
        for i in 0..self.inner_len {
            atol[Self::outer(i)] = rotor.atol.get(i);
        }
        let w = self
            .support
            .natural_frequency_rad_s()
            .max(self.inner.eom.params.lateral_natural_frequency_rad_s());
        let length = 1e-6;
        atol[stator_state::X] = length * rtol;
        atol[stator_state::Y] = length * rtol;
        atol[stator_state::X_DOT] = length * w * rtol;
        atol[stator_state::Y_DOT] = length * w * rtol;
        atol[self.stator_dissipation_index()] = 1e-6 * rtol;
        ode::Options {
            atol: ode::AbsTol::PerComponent(atol),
            ..rotor.clone()
        }
    }
}

impl OdeSystem for MovingStatorSystem {
    fn dimension(&self) -> usize {
        self.inner_len + 5
    }

    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        let yi = self.inner_state(y);
        let mut di = [0.0; INNER_MAX];
        self.inner
            .rhs(t, &yi[..self.inner_len], &mut di[..self.inner_len]);
        let (c, k) = self.contact(y);
        let (dq, motor) = if self.closed {
            self.contact_response(y, &c)
        } else {
            ([0.0; 4], 0.0)
        };
        d[..4].copy_from_slice(&di[..4]);
        for i in 0..4 {
            d[4 + i] = di[4 + i] + dq[i];
        }
        let s = &self.support;
        let (xs, ys) = (y[stator_state::X], y[stator_state::Y]);
        let (xsd, ysd) = (y[stator_state::X_DOT], y[stator_state::Y_DOT]);
        d[stator_state::X] = xsd;
        d[stator_state::Y] = ysd;
        // The contact force on the stator is -F_c.
        d[stator_state::X_DOT] =
            (-s.stiffness_x_n_per_m * xs - s.damping_x_n_s_per_m * xsd - c.fx_n) / s.mass_kg;
        d[stator_state::Y_DOT] =
            (-s.stiffness_y_n_per_m * ys - s.damping_y_n_s_per_m * ysd - c.fy_n) / s.mass_kg;
        for i in state::MOTOR_WORK..self.inner_len {
            d[Self::outer(i)] = di[i];
        }
        d[Self::outer(state::MOTOR_WORK)] += motor * y[state::THETA_DOT];
        // The friction's power on rotor and stator together: -F_t v_rel with the relative
        // whirl speed, plus the torque on the spin.
        d[Self::outer(state::FRICTION_WORK)] = if self.closed {
            c.friction_power_w(&k)
        } else {
            0.0
        };
        if let Some(i) = self.inner.slots.contact_dissipation {
            d[Self::outer(i)] = if self.closed {
                c.damping_dissipation_w()
            } else {
                0.0
            };
        }
        d[self.stator_dissipation_index()] = s.dissipation_w(xsd, ysd);
    }

    fn event_count(&self) -> usize {
        5
    }

    fn coupled_dimension(&self) -> usize {
        stator_state::AUDIT
    }

    fn switching_reads(&self) -> Option<&[usize]> {
        Some(&SWITCHING_READS)
    }

    fn search_hidden_crossings(&self, index: usize) -> bool {
        self.inner.search_hidden_crossings(index)
    }

    fn switching(&self, t: f64, y: &[f64], g: &mut [f64]) {
        // The rotor's own functions (R R' of the disk, psi', the section) read only 0..8.
        self.inner.switching(t, y, g);
        let r = self.kinematics(y).r;
        g[SwitchingFunction::Contact as usize] = self.contact_switching(y);
        g[SwitchingFunction::Runaway as usize] =
            r - self.inner.runaway_clearance_multiple * self.stator.clearance_m;
    }
}

impl Model for MovingStatorSystem {
    fn initial_state(&self) -> Vec<f64> {
        let yi = Model::initial_state(&self.inner);
        let mut y = vec![0.0; self.dimension()];
        for (i, v) in yi.into_iter().enumerate() {
            y[Self::outer(i)] = v;
        }
        y
    }

    fn audit_start(&self) -> usize {
        stator_state::AUDIT
    }

    fn rotor_angle_rad(&self, y: &[f64]) -> f64 {
        y[state::THETA]
    }

    fn speed_rad_s(&self, y: &[f64]) -> f64 {
        y[state::THETA_DOT]
    }

    fn probes(&self) -> &[ProbeInfo] {
        Model::probes(&self.inner)
    }

    fn probe(&self, y: &[f64], probe: usize) -> ProbeState {
        Model::probe(&self.inner, y, probe)
    }

    fn stators(&self) -> &[StatorInfo] {
        &self.stators
    }

    fn contact_closed(&self, _stator: usize) -> bool {
        self.closed
    }

    fn set_contact(&mut self, _stator: usize, closed: bool) {
        self.closed = closed;
    }

    /// A Kelvin-Voigt release at F_N = 0 leaves 0.5 k_s delta^2 in the contact spring: booked
    /// as contact dissipation, as for the fixed stator.
    fn contact_switched(&mut self, _stator: usize, y: &mut [f64]) {
        if let (Some(i), false) = (self.inner.slots.contact_dissipation, self.closed) {
            let r = self.kinematics(y).r;
            if r > self.stator.clearance_m {
                y[Self::outer(i)] += ContactForce::strain_energy_j(&self.stator, r);
            }
        }
    }

    fn set_contacts_from_state(&mut self, y: &[f64]) {
        self.closed = self.contact_switching(y) >= 0.0;
    }

    fn event_role(&self, index: usize) -> EventRole {
        self.inner.event_role(index)
    }

    fn set_section(&mut self, angle_rad: Option<f64>) {
        self.inner.set_section(angle_rad);
    }

    fn breakpoints_s(&self) -> Vec<f64> {
        self.inner.breakpoints_s()
    }

    fn enter_phase(&mut self, t_s: f64) {
        self.inner.enter_phase(t_s);
    }

    fn mechanical_energy_j(&self, y: &[f64]) -> f64 {
        let rotor = RotorSystem::mechanical_energy_j(&self.inner, &self.inner_state(y));
        let spring = if self.closed {
            ContactForce::strain_energy_j(&self.stator, self.kinematics(y).r)
        } else {
            0.0
        };
        let s = &self.support;
        rotor
            + spring
            + s.kinetic_energy_j(y[stator_state::X_DOT], y[stator_state::Y_DOT])
            + s.strain_energy_j(y[stator_state::X], y[stator_state::Y])
    }

    /// The rotor's audit with the contact spring on the relative penetration in the strain
    /// energy, and the stator's kinetic and strain energy and damping dissipation: the
    /// balance gains them on both sides.
    fn energy_audit(&self, y: &[f64], initial_j: f64) -> EnergyLedger {
        let mut a = self.inner.energy_audit(&self.inner_state(y), initial_j);
        let spring = if self.closed {
            ContactForce::strain_energy_j(&self.stator, self.kinematics(y).r)
        } else {
            0.0
        };
        let s = &self.support;
        let kinetic = s.kinetic_energy_j(y[stator_state::X_DOT], y[stator_state::Y_DOT]);
        let strain = s.strain_energy_j(y[stator_state::X], y[stator_state::Y]);
        let dissipated = y[self.stator_dissipation_index()];
        a.add_to("strain_j", spring);
        a.add("moving_stator.kinetic_j", TermRole::Held, kinetic);
        a.add("moving_stator.strain_j", TermRole::Held, strain);
        a.add(
            "moving_stator.dissipated_j",
            TermRole::Dissipated,
            dissipated,
        );
        let scale = [
            a.vibration_scale_j,
            a.term("strain_j"),
            kinetic,
            strain,
            dissipated,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        a.close(scale)
    }

    /// The 4-DOF rotor's columns, then the stator's displacement.
    fn columns(&self) -> Vec<Column> {
        let mut c = Model::columns(&self.inner);
        c.push(Column::real("stator_x_m"));
        c.push(Column::real("stator_y_m"));
        c
    }

    fn record(&self, t: f64, y: &[f64], row: &mut [f64]) {
        let n = row.len() - 2;
        self.inner.record(t, &self.inner_state(y), &mut row[..n]);
        let (c, _) = self.contact(y);
        let (_, motor) = if self.closed {
            self.contact_response(y, &c)
        } else {
            ([0.0; 4], 0.0)
        };
        // The rotor's columns with its contact open, mended: contact flag, normal force,
        // motor torque (a prescribed rotation's changes with the contact), friction torque.
        let cols = Model::columns(&self.inner);
        for (j, col) in cols.iter().enumerate() {
            match col.name.as_str() {
                "in_contact" => row[j] = f64::from(u8::from(self.closed)),
                "normal_force_n" => row[j] = c.normal_n,
                "motor_torque_nm" => row[j] += motor,
                "friction_torque_nm" => row[j] = c.friction_torque_nm,
                _ => {}
            }
        }
        row[n] = y[stator_state::X];
        row[n + 1] = y[stator_state::Y];
    }

    fn penetration_m(&self, y: &[f64], _stator: usize) -> f64 {
        self.kinematics(y).r - self.stator.clearance_m
    }

    fn normal_force_n(&self, y: &[f64], _stator: usize) -> f64 {
        self.contact(y).0.normal_n
    }

    fn observe(&mut self, t: f64, y: &[f64]) {
        let w = &mut self.inner.watch;
        w.psi_max_rad = w.psi_max_rad.max(y[state::PSI].abs());
        let v_rel = self
            .kinematics(y)
            .sliding_velocity_m_s(self.inner.eom.params.disk_radius_m);
        if self.closed
            && self.stator.friction_law == FrictionLaw::Paper
            && self.inner.watch.reverse_sliding_at.is_none()
            && v_rel < 0.0
        {
            self.inner.watch.reverse_sliding_at = Some(t);
        }
    }

    fn warnings(&self) -> Vec<String> {
        self.inner.warnings()
    }

    fn reported_state(&self, y: &[f64]) -> Vec<f64> {
        y[..stator_state::AUDIT].to_vec()
    }
}
