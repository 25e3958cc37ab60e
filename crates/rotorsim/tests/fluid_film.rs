//! Short journal bearings in the start-up: the nonlinear film force of a full-order run at a
//! constant speed, under the rotor's weight, against the linear analyses' view of the same
//! bearings (their equilibrium and their coefficients about it, themselves matched to ROSS in
//! the library's unit tests).

use rotorsim::case::{AnyCase, AnyCaseFile, FeCase};
use rotorsim::fe::FeRotor;
use rotorsim::linear::{unbalance_response, UnbalanceOptions};
use rotorsim::simulate::{run_case, MemorySink, RunControl};
use rotorsim::units::rpm_to_rad_s;

const RPM: f64 = 3000.0;

/// examples/rotors/fluid-film.toml's text.
fn example() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/rotors/fluid-film.toml"
    ))
    .expect("example")
}

/// The rotor of case text `text` (its films' loads resolved) and the checked case.
fn rotor_and_case(text: &str) -> (rotorsim::fe::RotorDescription, AnyCase) {
    let file = AnyCaseFile::parse_text(text, "fluid-film.toml").expect("parses");
    let AnyCaseFile::FiniteElement(fe_file) = &file else {
        panic!("a finite-element case")
    };
    let rotor = FeCase::from_file(fe_file, "fluid-film.toml")
        .expect("valid")
        .rotor;
    (rotor, file.validate("fluid-film.toml").expect("valid"))
}

/// examples/rotors/fluid-film.toml at a small unbalance (the film's nonlinearity over the
/// orbit, of the order of its amplitude over the clearance, is then 2e-5), in full order, for
/// 1.4 s at 3000 rpm from the static equilibrium (its slowest mode decays by e^-12 in 1 s).
fn case_text() -> String {
    let text = example();
    text.replace("unbalance_kg_m = 2.0e-5", "unbalance_kg_m = 2.0e-7")
        .replace(
            "[solver]\nend_time_s = 1.0",
            "[solver]\nend_time_s = 1.4\nrtol = 1e-10\nreduction = \"none\"",
        )
}

#[test]
fn the_nonlinear_steady_orbit_is_the_linear_response_about_the_film_equilibrium() {
    let text = case_text();
    assert!(text.contains("reduction = \"none\"") && text.contains("2.0e-7"));
    let (rotor, case) = rotor_and_case(&text);
    let mut sink = MemorySink::default();
    let res = run_case(&case, &mut sink, RunControl::default()).expect("runs");
    assert_eq!(res.summary.outcome, "completed");
    let w = rpm_to_rad_s(RPM);
    let linear = unbalance_response(
        &FeRotor::new(rotor.clone()),
        &UnbalanceOptions {
            speeds_rad_s: vec![w],
            probes: vec![0, 4],
            operating_rad_s: None,
            stability_speeds: 0,
        },
    )
    .expect("linear response");
    let t = sink.column("t_s").expect("t");
    let theta = sink.column("theta_rad").expect("theta");
    // The last 0.2 s: ten revolutions, twenty samples each.
    let window: Vec<usize> = (0..t.len()).filter(|&k| t[k] > 1.2 + 1e-9).collect();
    assert_eq!(window.len(), 200);
    let film = rotor.bearings[0]
        .film()
        .expect("a fluid film")
        .equilibrium(w);
    let mut worst_orbit: f64 = 0.0;
    for (p, node) in [0usize, 4].iter().enumerate() {
        let x = sink.column(&format!("x_node{node}_m")).expect("x");
        let y = sink.column(&format!("y_node{node}_m")).expect("y");
        let mean = |v: &[f64]| window.iter().map(|&k| v[k]).sum::<f64>() / window.len() as f64;
        let (mx, my) = (mean(&x), mean(&y));
        let lr = &linear.probes[p];
        let (ax, px, ay, py) = (
            lr.x_amplitude_m[0],
            lr.x_phase_rad[0],
            lr.y_amplitude_m[0],
            lr.y_phase_rad[0],
        );
        let mut worst: f64 = 0.0;
        for &k in &window {
            let (xl, yl) = (ax * (theta[k] + px).cos(), ay * (theta[k] + py).cos());
            worst = worst.max((x[k] - mx - xl).abs().max((y[k] - my - yl).abs()));
        }
        let rel = worst / ax.max(ay);
        println!(
            "node {node}: mean ({mx:e}, {my:e}) m, linear amplitude ({ax:e}, {ay:e}) m, orbit about the mean off the linear response by {rel:e} of it"
        );
        worst_orbit = worst_orbit.max(rel);
        if *node == 0 {
            // The journal's mean position is the film's equilibrium under its static load
            // (the weight's reaction: two bearings, so statically determinate).
            let off = (mx - film.x_m).hypot(my - film.y_m);
            let scale = film.x_m.hypot(film.y_m);
            println!(
                "journal: equilibrium ({:e}, {:e}) m (e = {:.6}), off by {:e} of its offset",
                film.x_m,
                film.y_m,
                film.eccentricity_ratio,
                off / scale
            );
            assert!(off < 1e-4 * scale, "{off:e} of {scale:e}");
        }
    }
    assert!(worst_orbit < 1e-4, "{worst_orbit:e}");
    // The balance closes with the films' work (which the films do against the whirl: negative
    // here) far above its residual.
    let e = &res.summary.energy;
    let film_work = e
        .get("fluid_film_node0_work_j")
        .expect("the film's own term");
    println!(
        "ledger: film work {film_work:e} J, gravity {:e} J, residual {:e} of {:e} J",
        e.term("external_potential_j"),
        e.residual_j,
        e.vibration_scale_j
    );
    assert!(e.residual_j.abs() < 1e-9 * e.vibration_scale_j);
    // (The films' drag dissipates 137 J over the run, so the residual is the roundoff of that,
    // 1.4e-14 of it: still 1.5e-5 of the film's work.)
    assert!(film_work.abs() > 1e4 * e.residual_j.abs());
}

