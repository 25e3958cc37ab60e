//! The reduced start-up model on bearings with cross-coupled stiffness, kxy = -kyx = 0.2 kxx
//! (docs/fe_transient.md, "Feedback of the dropped modes"): its steady orbit at a constant
//! prescribed speed against the linear unbalance response (itself matched to ROSS), at the
//! case files' default reduction (10 000 rad/s, static correction on), with the dropped
//! modes' feedback (residual_feedback.rs) and, as the mutant that must fail, without it.
//!
//! The same steady states solved in the frequency domain from the same matrices (the full
//! model, and the reduced one with every first-order term of the dropped modes' elimination,
//! by a dense complex solve outside rotorsim) gave 1.46e-5 (3000 rpm) and 3.11e-5 (6000 rpm)
//! for the constant bearing: the transient reproduces that elimination's error, so what
//! remains is the second-order truncation of the stiff dampers, not the integration.

use crate::support::rotors;
use crate::support::steady;
use rotorsim::fe::modes::{modes, ModeKind};
use rotorsim::fe::transient::Reduction;
use rotorsim::fe::{BearingLaw, FeRotor, RotorDescription};
use rotorsim::units::rpm_to_rad_s;
use steady::{steady_orbit_error, SteadyRun};

/// The same bearings given as a speed table whose cross-coupling grows with speed, as a
/// fluid film's does: kxy = -kyx = 0.2 kxx at 3000 rpm, linear in speed from 0 (two rows, at
/// 0 and 10 000 rpm).
fn speed_table_two_disk() -> RotorDescription {
    let mut rotor = rotors::damped_two_disk();
    for b in &mut rotor.bearings {
        if let BearingLaw::Constant(c) = b.law {
            let at = |rpm: f64| {
                let kxy = 0.2 * c.kxx * rpm / 3000.0;
                rotorsim::fe::Coefficients {
                    kxy,
                    kyx: -kxy,
                    ..c
                }
            };
            b.law = BearingLaw::Table {
                speeds_rad_s: vec![0.0, rpm_to_rad_s(10_000.0)],
                coefficients: vec![at(0.0), at(10_000.0)],
            };
        }
    }
    rotor
}

const DEFAULT: Reduction = Reduction::Modal {
    cutoff_rad_s: 10_000.0,
    static_correction: true,
    gyroscopic_correction: false,
};

/// The least damping ratio of the rotor's lateral modes below 1000 rad/s at `rpm` (the full
/// model's modes): the bearing modes the cross-coupling destabilises (the shaft's higher
/// bending modes carry almost no damping, 3e-7, at any speed).
fn least_damping_ratio(rotor: &RotorDescription, rpm: f64) -> f64 {
    modes(&FeRotor::new(rotor.clone()), rpm_to_rad_s(rpm))
        .expect("modes")
        .modes
        .iter()
        .filter(|m| m.kind == ModeKind::Lateral && m.natural_frequency_rad_s < 1000.0)
        .map(|m| m.damping_ratio)
        .fold(f64::INFINITY, f64::min)
}

