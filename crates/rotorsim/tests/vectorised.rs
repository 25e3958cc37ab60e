//! The 4-DOF rotor's right-hand side and DOP853's kernels run as AVX2 copies where the
//! processor has them (`ode::cpu`): the paper cases' rows, contacts and summaries are the
//! same, to the bit, with those copies forbidden. fig8 takes the plain evaluation, fig11 the
//! general one (cross coupling) with rub, contact events and dry whip. One test in this file:
//! it switches the process-wide setting. Seen red with the right-hand side's AVX2 copy
//! rounding one acceleration differently.

use rotorsim::case::{paper_case, Case};
use rotorsim::simulate::{self, MemorySink, RunControl};

fn run(name: &str, end_s: f64, vectorised: bool) -> (Vec<u64>, MemorySink) {
    ode::cpu::set_vectorised(vectorised);
    let mut file = paper_case(name).expect("case");
    file.solver.end_time_s = end_s;
    let case = Case::from_file(&file, "test").expect("valid");
    let mut sink = MemorySink::default();
    let mut result = simulate::run(&case, &mut sink, RunControl::default()).expect("run");
    result.summary.wall_time_s = 0.0;
    let summary = serde_json::to_string(&result.summary).expect("json");
    let mut bits: Vec<u64> = sink.values.iter().map(|x| x.to_bits()).collect();
    bits.extend(summary.bytes().map(u64::from));
    (bits, sink)
}

#[test]
fn paper_cases_are_the_same_to_the_bit_with_and_without_the_avx2_copies() {
    for (name, end_s) in [
        ("fig8-torsion-stiff", 4.0),
        ("fig11-cross-coupled-rub", 20.0),
    ] {
        let (a, sink_a) = run(name, end_s, true);
        let (b, sink_b) = run(name, end_s, false);
        assert!(sink_a.len() > 3000, "{name}: {} rows", sink_a.len());
        let first = a.iter().zip(&b).position(|(x, y)| x != y);
        assert!(
            a.len() == b.len() && first.is_none(),
            "{name}: {} and {} values, the first difference at {first:?}",
            a.len(),
            b.len()
        );
        assert_eq!(sink_a.contacts, sink_b.contacts, "{name}: contacts");
        if name.contains("rub") {
            assert!(sink_a.contacts.len() > 3, "{name} must rub");
        }
    }
    ode::cpu::set_vectorised(true);
}
