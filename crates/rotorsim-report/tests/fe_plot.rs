//! `plot` of a finite-element run with rub is as complete as a 4-DOF one: per probe its
//! deflection, radius with the clearance, orbit with the clearance circle and the contact
//! onsets, and torsion; per stator its friction torque and normal force; the dense orbit of
//! `run --plot` at the stator's node; and no "skipped" line for the 4-DOF columns it has no
//! use for. Checked on two-disk-rub's start-up to 4.5 s, past its first contacts: the onsets
//! drawn lie on the clearance circle, as a contact begins where R reaches the clearance.

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase, FeRun};
use rotorsim::output::FileSink;
use rotorsim::simulate::{run_model, DenseRecord, RunControl};
use rotorsim_report::charts::OrbitChart;
use rotorsim_report::plot::{
    plan_figures, DenseOrbit, Figure, FigurePlan, RunFolder, DENSE_ORBIT_STEP_S,
};
use std::path::PathBuf;

/// two-disk-rub's stator: node 4, clearance 1.5e-6 m.
const CLEARANCE_UM: f64 = 1.5;

fn two_disk_rub_folder(name: &str, dense: bool) -> (PathBuf, Option<DenseOrbit>) {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/two-disk-rub.toml");
    let AnyCaseFile::FiniteElement(file) = load_any_case_file(&path).expect("reads") else {
        panic!("two-disk-rub is a finite-element case");
    };
    let case = FeCase::from_file(&file, "two-disk-rub.toml").expect("valid");
    let mut run = FeRun::from_case(&case).expect("transient sections");
    run.settings.end_time_s = 4.5;
    let mut model = run.model().expect("model");
    let dir = std::env::temp_dir().join(format!("rotorsim-fe-plot-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("folder");
    let mut sink = FileSink::create(&dir).expect("folder");
    let mut orbit = DenseOrbit::new(DENSE_ORBIT_STEP_S);
    let control = RunControl {
        dense_record: dense.then_some(DenseRecord {
            step_s: DENSE_ORBIT_STEP_S,
            sink: &mut orbit,
        }),
        ..RunControl::default()
    };
    let result = run_model(&mut model, &run.settings, &mut sink, control).expect("runs");
    let case_toml = toml::to_string(&run.case.file).expect("toml");
    sink.finish(&result.summary, &case_toml).expect("written");
    (dir, dense.then_some(orbit))
}

fn orbit<'a>(plan: &'a FigurePlan, stem: &str) -> &'a OrbitChart {
    match plan.get(stem) {
        Some(Figure::Orbit { chart, .. }) => chart,
        other => panic!("{stem}: {other:?}"),
    }
}

#[test]
fn a_finite_element_rub_run_gets_every_figure_with_its_clearance_and_contacts() {
    let (dir, _) = two_disk_rub_folder("files", false);
    let folder = RunFolder::load(&dir).expect("run folder");
    let onsets = folder.onsets(Some("stator0_node4"));
    assert!(!onsets.is_empty(), "the run rubs by 4.5 s");
    let plan = plan_figures(std::slice::from_ref(&folder));
    for stem in [
        "speed",
        "motor_torque",
        "speed_deficit",
        "deflection_node4",
        "radius_node4",
        "orbit_node4",
        "torsion_node4",
        "deflection_node8",
        "radius_node8",
        "orbit_node8",
        "torsion_node8",
        "friction_torque_stator0_node4",
        "normal_force_stator0_node4",
    ] {
        assert!(
            plan.get(stem).is_some(),
            "{stem} missing: {:?}",
            plan.figures.iter().map(Figure::stem).collect::<Vec<_>>()
        );
    }
    assert!(plan.skipped.is_empty(), "skipped: {:?}", plan.skipped);
    // The stator's node: the clearance circle and every onset on it; the other disk: none.
    let at_stator = orbit(&plan, "orbit_node4");
    assert_eq!(
        at_stator.clearance.map(f64::to_bits),
        Some(CLEARANCE_UM.to_bits())
    );
    assert_eq!(at_stator.contacts.len(), onsets.len());
    for &(x, y) in &at_stator.contacts {
        let r = x.hypot(y);
        assert!((r / CLEARANCE_UM - 1.0).abs() < 0.02, "onset at R = {r} µm");
    }
    let other = orbit(&plan, "orbit_node8");
    assert!(other.clearance.is_none() && other.contacts.is_empty());
    // R at the stator's node with the clearance line; the onsets marked on the time axis.
    let Some(Figure::Line { chart, .. }) = plan.get("radius_node4") else {
        panic!("radius_node4");
    };
    let line = chart
        .series
        .iter()
        .find(|s| s.label == "clearance")
        .expect("clearance line");
    assert!(line
        .points
        .iter()
        .all(|p| p.1.to_bits() == CLEARANCE_UM.to_bits()));
    assert_eq!(chart.marks_x.len(), onsets.len());
    // The friction torque opposes the rotation while the rotor rubs.
    let Some(Figure::Line { chart, .. }) = plan.get("friction_torque_stator0_node4") else {
        panic!("friction torque");
    };
    let least = chart.series[0]
        .points
        .iter()
        .map(|p| p.1)
        .fold(0.0, f64::min);
    assert!(least < 0.0, "friction torque at least {least} N m");
}

#[test]
fn run_plot_draws_the_dense_orbit_at_the_stator_node() {
    let (dir, dense) = two_disk_rub_folder("dense", true);
    let mut folder = RunFolder::load(&dir).expect("run folder");
    let dense = dense.expect("recorded");
    assert_eq!(
        dense.columns,
        Some(("x_node4_m".into(), "y_node4_m".into()))
    );
    let step = folder.output_step_s().expect("step");
    assert!(
        dense.points.len() as f64 > 5.0 * 4.5 / step,
        "{} dense points",
        dense.points.len()
    );
    folder.dense_orbit = Some(dense);
    let plan = plan_figures(std::slice::from_ref(&folder));
    let chart = orbit(&plan, "orbit_node4");
    assert!(chart.title.contains("dense output"), "{}", chart.title);
    assert!(chart.orbits[0].points.len() as f64 > 5.0 * 4.5 / step);
    for &(x, y) in &chart.contacts {
        assert!(
            (x.hypot(y) / CLEARANCE_UM - 1.0).abs() < 1e-3,
            "dense onset at R = {} µm",
            x.hypot(y)
        );
    }
    assert!(!orbit(&plan, "orbit_node8").title.contains("dense output"));
}
