//! Which modes a speed scan computes, and how: every mode densely, the lowest ones at full
//! order by shift-invert Arnoldi, or every mode of a reduced modal basis.

use super::arnoldi;
use super::system::{split_degenerate, LinearRotor, SpeedError};
use crate::fe;
use faer::{c64, Mat};
use serde::Serialize;
use std::cell::Cell;

/// The modes computed at each speed of a Campbell diagram; its least stable real part and
/// onset of instability are taken over them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Spectrum {
    /// [`Spectrum::All`] up to [`AUTO_DENSE_DOFS`] DOFs, otherwise [`Spectrum::Lowest`] with
    /// twice the tracked modes (at least 8 more).
    Auto,
    /// Every mode of the full model, by a dense eigen-solve (O(n^3) per speed).
    All,
    /// The lowest `n` modes (by |lambda|) of the full model, by shift-invert Arnoldi: the
    /// same eigenpairs as [`Spectrum::All`] to the solver's backward error (1e-11), at a
    /// fraction of its cost on a large model. Modes above them are not looked at.
    Lowest(usize),
    /// Every mode of the model reduced to its lowest `n` undamped modes at rest (shapes Phi
    /// of K(0) phi = omega^2 M phi, K(0) symmetrised): the Campbell diagram of
    /// (Phi^T M Phi, Phi^T (C + Omega G) Phi, Phi^T K Phi). An approximation whose error
    /// falls as `n` grows; `tests/linear_speed.rs` measures it against full order.
    ModalBasis(usize),
}

/// Largest model (DOFs) that [`Spectrum::Auto`] solves densely.
pub const AUTO_DENSE_DOFS: usize = 100;

impl Spectrum {
    /// `Auto` made definite for a rotor of `dofs` DOFs tracking `tracked` modes.
    pub fn resolve(self, dofs: usize, tracked: usize) -> Self {
        match self {
            Self::Auto if dofs <= AUTO_DENSE_DOFS => Self::All,
            Self::Auto => Self::Lowest((2 * tracked).max(tracked + 8)),
            s => s,
        }
    }
}

/// The modes at one speed: (lambda, q) with Im lambda >= 0, not rigid-body, sorted by
/// |lambda|, degenerate pairs split into their whirls; and the largest Re lambda of them.
pub(crate) struct SpeedModes {
    pub pairs: Vec<(c64, Vec<c64>)>,
    pub least_stable: f64,
}

/// The stability of every mode at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stability {
    /// The largest Re lambda (1/s).
    pub least_stable: f64,
    /// The largest |lambda| (rad/s): the scale of the eigen-solve's rounding.
    pub highest: f64,
}

/// How every mode's stability at one speed is known.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum EveryMode {
    /// Proved: no mode has Re lambda > 0 ([`dissipative`]); nothing was solved.
    Dissipative,
    /// Every eigenvalue solved.
    Solved(Stability),
}

/// K and C at a speed and whether [`dissipative`] holds for them.
type Certificate = (Mat<f64>, Mat<f64>, bool);

/// Relative size below which an asymmetry or a negative eigenvalue is rounding.
const ROUNDING_RELATIVE: f64 = 1e-12;

/// Whether K and C are symmetric positive semi-definite (to rounding). With M definite and
/// G skew, the energy E = 1/2 q'^T M q' + 1/2 q^T K q then has dE/dt = -q'^T C q' <= 0
/// (G does no work), so no solution grows exponentially: every mode has Re lambda <= 0
/// (Kelvin-Tait-Chetaev). A circulatory (skew) stiffness, as cross-coupled bearings give, an
/// asymmetric or indefinite damping, or a negative stiffness defeats the argument, and the
/// modes must be solved.
pub(crate) fn dissipative(k: &Mat<f64>, c: &Mat<f64>) -> bool {
    symmetric_semidefinite(k) && symmetric_semidefinite(c)
}

/// Symmetric to rounding, and A + delta I positive definite (a Cholesky factor exists) with
/// delta = [`ROUNDING_RELATIVE`] times the largest diagonal entry: no eigenvalue below
/// -delta, so singular (rigid-body) directions pass and a negative stiffness does not.
fn symmetric_semidefinite(a: &Mat<f64>) -> bool {
    let n = a.nrows();
    let largest = (0..n).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
    let off = (0..n)
        .flat_map(|j| (0..n).map(move |i| (i, j)))
        .map(|(i, j)| a[(i, j)].abs())
        .fold(0.0, f64::max);
    if off == 0.0 {
        return true;
    }
    let tol = ROUNDING_RELATIVE * off;
    for j in 0..n {
        for i in 0..j {
            if (a[(i, j)] - a[(j, i)]).abs() > tol {
                return false;
            }
        }
    }
    let delta = ROUNDING_RELATIVE * largest.max(f64::MIN_POSITIVE);
    let shifted = Mat::from_fn(n, n, |i, j| match i == j {
        true => a[(i, i)] + delta,
        false => 0.5 * (a[(i, j)] + a[(j, i)]),
    });
    shifted.llt(faer::Side::Lower).is_ok()
}

