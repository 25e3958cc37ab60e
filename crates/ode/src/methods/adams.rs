//! Variable-step Adams-Bashforth-Moulton predictor-corrector in PECE mode.
//!
//! The predictor is the 4-step Adams-Bashforth formula on the last four derivative values; the
//! corrector is the Adams-Moulton formula on the predicted derivative and the same four values
//! (5 nodes, order 5). Both are built for arbitrary node spacing by integrating the Lagrange
//! interpolant of the derivatives, so the step size may change at every step. The local error
//! is estimated by the predictor-corrector difference (Milne's device), which is the
//! predictor's error and so bounds the corrector's. The history is started, and restarted after
//! every [`crate::Integrator::restart`], with three Dormand-Prince 5(4) steps. The dense output
//! integrates the corrector's interpolant from the step start, so it is continuous with the
//! accepted state and of the corrector's order.

use super::{all_finite, Controller, Dopri5, StepMethod};
use crate::norm::rms_error;
use crate::{OdeError, OdeSystem, Options, Stats};

/// Derivative values in the predictor.
const K: usize = 4;

/// Past times and derivatives, newest first (`K + 1` slots: the extra one keeps the previous
/// step's oldest value for the dense output).
struct History {
    t: [f64; K + 1],
    f: Vec<Vec<f64>>,
    /// Valid entries.
    count: usize,
}

impl History {
    /// Makes room for a newest entry at time `t` and returns its derivative slot.
    fn push(&mut self, t: f64) -> &mut [f64] {
        self.t.rotate_right(1);
        self.f.rotate_right(1);
        self.t[0] = t;
        self.count = (self.count + 1).min(K + 1);
        &mut self.f[0]
    }
}

/// Adams PECE state.
pub(crate) struct AdamsPece {
    n: usize,
    starter: Dopri5,
    /// Whether the current window belongs to the starter.
    in_startup: bool,
    /// Past times and derivatives.
    history: History,
    t0: f64,
    t1: f64,
    h: f64,
    y0: Vec<f64>,
    y1: Vec<f64>,
    y_pred: Vec<f64>,
    f_pred: Vec<f64>,
    err: Vec<f64>,
    /// Corrector nodes of the last step, in units of its step from its start.
    dense_nodes: [f64; K + 1],
}

impl AdamsPece {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            starter: Dopri5::new(n),
            in_startup: true,
            history: History {
                t: [0.0; K + 1],
                f: vec![vec![0.0; n]; K + 1],
                count: 0,
            },
            t0: 0.0,
            t1: 0.0,
            h: 0.0,
            y0: vec![0.0; n],
            y1: vec![0.0; n],
            y_pred: vec![0.0; n],
            f_pred: vec![0.0; n],
            err: vec![0.0; n],
            dense_nodes: [0.0; K + 1],
        }
    }

    /// One PECE trial of size `h` from the newest history point; returns the error norm.
    fn trial<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        h: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> f64 {
        let t = self.history.t[0];
        let mut pred_nodes = [0.0; K];
        for (j, s) in pred_nodes.iter_mut().enumerate() {
            *s = (self.history.t[j] - t) / h;
        }
        let mut beta = [0.0; K];
        integral_weights(&pred_nodes, 1.0, &mut beta);
        for i in 0..self.n {
            let mut sum = 0.0;
            for (j, b) in beta.iter().enumerate() {
                sum += b * self.history.f[j][i];
            }
            self.y_pred[i] = self.y1[i] + h * sum;
        }
        sys.rhs(t + h, &self.y_pred, &mut self.f_pred);
        stats.rhs_calls += 1;
        if !all_finite(&self.f_pred) {
            return f64::NAN;
        }
        let mut nodes = [0.0; K + 1];
        nodes[0] = 1.0;
        nodes[1..].copy_from_slice(&pred_nodes);
        let mut gamma = [0.0; K + 1];
        integral_weights(&nodes, 1.0, &mut gamma);
        // y0 receives the corrected state; it is swapped into y1 on acceptance.
        for i in 0..self.n {
            let mut sum = gamma[0] * self.f_pred[i];
            for j in 0..K {
                sum += gamma[j + 1] * self.history.f[j][i];
            }
            self.y0[i] = self.y1[i] + h * sum;
            self.err[i] = self.y0[i] - self.y_pred[i];
        }
        self.dense_nodes = nodes;
        if !all_finite(&self.y0) {
            return f64::NAN;
        }
        rms_error(&self.err, &self.y1, &self.y0, opts.rtol, &opts.atol)
    }
}

