//! The gyroscopic moments at each node's spin (docs/fe_transient.md): on the physical DOFs
//! f_i = -1/2 sum_j G_ij (Omega_i + Omega_j) q_j', Omega_i = theta' + psi_node(i)', skew in q'
//! so that it does no work. Two evaluations of the same force, the cheaper one chosen at
//! construction:
//!
//! - **Modal.** With Omega_i = theta' + psi_i' and psi' = P eta' (P the rows of Phi at the
//!   nodes' torsion), Phi^T f = -theta' G_r eta' + sum_t eta'_t H_t eta', where
//!   G_r = Phi^T G Phi and H_t = -1/2 Phi^T (D_t G + G D_t) Phi, D_t = diag(P_node(i),t):
//!   one constant operator for the single spin and one per torsional mode t that reaches a
//!   node G touches. Each is skew (G is, and D_t G + G D_t is), stored exactly skew. On a
//!   basis solved per block (blocks.rs) G_r couples the two bending planes only and the
//!   torsional modes are few, so this is a few hundred products.
//! - **Physical.** The node rates q' = Phi eta' at every DOF G touches, the entries of G, and
//!   the force projected back: the choice for the full-order model, whose every node has its
//!   own torsional coordinate.

use super::basis::Basis;
use super::operator::Operator;

/// The gyroscopic force's evaluation.
#[derive(Debug, Clone)]
pub(crate) enum Gyroscopic {
    /// No polar inertia anywhere.
    None,
    /// Modal operators: G_r, and (t, H_t) per torsional mode t.
    Modal {
        single_spin: Operator,
        torsional: Vec<(usize, Operator)>,
    },
    /// Physical DOFs.
    Physical(PhysicalGyro),
}

/// The physical evaluation's data.
#[derive(Debug, Clone)]
pub(crate) struct PhysicalGyro {
    /// Nonzeros of G: (i, j, G_ij), i and j indexing `dofs`.
    entries: Vec<(usize, usize, f64)>,
    /// The q positions G touches, and for each the slot in `psi` of its node's torsion.
    dofs: Vec<(usize, Option<usize>)>,
    /// The torsional q positions of the nodes G touches.
    psi: Vec<usize>,
}

/// Per-call scratch of the physical evaluation.
#[derive(Debug, Clone, Default)]
pub(crate) struct GyroScratch {
    v: Vec<f64>,
    om: Vec<f64>,
    f: Vec<f64>,
    psid: Vec<f64>,
}

/// `a` (n x n, row-major) made exactly skew: 1/2 (a - a^T).
fn skew(a: &[f64], n: usize) -> Vec<f64> {
    let mut out = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            out[i * n + j] = 0.5 * (a[i * n + j] - a[j * n + i]);
        }
    }
    out
}

