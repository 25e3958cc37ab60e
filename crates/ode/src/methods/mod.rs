//! The integration methods and the step-size control they share.

#[macro_use]
mod row_sum;
mod adams;
mod dop853;
mod dop853_tableau;
mod dopri5;
mod explicit_rk;
mod rk4;

pub(crate) use adams::AdamsPece;
pub(crate) use dop853::Dop853;
pub(crate) use dopri5::Dopri5;
pub(crate) use rk4::Rk4;

use crate::{Method, OdeError, OdeSystem, Options, Stats};

/// What every method offers the integrator: steps, a window of dense output, restarts.
pub(crate) trait StepMethod {
    /// Starts (or restarts) from `y` at `t`, forgetting all history.
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    );
    /// Takes one accepted step that ends no later than `t_limit`.
    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError>;
    /// Start and end time of the last accepted step.
    fn window(&self) -> (f64, f64);
    /// State at the end of the last accepted step.
    fn state(&self) -> &[f64];
    /// Dense output at `t` inside [`StepMethod::window`].
    fn interpolate(&self, t: f64, out: &mut [f64]);
    /// Dense output of the components `which` only (the others in `out` are left as they are).
    fn interpolate_some(&self, t: f64, which: &[usize], out: &mut [f64]) {
        let _ = which;
        self.interpolate(t, out);
    }
    /// Dense output of the components `which` at each time of `ts`, into consecutive blocks
    /// of `n` components of `out` (the same values as [`StepMethod::interpolate_some`] at
    /// each time, in one pass).
    fn interpolate_samples(&self, ts: &[f64], which: &[usize], out: &mut [f64]) {
        let n = out.len() / ts.len().max(1);
        for (k, &t) in ts.iter().enumerate() {
            self.interpolate_some(t, which, &mut out[k * n..(k + 1) * n]);
        }
    }
    /// Whether the dense output of the last accepted step is formed (always, for methods that
    /// do not defer it).
    fn dense_ready(&self) -> bool {
        true
    }
    /// Defer the dense output of each step until [`StepMethod::form_dense`] asks for it
    /// (a method whose dense output costs nothing extra ignores this).
    fn set_deferred_dense(&mut self, on: bool) {
        let _ = on;
    }
    /// Forms the deferred dense output of the last accepted step (no-op if formed).
    fn form_dense<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        let _ = (sys, stats);
        Ok(())
    }
    /// Prepares the screening interpolants of the components `which` for the last accepted
    /// step, before its dense output is formed; false if there are none (no earlier step of
    /// the same segment), and the dense output must be formed to search the step.
    fn screen_prepare(&mut self, which: &[usize]) -> bool {
        let _ = which;
        false
    }
    /// The screening interpolant (`fine`) and a lower-order one (`coarse`) of the components
    /// `which` at `t`: their difference estimates the coarse one's error, an overestimate of
    /// the fine one's distance from the dense output.
    fn screen_interpolate(&self, t: f64, which: &[usize], fine: &mut [f64], coarse: &mut [f64]) {
        self.interpolate_some(t, which, fine);
        self.interpolate_some(t, which, coarse);
    }
    /// [`StepMethod::screen_interpolate`] at each time of `ts`, into consecutive blocks of `n`
    /// components of `fine` and `coarse`.
    fn screen_interpolate_samples(
        &self,
        ts: &[f64],
        which: &[usize],
        fine: &mut [f64],
        coarse: &mut [f64],
    ) {
        let n = fine.len() / ts.len().max(1);
        for (k, &t) in ts.iter().enumerate() {
            let block = k * n..(k + 1) * n;
            self.screen_interpolate(t, which, &mut fine[block.clone()], &mut coarse[block]);
        }
    }
}

/// Enum dispatch over the methods (one match per call, no allocation). One per integrator, so
/// the size difference between variants does not matter.
#[allow(clippy::large_enum_variant)]
pub(crate) enum AnyMethod {
    Dop853(Dop853),
    Dopri5(Dopri5),
    AdamsPece(AdamsPece),
    Rk4(Rk4),
}

macro_rules! dispatch {
    ($self:ident, $m:ident => $e:expr) => {
        match $self {
            AnyMethod::Dop853($m) => $e,
            AnyMethod::Dopri5($m) => $e,
            AnyMethod::AdamsPece($m) => $e,
            AnyMethod::Rk4($m) => $e,
        }
    };
}

