//! Flags that several commands share, each declared once with its meaning and its range.

use crate::args::count_flag;
use std::process::ExitCode;

/// `-j/--jobs`: the worker threads of a command that runs many points.
#[derive(clap::Args, Debug, Clone, Copy)]
pub(crate) struct JobsArg {
    /// Worker threads, 1 to 1024 (default: all cores).
    #[arg(short = 'j', long, allow_negative_numbers = true)]
    pub(crate) jobs: Option<i64>,
}

impl JobsArg {
    /// The threads asked for (None: all cores); a value out of range is refused by name.
    pub(crate) fn threads(&self) -> Result<Option<usize>, ExitCode> {
        self.jobs
            .map(|j| count_flag("--jobs", j, 1, 1024))
            .transpose()
    }
}

/// Runs `f` on a pool of `threads` worker threads, or on the global pool (all cores).
pub(crate) fn on_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> anyhow::Result<T> {
    match threads {
        None => Ok(f()),
        Some(n) => Ok(rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()?
            .install(f)),
    }
}
