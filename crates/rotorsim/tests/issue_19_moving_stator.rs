//! Issue 19: a moving stator (a 2-DOF mass on a spring and a damper, the contact on the
//! relative displacement), against independent numbers: the two natural frequencies of the
//! rotor and stator held in frictionless contact by a side load (the closed form of the
//! two-mass chain), and the energy audit closed with the stator's energy and dissipation
//! over a rubbing run-up.

use rotorsim::case::{paper_case, Case, CaseFile, ContactDampingModel, DriveProfile, ModelName};
use rotorsim::interface::Model;
use rotorsim::model::{state, stator_state, MovingStatorSystem, RotorSystem};
use rotorsim::simulate::{self, MemorySink, RunControl, RunResult};

use crate::support::two_mass;
use two_mass::{assert_audit_closes, off_mode_shape, period, two_mass_modes};

/// Rotor mass (kg, no unbalance), rotor stiffness, contact stiffness (N/m), stator mass (kg),
/// its stiffness along x and along y (N/m), the clearance (m).
const M1: f64 = 16.47;
const K1: f64 = 5e5;
const KC: f64 = 4e6;
const M2: f64 = 10.0;
const K2X: f64 = 2e6;
const K2Y: f64 = 3e6;
const CLEARANCE: f64 = 1e-4;
/// The side load pressing the rotor into the stator along +x (N).
const F: f64 = 325.0;

/// The rotor of Table 1 without unbalance, damping or spin, pressed by the side load `F`
/// against a frictionless stator of mass `M2` on springs K2X, K2Y.
fn pressed_file() -> CaseFile {
    let mut f = paper_case("fig9-torsion-stiff-rub").expect("case");
    f.name = "moving-stator".into();
    f.model = ModelName::Lateral;
    f.rotor.unbalance_mass_kg = 0.0;
    f.rotor.lateral_damping_ratio = 0.0;
    f.rotor.side_load_n = [F, 0.0];
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.drive.initial_speed_rpm = 0.0;
    let st = f.stator.as_mut().expect("stator");
    st.clearance_m = CLEARANCE;
    st.stiffness_n_per_m = KC;
    st.friction_coefficient = 0.0;
    st.mass_kg = Some(M2);
    st.support_stiffness_x_n_per_m = Some(K2X);
    st.support_stiffness_y_n_per_m = Some(K2Y);
    f.solver.rtol = 1e-11;
    f.solver.output_step_s = 2e-5;
    f.solver.end_time_s = 0.5;
    f
}

/// The model's state at rest, with the rotor's X and the stator's x_s set.
fn state_with(case: &Case, x: f64, xs: f64) -> Vec<f64> {
    let sys = MovingStatorSystem::new(RotorSystem::new(case.eom.clone(), 3.0)).expect("moving");
    let mut y = sys.initial_state();
    y[state::X] = x;
    y[stator_state::X] = xs;
    y
}

fn run_from(case: &Case, y0: Vec<f64>) -> (RunResult, MemorySink) {
    let mut sink = MemorySink::default();
    let control = RunControl {
        initial_state: Some(y0),
        ..RunControl::default()
    };
    let res = simulate::run(case, &mut sink, control).expect("run");
    (res, sink)
}

/// In permanent contact along x the rotor and the stator are the chain
/// ground -k- m1 -k_c- m2 -k_sx- ground: M v'' + K v = 0 with M = diag(m1, m2),
/// K = [[k + k_c, -k_c], [-k_c, k_c + k_sx]]. det(K - w^2 M) = 0 gives
/// w^2 = (a + b -+ sqrt((a - b)^2 + 4 k_c^2 / (m1 m2))) / 2, a = (k + k_c) / m1,
/// b = (k_c + k_sx) / m2, and the mode v = (1, (k + k_c - w^2 m1) / k_c). Started on each
/// mode about the static equilibrium, the rotor oscillates at that frequency alone.
#[test]
fn pressed_rotor_and_stator_oscillate_at_the_two_mass_frequencies() {
    let case = Case::from_file(&pressed_file(), "test").expect("valid");
    // Static equilibrium: K [X, x_s] = [F + k_c Delta, -k_c Delta].
    let (k11, k12, k22) = (K1 + KC, -KC, KC + K2X);
    let det = k11 * k22 - k12 * k12;
    let (b1, b2) = (F + KC * CLEARANCE, -KC * CLEARANCE);
    let x_eq = (k22 * b1 - k12 * b2) / det;
    let xs_eq = (k11 * b2 - k12 * b1) / det;
    let penetration = x_eq - xs_eq - CLEARANCE;
    assert!(penetration > 4e-5, "pressed in by {penetration} m");
    for (w2, v2) in two_mass_modes(K1, KC, K2X, M1, M2) {
        // Amplitude: the relative motion stays within a quarter of the penetration.
        let amp = 0.25 * penetration / (1.0 - v2).abs().max(1.0);
        let y0 = state_with(&case, x_eq + amp, xs_eq + amp * v2);
        let (res, sink) = run_from(&case, y0);
        let closed = sink.column("in_contact").expect("flag");
        assert!(closed.iter().all(|&c| c > 0.5), "never released");
        let t = sink.column("t_s").expect("t");
        let x: Vec<f64> = sink
            .column("x_m")
            .expect("x")
            .iter()
            .map(|v| v - x_eq)
            .collect();
        let expected = 2.0 * std::f64::consts::PI / w2.sqrt();
        let p = period(&t, &x);
        assert!(
            (p - expected).abs() < 1e-6 * expected,
            "period {p} s, two-mass closed form {expected} s"
        );
        // The stator follows the mode shape: x_s - x_s,eq = v2 (X - X_eq).
        let xs: Vec<f64> = sink.column("stator_x_m").expect("stator x");
        let worst = off_mode_shape(&x, &xs, xs_eq, v2);
        assert!(worst < 1e-6 * amp, "off the mode shape by {worst} m");
        assert_audit_closes(&res, 1e-8, "undamped");
    }
}

