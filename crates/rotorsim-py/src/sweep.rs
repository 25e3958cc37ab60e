//! `rotorsim.Sweep`, `run_point` and `run_points`: sweep files (the schema of `rotorsim
//! sweep`) expanded by the library, each point handed out as TOML and run into its row of the
//! CLI's table. The rows of one point are the same whichever process runs it: a point carries
//! its base case, overrides and drawn values, so a worker needs neither the sweep file nor its
//! base case file.

use crate::interrupt::interruptible;
use crate::CaseError;
use pyo3::exceptions::{PyIndexError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rayon::prelude::*;
use rotorsim::sweep::{self as rsweep, Cell, ColumnType, Point, PointResult};
use std::sync::atomic::AtomicBool;

/// A checked sweep file: a base case and the keys to vary (grids, zipped groups, Monte Carlo
/// draws), numbered runs from 0 as `rotorsim sweep` numbers them.
///
/// Build one with `Sweep.from_toml(path)` or `Sweep.from_toml_text(text)`; a bad sweep file
/// raises `rotorsim.CaseError` with the CLI's message. `len(sweep)` is the number of runs,
/// `sweep.point(i)` run i as TOML (what `rotorsim.sweep` sends to an executor).
#[pyclass(module = "rotorsim", frozen)]
pub struct Sweep {
    inner: rsweep::Sweep,
}

fn sweep_error(e: &rsweep::SweepError) -> PyErr {
    CaseError::new_err(e.to_string())
}

fn kind_name(kind: ColumnType) -> &'static str {
    match kind {
        ColumnType::Int => "int",
        ColumnType::Float => "float",
        ColumnType::Text => "text",
        ColumnType::Bool => "bool",
    }
}

fn cell_to_py(py: Python<'_>, cell: &Cell) -> PyResult<PyObject> {
    Ok(match cell {
        Cell::Null => py.None(),
        Cell::Int(i) => i.into_pyobject(py)?.into_any().unbind(),
        Cell::Float(f) => f.into_pyobject(py)?.into_any().unbind(),
        Cell::Text(s) => s.into_pyobject(py)?.into_any().unbind(),
        Cell::Bool(b) => b.into_pyobject(py)?.to_owned().into_any().unbind(),
    })
}

fn row_to_py(py: Python<'_>, row: &[Cell]) -> PyResult<Vec<PyObject>> {
    row.iter().map(|c| cell_to_py(py, c)).collect()
}

fn toml_to_py(py: Python<'_>, v: &toml::Value) -> PyResult<PyObject> {
    Ok(match v {
        toml::Value::Integer(i) => i.into_pyobject(py)?.into_any().unbind(),
        toml::Value::Float(f) => f.into_pyobject(py)?.into_any().unbind(),
        toml::Value::Boolean(b) => b.into_pyobject(py)?.to_owned().into_any().unbind(),
        toml::Value::String(s) => s.into_pyobject(py)?.into_any().unbind(),
        other => other.to_string().into_pyobject(py)?.into_any().unbind(),
    })
}

impl Sweep {
    fn checked_index(&self, run_id: u64) -> PyResult<u64> {
        if run_id < self.inner.len() {
            Ok(run_id)
        } else {
            Err(PyIndexError::new_err(format!(
                "run_id = {run_id}: the sweep has runs 0 to {}",
                self.inner.len() - 1
            )))
        }
    }
}

