//! The finite-element stators' contact, written with the 4-DOF model's contact law
//! ([`crate::model::ContactForce`], [`crate::model::Stator`]): the node's motion relative to
//! an off-centre stator, the Kelvin-Voigt switching function, and where the contact damping's
//! dissipation is integrated (a slot after the audit slots, `model::StateLayout`, only when some stator has
//! contact damping, so that a run without keeps its layout).

use super::equations::SharedMotions;
use super::FeTransient;
use crate::model::ContactKinematics;

impl FeTransient {
    /// The kinematics at stator `k`'s node relative to the stator's centre (its offset, and
    /// for a moving stator its ring's displacement).
    #[inline]
    pub(crate) fn stator_kinematics(
        &self,
        y: &[f64],
        k: usize,
        shared: &SharedMotions,
    ) -> ContactKinematics {
        shared.stator(k, || {
            let nm = self.stator_node_motion(y, k, shared);
            let w = y[self.basis.m + 1];
            let st = &self.fe_stators[k].stator;
            match self.ring_motion(y, k) {
                None => st.relative_kinematics([nm.x, nm.y], [nm.xd, nm.yd], w + nm.psid),
                Some(s) => st.relative_kinematics(
                    [nm.x - s.x, nm.y - s.y],
                    [nm.xd - s.xd, nm.yd - s.yd],
                    w + nm.psid,
                ),
            }
        })
    }

    /// Stator `k`'s switching function: its penetration, or the Kelvin-Voigt force's zero.
    #[inline]
    pub(crate) fn stator_switching(&self, y: &[f64], k: usize) -> f64 {
        let shared = self.shared_motions(y);
        self.fe_stators[k]
            .stator
            .contact_switching(&self.stator_kinematics(y, k, &shared))
    }

    /// Index of the contact damping's dissipation integral, if any stator has damping.
    #[inline]
    pub(crate) fn contact_dissipation_index(&self) -> Option<usize> {
        self.layout.contact_dissipation
    }
}
