//! Issue 19 for the finite-element stators: a moving stator (a 2-DOF ring on a spring and a
//! damper, the contact on the node's motion relative to it), against independent numbers:
//! the two natural frequencies of the FE rotor and the ring held in frictionless contact (the
//! closed form of the two-mass chain), the energy audit closed with the ring's energy over a
//! rubbing run-up, and the 4-DOF moving stator (itself checked against the closed form in
//! issue_19_moving_stator.rs) on the paper's rotor with the same ring.

use rotorsim::case::{
    load_any_case_file, paper_case, AnyCaseFile, Case, DriveProfile, DriveSection, FeCase,
    FeCaseFile, FeRun, FormulationName, FrictionLawName,
};
use rotorsim::fe::dof;
use rotorsim::interface::Model;
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunResult};
use std::path::PathBuf;

use crate::support::two_mass;
use two_mass::{assert_audit_closes, off_mode_shape, period, two_mass_modes};

/// Contact stiffness (N/m), ring mass (kg), its support stiffness along x and y (N/m) and the
/// clearance (m) of the pressed-contact test (the 4-DOF test's values).
const KC: f64 = 4e6;
const M2: f64 = 10.0;
const K2X: f64 = 2e6;
const K2Y: f64 = 3e6;
const CLEARANCE: f64 = 1e-4;
/// How far the offset ring presses into the node at rest (m).
const PRELOAD: f64 = 5e-4;

fn fe_file() -> FeCaseFile {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors/jeffcott-fe-rub.toml");
    match load_any_case_file(&path).expect("reads") {
        AnyCaseFile::FiniteElement(f) => *f,
        AnyCaseFile::FourDof(_) => panic!("not a finite-element case"),
    }
}

fn run(run: &mut FeRun, control: RunControl<'_>) -> (RunResult, MemorySink) {
    let mut model = run.model().expect("model");
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &run.settings, &mut sink, control).expect("run");
    (r, sink)
}

/// jeffcott-fe without unbalance, lateral damping or spin, its stator a frictionless ring of
/// mass `M2` on springs K2X, K2Y; the ring's centre is then put at x0 = -(Delta + PRELOAD),
/// beyond the clearance (the case file refuses that; the model takes it), so that the ring
/// presses into the node at rest and the contact stays closed.
fn pressed_run() -> FeRun {
    let mut f = fe_file();
    f.name = "fe-moving-stator".into();
    f.disk[0].unbalance_kg_m = 0.0;
    f.bearing.retain(|b| b.node != 4);
    let st = &mut f.stator[0];
    st.clearance_m = CLEARANCE;
    st.stiffness_n_per_m = KC;
    st.friction_coefficient = 0.0;
    st.mass_kg = Some(M2);
    st.support_stiffness_x_n_per_m = Some(K2X);
    st.support_stiffness_y_n_per_m = Some(K2Y);
    f.drive = Some(Box::new(DriveSection {
        profile: DriveProfile::ConstantTorque,
        torque_nm: Some(0.0),
        initial_speed_rpm: 0.0,
        ..DriveSection::default()
    }));
    let solver = f.solver.get_or_insert_with(Default::default);
    solver.rtol = 1e-11;
    solver.output_step_s = 2e-5;
    solver.end_time_s = 0.5;
    // The closed form below is the two-mass chain of the retained modes and the ring: the
    // static correction would put the node's residual compliance in series with the contact
    // (a third spring), so it is off here.
    solver.static_correction = false;
    let case = FeCase::from_file(&f, "test").expect("valid");
    let mut run = FeRun::from_case(&case).expect("transient");
    run.spec.stators[0].stator.centre_offset_m = Some([-(CLEARANCE + PRELOAD), 0.0]);
    run
}

