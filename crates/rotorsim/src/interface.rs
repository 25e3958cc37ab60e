//! The seam between the driver and the equations: what any rotor model offers so that one
//! driver can run it, record it, stop it and audit its energy.
//!
//! The pattern is diffsol's problem / method / solution split. A model (the problem) is an
//! [`ode::OdeSystem`] plus the meaning of its state and switching functions, given here by
//! [`Model`]; the integrators of `ode` (the method) know nothing of rotors; the driver in
//! `simulate` loops, switches contact modes at located events, applies the stop rules and
//! hands rows and contacts to a `RecordSink` (the solution). A new model is a new type
//! implementing [`Model`]: the driver, the records, the summary and the analyses need no edit.

use ode::OdeSystem;
use serde::Serialize;

pub use crate::energy_ledger::{EnergyLedger, EnergyTerm, TermRole};

/// What a switching function means to the driver.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventRole {
    /// Penetration R - Delta at stator `stator`: the contact closes where it rises through
    /// zero and opens where it falls.
    Contact {
        /// Index into [`Model::stators`].
        stator: usize,
    },
    /// R R' at probe `probe`: a local maximum of R where it falls through zero.
    RadiusRate {
        /// Index into [`Model::probes`].
        probe: usize,
    },
    /// A torsional rate: an extremum of a torsional deflection where it crosses zero.
    TorsionRate,
    /// R - (runaway multiple) Delta at stator `stator`: the run stops where it rises.
    Runaway {
        /// Index into [`Model::stators`].
        stator: usize,
    },
    /// sin(theta - theta_section): the rotor passes the Poincare section where it rises with
    /// cos(theta - theta_section) > 0.
    Section,
    /// A switching function the driver does not act on (the model may use it itself).
    Other,
}

impl EventRole {
    /// Whether a pair of sign changes hidden between two samples of a function in this role
    /// must be searched for ([`ode::OdeSystem::search_hidden_crossings`]): a contact that opens
    /// and closes, a runaway, a section crossed twice are physics that must not be lost; a
    /// pair of extrema of a radius or a torsion is only a wiggle. Every model's functions
    /// follow this one rule through their roles.
    pub fn hidden_pairs_matter(self) -> bool {
        matches!(
            self,
            Self::Contact { .. } | Self::Runaway { .. } | Self::Section
        )
    }
}

/// A place on the rotor whose lateral motion is recorded and summarised.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProbeInfo {
    /// Its name in outputs (`disk` for the 4-DOF rotor, `node2` for a finite-element node).
    pub label: String,
}

/// The motion at a probe.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ProbeState {
    /// Deflection X (m).
    pub x_m: f64,
    /// Deflection Y (m).
    pub y_m: f64,
    /// Velocity X' (m/s).
    pub x_dot_m_s: f64,
    /// Velocity Y' (m/s).
    pub y_dot_m_s: f64,
    /// Spin of the rotor section there, theta' + psi' (rad/s).
    pub spin_rad_s: f64,
    /// Torsional deflection psi there (rad); 0 where torsion is not modelled.
    pub psi_rad: f64,
}

impl ProbeState {
    /// Radius R = |(X, Y)| (m).
    pub fn radius_m(&self) -> f64 {
        self.x_m.hypot(self.y_m)
    }
}

/// A stator the rotor can rub.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StatorInfo {
    /// Its name in outputs; empty for a model with one unnamed stator (the paper's rotor),
    /// whose `contacts.csv` then has no stator column.
    pub label: String,
    /// The probe at the stator's plane.
    pub probe: usize,
    /// Radial clearance Delta (m).
    pub clearance_m: f64,
    /// Radial contact stiffness k_s (N/m).
    pub stiffness_n_per_m: f64,
}

/// A moving stator's share of the energy audit (J).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StatorEnergy {
    /// Kinetic energy 0.5 m_s (x_s'^2 + y_s'^2).
    pub kinetic_j: f64,
    /// Strain energy of its support, 0.5 (k_sx x_s^2 + k_sy y_s^2).
    pub strain_j: f64,
    /// Energy dissipated by its support damping, the integral of c_sx x_s'^2 + c_sy y_s'^2.
    pub dissipated_j: f64,
}

/// How a recorded column is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ColumnKind {
    /// A real number, in shortest round-trip form.
    Real,
    /// A flag, 0 or 1.
    Flag,
}

/// A recorded column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// Its name, with the unit (`x_m`, `x_node2_m`).
    pub name: String,
    /// How it is written.
    pub kind: ColumnKind,
}

impl Column {
    /// A real-valued column.
    pub fn real(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            kind: ColumnKind::Real,
        }
    }
    /// A 0/1 column.
    pub fn flag(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            kind: ColumnKind::Flag,
        }
    }
}

