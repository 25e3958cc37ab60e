//! Issue 19: real contacts and supports in the 4-DOF model, each against an independent
//! number: the restitution of a single impact (Kelvin-Voigt, Hunt-Crossley), the contact onset
//! on an off-centre stator, the static sag under gravity and a side load, the two natural
//! frequencies of anisotropic supports, the full Tam film's threshold omega_n / lambda; and
//! the energy audit closed with the new terms.

use rotorsim::case::{
    paper_case, Case, CaseFile, ContactDampingModel, CrossCouplingSetting, CrossCouplingTable,
    DriveProfile, StatorSection,
};
use rotorsim::model::state;
use rotorsim::simulate::{self, MemorySink, RunControl, RunResult};

/// A rotor with no unbalance, no shaft damping and a nearly free lateral mass (k = 1e-3 N/m),
/// at rest in rotation, against a frictionless stator of Table 1's stiffness.
fn impact_file() -> CaseFile {
    let mut f = paper_case("fig9-torsion-stiff-rub").expect("case");
    f.name = "impact".into();
    f.rotor.unbalance_mass_kg = 0.0;
    f.rotor.lateral_stiffness_n_per_m = 1e-3;
    f.rotor.lateral_damping_ratio = 0.0;
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.drive.initial_speed_rpm = 0.0;
    let st = f.stator.get_or_insert_with(StatorSection::default);
    st.friction_coefficient = 0.0;
    f.solver.rtol = 1e-11;
    f.solver.end_time_s = 5e-3;
    f
}

/// Runs `f` from the state `y0` (the case's layout, audit slots zero).
fn run_from(f: &CaseFile, lateral: [f64; 4]) -> (RunResult, MemorySink, Case) {
    let case = Case::from_file(f, "test").expect("valid");
    let sys = rotorsim::model::RotorSystem::new(case.eom.clone(), 3.0);
    let mut y0 = rotorsim::interface::Model::initial_state(&sys);
    y0[state::X] = lateral[0];
    y0[state::Y] = lateral[1];
    y0[state::X_DOT] = lateral[2];
    y0[state::Y_DOT] = lateral[3];
    let mut sink = MemorySink::default();
    let control = RunControl {
        initial_state: Some(y0),
        ..RunControl::default()
    };
    let res = simulate::run(&case, &mut sink, control).expect("run");
    (res, sink, case)
}

fn assert_audit_closes(res: &RunResult, what: &str) {
    assert_audit_within(res, what, 1e-7);
}

fn assert_audit_within(res: &RunResult, what: &str, tol: f64) {
    let e = &res.summary.energy;
    assert!(
        e.residual_j.abs() < tol * e.vibration_scale_j,
        "{what}: energy residual {} J against the scale {} J",
        e.residual_j,
        e.vibration_scale_j
    );
}

#[test]
fn kelvin_voigt_impact_restitution_matches_schwager_poschel() {
    let v0 = 0.01;
    let mut f = impact_file();
    let m = f.rotor.disk_mass_kg;
    let k = 5e8;
    let zeta = 0.2;
    let c = 2.0 * zeta * (k * m).sqrt();
    let st = f.stator.as_mut().expect("stator");
    st.contact_damping.model = ContactDampingModel::KelvinVoigt;
    st.contact_damping.damping_n_s_per_m = Some(c);
    let (res, sink, _) = run_from(&f, [0.0, 0.0, v0, 0.0]);
    // The mass leaves the stop where F_N = k delta + c delta' = 0 (Schwager & Poschel 2007):
    // e = exp(-beta t_s), t_s = (pi - atan(2 beta w / (w^2 - beta^2))) / w.
    let beta = c / (2.0 * m);
    let w = (k / m - beta * beta).sqrt();
    let t_s = (std::f64::consts::PI - (2.0 * beta * w / (w * w - beta * beta)).atan()) / w;
    let expected = (-beta * t_s).exp();
    let e = -res.final_state[state::X_DOT] / v0;
    assert!(
        (e - expected).abs() < 1e-6,
        "restitution {e}, published {expected}"
    );
    // Released at F_N = 0 while still inside the clearance circle, after t_s in contact.
    assert_eq!(sink.contacts.len(), 1, "one impact");
    let rec = &sink.contacts[0];
    assert!(
        ((rec.end_s - rec.start_s) - t_s).abs() < 1e-9 * 1e3,
        "duration"
    );
    let classic = (-beta * std::f64::consts::PI / w).exp();
    assert!(
        (e - classic).abs() > 1e-2,
        "the release at delta = 0 would give {classic}"
    );
    // The audit: the dissipated energy is what the restitution took.
    let lost = 0.5 * m * v0 * v0 * (1.0 - expected * expected);
    let d = res
        .summary
        .energy
        .get("contact_dissipated_j")
        .expect("audited");
    assert!(
        (d - lost).abs() < 1e-6 * lost,
        "dissipated {d} J, lost {lost} J"
    );
    assert_audit_closes(&res, "kelvin-voigt");
}

