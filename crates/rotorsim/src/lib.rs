//! rotorsim: transient torsional-lateral dynamics of unbalanced rotors with rotor-to-stator
//! rub, during start-up through a critical speed.
//!
//! Data flow: case file ([`case::CaseFile`]) -> validated [`case::Case`] -> a model
//! implementing [`interface::Model`] (the paper's 4-DOF rotor is [`model::RotorSystem`]) ->
//! [`simulate::run_model`] (driver loop with contact switching, stop rules and energy audit
//! over the `ode` integrators) -> recorded rows, contact log and [`simulate::Summary`].

pub mod analysis;
pub mod case;
pub mod elements;
pub mod energy_ledger;
pub mod fe;
pub mod interface;
pub mod linear;
pub mod model;
pub mod output;
pub mod simulate;
pub mod sweep;
pub mod units;
pub mod verify;

/// The program version, recorded in every summary.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");
