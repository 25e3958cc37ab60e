//! Linear analyses at constant speed, on any rotor that gives its matrices at a speed
//! ([`LinearRotor`]): the finite-element [`crate::fe::FeRotor`] and the paper's 4-DOF rotor
//! linearised about steady rotation ([`PaperLinear`]).
//!
//! - [`campbell()`]: damped natural frequencies against speed, modes tracked by eigenvector
//!   similarity (MAC), whirl, log decrement, the 1X / 2X crossings (critical speeds) and the
//!   onset of instability by root finding on the least stable real part;
//! - [`unbalance_response()`]: the steady response to the rotor's unbalances in the frequency
//!   domain, its peaks, amplification factors (half-power) and separation margins;
//! - [`critical_speed_map()`]: the undamped critical speeds against an isotropic bearing
//!   stiffness (finite-element rotors).
//!
//! Everything here is a function of the assembled matrices, kept apart from the transient
//! driver.

mod arnoldi;
mod campbell;
mod critical_map;
mod paper;
mod roots;
mod spectrum;
mod stability;
mod study;
mod system;
mod unbalance;

pub use campbell::{
    campbell, Campbell, CampbellOptions, CampbellPoint, CampbellTrack, CriticalSpeed,
};
pub use critical_map::{critical_speed_map, CriticalSpeedMap, MapOptions};
pub use paper::PaperLinear;
pub use roots::brent;
pub use spectrum::{Spectrum, AUTO_DENSE_DOFS};
pub use stability::{stability_scan, StabilityBasis, StabilityScan};
pub use study::{
    fluid_film_request, modes_at, static_sag, AnyLinearRotor, CampbellRequest, OptionError,
    UnbalanceRequest,
};
pub use system::{describe_mode, mac, LinearMode, LinearRotor, SpeedError};
pub use unbalance::{
    response_and_rate_at, response_at, unbalance_response, Peak, ProbeResponse, UnbalanceOptions,
    UnbalanceResponse, PEAK_RTOL, STABILITY_SPEEDS,
};
