//! What several test modules share: the example rotors and run settings, the steady-orbit
//! comparison, the two-mass chain's closed form.

pub mod rotors;
pub mod steady;
pub mod two_mass;
