//! The solve with the state-dependent mass matrix, by a constant factorisation and a small
//! Woodbury correction.
//!
//! The mass matrix of the accelerations x (theta'' and eta'' when theta is free, eta'' alone
//! when theta is prescribed) is
//!
//!   A = B + sum_i (E_i D_i^T + D_i E_i^T),
//!
//! with B constant ([[J, b^T], [b, M_r]] or M_r; M_r = I in mass-normalised modal coordinates),
//! E_i = (1, p_i) or p_i constant (p_i the row of Phi of disk i's torsion), and
//! D_i = u_i (-sin a_i X_i + cos a_i Y_i) (X_i, Y_i the rows of Phi of disk i's x and y): a
//! rank-2 change per unbalanced disk, of the size of u_i = m_u e. With U = [E_1..E_n, D_1..D_n]
//! and W = [[0, I], [I, 0]] (its own inverse), A = B + U W U^T and by Woodbury
//!
//!   A^-1 r = z - B^-1 U S^-1 U^T z,  z = B^-1 r,  S = W + U^T B^-1 U (2n x 2n).
//!
//! B is factored once; B^-1 E_i, B^-1 X_i, B^-1 Y_i and every inner product U^T B^-1 U needs
//! are computed once, so a call costs one triangular solve pair with B, 3n dot products and
//! axpys, and a 2n x 2n elimination. S is well conditioned: its off-diagonal blocks are
//! I + O(u), its D-D block O(u^2).
//!
//! S's E-E block P = E^T B^-1 E is constant. When it is well conditioned (the disks' E_i
//! independent: theta free, or torsional modes enough to tell the disks apart), P^-1 is
//! formed once and S is eliminated by blocks, the n x n Schur complement
//! T = R - Q^T P^-1 Q (Q the E-D block, R the D-D block; T = -P^-1 + O(u)) solved in closed
//! form for one or two disks: no pivot search and one division on the call's path, where the
//! elimination of S with partial pivoting takes 2n dependent divisions. Otherwise (a
//! prescribed rotation with one torsional mode, say, where the E_i are parallel) S is
//! eliminated whole.

use super::runs::Runs;

/// The constant part and the precomputed products.
#[derive(Debug, Clone)]
pub(crate) struct MassSolver {
    /// Dimension of x.
    n: usize,
    /// Lower Cholesky factor of B, row-major.
    chol: Vec<f64>,
    /// When B is the arrowhead [[J, b^T], [b, I]] (theta free, mass-normalised modes): b and
    /// the Schur complement J - b.b, for an O(n) solve.
    arrow: Option<(Vec<f64>, f64)>,
    /// Per unbalanced disk: B^-1 E, B^-1 X, B^-1 Y.
    z_e: Vec<Runs>,
    z_x: Vec<Runs>,
    z_y: Vec<Runs>,
    /// E_i, X_i, Y_i themselves.
    e: Vec<Runs>,
    x: Vec<Runs>,
    y: Vec<Runs>,
    /// Gram entries, row-major n_u x n_u: E_i.B^-1 E_j, E_i.B^-1 X_j, E_i.B^-1 Y_j,
    /// X_i.B^-1 X_j, X_i.B^-1 Y_j, Y_i.B^-1 Y_j.
    g_ee: Vec<f64>,
    g_ex: Vec<f64>,
    g_ey: Vec<f64>,
    g_xx: Vec<f64>,
    g_xy: Vec<f64>,
    g_yy: Vec<f64>,
    /// Number of unbalanced disks.
    n_u: usize,
    /// P^-1 (n_u x n_u, row-major) when P = E^T B^-1 E is well conditioned.
    p_inv: Option<Vec<f64>>,
}

/// Per-call scratch of [`MassSolver::solve`].
#[derive(Debug, Clone, Default)]
pub(crate) struct MassScratch {
    s: Vec<f64>,
    w: Vec<f64>,
}

impl MassScratch {
    pub(crate) fn new(n_u: usize) -> Self {
        Self {
            s: vec![0.0; 4 * n_u * n_u],
            w: vec![0.0; 2 * n_u],
        }
    }
}

/// Why the mass matrix could not be factored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NotDefinite;

