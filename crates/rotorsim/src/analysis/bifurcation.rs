//! Bifurcation diagrams: one steady run per value of the speed, the clearance or the friction
//! coefficient (in parallel, or in order with continuation from the previous point's final
//! state, up and back down for hysteresis), each point its Poincare set and classification.
//! Either model: a finite-element rotor's clearance and friction are its first stator's, its
//! points analysed at one probe; continuation is for the 4-DOF rotor.

use super::steady::{run_steady, run_steady_any, SteadyOptions, SteadyResult};
use crate::case::{AnyCaseFile, CaseError, StatorSection};
use rayon::prelude::*;

/// What a bifurcation diagram runs on: the base case (either model), where it came from, and
/// the probe a finite-element rotor's points are analysed at (its first when `None`).
#[derive(Debug, Clone, Copy)]
pub struct Base<'a> {
    /// The case file, overrides applied.
    pub file: &'a AnyCaseFile,
    /// Where it came from, for messages.
    pub source: &'a str,
    /// A finite-element rotor's probe node.
    pub probe_node: Option<usize>,
}

/// The parameter a bifurcation diagram sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepParameter {
    /// Rotor speed (rpm).
    Speed,
    /// Radial clearance (m).
    Clearance,
    /// Friction coefficient (-).
    Friction,
}

impl SweepParameter {
    /// The name on the command line and in folder names: speed, clearance, friction.
    pub fn name(self) -> &'static str {
        match self {
            Self::Speed => "speed",
            Self::Clearance => "clearance",
            Self::Friction => "friction",
        }
    }

    /// The parameter's key with its unit, as the CSV column and JSON field are named: the
    /// case-file key for clearance and friction (a finite-element rotor's first stator's:
    /// `stator[0].clearance_m`), `speed_rpm` for the speed.
    pub fn key(self) -> &'static str {
        match self {
            Self::Speed => "speed_rpm",
            Self::Clearance => "stator.clearance_m",
            Self::Friction => "stator.friction_coefficient",
        }
    }

    /// The unit of the parameter's values ("-" for the friction coefficient).
    pub fn unit(self) -> &'static str {
        match self {
            Self::Speed => "rpm",
            Self::Clearance => "m",
            Self::Friction => "-",
        }
    }

    /// Axis label with unit.
    pub fn label(self) -> &'static str {
        match self {
            Self::Speed => "speed (rpm)",
            Self::Clearance => "clearance (m)",
            Self::Friction => "friction coefficient",
        }
    }
}

/// One point of a sweep.
#[derive(Debug, Clone, serde::Serialize)]
pub struct SweepPoint {
    /// Parameter value.
    pub value: f64,
    /// Classification label.
    pub response: String,
    /// How the run ended.
    pub outcome: String,
    /// Poincare samples (X, Y) in m.
    pub section: Vec<(f64, f64)>,
    /// Contacts in the record.
    pub contacts: usize,
    /// The largest Lyapunov exponent (1/s), if asked for and computed.
    pub lyapunov_1_s: Option<f64>,
}

/// The case of one point: `base` with the parameter at `value` (the speed is an option of
/// the steady run, not of the case).
fn point_file(
    base: &Base<'_>,
    param: SweepParameter,
    value: f64,
) -> Result<AnyCaseFile, CaseError> {
    let mut f = base.file.clone();
    match (&mut f, param) {
        (_, SweepParameter::Speed) => {}
        (AnyCaseFile::FourDof(c), SweepParameter::Clearance) => {
            c.stator
                .get_or_insert_with(StatorSection::default)
                .clearance_m = value
        }
        (AnyCaseFile::FourDof(c), SweepParameter::Friction) => {
            c.stator
                .get_or_insert_with(StatorSection::default)
                .friction_coefficient = value
        }
        (AnyCaseFile::FiniteElement(c), p) => {
            let Some(s) = c.stator.first_mut() else {
                return Err(CaseError::Invalid {
                    file: base.source.into(),
                    field: "stator".into(),
                    value: "none".into(),
                    allowed: format!(
                        "a [[stator]] whose {} the diagram varies (the first one's)",
                        p.name()
                    ),
                });
            };
            if p == SweepParameter::Clearance {
                s.clearance_m = value;
            } else {
                s.friction_coefficient = value;
            }
        }
    }
    Ok(f)
}

