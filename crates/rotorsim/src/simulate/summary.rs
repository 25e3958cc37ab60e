//! The run summary written to `summary.json`.

use super::outcome::Outcome;
use serde::Serialize;

/// Energy audit at the stop time (J). The balance: kinetic + strain - initial energy =
/// motor work - dissipated + cross-coupling work + friction work + residual.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EnergyAudit {
    /// Work done by the motor.
    pub motor_work_j: f64,
    /// Kinetic energy, eq (8).
    pub kinetic_j: f64,
    /// Shaft strain energy, eq (9), plus contact spring energy if the contact is closed.
    pub strain_j: f64,
    /// Energy dissipated by bearing and torsional damping.
    pub dissipated_j: f64,
    /// Of which by the direct bearing damping.
    pub bearing_dissipated_j: f64,
    /// Of which by the torsional damping.
    pub torsional_dissipated_j: f64,
    /// Work done on the rotor by the bearing cross-coupled stiffness.
    pub cross_coupling_work_j: f64,
    /// Work done on the rotor by rub friction (negative: dissipated).
    pub friction_work_j: f64,
    /// What the balance leaves over: a measure of integration error.
    pub residual_j: f64,
    /// The vibration energy scale the residual is to be judged against (J): the largest of
    /// the lateral kinetic energy 0.5 (M + m_u) |Z'|^2, the torsional kinetic energy
    /// 0.5 J_D' psi'^2, the strain energy and each dissipated or worked term. The rigid-body
    /// spin energy is left out: it is many orders larger and would hide the vibration terms.
    pub vibration_scale_j: f64,
}

impl EnergyAudit {
    /// The smallest audited term that is not zero (J): a residual must stay well below it for
    /// the balance to see that term at all.
    pub fn smallest_audited_term_j(&self) -> Option<f64> {
        [
            self.bearing_dissipated_j,
            self.torsional_dissipated_j,
            self.cross_coupling_work_j,
            self.friction_work_j,
        ]
        .into_iter()
        .map(f64::abs)
        .filter(|&v| v > 0.0)
        .min_by(f64::total_cmp)
    }
}

/// What the integrator did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SolverReport {
    /// Method name.
    pub method: String,
    /// Relative tolerance.
    pub rtol: f64,
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side calls.
    pub rhs_calls: u64,
    /// Events located.
    pub events: u64,
    /// Restarts (contact switches and drive breakpoints).
    pub restarts: u64,
}

/// Everything a user wants to know about a run, in one object.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// Case name.
    pub case: String,
    /// Outcome code: completed, runaway, dry-whip, solver-failure, wall-clock-limit, interrupted.
    pub outcome: String,
    /// The outcome in words.
    pub outcome_description: String,
    /// Outcome details.
    pub outcome_detail: Outcome,
    /// Time the run stopped (s).
    pub stop_time_s: f64,
    /// Largest radial deflection (m), located on the dense output.
    pub r_max_m: f64,
    /// When it occurred (s).
    pub t_at_r_max_s: f64,
    /// Rotor speed then (rpm).
    pub speed_at_r_max_rpm: f64,
    /// Number of contacts (onsets).
    pub contact_count: u64,
    /// Total time in contact (s).
    pub contact_time_s: f64,
    /// First onset (s), if any.
    pub first_contact_time_s: Option<f64>,
    /// Speed at the first onset (rpm), if any.
    pub first_contact_speed_rpm: Option<f64>,
    /// Largest penetration R - Delta (m).
    pub max_penetration_m: f64,
    /// Largest normal contact force (N).
    pub max_normal_force_n: f64,
    /// Largest |psi| (rad), located on the dense output.
    pub psi_max_abs_rad: f64,
    /// Speed at the stop time (rpm).
    pub final_speed_rpm: f64,
    /// Energy audit.
    pub energy: EnergyAudit,
    /// Solver statistics.
    pub solver: SolverReport,
    /// Solver wall time (s).
    pub wall_time_s: f64,
    /// Recorded grid rows.
    pub samples: u64,
    /// Warnings about the case.
    pub warnings: Vec<String>,
    /// State at the stop time: theta, psi, X, Y (rad, rad, m, m) and their rates.
    pub final_state: [f64; 8],
    /// rotorsim version.
    pub version: String,
}
