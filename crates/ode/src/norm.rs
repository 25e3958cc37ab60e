//! Weighted error norms and the initial step heuristic.

use crate::{AbsTol, OdeSystem, Stats};

/// Root-mean-square of `e_i / (atol_i + rtol max(|y0_i|, |y1_i|))`.
pub(crate) fn rms_error(err: &[f64], y0: &[f64], y1: &[f64], rtol: f64, atol: &AbsTol) -> f64 {
    let n = err.len();
    let mut sum = 0.0;
    for_each_scale(n, y0, y1, rtol, atol, |i, sc| {
        let r = err[i] / sc;
        sum += r * r;
    });
    (sum / n as f64).sqrt()
}

/// Calls `f(i, sc_i)` for i = 0..n in order, with the error scale
/// `sc_i = atol_i + rtol max(|y0_i|, |y1_i|)`. The kind of `atol` is matched once, not per
/// component, and the slices are cut to `n` once, so that the loop has no branch but `f`'s.
#[inline(always)]
pub(crate) fn for_each_scale<F: FnMut(usize, f64)>(
    n: usize,
    y0: &[f64],
    y1: &[f64],
    rtol: f64,
    atol: &AbsTol,
    mut f: F,
) {
    let (y0, y1) = (&y0[..n], &y1[..n]);
    match atol {
        AbsTol::Scalar(a) => {
            for i in 0..n {
                f(i, a + rtol * y0[i].abs().max(y1[i].abs()));
            }
        }
        AbsTol::PerComponent(v) => {
            let v = &v[..n];
            for i in 0..n {
                f(i, v[i] + rtol * y0[i].abs().max(y1[i].abs()));
            }
        }
    }
}

/// Hairer's starting step: balances the first and second derivative scales so that the first
/// step's error is near the tolerance for a method of the given order.
pub(crate) struct InitialStep<'a> {
    pub t0: f64,
    pub y0: &'a [f64],
    pub f0: &'a [f64],
    pub order: u32,
    pub rtol: f64,
    pub atol: &'a AbsTol,
    pub max_step: f64,
    pub direction_limit: f64,
}

impl InitialStep<'_> {
    pub(crate) fn choose<S: OdeSystem + ?Sized>(&self, sys: &S, stats: &mut Stats) -> f64 {
        let n = self.y0.len();
        let scale = |i: usize| self.atol.get(i) + self.rtol * self.y0[i].abs();
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..n {
            d0 += (self.y0[i] / scale(i)).powi(2);
            d1 += (self.f0[i] / scale(i)).powi(2);
        }
        let (d0, d1) = ((d0 / n as f64).sqrt(), (d1 / n as f64).sqrt());
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.max_step).min(self.direction_limit);
        let y1: Vec<f64> = (0..n).map(|i| self.y0[i] + h0 * self.f0[i]).collect();
        let mut f1 = vec![0.0; n];
        sys.rhs(self.t0 + h0, &y1, &mut f1);
        stats.rhs_calls += 1;
        let mut d2 = 0.0;
        for i in 0..n {
            d2 += ((f1[i] - self.f0[i]) / scale(i)).powi(2);
        }
        let d2 = (d2 / n as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / f64::from(self.order + 1))
        };
        let h = (100.0 * h0).min(h1).min(self.max_step);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            1e-6_f64.min(self.max_step)
        }
    }
}
