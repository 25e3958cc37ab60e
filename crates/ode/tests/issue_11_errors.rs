//! Issue 11: misuse of the grid, the dense output and the stop time returns an error.

use ode::{Integrator, Method, OdeSystem, Options, StepOutcome, UniformGrid};

/// y' = -y, event at y = 0.5 (t = ln 2).
struct Decay;

impl OdeSystem for Decay {
    fn dimension(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = -y[0];
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] - 0.5;
    }
}

fn integrator() -> Integrator {
    Integrator::new(&Decay, Method::Dop853, Options::default(), 0.0, &[1.0]).expect("starts")
}

#[test]
fn grid_with_zero_spacing_is_refused() {
    for dt in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = UniformGrid::new(0.0, dt, 1.0).expect_err("an endless or empty grid");
        assert!(e.to_string().contains("dt"), "{e}");
    }
    assert!(UniformGrid::new(0.0, 1e-3, f64::NAN).is_err());
    assert_eq!(
        UniformGrid::new(0.0, 0.25, 1.0)
            .map(|mut g| std::iter::from_fn(|| g.next_up_to(1.0)).count())
            .ok(),
        Some(5)
    );
}

#[test]
fn dense_output_outside_the_window_is_refused() {
    let mut integ = integrator();
    integ.step(&Decay, 10.0).expect("step");
    let (_, t1) = integ.window();
    let (t0, _) = integ.window();
    let mut y = [0.0];
    assert!(
        integ.dense(t1 + 1.0, &mut y).is_err(),
        "extrapolated: {}",
        y[0]
    );
    assert!(integ.dense(t0 - 1e-3, &mut y).is_err());
    integ
        .dense(0.5 * (t0 + t1), &mut y)
        .expect("inside the step");
    assert!((y[0] - (-0.5 * (t0 + t1)).exp()).abs() < 1e-6);
}

#[test]
fn stop_time_inside_the_open_step_is_refused() {
    let mut integ = integrator();
    // Step until the event leaves the step's window open.
    let ev = loop {
        if let StepOutcome::Event(e) = integ.step(&Decay, 10.0).expect("step") {
            break e;
        }
    };
    let (_, t1) = integ.window();
    assert!(t1 > ev.t);
    let t_stop = 0.5 * (ev.t + t1);
    let r = integ.step(&Decay, t_stop);
    assert!(
        r.is_err(),
        "t_stop {t_stop} inside the open step gave {r:?}"
    );
}

/// y' = -y, whose right-hand side is NaN at t = 0.05 only: with DOP853 at the fixed step 0.5
/// from t = 0, only the first extra dense-output stage (c = 0.1) samples that time, so the
/// step itself is finite and its interpolant is not.
struct NanInTheInterpolant;

impl OdeSystem for NanInTheInterpolant {
    fn dimension(&self) -> usize {
        1
    }
    // That stage's time, to the bit.
    #[allow(clippy::float_cmp)]
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        d[0] = if t == 0.1 * 0.5 { f64::NAN } else { -y[0] };
    }
}

/// A non-finite interpolant is an error at the step's start, not dense output with NaN in it
/// (seen passing the NaN through with the check on the coefficients left out).
#[test]
#[allow(clippy::float_cmp)] // the start time and state, exactly
fn a_non_finite_interpolant_stops_at_the_steps_start() {
    let opts = Options {
        fixed_step: Some(0.5),
        ..Options::default()
    };
    let mut integ =
        Integrator::new(&NanInTheInterpolant, Method::Dop853, opts, 0.0, &[1.0]).expect("starts");
    match integ.step(&NanInTheInterpolant, 2.0) {
        Err(ode::OdeError::NonFiniteState { time, state }) => {
            assert_eq!(time, 0.0);
            assert_eq!(state, vec![1.0]);
        }
        other => panic!("expected a non-finite state at t = 0, got {other:?}"),
    }
    assert_eq!(integ.t(), 0.0);
}
