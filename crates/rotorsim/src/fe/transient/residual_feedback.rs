//! The dropped modes' quasi-static feedback on the kept modes, complete to first order in
//! their residual flexibility R (docs/fe_transient.md, "Feedback of the dropped modes").
//!
//! Every linear force outside the modes' symmetric stiffness, H q = K_a q + D q' with K_a
//! the skew (cross-coupled) stiffness and D = C + theta' G, moves the dropped modes by
//! R g0, g0 = f - H Phi eta (f the unbalance loads): the static correction already shows
//! that shift at the probes and stators (residual.rs). Here the same forces act back on it:
//! the kept rows gain -Phi^T H R g0, i.e.
//!
//! ```text
//! + P1 eta + (P2 + theta' P3) eta'        P1 = Phi^T K_a R K_a Phi (symmetric),
//!                                         P2 = Phi^T (K_a R C + C R K_a) Phi (skew),
//!                                         P3 = Phi^T (K_a R G + G R K_a) Phi (symmetric),
//! + (E0 + theta' S + theta'^2 T) eta''    S = Phi^T (C R G + G R C) Phi (skew),
//!                                         T = Phi^T G R G Phi (symmetric),
//! - Phi^T K_a R f_u - Phi^T D R f_u'      f_u' = u S^3 (-sin a, cos a),
//! ```
//!
//! with E0 = Phi^T C R C Phi - X^T X the part of the dampers' term that the reduced mass's
//! X^T X (residual.rs, item 1) misses when C is not symmetric. P1 and P2 are constant and
//! join the reduced skew stiffness and damping operators ([`ResidualFeedback::folded`]). The
//! eta'' terms are evaluated on the accelerations of the equations without them and solved
//! once more with the same mass (one Neumann step): the error is of second order in R, as
//! the elimination's own. Left out: the rotor's angular acceleration's terms theta'' (Phi^T
//! C R G Phi + theta' T) eta' (and the bearings' G-row share of it), of relative size
//! theta'' / theta'^2 against the theta' S and theta'^2 T terms (5e-4 at the two-disk
//! start-up's 3000 rpm critical speed), which would cost two more products a call. The
//! power on eta' of every term but P1 and P2 is booked in the static correction's audit
//! slot (P2's is zero, P1's is booked with the skew stiffness's work), so the energy balance
//! closes exactly.
//!
//! With the dense gyroscopic residual (gyro_residual.rs), which solves the theta'-dependent
//! mass exactly and carries the unbalance loads' D R f_u', only the K_a terms are added here.
//!
//! A speed-dependent bearing b (a table, Tam's law) is in the constant matrices with its
//! coefficients at rest (so its dampers' share of the reduced mass, X^T X, is exact), and
//! adds H_b = dk + dc d/dt at its node, dk = k(theta') - k(0), dc = c(theta') - c(0): its
//! force on the kept motion, p_b = -(dk u_b + dc u_b'), is one more point load whose residual
//! the constant forces act on (its Phi^T A R e vectors, as a disk's), and the bearing acts on
//! its node's residual shift s_b (under the unbalance loads, the constant forces through the
//! node's linear rows and every speed-dependent bearing's p) with the force -(dk s_b + dc
//! s_b'). Left out: the coefficients' own rate (d k / d theta') theta''.

use super::basis::Basis;
use super::operator::Operator;
use super::residual::{apply, block, linear_rows, residual_projection, Block, LinearForces};
use super::runs::Runs;
use super::Site;

/// A speed-dependent bearing's share (see the module's doc).
#[derive(Debug, Clone)]
pub(crate) struct BearingTerms {
    site: Site,
    /// Its node's six linear rows (residual.rs, `StaticCorrection::stator_linear`).
    linear: Vec<Runs>,
    /// Phi^T A R e_x, Phi^T A R e_y at its node for A = K_a, C, G (empty where A is zero).
    loads: [Vec<f64>; 6],
    /// R between its node and each speed-dependent bearing's, and each unbalanced disk's.
    to_bearings: Vec<Block>,
    to_unbalances: Vec<Block>,
}

