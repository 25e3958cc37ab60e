//! Dormand-Prince 8(5,3) with 7th-order dense output.

use super::dop853_tableau::{
    A1, A10, A11, A13, A14, A15, A2, A3, A4, A5, A6, A7, A8, A9, B, C, D, E3, E5,
};
use super::explicit_rk::RkState;
use super::{all_finite, Controller, StepMethod};
use crate::cpu::Kernel;
use crate::norm::for_each_scale;
use crate::{OdeError, OdeSystem, Options, Stats};
use std::marker::PhantomData;

const STAGES: usize = 12;
const STAGES_DENSE: usize = 16;

/// The state sizes whose stage kernels are compiled with the length known (N components, the
/// first CP of them coupled), so that the component loops unroll and no bounds check is left:
/// the Jeffcott rotor (4, 4) and the 4-DOF rotor with its audit integrals (13 to 15, 8).
/// Any other size takes the general kernels, the same code with the lengths read at run time
/// (the same arithmetic in the same order: the results agree to the bit).
#[derive(Clone, Copy)]
enum Sizes {
    Jeffcott,
    Rotor13,
    Rotor14,
    Rotor15,
    Any,
}

impl Sizes {
    #[inline]
    fn of<S: OdeSystem + ?Sized>(n: usize, sys: &S) -> Self {
        match (n, sys.coupled_dimension().min(n)) {
            (4, 4) => Self::Jeffcott,
            (13, 8) => Self::Rotor13,
            (14, 8) => Self::Rotor14,
            (15, 8) => Self::Rotor15,
            _ => Self::Any,
        }
    }
}

/// `$f::<S, N, CP>(args)` with the lengths (N, CP) of `$sizes` (0, 0 for [`Sizes::Any`]).
macro_rules! by_size {
    ($sizes:expr, $f:ident::<$s:ty>($($a:expr),*)) => {
        match $sizes {
            Sizes::Jeffcott => $f::<$s, 4, 4>($($a),*),
            Sizes::Rotor13 => $f::<$s, 13, 8>($($a),*),
            Sizes::Rotor14 => $f::<$s, 14, 8>($($a),*),
            Sizes::Rotor15 => $f::<$s, 15, 8>($($a),*),
            Sizes::Any => $f::<$s, 0, 0>($($a),*),
        }
    };
}

/// `known` if it is not 0 (a length fixed at compile time), else `runtime`.
#[inline(always)]
fn known_or(known: usize, runtime: usize) -> usize {
    if known == 0 {
        runtime
    } else {
        known
    }
}

/// DOP853: the shared Runge-Kutta state (16 stage blocks; block 12 is the FSAL evaluation,
/// 13-15 the extra dense-output stages) and the dense-output coefficients.
pub(crate) struct Dop853 {
    rk: RkState,
    /// Dense-output coefficients F0..F6 as they are formed, 7 blocks of `n`.
    dense: Vec<f64>,
    /// The interpolant by component: y0 and F0..F6 of component i in `packed[i]`, one cache
    /// line, so that interpolating a few components reads only their own lines.
    packed: Vec<[f64; 8]>,
    err5: Vec<f64>,
    err3: Vec<f64>,
    /// Form the dense output only when asked ([`StepMethod::form_dense`]), not with every step.
    deferred: bool,
    /// Whether `packed` holds the interpolant of the last accepted step.
    dense_ready: bool,
    /// Size of the last accepted step as the stages took it (t1 - t0 may differ in the last bit).
    h_used: f64,
    /// Start, state and slope of the step before the last one, while both lie in one segment
    /// (no restart between): with the last step's ends they give the screening quintic.
    prev_t: f64,
    prev_y: Vec<f64>,
    prev_f: Vec<f64>,
    prev_valid: bool,
    /// Per component: the cubic's d0, d1, d2 and the quintic's a, b (see `screen_prepare`).
    screen: Vec<[f64; 5]>,
    screen_sigma: f64,
}

