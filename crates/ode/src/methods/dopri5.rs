//! Dormand-Prince 5(4) with Shampine's 4th-order dense output.

use super::{all_finite, combine, Controller, StepMethod};
use crate::norm::{rms_error, InitialStep};
use crate::{OdeError, OdeSystem, Options, Stats};

const STAGES: usize = 6;

const C: [f64; 6] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];
const A1: [f64; 1] = [1.0 / 5.0];
const A2: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A3: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A4: [f64; 4] = [
    19372.0 / 6561.0,
    -25360.0 / 2187.0,
    64448.0 / 6561.0,
    -212.0 / 729.0,
];
const A5: [f64; 5] = [
    9017.0 / 3168.0,
    -355.0 / 33.0,
    46732.0 / 5247.0,
    49.0 / 176.0,
    -5103.0 / 18656.0,
];
const A: [&[f64]; 6] = [&[], &A1, &A2, &A3, &A4, &A5];
/// 5th-order weights (also the FSAL stage's coupling row).
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
/// Difference between the 4th- and 5th-order weights, stage 6 being the FSAL evaluation.
const E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// Shampine's dense output: y(t0 + s h) = y0 + h sum_j k_j (P_j . [s, s^2, s^3, s^4]).
const P: [[f64; 4]; 7] = [
    [
        1.0,
        -2.853_580_065_386_283_5,
        3.071_743_464_105_900_5,
        -1.127_017_565_386_283_5,
    ],
    [0.0, 0.0, 0.0, 0.0],
    [
        0.0,
        4.023_133_379_230_305,
        -6.249_321_565_289,
        2.675_424_484_351_598,
    ],
    [
        0.0,
        -3.732_401_961_588_504_2,
        10.068_970_589_843_675,
        -5.685_526_961_588_504,
    ],
    [
        0.0,
        2.554_803_830_184_942_3,
        -6.399_112_377_351_017,
        3.521_932_367_920_791_2,
    ],
    [
        0.0,
        -1.374_424_114_218_602_4,
        3.272_657_752_246_729,
        -1.767_281_257_075_745_5,
    ],
    [
        0.0,
        1.382_468_931_778_143_6,
        -3.764_937_863_556_287,
        2.382_468_931_778_144,
    ],
];

/// Dormand-Prince 5(4) state: the last accepted step and its stages.
pub(crate) struct Dopri5 {
    n: usize,
    t0: f64,
    t1: f64,
    h: f64,
    y0: Vec<f64>,
    y1: Vec<f64>,
    /// Stage derivatives, 7 blocks of `n`; block 6 holds f(t1, y1) (FSAL).
    k: Vec<f64>,
    ytmp: Vec<f64>,
    err: Vec<f64>,
}

impl Dopri5 {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            n,
            t0: 0.0,
            t1: 0.0,
            h: 0.0,
            y0: vec![0.0; n],
            y1: vec![0.0; n],
            k: vec![0.0; (STAGES + 1) * n],
            ytmp: vec![0.0; n],
            err: vec![0.0; n],
        }
    }

    /// Derivative at the end of the last step.
    pub(crate) fn f_end(&self) -> &[f64] {
        &self.k[STAGES * self.n..]
    }

    /// Proposed size of the next step.
    pub(crate) fn proposed_step(&self) -> f64 {
        self.h
    }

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
        if !all_finite(&self.y1) || !all_finite(self.f_end()) {
            return f64::NAN;
        }
        for i in 0..n {
            let mut e = 0.0;
            for (j, &ej) in E.iter().enumerate() {
                e += ej * self.k[j * n + i];
            }
            self.err[i] = h * e;
        }
        rms_error(&self.err, &self.y0, &self.y1, opts.rtol, &opts.atol)
    }
}

impl StepMethod for Dopri5 {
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
        sys.rhs(t, y, &mut self.k[STAGES * n..]);
        stats.rhs_calls += 1;
        if self.h <= 0.0 {
            self.h = opts.initial_step.unwrap_or_else(|| {
                InitialStep {
                    t0: t,
                    y0: y,
                    f0: &self.k[STAGES * n..],
                    order: 5,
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
        self.t0 = self.t1;
        self.y0.copy_from_slice(&self.y1);
        self.k.copy_within(STAGES * n.., 0);
        let control = Controller {
            exponent: 1.0 / 5.0,
            fac_max: 10.0,
            fac_min: 0.2,
        };
        let mut h = self.h;
        let t0 = self.t0;
        let taken = control.run(t0, &mut h, t_limit, opts, stats, |h_try, stats| {
            self.trial(sys, h_try, opts, stats)
        });
        match taken {
            Ok(taken) => {
                self.h = h;
                self.t1 = if taken.landed { t_limit } else { t0 + taken.h };
                Ok(())
            }
            Err(f) => {
                self.y1.copy_from_slice(&self.y0);
                self.t1 = t0;
                Err(f.into_error(t0, &self.y0, opts))
            }
        }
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
        let s = (t - self.t0) / h;
        let powers = [s, s * s, s * s * s, s * s * s * s];
        let mut w = [0.0; 7];
        for (j, row) in P.iter().enumerate() {
            w[j] = h
                * (row[0] * powers[0]
                    + row[1] * powers[1]
                    + row[2] * powers[2]
                    + row[3] * powers[3]);
        }
        combine(out, &self.y0, 1.0, &w, &self.k);
    }
}
