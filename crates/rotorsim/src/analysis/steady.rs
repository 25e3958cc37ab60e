//! Constant-speed (steady) runs: the rotor angle prescribed at a constant speed, a transient of
//! `discard_revs` revolutions discarded (the criterion: a fixed count, 200 by default, which
//! for Table 1 damping lets a free transient decay by a factor e^-20 or more above 600 rpm),
//! then `record_revs` revolutions recorded with a Poincare section located as an event on the
//! rotor angle, a full spectrum, order amplitudes, a classification and optionally the largest
//! Lyapunov exponent.

use super::classify::{classify, contact_pattern, ContactPattern, ResponseKind};
use super::lyapunov::{largest_exponent, LyapunovEstimate, Twin};
use super::spectrum::{full_spectrum, order_amplitudes, Spectrum};
use crate::case::{AnyCaseFile, Case, CaseError, CaseFile, DriveProfile};
use crate::model::{state, RotorSystem, SwitchingFunction};
use crate::simulate::{
    self, ContactRecord, Outcome, PoincarePoint, RecordSink, RunControl, Sample, Summary, Whirl,
};
use ode::{Direction, Event, OdeSystem};

/// Options of a steady run.
#[derive(Debug, Clone)]
pub struct SteadyOptions {
    /// Rotor speed (rpm).
    pub speed_rpm: f64,
    /// Revolutions discarded as transient.
    pub discard_revs: f64,
    /// Revolutions recorded.
    pub record_revs: f64,
    /// Rotor angle of the Poincare section (rad).
    pub section_rad: f64,
    /// Output samples per revolution (at least; the case's output step is kept if finer).
    pub samples_per_rev: usize,
    /// Whether to compute the largest Lyapunov exponent (one renormalisation per revolution).
    pub lyapunov: bool,
    /// Stop (outcome `interrupted`, no exponent) when this becomes true, in the run or in the
    /// exponent's integration.
    pub interrupt: Option<&'static std::sync::atomic::AtomicBool>,
}

impl Default for SteadyOptions {
    fn default() -> Self {
        Self {
            speed_rpm: 3000.0,
            discard_revs: 200.0,
            record_revs: 200.0,
            section_rad: 0.0,
            samples_per_rev: 64,
            lyapunov: false,
            interrupt: None,
        }
    }
}

/// What a steady run found.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SteadyResult {
    /// Rotor speed (rpm).
    pub speed_rpm: f64,
    /// Rotation frequency (Hz).
    pub rotation_hz: f64,
    /// Start of the recorded part (s).
    pub record_start_s: f64,
    /// Poincare points in the recorded part.
    pub poincare: Vec<PoincarePoint>,
    /// Grid samples of the recorded part.
    #[serde(skip)]
    pub samples: Vec<Sample>,
    /// Full spectrum of X + iY over the recorded part.
    #[serde(skip)]
    pub spectrum: Spectrum,
    /// Forward-whirl amplitude of the orders 1X, 2X, 3X, 1/2X, 1/3X (order, m).
    pub orders: Vec<(f64, f64)>,
    /// Response classification.
    pub response: ResponseKind,
    /// Whirl direction (mean sign of X Y' - Y X' over the record).
    pub whirl: Whirl,
    /// Contact pattern over the record.
    pub contact_pattern: ContactPattern,
    /// Contacts that began in the recorded part.
    pub record_contacts: usize,
    /// The largest Lyapunov exponent, if computed (1/s).
    pub lyapunov: Option<LyapunovEstimate>,
    /// The probe analysed, for a finite-element rotor (`node4`); none for the 4-DOF rotor's
    /// one station.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub probe: Option<String>,
    /// The clearance of the stator at the analysed station, if one is there (m).
    #[serde(skip)]
    pub clearance_m: Option<f64>,
    /// The run's summary.
    pub summary: Summary,
    /// State at the end (for continuation).
    #[serde(skip)]
    pub final_state: Vec<f64>,
}

