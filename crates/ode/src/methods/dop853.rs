//! Dormand-Prince 8(5,3) with 7th-order dense output.

use super::dop853_tableau::{A, B, C, D, E3, E5};
use super::{all_finite, combine, Controller, StepMethod};
use crate::norm::InitialStep;
use crate::{OdeError, OdeSystem, Options, Stats};

const STAGES: usize = 12;
const STAGES_DENSE: usize = 16;

/// DOP853 state: the last accepted step, its stages and its dense-output coefficients.
pub(crate) struct Dop853 {
    n: usize,
    t0: f64,
    t1: f64,
    /// Proposed next step size (0 until chosen).
    h: f64,
    y0: Vec<f64>,
    y1: Vec<f64>,
    /// Stage derivatives, 16 blocks of `n`; block 0 holds f(t1, y1) between steps (FSAL).
    k: Vec<f64>,
    /// Dense-output coefficients F0..F6, 7 blocks of `n`.
    dense: Vec<f64>,
    ytmp: Vec<f64>,
    err5: Vec<f64>,
    err3: Vec<f64>,
}

impl Dop853 {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            t0: 0.0,
            t1: 0.0,
            h: 0.0,
            y0: vec![0.0; n],
            y1: vec![0.0; n],
            k: vec![0.0; STAGES_DENSE * n],
            dense: vec![0.0; 7 * n],
            ytmp: vec![0.0; n],
            err5: vec![0.0; n],
            err3: vec![0.0; n],
        }
    }

    /// Stages 1..12 of a trial step of size `h` from (t0, y0); returns the error norm.
    fn trial<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        h: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> f64 {
        let n = self.n;
        for s in 1..STAGES {
            combine(&mut self.ytmp, &self.y0, h, A[s], &self.k);
            let (_, rest) = self.k.split_at_mut(s * n);
            sys.rhs(self.t0 + C[s] * h, &self.ytmp, &mut rest[..n]);
        }
        combine(&mut self.y1, &self.y0, h, &B, &self.k);
        {
            let (_, rest) = self.k.split_at_mut(STAGES * n);
            sys.rhs(self.t0 + h, &self.y1, &mut rest[..n]);
        }
        stats.rhs_calls += STAGES as u64;
        if !all_finite(&self.y1) || !all_finite(&self.k[STAGES * n..(STAGES + 1) * n]) {
            return f64::NAN;
        }
        // Hairer's combined 5th/3rd-order estimate, robust when the 5th-order one is tiny.
        // The stage sums run along the state (contiguous), one stage at a time.
        let (e5, e3) = (&mut self.err5, &mut self.err3);
        e5.fill(0.0);
        e3.fill(0.0);
        for j in 0..=STAGES {
            let kj = &self.k[j * n..(j + 1) * n];
            let (c5, c3) = (E5[j], E3[j]);
            if c5 != 0.0 || c3 != 0.0 {
                for ((a5, a3), &kv) in e5.iter_mut().zip(e3.iter_mut()).zip(kj) {
                    *a5 += c5 * kv;
                    *a3 += c3 * kv;
                }
            }
        }
        let (mut err5, mut err3) = (0.0, 0.0);
        for i in 0..n {
            let sc = opts.atol.get(i) + opts.rtol * self.y0[i].abs().max(self.y1[i].abs());
            let inv = 1.0 / sc;
            err5 += (e5[i] * inv).powi(2);
            err3 += (e3[i] * inv).powi(2);
        }
        let deno = err5 + 0.01 * err3;
        let deno = if deno > 0.0 { deno } else { 1.0 };
        h.abs() * err5 / (n as f64 * deno).sqrt()
    }

    /// Extra stages 13..15 and the dense-output coefficients of the accepted step.
    fn build_dense<S: OdeSystem + ?Sized>(&mut self, sys: &S, h: f64, stats: &mut Stats) {
        let n = self.n;
        for s in (STAGES + 1)..STAGES_DENSE {
            combine(&mut self.ytmp, &self.y0, h, A[s], &self.k);
            let (_, rest) = self.k.split_at_mut(s * n);
            sys.rhs(self.t0 + C[s] * h, &self.ytmp, &mut rest[..n]);
        }
        stats.rhs_calls += (STAGES_DENSE - STAGES - 1) as u64;
        let (k, d) = (&self.k, &mut self.dense);
        for i in 0..n {
            let dy = self.y1[i] - self.y0[i];
            let bspl = h * k[i] - dy;
            d[i] = dy;
            d[n + i] = bspl;
            d[2 * n + i] = dy - h * k[STAGES * n + i] - bspl;
        }
        for (r, d_row) in D.iter().enumerate() {
            let out = &mut d[(3 + r) * n..(4 + r) * n];
            out.fill(0.0);
            for (j, &c) in d_row.iter().enumerate() {
                if c != 0.0 {
                    let hc = h * c;
                    for (o, &kv) in out.iter_mut().zip(&k[j * n..(j + 1) * n]) {
                        *o += hc * kv;
                    }
                }
            }
        }
    }
}