/// The node's lateral motion in the reduced model is that of one mass on one spring: every
/// retained mode that moves node 4 along x has the first lateral frequency w1 (the x/y pair),
/// so with eta_j'' + w_j^2 eta_j = p_j F (p_j the mode's x at the node, mass-normalised
/// modes) the node obeys X'' + w1^2 X = (sum p_j^2) F: m_r = 1 / sum p_j^2, k_r = w1^2 m_r.
/// The ring in permanent contact along x makes the chain ground -k_r- m_r -k_c- m_s -k_sx-
/// ground, whose det(K - w^2 M) = 0 gives w^2 = (a + b -+ sqrt((a - b)^2 + 4 k_c^2 /
/// (m_r m_s))) / 2, a = (k_r + k_c) / m_r, b = (k_c + k_sx) / m_s, mode (1, (k_r + k_c - w^2
/// m_r) / k_c). Started on each mode about the static equilibrium, the node oscillates at that
/// frequency alone and the ring follows the mode shape.
#[test]
fn fe_rotor_and_pressed_ring_oscillate_at_the_two_mass_frequencies() {
    let mut fe_run = pressed_run();
    let model = fe_run.model().expect("model");
    let basis = model.basis();
    let ix = basis.q_index(dof::index(4, dof::X)).expect("node 4 x");
    let iy = basis.q_index(dof::index(4, dof::Y)).expect("node 4 y");
    let p = basis.row(ix).to_vec();
    let w = &basis.frequencies_rad_s;
    let (j1, _) = p
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
        .expect("modes");
    let w1 = w[j1];
    let first: Vec<usize> = (0..p.len())
        .filter(|&j| (w[j] - w1).abs() < 1e-6 * w1)
        .collect();
    // The premise: the other retained modes leave node 4's x still (their share of its
    // static flexibility below 1e-12).
    let flex =
        |js: &mut dyn Iterator<Item = usize>| js.map(|j| p[j] * p[j] / (w[j] * w[j])).sum::<f64>();
    let others = flex(&mut (0..p.len()).filter(|j| !first.contains(j)));
    let own = flex(&mut first.iter().copied());
    assert!(
        others < 1e-12 * own,
        "other modes carry {others:e} of {own:e} m/N"
    );
    let m_r = 1.0 / first.iter().map(|&j| p[j] * p[j]).sum::<f64>();
    let k_r = w1 * w1 * m_r;
    // The FE rotor is the paper's: k = 5e5 N/m, M + m_u = 16.4701 kg plus part of the light
    // shaft's 0.035 kg (docs/case-files.md: omega_L 174.144 against 174.236 rad/s).
    println!("m_r {m_r} kg, k_r {k_r} N/m, w1 {w1} rad/s");
    assert!((k_r - 5e5).abs() < 1e-3 * 5e5, "k_r {k_r} N/m");
    assert!(m_r > 16.4701 && m_r < 16.4701 + 0.035, "m_r {m_r} kg");
    // Static equilibrium: [[k_r + k_c, -k_c], [-k_c, k_c + k_sx]] [X, x_s] = k_c d0 [-1, 1].
    let (k11, k12, k22) = (k_r + KC, -KC, KC + K2X);
    let det = k11 * k22 - k12 * k12;
    let (b1, b2) = (-KC * PRELOAD, KC * PRELOAD);
    let x_eq = (k22 * b1 - k12 * b2) / det;
    let xs_eq = (k11 * b2 - k12 * b1) / det;
    let penetration = x_eq - xs_eq + PRELOAD;
    assert!(penetration > 2e-5, "pressed in by {penetration} m");
    let ring = model.stator_state_index(0).expect("a moving stator");
    for (w2, v2) in two_mass_modes(k_r, KC, K2X, m_r, M2) {
        // Amplitude: the relative motion stays within a quarter of the penetration.
        let amp = 0.25 * penetration / (1.0 - v2).abs().max(1.0);
        let mut y0 = model.initial_state();
        let x0 = x_eq + amp;
        for &j in &first {
            y0[1 + j] = p[j] * x0 * m_r;
        }
        y0[ring] = xs_eq + amp * v2;
        let node_y: f64 = first.iter().map(|&j| basis.row(iy)[j] * y0[1 + j]).sum();
        assert!(node_y.abs() < 1e-12 * x0.abs(), "node 4 y {node_y:e} m");
        let (res, sink) = run(
            &mut fe_run,
            RunControl {
                initial_state: Some(y0),
                ..RunControl::default()
            },
        );
        let closed = sink.column("in_contact_stator0_node4").expect("flag");
        assert!(closed.iter().all(|&c| c > 0.5), "never released");
        let t = sink.column("t_s").expect("t");
        let x: Vec<f64> = sink
            .column("x_node4_m")
            .expect("x")
            .iter()
            .map(|v| v - x_eq)
            .collect();
        let expected = 2.0 * std::f64::consts::PI / w2.sqrt();
        let measured = period(&t, &x);
        println!("period {measured} s, closed form {expected} s");
        assert!(
            (measured - expected).abs() < 1e-6 * expected,
            "period {measured} s, two-mass closed form {expected} s"
        );
        let xs = sink.column("stator_x_stator0_node4_m").expect("ring x");
        let worst = off_mode_shape(&x, &xs, xs_eq, v2);
        println!("off the mode shape by {worst:e} m of {amp:e} m");
        assert!(worst < 1e-6 * amp, "off the mode shape by {worst} m");
        assert_audit_closes(&res, 1e-8, "undamped");
    }
}