/// The case `base` at a constant prescribed speed, long enough for the transient and the record.
pub fn steady_case(base: &CaseFile, opts: &SteadyOptions) -> CaseFile {
    let mut f = base.clone();
    let f_rot = opts.speed_rpm / 60.0;
    f.drive.profile = DriveProfile::PrescribedSpeed;
    f.drive.target_speed_rpm = opts.speed_rpm;
    f.drive.initial_speed_rpm = opts.speed_rpm;
    f.drive.ramp_time_s = 0.0;
    f.solver.end_time_s = (opts.discard_revs + opts.record_revs) / f_rot;
    f.solver.output_step_s = f
        .solver
        .output_step_s
        .min(1.0 / (f_rot * opts.samples_per_rev.max(8) as f64));
    f
}

/// Keeps the samples and contacts after a start time.
struct After {
    t0: f64,
    samples: Vec<Sample>,
    contacts: Vec<ContactRecord>,
}

impl RecordSink for After {
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        if row[0] >= self.t0 {
            self.samples.push(Sample::from_row(row));
        }
        Ok(())
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        if c.end_s >= self.t0 {
            self.contacts.push(*c);
        }
        Ok(())
    }
}

/// The options a steady run of either model refuses: a section angle that is not finite, a
/// speed that is not finite and > 0.
pub(crate) fn check_options(opts: &SteadyOptions) -> Result<(), CaseError> {
    if !opts.section_rad.is_finite() {
        return Err(CaseError::Invalid {
            file: "steady run".into(),
            field: "--section-rad".into(),
            value: opts.section_rad.to_string(),
            allowed: "must be a finite angle (rad)".into(),
        });
    }
    if !(opts.speed_rpm.is_finite() && opts.speed_rpm > 0.0) {
        return Err(CaseError::Invalid {
            file: "steady run".into(),
            field: "--speed-rpm".into(),
            value: opts.speed_rpm.to_string(),
            allowed: "must be a finite speed > 0 (rpm)".into(),
        });
    }
    Ok(())
}

/// Runs `base`, a case of either model (read from `source`), at constant speed and analyses
/// the record: at the probe at `probe_node` of a finite-element rotor (its first probe when
/// `None`), at the 4-DOF rotor's disk (which has no other station: a node is refused).
pub fn run_steady_any(
    base: &AnyCaseFile,
    source: &str,
    opts: &SteadyOptions,
    probe_node: Option<usize>,
) -> Result<SteadyResult, CaseError> {
    match base {
        AnyCaseFile::FourDof(c) => {
            if let Some(n) = probe_node {
                return Err(crate::case::no_probe_node_on_four_dof(source, n));
            }
            run_steady(c, opts, None)
        }
        AnyCaseFile::FiniteElement(c) => {
            super::steady_fe::run_steady_fe(c, source, opts, probe_node)
        }
    }
}

/// Runs `base` at constant speed and analyses the recorded part. `initial` continues from a
/// given state (a parameter sweep's previous point).
pub fn run_steady(
    base: &CaseFile,
    opts: &SteadyOptions,
    initial: Option<Vec<f64>>,
) -> Result<SteadyResult, CaseError> {
    check_options(opts)?;
    let file = steady_case(base, opts);
    let case = Case::from_file(&file, "steady run")?;
    let moving_stator = case.eom.params.stator_support.is_some();
    if moving_stator && opts.lyapunov {
        return Err(CaseError::Invalid {
            file: "steady run".into(),
            field: "--lyapunov".into(),
            value: "true".into(),
            allowed: "is not available with a moving stator (stator.mass_kg) yet".into(),
        });
    }
    let f_rot = opts.speed_rpm / 60.0;
    let t0 = opts.discard_revs / f_rot;
    let mut sink = After {
        t0,
        samples: Vec::new(),
        contacts: Vec::new(),
    };
    let mut initial_state = initial;
    if let Some(y) = &mut initial_state {
        // Continue the vibration; the rotation restarts at angle 0, speed as prescribed.
        y[state::THETA] = 0.0;
        y[state::THETA_DOT] = crate::units::rpm_to_rad_s(opts.speed_rpm);
        let audit = if moving_stator {
            crate::model::stator_state::AUDIT
        } else {
            state::MOTOR_WORK
        };
        for v in &mut y[audit..] {
            *v = 0.0;
        }
    }
    let control = RunControl {
        poincare_section_rad: Some(opts.section_rad),
        initial_state,
        interrupt: opts.interrupt,
        count_from_s: Some(t0),
        ..RunControl::default()
    };
    let result = match simulate::run(&case, &mut sink, control) {
        Ok(r) => r,
        Err(e) => panic!("the in-memory record cannot fail: {e}"),
    };
    let clearance_m = case.eom.params.stator.map(|s| s.clearance_m);
    let y_end = result.final_state.clone();
    let lyapunov = |summary: &Summary| {
        if opts.lyapunov && summary.outcome == "completed" {
            rotor_lyapunov(
                &case,
                &y_end,
                summary.stop_time_s,
                f_rot,
                opts.record_revs.round() as usize,
                opts.interrupt,
            )
            .ok()
        } else {
            None
        }
    };
    let mut r = analyse(
        Recorded {
            samples: sink.samples,
            contacts: sink.contacts,
            result,
            output_step_s: case.solver.output_step_s,
        },
        opts,
        lyapunov,
    );
    r.clearance_m = clearance_m;
    Ok(r)
}

