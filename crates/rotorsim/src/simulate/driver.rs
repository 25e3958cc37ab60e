//! The run loop.

use super::outcome::Outcome;
use super::record::{ContactRecord, RecordSink, Sample, Whirl};
use super::summary::{EnergyAudit, SolverReport, Summary};
use crate::case::Case;
use crate::model::{state, Formulation, FrictionLaw, RotorSystem, SwitchingFunction};
use crate::units::rad_s_to_rpm;
use ode::{Direction, Integrator, StepOutcome, UniformGrid};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Progress reported to the caller about every 100 ms of wall time.
#[derive(Debug, Clone, Copy)]
pub struct Progress {
    /// Simulated time (s).
    pub t_s: f64,
    /// Rotor speed (rpm).
    pub speed_rpm: f64,
    /// Contacts so far.
    pub contacts: u64,
}

/// Outside control of a run: limits, interruption and progress.
#[derive(Default)]
pub struct RunControl<'a> {
    /// Stop (outcome `wall-clock-limit`) after this much wall time (s).
    pub max_wall_s: Option<f64>,
    /// Stop (outcome `interrupted`) when this becomes true.
    pub interrupt: Option<&'a AtomicBool>,
    /// Called with progress every ~100 ms.
    pub progress: Option<&'a mut dyn FnMut(Progress)>,
    /// Record the state each time the rotor passes this angle (rad, modulo 2 pi): a
    /// Poincare section, located as an event.
    pub poincare_section_rad: Option<f64>,
    /// Start from this state instead of rest (for continuation in parameter sweeps).
    pub initial_state: Option<[f64; crate::model::state::LEN]>,
}

/// The state at one pass through the Poincare section.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PoincarePoint {
    /// Time (s).
    pub t_s: f64,
    /// Deflection X (m).
    pub x_m: f64,
    /// Deflection Y (m).
    pub y_m: f64,
    /// Velocity X' (m/s).
    pub x_dot_m_s: f64,
    /// Velocity Y' (m/s).
    pub y_dot_m_s: f64,
    /// Torsional deflection psi (rad).
    pub psi_rad: f64,
    /// Whether the contact was closed.
    pub in_contact: bool,
}

/// The result of a run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The summary.
    pub summary: Summary,
    /// Passes through the Poincare section, if one was asked for.
    pub poincare: Vec<PoincarePoint>,
    /// The full state at the stop time (for continuation).
    pub final_state: [f64; crate::model::state::LEN],
}

struct Extremes {
    r_max: f64,
    t_r_max: f64,
    speed_r_max: f64,
    psi_max: f64,
}

impl Extremes {
    fn consider(&mut self, t: f64, y: &[f64]) {
        let r = y[state::X].hypot(y[state::Y]);
        if r > self.r_max {
            self.r_max = r;
            self.t_r_max = t;
            self.speed_r_max = rad_s_to_rpm(y[state::THETA_DOT]);
        }
        self.psi_max = self.psi_max.max(y[state::PSI].abs());
    }
}

/// Contact bookkeeping.
#[derive(Default)]
struct Contacts {
    open: Option<ContactRecord>,
    count: u64,
    time_in_contact: f64,
    first: Option<(f64, f64)>,
    max_penetration: f64,
    max_normal: f64,
    backward_since: Option<f64>,
}

impl Contacts {
    fn deepest(&mut self, y: &[f64], clearance: f64, stiffness: f64) {
        let pen = y[state::X].hypot(y[state::Y]) - clearance;
        let normal = stiffness * pen;
        self.max_penetration = self.max_penetration.max(pen);
        self.max_normal = self.max_normal.max(normal);
        if let Some(c) = &mut self.open {
            if pen > c.max_penetration_m {
                c.max_penetration_m = pen;
                c.max_normal_force_n = normal;
                c.whirl = whirl(y);
            }
        }
    }
}

