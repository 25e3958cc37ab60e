//! A run whose sink keeps no rows (a sweep's) skips the dense output of the steps that hold no
//! possible event: its summary must be the one of the same run with rows, number for number,
//! for every paper case (rub and no rub, contact events, restarts, dry whip), apart from the
//! right-hand-side calls it saves and the wall time.

use rotorsim::case::{paper_case, Case, PAPER_CASES};
use rotorsim::simulate::{self, ContactRecord, DenseRecord, MemorySink, RecordSink, RunControl};

/// Keeps the contacts, no rows.
#[derive(Default)]
struct ContactsOnly {
    contacts: Vec<ContactRecord>,
}

impl RecordSink for ContactsOnly {
    fn row(&mut self, _: &[f64]) -> std::io::Result<()> {
        panic!("a sink that keeps no rows was handed one");
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        self.contacts.push(*c);
        Ok(())
    }
    fn wants_rows(&self) -> bool {
        false
    }
}

#[test]
fn summaries_and_contacts_are_the_same_with_and_without_rows() {
    for (name, _) in PAPER_CASES {
        let case = Case::from_file(&paper_case(name).expect("case"), "test").expect("valid");
        let mut rows = MemorySink::default();
        let with = simulate::run(&case, &mut rows, RunControl::default()).expect("run");
        let mut bare = ContactsOnly::default();
        let without = simulate::run(&case, &mut bare, RunControl::default()).expect("run");
        let (mut a, mut b) = (with.summary, without.summary);
        assert!(
            b.solver.rhs_calls < a.solver.rhs_calls,
            "{name}: {} rhs calls without rows, {} with",
            b.solver.rhs_calls,
            a.solver.rhs_calls
        );
        assert_eq!(
            (a.solver.rhs_calls - b.solver.rhs_calls) % 3,
            0,
            "{name}: the saving is whole dense-output builds"
        );
        for s in [&mut a, &mut b] {
            s.solver.rhs_calls = 0;
            s.wall_time_s = 0.0;
        }
        assert_eq!(a, b, "{name}");
        assert_eq!(rows.contacts, bare.contacts, "{name}");
        assert_eq!(with.final_state, without.final_state, "{name}");
        assert!(a.samples > 1000, "{name}: {} samples", a.samples);
    }
}

/// A second grid (`RunControl::dense_record`, what `run --plot` draws orbits from) reads the
/// dense output of every step, so a main sink that keeps no rows must not let the steps skip
/// it: the second grid's rows are the same, every one of them, as beside a main sink that keeps
/// its rows, and so is the summary; and the main sink is still handed no row. Seen red with the
/// driver deferring the dense output on the main sink's word alone (no
/// `&& control.dense_record.is_none()`, crates/rotorsim/src/simulate/driver.rs: the second
/// grid then stops at the first step that skipped its dense output), and before that with
/// the main grid's rows formed whenever the second grid was on (the main sink handed rows).
#[test]
fn a_second_grid_keeps_its_rows_when_the_main_sink_keeps_none() {
    let mut file = paper_case("fig9-torsion-stiff-rub").expect("case");
    // Through the first contacts (near 3.5 s).
    file.solver.end_time_s = 3.8;
    let case = Case::from_file(&file, "test").expect("valid");
    let run_with = |main: &mut dyn RecordSink| {
        let mut dense = MemorySink::default();
        let result = simulate::run(
            &case,
            main,
            RunControl {
                dense_record: Some(DenseRecord {
                    step_s: 1e-4,
                    sink: &mut dense,
                }),
                ..RunControl::default()
            },
        )
        .expect("run");
        (result, dense)
    };
    let mut rows = MemorySink::default();
    let (with, dense_with) = run_with(&mut rows);
    let mut bare = ContactsOnly::default();
    let (without, dense_without) = run_with(&mut bare);
    // Every 0.1 ms of the 3.8 s, ends included.
    assert_eq!(dense_with.len(), 38_001);
    assert_eq!(dense_without.len(), dense_with.len());
    assert_eq!(dense_without.values, dense_with.values);
    assert!(
        bare.contacts.len() > 3,
        "the case must rub: {}",
        bare.contacts.len()
    );
    assert_eq!(bare.contacts, rows.contacts);
    let (mut a, mut b) = (with.summary, without.summary);
    for s in [&mut a, &mut b] {
        s.wall_time_s = 0.0;
    }
    assert_eq!(a, b);
}
