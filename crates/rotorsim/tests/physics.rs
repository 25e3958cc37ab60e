//! Physics checks against independent numbers: conservation laws, closed forms, limits.

use ode::{Integrator, Method, Options, StepOutcome};
use rotorsim::case::{
    paper_case, Case, CaseFile, DriveProfile, ModelName, StatorSection, TorsionalStiffness,
};
use rotorsim::model::{state, RotorParameters, RotorSystem};
use rotorsim::simulate::{self, MemorySink, RunControl};
use rotorsim::units::{rad_s_to_rpm, rpm_to_rad_s};

/// Eq (8) + (9) as printed in the paper, written out here independently of the library.
fn paper_energy(p: &RotorParameters, y: &[f64]) -> f64 {
    let (th, ps, x, yy) = (y[0], y[1], y[2], y[3]);
    let (thd, psd, xd, yd) = (y[4], y[5], y[6], y[7]);
    let (m_u, [ex, ey]) = (p.unbalance_mass_kg, p.eccentricity_m);
    let e2 = ex * ex + ey * ey;
    let (s, c) = th.sin_cos();
    let u = 0.5 * (m_u + p.disk_mass_kg) * (xd * xd + yd * yd)
        + 0.5 * m_u * e2 * thd * thd * (1.0 + ps * ps)
        + 0.5 * m_u * e2 * psd * psd
        - m_u * xd * thd * ((ex - ps * ey) * s + (ex * ps + ey) * c)
        + m_u * yd * thd * ((ex - ps * ey) * c - (ex * ps + ey) * s)
        - m_u * xd * psd * (ex * s + ey * c)
        + m_u * yd * psd * (ex * c - ey * s)
        + m_u * e2 * thd * psd
        + 0.5 * p.motor_inertia_kg_m2 * thd * thd
        + 0.5 * p.disk_inertia_kg_m2 * (thd + psd).powi(2);
    let v = 0.5 * p.lateral_stiffness_n_per_m * (x * x + yy * yy)
        + 0.5 * p.torsional_stiffness_nm_per_rad * ps * ps;
    u + v
}

/// A free, undamped, undriven rotor spinning at `rpm`: zero torque, no damping.
fn free_rotor_file(rpm: f64) -> CaseFile {
    let mut f = paper_case("fig8-torsion-stiff").expect("case");
    f.rotor.lateral_damping_ratio = 0.0;
    f.rotor.torsional_damping_ratio = 0.0;
    f.rotor.unbalance_mass_kg = 0.05; // heavy, so that the coupling terms carry energy
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.drive.initial_speed_rpm = rpm;
    f.solver.rtol = 1e-12;
    f
}

/// A start off-centre, twisted and moving, so that every energy term is exercised.
fn moving_start(sys: &RotorSystem) -> [f64; state::LEN] {
    let mut y0 = sys.initial_state();
    y0[state::X] = 2e-5;
    y0[state::Y_DOT] = 3e-3;
    y0[state::PSI] = 1e-3;
    y0[state::PSI_DOT] = 0.2;
    y0
}

/// Largest |E(t) - E(0)| over every step of a 1 s DOP853 run from `y0`.
fn largest_energy_drift(
    case: &Case,
    sys: &RotorSystem,
    y0: &[f64],
    energy: impl Fn(&[f64]) -> f64,
) -> f64 {
    let e0 = energy(y0);
    let mut integ = Integrator::new(sys, Method::Dop853, case.ode_options(), 0.0, y0).expect("ok");
    let mut worst: f64 = 0.0;
    loop {
        let out = integ.step(sys, 1.0).expect("step");
        worst = worst.max((energy(integ.y()) - e0).abs());
        if let StepOutcome::Stopped { .. } = out {
            return worst;
        }
    }
}