/// A rotor model the driver can run.
///
/// State: a flat vector of [`OdeSystem::dimension`] components whose layout the model owns;
/// the driver reads it only through the methods below. The energy-audit integrals are
/// trailing quadrature components ([`Model::audit_start`]..), which continuation zeroes.
/// Switching functions: [`OdeSystem::switching`], each given a meaning by
/// [`Model::event_role`]. Contact modes are the model's state, switched by the driver at
/// located events ([`Model::set_contact`]), so that no step straddles a change of force law.
pub trait Model: OdeSystem {
    /// The state at t = 0: at rest laterally and torsionally, at the drive's initial speed.
    fn initial_state(&self) -> Vec<f64>;
    /// Index of the first energy-audit component.
    fn audit_start(&self) -> usize;
    /// The rotor angle theta (rad).
    fn rotor_angle_rad(&self, y: &[f64]) -> f64;
    /// The rotor speed theta' (rad/s).
    fn speed_rad_s(&self, y: &[f64]) -> f64;

    /// The probes, in output order.
    fn probes(&self) -> &[ProbeInfo];
    /// The motion at probe `probe`.
    fn probe(&self, y: &[f64], probe: usize) -> ProbeState;

    /// The stators (none for a run without rub).
    fn stators(&self) -> &[StatorInfo];
    /// Whether the contact at stator `stator` is closed.
    fn contact_closed(&self, stator: usize) -> bool;
    /// Opens or closes the contact at stator `stator`.
    fn set_contact(&mut self, stator: usize, closed: bool);
    /// Called right after the driver switched the contact at stator `stator` at a located
    /// event, with the state there, before the integration restarts from it: a model whose
    /// contact holds energy that the switch releases books it here (a Kelvin-Voigt contact
    /// released at F_N = 0 with penetration left). Nothing by default.
    fn contact_switched(&mut self, _stator: usize, _y: &mut [f64]) {}
    /// Sets every contact from the state (for a run that starts from a state other than rest).
    fn set_contacts_from_state(&mut self, y: &[f64]) {
        for i in 0..self.stators().len() {
            let st = &self.stators()[i];
            let closed = self.probe(y, st.probe).radius_m() >= st.clearance_m;
            self.set_contact(i, closed);
        }
    }

    /// What switching function `index` means.
    fn event_role(&self, index: usize) -> EventRole;
    /// Places (or removes) the Poincare section at rotor angle `angle_rad`.
    fn set_section(&mut self, angle_rad: Option<f64>);

    /// Times where the drive's law changes (s), ascending; the driver restarts there.
    fn breakpoints_s(&self) -> Vec<f64>;
    /// Enters the drive phase that follows the breakpoint at `t_s`.
    fn enter_phase(&mut self, t_s: f64);

    /// Mechanical energy: kinetic, strain and closed contacts' spring energy (J).
    fn mechanical_energy_j(&self, y: &[f64]) -> f64;
    /// The energy audit at state `y` for the initial mechanical energy `initial_j`.
    fn energy_audit(&self, y: &[f64], initial_j: f64) -> EnergyLedger;

    /// The recorded columns (names with units), the first being `t_s`.
    fn columns(&self) -> Vec<Column>;
    /// The recorded row at (t, y), one value per column.
    fn record(&self, t: f64, y: &[f64], row: &mut [f64]);
    /// The penetration R - Delta at stator `stator` (m), negative while clear: the probe's
    /// radius minus the clearance unless the model's stator is off-centre or moving.
    fn penetration_m(&self, y: &[f64], stator: usize) -> f64 {
        let st = &self.stators()[stator];
        self.probe(y, st.probe).radius_m() - st.clearance_m
    }
    /// The normal force at stator `stator` if its contact is closed (N).
    fn normal_force_n(&self, y: &[f64], stator: usize) -> f64 {
        let st = &self.stators()[stator];
        if self.contact_closed(stator) {
            st.stiffness_n_per_m * (self.probe(y, st.probe).radius_m() - st.clearance_m)
        } else {
            0.0
        }
    }

    /// Called after every accepted step or event at (t, y), for the model's own watch
    /// (warnings about the validity of its equations).
    fn observe(&mut self, _t: f64, _y: &[f64]) {}
    /// Warnings gathered while running.
    fn warnings(&self) -> Vec<String> {
        Vec::new()
    }
    /// The final state's components worth reporting in `summary.json` (`final_state`).
    fn reported_state(&self, y: &[f64]) -> Vec<f64>;
    /// The names, with units, of [`Model::reported_state`]'s components, in order
    /// (`final_state_names` in `summary.json`); by default `state_0`, `state_1`, ...
    fn reported_state_names(&self) -> Vec<String> {
        let n = self.reported_state(&vec![0.0; self.dimension()]).len();
        (0..n).map(|i| format!("state_{i}")).collect()
    }
}
