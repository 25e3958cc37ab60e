//! `rotorsim.FeCase` and `modes`: finite-element rotors (`model = "finite-element"`) and
//! their damped modes at a speed, as `rotorsim modes`.

use crate::case::{case_error, override_strings};
use crate::interrupt::interruptible;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rotorsim::case::{self as rcase, FeCaseFile};
use rotorsim::fe::{self, FeRotor};
use rotorsim::units::rpm_to_rad_s;
use rotorsim_report::linear_files::ModeRow;
use std::sync::atomic::AtomicBool;

/// A validated finite-element rotor case (`model = "finite-element"`; see examples/rotors/).
///
/// Build one with `FeCase.from_toml(path)` or `FeCase.from_toml_text(text)`; change it with
/// `case.with_(**{"disk[1].width_m": 0.1})` (array entries by index, as `--set`), which
/// returns a validated copy. Invalid input raises `rotorsim.CaseError` with the CLI's message.
#[pyclass(module = "rotorsim", frozen)]
#[derive(Clone)]
pub struct FeCase {
    inner: rcase::FeCase,
}

/// The case checked whole, as `rotorsim check` checks it: the rotor and its start-up sections
/// (stators, probes, drive, solver, stop), so that a bad value is refused where it is set.
fn validated(file: &FeCaseFile, source: &str) -> PyResult<FeCase> {
    let inner = rcase::FeCase::from_file(file, source).map_err(|e| case_error(&e))?;
    rcase::FeRun::from_case(&inner).map_err(|e| case_error(&e))?;
    Ok(FeCase { inner })
}

fn from_text(text: &str, source: &str) -> PyResult<FeCase> {
    let file = rcase::parse_finite_element_case_text(text, source).map_err(|e| case_error(&e))?;
    validated(&file, source)
}

impl FeCase {
    /// The case with its start-up sections (stators, probes, drive, solver, stop) checked.
    pub fn run(&self) -> PyResult<rcase::FeRun> {
        rcase::FeRun::from_case(&self.inner).map_err(|e| case_error(&e))
    }

    /// The case file, and where it came from.
    pub fn file(&self) -> (&FeCaseFile, &str) {
        (&self.inner.file, &self.inner.source)
    }
}

#[pymethods]
impl FeCase {
    /// Reads and validates the finite-element case file at `path` (TOML).
    #[staticmethod]
    pub(crate) fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        let text = rcase::read_case_text(&path).map_err(|e| case_error(&e))?;
        from_text(&text, &path.display().to_string())
    }

    /// Parses and validates finite-element case text; `source` names it in messages.
    #[staticmethod]
    #[pyo3(signature = (text, source = "case text"))]
    fn from_toml_text(text: &str, source: &str) -> PyResult<Self> {
        from_text(text, source)
    }

    /// A validated copy with dotted keys set, as `--set key=value` (`disk[1].width_m`).
    #[pyo3(signature = (**changes))]
    fn with_(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let sets = override_strings(changes)?;
        let source = self.inner.source.as_str();
        let file = rcase::apply_fe_overrides(&self.inner.file, &sets, source)
            .map_err(|e| case_error(&e))?;
        validated(&file, source)
    }

    /// The case as TOML.
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&self.inner.file).map_err(|e| PyRuntimeError::new_err(e.to_string()))
    }

    /// The case name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// Where the case came from, as messages name it.
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }

    fn __repr__(&self) -> String {
        format!("FeCase({:?})", self.inner.name)
    }
}

/// The damped modes of `case` at `speed_rpm`: modes.json's content as JSON text (the same keys
/// as `rotorsim modes` writes), a dict of per-mode arrays, and a handle whose `write(dir)`
/// writes the CLI's files (the lowest 6 modes' shapes drawn).
#[pyfunction]
#[pyo3(signature = (case, speed_rpm = 0.0))]
pub fn modes(
    py: Python<'_>,
    case: &FeCase,
    speed_rpm: f64,
) -> PyResult<(String, PyObject, crate::linear::FileStudyHandle)> {
    if !(speed_rpm.is_finite() && speed_rpm >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "speed_rpm = {speed_rpm}: must be a finite speed >= 0 (rpm)"
        )));
    }
    let description = case.inner.rotor.clone();
    let flag = AtomicBool::new(false);
    let (rotor, res) = interruptible(py, &flag, |_| {
        let rotor = FeRotor::new(description);
        let res = fe::modes(&rotor, rpm_to_rad_s(speed_rpm));
        (rotor, res)
    })?;
    let res = res.map_err(|e| crate::SolverError::new_err(e.to_string()))?;
    let study = rotorsim_report::linear_files::FeModesStudy {
        case: case.inner.name.clone(),
        speed_rpm,
        dofs: rotor.dofs(),
        nodes: rotor.nodes(),
        result: res,
    };
    let json = study.json();
    let res = &study.result;
    let text = serde_json::to_string(&json).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    let rows: Vec<ModeRow> = res.modes.iter().map(ModeRow::of_fe).collect();
    let arrays = crate::linear::mode_arrays(py, &rows)?;
    let handle = crate::linear::FileStudyHandle::new(json, move |dir| study.write(dir, 6));
    Ok((text, arrays.into_any().unbind(), handle))
}

/// Reads and validates the case file at `path` of either model, chosen by its `model` key as
/// every command reads it: a `rotorsim.FeCase` for `model = "finite-element"`, a
/// `rotorsim.Case` otherwise.
#[pyfunction]
pub fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<PyObject> {
    let text = rcase::read_case_text(&path).map_err(|e| case_error(&e))?;
    if rcase::is_finite_element_text(&text) {
        Ok(Py::new(py, FeCase::from_toml(path)?)?.into_any())
    } else {
        Ok(Py::new(py, crate::case::Case::from_toml(path)?)?.into_any())
    }
}
