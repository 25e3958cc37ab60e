//! The lowest damped modes of M q'' + D q' + K q = 0 at full order, by shift-invert Arnoldi
//! on the first-order form z = (q, q' / c), without forming or factoring the 2n x 2n state
//! matrix.
//!
//! With A = [[0, I], [-M^-1 K, -M^-1 D]] and a real shift sigma = -s (s > 0), y = (A - sigma)^-1 x
//! is P(sigma) y1 = -(M (x2 + sigma x1) + D x1), y2 = x1 + sigma y1, where
//! P(sigma) = K + sigma D + sigma^2 M: one n x n LU per speed and one solve per Krylov vector.
//! The eigenvalues mu of (A - sigma)^-1 of largest modulus are those lambda = sigma + 1 / mu
//! nearest the shift, i.e. (s small against the frequencies of lightly damped modes) the lowest
//! modes. The Krylov space grows until every wanted Ritz pair has a backward error
//! |P(lambda) q| / ((|lambda|^2 |M| + |lambda| |D| + |K|) |q|) below [`BACKWARD_TOL`]; the
//! velocity part is scaled by c = s so that both halves of the state are of one size.

use faer::{c64, Mat};

/// Largest backward error of an accepted eigenpair.
pub(crate) const BACKWARD_TOL: f64 = 1e-10;

/// Row-major copy of a dense matrix, for the matrix-vector products.
struct Dense {
    n: usize,
    a: Vec<f64>,
    norm: f64,
}

impl Dense {
    fn new(m: &Mat<f64>) -> Self {
        let n = m.nrows();
        let mut a = vec![0.0; n * n];
        let mut norm: f64 = 0.0;
        for i in 0..n {
            let mut row = 0.0;
            for j in 0..n {
                a[i * n + j] = m[(i, j)];
                row += m[(i, j)].abs();
            }
            norm = norm.max(row);
        }
        Self { n, a, norm }
    }

    fn apply(&self, x: &[f64], out: &mut [f64]) {
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            *o = dot(&self.a[i * self.n..(i + 1) * self.n], x);
        }
    }

    fn apply_c(&self, x: &[c64], out: &mut [c64]) {
        for (i, o) in out.iter_mut().enumerate().take(self.n) {
            let row = &self.a[i * self.n..(i + 1) * self.n];
            let mut s = c64::new(0.0, 0.0);
            for (a, v) in row.iter().zip(x) {
                s += *v * *a;
            }
            *o = s;
        }
    }
}

/// Dot product with four partial sums (vectorises).
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut s = [0.0; 4];
    let chunks = a.len() / 4;
    for c in 0..chunks {
        for k in 0..4 {
            s[k] += a[4 * c + k] * b[4 * c + k];
        }
    }
    let mut tail = 0.0;
    for i in 4 * chunks..a.len() {
        tail += a[i] * b[i];
    }
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += alpha * x;
    }
}

/// Why the partial solve gave up (the caller then solves densely).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum ArnoldiFailure {
    /// P(sigma) is singular or not finite.
    Shift,
    /// The Krylov space reached its limit before every wanted pair converged.
    NotConverged,
    /// The small eigenproblem failed.
    Eigen,
}

/// What a partial solve found.
pub(crate) struct Partial {
    /// (lambda, q) with Im lambda >= 0, every finite Ritz pair of the final space whose
    /// backward error is below [`BACKWARD_TOL`], sorted by |lambda|; rigid-body pairs included.
    pub pairs: Vec<(c64, Vec<c64>)>,
}