/// What a steady run recorded after its transient: the grid samples at the analysed probe,
/// the contacts, and the run's result (Poincare points, summary, final state).
pub(crate) struct Recorded {
    pub(crate) samples: Vec<Sample>,
    pub(crate) contacts: Vec<ContactRecord>,
    pub(crate) result: simulate::RunResult,
    pub(crate) output_step_s: f64,
}

/// The analysis of a steady run's record: its Poincare set, full spectrum, orders, whirl,
/// contact pattern, classification and (when `lyapunov` gives one) the largest exponent.
pub(crate) fn analyse(
    recorded: Recorded,
    opts: &SteadyOptions,
    lyapunov: impl FnOnce(&Summary) -> Option<LyapunovEstimate>,
) -> SteadyResult {
    let Recorded {
        samples,
        contacts,
        result,
        output_step_s: dt,
    } = recorded;
    let f_rot = opts.speed_rpm / 60.0;
    let t0 = opts.discard_revs / f_rot;
    let poincare: Vec<PoincarePoint> = result
        .poincare
        .iter()
        .copied()
        .filter(|p| p.t_s >= t0)
        .collect();
    let pts: Vec<[f64; 2]> = poincare.iter().map(|p| [p.x_m, p.y_m]).collect();
    let t: Vec<f64> = samples.iter().map(|s| s.t_s).collect();
    let x: Vec<f64> = samples.iter().map(|s| s.x_m).collect();
    let y: Vec<f64> = samples.iter().map(|s| s.y_m).collect();
    let spectrum = full_spectrum(&x, &y, dt);
    let orders = order_amplitudes(&t, &x, &y, f_rot);
    let whirl_sum: f64 = samples
        .iter()
        .map(|s| s.x_m * s.y_dot_m_s - s.y_m * s.x_dot_m_s)
        .sum();
    let whirl = if whirl_sum >= 0.0 {
        Whirl::Forward
    } else {
        Whirl::Backward
    };
    let duration = samples.last().map_or(0.0, |s| s.t_s) - t0;
    let in_contact: f64 = contacts
        .iter()
        .map(|c| c.end_s.min(t0 + duration) - c.start_s.max(t0))
        .sum();
    let pattern = contact_pattern(contacts.len(), in_contact, duration.max(0.0));
    let mut summary = result.summary;
    let lyapunov = lyapunov(&summary);
    // Interrupted while estimating the exponent: the run ends as interrupted, without one.
    let lyapunov = match lyapunov {
        Some(l) if l.interrupted => {
            let outcome = Outcome::Interrupted {
                time_s: summary.stop_time_s,
            };
            summary.outcome = outcome.code().into();
            summary.outcome_description = outcome.describe();
            summary.outcome_detail = outcome;
            None
        }
        other => other,
    };
    // The chaos threshold: 5 % of the rotation frequency (1/s).
    let lyapunov = lyapunov.map(|mut l| {
        l.verdict = super::lyapunov::verdict(&l.history, 0.05 * f_rot);
        l
    });
    let response = classify(&pts);
    SteadyResult {
        speed_rpm: opts.speed_rpm,
        rotation_hz: f_rot,
        record_start_s: t0,
        record_contacts: contacts.iter().filter(|c| c.start_s >= t0).count(),
        poincare,
        samples,
        spectrum,
        orders,
        response,
        whirl,
        contact_pattern: pattern,
        lyapunov,
        probe: None,
        clearance_m: None,
        summary,
        final_state: result.final_state,
    }
}