#[test]
fn free_rotor_conserves_energy_of_eq8_and_eq9() {
    let case = Case::from_file(&free_rotor_file(3000.0), "test").expect("valid");
    let sys = RotorSystem::new(case.eom.clone(), 3.0);
    let y0 = moving_start(&sys);
    let e0 = paper_energy(&case.eom.params, &y0);
    let worst = largest_energy_drift(&case, &sys, &y0, |y| paper_energy(&case.eom.params, y));
    assert!(worst < 1e-9 * e0, "energy drift {worst:e} J of {e0:e} J");
    // The vibration energy alone (not the spin) is also conserved to a tight tolerance.
    let spin = 0.5 * case.eom.params.rigid_inertia_kg_m2() * y0[state::THETA_DOT].powi(2);
    assert!(
        worst < 1e-6 * (e0 - spin).abs().max(1e-3),
        "drift {worst:e} vs vibration energy {:e}",
        e0 - spin
    );
}

#[test]
fn frictionless_undamped_rub_conserves_energy_including_contact_strain() {
    let mut f = free_rotor_file(1600.0);
    f.rotor.unbalance_mass_kg = 1e-4;
    f.stator = Some(StatorSection {
        clearance_m: 1.0e-5,
        stiffness_n_per_m: 5e8,
        friction_coefficient: 0.0,
        ..StatorSection::default()
    });
    f.solver.end_time_s = 1.0;
    f.solver.rtol = 1e-11;
    let case = Case::from_file(&f, "test").expect("valid");
    let mut sink = MemorySink::default();
    let result = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    let s = &result.summary;
    assert!(
        s.contact_count >= 5,
        "the case must rub: {} contacts",
        s.contact_count
    );
    let p = &case.eom.params;
    let y0 = RotorSystem::new(case.eom.clone(), 3.0).initial_state();
    let e0 = paper_energy(p, &y0);
    let y = &s.final_state;
    let r = y[state::X].hypot(y[state::Y]);
    let contact = if r > 1.0e-5 {
        0.5 * 5e8 * (r - 1.0e-5).powi(2)
    } else {
        0.0
    };
    let e1 = paper_energy(p, y) + contact;
    // Judge the change against the vibration energy at the end (about 1e-6 J), not the
    // spin's 7.7e3 J, whose rounding (about 1e-12 J a step) sets the floor here.
    let vibration = s.energy.vibration_scale_j;
    assert!(
        vibration > 1e-8 && vibration < 1e-2,
        "vibration scale {vibration:e} J"
    );
    assert!(
        (e1 - e0).abs() < 1e-3 * vibration,
        "energy {e1} vs {e0}: change {:e} J of vibration {vibration:e} J (outcome {})",
        e1 - e0,
        s.outcome
    );
    // And the library's own audit agrees.
    assert!(
        s.energy.residual_j.abs() < 1e-3 * vibration,
        "audit residual {:e} J of vibration {vibration:e} J",
        s.energy.residual_j
    );
}

#[test]
fn steady_unbalance_amplitude_matches_closed_form_at_three_speeds() {
    for rpm in [1000.0, 1663.8, 3000.0] {
        let row = rotorsim::verify::steady_unbalance(rpm);
        // Required 0.1%; the integration gives about 1e-8.
        assert!(
            row.measured < 1e-6,
            "{}: {:e} ({})",
            row.check,
            row.measured,
            row.against
        );
    }
}

#[test]
fn very_stiff_torsion_reproduces_the_lateral_model() {
    let run = |model: ModelName| {
        let mut f = paper_case("fig8-torsion-stiff").expect("case");
        f.model = model;
        f.rotor.torsional_stiffness_nm_per_rad = TorsionalStiffness::Value(2.5e7);
        f.solver.end_time_s = 5.0;
        let case = Case::from_file(&f, "test").expect("valid");
        let mut sink = MemorySink::default();
        let res = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
        (sink.samples(), res.summary)
    };
    let (lt, lt_sum) = run(ModelName::LateralTorsional);
    let (lat, lat_sum) = run(ModelName::Lateral);
    let worst = lt
        .iter()
        .zip(&lat)
        .map(|(a, b)| (a.r_m - b.r_m).abs())
        .fold(0.0, f64::max);
    // The torsional flexibility changes the response by about (omega_L / omega_T)^2 = 2e-5.
    assert!(
        worst < 1e-3 * lat_sum.r_max_m,
        "R differs by {worst:e} of {:e}",
        lat_sum.r_max_m
    );
    assert!((lt_sum.r_max_m - lat_sum.r_max_m).abs() < 1e-3 * lat_sum.r_max_m);
}

