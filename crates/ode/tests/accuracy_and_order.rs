//! Accuracy against exact solutions and measured orders of convergence, for every method.

mod harness;

use harness::{
    all_methods, fixed, max_err, observed_order, run_to, Cosine, Exact, ExpSin, Harmonic,
};
use ode::{Integrator, Method, StepOutcome};

fn check_accuracy<P: Exact>(p: &P, name: &str) {
    for (method, opts) in all_methods(1e-10, 1e-12, 1e-3) {
        let (y, integ) = run_to(p, method, opts, &p.y0(), 10.0);
        let err = max_err(&y, &p.exact(10.0));
        // Tolerance proportionality: global error of a few hundred rtol over ~2 periods.
        assert!(
            err < 1e-8,
            "{name} {method:?}: error {err:e} at t = 10, stats {:?}",
            integ.stats()
        );
    }
}

#[test]
fn harmonic_oscillator_matches_cosine_at_t10() {
    check_accuracy(&Harmonic { omega: 1.0 }, "harmonic");
}

#[test]
fn time_dependent_rhs_integrates_to_sine_at_t10() {
    check_accuracy(&Cosine, "y' = cos t");
}

#[test]
fn nonlinear_time_dependent_rhs_matches_exp_sin() {
    check_accuracy(&ExpSin, "y' = y cos t");
}

/// Observed order from the worst global error over all step ends of fixed-step runs with n and
/// 2n steps over [0, 10] (the worst error, not the error at one time, which can pass near zero).
fn fixed_step_order<P: Exact>(p: &P, method: Method, n: usize) -> f64 {
    let t_end = 10.0;
    let err = |steps: usize| {
        let mut integ =
            Integrator::new(p, method, fixed(t_end / steps as f64), 0.0, &p.y0()).expect("ok");
        let mut worst: f64 = 0.0;
        loop {
            let out = integ.step(p, t_end).expect("step");
            worst = worst.max(max_err(integ.y(), &p.exact(integ.t())));
            if let StepOutcome::Stopped { .. } = out {
                break;
            }
        }
        worst
    };
    observed_order(err(n), err(2 * n))
}

#[test]
fn measured_orders_of_convergence() {
    // (method, expected order, steps over [0, 10]) chosen so that errors sit well above round-off.
    let cases = [
        (Method::Rk4, 4.0, 80),
        (Method::Dopri5, 5.0, 80),
        (Method::AdamsPece, 5.0, 160),
        (Method::Dop853, 8.0, 40),
    ];
    for (method, expected, n) in cases {
        for (name, order) in [
            ("exp(sin t)", fixed_step_order(&ExpSin, method, n)),
            (
                "harmonic",
                fixed_step_order(&Harmonic { omega: 1.0 }, method, n),
            ),
        ] {
            assert!(
                (order - expected).abs() < 0.3,
                "{method:?} on {name}: observed order {order:.3}, expected {expected}"
            );
        }
    }
}

/// Local error of the dense output at mid-step after one step of size h from the exact state.
fn dense_midpoint_error(method: Method, h: f64) -> f64 {
    let p = ExpSin;
    let t0 = 0.3;
    let y0 = p.exact(t0);
    let mut integ = Integrator::new(&p, method, fixed(h), t0, &y0).expect("valid");
    match integ.step(&p, t0 + h).expect("step") {
        StepOutcome::Stopped { .. } | StepOutcome::Step { .. } => {}
        StepOutcome::Event(_) => unreachable!("no switching functions"),
    }
    let mut y = [0.0];
    integ.dense(t0 + 0.5 * h, &mut y).expect("inside the step");
    (y[0] - p.exact(t0 + 0.5 * h)[0]).abs()
}

#[test]
fn dense_output_local_order() {
    // A dense output of order q has local error O(h^(q+1)).
    for (method, q) in [
        (Method::Dop853, 7.0),
        (Method::Dopri5, 4.0),
        (Method::Rk4, 3.0),
    ] {
        let h = 0.4;
        let order = observed_order(
            dense_midpoint_error(method, h),
            dense_midpoint_error(method, h / 2.0),
        );
        assert!(
            (order - (q + 1.0)).abs() < 0.4,
            "{method:?}: dense output local order {order:.3}, expected {}",
            q + 1.0
        );
    }
}

#[test]
fn adams_dense_output_converges_at_method_order() {
    // Across a whole fixed-step Adams run, the worst mid-step error of the dense output falls
    // like the global error, h^5.
    let p = ExpSin;
    let worst = |n: usize| {
        let h = 10.0 / n as f64;
        let mut integ = Integrator::new(&p, Method::AdamsPece, fixed(h), 0.0, &p.y0()).expect("ok");
        let mut worst: f64 = 0.0;
        let mut y = [0.0];
        while let StepOutcome::Step { .. } = integ.step(&p, 10.0).expect("step") {
            let (a, b) = integ.window();
            let tm = 0.5 * (a + b);
            integ.dense(tm, &mut y).expect("inside the step");
            worst = worst.max((y[0] - p.exact(tm)[0]).abs());
        }
        worst
    };
    let order = observed_order(worst(200), worst(400));
    assert!(
        (order - 5.0).abs() < 0.4,
        "Adams dense output order {order:.3}"
    );
}

#[test]
fn grid_output_comes_from_dense_output_not_shortened_steps() {
    let p = Harmonic { omega: 1.0 };
    let mut integ =
        Integrator::new(&p, Method::Dop853, ode::Options::default(), 0.0, &p.y0()).expect("ok");
    let mut grid = ode::UniformGrid::new(0.0, 1e-3, 10.0).expect("grid");
    let mut y = [0.0; 2];
    let mut worst: f64 = 0.0;
    loop {
        let out = integ.step(&p, 10.0).expect("step");
        while let Some(tg) = grid.next_up_to(integ.t()) {
            integ.dense(tg, &mut y).expect("inside the step");
            worst = worst.max(max_err(&y, &p.exact(tg)));
        }
        if let StepOutcome::Stopped { .. } = out {
            break;
        }
    }
    assert_eq!(grid.emitted(), 10_001);
    assert!(worst < 1e-8, "grid error {worst:e}");
    // Far fewer steps than grid points: the grid did not shorten the steps.
    assert!(integ.stats().accepted < 1000, "{:?}", integ.stats());
}