#[test]
fn hunt_crossley_impact_restitution_matches_its_implicit_relation() {
    let v0 = 0.01;
    let chi = 20.0;
    let mut f = impact_file();
    let st = f.stator.as_mut().expect("stator");
    st.contact_damping.model = ContactDampingModel::HuntCrossley;
    st.contact_damping.damping_s_per_m = Some(chi);
    let (res, _, _) = run_from(&f, [0.0, 0.0, v0, 0.0]);
    // m v dv / (1 + chi v) = -k delta d delta integrated over the impact (Gonthier et al.
    // 2004): chi v0 (1 + e) = ln((1 + chi v0) / (1 - e chi v0)), solved by bisection.
    let g = |e: f64| chi * v0 * (1.0 + e) - ((1.0 + chi * v0) / (1.0 - e * chi * v0)).ln();
    let (mut lo, mut hi) = (0.0, 1.0 - 1e-12);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid).signum() == g(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let expected = 0.5 * (lo + hi);
    let e = -res.final_state[state::X_DOT] / v0;
    assert!(
        (e - expected).abs() < 1e-6,
        "restitution {e}, relation {expected}"
    );
    assert!(expected < 0.9, "the test sees the damping ({expected})");
    assert_audit_closes(&res, "hunt-crossley");
}

#[test]
fn contact_starts_on_the_offset_circle() {
    let mut f = impact_file();
    let offset = [5e-6, -3e-6];
    let clearance = 1.7e-5;
    let st = f.stator.as_mut().expect("stator");
    st.clearance_m = clearance;
    st.centre_offset_m = offset;
    let v = 0.01;
    let a = 120f64.to_radians();
    let u = [a.cos(), a.sin()];
    let (res, _, _) = run_from(&f, [0.0, 0.0, v * u[0], v * u[1]]);
    // The centre moves along s u; contact where |s u - c| = Delta.
    let uc = u[0] * offset[0] + u[1] * offset[1];
    let c2 = offset[0] * offset[0] + offset[1] * offset[1];
    let s = uc + (uc * uc - c2 + clearance * clearance).sqrt();
    let t_onset = s / v;
    let first = res.summary.first_contact_time_s.expect("contact");
    assert!(
        (first - t_onset).abs() < 1e-9 * t_onset * 1e3,
        "onset at {first} s, geometry {t_onset} s"
    );
    // A centred stator would be met at Delta / v: the offset moved the onset.
    assert!((clearance / v - t_onset).abs() > 1e-4);
    assert_audit_closes(&res, "offset");
}

/// A rotor at rest, unforced but by gravity and a side load, settled by its damping.
#[test]
fn gravity_and_side_load_give_the_static_sag() {
    let mut f = paper_case("fig8-torsion-stiff").expect("case");
    f.name = "sag".into();
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.rotor.gravity_m_s2 = 9.81;
    f.rotor.side_load_n = [20.0, 0.0];
    f.rotor.lateral_damping_ratio = 0.2;
    f.solver.end_time_s = 1.0;
    let (res, _, case) = run_from(&f, [0.0; 4]);
    let p = &case.eom.params;
    let m = p.disk_mass_kg + p.unbalance_mass_kg;
    let k = p.lateral_stiffness_n_per_m;
    let y = &res.final_state;
    let sag = m * 9.81 / k;
    assert!(
        (y[state::Y] + sag).abs() < 1e-6 * sag,
        "Y = {}, -M g / k = {}",
        y[state::Y],
        -sag
    );
    assert!(
        (y[state::X] - 20.0 / k).abs() < 1e-6 * 20.0 / k,
        "X = {}",
        y[state::X]
    );
    assert!(res.summary.energy.get("external_potential_j").is_some());
    assert_audit_closes(&res, "gravity");
}

