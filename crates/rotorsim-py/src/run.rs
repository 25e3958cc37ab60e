//! `run` and `run_many`: transient runs into memory, handed to Python as numpy arrays and the
//! summary as summary.json's text (the Python side parses it, so `result.summary` holds exactly
//! the file's keys, in its order, and its numbers to the last digit).

use crate::case::{case_error, Case};
use crate::interrupt::{interrupted_with, interruptible_keeping};
use numpy::{IntoPyArray, PyArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;
use rotorsim::case::{AnyCase, AnyCaseFile};
use rotorsim::interface::ColumnKind;
use rotorsim::simulate::{self, MemorySink, RunControl, RunFailure, Whirl};
use std::sync::atomic::AtomicBool;

/// One finished run, before it meets Python.
pub struct Recorded {
    /// Column names, kinds and values (empty when the series was not kept).
    columns: Vec<(String, ColumnKind, Vec<f64>)>,
    contacts: Vec<rotorsim::simulate::ContactRecord>,
    summary_json: String,
}

/// The case of a `rotorsim.Case` or a `rotorsim.FeCase` (its start-up sections checked).
pub fn any_case(case: &Bound<'_, PyAny>) -> PyResult<AnyCase> {
    if let Ok(c) = case.downcast::<Case>() {
        return Ok(AnyCase::FourDof(Box::new(c.get().inner.clone())));
    }
    if let Ok(c) = case.downcast::<crate::fe::FeCase>() {
        return c.get().run().map(|r| AnyCase::FiniteElement(Box::new(r)));
    }
    Err(PyTypeError::new_err(format!(
        "expected a rotorsim.Case or rotorsim.FeCase, got {}",
        case.get_type().name()?
    )))
}

/// The case file of a `rotorsim.Case` or a `rotorsim.FeCase`, and where it came from.
pub fn any_file(case: &Bound<'_, PyAny>) -> PyResult<(AnyCaseFile, String)> {
    if let Ok(c) = case.downcast::<Case>() {
        let c = &c.get().inner;
        return Ok((
            AnyCaseFile::FourDof(Box::new(c.file.clone())),
            c.source.clone(),
        ));
    }
    if let Ok(c) = case.downcast::<crate::fe::FeCase>() {
        let (file, source) = c.get().file();
        return Ok((
            AnyCaseFile::FiniteElement(Box::new(file.clone())),
            source.into(),
        ));
    }
    Err(PyTypeError::new_err(format!(
        "expected a rotorsim.Case or rotorsim.FeCase, got {}",
        case.get_type().name()?
    )))
}

fn record(
    case: &AnyCase,
    keep: bool,
    max_wall_s: Option<f64>,
    flag: &AtomicBool,
) -> PyResult<Recorded> {
    let mut sink = MemorySink::default();
    let control = RunControl {
        max_wall_s,
        interrupt: Some(flag),
        ..RunControl::default()
    };
    let result = match simulate::run_case(case, &mut sink, control) {
        Ok(r) => r,
        Err(RunFailure::Case(e)) => return Err(case_error(&e)),
        Err(RunFailure::Output(e)) => unreachable!("the in-memory record cannot fail: {e}"),
    };
    let columns = if keep {
        sink.columns
            .iter()
            .map(|c| {
                let v = sink.column(&c.name).unwrap_or_default();
                (c.name.clone(), c.kind, v)
            })
            .collect()
    } else {
        Vec::new()
    };
    let summary_json = match serde_json::to_string_pretty(&result.summary) {
        Ok(s) => s,
        Err(e) => unreachable!("a summary always serialises: {e}"),
    };
    Ok(Recorded {
        columns,
        contacts: sink.contacts,
        summary_json,
    })
}

/// (names, arrays, summary JSON, contacts dict) for Python.
type PyRun = (Vec<String>, Vec<PyObject>, String, PyObject);

fn to_python(py: Python<'_>, r: Recorded) -> PyResult<PyRun> {
    let mut names = Vec::with_capacity(r.columns.len());
    let mut arrays = Vec::with_capacity(r.columns.len());
    for (name, kind, values) in r.columns {
        names.push(name);
        arrays.push(match kind {
            ColumnKind::Flag => values
                .iter()
                .map(|v| *v != 0.0)
                .collect::<Vec<bool>>()
                .into_pyarray(py)
                .into_any()
                .unbind(),
            ColumnKind::Real => values.into_pyarray(py).into_any().unbind(),
        });
    }
    let c = &r.contacts;
    let contacts = PyDict::new(py);
    let col = |f: fn(&rotorsim::simulate::ContactRecord) -> f64| -> Bound<'_, PyArray1<f64>> {
        c.iter().map(f).collect::<Vec<f64>>().into_pyarray(py)
    };
    contacts.set_item("start_s", col(|c| c.start_s))?;
    contacts.set_item("end_s", col(|c| c.end_s))?;
    contacts.set_item("speed_rpm", col(|c| c.speed_rpm))?;
    contacts.set_item("max_penetration_m", col(|c| c.max_penetration_m))?;
    contacts.set_item("max_normal_force_n", col(|c| c.max_normal_force_n))?;
    let whirl: Vec<&str> = c
        .iter()
        .map(|c| match c.whirl {
            Whirl::Forward => "forward",
            Whirl::Backward => "backward",
        })
        .collect();
    contacts.set_item("whirl", whirl)?;
    contacts.set_item(
        "stator",
        c.iter()
            .map(|c| c.stator as i64)
            .collect::<Vec<i64>>()
            .into_pyarray(py),
    )?;
    Ok((names, arrays, r.summary_json, contacts.into_any().unbind()))
}

