//! A run whose sink keeps no rows (a sweep's) skips the dense output of the steps that hold no
//! possible event: its summary must be the one of the same run with rows, number for number,
//! for every paper case (rub and no rub, contact events, restarts, dry whip), apart from the
//! right-hand-side calls it saves and the wall time.

use rotorsim::case::{paper_case, Case, PAPER_CASES};
use rotorsim::simulate::{self, ContactRecord, MemorySink, RecordSink, RunControl};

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
