//! One run of a sweep: its case from the run index, the run, and its row of the table.

use super::expand::Sweep;
use super::point::Point;
use super::table::{Cell, ColumnSpec, ColumnType};
use crate::simulate::{self, NullSink, RunControl, RunFailure, Summary};
use std::sync::atomic::AtomicBool;

/// The summary's scalars in the table, after `run_id`, the varied values, `outcome` and
/// `message`: (column, type, value from the summary).
type Extract = fn(&Summary) -> Cell;
const SUMMARY_COLUMNS: &[(&str, ColumnType, Extract)] = &[
    ("stop_time_s", ColumnType::Float, |s| {
        Cell::Float(s.stop_time_s)
    }),
    ("r_max_m", ColumnType::Float, |s| Cell::Float(s.r_max_m)),
    ("t_at_r_max_s", ColumnType::Float, |s| {
        Cell::Float(s.t_at_r_max_s)
    }),
    ("speed_at_r_max_rpm", ColumnType::Float, |s| {
        Cell::Float(s.speed_at_r_max_rpm)
    }),
    ("contact_count", ColumnType::Int, |s| int(s.contact_count)),
    ("contact_time_s", ColumnType::Float, |s| {
        Cell::Float(s.contact_time_s)
    }),
    ("first_contact_time_s", ColumnType::Float, |s| {
        opt(s.first_contact_time_s)
    }),
    ("first_contact_speed_rpm", ColumnType::Float, |s| {
        opt(s.first_contact_speed_rpm)
    }),
    ("max_penetration_m", ColumnType::Float, |s| {
        Cell::Float(s.max_penetration_m)
    }),
    ("max_normal_force_n", ColumnType::Float, |s| {
        Cell::Float(s.max_normal_force_n)
    }),
    ("psi_max_abs_rad", ColumnType::Float, |s| {
        Cell::Float(s.psi_max_abs_rad)
    }),
    ("final_speed_rpm", ColumnType::Float, |s| {
        Cell::Float(s.final_speed_rpm)
    }),
    ("energy_motor_work_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.term("motor_work_j"))
    }),
    ("energy_kinetic_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.term("kinetic_j"))
    }),
    ("energy_strain_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.term("strain_j"))
    }),
    ("energy_dissipated_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.dissipated_j())
    }),
    ("energy_cross_coupling_work_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.term("cross_coupling_work_j"))
    }),
    ("energy_friction_work_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.term("friction_work_j"))
    }),
    ("energy_load_work_j", ColumnType::Float, |s| {
        opt(s.energy.get("load_work_j"))
    }),
    ("energy_residual_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.residual_j)
    }),
    ("energy_vibration_scale_j", ColumnType::Float, |s| {
        Cell::Float(s.energy.vibration_scale_j)
    }),
    ("solver_steps", ColumnType::Int, |s| int(s.solver.steps)),
    ("solver_rejected", ColumnType::Int, |s| {
        int(s.solver.rejected)
    }),
    ("solver_rhs_calls", ColumnType::Int, |s| {
        int(s.solver.rhs_calls)
    }),
    ("solver_events", ColumnType::Int, |s| int(s.solver.events)),
    (
        "warnings",
        ColumnType::Int,
        |s| int(s.warnings.len() as u64),
    ),
    ("wall_time_s", ColumnType::Float, |s| {
        Cell::Float(s.wall_time_s)
    }),
];

/// Columns that measure the machine, not the physics: they differ between reruns.
pub const WALL_CLOCK_COLUMNS: &[&str] = &["wall_time_s"];

/// Outcome of a point whose case (base plus its values) is not valid.
pub const INVALID_CASE: &str = "invalid-case";
/// Outcome of a point whose run panicked (a bug): recorded, the sweep goes on.
pub const PANIC: &str = "panic";

fn int(v: u64) -> Cell {
    i64::try_from(v).map_or(Cell::Null, Cell::Int)
}

fn opt(v: Option<f64>) -> Cell {
    v.map_or(Cell::Null, Cell::Float)
}

/// The table's columns for `sweep`: `run_id`, the varied keys, `outcome`, `message`, then
/// the summary's scalars.
pub fn columns(sweep: &Sweep) -> Vec<ColumnSpec> {
    let spec = |name: &str, kind| ColumnSpec {
        name: name.into(),
        kind,
    };
    let mut cols = vec![spec("run_id", ColumnType::Int)];
    cols.extend(sweep.parameters.iter().map(|p| spec(&p.key, p.kind)));
    cols.push(spec("outcome", ColumnType::Text));
    cols.push(spec("message", ColumnType::Text));
    cols.extend(SUMMARY_COLUMNS.iter().map(|(n, k, _)| spec(n, *k)));
    cols
}

