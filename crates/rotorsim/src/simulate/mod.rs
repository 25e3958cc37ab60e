//! The driver loop: steps the integrator, switches the contact mode at every located onset and
//! release, records the 1 ms grid from the dense output, applies the stop rules, and keeps the
//! energy audit.

mod any;
mod bookkeeping;
mod builtin;
mod driver;
mod outcome;
mod record;
mod summary;

pub use crate::interface::EnergyLedger;
pub use any::{run_case, RunFailure};
pub use builtin::builtin_case;
pub use driver::{
    run, run_model, DenseRecord, PoincarePoint, Progress, RunControl, RunResult, RunSettings,
};
pub use outcome::Outcome;
pub use record::{write_csv_row, ContactRecord, MemorySink, NullSink, RecordSink, Sample, Whirl};
pub use summary::{ProbeSummary, SolverReport, Summary};