impl StepMethod for Dop853 {
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    ) {
        let n = self.n;
        self.t0 = t;
        self.t1 = t;
        self.y0.copy_from_slice(y);
        self.y1.copy_from_slice(y);
        sys.rhs(t, y, &mut self.k[STAGES * n..(STAGES + 1) * n]);
        stats.rhs_calls += 1;
        self.dense.fill(0.0);
        if self.h <= 0.0 {
            self.h = opts.initial_step.unwrap_or_else(|| {
                InitialStep {
                    t0: t,
                    y0: y,
                    f0: &self.k[STAGES * n..(STAGES + 1) * n],
                    order: 8,
                    rtol: opts.rtol,
                    atol: &opts.atol,
                    max_step: opts.max_step,
                    direction_limit: f64::INFINITY,
                }
                .choose(sys, stats)
            });
        }
    }

    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        let n = self.n;
        // Start from the end of the last step: y0 <- y1, k0 <- f(t1, y1).
        self.t0 = self.t1;
        self.y0.copy_from_slice(&self.y1);
        self.k.copy_within(STAGES * n..(STAGES + 1) * n, 0);
        let control = Controller {
            exponent: 1.0 / 8.0,
            fac_max: 6.0,
            fac_min: 0.333,
        };
        let mut h = self.h;
        let t0 = self.t0;
        let taken = control
            .run(t0, &mut h, t_limit, opts, stats, |h_try, stats| {
                self.trial(sys, h_try, opts, stats)
            })
            .map_err(|f| {
                // The trial overwrote y1; the last good state is y0.
                f.into_error(t0, &self.y0, opts)
            });
        let taken = match taken {
            Ok(taken) => taken,
            Err(e) => {
                self.y1.copy_from_slice(&self.y0);
                self.t1 = t0;
                return Err(e);
            }
        };
        self.h = h;
        self.t1 = if taken.landed { t_limit } else { t0 + taken.h };
        let used = taken.h;
        self.build_dense(sys, used, stats);
        if !all_finite(&self.dense) {
            // The accepted end state is finite but the interpolant is not (an extra stage
            // overflowed): give up at the step's start rather than hand out non-finite values.
            self.y1.copy_from_slice(&self.y0);
            self.t1 = t0;
            return Err(OdeError::NonFiniteState {
                time: t0,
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
        let n = self.n;
        let h = self.t1 - self.t0;
        if h == 0.0 {
            out.copy_from_slice(&self.y1);
            return;
        }
        let s = (t - self.t0) / h;
        let s1 = 1.0 - s;
        let d = &self.dense;
        for i in 0..n {
            let inner = d[5 * n + i] + s * d[6 * n + i];
            let inner = d[4 * n + i] + s1 * inner;
            let inner = d[3 * n + i] + s * inner;
            let inner = d[2 * n + i] + s1 * inner;
            let inner = d[n + i] + s * inner;
            let inner = d[i] + s1 * inner;
            out[i] = self.y0[i] + s * inner;
        }
    }
}