/// jeffcott-fe-rub run up through its critical speed (5 s to 2500 rpm, the fig8 acceleration)
/// into a ring of 5 kg on 1e7 N/m with 20% damping, sliding friction (mu 0.02): the balance
/// closes, within 1e-6 of the vibration scale, only with the ring's kinetic and strain energy
/// and its damper's dissipation (20 times that bound).
#[test]
fn fe_energy_audit_closes_with_the_rings_energy() {
    let mut f = fe_file();
    f.name = "fe-moving-stator-run-up".into();
    let (m_s, k_s) = (5.0f64, 1e7f64);
    let st = &mut f.stator[0];
    st.friction_law = FrictionLawName::Sliding;
    st.friction_coefficient = 0.02;
    st.mass_kg = Some(m_s);
    st.support_stiffness_n_per_m = Some(k_s);
    st.support_damping_n_s_per_m = Some(2.0 * 0.2 * (k_s * m_s).sqrt());
    let drive = f.drive.get_or_insert_with(Default::default);
    drive.target_speed_rpm = 2500.0;
    drive.ramp_time_s = 5.0;
    f.solver.get_or_insert_with(Default::default).end_time_s = 5.0;
    let case = FeCase::from_file(&f, "test").expect("valid");
    let mut fe_run = FeRun::from_case(&case).expect("transient");
    let (res, _) = run(&mut fe_run, RunControl::default());
    let s = &res.summary;
    let e = &s.energy;
    assert!(
        e.get("moving_stator.dissipated_j").is_some(),
        "ring audited"
    );
    println!(
        "contacts {}, residual {:e} J, scale {:e} J, ring kinetic {:e} strain {:e} dissipated {:e} J, friction {:e} J",
        s.contact_count, e.residual_j, e.vibration_scale_j, e.term("moving_stator.kinetic_j"), e.term("moving_stator.strain_j"), e.term("moving_stator.dissipated_j"), e.term("friction_work_j")
    );
    assert!(s.contact_count > 5, "{} contacts", s.contact_count);
    assert_audit_closes(&res, 1e-6, "rubbing run-up with a ring");
    // The test sees the ring: its dissipation is far above the residual's bound.
    assert!(
        e.term("moving_stator.dissipated_j") > 10.0 * 1e-6 * e.vibration_scale_j,
        "ring dissipated {} J, scale {} J",
        e.term("moving_stator.dissipated_j"),
        e.vibration_scale_j
    );
}

/// Onsets of the first `n` contacts after the first one, as delays from it (s).
fn delays(s: &MemorySink, n: usize) -> Vec<f64> {
    let t0 = s.contacts.first().expect("a contact").start_s;
    assert!(s.contacts.len() > n, "{} contacts", s.contacts.len());
    s.contacts[1..=n].iter().map(|c| c.start_s - t0).collect()
}

