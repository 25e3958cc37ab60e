//! The start-up transient of a finite-element case: its `[[stator]]`, `[[probe]]`, `[drive]`,
//! `[solver]` and `[stop]` checked and turned into a [`TransientSpec`] and the driver's
//! [`RunSettings`].

use super::error::CaseError;
use super::fe_schema::ReductionName;
use super::fe_validate::FeCase;
use super::schema::{CaseFile, FrictionLawName, MethodName, StopSection};
use super::validate::{Case, Check};
use crate::fe::transient::{self, FeStator, FeTransient, Reduction, TransientSpec};
use crate::fe::FeRotor;
use crate::model::{FrictionLaw, Stator};
use crate::simulate::RunSettings;

/// A finite-element case ready for `rotorsim run`.
#[derive(Debug, Clone)]
pub struct FeRun {
    /// The case.
    pub case: FeCase,
    /// The model's description.
    pub spec: TransientSpec,
    /// The driver's settings (tolerances filled in by [`FeRun::model`]).
    pub settings: RunSettings,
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
        let mut stators = Vec::new();
        for (i, s) in cf.stator.iter().enumerate() {
            let f = |k: &str| format!("stator[{i}].{k}");
            stators.push(FeStator {
                node: node(&f("node"), s.node)?,
                contact_radius_m: c.positive(&f("contact_radius_m"), s.contact_radius_m, "m")?,
                stator: Stator {
                    clearance_m: c.positive(&f("clearance_m"), s.clearance_m, "m")?,
                    stiffness_n_per_m: c.positive(
                        &f("stiffness_n_per_m"),
                        s.stiffness_n_per_m,
                        "N/m",
                    )?,
                    friction_coefficient: c.non_negative(
                        &f("friction_coefficient"),
                        s.friction_coefficient,
                        "-",
                    )?,
                    friction_law: match s.friction_law {
                        FrictionLawName::Paper => FrictionLaw::Paper,
                        FrictionLawName::Sliding => FrictionLaw::Sliding {
                            velocity_scale_m_s: c.positive(
                                &f("sliding_velocity_scale_m_s"),
                                s.sliding_velocity_scale_m_s,
                                "m/s",
                            )?,
                        },
                    },
                    contact_damping: super::validate_options::contact_damping(
                        &c,
                        &format!("stator[{i}]"),
                        &s.contact_damping,
                    )?,
                    centre_offset_m: super::validate_options::centre_offset(
                        &c,
                        &format!("stator[{i}]"),
                        s.centre_offset_m,
                        s.clearance_m,
                    )?,
                },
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
        let rtol = c.within("solver.rtol", s.rtol, 1e-14, 1e-2, false, false)?;
        let end = c.positive("solver.end_time_s", s.end_time_s, "s")?;
        let dt = c.positive("solver.output_step_s", s.output_step_s, "s")?;
        if let Some(h) = s.max_step_s {
            c.positive("solver.max_step_s", h, "s")?;
        }
        if s.event_samples == 0 {
            return c.fail("solver.event_samples", 0, "must be at least 1");
        }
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
        let stop: StopSection = cf.stop.clone().unwrap_or_default();
        let runaway = c.positive(
            "stop.runaway_clearance_multiple",
            stop.runaway_clearance_multiple,
            "-",
        )?;
        let dry_whip = c.positive("stop.dry_whip_contact_s", stop.dry_whip_contact_s, "s")?;
        let options = ode::Options {
            rtol,
            max_step: s.max_step_s.unwrap_or(f64::INFINITY),
            event_samples: s.event_samples,
            max_steps: s.max_steps,
            ..ode::Options::default()
        };
        let warnings = transient_warnings(case, &stators, &probe_nodes);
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
        })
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
    if case.rotor.bearings.is_empty() {
        warnings.push(
            "the rotor has no [[bearing]]: nothing holds it laterally, so its bending modes include rigid-body ones and the start-up's orbits drift; add a bearing (or a support) if the rotor is not meant to be free".to_string(),
        );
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
