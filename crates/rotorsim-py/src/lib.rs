//! Python bindings of rotorsim: the native module `rotorsim._native`, wrapped by the Python
//! package `rotorsim` (python/rotorsim), which adds the result types, `to_pandas` and `sweep`.
//!
//! The native side does everything that takes time, with the GIL released: case parsing and
//! validation (errors raised as `rotorsim.CaseError` with the CLI's message), runs (one, or
//! many on all cores in order), sweep files and their points, steady runs, bifurcation sweeps and the modes of finite-element rotors. Long calls run on a worker
//! thread while the calling thread polls Python's signal handlers, so Ctrl-C raises
//! `KeyboardInterrupt` (the module installs no handler of its own).

mod analyses;
mod case;
mod fe;
mod interrupt;
mod linear;
mod run;
mod sweep;

use pyo3::prelude::*;

pyo3::create_exception!(
    rotorsim,
    CaseError,
    pyo3::exceptions::PyValueError,
    "A case that cannot be run: unknown or misspelt field, wrong type, value out of range. \
     The message is the CLI's: the file, the field, the value and what is allowed."
);
pyo3::create_exception!(
    rotorsim,
    SolverError,
    pyo3::exceptions::PyRuntimeError,
    "A run that ended as a fault (solver failure or wall-clock limit). The message is the \
     outcome description of summary.json; `err.result` holds everything computed up to the \
     last good state."
);

pyo3::create_exception!(
    rotorsim,
    Interrupted,
    pyo3::exceptions::PyKeyboardInterrupt,
    "Ctrl-C during a run (a KeyboardInterrupt): the run stopped at its next step, and \
     `err.result` holds what it computed up to there (a Result, or a list of them for \
     run_many; None where a call has no partial result)."
);

/// `all()` on a pool of `workers` threads, or on rayon's global pool (all cores) when None;
/// the message of a pool that cannot be built.
pub(crate) fn on_workers<T: Send>(
    workers: Option<usize>,
    all: impl FnOnce() -> T + Send,
) -> Result<T, String> {
    match workers {
        None => Ok(all()),
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map(|pool| pool.install(all))
            .map_err(|e| e.to_string()),
    }
}

/// The native part of the `rotorsim` package. Use `import rotorsim`, not this module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("CaseError", py.get_type::<CaseError>())?;
    m.add("SolverError", py.get_type::<SolverError>())?;
    m.add("Interrupted", py.get_type::<Interrupted>())?;
    m.add("VERSION", rotorsim::VERSION)?;
    m.add_class::<case::Case>()?;
    m.add_class::<fe::FeCase>()?;
    m.add_class::<sweep::Sweep>()?;
    m.add_function(wrap_pyfunction!(case::builtin_case_names, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::run_many, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::run_point, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::run_points, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::steady, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::bifurcation, m)?)?;
    m.add_function(wrap_pyfunction!(fe::modes, m)?)?;
    m.add_function(wrap_pyfunction!(fe::load, m)?)?;
    m.add_function(wrap_pyfunction!(linear::four_dof_modes, m)?)?;
    m.add_function(wrap_pyfunction!(linear::campbell, m)?)?;
    m.add_function(wrap_pyfunction!(linear::unbalance_response, m)?)?;
    m.add_function(wrap_pyfunction!(linear::critical_speeds, m)?)?;
    m.add_function(wrap_pyfunction!(linear::static_deflection, m)?)?;
    m.add_function(wrap_pyfunction!(linear::bearing, m)?)?;
    m.add_class::<linear::CampbellStudyHandle>()?;
    m.add_class::<linear::FileStudyHandle>()?;
    m.add_function(wrap_pyfunction!(linear::waterfall, m)?)?;
    m.add_class::<linear::WaterfallHandle>()?;
    m.add_class::<linear::UnbalanceStudyHandle>()?;
    Ok(())
}
