//! A constant square matrix of the reduced equations (stiffness, damping, gyroscopic), stored
//! by its structure: zero, diagonal (the stiffness in modal coordinates), rows of spans (the
//! banded finite-element matrices of the full-order model, and the modal matrices of a basis
//! solved per block, whose rows are nonzero on their block's modes only) or dense.

/// n x n matrix for products with vectors.
#[derive(Debug, Clone)]
pub(crate) struct Operator {
    n: usize,
    kind: Kind,
}

#[derive(Debug, Clone)]
enum Kind {
    Zero,
    Diagonal(Vec<f64>),
    /// Per row its first and last nonzero column: (start, offset of its values in `values`,
    /// length), the values of each span contiguous (zeros inside a span kept).
    Spans(Vec<(usize, usize, usize)>, Vec<f64>),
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
        } else {
            let (mut spans, mut values) = (Vec::with_capacity(n), Vec::new());
            for row in a.chunks(n) {
                let first = row.iter().position(|v| *v != 0.0);
                let (start, len) = first.map_or((0, 0), |f| {
                    let last = n - 1 - row.iter().rev().position(|v| *v != 0.0).unwrap_or(0);
                    (f, last + 1 - f)
                });
                spans.push((start, values.len(), len));
                values.extend_from_slice(&row[start..start + len]);
            }
            // Dense products vectorise without the spans' bookkeeping: spans only where they
            // skip a quarter of the entries.
            if 4 * values.len() <= 3 * n * n {
                Kind::Spans(spans, values)
            } else {
                Kind::Dense(a)
            }
        };
        Self { n, kind }
    }

    /// Whether every entry is zero.
    pub(crate) fn is_zero(&self) -> bool {
        matches!(self.kind, Kind::Zero)
    }

    /// The number of products a multiplication takes (the entries stored).
    pub(crate) fn cost(&self) -> usize {
        match &self.kind {
            Kind::Zero => 0,
            Kind::Diagonal(d) => d.len(),
            Kind::Spans(_, v) => v.len(),
            Kind::Dense(a) => a.len(),
        }
    }

    /// out = A v.
    #[inline]
    pub(crate) fn mul(&self, v: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        self.mul_add(1.0, v, out);
    }

    /// out += alpha A v.
    #[inline]
    pub(crate) fn mul_add(&self, alpha: f64, v: &[f64], out: &mut [f64]) {
        let n = self.n;
        match &self.kind {
            Kind::Zero => {}
            Kind::Diagonal(d) => {
                for ((o, di), vi) in out.iter_mut().zip(d).zip(v) {
                    *o += alpha * (di * vi);
                }
            }
            Kind::Spans(spans, values) => {
                for (o, &(start, at, len)) in out.iter_mut().zip(spans) {
                    *o += alpha
                        * super::equations::dot(&values[at..at + len], &v[start..start + len]);
                }
            }
            Kind::Dense(a) => {
                for (i, o) in out.iter_mut().enumerate().take(n) {
                    *o += alpha * super::equations::dot(&a[i * n..(i + 1) * n], v);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Every storage kind multiplies as the plain row-major product.
    #[test]
    fn each_kind_multiplies_as_the_dense_matrix() {
        let n: usize = 5;
        let v: Vec<f64> = (0..n).map(|i| 0.3 + i as f64).collect();
        let banded: Vec<f64> = (0..n * n)
            .map(|ij| {
                let (i, j) = (ij / n, ij % n);
                if i.abs_diff(j) <= 1 {
                    1.0 + (i * n + j) as f64
                } else {
                    0.0
                }
            })
            .collect();
        let dense: Vec<f64> = (0..n * n).map(|ij| 1.0 + ij as f64).collect();
        let diagonal: Vec<f64> = (0..n * n)
            .map(|ij| {
                if ij % (n + 1) == 0 {
                    2.0 + ij as f64
                } else {
                    0.0
                }
            })
            .collect();
        for a in [banded, dense, diagonal, vec![0.0; n * n]] {
            let op = Operator::new(a.clone(), n);
            let mut out = vec![0.0; n];
            op.mul(&v, &mut out);
            let mut acc = vec![1.0; n];
            op.mul_add(-2.0, &v, &mut acc);
            for i in 0..n {
                let e: f64 = (0..n).map(|j| a[i * n + j] * v[j]).sum();
                assert!((out[i] - e).abs() <= 1e-12 * e.abs().max(1.0));
                assert!((acc[i] - (1.0 - 2.0 * e)).abs() <= 1e-12 * e.abs().max(1.0));
            }
        }
    }
}
