//! The steady response to the rotor's unbalances, in the frequency domain:
//! (K(Omega) - Omega^2 M + i Omega (C(Omega) + Omega G)) Q = F(Omega), f = Re(F e^{i Omega t}).

use super::stability::{stability_scan, StabilityScan};
use super::system::{LinearRotor, SpeedError};
use crate::units::rad_s_to_rpm;
use faer::{c64, Mat};
use serde::Serialize;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceOptions {
    /// Speeds (rad/s), increasing, all > 0.
    pub speeds_rad_s: Vec<f64>,
    /// Stations (nodes; the one station 0 of the 4-DOF rotor) whose response is reported.
    pub probes: Vec<usize>,
    /// The operating speed range (rad/s), for the separation margins.
    pub operating_rad_s: Option<(f64, f64)>,
    /// Speeds at which every mode's stability is checked, evenly spread over the grid (its
    /// first and last included), for the onset of instability beyond which peaks are
    /// marked; 0 checks none (default [`STABILITY_SPEEDS`]).
    pub stability_speeds: usize,
}

/// The default number of speeds of the stability scan.
pub const STABILITY_SPEEDS: usize = 40;

/// Relative tolerance in speed of the located peaks and half-power points.
pub const PEAK_RTOL: f64 = 1e-12;

impl UnbalanceOptions {
    /// `steps` speeds from `to_rad_s / steps` to `to_rad_s` at `probes`, no operating range.
    pub fn up_to(to_rad_s: f64, steps: usize, probes: Vec<usize>) -> Self {
        let steps = steps.max(2);
        Self {
            speeds_rad_s: (1..=steps)
                .map(|i| to_rad_s * i as f64 / steps as f64)
                .collect(),
            probes,
            operating_rad_s: None,
            stability_speeds: STABILITY_SPEEDS,
        }
    }
}

/// A resonance peak of the response at one probe.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Peak {
    /// Speed of the peak (rpm): where d(major semi-axis)^2 / dOmega of the exact response
    /// is zero (or changes sign, at a kink of tabulated coefficients), to [`PEAK_RTOL`];
    /// by a parabola through the three grid points about it where that has no root there.
    pub speed_rpm: f64,
    /// Largest semi-axis of the orbit there (m).
    pub amplitude_m: f64,
    /// Whether the peak and its half-power points were located on the exact response
    /// (false: the grid's parabola and linear interpolation).
    pub exact: bool,
    /// Whether the rotor is unstable at the peak's speed (at or past the onset of
    /// instability): the steady response is then not what the rotor does, and the peak has
    /// no amplification factor or margin.
    pub beyond_onset: bool,
    /// Where the amplitude falls to peak / sqrt(2) below and above (rpm), if on the grid.
    pub half_power_rpm: Option<(f64, f64)>,
    /// Amplification factor N_c / (N_2 - N_1) by the half-power method.
    pub amplification_factor: Option<f64>,
    /// Separation margin from the operating range (% of the nearer end; negative inside it).
    pub separation_margin_percent: Option<f64>,
    /// The margin API 617 asks for this amplification factor (%): none below AF 2.5;
    /// 17 (1 - 1 / (AF - 1.5)), at most 16, below the range; 10 + 17 (1 - 1 / (AF - 1.5)),
    /// at most 26, above it.
    pub required_margin_percent: Option<f64>,
    /// The deflected shape at the peak speed: x and y, [re, im] (m), at every station.
    pub shape: Vec<[[f64; 2]; 2]>,
}

/// The response at one station.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProbeResponse {
    /// Station.
    pub station: usize,
    /// |Q_x| per speed (m).
    pub x_amplitude_m: Vec<f64>,
    /// arg Q_x per speed (rad).
    pub x_phase_rad: Vec<f64>,
    /// |Q_y| per speed (m).
    pub y_amplitude_m: Vec<f64>,
    /// arg Q_y per speed (rad).
    pub y_phase_rad: Vec<f64>,
    /// Largest semi-axis of the orbit per speed (m).
    pub major_m: Vec<f64>,
    /// Resonance peaks of `major_m`.
    pub peaks: Vec<Peak>,
}

/// The unbalance response.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct UnbalanceResponse {
    /// Speeds (rpm).
    pub speeds_rpm: Vec<f64>,
    /// One per probe.
    pub probes: Vec<ProbeResponse>,
    /// Every mode's stability over the range (absent when `stability_speeds` is 0).
    pub stability: Option<StabilityScan>,
    /// The onset of instability (rpm), from `stability`.
    pub onset_of_instability_rpm: Option<f64>,
}