/// Zero crossings of a recorded column: the mean period between rising crossings.
fn period(sink: &MemorySink, name: &str) -> f64 {
    let t = sink.column("t_s").expect("t");
    let v = sink.column(name).expect("column");
    let rising: Vec<f64> = (1..v.len())
        .filter(|&i| v[i - 1] < 0.0 && v[i] >= 0.0)
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * (-v[i - 1]) / (v[i] - v[i - 1]))
        .collect();
    (rising[rising.len() - 1] - rising[0]) / (rising.len() - 1) as f64
}

#[test]
fn anisotropic_supports_have_their_two_natural_frequencies() {
    let mut f = paper_case("fig8-torsion-stiff").expect("case");
    f.name = "aniso".into();
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.rotor.unbalance_mass_kg = 0.0;
    f.rotor.stiffness_xx_n_per_m = Some(5e5);
    f.rotor.stiffness_yy_n_per_m = Some(2e5);
    f.rotor.damping_xx_n_s_per_m = Some(0.0);
    f.rotor.damping_yy_n_s_per_m = Some(0.0);
    f.solver.end_time_s = 1.0;
    f.solver.output_step_s = 1e-5;
    f.solver.rtol = 1e-11;
    let (res, sink, case) = run_from(&f, [1e-5, 1e-5, 0.0, 0.0]);
    let m = case.eom.params.disk_mass_kg;
    for (col, k) in [("x_m", 5e5), ("y_m", 2e5)] {
        let expected = 2.0 * std::f64::consts::PI / (k / m).sqrt();
        let p = period(&sink, col);
        assert!(
            (p - expected).abs() < 1e-6 * expected,
            "{col}: period {p} s, 2 pi sqrt(m / k) = {expected} s"
        );
    }
    assert_audit_closes(&res, "anisotropic");
}

/// The least stable root s = sigma + i nu of the full Tam film's whirl z = X + i Y at speed
/// `w`: (m + m_f) s^2 + (c - 2 i m_f lambda w) s + (k - m_f lambda^2 w^2 - i c lambda w) = 0
/// (Muszynska's fluid force -m_f (z'' - 2 i lambda w z') - c (z' - i lambda w z) + m_f lambda^2
/// w^2 z on a shaft of stiffness k).
fn tam_root(m: f64, c: f64, k: f64, lambda: f64, m_f: f64, w: f64) -> (f64, f64) {
    let a = m + m_f;
    let (br, bi) = (c, -2.0 * m_f * lambda * w);
    let (kr, ki) = (k - m_f * lambda * lambda * w * w, -c * lambda * w);
    // disc = b^2 - 4 a k_c, then its square root.
    let (dr, di) = (
        br * br - bi * bi - 4.0 * a * kr,
        2.0 * br * bi - 4.0 * a * ki,
    );
    let r = dr.hypot(di);
    let (sr, si) = (
        (0.5 * (r + dr)).sqrt(),
        (0.5 * (r - dr)).sqrt().copysign(di),
    );
    let roots = [
        ((-br + sr) / (2.0 * a), (-bi + si) / (2.0 * a)),
        ((-br - sr) / (2.0 * a), (-bi - si) / (2.0 * a)),
    ];
    if roots[0].0 >= roots[1].0 {
        roots[0]
    } else {
        roots[1]
    }
}

