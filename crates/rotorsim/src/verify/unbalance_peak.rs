//! The unbalance response's peak and half-power points located on the exact response
//! (`linear::unbalance_response`, docs/linear-speed.md) against the Jeffcott rotor's closed
//! form, on two grids whose spacing does not divide the peak's speed.

use super::{builtin, case_of, CheckRow};
use crate::linear::{self, PaperLinear, UnbalanceOptions};
use crate::units::{rad_s_to_rpm, rpm_to_rad_s};

/// The closed form of the lateral Jeffcott rotor m x'' + c x' + k x = u W^2 cos(W t):
/// |Q|^2 = u^2 W^4 / ((k - m W^2)^2 + c^2 W^2) is largest at W^2 = 2 k^2 / (2 k m - c^2) and
/// is half that at the roots of (u^2 - L m^2) W^4 + L (2 k m - c^2) W^2 - L k^2 = 0 (L the half
/// peak): the peak's speed, its amplitude and the amplification factor W_peak / (W_2 - W_1).
fn closed_form(m: f64, k: f64, c: f64, u: f64) -> (f64, f64, f64) {
    let w_peak = (2.0 * k * k / (2.0 * k * m - c * c)).sqrt();
    let amp = |w: f64| u * w * w / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
    let level = 0.5 * amp(w_peak).powi(2);
    let (qa, qb, qc) = (
        u * u - level * m * m,
        level * (2.0 * k * m - c * c),
        -level * k * k,
    );
    let disc = (qb * qb - 4.0 * qa * qc).sqrt();
    let (r1, r2) = (
        ((-qb + disc) / (2.0 * qa)).sqrt(),
        ((-qb - disc) / (2.0 * qa)).sqrt(),
    );
    (w_peak, amp(w_peak), w_peak / (r1.max(r2) - r1.min(r2)))
}

/// Three rows on fig8-torsion-stiff's lateral motion (its torsion far above): the peak's
/// speed and amplitude, and the amplification factor, worst relative difference over a 25 rpm
/// and a 36.9 rpm grid (the grid's parabola was 7.7e-4 off in speed on such grids).
pub fn rows() -> Vec<CheckRow> {
    let case = case_of(&builtin("fig8-torsion-stiff"));
    let p = &case.eom.params;
    let (m, k, c) = (
        p.lateral_mass_kg(),
        p.lateral_stiffness_n_per_m,
        p.lateral_damping_n_s_per_m,
    );
    let u = p.unbalance_mass_kg * p.eccentricity_sq().sqrt();
    let (w_peak, amp_peak, af) = closed_form(m, k, c, u);
    let lin = PaperLinear::new(&case.eom);
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    let (mut speed, mut amplitude, mut factor) = (0.0_f64, 0.0_f64, 0.0_f64);
    for steps in [400, 271] {
        let mut opts = UnbalanceOptions::up_to(rpm_to_rad_s(10_000.0), steps, vec![0]);
        opts.operating_rad_s = Some((rpm_to_rad_s(3000.0), rpm_to_rad_s(3600.0)));
        let peak = linear::unbalance_response(&lin, &opts)
            .ok()
            .and_then(|r| r.probes.first().and_then(|pr| pr.peaks.first().cloned()));
        let Some(pk) = peak else {
            (speed, amplitude, factor) = (f64::NAN, f64::NAN, f64::NAN);
            break;
        };
        let worst = |acc: f64, e: f64| if e.is_nan() { f64::NAN } else { acc.max(e) };
        speed = worst(speed, rel(pk.speed_rpm, rad_s_to_rpm(w_peak)));
        amplitude = worst(amplitude, rel(pk.amplitude_m, amp_peak));
        factor = worst(
            factor,
            pk.amplification_factor.map_or(f64::NAN, |a| rel(a, af)),
        );
    }
    let against = "Jeffcott closed form: W_peak^2 = 2 k^2 / (2 k m - c^2), its half-power roots";
    vec![
        CheckRow::new(
            format!(
                "fig8-torsion-stiff unbalance response: peak speed ({:.4} rpm) on 25 and 36.9 rpm grids, relative",
                rad_s_to_rpm(w_peak)
            ),
            against,
            1e-10,
            speed,
        ),
        CheckRow::new(
            "fig8-torsion-stiff unbalance response: peak amplitude, relative",
            against,
            1e-10,
            amplitude,
        ),
        CheckRow::new(
            format!("fig8-torsion-stiff unbalance response: amplification factor ({af:.6}), relative"),
            against,
            1e-8,
            factor,
        ),
    ]
}
