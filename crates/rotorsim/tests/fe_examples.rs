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
