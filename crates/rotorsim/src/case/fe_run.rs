//! The start-up transient of a finite-element case: its `[[stator]]`, `[[probe]]`, `[drive]`,
//! `[solver]` and `[stop]` checked and turned into a [`TransientSpec`] and the driver's
//! [`RunSettings`].

use super::error::CaseError;
use super::fe_schema::ReductionName;
use super::fe_validate::FeCase;
use super::schema::{CaseFile, MethodName, StopSection};
use super::shared_rules::{self, Schema};
use super::validate::{Case, Check};
use crate::fe::transient::{self, FeStator, FeTransient, Reduction, TransientSpec};
use crate::fe::FeRotor;
use crate::interface::Model;
use crate::simulate::{RunSettings, Summary};
use crate::units::rpm_to_rad_s;

/// A finite-element case ready for `rotorsim run`.
#[derive(Debug, Clone)]
pub struct FeRun {
    /// The case.
    pub case: FeCase,
    /// The model's description.
    pub spec: TransientSpec,
    /// The driver's settings (tolerances filled in by [`FeRun::model`]).
    pub settings: RunSettings,
    /// The reduction's error estimate above which a run warns (-).
    pub reduction_tolerance: f64,
}

impl FeRun {
    /// Checks the transient sections of `case`.
    pub fn from_case(case: &FeCase) -> Result<Self, CaseError> {
        let c = Check { file: &case.source };
        let cf = &case.file;
        let nodes = case.rotor.shaft.len() + 1;
        let node = |field: &str, n: usize| -> Result<usize, CaseError> {
            if n < nodes {
                Ok(n)
            } else {
                c.fail(
                    field,
                    n,
                    &format!("must be a node of the rotor: 0..={}", nodes - 1),
                )
            }
        };
        let mut warnings = Vec::new();
        let mut stators = Vec::new();
        for (i, s) in cf.stator.iter().enumerate() {
            let f = |k: &str| format!("stator[{i}].{k}");
            stators.push(FeStator {
                node: node(&f("node"), s.node)?,
                contact_radius_m: c.positive(&f("contact_radius_m"), s.contact_radius_m, "m")?,
                stator: shared_rules::stator(
                    &c,
                    &format!("stator[{i}]"),
                    &shared_rules::StatorFields {
                        clearance_m: s.clearance_m,
                        stiffness_n_per_m: s.stiffness_n_per_m,
                        friction_coefficient: s.friction_coefficient,
                        friction_law: s.friction_law,
                        sliding_velocity_scale_m_s: s.sliding_velocity_scale_m_s,
                        contact_damping: &s.contact_damping,
                        centre_offset_m: s.centre_offset_m,
                    },
                    Schema::FiniteElement,
                    &mut warnings,
                )?,
                support: super::validate_options::support_of(
                    &c,
                    &format!("stator[{i}]"),
                    &super::validate_options::SupportFields {
                        mass_kg: s.mass_kg,
                        stiffness: s.support_stiffness_n_per_m,
                        stiffness_x: s.support_stiffness_x_n_per_m,
                        stiffness_y: s.support_stiffness_y_n_per_m,
                        damping: s.support_damping_n_s_per_m,
                        damping_x: s.support_damping_x_n_s_per_m,
                        damping_y: s.support_damping_y_n_s_per_m,
                    },
                )?,
            });
        }
        let mut probe_nodes = Vec::new();
        for (i, p) in cf.probe.iter().enumerate() {
            probe_nodes.push(node(&format!("probe[{i}].node"), p.node)?);
        }
        let drive_section = cf.drive.as_deref().cloned().unwrap_or_default();
        let rotor = FeRotor::new(case.rotor.clone());
        let j = transient::rigid_inertia_kg_m2(&rotor);
        let four_dof = CaseFile {
            drive: drive_section,
            ..CaseFile::default()
        };
        let drive = Case::drive(&c, &four_dof, j)?;
        let load = Case::load(&c, &four_dof)?;
        let s = cf.solver.as_deref().cloned().unwrap_or_default();
        let method = match s.method {
            MethodName::Dop853 => ode::Method::Dop853,
            MethodName::Dopri5 => ode::Method::Dopri5,
            MethodName::Abm => ode::Method::AdamsPece,
            MethodName::Rk4 => {
                return c.fail(
                    "solver.method",
                    "\"rk4\"",
                    "a finite-element start-up needs an adaptive method: dop853, dopri5 or abm",
                )
            }
        };
        let common = shared_rules::solver(
            &c,
            &shared_rules::SolverFields {
                rtol: s.rtol,
                end_time_s: s.end_time_s,
                output_step_s: s.output_step_s,
                max_step_s: s.max_step_s,
                event_samples: s.event_samples,
                max_steps: s.max_steps,
            },
            Schema::FiniteElement,
            &mut warnings,
        )?;
        let (rtol, end, dt) = (common.rtol, common.end_time_s, common.output_step_s);
        let reduction = match s.reduction {
            ReductionName::None => Reduction::None,
            ReductionName::Modal => Reduction::Modal {
                cutoff_rad_s: c.positive(
                    "solver.modal_cutoff_rad_s",
                    s.modal_cutoff_rad_s,
                    "rad/s",
                )?,
                static_correction: s.static_correction,
                gyroscopic_correction: s.gyroscopic_correction,
            },
        };
        let reduction_tolerance = c.positive(
            "solver.reduction_tolerance",
            s.reduction_tolerance,
            "(relative)",
        )?;
        let stop: StopSection = cf.stop.clone().unwrap_or_default();
        let (runaway, dry_whip) = shared_rules::stop_rules(
            &c,
            stop.runaway_clearance_multiple,
            stop.dry_whip_contact_s,
            Schema::FiniteElement,
            &mut warnings,
        )?;
        let options = ode::Options {
            rtol,
            max_step: common.max_step_s.unwrap_or(f64::INFINITY),
            event_samples: s.event_samples,
            max_steps: s.max_steps,
            ..ode::Options::default()
        };
        warnings.extend(transient_warnings(case, &stators, &probe_nodes));
        Ok(Self {
            case: case.clone(),
            spec: TransientSpec {
                rotor: case.rotor.clone(),
                stators,
                probe_nodes,
                drive,
                load,
                reduction,
                runaway_clearance_multiple: runaway,
                gravity_m_s2: c.within(
                    "gravity_m_s2",
                    cf.gravity_m_s2,
                    0.0,
                    100.0,
                    false,
                    false,
                )?,
            },
            settings: RunSettings {
                name: case.name.clone(),
                method,
                options,
                end_time_s: end,
                output_step_s: dt,
                runaway_clearance_multiple: runaway,
                dry_whip_contact_s: dry_whip,
                warnings,
            },
            reduction_tolerance,
        })
    }

