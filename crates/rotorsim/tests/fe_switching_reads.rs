//! The finite-element model's switching functions read only the state components it names in
//! `switching_reads`: the event screening interpolates those alone, so a function reading
//! another one would see a stale sample. Checked on the two-disk rub with a moving stator (its
//! ring's coordinates) and the static correction (the residual shifts read the speed), the
//! contact closed (the probes then add the contact's residual).

use ode::OdeSystem;
use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase, FeCaseFile, FeRun};
use rotorsim::interface::Model;
use std::path::PathBuf;

fn two_disk_rub_with_a_ring() -> FeRun {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/two-disk-rub.toml");
    let mut f: FeCaseFile = match load_any_case_file(&path).expect("reads") {
        AnyCaseFile::FiniteElement(f) => *f,
        AnyCaseFile::FourDof(_) => panic!("not a finite-element case"),
    };
    let st = &mut f.stator[0];
    st.mass_kg = Some(10.0);
    st.support_stiffness_x_n_per_m = Some(2e6);
    st.support_stiffness_y_n_per_m = Some(3e6);
    let case = FeCase::from_file(&f, "reads").expect("valid");
    FeRun::from_case(&case).expect("transient")
}

/// A state with every component set, each near 1e-6 and no two equal, the speed 500 rad/s.
fn state(n: usize, speed_index: usize) -> Vec<f64> {
    let mut y: Vec<f64> = (0..n)
        .map(|i| 1e-6 * (1.0 + 0.37 * (i as f64).sin()))
        .collect();
    y[speed_index] = 500.0;
    y
}

#[test]
fn switching_functions_read_only_the_components_they_name() {
    let mut run = two_disk_rub_with_a_ring();
    let mut model = run.model().expect("model");
    let n = model.dimension();
    let speed = (0..n)
        .find(|&i| {
            let mut e = vec![0.0; n];
            e[i] = 1.0;
            model.speed_rad_s(&e).to_bits() == 1f64.to_bits()
        })
        .expect("theta' is in the state");
    let mut y = state(n, speed);
    model.set_contact(0, true);
    let reads: Vec<usize> = model
        .switching_reads()
        .expect("the model names its reads")
        .to_vec();
    let others: Vec<usize> = (0..n).filter(|i| !reads.contains(i)).collect();
    assert!(
        !others.is_empty(),
        "the audit integrals are not read, so the check has something to change"
    );
    let ne = model.event_count();
    let (mut g0, mut g1) = (vec![0.0; ne], vec![0.0; ne]);
    model.switching(0.0, &y, &mut g0);
    for &i in &others {
        y[i] = 1e3 * (1.0 + i as f64);
    }
    model.switching(0.0, &y, &mut g1);
    for k in 0..ne {
        assert_eq!(
            g0[k].to_bits(),
            g1[k].to_bits(),
            "switching function {k} changed with components {others:?}, which it does not name"
        );
    }
    // And each named component is read by some function or the layout needs it: the speed
    // (through the residual shifts' unbalance load) moves the functions.
    y[speed] = 600.0;
    model.switching(0.0, &y, &mut g1);
    assert!(
        g0.iter().zip(&g1).any(|(a, b)| a.to_bits() != b.to_bits()),
        "the speed moves the functions"
    );
}

/// Hidden pairs of sign changes are searched for in the functions whose pairs are physics (a
/// contact that opens and closes between samples, a runaway, a section crossed twice), as in
/// the 4-DOF model, and not in the probes' radius and torsion rates or the ring's rate.
#[test]
fn hidden_crossings_are_searched_in_the_contact_runaway_and_section_functions_only() {
    use rotorsim::interface::EventRole;
    let mut run = two_disk_rub_with_a_ring();
    let mut model = run.model().expect("model");
    model.set_section(Some(0.0));
    let mut roles = Vec::new();
    for i in 0..model.event_count() {
        let role = model.event_role(i);
        let physics = matches!(
            role,
            EventRole::Contact { .. } | EventRole::Runaway { .. } | EventRole::Section
        );
        assert_eq!(
            model.search_hidden_crossings(i),
            physics,
            "function {i}: {role:?}"
        );
        roles.push(physics);
    }
    assert!(
        roles.iter().any(|p| *p) && roles.iter().any(|p| !*p),
        "both kinds are present"
    );
}

/// The event refinement's one-function evaluation gives each function exactly as the full
/// evaluation does: every stator, runaway, probe, section and ring function, the contact open
/// and closed, with and without a moving stator.
#[test]
fn one_switching_function_alone_is_the_same_to_the_bit() {
    let plain = {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/rotors/two-disk-rub.toml");
        let f = match load_any_case_file(&path).expect("reads") {
            AnyCaseFile::FiniteElement(f) => *f,
            AnyCaseFile::FourDof(_) => panic!("not a finite-element case"),
        };
        FeRun::from_case(&FeCase::from_file(&f, "plain").expect("valid")).expect("transient")
    };
    for mut run in [plain, two_disk_rub_with_a_ring()] {
        let mut model = run.model().expect("model");
        model.set_section(Some(0.3));
        let (n, ne) = (model.dimension(), model.event_count());
        let speed = model.basis().m + 1;
        let y = state(n, speed);
        for closed in [false, true] {
            model.set_contact(0, closed);
            let mut all = vec![0.0; ne];
            model.switching(0.25, &y, &mut all);
            for (i, gi) in all.iter().enumerate() {
                let mut scratch = vec![f64::NAN; ne];
                let one = model.switching_one(0.25, &y, i, &mut scratch);
                assert_eq!(
                    one.to_bits(),
                    gi.to_bits(),
                    "function {i} of {ne} (contact closed: {closed}): {one} alone, {gi} in all"
                );
            }
        }
    }
}
