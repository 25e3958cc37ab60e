//! A steady run's summary counts from the start of its record, not from t = 0: the transient
//! it discards (whose beating can exceed the steady orbit) stays out of R_max, the contacts and
//! the energy audit.

use rotorsim::analysis::steady::{run_steady, SteadyOptions};
use rotorsim::case::paper_case;
use rotorsim::units::rpm_to_rad_s;

#[test]
fn steady_summary_counts_from_the_recorded_window() {
    let base = paper_case("fig5-lateral").expect("case");
    let opts = SteadyOptions {
        speed_rpm: 1400.0,
        discard_revs: 400.0,
        record_revs: 50.0,
        ..SteadyOptions::default()
    };
    let r = run_steady(&base, &opts, None).expect("runs");
    let s = &r.summary;
    // The closed-form steady amplitude m_u e W^2 / sqrt((k - m W^2)^2 + (c W)^2).
    let case = rotorsim::case::Case::from_file(&base, "test").expect("valid");
    let p = &case.eom.params;
    let w = rpm_to_rad_s(1400.0);
    let steady = p.unbalance_mass_kg * p.eccentricity_sq().sqrt() * w * w
        / ((p.lateral_stiffness_n_per_m - p.lateral_mass_kg() * w * w).powi(2)
            + (p.lateral_damping_n_s_per_m * w).powi(2))
        .sqrt();
    assert!(
        (s.r_max_m - steady).abs() < 1e-3 * steady,
        "R_max {:e} vs steady orbit {steady:e}",
        s.r_max_m
    );
    assert!(s.t_at_r_max_s >= r.record_start_s);
    // The audit starts where the record does, from the energy there.
    let e = &s.energy;
    assert!(e.initial_j > 0.5 * p.rigid_inertia_kg_m2() * w * w);
    assert!(
        e.residual_j.abs() < 1e-4 * e.vibration_scale_j,
        "residual {:e} of {:e}",
        e.residual_j,
        e.vibration_scale_j
    );
    // Over the record only: the bearing dissipates c |Z'|^2 = c W^2 R^2 per second.
    let duration = s.stop_time_s - r.record_start_s;
    let expected = p.lateral_damping_n_s_per_m * w * w * steady * steady * duration;
    assert!(
        (e.term("bearing_dissipated_j") - expected).abs() < 1e-3 * expected,
        "{} vs {expected}",
        e.term("bearing_dissipated_j")
    );
}