impl Gyroscopic {
    /// From G on the physical DOFs (`gq`, nq x nq, row-major) and, per q position, the q
    /// position of its node's torsion (`None` for the reference's node).
    pub(crate) fn new(
        basis: &Basis,
        gq: &[f64],
        torsion_of: &dyn Fn(usize) -> Option<usize>,
    ) -> (Self, GyroScratch) {
        let (nq, m) = (basis.nq(), basis.m);
        let mut entries = Vec::new();
        let mut touched = Vec::new();
        for i in 0..nq {
            for j in 0..nq {
                let v = gq[i * nq + j];
                if v != 0.0 {
                    entries.push((i, j, v));
                    touched.push(i);
                    touched.push(j);
                }
            }
        }
        if entries.is_empty() {
            return (Self::None, GyroScratch::default());
        }
        touched.sort_unstable();
        touched.dedup();
        let mut psi: Vec<usize> = Vec::new();
        let dofs: Vec<(usize, Option<usize>)> = touched
            .iter()
            .map(|&i| {
                let slot = torsion_of(i).map(|ip| {
                    psi.iter().position(|&p| p == ip).unwrap_or_else(|| {
                        psi.push(ip);
                        psi.len() - 1
                    })
                });
                (i, slot)
            })
            .collect();
        let compact = |i: usize| touched.binary_search(&i).unwrap_or(0);
        let physical = PhysicalGyro {
            entries: entries
                .iter()
                .map(|&(i, j, v)| (compact(i), compact(j), v))
                .collect(),
            dofs,
            psi,
        };
        let span_sum = |rows: &mut dyn Iterator<Item = usize>| -> usize {
            rows.map(|i| basis.row_span(i).1.len()).sum()
        };
        let physical_cost = 3 * physical.entries.len()
            + 2 * span_sum(&mut physical.dofs.iter().map(|d| d.0))
            + span_sum(&mut physical.psi.iter().copied());
        // The torsional modes that reach a node G touches.
        let mut modes: Vec<usize> = physical
            .psi
            .iter()
            .flat_map(|&ip| {
                let (a, r) = basis.row_span(ip);
                (0..r.len())
                    .filter(move |&k| r[k] != 0.0)
                    .map(move |k| a + k)
            })
            .collect();
        modes.sort_unstable();
        modes.dedup();
        let single_spin = Operator::new(skew(&basis.project(gq), m), m);
        let modal_cost = single_spin.cost() * (1 + modes.len());
        let scratch = GyroScratch {
            v: vec![0.0; physical.dofs.len()],
            om: vec![0.0; physical.dofs.len()],
            f: vec![0.0; physical.dofs.len()],
            psid: vec![0.0; physical.psi.len()],
        };
        if modal_cost >= physical_cost {
            return (Self::Physical(physical), scratch);
        }
        let torsional = modes
            .into_iter()
            .map(|t| {
                // -1/2 (D_t G + G D_t): G_ij (d_i + d_j) with d_i node(i)'s torsion row at t.
                let d: Vec<f64> = (0..nq)
                    .map(|i| torsion_of(i).map_or(0.0, |ip| basis.row(ip)[t]))
                    .collect();
                let mut a = vec![0.0; nq * nq];
                for &(i, j, g) in &entries {
                    a[i * nq + j] = -0.5 * g * (d[i] + d[j]);
                }
                (t, Operator::new(skew(&basis.project(&a), m), m))
            })
            .collect();
        (
            Self::Modal {
                single_spin,
                torsional,
            },
            GyroScratch::default(),
        )
    }

    /// Adds Phi^T f (the modal gyroscopic force at the rotor speed `w` and the modal rates
    /// `etad`) into `rq`.
    #[inline]
    pub(crate) fn add_force(
        &self,
        basis: &Basis,
        w: f64,
        etad: &[f64],
        rq: &mut [f64],
        sc: &mut GyroScratch,
    ) {
        match self {
            Self::None => {}
            Self::Modal {
                single_spin,
                torsional,
            } => {
                single_spin.mul_add(-w, etad, rq);
                for (t, h) in torsional {
                    h.mul_add(etad[*t], etad, rq);
                }
            }
            Self::Physical(p) => {
                for (pd, &ip) in sc.psid.iter_mut().zip(&p.psi) {
                    *pd = basis.row_dot(ip, etad);
                }
                for (c, &(i, slot)) in p.dofs.iter().enumerate() {
                    sc.v[c] = basis.row_dot(i, etad);
                    sc.om[c] = w + slot.map_or(0.0, |k| sc.psid[k]);
                    sc.f[c] = 0.0;
                }
                for &(ci, cj, g) in &p.entries {
                    sc.f[ci] -= 0.5 * g * (sc.om[ci] + sc.om[cj]) * sc.v[cj];
                }
                for (c, &(i, _)) in p.dofs.iter().enumerate() {
                    basis.add_row(i, sc.f[c], rq);
                }
            }
        }
    }

