//! The critical speeds at the bearings' own stiffness (`rotorsim critical-speeds` prints them):
//! against the Campbell diagram's 1X crossings of the same undamped rotor, another algorithm
//! (eigenvalues per speed, modes tracked by MAC, crossings by Brent), on bearings whose
//! stiffness rises with speed, so that each critical speed is a fixed point of K(Omega).

use super::support::rotors::example_rotor;
use rotorsim::fe::bearing::BearingLaw;
use rotorsim::fe::{Coefficients, FeRotor, Whirl};
use rotorsim::linear::{campbell, critical_speed_map, CampbellOptions, MapOptions, Spectrum};
use rotorsim::units::rpm_to_rad_s;

#[test]
fn critical_speeds_at_speed_dependent_bearings_are_the_campbell_1x_crossings() {
    let mut rotor = example_rotor("two-disk.toml");
    rotor.motor = None;
    for b in &mut rotor.bearings {
        let k = |rpm: f64| Coefficients {
            kxx: 1e6 * (1.0 + 2.0 * rpm / 10_000.0),
            kyy: 1e6 * (1.0 + 2.0 * rpm / 10_000.0),
            ..Coefficients::default()
        };
        b.law = BearingLaw::Table {
            speeds_rad_s: vec![0.0, rpm_to_rad_s(10_000.0)],
            coefficients: vec![k(0.0), k(10_000.0)],
        };
    }
    let fe = FeRotor::new(rotor);
    let map = critical_speed_map(&fe, &MapOptions::default()).expect("map");
    let own = &map.at_bearing_stiffness;
    assert_eq!(own.len(), 4);
    let mut opts = CampbellOptions::up_to(rpm_to_rad_s(4000.0), 80);
    opts.spectrum = Spectrum::All;
    opts.harmonics = vec![1];
    let c = campbell(&fe, &opts).expect("campbell");
    let lateral: Vec<_> = c
        .critical_speeds
        .iter()
        .filter(|x| format!("{:?}", x.kind) == "Lateral")
        .collect();
    for p in own.iter().filter(|p| p.speed_rpm < 4000.0) {
        let nearest = lateral
            .iter()
            .map(|x| x.speed_rpm)
            .min_by(|a, b| (a - p.speed_rpm).abs().total_cmp(&(b - p.speed_rpm).abs()))
            .expect("a crossing");
        println!(
            "{:?} {:.6} rpm, Campbell 1X {nearest:.6} rpm",
            p.whirl, p.speed_rpm
        );
        assert!(
            (nearest - p.speed_rpm).abs() < 1e-6 * p.speed_rpm,
            "{} vs {nearest}",
            p.speed_rpm
        );
    }
    // The bearings stiffen with speed: each critical speed lies above the one at rest's
    // stiffness (1e6 N/m, a point of the map).
    let at_rest = &map.critical_speeds[8];
    assert!((map.stiffnesses_n_per_m[8] - 1e6).abs() < 1e-3);
    for (a, b) in own.iter().zip(at_rest) {
        assert!(
            a.speed_rpm > b.speed_rpm * 1.01,
            "{} vs {}",
            a.speed_rpm,
            b.speed_rpm
        );
    }
    assert!(own.iter().any(|p| p.whirl == Whirl::Forward));
}
