//! Dormand-Prince 8(5,3) with 7th-order dense output.

use super::dop853_tableau::{A, B, C, D, E3, E5};
use super::explicit_rk::{RkState, Tableau};
use super::{all_finite, combine, Controller, StepMethod};
use crate::{OdeError, OdeSystem, Options, Stats};

const STAGES: usize = 12;
const STAGES_DENSE: usize = 16;

/// DOP853: the shared Runge-Kutta state (16 stage blocks; block 12 is the FSAL evaluation,
/// 13-15 the extra dense-output stages) and the dense-output coefficients.
pub(crate) struct Dop853 {
    rk: RkState,
    /// Dense-output coefficients F0..F6, 7 blocks of `n`.
    dense: Vec<f64>,
    err5: Vec<f64>,
    err3: Vec<f64>,
}

const TABLEAU: Tableau<'static> = Tableau {
    c: &C,
    a: &A,
    b: &B,
};

impl Dop853 {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            rk: RkState::new(n, STAGES_DENSE, STAGES, 8),
            dense: vec![0.0; 7 * n],
            err5: vec![0.0; n],
            err3: vec![0.0; n],
        }
    }
}

/// A trial step of size `h`; returns Hairer's combined 5th/3rd-order error norm (NaN if
/// non-finite), robust when the 5th-order estimate is tiny.
fn trial<S: OdeSystem + ?Sized>(
    rk: &mut RkState,
    e5: &mut [f64],
    e3: &mut [f64],
    sys: &S,
    h: f64,
    opts: &Options,
    stats: &mut Stats,
) -> f64 {
    if !rk.stages(sys, h, &TABLEAU, stats) {
        return f64::NAN;
    }
    let n = rk.n;
    // The stage sums run along the state (contiguous), one stage at a time.
    e5.fill(0.0);
    e3.fill(0.0);
    for j in 0..=STAGES {
        let kj = &rk.k[j * n..(j + 1) * n];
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
        let sc = opts.atol.get(i) + opts.rtol * rk.y0[i].abs().max(rk.y1[i].abs());
        let inv = 1.0 / sc;
        err5 += (e5[i] * inv).powi(2);
        err3 += (e3[i] * inv).powi(2);
    }
    let deno = err5 + 0.01 * err3;
    let deno = if deno > 0.0 { deno } else { 1.0 };
    h.abs() * err5 / (n as f64 * deno).sqrt()
}

/// Extra stages 13..15 of the accepted step of size `h` and its dense-output coefficients.
fn build_dense<S: OdeSystem + ?Sized>(
    rk: &mut RkState,
    d: &mut [f64],
    sys: &S,
    h: f64,
    stats: &mut Stats,
) {
    let n = rk.n;
    let coupled = sys.coupled_dimension().min(n);
    for s in (STAGES + 1)..STAGES_DENSE {
        combine(&mut rk.ytmp[..coupled], &rk.y0, h, A[s], &rk.k, n);
        let (_, rest) = rk.k.split_at_mut(s * n);
        sys.rhs(rk.t0 + C[s] * h, &rk.ytmp, &mut rest[..n]);
    }
    stats.rhs_calls += (STAGES_DENSE - STAGES - 1) as u64;
    let k = &rk.k;
    for i in 0..n {
        let dy = rk.y1[i] - rk.y0[i];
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

impl StepMethod for Dop853 {
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    ) {
        self.rk.reset(sys, t, y, opts, stats);
        self.dense.fill(0.0);
    }

    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        let control = Controller {
            exponent: 1.0 / 8.0,
            fac_max: 6.0,
            fac_min: 0.333,
        };
        let (e5, e3) = (&mut self.err5, &mut self.err3);
        let used = self
            .rk
            .advance(t_limit, opts, stats, &control, |rk, h, stats| {
                trial(rk, e5, e3, sys, h, opts, stats)
            })?;
        build_dense(&mut self.rk, &mut self.dense, sys, used, stats);
        if !all_finite(&self.dense) {
            // The accepted end state is finite but the interpolant is not (an extra stage
            // overflowed): give up at the step's start rather than hand out non-finite values.
            let state = self.rk.y0.clone();
            return Err(self.rk.fail(OdeError::NonFiniteState {
                time: self.rk.t0,
                state,
            }));
        }
        Ok(())
    }

    fn window(&self) -> (f64, f64) {
        (self.rk.t0, self.rk.t1)
    }

    fn state(&self) -> &[f64] {
        &self.rk.y1
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) {
        self.dense_at(t, 0..self.rk.n, out);
    }

    fn interpolate_some(&self, t: f64, which: &[usize], out: &mut [f64]) {
        self.dense_at(t, which.iter().copied(), out);
    }
}

impl Dop853 {
    /// The 7th-order interpolant at `t` for the components `which`.
    #[inline]
    fn dense_at(&self, t: f64, which: impl Iterator<Item = usize>, out: &mut [f64]) {
        let rk = &self.rk;
        let n = rk.n;
        let h = rk.t1 - rk.t0;
        if h == 0.0 {
            for i in which {
                out[i] = rk.y1[i];
            }
            return;
        }
        let s = (t - rk.t0) / h;
        let s1 = 1.0 - s;
        let d = &self.dense;
        for i in which {
            let inner = d[5 * n + i] + s * d[6 * n + i];
            let inner = d[4 * n + i] + s1 * inner;
            let inner = d[3 * n + i] + s * inner;
            let inner = d[2 * n + i] + s1 * inner;
            let inner = d[n + i] + s * inner;
            let inner = d[i] + s1 * inner;
            out[i] = rk.y0[i] + s * inner;
        }
    }
}
