//! Steady runs of a finite-element rotor: its start-up model (`fe/transient`) with the rotor
//! angle prescribed at a constant speed, the record at one probe read into the paper rotor's
//! [`Sample`] layout, and the same analysis as a 4-DOF steady run (Poincare set at that probe,
//! full spectrum, orders, whirl, contact pattern).

use super::steady::{analyse, check_options, Recorded, SteadyOptions, SteadyResult};
use crate::case::{CaseError, DriveProfile, DriveSection, FeCase, FeCaseFile, FeRun};
use crate::interface::{Column, Model, StatorInfo};
use crate::simulate::{run_model, ContactRecord, RecordSink, RunControl, Sample};

/// The finite-element case `base` at a constant prescribed speed, long enough for the
/// transient and the record. Its `[drive]` is replaced (a prescribed speed has no motor
/// law); the output step is refined to `samples_per_rev` per revolution where coarser.
pub fn steady_fe_case(base: &FeCaseFile, opts: &SteadyOptions) -> FeCaseFile {
    let mut f = base.clone();
    let f_rot = opts.speed_rpm / 60.0;
    f.drive = Some(Box::new(DriveSection {
        profile: DriveProfile::PrescribedSpeed,
        target_speed_rpm: opts.speed_rpm,
        initial_speed_rpm: opts.speed_rpm,
        ramp_time_s: 0.0,
        ..DriveSection::default()
    }));
    let mut solver = f.solver.take().map(|s| *s).unwrap_or_default();
    solver.end_time_s = (opts.discard_revs + opts.record_revs) / f_rot;
    solver.output_step_s = solver
        .output_step_s
        .min(1.0 / (f_rot * opts.samples_per_rev.max(8) as f64));
    f.solver = Some(Box::new(solver));
    f
}

/// Runs the finite-element case `base` (read from `source`) at constant speed and analyses the
/// record at the probe at `probe_node` (the first probe when `None`; a stator's node or a
/// disk's is a probe unless `[[probe]]` names others). The summary carries the modal
/// reduction's error estimate, as a start-up's does.
pub fn run_steady_fe(
    base: &FeCaseFile,
    source: &str,
    opts: &SteadyOptions,
    probe_node: Option<usize>,
) -> Result<SteadyResult, CaseError> {
    check_options(opts)?;
    if opts.lyapunov {
        return Err(CaseError::Invalid {
            file: source.into(),
            field: "--lyapunov".into(),
            value: "true".into(),
            allowed:
                "is available for the 4-DOF paper rotor only (not yet for finite-element rotors)"
                    .into(),
        });
    }
    let file = steady_fe_case(base, opts);
    let mut run = FeRun::from_case(&FeCase::from_file(&file, source)?)?;
    let (probe, node) = run.probe_at(probe_node)?;
    let mut model = run.model()?.with_probe_velocities();
    let label = model.probes()[probe].label.clone();
    let t0 = opts.discard_revs / (opts.speed_rpm / 60.0);
    let mut sink = ProbeRecord::new(t0, &label);
    let control = RunControl {
        poincare_section_rad: Some(opts.section_rad),
        poincare_probe: probe,
        interrupt: opts.interrupt,
        count_from_s: Some(t0),
        ..RunControl::default()
    };
    let mut result = match run_model(&mut model, &run.settings, &mut sink, control) {
        Ok(r) => r,
        Err(e) => unreachable!("the in-memory record cannot fail: {e}"),
    };
    run.check_reduction(&model, &mut result.summary);
    let clearance_m = run
        .spec
        .stators
        .iter()
        .find(|s| s.node == node)
        .map(|s| s.stator.clearance_m);
    let mut r = analyse(
        Recorded {
            samples: sink.samples,
            contacts: sink.contacts,
            result,
            output_step_s: run.settings.output_step_s,
        },
        opts,
        |_| None,
    );
    r.clearance_m = clearance_m;
    r.probe = Some(label);
    Ok(r)
}

/// Column positions of one probe's motion, and of every stator's contact columns.
#[derive(Debug, Default)]
struct ProbeColumns {
    x: usize,
    y: usize,
    r: usize,
    psi: usize,
    x_dot: Option<usize>,
    y_dot: Option<usize>,
    psi_dot: Option<usize>,
    in_contact: Vec<usize>,
    normal_force: Vec<usize>,
    friction_torque: Vec<usize>,
}

/// Keeps, after `t0`, the record at one probe as [`Sample`]s: its motion, any stator's
/// contact, the stators' normal forces and friction torques summed. The velocities come from
/// the model's probe-velocity columns (`FeTransient::with_probe_velocities`); a record
/// without them (a start-up, whose waterfall reads positions only) gives 0 there.
pub(crate) struct ProbeRecord {
    t0: f64,
    label: String,
    at: Option<ProbeColumns>,
    pub(crate) samples: Vec<Sample>,
    pub(crate) contacts: Vec<ContactRecord>,
}

impl ProbeRecord {
    pub(crate) fn new(t0: f64, label: &str) -> Self {
        Self {
            t0,
            label: label.into(),
            at: None,
            samples: Vec::new(),
            contacts: Vec::new(),
        }
    }
}

impl RecordSink for ProbeRecord {
    fn begin(&mut self, columns: &[Column], _stators: &[StatorInfo]) -> std::io::Result<()> {
        let l = &self.label;
        let find = |name: String| {
            columns
                .iter()
                .position(|c| c.name == name)
                .ok_or_else(|| std::io::Error::other(format!("no column {name}")))
        };
        let all = |prefix: &str, suffix: &str| -> Vec<usize> {
            (0..columns.len())
                .filter(|&i| {
                    columns[i].name.starts_with(prefix) && columns[i].name.ends_with(suffix)
                })
                .collect()
        };
        self.at = Some(ProbeColumns {
            x: find(format!("x_{l}_m"))?,
            y: find(format!("y_{l}_m"))?,
            r: find(format!("r_{l}_m"))?,
            psi: find(format!("psi_{l}_rad"))?,
            x_dot: find(format!("x_dot_{l}_m_s")).ok(),
            y_dot: find(format!("y_dot_{l}_m_s")).ok(),
            psi_dot: find(format!("psi_dot_{l}_rad_s")).ok(),
            in_contact: all("in_contact_", ""),
            normal_force: all("normal_force_", "_n"),
            friction_torque: all("friction_torque_", "_nm"),
        });
        Ok(())
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        let Some(c) = &self.at else {
            return Err(std::io::Error::other("a row before the columns"));
        };
        if row[0] >= self.t0 {
            let sum = |cols: &[usize]| cols.iter().map(|&i| row[i]).sum::<f64>();
            let rate = |col: Option<usize>| col.map_or(0.0, |i| row[i]);
            self.samples.push(Sample {
                t_s: row[0],
                theta_rad: row[1],
                speed_rpm: row[2],
                motor_torque_nm: row[3],
                psi_rad: row[c.psi],
                psi_dot_rad_s: rate(c.psi_dot),
                x_m: row[c.x],
                y_m: row[c.y],
                x_dot_m_s: rate(c.x_dot),
                y_dot_m_s: rate(c.y_dot),
                r_m: row[c.r],
                in_contact: c.in_contact.iter().any(|&i| row[i] != 0.0),
                normal_force_n: sum(&c.normal_force),
                friction_torque_nm: sum(&c.friction_torque),
            });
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
