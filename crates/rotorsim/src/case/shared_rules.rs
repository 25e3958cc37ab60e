//! The rules both case schemas share, the paper's 4-DOF case and the finite-element
//! start-up: one validator for each shared section (the stator, the solver's common fields,
//! the stop rules), so that the two cannot drift apart. Where they had drifted, the stricter
//! documented rule now applies to both; a value that only the looser old rule of a schema
//! accepted is, for one release, a deprecation warning instead of a new error.

use super::error::CaseError;
use super::schema::{ContactDampingTable, FrictionLawName};
use super::validate::Check;
use crate::model::{FrictionLaw, Stator};

/// Which schema a file is read with: the old, looser rules it accepted differ.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Schema {
    /// The paper's 4-DOF case.
    FourDof,
    /// A finite-element case's start-up sections.
    FiniteElement,
}

/// `strict`'s verdict; where it refuses a value that `old_rule_accepted`, a deprecation
/// warning (pushed on `warnings`) and the value, for this release.
fn deprecated<T>(
    strict: Result<T, CaseError>,
    old_rule_accepted: bool,
    value: T,
    warnings: &mut Vec<String>,
) -> Result<T, CaseError> {
    match strict {
        Err(e) if old_rule_accepted => {
            warnings.push(format!(
                "deprecated: {e}; accepted in this release, refused in the next"
            ));
            Ok(value)
        }
        other => other,
    }
}

/// The stator's fields as both schemas write them.
pub(super) struct StatorFields<'a> {
    pub clearance_m: f64,
    pub stiffness_n_per_m: f64,
    pub friction_coefficient: f64,
    pub friction_law: FrictionLawName,
    pub sliding_velocity_scale_m_s: f64,
    pub contact_damping: &'a ContactDampingTable,
    pub centre_offset_m: [f64; 2],
}

/// A stator checked: `prefix` names its table in messages (`stator`, `stator[0]`). The
/// friction coefficient lies in [0, 2] (the finite-element schema accepted any value >= 0).
pub(super) fn stator(
    c: &Check<'_>,
    prefix: &str,
    s: &StatorFields<'_>,
    schema: Schema,
    warnings: &mut Vec<String>,
) -> Result<Stator, CaseError> {
    let f = |k: &str| format!("{prefix}.{k}");
    let mu = s.friction_coefficient;
    Ok(Stator {
        clearance_m: c.positive(&f("clearance_m"), s.clearance_m, "m")?,
        stiffness_n_per_m: c.positive(&f("stiffness_n_per_m"), s.stiffness_n_per_m, "N/m")?,
        friction_coefficient: deprecated(
            c.within(&f("friction_coefficient"), mu, 0.0, 2.0, false, false),
            schema == Schema::FiniteElement && mu.is_finite() && mu >= 0.0,
            mu,
            warnings,
        )?,
        contact_damping: super::validate_options::contact_damping(c, prefix, s.contact_damping)?,
        centre_offset_m: super::validate_options::centre_offset(
            c,
            prefix,
            s.centre_offset_m,
            s.clearance_m,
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
    })
}

/// The solver fields both schemas have, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct CommonSolver {
    pub rtol: f64,
    pub end_time_s: f64,
    pub output_step_s: f64,
    pub max_step_s: Option<f64>,
}

/// The solver fields both schemas have, as written.
pub(super) struct SolverFields {
    pub rtol: f64,
    pub end_time_s: f64,
    pub output_step_s: f64,
    pub max_step_s: Option<f64>,
    pub event_samples: usize,
    pub max_steps: u64,
}

/// rtol in [1e-14, 1e-2] (the 4-DOF schema accepted (0, 0.1)); end time positive; output
/// step positive, at most the end time and at most 1e9 rows (the finite-element schema asked
/// only that it be positive); max step positive; event samples in [1, 64] (the
/// finite-element schema: at least 1); max steps at least 1 (the finite-element schema: any).
pub(super) fn solver(
    c: &Check<'_>,
    s: &SolverFields,
    schema: Schema,
    warnings: &mut Vec<String>,
) -> Result<CommonSolver, CaseError> {
    let (four_dof, fe) = (schema == Schema::FourDof, schema == Schema::FiniteElement);
    let rtol = deprecated(
        c.within("solver.rtol", s.rtol, 1e-14, 1e-2, false, false),
        four_dof && s.rtol > 0.0 && s.rtol < 0.1,
        s.rtol,
        warnings,
    )?;
    let end = c.positive("solver.end_time_s", s.end_time_s, "s")?;
    let dt = c.positive("solver.output_step_s", s.output_step_s, "s")?;
    let dt = deprecated(
        match (dt > end, end / dt > 1e9) {
            (true, _) => c.fail(
                "solver.output_step_s",
                dt,
                &format!("must not exceed solver.end_time_s = {end} s"),
            ),
            (_, true) => c.fail(
                "solver.output_step_s",
                dt,
                "gives more than 1e9 output rows; use a coarser step",
            ),
            _ => Ok(dt),
        },
        fe,
        dt,
        warnings,
    )?;
    let max_step = match s.max_step_s {
        Some(h) => Some(c.positive("solver.max_step_s", h, "s")?),
        None => None,
    };
    let n = s.event_samples;
    deprecated(
        match (1..=64).contains(&n) {
            true => Ok(n),
            false => c.fail("solver.event_samples", n, "must lie in [1, 64]"),
        },
        fe && n >= 1,
        n,
        warnings,
    )?;
    deprecated(
        match s.max_steps {
            0 => c.fail("solver.max_steps", 0, "must be at least 1"),
            m => Ok(m),
        },
        fe,
        s.max_steps,
        warnings,
    )?;
    Ok(CommonSolver {
        rtol,
        end_time_s: end,
        output_step_s: dt,
        max_step_s: max_step,
    })
}

/// The runaway multiple in (1, 1e6] (the finite-element schema accepted any value > 0) and
/// the dry-whip time > 0.
pub(super) fn stop_rules(
    c: &Check<'_>,
    runaway_clearance_multiple: f64,
    dry_whip_contact_s: f64,
    schema: Schema,
    warnings: &mut Vec<String>,
) -> Result<(f64, f64), CaseError> {
    let r = runaway_clearance_multiple;
    let runaway = deprecated(
        c.within("stop.runaway_clearance_multiple", r, 1.0, 1e6, true, false),
        schema == Schema::FiniteElement && r.is_finite() && r > 0.0,
        r,
        warnings,
    )?;
    let dry = c.positive("stop.dry_whip_contact_s", dry_whip_contact_s, "s")?;
    Ok((runaway, dry))
}
