//! The paper's 4-DOF rotor through the model interface: its state layout, switching
//! functions, records, energy audit and the warnings about where its equations stop holding.

use super::equations::Formulation;
use super::rub::{ContactForce, FrictionLaw};
use super::system::{coordinates, state, RotorSystem, SwitchingFunction};
use crate::interface::{
    Column, EnergyLedger, EventRole, Model, ProbeInfo, ProbeState, StatorInfo, TermRole,
};
use crate::simulate::Sample;
use crate::units::rad_s_to_rpm;

/// Largest |psi| (rad) for which the paper's linearised rotation A(psi) of eq (4) is taken to
/// hold: there cos(psi) = 1 and sin(psi) = psi are in error by 0.5% and 0.17%.
pub const PAPER_PSI_LIMIT_RAD: f64 = 0.1;

impl RotorSystem {
    /// Sliding velocity v_rel of the rim over the stator at state `y` (m/s).
    fn sliding_velocity(&self, y: &[f64]) -> f64 {
        let (q, qd) = coordinates(y);
        self.eom
            .contact_kinematics(&q, &qd)
            .sliding_velocity_m_s(self.eom.params.disk_radius_m)
    }
}

impl Model for RotorSystem {
    fn initial_state(&self) -> Vec<f64> {
        let mut y = RotorSystem::initial_state(self).to_vec();
        y.resize(self.slots.len, 0.0);
        y
    }

    fn audit_start(&self) -> usize {
        state::MOTOR_WORK
    }

    fn rotor_angle_rad(&self, y: &[f64]) -> f64 {
        y[state::THETA]
    }

    fn speed_rad_s(&self, y: &[f64]) -> f64 {
        y[state::THETA_DOT]
    }

    fn probes(&self) -> &[ProbeInfo] {
        &self.probes
    }

    #[inline]
    fn probe(&self, y: &[f64], _probe: usize) -> ProbeState {
        ProbeState {
            x_m: y[state::X],
            y_m: y[state::Y],
            x_dot_m_s: y[state::X_DOT],
            y_dot_m_s: y[state::Y_DOT],
            spin_rad_s: y[state::THETA_DOT] + y[state::PSI_DOT],
            psi_rad: y[state::PSI],
        }
    }

    fn stators(&self) -> &[StatorInfo] {
        &self.stators
    }

    fn contact_closed(&self, _stator: usize) -> bool {
        self.contact_closed
    }

    fn set_contact(&mut self, _stator: usize, closed: bool) {
        self.contact_closed = closed;
    }

    fn set_contacts_from_state(&mut self, y: &[f64]) {
        self.set_contact_from_state(y);
    }

    /// A Kelvin-Voigt contact released at F_N = 0 leaves its spring compressed by delta > 0:
    /// the 0.5 k_s delta^2 that leaves the mechanical energy there is the massless stator
    /// surface's relaxation through its dashpot, booked as contact dissipation.
    fn contact_switched(&mut self, _stator: usize, y: &mut [f64]) {
        if let (Some(i), Some(s), false) = (
            self.slots.contact_dissipation,
            self.eom.params.stator,
            self.contact_closed,
        ) {
            let delta = self.stator_radius_m(y) - s.clearance_m;
            if delta > 0.0 {
                y[i] += ContactForce::strain_energy_j(&s, self.stator_radius_m(y));
            }
        }
    }

    fn penetration_m(&self, y: &[f64], _stator: usize) -> f64 {
        let clearance = self.eom.params.stator.map_or(0.0, |s| s.clearance_m);
        self.stator_radius_m(y) - clearance
    }

    fn normal_force_n(&self, y: &[f64], _stator: usize) -> f64 {
        if self.contact_closed {
            self.forces(0.0, y).contact.normal_n
        } else {
            0.0
        }
    }

    fn event_role(&self, index: usize) -> EventRole {
        match SwitchingFunction::from_index(index) {
            Some(SwitchingFunction::Contact) if !self.stators.is_empty() => {
                EventRole::Contact { stator: 0 }
            }
            Some(SwitchingFunction::RadiusRate) => EventRole::RadiusRate { probe: 0 },
            Some(SwitchingFunction::TorsionRate) => EventRole::TorsionRate,
            Some(SwitchingFunction::Runaway) if !self.stators.is_empty() => {
                EventRole::Runaway { stator: 0 }
            }
            Some(SwitchingFunction::PoincareSection) if self.poincare_section_rad.is_some() => {
                EventRole::Section
            }
            _ => EventRole::Other,
        }
    }

    fn set_section(&mut self, angle_rad: Option<f64>) {
        self.poincare_section_rad = angle_rad;
    }

    fn breakpoints_s(&self) -> Vec<f64> {
        self.eom.drive.breakpoints_s()
    }

    fn enter_phase(&mut self, t_s: f64) {
        // The end of the speed ramp (Hold), or a table's knot (its next segment).
        self.drive_phase = self.eom.drive.phase_after(t_s);
    }

    fn mechanical_energy_j(&self, y: &[f64]) -> f64 {
        RotorSystem::mechanical_energy_j(self, y)
    }

