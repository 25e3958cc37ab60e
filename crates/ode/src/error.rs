//! Integration failures. Each carries the time and the last good state.

/// Why an integration could not continue.
#[derive(Debug, Clone, thiserror::Error)]
pub enum OdeError {
    /// The step size the error control asks for is below what floating point can resolve at `time`.
    #[error("step size underflow at t = {time} s (step {step:e} s)")]
    StepSizeTooSmall {
        /// Time of the last good state, in the system's time unit.
        time: f64,
        /// The step size that was refused.
        step: f64,
        /// The last good state.
        state: Vec<f64>,
    },
    /// The right-hand side produced a non-finite value that no step reduction could avoid.
    #[error("non-finite state or derivative near t = {time} s")]
    NonFiniteState {
        /// Time of the last good state.
        time: f64,
        /// The last good state.
        state: Vec<f64>,
    },
    /// More internal steps than [`crate::Options::max_steps`] allows.
    #[error("more than {max_steps} steps taken by t = {time} s")]
    TooManySteps {
        /// Time of the last good state.
        time: f64,
        /// The limit that was reached.
        max_steps: u64,
        /// The last good state.
        state: Vec<f64>,
    },
    /// Dense output asked for outside the last accepted step, where it would extrapolate.
    #[error("dense output at t = {t} is outside the last step [{start}, {end}]")]
    OutsideWindow {
        /// The time asked for.
        t: f64,
        /// Start of the last accepted step.
        start: f64,
        /// End of the last accepted step.
        end: f64,
    },
    /// Dense output asked for in a step whose dense output was not formed: the caller said,
    /// by [`crate::Integrator::set_next_output_time`], that it would not ask before a later time.
    #[error("dense output at t = {t} asked for in the step [{start}, {end}], which was told no output was due before t = {promised}")]
    DenseNotFormed {
        /// The time asked for.
        t: f64,
        /// Start of the last accepted step.
        start: f64,
        /// End of the last accepted step.
        end: f64,
        /// The next output time the caller had announced.
        promised: f64,
    },
    /// A stop time inside the step already taken (after an event): the step cannot be undone.
    #[error("stop time {t_stop} lies inside the step already taken, which ends at {step_end}; pass a stop time >= {step_end}, or restart at the stop time first")]
    StopInsideStep {
        /// The stop time asked for.
        t_stop: f64,
        /// End of the step already taken.
        step_end: f64,
    },
    /// An option or the initial state is unusable.
    #[error("invalid integrator option `{field}` = {value}: {allowed}")]
    InvalidOption {
        /// Name of the option.
        field: &'static str,
        /// The value given, as text.
        value: String,
        /// What is allowed.
        allowed: &'static str,
    },
}

impl OdeError {
    /// Time of the last good state (`NaN` for a misuse: an invalid option, a dense output
    /// outside the step, a stop time inside it).
    pub fn time(&self) -> f64 {
        match self {
            Self::StepSizeTooSmall { time, .. }
            | Self::NonFiniteState { time, .. }
            | Self::TooManySteps { time, .. } => *time,
            Self::OutsideWindow { .. }
            | Self::DenseNotFormed { .. }
            | Self::StopInsideStep { .. }
            | Self::InvalidOption { .. } => f64::NAN,
        }
    }

    /// The last good state, where there is one.
    pub fn last_state(&self) -> Option<&[f64]> {
        match self {
            Self::StepSizeTooSmall { state, .. }
            | Self::NonFiniteState { state, .. }
            | Self::TooManySteps { state, .. } => Some(state),
            Self::OutsideWindow { .. }
            | Self::DenseNotFormed { .. }
            | Self::StopInsideStep { .. }
            | Self::InvalidOption { .. } => None,
        }
    }
}
