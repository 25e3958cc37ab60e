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
    match (raised, out) {
        (Some(e), _) => Err(e),
        (None, Some(v)) => Ok(v),
        (None, None) => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "the worker thread stopped without a result",
        )),
    }
}
