//! The coordinates of the transient model: the finite-element DOFs with the reference
//! rotation taken out, and their reduction to the modes below a cutoff.
//!
//! The reference is the motor's rotation when the rotor has a motor, else node 0's torsion:
//! the rotor angle theta is its absolute angle, and every other torsional DOF is measured from
//! it. The remaining `nq` physical DOFs q are written q = Phi eta: Phi is the identity for
//! `Reduction::None`, and for `Reduction::Modal` the undamped modes (mass-normalised) of the
//! constant symmetric stiffness (bearings at rest) against the mass, with theta held, whose
//! natural frequencies lie below the cutoff.

use super::super::rotor::FeRotor;
use faer::Mat;

/// How the shaft's coordinates are reduced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reduction {
    /// Every finite-element DOF kept (the reference the reduction is checked against).
    None,
    /// The modes with theta held whose natural frequency is below `cutoff_rad_s`.
    Modal {
        /// Highest natural frequency kept (rad/s).
        cutoff_rad_s: f64,
        /// Whether the dropped modes' static (residual) flexibility is added at the disks'
        /// unbalance and at the stators (docs/fe_transient.md, "Static correction").
        static_correction: bool,
    },
}

/// Why a basis could not be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BasisError {
    /// The mass with theta held is not positive definite.
    #[error("the mass matrix with the rotor angle held is not positive definite (a DOF without inertia)")]
    MassNotDefinite,
    /// The symmetric eigenproblem failed.
    #[error("the eigenvalue solver did not converge")]
    Eigen,
    /// No mode lies below the cutoff.
    #[error("no mode lies below the cutoff {0} rad/s")]
    NoModes(f64),
}

/// The reduced coordinates.
#[derive(Debug, Clone)]
pub struct Basis {
    /// FE indices of the physical DOFs q (all but the reference).
    pub keep: Vec<usize>,
    /// FE index of the reference rotation.
    pub reference: usize,
    /// Phi, `nq` x `m`, row-major.
    pub phi: Vec<f64>,
    /// Number of reduced coordinates m.
    pub m: usize,
    /// Natural frequency of each reduced coordinate with theta held (rad/s): the modes' for
    /// a modal basis, for the identity the lowest frequency repeated (a scale for tolerances).
    pub frequencies_rad_s: Vec<f64>,
    /// The highest natural frequency of the full model with theta held (rad/s).
    pub full_max_frequency_rad_s: f64,
    /// The dropped modes scaled by their frequency, Psi = Phi_d Omega_d^-1 (`nq` x
    /// `n_dropped`, row-major), when the static correction is asked for (else empty): the
    /// residual flexibility is R = Psi Psi^T = sum over dropped modes phi phi^T / omega^2
    /// = K^-1 - Phi Omega^-2 Phi^T.
    pub residual: Vec<f64>,
    /// Number of columns of `residual`.
    pub n_dropped: usize,
}

impl Basis {
    /// Row `i` (a physical DOF) of Phi.
    #[inline]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.phi[i * self.m..(i + 1) * self.m]
    }
    /// The residual flexibility R_ij between physical DOFs `i` and `j` (m/N or rad/(N m)):
    /// the static deflection at i per unit force at j that the dropped modes carry (0 without
    /// the static correction).
    pub fn residual_flexibility(&self, i: usize, j: usize) -> f64 {
        let n = self.n_dropped;
        if n == 0 {
            return 0.0;
        }
        let (a, b) = (
            &self.residual[i * n..(i + 1) * n],
            &self.residual[j * n..(j + 1) * n],
        );
        a.iter().zip(b).map(|(x, y)| x * y).sum()
    }
    /// Whether the static correction is on (some mode dropped and the correction asked for).
    pub fn corrected(&self) -> bool {
        self.n_dropped > 0
    }
    /// Number of physical DOFs.
    pub fn nq(&self) -> usize {
        self.keep.len()
    }
    /// Position in q of FE index `fe`, `None` for the reference.
    pub fn q_index(&self, fe: usize) -> Option<usize> {
        self.keep.iter().position(|&k| k == fe)
    }
    /// Phi^T A Phi for a matrix A on the physical DOFs (nq x nq, row-major), m x m row-major.
    pub fn project(&self, a: &[f64]) -> Vec<f64> {
        let (n, m) = (self.nq(), self.m);
        let mut ap = vec![0.0; n * m];
        for i in 0..n {
            for k in 0..n {
                let v = a[i * n + k];
                if v != 0.0 {
                    let r = self.row(k);
                    for j in 0..m {
                        ap[i * m + j] += v * r[j];
                    }
                }
            }
        }
        let mut out = vec![0.0; m * m];
        for i in 0..n {
            let r = self.row(i);
            for a_ in 0..m {
                if r[a_] != 0.0 {
                    for b in 0..m {
                        out[a_ * m + b] += r[a_] * ap[i * m + b];
                    }
                }
            }
        }
        out
    }
    /// Phi^T v for a vector on the physical DOFs.
    pub fn project_vector(&self, v: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; self.m];
        for (i, &vi) in v.iter().enumerate() {
            if vi != 0.0 {
                for (o, p) in out.iter_mut().zip(self.row(i)) {
                    *o += p * vi;
                }
            }
        }
        out
    }
}

/// The submatrix of `a` on `keep` (row-major).
pub fn restrict(a: &Mat<f64>, keep: &[usize]) -> Vec<f64> {
    let n = keep.len();
    let mut out = vec![0.0; n * n];
    for (i, &ki) in keep.iter().enumerate() {
        for (j, &kj) in keep.iter().enumerate() {
            out[i * n + j] = a[(ki, kj)];
        }
    }
    out
}

