//! The Campbell diagram: damped natural frequencies against speed, each mode tracked from
//! speed to speed by eigenvector similarity (MAC), the crossings with the 1X and 2X lines
//! (critical speeds) and the onset of instability.

use super::roots::brent;
use super::system::{mac, modes_at, LinearMode, LinearRotor, SpeedError};
use crate::fe::{ModeKind, Whirl};
use crate::units::rad_s_to_rpm;
use serde::Serialize;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct CampbellOptions {
    /// Speeds (rad/s), increasing, the first usually 0.
    pub speeds_rad_s: Vec<f64>,
    /// How many modes to track: the lowest at the first speed (default 8).
    pub modes: usize,
    /// Harmonics of the speed whose crossings are critical speeds (default 1X and 2X).
    pub harmonics: Vec<u32>,
    /// Relative tolerance of the located critical speeds and onset (default 1e-10).
    pub speed_rtol: f64,
}

impl CampbellOptions {
    /// `steps` equal intervals from 0 to `to_rad_s`, 8 modes, 1X and 2X.
    pub fn up_to(to_rad_s: f64, steps: usize) -> Self {
        let steps = steps.max(1);
        Self {
            speeds_rad_s: (0..=steps)
                .map(|i| to_rad_s * i as f64 / steps as f64)
                .collect(),
            modes: 8,
            harmonics: vec![1, 2],
            speed_rtol: 1e-10,
        }
    }
}

/// A tracked mode at one speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CampbellPoint {
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// lambda, [re, im] (1/s).
    pub eigenvalue: [f64; 2],
    /// |lambda| (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Im lambda (rad/s).
    pub damped_frequency_rad_s: f64,
    /// -Re lambda / |lambda|.
    pub damping_ratio: f64,
    /// Log decrement, absent for a real eigenvalue.
    pub log_decrement: Option<f64>,
    /// Precession.
    pub whirl: Whirl,
    /// Lateral or torsional.
    pub kind: ModeKind,
    /// MAC with the same track's eigenvector at the previous speed (1 at the first).
    pub mac: f64,
}

/// One mode followed across the speeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CampbellTrack {
    /// Track number: its rank by natural frequency at the first speed.
    pub track: usize,
    /// One point per speed.
    pub points: Vec<CampbellPoint>,
}

/// Where a tracked mode's damped frequency meets n times the speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeed {
    /// The track.
    pub track: usize,
    /// The harmonic n (1 for 1X).
    pub harmonic: u32,
    /// Speed (rad/s).
    pub speed_rad_s: f64,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Whirl of the mode there.
    pub whirl: Whirl,
    /// Kind of the mode there.
    pub kind: ModeKind,
    /// Its log decrement there.
    pub log_decrement: Option<f64>,
}

/// The Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Campbell {
    /// Speeds (rad/s).
    pub speeds_rad_s: Vec<f64>,
    /// The tracked modes.
    pub tracks: Vec<CampbellTrack>,
    /// Crossings with the harmonic lines, by speed.
    pub critical_speeds: Vec<CriticalSpeed>,
    /// The largest Re lambda over all modes at each speed (1/s): the least stable one.
    pub least_stable_real_part: Vec<f64>,
    /// The lowest speed where the least stable real part crosses zero upwards (rad/s).
    pub onset_of_instability_rad_s: Option<f64>,
    /// The same in rpm.
    pub onset_of_instability_rpm: Option<f64>,
    /// Whether the rotor is already unstable at the first speed.
    pub unstable_at_first_speed: bool,
}

/// A real part within this fraction of the highest |lambda| at the first speed counts as
/// neutral (an undamped mode's rounding), not unstable: the onset is the root of
/// max Re lambda - this tolerance.
const NEUTRAL_RELATIVE: f64 = 1e-10;

/// Below this MAC an assignment is doubted and the speed step is halved for the tracking.
const MAC_REFINE: f64 = 0.9;
/// Most halvings of one step.
const MAX_DEPTH: u32 = 6;

fn point(speed: f64, m: &LinearMode, mac: f64) -> CampbellPoint {
    CampbellPoint {
        speed_rad_s: speed,
        eigenvalue: [m.eigenvalue.re, m.eigenvalue.im],
        natural_frequency_rad_s: m.natural_frequency_rad_s,
        damped_frequency_rad_s: m.damped_frequency_rad_s,
        damping_ratio: m.damping_ratio,
        log_decrement: m.log_decrement,
        whirl: m.whirl,
        kind: m.kind,
        mac,
    }
}

/// Assigns to each reference vector the candidate of highest MAC, greedily by descending
/// MAC; returns (candidate index, MAC) per reference.
fn assign(refs: &[Vec<faer::c64>], cands: &[LinearMode]) -> Vec<(usize, f64)> {
    let mut all: Vec<(f64, usize, usize)> = Vec::with_capacity(refs.len() * cands.len());
    for (r, v) in refs.iter().enumerate() {
        for (c, m) in cands.iter().enumerate() {
            all.push((mac(v, &m.vector), r, c));
        }
    }
    all.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut out = vec![(usize::MAX, 0.0); refs.len()];
    let mut taken = vec![false; cands.len()];
    for (v, r, c) in all {
        if out[r].0 == usize::MAX && !taken[c] {
            out[r] = (c, v);
            taken[c] = true;
        }
    }
    out
}

