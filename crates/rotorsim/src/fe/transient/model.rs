//! [`FeTransient`] as a [`Model`]: its switching functions, records and energy audit.
//!
//! Switching functions, in order: per stator the penetration R - Delta at its node, per
//! stator the runaway R - (multiple) Delta, per probe R R' (exact maxima), per probe psi'
//! (torsional extrema), the Poincare section sin(theta - theta_section), and per moving
//! stator the rate of the node's radius about the ring (`moving_stator.rs`).

use super::equations::SharedMotions;
use super::FeTransient;
use crate::interface::{
    Column, EnergyLedger, EventRole, Model, ProbeInfo, ProbeState, StatorInfo, TermRole,
};
use crate::units::rad_s_to_rpm;
use ode::OdeSystem;

/// Audit slots after the coordinates: the motor's and load's work less the rigid spin
/// energy, bearing dissipation, torsional dissipation, bearing stiffness (cross-coupling)
/// work, friction work, load work, the rigid spin energy gained integral J theta'' theta' dt.
pub(crate) const AUDIT_LEN: usize = 7;

/// Where the parts of the state sit, fixed at construction: theta, eta (m), theta', eta' (m),
/// 4 per moving stator's ring, the `AUDIT_LEN` audit slots, then only where present the contact
/// damping's dissipation, the rings' support dissipation and the residual-flexibility work,
/// and one slot per force element's own ledger term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StateLayout {
    /// The first audit slot.
    pub(crate) audit: usize,
    /// The contact damping's dissipation integral (some stator has contact damping).
    pub(crate) contact_dissipation: Option<usize>,
    /// The rings' support dampers' dissipation integral (some stator moves).
    pub(crate) ring_dissipation: Option<usize>,
    /// The contact forces' work on the residual shift (static correction and a stator).
    pub(crate) residual_work: Option<usize>,
    /// The force elements' own ledger terms, one slot each from here.
    pub(crate) element_terms: usize,
    /// The state's length.
    pub(crate) len: usize,
}

impl StateLayout {
    pub(crate) fn new(
        m: usize,
        rings: usize,
        contact_damping: bool,
        residual_work: bool,
        element_terms: usize,
    ) -> Self {
        let audit = 2 * m + 2 + 4 * rings;
        let mut len = audit + AUDIT_LEN;
        let mut slot = |present: bool| {
            present.then(|| {
                len += 1;
                len - 1
            })
        };
        let contact_dissipation = slot(contact_damping);
        let ring_dissipation = slot(rings > 0);
        let residual_work = slot(residual_work);
        let first_element_term = len;
        len += element_terms;
        Self {
            audit,
            contact_dissipation,
            ring_dissipation,
            residual_work,
            element_terms: first_element_term,
            len,
        }
    }
}

impl FeTransient {
    /// Stator `stator`'s normal force at the kinematics `kin` (N): 0 while it is open.
    fn closed_normal_force_n(&self, kin: &crate::model::ContactKinematics, stator: usize) -> f64 {
        if !self.closed[stator] {
            return 0.0;
        }
        let st = &self.fe_stators[stator];
        crate::model::ContactForce::closed(&st.stator, st.contact_radius_m, kin).normal_n
    }

    /// Stator `k`'s contact and runaway switching functions.
    #[inline]
    fn stator_functions(&self, y: &[f64], k: usize, shared: &SharedMotions) -> (f64, f64) {
        let st = &self.fe_stators[k];
        let kin = self.stator_kinematics(y, k, shared);
        (
            st.stator.contact_switching(&kin),
            kin.r - self.runaway_clearance_multiple * st.stator.clearance_m,
        )
    }

    /// Probe `p`'s functions: R R' (zero at R's extrema) and psi' (at psi's).
    #[inline]
    fn probe_functions(&self, y: &[f64], p: usize, shared: &SharedMotions) -> (f64, f64) {
        let nm = self.probe_motion(y, p, shared);
        (nm.x * nm.xd + nm.y * nm.yd, nm.psid)
    }