    /// Whether the modal evaluation was chosen.
    #[cfg(test)]
    pub(crate) fn is_modal(&self) -> bool {
        matches!(self, Self::Modal { .. })
    }
}

#[cfg(test)]
mod tests {
    use super::super::{basis, Reduction};
    use super::*;
    use crate::fe::{dof, FeRotor};

    /// The two-disk example's rotor, 12 elements.
    fn two_disk() -> FeRotor {
        let text = include_str!("../../../../../examples/rotors/two-disk.toml");
        let cf = crate::case::parse_fe_case_text(text, "two-disk").expect("parses");
        FeRotor::new(
            crate::case::FeCase::from_file(&cf, "two-disk")
                .expect("valid")
                .rotor,
        )
    }

    /// Phi^T f with f_i = -1/2 sum_j G_ij (Omega_i + Omega_j) q_j' written out on the physical
    /// DOFs with the full rows of Phi: the definition both evaluations must reproduce.
    fn by_definition(
        basis: &Basis,
        gq: &[f64],
        torsion: &[Option<usize>],
        w: f64,
        etad: &[f64],
    ) -> Vec<f64> {
        let nq = basis.nq();
        let rate = |i: usize| -> f64 { basis.row(i).iter().zip(etad).map(|(p, e)| p * e).sum() };
        let spin: Vec<f64> = (0..nq).map(|i| w + torsion[i].map_or(0.0, rate)).collect();
        let mut out = vec![0.0; basis.m];
        for i in 0..nq {
            let f: f64 = (0..nq)
                .map(|j| -0.5 * gq[i * nq + j] * (spin[i] + spin[j]) * rate(j))
                .sum();
            for (o, p) in out.iter_mut().zip(basis.row(i)) {
                *o += p * f;
            }
        }
        out
    }

    /// On the modal basis (where the modal operators are chosen) and on the full-order one
    /// (where the physical DOFs are), the force is the definition's to roundoff, at a rotor
    /// speed and modal rates whose torsional part is as large as the rest, so that leaving out
    /// the torsional rate's operators (or the single spin's) is seen.
    #[test]
    fn both_evaluations_reproduce_the_definition() {
        let rotor = two_disk();
        let k = rotor.stiffness(0.0);
        for (reduction, modal) in [
            (
                Reduction::Modal {
                    cutoff_rad_s: 1e4,
                    static_correction: false,
                    gyroscopic_correction: false,
                },
                true,
            ),
            (Reduction::None, false),
        ] {
            let basis = basis::build(&rotor, &k, reduction).expect("basis");
            let gq = basis::restrict(rotor.gyroscopic(), &basis.keep);
            let torsion: Vec<Option<usize>> = basis
                .keep
                .iter()
                .map(|&fe| basis.q_index(dof::index(fe / dof::DOFS_PER_NODE, dof::TORSION)))
                .collect();
            let (g, mut sc) = Gyroscopic::new(&basis, &gq, &|i| torsion[i]);
            assert_eq!(g.is_modal(), modal, "the cheaper evaluation");
            let etad: Vec<f64> = (0..basis.m)
                .map(|i| ((i * 7 + 3) % 11) as f64 - 5.0)
                .collect();
            let w = 300.0;
            let expected = by_definition(&basis, &gq, &torsion, w, &etad);
            let mut got = vec![0.0; basis.m];
            g.add_force(&basis, w, &etad, &mut got, &mut sc);
            let scale = expected.iter().map(|v| v.abs()).fold(0.0, f64::max);
            assert!(scale > 0.0);
            for (a, b) in got.iter().zip(&expected) {
                assert!((a - b).abs() < 1e-12 * scale, "{a} against {b}");
            }
            // The torsional rates' share is not small here (else the check could not see it).
            let single = by_definition(&basis, &gq, &vec![None; basis.nq()], w, &etad);
            let share = single
                .iter()
                .zip(&expected)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(share > 1e-3 * scale, "torsional share {share} of {scale}");
        }
    }
}
