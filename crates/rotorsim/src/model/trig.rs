//! A fast sine and cosine of the rotor angle, which the right-hand side needs at every call.
//!
//! Cody-Waite reduction by pi/2 in three parts (exact products for |k| < 2^20, that is
//! |x| < 1.6e6 rad) and the minimax polynomials of fdlibm's sine and cosine kernels on
//! [-pi/4, pi/4], evaluated by Estrin's scheme (a shorter dependent chain than Horner's rule,
//! which the right-hand side's latency waits on). Beyond that range it falls back to the standard library. A test bounds the
//! difference from `f64::sin_cos` at a few units in the last place.

/// pi/2 split: the first two parts carry 33 significant bits each.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_2T: f64 = 2.0222662487959506e-21;

const S1: f64 = -0.16666666666666632;
const S2: f64 = 0.00833333333332249;
const S3: f64 = -0.0001984126982985795;
const S4: f64 = 2.7557313707070068e-06;
const S5: f64 = -2.5050760253406863e-08;
const S6: f64 = 1.58969099521155e-10;

const C1: f64 = 0.0416666666666666;
const C2: f64 = -0.001388888888887411;
const C3: f64 = 2.480158728947673e-05;
const C4: f64 = -2.7557314351390663e-07;
const C5: f64 = 2.087572321298175e-09;
const C6: f64 = -1.1359647557788195e-11;

/// `v` rounded to the nearest integer, ties to even, for |v| < 2^51 without the library call
/// (the baseline x86-64 target has no rounding instruction): adding and subtracting
/// 1.5 * 2^52 rounds exactly so. Which way a tie goes does not matter to the reduction below
/// (the remainder is then +-pi/4, inside the polynomials' range either way).
#[inline(always)]
fn round_ties_even(v: f64) -> f64 {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    (v + SHIFT) - SHIFT
}

/// (sin x, cos x).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= 1.6e6 {
        return x.sin_cos();
    }
    let k = round_ties_even(x * std::f64::consts::FRAC_2_PI);
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
    let z = r * r;
    // Estrin's scheme: three independent pairs, half the dependent chain of Horner's rule.
    let z2 = z * z;
    let z4 = z2 * z2;
    let ps = (S1 + z * S2) + z2 * (S3 + z * S4) + z4 * (S5 + z * S6);
    let pc = (C1 + z * C2) + z2 * (C3 + z * C4) + z4 * (C5 + z * C6);
    let s = r + r * z * ps;
    let c = 1.0 - 0.5 * z + z2 * pc;
    match (k as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    /// The shift rounding is the standard library's rounding with ties to even, the ties and
    /// the negative side included (seen red with the shift constant 2^52, which rounds the
    /// negative side wrongly).
    #[test]
    fn shift_rounding_is_rounding_with_ties_to_even() {
        let mut v: Vec<f64> = vec![0.5, 1.5, 2.5, -0.5, -2.5, 1e6 + 0.5, 0.49999999999999994];
        v.extend((0..20_000).map(|i| (i as f64 - 10_000.0) * 0.25 + 1e-3 * (i % 7) as f64));
        for x in v {
            let got = super::round_ties_even(x);
            // Equal, or both zero (the shift gives +0 where the library gives -0).
            let want = x.round_ties_even();
            let same = got.to_bits() == want.to_bits() || got.abs() + want.abs() < 0.5;
            assert!(same, "{x}: {got} against {want}");
        }
    }

    #[test]
    fn agrees_with_the_standard_library_to_a_few_ulp() {
        let mut random = crate::model::test_random::Xorshift::new(0x1234_5678_9abc_def1);
        let mut worst: f64 = 0.0;
        for i in 0..2_000_000u64 {
            let state = random.next_u64();
            let u = crate::model::test_random::Xorshift::unit(state);
            // Angles up to a 1000 s run at 10 000 rpm, denser near zero and near k pi/2.
            let x = match i % 3 {
                0 => (u - 0.5) * 2.0e6,
                1 => (u - 0.5) * 20.0,
                _ => (state % 100_000) as f64 * std::f64::consts::FRAC_PI_2 + (u - 0.5) * 1e-6,
            };
            let (s, c) = super::sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst <= 4.0 * f64::EPSILON, "worst difference {worst:e}");
    }
}
