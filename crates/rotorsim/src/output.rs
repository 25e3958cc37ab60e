//! Writing a run's results: files are written under temporary names and renamed when
//! complete, so that no truncated file ever carries a final name.

use crate::interface::{Column, StatorInfo};
use crate::simulate::{write_csv_row, ContactRecord, RecordSink, Summary};
use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Errors while writing results.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The directory holds another case's results.
    #[error("{dir} holds results of case `{other}`; choose another directory or pass --force")]
    OtherCase {
        /// The directory.
        dir: String,
        /// The case found there.
        other: String,
    },
    /// An I/O failure, with the path.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> OutputError + '_ {
    move |source| OutputError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Prepares `dir` for the results of case `name`: creates it, or checks that any results in it
/// belong to the same case (unless `force`).
pub fn prepare_dir(dir: &Path, name: &str, force: bool) -> Result<(), OutputError> {
    fs::create_dir_all(dir).map_err(io_err(dir))?;
    let summary = dir.join("summary.json");
    if !force {
        if let Ok(text) = fs::read_to_string(&summary) {
            let other = serde_json::from_str::<serde_json::Value>(&text)
                .ok()
                .and_then(|v| v.get("case").and_then(|c| c.as_str()).map(String::from))
                .unwrap_or_else(|| "unknown".into());
            if other != name {
                return Err(OutputError::OtherCase {
                    dir: dir.display().to_string(),
                    other,
                });
            }
        }
    }
    Ok(())
}

/// Writes `contents` to `path` through a temporary file and a rename.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<(), OutputError> {
    let tmp = temp_name(path);
    let mut f = File::create(&tmp).map_err(io_err(&tmp))?;
    f.write_all(contents).map_err(io_err(&tmp))?;
    f.sync_all().map_err(io_err(&tmp))?;
    fs::rename(&tmp, path).map_err(io_err(path))
}

fn temp_name(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    path.with_file_name(name)
}

/// Streams the time series and contact log to `timeseries.csv` and `contacts.csv` in a
/// directory, under temporary names until [`FileSink::finish`].
pub struct FileSink {
    dir: PathBuf,
    timeseries: BufWriter<File>,
    contacts: BufWriter<File>,
    /// The recorded columns, from [`RecordSink::begin`].
    columns: Vec<Column>,
    /// Stator labels, when the model names its stators (a `stator` column in contacts.csv).
    stator_labels: Option<Vec<String>>,
    /// Reused row buffer.
    line: String,
}

impl FileSink {
    /// Opens the temporary files in `dir`; their headers follow at [`RecordSink::begin`].
    pub fn create(dir: &Path) -> Result<Self, OutputError> {
        let open = |name: &str| -> Result<BufWriter<File>, OutputError> {
            let path = temp_name(&dir.join(name));
            let f = File::create(&path).map_err(io_err(&path))?;
            Ok(BufWriter::with_capacity(1 << 16, f))
        };
        Ok(Self {
            dir: dir.to_path_buf(),
            timeseries: open("timeseries.csv")?,
            contacts: open("contacts.csv")?,
            columns: Vec::new(),
            stator_labels: None,
            line: String::with_capacity(256),
        })
    }

    /// Flushes, closes and renames the CSV files, then writes `summary.json` and `case.toml`.
    pub fn finish(self, summary: &Summary, case_toml: &str) -> Result<(), OutputError> {
        for (w, name) in [
            (self.timeseries, "timeseries.csv"),
            (self.contacts, "contacts.csv"),
        ] {
            let final_path = self.dir.join(name);
            let tmp = temp_name(&final_path);
            let f = w.into_inner().map_err(|e| OutputError::Io {
                path: tmp.display().to_string(),
                source: e.into_error(),
            })?;
            f.sync_all().map_err(io_err(&tmp))?;
            fs::rename(&tmp, &final_path).map_err(io_err(&final_path))?;
        }
        write_atomic(&self.dir.join("case.toml"), case_toml.as_bytes())?;
        let json = serde_json::to_string_pretty(summary).map_err(|e| OutputError::Io {
            path: "summary.json".into(),
            source: std::io::Error::other(e),
        })?;
        write_atomic(&self.dir.join("summary.json"), json.as_bytes())
    }
}

impl RecordSink for FileSink {
    fn begin(&mut self, columns: &[Column], stators: &[StatorInfo]) -> std::io::Result<()> {
        self.columns = columns.to_vec();
        let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
        writeln!(self.timeseries, "{}", names.join(","))?;
        let named = stators.iter().any(|s| !s.label.is_empty());
        self.stator_labels = named.then(|| stators.iter().map(|s| s.label.clone()).collect());
        let header = if named {
            ContactRecord::CSV_HEADER_WITH_STATOR
        } else {
            ContactRecord::CSV_HEADER
        };
        writeln!(self.contacts, "{header}")
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        self.line.clear();
        write_csv_row(&self.columns, row, &mut self.line);
        self.line.push('\n');
        self.timeseries.write_all(self.line.as_bytes())
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        let label = self
            .stator_labels
            .as_ref()
            .and_then(|l| l.get(c.stator))
            .map(String::as_str);
        writeln!(self.contacts, "{}", c.csv_row_labelled(label))
    }
}
