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

/// examples/rotors/fluid-film.toml at a small unbalance (the film's nonlinearity over the
/// orbit, of the order of its amplitude over the clearance, is then 2e-5), in full order, for
/// 1.4 s at 3000 rpm from the static equilibrium (its slowest mode decays by e^-12 in 1 s).
fn case_text() -> String {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/rotors/fluid-film.toml"
    ))
    .expect("example");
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
    let file = AnyCaseFile::parse_text(&text, "fluid-film.toml").expect("parses");
    let AnyCaseFile::FiniteElement(fe_file) = &file else {
        panic!("a finite-element case")
    };
    let rotor = FeCase::from_file(fe_file, "fluid-film.toml")
        .expect("valid")
        .rotor;
    let case: AnyCase = file.validate("fluid-film.toml").expect("valid");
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
    assert!(film_work.abs() > 1e6 * e.residual_j.abs());
}