#[pymethods]
impl Sweep {
    /// Reads and checks the sweep file at `path` (a relative `base.case` is relative to it).
    #[staticmethod]
    fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        rsweep::Sweep::from_path(&path)
            .map(|inner| Self { inner })
            .map_err(|e| sweep_error(&e))
    }

    /// Checks sweep-file text; `path` names it in messages and anchors a relative
    /// `base.case` path (the current directory by default).
    #[staticmethod]
    #[pyo3(signature = (text, path = std::path::PathBuf::from("sweep text")))]
    fn from_toml_text(text: &str, path: std::path::PathBuf) -> PyResult<Self> {
        rsweep::Sweep::from_text(text, &path)
            .map(|inner| Self { inner })
            .map_err(|e| sweep_error(&e))
    }

    /// The number of runs.
    fn __len__(&self) -> usize {
        usize::try_from(self.inner.len()).unwrap_or(usize::MAX)
    }

    /// The table's columns as (name, kind), kind one of "int", "float", "text", "bool":
    /// `run_id`, the varied keys, `outcome`, `message`, then the summary's scalars.
    #[getter]
    fn columns(&self) -> Vec<(String, &'static str)> {
        rsweep::columns(&self.inner)
            .into_iter()
            .map(|c| (c.name, kind_name(c.kind)))
            .collect()
    }

    /// The varied keys, in column order.
    #[getter]
    fn parameters(&self) -> Vec<String> {
        self.inner
            .parameters
            .iter()
            .map(|p| p.key.clone())
            .collect()
    }

    /// Columns that measure the machine, not the physics (they differ between reruns).
    #[getter]
    fn wall_clock_columns(&self) -> Vec<&'static str> {
        rsweep::WALL_CLOCK_COLUMNS.to_vec()
    }

    /// The varied values of run `run_id`, in parameter order (random draws depend on the
    /// seed and the run id only).
    fn values(&self, py: Python<'_>, run_id: u64) -> PyResult<Vec<PyObject>> {
        let i = self.checked_index(run_id)?;
        self.inner
            .values(i)
            .iter()
            .map(|v| toml_to_py(py, v))
            .collect()
    }

    /// Run `run_id` as a self-contained point (TOML text: its base case, overrides and
    /// values), for `run_point` in any process.
    fn point(&self, run_id: u64) -> PyResult<String> {
        let i = self.checked_index(run_id)?;
        self.inner
            .point(i)
            .to_toml()
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// The hash of the sweep file (and its base case file), as the CLI's manifest keeps it.
    #[getter]
    fn hash(&self) -> &str {
        &self.inner.hash
    }

    fn __repr__(&self) -> String {
        format!(
            "Sweep(runs={}, parameters={:?})",
            self.inner.len(),
            self.parameters()
        )
    }
}

fn row_of(result: PointResult) -> PyResult<Vec<Cell>> {
    match result {
        PointResult::Row(row) => Ok(row),
        PointResult::Interrupted => Err(PyRuntimeError::new_err(
            "the point was interrupted before it finished",
        )),
    }
}

/// Runs one point (the TOML of `Sweep.point`) and returns its row of the sweep table, cells
/// in column order (None where the CLI's table is empty). A point that fails (an invalid
/// case, a solver failure) is a row with its outcome; only text that is no point raises.
#[pyfunction]
pub fn run_point(py: Python<'_>, point: &str) -> PyResult<Vec<PyObject>> {
    let point = Point::from_toml(point).map_err(|e| PyValueError::new_err(e.to_string()))?;
    let flag = AtomicBool::new(false);
    let result = interruptible(py, &flag, |flag| point.run(None, Some(flag)))?
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    row_to_py(py, &row_of(result)?)
}

/// Runs the points `run_ids` of `sweep` on `workers` threads (all cores when None), rows in
/// the order given, as `rotorsim sweep` runs them.
#[pyfunction]
#[pyo3(signature = (sweep, run_ids, *, workers = None))]
pub fn run_points(
    py: Python<'_>,
    sweep: &Sweep,
    run_ids: Vec<u64>,
    workers: Option<usize>,
) -> PyResult<Vec<Vec<PyObject>>> {
    if workers == Some(0) {
        return Err(PyValueError::new_err(
            "workers = 0: must be at least 1 (or None for all cores)",
        ));
    }
    for &i in &run_ids {
        sweep.checked_index(i)?;
    }
    let inner = &sweep.inner;
    let flag = AtomicBool::new(false);
    let done = interruptible(py, &flag, |flag| {
        let all = || -> Vec<_> {
            run_ids
                .par_iter()
                .with_max_len(1)
                .map(|&i| rsweep::run_point(inner, i, None, Some(flag)))
                .collect()
        };
        crate::on_workers(workers, all)
    })?;
    let done = done.map_err(PyRuntimeError::new_err)?;
    done.into_iter()
        .map(|r| {
            let r = r.map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
            row_to_py(py, &row_of(r)?)
        })
        .collect()
}
