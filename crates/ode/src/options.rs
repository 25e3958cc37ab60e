//! Method choice and integration options.

use crate::OdeError;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dormand-Prince 8(5,3), 7th-order dense output. The default.
    #[default]
    Dop853,
    /// Dormand-Prince 5(4), 4th-order dense output.
    Dopri5,
    /// Variable-step Adams-Bashforth-Moulton PECE (AB4 predictor, 5-node Adams-Moulton
    /// corrector), restarted with Dormand-Prince 5(4) steps.
    AdamsPece,
    /// Classical 4th-order Runge-Kutta at the fixed step [`Options::fixed_step`].
    Rk4,
}

impl Method {
    /// Order of the propagated solution.
    pub fn order(self) -> u32 {
        match self {
            Self::Dop853 => 8,
            Self::Dopri5 | Self::AdamsPece => 5,
            Self::Rk4 => 4,
        }
    }
}

/// Absolute tolerance: one value for all components, or one per component.
#[derive(Debug, Clone, PartialEq)]
pub enum AbsTol {
    /// The same absolute tolerance for every component.
    Scalar(f64),
    /// One absolute tolerance per component (length = system dimension).
    PerComponent(Vec<f64>),
}

impl AbsTol {
    /// Absolute tolerance of component `i`.
    #[inline]
    pub fn get(&self, i: usize) -> f64 {
        match self {
            Self::Scalar(a) => *a,
            Self::PerComponent(v) => v[i],
        }
    }
}

/// Integration options. `Default` gives rtol 1e-9, atol 1e-12, no step limit.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Relative tolerance (default 1e-9).
    pub rtol: f64,
    /// Absolute tolerance, in the units of each component (default 1e-12 for all).
    pub atol: AbsTol,
    /// Largest internal step (default: unlimited).
    pub max_step: f64,
    /// First step; `None` chooses it from the problem's scales (Hairer's heuristic).
    pub initial_step: Option<f64>,
    /// Fixed step size: disables error control (required by [`Method::Rk4`]).
    pub fixed_step: Option<f64>,
    /// Largest number of accepted plus rejected steps before [`OdeError::TooManySteps`]
    /// (default 100 000 000).
    pub max_steps: u64,
    /// Event time tolerance relative to the current step (default 1e-12); it never goes below
    /// four units of round-off of the event time.
    pub event_time_tol: f64,
    /// Points at which each switching function is sampled inside every step (default 4).
    pub event_samples: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            rtol: 1e-9,
            atol: AbsTol::Scalar(1e-12),
            max_step: f64::INFINITY,
            initial_step: None,
            fixed_step: None,
            max_steps: 100_000_000,
            event_time_tol: 1e-12,
            event_samples: 4,
        }
    }
}

impl Options {
    /// Checks the options against a system of dimension `n` and the chosen method.
    pub fn validate(&self, n: usize, method: Method) -> Result<(), OdeError> {
        let positive = |x: f64| x > 0.0;
        let unit_open = |x: f64| x > 0.0 && x < 1.0;
        let bad = |field, value: String, allowed| {
            Err(OdeError::InvalidOption {
                field,
                value,
                allowed,
            })
        };
        if !unit_open(self.rtol) {
            return bad("rtol", self.rtol.to_string(), "a number in (0, 1)");
        }
        match &self.atol {
            AbsTol::Scalar(a) if !a.is_finite() || *a < 0.0 => {
                return bad("atol", a.to_string(), "a finite number >= 0");
            }
            AbsTol::PerComponent(v) if v.len() != n => {
                return bad(
                    "atol",
                    format!("{} values", v.len()),
                    "one value per component",
                );
            }
            AbsTol::PerComponent(v) if v.iter().any(|a| !a.is_finite() || *a < 0.0) => {
                return bad("atol", format!("{v:?}"), "finite numbers >= 0");
            }
            _ => {}
        }
        if !positive(self.max_step) {
            return bad("max_step", self.max_step.to_string(), "a number > 0");
        }
        if let Some(h) = self.initial_step {
            if !(h.is_finite() && positive(h)) {
                return bad("initial_step", h.to_string(), "a finite number > 0");
            }
        }
        match self.fixed_step {
            Some(h) if !(h.is_finite() && positive(h)) => {
                return bad("fixed_step", h.to_string(), "a finite number > 0");
            }
            None if method == Method::Rk4 => {
                return bad("fixed_step", "none".into(), "RK4 needs a fixed step > 0");
            }
            _ => {}
        }
        if !unit_open(self.event_time_tol) {
            return bad(
                "event_time_tol",
                self.event_time_tol.to_string(),
                "a number in (0, 1)",
            );
        }
        if self.event_samples == 0 {
            return bad("event_samples", "0".into(), "at least 1");
        }
        Ok(())
    }
}
