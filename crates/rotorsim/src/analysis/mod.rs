//! Analyses beyond the paper, as functions of recorded trajectories: spectra and order
//! amplitudes, Poincare sections and response classification, the largest Lyapunov exponent,
//! constant-speed (steady) runs and start-up waterfalls.

pub mod bifurcation;
pub mod classify;
pub mod lyapunov;
pub mod spectrum;
pub mod steady;
pub mod steady_fe;
pub mod waterfall;
