//! Dormand-Prince 5(4) with Shampine's 4th-order dense output.

use super::explicit_rk::RkState;
use super::{all_finite, combine, Controller, StepMethod};
use crate::norm::rms_error;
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

/// Dormand-Prince 5(4): the shared Runge-Kutta state and the error buffer.
pub(crate) struct Dopri5 {
    rk: RkState,
    err: Vec<f64>,
}

impl Dopri5 {
    pub(crate) fn new(n: usize) -> Self {
        Self {
            rk: RkState::new(n, STAGES + 1, STAGES, 5),
            err: vec![0.0; n],
        }
    }

    /// Derivative at the end of the last step.
    pub(crate) fn f_end(&self) -> &[f64] {
        self.rk.f_end()
    }

    /// Proposed size of the next step.
    pub(crate) fn proposed_step(&self) -> f64 {
        self.rk.h
    }
}

/// One explicit stage: `ytmp = y0 + h sum_j a_sj k_j` over the coupled components, then
/// `k_s = f(t0 + c_s h, ytmp)`. A macro so that each row is a compile-time constant.
macro_rules! stage {
    ($rk:ident, $sys:ident, $h:ident, $n:ident, $coupled:ident, $s:literal, $row:expr; $($j:literal)*) => {{
        row_sum!(&mut $rk.ytmp[..$coupled], from &$rk.y0, $h, $row, &$rk.k, $n; $($j)*);
        $sys.rhs(
            $rk.t0 + C[$s] * $h,
            &$rk.ytmp[..$n],
            &mut $rk.k[$s * $n..($s + 1) * $n],
        );
    }};
}

/// A trial step of size `h` from (t0, y0): the stages 1..5, the new state y1, f(t0 + h, y1)
/// into the FSAL block 6, and the error norm (NaN if y1 or f(y1) is not finite).
///
/// Only the components the right-hand side reads ([`OdeSystem::coupled_dimension`]) are formed
/// for the intermediate stages; the quadrature components after them are not read.
fn trial<S: OdeSystem + ?Sized>(
    rk: &mut RkState,
    err: &mut [f64],
    sys: &S,
    h: f64,
    opts: &Options,
    stats: &mut Stats,
) -> f64 {
    let n = rk.n;
    let coupled = sys.coupled_dimension().min(n);
    stage!(rk, sys, h, n, coupled, 1, A1; 0);
    stage!(rk, sys, h, n, coupled, 2, A2; 0 1);
    stage!(rk, sys, h, n, coupled, 3, A3; 0 1 2);
    stage!(rk, sys, h, n, coupled, 4, A4; 0 1 2 3);
    stage!(rk, sys, h, n, coupled, 5, A5; 0 1 2 3 4);
    row_sum!(&mut rk.y1[..n], from &rk.y0, h, B, &rk.k, n; 0 1 2 3 4 5);
    sys.rhs(rk.t0 + h, &rk.y1, &mut rk.k[STAGES * n..(STAGES + 1) * n]);
    stats.rhs_calls += STAGES as u64;
    if !(all_finite(&rk.y1) && all_finite(rk.f_end())) {
        return f64::NAN;
    }
    row_sum!(&mut err[..n], from zero, h, E, &rk.k, n; 0 1 2 3 4 5 6);
    rms_error(err, &rk.y0, &rk.y1, opts.rtol, &opts.atol)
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
        self.rk.reset(sys, t, y, opts, stats);
    }

    fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_limit: f64,
        opts: &Options,
        stats: &mut Stats,
    ) -> Result<(), OdeError> {
        let control = Controller {
            exponent: 1.0 / 5.0,
            fac_max: 10.0,
            fac_min: 0.2,
        };
        let err = &mut self.err;
        self.rk
            .advance(t_limit, opts, stats, &control, |rk, h, stats| {
                trial(rk, err, sys, h, opts, stats)
            })
            .map(|_| ())
    }

    fn window(&self) -> (f64, f64) {
        (self.rk.t0, self.rk.t1)
    }

    fn state(&self) -> &[f64] {
        &self.rk.y1
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) {
        let rk = &self.rk;
        let h = rk.t1 - rk.t0;
        if h == 0.0 {
            out.copy_from_slice(&rk.y1);
            return;
        }
        let s = (t - rk.t0) / h;
        let powers = [s, s * s, s * s * s, s * s * s * s];
        let mut w = [0.0; 7];
        for (j, row) in P.iter().enumerate() {
            w[j] = h
                * (row[0] * powers[0]
                    + row[1] * powers[1]
                    + row[2] * powers[2]
                    + row[3] * powers[3]);
        }
        combine(out, &rk.y0, 1.0, &w, &rk.k, rk.n);
    }
}
