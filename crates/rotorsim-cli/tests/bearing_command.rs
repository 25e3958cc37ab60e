//! `rotorsim bearing`: a fluid-film bearing's equilibrium and coefficients against speed, in
//! bearing.json, checked against the film law itself (the film force at the written journal
//! position carries the written load) and against the linear analyses' view of the bearing.

use std::path::PathBuf;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn example() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors/fluid-film.toml")
}

#[test]
fn bearing_writes_the_equilibrium_and_coefficients_at_each_speed() {
    let dir = std::env::temp_dir().join(format!("rotorsim-bearing-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = bin()
        .args([
            "bearing",
            "--node",
            "8",
            "--speed-rpm",
            "1500,3000",
            "--speed-rpm",
            "6000",
            "-o",
        ])
        .arg(&dir)
        .arg(example())
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("bearing.json")).expect("bearing.json"))
            .expect("json");
    let points = json["points"].as_array().expect("points");
    assert_eq!(points.len(), 3);
    assert_eq!(json["bearing"], 1);
    let text = std::fs::read_to_string(example()).expect("example");
    let file =
        rotorsim::case::parse_finite_element_case_text(&text, "fluid-film.toml").expect("parses");
    let case = rotorsim::case::FeCase::from_file(&file, "fluid-film.toml").expect("case");
    let film = case.rotor.bearings[1].film().expect("a film").clone();
    let mut last_e = 1.0;
    for p in points {
        let f = |k: &str| p[k].as_f64().unwrap_or_else(|| panic!("{k}"));
        let w = rotorsim::units::rpm_to_rad_s(f("speed_rpm"));
        // The written journal position carries the written load, by the film law.
        let s = rotorsim::elements::Station {
            x_m: f("x_m"),
            y_m: f("y_m"),
            ..Default::default()
        };
        let force = film.film_force_n(&s, w);
        let load = f("load_n");
        assert!(
            force[0].abs() < 1e-9 * load && (force[1] - load).abs() < 1e-9 * load,
            "{force:?} for {load}"
        );
        // The eccentricity falls with speed; the minimum film is c (1 - e).
        let e = f("eccentricity_ratio");
        assert!(e < last_e, "{e} after {last_e}");
        last_e = e;
        assert!((f("min_film_m") - film.radial_clearance_m * (1.0 - e)).abs() < 1e-15);
        // The coefficients are what the linear analyses assemble at that speed.
        let k = rotorsim::fe::FeRotor::new(case.rotor.clone()).stiffness(w);
        let ix = rotorsim::fe::dof::index(8, rotorsim::fe::dof::X);
        let iy = rotorsim::fe::dof::index(8, rotorsim::fe::dof::Y);
        let shaft = rotorsim::fe::FeRotor::new(rotorsim::fe::RotorDescription {
            bearings: vec![case.rotor.bearings[0].clone()],
            ..case.rotor.clone()
        })
        .stiffness(w);
        let kxy = k[(ix, iy)] - shaft[(ix, iy)];
        assert!(
            (kxy - p["k_n_per_m"]["xy"].as_f64().expect("kxy")).abs() < 1e-6 * kxy.abs(),
            "{kxy}"
        );
    }
    for png in [
        "bearing_locus.png",
        "bearing_stiffness.png",
        "bearing_damping.png",
    ] {
        assert!(dir.join(png).exists(), "{png}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bearing_refuses_a_node_without_a_film_and_a_speed_at_rest() {
    for (args, says) in [
        (vec!["--node", "4", "--speed-rpm", "3000"], "one of [0, 8]"),
        (vec!["--node", "0", "--speed-rpm", "0"], "--speed-rpm = 0"),
    ] {
        let out = bin()
            .arg("bearing")
            .args(&args)
            .arg(example())
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(says), "{err}");
    }
}
