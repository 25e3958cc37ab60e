//! A run that starts inside the clearance starts in contact: a run-down from the steady orbit
//! of fig9's rotor at 1650 rpm, whose linear orbit (R = 2.33e-5 m) lies 6.3 um beyond the
//! 1.7e-5 m clearance. The contact used to stay open until the rotor left the stator and came
//! back, the rotor orbiting through the stator without a force.

use rotorsim::case::{paper_case, Case, DriveProfile, InitialOrbitName};
use rotorsim::simulate::{self, MemorySink, RunControl};

#[test]
fn a_run_started_inside_the_clearance_is_in_contact_from_the_start() {
    let mut file = paper_case("fig9-torsion-stiff-rub").expect("case");
    file.drive.profile = DriveProfile::PrescribedSpeed;
    file.drive.initial_speed_rpm = 1650.0;
    file.drive.target_speed_rpm = 1650.0;
    file.drive.initial_orbit = InitialOrbitName::Steady;
    file.solver.end_time_s = 0.05;
    let stator = file.stator.clone().expect("fig9 has a stator");
    let case = Case::from_file(&file, "test").expect("valid");
    let mut sink = MemorySink::default();
    let result = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    let col = |name: &str| sink.column(name).expect(name);
    let (r0, in_contact, normal) = (
        col("r_m")[0],
        col("in_contact")[0],
        col("normal_force_n")[0],
    );
    assert!(
        r0 > stator.clearance_m,
        "the start lies inside the clearance: R {r0:e}"
    );
    assert_eq!(in_contact.to_bits(), 1f64.to_bits(), "in contact at t = 0");
    // The first row's force is the model's; the elastic law k_s (R - Delta) is independent.
    let elastic = stator.stiffness_n_per_m * (r0 - stator.clearance_m);
    assert!(
        (normal - elastic).abs() <= 1e-9 * elastic,
        "{normal} N against {elastic} N"
    );
    let s = &result.summary;
    assert_eq!(s.first_contact_time_s, Some(0.0));
    let first = &sink.contacts[0];
    assert_eq!(first.start_s.to_bits(), 0f64.to_bits(), "{first:?}");
    assert!(
        first.max_normal_force_n >= elastic * (1.0 - 1e-12),
        "{first:?}"
    );
    assert!(s.max_normal_force_n >= first.max_normal_force_n);
}
