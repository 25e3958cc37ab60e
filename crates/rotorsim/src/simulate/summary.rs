//! The run summary written to `summary.json`.

use super::outcome::Outcome;
use crate::interface::EnergyLedger;
use serde::Serialize;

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
    /// Largest radial deflection over every probe (m), located on the dense output.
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
    pub energy: EnergyLedger,
    /// Solver statistics.
    pub solver: SolverReport,
    /// Solver wall time (s).
    pub wall_time_s: f64,
    /// Recorded grid rows.
    pub samples: u64,
    /// Warnings about the case.
    pub warnings: Vec<String>,
    /// State at the stop time: for the 4-DOF rotor theta, psi, X, Y (rad, rad, m, m) and
    /// their rates.
    pub final_state: Vec<f64>,
    /// The names (with units) of `final_state`'s components, in order.
    pub final_state_names: Vec<String>,
    /// R_max with its time and speed at each probe (the top-level `r_max_m` keys report the
    /// largest of them).
    pub probes: Vec<ProbeSummary>,
    /// A finite-element run's estimate of its modal reduction's error (absent for the
    /// 4-DOF model and the full order).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reduction: Option<crate::fe::transient::ReductionError>,
    /// rotorsim version.
    pub version: String,
}

/// The largest deflection at one probe.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProbeSummary {
    /// The probe's name.
    pub probe: String,
    /// Largest radial deflection (m), located on the dense output.
    pub r_max_m: f64,
    /// When it occurred (s).
    pub t_at_r_max_s: f64,
    /// Rotor speed then (rpm).
    pub speed_at_r_max_rpm: f64,
}
