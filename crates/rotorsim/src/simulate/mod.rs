//! The driver loop: steps the integrator, switches the contact mode at every located onset and
//! release, records the 1 ms grid from the dense output, applies the stop rules, and keeps the
//! energy audit.

mod driver;
mod outcome;
mod record;
mod summary;

pub use driver::{run, PoincarePoint, Progress, RunControl, RunResult};
pub use outcome::Outcome;
pub use record::{ContactRecord, MemorySink, RecordSink, Sample, Whirl};
pub use summary::{EnergyAudit, SolverReport, Summary};