/// The complex response Q at `omega_rad_s` (every DOF).
pub fn response_at<R: LinearRotor + ?Sized>(
    rotor: &R,
    omega_rad_s: f64,
) -> Result<Vec<c64>, SpeedError> {
    Ok(solve(rotor, omega_rad_s, false)?.0)
}

/// The complex response Q at `omega_rad_s` and its speed derivative dQ/dOmega, from
/// A dQ/dOmega = dF/dOmega - dA/dOmega Q with the same factorisation of A.
pub fn response_and_rate_at<R: LinearRotor + ?Sized>(
    rotor: &R,
    omega_rad_s: f64,
) -> Result<(Vec<c64>, Vec<c64>), SpeedError> {
    solve(rotor, omega_rad_s, true)
}

/// A = K(Omega) - Omega^2 M + i Omega (C(Omega) + Omega G), F the unbalance force (of
/// amplitude u Omega^2, so dF/dOmega = 2 F / Omega) and, with `rate`,
/// dA/dOmega = K' - 2 Omega M + i (C + Omega C' + 2 Omega G). K' and C' are central
/// differences over +-1e-6 Omega: exactly zero for constant coefficients, the segment's slope
/// for tabulated ones (away from a knot), second-order accurate for smooth laws.
fn solve<R: LinearRotor + ?Sized>(
    rotor: &R,
    omega_rad_s: f64,
    rate: bool,
) -> Result<(Vec<c64>, Vec<c64>), SpeedError> {
    use faer::linalg::solvers::Solve;
    let n = rotor.dofs();
    let w = omega_rad_s;
    let (m, k, c, g) = (
        rotor.mass(),
        rotor.stiffness(w),
        rotor.damping(w),
        rotor.gyroscopic(),
    );
    let a = Mat::<c64>::from_fn(n, n, |i, j| {
        c64::new(
            k[(i, j)] - w * w * m[(i, j)],
            w * (c[(i, j)] + w * g[(i, j)]),
        )
    });
    let f = rotor.unbalance_force(w);
    let rhs = Mat::<c64>::from_fn(n, 1, |i, _| f[i]);
    let lu = a.partial_piv_lu();
    let q = lu.solve(&rhs);
    let q: Vec<c64> = (0..n).map(|i| q[(i, 0)]).collect();
    let finite = |v: &[c64]| v.iter().all(|v| v.re.is_finite() && v.im.is_finite());
    if !finite(&q) {
        return Err(SpeedError { speed_rad_s: w });
    }
    if !rate {
        return Ok((q, Vec::new()));
    }
    let h = 1e-6 * w;
    let (k_up, k_down) = (rotor.stiffness(w + h), rotor.stiffness(w - h));
    let (c_up, c_down) = (rotor.damping(w + h), rotor.damping(w - h));
    let da = |i: usize, j: usize| {
        let dk = (k_up[(i, j)] - k_down[(i, j)]) / (2.0 * h);
        let dc = (c_up[(i, j)] - c_down[(i, j)]) / (2.0 * h);
        c64::new(
            dk - 2.0 * w * m[(i, j)],
            c[(i, j)] + w * dc + 2.0 * w * g[(i, j)],
        )
    };
    let rhs = Mat::<c64>::from_fn(n, 1, |i, _| {
        let aq = (0..n).fold(c64::new(0.0, 0.0), |s, j| s + da(i, j) * q[j]);
        f[i] * (2.0 / w) - aq
    });
    let dq = lu.solve(&rhs);
    let dq: Vec<c64> = (0..n).map(|i| dq[(i, 0)]).collect();
    if !finite(&dq) {
        return Err(SpeedError { speed_rad_s: w });
    }
    Ok((q, dq))
}

/// Largest semi-axis of the ellipse x = Re(a e^{it}), y = Re(b e^{it}).
fn major_semi_axis(a: c64, b: c64) -> f64 {
    major_squared_and_rate(a, b, c64::new(0.0, 0.0), c64::new(0.0, 0.0))
        .0
        .sqrt()
}

