//! A constant square matrix of the reduced equations (stiffness, damping), stored by its
//! structure: zero, diagonal (the stiffness in modal coordinates), sparse (the banded
//! finite-element matrices of the full-order model) or dense (damping in modal coordinates).

/// n x n matrix for products with vectors.
#[derive(Debug, Clone)]
pub(crate) struct Operator {
    n: usize,
    /// Row-major, kept for the dense kind and the quadratic forms.
    kind: Kind,
}

#[derive(Debug, Clone)]
enum Kind {
    Zero,
    Diagonal(Vec<f64>),
    /// Compressed rows: row starts, column indices, values.
    Sparse(Vec<usize>, Vec<usize>, Vec<f64>),
    Dense(Vec<f64>),
}

impl Operator {
    /// From a row-major n x n matrix.
    pub(crate) fn new(a: Vec<f64>, n: usize) -> Self {
        let nnz = a.iter().filter(|v| **v != 0.0).count();
        let diagonal = (0..n).all(|i| (0..n).all(|j| i == j || a[i * n + j] == 0.0));
        let kind = if nnz == 0 {
            Kind::Zero
        } else if diagonal {
            Kind::Diagonal((0..n).map(|i| a[i * n + i]).collect())
        } else if 3 * nnz < n * n {
            let (mut starts, mut cols, mut vals) = (vec![0], Vec::new(), Vec::new());
            for i in 0..n {
                for j in 0..n {
                    if a[i * n + j] != 0.0 {
                        cols.push(j);
                        vals.push(a[i * n + j]);
                    }
                }
                starts.push(cols.len());
            }
            Kind::Sparse(starts, cols, vals)
        } else {
            Kind::Dense(a)
        };
        Self { n, kind }
    }

    /// Whether every entry is zero.
    pub(crate) fn is_zero(&self) -> bool {
        matches!(self.kind, Kind::Zero)
    }

    /// out = A v.
    #[inline]
    pub(crate) fn mul(&self, v: &[f64], out: &mut [f64]) {
        let n = self.n;
        match &self.kind {
            Kind::Zero => out.fill(0.0),
            Kind::Diagonal(d) => {
                for ((o, di), vi) in out.iter_mut().zip(d).zip(v) {
                    *o = di * vi;
                }
            }
            Kind::Sparse(starts, cols, vals) => {
                for (i, o) in out.iter_mut().enumerate().take(n) {
                    let (a, b) = (starts[i], starts[i + 1]);
                    *o = cols[a..b]
                        .iter()
                        .zip(&vals[a..b])
                        .map(|(&j, x)| x * v[j])
                        .sum();
                }
            }
            Kind::Dense(a) => {
                for (i, o) in out.iter_mut().enumerate().take(n) {
                    *o = super::equations::dot(&a[i * n..(i + 1) * n], v);
                }
            }
        }
    }

    /// u^T A v.
    pub(crate) fn quad(&self, u: &[f64], v: &[f64]) -> f64 {
        let mut tmp = vec![0.0; self.n];
        self.mul(v, &mut tmp);
        super::equations::dot(u, &tmp)
    }
}
