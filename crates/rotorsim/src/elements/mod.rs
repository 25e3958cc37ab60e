//! Force elements: what acts on the rotor at one node through the node's lateral motion and
//! the rotor's speed (bearings, dampers, supports, seals), behind one trait.
//!
//! A force element gives its force from the station's kinematics and the speed
//! ([`ForceElement::force_n`]), its linearisation K(Omega), C(Omega) for the linear analyses
//! ([`ForceElement::coefficients`]), and the named terms it adds to the energy ledger
//! ([`ForceElement::ledger_terms`]). The finite-element rotor assembles every element's
//! coefficients into K and C (`fe::rotor`); the start-up transient keeps the coefficients at
//! rest in its constant matrices and adds the rest of the force on each call
//! (`fe::transient::elements`). A new element is one file implementing the trait plus its
//! entry in the case schema: a kind registered with [`register_kind`] and written in a case
//! file as `[[element]] kind = "..."` (docs/case-files.md).

pub mod fluid_film;
mod force_element;
mod kinds;

pub use force_element::{linear_force_n, Element, ElementTerm, ForceElement, Matrix2, Station};
pub use kinds::{build_element, kind_names, register_kind, ElementKind, KindError};