    /// The reduction's error estimate for a run of this case that ended with `summary`
    /// (fe/transient/reduction_error.rs): over 24 speeds up to the highest the run reached
    /// (its start, its end, each probe's R_max) and at each probe's R_max speed. `None` for
    /// the full order and for a rotor that never turned; `Err` names why it could not be
    /// solved.
    pub fn reduction_error(
        &self,
        model: &FeTransient,
        summary: &Summary,
    ) -> Option<Result<transient::ReductionError, String>> {
        if matches!(self.spec.reduction, Reduction::None) {
            return None;
        }
        let start = model.initial_state()[model.basis().m + 1].abs();
        let peaks: Vec<f64> = summary
            .probes
            .iter()
            .map(|p| rpm_to_rad_s(p.speed_at_r_max_rpm).abs())
            .collect();
        let top = peaks.iter().fold(
            start.max(rpm_to_rad_s(summary.final_speed_rpm).abs()),
            |a, &b| a.max(b),
        );
        if top == 0.0 {
            // The rotor never turned: no unbalance response to compare.
            return None;
        }
        if !(top.is_finite() && top > 0.0) {
            return Some(Err(format!(
                "no speed to check the reduction at ({top} rad/s)"
            )));
        }
        let grid = 24;
        let mut speeds: Vec<f64> = (1..=grid).map(|i| top * i as f64 / grid as f64).collect();
        speeds.extend(peaks.iter().filter(|&&w| w > 0.0));
        speeds.sort_by(f64::total_cmp);
        speeds.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * *b);
        Some(transient::estimate_reduction_error(
            &self.spec,
            &speeds,
            self.reduction_tolerance,
        ))
    }

    /// Puts the reduction's error estimate for a run that ended with `summary` into it, with a
    /// warning when it exceeds `solver.reduction_tolerance` or could not be solved.
    pub fn check_reduction(&self, model: &FeTransient, summary: &mut Summary) {
        match self.reduction_error(model, summary) {
            None => {}
            Some(Ok(e)) => {
                if e.exceeds_tolerance {
                    summary.warnings.push(format!(
                        "the modal reduction's estimated error {:.2e} (probe {} at {:.0} rpm: the \
                         reduced model's steady unbalance response against the full model's) \
                         exceeds solver.reduction_tolerance = {:e}: raise \
                         solver.modal_cutoff_rad_s, or set solver.reduction = \"none\"",
                        e.relative_error, e.probe, e.speed_rpm, e.tolerance
                    ));
                }
                summary.reduction = Some(e);
            }
            Some(Err(why)) => summary.warnings.push(format!(
                "the modal reduction's error could not be estimated: {why}"
            )),
        }
    }

    /// The probe an analysis at one station reads: its index among the run's probes and its
    /// node, for the probe at `node` (the first probe when `None`). Refused in words when no
    /// probe reports that node, or the rotor has no probe (no [[probe]], disk or stator).
    pub fn probe_at(&self, node: Option<usize>) -> Result<(usize, usize), CaseError> {
        let nodes = self.spec.resolved_probe_nodes();
        let refuse = |field: &str, value: String, allowed: String| CaseError::Invalid {
            file: self.case.source.clone(),
            field: field.into(),
            value,
            allowed,
        };
        let index = match node {
            Some(n) => nodes.iter().position(|&p| p == n).ok_or_else(|| {
                refuse(
                    "--probe-node",
                    n.to_string(),
                    format!("a probed node: one of {nodes:?} (add a [[probe]] for another)"),
                )
            })?,
            None if nodes.is_empty() => {
                return Err(refuse(
                    "probe",
                    "none".into(),
                    "a node to analyse: a [[probe]], a [[disk]] or a [[stator]]".into(),
                ))
            }
            None => 0,
        };
        Ok((index, nodes[index]))
    }

    /// Builds the model, and sets the absolute tolerances for its state layout.
    pub fn model(&mut self) -> Result<FeTransient, CaseError> {
        let model = FeTransient::new(self.spec.clone()).map_err(|e| CaseError::Invalid {
            file: self.case.source.clone(),
            field: "solver.reduction".into(),
            value: format!("{:?}", self.spec.reduction),
            allowed: e.to_string(),
        })?;
        let o = model.ode_options(self.settings.options.rtol);
        self.settings.options.atol = o.atol;
        Ok(model)
    }
}

