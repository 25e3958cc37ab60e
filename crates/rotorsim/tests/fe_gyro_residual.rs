//! The dropped modes' gyroscopic feedback (docs/fe_transient.md, "Gyroscopic residual"): the
//! two-disk start-up through its 3000 rpm resonance, where the disks' tilt makes the
//! gyroscopic moments matter, reduced at a cutoff of 1500 rad/s (8 of 65 coordinates, the
//! highest kept mode 1102 rad/s) against the same start-up at 10 000 rad/s (20 coordinates,
//! itself 7e-5 from the full-order model: 2.031582e-5 vs 2.031436e-5 m, 8 s, the docs' table).

use crate::support::rotors;
use rotorsim::fe::transient::{FeTransient, Reduction, TransientSpec};
use rotorsim::fe::RotorDescription;
use rotorsim::model::{Drive, SpeedProfile};
use rotorsim::simulate::{run_model, MemorySink, RunControl, Summary};
use rotorsim::units::rpm_to_rad_s;

/// The two-disk rotor `rotor` with probes at its disks, driven by `drive`, reduced at
/// `cutoff_rad_s` with the static correction and, if asked, the gyroscopic residual.
fn spec(rotor: RotorDescription, drive: Drive, cutoff_rad_s: f64, gyro: bool) -> TransientSpec {
    TransientSpec {
        rotor,
        stators: Vec::new(),
        probe_nodes: vec![4, 8],
        drive,
        load: None,
        reduction: Reduction::Modal {
            cutoff_rad_s,
            static_correction: true,
            gyroscopic_correction: gyro,
        },
        runaway_clearance_multiple: 3.0,
        gravity_m_s2: 0.0,
    }
}

/// Runs `model` at `rtol` to `end_s`; without the dropped modes' cheap feedback
/// (residual_feedback.rs) unless `feedback`.
fn run(model: FeTransient, rtol: f64, end_s: f64, feedback: bool) -> Summary {
    let mut model = if feedback {
        model
    } else {
        model.without_residual_feedback()
    };
    let settings = rotors::settings(&model, "two-disk", rtol, end_s);
    let mut sink = MemorySink::default();
    run_model(&mut model, &settings, &mut sink, RunControl::default())
        .expect("run")
        .summary
}

