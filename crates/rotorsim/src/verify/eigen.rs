//! Natural frequencies of the model linearised at rest: the generalised eigenproblem
//! K v = omega^2 M v on the free coordinates, solved by Cholesky reduction and cyclic Jacobi
//! rotations (small symmetric matrices only).

/// Eigenvalues of the symmetric matrix `a` (n x n, row-major), ascending.
pub(crate) fn symmetric_eigenvalues(mut a: Vec<Vec<f64>>) -> Vec<f64> {
    let n = a.len();
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        let diag: f64 = (0..n).map(|i| a[i][i] * a[i][i]).sum();
        if off <= 1e-30 * diag.max(f64::MIN_POSITIVE) {
            break;
        }
        for p in 0..n {
            for q in (p + 1)..n {
                if a[p][q].abs() <= f64::MIN_POSITIVE {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
            }
        }
    }
    let mut ev: Vec<f64> = (0..n).map(|i| a[i][i]).collect();
    ev.sort_by(f64::total_cmp);
    ev
}

/// Eigenvalues omega^2 of K v = omega^2 M v for symmetric positive definite `m`.
pub(crate) fn generalized_eigenvalues(k: &[Vec<f64>], m: &[Vec<f64>]) -> Vec<f64> {
    let n = m.len();
    // M = L L^T.
    let mut l = vec![vec![0.0; n]; n];
    for j in 0..n {
        let d = m[j][j] - (0..j).map(|p| l[j][p] * l[j][p]).sum::<f64>();
        l[j][j] = d.sqrt();
        for i in (j + 1)..n {
            l[i][j] = (m[i][j] - (0..j).map(|p| l[i][p] * l[j][p]).sum::<f64>()) / l[j][j];
        }
    }
    // A = L^-1 K L^-T, column by column: solve L X = K, then L A^T = X^T.
    let solve_lower = |b: &[f64]| {
        let mut x = vec![0.0; n];
        for i in 0..n {
            x[i] = (b[i] - (0..i).map(|p| l[i][p] * x[p]).sum::<f64>()) / l[i][i];
        }
        x
    };
    let x: Vec<Vec<f64>> = (0..n)
        .map(|c| solve_lower(&(0..n).map(|r| k[r][c]).collect::<Vec<_>>()))
        .collect();
    // x[c] is column c of L^-1 K; rows of (L^-1 K)^T are x[c].
    let a_t: Vec<Vec<f64>> = (0..n)
        .map(|r| solve_lower(&(0..n).map(|c| x[c][r]).collect::<Vec<_>>()))
        .collect();
    let a: Vec<Vec<f64>> = (0..n)
        .map(|i| (0..n).map(|j| 0.5 * (a_t[i][j] + a_t[j][i])).collect())
        .collect();
    symmetric_eigenvalues(a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_mass_chain_has_its_textbook_frequencies() {
        // Masses 1 and 2 joined by a spring 3, the first tied to ground by a spring 1:
        // K = [[4, -3], [-3, 3]], M = diag(1, 2): 2 l^2 - 11 l + 3 = 0, l = (11 -+ sqrt(97)) / 4.
        let k = vec![vec![4.0, -3.0], vec![-3.0, 3.0]];
        let m = vec![vec![1.0, 0.0], vec![0.0, 2.0]];
        let ev = generalized_eigenvalues(&k, &m);
        let exact = [(11.0 - 97f64.sqrt()) / 4.0, (11.0 + 97f64.sqrt()) / 4.0];
        for (a, b) in ev.iter().zip(exact) {
            assert!((a - b).abs() < 1e-13, "{ev:?}");
        }
    }
}
