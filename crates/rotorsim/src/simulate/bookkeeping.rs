//! What the driver keeps while it runs: the extremes at each probe and the contacts at each
//! stator, and the summary made from them at the stop.

use super::outcome::Outcome;
use super::record::{ContactRecord, Whirl};
use super::summary::{ProbeSummary, SolverReport, Summary};
use crate::interface::{Model, ProbeState};
use crate::units::rad_s_to_rpm;
use std::time::Instant;

/// The whirl direction at a probe, relative to the spin there.
pub(crate) fn whirl(p: &ProbeState) -> Whirl {
    Whirl::of(p.x_m, p.y_m, p.x_dot_m_s, p.y_dot_m_s, p.spin_rad_s)
}

/// The largest radius at one probe, with its time and speed.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Extreme {
    pub(crate) r_max: f64,
    pub(crate) t_r_max: f64,
    pub(crate) speed_r_max: f64,
}

/// Extremes located as events: R_max at every probe, |psi|_max over the probes.
pub(crate) struct Extremes {
    pub(crate) probes: Vec<Extreme>,
    pub(crate) psi_max: f64,
}

impl Extremes {
    pub(crate) fn new<M: Model + ?Sized>(model: &M, y0: &[f64]) -> Self {
        let speed = rad_s_to_rpm(model.speed_rad_s(y0));
        Self {
            probes: vec![
                Extreme {
                    r_max: 0.0,
                    t_r_max: 0.0,
                    speed_r_max: speed,
                };
                model.probes().len()
            ],
            psi_max: 0.0,
        }
    }

    /// Takes the state (t, y) into account at every probe.
    pub(crate) fn consider<M: Model + ?Sized>(&mut self, model: &M, t: f64, y: &[f64]) {
        for (i, e) in self.probes.iter_mut().enumerate() {
            let p = model.probe(y, i);
            let r = p.radius_m();
            if r > e.r_max {
                e.r_max = r;
                e.t_r_max = t;
                e.speed_r_max = rad_s_to_rpm(model.speed_rad_s(y));
            }
            self.psi_max = self.psi_max.max(p.psi_rad.abs());
        }
    }
}

/// Contact bookkeeping at one stator.
#[derive(Default)]
pub(crate) struct Contacts {
    pub(crate) open: Option<ContactRecord>,
    pub(crate) count: u64,
    pub(crate) time_in_contact: f64,
    pub(crate) first: Option<(f64, f64)>,
    pub(crate) max_penetration: f64,
    pub(crate) max_normal: f64,
    pub(crate) backward_since: Option<f64>,
}

impl Contacts {
    /// A contact at `stator` begins at time `t`, speed `speed_rpm`, the rotor at probe state
    /// `p`: counted, the first if none was, and its record opened.
    pub(crate) fn begin(&mut self, stator: usize, t: f64, speed_rpm: f64, p: &ProbeState) {
        self.count += 1;
        self.first.get_or_insert((t, speed_rpm));
        self.open = Some(ContactRecord {
            stator,
            start_s: t,
            end_s: t,
            speed_rpm,
            max_penetration_m: 0.0,
            max_normal_force_n: 0.0,
            whirl: whirl(p),
        });
    }

    /// Takes the state at probe `p`, of penetration `pen`, into account as a candidate
    /// deepest penetration (the elastic force k_s pen is recorded with it).
    pub(crate) fn deepest(&mut self, p: &ProbeState, pen: f64, stiffness: f64) {
        let normal = stiffness * pen;
        self.max_penetration = self.max_penetration.max(pen);
        self.max_normal = self.max_normal.max(normal);
        if let Some(c) = &mut self.open {
            if pen > c.max_penetration_m {
                c.max_penetration_m = pen;
                c.max_normal_force_n = normal;
                c.whirl = whirl(p);
            }
        }
    }
}

/// How the run was set up, for the summary.
pub(crate) struct SummaryContext<'a> {
    pub(crate) name: &'a str,
    pub(crate) method: ode::Method,
    pub(crate) rtol: f64,
    pub(crate) started: Instant,
}

/// The summary at the stop (t_final, y).
#[allow(clippy::too_many_arguments)]
pub(crate) fn finish<M: Model + ?Sized>(
    ctx: &SummaryContext<'_>,
    model: &M,
    y: &[f64],
    e0: f64,
    t_final: f64,
    outcome: Outcome,
    ext: &Extremes,
    contacts: &[Contacts],
    stats: Option<ode::Stats>,
    samples: u64,
) -> Summary {
    let stats = stats.unwrap_or_default();
    let first = contacts
        .iter()
        .filter_map(|c| c.first)
        .min_by(|a, b| a.0.total_cmp(&b.0));
    // The top-level keys report the probe with the largest R_max (the first on a tie).
    let top = ext
        .probes
        .iter()
        .copied()
        .reduce(|best, e| if e.r_max > best.r_max { e } else { best })
        .unwrap_or(Extreme {
            r_max: 0.0,
            t_r_max: 0.0,
            speed_r_max: 0.0,
        });
    Summary {
        case: ctx.name.to_string(),
        outcome: outcome.code().into(),
        outcome_description: outcome.describe(),
        outcome_detail: outcome,
        stop_time_s: t_final,
        r_max_m: top.r_max,
        t_at_r_max_s: top.t_r_max,
        speed_at_r_max_rpm: top.speed_r_max,
        contact_count: contacts.iter().map(|c| c.count).sum(),
        contact_time_s: contacts.iter().map(|c| c.time_in_contact).sum(),
        first_contact_time_s: first.map(|f| f.0),
        first_contact_speed_rpm: first.map(|f| f.1),
        max_penetration_m: contacts
            .iter()
            .map(|c| c.max_penetration)
            .fold(0.0, f64::max),
        max_normal_force_n: contacts.iter().map(|c| c.max_normal).fold(0.0, f64::max),
        psi_max_abs_rad: ext.psi_max,
        final_speed_rpm: rad_s_to_rpm(model.speed_rad_s(y)),
        energy: model.energy_audit(y, e0),
        solver: SolverReport {
            method: method_name(ctx.method).into(),
            rtol: ctx.rtol,
            steps: stats.accepted,
            rejected: stats.rejected,
            rhs_calls: stats.rhs_calls,
            events: stats.events,
            restarts: stats.restarts,
        },
        wall_time_s: ctx.started.elapsed().as_secs_f64(),
        samples,
        warnings: Vec::new(),
        final_state: model.reported_state(y),
        final_state_names: model.reported_state_names(),
        probes: model
            .probes()
            .iter()
            .zip(&ext.probes)
            .map(|(p, e)| ProbeSummary {
                probe: p.label.clone(),
                r_max_m: e.r_max,
                t_at_r_max_s: e.t_r_max,
                speed_at_r_max_rpm: e.speed_r_max,
            })
            .collect(),
        reduction: None,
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
