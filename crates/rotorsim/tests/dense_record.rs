//! `RunControl::dense_record`, the second output grid that `run --plot` draws orbits from: it
//! leaves the integration and the main grid unchanged, its rows are those a run recorded at
//! that spacing would have, and between the 1 ms samples it follows the whirl to its located
//! peak (the summary's R_max, found by the radius-rate event), which the 1 ms samples miss.

use rotorsim::case::{paper_case, Case};
use rotorsim::simulate::{self, DenseRecord, MemorySink, RunControl};

fn case(output_step_s: f64) -> Case {
    let mut f = paper_case("fig9-torsion-stiff-rub").expect("built-in");
    // Through the first contacts (near 3.5 s) at 1.1 ms contact periods.
    f.solver.end_time_s = 3.8;
    f.solver.output_step_s = output_step_s;
    Case::from_file(&f, "test").expect("valid")
}

fn radius_max(sink: &MemorySink) -> f64 {
    let x = sink.column("x_m").expect("x");
    let y = sink.column("y_m").expect("y");
    x.iter()
        .zip(&y)
        .map(|(a, b)| a.hypot(*b))
        .fold(0.0, f64::max)
}

#[test]
fn dense_record_is_a_finer_grid_of_the_same_run() {
    let coarse = case(1e-3);
    let mut plain = MemorySink::default();
    simulate::run(&coarse, &mut plain, RunControl::default()).expect("runs");

    let (mut main, mut dense) = (MemorySink::default(), MemorySink::default());
    let with_dense = simulate::run(
        &coarse,
        &mut main,
        RunControl {
            dense_record: Some(DenseRecord {
                step_s: 1e-4,
                sink: &mut dense,
            }),
            ..RunControl::default()
        },
    )
    .expect("runs");
    // The integration is unchanged: the main grid's rows are bit for bit those of a run
    // without the second grid.
    assert_eq!(main.values, plain.values);
    assert_eq!(main.contacts.len(), plain.contacts.len());
    assert!(
        main.contacts.len() > 3,
        "the case must rub: {}",
        main.contacts.len()
    );

    // The dense rows are those of a run recorded every 0.1 ms on its main grid.
    let mut fine = MemorySink::default();
    simulate::run(&case(1e-4), &mut fine, RunControl::default()).expect("runs");
    assert_eq!(dense.len(), fine.len());
    assert_eq!(dense.len(), 10 * (main.len() - 1) + 1);
    let (td, tf) = (
        dense.column("t_s").expect("t"),
        fine.column("t_s").expect("t"),
    );
    let (xd, xf) = (
        dense.column("x_m").expect("x"),
        fine.column("x_m").expect("x"),
    );
    for i in 0..dense.len() {
        assert!((td[i] - tf[i]).abs() <= 1e-12, "t {} vs {}", td[i], tf[i]);
        assert!(
            (xd[i] - xf[i]).abs() <= 1e-15,
            "row {i}: X {} vs {}",
            xd[i],
            xf[i]
        );
    }

    // Between samples: the located R_max against the largest sampled radius on each grid.
    let r_max = with_dense.summary.r_max_m;
    let (r_coarse, r_dense) = (radius_max(&main), radius_max(&dense));
    assert!(
        r_dense <= r_max * (1.0 + 1e-9),
        "{r_dense:e} > located {r_max:e}"
    );
    assert!(
        r_max - r_dense < 0.2 * (r_max - r_coarse),
        "R_max {r_max:e}: dense samples reach {r_dense:e}, 1 ms samples {r_coarse:e}"
    );
}