/// The eigenpairs (lambda, q), Im lambda >= 0, nearest `-shift` (1/s, > 0) of
/// M q'' + D q' + K q = 0 until `wanted` of them with |lambda| >= `rigid` have converged and
/// every Ritz value at least as near the shift has converged too.
pub(crate) fn lowest_pairs(
    m: &Mat<f64>,
    d: &Mat<f64>,
    k: &Mat<f64>,
    shift: f64,
    wanted: usize,
    rigid: f64,
) -> Result<Partial, ArnoldiFailure> {
    use faer::linalg::solvers::Solve;
    let n = m.nrows();
    let sigma = -shift;
    let c = shift;
    let p = Mat::from_fn(n, n, |i, j| {
        k[(i, j)] + sigma * d[(i, j)] + sigma * sigma * m[(i, j)]
    });
    let lu = p.partial_piv_lu();
    let (dm, dd, dk) = (Dense::new(m), Dense::new(d), Dense::new(k));
    // The operator on the scaled state w = (q, v), v = q' / c.
    let mut tmp = vec![0.0; n];
    let mut tmp2 = vec![0.0; n];
    let mut op = |w: &[f64], out: &mut [f64]| -> Result<(), ArnoldiFailure> {
        let (x1, x2) = w.split_at(n);
        for i in 0..n {
            tmp2[i] = c * x2[i] + sigma * x1[i];
        }
        dm.apply(&tmp2, &mut tmp);
        dd.apply(x1, &mut tmp2);
        let rhs = Mat::from_fn(n, 1, |i, _| -(tmp[i] + tmp2[i]));
        let y1 = lu.solve(&rhs);
        for i in 0..n {
            let v = y1[(i, 0)];
            if !v.is_finite() {
                return Err(ArnoldiFailure::Shift);
            }
            out[i] = v;
            out[n + i] = (x1[i] + sigma * v) / c;
        }
        Ok(())
    };
    let dim_full = 2 * n;
    // Block Krylov space of two start vectors: a single vector spans only one direction of
    // each repeated eigenvalue (the x and y modes of an axisymmetric rotor), two span both.
    let mut limit = (4 * wanted + 20).min(dim_full - BLOCK);
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut random = move || -> Vec<f64> {
        (0..dim_full)
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
            })
            .collect()
    };
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for _ in 0..BLOCK {
        let mut v = random();
        orthonormalise(&basis, &mut v, &mut vec![0.0; basis.len() + 1]);
        basis.push(v);
    }
    // h[j] is column j of the projected operator, of length j + BLOCK + 1: Op v_j in terms
    // of v_0 .. v_{j + BLOCK}.
    let mut h: Vec<Vec<f64>> = Vec::new();
    let mut w = vec![0.0; dim_full];
    loop {
        while h.len() < limit {
            let j = h.len();
            op(&basis[j], &mut w)?;
            let mut col = vec![0.0; basis.len() + 1];
            let norm = orthonormalise(&basis, &mut w, &mut col);
            if norm > 0.0 {
                basis.push(w.clone());
            } else {
                // Op v_j lies in the space already: continue the basis with a fresh vector
                // (the relation Op V = V H still holds with a zero entry).
                let mut v = random();
                orthonormalise(&basis, &mut v, &mut vec![0.0; basis.len() + 1]);
                basis.push(v);
            }
            h.push(col);
        }
        let dim = h.len();
        let hm = Mat::from_fn(dim, dim, |i, j| if i < h[j].len() { h[j][i] } else { 0.0 });
        let evd = hm.eigen().map_err(|_| ArnoldiFailure::Eigen)?;
        let (s, u) = (evd.S(), evd.U());
        // Ritz pairs, nearest the shift first.
        let mut order: Vec<usize> = (0..dim)
            .filter(|&j| s[j].norm() > 0.0 && s[j].re.is_finite() && s[j].im.is_finite())
            .collect();
        order.sort_by(|&a, &b| s[b].norm().total_cmp(&s[a].norm()));
        let mut found: Vec<(c64, Vec<c64>)> = Vec::new();
        let mut flexible = 0;
        let mut complete = true;
        for &j in &order {
            let mu = s[j];
            let lambda = c64::new(sigma, 0.0) + mu.inv();
            if lambda.im < 0.0 {
                continue;
            }
            let ritz = |y: &[c64]| {
                let mut q = vec![c64::new(0.0, 0.0); n];
                for (r, v) in basis.iter().take(dim).enumerate() {
                    for i in 0..n {
                        q[i] += y[r] * v[i];
                    }
                }
                q
            };
            let mut y: Vec<c64> = (0..dim).map(|r| u[(r, j)]).collect();
            let mut q = ritz(&y);
            let mut err = backward_error(&dm, &dd, &dk, lambda, &q);
            // The small solver's eigenvectors of a repeated eigenvalue (the x and y modes of
            // an axisymmetric rotor) can carry a part of the conjugate eigenvector; inverse
            // iteration on the projected matrix removes it.
            for _ in 0..2 {
                if err <= BACKWARD_TOL {
                    break;
                }
                y = inverse_step(&hm, mu, &y);
                q = ritz(&y);
                err = backward_error(&dm, &dd, &dk, lambda, &q);
            }
            if err > BACKWARD_TOL {
                complete = false;
                break;
            }
            if lambda.norm() >= rigid {
                flexible += 1;
            }
            found.push((lambda, q));
            if flexible >= wanted {
                break;
            }
        }
        if complete && (flexible >= wanted || dim >= dim_full - BLOCK) {
            found.sort_by(|a, b| {
                a.0.norm()
                    .total_cmp(&b.0.norm())
                    .then(a.0.im.total_cmp(&b.0.im))
            });
            return Ok(Partial { pairs: found });
        }
        if dim >= dim_full - BLOCK {
            return Err(ArnoldiFailure::NotConverged);
        }
        limit = (limit + limit / 2).min(dim_full - BLOCK);
    }
}