    /// The Poincare section's function sin(theta - angle), -1 without a section.
    #[inline]
    fn section_function(&self, y: &[f64]) -> f64 {
        self.poincare_section_rad.map_or(-1.0, |s| (y[0] - s).sin())
    }

    /// The first audit slot: after theta, eta, theta', eta' and the moving stators' rings.
    #[inline]
    pub(crate) fn audit_index(&self) -> usize {
        self.layout.audit
    }
}

impl OdeSystem for FeTransient {
    fn dimension(&self) -> usize {
        self.layout.len
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.evaluate(t, y, d, None);
    }
    fn event_count(&self) -> usize {
        2 * self.fe_stators.len() + 2 * self.probe_sites.len() + 1 + self.ring_count()
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        let ns = self.fe_stators.len();
        let np = self.probe_sites.len();
        let shared = self.shared_motions(y);
        for k in 0..ns {
            (g[k], g[ns + k]) = self.stator_functions(y, k, &shared);
        }
        for p in 0..np {
            (g[2 * ns + p], g[2 * ns + np + p]) = self.probe_functions(y, p, &shared);
        }
        g[2 * ns + 2 * np] = self.section_function(y);
        if self.ring_count() > 0 {
            self.ring_switching(y, &mut g[2 * ns + 2 * np + 1..], &shared);
        }
    }
    /// A stator's or a probe's function forms the shared motions and that one site's
    /// kinematics only (the event refinement's iterations); the section's needs none, and the
    /// moving stators' rings are all formed together.
    fn switching_one(&self, t: f64, y: &[f64], i: usize, g: &mut [f64]) -> f64 {
        let ns = self.fe_stators.len();
        let np = self.probe_sites.len();
        if i < 2 * ns {
            let (contact, runaway) = self.stator_functions(y, i % ns, &self.shared_motions(y));
            return if i < ns { contact } else { runaway };
        }
        if i < 2 * ns + 2 * np {
            let p = (i - 2 * ns) % np;
            let (radius_rate, psi_rate) = self.probe_functions(y, p, &self.shared_motions(y));
            return if i < 2 * ns + np {
                radius_rate
            } else {
                psi_rate
            };
        }
        if i == 2 * ns + 2 * np {
            return self.section_function(y);
        }
        self.switching(t, y, g);
        g[i]
    }
    fn coupled_dimension(&self) -> usize {
        self.audit_index()
    }
    /// The switching functions read the coordinates, the rotor's speed (the residual shifts'
    /// unbalance load) and the rings, never the audit integrals.
    fn switching_reads(&self) -> Option<&[usize]> {
        Some(&self.switching_reads)
    }
    /// By the function's role ([`EventRole::hidden_pairs_matter`]), as in the 4-DOF model.
    fn search_hidden_crossings(&self, index: usize) -> bool {
        self.event_role(index).hidden_pairs_matter()
    }
}