/// The two-disk example's start-up (20 s ramp to 10 000 rpm, its motor driven by the inverse
/// dynamics of the case file) to 8 s, past the 3000 rpm peak at 6 s.
fn start_up(cutoff_rad_s: f64, gyroscopic_residual: bool, feedback: bool) -> Summary {
    let rotor = rotors::example_rotor("two-disk.toml");
    let ramp = |j: f64| Drive::InverseDynamics {
        profile: SpeedProfile::Ramp {
            initial_rad_s: 0.0,
            target_rad_s: rpm_to_rad_s(10_000.0),
            ramp_time_s: 20.0,
        },
        rigid_inertia_kg_m2: j,
    };
    let model = |j: f64| {
        FeTransient::new(spec(
            rotor.clone(),
            ramp(j),
            cutoff_rad_s,
            gyroscopic_residual,
        ))
        .expect("model")
    };
    let j = model(1.0).rigid_inertia_kg_m2();
    run(model(j), 1e-9, 8.0, feedback)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// At 1500 rad/s the static correction alone (without the dropped modes' feedback) leaves
/// R_max 1.2e-2 off (the dropped modes' gyroscopic coupling with the kept ones missing);
/// with the gyroscopic residual's dense solve it comes within 1e-3 of the 10 000 rad/s run
/// (1.8e-4 from the full order), with the default's cheap feedback (its Neumann step) too
/// (2.6e-4), and the energy audit still closes to 1e-6 of the vibration (the added mass's
/// energy in the kinetic energy, the rest's work in the residual-flexibility slot). The
/// `plain` run is the mutant with both left out: it must be 5e-3 off, and the `corrected`
/// assertion was seen red with the correction switched off in the model.
#[test]
fn gyroscopic_residual_brings_a_low_cutoff_start_up_onto_the_default() {
    let reference = start_up(10_000.0, true, true);
    let corrected = start_up(1_500.0, true, true);
    let cheap = start_up(1_500.0, false, true);
    let plain = start_up(1_500.0, false, false);
    let r = |s: &Summary| s.probes[0].r_max_m.max(s.probes[1].r_max_m);
    let (e_c, e_p) = (
        rel(r(&corrected), r(&reference)),
        rel(r(&plain), r(&reference)),
    );
    println!(
        "R_max: 10 000 rad/s {:e} m ({} steps), 1500 rad/s corrected {:e} ({e_c:e}, {} steps), without the gyroscopic residual {:e} ({e_p:e}); speed at R_max {:.2} / {:.2} rpm; energy residual {:e} of {:e} J",
        r(&reference),
        reference.solver.steps,
        r(&corrected),
        corrected.solver.steps,
        r(&plain),
        reference.speed_at_r_max_rpm,
        corrected.speed_at_r_max_rpm,
        corrected.energy.residual_j,
        corrected.energy.vibration_scale_j,
    );
    let e_f = rel(r(&cheap), r(&reference));
    println!("with the default's feedback instead: {e_f:e}");
    assert!(e_c < 1e-3, "corrected {e_c:e}");
    assert!(e_f < 1e-3, "with the feedback {e_f:e}");
    assert!(e_p > 5e-3, "without the gyroscopic residual {e_p:e}");
    assert!(
        rel(corrected.speed_at_r_max_rpm, reference.speed_at_r_max_rpm) < 1e-3,
        "speed at R_max"
    );
    for s in [&reference, &corrected, &cheap] {
        assert!(
            s.energy.residual_j.abs() < 1e-6 * s.energy.vibration_scale_j,
            "energy {:e} of {:e}",
            s.energy.residual_j,
            s.energy.vibration_scale_j
        );
    }
}

/// The prescribed run-up of the ROSS comparison (BENCHMARKS.md; disks' unbalance in phase,
/// 0 to 1500 rpm in 3 s, through the 96 rad/s first critical speed), to the end of the ramp.
fn prescribed_run_up(
    cutoff_rad_s: f64,
    gyroscopic_residual: bool,
    feedback: bool,
    rtol: f64,
) -> Summary {
    let mut rotor = rotors::example_rotor("two-disk.toml");
    for d in &mut rotor.disks {
        d.unbalance_phase_rad = 0.0;
    }
    let drive = Drive::PrescribedSpeed {
        profile: SpeedProfile::Ramp {
            initial_rad_s: 0.0,
            target_rad_s: rpm_to_rad_s(1500.0),
            ramp_time_s: 3.0,
        },
    };
    let model = FeTransient::new(spec(rotor, drive, cutoff_rad_s, gyroscopic_residual));
    run(model.expect("model"), rtol, 3.0, feedback)
}

/// At a cutoff of 156 rad/s the run-up keeps the first bending pair and one torsional
/// coordinate (a solve of 3, a dimension the solve instantiates as a constant); with the
/// gyroscopic residual R_max comes within 1e-3 of the 10 000 rad/s run (measured 2.3e-4) and
/// the audit closes to 1e-6 of the vibration at rtol 1e-8 (measured 1.5e-7). Without the
/// residual (nor the default's feedback) the same low cutoff is 1.7e-3 off, so the check can
/// fail.
#[test]
fn gyroscopic_residual_of_a_three_coordinate_run_up() {
    let reference = prescribed_run_up(10_000.0, false, true, 1e-8);
    let corrected = prescribed_run_up(156.25, true, true, 1e-8);
    let plain = prescribed_run_up(156.25, false, false, 1e-8);
    let r = |s: &Summary| s.probes[0].r_max_m.max(s.probes[1].r_max_m);
    let (e_c, e_p) = (
        rel(r(&corrected), r(&reference)),
        rel(r(&plain), r(&reference)),
    );
    let audit = corrected.energy.residual_j.abs() / corrected.energy.vibration_scale_j;
    println!(
        "R_max {:e} m; corrected {e_c:e}, without the residual {e_p:e}; audit {audit:e}",
        r(&reference)
    );
    assert!(e_c < 1e-3, "corrected R_max {e_c:e} off");
    assert!(
        e_p > 1e-3,
        "without the residual only {e_p:e} off: the check cannot fail"
    );
    assert!(audit < 1e-6, "audit {audit:e} of the vibration scale");
}
