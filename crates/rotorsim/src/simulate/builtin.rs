//! Built-in cases by name, including the `-scaled` variants, whose clearance comes from a run
//! of their no-rub case (the same rule `rotorsim paper` applies).

use super::{run, NullSink, RunControl};
use crate::case::{self, Case, CaseError, CaseFile, StatorSection};

/// The built-in case `name` (see [`case::builtin_cases`]), or `Ok(None)` when there is none.
/// A `-scaled` variant runs its no-rub case first (seconds) and sets the stator clearance to the
/// paper's ratio of that run's R_max.
pub fn builtin_case(name: &str) -> Result<Option<CaseFile>, CaseError> {
    if let Some(file) = case::paper_case(name) {
        return Ok(Some(file));
    }
    let Some(v) = case::scaled_variant(name) else {
        return Ok(None);
    };
    let (Some(no_rub), Some(mut file)) = (case::paper_case(v.no_rub), case::paper_case(v.rub))
    else {
        return Ok(None);
    };
    let no_rub = Case::from_file(&no_rub, &format!("built-in case {}", v.no_rub))?;
    let summary = run(&no_rub, &mut NullSink, RunControl::default())
        .map_err(|e| CaseError::Invalid {
            file: format!("built-in case {name}"),
            field: "stator.clearance_m".into(),
            value: format!("from the R_max of {}", v.no_rub),
            allowed: format!("a completed run of {} ({e})", v.no_rub),
        })?
        .summary;
    file.name = name.to_string();
    file.stator
        .get_or_insert_with(StatorSection::default)
        .clearance_m = v.clearance_m(summary.r_max_m);
    Ok(Some(file))
}