/// A speed-dependent bearing's coefficients at the current speed beyond those at rest:
/// stiffness, damping.
pub(crate) type BearingCoefficients = (Block, Block);

/// The reduced matrices and vectors of the feedback.
#[derive(Debug, Clone)]
pub(crate) struct ResidualFeedback {
    /// P1 and P2 (m x m, row-major), which are constant: they join the reduced skew
    /// stiffness and damping operators ([`Self::folded`]); P3, applied with theta'. All zero
    /// without a skew stiffness.
    stiffness: Vec<f64>,
    damping: Vec<f64>,
    spin_damping: Operator,
    /// E0, S, T (m x m): the acceleration terms; `None` with the dense gyroscopic residual.
    accelerations: Option<AccelerationTerms>,
    /// Per unbalanced disk, Phi^T A R e_x and Phi^T A R e_y for A = K_a, C, G (each m long;
    /// C and G empty with the dense gyroscopic residual), and its u (kg m).
    loads: Vec<[Vec<f64>; 6]>,
    u_kg_m: Vec<f64>,
    /// The speed-dependent bearings' terms.
    bearings: Vec<BearingTerms>,
}

#[derive(Debug, Clone)]
struct AccelerationTerms {
    constant: Operator,
    skew: Operator,
    spin: Operator,
}

/// A^T B for A, B n_dropped x m (m x m, row-major).
fn gram(a: &[f64], b: &[f64], nd: usize, m: usize) -> Vec<f64> {
    let mut out = vec![0.0; m * m];
    for r in 0..nd {
        let (ar, br) = (&a[r * m..(r + 1) * m], &b[r * m..(r + 1) * m]);
        for (i, &ai) in ar.iter().enumerate() {
            if ai != 0.0 {
                for (o, bj) in out[i * m..(i + 1) * m].iter_mut().zip(br) {
                    *o += ai * bj;
                }
            }
        }
    }
    out
}

fn transpose(a: &[f64], n: usize) -> Vec<f64> {
    (0..n * n).map(|ij| a[(ij % n) * n + ij / n]).collect()
}

fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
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

/// The projections of one matrix A: Psi^T A Phi and Psi^T A^T Phi (n_dropped x m), so that
/// Phi^T A R B Phi = (Psi^T A^T Phi)^T (Psi^T B Phi).
struct Projected {
    right: Vec<f64>,
    left: Vec<f64>,
    zero: bool,
}

impl Projected {
    fn new(basis: &Basis, a: &[f64]) -> Self {
        let n = basis.nq();
        Self {
            right: residual_projection(basis, a),
            left: residual_projection(basis, &transpose(a, n)),
            zero: a.iter().all(|&v| v == 0.0),
        }
    }
}