/// The oil-whirl onset of examples/rotors/fluid-film.toml from a Campbell diagram started at
/// rest, where the films' coefficients are those at lift-off (their largest eigenvalue 3.7e9
/// 1/s, against 4e5 at speed): the lateral modes' least damping changes sign there, just
/// below it every lateral mode decays and just above one grows.
#[test]
fn campbell_from_rest_finds_the_oil_whirl_onset() {
    let rotor = FeRotor::new(rotor_and_case(&example()).0);
    let opts = rotorsim::linear::CampbellOptions::up_to(rpm_to_rad_s(12_000.0), 50);
    let c = rotorsim::linear::campbell(&rotor, &opts).expect("campbell");
    let onset = c.onset_of_instability_rad_s.expect("an onset");
    let least_lateral = |w: f64| {
        rotorsim::linear::modes_at(&rotor, w)
            .expect("modes")
            .iter()
            .filter(|m| m.kind == rotorsim::fe::ModeKind::Lateral)
            .map(|m| m.eigenvalue.re)
            .fold(f64::NEG_INFINITY, f64::max)
    };
    let (below, above) = (
        least_lateral(onset * (1.0 - 1e-6)),
        least_lateral(onset * (1.0 + 1e-6)),
    );
    println!(
        "onset {} rpm; least lateral real part {below:e} just below, {above:e} just above",
        c.onset_of_instability_rpm.unwrap_or(0.0)
    );
    assert!(below < 0.0 && above > 0.0, "{below:e}, {above:e}");
}

/// The nonlinear start-up model against the linear stability threshold: at constant
/// prescribed speed 0.5% below the Campbell onset a small whirl (started by a 2% speed step,
/// without unbalance) decays, 0.5% above it grows. The reduced model at a cutoff of 30 000 rad/s (the
/// default 10 000 lacks the films' static correction and still decays at +0.5%); the full
/// order gives growth rates of -0.53 and +0.87 1/s (docs/fluid-film.md), the linear model
/// -+0.88.
#[test]
fn a_small_whirl_decays_below_the_onset_and_grows_above_it() {
    let onset_rpm = 7776.6303;
    let text = example().replace("unbalance_kg_m = 2.0e-5", "unbalance_kg_m = 0.0");
    let growth = |factor: f64| {
        let rpm = onset_rpm * factor;
        let sets: Vec<String> = [
            "drive.profile=\"prescribed-speed\"".to_string(),
            format!("drive.initial_speed_rpm={}", 0.98 * rpm),
            format!("drive.target_speed_rpm={rpm}"),
            "drive.ramp_time_s=0.02".into(),
            "solver.end_time_s=3.0".into(),
            "solver.modal_cutoff_rad_s=30000".into(),
        ]
        .into();
        let file = AnyCaseFile::parse_text(&text, "fluid-film.toml")
            .expect("parses")
            .with_overrides(&sets, "fluid-film.toml")
            .expect("overrides");
        let case = file.validate("fluid-film.toml").expect("valid");
        let mut sink = MemorySink::default();
        run_case(&case, &mut sink, RunControl::default()).expect("runs");
        let t = sink.column("t_s").expect("t");
        let (x, y) = (
            sink.column("x_node0_m").expect("x"),
            sink.column("y_node0_m").expect("y"),
        );
        // The largest distance from the window's mean: the whirl's amplitude.
        let amplitude = |a: f64, b: f64| {
            let k: Vec<usize> = (0..t.len()).filter(|&k| t[k] > a && t[k] <= b).collect();
            let n = k.len() as f64;
            let (mx, my) = (
                k.iter().map(|&i| x[i]).sum::<f64>() / n,
                k.iter().map(|&i| y[i]).sum::<f64>() / n,
            );
            k.iter()
                .map(|&i| (x[i] - mx).hypot(y[i] - my))
                .fold(0.0, f64::max)
        };
        amplitude(2.5, 3.0) / amplitude(1.0, 1.5)
    };
    let (below, above) = (growth(0.995), growth(1.005));
    println!("whirl amplitude over 1.5 s: x{below:.3} at 0.995 onset, x{above:.3} at 1.005");
    assert!(below < 0.8 && above > 1.25, "{below}, {above}");
}

