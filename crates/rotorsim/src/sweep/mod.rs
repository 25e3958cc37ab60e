//! Parameter sweeps: a sweep file (a base case and the keys to vary: grids, zipped groups,
//! Monte Carlo draws) expanded into numbered runs, run on all cores or as one shard of a job
//! array, each point's row kept as it finishes (so an interrupted sweep resumes), and a
//! table of results (`sweep.csv`, `sweep.parquet`) with one row per run.

mod draw;
mod expand;
mod point;
mod precheck;
mod row;
mod runner;
mod schema;
mod table;

pub use expand::{Parameter, Sweep};
pub use point::Point;
pub use precheck::{CHECKED_GRID_VALUES, CHECKED_SIGMAS};
pub use row::{columns, run_point, PointResult, INVALID_CASE, PANIC, WALL_CLOCK_COLUMNS};
pub use runner::{merge, run_sweep, Manifest, MergeReport, Shard, SweepOptions, SweepReport};
pub use schema::{BaseSection, DistributionName, ParameterEntry, Scale, SweepFile, SweepSection};
pub use table::{Cell, ColumnSpec, ColumnType, Table};

/// Why a sweep could not be read, run or merged.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The sweep file cannot be read.
    #[error("{file}: {reason}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        reason: String,
    },
    /// The sweep file is not valid TOML of the sweep schema.
    #[error("{file}: {message}")]
    Parse {
        /// The file.
        file: String,
        /// The parser's message.
        message: String,
    },
    /// A field has a value outside what is allowed.
    #[error("{file}: {field} = {value}: expected {allowed}")]
    Invalid {
        /// The file.
        file: String,
        /// The field.
        field: String,
        /// The value found.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// The base case (with its overrides) is not valid.
    #[error(transparent)]
    Case(#[from] crate::case::CaseError),
    /// The output folder was written with another sweep file or shard.
    #[error("{dir} holds another sweep's results ({why}); choose another folder or pass --force to start over")]
    Changed {
        /// The folder.
        dir: String,
        /// What differs.
        why: String,
    },
    /// Writing results failed.
    #[error(transparent)]
    Output(#[from] crate::output::OutputError),
    /// A table file cannot be read or written.
    #[error("{file}: {message}")]
    Table {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// Shards cannot be merged.
    #[error("merge: {0}")]
    Merge(String),
    /// The worker threads cannot be started.
    #[error("cannot start the worker threads: {0}")]
    Threads(String),
}

impl SweepError {
    /// Whether the error is the user's input (exit status 2) rather than a failure (1).
    pub fn is_bad_input(&self) -> bool {
        matches!(
            self,
            Self::Read { .. }
                | Self::Parse { .. }
                | Self::Invalid { .. }
                | Self::Case(_)
                | Self::Changed { .. }
                | Self::Merge(_)
        )
    }
}
