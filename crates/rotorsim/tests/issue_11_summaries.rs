//! Issue 11: the summaries keep the end of a run, and the steady summary counts its own window.

use rotorsim::case::{paper_case, Case};
use rotorsim::model::state;
use rotorsim::simulate::{self, MemorySink, RunControl};

/// The fig9 run stops in dry whip with the contact still closed: the deepest contact of the run
/// is the state at the stop, and the summary and the last contact must include it.
#[test]
fn contact_still_closed_at_the_stop_counts_in_the_maxima() {
    let case = Case::from_file(&paper_case("fig9-torsion-stiff-rub").expect("case"), "test")
        .expect("valid");
    let mut sink = MemorySink::default();
    let r = simulate::run(&case, &mut sink, RunControl::default()).expect("runs");
    let s = &r.summary;
    let st = case.eom.params.stator.expect("stator");
    let y = &r.final_state;
    let pen_end = y[state::X].hypot(y[state::Y]) - st.clearance_m;
    assert!(
        pen_end > 0.0,
        "fig9 should stop in contact (outcome {})",
        s.outcome
    );
    let force_end = st.stiffness_n_per_m * pen_end;
    let grid_max = sink
        .samples()
        .iter()
        .map(|x| x.normal_force_n)
        .fold(0.0, f64::max);
    let last = sink.contacts.last().expect("contacts");
    for (what, v) in [
        ("summary max_normal_force_n", s.max_normal_force_n),
        ("last contact max_normal_force_n", last.max_normal_force_n),
    ] {
        assert!(
            v >= force_end * (1.0 - 1e-9) && v >= grid_max * (1.0 - 1e-9),
            "{what} = {v} N below the force at the stop {force_end} N or the grid maximum {grid_max} N"
        );
    }
    assert!(s.max_penetration_m >= pen_end * (1.0 - 1e-9));
    assert!(last.max_penetration_m >= pen_end * (1.0 - 1e-9));
}
