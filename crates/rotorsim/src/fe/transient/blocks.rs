//! Symmetric eigenproblems solved block by block.
//!
//! A rotor on isotropic bearings has no stiffness, mass or damping between its torsion, its
//! x-z bending and its y-z bending: their matrices are block diagonal once the DOFs are
//! grouped. A dense eigensolver mixes the blocks (and the two planes' equal frequencies into
//! arbitrary combinations), so every mode would carry every DOF to roundoff and every
//! projection between modes and physical DOFs would cost the full number of modes. Solved per
//! connected block, each mode is exactly zero outside its block, and a physical DOF's row of
//! Phi is nonzero only on its block's modes (`Basis::row_span`). The eigenvalues, and the
//! span of any set of modes closed under equal frequencies, are the same as the dense solve's.

use faer::Mat;

/// The connected components of the nonzero pattern of a symmetric n x n matrix (row-major):
/// each component's indices ascending, the components in the order of their lowest index.
pub(crate) fn components(a: &[f64], n: usize) -> Vec<Vec<usize>> {
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for i in 0..n {
        for j in 0..i {
            if a[i * n + j] != 0.0 || a[j * n + i] != 0.0 {
                let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
                if ri != rj {
                    parent[ri.max(rj)] = ri.min(rj);
                }
            }
        }
    }
    let mut out: Vec<Vec<usize>> = Vec::new();
    let mut slot = vec![usize::MAX; n];
    for i in 0..n {
        let r = root(&mut parent, i);
        if slot[r] == usize::MAX {
            slot[r] = out.len();
            out.push(Vec::new());
        }
        out[slot[r]].push(i);
    }
    out
}

/// The eigenvalues and eigenvectors (columns of an n x n matrix) of the symmetric `a`
/// (row-major), solved per connected block of its nonzero pattern: the columns grouped by
/// block (in the order of [`components`]), ascending within a block, each zero outside it.
/// `Err` when the eigensolver does not converge.
pub(crate) fn block_eigen(a: &[f64], n: usize) -> Result<(Vec<f64>, Mat<f64>), ()> {
    let mut values = Vec::with_capacity(n);
    let mut vectors = Mat::<f64>::zeros(n, n);
    let mut col = 0;
    for block in components(a, n) {
        let b = block.len();
        let sub = Mat::<f64>::from_fn(b, b, |i, j| {
            let (p, q) = (block[i], block[j]);
            0.5 * (a[p * n + q] + a[q * n + p])
        });
        let evd = sub.self_adjoint_eigen(faer::Side::Lower).map_err(|_| ())?;
        let (s, u) = (evd.S().column_vector(), evd.U());
        for j in 0..b {
            values.push(s[j]);
            for (i, &p) in block.iter().enumerate() {
                vectors[(p, col)] = u[(i, j)];
            }
            col += 1;
        }
    }
    Ok((values, vectors))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two blocks interleaved ({0, 2} and {1, 3}): the eigenpairs satisfy A v = lambda v to
    /// roundoff, each vector is zero outside its block, and the eigenvalues are the dense
    /// solver's.
    #[test]
    fn interleaved_blocks_give_the_dense_eigenvalues_with_exact_zeros() {
        let n = 4;
        let mut a = vec![0.0; n * n];
        let mut set = |i: usize, j: usize, v: f64| {
            a[i * n + j] = v;
            a[j * n + i] = v;
        };
        set(0, 0, 4.0);
        set(2, 2, 3.0);
        set(0, 2, 1.5);
        set(1, 1, 4.0);
        set(3, 3, 3.0);
        set(1, 3, 1.5);
        assert_eq!(components(&a, n), vec![vec![0, 2], vec![1, 3]]);
        let (vals, vecs) = block_eigen(&a, n).expect("eigen");
        for j in 0..n {
            for i in 0..n {
                let av: f64 = (0..n).map(|k| a[i * n + k] * vecs[(k, j)]).sum();
                assert!(
                    (av - vals[j] * vecs[(i, j)]).abs() < 1e-14,
                    "A v = lambda v"
                );
            }
            let block = if j < 2 { [1, 3] } else { [0, 2] };
            for i in block {
                assert!(vecs[(i, j)] == 0.0, "mode {j} outside its block");
            }
        }
        let dense = Mat::<f64>::from_fn(n, n, |i, j| a[i * n + j])
            .self_adjoint_eigen(faer::Side::Lower)
            .expect("dense");
        let mut expected: Vec<f64> = (0..n).map(|i| dense.S().column_vector()[i]).collect();
        let mut got = vals.clone();
        expected.sort_by(f64::total_cmp);
        got.sort_by(f64::total_cmp);
        for (g, e) in got.iter().zip(&expected) {
            assert!((g - e).abs() < 1e-13 * e.abs());
        }
    }
}