    fn energy_audit(&self, y: &[f64], initial_j: f64) -> EnergyLedger {
        let (q, qd) = coordinates(y);
        let kinetic = self.eom.kinetic_energy_j(&q, &qd);
        let potential = self
            .has_external_loads()
            .then(|| self.eom.external_potential_j(&q));
        let strain = RotorSystem::mechanical_energy_j(self, y) - kinetic - potential.unwrap_or(0.0);
        let motor = y[state::MOTOR_WORK];
        let bearing = y[state::BEARING_DISSIPATION];
        let torsional = y[state::TORSIONAL_DISSIPATION];
        let cross = y[state::CROSS_COUPLING_WORK];
        let friction = y[state::FRICTION_WORK];
        let load = self.has_load().then(|| y[state::LOAD_WORK]);
        let contact = self.slots.contact_dissipation.map(|i| y[i]);
        let fluid = self.slots.fluid_stiffness_work.map(|i| y[i]);
        let p = &self.eom.params;
        let lateral_kinetic = 0.5
            * p.lateral_mass_kg()
            * (y[state::X_DOT] * y[state::X_DOT] + y[state::Y_DOT] * y[state::Y_DOT]);
        let disk_inertia = p.disk_inertia_kg_m2 + p.unbalance_mass_kg * p.eccentricity_sq();
        let torsional_kinetic = 0.5 * disk_inertia * y[state::PSI_DOT] * y[state::PSI_DOT];
        let vibration_scale = [
            lateral_kinetic,
            torsional_kinetic,
            strain,
            bearing,
            torsional,
            cross.abs(),
            friction.abs(),
            contact.unwrap_or(0.0),
            fluid.unwrap_or(0.0).abs(),
            potential.map_or(0.0, |v| {
                (v - self.eom.external_potential_j(&[0.0; 4])).abs()
            }),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        // The terms in the balance's order of summation (held: kinetic, strain, potential;
        // worked: motor - bearing - torsional + cross + friction - contact + fluid + load).
        let mut ledger = EnergyLedger::new(initial_j);
        ledger.add_unaudited("motor_work_j", TermRole::Work, motor, motor);
        ledger.add("kinetic_j", TermRole::Held, kinetic);
        ledger.add("strain_j", TermRole::Held, strain);
        ledger.add("bearing_dissipated_j", TermRole::Dissipated, bearing);
        ledger.add("torsional_dissipated_j", TermRole::Dissipated, torsional);
        ledger.add("cross_coupling_work_j", TermRole::Work, cross);
        ledger.add("friction_work_j", TermRole::Work, friction);
        if let Some(c) = contact {
            ledger.add("contact_dissipated_j", TermRole::Dissipated, c);
        }
        if let Some(f) = fluid {
            ledger.add("fluid_stiffness_work_j", TermRole::Work, f);
        }
        if let Some(v) = potential {
            ledger.add("external_potential_j", TermRole::Held, v);
        }
        if let Some(l) = load {
            ledger.add_unaudited("load_work_j", TermRole::Work, l, l);
        }
        ledger.close(vibration_scale)
    }

    fn columns(&self) -> Vec<Column> {
        Sample::columns()
    }

    fn record(&self, t: f64, y: &[f64], row: &mut [f64]) {
        let (q, qd) = coordinates(y);
        let (contact, motor_torque_nm) =
            self.eom
                .contact_and_motor_torque(t, &q, &qd, self.contact_closed, self.drive_phase);
        row.copy_from_slice(&[
            t,
            y[state::THETA],
            rad_s_to_rpm(y[state::THETA_DOT]),
            y[state::PSI],
            y[state::PSI_DOT],
            y[state::X],
            y[state::Y],
            y[state::X_DOT],
            y[state::Y_DOT],
            y[state::X].hypot(y[state::Y]),
            f64::from(u8::from(self.contact_closed)),
            contact.normal_n,
            motor_torque_nm,
            contact.friction_torque_nm,
        ]);
    }

    fn observe(&mut self, t: f64, y: &[f64]) {
        self.watch.psi_max_rad = self.watch.psi_max_rad.max(y[state::PSI].abs());
        let paper_friction = self
            .eom
            .params
            .stator
            .is_some_and(|s| s.friction_law == FrictionLaw::Paper);
        if self.contact_closed
            && paper_friction
            && self.watch.reverse_sliding_at.is_none()
            && self.sliding_velocity(y) < 0.0
        {
            self.watch.reverse_sliding_at = Some(t);
        }
    }

    fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        if let Some(t) = self.watch.reverse_sliding_at {
            w.push(format!(
                "the rim slid backward over the stator (v_rel < 0) from t = {t:.6} s: under \
                 stator.friction_law = \"paper\" the friction then does positive work; use \
                 \"sliding\" for friction that opposes the actual sliding"
            ));
        }
        if self.eom.params.formulation == Formulation::Paper
            && self.watch.psi_max_rad > PAPER_PSI_LIMIT_RAD
        {
            w.push(format!(
                "|psi| reached {:.3} rad, beyond {PAPER_PSI_LIMIT_RAD} rad where the paper's \
                 linearised rotation A(psi) holds: use formulation = \"exact-rotation\"",
                self.watch.psi_max_rad
            ));
        }
        w
    }

    fn reported_state(&self, y: &[f64]) -> Vec<f64> {
        y[..8].to_vec()
    }
    fn reported_state_names(&self) -> Vec<String> {
        [
            "theta_rad",
            "psi_rad",
            "x_m",
            "y_m",
            "theta_dot_rad_s",
            "psi_dot_rad_s",
            "x_dot_m_s",
            "y_dot_m_s",
        ]
        .map(String::from)
        .to_vec()
    }
}
