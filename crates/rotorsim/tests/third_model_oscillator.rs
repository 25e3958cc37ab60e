//! A third model through the same driver: a single-degree-of-freedom oscillator against an
//! elastic stop, written here against `rotorsim::interface::Model` alone. The driver locates
//! its contacts and records its rows with no edit for it; the contact times are checked
//! against the closed form of the piecewise-linear oscillator.

use ode::OdeSystem;
use rotorsim::interface::{
    Column, EnergyLedger, EventRole, Model, ProbeInfo, ProbeState, StatorInfo, TermRole,
};
use rotorsim::simulate::{run_model, MemorySink, RunControl, RunSettings};

/// x'' + w^2 x + w_s^2 (x - gap) [x > gap] = 0, unit mass; state [x, x', audit slot].
#[derive(Clone)]
struct Oscillator {
    w: f64,
    w_stop: f64,
    gap: f64,
    v0: f64,
    closed: bool,
    probes: Vec<ProbeInfo>,
    stators: Vec<StatorInfo>,
}

impl Oscillator {
    fn new(w: f64, w_stop: f64, gap: f64, v0: f64) -> Self {
        Self {
            w,
            w_stop,
            gap,
            v0,
            closed: false,
            probes: vec![ProbeInfo {
                label: "mass".into(),
            }],
            stators: vec![StatorInfo {
                label: "stop".into(),
                probe: 0,
                clearance_m: gap,
                stiffness_n_per_m: w_stop * w_stop,
            }],
        }
    }
}

impl OdeSystem for Oscillator {
    fn dimension(&self) -> usize {
        3
    }
    fn rhs(&self, _t: f64, y: &[f64], d: &mut [f64]) {
        let stop = if self.closed {
            self.w_stop * self.w_stop * (y[0] - self.gap)
        } else {
            0.0
        };
        d[0] = y[1];
        d[1] = -self.w * self.w * y[0] - stop;
        d[2] = 0.0;
    }
    fn event_count(&self) -> usize {
        2
    }
    fn switching(&self, _t: f64, y: &[f64], g: &mut [f64]) {
        g[0] = y[0] - self.gap;
        // R R' with R = |x|: a maximum of R where it falls.
        g[1] = y[0] * y[1];
    }
    fn coupled_dimension(&self) -> usize {
        2
    }
}

impl Model for Oscillator {
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0, self.v0, 0.0]
    }
    fn audit_start(&self) -> usize {
        2
    }
    fn rotor_angle_rad(&self, _y: &[f64]) -> f64 {
        0.0
    }
    fn speed_rad_s(&self, _y: &[f64]) -> f64 {
        0.0
    }
    fn probes(&self) -> &[ProbeInfo] {
        &self.probes
    }
    fn probe(&self, y: &[f64], _probe: usize) -> ProbeState {
        ProbeState {
            x_m: y[0],
            x_dot_m_s: y[1],
            ..ProbeState::default()
        }
    }
    fn stators(&self) -> &[StatorInfo] {
        &self.stators
    }
    fn contact_closed(&self, _stator: usize) -> bool {
        self.closed
    }
    fn set_contact(&mut self, _stator: usize, closed: bool) {
        self.closed = closed;
    }
    fn event_role(&self, index: usize) -> EventRole {
        match index {
            0 => EventRole::Contact { stator: 0 },
            _ => EventRole::RadiusRate { probe: 0 },
        }
    }
    fn set_section(&mut self, _angle_rad: Option<f64>) {}
    fn breakpoints_s(&self) -> Vec<f64> {
        Vec::new()
    }
    fn enter_phase(&mut self, _t_s: f64) {}
    fn mechanical_energy_j(&self, y: &[f64]) -> f64 {
        let stop = if self.closed {
            0.5 * self.w_stop * self.w_stop * (y[0] - self.gap).powi(2)
        } else {
            0.0
        };
        0.5 * y[1] * y[1] + 0.5 * self.w * self.w * y[0] * y[0] + stop
    }
    fn energy_audit(&self, y: &[f64], initial_j: f64) -> EnergyLedger {
        let kinetic = 0.5 * y[1] * y[1];
        let strain = self.mechanical_energy_j(y) - kinetic;
        // A model adds its own terms; the ledger sums the balance.
        let mut ledger = EnergyLedger::new(initial_j);
        ledger.add("kinetic_j", TermRole::Held, kinetic);
        ledger.add("strain_j", TermRole::Held, strain);
        ledger.close(initial_j)
    }
    fn columns(&self) -> Vec<Column> {
        vec![
            Column::real("t_s"),
            Column::real("x_m"),
            Column::flag("in_contact"),
        ]
    }
    fn record(&self, t: f64, y: &[f64], row: &mut [f64]) {
        row.copy_from_slice(&[t, y[0], f64::from(u8::from(self.closed))]);
    }
    fn reported_state(&self, y: &[f64]) -> Vec<f64> {
        y[..2].to_vec()
    }
}

