//! Steady runs of a finite-element rotor (`rotorsim steady` on `model = "finite-element"`):
//! the Poincare points and the 1X amplitude at the probe asked for against the linear unbalance
//! response (K - w^2 M + i w (C + w G)) Q = F at that node, itself matched to ROSS.

use rotorsim::analysis::steady::{run_steady_any, SteadyOptions};
use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::FeRotor;
use rotorsim::linear::{unbalance_response, UnbalanceOptions};
use std::path::Path;

fn example(name: &str) -> AnyCaseFile {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors")
        .join(name);
    load_any_case_file(&path).expect("the example reads")
}

/// x and y amplitude and phase of the linear unbalance response at `node`, `rpm`.
fn linear_at(file: &AnyCaseFile, node: usize, rpm: f64) -> (f64, f64, f64, f64) {
    let AnyCaseFile::FiniteElement(f) = file else {
        panic!("a finite-element example");
    };
    let case = FeCase::from_file(f, "example").expect("valid");
    let r = unbalance_response(
        &FeRotor::new(case.rotor),
        &UnbalanceOptions {
            speeds_rad_s: vec![rotorsim::units::rpm_to_rad_s(rpm)],
            probes: vec![node],
            operating_rad_s: None,
            stability_speeds: 0,
        },
    )
    .expect("linear response");
    let p = &r.probes[0];
    (
        p.x_amplitude_m[0],
        p.x_phase_rad[0],
        p.y_amplitude_m[0],
        p.y_phase_rad[0],
    )
}

/// The worst distance of the Poincare points at `node` from where the linear response puts the
/// orbit at the section's angle (x = |Q_x| cos(section + arg Q_x)), relative to the amplitude.
fn poincare_error(file: &AnyCaseFile, node: Option<usize>, at: usize, opts: &SteadyOptions) -> f64 {
    let r = run_steady_any(file, "example", opts, node).expect("the steady run");
    assert_eq!(r.summary.outcome, "completed");
    assert_eq!(r.probe.as_deref(), Some(format!("node{at}").as_str()));
    let (ax, px, ay, py) = linear_at(file, at, opts.speed_rpm);
    assert!(r.poincare.len() as f64 >= opts.record_revs - 1.0);
    let s = opts.section_rad;
    r.poincare
        .iter()
        .map(|p| {
            let (xl, yl) = (ax * (s + px).cos(), ay * (s + py).cos());
            (p.x_m - xl).abs().max((p.y_m - yl).abs()) / ax.max(ay)
        })
        .fold(0.0, f64::max)
}

#[test]
fn a_steady_run_at_a_named_probe_is_the_linear_unbalance_response_there() {
    let file = example("two-disk.toml");
    let opts = SteadyOptions {
        speed_rpm: 3000.0,
        discard_revs: 300.0,
        record_revs: 20.0,
        section_rad: 0.7,
        ..SteadyOptions::default()
    };
    // The first probe (the disk at node 4) by default, the second when named.
    let first = poincare_error(&file, None, 4, &opts);
    let second = poincare_error(&file, Some(8), 8, &opts);
    println!(
        "Poincare points against the linear response: node 4 {first:.2e}, node 8 {second:.2e}"
    );
    assert!(first < 1e-5 && second < 1e-5, "{first:.2e} {second:.2e}");
    // A node without a probe is refused by name, with the probed nodes.
    let e = run_steady_any(&file, "example", &opts, Some(5)).expect_err("no probe at node 5");
    assert!(
        e.to_string().contains("--probe-node") && e.to_string().contains("[4, 8]"),
        "{e}"
    );
}

#[test]
fn the_1x_amplitude_of_a_finite_element_steady_run_is_the_linear_one() {
    // The paper's rotor as 8 elements: isotropic, so the 1X forward whirl amplitude is the
    // orbit's radius |Q_x| = |Q_y|.
    let file = example("jeffcott-fe.toml");
    let opts = SteadyOptions {
        speed_rpm: 1500.0,
        discard_revs: 150.0,
        record_revs: 50.0,
        ..SteadyOptions::default()
    };
    let r = run_steady_any(&file, "example", &opts, None).expect("runs");
    let (ax, _, ay, _) = linear_at(&file, 4, 1500.0);
    let one_x = r.orders[0];
    assert_eq!(one_x.0.to_bits(), 1.0f64.to_bits());
    let rel = (one_x.1 - ax).abs() / ax;
    println!(
        "1X {:.6e} m against the linear {ax:.6e} m (y {ay:.6e}): {rel:.2e}",
        one_x.1
    );
    assert!(rel < 1e-6, "{rel:.2e}");
    assert_eq!(r.response.label(), "period-1");
    assert!(matches!(r.whirl, rotorsim::simulate::Whirl::Forward));
    // The 4-DOF rotor has no node to name.
    let paper = AnyCaseFile::FourDof(Box::default());
    let e = run_steady_any(&paper, "built-in", &opts, Some(4)).expect_err("refused");
    assert!(e.to_string().contains("--probe-node"), "{e}");
}