/// Builds the basis of `rotor` with `stiffness_at_rest` (FE, the bearings at zero speed).
pub fn build(
    rotor: &FeRotor,
    stiffness_at_rest: &Mat<f64>,
    reduction: Reduction,
) -> Result<Basis, BasisError> {
    let n_fe = rotor.dofs();
    let reference = rotor
        .motor_dof()
        .unwrap_or(super::super::dof::index(0, super::super::dof::TORSION));
    let keep: Vec<usize> = (0..n_fe).filter(|&i| i != reference).collect();
    let n = keep.len();
    let mass = restrict(rotor.mass(), &keep);
    let mut k = restrict(stiffness_at_rest, &keep);
    for i in 0..n {
        for j in 0..i {
            let s = 0.5 * (k[i * n + j] + k[j * n + i]);
            k[i * n + j] = s;
            k[j * n + i] = s;
        }
    }
    let l = cholesky(&mass, n).ok_or(BasisError::MassNotDefinite)?;
    // A = L^-1 K L^-T, symmetric: X = L^-1 K, A = L^-1 X^T.
    let mut x = k.clone();
    for c in 0..n {
        forward_column(&l, n, &mut x, c);
    }
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = x[j * n + i];
        }
    }
    for c in 0..n {
        forward_column(&l, n, &mut a, c);
    }
    let am = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (a[i * n + j] + a[j * n + i]));
    let evd = am
        .self_adjoint_eigen(faer::Side::Lower)
        .map_err(|_| BasisError::Eigen)?;
    let s = evd.S().column_vector();
    let u = evd.U();
    let freqs: Vec<f64> = (0..n).map(|i| s[i].max(0.0).sqrt()).collect();
    let full_max = freqs.iter().copied().fold(0.0, f64::max);
    match reduction {
        Reduction::None => {
            let mut phi = vec![0.0; n * n];
            for i in 0..n {
                phi[i * n + i] = 1.0;
            }
            let lowest = freqs.iter().copied().find(|&w| w > 1e-6).unwrap_or(1.0);
            Ok(Basis {
                keep,
                reference,
                phi,
                m: n,
                frequencies_rad_s: vec![lowest; n],
                full_max_frequency_rad_s: full_max,
                residual: Vec::new(),
                n_dropped: 0,
            })
        }
        Reduction::Modal {
            cutoff_rad_s,
            static_correction,
        } => {
            let chosen: Vec<usize> = (0..n).filter(|&i| freqs[i] <= cutoff_rad_s).collect();
            if chosen.is_empty() {
                return Err(BasisError::NoModes(cutoff_rad_s));
            }
            // Phi = L^-T V (columns of the chosen eigenvectors); Psi the same of the dropped
            // ones, each divided by its frequency (all above the cutoff, so not zero).
            let modes = |cols: &[usize], scale: &dyn Fn(usize) -> f64| {
                let m = cols.len();
                let mut v = vec![0.0; n * m];
                for (jj, &j) in cols.iter().enumerate() {
                    for i in 0..n {
                        v[i * m + jj] = u[(i, j)] * scale(j);
                    }
                }
                for c in 0..m {
                    backward_transpose_column(&l, n, &mut v, m, c);
                }
                v
            };
            let m = chosen.len();
            let phi = modes(&chosen, &|_| 1.0);
            let dropped: Vec<usize> = if static_correction {
                (0..n).filter(|&i| freqs[i] > cutoff_rad_s).collect()
            } else {
                Vec::new()
            };
            let residual = modes(&dropped, &|j| 1.0 / freqs[j]);
            Ok(Basis {
                keep,
                reference,
                phi,
                m,
                frequencies_rad_s: chosen.iter().map(|&j| freqs[j]).collect(),
                full_max_frequency_rad_s: full_max,
                residual,
                n_dropped: dropped.len(),
            })
        }
    }
}

/// Lower Cholesky factor of a symmetric positive definite n x n matrix (row-major).
pub fn cholesky(a: &[f64], n: usize) -> Option<Vec<f64>> {
    let mut l = vec![0.0; n * n];
    for j in 0..n {
        let mut d = a[j * n + j];
        for k in 0..j {
            d -= l[j * n + k] * l[j * n + k];
        }
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let dj = d.sqrt();
        l[j * n + j] = dj;
        for i in j + 1..n {
            let mut s = a[i * n + j];
            for k in 0..j {
                s -= l[i * n + k] * l[j * n + k];
            }
            l[i * n + j] = s / dj;
        }
    }
    Some(l)
}

/// Solves L x = b in place for column `c` of the n x n row-major `x`.
fn forward_column(l: &[f64], n: usize, x: &mut [f64], c: usize) {
    for i in 0..n {
        let mut s = x[i * n + c];
        for k in 0..i {
            s -= l[i * n + k] * x[k * n + c];
        }
        x[i * n + c] = s / l[i * n + i];
    }
}

/// Solves L^T x = b in place for column `c` of the n x m row-major `x`.
fn backward_transpose_column(l: &[f64], n: usize, x: &mut [f64], m: usize, c: usize) {
    for i in (0..n).rev() {
        let mut s = x[i * m + c];
        for k in i + 1..n {
            s -= l[k * n + i] * x[k * m + c];
        }
        x[i * m + c] = s / l[i * n + i];
    }
}
