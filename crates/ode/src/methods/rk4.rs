//! Classical 4th-order Runge-Kutta at a fixed step, with cubic Hermite dense output.

use super::{all_finite, StepMethod};
use crate::{OdeError, OdeSystem, Options, Stats};

/// RK4 state: the last step's end points and their derivatives.
pub(crate) struct Rk4 {
    n: usize,
    t0: f64,
    t1: f64,
    y0: Vec<f64>,
    y1: Vec<f64>,
    f0: Vec<f64>,
    f1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    ytmp: Vec<f64>,
}

impl Rk4 {
    pub(crate) fn new(n: usize) -> Self {
        let z = || vec![0.0; n];
        Self {
            n,
            t0: 0.0,
            t1: 0.0,
            y0: z(),
            y1: z(),
            f0: z(),
            f1: z(),
            k2: z(),
            k3: z(),
            k4: z(),
            ytmp: z(),
        }
    }
}

impl StepMethod for Rk4 {
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        _opts: &Options,
        stats: &mut Stats,
    ) {
        self.t0 = t;
        self.t1 = t;
        self.y0.copy_from_slice(y);
        self.y1.copy_from_slice(y);
        sys.rhs(t, y, &mut self.f1);
        stats.rhs_calls += 1;
    }

    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        let fail = |e: super::Failure, s: &Self| e.into_error(s.t1, &s.y1, opts);
        if stats.accepted + stats.rejected >= opts.max_steps {
            return Err(fail(super::Failure::TooManySteps, self));
        }
        // Options::validate guarantees a fixed step for RK4.
        let h_fixed = opts.fixed_step.unwrap_or(opts.max_step);
        let remaining = t_limit - self.t1;
        let landed = h_fixed >= remaining;
        let h = if landed { remaining } else { h_fixed };
        let (t, n) = (self.t1, self.n);
        self.f0.copy_from_slice(&self.f1);
        for i in 0..n {
            self.ytmp[i] = self.y1[i] + 0.5 * h * self.f0[i];
        }
        sys.rhs(t + 0.5 * h, &self.ytmp, &mut self.k2);
        for i in 0..n {
            self.ytmp[i] = self.y1[i] + 0.5 * h * self.k2[i];
        }
        sys.rhs(t + 0.5 * h, &self.ytmp, &mut self.k3);
        for i in 0..n {
            self.ytmp[i] = self.y1[i] + h * self.k3[i];
        }
        sys.rhs(t + h, &self.ytmp, &mut self.k4);
        for i in 0..n {
            self.ytmp[i] = self.y1[i]
                + h / 6.0 * (self.f0[i] + 2.0 * self.k2[i] + 2.0 * self.k3[i] + self.k4[i]);
        }
        stats.rhs_calls += 4;
        if !all_finite(&self.ytmp) {
            return Err(fail(super::Failure::NonFinite, self));
        }
        let t_new = if landed { t_limit } else { t + h };
        sys.rhs(t_new, &self.ytmp, &mut self.f1);
        if !all_finite(&self.f1) {
            sys.rhs(t, &self.y1, &mut self.f1);
            return Err(fail(super::Failure::NonFinite, self));
        }
        self.t0 = t;
        self.t1 = t_new;
        self.y0.copy_from_slice(&self.y1);
        self.y1.copy_from_slice(&self.ytmp);
        stats.accepted += 1;
        Ok(())
    }

    fn window(&self) -> (f64, f64) {
        (self.t0, self.t1)
    }

    fn state(&self) -> &[f64] {
        &self.y1
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) {
        let h = self.t1 - self.t0;
        if h == 0.0 {
            out.copy_from_slice(&self.y1);
            return;
        }
        hermite(
            h,
            (t - self.t0) / h,
            [&self.y0, &self.y1, &self.f0, &self.f1],
            out,
        );
    }
}

/// Cubic Hermite interpolation between (y0, f0) and (y1, f1) over a step `h`, at fraction `s`.
pub(crate) fn hermite(h: f64, s: f64, [y0, y1, f0, f1]: [&[f64]; 4], out: &mut [f64]) {
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    for i in 0..out.len() {
        out[i] = h00 * y0[i] + h * h10 * f0[i] + h01 * y1[i] + h * h11 * f1[i];
    }
}
