//! Event location against exact event times, for every method.

mod harness;

use harness::all_methods;
use ode::{Direction, Integrator, Method, OdeSystem, Options, StepOutcome};

/// A ball falling under gravity g from height h0; event: height = 0.
struct Ball {
    g: f64,
}

impl OdeSystem for Ball {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = -self.g;
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0];
    }
}

#[test]
fn bouncing_ball_impact_times_are_exact() {
    let (g, h0, restitution) = (9.81, 2.0, 0.8);
    let ball = Ball { g };
    // Exact: first impact at sqrt(2 h0 / g), then flights of 2 v / g with v shrinking by e.
    let mut exact = vec![(2.0 * h0 / g).sqrt()];
    let mut v = (2.0 * g * h0).sqrt();
    for _ in 0..3 {
        v *= restitution;
        let last = exact[exact.len() - 1];
        exact.push(last + 2.0 * v / g);
    }
    for (method, opts) in all_methods(1e-10, 1e-12, 1e-3) {
        let mut integ = Integrator::new(&ball, method, opts, 0.0, &[h0, 0.0]).expect("ok");
        let mut found = Vec::new();
        while found.len() < exact.len() {
            match integ.step(&ball, 10.0).expect("step") {
                StepOutcome::Event(e) => {
                    assert_eq!(e.direction, Direction::Falling);
                    found.push(e.t);
                    let y = [0.0, -restitution * integ.y()[1]];
                    integ.restart(&ball, e.t, &y);
                }
                StepOutcome::Step { .. } => {}
                StepOutcome::Stopped { .. } => panic!("{method:?}: ran out of time"),
            }
        }
        for (f, x) in found.iter().zip(&exact) {
            assert!(
                (f - x).abs() < 1e-10,
                "{method:?}: impact at {f}, exact {x}"
            );
        }
    }
}

/// x'' = -w^2 x, plus a stiff spring kc for x > delta when `in_contact` (set by the caller).
struct PiecewiseLinear {
    omega: f64,
    omega_contact: f64,
    delta: f64,
    in_contact: bool,
}

impl OdeSystem for PiecewiseLinear {
    fn dimension(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = y[1];
        d[1] = -self.omega.powi(2) * y[0];
        if self.in_contact {
            d[1] -= self.omega_contact.powi(2) * (y[0] - self.delta);
        }
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] - self.delta;
    }
}

impl PiecewiseLinear {
    /// Exact onset and release times starting from x = 0 with velocity v0.
    fn exact_contact(&self, v0: f64) -> (f64, f64) {
        let w = self.omega;
        let onset = (self.delta * w / v0).asin() / w;
        let v_in = (v0 * v0 - (w * self.delta).powi(2)).sqrt();
        let big_w = (w * w + self.omega_contact.powi(2)).sqrt();
        let x_eq = self.omega_contact.powi(2) * self.delta / big_w.powi(2);
        // x - x_eq = C sin(W tau + phi) with C sin phi = delta - x_eq, C W cos phi = v_in.
        let phi = ((self.delta - x_eq) * big_w).atan2(v_in);
        (onset, onset + (std::f64::consts::PI - 2.0 * phi) / big_w)
    }
}

/// Runs until the first release; returns (onset, release, widest step seen before onset).
fn onset_and_release(
    sys: &mut PiecewiseLinear,
    method: Method,
    opts: Options,
    v0: f64,
) -> (f64, f64, f64) {
    sys.in_contact = false;
    let mut integ = Integrator::new(&*sys, method, opts, 0.0, &[0.0, v0]).expect("ok");
    let mut onset = None;
    let mut widest: f64 = 0.0;
    loop {
        match integ.step(&*sys, 10.0).expect("step") {
            StepOutcome::Event(e) => {
                let y = integ.y().to_vec();
                if onset.is_none() {
                    assert_eq!(e.direction, Direction::Rising);
                    onset = Some(e.t);
                    sys.in_contact = true;
                    integ.restart(&*sys, e.t, &y);
                } else {
                    assert_eq!(e.direction, Direction::Falling);
                    return (onset.unwrap_or(f64::NAN), e.t, widest);
                }
            }
            StepOutcome::Step { .. } => {
                if onset.is_none() {
                    let (a, b) = integ.window();
                    widest = widest.max(b - a);
                }
            }
            StepOutcome::Stopped { .. } => panic!("{method:?}: no release found"),
        }
    }
}