#[test]
fn rub_run_balances_energy_and_friction_slows_the_rotor() {
    let f = paper_case("fig9-torsion-stiff-rub").expect("case");
    let case = Case::from_file(&f, "test").expect("valid");
    let mut sink = MemorySink::default();
    let s = simulate::run(&case, &mut sink, RunControl::default())
        .expect("run")
        .summary;
    assert!(
        s.contact_count > 10,
        "fig9 rubs: {} contacts",
        s.contact_count
    );
    // The residual must stay below a hundredth of the smallest audited term (the torsional
    // dissipation, about 2e-3 J), not merely below the motor work (2e4 J).
    let smallest = s.energy.smallest_audited_term_j().expect("terms");
    assert!(
        s.energy.residual_j.abs() < 1e-2 * smallest,
        "residual {:e} J vs smallest audited term {smallest:e} J",
        s.energy.residual_j,
    );
    assert!(s.energy.term("friction_work_j") < 0.0);
    // The open-loop torque does not compensate the rub: the speed falls behind the reference
    // ramp by at least the friction work's worth of kinetic energy.
    let reference = rad_s_to_rpm(rpm_to_rad_s(10_000.0) * s.stop_time_s / 20.0);
    assert!(
        s.final_speed_rpm < reference,
        "{} rpm vs reference {reference} rpm",
        s.final_speed_rpm
    );
    let j = case.eom.params.rigid_inertia_kg_m2();
    let w_ref = rpm_to_rad_s(reference);
    let w = rpm_to_rad_s(s.final_speed_rpm);
    let lost = 0.5 * j * (w_ref * w_ref - w * w);
    assert!(
        lost > 0.5 * -s.energy.term("friction_work_j"),
        "kinetic energy lost {lost} J vs friction work {} J",
        s.energy.term("friction_work_j")
    );
    // Every recorded value is finite.
    assert!(sink
        .samples()
        .iter()
        .all(|r| r.r_m.is_finite() && r.speed_rpm.is_finite()));
}

#[test]
fn printed_default_case_parses_to_the_schema_default_under_its_own_name() {
    let mut parsed =
        rotorsim::case::parse_case_text(rotorsim::case::default_case_template(), "template")
            .expect("parses");
    // An edited template must never write into a built-in case's results folder.
    assert!(
        rotorsim::case::PAPER_CASES
            .iter()
            .all(|(name, _)| *name != parsed.name),
        "the template is named {}, a built-in case",
        parsed.name
    );
    parsed.name = CaseFile::default().name;
    // The template writes every field; the schema default was written by no one.
    assert!(parsed.written.contains("drive.ramp_time_s"));
    let parsed = CaseFile {
        written: Default::default(),
        ..parsed
    };
    assert_eq!(parsed, CaseFile::default());
}

#[test]
fn ode_options_are_valid_for_every_paper_case() {
    for (name, _) in rotorsim::case::PAPER_CASES {
        let case = Case::from_file(&paper_case(name).expect("case"), "test").expect("valid");
        let opts: Options = case.ode_options();
        assert!(
            opts.validate(state::LEN, case.solver.method).is_ok(),
            "{name}"
        );
    }
}

