//! Finite-element case files that must be refused, each with a message naming the field.

use rotorsim::case::{apply_fe_overrides, parse_fe_case_text, FeCase};

const BASE: &str = r#"
name = "t"
model = "finite-element"
[[material]]
name = "steel"
density_kg_m3 = 7810.0
youngs_modulus_pa = 2.11e11
shear_modulus_pa = 8.12e10
[[shaft]]
length_m = 1.0
outer_diameter_m = 0.05
material = "steel"
elements = 4
[[disk]]
node = 2
mass_kg = 10.0
polar_inertia_kg_m2 = 0.1
diametral_inertia_kg_m2 = 0.05
[[bearing]]
node = 0
kxx_n_per_m = 1e6
kyy_n_per_m = 1e6
"#;

fn refused(sets: &[&str]) -> String {
    let cf = parse_fe_case_text(BASE, "t.toml").expect("base parses");
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match apply_fe_overrides(&cf, &sets, "t.toml").and_then(|cf| FeCase::from_file(&cf, "t.toml")) {
        Ok(_) => panic!("{sets:?} accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn the_base_case_is_valid() {
    let cf = parse_fe_case_text(BASE, "t.toml").expect("parses");
    assert!(FeCase::from_file(&cf, "t.toml").is_ok());
}

#[test]
fn bad_finite_element_fields_are_refused_with_their_names() {
    let cases: [(&[&str], &str); 9] = [
        (
            &["disk[0].node=9"],
            "`disk[0].node` = 9: must be a node of the shaft: 0 to 4",
        ),
        (
            &["shaft[0].outer_diameter_m=0.0"],
            "`shaft[0].outer_diameter_m` = 0",
        ),
        (
            &["shaft[0].inner_diameter_m=0.05"],
            "must be less than outer_diameter_m",
        ),
        (
            &["shaft[0].material=\"brass\""],
            "must name a [[material]]: one of steel",
        ),
        (
            &["bearing[0].speed_rpm=[0.0, 2000.0, 1000.0]"],
            "must be strictly increasing",
        ),
        (
            &[
                "bearing[0].speed_rpm=[0.0, 1000.0]",
                "bearing[0].kxx_n_per_m=[1e6]",
            ],
            "one value per speed_rpm entry",
        ),
        (&["disk[0].width_m=0.05"], "not both"),
        (&["shaft[0].elements=0"], "`shaft[0].elements` = 0"),
        (&["material[0].shear_modulus_pa=2e11"], "Poisson"),
    ];
    for (sets, expected) in cases {
        let msg = refused(sets);
        assert!(msg.starts_with("t.toml"), "{msg}");
        assert!(msg.contains(expected), "{sets:?}: {msg}");
    }
}

#[test]
fn an_index_past_the_end_is_refused_with_the_number_of_entries() {
    let msg = refused(&["disk[3].mass_kg=1.0"]);
    assert!(msg.contains("`disk` has 1 entries"), "{msg}");
}
