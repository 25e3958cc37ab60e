//! Random draws that depend only on (seed, run index, parameter, stream): a counter-based
//! generator, so that any shard, rerun or machine draws the same value for the same run.
//!
//! The key is hashed with SplitMix64's finaliser (Steele, Lea and Flood 2014; the mixing
//! function of `java.util.SplittableRandom`), applied once per key word so that every bit of
//! each word reaches every output bit. The top 53 bits give a uniform number in (0, 1);
//! normal draws use the Box-Muller transform on two such numbers (streams 0 and 1). There
//! is no state: run 7's draw is computed directly, never by drawing runs 0 to 6 first.

/// SplitMix64's output finaliser: a bijection of u64 with full avalanche.
fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A uniform number in the open interval (0, 1) for the key (seed, run, parameter, stream).
pub(crate) fn uniform(seed: u64, run: u64, parameter: u64, stream: u64) -> f64 {
    const GOLDEN: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut h = mix64(seed.wrapping_add(GOLDEN));
    for word in [run, parameter, stream] {
        h = mix64(h ^ mix64(word.wrapping_add(GOLDEN)));
    }
    ((h >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal number for the key (seed, run, parameter), by Box-Muller.
pub(crate) fn normal(seed: u64, run: u64, parameter: u64) -> f64 {
    let u1 = uniform(seed, run, parameter, 0);
    let u2 = uniform(seed, run, parameter, 1);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_draws_have_the_moments_of_the_unit_interval() {
        let n = 20_000;
        let u: Vec<f64> = (0..n).map(|i| uniform(42, i, 0, 0)).collect();
        assert!(u.iter().all(|&x| x > 0.0 && x < 1.0));
        let mean = u.iter().sum::<f64>() / n as f64;
        let var = u.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // Standard errors: 1/sqrt(12 n) = 0.002 for the mean; about 0.0007 for the variance.
        assert!((mean - 0.5).abs() < 0.01, "mean {mean}");
        assert!((var - 1.0 / 12.0).abs() < 0.004, "variance {var}");
    }

    #[test]
    fn normal_draws_have_zero_mean_unit_variance() {
        let n = 20_000;
        let z: Vec<f64> = (0..n).map(|i| normal(7, i, 3)).collect();
        let mean = z.iter().sum::<f64>() / n as f64;
        let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "variance {var}");
    }

    #[test]
    fn neighbouring_keys_are_uncorrelated() {
        // Runs i and i + 1, and parameters 0 and 1 of one run, must not move together.
        let n = 20_000u64;
        let corr = |a: &dyn Fn(u64) -> f64, b: &dyn Fn(u64) -> f64| {
            let s: f64 = (0..n).map(|i| (a(i) - 0.5) * (b(i) - 0.5)).sum();
            s / n as f64 * 12.0
        };
        let by_run = corr(&|i| uniform(1, i, 0, 0), &|i| uniform(1, i + 1, 0, 0));
        let by_parameter = corr(&|i| uniform(1, i, 0, 0), &|i| uniform(1, i, 1, 0));
        let by_seed = corr(&|i| uniform(1, i, 0, 0), &|i| uniform(2, i, 0, 0));
        for c in [by_run, by_parameter, by_seed] {
            assert!(c.abs() < 0.03, "correlation {c}");
        }
    }
}
