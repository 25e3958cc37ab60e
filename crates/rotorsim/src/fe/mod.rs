//! Finite-element rotors: Timoshenko shaft elements, rigid disks, point masses, linear
//! bearings and a motor coupling, assembled into M, K(Omega), C(Omega) and G
//! ([`FeRotor`]), and the linear analyses on them ([`modes()`], [`static_deflection()`]).
//!
//! The element formulation is ROSS 2.3's (`ShaftElement`, `DiskElement`, `BearingElement`,
//! `PointMass`; see [`shaft`]), so that the two agree on the same mesh; rotorsim leaves out
//! ROSS's axial DOF and tapered elements. The DOF layout is in [`dof`]. This module knows
//! nothing of case files (the `case` module builds a [`RotorDescription`]) and nothing of the
//! 4-DOF `RotorSystem`.

pub mod bearing;
pub mod disk;
pub mod dof;
pub mod material;
pub mod modes;
pub mod rotor;
pub mod shaft;
pub mod static_deflection;
pub mod transient;

pub use bearing::{Bearing, BearingLaw, Coefficients};
pub use disk::{Disk, DiskGeometry, Motor, PointMass};
pub use material::Material;
pub use modes::{
    eigenpairs, eigenvalues, modes, EigenError, EigenFailure, ModalResults, Mode, ModeKind,
    NodeShape, Whirl,
};
pub use rotor::{FeRotor, RotorDescription};
pub use shaft::ShaftElement;
pub use static_deflection::{static_deflection, BearingReaction, StaticError, StaticResults};