#[test]
fn ramp_ending_exactly_at_the_end_time_completes_at_tight_tolerance() {
    // The torque jumps to zero at the end of the ramp; evaluating the last stage on the far
    // side of the jump made every step fail its error test there (step-size underflow).
    for end in [2.0, 3.0] {
        let mut f = paper_case("fig8-torsion-stiff").expect("case");
        f.drive.ramp_time_s = 2.0;
        f.drive.target_speed_rpm = 1000.0;
        f.solver.end_time_s = end;
        f.solver.rtol = 1e-11;
        let case = Case::from_file(&f, "test").expect("valid");
        let s = simulate::run(&case, &mut MemorySink::default(), RunControl::default())
            .expect("run")
            .summary;
        assert_eq!(
            s.outcome, "completed",
            "end {end}: {}",
            s.outcome_description
        );
        // Impulse and momentum: the theta row carries only the motor torque, so the angular
        // momentum p_theta = M_theta . q' at the end equals the torque's impulse
        // J_rb Omega_max, and stays so after the ramp (zero torque).
        let y = &s.final_state;
        let m = case.eom.mass_matrix(y[state::THETA], y[state::PSI]);
        let p_theta: f64 = (0..4).map(|j| m[0][j] * y[4 + j]).sum();
        let impulse = case.eom.params.rigid_inertia_kg_m2() * rpm_to_rad_s(1000.0);
        assert!(
            (p_theta - impulse).abs() < 1e-9 * impulse,
            "end {end}: p_theta {p_theta} vs impulse {impulse}"
        );
    }
}

#[test]
fn exact_rotation_formulation_conserves_its_energy_too() {
    // With A(theta + psi) exact, T = 1/2 q'^T M q' with the exact-rotation mass matrix, and
    // the inertial terms derived from it must conserve T + V for a free, undamped rotor.
    let mut f = free_rotor_file(3000.0);
    f.formulation = rotorsim::case::FormulationName::ExactRotation;
    let case = Case::from_file(&f, "test").expect("valid");
    let sys = RotorSystem::new(case.eom.clone(), 3.0);
    let y0 = moving_start(&sys);
    let e0 = sys.mechanical_energy_j(&y0);
    let worst = largest_energy_drift(&case, &sys, &y0, |y| sys.mechanical_energy_j(y));
    assert!(worst < 1e-9 * e0, "energy drift {worst:e} J of {e0:e} J");
    // Its energy is that of an exactly rotated unbalance, written out here: the unbalance
    // mass at Z + A(theta + psi) e, the disk spinning at theta' + psi', the motor at theta'.
    let exact = exact_rotation_energy(&case.eom.params, &y0);
    assert!(
        (e0 - exact).abs() < 1e-13 * exact,
        "library {e0} J vs written out {exact} J"
    );
    // The paper's linearised A(psi) gives a different energy at the same state, by far more
    // than rounding: here psi = 1e-3 rad.
    let paper = paper_energy(&case.eom.params, &y0);
    assert!(
        (paper - exact).abs() > 1e-9 * exact,
        "paper {paper} J vs exact {exact} J"
    );
}

/// T + V with an exact rotation of the unbalance, independent of the library.
fn exact_rotation_energy(p: &RotorParameters, y: &[f64]) -> f64 {
    let (th, ps, x, yy) = (y[0], y[1], y[2], y[3]);
    let (thd, psd, xd, yd) = (y[4], y[5], y[6], y[7]);
    let (m_u, [ex, ey]) = (p.unbalance_mass_kg, p.eccentricity_m);
    let (s, c) = (th + ps).sin_cos();
    let spin = thd + psd;
    let vx = xd - spin * (ex * s + ey * c);
    let vy = yd + spin * (ex * c - ey * s);
    0.5 * p.disk_mass_kg * (xd * xd + yd * yd)
        + 0.5 * m_u * (vx * vx + vy * vy)
        + 0.5 * p.motor_inertia_kg_m2 * thd * thd
        + 0.5 * p.disk_inertia_kg_m2 * spin * spin
        + 0.5 * p.lateral_stiffness_n_per_m * (x * x + yy * yy)
        + 0.5 * p.torsional_stiffness_nm_per_rad * ps * ps
}