/// The squared largest semi-axis s + d of the ellipse of (a, b), s = (|a|^2 + |b|^2) / 2,
/// d = sqrt(p^2 + r^2), p = (|a|^2 - |b|^2) / 2, r = Re(a conj b), and its rate given the
/// rates (da, db). On a circle (d = 0) the rate of d is taken as 0.
fn major_squared_and_rate(a: c64, b: c64, da: c64, db: c64) -> (f64, f64) {
    let (aa, bb) = (a.norm_sqr(), b.norm_sqr());
    let (daa, dbb) = (
        2.0 * (a.re * da.re + a.im * da.im),
        2.0 * (b.re * db.re + b.im * db.im),
    );
    let p = 0.5 * (aa - bb);
    let r = a.re * b.re + a.im * b.im;
    let dr = da.re * b.re + a.re * db.re + da.im * b.im + a.im * db.im;
    let d = (p * p + r * r).sqrt();
    let dd = match d > 0.0 {
        true => (p * 0.5 * (daa - dbb) + r * dr) / d,
        false => 0.0,
    };
    (0.5 * (aa + bb) + d, 0.5 * (daa + dbb) + dd)
}

/// The unbalance response of `rotor`.
pub fn unbalance_response<R: LinearRotor + ?Sized>(
    rotor: &R,
    opts: &UnbalanceOptions,
) -> Result<UnbalanceResponse, SpeedError> {
    let stations = rotor.stations();
    let grid = &opts.speeds_rad_s;
    let all: Vec<Vec<c64>> = grid
        .iter()
        .map(|&w| response_at(rotor, w))
        .collect::<Result<_, _>>()?;
    let stability = match (opts.stability_speeds, grid.first(), grid.last()) {
        (0, _, _) | (_, None, _) | (_, _, None) => None,
        (count, Some(&lo), Some(&hi)) => {
            let count = count.clamp(2, grid.len().max(2));
            let scan: Vec<f64> = (0..count)
                .map(|j| lo + (hi - lo) * j as f64 / (count - 1) as f64)
                .collect();
            Some(stability_scan(rotor, &scan, 1e-10)?)
        }
    };
    let mut probes = Vec::new();
    for &p in &opts.probes {
        let Some(&(ix, iy)) = stations.get(p) else {
            continue;
        };
        let xs: Vec<c64> = all.iter().map(|q| q[ix]).collect();
        let ys: Vec<c64> = all.iter().map(|q| q[iy]).collect();
        let major: Vec<f64> = xs
            .iter()
            .zip(&ys)
            .map(|(&a, &b)| major_semi_axis(a, b))
            .collect();
        let at = Station { rotor, ix, iy };
        let mut peaks = Vec::new();
        for i in 1..major.len().saturating_sub(1) {
            if major[i] > major[i - 1] && major[i] >= major[i + 1] {
                peaks.push(at.peak(grid, &major, i, opts.operating_rad_s, stability.as_ref())?);
            }
        }
        probes.push(ProbeResponse {
            station: p,
            x_amplitude_m: xs.iter().map(|c| c.norm()).collect(),
            x_phase_rad: xs.iter().map(|c| c.arg()).collect(),
            y_amplitude_m: ys.iter().map(|c| c.norm()).collect(),
            y_phase_rad: ys.iter().map(|c| c.arg()).collect(),
            major_m: major,
            peaks,
        });
    }
    Ok(UnbalanceResponse {
        speeds_rpm: grid.iter().map(|&w| rad_s_to_rpm(w)).collect(),
        probes,
        onset_of_instability_rpm: stability.as_ref().and_then(|s| s.onset_of_instability_rpm),
        stability,
    })
}

/// One probe's station of a rotor: its exact response.
struct Station<'a, R: LinearRotor + ?Sized> {
    rotor: &'a R,
    ix: usize,
    iy: usize,
}

