//! Moving stators of a finite-element rotor: a stator with a [`StatorSupport`] is a rigid
//! 2-DOF ring of mass m_s on a spring and a damper to the ground (no cross terms),
//!
//!   m_s x_s'' + c_sx x_s' + k_sx x_s = -F_cx,    m_s y_s'' + c_sy y_s' + k_sy y_s = -F_cy,
//!
//! F_c the contact force on the rotor's node, which acts on the node's displacement relative
//! to the ring's centre (its offset plus (x_s, y_s)), as the 4-DOF moving stator
//! (docs/contacts.md). The ring does not turn: the friction torque acts on the node's spin
//! alone, and the joint power of the contact on node and ring is the relative one the fixed
//! stator's audit slots already integrate.
//!
//! Switching functions: the fixed stator's (onset and release, runaway) on the relative
//! kinematics, and per moving stator the relative radius rate (its deepest penetration),
//! after the Poincare section.
//!
//! State: each moving stator's x_s, y_s, x_s', y_s' (m, m/s) after the rotor's eta', in the
//! order of the stators, before the audit slots; the support dampers' dissipation (all
//! stators together) is the last audit slot. A model without moving stators has none of
//! these slots and does none of this arithmetic.

use super::equations::SharedMotions;
use super::FeTransient;
use crate::interface::StatorEnergy;
use crate::model::ContactForce;

/// A moving stator's displacement (x_s, y_s) (m) and velocity (x_s', y_s') (m/s).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct RingMotion {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) xd: f64,
    pub(crate) yd: f64,
}

/// Index of the first moving stator's x_s, per stator (None for a fixed one), given the
/// index `first` of the first slot after the rotor's coordinates.
pub(crate) fn ring_slots(stators: &[super::FeStator], first: usize) -> Vec<Option<usize>> {
    let mut next = first;
    stators
        .iter()
        .map(|s| {
            s.support.map(|_| {
                next += 4;
                next - 4
            })
        })
        .collect()
}

impl FeTransient {
    /// The index of stator `k`'s x_s in the state (then y_s, x_s', y_s'), `None` when the
    /// stator is fixed.
    pub fn stator_state_index(&self, k: usize) -> Option<usize> {
        self.ring_slots.get(k).copied().flatten()
    }

    /// Stator `k`'s ring motion, `None` for a fixed stator.
    #[inline]
    pub(crate) fn ring_motion(&self, y: &[f64], k: usize) -> Option<RingMotion> {
        self.ring_slots[k].map(|i| RingMotion {
            x: y[i],
            y: y[i + 1],
            xd: y[i + 2],
            yd: y[i + 3],
        })
    }

    /// Index of the support dampers' dissipation integral, if any stator moves: after the
    /// audit slots and the contact damping's.
    #[inline]
    pub(crate) fn ring_dissipation_index(&self) -> Option<usize> {
        self.layout.ring_dissipation
    }

    /// Writes stator `k`'s rates into `d` under the contact force `cf` on the rotor (the ring
    /// takes -F_c), and returns the power its support damper dissipates (W); 0 and nothing
    /// written for a fixed stator.
    #[inline]
    pub(crate) fn ring_rates(&self, y: &[f64], k: usize, cf: &ContactForce, d: &mut [f64]) -> f64 {
        let (Some(i), Some(s)) = (self.ring_slots[k], self.fe_stators[k].support) else {
            return 0.0;
        };
        let (xs, ys, xsd, ysd) = (y[i], y[i + 1], y[i + 2], y[i + 3]);
        d[i] = xsd;
        d[i + 1] = ysd;
        d[i + 2] =
            (-s.stiffness_x_n_per_m * xs - s.damping_x_n_s_per_m * xsd - cf.fx_n) / s.mass_kg;
        d[i + 3] =
            (-s.stiffness_y_n_per_m * ys - s.damping_y_n_s_per_m * ysd - cf.fy_n) / s.mass_kg;
        s.dissipation_w(xsd, ysd)
    }

    /// The moving stators' kinetic and support strain energy and their dampers' dissipation
    /// so far (J), summed over the stators; `None` when every stator is fixed.
    pub(crate) fn ring_energy(&self, y: &[f64]) -> Option<StatorEnergy> {
        let i = self.ring_dissipation_index()?;
        let mut e = StatorEnergy {
            kinetic_j: 0.0,
            strain_j: 0.0,
            dissipated_j: y[i],
        };
        for (k, st) in self.fe_stators.iter().enumerate() {
            if let (Some(r), Some(s)) = (self.ring_motion(y, k), st.support) {
                e.kinetic_j += s.kinetic_energy_j(r.xd, r.yd);
                e.strain_j += s.strain_energy_j(r.x, r.y);
            }
        }
        Some(e)
    }

    /// Number of moving stators.
    #[inline]
    pub(crate) fn ring_count(&self) -> usize {
        self.ring_slots.iter().flatten().count()
    }

    /// The switching functions of the moving stators, one each into `g`: the rate r r' of the
    /// node's radius relative to the ring's centre, which falls through zero at its deepest
    /// penetration (the node's own R R' does not, once the ring moves).
    pub(crate) fn ring_switching(&self, y: &[f64], g: &mut [f64], shared: &SharedMotions) {
        let moving = self
            .ring_slots
            .iter()
            .enumerate()
            .filter(|(_, s)| s.is_some());
        for (gi, (k, _)) in g.iter_mut().zip(moving) {
            let kin = self.stator_kinematics(y, k, shared);
            *gi = kin.x * kin.x_dot + kin.y * kin.y_dot;
        }
    }

    /// The stator whose relative radius rate is the `j`-th ring switching function.
    pub(crate) fn ring_stator(&self, j: usize) -> usize {
        self.ring_slots
            .iter()
            .enumerate()
            .filter(|(_, s)| s.is_some())
            .nth(j)
            .map_or(0, |(k, _)| k)
    }

    /// Absolute tolerances of the rings' coordinates (before the factor rtol): 1e-6 m, and
    /// 1e-6 m times the support's natural frequency for the velocities; 1e-6 J for the
    /// dissipation (the default of every audit slot).
    pub(crate) fn ring_tolerances(&self, atol: &mut [f64]) {
        for (k, st) in self.fe_stators.iter().enumerate() {
            if let (Some(i), Some(s)) = (self.ring_slots[k], st.support) {
                let w = s.natural_frequency_rad_s().max(1.0);
                atol[i] = 1e-6;
                atol[i + 1] = 1e-6;
                atol[i + 2] = 1e-6 * w;
                atol[i + 3] = 1e-6 * w;
            }
        }
    }
}
