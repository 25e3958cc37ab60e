//! The run loop, written once against [`Model`]: it steps the integrator, records the output
//! grid from the dense output, switches contact modes at located onsets and releases,
//! restarts at drive breakpoints, applies the stop rules and keeps the extremes.

use super::bookkeeping::{finish, whirl, Contacts, Extremes, SummaryContext};
use super::outcome::Outcome;
use super::record::{RecordSink, Whirl};
use super::summary::Summary;
use crate::case::Case;
use crate::interface::{EventRole, Model};
use crate::model::{MovingStatorSystem, RotorSystem};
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
    /// The probe (index into `Model::probes`) whose state the Poincare section records.
    pub poincare_probe: usize,
    /// Start from this state (the model's layout) instead of rest, for continuation.
    pub initial_state: Option<Vec<f64>>,
    /// Count the summary (extremes, contacts, the energy audit) from this time on (s): a
    /// steady run's discarded transient stays out of it. The integration stops there exactly.
    pub count_from_s: Option<f64>,
    /// A second, usually finer, output grid from the same dense output, handed to its own
    /// sink (orbit figures at the resolution they need); the integration does not change.
    pub dense_record: Option<DenseRecord<'a>>,
}

/// A second output grid: rows every `step_s` (s) to `sink`, the columns of the main grid.
pub struct DenseRecord<'a> {
    /// Grid spacing (s), > 0.
    pub step_s: f64,
    /// Where its rows go.
    pub sink: &'a mut dyn RecordSink,
}

/// How to run a model: what the case says beyond the model itself.
#[derive(Debug, Clone)]
pub struct RunSettings {
    /// Case name, for the summary.
    pub name: String,
    /// Integration method.
    pub method: ode::Method,
    /// Integrator options (tolerances for the model's state layout).
    pub options: ode::Options,
    /// Simulated time (s).
    pub end_time_s: f64,
    /// Output grid spacing (s).
    pub output_step_s: f64,
    /// Runaway radius as a multiple of the clearance (for the outcome's description).
    pub runaway_clearance_multiple: f64,
    /// Closed contact with backward whirl for this long ends the run (s).
    pub dry_whip_contact_s: f64,
    /// Warnings about the case, carried into the summary.
    pub warnings: Vec<String>,
}

impl RunSettings {
    /// The settings of a validated 4-DOF case.
    pub fn of_case(case: &Case) -> Self {
        Self {
            name: case.name.clone(),
            method: case.solver.method,
            options: case.ode_options(),
            end_time_s: case.solver.end_time_s,
            output_step_s: case.solver.output_step_s,
            runaway_clearance_multiple: case.stop.runaway_clearance_multiple,
            dry_whip_contact_s: case.stop.dry_whip_contact_s,
            warnings: case.warnings.clone(),
        }
    }
}

/// The state at one pass through the Poincare section (at `RunControl::poincare_probe`, the
/// first probe unless set).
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
    /// Whether a contact was closed.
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
    pub final_state: Vec<f64>,
}

/// Runs the 4-DOF `case`, handing rows and contacts to `sink` as they happen.
///
/// Returns an error only if the sink fails (disk full, say); every other way a run can end is
/// an [`Outcome`] in the summary, with all data up to the stop time recorded.
pub fn run(
    case: &Case,
    sink: &mut dyn RecordSink,
    control: RunControl<'_>,
) -> std::io::Result<RunResult> {
    let mut model = RotorSystem::new(case.eom.clone(), case.stop.runaway_clearance_multiple);
    if case.eom.params.stator_support.is_some() {
        return run_moving_stator(model, case, sink, control);
    }
    run_model(&mut model, &RunSettings::of_case(case), sink, control)
}

/// Runs the 4-DOF `case` whose stator moves: the rotor wrapped in a [`MovingStatorSystem`].
fn run_moving_stator(
    rotor: RotorSystem,
    case: &Case,
    sink: &mut dyn RecordSink,
    control: RunControl<'_>,
) -> std::io::Result<RunResult> {
    let mut settings = RunSettings::of_case(case);
    let Some(mut model) = MovingStatorSystem::new(rotor) else {
        return run_model(
            &mut RotorSystem::new(case.eom.clone(), case.stop.runaway_clearance_multiple),
            &settings,
            sink,
            control,
        );
    };
    settings.options = model.ode_options(&settings.options);
    run_model(&mut model, &settings, sink, control)
}