/// The free whirl at prescribed `rpm` on the full Tam film (lateral model, no unbalance),
/// started on its least stable eigenvector so that R = R0 exp(sigma t): the measured sigma,
/// the root's, and the run.
fn tam_growth_rate(rpm: f64) -> (f64, f64, f64, RunResult) {
    let mut f = paper_case("fig10-cross-coupled").expect("case");
    f.name = "tam".into();
    f.model = rotorsim::case::ModelName::Lateral;
    f.rotor.unbalance_mass_kg = 0.0;
    f.drive.profile = DriveProfile::PrescribedSpeed;
    f.drive.initial_speed_rpm = rpm;
    f.drive.target_speed_rpm = rpm;
    f.drive.ramp_time_s = 0.0;
    f.bearing.cross_coupling = CrossCouplingSetting::Values(CrossCouplingTable {
        lambda: 0.125,
        fluid_mass_kg: 4.6,
    });
    f.bearing.fluid_inertia = true;
    f.solver.end_time_s = 1.0;
    f.solver.rtol = 1e-11;
    let case = Case::from_file(&f, "test").expect("valid");
    let p = &case.eom.params;
    let w = rpm * std::f64::consts::PI / 30.0;
    let (sigma, nu) = tam_root(
        p.lateral_mass_kg(),
        p.lateral_damping_n_s_per_m,
        p.lateral_stiffness_n_per_m,
        0.125,
        4.6,
        w,
    );
    let r0 = 1e-6;
    let (res, sink, _) = run_from(&f, [r0, 0.0, sigma * r0, nu * r0]);
    let t = sink.column("t_s").expect("t");
    let r = sink.column("r_m").expect("r");
    let n = t.len() - 1;
    let measured = (r[n] / r0).ln() / t[n];
    let decay_scale = p.lateral_damping_n_s_per_m / (2.0 * p.lateral_mass_kg());
    (measured, sigma, decay_scale, res)
}

#[test]
fn full_tam_film_onset_is_omega_n_over_lambda() {
    let f = paper_case("fig10-cross-coupled").expect("case");
    let case = Case::from_file(&f, "test").expect("valid");
    let p = &case.eom.params;
    // The whirl runs have no unbalance: m = M.
    let omega_n = (p.lateral_stiffness_n_per_m / p.disk_mass_kg).sqrt();
    let threshold_rpm = omega_n / 0.125 * 30.0 / std::f64::consts::PI;
    assert!((threshold_rpm - 13_310.0).abs() < 10.0, "{threshold_rpm}");
    for (factor, sign) in [(0.97, -1.0), (1.0, 0.0), (1.03, 1.0)] {
        let (measured, sigma, scale, res) = tam_growth_rate(factor * threshold_rpm);
        assert!(
            (measured - sigma).abs() < 1e-6 * scale,
            "{factor} x omega_n / lambda: measured {measured} 1/s, root {sigma} 1/s"
        );
        if sign == 0.0 {
            assert!(
                sigma.abs() < 1e-9 * scale,
                "at the threshold sigma = {sigma}"
            );
        } else {
            assert!(sigma * sign > 1e-3 * scale, "{factor}: sigma = {sigma}");
        }
        assert!(res.summary.energy.get("fluid_stiffness_work_j").is_some());
        // R ~ 1e-6 m: the scale is a few uJ, the residual the integration's at rtol 1e-11.
        assert_audit_within(&res, "full tam", 1e-5);
    }
}

#[test]
fn the_new_options_are_refused_with_the_field_named() {
    let mut f = impact_file();
    f.stator.as_mut().expect("stator").contact_damping.model = ContactDampingModel::KelvinVoigt;
    let err = Case::from_file(&f, "t")
        .expect_err("no coefficient")
        .to_string();
    assert!(
        err.contains("stator.contact_damping.damping_n_s_per_m"),
        "{err}"
    );
    let mut f = impact_file();
    f.stator.as_mut().expect("stator").centre_offset_m = [2e-5, 0.0];
    let err = Case::from_file(&f, "t").expect_err("offset").to_string();
    assert!(err.contains("stator.centre_offset_m"), "{err}");
    let mut f = impact_file();
    f.rotor.gravity_m_s2 = -1.0;
    let err = Case::from_file(&f, "t").expect_err("gravity").to_string();
    assert!(err.contains("rotor.gravity_m_s2"), "{err}");
    let mut f = impact_file();
    f.bearing.fluid_inertia = true;
    let err = Case::from_file(&f, "t").expect_err("no film").to_string();
    assert!(err.contains("bearing.fluid_inertia"), "{err}");
    let mut f = impact_file();
    f.rotor.stiffness_yy_n_per_m = Some(0.0);
    let err = Case::from_file(&f, "t").expect_err("stiffness").to_string();
    assert!(err.contains("rotor.stiffness_yy_n_per_m"), "{err}");
}
