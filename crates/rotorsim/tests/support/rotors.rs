//! The example rotors the finite-element tests start from.

#![allow(dead_code)]

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::{BearingLaw, RotorDescription};
use std::path::PathBuf;

/// The rotor of `examples/rotors/<name>` (a finite-element case file).
pub fn example_rotor(name: &str) -> RotorDescription {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors")
        .join(name);
    match load_any_case_file(&path).expect("reads") {
        AnyCaseFile::FiniteElement(f) => FeCase::from_file(&f, name).expect("valid").rotor,
        AnyCaseFile::FourDof(_) => panic!("{name} is not a finite-element case"),
    }
}

/// The two-disk example with its bearings' damping raised tenfold (5000 N s/m), so that the
/// start transient of a run at constant speed dies out within a second.
pub fn damped_two_disk() -> RotorDescription {
    let mut rotor = example_rotor("two-disk.toml");
    for b in &mut rotor.bearings {
        if let BearingLaw::Constant(c) = &mut b.law {
            c.cxx *= 10.0;
            c.cyy *= 10.0;
        }
    }
    rotor
}
