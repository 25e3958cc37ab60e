//! The dropped modes' quasi-static response to the kept modes' gyroscopic moments, with the
//! dampers' (docs/fe_transient.md, "Gyroscopic residual").
//!
//! With q = Phi eta + Phi_d zeta (Phi_d^T M Phi = Phi_d^T K Phi = 0, Phi_d mass-normalised,
//! Omega_d its frequencies) and D = C + theta' G the velocity matrix (G skew), the dropped
//! modes respond below their frequencies quasi-statically, z = Omega_d zeta =
//! Psi^T f - Z eta', Z = Psi^T D Phi = X + theta' Y (X = Psi^T C Phi, Y = Psi^T G Phi, Psi =
//! Phi_d Omega_d^-1 `Basis::residual`), and act back on the kept modes with -W^T z',
//! W^T = Phi^T D Psi = X^T - theta' Y^T. Their eta'' term is the reduced mass's
//! -W^T Z = -X^T X (residual.rs, item 1) - theta' S + theta'^2 N, S = X^T Y - Y^T X (skew),
//! N = Y^T Y; their theta'' term theta'' (theta' N - X^T Y) eta' (a column of the mass matrix
//! when theta is free); and the unbalance loads' residual rate W^T Psi^T f_u' (its S' share
//! left out, as for the probes). The N part is conservative: eta' . (theta'^2 N eta'' +
//! theta' theta'' N eta') = d/dt (1/2 theta'^2 eta'^T N eta'), the dropped modes' strain
//! energy, which is counted in the kinetic energy; the rest (the dampers acting on the
//! dropped modes' gyroscopic deflection and the gyroscopic moments on their damped one, and
//! the loads' term) does work, whose power is booked in the static correction's audit slot.
//! The mass matrix then depends on theta', so the accelerations are solved from the assembled
//! (m + 1) x (m + 1) matrix by elimination on each call. The spin is theta' alone (the
//! nodes' torsional rates left out of the correction).

use super::basis::Basis;
use super::equations::dot;
use super::residual::residual_projection;
use std::cell::{Cell, RefCell};

/// The state one [`GyroResidual::solve`] is asked at (its arguments, in its terms).
#[derive(Clone, Copy)]
struct Call<'a> {
    w: f64,
    etad: &'a [f64],
    theta_dd: Option<f64>,
    coef: &'a [(f64, f64)],
    spins: &'a [(f64, f64, f64)],
}

/// A call's matrix, the theta'' column, the loads' rate and the unbalance's D = s X + c Y.
type SolveScratch = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>);

/// The reduced matrices of the correction and what the dense solve needs.
#[derive(Debug, Clone)]
pub(crate) struct GyroResidual {
    /// N = Y^T Y, S = X^T Y - Y^T X and X^T Y (each m x m, row-major).
    pub(crate) added_mass: Vec<f64>,
    skew_mass: Vec<f64>,
    xty: Vec<f64>,
    /// Per unbalanced disk: X^T Psi_x^T, X^T Psi_y^T, Y^T Psi_x^T, Y^T Psi_y^T (each m long,
    /// Psi_x the row of Psi at the disk's x), and its u (kg m).
    loads: Vec<[Vec<f64>; 4]>,
    u_kg_m: Vec<f64>,
    /// The constant mass matrix of the accelerations (n x n, row-major): [[J, c^T], [c, M_r]]
    /// with theta free, M_r prescribed.
    base: Vec<f64>,
    /// Per unbalanced disk, E_i, X_i, Y_i (each n long, back to back; see mass.rs).
    e: Vec<f64>,
    x: Vec<f64>,
    y: Vec<f64>,
    /// Dimension of the solve, and 1 when theta is free (its row and column first).
    n: usize,
    off: usize,
    m: usize,
    /// The matrix of one call, and the non-conservative terms' power of the last solve (W).
    scratch: RefCell<SolveScratch>,
    /// Per unbalanced disk, the indices where E_i is nonzero.
    e_nonzero: Vec<Vec<usize>>,
    power_w: Cell<f64>,
}

/// A^T B for A, B n_dropped x m (m x m, row-major).
fn gram(a: &[f64], b: &[f64], nd: usize, m: usize) -> Vec<f64> {
    let mut out = vec![0.0; m * m];
    for i in 0..m {
        for j in 0..m {
            out[i * m + j] = (0..nd).map(|r| a[r * m + i] * b[r * m + j]).sum();
        }
    }
    out
}

