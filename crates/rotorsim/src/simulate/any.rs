//! The transient run of a case of either model: what `run` and every sweep point call.

use super::driver::{run, run_model, RunControl, RunResult};
use super::record::RecordSink;
use crate::case::{AnyCase, CaseError};

/// Why a run of an [`AnyCase`] gave no result.
#[derive(Debug, thiserror::Error)]
pub enum RunFailure {
    /// The model could not be built from the checked case (a finite-element rotor whose
    /// modal reduction cannot be formed, say).
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The sink failed (disk full, say).
    #[error(transparent)]
    Output(#[from] std::io::Error),
}

/// Runs `case`, handing rows and contacts to `sink` as they happen. A finite-element run's
/// summary carries the estimate of its modal reduction's error (with a warning beyond
/// `solver.reduction_tolerance`).
pub fn run_case(
    case: &AnyCase,
    sink: &mut dyn RecordSink,
    control: RunControl<'_>,
) -> Result<RunResult, RunFailure> {
    match case {
        AnyCase::FourDof(c) => Ok(run(c, sink, control)?),
        AnyCase::FiniteElement(fe) => {
            let mut fe = fe.as_ref().clone();
            let mut model = fe.model()?;
            let mut result = run_model(&mut model, &fe.settings, sink, control)?;
            fe.check_reduction(&model, &mut result.summary);
            Ok(result)
        }
    }
}
