//! `campbell` and `unbalance_response` on a case of either model: the options checked by the
//! library's requests (the CLI's checks), the results as native objects holding the study,
//! whose `json()` is the CLI's JSON file and whose `write(dir)` writes the CLI's folder.

use crate::interrupt::interruptible;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use rotorsim::linear::{self, AnyLinearRotor, CampbellRequest, UnbalanceRequest};
use rotorsim_report::linear_files::{
    BearingStudy, CampbellStudy, CriticalSpeedStudy, ModeRow, StaticStudy, UnbalanceStudy,
};
use std::sync::atomic::AtomicBool;

fn linear_rotor(case: &Bound<'_, PyAny>) -> PyResult<(AnyLinearRotor, String)> {
    let (file, source) = crate::run::any_file(case)?;
    AnyLinearRotor::of_file(&file, &source).map_err(|e| crate::case::case_error(&e))
}

fn json_text(v: &serde_json::Value) -> PyResult<String> {
    serde_json::to_string(v).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

fn written(r: Result<(), rotorsim_report::paper::PaperError>) -> PyResult<()> {
    r.map_err(|e| pyo3::exceptions::PyOSError::new_err(e.to_string()))
}

/// A Campbell diagram (`rotorsim campbell`): `json()` is campbell.json's text, `write(dir)`
/// writes the CLI's files (campbell.json, campbell.csv, the Campbell and stability plots).
#[pyclass(module = "rotorsim", frozen)]
pub struct CampbellStudyHandle {
    study: CampbellStudy,
}

#[pymethods]
impl CampbellStudyHandle {
    /// campbell.json's content as JSON text.
    fn json(&self) -> PyResult<String> {
        json_text(&self.study.json())
    }

    /// Writes campbell.json, campbell.csv and the plots into `dir` (created if missing).
    fn write(&self, dir: std::path::PathBuf) -> PyResult<()> {
        written(self.study.write(&dir))
    }
}

/// An unbalance response (`rotorsim unbalance-response`): `json()` is
/// unbalance_response.json's text, `write(dir)` writes the CLI's files.
#[pyclass(module = "rotorsim", frozen)]
pub struct UnbalanceStudyHandle {
    study: UnbalanceStudy,
}

#[pymethods]
impl UnbalanceStudyHandle {
    /// unbalance_response.json's content as JSON text.
    fn json(&self) -> PyResult<String> {
        json_text(&self.study.json())
    }

    /// Writes unbalance_response.json and .csv, the Bode plots and the peaks' shapes into
    /// `dir` (created if missing).
    fn write(&self, dir: std::path::PathBuf) -> PyResult<()> {
        written(self.study.write(&dir))
    }
}

/// Writes a study's files into a folder.
type WriteFiles =
    dyn Fn(&std::path::Path) -> Result<(), rotorsim_report::paper::PaperError> + Send + Sync;

/// A critical speed map (`rotorsim critical-speeds`) or a static deflection (`rotorsim
/// static`): `json()` is its JSON file's text, `write(dir)` writes the CLI's files.
#[pyclass(module = "rotorsim", frozen)]
pub struct FileStudyHandle {
    json: serde_json::Value,
    write: Box<WriteFiles>,
}

impl FileStudyHandle {
    /// A handle on a study whose JSON is `json` and whose files `write` writes.
    pub fn new(
        json: serde_json::Value,
        write: impl Fn(&std::path::Path) -> Result<(), rotorsim_report::paper::PaperError>
            + Send
            + Sync
            + 'static,
    ) -> Self {
        Self {
            json,
            write: Box::new(write),
        }
    }
}

#[pymethods]
impl FileStudyHandle {
    /// The JSON file's content as JSON text.
    fn json(&self) -> PyResult<String> {
        json_text(&self.json)
    }

    /// Writes the CLI's files into `dir` (created if missing).
    fn write(&self, dir: std::path::PathBuf) -> PyResult<()> {
        written((self.write)(&dir))
    }
}

fn finite_element(case: &Bound<'_, PyAny>, what: &str) -> PyResult<rotorsim::fe::FeRotor> {
    match linear_rotor(case)? {
        (AnyLinearRotor::FiniteElement(r), _) => Ok(*r),
        (AnyLinearRotor::FourDof(_), name) => Err(PyValueError::new_err(format!(
            "{name}: {what} needs a finite-element rotor (a rotorsim.FeCase)"
        ))),
    }
}

/// The undamped critical speed map of a finite-element `case` (as `rotorsim critical-speeds`),
/// `count` critical speeds per stiffness, with the critical speeds at the bearings' own
/// stiffness.
#[pyfunction]
#[pyo3(signature = (case, *, count = 4))]
pub fn critical_speeds(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    count: i64,
) -> PyResult<FileStudyHandle> {
    let count = usize::try_from(count)
        .ok()
        .filter(|c| (1..=1000).contains(c))
        .ok_or_else(|| PyValueError::new_err(format!("count = {count}: must be 1 to 1000")))?;
    let name = linear_rotor(case)?.1;
    let rotor = finite_element(case, "the critical speed map (its bearings are swept)")?;
    let opts = linear::MapOptions {
        count,
        ..linear::MapOptions::default()
    };
    let flag = AtomicBool::new(false);
    let map = interruptible(py, &flag, |_| linear::critical_speed_map(&rotor, &opts))?
        .map_err(|e| crate::SolverError::new_err(e.to_string()))?;
    let study = CriticalSpeedStudy {
        case: name,
        map,
        bearings: rotor.description().bearings.clone(),
    };
    Ok(FileStudyHandle {
        json: study.json(),
        write: Box::new(move |dir| study.write(dir)),
    })
}

/// The static deflection under gravity of `case` (as `rotorsim static`): a finite-element
/// rotor's with its bearings' reactions, the 4-DOF rotor's sag (M + m_u) g / k.
#[pyfunction]
pub fn static_deflection(case: &Bound<'_, PyAny>) -> PyResult<FileStudyHandle> {
    let (rotor, name) = linear_rotor(case)?;
    let result = match &rotor {
        AnyLinearRotor::FiniteElement(r) => rotorsim::fe::static_deflection(r),
        AnyLinearRotor::FourDof(p) => linear::static_sag(p.as_ref()),
    }
    .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    let study = StaticStudy { case: name, result };
    Ok(FileStudyHandle {
        json: study.json(),
        write: Box::new(move |dir| study.write(dir)),
    })
}

/// A fluid-film bearing of `case` (a finite-element one) alone: its equilibrium and eight
/// coefficients at each of `speeds_rpm`, as `rotorsim bearing` computes them; a bad node or
/// speed raises ValueError with the CLI's message.
#[pyfunction]
pub fn bearing(
    case: &Bound<'_, PyAny>,
    node: i64,
    speeds_rpm: Vec<f64>,
) -> PyResult<FileStudyHandle> {
    let (rotor, name) = linear_rotor(case)?;
    let AnyLinearRotor::FiniteElement(r) = &rotor else {
        return Err(PyValueError::new_err(format!(
            "{name}: bearing takes a finite-element case with a [bearing.fluid_film]; the 4-DOF rotor's film is Tam's linear cross-coupling"
        )));
    };
    let index = linear::fluid_film_request(r.description(), node, &speeds_rpm)
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    let study = BearingStudy::compute(&name, r.description(), index, &speeds_rpm)
        .ok_or_else(|| PyValueError::new_err(format!("{name}: node = {node}: not a fluid film")))?;
    Ok(FileStudyHandle {
        json: study.json(),
        write: Box::new(move |dir| study.write(dir)),
    })
}

/// The Campbell diagram of `case` (a 4-DOF or a finite-element one) from `from_rpm` to `to_rpm`, as
/// `rotorsim campbell` computes it; a bad option raises ValueError with the CLI's message.
#[pyfunction]
#[pyo3(signature = (case, to_rpm, *, steps = 50, modes = None, all_modes = false, modal_basis = None, stability_over_spectrum = false, from_rpm = 0.0))]
#[allow(clippy::too_many_arguments)] // a Python signature with keyword defaults
pub fn campbell(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    to_rpm: f64,
    steps: i64,
    modes: Option<i64>,
    all_modes: bool,
    modal_basis: Option<i64>,
    stability_over_spectrum: bool,
    from_rpm: f64,
) -> PyResult<CampbellStudyHandle> {
    let request = CampbellRequest {
        from_rpm,
        to_rpm,
        steps,
        modes,
        all_modes,
        modal_basis,
        stability_over_spectrum,
    };
    let (rotor, name) = linear_rotor(case)?;
    let dofs = rotor.rotor().dofs();
    let opts = request
        .options(dofs)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let flag = AtomicBool::new(false);
    let (res, wall) = interruptible(py, &flag, |_| {
        let t0 = std::time::Instant::now();
        let res = linear::campbell(rotor.rotor(), &opts);
        (res, t0.elapsed().as_secs_f64())
    })?;
    let res = res.map_err(|e| crate::SolverError::new_err(e.to_string()))?;
    Ok(CampbellStudyHandle {
        study: CampbellStudy {
            case: name,
            dofs,
            from_rpm,
            to_rpm,
            steps: opts.speeds_rad_s.len() - 1,
            campbell: res,
            wall_time_s: wall,
        },
    })
}

/// The steady unbalance response of `case` (a 4-DOF or a finite-element one) at `steps`
/// speeds up to `to_rpm`, as `rotorsim unbalance-response` computes it; a bad option raises
/// ValueError with the CLI's message.
#[pyfunction]
#[pyo3(signature = (case, to_rpm, *, steps = 400, operating_rpm = None, nodes = None, from_rpm = 0.0))]
pub fn unbalance_response(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    to_rpm: f64,
    steps: i64,
    operating_rpm: Option<(f64, f64)>,
    nodes: Option<Vec<usize>>,
    from_rpm: f64,
) -> PyResult<UnbalanceStudyHandle> {
    let request = UnbalanceRequest {
        from_rpm,
        to_rpm,
        steps,
        operating_rpm,
        nodes: nodes.unwrap_or_default(),
    };
    let (rotor, name) = linear_rotor(case)?;
    let opts = request
        .options(&rotor)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    let flag = AtomicBool::new(false);
    let res = interruptible(py, &flag, |_| {
        linear::unbalance_response(rotor.rotor(), &opts)
    })?
    .map_err(|e| crate::SolverError::new_err(e.to_string()))?;
    Ok(UnbalanceStudyHandle {
        study: UnbalanceStudy {
            case: name,
            operating_rpm,
            response: res,
            positions_m: rotor.rotor().station_positions_m(),
        },
    })
}

/// A start-up's waterfall (`rotorsim waterfall`): the spectra as numpy arrays (`arrays()`:
/// `time_s`, `speed_rpm`, `frequency_hz` and `amplitude_m`, one row per window), the run's
/// summary as JSON text (`json()`), and `write(dir)` for the CLI's files.
#[pyclass(module = "rotorsim", frozen)]
pub struct WaterfallHandle {
    case: String,
    run: rotorsim::analysis::waterfall::StartupWaterfall,
}

#[pymethods]
impl WaterfallHandle {
    /// The run's summary and the waterfall's settings (case, probe, window_s) as JSON text.
    fn json(&self) -> PyResult<String> {
        json_text(&serde_json::json!({
            "case": self.case,
            "probe": self.run.probe,
            "window_s": self.run.window_s,
            "summary": self.run.summary,
        }))
    }

    /// The spectra: `time_s`, `speed_rpm` and `frequency_hz` (1-D) and `amplitude_m` (windows x
    /// frequencies), float64.
    fn arrays<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        use numpy::{IntoPyArray, PyArray2};
        let w = &self.run.waterfall;
        let d = pyo3::types::PyDict::new(py);
        d.set_item("time_s", w.time_s.clone().into_pyarray(py))?;
        d.set_item("speed_rpm", w.speed_rpm.clone().into_pyarray(py))?;
        d.set_item("frequency_hz", w.frequency_hz.clone().into_pyarray(py))?;
        let amplitude = PyArray2::from_vec2(py, &w.amplitude_m)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        d.set_item("amplitude_m", amplitude)?;
        Ok(d)
    }

    /// Writes waterfall.csv and the waterfall's figures into `dir` (created if missing).
    fn write(&self, dir: std::path::PathBuf) -> PyResult<()> {
        written(rotorsim_report::analyses::write_waterfall(
            &self.run.waterfall,
            &self.case,
            &dir,
        ))
    }
}