/// Continuation starts each point from the previous one's state: the 4-DOF rotor's only.
fn check_continuation(base: &Base<'_>) -> Result<(), CaseError> {
    match base.file {
        AnyCaseFile::FourDof(_) => Ok(()),
        AnyCaseFile::FiniteElement(_) => Err(CaseError::Invalid {
            file: base.source.into(),
            field: "--continue".into(),
            value: "true".into(),
            allowed: "is available for the 4-DOF paper rotor only (not yet for finite-element rotors): each point starts from rest".into(),
        }),
    }
}

/// A bifurcation diagram: a steady run per value, in parallel, or one after another each
/// starting from the previous point's final state (`continuation`, for hysteresis).
pub fn sweep(
    base: &Base<'_>,
    param: SweepParameter,
    values: &[f64],
    opts: &SteadyOptions,
    continuation: bool,
    on_point: &(dyn Fn() + Sync),
) -> Result<Vec<SweepPoint>, CaseError> {
    if continuation {
        check_continuation(base)?;
        Ok(continued(base, param, values, opts, None, on_point)?.0)
    } else {
        values
            .par_iter()
            .map(|&v| steady_point(base, param, v, opts, None, on_point).map(|(p, _)| p))
            .collect()
    }
}

/// A hysteresis run: `values` in order with continuation (the up branch), then back in
/// reverse order continuing from the up branch's last state (the down branch).
pub fn sweep_up_down(
    base: &Base<'_>,
    param: SweepParameter,
    values: &[f64],
    opts: &SteadyOptions,
    on_point: &(dyn Fn() + Sync),
) -> Result<(Vec<SweepPoint>, Vec<SweepPoint>), CaseError> {
    check_continuation(base)?;
    let (up, state) = continued(base, param, values, opts, None, on_point)?;
    let reversed: Vec<f64> = values.iter().rev().copied().collect();
    let (down, _) = continued(base, param, &reversed, opts, state, on_point)?;
    Ok((up, down))
}

/// The points of `values` one after another, each from the previous one's final state (the
/// first from `state`); returns them and the last completed point's final state.
fn continued(
    base: &Base<'_>,
    param: SweepParameter,
    values: &[f64],
    opts: &SteadyOptions,
    mut state: Option<Vec<f64>>,
    on_point: &(dyn Fn() + Sync),
) -> Result<(Vec<SweepPoint>, Option<Vec<f64>>), CaseError> {
    let mut out = Vec::with_capacity(values.len());
    for &v in values {
        let (p, r) = steady_point(base, param, v, opts, state.take(), on_point)?;
        state = (r.summary.outcome == "completed").then_some(r.final_state);
        out.push(p);
    }
    Ok((out, state))
}

/// One steady run of a sweep, at `value`, from `initial` (rest when `None`; the 4-DOF
/// rotor's state only).
fn steady_point(
    base: &Base<'_>,
    param: SweepParameter,
    value: f64,
    opts: &SteadyOptions,
    initial: Option<Vec<f64>>,
    on_point: &(dyn Fn() + Sync),
) -> Result<(SweepPoint, SteadyResult), CaseError> {
    let mut o = opts.clone();
    if o.interrupt
        .is_some_and(|f| f.load(std::sync::atomic::Ordering::Relaxed))
    {
        o.lyapunov = false;
    }
    if param == SweepParameter::Speed {
        o.speed_rpm = value;
    }
    let file = point_file(base, param, value)?;
    let r = match (&file, initial) {
        (AnyCaseFile::FourDof(c), Some(y)) => run_steady(c, &o, Some(y))?,
        _ => run_steady_any(&file, base.source, &o, base.probe_node)?,
    };
    on_point();
    let p = SweepPoint {
        value,
        response: r.response.label(),
        outcome: r.summary.outcome.clone(),
        section: r.poincare.iter().map(|q| (q.x_m, q.y_m)).collect(),
        contacts: r.record_contacts,
        lyapunov_1_s: r.lyapunov.as_ref().map(|l| l.exponent),
    };
    Ok((p, r))
}