/// A^T v for A n_dropped x m and v n_dropped long.
fn transpose_times(a: &[f64], v: &[f64], m: usize) -> Vec<f64> {
    let mut out = vec![0.0; m];
    for (r, &vr) in v.iter().enumerate() {
        for (o, x) in out.iter_mut().zip(&a[r * m..(r + 1) * m]) {
            *o += vr * x;
        }
    }
    out
}

/// m x m (row-major) times v into `out`.
fn mul(a: &[f64], v: &[f64], out: &mut [f64]) {
    let m = v.len();
    for (i, o) in out.iter_mut().enumerate() {
        *o = dot(&a[i * m..(i + 1) * m], v);
    }
}

impl GyroResidual {
    /// The correction from the basis (its residual Psi), the damping `c` and the gyroscopic
    /// matrix `g` on the physical DOFs (nq x nq, row-major, the same C as the reduced mass's
    /// X^T X), the unbalances (their x and y positions in q and u); `parts` the constant mass
    /// of the accelerations, its dimension (m + 1 with theta free, m prescribed) and the
    /// unbalances' E_i, X_i, Y_i (mod.rs, mass.rs). `None` without a residual, or when G
    /// couples no dropped mode with a kept one.
    pub(crate) fn new(
        basis: &Basis,
        c: &[f64],
        g: &[f64],
        unbalances: &[(usize, usize, f64)],
        parts: super::MassParts,
    ) -> Option<Self> {
        let (m, nd) = (basis.m, basis.n_dropped);
        if nd == 0 {
            return None;
        }
        let yy = residual_projection(basis, g);
        if yy.iter().all(|&v| v == 0.0) {
            return None;
        }
        let xx = residual_projection(basis, c);
        let added_mass = gram(&yy, &yy, nd, m);
        let xty = gram(&xx, &yy, nd, m);
        let skew_mass: Vec<f64> = (0..m * m)
            .map(|ij| xty[ij] - xty[(ij % m) * m + ij / m])
            .collect();
        let psi_row = |i: usize| &basis.residual[i * nd..(i + 1) * nd];
        let loads = unbalances
            .iter()
            .map(|&(ix, iy, _)| {
                [
                    transpose_times(&xx, psi_row(ix), m),
                    transpose_times(&xx, psi_row(iy), m),
                    transpose_times(&yy, psi_row(ix), m),
                    transpose_times(&yy, psi_row(iy), m),
                ]
            })
            .collect();
        let (base, n, vectors) = parts;
        let e_nonzero = vectors[0]
            .iter()
            .map(|v| (0..v.len()).filter(|&i| v[i] != 0.0).collect())
            .collect();
        let [e, x, y] = vectors.map(|v| v.into_iter().flatten().collect::<Vec<f64>>());
        Some(Self {
            added_mass,
            skew_mass,
            xty,
            loads,
            u_kg_m: unbalances.iter().map(|u| u.2).collect(),
            base,
            e,
            x,
            y,
            n,
            off: n - m,
            m,
            e_nonzero,
            scratch: RefCell::new((vec![0.0; n * n], vec![0.0; m], vec![0.0; m], vec![0.0; n])),
            power_w: Cell::new(0.0),
        })
    }

    /// 1/2 theta'^2 eta'^T N eta' (J): the dropped modes' strain energy under the kept
    /// modes' gyroscopic moments.
    pub(crate) fn energy_j(&self, w: f64, etad: &[f64]) -> f64 {
        let m = self.m;
        let q: f64 = (0..m)
            .map(|i| etad[i] * dot(&self.added_mass[i * m..(i + 1) * m], etad))
            .sum();
        0.5 * w * w * q
    }

    /// Solves for the accelerations in place: `r` the generalized forces (theta's row first
    /// when theta is free), `coef[i]` = (-u_i sin a_i, u_i cos a_i), `spins[i]` = (S_i,
    /// sin a_i, cos a_i), `w` = theta', `etad` = eta'; `theta_dd` the imposed theta'' of a
    /// prescribed rotation (its term moved to the right-hand side), `None` when theta is
    /// free. Keeps the power of the terms that do work for [`Self::power_w`].
    ///
    /// The dimension is often a handful of modes (a cutoff near the forcing), where loops of
    /// a run-time length cost more than their arithmetic: up to 6 coordinates the body is
    /// instantiated with the dimension as a constant, so that its loops unroll.
    pub(crate) fn solve(
        &self,
        w: f64,
        etad: &[f64],
        theta_dd: Option<f64>,
        coef: &[(f64, f64)],
        spins: &[(f64, f64, f64)],
        r: &mut [f64],
    ) {
        let call = Call {
            w,
            etad,
            theta_dd,
            coef,
            spins,
        };
        macro_rules! sized {
            ($(($n:literal, $off:literal)),*) => {
                match (self.n, self.off) {
                    $(($n, $off) => self.solve_sized($n, $off, &call, r),)*
                    (n, off) => self.solve_sized(n, off, &call, r),
                }
            };
        }
        sized!(
            (1, 0),
            (2, 0),
            (3, 0),
            (4, 0),
            (5, 0),
            (6, 0),
            (2, 1),
            (3, 1),
            (4, 1),
            (5, 1),
            (6, 1)
        );
    }