/// The start-up waterfall of `case` (a 4-DOF or a finite-element one, at the probe at
/// `probe_node`, its first when None), as `rotorsim waterfall`: full spectra over 0.5 s
/// windows against speed. A run that stops before one window raises SolverError.
#[pyfunction]
#[pyo3(signature = (case, *, probe_node = None))]
pub fn waterfall(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    probe_node: Option<usize>,
) -> PyResult<WaterfallHandle> {
    let any = crate::run::any_case(case)?;
    let flag = AtomicBool::new(false);
    let run = interruptible(py, &flag, |flag| {
        rotorsim::analysis::waterfall::run_startup_waterfall(&any, probe_node, Some(flag))
    })?
    .map_err(|e| match e {
        rotorsim::simulate::RunFailure::Case(e) => crate::case::case_error(&e),
        rotorsim::simulate::RunFailure::Output(e) => PyRuntimeError::new_err(e.to_string()),
    })?;
    if run.waterfall.time_s.is_empty() {
        return Err(crate::SolverError::new_err(format!(
            "the run ended at t = {} s ({}), before one waterfall window of {} s",
            run.summary.stop_time_s, run.summary.outcome_description, run.window_s
        )));
    }
    Ok(WaterfallHandle {
        case: any.name().to_string(),
        run,
    })
}

