//! How a run ended.

use serde::Serialize;

/// Why a run stopped, in words a user understands.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Outcome {
    /// The end time was reached.
    Completed,
    /// R exceeded the runaway multiple of the clearance at `time_s`.
    Runaway {
        /// When (s).
        time_s: f64,
        /// The limit radius (m).
        radius_m: f64,
    },
    /// The contact stayed closed with backward whirl for the stop rule's duration.
    DryWhip {
        /// When the rule fired (s).
        time_s: f64,
        /// When the backward whirl in contact began (s).
        since_s: f64,
    },
    /// The integrator could not continue.
    SolverFailure {
        /// Time of the last good state (s).
        time_s: f64,
        /// The integrator's message.
        reason: String,
    },
    /// The wall-clock limit was reached.
    WallClockLimit {
        /// Simulated time reached (s).
        time_s: f64,
    },
    /// The run was interrupted (SIGINT or SIGTERM).
    Interrupted {
        /// Simulated time reached (s).
        time_s: f64,
    },
}

impl Outcome {
    /// Short code (`completed`, `runaway`, ...).
    pub fn code(&self) -> &'static str {
        match self {
            Self::Completed => "completed",
            Self::Runaway { .. } => "runaway",
            Self::DryWhip { .. } => "dry-whip",
            Self::SolverFailure { .. } => "solver-failure",
            Self::WallClockLimit { .. } => "wall-clock-limit",
            Self::Interrupted { .. } => "interrupted",
        }
    }

    /// A sentence describing the outcome.
    pub fn describe(&self) -> String {
        match self {
            Self::Completed => "completed: the end time was reached".into(),
            Self::Runaway { time_s, radius_m } => format!(
                "stopped at t = {time_s:.6} s: the rotor deflection reached {radius_m:.3e} m, beyond the runaway multiple of the clearance, where the elastic contact model is no longer credible"
            ),
            Self::DryWhip { time_s, since_s } => format!(
                "stopped at t = {time_s:.6} s: the rotor has stayed in contact with backward whirl since t = {since_s:.6} s (friction-driven dry whip)"
            ),
            Self::SolverFailure { time_s, reason } => {
                format!("solver failure at t = {time_s:.6} s: {reason}")
            }
            Self::WallClockLimit { time_s } => {
                format!("stopped at t = {time_s:.6} s: the wall-clock limit was reached")
            }
            Self::Interrupted { time_s } => {
                format!("interrupted at t = {time_s:.6} s; results up to that time are complete")
            }
        }
    }

    /// Whether the run ended as a fault (exit status 1) rather than by a physical stop rule.
    pub fn is_failure(&self) -> bool {
        matches!(
            self,
            Self::SolverFailure { .. } | Self::WallClockLimit { .. }
        )
    }
}