impl MassSolver {
    /// `b` the constant part (n x n, row-major, symmetric positive definite); `e`, `x`, `y`
    /// the vectors E_i, X_i, Y_i of each unbalanced disk (each `n` long).
    pub(crate) fn new(
        b: &[f64],
        n: usize,
        e: Vec<Vec<f64>>,
        x: Vec<Vec<f64>>,
        y: Vec<Vec<f64>>,
    ) -> Result<Self, NotDefinite> {
        let chol = super::basis::cholesky(b, n).ok_or(NotDefinite)?;
        let identity_block = n > 1
            && (1..n).all(|i| {
                (1..n).all(|j| (b[i * n + j] - f64::from(u8::from(i == j))).abs() < 1e-12)
            });
        let arrow = identity_block.then(|| {
            let c: Vec<f64> = b[1..n].to_vec();
            let schur = b[0] - super::equations::dot(&c, &c);
            (c, schur)
        });
        let n_u = e.len();
        let solve_each = |v: &[Vec<f64>]| -> Vec<f64> {
            let mut out = Vec::with_capacity(n * n_u);
            for vi in v {
                let mut z = vi.clone();
                base_solve(&chol, arrow.as_ref(), n, &mut z);
                out.extend_from_slice(&z);
            }
            out
        };
        let (z_e, z_x, z_y) = (solve_each(&e), solve_each(&x), solve_each(&y));
        let flat = |v: Vec<Vec<f64>>| v.into_iter().flatten().collect::<Vec<f64>>();
        let (e, x, y) = (flat(e), flat(x), flat(y));
        let runs = |v: &[f64]| -> Vec<Runs> { v.chunks(n).map(Runs::new).collect() };
        let gram = |a: &[f64], z: &[f64]| -> Vec<f64> {
            let mut g = vec![0.0; n_u * n_u];
            for i in 0..n_u {
                for j in 0..n_u {
                    g[i * n_u + j] =
                        super::equations::dot(&a[i * n..(i + 1) * n], &z[j * n..(j + 1) * n]);
                }
            }
            g
        };
        let g_ee = gram(&e, &z_e);
        let p_inv = inverse_if_well_conditioned(&g_ee, n_u);
        Ok(Self {
            p_inv,
            g_ee,
            g_ex: gram(&e, &z_x),
            g_ey: gram(&e, &z_y),
            g_xx: gram(&x, &z_x),
            g_xy: gram(&x, &z_y),
            g_yy: gram(&y, &z_y),
            n,
            chol,
            arrow,
            z_e: runs(&z_e),
            z_x: runs(&z_x),
            z_y: runs(&z_y),
            e: runs(&e),
            x: runs(&x),
            y: runs(&y),
            n_u,
        })
    }

    /// Solves A x = r in place, `coef[i]` = (-u_i sin a_i, u_i cos a_i) the coefficients of
    /// D_i on X_i and Y_i.
    pub(crate) fn solve(&self, coef: &[(f64, f64)], r: &mut [f64], sc: &mut MassScratch) {
        let (n, nu) = (self.n, self.n_u);
        base_solve(&self.chol, self.arrow.as_ref(), n, r);
        if nu == 0 {
            return;
        }
        let k = 2 * nu;
        let (s, w) = (&mut sc.s, &mut sc.w);
        for i in 0..nu {
            let (a_i, b_i) = coef[i];
            let ez = self.e[i].dot(r);
            let xz = self.x[i].dot(r);
            let yz = self.y[i].dot(r);
            w[i] = ez;
            w[nu + i] = a_i * xz + b_i * yz;
            for j in 0..nu {
                let (a_j, b_j) = coef[j];
                let ij = i * nu + j;
                let ji = j * nu + i;
                s[i * k + j] = self.g_ee[ij];
                let ed = a_j * self.g_ex[ij] + b_j * self.g_ey[ij] + f64::from(u8::from(i == j));
                s[i * k + nu + j] = ed;
                s[(nu + j) * k + i] = ed;
                s[(nu + i) * k + nu + j] = a_i * a_j * self.g_xx[ij]
                    + a_i * b_j * self.g_xy[ij]
                    + b_i * a_j * self.g_xy[ji]
                    + b_i * b_j * self.g_yy[ij];
            }
        }
        match &self.p_inv {
            Some(p_inv) => block_solve(p_inv, s, w, nu),
            None => gauss_solve(s, w, k),
        }
        for i in 0..nu {
            let (a_i, b_i) = coef[i];
            let (ye, yd) = (w[i], w[nu + i]);
            self.z_e[i].add_to(-ye, r);
            self.z_x[i].add_to(-yd * a_i, r);
            self.z_y[i].add_to(-yd * b_i, r);
        }
    }
}

