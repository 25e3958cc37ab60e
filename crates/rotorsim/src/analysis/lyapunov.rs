//! The largest Lyapunov exponent by Benettin's method: a reference and a perturbed copy of the
//! system integrated together (through the same kind of events, each copy switching its own
//! contact), the separation renormalised at fixed intervals, and the exponent the mean
//! logarithmic growth rate.

use ode::{Direction, Event, Integrator, Method, OdeError, OdeSystem, Options, StepOutcome};
use std::sync::atomic::{AtomicBool, Ordering};

/// A system made of two copies of one system, state `[copy a | copy b]`.
pub trait Twin: OdeSystem {
    /// Length of one copy's state.
    fn copy_len(&self) -> usize;
    /// Weight of each component of a copy in the separation norm (0 leaves it out).
    fn separation_weights(&self) -> Vec<f64>;
    /// Reacts to a located event at state `y` (say, switching one copy's contact); returns
    /// whether the integrator must restart there. Also called, at the renormalisation time,
    /// for each switching function the renormalisation jumped across.
    fn on_event(&mut self, _event: &Event, _y: &[f64]) -> bool {
        false
    }
}

/// What an estimate says about the largest exponent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum LyapunovVerdict {
    /// Converged above the threshold: chaos.
    Positive,
    /// Converged below minus the threshold: a stable (periodic) response.
    Negative,
    /// Within the threshold of zero, or not converged (Benettin's running mean of a zero
    /// exponent decays like 1/t and never settles): quasi-periodic, or undecided.
    ConsistentWithZero,
}

impl LyapunovVerdict {
    /// In words.
    pub fn label(self) -> &'static str {
        match self {
            Self::Positive => "positive (chaotic)",
            Self::Negative => "negative (stable)",
            Self::ConsistentWithZero => "consistent with zero",
        }
    }
}

/// The verdict on a running estimate: converged when the estimate at the end differs from
/// the one at half the time by at most 20 % of itself, and then positive or negative when
/// beyond `threshold` (1 / time unit) of zero; consistent with zero otherwise.
pub fn verdict(history: &[(f64, f64)], threshold: f64) -> LyapunovVerdict {
    let (Some(&(_, end)), Some(&(_, half))) = (history.last(), history.get(history.len() / 2))
    else {
        return LyapunovVerdict::ConsistentWithZero;
    };
    let converged = end.is_finite() && (end - half).abs() <= 0.2 * end.abs();
    if converged && end > threshold {
        LyapunovVerdict::Positive
    } else if converged && end < -threshold {
        LyapunovVerdict::Negative
    } else {
        LyapunovVerdict::ConsistentWithZero
    }
}

/// The estimate and how it converged.
#[derive(Debug, Clone, serde::Serialize)]
pub struct LyapunovEstimate {
    /// Largest Lyapunov exponent (1 / time unit): the running estimate at the end.
    pub exponent: f64,
    /// What it says: see [`verdict`] (filled by the caller that knows the threshold).
    pub verdict: LyapunovVerdict,
    /// (time, running estimate) after each renormalisation.
    pub history: Vec<(f64, f64)>,
    /// Whether the interrupt flag ended the estimate early (its history is then partial).
    #[serde(skip)]
    pub interrupted: bool,
}

