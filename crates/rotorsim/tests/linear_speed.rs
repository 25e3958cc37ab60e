//! The fast paths of the Campbell diagram against the dense full-order one: the lowest modes
//! by shift-invert Arnoldi (full order, the same eigenpairs) and the reduced modal basis (an
//! approximation, measured here on the 50-element rotor).

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::FeRotor;
use rotorsim::linear::{self, Campbell, CampbellOptions, Spectrum};
use std::path::PathBuf;

fn rotor(file: &str) -> FeRotor {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation/fe_rotors")
        .join(file);
    let AnyCaseFile::FiniteElement(cf) = load_any_case_file(&path).expect("case") else {
        panic!("{file} is not a finite-element case");
    };
    FeRotor::new(FeCase::from_file(&cf, file).expect("valid").rotor)
}

fn campbell(r: &FeRotor, spectrum: Spectrum, steps: usize) -> Campbell {
    let mut opts = CampbellOptions::up_to(10_000.0 * std::f64::consts::PI / 30.0, steps);
    opts.spectrum = spectrum;
    linear::campbell(r, &opts).expect("campbell")
}

/// Worst relative difference of each track's damped frequency over the speeds.
fn track_differences(a: &Campbell, b: &Campbell) -> Vec<f64> {
    a.tracks
        .iter()
        .zip(&b.tracks)
        .map(|(ta, tb)| {
            ta.points
                .iter()
                .zip(&tb.points)
                .map(|(p, q)| {
                    (p.damped_frequency_rad_s - q.damped_frequency_rad_s).abs()
                        / q.damped_frequency_rad_s.abs()
                })
                .fold(0.0, f64::max)
        })
        .collect()
}

fn critical_differences(a: &Campbell, b: &Campbell) -> f64 {
    assert_eq!(a.critical_speeds.len(), b.critical_speeds.len());
    a.critical_speeds
        .iter()
        .zip(&b.critical_speeds)
        .map(|(x, y)| {
            assert_eq!(
                (x.track, x.harmonic, x.whirl),
                (y.track, y.harmonic, y.whirl)
            );
            (x.speed_rad_s - y.speed_rad_s).abs() / y.speed_rad_s
        })
        .fold(0.0, f64::max)
}

/// Arnoldi on the anisotropic, cross-coupled rotor (80 DOFs, not axisymmetric) over a
/// Campbell diagram, and on the axisymmetric 50-element rotor (repeated x / y eigenvalues at
/// rest) at rest and at 10 000 rpm, gives the dense solver's modes and crossings.
#[test]
fn lowest_modes_by_arnoldi_equal_the_dense_solve() {
    let r = rotor("stepped_hollow_anisotropic.toml");
    let dense = campbell(&r, Spectrum::All, 10);
    let arnoldi = campbell(&r, Spectrum::Lowest(16), 10);
    assert_eq!(arnoldi.spectrum, Spectrum::Lowest(16));
    assert_eq!(arnoldi.dense_fallbacks, 0, "every speed by Arnoldi");
    let worst = track_differences(&arnoldi, &dense)
        .into_iter()
        .fold(0.0, f64::max);
    let crit = critical_differences(&arnoldi, &dense);
    eprintln!(
        "stepped rotor: Arnoldi vs dense, frequencies {worst:.1e}, critical speeds {crit:.1e}"
    );
    assert!(worst < 1e-8, "{worst:e}");
    assert!(crit < 1e-8, "{crit:e}");
    let r = rotor("fifty_elements.toml");
    for speed in [0.0, 10_000.0 * std::f64::consts::PI / 30.0] {
        let at = |spectrum| {
            let opts = CampbellOptions {
                speeds_rad_s: vec![speed],
                spectrum,
                ..CampbellOptions::up_to(1.0, 1)
            };
            linear::campbell(&r, &opts).expect("campbell")
        };
        let (dense, arnoldi) = (at(Spectrum::All), at(Spectrum::Lowest(16)));
        assert_eq!(arnoldi.dense_fallbacks, 0);
        let d = track_differences(&arnoldi, &dense);
        eprintln!("fifty elements at {speed} rad/s: Arnoldi vs dense {d:?}");
        assert!(d.iter().all(|&e| e < 1e-8), "{d:?}");
    }
}

/// The reduced basis of the 40 lowest undamped modes at rest (of 255 DOFs) against full
/// order on the 50-element rotor at 10 000 rpm: the lowest pair to 1e-6, every tracked mode
/// (8) to 5e-5, the critical speeds to 5e-5.
#[test]
fn modal_basis_of_40_modes_matches_full_order_on_the_fifty_element_rotor() {
    let r = rotor("fifty_elements.toml");
    let full = campbell(&r, Spectrum::Auto, 10);
    assert_eq!(full.spectrum, Spectrum::Lowest(16));
    assert_eq!(full.dense_fallbacks, 0);
    let reduced = campbell(&r, Spectrum::ModalBasis(40), 10);
    let d = track_differences(&reduced, &full);
    let crit = critical_differences(&reduced, &full);
    eprintln!("modal basis 40 vs full order: per track {d:?}, critical speeds {crit:.1e}");
    assert!(d[0] < 1e-6 && d[1] < 1e-6, "{d:?}");
    assert!(d.iter().all(|&e| e < 5e-5), "{d:?}");
    assert!(crit < 5e-5, "{crit:e}");
    // A smaller basis is measurably worse: the check can see a truncation error.
    let small = campbell(&r, Spectrum::ModalBasis(12), 10);
    let ds = track_differences(&small, &full);
    assert!(ds[0] > 1e-6, "{ds:?}");
}
