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
