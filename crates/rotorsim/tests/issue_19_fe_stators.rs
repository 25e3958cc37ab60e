//! Issue 19 for the finite-element stators: contact damping (Kelvin-Voigt, Hunt-Crossley) and
//! the centre offset, through the case file, against the 4-DOF model (whose own tests check
//! these options against restitution relations and the geometry): the paper's rotor as
//! examples/rotors/jeffcott-fe-rub.toml and the 4-DOF fig9 in the exact-rotation formulation,
//! with the same stator, to just past the first contact.

use rotorsim::case::{
    load_any_case_file, paper_case, AnyCaseFile, Case, ContactDampingModel, ContactDampingTable,
    FeCase, FeCaseFile, FeRun, FormulationName,
};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult};
use std::path::PathBuf;

use crate::support::two_mass;
use two_mass::assert_audit_closes;

/// Kelvin-Voigt damping of 20% of critical on the disk mass against k_s = 5e8 N/m (N s/m).
fn kelvin_voigt() -> ContactDampingTable {
    ContactDampingTable {
        model: ContactDampingModel::KelvinVoigt,
        damping_n_s_per_m: Some(2.0 * 0.2 * (5e8f64 * 16.47).sqrt()),
        damping_s_per_m: None,
    }
}

/// Hunt-Crossley chi (s/m).
fn hunt_crossley() -> ContactDampingTable {
    ContactDampingTable {
        model: ContactDampingModel::HuntCrossley,
        damping_n_s_per_m: None,
        damping_s_per_m: Some(2e4),
    }
}

/// Simulated time: past the first contacts of fig9 (3.57 s) (s).
const END_S: f64 = 3.62;

fn fe_file() -> FeCaseFile {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors/jeffcott-fe-rub.toml");
    match load_any_case_file(&path).expect("reads") {
        AnyCaseFile::FiniteElement(f) => *f,
        AnyCaseFile::FourDof(_) => panic!("not a finite-element case"),
    }
}

fn run_fe(damping: &ContactDampingTable, offset: [f64; 2]) -> (RunResult, MemorySink) {
    run_fe_recorded(damping, offset, 1e-3)
}

fn run_fe_recorded(
    damping: &ContactDampingTable,
    offset: [f64; 2],
    output_step_s: f64,
) -> (RunResult, MemorySink) {
    let mut f = fe_file();
    f.stator[0].contact_damping = damping.clone();
    f.stator[0].centre_offset_m = offset;
    let solver = f.solver.get_or_insert_with(Default::default);
    solver.end_time_s = END_S;
    solver.output_step_s = output_step_s;
    let case = FeCase::from_file(&f, "test").expect("valid");
    let mut run = FeRun::from_case(&case).expect("transient");
    let mut model = run.model().expect("model");
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &run.settings, &mut sink, RunControl::default()).expect("run");
    (r, sink)
}

