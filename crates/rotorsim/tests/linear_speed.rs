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

/// 56 uncoupled isotropic stations (x, y; 112 DOFs, so that `Spectrum::Auto` tracks the
/// lowest modes by Arnoldi): station i of unit mass at omega_i = 10 (i + 1) rad/s with 1 %
/// damping, and a speed-proportional cross-coupled stiffness k_xy = -k_yx = a Omega at the
/// lowest and the highest station. Its forward whirl loses stability where a Omega = c
/// omega_i exactly (m z'' + c z' + (k - i a Omega) z = 0 with z = x + i y has the root
/// i omega_i there), so the highest station's onset is c_55 omega_55 / a_55.
struct Oscillators {
    cross_coupling: [(usize, f64); 2],
    /// Stations carrying an unbalance of 1e-4 kg m.
    unbalanced: Vec<usize>,
}

const STATIONS: usize = 56;
const ZETA: f64 = 0.01;

fn omega_i(i: usize) -> f64 {
    10.0 * (i + 1) as f64
}

impl linear::LinearRotor for Oscillators {
    fn dofs(&self) -> usize {
        2 * STATIONS
    }
    fn mass(&self) -> faer::Mat<f64> {
        faer::Mat::identity(2 * STATIONS, 2 * STATIONS)
    }
    fn gyroscopic(&self) -> faer::Mat<f64> {
        faer::Mat::zeros(2 * STATIONS, 2 * STATIONS)
    }
    fn stiffness(&self, omega_rad_s: f64) -> faer::Mat<f64> {
        let mut k = faer::Mat::from_fn(2 * STATIONS, 2 * STATIONS, |i, j| match i == j {
            true => omega_i(i / 2).powi(2),
            false => 0.0,
        });
        for &(s, a) in &self.cross_coupling {
            k[(2 * s, 2 * s + 1)] = a * omega_rad_s;
            k[(2 * s + 1, 2 * s)] = -a * omega_rad_s;
        }
        k
    }
    fn damping(&self, _omega_rad_s: f64) -> faer::Mat<f64> {
        faer::Mat::from_fn(2 * STATIONS, 2 * STATIONS, |i, j| match i == j {
            true => 2.0 * ZETA * omega_i(i / 2),
            false => 0.0,
        })
    }
    fn is_torsional(&self, _i: usize) -> bool {
        false
    }
    fn stations(&self) -> Vec<(usize, usize)> {
        (0..STATIONS).map(|s| (2 * s, 2 * s + 1)).collect()
    }
    fn whirl_pairs(&self) -> Vec<(usize, usize, f64)> {
        (0..STATIONS).map(|s| (2 * s, 2 * s + 1, 1.0)).collect()
    }
    fn unbalance_force(&self, omega_rad_s: f64) -> Vec<faer::c64> {
        let mut f = vec![faer::c64::new(0.0, 0.0); 2 * STATIONS];
        for &s in &self.unbalanced {
            f[2 * s] = faer::c64::new(1e-4 * omega_rad_s * omega_rad_s, 0.0);
            f[2 * s + 1] = faer::c64::new(0.0, -1e-4 * omega_rad_s * omega_rad_s);
        }
        f
    }
    fn station_positions_m(&self) -> Vec<f64> {
        (0..STATIONS).map(|s| s as f64).collect()
    }
}

#[test]
fn the_onset_comes_from_every_mode_when_a_high_one_goes_unstable_first() {
    let onset = |s: usize, speed: f64| 2.0 * ZETA * omega_i(s) * omega_i(s) / speed;
    // The highest station goes unstable at 500 rad/s, the lowest (among the tracked) at 800.
    let (high, low) = (STATIONS - 1, 0);
    let rotor = Oscillators {
        cross_coupling: [(low, onset(low, 800.0)), (high, onset(high, 500.0))],
        unbalanced: vec![],
    };
    let run = |every: bool, spectrum: Spectrum| {
        let mut opts = CampbellOptions::up_to(1000.0, 20);
        opts.spectrum = spectrum;
        opts.stability_over_every_mode = every;
        linear::campbell(&rotor, &opts).expect("campbell")
    };
    let auto = run(true, Spectrum::Auto);
    let dense = run(true, Spectrum::All);
    let blind = run(false, Spectrum::Auto);
    assert_eq!(
        auto.spectrum,
        Spectrum::Lowest(16),
        "Auto tracks the lowest modes here"
    );
    let (a, d) = (
        auto.onset_of_instability_rad_s.expect("an onset"),
        dense.onset_of_instability_rad_s.expect("an onset"),
    );
    eprintln!(
        "onset: auto {a:.12}, dense {d:.12}, closed form 500, spectrum only {:?}",
        blind.onset_of_instability_rad_s
    );
    // The onset is the root of max Re lambda = 1e-10 |lambda|_max (the neutral band), which
    // puts it 1e-8 above the closed form's Re lambda = 0 here.
    assert!((a - 500.0).abs() / 500.0 < 1e-7, "auto onset {a}");
    assert!((a - d).abs() / d < 1e-6, "auto {a} vs dense {d}");
    assert!(auto.stability_over_every_mode);
    // Over the tracked spectrum alone the check misses the high mode: the low one's onset.
    let b = blind.onset_of_instability_rad_s.expect("the low onset");
    assert!((b - 800.0).abs() / 800.0 < 1e-7, "spectrum-only onset {b}");
    // The least stable real part at each speed: the high station's forward root. Below its
    // onset it is negative, past it positive; its sign is what the tracked modes miss.
    let k = auto
        .speeds_rad_s
        .iter()
        .position(|&s| s > 600.0)
        .expect("a speed");
    assert!(auto.least_stable_real_part[k] > 0.0);
    assert!(blind.least_stable_real_part[k] < 0.0);
}