/// The cells of the varied values of run `index`.
pub fn value_cells(sweep: &Sweep, index: u64) -> Vec<Cell> {
    cells_of(sweep.values(index))
}

/// Varied values as cells: numbers, booleans and strings as they are, arrays and tables as
/// their TOML text.
fn cells_of(values: Vec<toml::Value>) -> Vec<Cell> {
    values
        .into_iter()
        .map(|v| match v {
            toml::Value::Integer(i) => Cell::Int(i),
            toml::Value::Float(f) => Cell::Float(f),
            toml::Value::Boolean(b) => Cell::Bool(b),
            toml::Value::String(s) => Cell::Text(s),
            other => Cell::Text(other.to_string()),
        })
        .collect()
}

/// What became of one point.
pub enum PointResult {
    /// A row for the table (also for a point that failed).
    Row(Vec<Cell>),
    /// Interrupted: no row; a resumed sweep runs it again.
    Interrupted,
}

/// Runs point `index` of `sweep`. With `keep` a folder, the run's files (time series,
/// contacts, summary, case) go there. Only a failure to write those files is an error;
/// an invalid case, a solver failure or a panic is a row.
pub fn run_point(
    sweep: &Sweep,
    index: u64,
    keep: Option<&std::path::Path>,
    interrupt: Option<&AtomicBool>,
) -> Result<PointResult, crate::output::OutputError> {
    sweep.point(index).run(keep, interrupt)
}

impl Point {
    /// Runs the point, as [`run_point`] does for its run id.
    pub fn run(
        &self,
        keep: Option<&std::path::Path>,
        interrupt: Option<&AtomicBool>,
    ) -> Result<PointResult, crate::output::OutputError> {
        let point = self;
        let mut row = vec![Cell::Int(point.run_id as i64)];
        row.extend(cells_of(point.values.clone()));
        let source = point.source.as_str();
        let case = point
            .base_case()
            .with_overrides(&point.sets, source)
            .and_then(|file| file.validate(source));
        let invalid = |mut row: Vec<Cell>, e: &dyn std::fmt::Display| {
            row.push(Cell::Text(INVALID_CASE.into()));
            row.push(Cell::Text(e.to_string()));
            row.extend(SUMMARY_COLUMNS.iter().map(|_| Cell::Null));
            Ok(PointResult::Row(row))
        };
        let case = match case {
            Ok(c) => c,
            Err(e) => return invalid(row, &e),
        };
        let control = || RunControl {
            max_wall_s: point.max_wall_s,
            interrupt,
            ..RunControl::default()
        };
        let outcome = match keep {
            Some(dir) => {
                std::fs::create_dir_all(dir).map_err(|source| crate::output::OutputError::Io {
                    path: dir.display().to_string(),
                    source,
                })?;
                let mut sink = crate::output::FileSink::create(dir)?;
                let run = catch(|| simulate::run_case(&case, &mut sink, control()));
                if let Some(Ok(result)) = &run {
                    let case_toml = case.case_toml().unwrap_or_default();
                    sink.finish(&result.summary, &case_toml)?;
                }
                run
            }
            None => catch(|| simulate::run_case(&case, &mut NullSink, control())),
        };
        match outcome {
            Some(Ok(result)) => {
                let s = &result.summary;
                if matches!(s.outcome_detail, simulate::Outcome::Interrupted { .. }) {
                    return Ok(PointResult::Interrupted);
                }
                row.push(Cell::Text(s.outcome.clone()));
                row.push(Cell::Text(s.outcome_description.clone()));
                row.extend(SUMMARY_COLUMNS.iter().map(|(_, _, f)| f(s)));
            }
            Some(Err(RunFailure::Case(e))) => return invalid(row, &e),
            Some(Err(RunFailure::Output(e))) => {
                return Err(crate::output::OutputError::Io {
                    path: keep.map(|d| d.display().to_string()).unwrap_or_default(),
                    source: e,
                })
            }
            None => {
                row.push(Cell::Text(PANIC.into()));
                row.push(Cell::Text(
                    "the run panicked (a bug in rotorsim; please report it with the sweep file)"
                        .into(),
                ));
                row.extend(SUMMARY_COLUMNS.iter().map(|_| Cell::Null));
            }
        }
        Ok(PointResult::Row(row))
    }
}

/// Runs `f`, turning a panic into `None`.
fn catch<T>(f: impl FnOnce() -> T) -> Option<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).ok()
}
