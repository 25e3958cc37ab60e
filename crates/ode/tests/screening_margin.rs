//! The deferred dense output's screening margin (`Integrator::set_next_output_time`): a step
//! whose switching function pokes above zero at one sample of the dense output, while the
//! cheap screening interpolant at that sample stays below zero, must still be searched. Only
//! the margin (the bound by which the screening samples may differ from the dense output)
//! sends such a step to the search; without it the pair of sign changes is lost.
//!
//! The problem: two undamped modes, x = cos(w u) + a cos(3 w u) with u = t - t_p, a = -0.05.
//! At its maxima (u = 0, every period) the sixth derivative of x, -w^6 (1 + 729 a), is
//! positive, so the screening quintic through
//! the ends of this step and the one before undershoots the peak (its error is
//! x^(6)/720 times a square); the level c sits just below the peak, by less than that
//! undershoot. With a fixed step of 1/24 period and t_p half a step, every peak falls on the
//! middle sample of a step. The crossings are compared with the closed form's roots.

use ode::{Direction, Event, Integrator, Method, OdeSystem, Options, StepOutcome};
use std::f64::consts::PI;

/// Second mode's amplitude relative to the first.
const A: f64 = -0.05;
/// Angular frequency of the first mode (rad/s): a 1 s period.
const W: f64 = 2.0 * PI;
/// The fixed step (s): 24 per period.
const H: f64 = 1.0 / 24.0;
/// Time of the first peak (s): the middle of the first step.
const T_PEAK: f64 = 0.5 * H;
/// How far the level sits below the peak value 1 + a.
const DEPTH: f64 = 5e-7;

/// x1'' = -w^2 x1, x2'' = -9 w^2 x2; switching function x1 + x2 - c, with the search for
/// hidden pairs off, so that the search finds a pair only where a dense sample shows it.
struct TwoModes {
    level: f64,
}

impl OdeSystem for TwoModes {
    fn dimension(&self) -> usize {
        4
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = -W * W * y[0];
        d[2] = y[3];
        d[3] = -9.0 * W * W * y[2];
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] + y[2] - self.level;
    }
    fn search_hidden_crossings(&self, _index: usize) -> bool {
        false
    }
}

/// The closed form's x(t) - c.
fn closed_form_g(t: f64) -> f64 {
    let u = t - T_PEAK;
    (W * u).cos() + A * (3.0 * W * u).cos() - (1.0 + A - DEPTH)
}

/// Half the width of the excursion above the level: the root of the closed form's
/// x(t_p + u) = c in (0, period / 4), by bisection (x falls monotonically there).
fn half_width_s() -> f64 {
    let (mut lo, mut hi) = (0.0, 0.25);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if closed_form_g(T_PEAK + mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn events(deferred: bool) -> (Vec<Event>, ode::Stats) {
    let sys = TwoModes {
        level: 1.0 + A - DEPTH,
    };
    let opts = Options {
        fixed_step: Some(H),
        ..Options::default()
    };
    let phase = -W * T_PEAK;
    let y0 = [
        phase.cos(),
        -W * phase.sin(),
        A * (3.0 * phase).cos(),
        -3.0 * W * A * (3.0 * phase).sin(),
    ];
    let mut integ = Integrator::new(&sys, Method::Dop853, opts, 0.0, &y0).expect("valid");
    if deferred {
        integ.set_next_output_time(f64::INFINITY);
    }
    let mut found = Vec::new();
    loop {
        match integ.step(&sys, 4.0).expect("step") {
            StepOutcome::Event(e) => found.push(e),
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    (found, integ.stats())
}

/// Every peak's pair of crossings, at the closed form's times (to 1% of the excursion's half
/// width, where the closed form's x - c is within 2% of the depth from zero), with the dense output
/// deferred (the screening decides which steps form it) as with it formed on every step.
/// Seen red with the screening margin set to zero (`SCREEN_SAFETY` 0 in
/// crates/ode/src/integrator.rs): the deferred run then skips the peaks' steps and finds only
/// the first peak's pair (the first step is always searched).
#[test]
fn screening_margin_keeps_a_crossing_pair_the_cheap_interpolant_misses() {
    let half = half_width_s();
    // The excursion is far narrower than the sample spacing: only the middle sample sees it.
    assert!(half < 0.01 * H, "half width {half}");
    let peaks: Vec<f64> = (0..4).map(|k| T_PEAK + k as f64).collect();
    for deferred in [false, true] {
        let (found, stats) = events(deferred);
        assert_eq!(
            found.len(),
            2 * peaks.len(),
            "deferred {deferred}: {found:?}, dense output formed in {} of {} steps",
            stats.dense_formed,
            stats.accepted
        );
        for (pair, &tp) in found.chunks(2).zip(&peaks) {
            let expected = [
                (tp - half, Direction::Rising),
                (tp + half, Direction::Falling),
            ];
            for (e, (t, dir)) in pair.iter().zip(expected) {
                assert_eq!(e.direction, dir, "deferred {deferred}: {e:?}");
                // The level is so close to the peak that its crossing is ill-conditioned: the
                // integration's 5e-9 error of x moves it by up to 1.2e-6 s (1% of the half width).
                assert!(
                    (e.t - t).abs() < 2.5e-6 && closed_form_g(e.t).abs() < 1e-8,
                    "deferred {deferred}: crossing at {} against the closed form's {t} ({:e} s, \
                     x - c there {:e})",
                    e.t,
                    e.t - t,
                    closed_form_g(e.t)
                );
            }
        }
        if deferred {
            // The screening still skips most steps: the check is not an eager run in disguise.
            assert!(
                2 * stats.dense_formed < stats.accepted,
                "dense output formed in {} of {} steps",
                stats.dense_formed,
                stats.accepted
            );
        }
    }
}