/// Benettin's method for `twin`, from reference state `y_a` perturbed along `direction` by
/// `d0` (in the weighted norm), renormalised every `interval` for `intervals` intervals.
/// `interrupt`, polled after every step, ends it early (`interrupted` set).
#[allow(clippy::too_many_arguments)]
pub fn largest_exponent<T: Twin>(
    twin: &mut T,
    t0: f64,
    y_a: &[f64],
    direction: &[f64],
    d0: f64,
    interval: f64,
    intervals: usize,
    method: Method,
    opts: Options,
    interrupt: Option<&AtomicBool>,
) -> Result<LyapunovEstimate, OdeError> {
    let raised = || interrupt.is_some_and(|f| f.load(Ordering::Relaxed));
    let mut interrupted = false;
    let n = twin.copy_len();
    let w = twin.separation_weights();
    let norm = |d: &[f64]| {
        d.iter()
            .zip(&w)
            .map(|(x, wi)| (x * wi).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let dir_norm = norm(direction).max(f64::MIN_POSITIVE);
    let mut y = vec![0.0; 2 * n];
    y[..n].copy_from_slice(y_a);
    for i in 0..n {
        y[n + i] = y_a[i] + d0 * direction[i] / dir_norm;
    }
    let mut integ = Integrator::new(&*twin, method, opts, t0, &y)?;
    let (mut sum, mut history) = (0.0, Vec::with_capacity(intervals));
    let mut sep = vec![0.0; n];
    let (mut g_before, mut g_after) =
        (vec![0.0; twin.event_count()], vec![0.0; twin.event_count()]);
    'intervals: for k in 1..=intervals {
        let t_stop = t0 + k as f64 * interval;
        loop {
            if raised() {
                interrupted = true;
                break 'intervals;
            }
            match integ.step(&*twin, t_stop)? {
                StepOutcome::Event(e) => {
                    y.copy_from_slice(integ.y());
                    if twin.on_event(&e, &y) {
                        integ.restart(&*twin, e.t, &y);
                    }
                }
                StepOutcome::Step { .. } => {}
                StepOutcome::Stopped { .. } => break,
            }
        }
        y.copy_from_slice(integ.y());
        for i in 0..n {
            sep[i] = y[n + i] - y[i];
        }
        let d = norm(&sep);
        if !(d.is_finite() && d > 0.0) {
            break;
        }
        sum += (d / d0).ln();
        twin.switching(t_stop, &y, &mut g_before);
        for i in 0..n {
            y[n + i] = y[i] + sep[i] * d0 / d;
        }
        // The renormalisation moves the perturbed copy without integrating it there: a
        // switching function it jumped across is reported as an event at the jump, so the
        // copy re-derives its mode (its contact, say) from the new state.
        twin.switching(t_stop, &y, &mut g_after);
        for (index, (&ga, &gb)) in g_before.iter().zip(&g_after).enumerate() {
            let direction = if ga < 0.0 && gb >= 0.0 {
                Direction::Rising
            } else if ga > 0.0 && gb <= 0.0 {
                Direction::Falling
            } else {
                continue;
            };
            let event = Event {
                t: t_stop,
                index,
                direction,
            };
            twin.on_event(&event, &y);
        }
        integ.restart(&*twin, t_stop, &y);
        history.push((t_stop, sum / (t_stop - t0)));
    }
    let exponent = history.last().map_or(f64::NAN, |h| h.1);
    Ok(LyapunovEstimate {
        exponent,
        verdict: verdict(&history, 0.0),
        history,
        interrupted,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two copies of the Lorenz system (sigma 10, rho 28, beta 8/3).
    struct LorenzTwin;

    impl OdeSystem for LorenzTwin {
        fn dimension(&self) -> usize {
            6
        }
        fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
            for c in 0..2 {
                let (x, yy, z) = (y[3 * c], y[3 * c + 1], y[3 * c + 2]);
                d[3 * c] = 10.0 * (yy - x);
                d[3 * c + 1] = x * (28.0 - z) - yy;
                d[3 * c + 2] = x * yy - 8.0 / 3.0 * z;
            }
        }
    }

    impl Twin for LorenzTwin {
        fn copy_len(&self) -> usize {
            3
        }
        fn separation_weights(&self) -> Vec<f64> {
            vec![1.0; 3]
        }
    }

    /// Two copies of u' = u, each with a mode that must follow the sign of u (as a contact
    /// follows R - clearance); `rhs` records any evaluation with a stale mode.
    struct SignTwin {
        above: [bool; 2],
        stale: std::cell::Cell<bool>,
    }

    impl OdeSystem for SignTwin {
        fn dimension(&self) -> usize {
            2
        }
        fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
            for c in 0..2 {
                if self.above[c] != (y[c] > 0.0) {
                    self.stale.set(true);
                }
                d[c] = y[c];
            }
        }
        fn event_count(&self) -> usize {
            2
        }
        fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
            g.copy_from_slice(&y[..2]);
        }
    }

    impl Twin for SignTwin {
        fn copy_len(&self) -> usize {
            1
        }
        fn separation_weights(&self) -> Vec<f64> {
            vec![1.0]
        }
        fn on_event(&mut self, event: &Event, _y: &[f64]) -> bool {
            self.above[event.index] = event.direction == ode::Direction::Rising;
            true
        }
    }

    #[test]
    fn renormalisation_rederives_the_perturbed_copys_mode() {
        // a = e^t, b starts at -1 (mode below) and grows to -e; renormalised to distance 2
        // from a at t = 1 it lands at e - 2 > 0, across its switching function.
        let mut twin = SignTwin {
            above: [true, false],
            stale: std::cell::Cell::new(false),
        };
        let est = largest_exponent(
            &mut twin,
            0.0,
            &[1.0],
            &[-1.0],
            2.0,
            1.0,
            3,
            Method::Dop853,
            Options::default(),
            None,
        )
        .expect("runs");
        assert!(
            (est.exponent - 1.0).abs() < 1e-6,
            "exponent {}",
            est.exponent
        );
        assert!(
            !twin.stale.get(),
            "copy b kept its mode across the renormalisation"
        );
        assert_eq!(twin.above, [true, true]);
    }

    #[test]
    fn an_estimate_decaying_like_one_over_t_is_consistent_with_zero() {
        let decaying: Vec<(f64, f64)> = (1..=200).map(|k| (k as f64, 30.0 / k as f64)).collect();
        assert_eq!(verdict(&decaying, 0.1), LyapunovVerdict::ConsistentWithZero);
        let chaotic: Vec<(f64, f64)> = (1..=200)
            .map(|k| (k as f64, 2.0 + 1.0 / k as f64))
            .collect();
        assert_eq!(verdict(&chaotic, 0.1), LyapunovVerdict::Positive);
        let stable: Vec<(f64, f64)> = (1..=200).map(|k| (k as f64, -3.0)).collect();
        assert_eq!(verdict(&stable, 0.1), LyapunovVerdict::Negative);
    }

    #[test]
    fn a_raised_interrupt_flag_ends_the_renormalisation_loop_at_once() {
        // 10^6 intervals of Lorenz would take minutes; the flag must end it at the first poll.
        let flag = AtomicBool::new(true);
        let started = std::time::Instant::now();
        let est = largest_exponent(
            &mut LorenzTwin,
            0.0,
            &[1.0, 1.0, 1.0],
            &[1.0, 0.0, 0.0],
            1e-8,
            0.5,
            1_000_000,
            Method::Dop853,
            Options::default(),
            Some(&flag),
        )
        .expect("runs");
        assert!(est.interrupted, "the estimate ran to its end");
        assert!(est.history.is_empty(), "{} intervals", est.history.len());
        assert!(started.elapsed() < std::time::Duration::from_secs(1));
    }

    #[test]
    fn lorenz_exponent_is_the_published_0_906() {
        // Start on the attractor (after a transient from (1, 1, 1)).
        let mut y = [1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
        let mut integ =
            Integrator::new(&LorenzTwin, Method::Dop853, Options::default(), 0.0, &y).expect("ok");
        while !matches!(
            integ.step(&LorenzTwin, 50.0).expect("step"),
            StepOutcome::Stopped { .. }
        ) {}
        y.copy_from_slice(integ.y());
        let opts = Options {
            rtol: 1e-10,
            ..Options::default()
        };
        let est = largest_exponent(
            &mut LorenzTwin,
            0.0,
            &y[..3],
            &[1.0, 0.0, 0.0],
            1e-8,
            0.5,
            2000,
            Method::Dop853,
            opts,
            None,
        )
        .expect("runs");
        assert!(
            (est.exponent - 0.906).abs() < 0.05 * 0.906,
            "exponent {}",
            est.exponent
        );
    }
}