/// Runs `case`, handing grid samples and contacts to `sink` as they happen.
///
/// Returns an error only if the sink fails (disk full, say); every other way a run can end is
/// an [`Outcome`] in the summary, with all data up to the stop time recorded.
pub fn run(
    case: &Case,
    sink: &mut dyn RecordSink,
    control: RunControl<'_>,
) -> std::io::Result<RunResult> {
    let started = Instant::now();
    let mut control = control;
    let mut sys = RotorSystem::new(case.eom.clone(), case.stop.runaway_clearance_multiple);
    sys.poincare_section_rad = control.poincare_section_rad;
    let mut poincare = Vec::new();
    let stator = sys.eom.params.stator;
    let end = case.solver.end_time_s;
    let y0 = control.initial_state.unwrap_or_else(|| sys.initial_state());
    if control.initial_state.is_some() {
        // A continued state may start in contact.
        sys.set_contact_from_state(&y0);
    }
    let e0 = sys.mechanical_energy_j(&y0);
    let mut ext = Extremes {
        r_max: 0.0,
        t_r_max: 0.0,
        speed_r_max: rad_s_to_rpm(y0[state::THETA_DOT]),
        psi_max: 0.0,
    };
    let mut contacts = Contacts::default();
    let mut breakpoints: Vec<f64> = sys
        .eom
        .drive
        .breakpoints_s()
        .into_iter()
        .filter(|&b| b > 0.0 && b < end)
        .collect();
    breakpoints.push(end);
    let mut segment = 0;
    let mut buf = [0.0; state::LEN];
    // The first time the rim slides backward in contact under eq (24) as printed.
    let mut reverse_sliding_at: Option<f64> = None;
    let paper_friction = stator.is_some_and(|s| s.friction_law == FrictionLaw::Paper);
    let mut last_progress = Instant::now();

    let started_up = UniformGrid::new(0.0, case.solver.output_step_s, end).and_then(|g| {
        Integrator::new(&sys, case.solver.method, case.ode_options(), 0.0, &y0).map(|i| (g, i))
    });
    let (mut grid, mut integ) = match started_up {
        Ok(gi) => gi,
        Err(e) => {
            let outcome = Outcome::SolverFailure {
                time_s: 0.0,
                reason: e.to_string(),
            };
            let summary = finish(
                case, &sys, &y0, e0, 0.0, outcome, &ext, &contacts, None, 0, started,
            );
            return Ok(RunResult {
                summary,
                poincare,
                final_state: y0,
            });
        }
    };
    let outcome = loop {
        let t_stop = breakpoints[segment];
        let step = integ.step(&sys, t_stop);
        // Grid rows up to the current time, from the dense output of the current mode. A
        // non-finite value is never written: the run stops before it.
        let mut bad_row = None;
        while let Some(tg) = grid.next_up_to(integ.t()) {
            if let Err(e) = integ.dense(tg, &mut buf) {
                bad_row = Some((tg, e.to_string()));
                break;
            }
            let row = sample(&sys, tg, &buf);
            if !row.is_finite() {
                bad_row = Some((
                    tg,
                    format!("the solution became non-finite near t = {tg} s"),
                ));
                break;
            }
            sink.sample(&row)?;
        }
        if let Some((time_s, reason)) = bad_row {
            break Outcome::SolverFailure { time_s, reason };
        }
        let step = match step {
            Ok(s) => s,
            Err(e) => {
                break Outcome::SolverFailure {
                    time_s: e.time(),
                    reason: e.to_string(),
                }
            }
        };
        let t = integ.t();
        match step {
            StepOutcome::Event(ev) => {
                buf.copy_from_slice(integ.y());
                match SwitchingFunction::from_index(ev.index) {
                    Some(SwitchingFunction::Contact) => {
                        if stator.is_none() {
                            continue;
                        }
                        if ev.direction == Direction::Rising && !sys.contact_closed {
                            sys.contact_closed = true;
                            contacts.count += 1;
                            let speed = rad_s_to_rpm(buf[state::THETA_DOT]);
                            contacts.first.get_or_insert((t, speed));
                            contacts.open = Some(ContactRecord {
                                start_s: t,
                                end_s: t,
                                speed_rpm: speed,
                                max_penetration_m: 0.0,
                                max_normal_force_n: 0.0,
                                whirl: whirl(&buf),
                            });
                        } else if ev.direction == Direction::Falling && sys.contact_closed {
                            sys.contact_closed = false;
                            contacts.backward_since = None;
                            if let Some(mut c) = contacts.open.take() {
                                c.end_s = t;
                                contacts.time_in_contact += t - c.start_s;
                                sink.contact(&c)?;
                            }
                        }
                        integ.restart(&sys, t, &buf);
                    }
                    Some(SwitchingFunction::RadiusRate) if ev.direction == Direction::Falling => {
                        ext.consider(t, &buf);
                        if let (Some(st), true) = (&stator, sys.contact_closed) {
                            contacts.deepest(&buf, st.clearance_m, st.stiffness_n_per_m);
                        }
                    }
                    Some(SwitchingFunction::TorsionRate) => ext.consider(t, &buf),
                    Some(SwitchingFunction::PoincareSection)
                        if ev.direction == Direction::Rising
                            && control
                                .poincare_section_rad
                                .is_some_and(|p| (buf[state::THETA] - p).cos() > 0.0) =>
                    {
                        poincare.push(crate::simulate::driver::PoincarePoint {
                            t_s: t,
                            x_m: buf[state::X],
                            y_m: buf[state::Y],
                            x_dot_m_s: buf[state::X_DOT],
                            y_dot_m_s: buf[state::Y_DOT],
                            psi_rad: buf[state::PSI],
                            in_contact: sys.contact_closed,
                        });
                    }
                    Some(SwitchingFunction::Runaway) if ev.direction == Direction::Rising => {
                        ext.consider(t, &buf);
                        let radius_m = stator.map_or(f64::NAN, |s| {
                            s.clearance_m * case.stop.runaway_clearance_multiple
                        });
                        break Outcome::Runaway {
                            time_s: t,
                            radius_m,
                        };
                    }
                    _ => {}
                }
            }
            StepOutcome::Step { .. } => {}
            StepOutcome::Stopped { .. } => {
                if segment + 1 == breakpoints.len() {
                    break Outcome::Completed;
                }
                // The end of the speed ramp: the torque jumps, so restart there.
                segment += 1;
                sys.drive_phase = crate::model::DrivePhase::Hold;
                buf.copy_from_slice(integ.y());
                integ.restart(&sys, t, &buf);
            }
        }
        // Dry whip: closed contact with backward whirl, sustained.
        if sys.contact_closed {
            let y = integ.y();
            if reverse_sliding_at.is_none() && paper_friction && sliding_velocity(&sys, y) < 0.0 {
                reverse_sliding_at = Some(t);
            }
            if whirl(y) == Whirl::Backward {
                let since = *contacts.backward_since.get_or_insert(t);
                if t - since >= case.stop.dry_whip_contact_s {
                    break Outcome::DryWhip {
                        time_s: t,
                        since_s: since,
                    };
                }
            } else {
                contacts.backward_since = None;
            }
        }
        if control.interrupt.is_some_and(|f| f.load(Ordering::Relaxed)) {
            break Outcome::Interrupted { time_s: t };
        }
        if last_progress.elapsed().as_secs_f64() > 0.1 {
            last_progress = Instant::now();
            if control
                .max_wall_s
                .is_some_and(|m| started.elapsed().as_secs_f64() > m)
            {
                break Outcome::WallClockLimit { time_s: t };
            }
            if let Some(p) = control.progress.as_mut() {
                p(Progress {
                    t_s: t,
                    speed_rpm: rad_s_to_rpm(integ.y()[state::THETA_DOT]),
                    contacts: contacts.count,
                });
            }
        }
    };
    let t_final = integ.t();
    buf.copy_from_slice(integ.y());
    ext.consider(t_final, &buf);
    // A contact still closed at the stop may be at its deepest there (a run stopped in dry
    // whip is pressing into the stator): the stop state counts in the contact maxima.
    if let (Some(st), true) = (&stator, sys.contact_closed) {
        contacts.deepest(&buf, st.clearance_m, st.stiffness_n_per_m);
    }
    if let Some(mut c) = contacts.open.take() {
        c.end_s = t_final;
        contacts.time_in_contact += t_final - c.start_s;
        sink.contact(&c)?;
    }
    let stats = integ.stats();
    let mut warnings = case.warnings.clone();
    if let Some(t) = reverse_sliding_at {
        warnings.push(format!(
            "the rim slid backward over the stator (v_rel < 0) from t = {t:.6} s: under \
             stator.friction_law = \"paper\" the friction then does positive work; use \
             \"sliding\" for friction that opposes the actual sliding"
        ));
    }
    if sys.eom.params.formulation == Formulation::Paper && ext.psi_max > PAPER_PSI_LIMIT_RAD {
        warnings.push(format!(
            "|psi| reached {:.3} rad, beyond {PAPER_PSI_LIMIT_RAD} rad where the paper's \
             linearised rotation A(psi) holds: use formulation = \"exact-rotation\"",
            ext.psi_max
        ));
    }
    let mut summary = finish(
        case,
        &sys,
        &buf,
        e0,
        t_final,
        outcome,
        &ext,
        &contacts,
        Some(stats),
        grid.emitted(),
        started,
    );
    summary.warnings = warnings;
    Ok(RunResult {
        summary,
        poincare,
        final_state: buf,
    })
}

