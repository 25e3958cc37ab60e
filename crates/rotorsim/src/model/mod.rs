//! The rotor model of the paper: a Jeffcott disk on a massless shaft, driven by a motor through
//! a torsionally flexible connection, with unbalance, elastic rub contact and fluid-film
//! bearing cross-coupling.
//!
//! Generalised coordinates `q = [theta, psi, X, Y]`: rigid-body rotation (rad), torsional
//! deformation (rad), lateral deflections of the disk centre (m). The equations of motion are
//! eq (10)-(21) of the paper, `M(q) q'' + C q' + K(theta') q + Q(q, q') = F`.

mod bearing;
mod drive;
mod equations;
mod moving_stator;
mod parameters;
mod rotor_model;
mod rub;
mod system;
#[cfg(test)]
mod test_random;
pub(crate) mod trig;

pub use bearing::CrossCoupling;
pub use drive::{
    kloss_torque_nm, Drive, DriveInput, DrivePhase, DriveTable, InitialOrbit, LoadTorque,
    SpeedProfile, TableKind,
};
pub use equations::{Dof, EquationsOfMotion, Formulation, GeneralizedForces};
pub use moving_stator::{stator_state, MovingStatorSystem, StatorSupport};
pub(crate) use parameters::{lateral_damping, reduced_inertia, torsional_damping};
pub use parameters::{ContactDamping, ModelKind, RotorParameters, Stator, Supports};
pub use rotor_model::PAPER_PSI_LIMIT_RAD;
pub use rub::{ContactForce, ContactKinematics, FrictionLaw};
pub use system::{state, AuditSlots, RotorSystem, SwitchingFunction};
