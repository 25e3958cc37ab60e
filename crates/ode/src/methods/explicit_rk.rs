//! What the embedded explicit Runge-Kutta pairs share: the last step's end points, the stage
//! derivatives with the first-same-as-last evaluation, restarts and the step loop around the
//! controller (each pair writes its own stages with its rows as constants).

use super::Controller;
use crate::norm::InitialStep;
use crate::{OdeError, OdeSystem, Options, Stats};

/// State of an explicit Runge-Kutta pair between steps.
pub(crate) struct RkState {
    pub n: usize,
    /// Start and end of the last accepted step.
    pub t0: f64,
    pub t1: f64,
    /// Proposed next step size (0 until chosen).
    pub h: f64,
    pub y0: Vec<f64>,
    pub y1: Vec<f64>,
    /// Stage derivatives in blocks of `n`; block `fsal` holds f(t1, y1).
    pub k: Vec<f64>,
    pub ytmp: Vec<f64>,
    fsal: usize,
    order: u32,
}

impl RkState {
    /// State for `n` components, `blocks` stage blocks, FSAL block `fsal`, method `order`.
    pub(crate) fn new(n: usize, blocks: usize, fsal: usize, order: u32) -> Self {
        Self {
            n,
            t0: 0.0,
            t1: 0.0,
            h: 0.0,
            y0: vec![0.0; n],
            y1: vec![0.0; n],
            k: vec![0.0; blocks * n],
            ytmp: vec![0.0; n],
            fsal,
            order,
        }
    }

    /// Derivative at the end of the last step.
    pub(crate) fn f_end(&self) -> &[f64] {
        &self.k[self.fsal * self.n..(self.fsal + 1) * self.n]
    }

    /// Restarts at (t, y); keeps the step size of an earlier run, or chooses a first one.
    pub(crate) fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    ) {
        let (n, fsal) = (self.n, self.fsal);
        self.t0 = t;
        self.t1 = t;
        self.y0.copy_from_slice(y);
        self.y1.copy_from_slice(y);
        sys.rhs(t, y, &mut self.k[fsal * n..(fsal + 1) * n]);
        stats.rhs_calls += 1;
        if self.h <= 0.0 {
            self.h = opts.initial_step.unwrap_or_else(|| {
                InitialStep {
                    t0: t,
                    y0: y,
                    f0: &self.k[fsal * n..(fsal + 1) * n],
                    order: self.order,
                    rtol: opts.rtol,
                    atol: &opts.atol,
                    max_step: opts.max_step,
                    direction_limit: f64::INFINITY,
                }
                .choose(sys, stats)
            });
        }
    }

    /// One accepted step ending no later than `t_limit`: `trial(state, h, stats)` takes a
    /// trial step and returns its error norm. On failure the state stays at the step's start.
    pub(crate) fn advance<F>(
        &mut self,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
        control: &Controller,
        mut trial: F,
    ) -> Result<f64, OdeError>
    where
        F: FnMut(&mut Self, f64, &mut Stats) -> f64,
    {
        let (n, fsal) = (self.n, self.fsal);
        // Start from the end of the last step: y0 <- y1, k0 <- f(t1, y1). The old start's
        // buffer becomes y1's, which every trial overwrites whole (and a failure restores).
        self.t0 = self.t1;
        std::mem::swap(&mut self.y0, &mut self.y1);
        self.k.copy_within(fsal * n..(fsal + 1) * n, 0);
        let mut h = self.h;
        let t0 = self.t0;
        match control.run(t0, &mut h, t_limit, opts, stats, |h_try, stats| {
            trial(self, h_try, stats)
        }) {
            Ok(taken) => {
                self.h = h;
                self.t1 = if taken.landed { t_limit } else { t0 + taken.h };
                Ok(taken.h)
            }
            Err(f) => Err(self.fail(f.into_error(t0, &self.y0, opts))),
        }
    }

    /// Rolls back to the step's start (the trial overwrote y1) and passes `e` on.
    pub(crate) fn fail(&mut self, e: OdeError) -> OdeError {
        self.y1.copy_from_slice(&self.y0);
        self.t1 = self.t0;
        e
    }
}