#[test]
fn an_oscillator_against_a_stop_runs_through_the_driver_with_exact_contact_times() {
    let (w, w_stop, gap, v0) = (10.0, 300.0, 0.05, 1.0);
    let mut model = Oscillator::new(w, w_stop, gap, v0);
    let settings = RunSettings {
        name: "oscillator".into(),
        method: ode::Method::Dop853,
        options: ode::Options {
            rtol: 1e-12,
            atol: ode::AbsTol::Scalar(1e-14),
            ..ode::Options::default()
        },
        end_time_s: 2.0,
        output_step_s: 1e-3,
        runaway_clearance_multiple: 100.0,
        dry_whip_contact_s: 1.0,
        warnings: Vec::new(),
    };
    let mut sink = MemorySink::default();
    let r = run_model(&mut model, &settings, &mut sink, RunControl::default()).expect("run");
    let s = &r.summary;
    assert_eq!(s.outcome, "completed", "{}", s.outcome_description);
    // Closed form: free until x = gap at t1 = asin(gap w / v0) / w with speed v1; in contact
    // the motion is harmonic at W = sqrt(w^2 + w_s^2) about x_e = w_s^2 gap / W^2, and leaves
    // the stop after 2 atan2(v1, W (gap - x_e)) / W.
    let t1 = (gap * w / v0).asin() / w;
    let v1 = (v0 * v0 - w * w * gap * gap).sqrt();
    let big_w = (w * w + w_stop * w_stop).sqrt();
    let x_e = w_stop * w_stop * gap / (big_w * big_w);
    let duration = 2.0 * v1.atan2(big_w * (gap - x_e)) / big_w;
    let first = sink.contacts.first().expect("a contact");
    assert!(
        (first.start_s - t1).abs() < 1e-10,
        "onset {} vs {t1}",
        first.start_s
    );
    assert!(
        (first.end_s - (t1 + duration)).abs() < 1e-10,
        "release {} vs {}",
        first.end_s,
        t1 + duration
    );
    // Released at x = gap moving back, it swings through the free oscillation of amplitude
    // v0 / w and returns to the gap after (pi + 2 w t1) / w.
    assert!(sink.contacts.len() >= 3, "{} contacts", sink.contacts.len());
    let return_time = (std::f64::consts::PI + 2.0 * w * t1) / w;
    let second = sink.contacts[1];
    assert!(
        (second.start_s - (first.end_s + return_time)).abs() < 1e-9,
        "second onset {} vs {}",
        second.start_s,
        first.end_s + return_time
    );
    // Located maxima: R = |x| peaks at the free swing's amplitude v0 / w on the far side
    // (the stop holds the near side to x_e + sqrt((gap - x_e)^2 + (v1 / W)^2) = 0.053 m).
    assert!(
        (s.r_max_m - v0 / w).abs() < 1e-12,
        "{} vs {}",
        s.r_max_m,
        v0 / w
    );
    let deepest = x_e + ((gap - x_e).powi(2) + (v1 / big_w).powi(2)).sqrt() - gap;
    assert!(
        (s.max_penetration_m - deepest).abs() < 1e-12,
        "{} vs {deepest}",
        s.max_penetration_m
    );
    assert_eq!(sink.columns.len(), 3);
    assert_eq!(sink.len(), 2001);
    assert!(sink.column("in_contact").expect("column").contains(&1.0));
    assert!(
        s.energy.residual_j.abs() < 1e-9 * s.energy.vibration_scale_j,
        "residual {:e} of {:e}",
        s.energy.residual_j,
        s.energy.vibration_scale_j
    );
    assert_eq!(s.probes[0].probe, "mass");
}
