//! Counts of what the integrator did.

/// Step statistics, cumulative over the life of an [`crate::Integrator`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted internal steps.
    pub accepted: u64,
    /// Rejected step attempts (error too large or non-finite trial state).
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub rhs_calls: u64,
    /// Events located.
    pub events: u64,
    /// Restarts requested by the caller.
    pub restarts: u64,
    /// Accepted steps whose dense output was formed (with [`crate::Integrator::set_next_output_time`],
    /// only the steps holding an output time or a possible event; otherwise every step).
    pub dense_formed: u64,
}