impl AnyMethod {
    pub(crate) fn new(method: Method, n: usize) -> Self {
        match method {
            Method::Dop853 => Self::Dop853(Dop853::new(n)),
            Method::Dopri5 => Self::Dopri5(Dopri5::new(n)),
            Method::AdamsPece => Self::AdamsPece(AdamsPece::new(n)),
            Method::Rk4 => Self::Rk4(Rk4::new(n)),
        }
    }
}

impl StepMethod for AnyMethod {
    fn reset<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        opts: &Options,
        stats: &mut Stats,
    ) {
        dispatch!(self, m => m.reset(sys, t, y, opts, stats))
    }
    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        dispatch!(self, m => m.advance(sys, t_limit, opts, stats))
    }
    fn window(&self) -> (f64, f64) {
        dispatch!(self, m => m.window())
    }
    fn state(&self) -> &[f64] {
        dispatch!(self, m => m.state())
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) {
        dispatch!(self, m => m.interpolate(t, out))
    }
    fn interpolate_some(&self, t: f64, which: &[usize], out: &mut [f64]) {
        dispatch!(self, m => m.interpolate_some(t, which, out))
    }
    fn interpolate_samples(&self, ts: &[f64], which: &[usize], out: &mut [f64]) {
        dispatch!(self, m => m.interpolate_samples(ts, which, out))
    }
    fn dense_ready(&self) -> bool {
        dispatch!(self, m => m.dense_ready())
    }
    fn set_deferred_dense(&mut self, on: bool) {
        dispatch!(self, m => m.set_deferred_dense(on))
    }
    fn form_dense<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        dispatch!(self, m => m.form_dense(sys, stats))
    }
    fn screen_prepare(&mut self, which: &[usize]) -> bool {
        dispatch!(self, m => m.screen_prepare(which))
    }
    fn screen_interpolate(&self, t: f64, which: &[usize], fine: &mut [f64], coarse: &mut [f64]) {
        dispatch!(self, m => m.screen_interpolate(t, which, fine, coarse))
    }
    fn screen_interpolate_samples(
        &self,
        ts: &[f64],
        which: &[usize],
        fine: &mut [f64],
        coarse: &mut [f64],
    ) {
        dispatch!(self, m => m.screen_interpolate_samples(ts, which, fine, coarse))
    }
}

/// Step-size control shared by the adaptive methods.
pub(crate) struct Controller {
    /// Exponent 1 / (q + 1) of the error estimator of order q.
    pub exponent: f64,
    /// Largest growth factor per step.
    pub fac_max: f64,
    /// Smallest reduction factor per step.
    pub fac_min: f64,
}

/// An accepted step: its size and whether it ended exactly on the limit time.
#[derive(Clone, Copy)]
pub(crate) struct Taken {
    pub h: f64,
    pub landed: bool,
}

/// Why the controller gave up; the method turns it into an [`OdeError`] with its last state.
#[derive(Clone, Copy)]
pub(crate) enum Failure {
    TooManySteps,
    StepTooSmall(f64),
    NonFinite,
}

impl Failure {
    pub(crate) fn into_error(self, time: f64, state: &[f64], opts: &Options) -> OdeError {
        let state = state.to_vec();
        match self {
            Self::TooManySteps => OdeError::TooManySteps {
                time,
                max_steps: opts.max_steps,
                state,
            },
            Self::StepTooSmall(step) => OdeError::StepSizeTooSmall { time, step, state },
            Self::NonFinite => OdeError::NonFiniteState { time, state },
        }
    }
}

