//! Steady-state analyses on the linear case, against closed forms.

use rotorsim::analysis::classify::{ContactPattern, ResponseKind};
use rotorsim::analysis::steady::{run_steady, SteadyOptions};
use rotorsim::case::{paper_case, Case};
use rotorsim::simulate::Whirl;

#[test]
fn linear_constant_speed_collapses_poincare_decays_at_zeta_omega_and_reads_1x() {
    let base = paper_case("fig5-lateral").expect("case");
    let opts = SteadyOptions {
        speed_rpm: 3000.0,
        // 400 revolutions (8 s): the free transient decays by exp(-zeta omega t) = 2.5e-11.
        discard_revs: 400.0,
        lyapunov: true,
        ..SteadyOptions::default()
    };
    let r = run_steady(&base, &opts, None).expect("runs");
    let case = Case::from_file(&base, "test").expect("valid");
    let p = &case.eom.params;

    // Poincare set: one point.
    assert!(
        r.poincare.len() >= 199,
        "{} section passes",
        r.poincare.len()
    );
    let (x0, y0) = (r.poincare[0].x_m, r.poincare[0].y_m);
    let spread = r
        .poincare
        .iter()
        .map(|q| (q.x_m - x0).hypot(q.y_m - y0))
        .fold(0.0, f64::max);
    assert!(spread < 1e-8 * x0.hypot(y0), "Poincare spread {spread:e}");
    assert_eq!(r.response, ResponseKind::Periodic { n: 1 });
    assert_eq!(r.whirl, Whirl::Forward);
    assert_eq!(r.contact_pattern, ContactPattern::NoContact);

    // Largest Lyapunov exponent: the slowest decay rate, -zeta omega_n = -C / (2 m).
    let decay = -p.lateral_damping_n_s_per_m / (2.0 * p.lateral_mass_kg());
    let l = r.lyapunov.as_ref().expect("exponent").exponent;
    assert!(
        (l - decay).abs() < 0.05 * decay.abs(),
        "exponent {l} vs {decay}"
    );

    // Spectrum: the peak at +1X with the closed-form amplitude.
    let w = rotorsim::units::rpm_to_rad_s(3000.0);
    let exact = p.unbalance_mass_kg * 0.15 * w * w
        / ((p.lateral_stiffness_n_per_m - p.lateral_mass_kg() * w * w).powi(2)
            + (p.lateral_damping_n_s_per_m * w).powi(2))
        .sqrt();
    let (f_peak, _) = r.spectrum.peak().expect("peak");
    let bin = r.spectrum.frequency_hz[1] - r.spectrum.frequency_hz[0];
    assert!(
        (f_peak - r.rotation_hz).abs() <= bin,
        "peak at {f_peak} Hz, 1X = {} Hz",
        r.rotation_hz
    );
    let one_x = r
        .orders
        .iter()
        .find(|o| (o.0 - 1.0).abs() < 1e-12)
        .expect("1X")
        .1;
    assert!(
        (one_x - exact).abs() < 1e-3 * exact,
        "1X amplitude {one_x:e} vs closed form {exact:e}"
    );
    let two_x = r
        .orders
        .iter()
        .find(|o| (o.0 - 2.0).abs() < 1e-12)
        .expect("2X")
        .1;
    assert!(two_x < 1e-3 * exact, "a linear rotor has no 2X: {two_x:e}");
}
