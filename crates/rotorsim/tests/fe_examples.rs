//! The example finite-element rotors: the paper's rotor as an FE case against the 4-DOF
//! model's omega_L and omega_T, and every example loads, validates and has modes.

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::{self, FeRotor, ModeKind};
use std::path::PathBuf;

fn example(name: &str) -> FeRotor {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/rotors")
        .join(name);
    let AnyCaseFile::FiniteElement(cf) = load_any_case_file(&path).expect("case") else {
        panic!("{name} is not a finite-element case");
    };
    FeRotor::new(FeCase::from_file(&cf, name).expect("valid").rotor)
}

#[test]
fn jeffcott_fe_lowest_frequencies_equal_the_four_dof_omega_l_and_omega_t() {
    let r = example("jeffcott-fe.toml");
    let res = fe::modes(&r, 0.0).expect("modes");
    let first = |kind| {
        res.modes
            .iter()
            .find(|m| m.kind == kind)
            .expect("a mode")
            .natural_frequency_rad_s
    };
    // The 4-DOF model's frequencies (CONVENTIONS.md), from Table 1.
    let (k, mass, k_t, j_m, j_d, m_u, e): (f64, f64, f64, f64, f64, f64, f64) =
        (5e5, 16.47 + 1e-4, 25e3, 0.36, 0.1861, 1e-4, 0.15);
    let j_d_prime = j_d + m_u * e * e;
    let j_red = j_m * j_d_prime / (j_m + j_d_prime);
    let (omega_l, omega_t) = ((k / mass).sqrt(), (k_t / j_red).sqrt());
    let (fl, ft) = (first(ModeKind::Lateral), first(ModeKind::Torsional));
    let (dl, dt) = (fl / omega_l - 1.0, ft / omega_t - 1.0);
    eprintln!("lateral {fl:.6} vs omega_L {omega_l:.6} ({dl:.2e}); torsional {ft:.6} vs omega_T {omega_t:.6} ({dt:.2e})");
    assert!(dl.abs() < 1e-3 && dt.abs() < 1e-3);
    // The shaft's own mass lowers both, a little: they are not above the 4-DOF values.
    assert!(dl < 0.0 && dt < 0.0);
}

#[test]
fn example_rotors_load_and_have_modes() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/rotors");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).expect("examples") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "toml") {
            let name = path
                .file_name()
                .expect("name")
                .to_string_lossy()
                .to_string();
            let r = example(&name);
            let res = fe::modes(&r, 500.0).expect("modes");
            assert!(res.modes.len() > 4, "{name}");
            assert!(
                fe::static_deflection(&r).is_ok(),
                "{name} carries its weight"
            );
            count += 1;
        }
    }
    assert!(
        count >= 3,
        "jeffcott-fe, a two-disk and a compressor-like rotor"
    );
}