/// Runs `case`, a 4-DOF or a finite-element one (GIL released; Ctrl-C raises
/// KeyboardInterrupt). Returns the column names, one numpy array per column, the summary as
/// summary.json text and the contacts.
#[pyfunction]
#[pyo3(signature = (case, *, max_wall_s = None))]
pub fn run(py: Python<'_>, case: &Bound<'_, PyAny>, max_wall_s: Option<f64>) -> PyResult<PyRun> {
    check_wall(max_wall_s)?;
    let flag = AtomicBool::new(false);
    let inner = any_case(case)?;
    match interruptible_keeping(py, &flag, |flag| record(&inner, true, max_wall_s, flag)) {
        (None, Some(r)) => to_python(py, r?),
        (Some(e), partial) => {
            let raw = match partial {
                Some(Ok(r)) => Some(to_python(py, r)?.into_pyobject(py)?.into_any().unbind()),
                _ => None,
            };
            Err(interrupted_with(py, e, raw))
        }
        (None, None) => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "the worker thread stopped without a result",
        )),
    }
}

/// Runs `cases` on `workers` threads (all cores when None), results in the order given;
/// `keep_series=False` keeps only the summaries and contacts.
#[pyfunction]
#[pyo3(signature = (cases, *, keep_series = true, workers = None, max_wall_s = None))]
pub fn run_many(
    py: Python<'_>,
    cases: Vec<Bound<'_, PyAny>>,
    keep_series: bool,
    workers: Option<usize>,
    max_wall_s: Option<f64>,
) -> PyResult<Vec<PyRun>> {
    check_wall(max_wall_s)?;
    if workers == Some(0) {
        return Err(PyValueError::new_err(
            "workers = 0: must be at least 1 (or None for all cores)",
        ));
    }
    let inner = cases
        .iter()
        .map(any_case)
        .collect::<PyResult<Vec<AnyCase>>>()?;
    let flag = AtomicBool::new(false);
    let (raised, done) = interruptible_keeping(py, &flag, |flag| {
        let all = || -> PyResult<Vec<Recorded>> {
            inner
                .par_iter()
                .map(|c| record(c, keep_series, max_wall_s, flag))
                .collect()
        };
        crate::on_workers(workers, all)
    });
    let done = match done {
        Some(d) => d.map_err(pyo3::exceptions::PyRuntimeError::new_err)?,
        None => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "the worker thread stopped without a result",
        )),
    };
    if let Some(e) = raised {
        let raw = match done {
            Ok(runs) => Some(
                runs.into_iter()
                    .map(|r| to_python(py, r))
                    .collect::<PyResult<Vec<PyRun>>>()?
                    .into_pyobject(py)?
                    .into_any()
                    .unbind(),
            ),
            Err(_) => None,
        };
        return Err(interrupted_with(py, e, raw));
    }
    done?.into_iter().map(|r| to_python(py, r)).collect()
}

fn check_wall(max_wall_s: Option<f64>) -> PyResult<()> {
    match max_wall_s {
        Some(m) if !(m.is_finite() && m > 0.0) => Err(PyValueError::new_err(format!(
            "max_wall_s = {m}: must be a finite number of seconds > 0"
        ))),
        _ => Ok(()),
    }
}