/// Table 1's rotor run up through its critical speed into a stator of 5 kg on 1e6 N/m with
/// 20% damping (and a Kelvin-Voigt contact on an offset ring in the second run): the balance
/// closes only with the stator's kinetic and strain energy and its damping's dissipation.
#[test]
fn energy_audit_closes_with_the_stators_energy() {
    for damped_contact in [false, true] {
        let mut f = paper_case("fig9-torsion-stiff-rub").expect("case");
        f.name = "moving-stator-run-up".into();
        f.drive.target_speed_rpm = 2500.0;
        f.drive.ramp_time_s = 5.0;
        f.solver.end_time_s = 5.0;
        let (m_s, k_s) = (5.0, 1e6);
        let st = f.stator.as_mut().expect("stator");
        st.friction_law = rotorsim::case::FrictionLawName::Sliding;
        st.mass_kg = Some(m_s);
        st.support_stiffness_n_per_m = Some(k_s);
        st.support_damping_n_s_per_m = Some(2.0 * 0.2 * (k_s * m_s).sqrt());
        if damped_contact {
            st.contact_damping.model = ContactDampingModel::KelvinVoigt;
            st.contact_damping.damping_n_s_per_m = Some(2.0 * 0.1 * (5e8 * 16.47f64).sqrt());
            st.centre_offset_m = [2e-6, -1e-6];
        }
        let case = Case::from_file(&f, "test").expect("valid");
        let res =
            simulate::run(&case, &mut MemorySink::default(), RunControl::default()).expect("run");
        let s = &res.summary;
        assert!(s.contact_count > 5, "{} contacts", s.contact_count);
        let e = &s.energy;
        assert!(
            e.get("moving_stator.dissipated_j").is_some(),
            "stator audited"
        );
        assert!(
            e.residual_j.abs() < 1e-7 * e.vibration_scale_j,
            "residual {} J, scale {} J",
            e.residual_j,
            e.vibration_scale_j
        );
        // The audit closes to the roundoff of the energy put in (1e-13 of the motor's work:
        // some 450 units in the last place of it), and the test sees the stator: its
        // dissipation is far above that bound, so an audit that left it out would fail.
        // (Asserting the stator's dissipation against the residual itself, as this test did,
        // asked the residual to stay within 8 units in the last place of the motor's work:
        // luck of the rounding, broken by re-rounding the sine.)
        let floor = 1e-13 * e.term("motor_work_j").abs();
        assert!(
            e.residual_j.abs() < floor,
            "residual {} J, roundoff bound {floor} J",
            e.residual_j
        );
        assert!(
            e.term("moving_stator.dissipated_j") > 100.0 * floor,
            "stator dissipated {} J, roundoff bound {floor} J",
            e.term("moving_stator.dissipated_j")
        );
        if damped_contact {
            assert!(e.get("contact_dissipated_j").expect("contact damping") > 0.0);
        }
    }
}

/// A fixed-stator case keeps its 13 slots; a moving one adds the stator's four and its
/// dissipation after them.
#[test]
fn the_stator_adds_state_only_when_it_moves() {
    let case = Case::from_file(&pressed_file(), "test").expect("valid");
    let sys = MovingStatorSystem::new(RotorSystem::new(case.eom.clone(), 3.0)).expect("moving");
    assert_eq!(ode::OdeSystem::dimension(&sys), state::LEN + 5);
    let mut f = pressed_file();
    f.stator.as_mut().expect("stator").mass_kg = None;
    f.stator
        .as_mut()
        .expect("stator")
        .support_stiffness_x_n_per_m = None;
    f.stator
        .as_mut()
        .expect("stator")
        .support_stiffness_y_n_per_m = None;
    let case = Case::from_file(&f, "test").expect("valid");
    assert!(case.eom.params.stator_support.is_none());
    assert!(MovingStatorSystem::new(RotorSystem::new(case.eom.clone(), 3.0)).is_none());
}

#[test]
fn a_moving_stator_is_refused_with_the_field_named() {
    let err = |edit: &dyn Fn(&mut rotorsim::case::StatorSection)| {
        let mut f = pressed_file();
        edit(f.stator.as_mut().expect("stator"));
        Case::from_file(&f, "t").expect_err("refused").to_string()
    };
    let e = err(&|s| s.mass_kg = Some(-1.0));
    assert!(e.contains("stator.mass_kg") && e.contains("-1"), "{e}");
    let e = err(&|s| s.mass_kg = None);
    assert!(
        e.contains("stator.support_stiffness_x_n_per_m") && e.contains("stator.mass_kg"),
        "{e}"
    );
    let e = err(&|s| s.support_stiffness_y_n_per_m = None);
    assert!(e.contains("stator.support_stiffness_n_per_m"), "{e}");
    let e = err(&|s| s.support_stiffness_n_per_m = Some(1e6));
    assert!(e.contains("stator.support_stiffness_x_n_per_m"), "{e}");
    let e = err(&|s| s.support_stiffness_x_n_per_m = Some(0.0));
    assert!(e.contains("stator.support_stiffness_x_n_per_m"), "{e}");
    let e = err(&|s| s.support_damping_y_n_s_per_m = Some(f64::NAN));
    assert!(e.contains("stator.support_damping_y_n_s_per_m"), "{e}");
}
