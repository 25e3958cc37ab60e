//! The AVX2 copies of DOP853's kernels (`ode::cpu`) give the same results, to the bit, as the
//! baseline build: the same steps, events and end state, on a state of a size compiled with
//! its length known (the Jeffcott rotor's 4) and on one that takes the general path (6). One
//! test in this file: it switches the process-wide setting.

mod harness;

use harness::jeffcott::Jeffcott;
use ode::{Direction, Integrator, Method, OdeSystem, Options, StepOutcome};

/// The Jeffcott rub with two quadratures appended (the work of damping and its square), so
/// that the state has 6 components of which 4 are coupled: no sized kernel.
struct WithQuadratures(Jeffcott);

impl OdeSystem for WithQuadratures {
    fn dimension(&self) -> usize {
        6
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        self.0.rhs(t, &y[..4], &mut d[..4]);
        let power = self.0.c * (y[2] * y[2] + y[3] * y[3]);
        d[4] = power;
        d[5] = power * power;
    }
    fn coupled_dimension(&self) -> usize {
        4
    }
    fn event_count(&self) -> usize {
        1
    }
    fn switching(&self, t: f64, y: &[f64], g: &mut [f64]) {
        self.0.switching(t, &y[..4], g);
    }
}

/// Every bit of one kicked rub start's 2 s: event times, end state and step counts.
fn run<S: OdeSystem>(sys: &mut S, contact: impl Fn(&mut S, bool), y0: &[f64]) -> Vec<u64> {
    let opts = Options {
        rtol: 1e-9,
        atol: ode::AbsTol::Scalar(1e-14),
        ..Options::default()
    };
    let mut integ = Integrator::new(&*sys, Method::Dop853, opts, 0.0, y0).expect("valid");
    let mut bits = Vec::new();
    loop {
        match integ.step(&*sys, 2.0).expect("step") {
            StepOutcome::Event(e) => {
                bits.push(e.t.to_bits());
                contact(sys, e.direction == Direction::Rising);
                let y = integ.y().to_vec();
                integ.restart(&*sys, e.t, &y);
            }
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => break,
        }
    }
    bits.extend(integ.y().iter().map(|x| x.to_bits()));
    let s = integ.stats();
    bits.extend([s.accepted, s.rejected, s.rhs_calls]);
    bits
}

#[test]
fn the_vectorised_kernels_give_the_baseline_bits() {
    let jeffcott = |vectorised: bool| {
        ode::cpu::set_vectorised(vectorised);
        let mut sys = Jeffcott::benchmark();
        run(
            &mut sys,
            |s, on| s.in_contact = on,
            &Jeffcott::kicked_start(),
        )
    };
    let general = |vectorised: bool| {
        ode::cpu::set_vectorised(vectorised);
        let mut sys = WithQuadratures(Jeffcott::benchmark());
        let mut y0 = Jeffcott::kicked_start().to_vec();
        y0.extend([0.0, 0.0]);
        run(&mut sys, |s, on| s.0.in_contact = on, &y0)
    };
    let (a, b) = (jeffcott(true), jeffcott(false));
    assert!(!ode::cpu::uses_avx2(), "the baseline was asked for");
    assert!(a.len() > 7 + 10, "{} events and counts", a.len());
    assert!(
        a == b,
        "the sized kernels: {} against {} values",
        a.len(),
        b.len()
    );
    let (a, b) = (general(true), general(false));
    assert!(
        a == b,
        "the general kernels: {} against {} values",
        a.len(),
        b.len()
    );
    ode::cpu::set_vectorised(true);
    assert_eq!(
        ode::cpu::uses_avx2(),
        std::arch::is_x86_feature_detected!("avx2")
    );
}
