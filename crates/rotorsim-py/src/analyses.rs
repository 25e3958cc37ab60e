//! `steady` and `bifurcation`: the constant-speed analyses of `rotorsim steady` and
//! `rotorsim bifurcation`, their results as JSON text (parsed on the Python side) and arrays.

use crate::case::case_error;
use crate::interrupt::interruptible;
use numpy::IntoPyArray;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rotorsim::analysis::bifurcation::{sweep, Base, SweepParameter};
use rotorsim::analysis::steady::{run_steady_any, SteadyOptions};
use std::sync::atomic::AtomicBool;

/// A flag for `SteadyOptions::interrupt`, which takes one that lives for the whole program:
/// one byte per call is leaked.
fn static_flag() -> &'static AtomicBool {
    Box::leak(Box::new(AtomicBool::new(false)))
}

fn json<T: serde::Serialize>(v: &T) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}

/// What `steady` and `bifurcation` take besides the case.
fn options(
    speed_rpm: f64,
    discard_revs: f64,
    revs: f64,
    section_rad: f64,
    lyapunov: bool,
    flag: &'static AtomicBool,
) -> PyResult<SteadyOptions> {
    for (name, v, strict) in [
        ("speed_rpm", speed_rpm, true),
        ("revs", revs, true),
        ("discard_revs", discard_revs, false),
    ] {
        let ok = v.is_finite() && if strict { v > 0.0 } else { v >= 0.0 };
        if !ok {
            let bound = if strict { "> 0" } else { ">= 0" };
            return Err(PyValueError::new_err(format!(
                "{name} = {v}: must be a finite number {bound}"
            )));
        }
    }
    if !section_rad.is_finite() {
        return Err(PyValueError::new_err(format!(
            "section_rad = {section_rad}: must be a finite number"
        )));
    }
    Ok(SteadyOptions {
        speed_rpm,
        discard_revs,
        record_revs: revs,
        section_rad,
        lyapunov,
        interrupt: Some(flag),
        ..SteadyOptions::default()
    })
}

/// A constant-speed run of `case`, a 4-DOF or a finite-element one (as `rotorsim steady`),
/// analysed at the probe at `probe_node` of a finite-element rotor (its first probe when
/// None): returns the result as JSON text (summary, Poincare points, orders, classification,
/// Lyapunov exponent) and a dict of arrays (the recorded samples t_s, x_m, y_m, psi_rad, and
/// the full spectrum), and a handle whose `write(dir)` writes the CLI's files.
#[pyfunction]
#[pyo3(signature = (case, speed_rpm, *, discard_revs = 200.0, revs = 200.0, section_rad = 0.0, lyapunov = false, probe_node = None))]
#[allow(clippy::too_many_arguments)] // a Python signature with keyword defaults
pub fn steady(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    speed_rpm: f64,
    discard_revs: f64,
    revs: f64,
    section_rad: f64,
    lyapunov: bool,
    probe_node: Option<usize>,
) -> PyResult<(String, PyObject, crate::linear::FileStudyHandle)> {
    let flag = static_flag();
    let opts = options(speed_rpm, discard_revs, revs, section_rad, lyapunov, flag)?;
    let (file, source) = crate::run::any_file(case)?;
    let r = interruptible(py, flag, |_| {
        run_steady_any(&file, &source, &opts, probe_node)
    })?
    .map_err(|e| case_error(&e))?;
    let arrays = PyDict::new(py);
    let s = &r.samples;
    let col = |f: fn(&rotorsim::simulate::Sample) -> f64| s.iter().map(f).collect::<Vec<f64>>();
    arrays.set_item("t_s", col(|s| s.t_s).into_pyarray(py))?;
    arrays.set_item("x_m", col(|s| s.x_m).into_pyarray(py))?;
    arrays.set_item("y_m", col(|s| s.y_m).into_pyarray(py))?;
    arrays.set_item("psi_rad", col(|s| s.psi_rad).into_pyarray(py))?;
    arrays.set_item("speed_rpm", col(|s| s.speed_rpm).into_pyarray(py))?;
    arrays.set_item(
        "spectrum_frequency_hz",
        r.spectrum.frequency_hz.clone().into_pyarray(py),
    )?;
    arrays.set_item(
        "spectrum_amplitude_m",
        r.spectrum.amplitude.clone().into_pyarray(py),
    )?;
    let text = json(&r)?;
    let name = file.name().to_string();
    let value = serde_json::to_value(&r).unwrap_or_default();
    let handle = crate::linear::FileStudyHandle::new(value, move |dir| {
        rotorsim_report::analyses::write_steady(&r, &name, r.clearance_m, dir)
    });
    Ok((text, arrays.into_any().unbind(), handle))
}

/// A bifurcation sweep of `case` over `param` (speed, clearance or friction), one steady run
/// per value, in parallel (or, with `continuation`, in order from the previous final state).
/// Returns the points as JSON text and a handle whose `write(dir)` writes the CLI's files.
/// `case` is a 4-DOF or a finite-element one (analysed at
/// the probe at `probe_node`, its first when None; its clearance and friction are its first
/// stator's; no continuation).
#[pyfunction]
#[pyo3(signature = (case, param, values, *, speed_rpm = 3000.0, discard_revs = 200.0, revs = 200.0, section_rad = 0.0, lyapunov = false, continuation = false, probe_node = None))]
#[allow(clippy::too_many_arguments)] // a Python signature with keyword defaults
pub fn bifurcation(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    param: &str,
    values: Vec<f64>,
    speed_rpm: f64,
    discard_revs: f64,
    revs: f64,
    section_rad: f64,
    lyapunov: bool,
    continuation: bool,
    probe_node: Option<usize>,
) -> PyResult<(String, crate::linear::FileStudyHandle)> {
    let param = match param {
        "speed" => SweepParameter::Speed,
        "clearance" => SweepParameter::Clearance,
        "friction" => SweepParameter::Friction,
        other => {
            return Err(PyValueError::new_err(format!(
                "param = {other:?}: must be one of \"speed\", \"clearance\", \"friction\""
            )))
        }
    };
    if let Some(v) = values.iter().find(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "values: {v} is not a finite number"
        )));
    }
    let flag = static_flag();
    let first = if param == SweepParameter::Speed {
        values.first().copied().unwrap_or(speed_rpm)
    } else {
        speed_rpm
    };
    let opts = options(first, discard_revs, revs, section_rad, lyapunov, flag)?;
    let (file, source) = crate::run::any_file(case)?;
    let base = Base {
        file: &file,
        source: &source,
        probe_node,
    };
    let points = interruptible(py, flag, |_| {
        sweep(&base, param, &values, &opts, continuation, &|| {})
    })?
    .map_err(|e| case_error(&e))?;
    let text = json(&points)?;
    let name = file.name().to_string();
    let value = serde_json::to_value(&points).unwrap_or_default();
    let handle = crate::linear::FileStudyHandle::new(value, move |dir| {
        rotorsim_report::analyses::write_sweep(&points, param, &name, dir)
    });
    Ok((text, handle))
}