/// The films' viscous drag in the start-up: at a constant prescribed speed, started at the
/// static equilibrium without unbalance, the torque the drive takes is the two journals'
/// Petroff drag at their equilibrium eccentricity, 2 pi mu R^3 L Omega / (c sqrt(1 - e^2))
/// each; the ledger books its dissipation and still closes.
#[test]
fn the_drive_pays_the_films_drag() {
    let text = example()
        .replace("unbalance_kg_m = 2.0e-5", "unbalance_kg_m = 0.0")
        .replace(
            "[solver]\nend_time_s = 1.0",
            "[solver]\nend_time_s = 0.2\nreduction = \"none\"",
        );
    let (rotor, case) = rotor_and_case(&text);
    let mut sink = MemorySink::default();
    let res = run_case(&case, &mut sink, RunControl::default()).expect("runs");
    let w = rpm_to_rad_s(RPM);
    let expected: f64 = rotor
        .bearings
        .iter()
        .map(|b| {
            let f = b.film().expect("films");
            let e = f.equilibrium(w).eccentricity_ratio;
            2.0 * std::f64::consts::PI
                * f.viscosity_pa_s
                * (0.5 * f.diameter_m).powi(3)
                * f.length_m
                * w
                / (f.radial_clearance_m * (1.0 - e * e).sqrt())
        })
        .sum();
    let torque = sink.column("motor_torque_nm").expect("torque");
    let last = *torque.last().expect("rows");
    let e = &res.summary.energy;
    let drag =
        e.term("fluid_film_node0_drag_dissipated_j") + e.term("fluid_film_node8_drag_dissipated_j");
    println!(
        "drive torque {last} N m, the films' drag {expected} N m; drag dissipated {drag:e} J, motor work {:e} J, residual {:e} J",
        e.term("motor_work_j"),
        e.residual_j
    );
    assert!(
        (last - expected).abs() < 1e-6 * expected,
        "{last} vs {expected}"
    );
    assert!((drag - e.term("motor_work_j")).abs() < 1e-6 * drag);
    assert!(e.residual_j.abs() < 1e-9 * drag);
}

/// A journal whose diameter is not the shaft's at its node is named in a warning; the example's
/// journals, which are the shaft, give none.
#[test]
fn a_journal_unlike_the_shaft_is_warned_of() {
    let file = AnyCaseFile::parse_text(&example(), "fluid-film.toml").expect("parses");
    let warned = |f: &AnyCaseFile| {
        f.validate("fluid-film.toml")
            .expect("valid")
            .warnings()
            .iter()
            .filter(|w| w.contains("fluid_film.diameter_m"))
            .cloned()
            .collect::<Vec<_>>()
    };
    assert!(warned(&file).is_empty(), "{:?}", warned(&file));
    let wide = file
        .with_overrides(
            &["bearing[1].fluid_film.diameter_m=0.06".into()],
            "fluid-film.toml",
        )
        .expect("override");
    let w = warned(&wide);
    assert!(
        w.len() == 1 && w[0].contains("bearing[1]") && w[0].contains("node 8"),
        "{w:?}"
    );
}
