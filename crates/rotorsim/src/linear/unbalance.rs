//! The steady response to the rotor's unbalances, in the frequency domain:
//! (K(Omega) - Omega^2 M + i Omega (C(Omega) + Omega G)) Q = F(Omega), f = Re(F e^{i Omega t}).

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
}

/// A resonance peak of the response at one probe.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Peak {
    /// Speed of the peak (rpm), by a parabola through the three grid points about it.
    pub speed_rpm: f64,
    /// Largest semi-axis of the orbit there (m).
    pub amplitude_m: f64,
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
}

/// The complex response Q at `omega_rad_s` (every DOF).
pub fn response_at<R: LinearRotor + ?Sized>(
    rotor: &R,
    omega_rad_s: f64,
) -> Result<Vec<c64>, SpeedError> {
    use faer::linalg::solvers::Solve;
    let n = rotor.dofs();
    let (m, k, c, g) = (
        rotor.mass(),
        rotor.stiffness(omega_rad_s),
        rotor.damping(omega_rad_s),
        rotor.gyroscopic(),
    );
    let w = omega_rad_s;
    let a = Mat::<c64>::from_fn(n, n, |i, j| {
        c64::new(
            k[(i, j)] - w * w * m[(i, j)],
            w * (c[(i, j)] + w * g[(i, j)]),
        )
    });
    let f = rotor.unbalance_force(w);
    let rhs = Mat::<c64>::from_fn(n, 1, |i, _| f[i]);
    let q = a.partial_piv_lu().solve(&rhs);
    let out: Vec<c64> = (0..n).map(|i| q[(i, 0)]).collect();
    if out.iter().all(|v| v.re.is_finite() && v.im.is_finite()) {
        Ok(out)
    } else {
        Err(SpeedError { speed_rad_s: w })
    }
}

/// Largest semi-axis of the ellipse x = Re(a e^{it}), y = Re(b e^{it}).
fn major_semi_axis(a: c64, b: c64) -> f64 {
    let s = 0.5 * (a.norm_sqr() + b.norm_sqr());
    let d =
        (0.25 * (a.norm_sqr() - b.norm_sqr()).powi(2) + (a.re * b.re + a.im * b.im).powi(2)).sqrt();
    (s + d).sqrt()
}

/// The unbalance response of `rotor`.
pub fn unbalance_response<R: LinearRotor + ?Sized>(
    rotor: &R,
    opts: &UnbalanceOptions,
) -> Result<UnbalanceResponse, SpeedError> {
    let stations = rotor.stations();
    let all: Vec<Vec<c64>> = opts
        .speeds_rad_s
        .iter()
        .map(|&w| response_at(rotor, w))
        .collect::<Result<_, _>>()?;
    let rpm: Vec<f64> = opts.speeds_rad_s.iter().map(|&w| rad_s_to_rpm(w)).collect();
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
        let mut peaks = Vec::new();
        for i in 1..major.len().saturating_sub(1) {
            if major[i] > major[i - 1] && major[i] >= major[i + 1] {
                peaks.push(peak(rotor, &rpm, &major, i, opts.operating_rad_s, p)?);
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
        speeds_rpm: rpm,
        probes,
    })
}

fn peak<R: LinearRotor + ?Sized>(
    rotor: &R,
    rpm: &[f64],
    amp: &[f64],
    i: usize,
    operating_rad_s: Option<(f64, f64)>,
    probe: usize,
) -> Result<Peak, SpeedError> {
    // Parabola through (i-1, i, i+1).
    let (x0, x1, x2) = (rpm[i - 1], rpm[i], rpm[i + 1]);
    let (y0, y1, y2) = (amp[i - 1], amp[i], amp[i + 1]);
    let den = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / den;
    let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / den;
    let nc = if a < 0.0 {
        (-b / (2.0 * a)).clamp(x0, x2)
    } else {
        x1
    };
    let w = crate::units::rpm_to_rad_s(nc);
    let q = response_at(rotor, w)?;
    let stations = rotor.stations();
    let (ix, iy) = stations[probe];
    let peak_amp = major_semi_axis(q[ix], q[iy]).max(y1);
    let level = peak_amp / std::f64::consts::SQRT_2;
    let cross = |range: &mut dyn Iterator<Item = usize>| -> Option<f64> {
        for j in range {
            let (ja, jb) = (j, if j > i { j - 1 } else { j + 1 });
            if amp[ja] < level && amp[jb] >= level {
                let t = (level - amp[ja]) / (amp[jb] - amp[ja]);
                return Some(rpm[ja] + t * (rpm[jb] - rpm[ja]));
            }
        }
        None
    };
    let n1 = cross(&mut (0..i).rev());
    let n2 = cross(&mut (i + 1..amp.len()));
    let half = n1.zip(n2);
    let af = half.map(|(a, b)| nc / (b - a));
    let (margin, required) = match operating_rad_s {
        Some((lo, hi)) => {
            let (lo, hi) = (rad_s_to_rpm(lo), rad_s_to_rpm(hi));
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
        speed_rpm: nc,
        amplitude_m: peak_amp,
        half_power_rpm: half,
        amplification_factor: af,
        separation_margin_percent: margin,
        required_margin_percent: required,
        shape: stations
            .iter()
            .map(|&(x, y)| [[q[x].re, q[x].im], [q[y].re, q[y].im]])
            .collect(),
    })
}