/// The fields serde expects in the table whose header is `header` (`""` for the top level),
/// read from its refusal of an unknown key put there.
fn expected_fields(template: &str, header: &str) -> Vec<String> {
    let probe = "zzz_not_a_field = 1";
    let text = match header {
        "" => template.replacen(
            "model = \"finite-element\"\n",
            &format!("model = \"finite-element\"\n{probe}\n"),
            1,
        ),
        // The header at a line's start (the comments name some tables too).
        h => template.replacen(&format!("\n{h}"), &format!("\n{h}\n{probe}"), 1),
    };
    let e = rotorsim::case::parse_fe_case_text(&text, "template")
        .expect_err("the unknown key is refused")
        .to_string();
    let list = e
        .split_once("expected")
        .unwrap_or_else(|| panic!("{header}: {e}"))
        .1;
    list.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

#[test]
fn the_printed_finite_element_case_is_valid_and_names_every_field() {
    let template = rotorsim::case::default_fe_case_template();
    let cf = rotorsim::case::parse_fe_case_text(template, "template").expect("parses");
    let case = FeCase::from_file(&cf, "template").expect("a valid rotor");
    let mut run = rotorsim::case::FeRun::from_case(&case).expect("a valid start-up");
    run.model().expect("its model builds");
    assert!(
        run.settings.warnings.is_empty(),
        "{:?}",
        run.settings.warnings
    );
    // Every field of every table the template writes appears in it (set or commented out).
    let tables = [
        "",
        "[[material]]",
        "[[shaft]]",
        "[[disk]]",
        "[[bearing]]",
        "[motor]",
        "[[stator]]",
        "[[probe]]",
        "[drive]",
        "[solver]",
        "[stop]",
    ];
    let mut checked = 0;
    for h in tables {
        for field in expected_fields(template, h) {
            let written = [
                format!("{field} ="),
                format!(".{field}]"),
                format!("[{field}]"),
                format!("[[{field}]]"),
            ];
            assert!(
                written.iter().any(|w| template.contains(w.as_str())),
                "{h}: `{field}` is not in the template"
            );
            checked += 1;
        }
    }
    // point_mass and tam are commented out: their fields still appear.
    for field in [
        "point_mass",
        "tam",
        "lambda",
        "fluid_mass_kg",
        "zero_speed_band_rpm",
    ] {
        assert!(template.contains(field), "{field}");
    }
    assert!(checked > 60, "{checked} fields checked");
}

/// The 4-DOF case and the finite-element start-up share their stator, solver and stop rules
/// (case/shared_rules.rs). Where they had drifted the stricter rule applies; a value only the
/// looser old rule of a schema accepted is a deprecation warning, not an error, this release.
#[test]
fn shared_rules_apply_the_stricter_rule_and_deprecate_what_the_looser_accepted() {
    use rotorsim::case::{apply_fe_overrides, apply_overrides, paper_case, Case, FeRun};
    let four_dof = |set: &str| {
        let f = apply_overrides(
            &paper_case("fig9-torsion-stiff-rub").expect("built in"),
            &[set.to_string()],
            "test",
        )
        .expect("override");
        Case::from_file(&f, "test").map(|c| c.warnings)
    };
    let fe_template =
        rotorsim::case::parse_fe_case_text(rotorsim::case::default_fe_case_template(), "template")
            .expect("parses");
    let fe = |set: &str| {
        let f = apply_fe_overrides(&fe_template, &[set.to_string()], "test").expect("override");
        let case = FeCase::from_file(&f, "test").expect("a valid rotor");
        FeRun::from_case(&case).map(|r| r.settings.warnings)
    };
    let deprecated = |w: &[String], field: &str| {
        w.iter()
            .any(|m| m.starts_with("deprecated:") && m.contains(field))
    };
    // rtol: [1e-14, 1e-2]; the 4-DOF schema accepted (0, 0.1).
    let w = four_dof("solver.rtol=0.05").expect("accepted this release");
    assert!(deprecated(&w, "solver.rtol"), "{w:?}");
    assert!(four_dof("solver.rtol=0.2").is_err());
    assert!(!deprecated(
        &four_dof("solver.rtol=1e-3").expect("valid"),
        "rtol"
    ));
    assert!(
        fe("solver.rtol=0.05").is_err(),
        "the FE schema never accepted it"
    );
    // Friction coefficient: [0, 2]; the FE schema accepted any value >= 0.
    let w = fe("stator[0].friction_coefficient=3.0").expect("accepted this release");
    assert!(deprecated(&w, "stator[0].friction_coefficient"), "{w:?}");
    assert!(four_dof("stator.friction_coefficient=3.0").is_err());
    // Event samples: [1, 64]; the FE schema accepted any count >= 1.
    let w = fe("solver.event_samples=100").expect("accepted this release");
    assert!(deprecated(&w, "solver.event_samples"), "{w:?}");
    assert!(four_dof("solver.event_samples=100").is_err());
    assert!(fe("solver.event_samples=0").is_err());
    // Output step at most the end time; max steps >= 1; runaway multiple in (1, 1e6]: the FE
    // schema checked none of them.
    let w = fe("solver.output_step_s=30.0").expect("accepted this release");
    assert!(deprecated(&w, "solver.output_step_s"), "{w:?}");
    assert!(four_dof("solver.output_step_s=30.0").is_err());
    let w = fe("solver.max_steps=0").expect("accepted this release");
    assert!(deprecated(&w, "solver.max_steps"), "{w:?}");
    let w = fe("stop.runaway_clearance_multiple=0.5").expect("accepted this release");
    assert!(deprecated(&w, "stop.runaway_clearance_multiple"), "{w:?}");
    assert!(four_dof("stop.runaway_clearance_multiple=0.5").is_err());
    // A valid file has no deprecation.
    assert!(fe("solver.rtol=1e-8").expect("valid").is_empty());
}
