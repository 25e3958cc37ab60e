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
        /// Whether the dropped modes' quasi-static feedback through the gyroscopic moments
        /// and the dampers is added as well (gyro_residual.rs; only with the static
        /// correction, whose residual it uses).
        gyroscopic_correction: bool,
    },
}

impl Reduction {
    /// The same reduction with the gyroscopic residual on or off (no change to `None`).
    pub fn with_gyroscopic_correction(self, on: bool) -> Self {
        match self {
            Self::None => Self::None,
            Self::Modal {
                cutoff_rad_s,
                static_correction,
                ..
            } => Self::Modal {
                cutoff_rad_s,
                static_correction,
                gyroscopic_correction: on,
            },
        }
    }
    /// Whether the gyroscopic residual is asked for.
    pub fn gyroscopic_correction(&self) -> bool {
        matches!(
            self,
            Self::Modal {
                gyroscopic_correction: true,
                ..
            }
        )
    }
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
    /// Per row of Phi, the columns [start, end) outside which it is zero.
    spans: Vec<(usize, usize)>,
}

impl Basis {
    #[allow(clippy::too_many_arguments)]
    fn new(
        keep: Vec<usize>,
        reference: usize,
        phi: Vec<f64>,
        m: usize,
        frequencies_rad_s: Vec<f64>,
        full_max_frequency_rad_s: f64,
        residual: Vec<f64>,
        n_dropped: usize,
    ) -> Self {
        let mut b = Self {
            keep,
            reference,
            phi,
            m,
            frequencies_rad_s,
            full_max_frequency_rad_s,
            residual,
            n_dropped,
            spans: Vec::new(),
        };
        b.find_spans();
        b
    }
    /// Replaces Phi (the same shape) and the kept modes' frequencies.
    pub(crate) fn set_modes(&mut self, phi: Vec<f64>, frequencies_rad_s: Vec<f64>) {
        assert_eq!(phi.len(), self.phi.len(), "Phi keeps its shape");
        self.phi = phi;
        self.frequencies_rad_s = frequencies_rad_s;
        self.find_spans();
    }
    fn find_spans(&mut self) {
        let m = self.m;
        self.spans = self
            .phi
            .chunks(m.max(1))
            .map(|r| match r.iter().position(|v| *v != 0.0) {
                None => (0, 0),
                Some(a) => (a, m - r.iter().rev().position(|v| *v != 0.0).unwrap_or(0)),
            })
            .collect();
    }
    /// Row `i` (a physical DOF) of Phi.
    #[inline]
    pub fn row(&self, i: usize) -> &[f64] {
        &self.phi[i * self.m..(i + 1) * self.m]
    }
    /// The part of row `i` outside which it is zero, and its first column: on a basis solved
    /// per block (blocks.rs) a DOF's row spans its own block's modes only.
    #[inline]
    pub fn row_span(&self, i: usize) -> (usize, &[f64]) {
        let (a, b) = self.spans[i];
        (a, &self.phi[i * self.m + a..i * self.m + b])
    }
    /// Row `i` of Phi times `v` (a vector over the modes): the physical DOF i of q = Phi v.
    #[inline(always)]
    pub fn row_dot(&self, i: usize, v: &[f64]) -> f64 {
        let (a, r) = self.row_span(i);
        super::equations::dot(r, &v[a..])
    }
    /// out += f times row `i` of Phi: the modal force of a physical force f on DOF i.
    #[inline]
    pub fn add_row(&self, i: usize, f: f64, out: &mut [f64]) {
        let (a, r) = self.row_span(i);
        for (o, p) in out[a..].iter_mut().zip(r) {
            *o += p * f;
        }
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
    // Per block of A's pattern (torsion and the two bending planes of a rotor on isotropic
    // bearings): the modes are exactly zero outside their block (blocks.rs).
    let (s, u) = super::blocks::block_eigen(&a, n).map_err(|_| BasisError::Eigen)?;
    let freqs: Vec<f64> = (0..n).map(|i| s[i].max(0.0).sqrt()).collect();
    let full_max = freqs.iter().copied().fold(0.0, f64::max);
    match reduction {
        Reduction::None => {
            let mut phi = vec![0.0; n * n];
            for i in 0..n {
                phi[i * n + i] = 1.0;
            }
            let lowest = freqs
                .iter()
                .copied()
                .filter(|&w| w > 1e-6)
                .fold(f64::INFINITY, f64::min);
            let lowest = if lowest.is_finite() { lowest } else { 1.0 };
            Ok(Basis::new(
                keep,
                reference,
                phi,
                n,
                vec![lowest; n],
                full_max,
                Vec::new(),
                0,
            ))
        }
        Reduction::Modal {
            cutoff_rad_s,
            static_correction,
            ..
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
            Ok(Basis::new(
                keep,
                reference,
                phi,
                m,
                chosen.iter().map(|&j| freqs[j]).collect(),
                full_max,
                residual,
                dropped.len(),
            ))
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
