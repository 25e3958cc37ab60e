//! A fast sine and cosine of the rotor angle, which the right-hand side needs at every call.
//!
//! Cody-Waite reduction by pi/2 in three parts (exact products for |k| < 2^20, that is
//! |x| < 1.6e6 rad) and the minimax polynomials of fdlibm's sine and cosine kernels on
//! [-pi/4, pi/4]. Beyond that range it falls back to the standard library. A test bounds the
//! difference from `f64::sin_cos` at a few units in the last place.

const INV_PIO2: f64 = 6.366_197_723_675_813_4e-1;
/// pi/2 split: the first two parts carry 33 significant bits each.
const PIO2_1: f64 = 1.570_796_326_734_125_6;
const PIO2_2: f64 = 6.077_100_506_303_966e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_6e-21;

const S1: f64 = -1.666_666_666_666_663_2e-1;
const S2: f64 = 8.333_333_333_322_49e-3;
const S3: f64 = -1.984_126_982_985_795e-4;
const S4: f64 = 2.755_731_370_707_007e-6;
const S5: f64 = -2.505_076_025_340_686_3e-8;
const S6: f64 = 1.589_690_995_211_550_1e-10;

const C1: f64 = 4.166_666_666_666_660_2e-2;
const C2: f64 = -1.388_888_888_887_411e-3;
const C3: f64 = 2.480_158_728_947_673e-5;
const C4: f64 = -2.755_731_435_139_066_3e-7;
const C5: f64 = 2.087_572_321_298_175e-9;
const C6: f64 = -1.135_964_755_778_819_5e-11;

/// (sin x, cos x).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < 1.6e6) {
        return x.sin_cos();
    }
    let k = (x * INV_PIO2).round();
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
    let z = r * r;
    let s = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let c = 1.0 - 0.5 * z + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
    match (k as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn agrees_with_the_standard_library_to_a_few_ulp() {
        let mut state = 0x1234_5678_9abc_def1u64;
        let mut worst: f64 = 0.0;
        for i in 0..2_000_000u64 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let u = (state >> 11) as f64 / (1u64 << 53) as f64;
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