#[test]
fn a_peak_past_the_onset_of_instability_is_marked_and_has_no_amplification_factor() {
    // The highest station (560 rad/s) loses stability at 500 rad/s; unbalanced, it still
    // peaks near 560 rad/s (the steady solution exists, the rotor does not stay on it).
    // Station 10 (110 rad/s) peaks below the onset and keeps its AF, 1 / (2 zeta) to O(zeta).
    let high = STATIONS - 1;
    let a = 2.0 * ZETA * omega_i(high) * omega_i(high) / 500.0;
    let rotor = Oscillators {
        cross_coupling: [(high, a), (0, 0.0)],
        unbalanced: vec![10, high],
    };
    let mut opts = linear::UnbalanceOptions::up_to(700.0, 700, vec![10, high]);
    opts.operating_rad_s = Some((300.0, 400.0));
    let res = linear::unbalance_response(&rotor, &opts).expect("response");
    let onset = res
        .stability
        .as_ref()
        .and_then(|s| s.onset_of_instability_rad_s)
        .expect("an onset");
    assert!((onset - 500.0).abs() / 500.0 < 1e-7, "onset {onset}");
    assert!(res.onset_of_instability_rpm.is_some());
    let peaks: Vec<_> = res.probes.iter().map(|p| p.peaks.clone()).collect();
    for (p, list) in res.probes.iter().zip(&peaks) {
        eprintln!(
            "station {}: {:?}",
            p.station,
            list.iter()
                .map(|k| (k.speed_rpm, k.beyond_onset, k.amplification_factor))
                .collect::<Vec<_>>()
        );
    }
    let below = &peaks[0][0];
    assert!(!below.beyond_onset);
    let af = below.amplification_factor.expect("AF below the onset");
    assert!((af * 2.0 * ZETA - 1.0).abs() < 0.01, "AF {af}");
    assert!(below.separation_margin_percent.is_some());
    let past: Vec<_> = peaks[1]
        .iter()
        .filter(|k| rotorsim::units::rpm_to_rad_s(k.speed_rpm) > 540.0)
        .collect();
    assert_eq!(past.len(), 1, "the high station's own peak");
    assert!(past[0].beyond_onset);
    assert!(past[0].amplification_factor.is_none());
    assert!(past[0].separation_margin_percent.is_none());
    assert!(past[0].required_margin_percent.is_none());
    // Without the stability scan nothing is marked.
    opts.stability_speeds = 0;
    let blind = linear::unbalance_response(&rotor, &opts).expect("response");
    assert!(blind.stability.is_none());
    assert!(blind.probes[1].peaks.iter().all(|k| !k.beyond_onset));
}

#[test]
fn a_rotor_without_circulatory_forces_is_proved_stable_and_the_proof_agrees_with_the_solve() {
    use linear::StabilityBasis;
    // Symmetric bearings and shaft: K and C symmetric positive semi-definite, so the energy
    // argument covers every mode beyond the tracked ones, with no dense solve.
    let iso = rotor("two_disk_isotropic.toml");
    let tracked = campbell(&iso, Spectrum::Lowest(8), 10);
    assert!(
        tracked
            .stability_basis
            .iter()
            .all(|b| *b == StabilityBasis::Dissipative),
        "{:?}",
        tracked.stability_basis
    );
    assert!(tracked.onset_of_instability_rad_s.is_none() && !tracked.unstable_at_first_speed);
    // The dense solve of every mode agrees: nothing beyond the neutral band.
    let dense = campbell(&iso, Spectrum::All, 10);
    eprintln!(
        "isotropic: dense least stable {:?}",
        dense.least_stable_real_part
    );
    assert!(dense.onset_of_instability_rad_s.is_none());
    assert!(dense
        .stability_basis
        .iter()
        .all(|b| *b == StabilityBasis::EveryModeSolved));
    // A cross-coupled (skew) bearing stiffness is not covered: every mode is solved.
    let skew = rotor("stepped_hollow_anisotropic.toml");
    let solved = campbell(&skew, Spectrum::Lowest(8), 4);
    assert!(
        solved
            .stability_basis
            .iter()
            .all(|b| *b == StabilityBasis::EveryModeSolved),
        "{:?}",
        solved.stability_basis
    );
}
