//! `rotorsim.Case`: a validated case, immutable; `with_` returns a modified copy.

use crate::interrupt::interruptible;
use crate::CaseError;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use rotorsim::case::{self as rcase, CaseFile};
use std::sync::atomic::AtomicBool;

/// The CLI's message of a case error, as `rotorsim.CaseError`.
pub fn case_error(e: &rcase::CaseError) -> PyErr {
    CaseError::new_err(e.to_string())
}

/// A validated rotorsim case (the TOML schema of `rotorsim case --print-default`).
///
/// Build one with `Case.default()`, `Case.paper(name)`, `Case.from_toml(path)` or
/// `Case.from_toml_text(text)`; change it with `case.with_(**{"stator.clearance_m": 1.5e-5})`,
/// which returns a validated copy. Invalid input raises `rotorsim.CaseError` with the message
/// the CLI prints.
#[pyclass(module = "rotorsim", frozen)]
#[derive(Clone)]
pub struct Case {
    pub(crate) inner: rcase::Case,
}

impl Case {
    fn validated(file: &CaseFile, source: &str) -> PyResult<Self> {
        rcase::Case::from_file(file, source)
            .map(|inner| Self { inner })
            .map_err(|e| case_error(&e))
    }
}

/// A Python value as TOML: bool, int, float, str, and lists or dicts of them.
pub(crate) fn toml_value(v: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(toml::Value::Integer(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(toml::Value::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(toml::Value::String(v.extract()?));
    }
    if let Ok(d) = v.downcast::<PyDict>() {
        let mut t = toml::map::Map::new();
        for (k, x) in d.iter() {
            t.insert(k.extract()?, toml_value(&x)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items: PyResult<Vec<_>> = v.try_iter()?.map(|x| toml_value(&x?)).collect();
        return Ok(toml::Value::Array(items?));
    }
    // numpy scalars and other numbers: by their float value.
    if let Ok(f) = v.extract::<f64>() {
        return Ok(toml::Value::Float(f));
    }
    Err(PyTypeError::new_err(format!(
        "cannot use a {} as a case value (bool, int, float, str, list or dict)",
        v.get_type().name()?
    )))
}

/// The keyword arguments of `with_` as `--set` strings: `key=<TOML value>`.
pub(crate) fn override_strings(changes: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<String>> {
    let mut sets = Vec::new();
    if let Some(d) = changes {
        for (k, v) in d.iter() {
            let key: String = k.extract()?;
            sets.push(format!("{key}={}", toml_value(&v)?));
        }
    }
    Ok(sets)
}

#[pymethods]
impl Case {
    /// The built-in default case (the paper's Fig. 9, Table 1 data).
    #[staticmethod]
    fn default() -> PyResult<Self> {
        Self::validated(&CaseFile::default(), "built-in default case")
    }

    /// The built-in case `name`, any that `rotorsim run --paper-case` takes (see
    /// `rotorsim.paper_cases()`). A `-scaled` variant runs its no-rub case first (well under
    /// a second) and takes its clearance from that run's R_max, as the CLI does.
    #[staticmethod]
    fn paper(py: Python<'_>, name: &str) -> PyResult<Self> {
        let flag = AtomicBool::new(false);
        let file = interruptible(py, &flag, |_| rotorsim::simulate::builtin_case(name))?
            .map_err(|e| case_error(&e))?;
        match file {
            Some(f) => Self::validated(&f, &format!("built-in case {name}")),
            None => Err(case_error(&rcase::CaseError::Invalid {
                file: "Case.paper".into(),
                field: "name".into(),
                value: name.into(),
                allowed: format!("one of {}", rcase::builtin_case_names()),
            })),
        }
    }

    /// Reads and validates the case file at `path` (TOML).
    #[staticmethod]
    pub(crate) fn from_toml(path: std::path::PathBuf) -> PyResult<Self> {
        let file = rcase::load_case_file(&path).map_err(|e| case_error(&e))?;
        Self::validated(&file, &path.display().to_string())
    }

    /// Parses and validates case-file text; `source` names it in messages.
    #[staticmethod]
    #[pyo3(signature = (text, source = "case text"))]
    fn from_toml_text(text: &str, source: &str) -> PyResult<Self> {
        let file = rcase::parse_case_text(text, source).map_err(|e| case_error(&e))?;
        Self::validated(&file, source)
    }

    /// A validated copy with dotted keys of the schema set, as `--set key=value` does:
    /// `case.with_(**{"stator.clearance_m": 1.5e-5, "solver.method": "dopri5"})`.
    #[pyo3(signature = (**changes))]
    fn with_(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let sets = override_strings(changes)?;
        let source = self.inner.source.as_str();
        let file =
            rcase::apply_overrides(&self.inner.file, &sets, source).map_err(|e| case_error(&e))?;
        Self::validated(&file, source)
    }

    /// The case as TOML, as the CLI writes it to `case.toml` (overrides included).
    fn to_toml(&self) -> PyResult<String> {
        toml::to_string(&self.inner.file)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    /// The case name.
    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    /// Where the case came from (file name, `built-in case ...`), as messages name it.
    #[getter]
    fn source(&self) -> &str {
        &self.inner.source
    }

    /// Legal but suspicious choices in the case, in words (the CLI prints them as warnings).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }

    fn __repr__(&self) -> String {
        format!("Case({:?})", self.inner.name)
    }

    /// Two cases are equal when they describe the same run: the same TOML (which fields
    /// were written by hand, kept for warnings, does not count).
    fn __eq__(&self, other: &Self) -> bool {
        matches!(
            (toml::to_string(&self.inner.file), toml::to_string(&other.inner.file)),
            (Ok(a), Ok(b)) if a == b
        )
    }
}

/// Names and one-line descriptions of every built-in case, in the order of `rotorsim cases`:
/// the paper's seven, `fig4-drive` and the `-scaled` variants.
#[pyfunction]
pub fn builtin_case_names() -> Vec<(String, String)> {
    rcase::builtin_cases()
}
