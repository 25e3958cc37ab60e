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
