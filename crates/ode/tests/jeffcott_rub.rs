//! Agreement between methods on a damped Jeffcott rotor with a stiff rub contact.

mod harness;

use harness::jeffcott::{run, Jeffcott};
use ode::{AbsTol, Method, Options};

#[test]
fn methods_agree_on_jeffcott_rotor_with_stiff_contact() {
    let opts = Options {
        rtol: 1e-10,
        atol: AbsTol::Scalar(1e-15),
        ..Options::default()
    };
    let t_end = 2.0;
    let mut sys = Jeffcott::benchmark();
    let reference = run(&mut sys, Method::Dop853, opts.clone(), t_end, 1e-3).expect("dop853");
    assert!(
        reference.onsets.len() > 5,
        "the kick must cause impacts: {:?}",
        reference.onsets
    );
    let r_max = reference.radius_on_grid.iter().copied().fold(0.0, f64::max);
    for method in [Method::Dopri5, Method::AdamsPece] {
        let other = run(&mut sys, method, opts.clone(), t_end, 1e-3).expect("run");
        assert_eq!(
            other.onsets.len(),
            reference.onsets.len(),
            "{method:?}: contact count"
        );
        for (a, b) in other.onsets.iter().zip(&reference.onsets) {
            assert!((a - b).abs() < 1e-7, "{method:?}: onset {a} vs {b}");
        }
        let worst = other
            .radius_on_grid
            .iter()
            .zip(&reference.radius_on_grid)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-5 * r_max,
            "{method:?}: radius differs by {worst:e} (R_max {r_max:e})"
        );
    }
    // Fixed-step RK4 at 2 microseconds as the independent reference.
    let rk4 = Options {
        fixed_step: Some(2e-6),
        ..opts
    };
    let other = run(&mut sys, Method::Rk4, rk4, t_end, 1e-3).expect("rk4");
    assert_eq!(
        other.onsets.len(),
        reference.onsets.len(),
        "rk4 contact count"
    );
    for (a, b) in other.onsets.iter().zip(&reference.onsets) {
        assert!((a - b).abs() < 1e-7, "rk4 onset {a} vs {b}");
    }
}
