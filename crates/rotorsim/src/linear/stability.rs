//! The stability of every mode of the full model against speed: the least stable real part
//! at each speed of a scan and the onset of instability, located by root finding on it.
//! The Campbell diagram and the unbalance response (its peaks beyond the onset) share it.

use super::roots::brent_from;
use super::spectrum::{EveryMode, Spectrum, SpeedSolver};
use super::system::{LinearRotor, SpeedError};
use crate::units::rad_s_to_rpm;
use serde::Serialize;

/// A real part within this fraction of the highest |lambda| (at the scan's first or last speed,
/// whichever is smaller) counts as
/// neutral (an undamped mode's rounding), not unstable: the onset is the root of
/// max Re lambda - this tolerance.
pub(crate) const NEUTRAL_RELATIVE: f64 = 1e-10;

/// How the stability of every mode at one speed is known.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StabilityBasis {
    /// Every eigenvalue of the full model solved (densely): the least stable real part is the
    /// least stable mode's.
    EveryModeSolved,
    /// K(Omega) and C(Omega) symmetric positive semi-definite, M definite, G skew: the
    /// energy cannot grow, so no mode has Re lambda > 0 (nothing solved beyond the tracked
    /// modes, whose value is reported).
    Dissipative,
    /// Only the tracked spectrum's modes looked at (asked for).
    TrackedOnly,
}

/// The stability of every mode over a speed scan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StabilityScan {
    /// The scanned speeds (rad/s), increasing.
    pub speeds_rad_s: Vec<f64>,
    /// The largest Re lambda over every mode of the full model at each speed (1/s); `None`
    /// where the rotor is proved stable there without a solve ([`StabilityBasis::Dissipative`]).
    pub least_stable_real_part: Vec<Option<f64>>,
    /// A real part above this (1/s) is unstable: [`NEUTRAL_RELATIVE`] times the highest
    /// |lambda| at the first or the last speed, whichever is smaller.
    pub neutral_1_s: f64,
    /// The lowest speed where the least stable real part crosses the neutral level upwards
    /// (rad/s), between two scanned speeds, to the scan's relative tolerance.
    pub onset_of_instability_rad_s: Option<f64>,
    /// The same in rpm.
    pub onset_of_instability_rpm: Option<f64>,
    /// Whether the rotor is already unstable at the first speed.
    pub unstable_at_first_speed: bool,
}

impl StabilityScan {
    /// Whether the rotor is unstable at `speed_rad_s`: at or past the onset, or unstable from
    /// the first speed on.
    pub fn is_beyond_onset(&self, speed_rad_s: f64) -> bool {
        self.unstable_at_first_speed
            || self
                .onset_of_instability_rad_s
                .is_some_and(|o| speed_rad_s >= o)
    }
}

/// The scale of the neutral band: the smaller of the highest |lambda| at the first and the
/// last speed. The rounding of an undamped mode's real part is of the order of 1e-16 of the
/// highest |lambda| where it is solved, far inside 1e-10 of either end's; the smaller keeps
/// the band from growing with coefficients that fall with speed (a fluid film's, at lift-off
/// at the first speed, are thousands of times stiffer than at speed).
pub(crate) fn highest_at_ends(
    highest: &dyn Fn(f64) -> Result<f64, SpeedError>,
    first: f64,
    last: f64,
) -> Result<f64, SpeedError> {
    let a = highest(first)?;
    Ok(if last.to_bits() == first.to_bits() {
        a
    } else {
        a.min(highest(last)?)
    })
}

/// The onset between speeds a and b, where g = least stable - neutral goes from g_a <= 0 to
/// g_b > 0, by Brent's method on `g` started from the secant's estimate.
pub(crate) fn onset_between(
    g: impl FnMut(f64) -> Result<f64, SpeedError>,
    (a, ga): (f64, f64),
    (b, gb): (f64, f64),
    rtol: f64,
) -> Result<Option<f64>, SpeedError> {
    let guess = a + (b - a) * (-ga) / (gb - ga);
    brent_from(g, (a, ga), (b, gb), guess, rtol * b)
}

/// Every mode's stability at each of `speeds_rad_s` (increasing), and the first onset to
/// `rtol` relative. A dense eigenvalue solve (no eigenvectors) per speed.
pub fn stability_scan<R: LinearRotor + ?Sized>(
    rotor: &R,
    speeds_rad_s: &[f64],
    rtol: f64,
) -> Result<StabilityScan, SpeedError> {
    let first_speed = speeds_rad_s.first().copied().unwrap_or(0.0);
    let solver = SpeedSolver::new(rotor, Spectrum::All, first_speed)?;
    let at = |s: f64| -> Result<Option<f64>, SpeedError> {
        Ok(match solver.every_mode_stability(s)? {
            EveryMode::Dissipative => None,
            EveryMode::Solved(st) => Some(st.least_stable),
        })
    };
    let solved =
        |s: f64| -> Result<f64, SpeedError> { Ok(solver.every_mode_solved(s)?.least_stable) };
    // The neutral band scales with the highest |lambda|: known only from a solve, wanted only
    // where some speed needs one.
    let least: Vec<Option<f64>> = speeds_rad_s
        .iter()
        .map(|&s| at(s))
        .collect::<Result<_, _>>()?;
    let last_speed = speeds_rad_s.last().copied().unwrap_or(first_speed);
    let neutral = match least.iter().any(Option::is_some) {
        true => {
            NEUTRAL_RELATIVE
                * highest_at_ends(
                    &|s| Ok(solver.every_mode_solved(s)?.highest),
                    first_speed,
                    last_speed,
                )?
        }
        false => 0.0,
    };
    let unstable = |l: Option<f64>| l.is_some_and(|l| l > neutral);
    let mut onset = None;
    for (i, w) in speeds_rad_s.windows(2).enumerate() {
        if onset.is_none() && !unstable(least[i]) && unstable(least[i + 1]) {
            let la = match least[i] {
                Some(l) => l,
                None => solved(w[0])?,
            };
            let lb = least[i + 1].unwrap_or(f64::NAN);
            onset = onset_between(
                |s| Ok(solved(s)? - neutral),
                (w[0], la - neutral),
                (w[1], lb - neutral),
                rtol,
            )?;
        }
    }
    let first = least.first().copied().flatten();
    Ok(StabilityScan {
        speeds_rad_s: speeds_rad_s.to_vec(),
        unstable_at_first_speed: unstable(first),
        least_stable_real_part: least,
        neutral_1_s: neutral,
        onset_of_instability_rad_s: onset,
        onset_of_instability_rpm: onset.map(rad_s_to_rpm),
    })
}