/// Two copies of the rotor, each switching its own contact.
struct RotorTwin {
    a: RotorSystem,
    b: RotorSystem,
    weights: Vec<f64>,
}

impl OdeSystem for RotorTwin {
    fn dimension(&self) -> usize {
        2 * self.a.dimension()
    }
    fn rhs(&self, t: f64, y: &[f64], d: &mut [f64]) {
        let n = self.a.dimension();
        let (da, db) = d.split_at_mut(n);
        self.a.rhs(t, &y[..n], da);
        self.b.rhs(t, &y[n..], db);
    }
    fn event_count(&self) -> usize {
        2
    }
    fn switching(&self, t: f64, y: &[f64], g: &mut [f64]) {
        let n = self.a.dimension();
        let mut ga = [0.0; 5];
        let mut gb = [0.0; 5];
        self.a.switching(t, &y[..n], &mut ga);
        self.b.switching(t, &y[n..], &mut gb);
        g[0] = ga[SwitchingFunction::Contact as usize];
        g[1] = gb[SwitchingFunction::Contact as usize];
    }
}

impl Twin for RotorTwin {
    fn copy_len(&self) -> usize {
        self.a.dimension()
    }
    fn separation_weights(&self) -> Vec<f64> {
        self.weights.clone()
    }
    fn on_event(&mut self, event: &Event, _y: &[f64]) -> bool {
        let closed = event.direction == Direction::Rising;
        let copy = if event.index == 0 {
            &mut self.a
        } else {
            &mut self.b
        };
        copy.contact_closed = closed;
        true
    }
}

/// Largest Lyapunov exponent of a steady run from its final state, renormalised once per
/// revolution. The separation norm weighs X, Y by 1/(1 um), their rates by 1/(1 um omega_L),
/// psi and psi' likewise with omega_T; the prescribed rotation and the energy audit are left out.
fn rotor_lyapunov(
    case: &Case,
    y: &[f64],
    t0: f64,
    f_rot: f64,
    revs: usize,
    interrupt: Option<&std::sync::atomic::AtomicBool>,
) -> Result<LyapunovEstimate, ode::OdeError> {
    let mut a = RotorSystem::new(case.eom.clone(), case.stop.runaway_clearance_multiple);
    a.set_contact_from_state(y);
    let b = a.clone();
    let p = &case.eom.params;
    let (len, w_l, w_t) = (
        1e-6,
        p.lateral_natural_frequency_rad_s(),
        p.torsional_natural_frequency_rad_s(),
    );
    let mut weights = vec![0.0; ode::OdeSystem::dimension(&a)];
    weights[state::X] = 1.0 / len;
    weights[state::Y] = 1.0 / len;
    weights[state::X_DOT] = 1.0 / (len * w_l);
    weights[state::Y_DOT] = 1.0 / (len * w_l);
    if p.kind == crate::model::ModelKind::LateralTorsional {
        weights[state::PSI] = 1.0 / len;
        weights[state::PSI_DOT] = 1.0 / (len * w_t);
    }
    // Perturb every weighted component alike, so that every mode, the slowest included, is
    // present from the start.
    let direction: Vec<f64> = weights
        .iter()
        .map(|&w| if w > 0.0 { 1.0 / w } else { 0.0 })
        .collect();
    let mut twin = RotorTwin { a, b, weights };
    let mut opts = case.ode_options();
    opts.atol = ode::AbsTol::Scalar(1e-18);
    largest_exponent(
        &mut twin,
        t0,
        y,
        &direction,
        1e-3,
        1.0 / f_rot,
        revs.max(1),
        case.solver.method,
        opts,
        interrupt,
    )
}