/// What a start-up of `case` would do that its author likely did not mean: a rotor held by
/// no bearing, and a stator at a node no probe reports (its orbit and clearance are then in
/// no output).
fn transient_warnings(case: &FeCase, stators: &[FeStator], probe_nodes: &[usize]) -> Vec<String> {
    let mut warnings = Vec::new();
    if case.rotor.bearings.is_empty() && case.rotor.elements.is_empty() {
        warnings.push(
            "the rotor has no [[bearing]]: nothing holds it laterally, so its bending modes include rigid-body ones and the start-up's orbits drift; add a bearing (or a support) if the rotor is not meant to be free".to_string(),
        );
    }
    if case.file.gravity_m_s2 == 0.0 {
        for (i, b) in case.rotor.bearings.iter().enumerate() {
            if let Some(f) = b.film() {
                warnings.push(format!(
                    "bearing[{i}] is a fluid film carrying {:.4} N, but the start-up has no gravity_m_s2: its journal runs unloaded about the centre, where a plain bearing whirls at any speed; set gravity_m_s2 = 9.81 for the weight",
                    f.static_load_n
                ));
            }
        }
    }
    for (i, b) in case.rotor.bearings.iter().enumerate() {
        if let Some(f) = b.film() {
            let ld = f.length_m / f.diameter_m;
            if ld > 0.5 {
                warnings.push(format!(
                    "bearing[{i}].fluid_film: L/D = {ld:.3}; the short-bearing theory is meant for L/D up to about 0.5 and overstates the film's load capacity beyond"
                ));
            }
            // The journal is the shaft at the node: an element on either side of it.
            let shaft = &case.rotor.shaft;
            let beside: Vec<f64> = [f.node.checked_sub(1), Some(f.node)]
                .into_iter()
                .flatten()
                .filter_map(|e| shaft.get(e).map(|el| el.outer_diameter_m))
                .collect();
            if !beside.is_empty()
                && beside
                    .iter()
                    .all(|d| (d - f.diameter_m).abs() > 0.01 * f.diameter_m)
            {
                warnings.push(format!(
                    "bearing[{i}].fluid_film.diameter_m = {} differs by more than 1% from the shaft's outer diameter at node {} ({beside:?} m): the journal is usually the shaft there",
                    f.diameter_m, f.node
                ));
            }
        }
    }
    // Without [[probe]] the disks' and stators' nodes are the probes.
    for (i, s) in stators.iter().enumerate() {
        if !probe_nodes.is_empty() && !probe_nodes.contains(&s.node) {
            warnings.push(format!(
                "stator[{i}] at node {n}: no [[probe]] reports node {n}, so no output shows the orbit there against the clearance; add [[probe]] node = {n}",
                n = s.node
            ));
        }
    }
    warnings
}
