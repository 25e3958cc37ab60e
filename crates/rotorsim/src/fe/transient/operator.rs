//! A constant square matrix of the reduced equations (stiffness, damping, gyroscopic), stored
//! by its structure: zero, diagonal (the stiffness in modal coordinates), dense blocks (the
//! modal matrices of a basis solved per block: a run of rows, one block's modes, share their
//! columns, another block's modes), rows of spans (the banded finite-element matrices of the
//! full-order model) or dense.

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
    /// Runs of consecutive rows with one span: (first row, rows, first column, columns,
    /// offset of the block in `values`), each block's values column by column, so that a
    /// product is a sum of columns (axpy over the rows, which vectorises) rather than a dot
    /// product per short row.
    Blocks(Vec<DenseBlock>, Vec<f64>),
    Dense(Vec<f64>),
}

/// A run of rows sharing one span of columns, of [`Kind::Blocks`].
#[derive(Debug, Clone, Copy)]
struct DenseBlock {
    row: usize,
    rows: usize,
    col: usize,
    cols: usize,
    at: usize,
}

/// o += alpha A v for a block `a` stored column by column with `rows` rows: up to 12 rows in
/// one sweep of the columns (the sums of a per-plane block of the modal matrices, 9 rows for
/// a 12-element shaft, all in registers), more 8 and then 4 at a time and the rest one by
/// one. Every row sums its columns in order, so the grouping does not change a bit.
#[inline(always)]
fn add_block(a: &[f64], rows: usize, v: &[f64], alpha: f64, o: &mut [f64]) {
    macro_rules! whole {
        ($($r:literal)*) => {
            match rows {
                $($r => return add_rows::<$r>(a, rows, 0, v, alpha, o),)*
                _ => {}
            }
        };
    }
    whole!(1 2 3 4 5 6 7 8 9 10 11 12);
    let mut r0 = 0;
    while r0 + 8 <= rows {
        add_rows::<8>(a, rows, r0, v, alpha, o);
        r0 += 8;
    }
    if r0 + 4 <= rows {
        add_rows::<4>(a, rows, r0, v, alpha, o);
        r0 += 4;
    }
    while r0 < rows {
        add_rows::<1>(a, rows, r0, v, alpha, o);
        r0 += 1;
    }
}

/// o[r0..r0 + R] += alpha (A v)[r0..r0 + R] for a block `a` stored column by column with
/// `rows` rows: the R sums over the columns in order, held in registers.
#[inline(always)]
fn add_rows<const R: usize>(
    a: &[f64],
    rows: usize,
    r0: usize,
    v: &[f64],
    alpha: f64,
    o: &mut [f64],
) {
    let mut acc = [0.0; R];
    for (j, &vj) in v.iter().enumerate() {
        let at = j * rows + r0;
        let col: &[f64; R] = a[at..at + R].try_into().expect("R rows of column j");
        for k in 0..R {
            acc[k] += col[k] * vj;
        }
    }
    for (oi, s) in o[r0..r0 + R].iter_mut().zip(&acc) {
        *oi += alpha * s;
    }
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
            // skip a quarter of the entries; blocks where rows share their spans in runs
            // (a few runs, not one per row as in a band).
            let blocks = blocks_of(&spans, &a, n);
            if 4 * values.len() > 3 * n * n {
                Kind::Dense(a)
            } else if 3 * blocks.0.len() <= n {
                Kind::Blocks(blocks.0, blocks.1)
            } else {
                Kind::Spans(spans, values)
            }
        };
        Self { n, kind }
    }

    /// Its size n.
    pub(crate) fn n(&self) -> usize {
        self.n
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
            Kind::Spans(_, v) | Kind::Blocks(_, v) => v.len(),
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
            Kind::Blocks(blocks, values) => {
                for b in blocks {
                    let v = &v[b.col..b.col + b.cols];
                    let a = &values[b.at..b.at + b.rows * b.cols];
                    let o = &mut out[b.row..b.row + b.rows];
                    add_block(a, b.rows, v, alpha, o);
                }
            }
            Kind::Dense(a) => {
                for (i, o) in out.iter_mut().enumerate().take(n) {
                    *o += alpha * super::equations::dot(&a[i * n..(i + 1) * n], v);
                }
            }
        }
    }

    /// Whether the rows are stored as dense blocks (for the tests).
    #[cfg(test)]
    fn is_blocks(&self) -> bool {
        matches!(self.kind, Kind::Blocks(..))
    }

    /// u^T A v.
    pub(crate) fn quad(&self, u: &[f64], v: &[f64]) -> f64 {
        let mut tmp = vec![0.0; self.n];
        self.mul(v, &mut tmp);
        super::equations::dot(u, &tmp)
    }
}

/// The runs of consecutive rows with one span (empty rows skipped), and their values column
/// by column.
fn blocks_of(spans: &[(usize, usize, usize)], a: &[f64], n: usize) -> (Vec<DenseBlock>, Vec<f64>) {
    let (mut blocks, mut values): (Vec<DenseBlock>, Vec<f64>) = (Vec::new(), Vec::new());
    let mut i = 0;
    while i < n {
        let (col, _, cols) = spans[i];
        let mut rows = 1;
        while i + rows < n && (spans[i + rows].0, spans[i + rows].2) == (col, cols) {
            rows += 1;
        }
        if cols > 0 {
            let at = values.len();
            for j in col..col + cols {
                values.extend((i..i + rows).map(|r| a[r * n + j]));
            }
            blocks.push(DenseBlock {
                row: i,
                rows,
                col,
                cols,
                at,
            });
        }
        i += rows;
    }
    (blocks, values)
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
        // Two coupled blocks (rows 0..k on columns k..2k+1, rows k..2k+1 on columns 0..k) and
        // an empty last row: the modal gyroscopic matrices' shape; k = 2 and 9 sweep
        // the rows whole, k = 13 takes them 8, 4 and 1 at a time.
        for k in [2, 9, 13] {
            let nb = 2 * k + 2;
            let coupled: Vec<f64> = (0..nb * nb)
                .map(|ij| {
                    let (i, j) = (ij / nb, ij % nb);
                    let on =
                        (i < k && (k..=2 * k).contains(&j)) || ((k..=2 * k).contains(&i) && j < k);
                    if on {
                        0.5 + ij as f64
                    } else {
                        0.0
                    }
                })
                .collect();
            let op = Operator::new(coupled.clone(), nb);
            assert!(op.is_blocks());
            let vb: Vec<f64> = (0..nb).map(|i| 0.3 + i as f64).collect();
            let mut out = vec![1.0; nb];
            op.mul_add(-2.0, &vb, &mut out);
            for i in 0..nb {
                let e: f64 = (0..nb).map(|j| coupled[i * nb + j] * vb[j]).sum();
                let want = 1.0 - 2.0 * e;
                assert!(
                    (out[i] - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "k {k}, row {i}"
                );
            }
        }
        assert!(!Operator::new(banded.clone(), n).is_blocks());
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
