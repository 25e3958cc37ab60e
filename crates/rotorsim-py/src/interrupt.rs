//! Long calls: the work runs on a worker thread with the GIL released, while the calling
//! thread polls Python's signal handlers; a handler that raises (Ctrl-C's `KeyboardInterrupt`)
//! sets the run's interruption flag, the driver stops at its next step, and the exception is
//! re-raised once the worker has returned.

use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::Duration;

/// How often the calling thread looks at Python's signals.
const POLL: Duration = Duration::from_millis(20);

/// Runs `work(flag)` without the GIL; raises what a Python signal handler raised meanwhile.
pub fn interruptible<T, F>(py: Python<'_>, flag: &AtomicBool, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&AtomicBool) -> T + Send,
{
    match interruptible_keeping(py, flag, work) {
        (Some(e), _) => Err(interrupted_with(py, e, None)),
        (None, Some(v)) => Ok(v),
        (None, None) => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "the worker thread stopped without a result",
        )),
    }
}

/// As [`interruptible`], but keeping the work's (partial) result beside what a signal handler
/// raised: (the exception, if one was raised; the result, if the worker returned one).
pub fn interruptible_keeping<T, F>(
    py: Python<'_>,
    flag: &AtomicBool,
    work: F,
) -> (Option<PyErr>, Option<T>)
where
    T: Send,
    F: FnOnce(&AtomicBool) -> T + Send,
{
    let mut raised: Option<PyErr> = None;
    let out = py.allow_threads(|| {
        std::thread::scope(|s| {
            let (tx, rx) = channel();
            s.spawn(move || {
                // The receiver outlives the worker: the scope joins it first.
                let _ = tx.send(work(flag));
            });
            loop {
                match rx.recv_timeout(POLL) {
                    Ok(v) => return Some(v),
                    Err(RecvTimeoutError::Timeout) => {
                        if raised.is_none() {
                            if let Err(e) = Python::with_gil(|py| py.check_signals()) {
                                flag.store(true, Ordering::Relaxed);
                                raised = Some(e);
                            }
                        }
                    }
                    // The worker panicked; the scope re-raises its panic.
                    Err(RecvTimeoutError::Disconnected) => return None,
                }
            }
        })
    });
    (raised, out)
}

/// The exception to raise for a call interrupted by `e` whose partial result is `partial`: a
/// `KeyboardInterrupt` becomes `rotorsim.Interrupted` carrying it as `.raw` (the Python side
/// builds `.result` from it); any other exception is raised as it is.
pub fn interrupted_with(py: Python<'_>, e: PyErr, partial: Option<PyObject>) -> PyErr {
    if !e.is_instance_of::<pyo3::exceptions::PyKeyboardInterrupt>(py) {
        return e;
    }
    let err =
        crate::Interrupted::new_err("interrupted (Ctrl-C): err.result holds the partial result");
    let value = err.value(py);
    let _ = value.setattr("raw", partial.unwrap_or_else(|| py.None()));
    err
}