/// Whether M is positive definite and G skew (to rounding): the rest of [`dissipative`]'s
/// argument, checked once.
fn conservative_gyroscopics(m: &Mat<f64>, g: &Mat<f64>) -> bool {
    let n = m.nrows();
    let largest = |a: &Mat<f64>| {
        (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .map(|(i, j)| a[(i, j)].abs())
            .fold(0.0, f64::max)
    };
    let tol = ROUNDING_RELATIVE * largest(g);
    let skew = (0..n).all(|j| (0..=j).all(|i| (g[(i, j)] + g[(j, i)]).abs() <= tol));
    let m_tol = ROUNDING_RELATIVE * largest(m);
    let m_symmetric = (0..n).all(|j| (0..j).all(|i| (m[(i, j)] - m[(j, i)]).abs() <= m_tol));
    skew && m_symmetric && m.llt(faer::Side::Lower).is_ok()
}

/// A reduced basis: Phi (n x r), Phi^T, and the reduced mass matrix Phi^T M Phi.
struct Basis {
    phi: Mat<f64>,
    phi_t: Mat<f64>,
    mass: Mat<f64>,
}

/// Solves the rotor's modes at any speed under one [`Spectrum`].
pub(crate) struct SpeedSolver<'a, R: LinearRotor + ?Sized> {
    rotor: &'a R,
    spectrum: Spectrum,
    mass: Mat<f64>,
    gyroscopic: Mat<f64>,
    basis: Option<Basis>,
    /// M positive definite and G skew: [`dissipative`] decides from K and C alone.
    conservative_gyroscopics: bool,
    /// The last K and C [`dissipative`] judged, and its verdict.
    last_certificate: Cell<Option<Certificate>>,
    /// The Arnoldi shift s (sigma = -s, 1/s): half the lowest natural frequency at the first
    /// speed.
    shift: Cell<f64>,
    /// Speeds at which the Arnoldi solve did not converge and the dense solver stood in.
    fallbacks: Cell<usize>,
}

impl<'a, R: LinearRotor + ?Sized> SpeedSolver<'a, R> {
    /// A solver for `spectrum` (resolved), its shift set from the modes at `first_speed`.
    pub fn new(rotor: &'a R, spectrum: Spectrum, first_speed: f64) -> Result<Self, SpeedError> {
        let (mass, gyroscopic) = (rotor.mass(), rotor.gyroscopic());
        let mut s = Self {
            rotor,
            spectrum,
            conservative_gyroscopics: conservative_gyroscopics(&mass, &gyroscopic),
            last_certificate: Cell::new(None),
            mass,
            gyroscopic,
            basis: None,
            shift: Cell::new(1.0),
            fallbacks: Cell::new(0),
        };
        match spectrum {
            Spectrum::ModalBasis(r) => s.basis = Some(s.modal_basis(r)?),
            Spectrum::Lowest(_) => {
                // A provisional shift, 1e-3 of the root-mean-square K_ii / M_ii frequency
                // (the mesh's upper frequencies), well above any rigid-body mode; then half
                // the lowest natural frequency found with it.
                let k = rotor.stiffness(first_speed);
                let n = rotor.dofs().max(1);
                let mean = (0..n)
                    .map(|i| k[(i, i)].abs() / s.mass[(i, i)].max(f64::MIN_POSITIVE))
                    .sum::<f64>()
                    / n as f64;
                s.shift.set((1e-3 * mean.sqrt()).max(1.0));
                let first = s.solve(first_speed)?;
                if let Some(p) = first.pairs.first() {
                    s.shift.set((0.5 * p.0.norm()).max(1e-3));
                }
            }
            _ => {}
        }
        Ok(s)
    }