/// The modes of the paper's 4-DOF rotor `case` at `speed_rpm`, linearised about steady
/// rotation (as `rotorsim modes --paper-case ...`): modes.json's content as JSON text, a dict
/// of per-mode arrays, and a handle whose `write(dir)` writes the CLI's files.
#[pyfunction]
#[pyo3(signature = (case, speed_rpm = 0.0))]
pub fn four_dof_modes(
    py: Python<'_>,
    case: &Bound<'_, PyAny>,
    speed_rpm: f64,
) -> PyResult<(String, PyObject, FileStudyHandle)> {
    if !(speed_rpm.is_finite() && speed_rpm >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "speed_rpm = {speed_rpm}: must be a finite speed >= 0 (rpm)"
        )));
    }
    let (rotor, name) = linear_rotor(case)?;
    let study = rotorsim_report::linear_files::LinearModesStudy::compute(&rotor, &name, speed_rpm)
        .map_err(|e| crate::SolverError::new_err(e.to_string()))?;
    let rows: Vec<ModeRow> = study.modes.iter().map(ModeRow::of_linear).collect();
    let arrays = mode_arrays(py, &rows)?;
    let text = json_text(&study.json())?;
    let handle = FileStudyHandle::new(study.json(), move |dir| study.write(dir));
    Ok((text, arrays.into_any().unbind(), handle))
}

/// The per-mode arrays of `modes`' results: natural and damped frequency, damping ratio and
/// log decrement (NaN for a real eigenvalue), float64.
pub fn mode_arrays<'py>(
    py: Python<'py>,
    rows: &[ModeRow],
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use numpy::IntoPyArray;
    let arrays = pyo3::types::PyDict::new(py);
    let col = |f: fn(&ModeRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    arrays.set_item(
        "natural_frequency_rad_s",
        col(|m| m.natural_rad_s).into_pyarray(py),
    )?;
    arrays.set_item(
        "damped_frequency_rad_s",
        col(|m| m.damped_rad_s).into_pyarray(py),
    )?;
    arrays.set_item("damping_ratio", col(|m| m.damping_ratio).into_pyarray(py))?;
    arrays.set_item(
        "log_decrement",
        col(|m| m.log_decrement.unwrap_or(f64::NAN)).into_pyarray(py),
    )?;
    Ok(arrays)
}