fn run_4dof(damping: &ContactDampingTable, offset: [f64; 2]) -> (RunResult, MemorySink) {
    let mut cf = paper_case("fig9-torsion-stiff-rub").expect("paper case");
    cf.formulation = FormulationName::ExactRotation;
    cf.solver.end_time_s = END_S;
    let st = cf.stator.as_mut().expect("stator");
    st.contact_damping = damping.clone();
    st.centre_offset_m = offset;
    let case = Case::from_file(&cf, "built-in").expect("valid");
    let mut sink = MemorySink::default();
    let r = rotorsim::simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    (r, sink)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The first contact's onset and duration (s) and deepest penetration (m).
fn first_contact(sink: &MemorySink) -> (f64, f64, f64) {
    let c = sink.contacts.first().expect("a contact");
    (c.start_s, c.end_s - c.start_s, c.max_penetration_m)
}

/// With contact damping the FE stator touches when the 4-DOF one does, and the first contact
/// lasts as long (to its release: at F_N = 0 for Kelvin-Voigt, before the elastic contact's,
/// at delta = 0 for Hunt-Crossley) and goes as deep. The FE audit books the contact damping.
#[test]
fn fe_contact_damping_matches_the_4dof_first_contact() {
    let (_, elastic) = run_4dof(&ContactDampingTable::default(), [0.0; 2]);
    let (_, elastic_duration, elastic_depth) = first_contact(&elastic);
    for (name, damping) in [
        ("kelvin-voigt", kelvin_voigt()),
        ("hunt-crossley", hunt_crossley()),
    ] {
        let (r4, s4) = run_4dof(&damping, [0.0; 2]);
        let (rf, sf) = run_fe(&damping, [0.0; 2]);
        let ((t4, d4, p4), (tf, df, pf)) = (first_contact(&s4), first_contact(&sf));
        println!(
            "{name}: onset FE {tf} s, 4-DOF {t4} s; duration FE {df:e} s, 4-DOF {d4:e} s, elastic {elastic_duration:e} s; depth FE {pf:e} m, 4-DOF {p4:e} m, elastic {elastic_depth:e} m"
        );
        assert!(rel(tf, t4) < 1e-3, "{name}: onset FE {tf} s, 4-DOF {t4} s");
        assert!(
            rel(df, d4) < 2e-3,
            "{name}: first contact lasts {df:e} s (FE), {d4:e} s (4-DOF)"
        );
        assert!(
            rel(pf, p4) < 1e-2,
            "{name}: deepest penetration {pf:e} m (FE), {p4:e} m (4-DOF)"
        );
        // The test sees the damping: it makes the first contact 14-25% shallower.
        assert!(
            rel(p4, elastic_depth) > 0.1,
            "{name}: depth {p4:e} m against {elastic_depth:e} m elastic"
        );
        // The same contacts dissipate the same energy in both models (1.2e-2 measured).
        let dissipated = rf
            .summary
            .energy
            .get("contact_dissipated_j")
            .expect("booked");
        let reference = r4
            .summary
            .energy
            .get("contact_dissipated_j")
            .expect("booked");
        println!(
            "{name}: contact dissipation FE {dissipated:e} J, 4-DOF {reference:e} J, contacts {} and {}, FE residual {:e} J",
            rf.summary.contact_count, r4.summary.contact_count, rf.summary.energy.residual_j
        );
        assert_eq!(rf.summary.contact_count, r4.summary.contact_count, "{name}");
        assert!(
            rel(dissipated, reference) < 3e-2,
            "{name}: contact dissipation {dissipated:e} J (FE), {reference:e} J (4-DOF)"
        );
        assert_audit_closes(&rf, 1e-6, name);
        assert_audit_closes(&r4, 1e-6, name);
    }
}

/// An off-centre FE stator is first met where the disk node's recorded orbit (x, y) reaches
/// the circle |(x, y) - c| = Delta about the offset centre c, interpolated to the onset time
/// from the 1e-4 s grid; the orbit stays inside that circle before. (The onset time itself is
/// ill-conditioned between models: the growing orbit grazes the circle once per whirl, so a
/// slightly larger orbit meets it a whole revolution earlier.)
#[test]
fn fe_stator_offset_onset_is_on_the_offset_circle() {
    let none = ContactDampingTable::default();
    let offset = [6e-6, -4e-6];
    let clearance = fe_file().stator[0].clearance_m;
    let (rf, sf) = run_fe_recorded(&none, offset, 1e-4);
    let (t_on, _, _) = first_contact(&sf);
    let t = sf.column("t_s").expect("t");
    let x = sf.column("x_node4_m").expect("x");
    let y = sf.column("y_node4_m").expect("y");
    let i = t
        .iter()
        .position(|&ti| ti > t_on)
        .expect("recorded past the onset");
    let a = (t_on - t[i - 1]) / (t[i] - t[i - 1]);
    let (xo, yo) = (
        x[i - 1] + a * (x[i] - x[i - 1]),
        y[i - 1] + a * (y[i] - y[i - 1]),
    );
    let distance = (xo - offset[0]).hypot(yo - offset[1]);
    println!(
        "onset at {t_on} s, |p - c| = {distance:e} m, |p| = {:e} m, Delta = {clearance:e} m",
        xo.hypot(yo)
    );
    assert!(
        (distance - clearance).abs() < 2e-4 * clearance,
        "onset at |p - c| = {distance:e} m, Delta = {clearance:e} m"
    );
    let before = (0..i - 1)
        .map(|k| (x[k] - offset[0]).hypot(y[k] - offset[1]))
        .fold(0.0, f64::max);
    assert!(before < clearance, "inside before the onset: {before:e} m");
    // The test sees the offset: the centred circle is far from where the contact began.
    assert!((xo.hypot(yo) - clearance).abs() > 0.1 * clearance);
    assert_audit_closes(&rf, 1e-6, "offset");
}

#[test]
fn fe_stator_options_are_refused_with_the_field_named() {
    let mut f = fe_file();
    f.stator[0].contact_damping.model = ContactDampingModel::HuntCrossley;
    let case = FeCase::from_file(&f, "t").expect("rotor valid");
    let e = FeRun::from_case(&case).expect_err("no chi").to_string();
    assert!(
        e.contains("stator[0].contact_damping.damping_s_per_m"),
        "{e}"
    );
    let mut f = fe_file();
    f.stator[0].centre_offset_m = [2e-5, 0.0];
    let case = FeCase::from_file(&f, "t").expect("rotor valid");
    let e = FeRun::from_case(&case).expect_err("offset").to_string();
    assert!(e.contains("stator[0].centre_offset_m"), "{e}");
}
