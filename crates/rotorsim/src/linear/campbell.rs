//! The Campbell diagram: damped natural frequencies against speed, each mode tracked from
//! speed to speed by eigenvector similarity (MAC), the crossings with the 1X and 2X lines
//! (critical speeds) and the onset of instability.

use super::roots::{brent_from, Interpolant};
use super::spectrum::{EveryMode, Spectrum, SpeedModes, SpeedSolver};
use super::stability::{onset_between, StabilityBasis, NEUTRAL_RELATIVE};
use super::system::{describe_with_mass, mac, LinearMode, LinearRotor, SpeedError};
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
    /// The modes computed at each speed (default [`Spectrum::Auto`]).
    pub spectrum: Spectrum,
    /// Take the least stable real part and the onset of instability over every mode of the
    /// full model, by a dense eigenvalue solve at each speed, whatever `spectrum` tracks
    /// (default true). False takes them over `spectrum`'s modes only: cheaper on a large
    /// model, blind to a mode above them going unstable first.
    pub stability_over_every_mode: bool,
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
            spectrum: Spectrum::Auto,
            stability_over_every_mode: true,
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
    /// The largest Re lambda at each speed (1/s): the least stable mode's, over every mode
    /// of the full model where `stability_basis` is `every_mode_solved`, over the tracked
    /// spectrum's modes elsewhere (where `dissipative`, every other mode is proved to have
    /// Re lambda <= 0).
    pub least_stable_real_part: Vec<f64>,
    /// How the stability at each speed is known.
    pub stability_basis: Vec<StabilityBasis>,
    /// Whether the least stable real part and the onset are over every mode of the full
    /// model (otherwise over `spectrum`'s modes).
    pub stability_over_every_mode: bool,
    /// The lowest speed where the least stable real part crosses zero upwards (rad/s).
    pub onset_of_instability_rad_s: Option<f64>,
    /// The same in rpm.
    pub onset_of_instability_rpm: Option<f64>,
    /// Whether the rotor is already unstable at the first speed.
    pub unstable_at_first_speed: bool,
    /// The modes computed at each speed, over which the least stable real part and the onset
    /// are taken ([`Spectrum::Auto`] resolved).
    pub spectrum: Spectrum,
    /// Eigen-solves of [`Spectrum::Lowest`] that did not converge and were done densely
    /// instead (the setup's first solve, with a provisional shift, included).
    pub dense_fallbacks: usize,
}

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
fn assign(refs: &[Vec<faer::c64>], cands: &[(faer::c64, Vec<faer::c64>)]) -> Vec<(usize, f64)> {
    let mut all: Vec<(f64, usize, usize)> = Vec::with_capacity(refs.len() * cands.len());
    for (r, v) in refs.iter().enumerate() {
        for (c, m) in cands.iter().enumerate() {
            all.push((mac(v, &m.1), r, c));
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

/// The tracked modes at `to` and the largest Re lambda there, following `refs` (the vectors
/// at `from`), halving the step where a MAC falls below [`MAC_REFINE`].
fn advance<R: LinearRotor + ?Sized>(
    solver: &SpeedSolver<'_, R>,
    refs: &[Vec<faer::c64>],
    from: f64,
    to: f64,
    depth: u32,
) -> Result<(Vec<(LinearMode, f64)>, f64), SpeedError> {
    let SpeedModes {
        pairs: cands,
        least_stable: least,
    } = solver.solve(to)?;
    let a = assign(refs, &cands);
    let doubtful = a.iter().any(|&(c, v)| c == usize::MAX || v < MAC_REFINE);
    if doubtful && depth < MAX_DEPTH {
        let mid = 0.5 * (from + to);
        let half = advance(solver, refs, from, mid, depth + 1)?.0;
        let mid_refs: Vec<_> = half.iter().map(|(m, _)| m.vector.clone()).collect();
        return advance(solver, &mid_refs, mid, to, depth + 1);
    }
    let describe = |c: usize| {
        let (l, q) = &cands[c];
        describe_with_mass(solver.rotor(), solver.mass(), *l, q.clone())
    };
    let tracked = a
        .into_iter()
        .map(|(c, v)| match c < cands.len() {
            true => (describe(c), v),
            // More tracks than modes: repeat the best remaining guess (cannot happen when the
            // number of tracks is at most the number of modes).
            false => (describe(0), 0.0),
        })
        .collect();
    Ok((tracked, least))
}

/// A sign change of track `track`'s damped frequency minus `harmonic` times the speed
/// between speeds `index` and `index + 1`, with the track's vector at `index`.
struct Bracket {
    track: usize,
    harmonic: u32,
    index: usize,
    vector: Vec<faer::c64>,
}

/// The speed in (speeds[i], speeds[i + 1]) where g, sampled on `speeds` as `g`, crosses zero,
/// estimated by the cubic through the samples i - 1 ..= i + 2 (as many as exist).
fn interpolated_root(speeds: &[f64], g: &[f64], i: usize) -> f64 {
    let lo = i.saturating_sub(1);
    let hi = (i + 2).min(speeds.len() - 1);
    let p = Interpolant::new(&speeds[lo..=hi], &g[lo..=hi]);
    p.root_between(speeds[i], speeds[i + 1])
}

/// Locates the crossing of `b` by root finding on exact evaluations, started from the
/// interpolated estimate; returns the crossing with the mode there.
fn refine_crossing<R: LinearRotor + ?Sized>(
    solver: &SpeedSolver<'_, R>,
    tracks: &[CampbellTrack],
    speeds: &[f64],
    b: &Bracket,
    rtol: f64,
) -> Result<Option<CriticalSpeed>, SpeedError> {
    let h = f64::from(b.harmonic);
    let g: Vec<f64> = tracks[b.track]
        .points
        .iter()
        .map(|p| p.damped_frequency_rad_s - h * p.speed_rad_s)
        .collect();
    let (a, z) = (speeds[b.index], speeds[b.index + 1]);
    let guess = interpolated_root(speeds, &g, b.index);
    let one = [b.vector.clone()];
    let mut last: Option<(f64, LinearMode)> = None;
    let root = brent_from(
        |s| {
            let found = advance(solver, &one, a, s, MAX_DEPTH)?.0;
            let m = found[0].0.clone();
            let v = m.damped_frequency_rad_s - h * s;
            last = Some((s, m));
            Ok(v)
        },
        (a, g[b.index]),
        (z, g[b.index + 1]),
        guess,
        rtol * z,
    )?;
    let Some(s) = root else { return Ok(None) };
    let mode = match last {
        Some((at, m)) if at.to_bits() == s.to_bits() => m,
        _ => advance(solver, &one, a, s, MAX_DEPTH)?.0[0].0.clone(),
    };
    Ok(Some(CriticalSpeed {
        track: b.track,
        harmonic: b.harmonic,
        speed_rad_s: s,
        speed_rpm: rad_s_to_rpm(s),
        whirl: mode.whirl,
        kind: mode.kind,
        log_decrement: mode.log_decrement,
    }))
}

/// The Campbell diagram of `rotor` over `opts.speeds_rad_s`.
pub fn campbell<R: LinearRotor + ?Sized>(
    rotor: &R,
    opts: &CampbellOptions,
) -> Result<Campbell, SpeedError> {
    let speeds = &opts.speeds_rad_s;
    let first_speed = speeds.first().copied().unwrap_or(0.0);
    let spectrum = opts.spectrum.resolve(rotor.dofs(), opts.modes);
    let solver = SpeedSolver::new(rotor, spectrum, first_speed)?;
    let first = solver.solve(first_speed)?;
    let n = opts.modes.min(first.pairs.len());
    let mut current: Vec<LinearMode> = first
        .pairs
        .iter()
        .take(n)
        .map(|(l, q)| describe_with_mass(rotor, solver.mass(), *l, q.clone()))
        .collect();
    let mut tracks: Vec<CampbellTrack> = current
        .iter()
        .enumerate()
        .map(|(k, m)| CampbellTrack {
            track: k,
            points: vec![point(speeds[0], m, 1.0)],
        })
        .collect();
    // The stability check at each speed: every mode of the full model, proved stable by
    // the energy argument or solved densely (the spectrum's own modes where they are all of
    // them), unless asked to look at the spectrum only.
    let own_check = opts.stability_over_every_mode && !solver.is_every_mode();
    let stability = |s: f64, of_spectrum: f64| -> Result<(f64, StabilityBasis), SpeedError> {
        if !own_check {
            return Ok(match solver.is_every_mode() {
                true => (of_spectrum, StabilityBasis::EveryModeSolved),
                false => (of_spectrum, StabilityBasis::TrackedOnly),
            });
        }
        Ok(match solver.every_mode_stability(s)? {
            EveryMode::Dissipative => (of_spectrum, StabilityBasis::Dissipative),
            EveryMode::Solved(st) => (st.least_stable, StabilityBasis::EveryModeSolved),
        })
    };
    // The onset's root finding: a continuous function of the speed, every mode solved.
    let least_at = |s: f64| -> Result<f64, SpeedError> {
        match own_check {
            true => Ok(solver.every_mode_solved(s)?.least_stable),
            false => Ok(solver.solve(s)?.least_stable),
        }
    };
    // The neutral band scales with the highest |lambda| of the modes judged, at the first or
    // the last speed, whichever is smaller (`stability::highest_at_ends`): every mode's (one
    // dense solve, made only where some speed is not proved stable) or the spectrum's.
    let neutral_cell = std::cell::OnceCell::new();
    let neutral = || -> Result<f64, SpeedError> {
        if let Some(&v) = neutral_cell.get() {
            return Ok(v);
        }
        let last_speed = speeds.last().copied().unwrap_or(first_speed);
        let highest = match own_check {
            true => super::stability::highest_at_ends(
                &|s| Ok(solver.every_mode_solved(s)?.highest),
                first_speed,
                last_speed,
            )?,
            false => super::stability::highest_at_ends(
                &|s| {
                    let pairs = if s.to_bits() == first_speed.to_bits() {
                        first.pairs.iter().map(|m| m.0.norm()).fold(0.0, f64::max)
                    } else {
                        let at = solver.solve(s)?;
                        at.pairs.iter().map(|m| m.0.norm()).fold(0.0, f64::max)
                    };
                    Ok(pairs)
                },
                first_speed,
                last_speed,
            )?,
        };
        Ok(*neutral_cell.get_or_init(|| NEUTRAL_RELATIVE * highest))
    };
    let (l0, basis0) = stability(first_speed, first.least_stable)?;
    let mut least = vec![l0];
    let mut bases = vec![basis0];
    let mut brackets = Vec::new();
    let mut onset = None;
    for (i, w) in speeds.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let refs: Vec<_> = current.iter().map(|m| m.vector.clone()).collect();
        let (next, lb) = advance(&solver, &refs, a, b, 0)?;
        let (lb, basis) = stability(b, lb)?;
        bases.push(basis);
        for (k, (m, v)) in next.iter().enumerate() {
            tracks[k].points.push(point(b, m, *v));
            for &h in &opts.harmonics {
                let h_f = f64::from(h);
                let (ga, gb) = (
                    current[k].damped_frequency_rad_s - h_f * a,
                    m.damped_frequency_rad_s - h_f * b,
                );
                if ga > 0.0 && gb <= 0.0 || ga < 0.0 && gb >= 0.0 {
                    brackets.push(Bracket {
                        track: k,
                        harmonic: h,
                        index: i,
                        vector: current[k].vector.clone(),
                    });
                }
            }
        }
        let la = *least.last().unwrap_or(&lb);
        // A speed proved stable ends no onset.
        let judged = bases[i + 1] != StabilityBasis::Dissipative;
        if onset.is_none() && judged && la <= neutral()? && lb > neutral()? {
            let neutral = neutral()?;
            // A proved speed's value is the tracked modes': solve it for the bracket.
            let la = match bases[i] {
                StabilityBasis::Dissipative => least_at(a)?,
                _ => la,
            };
            onset = onset_between(
                |s| Ok(least_at(s)? - neutral),
                (a, la - neutral),
                (b, lb - neutral),
                opts.speed_rtol,
            )?;
        }
        least.push(lb);
        current = next.into_iter().map(|(m, _)| m).collect();
    }
    let mut critical = Vec::new();
    for b in &brackets {
        if let Some(c) = refine_crossing(&solver, &tracks, speeds, b, opts.speed_rtol)? {
            critical.push(c);
        }
    }
    critical.sort_by(|x, y| x.speed_rad_s.total_cmp(&y.speed_rad_s));
    let unstable_at_first_speed = bases[0] != StabilityBasis::Dissipative && least[0] > neutral()?;
    Ok(Campbell {
        speeds_rad_s: speeds.clone(),
        tracks,
        critical_speeds: critical,
        unstable_at_first_speed,
        least_stable_real_part: least,
        stability_basis: bases,
        stability_over_every_mode: opts.stability_over_every_mode || solver.is_every_mode(),
        onset_of_instability_rad_s: onset,
        onset_of_instability_rpm: onset.map(rad_s_to_rpm),
        spectrum,
        dense_fallbacks: solver.dense_fallbacks(),
    })
}
