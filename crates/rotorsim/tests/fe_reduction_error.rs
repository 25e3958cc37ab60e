//! The reduction's error estimate a run reports (fe/transient/reduction_error.rs,
//! docs/fe_transient.md "The reduction's error estimate"): against the errors the transient
//! shows on every row of the cross-coupled accuracy table, its warning when the reduction
//! drops a mode the run passes through, and the tolerance's bad values refused.

use crate::support::rotors;
use crate::support::steady;
use rotorsim::case::{apply_fe_overrides, parse_fe_case_text, FeCase, FeRun};
use rotorsim::fe::transient::{
    linear_model, reduction_error, FeTransient, Reduction, TransientSpec,
};
use rotorsim::fe::RotorDescription;
use rotorsim::model::{Drive, SpeedProfile};
use rotorsim::simulate::{run_model, MemorySink, RunControl};
use rotorsim::units::rpm_to_rad_s;
use steady::{steady_orbit_error, SteadyRun};

fn spec(rotor: &RotorDescription, reduction: Reduction) -> TransientSpec {
    TransientSpec {
        rotor: rotor.clone(),
        stators: Vec::new(),
        probe_nodes: vec![2, 4, 8],
        drive: Drive::PrescribedSpeed {
            profile: SpeedProfile::Ramp {
                initial_rad_s: 1.0,
                target_rad_s: 1.0,
                ramp_time_s: 0.0,
            },
        },
        load: None,
        reduction,
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    }
}

/// The accuracy table's steady run: 3000 rpm, nodes 2, 4 and 8, the last 0.2 s of 2 s.
fn table_run(rotor: &RotorDescription) -> SteadyRun<'_> {
    SteadyRun {
        rotor,
        rpm: 3000.0,
        nodes: &[2, 4, 8],
        end_time_s: 2.0,
        window_s: 0.2,
    }
}

/// The model as it is, or with the dropped modes' feedback switched off.
fn with_feedback(m: FeTransient, feedback: bool) -> FeTransient {
    if feedback {
        m
    } else {
        m.without_residual_feedback()
    }
}

/// A row of the table, `cutoff` with or without the feedback: its reduction and the estimate
/// at 3000 rpm.
fn row_estimate(rotor: &RotorDescription, cutoff: f64, feedback: bool) -> (Reduction, f64) {
    let reduction = Reduction::Modal {
        cutoff_rad_s: cutoff,
        static_correction: true,
        gyroscopic_correction: false,
    };
    let model = with_feedback(
        linear_model(&spec(rotor, reduction)).expect("model"),
        feedback,
    );
    let estimate = reduction_error(&model, rotor, &[rpm_to_rad_s(3000.0)], 1e-4)
        .expect("estimate")
        .relative_error;
    (reduction, estimate)
}

/// The full order's own distance from the linear response on these runs (the integration's
/// and the start transient's share; test `cross_coupled_accuracy_table`): a reduced run's
/// error below a few times it is not resolved by the comparison with the response.
const FLOOR: f64 = 2.3e-6;

/// Every row of the accuracy table (cutoffs 3000, 10 000 and 30 000 rad/s, with and without
/// the dropped modes' feedback, at 3000 rpm): the estimate within 3x of the steady orbit's
/// error measured on the transient against the linear response (measured: within 2%, e.g.
/// 1.4555e-5 against 1.4547e-5 at the default). The row at 30 000 rad/s with the feedback,
/// 1.8e-7, is below [`FLOOR`]: there the estimate must only not exceed what is measured, and
/// the ignored test below holds it within 3x of the full-order transient (1.81e-7 against
/// 1.78e-7; every row within 15%). The full order's estimate is zero. Seen red with the
/// forcing's phase flipped (b + i c) and with the feedback left out of the estimate's model.
#[test]
fn the_estimate_follows_the_measured_error_on_every_row_of_the_accuracy_table() {
    let rotor = rotors::cross_coupled_two_disk();
    let run = table_run(&rotor);
    for cutoff in [3_000.0, 10_000.0, 30_000.0] {
        for feedback in [false, true] {
            let (reduction, estimate) = row_estimate(&rotor, cutoff, feedback);
            let configure = |m: FeTransient| with_feedback(m, feedback);
            let (measured, _) = steady_orbit_error(&run, reduction, configure);
            println!(
                "cutoff {cutoff} feedback {feedback}: estimate {estimate:e}, measured {measured:e}"
            );
            let ratio = estimate / measured;
            let why = format!("cutoff {cutoff}, feedback {feedback}: estimate {estimate:e}, measured {measured:e}");
            if measured > 3.0 * FLOOR {
                assert!((1.0 / 3.0..=3.0).contains(&ratio), "{why}");
            } else {
                assert!(estimate <= measured, "{why}");
            }
        }
    }
    let full = linear_model(&spec(&rotor, Reduction::None)).expect("model");
    let e = reduction_error(&full, &rotor, &[rpm_to_rad_s(3000.0)], 1e-4).expect("estimate");
    assert_eq!(e.relative_error.to_bits(), 0.0_f64.to_bits());
}

