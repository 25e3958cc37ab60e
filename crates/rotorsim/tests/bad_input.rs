//! Broken case files and overrides, each with the message it must produce.

use rotorsim::case::{apply_overrides, parse_case_text, Case, CaseFile};

/// Parses, applies overrides and validates; returns the error text.
fn error_of(text: Option<&str>, sets: &[&str]) -> String {
    let file = match text {
        Some(t) => match parse_case_text(t, "bad.toml") {
            Ok(f) => f,
            Err(e) => return e.to_string(),
        },
        None => CaseFile::default(),
    };
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let file = match apply_overrides(&file, &sets, "bad.toml") {
        Ok(f) => f,
        Err(e) => return e.to_string(),
    };
    match Case::from_file(&file, "bad.toml") {
        Ok(_) => "accepted".into(),
        Err(e) => e.to_string(),
    }
}

#[test]
fn broken_case_files_name_the_field_value_and_allowed_range() {
    let table: &[(&str, &[&str])] = &[
        ("", &["bad.toml", "empty"]),
        (
            "name = \"a\"\n[rotor]\ndisk_mass_kg = -1.0",
            &["rotor.disk_mass_kg", "-1", "> 0"],
        ),
        (
            "name = \"a\"\n[rotor]\ndisk_inertia_kg_m2 = 0.0",
            &["rotor.disk_inertia_kg_m2", "= 0", "> 0"],
        ),
        (
            "name = \"a\"\n[rotor]\nlateral_damping_ratio = 1.0",
            &["rotor.lateral_damping_ratio", "[0, 1)"],
        ),
        (
            "name = \"a\"\n[rotor]\ntorsional_stiffness_nm_per_rad = \"soft\"",
            &["bad.toml", "torsional_stiffness_nm_per_rad"],
        ),
        (
            "name = \"a\"\n[stator]\nclearance_m = 0.0",
            &["stator.clearance_m", "= 0", "> 0"],
        ),
        (
            "name = \"a\"\n[stator]\nfriction_coefficient = 3.0",
            &["stator.friction_coefficient", "= 3", "[0, 2]"],
        ),
        (
            "name = \"a\"\n[solver]\nrtol = 0.0",
            &["solver.rtol", "[0.00000000000001, 0.01]"],
        ),
        (
            "name = \"a\"\n[solver]\noutput_step_s = 30.0",
            &["solver.output_step_s", "must not exceed"],
        ),
        (
            "name = \"a\"\n[solver]\nmethod = \"euler\"",
            &["bad.toml", "euler", "dop853"],
        ),
        (
            "name = \"a\"\n[solver]\nmethod = \"rk4\"",
            &["solver.fixed_step_s", "rk4"],
        ),
        (
            "name = \"a\"\n[rotor]\ndisk_mas_kg = 1.0",
            &["bad.toml", "disk_mas_kg", "unknown field"],
        ),
        (
            "name = \"a\"\n[rotor]\ndisk_mass_kg = \"heavy\"",
            &["bad.toml", "disk_mass_kg"],
        ),
        ("name = \"a\"\nname = \"b\"", &["bad.toml", "duplicate"]),
        (
            "name = \"a\"\n[drive]\nprofile = \"constant-torque\"",
            &["drive.torque_nm", "constant-torque"],
        ),
        ("name = \"a/b\"", &["name", "letters"]),
        (
            "name = \"a\"\n[solver]\nend_time_s = nan",
            &["solver.end_time_s", "NaN", "> 0"],
        ),
        (
            "name = \"a\"\n[drive]\ntarget_speed_rpm = inf",
            &["drive.target_speed_rpm", "inf"],
        ),
    ];
    for (text, needles) in table {
        let msg = error_of(Some(text), &[]);
        for n in *needles {
            assert!(
                msg.contains(n),
                "case file {text:?}: message {msg:?} lacks {n:?}"
            );
        }
    }
}

#[test]
fn broken_overrides_name_the_key_and_value() {
    let table: &[(&[&str], &[&str])] = &[
        (&["solver.rtol"], &["--set solver.rtol", "key=value"]),
        (
            &["solver.rtol=-1"],
            &["solver.rtol", "-1", "[0.00000000000001, 0.01]"],
        ),
        (&["solver.rtoll=1e-9"], &["rtoll", "unknown field"]),
        (&["rotor.disk_mass_kg=abc"], &["disk_mass_kg"]),
        (&["name.x=1"], &["--set name.x=1", "not a table"]),
        (&["stator.clearance_m=0"], &["stator.clearance_m", "> 0"]),
        (&["=3"], &["--set =3", "empty"]),
    ];
    for (sets, needles) in table {
        let msg = error_of(None, sets);
        for n in *needles {
            assert!(
                msg.contains(n),
                "--set {sets:?}: message {msg:?} lacks {n:?}"
            );
        }
    }
}

#[test]
fn valid_overrides_take_effect() {
    let file = apply_overrides(
        &CaseFile::default(),
        &[
            "solver.rtol=1e-11".into(),
            "solver.method=dopri5".into(),
            "bearing.cross_coupling=true".into(),
        ],
        "default",
    )
    .expect("valid");
    let case = Case::from_file(&file, "default").expect("valid");
    assert!((case.solver.rtol - 1e-11).abs() < 1e-25);
    assert_eq!(case.solver.method, ode::Method::Dopri5);
    assert!(case.eom.params.cross_coupling.is_some());
}