    /// The lowest `r` undamped modes at rest, M-orthonormal. They are the largest
    /// mu = 1 / (omega^2 + s) of M phi = mu (K_s + s M) phi, K_s = (K(0) + K(0)^T) / 2, solved
    /// as the symmetric eigenproblem L^-1 M L^-T u = mu u with K_s + s M = L L^T, phi = L^-T u,
    /// on DOFs scaled to unit mass (M_ii = 1). Solving for mu rather than omega^2 keeps the
    /// low modes accurate (omega^2 would carry an absolute error of eps times the highest
    /// omega^2 of the mesh); s > 0, 1e-6 of the mean diagonal of the scaled K, makes
    /// K_s + s M definite with free rigid-body motion.
    fn modal_basis(&self, r: usize) -> Result<Basis, SpeedError> {
        use faer::linalg::triangular_solve::{
            solve_lower_triangular_in_place, solve_upper_triangular_in_place,
        };
        let fail = || SpeedError { speed_rad_s: 0.0 };
        let n = self.rotor.dofs();
        let r = r.clamp(1, n);
        let k = self.rotor.stiffness(0.0);
        let m = &self.mass;
        let scale: Vec<f64> = (0..n)
            .map(|i| 1.0 / m[(i, i)].max(f64::MIN_POSITIVE).sqrt())
            .collect();
        let ms = Mat::from_fn(n, n, |i, j| scale[i] * m[(i, j)] * scale[j]);
        let ks = Mat::from_fn(n, n, |i, j| {
            0.5 * scale[i] * (k[(i, j)] + k[(j, i)]) * scale[j]
        });
        let s = 1e-6 * (0..n).map(|i| ks[(i, i)].abs()).sum::<f64>() / n as f64;
        let shifted = Mat::from_fn(n, n, |i, j| ks[(i, j)] + s * ms[(i, j)]);
        let llt = shifted.llt(faer::Side::Lower).map_err(|_| fail())?;
        let l = llt.L();
        let mut a = ms;
        solve_lower_triangular_in_place(l, a.as_mut(), faer::Par::Seq);
        let mut a = a.transpose().to_owned();
        solve_lower_triangular_in_place(l, a.as_mut(), faer::Par::Seq);
        let sym = Mat::from_fn(n, n, |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let evd = sym
            .self_adjoint_eigen(faer::Side::Lower)
            .map_err(|_| fail())?;
        // Ascending mu: the lowest modes are the last columns.
        let u = evd.U();
        let mut phi = Mat::from_fn(n, r, |i, j| u[(i, n - 1 - j)]);
        solve_upper_triangular_in_place(l.transpose(), phi.as_mut(), faer::Par::Seq);
        // Back to the physical DOFs, then M-normalised.
        let mut phi = Mat::from_fn(n, r, |i, j| scale[i] * phi[(i, j)]);
        for j in 0..r {
            let mut norm = 0.0;
            for a in 0..n {
                for b in 0..n {
                    norm += phi[(a, j)] * m[(a, b)] * phi[(b, j)];
                }
            }
            let norm = norm.sqrt();
            for i in 0..n {
                phi[(i, j)] /= norm;
            }
        }
        let phi_t = phi.transpose().to_owned();
        let mass = &phi_t * m * &phi;
        Ok(Basis { phi, phi_t, mass })
    }

    /// The modes at `omega_rad_s`.
    pub fn solve(&self, omega_rad_s: f64) -> Result<SpeedModes, SpeedError> {
        let fail = || SpeedError {
            speed_rad_s: omega_rad_s,
        };
        let n = self.rotor.dofs();
        let (d, k) = self.operators(omega_rad_s);
        let mut pairs = match (self.spectrum, &self.basis) {
            (Spectrum::ModalBasis(_), Some(b)) => {
                let (kr, dr) = (&b.phi_t * &k * &b.phi, &b.phi_t * &d * &b.phi);
                let reduced = dense_flexible(&b.mass, &dr, &kr).map_err(|_| fail())?;
                let r = b.phi.ncols();
                reduced
                    .into_iter()
                    .map(|(l, eta)| {
                        let q = (0..n)
                            .map(|i| {
                                (0..r).fold(c64::new(0.0, 0.0), |s, j| s + eta[j] * b.phi[(i, j)])
                            })
                            .collect();
                        (l, q)
                    })
                    .collect()
            }
            (Spectrum::Lowest(count), _) => {
                let s = self.shift.get();
                let rigid = fe::modes::RIGID_BODY_RAD_S.max(1e-6 * s);
                // One more than asked for, so that a degenerate pair at the top is split
                // whole before the truncation.
                let mut pairs = match arnoldi::lowest_pairs(&self.mass, &d, &k, s, count + 1, rigid)
                {
                    Ok(p) => p
                        .pairs
                        .into_iter()
                        .filter(|p| p.0.norm() >= rigid)
                        .collect(),
                    Err(_) => {
                        self.fallbacks.set(self.fallbacks.get() + 1);
                        dense_flexible(&self.mass, &d, &k).map_err(|_| fail())?
                    }
                };
                pairs.truncate(count + 1);
                split_degenerate(self.rotor, &mut pairs);
                pairs.truncate(count);
                pairs
            }
            _ => dense_flexible(&self.mass, &d, &k).map_err(|_| fail())?,
        };
        if !matches!(self.spectrum, Spectrum::Lowest(_)) {
            split_degenerate(self.rotor, &mut pairs);
        }
        let least_stable = pairs
            .iter()
            .map(|p| p.0.re)
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(SpeedModes {
            pairs,
            least_stable,
        })
    }

    /// How every mode of the full model stands at `omega_rad_s`, whatever the spectrum:
    /// proved stable by the energy argument of [`dissipative`] where it applies (no solve),
    /// otherwise [`SpeedSolver::every_mode_solved`].
    pub fn every_mode_stability(&self, omega_rad_s: f64) -> Result<EveryMode, SpeedError> {
        let (k, c) = (
            self.rotor.stiffness(omega_rad_s),
            self.rotor.damping(omega_rad_s),
        );
        // Constant bearings give the same K and C at every speed: decided once.
        let mut last = self.last_certificate.take();
        let proved = match &last {
            Some((lk, lc, proved)) if *lk == k && *lc == c => *proved,
            _ => {
                let proved = self.conservative_gyroscopics && dissipative(&k, &c);
                last = Some((k, c, proved));
                proved
            }
        };
        self.last_certificate.set(last);
        match proved {
            true => Ok(EveryMode::Dissipative),
            false => self.every_mode_solved(omega_rad_s).map(EveryMode::Solved),
        }
    }

    /// The stability of every mode of the full model at `omega_rad_s`: (the largest
    /// Re lambda, the largest |lambda|), rigid-body modes left out as [`SpeedSolver::solve`]
    /// leaves them out. Dense eigenvalues without eigenvectors (the Schur form), so that no
    /// mode above the tracked ones can be unstable unseen.
    pub fn every_mode_solved(&self, omega_rad_s: f64) -> Result<Stability, SpeedError> {
        let (d, k) = self.operators(omega_rad_s);
        let values = fe::eigenvalues(&self.mass, &d, &k).map_err(|_| SpeedError {
            speed_rad_s: omega_rad_s,
        })?;
        let highest = values.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let rigid = fe::modes::RIGID_BODY_RAD_S.max(fe::modes::RIGID_BODY_RELATIVE * highest);
        let least_stable = values
            .iter()
            .filter(|l| l.norm() >= rigid)
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max);
        Ok(Stability {
            least_stable,
            highest,
        })
    }