/// Largest |psi| (rad) for which the paper's linearised rotation A(psi) of eq (4) is taken to
/// hold: there cos(psi) = 1 and sin(psi) = psi are in error by 0.5% and 0.17%.
pub const PAPER_PSI_LIMIT_RAD: f64 = 0.1;

/// Sliding velocity v_rel of the rim over the stator at state `y` (m/s).
fn sliding_velocity(sys: &RotorSystem, y: &[f64]) -> f64 {
    let (q, qd) = crate::model::system_coordinates(y);
    sys.eom
        .contact_kinematics(&q, &qd)
        .sliding_velocity_m_s(sys.eom.params.disk_radius_m)
}

/// The whirl direction relative to the disk's spin at state `y`.
fn whirl(y: &[f64]) -> Whirl {
    Whirl::of(
        y[state::X],
        y[state::Y],
        y[state::X_DOT],
        y[state::Y_DOT],
        y[state::THETA_DOT] + y[state::PSI_DOT],
    )
}

/// A grid row at time `t` from state `y`.
fn sample(sys: &RotorSystem, t: f64, y: &[f64]) -> Sample {
    let f = sys.forces(t, y);
    Sample {
        t_s: t,
        theta_rad: y[state::THETA],
        speed_rpm: rad_s_to_rpm(y[state::THETA_DOT]),
        psi_rad: y[state::PSI],
        psi_dot_rad_s: y[state::PSI_DOT],
        x_m: y[state::X],
        y_m: y[state::Y],
        x_dot_m_s: y[state::X_DOT],
        y_dot_m_s: y[state::Y_DOT],
        r_m: y[state::X].hypot(y[state::Y]),
        in_contact: sys.contact_closed,
        normal_force_n: f.contact.normal_n,
        motor_torque_nm: f.motor_torque_nm,
        friction_torque_nm: f.contact.friction_torque_nm,
    }
}

