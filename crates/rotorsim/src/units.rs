//! Unit conversions.

/// rad/s per rpm.
pub const RAD_S_PER_RPM: f64 = std::f64::consts::PI / 30.0;

/// Converts revolutions per minute to rad/s.
#[inline]
pub fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * RAD_S_PER_RPM
}

/// Converts rad/s to revolutions per minute.
#[inline]
pub fn rad_s_to_rpm(w: f64) -> f64 {
    w / RAD_S_PER_RPM
}

/// `v` in scientific notation with `digits` decimals for reports and the console: "1.7866e-5",
/// and a zero (of either sign) as "0", never "0.0000e0" or "-0.0000e0"; not-a-number as "n/a".
pub fn sci(v: f64, digits: usize) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_nan() {
        "n/a".into()
    } else {
        format!("{v:.digits$e}")
    }
}

/// `v` with `decimals` decimals, without a "-0" for a value that rounds to zero.
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

#[cfg(test)]
mod text_tests {
    use super::{fixed, sci};

    #[test]
    fn zeros_and_negative_zeros_print_plainly() {
        assert_eq!(sci(0.0, 4), "0");
        assert_eq!(sci(-0.0, 4), "0");
        assert_eq!(sci(1.78664e-5, 4), "1.7866e-5");
        assert_eq!(sci(-2.5e3, 2), "-2.50e3");
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.0, 0), "0");
        assert_eq!(fixed(-1.25, 1), "-1.2");
        assert_eq!(fixed(10_000.0, 0), "10000");
    }
}