impl StepMethod for AdamsPece {
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    ) {
        self.starter.reset(sys, t, y, opts, stats);
        self.history.count = 0;
        self.in_startup = true;
        let slot = self.history.push(t);
        slot.copy_from_slice(self.starter.f_end());
        self.t0 = t;
        self.t1 = t;
        self.y0.copy_from_slice(y);
        self.y1.copy_from_slice(y);
    }

    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        if self.history.count < K {
            self.starter.advance(sys, t_limit, opts, stats)?;
            self.in_startup = true;
            let (t0, t1) = self.starter.window();
            self.t0 = t0;
            self.t1 = t1;
            self.y1.copy_from_slice(self.starter.state());
            let slot = self.history.push(t1);
            slot.copy_from_slice(self.starter.f_end());
            self.h = self.starter.proposed_step();
            return Ok(());
        }
        self.in_startup = false;
        let control = Controller {
            exponent: 1.0 / 5.0,
            fac_max: 2.0,
            fac_min: 0.2,
        };
        let t = self.history.t[0];
        let mut h = self.h;
        let taken = control.run(t, &mut h, t_limit, opts, stats, |h_try, stats| {
            self.trial(sys, h_try, opts, stats)
        });
        let taken = match taken {
            Ok(taken) => taken,
            Err(f) => return Err(f.into_error(t, &self.y1, opts)),
        };
        self.h = h;
        let t_new = if taken.landed { t_limit } else { t + taken.h };
        // y0 holds the corrected state: make it y1, and the old y1 the step start.
        std::mem::swap(&mut self.y0, &mut self.y1);
        let mut f_new = std::mem::take(&mut self.err);
        sys.rhs(t_new, &self.y1, &mut f_new);
        stats.rhs_calls += 1;
        let finite = all_finite(&f_new);
        self.history.push(t_new).copy_from_slice(&f_new);
        self.err = f_new;
        self.t0 = t;
        self.t1 = t_new;
        if !finite {
            return Err(OdeError::NonFiniteState {
                time: t,
                state: self.y0.clone(),
            });
        }
        Ok(())
    }

    fn window(&self) -> (f64, f64) {
        (self.t0, self.t1)
    }

    fn state(&self) -> &[f64] {
        &self.y1
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) {
        if self.in_startup {
            self.starter.interpolate(t, out);
            return;
        }
        let h = self.t1 - self.t0;
        let mut w = [0.0; K + 1];
        integral_weights(&self.dense_nodes, (t - self.t0) / h, &mut w);
        // Corrector values: predicted derivative at the step end, then the history before the
        // step (now at positions 1..=K).
        for i in 0..self.n {
            let mut sum = w[0] * self.f_pred[i];
            for j in 0..K {
                sum += w[j + 1] * self.history.f[j + 1][i];
            }
            out[i] = self.y0[i] + h * sum;
        }
    }
}

/// `w_j = integral from 0 to theta of L_j(s) ds`, the Lagrange basis on `nodes`, by 3-point
/// Gauss-Legendre quadrature (exact for the degree-4 basis of 5 nodes).
fn integral_weights<const M: usize>(nodes: &[f64; M], theta: f64, w: &mut [f64; M]) {
    const GL_X: [f64; 3] = [-0.774_596_669_241_483_4, 0.0, 0.774_596_669_241_483_4];
    const GL_W: [f64; 3] = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
    w.fill(0.0);
    for (x, wq) in GL_X.iter().zip(GL_W) {
        let s = 0.5 * theta * (x + 1.0);
        for j in 0..M {
            let mut l = 1.0;
            for m in 0..M {
                if m != j {
                    l *= (s - nodes[m]) / (nodes[j] - nodes[m]);
                }
            }
            w[j] += 0.5 * theta * wq * l;
        }
    }
}
