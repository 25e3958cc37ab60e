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
fn linear_natural_frequencies_at_rest_match_omega_l_and_omega_t() {
    let rows = verify::eigenfrequencies();
    assert_eq!(rows.len(), 7);
    assert_passes(&rows);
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
