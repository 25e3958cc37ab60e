//! The conformance harness shared by every integrator test: problems with known answers and a
//! driver that runs any method on them.
#![allow(dead_code)]

use ode::{Integrator, Method, OdeSystem, Options, StepOutcome};

/// Every method, with the options that make it adaptive (or fixed-step for RK4).
pub fn all_methods(rtol: f64, atol: f64, rk4_step: f64) -> Vec<(Method, Options)> {
    let adaptive = Options {
        rtol,
        atol: ode::AbsTol::Scalar(atol),
        ..Options::default()
    };
    vec![
        (Method::Dop853, adaptive.clone()),
        (Method::Dopri5, adaptive.clone()),
        (Method::AdamsPece, adaptive.clone()),
        (
            Method::Rk4,
            Options {
                fixed_step: Some(rk4_step),
                ..adaptive
            },
        ),
    ]
}

/// Options for a fixed-step run of any method.
pub fn fixed(h: f64) -> Options {
    Options {
        fixed_step: Some(h),
        ..Options::default()
    }
}

/// A problem with a closed-form solution.
pub trait Exact: OdeSystem {
    fn y0(&self) -> Vec<f64>;
    fn exact(&self, t: f64) -> Vec<f64>;
}

/// y'' = -w^2 y, y(0) = 1, y'(0) = 0.
pub struct Harmonic {
    pub omega: f64,
}

impl OdeSystem for Harmonic {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = -self.omega * self.omega * y[0];
    }
}

impl Exact for Harmonic {
    fn y0(&self) -> Vec<f64> {
        vec![1.0, 0.0]
    }
    fn exact(&self, t: f64) -> Vec<f64> {
        let w = self.omega;
        vec![(w * t).cos(), -w * (w * t).sin()]
    }
}

/// y' = cos t, y(0) = 0: a right-hand side of time alone, which exposes wrong nodes c_i.
pub struct Cosine;

impl OdeSystem for Cosine {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, _y: &[f64], d: &mut [f64]) {
        d[0] = t.cos();
    }
}

impl Exact for Cosine {
    fn y0(&self) -> Vec<f64> {
        vec![0.0]
    }
    fn exact(&self, t: f64) -> Vec<f64> {
        vec![t.sin()]
    }
}

/// y' = y cos t, y(0) = 1: nonlinear in (t, y) together, solution exp(sin t).
pub struct ExpSin;

impl OdeSystem for ExpSin {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[0] * t.cos();
    }
}

impl Exact for ExpSin {
    fn y0(&self) -> Vec<f64> {
        vec![1.0]
    }
    fn exact(&self, t: f64) -> Vec<f64> {
        vec![t.sin().exp()]
    }
}

/// Integrates to `t_end`, ignoring events; returns the final state and the integrator.
pub fn run_to<S: OdeSystem>(
    sys: &S,
    method: Method,
    opts: Options,
    y0: &[f64],
    t_end: f64,
) -> (Vec<f64>, Integrator) {
    let mut integ = Integrator::new(sys, method, opts, 0.0, y0).expect("valid options");
    loop {
        match integ.step(sys, t_end).expect("integration succeeds") {
            StepOutcome::Stopped { .. } => break,
            StepOutcome::Step { .. } | StepOutcome::Event(_) => {}
        }
    }
    (integ.y().to_vec(), integ)
}

/// Largest absolute component error.
pub fn max_err(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Observed order from errors at step h and h/2.
pub fn observed_order(e_h: f64, e_half: f64) -> f64 {
    (e_h / e_half).log2()
}

pub mod jeffcott;
