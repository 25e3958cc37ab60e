//! The fast rows of `rotorsim verify`, each asserting its own tolerance.

use rotorsim::case::PAPER_CASES;
use rotorsim::verify::{self, CheckRow};

fn assert_passes(rows: &[CheckRow]) {
    for r in rows {
        assert!(
            r.passed,
            "{}: measured {:e} > tolerance {:e} (against {})",
            r.check, r.measured, r.tolerance, r.against
        );
    }
}

#[test]
fn natural_frequencies_of_the_right_hand_side_at_rest_match_omega_l_and_omega_t() {
    let rows = verify::eigenfrequencies();
    assert_eq!(rows.len(), 9);
    assert_passes(&rows);
}

#[test]
fn each_audited_energy_term_matches_its_integral_from_fine_samples() {
    let rows = verify::audited_terms_against_quadrature();
    assert_eq!(rows.len(), 6);
    assert_passes(&rows);
}

#[test]
fn cross_coupled_whirl_grows_at_the_rate_of_its_characteristic_root() {
    let rows = verify::cross_coupled_growth_rates();
    assert_eq!(rows.len(), 3);
    assert_passes(&rows);
}

#[test]
fn cross_coupled_onset_is_the_closed_form_for_the_paper_bearing() {
    // m = M + m_u = 16.4701 kg, m_f = 4.6 kg, lambda = 0.125, k = 5e5 N/m:
    // Omega_th = sqrt(5e5 / 7.2701) / 0.125 = 2097.997 rad/s = 20 034.39 rpm.
    let onset = verify::cross_coupled_onset_rad_s(5e5, 16.4701, 0.125, 4.6);
    assert!((onset * 30.0 / std::f64::consts::PI - 20_034.39).abs() < 0.01);
}

#[test]
fn energy_balance_closes_on_every_paper_case_and_free_rotor() {
    let mut rows: Vec<CheckRow> = PAPER_CASES
        .iter()
        .map(|(n, _)| verify::energy_balance(n))
        .collect();
    rows.push(verify::free_rotor_energy());
    assert_passes(&rows);
}

#[test]
fn paper_cases_converge_with_tolerance() {
    let rows: Vec<CheckRow> = PAPER_CASES
        .iter()
        .flat_map(|(n, _)| verify::self_convergence(n))
        .collect();
    assert_passes(&rows);
}

#[test]
fn adams_pece_agrees_with_dop853_on_the_no_rub_cases() {
    let rows: Vec<CheckRow> = ["fig5-lateral", "fig8-torsion-stiff", "fig10-cross-coupled"]
        .into_iter()
        .map(verify::abm_against_dop853)
        .collect();
    assert_passes(&rows);
}

#[test]
fn runs_are_bit_identical_across_threads() {
    assert_passes(&[verify::determinism()]);
}