    /// [`Self::solve`] for dimension `n` (theta's row first when `off` = 1).
    #[inline(always)]
    fn solve_sized(&self, n: usize, off: usize, call: &Call<'_>, r: &mut [f64]) {
        let Call {
            w,
            etad,
            theta_dd,
            coef,
            spins,
        } = *call;
        let m = n - off;
        let mut guard = self.scratch.borrow_mut();
        let (a, rate, load, d) = &mut *guard;
        a.copy_from_slice(&self.base);
        for i in 0..m {
            let ai = &mut a[(off + i) * n + off..(off + i + 1) * n];
            let (nr, sr) = (
                &self.added_mass[i * m..(i + 1) * m],
                &self.skew_mass[i * m..(i + 1) * m],
            );
            for ((o, nv), sv) in ai.iter_mut().zip(nr).zip(sr) {
                *o += w * (w * nv - sv);
            }
        }
        // theta'' (theta' N - X^T Y) eta': a column with theta free, a force when prescribed.
        mul(&self.added_mass, etad, rate);
        mul(&self.xty, etad, load);
        for (ri, li) in rate.iter_mut().zip(load.iter()) {
            *ri = w * *ri - li;
        }
        for (i, v) in rate.iter().enumerate() {
            match theta_dd {
                None => a[(off + i) * n] += v,
                Some(acc) => r[off + i] -= v * acc,
            }
        }
        // The loads' residual rate, W^T Psi^T f_u' with f_u' = u S^3 (-sin a, cos a).
        load.fill(0.0);
        for (k, &(s, sn, cs)) in spins.iter().enumerate() {
            let f = self.u_kg_m[k] * s * s * s;
            let (fx, fy) = (-f * sn, f * cs);
            let [xx, xy, yx, yy] = &self.loads[k];
            for ((((l, a), b), c), d) in load.iter_mut().zip(xx).zip(xy).zip(yx).zip(yy) {
                *l += (a - w * c) * fx + (b - w * d) * fy;
            }
        }
        for (ri, li) in r[off..].iter_mut().zip(load.iter()) {
            *ri -= li;
        }
        // The unbalances' rank-2 terms E D^T + D E^T, D = s X + c Y: E is nonzero on theta
        // and the disk's torsional modes only, so only those rows and columns change.
        for (k, &(s, c)) in coef.iter().enumerate() {
            let seg = k * n..(k + 1) * n;
            let (e, x, y) = (&self.e[seg.clone()], &self.x[seg.clone()], &self.y[seg]);
            for ((di, xi), yi) in d.iter_mut().zip(x).zip(y) {
                *di = s * xi + c * yi;
            }
            for &i in &self.e_nonzero[k] {
                let ei = e[i];
                for (aij, dj) in a[i * n..(i + 1) * n].iter_mut().zip(d.iter()) {
                    *aij += ei * dj;
                }
                for (j, dj) in d.iter().enumerate() {
                    a[j * n + i] += dj * ei;
                }
            }
        }
        super::mass::gauss_solve_sized(a, r, n);
        // Power on eta' of theta' S eta'' + theta'' X^T Y eta' - W^T Psi^T f_u'.
        let theta_dd = theta_dd.unwrap_or(r[0]);
        let eta_dd = &r[off..];
        let skew: f64 = (0..m)
            .map(|i| etad[i] * dot(&self.skew_mass[i * m..(i + 1) * m], eta_dd))
            .sum();
        let coupled: f64 = (0..m)
            .map(|i| etad[i] * dot(&self.xty[i * m..(i + 1) * m], etad))
            .sum();
        self.power_w
            .set(w * skew + theta_dd * coupled - dot(etad, load));
    }

