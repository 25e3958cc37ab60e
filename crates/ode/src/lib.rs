//! Adaptive explicit integrators for non-smooth ordinary differential equations.
//!
//! The crate knows nothing about the systems it integrates. A system implements
//! [`OdeSystem`]: its dimension, its right-hand side `f(t, y)` written into a caller's buffer,
//! and optionally switching functions `g_i(t, y)` whose sign changes are events.
//!
//! An [`Integrator`] advances one internal step per call to [`Integrator::step`] and says why it
//! returned ([`StepOutcome`]): an accepted step, an event located on the dense output, or the
//! requested stop time reached. What an event means is the caller's business; a caller that
//! changes its system at an event (a contact closing, say) calls [`Integrator::restart`] from
//! the located state, so that no step ever straddles a discontinuity of the right-hand side.
//!
//! Methods ([`Method`]):
//! - [`Method::Dop853`]: Dormand-Prince 8(5,3) with 7th-order dense output (the default);
//! - [`Method::Dopri5`]: Dormand-Prince 5(4) with Shampine's 4th-order dense output;
//! - [`Method::AdamsPece`]: variable-step Adams-Bashforth-Moulton predictor-corrector (PECE),
//!   4th-order predictor and 5th-order corrector, started and restarted with Dormand-Prince 5(4);
//! - [`Method::Rk4`]: classical Runge-Kutta at a fixed step, a reference for convergence studies.
//!
//! Event location: after every accepted step, each switching function is sampled at
//! [`Options::event_samples`] evenly spaced points of the dense output, and every sub-interval
//! whose end values differ in sign is refined with the Illinois method. Sampling inside the step
//! finds a pair of sign changes that a check of the step's end points alone would miss, as long
//! as the excursion is longer than the sample spacing; [`Options::max_step`] bounds that spacing
//! for the caller who knows the shortest event it must see.
//!
//! Dense output on demand: a caller that says when it will next ask for dense output
//! ([`Integrator::set_next_output_time`]) lets DOP853 skip forming it (three right-hand-side
//! calls and the interpolant's coefficients) in every step that holds neither that time nor a
//! possible sign change, found by screening the switching functions on a cheap interpolant with
//! an error bound. The events found are the same.

pub mod cpu;
mod dense_grid;
mod error;
mod events;
mod integrator;
mod methods;
mod norm;
mod options;
mod stats;
mod system;

pub use dense_grid::UniformGrid;
pub use error::OdeError;
pub use events::Direction;
pub use integrator::{Event, Integrator, StepOutcome};
pub use options::{AbsTol, Method, Options};
pub use stats::Stats;
pub use system::OdeSystem;
