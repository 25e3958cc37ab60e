//! The example rotors the finite-element tests start from, and the run settings they use.

#![allow(dead_code)]

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::transient::FeTransient;
use rotorsim::fe::{BearingLaw, RotorDescription};
use rotorsim::simulate::RunSettings;
use std::path::PathBuf;

/// DOP853 at `rtol` with the model's absolute tolerances, 1 ms output, to `end_time_s`, and
/// the case files' stop rules (runaway at 3 clearances, dry whip after 0.02 s of backward
/// whirl in contact).
pub fn settings(model: &FeTransient, name: &str, rtol: f64, end_time_s: f64) -> RunSettings {
    RunSettings {
        name: name.into(),
        method: ode::Method::Dop853,
        options: model.ode_options(rtol),
        end_time_s,
        output_step_s: 1e-3,
        runaway_clearance_multiple: 3.0,
        dry_whip_contact_s: 0.02,
        warnings: Vec::new(),
    }
}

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

/// The damped two-disk rotor with kxy = -kyx = 0.2 kxx at both bearings (the cross-coupled
/// rotor of docs/fe_transient.md's accuracy table).
pub fn cross_coupled_two_disk() -> RotorDescription {
    let mut rotor = damped_two_disk();
    for b in &mut rotor.bearings {
        if let BearingLaw::Constant(c) = &mut b.law {
            c.kxy = 0.2 * c.kxx;
            c.kyx = -0.2 * c.kxx;
        }
    }
    rotor
}