impl Controller {
    /// Tries steps from `t` until one is accepted. `attempt(h)` takes a trial step of size `h`
    /// and returns its weighted error norm (<= 1 accepts; non-finite means the trial produced a
    /// non-finite value). Leaves the next proposal in `h`.
    pub(crate) fn run<F: FnMut(f64, &mut Stats) -> f64>(
        &self,
        t: f64,
        h: &mut f64,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
        mut attempt: F,
    ) -> Result<Taken, Failure> {
        let mut rejected_once = false;
        let mut last_nonfinite = false;
        loop {
            if stats.accepted + stats.rejected >= opts.max_steps {
                return Err(Failure::TooManySteps);
            }
            let remaining = t_limit - t;
            let fixed = opts.fixed_step;
            let mut h_try = fixed.unwrap_or(*h).min(opts.max_step);
            // Land on t_limit rather than leave a sliver behind it.
            let landed = h_try >= remaining || (fixed.is_none() && h_try > 0.99 * remaining);
            if landed {
                h_try = remaining;
            }
            let h_min = 16.0 * f64::EPSILON * t.abs().max(f64::MIN_POSITIVE.sqrt());
            if h_try < h_min && !landed {
                return Err(if last_nonfinite {
                    Failure::NonFinite
                } else {
                    Failure::StepTooSmall(h_try)
                });
            }
            let err = attempt(h_try, stats);
            if fixed.is_some() {
                if !err.is_finite() {
                    return Err(Failure::NonFinite);
                }
                stats.accepted += 1;
                return Ok(Taken { h: h_try, landed });
            }
            if err.is_finite() && err <= 1.0 {
                stats.accepted += 1;
                let grow = if rejected_once { 1.0 } else { self.fac_max };
                let factor = if err == 0.0 {
                    grow
                } else {
                    (0.9 * err.powf(-self.exponent)).clamp(self.fac_min, grow)
                };
                let proposal = h_try * factor;
                // A step shortened to land on t_limit says little about the step size the
                // solution allows: keep the earlier proposal unless this one is larger.
                *h = if h_try < *h {
                    proposal.max(*h)
                } else {
                    proposal
                };
                return Ok(Taken { h: h_try, landed });
            }
            stats.rejected += 1;
            rejected_once = true;
            last_nonfinite = !err.is_finite();
            let factor = if err.is_finite() {
                (0.9 * err.powf(-self.exponent)).clamp(self.fac_min, 0.9)
            } else {
                0.25
            };
            *h = h_try * factor;
        }
    }
}

/// Largest number of stages a coefficient row of [`combine`] may have.
const MAX_TERMS: usize = 16;

/// `acc = a + h * sum_j coef[j] * k[j]` over the stages in the flat array `k` (blocks of
/// `stride` components), for the first `acc.len()` components; with `a = None` the sum starts
/// from zero.
///
/// Zero coefficients are skipped, and every component is summed in stage order, so the result
/// is the same to the bit as a stage-by-stage loop. The sums run component-wise in blocks of
/// four held in registers (a stage-by-stage loop loads and stores the accumulator once per
/// stage); the blocks vectorise.
#[inline]
pub(crate) fn combine_into(
    acc: &mut [f64],
    a: Option<&[f64]>,
    h: f64,
    coef: &[f64],
    k: &[f64],
    stride: usize,
) {
    assert!(
        coef.len() <= MAX_TERMS,
        "coefficient row longer than {MAX_TERMS}"
    );
    let m = acc.len();
    let mut hc = [0.0; MAX_TERMS];
    let mut off = [0usize; MAX_TERMS];
    let mut len = 0;
    for (j, &c) in coef.iter().enumerate() {
        if c != 0.0 {
            hc[len] = h * c;
            off[len] = j * stride;
            len += 1;
        }
    }
    let (hc, off) = (&hc[..len], &off[..len]);
    let start = |i: usize| a.map_or(0.0, |a| a[i]);
    let mut i = 0;
    while i + 4 <= m {
        let mut x = [start(i), start(i + 1), start(i + 2), start(i + 3)];
        for (&c, &o) in hc.iter().zip(off) {
            let kv = &k[o + i..o + i + 4];
            for l in 0..4 {
                x[l] += c * kv[l];
            }
        }
        acc[i..i + 4].copy_from_slice(&x);
        i += 4;
    }
    for i in i..m {
        let mut x = start(i);
        for (&c, &o) in hc.iter().zip(off) {
            x += c * k[o + i];
        }
        acc[i] = x;
    }
}

/// `acc = a + h * sum_j coef[j] * k[j]`: [`combine_into`] from the state `a`.
#[inline]
pub(crate) fn combine(acc: &mut [f64], a: &[f64], h: f64, coef: &[f64], k: &[f64], stride: usize) {
    combine_into(acc, Some(a), h, coef, k, stride);
}

/// True if every component is finite. The test runs over all components without an early
/// exit (the values are finite but for a failing step), so that it vectorises.
#[inline]
pub(crate) fn all_finite(v: &[f64]) -> bool {
    v.iter().fold(true, |ok, x| ok & x.is_finite())
}