impl Model for FeTransient {
    fn initial_state(&self) -> Vec<f64> {
        let mut y = vec![0.0; self.dimension()];
        y[self.basis.m + 1] = self.drive.initial_speed_rad_s();
        if let Some(eta) = &self.initial_eta {
            y[1..=self.basis.m].copy_from_slice(eta);
        }
        y
    }
    fn audit_start(&self) -> usize {
        self.audit_index()
    }
    fn rotor_angle_rad(&self, y: &[f64]) -> f64 {
        y[0]
    }
    fn speed_rad_s(&self, y: &[f64]) -> f64 {
        y[self.basis.m + 1]
    }
    fn probes(&self) -> &[ProbeInfo] {
        &self.probes
    }
    fn probe(&self, y: &[f64], probe: usize) -> ProbeState {
        let nm = self.probe_motion(y, probe, &self.shared_motions(y));
        ProbeState {
            x_m: nm.x,
            y_m: nm.y,
            x_dot_m_s: nm.xd,
            y_dot_m_s: nm.yd,
            spin_rad_s: self.speed_rad_s(y) + nm.psid,
            psi_rad: nm.psi,
        }
    }
    fn stators(&self) -> &[StatorInfo] {
        &self.stators
    }
    fn contact_closed(&self, stator: usize) -> bool {
        self.closed[stator]
    }
    fn set_contact(&mut self, stator: usize, closed: bool) {
        self.closed[stator] = closed;
    }
    fn set_contacts_from_state(&mut self, y: &[f64]) {
        for k in 0..self.fe_stators.len() {
            self.closed[k] = self.stator_switching(y, k) >= 0.0;
        }
    }
    /// A Kelvin-Voigt release at F_N = 0 leaves 0.5 k_s delta^2 in the contact spring: booked
    /// as contact dissipation, as in the 4-DOF model.
    fn contact_switched(&mut self, stator: usize, y: &mut [f64]) {
        if let (Some(i), false) = (self.contact_dissipation_index(), self.closed[stator]) {
            let st = &self.fe_stators[stator].stator;
            let r = self.stator_kinematics(y, stator, &self.shared_motions(y)).r;
            if r > st.clearance_m {
                y[i] += crate::model::ContactForce::strain_energy_j(st, r);
            }
        }
    }
    /// The true penetration: with the static correction, the contact law's less the node's
    /// residual deflection under the normal force, rho F_N.
    fn penetration_m(&self, y: &[f64], stator: usize) -> f64 {
        let kin = self.stator_kinematics(y, stator, &self.shared_motions(y));
        let delta = kin.r - self.fe_stators[stator].stator.clearance_m;
        match &self.correction {
            Some(c) => {
                delta - c.compliance_m_per_n[stator] * self.closed_normal_force_n(&kin, stator)
            }
            None => delta,
        }
    }
    fn normal_force_n(&self, y: &[f64], stator: usize) -> f64 {
        let kin = self.stator_kinematics(y, stator, &self.shared_motions(y));
        self.closed_normal_force_n(&kin, stator)
    }
    fn event_role(&self, index: usize) -> EventRole {
        let ns = self.fe_stators.len();
        let np = self.probe_sites.len();
        if index < ns {
            EventRole::Contact { stator: index }
        } else if index < 2 * ns {
            EventRole::Runaway { stator: index - ns }
        } else if index < 2 * ns + np {
            EventRole::RadiusRate {
                probe: index - 2 * ns,
            }
        } else if index < 2 * ns + 2 * np {
            EventRole::TorsionRate
        } else if index > 2 * ns + 2 * np {
            // A moving stator's relative radius rate: its deepest penetration.
            EventRole::RadiusRate {
                probe: self.stators[self.ring_stator(index - 2 * ns - 2 * np - 1)].probe,
            }
        } else if self.poincare_section_rad.is_some() {
            EventRole::Section
        } else {
            EventRole::Other
        }
    }
    fn set_section(&mut self, angle_rad: Option<f64>) {
        self.poincare_section_rad = angle_rad;
    }
    fn breakpoints_s(&self) -> Vec<f64> {
        self.drive.breakpoints_s()
    }
    fn enter_phase(&mut self, t_s: f64) {
        self.drive_phase = self.drive.phase_after(t_s);
    }
    /// The energy of the motion relative to the rigid spin: T - 1/2 J theta'^2 + V (J). The
    /// rigid spin's 1/2 J theta'^2 (3e5 J for jeffcott-fe at 10 000 rpm against a vibration
    /// of 2e-3 J) is balanced apart, analytically, so that the audit's residual is not its
    /// roundoff.
    fn mechanical_energy_j(&self, y: &[f64]) -> f64 {
        let rotor = self.kinetic_energy_j(y).0
            + self.strain_energy_j(y)
            + self.gravity_potential_j(y).unwrap_or(0.0);
        match self.ring_energy(y) {
            Some(s) => rotor + s.kinetic_j + s.strain_j,
            None => rotor,
        }
    }
    fn energy_audit(&self, y: &[f64], initial_j: f64) -> EnergyLedger {
        let (kinetic_relative, deflection_kinetic) = self.kinetic_energy_j(y);
        let strain = self.strain_energy_j(y);
        let a = self.audit_index();
        let (motor_vib, bearing, torsional, cross, friction, load, rigid) = (
            y[a],
            y[a + 1],
            y[a + 2],
            y[a + 3],
            y[a + 4],
            y[a + 5],
            y[a + 6],
        );
        let w = self.speed_rad_s(y);
        let spin = 0.5 * self.j_total * w * w;
        let contact = self.contact_dissipation_index().map(|i| y[i]);
        let residual_work = self.residual_work_index().map(|i| y[i]);
        // Reported in full: the kinetic energy with the rigid spin 1/2 J theta'^2, the
        // motor's work, and the initial energy with the spin it started with; balanced
        // without the spin and the work J theta'' theta' that gave it (the motor slot holds
        // the motor's and the load's work less that), so the load is balanced with the motor.
        let mut ledger =
            EnergyLedger::new(initial_j).with_initial_apart(initial_j + spin - rigid, initial_j);
        ledger.add_unaudited(
            "motor_work_j",
            TermRole::Work,
            motor_vib + rigid - load,
            motor_vib,
        );
        ledger.add_apart(
            "kinetic_j",
            TermRole::Held,
            kinetic_relative + spin,
            kinetic_relative,
        );
        ledger.add("strain_j", TermRole::Held, strain);
        let potential = self.gravity_potential_j(y);
        if let Some(v) = potential {
            ledger.add("external_potential_j", TermRole::Held, v);
        }
        ledger.add("bearing_dissipated_j", TermRole::Dissipated, bearing);
        ledger.add("torsional_dissipated_j", TermRole::Dissipated, torsional);
        ledger.add("cross_coupling_work_j", TermRole::Work, cross);
        ledger.add("friction_work_j", TermRole::Work, friction);
        if self.load.is_some() {
            ledger.add_unaudited("load_work_j", TermRole::Work, load, 0.0);
        }
        if let Some(c) = contact {
            ledger.add("contact_dissipated_j", TermRole::Dissipated, c);
        }
        if let Some(r) = residual_work {
            ledger.add_unaudited("residual_flexibility_work_j", TermRole::Work, r, r);
        }
        let mut scale = [
            deflection_kinetic,
            strain,
            bearing,
            torsional,
            cross.abs(),
            friction.abs(),
            contact.unwrap_or(0.0),
            residual_work.map_or(0.0, f64::abs),
            potential.map_or(0.0, f64::abs),
        ]
        .into_iter()
        .fold(0.0, f64::max);
        // The force elements' own terms (elements.rs).
        let first = self.layout.element_terms;
        for (k, term) in self.element_terms().enumerate() {
            let v = y[first + k];
            ledger.add(term.key.clone(), term.role, v);
            scale = scale.max(v.abs());
        }
        // Moving stators: their rings' kinetic and support strain energy on the energy's
        // side, their dampers' dissipation on the losses' (the contact's joint power on node
        // and ring is already the relative one in the slots above).
        if let Some(s) = self.ring_energy(y) {
            ledger.add("moving_stator.kinetic_j", TermRole::Held, s.kinetic_j);
            ledger.add("moving_stator.strain_j", TermRole::Held, s.strain_j);
            ledger.add(
                "moving_stator.dissipated_j",
                TermRole::Dissipated,
                s.dissipated_j,
            );
            scale = [scale, s.kinetic_j, s.strain_j, s.dissipated_j]
                .into_iter()
                .fold(0.0, f64::max);
        }
        ledger.close(scale)
    }
    fn columns(&self) -> Vec<Column> {
        let mut c = vec![
            Column::real("t_s"),
            Column::real("theta_rad"),
            Column::real("speed_rpm"),
            Column::real("motor_torque_nm"),
        ];
        for p in &self.probes {
            let l = &p.label;
            c.push(Column::real(format!("x_{l}_m")));
            c.push(Column::real(format!("y_{l}_m")));
            c.push(Column::real(format!("r_{l}_m")));
            c.push(Column::real(format!("psi_{l}_rad")));
        }
        for s in &self.stators {
            let l = &s.label;
            c.push(Column::flag(format!("in_contact_{l}")));
            c.push(Column::real(format!("normal_force_{l}_n")));
            c.push(Column::real(format!("friction_torque_{l}_nm")));
        }
        for (s, slot) in self.stators.iter().zip(&self.ring_slots) {
            if slot.is_some() {
                c.push(Column::real(format!("stator_x_{}_m", s.label)));
                c.push(Column::real(format!("stator_y_{}_m", s.label)));
            }
        }
        if self.probe_velocities {
            for p in &self.probes {
                let l = &p.label;
                c.push(Column::real(format!("x_dot_{l}_m_s")));
                c.push(Column::real(format!("y_dot_{l}_m_s")));
                c.push(Column::real(format!("psi_dot_{l}_rad_s")));
            }
        }
        c
    }
    fn record(&self, t: f64, y: &[f64], row: &mut [f64]) {
        let mut d = vec![0.0; y.len()];
        let mut contacts = vec![crate::model::ContactForce::default(); self.fe_stators.len()];
        let motor = self.evaluate(t, y, &mut d, Some(&mut contacts));
        row[0] = t;
        row[1] = y[0];
        row[2] = rad_s_to_rpm(self.speed_rad_s(y));
        row[3] = motor;
        let mut k = 4;
        let shared = self.shared_motions(y);
        let mut rates = Vec::new();
        for p in 0..self.probe_sites.len() {
            let nm = self.probe_motion(y, p, &shared);
            row[k..k + 4].copy_from_slice(&[nm.x, nm.y, nm.x.hypot(nm.y), nm.psi]);
            k += 4;
            if self.probe_velocities {
                rates.extend([nm.xd, nm.yd, nm.psid]);
            }
        }
        for (i, c) in contacts.iter().enumerate() {
            row[k] = f64::from(u8::from(self.closed[i]));
            row[k + 1] = c.normal_n;
            row[k + 2] = c.friction_torque_nm;
            k += 3;
        }
        for i in self.ring_slots.iter().flatten() {
            row[k] = y[*i];
            row[k + 1] = y[*i + 1];
            k += 2;
        }
        row[k..k + rates.len()].copy_from_slice(&rates);
    }
    fn observe(&mut self, _t: f64, y: &[f64]) {
        for i in 0..self.probe_sites.len() {
            let s = self.probe_sites[i];
            self.psi_max_rad = self.psi_max_rad.max(self.node_motion(y, &s).psi.abs());
        }
    }
    fn reported_state(&self, y: &[f64]) -> Vec<f64> {
        let m = self.basis.m;
        vec![y[0], y[m + 1]]
    }
    fn reported_state_names(&self) -> Vec<String> {
        vec!["theta_rad".into(), "theta_dot_rad_s".into()]
    }
}

#[cfg(test)]
mod tests {
    use super::{StateLayout, AUDIT_LEN};

    /// The optional slots follow the audit in a fixed order, each present one taking the
    /// next index, so that no two parts of the state overlap.
    #[test]
    fn optional_slots_follow_the_audit_without_overlap() {
        let all = StateLayout::new(3, 2, true, true, 2);
        assert_eq!(all.audit, 2 * 3 + 2 + 8);
        let first = all.audit + AUDIT_LEN;
        assert_eq!(
            (
                all.contact_dissipation,
                all.ring_dissipation,
                all.residual_work
            ),
            (Some(first), Some(first + 1), Some(first + 2))
        );
        assert_eq!((all.element_terms, all.len), (first + 3, first + 5));
        let some = StateLayout::new(3, 0, false, true, 0);
        assert_eq!(some.audit, 8);
        assert_eq!(
            (
                some.contact_dissipation,
                some.ring_dissipation,
                some.residual_work
            ),
            (None, None, Some(8 + AUDIT_LEN))
        );
        assert_eq!(some.len, 8 + AUDIT_LEN + 1);
    }
}