/// The speed (rpm) between `lo` and `hi` where the least lateral damping ratio crosses
/// `zeta`, by bisection to 0.1 rpm (the ratio may rise or fall with speed).
fn speed_at_damping_ratio(rotor: &RotorDescription, zeta: f64, lo: f64, hi: f64) -> f64 {
    let above = |rpm: f64| least_damping_ratio(rotor, rpm) > zeta;
    let (mut lo, mut hi) = (lo, hi);
    let lo_above = above(lo);
    assert!(
        lo_above != above(hi),
        "no crossing of {zeta} in [{lo}, {hi}] rpm"
    );
    while hi - lo > 0.1 {
        let mid = 0.5 * (lo + hi);
        if above(mid) == lo_above {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// The worst orbit error at nodes 2, 4 and 8 over the last 0.2 s of `end_s`, with the
/// feedback and without it.
fn errors(rotor: &RotorDescription, rpm: f64, end_s: f64) -> (f64, f64) {
    let run = SteadyRun {
        rotor,
        rpm,
        nodes: &[2, 4, 8],
        end_time_s: end_s,
        window_s: 0.2,
    };
    let (with, _) = steady_orbit_error(&run, DEFAULT, |m| m);
    let (without, _) = steady_orbit_error(&run, DEFAULT, |m| m.without_residual_feedback());
    (with, without)
}

/// Constant cross-coupled bearings at 3000 rpm: within 1e-4 of the unbalance response
/// (measured 1.45e-5); without the feedback 1.1e-3 (the skew stiffness then moves only the
/// positions the probes see, not the kept modes).
///
/// On these bearings the least damping ratio rises with speed (0.058 at 3000 rpm, 0.068 at
/// 20 000), so the 0.02 point is taken on the same bearings with 3000 N s/m instead of
/// 5000 N s/m: there the ratio falls to 0.02 near 8000 rpm, with kxy = -kyx = 0.2 kxx still.
#[test]
fn cross_coupled_bearings_steady_orbit_with_the_default_reduction() {
    let rotor = rotors::cross_coupled_two_disk();
    let (with, without) = errors(&rotor, 3000.0, 2.0);
    println!("constant cross-coupling, 3000 rpm: {with:e} with the feedback, {without:e} without");
    assert!(with < 1e-4, "with the feedback {with:e}");
    assert!(
        without > 5e-4,
        "without the feedback only {without:e}: the check cannot fail"
    );

    let mut lighter = rotor;
    for b in &mut lighter.bearings {
        if let BearingLaw::Constant(c) = &mut b.law {
            c.cxx *= 0.6;
            c.cyy *= 0.6;
        }
    }
    let rpm_02 = speed_at_damping_ratio(&lighter, 0.02, 1000.0, 20_000.0);
    let (with, without) = errors(&lighter, rpm_02, 7.0);
    println!(
        "constant cross-coupling, 3000 N s/m, {rpm_02:.1} rpm (least damping ratio {:.4}): {with:e} with the feedback, {without:e} without",
        least_damping_ratio(&lighter, rpm_02)
    );
    assert!(with < 1e-4, "{rpm_02} rpm: with the feedback {with:e}");
    assert!(
        without > 5e-4,
        "{rpm_02} rpm: without the feedback only {without:e}"
    );
}

/// The cross-coupling given as a speed table, at 3000 rpm and at the speed where the least
/// lateral damping ratio has fallen to 0.02 (found on the full model's modes; the start
/// transient of that mode then decays as exp(-0.02 w t), so the run lasts 7 s).
#[test]
fn speed_table_cross_coupling_steady_orbit_with_the_default_reduction() {
    let rotor = speed_table_two_disk();
    let rpm_02 = speed_at_damping_ratio(&rotor, 0.02, 3000.0, 10_000.0);
    for (rpm, end_s) in [(3000.0, 2.0), (rpm_02, 7.0)] {
        let (with, without) = errors(&rotor, rpm, end_s);
        println!(
            "speed table, {rpm:.1} rpm (least damping ratio {:.4}): {with:e} with the feedback, {without:e} without",
            least_damping_ratio(&rotor, rpm)
        );
        assert!(with < 1e-4, "{rpm} rpm: with the feedback {with:e}");
        assert!(
            without > 5e-4,
            "{rpm} rpm: without the feedback only {without:e}"
        );
    }
}

/// The accuracy table of docs/fe_transient.md ("Feedback of the dropped modes"): the
/// constant cross-coupled rotor at 3000 rpm, every cutoff with and without the feedback, and
/// the full order; error, steps and wall time (`cargo test --release --test fe_cross_coupled
/// -- --ignored --nocapture table`, a few minutes).
#[test]
#[ignore]
fn cross_coupled_accuracy_table() {
    let rotor = rotors::cross_coupled_two_disk();
    let run = SteadyRun {
        rotor: &rotor,
        rpm: 3000.0,
        nodes: &[2, 4, 8],
        end_time_s: 2.0,
        window_s: 0.2,
    };
    let timed = |reduction: Reduction, feedback: bool| {
        let start = std::time::Instant::now();
        let coordinates = std::cell::Cell::new(0);
        let (e, steps) = steady_orbit_error(&run, reduction, |m| {
            coordinates.set(m.coordinates());
            if feedback {
                m
            } else {
                m.without_residual_feedback()
            }
        });
        let wall = start.elapsed().as_secs_f64();
        println!("  {} coordinates", coordinates.get());
        (e, steps, wall)
    };
    for cutoff in [3_000.0, 10_000.0, 30_000.0] {
        for feedback in [false, true] {
            let reduction = Reduction::Modal {
                cutoff_rad_s: cutoff,
                static_correction: true,
                gyroscopic_correction: false,
            };
            let (e, steps, wall) = timed(reduction, feedback);
            println!("cutoff {cutoff} feedback {feedback}: {e:e} ({steps} steps, {wall:.2} s)");
        }
    }
    let (e, steps, wall) = timed(Reduction::None, true);
    println!("full order: {e:e} ({steps} steps, {wall:.2} s)");
}