impl Dop853 {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            rk: RkState::new(n, STAGES_DENSE, STAGES, 8),
            dense: vec![0.0; 7 * n],
            packed: vec![[0.0; 8]; n],
            err5: vec![0.0; n],
            err3: vec![0.0; n],
            deferred: false,
            dense_ready: true,
            h_used: 0.0,
            prev_t: 0.0,
            prev_y: vec![0.0; n],
            prev_f: vec![0.0; n],
            prev_valid: false,
            screen: vec![[0.0; 5]; n],
            screen_sigma: -1.0,
        }
    }
}

/// The sized kernels' form of [`row_sum`] (`acc = start + h * sum_j row[j] * k_j`): blocks of
/// four components held in registers, for a tableau row `row` (a constant) and the stage
/// indices `j` written out, so that every zero coefficient drops out at compile time and each
/// term is one multiply-add on a block of four components held in registers (a runtime loop
/// over the row kept its branches and reloaded the accumulator). `from y` starts from the
/// state `y`, `from zero` from 0. Each component is summed in stage order: the same result,
/// to the bit, as a stage-by-stage loop.
macro_rules! row_sum_by4 {
    ($acc:expr, from zero, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {
        row_sum_by4!(@sum $acc, |_i: usize| 0.0, $h, $row, $k, $stride; $($j)*)
    };
    ($acc:expr, from $a:expr, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {{
        let acc: &mut [f64] = $acc;
        let a: &[f64] = &$a[..acc.len()];
        row_sum_by4!(@sum acc, |i: usize| a[i], $h, $row, $k, $stride; $($j)*)
    }};
    (@sum $acc:expr, $start:expr, $h:expr, $row:expr, $k:expr, $stride:expr; $($j:literal)*) => {{
        let acc: &mut [f64] = $acc;
        let (k, stride, h): (&[f64], usize, f64) = ($k, $stride, $h);
        // One bounds check up front: with the sizes known at compile time every index below
        // is then proved in range and the blocks unroll.
        let k = &k[..STAGES_DENSE * stride];
        let row = &$row;
        let start = $start;
        let m = acc.len();
        let hc = [$(h * row[$j]),*];
        let mut i = 0;
        while i + 4 <= m {
            let mut x = [start(i), start(i + 1), start(i + 2), start(i + 3)];
            $(
                if row[$j] != 0.0 {
                    let kv = &k[$j * stride + i..$j * stride + i + 4];
                    for l in 0..4 {
                        x[l] += hc[$j] * kv[l];
                    }
                }
            )*
            acc[i..i + 4].copy_from_slice(&x);
            i += 4;
        }
        while i < m {
            let mut x = start(i);
            $(
                if row[$j] != 0.0 {
                    x += hc[$j] * k[$j * stride + i];
                }
            )*
            acc[i] = x;
            i += 1;
        }
    }};
}

/// The stage sums: with the length known at compile time (`N` > 0, the sized kernels) in
/// blocks of four ([`row_sum_by4`]), else ([`row_sum`], the general path) one component at a
/// time, which the compiler vectorises once the block reads need no bounds check. Measured by
/// callgrind: the plain loop cost fig8 (the sized 4-DOF path) 9% more instructions in all,
/// the blocks of four cost the 100-state chain's trial steps 21% more than the plain loop.
/// Both sum each component in stage order: the same results to the bit.
macro_rules! sum {
    ($($t:tt)*) => {
        if N == 0 {
            row_sum!($($t)*)
        } else {
            row_sum_by4!($($t)*)
        }
    };
}

/// One explicit stage: `ytmp = y0 + h sum_j a_sj k_j` over the coupled components, then
/// `k_s = f(t0 + c_s h, ytmp)`. A macro so that each row is a compile-time constant.
macro_rules! stage {
    ($rk:ident, $sys:ident, $h:ident, $n:ident, $coupled:ident, $s:literal, $row:expr; $($j:literal)*) => {{
        sum!(&mut $rk.ytmp[..$coupled], from &$rk.y0, $h, $row, &$rk.k, $n; $($j)*);
        $sys.rhs(
            $rk.t0 + C[$s] * $h,
            &$rk.ytmp[..$n],
            &mut $rk.k[$s * $n..($s + 1) * $n],
        );
    }};
}

/// The stages 1..11 of a trial step of size `h` from (t0, y0), the new state y1, and
/// f(t0 + h, y1) into the FSAL block 12 (the same arithmetic as the shared
/// `RkState::stages`, with the rows unrolled). Returns whether y1 and f(y1) are finite.
///
/// `N` and `CP` are the state's length and its coupled part when known at compile time (see
/// [`Sizes`]), 0 when not.
#[inline(always)]
fn stages<S: OdeSystem + ?Sized, const N: usize, const CP: usize>(
    rk: &mut RkState,
    sys: &S,
    h: f64,
    stats: &mut Stats,
) -> bool {
    let n = known_or(N, rk.n);
    let coupled = known_or(CP, sys.coupled_dimension().min(n));
    stage!(rk, sys, h, n, coupled, 1, A1; 0);
    stage!(rk, sys, h, n, coupled, 2, A2; 0 1);
    stage!(rk, sys, h, n, coupled, 3, A3; 0 1 2);
    stage!(rk, sys, h, n, coupled, 4, A4; 0 1 2 3);
    stage!(rk, sys, h, n, coupled, 5, A5; 0 1 2 3 4);
    stage!(rk, sys, h, n, coupled, 6, A6; 0 1 2 3 4 5);
    stage!(rk, sys, h, n, coupled, 7, A7; 0 1 2 3 4 5 6);
    stage!(rk, sys, h, n, coupled, 8, A8; 0 1 2 3 4 5 6 7);
    stage!(rk, sys, h, n, coupled, 9, A9; 0 1 2 3 4 5 6 7 8);
    stage!(rk, sys, h, n, coupled, 10, A10; 0 1 2 3 4 5 6 7 8 9);
    stage!(rk, sys, h, n, coupled, 11, A11; 0 1 2 3 4 5 6 7 8 9 10);
    sum!(&mut rk.y1, from &rk.y0, h, B, &rk.k, n; 0 1 2 3 4 5 6 7 8 9 10 11);
    sys.rhs(rk.t0 + h, &rk.y1, &mut rk.k[STAGES * n..(STAGES + 1) * n]);
    stats.rhs_calls += STAGES as u64;
    all_finite(&rk.y1[..n]) && all_finite(&rk.k[STAGES * n..(STAGES + 1) * n])
}

/// A trial step of size `h`; returns Hairer's combined 5th/3rd-order error norm (NaN if
/// non-finite), robust when the 5th-order estimate is tiny. Inlined into its
/// [`crate::cpu::vectorised`] copies.
#[inline(always)]
fn trial<S: OdeSystem + ?Sized, const N: usize, const CP: usize>(
    rk: &mut RkState,
    e5: &mut [f64],
    e3: &mut [f64],
    sys: &S,
    h: f64,
    opts: &Options,
    stats: &mut Stats,
) -> f64 {
    if !stages::<S, N, CP>(rk, sys, h, stats) {
        return f64::NAN;
    }
    let n = known_or(N, rk.n);
    let (e5, e3) = (&mut e5[..n], &mut e3[..n]);
    let (y0, y1) = (&rk.y0[..n], &rk.y1[..n]);
    sum!(e5, from zero, 1.0, E5, &rk.k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12);
    sum!(e3, from zero, 1.0, E3, &rk.k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12);
    let (mut err5, mut err3) = (0.0, 0.0);
    for_each_scale(n, y0, y1, opts.rtol, &opts.atol, |i, sc| {
        let inv = 1.0 / sc;
        err5 += (e5[i] * inv).powi(2);
        err3 += (e3[i] * inv).powi(2);
    });
    let deno = err5 + 0.01 * err3;
    let deno = if deno > 0.0 { deno } else { 1.0 };
    h.abs() * err5 / (n as f64 * deno).sqrt()
}

/// Extra stages 13..15 of the accepted step of size `h` and its dense-output coefficients.
/// Returns whether the coefficients are finite (y0, the accepted step's start, is). Inlined
/// into its [`crate::cpu::vectorised`] copies.
#[inline(always)]
fn build_dense<S: OdeSystem + ?Sized, const N: usize, const CP: usize>(
    rk: &mut RkState,
    d: &mut [f64],
    packed: &mut [[f64; 8]],
    sys: &S,
    h: f64,
    stats: &mut Stats,
) -> bool {
    let n = known_or(N, rk.n);
    let coupled = known_or(CP, sys.coupled_dimension().min(n));
    let (d, packed) = (&mut d[..7 * n], &mut packed[..n]);
    stage!(rk, sys, h, n, coupled, 13, A13; 0 1 2 3 4 5 6 7 8 9 10 11 12);
    stage!(rk, sys, h, n, coupled, 14, A14; 0 1 2 3 4 5 6 7 8 9 10 11 12 13);
    stage!(rk, sys, h, n, coupled, 15, A15; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14);
    stats.rhs_calls += (STAGES_DENSE - STAGES - 1) as u64;
    let k = &rk.k[..STAGES_DENSE * n];
    let (y0, y1) = (&rk.y0[..n], &rk.y1[..n]);
    for i in 0..n {
        let dy = y1[i] - y0[i];
        let bspl = h * k[i] - dy;
        d[i] = dy;
        d[n + i] = bspl;
        d[2 * n + i] = dy - h * k[STAGES * n + i] - bspl;
    }
    // One call per row, each row a constant (a loop over D would not fold its zeros).
    sum!(&mut d[3 * n..4 * n], from zero, h, D[0], k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    sum!(&mut d[4 * n..5 * n], from zero, h, D[1], k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    sum!(&mut d[5 * n..6 * n], from zero, h, D[2], k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    sum!(&mut d[6 * n..7 * n], from zero, h, D[3], k, n; 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15);
    for (i, p) in packed.iter_mut().enumerate() {
        *p = [
            y0[i],
            d[i],
            d[n + i],
            d[2 * n + i],
            d[3 * n + i],
            d[4 * n + i],
            d[5 * n + i],
            d[6 * n + i],
        ];
    }
    all_finite(d)
}

/// [`trial`] compiled for the state's [`Sizes`], as a [`Kernel`].
struct TrialSized<'a, S: ?Sized>(PhantomData<&'a S>);

impl<'a, S: OdeSystem + ?Sized> Kernel for TrialSized<'a, S> {
    type Args = (
        Sizes,
        &'a mut RkState,
        &'a mut [f64],
        &'a mut [f64],
        &'a S,
        f64,
        &'a Options,
        &'a mut Stats,
    );
    type Output = f64;
    #[inline(always)]
    fn run((sizes, rk, e5, e3, sys, h, opts, stats): Self::Args) -> f64 {
        by_size!(sizes, trial::<S>(rk, e5, e3, sys, h, opts, stats))
    }
}

/// [`build_dense`] compiled for the state's [`Sizes`], as a [`Kernel`].
struct DenseSized<'a, S: ?Sized>(PhantomData<&'a S>);

impl<'a, S: OdeSystem + ?Sized> Kernel for DenseSized<'a, S> {
    type Args = (
        Sizes,
        &'a mut RkState,
        &'a mut [f64],
        &'a mut [[f64; 8]],
        &'a S,
        f64,
        &'a mut Stats,
    );
    type Output = bool;
    #[inline(always)]
    fn run((sizes, rk, d, p, sys, h, stats): Self::Args) -> bool {
        by_size!(sizes, build_dense::<S>(rk, d, p, sys, h, stats))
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
        for (p, &yi) in self.packed.iter_mut().zip(y) {
            *p = [yi, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        }
        self.dense_ready = true;
        self.prev_valid = false;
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
        // The screening (deferred dense output with switching functions) needs the step
        // before this one; without switching functions nothing reads it.
        self.prev_valid = false;
        if self.deferred && sys.event_count() > 0 {
            // The step about to start from (t1, y1) follows the one from (t0, y0).
            let n = self.rk.n;
            self.prev_valid = self.rk.t1 > self.rk.t0;
            self.prev_t = self.rk.t0;
            self.prev_y.copy_from_slice(&self.rk.y0);
            self.prev_f.copy_from_slice(&self.rk.k[..n]);
        }
        let (e5, e3) = (&mut self.err5, &mut self.err3);
        self.h_used = self
            .rk
            .advance(t_limit, opts, stats, &control, |rk, h, stats| {
                let sizes = Sizes::of(rk.n, sys);
                crate::cpu::vectorised::<TrialSized<S>>((sizes, rk, e5, e3, sys, h, opts, stats))
            })?;
        self.dense_ready = false;
        if self.deferred {
            return Ok(());
        }
        self.form_dense(sys, stats)
    }

    fn dense_ready(&self) -> bool {
        self.dense_ready
    }

    fn set_deferred_dense(&mut self, on: bool) {
        self.deferred = on;
    }

    fn form_dense<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        if self.dense_ready {
            return Ok(());
        }
        let h = self.h_used;
        let (rk, d, p) = (&mut self.rk, &mut self.dense, &mut self.packed);
        let sizes = Sizes::of(rk.n, sys);
        if !crate::cpu::vectorised::<DenseSized<S>>((sizes, rk, d, p, sys, h, stats)) {
            // The accepted end state is finite but the interpolant is not (an extra stage
            // overflowed): give up at the step's start rather than hand out non-finite values.
            let state = self.rk.y0.clone();
            return Err(self.rk.fail(OdeError::NonFiniteState {
                time: self.rk.t0,
                state,
            }));
        }
        self.dense_ready = true;
        Ok(())
    }

    fn screen_prepare(&mut self, which: &[usize]) -> bool {
        let rk = &self.rk;
        let n = rk.n;
        let h = rk.t1 - rk.t0;
        if !self.prev_valid || h <= 0.0 {
            return false;
        }
        // The quintic through (t-1, t0, t1) with values and slopes is the cubic Hermite of
        // [t0, t1] plus W(s) (a + b (s - sigma)), W = s^2 (1 - s)^2, s = (t - t0) / h, with a, b
        // matching the value and slope at t-1 (s = sigma).
        let sigma = (self.prev_t - rk.t0) / h;
        let w = (sigma * (1.0 - sigma)).powi(2);
        let dw = 2.0 * sigma * (1.0 - sigma) * (1.0 - 2.0 * sigma);
        let f1 = &rk.k[STAGES * n..(STAGES + 1) * n];
        for &i in which {
            let (d0, d1, d2) = hermite(rk.y0[i], rk.y1[i], h * rk.k[i], h * f1[i]);
            let inner = d1 + sigma * d2;
            let q = d0 + (1.0 - sigma) * inner;
            let value = rk.y0[i] + sigma * q;
            let slope = q + sigma * (-inner + (1.0 - sigma) * d2);
            let a = (self.prev_y[i] - value) / w;
            let b = (h * self.prev_f[i] - slope - dw * a) / w;
            self.screen[i] = [d0, d1, d2, a, b];
        }
        self.screen_sigma = sigma;
        true
    }

    fn screen_interpolate(&self, t: f64, which: &[usize], fine: &mut [f64], coarse: &mut [f64]) {
        let rk = &self.rk;
        let s = (t - rk.t0) / (rk.t1 - rk.t0);
        let s1 = 1.0 - s;
        let w = (s * s1).powi(2);
        let ds = s - self.screen_sigma;
        for &i in which {
            let [d0, d1, d2, a, b] = self.screen[i];
            let cubic = rk.y0[i] + s * (d0 + s1 * (d1 + s * d2));
            coarse[i] = cubic;
            fine[i] = cubic + w * (a + b * ds);
        }
    }

    fn screen_interpolate_samples(
        &self,
        ts: &[f64],
        which: &[usize],
        fine: &mut [f64],
        coarse: &mut [f64],
    ) {
        let rk = &self.rk;
        let n = rk.n;
        let m = ts.len();
        const MAX: usize = 32;
        if m > MAX {
            for (k, &t) in ts.iter().enumerate() {
                let block = k * n..(k + 1) * n;
                self.screen_interpolate(t, which, &mut fine[block.clone()], &mut coarse[block]);
            }
            return;
        }
        // Per sample, the same arithmetic as `screen_interpolate`.
        let mut at = [[0.0; 4]; MAX];
        for (p, &t) in at.iter_mut().zip(ts) {
            let s = (t - rk.t0) / (rk.t1 - rk.t0);
            let s1 = 1.0 - s;
            *p = [s, s1, (s * s1).powi(2), s - self.screen_sigma];
        }
        let at = &at[..m];
        let (fine, coarse) = (&mut fine[..m * n], &mut coarse[..m * n]);
        for &i in which {
            let [d0, d1, d2, a, b] = self.screen[i];
            let y0 = rk.y0[i];
            for (k, &[s, s1, w, ds]) in at.iter().enumerate() {
                let cubic = y0 + s * (d0 + s1 * (d1 + s * d2));
                coarse[k * n + i] = cubic;
                fine[k * n + i] = cubic + w * (a + b * ds);
            }
        }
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

    fn interpolate_samples(&self, ts: &[f64], which: &[usize], out: &mut [f64]) {
        let rk = &self.rk;
        let n = rk.n;
        let h = rk.t1 - rk.t0;
        // The event search's samples: 10 by default; more go through the one-time path.
        const MAX: usize = 32;
        if h == 0.0 || ts.len() > MAX {
            for (k, &t) in ts.iter().enumerate() {
                self.interpolate_some(t, which, &mut out[k * n..(k + 1) * n]);
            }
            return;
        }
        let mut s = [0.0; MAX];
        for (sk, &t) in s.iter_mut().zip(ts) {
            *sk = (t - rk.t0) / h;
        }
        let s = &s[..ts.len()];
        let out = &mut out[..ts.len() * n];
        for &i in which {
            let [y0, d0, d1, d2, d3, d4, d5, d6] = self.packed[i];
            for (k, &s) in s.iter().enumerate() {
                // The same Horner steps as `dense_at`.
                let s1 = 1.0 - s;
                let inner = d5 + s * d6;
                let inner = d4 + s1 * inner;
                let inner = d3 + s * inner;
                let inner = d2 + s1 * inner;
                let inner = d1 + s * inner;
                let inner = d0 + s1 * inner;
                out[k * n + i] = y0 + s * inner;
            }
        }
    }
}

/// The cubic Hermite interpolant of one component in the nested form of the dense output,
/// p(s) = y0 + s (d0 + (1 - s) (d1 + s d2)), from the end values and the end slopes times h:
/// the first three of DOP853's dense-output coefficients.
#[inline]
fn hermite(y0: f64, y1: f64, hf0: f64, hf1: f64) -> (f64, f64, f64) {
    let dy = y1 - y0;
    let d1 = hf0 - dy;
    (dy, d1, dy - hf1 - d1)
}

impl Dop853 {
    /// The 7th-order interpolant at `t` for the components `which`.
    #[inline]
    fn dense_at(&self, t: f64, which: impl Iterator<Item = usize>, out: &mut [f64]) {
        let rk = &self.rk;
        let h = rk.t1 - rk.t0;
        if h == 0.0 {
            for i in which {
                out[i] = rk.y1[i];
            }
            return;
        }
        let s = (t - rk.t0) / h;
        let s1 = 1.0 - s;
        for i in which {
            let [y0, d0, d1, d2, d3, d4, d5, d6] = self.packed[i];
            let inner = d5 + s * d6;
            let inner = d4 + s1 * inner;
            let inner = d3 + s * inner;
            let inner = d2 + s1 * inner;
            let inner = d1 + s * inner;
            let inner = d0 + s1 * inner;
            out[i] = y0 + s * inner;
        }
    }
}