impl<R: LinearRotor + ?Sized> Station<'_, R> {
    /// The squared major semi-axis and its speed derivative at `w`.
    fn major_squared(&self, w: f64) -> Result<(f64, f64), SpeedError> {
        let (q, dq) = response_and_rate_at(self.rotor, w)?;
        Ok(major_squared_and_rate(
            q[self.ix],
            q[self.iy],
            dq[self.ix],
            dq[self.iy],
        ))
    }

    /// The peak about grid point `i` (a local maximum of `amp` on `grid`, rad/s).
    fn peak(
        &self,
        grid: &[f64],
        amp: &[f64],
        i: usize,
        operating_rad_s: Option<(f64, f64)>,
        stability: Option<&StabilityScan>,
    ) -> Result<Peak, SpeedError> {
        let (lo, hi) = (grid[i - 1], grid[i + 1]);
        let vertex = parabola_vertex([lo, grid[i], hi], [amp[i - 1], amp[i], amp[i + 1]]);
        let (g_lo, g_hi) = (self.major_squared(lo)?.1, self.major_squared(hi)?.1);
        let exact = match g_lo > 0.0 && g_hi < 0.0 {
            true => super::roots::brent_from(
                |w| Ok(self.major_squared(w)?.1),
                (lo, g_lo),
                (hi, g_hi),
                vertex,
                PEAK_RTOL * hi,
            )?,
            false => None,
        };
        let wc = exact.unwrap_or(vertex);
        let q = response_at(self.rotor, wc)?;
        let peak_amp = match exact {
            Some(_) => major_semi_axis(q[self.ix], q[self.iy]),
            None => major_semi_axis(q[self.ix], q[self.iy]).max(amp[i]),
        };
        let level = peak_amp / std::f64::consts::SQRT_2;
        // The first grid interval on each side where the amplitude falls below the level,
        // then the crossing in it on the exact response (or by linear interpolation).
        let cross = |range: &mut dyn Iterator<Item = usize>| -> Result<Option<f64>, SpeedError> {
            for j in range {
                let (ja, jb) = (j, if j > i { j - 1 } else { j + 1 });
                if amp[ja] < level && amp[jb] >= level {
                    let t = (level - amp[ja]) / (amp[jb] - amp[ja]);
                    let linear = grid[ja] + t * (grid[jb] - grid[ja]);
                    if exact.is_none() {
                        return Ok(Some(linear));
                    }
                    let target = level * level;
                    let g = |w: f64| Ok(self.major_squared(w)?.0 - target);
                    let (ga, gb) = (amp[ja] * amp[ja] - target, amp[jb] * amp[jb] - target);
                    let tol = PEAK_RTOL * grid[ja].max(grid[jb]);
                    let root =
                        super::roots::brent_from(g, (grid[ja], ga), (grid[jb], gb), linear, tol)?;
                    return Ok(Some(root.unwrap_or(linear)));
                }
            }
            Ok(None)
        };
        let n1 = cross(&mut (0..i).rev())?;
        let n2 = cross(&mut (i + 1..amp.len()))?;
        let half = n1.zip(n2);
        let beyond_onset = stability.is_some_and(|s| s.is_beyond_onset(wc));
        let af = half.filter(|_| !beyond_onset).map(|(a, b)| wc / (b - a));
        let (margin, required) = match operating_rad_s.filter(|_| !beyond_onset) {
            Some((lo, hi)) => {
                let nc = wc;
                let below = nc < lo;
                let m = if below {
                    100.0 * (lo - nc) / lo
                } else if nc > hi {
                    100.0 * (nc - hi) / hi
                } else {
                    -100.0 * (nc - lo).min(hi - nc) / hi
                };
                let req = af.map(|af| {
                    if af < 2.5 {
                        0.0
                    } else if below {
                        (17.0 * (1.0 - 1.0 / (af - 1.5))).min(16.0)
                    } else {
                        (10.0 + 17.0 * (1.0 - 1.0 / (af - 1.5))).min(26.0)
                    }
                });
                (Some(m), req)
            }
            None => (None, None),
        };
        Ok(Peak {
            speed_rpm: rad_s_to_rpm(wc),
            amplitude_m: peak_amp,
            exact: exact.is_some(),
            beyond_onset,
            half_power_rpm: half.map(|(a, b)| (rad_s_to_rpm(a), rad_s_to_rpm(b))),
            amplification_factor: af,
            separation_margin_percent: margin,
            required_margin_percent: required,
            shape: self
                .rotor
                .stations()
                .iter()
                .map(|&(x, y)| [[q[x].re, q[x].im], [q[y].re, q[y].im]])
                .collect(),
        })
    }
}

/// The vertex of the parabola through three points (x increasing), clamped to [x0, x2]; the
/// middle point where the parabola opens upwards.
fn parabola_vertex([x0, x1, x2]: [f64; 3], [y0, y1, y2]: [f64; 3]) -> f64 {
    let den = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
    let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
    if a < 0.0 {
        (-b / (2.0 * a)).clamp(x0, x2)
    } else {
        x1
    }
}