/// The ring's largest excursion |(x_s, y_s)| over `WINDOW_S` from the first contact (m).
fn ring_excursion(s: &MemorySink, x: &str, y: &str) -> f64 {
    let t0 = s.contacts.first().expect("a contact").start_s;
    let t = s.column("t_s").expect("t");
    let (x, y) = (s.column(x).expect("x"), s.column(y).expect("y"));
    (0..t.len())
        .filter(|&i| t[i] >= t0 && t[i] <= t0 + WINDOW_S)
        .map(|i| x[i].hypot(y[i]))
        .fold(0.0, f64::max)
}

/// The comparison window after the first contact (s): its first contacts, before the two
/// models' rub sequences part.
const WINDOW_S: f64 = 0.02;

/// The fig9 stator given a ring of 5 kg on 1e7 N/m (10% damping), on jeffcott-fe-rub and on
/// the 4-DOF fig9 in exact rotation: the first contact starts at the same time, the next
/// contacts follow it at the same delays, and the ring moves as far, within the FE rotor's own
/// differences from the 4-DOF (docs/fe_transient.md: 1e-3 in R_max, 2.9e-4 in the first
/// contact's time; the ring is pushed by the contact force k_s delta, and a contact's depth,
/// a small difference of large radii, differs by 6e-3 for the fixed stator,
/// issue_19_fe_stators.rs). The ring is isotropic: the FE rotor touches 1 ms early, its orbit
/// turned by 0.19 rad, which an anisotropic ring would see as another stiffness (the x/y
/// supports are checked against the closed form above). The ring is seen: with the fixed
/// stator the FE rotor's contacts follow at other delays. The FE contacts' deepest
/// penetrations are located on the relative radius (each > 0).
#[test]
fn fe_moving_stator_matches_the_4dof_moving_stator() {
    const END_S: f64 = 3.55;
    let (m_s, k_s) = (5.0f64, 1e7f64);
    let c_s = 2.0 * 0.1 * (k_s * m_s).sqrt();
    let fe = |moving: bool| {
        let mut f = fe_file();
        if moving {
            let st = &mut f.stator[0];
            st.mass_kg = Some(m_s);
            st.support_stiffness_n_per_m = Some(k_s);
            st.support_damping_n_s_per_m = Some(c_s);
        }
        let solver = f.solver.get_or_insert_with(Default::default);
        solver.end_time_s = END_S;
        solver.output_step_s = 1e-4;
        let case = FeCase::from_file(&f, "test").expect("valid");
        let mut fe_run = FeRun::from_case(&case).expect("transient");
        run(&mut fe_run, RunControl::default())
    };
    let (rf, sf) = fe(true);
    let (_, fixed) = fe(false);

    let mut cf = paper_case("fig9-torsion-stiff-rub").expect("paper case");
    cf.formulation = FormulationName::ExactRotation;
    cf.solver.end_time_s = END_S;
    cf.solver.output_step_s = 1e-4;
    let st = cf.stator.as_mut().expect("stator");
    st.mass_kg = Some(m_s);
    st.support_stiffness_n_per_m = Some(k_s);
    st.support_damping_n_s_per_m = Some(c_s);
    let case = Case::from_file(&cf, "built-in").expect("valid");
    let mut s4 = MemorySink::default();
    let r4 = rotorsim::simulate::run(&case, &mut s4, RunControl::default()).expect("run");

    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let worst = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| rel(*x, *y))
            .fold(0.0, f64::max)
    };
    let (tf, t4) = (sf.contacts[0].start_s, s4.contacts[0].start_s);
    const N: usize = 8;
    let (df, d4, dfixed) = (delays(&sf, N), delays(&s4, N), delays(&fixed, N));
    let (worst_delay, fixed_delay) = (worst(&df, &d4), worst(&dfixed, &d4));
    let ef = ring_excursion(&sf, "stator_x_stator0_node4_m", "stator_y_stator0_node4_m");
    let e4 = ring_excursion(&s4, "stator_x_m", "stator_y_m");
    println!(
        "first contact FE {tf} s, 4-DOF {t4} s; delays of the next {N}: worst {worst_delay:e} (fixed stator {fixed_delay:e}); ring excursion FE {ef:e} m, 4-DOF {e4:e} m; contacts {} and {}",
        rf.summary.contact_count, r4.summary.contact_count
    );
    assert!(rel(tf, t4) < 1e-3, "first contact FE {tf} s, 4-DOF {t4} s");
    assert!(worst_delay < 3e-3, "delays FE {df:?}, 4-DOF {d4:?}");
    assert!(
        fixed_delay > 10.0 * 3e-3,
        "the fixed stator's delays {dfixed:?} against {d4:?}"
    );
    assert!(
        rel(ef, e4) < 2e-2,
        "ring excursion FE {ef:e} m, 4-DOF {e4:e} m"
    );
    assert!(
        sf.contacts.iter().all(|c| c.max_penetration_m > 0.0),
        "a contact without its deepest point"
    );
    assert_audit_closes(&rf, 1e-6, "FE");
}