/// The two-disk example up to 8 s (through its 3000 rpm critical speed) as `rotorsim run`
/// runs it, with `sets` applied; its summary after the reduction check.
fn two_disk_run(sets: &[&str]) -> rotorsim::simulate::Summary {
    let text = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../examples/rotors/two-disk.toml"),
    )
    .expect("example");
    let cf = parse_fe_case_text(&text, "two-disk.toml").expect("parses");
    let mut sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    sets.push("solver.end_time_s=8.0".into());
    let cf = apply_fe_overrides(&cf, &sets, "two-disk.toml").expect("overrides");
    let case = FeCase::from_file(&cf, "two-disk.toml").expect("valid");
    let mut run = FeRun::from_case(&case).expect("transient");
    let mut model = run.model().expect("model");
    let mut sink = MemorySink::default();
    let mut r =
        run_model(&mut model, &run.settings, &mut sink, RunControl::default()).expect("run");
    run.check_reduction(&model, &mut r.summary);
    r.summary
}

/// The example at its case file's reduction passes (estimate 4e-7); with the cutoff at
/// 250 rad/s, below the first bending pair the run passes at 314 rad/s (so the kept modes
/// lose it), the estimate is far above the tolerance and the run warns, naming the setting.
#[test]
fn a_reduction_that_drops_a_mode_the_run_passes_through_warns() {
    let good = two_disk_run(&[]);
    let e = good.reduction.as_ref().expect("an estimate");
    println!("case file: {e:?}");
    assert!(!e.exceeds_tolerance && e.relative_error < 1e-5, "{e:?}");
    assert!(!good
        .warnings
        .iter()
        .any(|w| w.contains("reduction_tolerance")));
    let bad = two_disk_run(&["solver.modal_cutoff_rad_s=250.0"]);
    let e = bad.reduction.as_ref().expect("an estimate");
    println!("cutoff 250 rad/s: {e:?}");
    assert!(e.exceeds_tolerance && e.relative_error > 1e-2, "{e:?}");
    assert!(
        bad.warnings
            .iter()
            .any(|w| w.contains("exceeds solver.reduction_tolerance = 1e-4")),
        "{:?}",
        bad.warnings
    );
    // A looser tolerance silences it; the full order has no estimate.
    let loose = two_disk_run(&[
        "solver.modal_cutoff_rad_s=250.0",
        "solver.reduction_tolerance=10.0",
    ]);
    assert!(!loose
        .warnings
        .iter()
        .any(|w| w.contains("reduction_tolerance")));
}

/// A rotor that never turns has no unbalance response to compare: no estimate, no warning.
#[test]
fn a_rotor_at_rest_gets_no_estimate_and_no_warning() {
    let s = two_disk_run(&["drive.target_speed_rpm=0"]);
    assert!(s.final_speed_rpm.abs() < 1e-9, "{}", s.final_speed_rpm);
    assert!(s.reduction.is_none(), "{:?}", s.reduction);
    assert!(
        s.warnings.iter().all(|w| !w.contains("reduction")),
        "{:?}",
        s.warnings
    );
}

#[test]
fn a_bad_reduction_tolerance_is_refused_with_its_name() {
    let text = rotorsim::case::default_fe_case_template();
    let cf = parse_fe_case_text(text, "t.toml").expect("parses");
    for v in ["0.0", "-1e-4", "nan", "inf"] {
        let cf = apply_fe_overrides(&cf, &[format!("solver.reduction_tolerance={v}")], "t.toml")
            .expect("overrides");
        let case = FeCase::from_file(&cf, "t.toml").expect("a valid rotor");
        let msg = FeRun::from_case(&case).expect_err("refused").to_string();
        assert!(msg.contains("solver.reduction_tolerance"), "{v}: {msg}");
    }
}

/// The same rows against the full-order transient itself (a minute: `cargo test --release
/// --test integration fe_reduction_error -- --ignored --nocapture full_order`): the reduced run's orbit
/// against the full-order run's on the same times, so that the integration's and the start
/// transient's share (2.3e-6 of the amplitude against the linear response) cancels.
#[test]
#[ignore]
fn the_estimate_against_the_full_order_transient() {
    let rotor = rotors::cross_coupled_two_disk();
    let run = table_run(&rotor);
    let full = steady::steady_orbits(&run, Reduction::None, |m| m);
    for cutoff in [3_000.0, 10_000.0, 30_000.0] {
        for feedback in [false, true] {
            let (reduction, estimate) = row_estimate(&rotor, cutoff, feedback);
            let configure = |m: FeTransient| with_feedback(m, feedback);
            let reduced = steady::steady_orbits(&run, reduction, configure);
            let measured = steady::orbit_difference(&run, &reduced, &full);
            println!("cutoff {cutoff} feedback {feedback}: estimate {estimate:e}, against the full order {measured:e}");
            let ratio = estimate / measured;
            assert!(
                (1.0 / 3.0..=3.0).contains(&ratio),
                "{estimate:e} vs {measured:e}"
            );
        }
    }
}
