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
    /// The lowest critical speeds with the rotor's own bearings (their direct stiffnesses
    /// kxx and kyy at the critical speed itself; cross terms and damping dropped): where the
    /// map's curves meet the bearings' stiffness.
    pub at_bearing_stiffness: Vec<MapPoint>,
}

/// An eigensolver failure.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// At one stiffness of the map (N/m).
    #[error("the eigenvalue solver did not converge at bearing stiffness {0} N/m")]
    AtStiffness(f64),
    /// With the rotor's own bearings.
    #[error("the eigenvalue solver did not converge with the rotor's own bearing stiffness")]
    OwnBearings,
}

/// The undamped critical speed map of `rotor`: every bearing with stiffness becomes an
/// isotropic spring k (no damping, no cross terms); pure dampers are dropped.
pub fn critical_speed_map(
    rotor: &FeRotor,
    opts: &MapOptions,
) -> Result<CriticalSpeedMap, MapError> {
    let mut out = Vec::new();
    for &k in &opts.stiffnesses_n_per_m {
        let r = undamped_with(rotor, |_| (k, k));
        out.push(synchronous(&r, opts.count).map_err(|_| MapError::AtStiffness(k))?);
    }
    let at_bearing_stiffness =
        at_bearing_stiffness(rotor, opts.count).map_err(|_| MapError::OwnBearings)?;
    Ok(CriticalSpeedMap {
        stiffnesses_n_per_m: opts.stiffnesses_n_per_m.clone(),
        critical_speeds: out,
        at_bearing_stiffness,
    })
}

/// The undamped rotor of `rotor` with each stiff bearing as `law`'s direct stiffness: no
/// damping, no cross terms, no motor, no Rayleigh damping; pure dampers dropped.
fn undamped_with(rotor: &FeRotor, stiffness: impl Fn(&Bearing) -> (f64, f64)) -> FeRotor {
    let mut desc = rotor.description().clone();
    // Force elements count as bearings here: their coefficients at rest.
    let elements = std::mem::take(&mut desc.elements);
    desc.bearings.extend(elements.iter().map(|e| Bearing {
        node: e.node(),
        law: BearingLaw::Constant(e.coefficients(0.0)),
    }));
    desc.bearings = desc
        .bearings
        .iter()
        .filter(|b| {
            let c = b.coefficients(0.0);
            c.kxx != 0.0 || c.kyy != 0.0
        })
        .map(|b| {
            let (kxx, kyy) = stiffness(b);
            Bearing {
                node: b.node,
                law: BearingLaw::Constant(Coefficients {
                    kxx,
                    kyy,
                    ..Coefficients::default()
                }),
            }
        })
        .collect();
    desc.motor = None;
    for sh in &mut desc.shaft {
        sh.rayleigh_alpha_per_s = 0.0;
        sh.rayleigh_beta_s = 0.0;
    }
    FeRotor::new(desc)
}

/// The lowest `count` undamped synchronous critical speeds with the rotor's own bearings, their
/// direct stiffnesses taken at the critical speed itself: for speed-dependent bearings each
/// critical speed is the fixed point Omega = Omega_i(K(Omega)), iterated from the speed at
/// rest to 1e-10 (at most 100 steps; a critical speed whose iteration does not settle is
/// left out).
fn at_bearing_stiffness(rotor: &FeRotor, count: usize) -> Result<Vec<MapPoint>, ()> {
    let at = |w: f64| {
        undamped_with(rotor, |b| {
            let c = b.coefficients(w);
            (c.kxx, c.kyy)
        })
    };
    let rest = synchronous(&at(0.0), count)?;
    let mut out = Vec::with_capacity(rest.len());
    for (i, p) in rest.into_iter().enumerate() {
        let mut point = p;
        let mut settled = false;
        for _ in 0..100 {
            let w = crate::units::rpm_to_rad_s(point.speed_rpm);
            let Some(next) = synchronous(&at(w), count)?.into_iter().nth(i) else {
                break;
            };
            let done = (next.speed_rpm - point.speed_rpm).abs() <= 1e-10 * next.speed_rpm;
            point = next;
            if done {
                settled = true;
                break;
            }
        }
        if settled {
            out.push(point);
        }
    }
    Ok(out)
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
    // K is definite once the bearings carry the rotor, so solve for mu = 1 / Omega^2:
    // diag(K, K)^-1 B z = mu z, a standard problem (QZ on the indefinite B is slow).
    use faer::linalg::solvers::Solve;
    let kl = Mat::from_fn(n, n, |i, j| a[(i, j)]);
    let llt = kl.llt(faer::Side::Lower).map_err(|_| ())?;
    let top = Mat::from_fn(n, 2 * n, |i, j| b[(i, j)]);
    let bottom = Mat::from_fn(n, 2 * n, |i, j| b[(n + i, j)]);
    let (t, bt) = (llt.solve(&top), llt.solve(&bottom));
    let c = Mat::from_fn(
        2 * n,
        2 * n,
        |i, j| if i < n { t[(i, j)] } else { bt[(i - n, j)] },
    );
    let evd = c.eigen().map_err(|_| ())?;
    let (s, u) = (evd.S(), evd.U());
    let stations: Vec<(usize, usize)> = (0..rotor.nodes()).map(|p| (5 * p, 5 * p + 1)).collect();
    let pos = |g: usize| lat.iter().position(|&l| l == g);
    let local: Vec<(usize, usize)> = stations
        .iter()
        .filter_map(|&(x, y)| Some((pos(x)?, pos(y)?)))
        .collect();
    let mu_max = (0..2 * n).map(|j| s[j].norm()).fold(0.0, f64::max);
    let mut found: Vec<(f64, Whirl)> = Vec::new();
    for j in 0..2 * n {
        let mu = s[j];
        if !(mu.re > 1e-12 * mu_max && mu.im.abs() <= 1e-8 * mu.re) {
            continue;
        }
        // A real eigenvalue's eigenvector is a complex multiple of a real one.
        let re: f64 = (0..2 * n).map(|i| u[(i, j)].re.powi(2)).sum();
        let im: f64 = (0..2 * n).map(|i| u[(i, j)].im.powi(2)).sum();
        let part = |i: usize| if re >= im { u[(i, j)].re } else { u[(i, j)].im };
        let phi: Vec<c64> = (0..n).map(|i| c64::new(part(i), part(n + i))).collect();
        found.push((1.0 / mu.re.sqrt(), whirl_of(&phi, &local)));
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