    /// The power of the correction's terms that do work in the last [`Self::solve`] (W).
    pub(crate) fn power_w(&self) -> f64 {
        self.power_w.get()
    }
}

/// Per unbalanced disk (-u sin a, u cos a), and (S, sin a, cos a).
type Unbalances<'a> = (&'a [(f64, f64)], &'a [(f64, f64, f64)]);

impl super::FeTransient {
    /// Solves the mass matrix of the accelerations in place (`r`: theta's row first when
    /// theta is free, `theta_dd` the imposed theta'' of a prescribed rotation; the
    /// unbalances' coefficients and spins as in [`GyroResidual::solve`]): with the
    /// gyroscopic residual by its dense solve, else by the constant factorisation.
    pub(crate) fn solve_accelerations(
        &self,
        w: f64,
        etad: &[f64],
        theta_dd: Option<f64>,
        (coef, spins): Unbalances,
        r: &mut [f64],
        sc: &mut super::mass::MassScratch,
    ) {
        match &self.gyro_residual {
            Some(g) => g.solve(w, etad, theta_dd, coef, spins, r),
            None => self.mass.solve(coef, r, sc),
        }
    }

    /// The dropped modes' strain energy under the kept modes' gyroscopic moments,
    /// 1/2 theta'^2 eta'^T N eta' (J); 0 without the gyroscopic residual.
    pub(crate) fn gyro_residual_energy_j(&self, w: f64, etad: &[f64]) -> f64 {
        self.gyro_residual
            .as_ref()
            .map_or(0.0, |g| g.energy_j(w, etad))
    }

    /// The power of the correction's terms that do work (W), after the accelerations' solve;
    /// 0 without the gyroscopic residual.
    pub(crate) fn gyro_residual_power_w(&self) -> f64 {
        self.gyro_residual
            .as_ref()
            .map_or(0.0, GyroResidual::power_w)
    }
}

#[cfg(test)]
mod tests {
    use crate::case::{load_any_case_file, AnyCaseFile, DriveProfile, FeCase, FeRun};
    use std::hint::black_box;

    /// The dimension-specialised solve gives the general one's accelerations and power to the
    /// bit, with theta free (4 coordinates, theta's row first) and prescribed (3): two-disk at
    /// a 156 rad/s cutoff, the gyroscopic residual on, at an arbitrary state.
    #[test]
    fn the_sized_solve_is_the_general_one() {
        let path = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/rotors/two-disk.toml");
        for prescribed in [false, true] {
            let AnyCaseFile::FiniteElement(mut f) = load_any_case_file(&path).expect("reads")
            else {
                panic!("a finite-element case");
            };
            let solver = f.solver.get_or_insert_with(Default::default);
            solver.modal_cutoff_rad_s = 156.25;
            solver.gyroscopic_correction = true;
            if prescribed {
                f.drive.get_or_insert_with(Default::default).profile =
                    DriveProfile::PrescribedSpeed;
            }
            let case = FeCase::from_file(&f, "sized").expect("valid");
            let model = FeRun::from_case(&case)
                .expect("run")
                .model()
                .expect("model");
            let g = model.gyro_residual.as_ref().expect("the residual is on");
            assert!(
                g.n <= 6 && g.off == usize::from(!prescribed),
                "n {} off {}",
                g.n,
                g.off
            );
            let etad: Vec<f64> = (0..g.m).map(|i| 1e-3 * (1.0 + i as f64)).collect();
            let coef = [(-2e-5, 3e-5), (1e-5, -4e-5)];
            let spins = [(150.0, 0.6, 0.8), (151.0, -0.28, 0.96)];
            let theta_dd = prescribed.then_some(52.0);
            let r0: Vec<f64> = (0..g.n).map(|i| 0.5 - 0.1 * i as f64).collect();
            let (mut r_sized, mut r_general) = (r0.clone(), r0);
            g.solve(140.0, &etad, theta_dd, &coef, &spins, &mut r_sized);
            let p_sized = g.power_w();
            let (n, off) = (black_box(g.n), black_box(g.off));
            let call = super::Call {
                w: 140.0,
                etad: &etad,
                theta_dd,
                coef: &coef,
                spins: &spins,
            };
            g.solve_sized(n, off, &call, &mut r_general);
            for (a, b) in r_sized.iter().zip(&r_general) {
                assert_eq!(
                    a.to_bits(),
                    b.to_bits(),
                    "{r_sized:?} against {r_general:?}"
                );
            }
            assert_eq!(p_sized.to_bits(), g.power_w().to_bits());
        }
    }
}