/// P^-1 of the symmetric n x n `p` when it is positive definite with every Cholesky pivot
/// above 1e-10 of its largest diagonal entry (a condition number below about 1e10).
fn inverse_if_well_conditioned(p: &[f64], n: usize) -> Option<Vec<f64>> {
    let l = super::basis::cholesky(p, n)?;
    let largest = (0..n).map(|i| p[i * n + i]).fold(0.0, f64::max);
    if (0..n).any(|i| l[i * n + i] * l[i * n + i] <= 1e-10 * largest) {
        return None;
    }
    let mut inv = vec![0.0; n * n];
    for c in 0..n {
        let mut col: Vec<f64> = (0..n).map(|i| f64::from(u8::from(i == c))).collect();
        cholesky_solve(&l, n, &mut col);
        for i in 0..n {
            inv[i * n + c] = col[i];
        }
    }
    Some(inv)
}

/// Solves S y = w in place for S = [[P, Q], [Q^T, R]] (2 nu x 2 nu, row-major in `s`, its P
/// block unused) by blocks with the constant P^-1: with Y = P^-1 Q, the Schur complement
/// T = R - Q^T Y gives T y2 = w2 - Y^T w1, then y1 = P^-1 w1 - Y y2.
fn block_solve(p_inv: &[f64], s: &mut [f64], w: &mut [f64], nu: usize) {
    const INLINE: usize = 4;
    let k = 2 * nu;
    if nu > INLINE {
        return gauss_solve(s, w, k);
    }
    let q = |i: usize, j: usize| s[i * k + nu + j];
    let mut y = [[0.0; INLINE]; INLINE];
    for i in 0..nu {
        for j in 0..nu {
            y[i][j] = (0..nu).map(|l| p_inv[i * nu + l] * q(l, j)).sum();
        }
    }
    let mut t = [[0.0; INLINE]; INLINE];
    let mut rhs = [0.0; INLINE];
    for i in 0..nu {
        for j in 0..nu {
            let qty: f64 = (0..nu).map(|l| q(l, i) * y[l][j]).sum();
            t[i][j] = s[(nu + i) * k + nu + j] - qty;
        }
        rhs[i] = w[nu + i] - (0..nu).map(|l| y[l][i] * w[l]).sum::<f64>();
    }
    let mut y2 = [0.0; INLINE];
    match nu {
        1 => y2[0] = rhs[0] / t[0][0],
        2 => {
            let inv_det = 1.0 / (t[0][0] * t[1][1] - t[0][1] * t[1][0]);
            y2[0] = (t[1][1] * rhs[0] - t[0][1] * rhs[1]) * inv_det;
            y2[1] = (t[0][0] * rhs[1] - t[1][0] * rhs[0]) * inv_det;
        }
        _ => {
            let mut flat = [0.0; INLINE * INLINE];
            for ij in 0..nu * nu {
                flat[ij] = t[ij / nu][ij % nu];
            }
            y2[..nu].copy_from_slice(&rhs[..nu]);
            gauss_solve(&mut flat[..nu * nu], &mut y2[..nu], nu);
        }
    }
    let mut y1 = [0.0; INLINE];
    for i in 0..nu {
        let pw: f64 = (0..nu).map(|l| p_inv[i * nu + l] * w[l]).sum();
        y1[i] = pw - (0..nu).map(|l| y[i][l] * y2[l]).sum::<f64>();
    }
    w[..nu].copy_from_slice(&y1[..nu]);
    w[nu..k].copy_from_slice(&y2[..nu]);
}

/// Solves B x = r in place: by the arrowhead's closed form x0 = (r0 - b.r_q) / (J - b.b),
/// x_q = r_q - b x0 when B is one, else by its Cholesky factor.
fn base_solve(l: &[f64], arrow: Option<&(Vec<f64>, f64)>, n: usize, r: &mut [f64]) {
    match arrow {
        Some((b, schur)) => {
            let x0 = (r[0] - super::equations::dot(b, &r[1..])) / schur;
            r[0] = x0;
            for (ri, bi) in r[1..].iter_mut().zip(b) {
                *ri -= bi * x0;
            }
        }
        None => cholesky_solve(l, n, r),
    }
}

