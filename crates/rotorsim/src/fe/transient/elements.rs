//! Force elements the transient evaluates on each call (`crate::elements`): the nonlinear
//! ones and those with their own ledger terms. Their basis coefficients K0, C0 (for most, the
//! coefficients at rest) are in the constant matrices with the bearings' (the basis and the
//! reduced operators see them); each call adds the rest of the force,
//! F(q, q', Omega) + K0 q + C0 q', at the node.
//!
//! Audit: the constant operators book the rest coefficients' power as a bearing's (the
//! symmetric stiffness in the strain energy, the skew part as bearing work, the damping as
//! bearing dissipation). An element with terms of its own takes that power back out of those
//! buckets and books its whole force through its terms and its potential energy; an element
//! without is booked as a bearing, the rest of its force's power as bearing work.

use super::{FeTransient, Site};
use crate::elements::{linear_force_n, Element, ElementTerm, Station};
use crate::fe::Coefficients;

/// An element evaluated on each call.
#[derive(Debug, Clone)]
pub(crate) struct CalledElement {
    pub(crate) site: Site,
    pub(crate) element: Element,
    /// Its basis coefficients (in the constant matrices).
    pub(crate) rest: Coefficients,
    /// Its own ledger terms, and the first of their audit slots (relative to the first
    /// element slot).
    pub(crate) terms: Vec<ElementTerm>,
    pub(crate) first_term: usize,
}

impl CalledElement {
    pub(crate) fn new(site: Site, element: Element, first_term: usize) -> Self {
        Self {
            site,
            rest: element.basis_coefficients(),
            terms: element.ledger_terms(),
            element,
            first_term,
        }
    }
}

/// What the called elements add to the right-hand side's generic audit powers (W).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ElementPowers {
    /// To the bearing (cross-coupling) work rate.
    pub(crate) bearing_work_w: f64,
    /// To the bearing dissipation rate.
    pub(crate) bearing_dissipation_w: f64,
}

impl FeTransient {
    /// The motion of `site` at `y`, as a force element reads it.
    pub(crate) fn station(&self, y: &[f64], site: &Site) -> Station {
        let nm = self.node_motion(y, site);
        Station {
            x_m: nm.x,
            y_m: nm.y,
            x_dot_m_s: nm.xd,
            y_dot_m_s: nm.yd,
            spin_rad_s: y[self.basis.m + 1] + nm.psid,
        }
    }

    /// Adds each called element's force beyond its coefficients at rest into the reduced
    /// rows `r[1..]`, and its terms' powers into `term_powers` (one per term, in order).
    pub(crate) fn add_element_forces(
        &self,
        y: &[f64],
        w: f64,
        r: &mut [f64],
        term_powers: &mut [f64],
    ) -> ElementPowers {
        let mut p = ElementPowers::default();
        for el in &self.called_elements {
            let s = self.station(y, &el.site);
            let f = el.element.force_n(&s, w);
            let f0 = linear_force_n(&el.rest, &s);
            let excess = [f[0] - f0[0], f[1] - f0[1]];
            self.basis.add_row(el.site.ix, excess[0], &mut r[1..]);
            self.basis.add_row(el.site.iy, excess[1], &mut r[1..]);
            // A drag torque on the node's absolute angle theta + psi (the theta row and the
            // node's torsion row).
            let drag = el.element.drag_torque_nm(&s);
            if drag != 0.0 {
                r[0] -= drag;
                if let Some(ip) = el.site.ipsi {
                    self.basis.add_row(ip, -drag, &mut r[1..]);
                }
            }
            let v = [s.x_dot_m_s, s.y_dot_m_s];
            if el.terms.is_empty() {
                p.bearing_work_w += excess[0] * v[0] + excess[1] * v[1];
                continue;
            }
            // The rest coefficients' power the constant operators booked, taken back out:
            // their skew stiffness's work and their damping's dissipation.
            let (k, c) = (el.rest.stiffness(), el.rest.damping());
            let q = [s.x_m, s.y_m];
            let skew = 0.5 * (k[0][1] - k[1][0]);
            // -v . K_skew q with K_skew = [[0, skew], [-skew, 0]].
            let skew_work = -(v[0] * skew * q[1] - v[1] * skew * q[0]);
            let damping: f64 = (0..2)
                .map(|i| v[i] * (c[i][0] * v[0] + c[i][1] * v[1]))
                .sum();
            p.bearing_work_w -= skew_work;
            p.bearing_dissipation_w -= damping;
            let out = &mut term_powers[el.first_term..el.first_term + el.terms.len()];
            el.element.term_powers_w(&s, w, out);
        }
        p
    }

    /// What the called elements with terms of their own change in the strain energy at `y`
    /// (J): their potential energy in place of the rest coefficients' 1/2 q^T K0_sym q.
    pub(crate) fn element_strain_correction_j(&self, y: &[f64]) -> f64 {
        let mut v = 0.0;
        for el in self.called_elements.iter().filter(|e| !e.terms.is_empty()) {
            let s = self.station(y, &el.site);
            let k = el.rest.stiffness();
            let q = [s.x_m, s.y_m];
            let sym = |i: usize, j: usize| 0.5 * (k[i][j] + k[j][i]);
            let rest: f64 = 0.5
                * (0..2)
                    .map(|i| q[i] * (sym(i, 0) * q[0] + sym(i, 1) * q[1]))
                    .sum::<f64>();
            v += el.element.potential_energy_j(&s) - rest;
        }
        v
    }

    /// Every called element's own ledger terms, in slot order.
    pub(crate) fn element_terms(&self) -> impl Iterator<Item = &ElementTerm> {
        self.called_elements.iter().flat_map(|e| e.terms.iter())
    }
}