/// The tracked modes at `to` and the largest Re lambda there, following `refs` (the vectors at `from`), halving the step
/// where a MAC falls below [`MAC_REFINE`].
fn advance<R: LinearRotor + ?Sized>(
    rotor: &R,
    refs: &[Vec<faer::c64>],
    from: f64,
    to: f64,
    depth: u32,
) -> Result<(Vec<(LinearMode, f64)>, f64), SpeedError> {
    let cands = modes_at(rotor, to)?;
    let least = cands
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let a = assign(refs, &cands);
    let doubtful = a.iter().any(|&(c, v)| c == usize::MAX || v < MAC_REFINE);
    if doubtful && depth < MAX_DEPTH {
        let mid = 0.5 * (from + to);
        let half = advance(rotor, refs, from, mid, depth + 1)?.0;
        let mid_refs: Vec<_> = half.iter().map(|(m, _)| m.vector.clone()).collect();
        return advance(rotor, &mid_refs, mid, to, depth + 1);
    }
    let tracked = a
        .into_iter()
        .map(|(c, v)| match cands.get(c) {
            Some(m) => (m.clone(), v),
            // More tracks than modes: repeat the best remaining guess (cannot happen when the
            // number of tracks is at most the number of modes).
            None => (cands[0].clone(), 0.0),
        })
        .collect();
    Ok((tracked, least))
}

/// The largest Re lambda of the non-rigid modes at `omega` (1/s).
fn least_stable<R: LinearRotor + ?Sized>(rotor: &R, omega: f64) -> Result<f64, SpeedError> {
    Ok(modes_at(rotor, omega)?
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(f64::NEG_INFINITY, f64::max))
}

/// The Campbell diagram of `rotor` over `opts.speeds_rad_s`.
pub fn campbell<R: LinearRotor + ?Sized>(
    rotor: &R,
    opts: &CampbellOptions,
) -> Result<Campbell, SpeedError> {
    let speeds = &opts.speeds_rad_s;
    let first_all = modes_at(rotor, speeds.first().copied().unwrap_or(0.0))?;
    let n = opts.modes.min(first_all.len());
    let mut current: Vec<LinearMode> = first_all.iter().take(n).cloned().collect();
    let mut tracks: Vec<CampbellTrack> = current
        .iter()
        .enumerate()
        .map(|(k, m)| CampbellTrack {
            track: k,
            points: vec![point(speeds[0], m, 1.0)],
        })
        .collect();
    let neutral = NEUTRAL_RELATIVE
        * first_all
            .iter()
            .map(|m| m.natural_frequency_rad_s)
            .fold(0.0, f64::max);
    let mut least = vec![first_all
        .iter()
        .map(|m| m.eigenvalue.re)
        .fold(f64::NEG_INFINITY, f64::max)];
    let mut critical = Vec::new();
    let mut onset = None;
    for w in speeds.windows(2) {
        let (a, b) = (w[0], w[1]);
        let refs: Vec<_> = current.iter().map(|m| m.vector.clone()).collect();
        let (next, lb) = advance(rotor, &refs, a, b, 0)?;
        for (k, (m, v)) in next.iter().enumerate() {
            tracks[k].points.push(point(b, m, *v));
            for &h in &opts.harmonics {
                let h_f = f64::from(h);
                let (ga, gb) = (
                    current[k].damped_frequency_rad_s - h_f * a,
                    m.damped_frequency_rad_s - h_f * b,
                );
                if ga > 0.0 && gb <= 0.0 || ga < 0.0 && gb >= 0.0 {
                    let one = [current[k].vector.clone()];
                    let root = brent(
                        |s| {
                            let found = advance(rotor, &one, a, s, MAX_DEPTH)?.0;
                            Ok(found[0].0.damped_frequency_rad_s - h_f * s)
                        },
                        a,
                        b,
                        opts.speed_rtol * b,
                    )?;
                    if let Some(s) = root {
                        let at = advance(rotor, &one, a, s, MAX_DEPTH)?.0;
                        critical.push(CriticalSpeed {
                            track: k,
                            harmonic: h,
                            speed_rad_s: s,
                            speed_rpm: rad_s_to_rpm(s),
                            whirl: at[0].0.whirl,
                            kind: at[0].0.kind,
                            log_decrement: at[0].0.log_decrement,
                        });
                    }
                }
            }
        }
        let la = *least.last().unwrap_or(&lb);
        if onset.is_none() && la <= neutral && lb > neutral {
            onset = brent(
                |s| Ok(least_stable(rotor, s)? - neutral),
                a,
                b,
                opts.speed_rtol * b,
            )?;
        }
        least.push(lb);
        current = next.into_iter().map(|(m, _)| m).collect();
    }
    critical.sort_by(|x, y| x.speed_rad_s.total_cmp(&y.speed_rad_s));
    Ok(Campbell {
        speeds_rad_s: speeds.clone(),
        tracks,
        critical_speeds: critical,
        unstable_at_first_speed: least.first().is_some_and(|&l| l > neutral),
        least_stable_real_part: least,
        onset_of_instability_rad_s: onset,
        onset_of_instability_rpm: onset.map(rad_s_to_rpm),
    })
}
