//! Deferred dense output (`Integrator::set_next_output_time`): the steps that skip it must be
//! exactly the steps in which the search on the dense output would have found nothing, so a
//! run that announces no output finds the same events, to the bit, as one that forms the dense
//! output with every step, and takes the same steps.

mod harness;

use harness::jeffcott::Jeffcott;
use ode::{Direction, Event, Integrator, Method, OdeError, OdeSystem, Options, StepOutcome};

/// The Jeffcott rub problem with a second switching function, the radius rate x x' + y y'
/// (its roots are the extrema of the radius). Nearly circular whirl makes it the sum of two
/// large terms that almost cancel: the hardest function to screen on a cheap interpolant.
struct WithRadiusRate(Jeffcott);

impl OdeSystem for WithRadiusRate {
    fn dimension(&self) -> usize {
        4
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.0.rhs(t, y, d);
    }
    fn event_count(&self) -> usize {
        2
    }
    fn switching(&self, t: f64, y: &[f64], g: &mut [f64]) {
        self.0.switching(t, y, &mut g[..1]);
        g[1] = y[0] * y[2] + y[1] * y[3];
    }
}

struct Run {
    events: Vec<Event>,
    y: Vec<f64>,
    stats: ode::Stats,
}

/// 2 s of the kicked rub start, switching the contact at its events, with the dense output
/// deferred or formed with every step.
fn run(rtol: f64, deferred: bool) -> Run {
    let mut sys = WithRadiusRate(Jeffcott::benchmark());
    let opts = Options {
        rtol,
        atol: ode::AbsTol::Scalar(1e-14),
        ..Options::default()
    };
    let y0 = Jeffcott::kicked_start();
    let mut integ = Integrator::new(&sys, Method::Dop853, opts, 0.0, &y0).expect("valid");
    if deferred {
        integ.set_next_output_time(f64::INFINITY);
    }
    let mut events = Vec::new();
    loop {
        match integ.step(&sys, 2.0).expect("step") {
            StepOutcome::Event(e) => {
                events.push(e);
                if e.index == 0 {
                    sys.0.in_contact = e.direction == Direction::Rising;
                    let y = integ.y().to_vec();
                    integ.restart(&sys, e.t, &y);
                }
            }
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    Run {
        events,
        y: integ.y().to_vec(),
        stats: integ.stats(),
    }
}

#[test]
fn deferred_dense_output_finds_the_same_events_to_the_bit() {
    for rtol in [1e-5, 1e-7, 1e-9, 1e-11] {
        let eager = run(rtol, false);
        let lazy = run(rtol, true);
        let contacts = eager.events.iter().filter(|e| e.index == 0).count();
        assert!(
            contacts >= 10,
            "rtol {rtol}: only {contacts} contact events"
        );
        assert!(
            eager.events.len() > 100,
            "rtol {rtol}: {}",
            eager.events.len()
        );
        assert_eq!(lazy.events.len(), eager.events.len(), "rtol {rtol}");
        for (a, b) in lazy.events.iter().zip(&eager.events) {
            assert_eq!(
                (a.t.to_bits(), a.index, a.direction),
                (b.t.to_bits(), b.index, b.direction),
                "rtol {rtol}: deferred {a:?} against {b:?}"
            );
        }
        assert_eq!(lazy.y, eager.y, "rtol {rtol}");
        assert_eq!(lazy.stats.accepted, eager.stats.accepted, "rtol {rtol}");
        assert_eq!(eager.stats.dense_formed, eager.stats.accepted);
        // It pays once the steps are short against the whirl period: most of them hold no
        // event and skip the three extra stages (measured: 303 of 319 steps form it at rtol
        // 1e-5, 398 of 872 at 1e-9, 286 of 1436 at 1e-11).
        let pays = rtol > 1e-9 || 5 * lazy.stats.dense_formed < 3 * lazy.stats.accepted;
        assert!(
            pays && lazy.stats.dense_formed <= lazy.stats.accepted,
            "rtol {rtol}: dense output formed in {} of {} steps",
            lazy.stats.dense_formed,
            lazy.stats.accepted
        );
        assert_eq!(
            eager.stats.rhs_calls - lazy.stats.rhs_calls,
            3 * (eager.stats.dense_formed - lazy.stats.dense_formed)
        );
    }
}

#[test]
fn dense_output_of_a_deferred_step_is_refused_with_a_clear_error() {
    let sys = Jeffcott::benchmark();
    let y0 = Jeffcott::kicked_start();
    let mut integ =
        Integrator::new(&sys, Method::Dop853, Options::default(), 0.0, &y0).expect("valid");
    integ.set_next_output_time(f64::INFINITY);
    // Before the first contact: the steps without an event skip their dense output, and asking
    // for it there is refused.
    let mut out = [0.0; 4];
    let mut refused = 0;
    for _ in 0..200 {
        match integ.step(&sys, 2.0).expect("step") {
            StepOutcome::Step { .. } => {}
            other => panic!("no event expected this early, got {other:?}"),
        }
        let (t0, t1) = integ.window();
        match integ.dense(0.5 * (t0 + t1), &mut out) {
            Ok(()) => {}
            Err(e @ OdeError::DenseNotFormed { .. }) => {
                assert!(e.to_string().contains("no output was due"), "{e}");
                refused += 1;
            }
            Err(e) => panic!("unexpected {e}"),
        }
    }
    let stats = integ.stats();
    assert!(refused > 100, "only {refused} of 200 steps skipped");
    assert_eq!(refused, stats.accepted - stats.dense_formed);
    // Announcing an output inside the next step forms its dense output.
    let next = integ.window().1 + 1e-6;
    integ.set_next_output_time(next);
    integ.step(&sys, 2.0).expect("step");
    integ.dense(next, &mut out).expect("formed");
}

/// A damped oscillator (10 Hz) with switching functions that dip below zero for a moment:
/// g_j = (t - t_j)^2 - eps^2 has one pair of sign changes 2 eps apart at t_j, far narrower
/// than the sample spacing, so only the hidden-crossing search, started by a sample nearer
/// zero than both neighbours, finds it (exactly: at t_j - eps and t_j + eps). Nothing
/// restarts: the events are only reported.
struct NarrowDips {
    w: f64,
    dips: Vec<f64>,
    eps: f64,
}

impl OdeSystem for NarrowDips {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = -0.07 * self.w * y[1] - self.w * self.w * y[0];
    }
    fn event_count(&self) -> usize {
        self.dips.len() + 1
    }
    fn switching(&self, t: f64, y: &[f64], g: &mut [f64]) {
        for (g, t_j) in g.iter_mut().zip(&self.dips) {
            *g = (t - t_j).powi(2) - self.eps * self.eps;
        }
        // And one ordinary function of the state: the oscillator's zero crossings.
        g[self.dips.len()] = y[0];
    }
}

fn dip_events(rtol: f64, deferred: bool) -> (Vec<Event>, ode::Stats) {
    let sys = NarrowDips {
        w: 2.0 * std::f64::consts::PI * 10.0,
        // Irregularly placed in (0, 1) s, so they fall anywhere between samples.
        dips: (1..40).map(|j| (j as f64 * 0.618_034).fract()).collect(),
        eps: 1e-7,
    };
    let opts = Options {
        rtol,
        atol: ode::AbsTol::Scalar(1e-12),
        ..Options::default()
    };
    let mut integ = Integrator::new(&sys, Method::Dop853, opts, 0.0, &[1.0, 0.0]).expect("valid");
    if deferred {
        integ.set_next_output_time(f64::INFINITY);
    }
    let mut events = Vec::new();
    loop {
        match integ.step(&sys, 1.0).expect("step") {
            StepOutcome::Event(e) => events.push(e),
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    (events, integ.stats())
}

/// The screening must send every step with a hidden pair to the search: the same events, to
/// the bit, with the dense output deferred as with it formed on every step, and every dip's
/// pair among them (found on the dense output). Seen red with the screening's hidden-crossing
/// rule dropped (the deferred run loses the dips' pairs).
#[test]
fn deferred_dense_output_keeps_the_hidden_crossing_pairs() {
    for rtol in [1e-5, 1e-7, 1e-9] {
        let (eager, _) = dip_events(rtol, false);
        let (lazy, stats) = dip_events(rtol, true);
        let dips = 39;
        let pairs = eager.iter().filter(|e| e.index < dips).count();
        assert_eq!(pairs, 2 * dips, "rtol {rtol}: {pairs} dip events");
        assert!(
            stats.dense_formed < stats.accepted,
            "rtol {rtol}: the screening skipped no step ({} of {})",
            stats.dense_formed,
            stats.accepted
        );
        let key = |e: &Event| (e.t.to_bits(), e.index, e.direction);
        let a: Vec<_> = lazy.iter().map(key).collect();
        let b: Vec<_> = eager.iter().map(key).collect();
        assert_eq!(
            a.len(),
            b.len(),
            "rtol {rtol}: deferred {} events against {}",
            a.len(),
            b.len()
        );
        assert_eq!(a, b, "rtol {rtol}");
    }
}
