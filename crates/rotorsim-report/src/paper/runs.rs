//! The runs behind the report: the seven paper cases, their scaled-clearance variants, and
//! each again at a tighter tolerance, executed in parallel.

use super::PaperError;
use rayon::prelude::*;
use rotorsim::case::{Case, CaseFile};
use rotorsim::interface::{Column, StatorInfo};
use rotorsim::output::{prepare_dir, FileSink};
use rotorsim::simulate::{self, ContactRecord, RecordSink, RunControl, Sample, Summary};
use std::path::Path;

/// One run to make.
#[derive(Debug, Clone)]
pub(crate) struct Job {
    /// Directory name under the report directory, and the run's identity.
    pub key: String,
    /// The case file.
    pub file: CaseFile,
    /// Whether to write the run's files and keep its time series for plots.
    pub record: bool,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub(crate) struct RunOutput {
    pub key: String,
    pub case: Case,
    pub summary: Summary,
    pub samples: Vec<Sample>,
    pub contacts: Vec<ContactRecord>,
}

/// Writes files (when recording) and keeps what the plots and claims need.
struct Collect {
    file: Option<FileSink>,
    keep_samples: bool,
    samples: Vec<Sample>,
    contacts: Vec<ContactRecord>,
}

impl RecordSink for Collect {
    fn begin(&mut self, columns: &[Column], stators: &[StatorInfo]) -> std::io::Result<()> {
        match &mut self.file {
            Some(f) => f.begin(columns, stators),
            None => Ok(()),
        }
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        if let Some(f) = &mut self.file {
            f.row(row)?;
        }
        if self.keep_samples {
            // The paper's cases are the 4-DOF rotor, whose rows are samples.
            self.samples.push(Sample::from_row(row));
        }
        Ok(())
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        if let Some(f) = &mut self.file {
            f.contact(c)?;
        }
        self.contacts.push(*c);
        Ok(())
    }
}

fn execute(job: &Job, out_dir: &Path, interrupt: Interrupt) -> Result<RunOutput, PaperError> {
    let mut file = job.file.clone();
    file.name = job.key.clone();
    let case = Case::from_file(&file, &format!("built-in case {}", job.key))?;
    let dir = out_dir.join(&job.key);
    let sink_file = if job.record {
        prepare_dir(&dir, &case.name, true)?;
        Some(FileSink::create(&dir)?)
    } else {
        None
    };
    let mut sink = Collect {
        file: sink_file,
        keep_samples: job.record,
        samples: Vec::new(),
        contacts: Vec::new(),
    };
    let result = simulate::run(
        &case,
        &mut sink,
        RunControl {
            interrupt,
            ..RunControl::default()
        },
    )
    .map_err(|e| PaperError::Io {
        path: dir.display().to_string(),
        source: e,
    })?;
    if let Some(f) = sink.file.take() {
        let toml = toml_text(&case.file);
        f.finish(&result.summary, &toml)?;
    }
    Ok(RunOutput {
        key: job.key.clone(),
        case,
        summary: result.summary,
        samples: sink.samples,
        contacts: sink.contacts,
    })
}

fn toml_text(file: &CaseFile) -> String {
    // Serialising a case file cannot fail (plain data); an empty string is the fallback.
    toml::to_string(file).unwrap_or_default()
}

/// The interruption flag of the runs, if any.
type Interrupt = Option<&'static std::sync::atomic::AtomicBool>;

/// Runs the jobs in parallel; the result order follows the job order. Once `interrupt` is
/// raised every run stops at its next step with its partial results written.
pub(crate) fn run_all(
    jobs: &[Job],
    out_dir: &Path,
    interrupt: Interrupt,
) -> Result<Vec<RunOutput>, PaperError> {
    jobs.par_iter()
        .map(|j| execute(j, out_dir, interrupt))
        .collect()
}