    /// D = C(Omega) + Omega G and K(Omega).
    fn operators(&self, omega_rad_s: f64) -> (Mat<f64>, Mat<f64>) {
        let n = self.rotor.dofs();
        let mut d = self.rotor.damping(omega_rad_s);
        for j in 0..n {
            for i in 0..n {
                d[(i, j)] += omega_rad_s * self.gyroscopic[(i, j)];
            }
        }
        (d, self.rotor.stiffness(omega_rad_s))
    }

    /// Whether [`SpeedSolver::solve`] returns every mode of the full model.
    pub fn is_every_mode(&self) -> bool {
        self.spectrum == Spectrum::All
    }

    /// How many solves fell back to the dense solver.
    pub fn dense_fallbacks(&self) -> usize {
        self.fallbacks.get()
    }

    /// The rotor's mass matrix.
    pub fn mass(&self) -> &Mat<f64> {
        &self.mass
    }

    /// The rotor.
    pub fn rotor(&self) -> &R {
        self.rotor
    }
}

/// Every non-rigid eigenpair of (M, D, K) by the dense solver, sorted by |lambda|.
fn dense_flexible(
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
) -> Result<Vec<(c64, Vec<c64>)>, fe::modes::EigenFailure> {
    let pairs = fe::eigenpairs(m, d, k)?;
    let highest = pairs.iter().map(|p| p.0.norm()).fold(0.0, f64::max);
    let rigid = fe::modes::RIGID_BODY_RAD_S.max(fe::modes::RIGID_BODY_RELATIVE * highest);
    let mut kept: Vec<(c64, Vec<c64>)> =
        pairs.into_iter().filter(|p| p.0.norm() >= rigid).collect();
    kept.sort_by(|a, b| {
        a.0.norm()
            .total_cmp(&b.0.norm())
            .then(a.0.im.total_cmp(&b.0.im))
    });
    Ok(kept)
}