impl ResidualFeedback {
    /// The feedback of the basis's dropped modes (its residual Psi) under the skew stiffness
    /// `skew`, the damping `c` and the gyroscopic matrix `g` on the physical DOFs (each nq x
    /// nq, row-major), for the unbalances (their x and y positions in q and u); `dense_gyro`
    /// when the gyroscopic residual's dense solve carries the acceleration and load terms.
    /// `None` without a residual or when no term is nonzero.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        basis: &Basis,
        skew: &[f64],
        c: &[f64],
        g: &[f64],
        unbalances: &[(Site, f64)],
        bearings: &[Site],
        dense_gyro: bool,
    ) -> Option<Self> {
        let forces = LinearForces {
            skew,
            damping: c,
            gyroscopic: g,
        };
        let (m, nd) = (basis.m, basis.n_dropped);
        if nd == 0 {
            return None;
        }
        let (k, c, g) = (
            Projected::new(basis, skew),
            Projected::new(basis, c),
            Projected::new(basis, g),
        );
        let pair = |a: &Projected, b: &Projected| {
            if a.zero || b.zero {
                vec![0.0; m * m]
            } else {
                add(
                    &gram(&a.left, &b.right, nd, m),
                    &gram(&b.left, &a.right, nd, m),
                )
            }
        };
        let stiffness = if k.zero {
            vec![0.0; m * m]
        } else {
            gram(&k.left, &k.right, nd, m)
        };
        let accelerations = (!dense_gyro).then(|| {
            let cc = gram(&c.left, &c.right, nd, m);
            let xtx = gram(&c.right, &c.right, nd, m);
            AccelerationTerms {
                constant: Operator::new(cc.iter().zip(&xtx).map(|(a, b)| a - b).collect(), m),
                skew: Operator::new(pair(&c, &g), m),
                spin: Operator::new(gram(&g.left, &g.right, nd, m), m),
            }
        });
        let psi_row = |i: usize| &basis.residual[i * nd..(i + 1) * nd];
        let loads_at = |ix: usize, iy: usize, rates: bool| {
            let of = |a: &Projected, keep: bool| {
                if keep && !a.zero {
                    [
                        transpose_times(&a.left, psi_row(ix), m),
                        transpose_times(&a.left, psi_row(iy), m),
                    ]
                } else {
                    [Vec::new(), Vec::new()]
                }
            };
            let [kx, ky] = of(&k, true);
            let [cx, cy] = of(&c, rates);
            let [gx, gy] = of(&g, rates);
            [kx, ky, cx, cy, gx, gy]
        };
        let loads = unbalances
            .iter()
            .map(|(u, _)| loads_at(u.ix, u.iy, !dense_gyro))
            .collect::<Vec<_>>();
        let bearing_terms = bearings
            .iter()
            .map(|b| BearingTerms {
                site: *b,
                linear: linear_rows(basis, b, &forces)
                    .chunks(m)
                    .map(Runs::new)
                    .collect(),
                loads: loads_at(b.ix, b.iy, true),
                to_bearings: bearings.iter().map(|o| block(basis, b, o)).collect(),
                to_unbalances: unbalances.iter().map(|(u, _)| block(basis, b, u)).collect(),
            })
            .collect();
        let out = Self {
            stiffness,
            damping: pair(&k, &c),
            spin_damping: Operator::new(pair(&k, &g), m),
            accelerations,
            loads,
            u_kg_m: unbalances.iter().map(|u| u.1).collect(),
            bearings: bearing_terms,
        };
        let any_load = out.loads.iter().flatten().any(|v| !v.is_empty());
        let any_acc = out
            .accelerations
            .as_ref()
            .is_some_and(|a| !(a.constant.is_zero() && a.skew.is_zero() && a.spin.is_zero()));
        (any_load
            || any_acc
            || !out.bearings.is_empty()
            || out.stiffness.iter().any(|&v| v != 0.0)
            || out.damping.iter().any(|&v| v != 0.0))
        .then_some(out)
    }

    /// The reduced skew stiffness and lateral damping operators with P1 and P2 folded in,
    /// from the plain ones (m x m, row-major): the kept rows' -K_skew eta - C eta' become
    /// -(K_skew - P1) eta - (C - P2) eta'. P2 is skew (K_a skew, R and C symmetric), so the
    /// damping's power stays the dissipation; P1 is symmetric and its work is booked with the
    /// skew stiffness's, as the cross-coupled bearings' work through the dropped modes.
    pub(crate) fn folded(&self, skew: &[f64], damping: &[f64]) -> (Operator, Operator) {
        let m = self.spin_damping.n();
        let minus = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x - y).collect();
        (
            Operator::new(minus(skew, &self.stiffness), m),
            Operator::new(minus(damping, &self.damping), m),
        )
    }

    /// Adds the terms without accelerations to the kept rows `rq` (m long), but for P1 and P2
    /// (folded into the constant operators): theta' P3 eta' - Phi^T K_a R f_u - Phi^T D R f_u', with `spins[d]` = (S, sin a,
    /// cos a) of unbalanced disk d, and the speed-dependent bearings' terms without
    /// accelerations (`bearings`: their coefficients at theta' and their nodes' kept motion
    /// and its rate; `per_bearing` scratch, one per bearing). Returns their power on eta'
    /// (W); `tmp` is scratch (m).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add_forces(
        &self,
        basis: &Basis,
        (w, eta, etad): (f64, &[f64], &[f64]),
        spins: &[(f64, f64, f64)],
        bearings: (&[BearingCoefficients], &[[[f64; 2]; 2]]),
        per_bearing: &mut [[[f64; 2]; 2]],
        rq: &mut [f64],
        tmp: &mut [f64],
    ) -> f64 {
        tmp.fill(0.0);
        if !self.spin_damping.is_zero() {
            self.spin_damping.mul_add(w, etad, tmp);
        }
        for (k, &(s, sn, cs)) in spins.iter().enumerate() {
            let f = self.u_kg_m[k] * s * s;
            let load = [f * cs, f * sn];
            let rate = [-f * s * sn, f * s * cs];
            subtract_load(&self.loads[k], w, load, rate, tmp);
        }
        if !self.bearings.is_empty() {
            self.add_bearing_forces(basis, (w, eta, etad), spins, bearings, per_bearing, tmp);
        }
        for (o, t) in rq.iter_mut().zip(tmp.iter()) {
            *o += t;
        }
        super::equations::dot(etad, tmp)
    }

    /// The speed-dependent bearings' terms without accelerations into `out` (m).
    fn add_bearing_forces(
        &self,
        basis: &Basis,
        (w, eta, etad): (f64, &[f64], &[f64]),
        spins: &[(f64, f64, f64)],
        (coefficients, motions): (&[BearingCoefficients], &[[[f64; 2]; 2]]),
        per_bearing: &mut [[[f64; 2]; 2]],
        out: &mut [f64],
    ) {
        // Each bearing's force on the kept motion, p = -(dk u + dc u'), and the rate of p
        // without accelerations, -dk u'.
        for (((dk, c), &[u, v]), pb) in coefficients.iter().zip(motions).zip(per_bearing.iter_mut())
        {
            *pb = [neg(add2(apply(dk, u), apply(c, v))), neg(apply(dk, v))];
        }
        for ((b, (dk, c)), &[p, p_rate]) in self
            .bearings
            .iter()
            .zip(coefficients)
            .zip(per_bearing.iter())
        {
            // The constant forces on this bearing's load's residual.
            subtract_load(&b.loads, w, p, p_rate, out);
            // This bearing on its node's residual shift and (without accelerations) its rate.
            let rows = &b.linear;
            let mut shift = [
                rows[0].dot(eta) + rows[2].dot(etad) + w * rows[4].dot(etad),
                rows[1].dot(eta) + rows[3].dot(etad) + w * rows[5].dot(etad),
            ];
            let mut rate = [rows[0].dot(etad), rows[1].dot(etad)];
            for (k, &(s, sn, cs)) in spins.iter().enumerate() {
                let f = self.u_kg_m[k] * s * s;
                shift = add2(shift, apply(&b.to_unbalances[k], [f * cs, f * sn]));
                rate = add2(rate, apply(&b.to_unbalances[k], [-f * s * sn, f * s * cs]));
            }
            for (r, &[po, po_rate]) in b.to_bearings.iter().zip(per_bearing.iter()) {
                shift = add2(shift, apply(r, po));
                rate = add2(rate, apply(r, po_rate));
            }
            let f = neg(add2(apply(dk, shift), apply(c, rate)));
            basis.add_row(b.site.ix, f[0], out);
            basis.add_row(b.site.iy, f[1], out);
        }
    }

    /// The acceleration terms (E0 + theta' S + theta'^2 T) eta'' and the speed-dependent
    /// bearings' dampers on the accelerations into `out` (m), from the accelerations `eta_dd`
    /// (`per_bearing` scratch, one per bearing). False when there are none.
    pub(crate) fn acceleration_forces(
        &self,
        basis: &Basis,
        w: f64,
        eta_dd: &[f64],
        coefficients: &[BearingCoefficients],
        per_bearing: &mut [[[f64; 2]; 2]],
        out: &mut [f64],
    ) -> bool {
        out.fill(0.0);
        let mut any = false;
        if let Some(a) = &self.accelerations {
            a.constant.mul_add(1.0, eta_dd, out);
            a.skew.mul_add(w, eta_dd, out);
            a.spin.mul_add(w * w, eta_dd, out);
            any = true;
        }
        if !self.bearings.is_empty() {
            // The bearings' loads' rate, its acceleration part -c u'', and their dampers on
            // the acceleration part of their nodes' residual shift's rate.
            for ((b, (_, c)), pb) in self
                .bearings
                .iter()
                .zip(coefficients)
                .zip(per_bearing.iter_mut())
            {
                let a = [
                    basis.row_dot(b.site.ix, eta_dd),
                    basis.row_dot(b.site.iy, eta_dd),
                ];
                pb[1] = neg(apply(c, a));
            }
            for ((b, (_, c)), pb) in self
                .bearings
                .iter()
                .zip(coefficients)
                .zip(per_bearing.iter())
            {
                subtract_load(&b.loads, w, [0.0; 2], pb[1], out);
                let rows = &b.linear;
                let mut rate = [
                    rows[2].dot(eta_dd) + w * rows[4].dot(eta_dd),
                    rows[3].dot(eta_dd) + w * rows[5].dot(eta_dd),
                ];
                for (r, po) in b.to_bearings.iter().zip(per_bearing.iter()) {
                    rate = add2(rate, apply(r, po[1]));
                }
                let f = neg(apply(c, rate));
                basis.add_row(b.site.ix, f[0], out);
                basis.add_row(b.site.iy, f[1], out);
            }
            any = true;
        }
        any
    }

    /// The speed-dependent bearings' loads on the kept motion, p_b = -(dk u_b + c u_b') (N),
    /// and their rates -(dk u_b' + c u_b'') when the accelerations `eta_dd` are given, into
    /// `each` (with the bearing's index; `coefficients(i)` bearing i's at theta').
    pub(crate) fn bearing_loads(
        &self,
        basis: &Basis,
        (eta, etad): (&[f64], &[f64]),
        eta_dd: Option<&[f64]>,
        coefficients: impl Fn(usize) -> BearingCoefficients,
        mut each: impl FnMut(usize, [f64; 2]),
    ) {
        for (i, b) in self.bearings.iter().enumerate() {
            let (dk, c) = coefficients(i);
            let c = &c;
            let row = |v: &[f64]| [basis.row_dot(b.site.ix, v), basis.row_dot(b.site.iy, v)];
            let p = match eta_dd {
                None => add2(apply(&dk, row(eta)), apply(c, row(etad))),
                Some(a) => add2(apply(&dk, row(etad)), apply(c, row(a))),
            };
            each(i, neg(p));
        }
    }
}

/// out -= Phi^T K_a R e load + Phi^T (C + theta' G) R e rate, for a point load's vectors
/// `v` = [K_a x, K_a y, C x, C y, G x, G y] (empty where the matrix is zero).
fn subtract_load(v: &[Vec<f64>; 6], w: f64, load: [f64; 2], rate: [f64; 2], out: &mut [f64]) {
    let coefficient = [load[0], load[1], rate[0], rate[1], w * rate[0], w * rate[1]];
    for (vec, a) in v.iter().zip(coefficient) {
        if a != 0.0 {
            for (o, x) in out.iter_mut().zip(vec) {
                *o -= a * x;
            }
        }
    }
}

fn add2(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

fn neg(a: [f64; 2]) -> [f64; 2] {
    [-a[0], -a[1]]
}