#[test]
fn piecewise_linear_contact_onset_and_release_are_exact() {
    let mut sys = PiecewiseLinear {
        omega: 1.0,
        omega_contact: 30.0,
        delta: 0.5,
        in_contact: false,
    };
    let v0 = 1.0;
    let (onset_x, release_x) = sys.exact_contact(v0);
    for (method, opts) in all_methods(1e-11, 1e-13, 1e-4) {
        let (onset, release, _) = onset_and_release(&mut sys, method, opts, v0);
        assert!(
            (onset - onset_x).abs() < 1e-10,
            "{method:?}: onset {onset} vs {onset_x}"
        );
        assert!(
            (release - release_x).abs() < 1e-10,
            "{method:?}: release {release} vs {release_x}"
        );
    }
}

#[test]
fn contact_shorter_than_one_unconstrained_step_is_found() {
    // Peak amplitude v0 / w just above the clearance: the free solution stays beyond it for
    // 2 acos(delta w / v0) / w, much less than the steps taken in free flight.
    let mut sys = PiecewiseLinear {
        omega: 1.0,
        omega_contact: 1.0e3,
        delta: 0.999_999,
        in_contact: false,
    };
    let v0 = 1.0;
    // The crossing is grazing: an error e in the state moves the event by e / slope.
    let slope = (v0 * v0 - (sys.omega * sys.delta).powi(2)).sqrt();
    let excursion = 2.0 * (sys.delta * sys.omega / v0).acos() / sys.omega;
    let (onset_x, release_x) = sys.exact_contact(v0);
    for method in [Method::Dop853, Method::Dopri5, Method::AdamsPece] {
        let rtol = 1e-10;
        let opts = Options {
            rtol,
            ..Options::default()
        };
        let (onset, release, widest) = onset_and_release(&mut sys, method, opts, v0);
        println!("{method:?}: widest free step {widest:.4} s, excursion {excursion:.4} s");
        assert!(
            widest > 3.0 * excursion,
            "{method:?}: test not meaningful, widest step {widest} vs excursion {excursion}"
        );
        assert!(
            (onset - onset_x).abs() < 10.0 * rtol / slope,
            "{method:?}: onset {onset} vs {onset_x}"
        );
        assert!(
            (release - release_x).abs() < 10.0 * rtol / slope,
            "{method:?}: release {release} vs {release_x}"
        );
    }
}

/// Two switching functions where the later must not hide the earlier in the same step.
struct TwoClocks;

impl OdeSystem for TwoClocks {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, _y: &[f64], d: &mut [f64]) {
        d[0] = 1.0;
    }
    fn event_count(&self) -> usize {
        2
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] - 0.7;
        g[1] = y[0] - 0.3;
    }
}

#[test]
fn events_in_one_step_come_in_time_order() {
    let opts = Options {
        initial_step: Some(5.0),
        ..Options::default()
    };
    let mut integ = Integrator::new(&TwoClocks, Method::Dop853, opts, 0.0, &[0.0]).expect("ok");
    let mut seen = Vec::new();
    loop {
        match integ.step(&TwoClocks, 2.0).expect("step") {
            StepOutcome::Event(e) => seen.push((e.index, e.t)),
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    assert_eq!(seen.len(), 2, "{seen:?}");
    assert_eq!(seen[0].0, 1);
    assert!(
        (seen[0].1 - 0.3).abs() < 1e-12 && (seen[1].1 - 0.7).abs() < 1e-12,
        "{seen:?}"
    );
}