#[test]
fn a_finite_element_start_up_waterfall_shows_the_1x_line_at_the_named_probe() {
    // two-disk ramped to 3000 rpm over 4 s; disks (and probes) at nodes 4 and 8.
    let file = example("two-disk.toml")
        .with_overrides(
            &[
                "solver.end_time_s=4.0".into(),
                "drive.profile=\"ramp\"".into(),
                "drive.target_speed_rpm=3000.0".into(),
                "drive.ramp_time_s=4.0".into(),
            ],
            "example",
        )
        .expect("overrides");
    let case = file.validate("example").expect("valid");
    let run = |node| {
        rotorsim::analysis::waterfall::run_startup_waterfall(&case, node, None).expect("runs")
    };
    let (first, named) = (run(None), run(Some(8)));
    assert_eq!(first.probe.as_deref(), Some("node4"));
    assert_eq!(named.probe.as_deref(), Some("node8"));
    let w = &named.waterfall;
    assert!(w.time_s.len() > 10, "{} windows", w.time_s.len());
    let bin = 1.0 / named.window_s;
    // Past the first second each window's strongest line is the forward 1X: the window's mean
    // speed over 60, within a frequency bin (and a bin for the speed's change over a window).
    let mut checked = 0;
    for (i, row) in w.amplitude_m.iter().enumerate() {
        if w.time_s[i] < 1.0 {
            continue;
        }
        let k = (0..row.len())
            .max_by(|&a, &b| row[a].total_cmp(&row[b]))
            .expect("a spectrum");
        let expected = w.speed_rpm[i] / 60.0;
        assert!(
            (w.frequency_hz[k] - expected).abs() <= 2.0 * bin,
            "window at {} s: peak {} Hz, 1X {expected} Hz",
            w.time_s[i],
            w.frequency_hz[k]
        );
        checked += 1;
    }
    assert!(checked > 5);
    // Node 6 has no probe: refused, with the probed nodes.
    let e = rotorsim::analysis::waterfall::run_startup_waterfall(&case, Some(6), None)
        .expect_err("no probe at node 6");
    assert!(e.to_string().contains("[4, 8]"), "{e}");
}

#[test]
fn a_waterfall_at_a_quarter_span_probe_sees_the_deflected_shape() {
    // The paper's rotor as 8 elements, ramped through 1200 rpm, probed at midspan (node 4) and
    // at a quarter span (node 2): below the critical speed the 1X peaks stand in the ratio of
    // the linear unbalance response's amplitudes at the two nodes.
    let file = example("jeffcott-fe.toml")
        .with_overrides(
            &[
                "probe=[{node = 4}, {node = 2}]".into(),
                "solver.end_time_s=6.0".into(),
                "drive.profile=\"ramp\"".into(),
                "drive.target_speed_rpm=1200.0".into(),
                "drive.ramp_time_s=6.0".into(),
            ],
            "example",
        )
        .expect("overrides");
    let case = file.validate("example").expect("valid");
    let at = |node| {
        rotorsim::analysis::waterfall::run_startup_waterfall(&case, Some(node), None)
            .expect("runs")
            .waterfall
    };
    let (mid, quarter) = (at(4), at(2));
    let i = mid.time_s.len() - 1;
    let peak = |w: &rotorsim::analysis::waterfall::Waterfall| {
        w.amplitude_m[i].iter().fold(0.0f64, |a, &b| a.max(b))
    };
    let ratio = peak(&quarter) / peak(&mid);
    let rpm = mid.speed_rpm[i];
    let linear = linear_at(&file, 2, rpm).0 / linear_at(&file, 4, rpm).0;
    println!("quarter / mid span at {rpm:.0} rpm: waterfall {ratio:.6}, linear {linear:.6}");
    assert!(
        (ratio - linear).abs() < 1e-4 * linear,
        "{ratio} vs {linear}"
    );
}