/// One step of inverse iteration (H - mu (1 + 1e-12)) x = y on the small matrix, normalised.
fn inverse_step(h: &Mat<f64>, mu: c64, y: &[c64]) -> Vec<c64> {
    use faer::linalg::solvers::Solve;
    let d = h.nrows();
    let shift = mu * (1.0 + 1e-12);
    let a = Mat::<c64>::from_fn(d, d, |i, j| {
        let v = c64::new(h[(i, j)], 0.0);
        if i == j {
            v - shift
        } else {
            v
        }
    });
    let x = a
        .partial_piv_lu()
        .solve(Mat::<c64>::from_fn(d, 1, |i, _| y[i]));
    let norm = (0..d).map(|i| x[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
    if norm > 0.0 && norm.is_finite() {
        (0..d).map(|i| x[(i, 0)] / norm).collect()
    } else {
        y.to_vec()
    }
}

/// Block size of the Krylov space.
const BLOCK: usize = 2;

/// Orthogonalises `w` against `basis` (classical Gram-Schmidt, twice), adds the coefficients
/// to `col[..basis.len()]`, stores the remaining norm in `col[basis.len()]` and normalises `w`;
/// returns the norm, or 0 when `w` lay in the span (to rounding).
fn orthonormalise(basis: &[Vec<f64>], w: &mut [f64], col: &mut [f64]) -> f64 {
    let before = dot(w, w).sqrt();
    for _ in 0..2 {
        for (i, v) in basis.iter().enumerate() {
            let c = dot(v, w);
            col[i] += c;
            axpy(-c, v, w);
        }
    }
    let norm = dot(w, w).sqrt();
    col[basis.len()] = norm;
    if norm <= 1e-12 * before || norm == 0.0 {
        col[basis.len()] = 0.0;
        return 0.0;
    }
    w.iter_mut().for_each(|x| *x /= norm);
    norm
}

/// |P(lambda) q| / ((|lambda|^2 |M| + |lambda| |D| + |K|) |q|), infinity norms.
fn backward_error(m: &Dense, d: &Dense, k: &Dense, lambda: c64, q: &[c64]) -> f64 {
    let n = q.len();
    let (mut a, mut b, mut e) = (
        vec![c64::new(0.0, 0.0); n],
        vec![c64::new(0.0, 0.0); n],
        vec![c64::new(0.0, 0.0); n],
    );
    m.apply_c(q, &mut a);
    d.apply_c(q, &mut b);
    k.apply_c(q, &mut e);
    let l2 = lambda * lambda;
    let r = (0..n)
        .map(|i| (l2 * a[i] + lambda * b[i] + e[i]).norm())
        .fold(0.0, f64::max);
    let qn = q.iter().map(|x| x.norm()).fold(0.0, f64::max);
    let scale = (lambda.norm_sqr() * m.norm + lambda.norm() * d.norm + k.norm) * qn;
    if scale > 0.0 {
        r / scale
    } else {
        f64::INFINITY
    }
}
