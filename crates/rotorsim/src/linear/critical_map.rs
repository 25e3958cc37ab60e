//! The undamped critical speed map: the synchronous (lambda = i Omega) critical speeds of the
//! undamped rotor with every bearing replaced by an isotropic spring k, against k.
//!
//! With q = Re((a + i b) e^{i Omega t}) in M q'' + Omega G q' + K q = 0 and lambda = i Omega,
//! K (a + i b) = Omega^2 (M - i G)(a + i b); in real form the symmetric pencil
//! diag(K, K) [a; b] = Omega^2 [[M, G], [-G, M]] [a; b], each root twice. Only the lateral
//! DOFs are kept (torsion is uncoupled).

use super::system::whirl_of;
use crate::fe::{bearing::BearingLaw, Bearing, Coefficients, FeRotor, Whirl};
use crate::units::rad_s_to_rpm;
use faer::{c64, Mat};
use serde::Serialize;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct MapOptions {
    /// Bearing stiffnesses (N/m), increasing.
    pub stiffnesses_n_per_m: Vec<f64>,
    /// How many critical speeds per stiffness (the lowest).
    pub count: usize,
}

impl Default for MapOptions {
    /// 1e5 to 1e10 N/m, 8 points a decade, 4 critical speeds.
    fn default() -> Self {
        Self {
            stiffnesses_n_per_m: (0..=40).map(|i| 10f64.powf(5.0 + i as f64 / 8.0)).collect(),
            count: 4,
        }
    }
}

/// One critical speed on the map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapPoint {
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// Whirl of the synchronous shape.
    pub whirl: Whirl,
}

/// The map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalSpeedMap {
    /// Stiffnesses (N/m).
    pub stiffnesses_n_per_m: Vec<f64>,
    /// Per stiffness, the lowest critical speeds (forward and backward, by speed).
    pub critical_speeds: Vec<Vec<MapPoint>>,
}

/// An eigensolver failure.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the eigenvalue solver did not converge at bearing stiffness {stiffness_n_per_m} N/m")]
pub struct MapError {
    /// The stiffness.
    pub stiffness_n_per_m: f64,
}

/// The undamped critical speed map of `rotor`: every bearing with stiffness becomes an
/// isotropic spring k (no damping, no cross terms); pure dampers are dropped.
pub fn critical_speed_map(
    rotor: &FeRotor,
    opts: &MapOptions,
) -> Result<CriticalSpeedMap, MapError> {
    let mut out = Vec::new();
    for &k in &opts.stiffnesses_n_per_m {
        let mut desc = rotor.description().clone();
        desc.bearings = desc
            .bearings
            .iter()
            .filter(|b| {
                let c = b.coefficients(0.0);
                c.kxx != 0.0 || c.kyy != 0.0
            })
            .map(|b| Bearing {
                node: b.node,
                law: BearingLaw::Constant(Coefficients {
                    kxx: k,
                    kyy: k,
                    ..Coefficients::default()
                }),
            })
            .collect();
        desc.motor = None;
        for sh in &mut desc.shaft {
            sh.rayleigh_alpha_per_s = 0.0;
            sh.rayleigh_beta_s = 0.0;
        }
        let r = FeRotor::new(desc);
        out.push(synchronous(&r, opts.count).map_err(|_| MapError {
            stiffness_n_per_m: k,
        })?);
    }
    Ok(CriticalSpeedMap {
        stiffnesses_n_per_m: opts.stiffnesses_n_per_m.clone(),
        critical_speeds: out,
    })
}

fn synchronous(rotor: &FeRotor, count: usize) -> Result<Vec<MapPoint>, ()> {
    let lat: Vec<usize> = (0..rotor.dofs())
        .filter(|&i| !rotor.is_torsional(i))
        .collect();
    let n = lat.len();
    let (m, g, k) = (rotor.mass(), rotor.gyroscopic(), rotor.stiffness(0.0));
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    let mut b = Mat::<f64>::zeros(2 * n, 2 * n);
    for (i, &gi) in lat.iter().enumerate() {
        for (j, &gj) in lat.iter().enumerate() {
            a[(i, j)] = k[(gi, gj)];
            a[(n + i, n + j)] = k[(gi, gj)];
            b[(i, j)] = m[(gi, gj)];
            b[(n + i, n + j)] = m[(gi, gj)];
            b[(i, n + j)] = g[(gi, gj)];
            b[(n + i, j)] = -g[(gi, gj)];
        }
    }
    let gevd = faer::linalg::solvers::GeneralizedEigen::new_from_real(a.as_ref(), b.as_ref())
        .map_err(|_| ())?;
    let (sa, sb, u) = (gevd.S_a(), gevd.S_b(), gevd.U());
    let stations: Vec<(usize, usize)> = (0..rotor.nodes()).map(|p| (5 * p, 5 * p + 1)).collect();
    // Station x, y positions in the lateral list.
    let pos = |g: usize| lat.iter().position(|&l| l == g);
    let local: Vec<(usize, usize)> = stations
        .iter()
        .filter_map(|&(x, y)| Some((pos(x)?, pos(y)?)))
        .collect();
    let mut found: Vec<(f64, Whirl)> = Vec::new();
    for j in 0..2 * n {
        if sb[j].norm() == 0.0 {
            continue;
        }
        let w2 = sa[j] / sb[j];
        if !(w2.re.is_finite() && w2.re > 0.0 && w2.im.abs() <= 1e-8 * w2.re) {
            continue;
        }
        let phi: Vec<c64> = (0..n)
            .map(|i| c64::new(u[(i, j)].re, 0.0) + c64::new(0.0, 1.0) * u[(n + i, j)].re)
            .collect();
        found.push((w2.re.sqrt(), whirl_of(&phi, &local)));
    }
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    // Each root comes twice ((a, b) and (-b, a)).
    let mut out: Vec<MapPoint> = Vec::new();
    for (w, wh) in found {
        if let Some(last) = out.last() {
            if (crate::units::rpm_to_rad_s(last.speed_rpm) - w).abs() <= 1e-7 * w {
                continue;
            }
        }
        out.push(MapPoint {
            speed_rpm: rad_s_to_rpm(w),
            whirl: wh,
        });
        if out.len() == count {
            break;
        }
    }
    Ok(out)
}