/// Runs `model` as `settings` say, handing rows and contacts to `sink` as they happen.
///
/// Returns an error only if the sink fails; every other way a run can end is an [`Outcome`]
/// in the summary, with all data up to the stop time recorded.
pub fn run_model<M: Model>(
    model: &mut M,
    settings: &RunSettings,
    sink: &mut dyn RecordSink,
    control: RunControl<'_>,
) -> std::io::Result<RunResult> {
    let started = Instant::now();
    let mut control = control;
    model.set_section(control.poincare_section_rad);
    let ctx = SummaryContext {
        name: &settings.name,
        method: settings.method,
        rtol: settings.options.rtol,
        started,
    };
    let mut poincare = Vec::new();
    let end = settings.end_time_s;
    let y0 = control
        .initial_state
        .take()
        .unwrap_or_else(|| model.initial_state());
    // A continued state, or the steady orbit of a run-down, may start in contact: the contact
    // mode follows the state, and a contact closed at t = 0 is a contact from t = 0.
    model.set_contacts_from_state(&y0);
    let e0 = model.mechanical_energy_j(&y0);
    let mut ext = Extremes::new(&*model, &y0);
    let stators = model.stators().to_vec();
    let mut contacts: Vec<Contacts> = stators.iter().map(|_| Contacts::default()).collect();
    for (i, (c, st)) in contacts.iter_mut().zip(&stators).enumerate() {
        if model.contact_closed(i) {
            let p = model.probe(&y0, st.probe);
            c.begin(i, 0.0, rad_s_to_rpm(model.speed_rad_s(&y0)), &p);
            // The start may be its deepest point (a run-down begun inside the clearance).
            c.deepest(&p, model.penetration_m(&y0, i), st.stiffness_n_per_m);
        }
    }
    let mut breakpoints: Vec<f64> = model
        .breakpoints_s()
        .into_iter()
        .filter(|&b| b > 0.0 && b < end)
        .collect();
    let count_from = control.count_from_s.filter(|&c| c > 0.0 && c < end);
    if let Some(c) = count_from {
        breakpoints.push(c);
        breakpoints.sort_by(f64::total_cmp);
        breakpoints.dedup();
    }
    breakpoints.push(end);
    let mut e0 = e0;
    let mut segment = 0;
    let mut buf = y0.clone();
    let columns = model.columns();
    let mut row = vec![0.0; columns.len()];
    sink.begin(&columns, &stators)?;
    let mut last_progress = Instant::now();
    // The clock is read every CLOCK_EVERY loop passes, not every step: a read costs about 2% of
    // a fig8 step, and 64 steps are a fraction of a millisecond against the 100 ms progress.
    const CLOCK_EVERY: u32 = 64;
    let mut passes_since_clock = 0u32;

    let started_up = UniformGrid::new(0.0, settings.output_step_s, end).and_then(|g| {
        Integrator::new(&*model, settings.method, settings.options.clone(), 0.0, &y0)
            .map(|i| (g, i))
    });
    // The optional second grid; a spacing it cannot use (<= 0) is the same error as the main one.
    let mut dense_grid = match control.dense_record.as_ref() {
        Some(d) => match UniformGrid::new(0.0, d.step_s, end) {
            Ok(g) => Some(g),
            Err(e) => return Err(std::io::Error::other(format!("dense_record: {e}"))),
        },
        None => None,
    };
    if let Some(d) = control.dense_record.as_mut() {
        d.sink.begin(&columns, &stators)?;
    }
    let (mut grid, mut integ) = match started_up {
        Ok(gi) => gi,
        Err(e) => {
            let outcome = Outcome::SolverFailure {
                time_s: 0.0,
                reason: e.to_string(),
            };
            let mut summary = finish(
                &ctx, &*model, &y0, e0, 0.0, outcome, &ext, &contacts, None, 0,
            );
            summary.warnings = settings.warnings.clone();
            return Ok(RunResult {
                summary,
                poincare,
                final_state: y0,
            });
        }
    };
    // A dense record reads the dense output too, so it keeps every step's dense output formed;
    // the main sink still gets rows only if it keeps them.
    let wants_rows = sink.wants_rows();
    if !wants_rows && control.dense_record.is_none() {
        // No row will be asked for: steps skip the dense output unless an event may lie in
        // them. (With rows, nearly every step of a 1 ms grid holds one: announcing each next
        // row saved 1.6% of fig8's instructions, not worth a different rhs-call count.)
        integ.set_next_output_time(f64::INFINITY);
    }
    let outcome = loop {
        let t_stop = breakpoints[segment];
        let step = integ.step(&*model, t_stop);
        // Grid rows up to the current time, from the dense output of the current mode. A
        // non-finite value is never written: the run stops before it.
        let mut bad_row = None;
        while let Some(tg) = grid.next_up_to(integ.t()) {
            if !wants_rows {
                continue;
            }
            if let Err(e) = integ.dense(tg, &mut buf) {
                bad_row = Some((tg, e.to_string()));
                break;
            }
            model.record(tg, &buf, &mut row);
            if !row.iter().all(|v| v.is_finite()) {
                bad_row = Some((
                    tg,
                    format!("the solution became non-finite near t = {tg} s"),
                ));
                break;
            }
            sink.row(&row)?;
        }
        // The second grid's rows likewise: a row it cannot form, or a non-finite one, stops
        // the run as a solver failure instead of leaving a gap in its file.
        if let (Some(g), Some(d), None) = (
            dense_grid.as_mut(),
            control.dense_record.as_mut(),
            bad_row.as_ref(),
        ) {
            while let Some(tg) = g.next_up_to(integ.t()) {
                if let Err(e) = integ.dense(tg, &mut buf) {
                    bad_row = Some((tg, e.to_string()));
                    break;
                }
                model.record(tg, &buf, &mut row);
                if !row.iter().all(|v| v.is_finite()) {
                    bad_row = Some((
                        tg,
                        format!("the solution became non-finite near t = {tg} s"),
                    ));
                    break;
                }
                d.sink.row(&row)?;
            }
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
                match model.event_role(ev.index) {
                    EventRole::Contact { stator } => {
                        let c = &mut contacts[stator];
                        let closed = model.contact_closed(stator);
                        if ev.direction == Direction::Rising && !closed {
                            model.set_contact(stator, true);
                            let speed = rad_s_to_rpm(model.speed_rad_s(&buf));
                            c.begin(stator, t, speed, &model.probe(&buf, stators[stator].probe));
                        } else if ev.direction == Direction::Falling && closed {
                            model.set_contact(stator, false);
                            c.backward_since = None;
                            if let Some(mut rec) = c.open.take() {
                                rec.end_s = t;
                                c.time_in_contact += t - rec.start_s;
                                sink.contact(&rec)?;
                            }
                        }
                        model.contact_switched(stator, &mut buf);
                        integ.restart(&*model, t, &buf);
                    }
                    EventRole::RadiusRate { .. } if ev.direction == Direction::Falling => {
                        ext.consider(&*model, t, &buf);
                        for (i, st) in stators.iter().enumerate() {
                            if model.contact_closed(i) {
                                let p = model.probe(&buf, st.probe);
                                let pen = model.penetration_m(&buf, i);
                                contacts[i].deepest(&p, pen, st.stiffness_n_per_m);
                            }
                        }
                    }
                    EventRole::TorsionRate => ext.consider(&*model, t, &buf),
                    EventRole::Section
                        if ev.direction == Direction::Rising
                            && control
                                .poincare_section_rad
                                .is_some_and(|p| (model.rotor_angle_rad(&buf) - p).cos() > 0.0) =>
                    {
                        let p = model.probe(&buf, control.poincare_probe);
                        poincare.push(PoincarePoint {
                            t_s: t,
                            x_m: p.x_m,
                            y_m: p.y_m,
                            x_dot_m_s: p.x_dot_m_s,
                            y_dot_m_s: p.y_dot_m_s,
                            psi_rad: p.psi_rad,
                            in_contact: (0..stators.len()).any(|i| model.contact_closed(i)),
                        });
                    }
                    EventRole::Runaway { stator } if ev.direction == Direction::Rising => {
                        ext.consider(&*model, t, &buf);
                        break Outcome::Runaway {
                            time_s: t,
                            radius_m: stators[stator].clearance_m
                                * settings.runaway_clearance_multiple,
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
                let reached = breakpoints[segment];
                segment += 1;
                buf.copy_from_slice(integ.y());
                if count_from == Some(reached) {
                    // Counting begins: the audit restarts from zero at the energy here, the
                    // extremes and contacts from this state (a closed contact counts anew).
                    let audit = model.audit_start();
                    buf[audit..].iter_mut().for_each(|v| *v = 0.0);
                    e0 = model.mechanical_energy_j(&buf);
                    ext = Extremes::new(&*model, &buf);
                    for (i, c) in contacts.iter_mut().enumerate() {
                        let open = c.open.take();
                        *c = Contacts::default();
                        if let Some(mut rec) = open {
                            let speed = rad_s_to_rpm(model.speed_rad_s(&buf));
                            rec.start_s = reached;
                            rec.speed_rpm = speed;
                            rec.max_penetration_m = 0.0;
                            rec.max_normal_force_n = 0.0;
                            c.count = 1;
                            c.first = Some((reached, speed));
                            c.open = Some(rec);
                            let st = &stators[i];
                            c.deepest(
                                &model.probe(&buf, st.probe),
                                model.penetration_m(&buf, i),
                                st.stiffness_n_per_m,
                            );
                        }
                    }
                }
                if model.breakpoints_s().contains(&reached) {
                    // A drive breakpoint (the end of the speed ramp): the torque jumps.
                    model.enter_phase(t);
                }
                integ.restart(&*model, t, &buf);
            }
        }
        let y = integ.y();
        model.observe(t, y);
        // Dry whip: a closed contact with backward whirl, sustained.
        let mut whip = None;
        for (i, st) in stators.iter().enumerate() {
            if !model.contact_closed(i) {
                continue;
            }
            let c = &mut contacts[i];
            if whirl(&model.probe(y, st.probe)) == Whirl::Backward {
                let since = *c.backward_since.get_or_insert(t);
                if t - since >= settings.dry_whip_contact_s {
                    whip = Some(since);
                }
            } else {
                c.backward_since = None;
            }
        }
        if let Some(since_s) = whip {
            break Outcome::DryWhip { time_s: t, since_s };
        }
        if control.interrupt.is_some_and(|f| f.load(Ordering::Relaxed)) {
            break Outcome::Interrupted { time_s: t };
        }
        passes_since_clock += 1;
        let clock_due = passes_since_clock >= CLOCK_EVERY;
        if clock_due {
            passes_since_clock = 0;
        }
        if clock_due && last_progress.elapsed().as_secs_f64() > 0.1 {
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
                    speed_rpm: rad_s_to_rpm(model.speed_rad_s(integ.y())),
                    contacts: contacts.iter().map(|c| c.count).sum(),
                });
            }
        }
    };
    let t_final = integ.t();
    buf.copy_from_slice(integ.y());
    ext.consider(&*model, t_final, &buf);
    for (i, st) in stators.iter().enumerate() {
        // A contact still closed at the stop may be at its deepest there (a run stopped in
        // dry whip is pressing into the stator): the stop state counts in the maxima.
        if model.contact_closed(i) {
            let p = model.probe(&buf, st.probe);
            let pen = model.penetration_m(&buf, i);
            contacts[i].deepest(&p, pen, st.stiffness_n_per_m);
        }
        if let Some(mut rec) = contacts[i].open.take() {
            rec.end_s = t_final;
            contacts[i].time_in_contact += t_final - rec.start_s;
            sink.contact(&rec)?;
        }
    }
    let stats = integ.stats();
    let mut summary = finish(
        &ctx,
        &*model,
        &buf,
        e0,
        t_final,
        outcome,
        &ext,
        &contacts,
        Some(stats),
        grid.emitted(),
    );
    summary.warnings = settings.warnings.clone();
    summary.warnings.extend(model.warnings());
    Ok(RunResult {
        summary,
        poincare,
        final_state: buf,
    })
}