/// The ring's fields are checked as the 4-DOF `[stator]`'s, each error naming
/// `stator[i].<field>`, the value and what is allowed.
#[test]
fn fe_ring_fields_are_refused_with_the_field_named() {
    type Edit = fn(&mut rotorsim::case::FeStatorEntry);
    let cases: [(Edit, &str); 5] = [
        (
            |s| s.support_stiffness_n_per_m = Some(1e6),
            "`stator[0].support_stiffness_n_per_m` = 1000000: belongs to a moving stator: set stator[0].mass_kg",
        ),
        (
            |s| s.mass_kg = Some(5.0),
            "`stator[0].support_stiffness_n_per_m` = missing",
        ),
        (
            |s| {
                s.mass_kg = Some(-1.0);
                s.support_stiffness_n_per_m = Some(1e6);
            },
            "`stator[0].mass_kg` = -1",
        ),
        (
            |s| {
                s.mass_kg = Some(5.0);
                s.support_stiffness_n_per_m = Some(1e6);
                s.support_stiffness_x_n_per_m = Some(2e6);
            },
            "`stator[0].support_stiffness_x_n_per_m` = 2000000: give either stator[0].support_stiffness_n_per_m",
        ),
        (
            |s| {
                s.mass_kg = Some(5.0);
                s.support_stiffness_n_per_m = Some(1e6);
                s.support_damping_y_n_s_per_m = Some(f64::NAN);
            },
            "`stator[0].support_damping_y_n_s_per_m` = NaN",
        ),
    ];
    for (edit, expected) in cases {
        let mut f = fe_file();
        edit(&mut f.stator[0]);
        let case = FeCase::from_file(&f, "t").expect("rotor valid");
        let e = FeRun::from_case(&case).expect_err(expected).to_string();
        assert!(e.contains(expected), "{e}\nexpected: {expected}");
    }
}

/// A fixed stator adds no state, no switching function and no column; a moving one its
/// ring's four coordinates before the audit, the damper's dissipation slot, the relative
/// r r' function and the ring's two columns.
#[test]
fn the_ring_adds_state_only_when_the_stator_moves() {
    let build = |moving: bool| {
        let mut f = fe_file();
        if moving {
            f.stator[0].mass_kg = Some(5.0);
            f.stator[0].support_stiffness_n_per_m = Some(1e7);
        }
        let case = FeCase::from_file(&f, "t").expect("valid");
        FeRun::from_case(&case)
            .expect("transient")
            .model()
            .expect("model")
    };
    let (fixed, moving) = (build(false), build(true));
    let m = fixed.coordinates();
    use ode::OdeSystem;
    // 7 audit slots and, with the static correction on (the default) and a stator, the
    // residual-flexibility work.
    assert_eq!(fixed.dimension(), 2 * m + 2 + 7 + 1);
    assert_eq!(fixed.audit_start(), 2 * m + 2);
    assert_eq!(fixed.stator_state_index(0), None);
    assert_eq!(moving.dimension(), fixed.dimension() + 5);
    assert_eq!(moving.audit_start(), 2 * m + 6);
    assert_eq!(moving.stator_state_index(0), Some(2 * m + 2));
    assert_eq!(moving.event_count(), fixed.event_count() + 1);
    assert_eq!(moving.columns().len(), fixed.columns().len() + 2);
}