#[allow(clippy::too_many_arguments)]
fn finish(
    case: &Case,
    sys: &RotorSystem,
    y: &[f64],
    e0: f64,
    t_final: f64,
    outcome: Outcome,
    ext: &Extremes,
    contacts: &Contacts,
    stats: Option<ode::Stats>,
    samples: u64,
    started: Instant,
) -> Summary {
    let (q, qd) = crate::model::system_coordinates(y);
    let kinetic = sys.eom.kinetic_energy_j(&q, &qd);
    let strain = sys.mechanical_energy_j(y) - kinetic;
    let motor = y[state::MOTOR_WORK];
    let bearing = y[state::BEARING_DISSIPATION];
    let torsional = y[state::TORSIONAL_DISSIPATION];
    let cross = y[state::CROSS_COUPLING_WORK];
    let friction = y[state::FRICTION_WORK];
    let residual = kinetic + strain - e0 - (motor - bearing - torsional + cross + friction);
    let params = &sys.eom.params;
    let lateral_kinetic = 0.5
        * params.lateral_mass_kg()
        * (y[state::X_DOT] * y[state::X_DOT] + y[state::Y_DOT] * y[state::Y_DOT]);
    let disk_inertia =
        params.disk_inertia_kg_m2 + params.unbalance_mass_kg * params.eccentricity_sq();
    let torsional_kinetic = 0.5 * disk_inertia * y[state::PSI_DOT] * y[state::PSI_DOT];
    let vibration_scale = [
        lateral_kinetic,
        torsional_kinetic,
        strain,
        bearing,
        torsional,
        cross.abs(),
        friction.abs(),
    ]
    .into_iter()
    .fold(0.0, f64::max);
    let stats = stats.unwrap_or_default();
    let mut final_state = [0.0; 8];
    final_state.copy_from_slice(&y[..8]);
    Summary {
        case: case.name.clone(),
        outcome: outcome.code().into(),
        outcome_description: outcome.describe(),
        outcome_detail: outcome,
        stop_time_s: t_final,
        r_max_m: ext.r_max,
        t_at_r_max_s: ext.t_r_max,
        speed_at_r_max_rpm: ext.speed_r_max,
        contact_count: contacts.count,
        contact_time_s: contacts.time_in_contact,
        first_contact_time_s: contacts.first.map(|f| f.0),
        first_contact_speed_rpm: contacts.first.map(|f| f.1),
        max_penetration_m: contacts.max_penetration,
        max_normal_force_n: contacts.max_normal,
        psi_max_abs_rad: ext.psi_max,
        final_speed_rpm: rad_s_to_rpm(y[state::THETA_DOT]),
        energy: EnergyAudit {
            motor_work_j: motor,
            kinetic_j: kinetic,
            strain_j: strain,
            dissipated_j: bearing + torsional,
            bearing_dissipated_j: bearing,
            torsional_dissipated_j: torsional,
            cross_coupling_work_j: cross,
            friction_work_j: friction,
            residual_j: residual,
            vibration_scale_j: vibration_scale,
        },
        solver: SolverReport {
            method: method_name(case.solver.method).into(),
            rtol: case.solver.rtol,
            steps: stats.accepted,
            rejected: stats.rejected,
            rhs_calls: stats.rhs_calls,
            events: stats.events,
            restarts: stats.restarts,
        },
        wall_time_s: started.elapsed().as_secs_f64(),
        samples,
        warnings: case.warnings.clone(),
        final_state,
        version: crate::VERSION.into(),
    }
}

/// The case-file name of a method.
pub(crate) fn method_name(m: ode::Method) -> &'static str {
    match m {
        ode::Method::Dop853 => "dop853",
        ode::Method::Dopri5 => "dopri5",
        ode::Method::AdamsPece => "abm",
        ode::Method::Rk4 => "rk4",
    }
}