/// Solves L L^T x = r in place for the row-major lower factor L.
fn cholesky_solve(l: &[f64], n: usize, r: &mut [f64]) {
    for i in 0..n {
        let row = &l[i * n..i * n + i];
        let s = r[i] - super::equations::dot(row, &r[..i]);
        r[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = r[i];
        for k in i + 1..n {
            s -= l[k * n + i] * r[k];
        }
        r[i] = s / l[i * n + i];
    }
}

/// Gaussian elimination with partial pivoting on the k x k row-major `a`, `b` overwritten
/// with the solution.
pub(crate) fn gauss_solve(a: &mut [f64], b: &mut [f64], k: usize) {
    gauss_solve_sized(a, b, k);
}

/// [`gauss_solve`], inlined into its caller so that a dimension known there as a constant
/// unrolls its loops.
#[inline(always)]
pub(crate) fn gauss_solve_sized(a: &mut [f64], b: &mut [f64], k: usize) {
    for c in 0..k {
        let mut p = c;
        for i in c + 1..k {
            if a[i * k + c].abs() > a[p * k + c].abs() {
                p = i;
            }
        }
        if p != c {
            let (upper, lower) = a.split_at_mut(p * k);
            upper[c * k..(c + 1) * k].swap_with_slice(&mut lower[..k]);
            b.swap(c, p);
        }
        let (head, tail) = a.split_at_mut((c + 1) * k);
        let pivot_row = &head[c * k + c..(c + 1) * k];
        let d = pivot_row[0];
        let bc = b[c];
        for (row, bi) in tail.chunks_exact_mut(k).zip(b[c + 1..].iter_mut()) {
            let f = row[c] / d;
            if f != 0.0 {
                for (x, pv) in row[c..].iter_mut().zip(pivot_row) {
                    *x -= f * pv;
                }
                *bi -= f * bc;
            }
        }
    }
    for c in (0..k).rev() {
        let row = &a[c * k..(c + 1) * k];
        let s = b[c] - super::equations::dot(&row[c + 1..], &b[c + 1..]);
        b[c] = s / row[c];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Woodbury solve against a dense solve of the assembled matrix.
    #[test]
    fn woodbury_solve_matches_the_assembled_matrix() {
        for arrowhead in [false, true] {
            for nu in [1, 2, 3] {
                check_woodbury(arrowhead, nu, false);
            }
            check_woodbury(arrowhead, 2, true);
        }
    }

    /// `nu` unbalanced disks; `parallel_e`: the two disks' E_i equal, so that P is singular
    /// and S is eliminated whole; else P is well conditioned and S is eliminated by blocks
    /// (in closed form for one and two disks, by elimination of T for three).
    fn check_woodbury(arrowhead: bool, nu: usize, parallel_e: bool) {
        let n = 6;
        let mut b = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                if arrowhead {
                    b[i * n + j] = match (i, j) {
                        (0, 0) => 4.0,
                        (0, k) | (k, 0) => 0.2 * k as f64,
                        _ => f64::from(u8::from(i == j)),
                    };
                    continue;
                }
                b[i * n + j] = if i == j {
                    3.0 + i as f64
                } else {
                    0.3 / (1.0 + (i + j) as f64)
                };
            }
        }
        let vecs =
            |seed: f64| -> Vec<f64> { (0..n).map(|k| (seed * (k as f64 + 1.0)).sin()).collect() };
        let seeds_e = [0.7, if parallel_e { 0.7 } else { 1.9 }, 2.9];
        let (e, x, y): (Vec<_>, Vec<_>, Vec<_>) = (
            seeds_e[..nu].iter().map(|&s| vecs(s)).collect(),
            [2.3, 0.4, 1.1][..nu].iter().map(|&s| vecs(s)).collect(),
            [3.1, 1.3, 2.6][..nu].iter().map(|&s| vecs(s)).collect(),
        );
        let coef = &[(-0.2_f64, 0.5_f64), (0.35, -0.1), (0.15, 0.25)][..nu];
        let mut a = b.clone();
        for i in 0..nu {
            let d: Vec<f64> = (0..n)
                .map(|k| coef[i].0 * x[i][k] + coef[i].1 * y[i][k])
                .collect();
            for p in 0..n {
                for q in 0..n {
                    a[p * n + q] += e[i][p] * d[q] + d[p] * e[i][q];
                }
            }
        }
        let solver = MassSolver::new(&b, n, e, x, y).expect("definite");
        assert_eq!(solver.arrow.is_some(), arrowhead);
        assert_eq!(solver.p_inv.is_some(), !parallel_e);
        let r: Vec<f64> = (0..n).map(|k| 1.0 + k as f64).collect();
        let mut xw = r.clone();
        solver.solve(coef, &mut xw, &mut MassScratch::new(nu));
        let mut aa = a.clone();
        let mut xd = r.clone();
        gauss_solve(&mut aa, &mut xd, n);
        for k in 0..n {
            assert!(
                (xw[k] - xd[k]).abs() < 1e-12 * xd[k].abs().max(1.0),
                "{xw:?} {xd:?}"
            );
        }
        // And A x = r.
        for p in 0..n {
            let ax: f64 = (0..n).map(|q| a[p * n + q] * xw[q]).sum();
            assert!((ax - r[p]).abs() < 1e-12 * r[p].abs());
        }
    }
}
