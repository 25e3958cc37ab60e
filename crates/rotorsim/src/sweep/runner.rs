//! Running a sweep (or one shard of it) into a folder, resuming, and merging shards.
//!
//! The folder holds `sweep-manifest.json` (the sweep's hash, run count, shard and columns),
//! `sweep.toml` (the sweep file as run), `runs/<run_id>.csv` (each point's row, written
//! atomically as it finishes: what a resumed sweep skips) and, once every point of the shard
//! has its row, `sweep.csv` and `sweep.parquet`.

use super::expand::Sweep;
use super::row::{columns, run_point, value_cells, PointResult};
use super::table::{Cell, ColumnSpec, Table};
use super::SweepError;
use crate::output::{write_atomic, OutputError};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;

/// The K-th of N interleaved parts of a sweep: runs K-1, K-1+N, K-1+2N, ...
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// Which part, from 1.
    pub k: u64,
    /// How many parts.
    pub n: u64,
}

impl Default for Shard {
    fn default() -> Self {
        Self { k: 1, n: 1 }
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| format!("`{s}`: expected K/N, for example 2/8"))?;
        let k: u64 = k
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: K must be a whole number"))?;
        let n: u64 = n
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: N must be a whole number"))?;
        if n == 0 || k == 0 || k > n {
            return Err(format!("`{s}`: K must be from 1 to N, and N at least 1"));
        }
        Ok(Self { k, n })
    }
}

impl Shard {
    /// The run indices of this shard among `total`.
    pub fn indices(self, total: u64) -> impl Iterator<Item = u64> {
        (self.k - 1..total).step_by(self.n as usize)
    }
}

/// What a sweep folder was written with.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// Hash of the sweep file (and its base case file).
    pub sweep_hash: String,
    /// Runs in the whole sweep.
    pub runs: u64,
    /// The shard this folder holds, `K/N` (`1/1` for a whole or merged sweep).
    pub shard: String,
    /// The table's columns.
    pub columns: Vec<ColumnSpec>,
}

/// How to run a sweep.
#[derive(Default)]
pub struct SweepOptions<'a> {
    /// The output folder.
    pub out_dir: PathBuf,
    /// Which part to run.
    pub shard: Shard,
    /// Keep each run's files (time series, contacts, summary) in `runs/<run_id>/`.
    pub keep_timeseries: bool,
    /// Start over in a folder written with another sweep file or shard.
    pub force: bool,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// Stop (finishing no further point) when this becomes true.
    pub interrupt: Option<&'a AtomicBool>,
    /// Called after each point with (points done in this shard, points in this shard).
    pub progress: Option<&'a (dyn Fn(usize, usize) + Sync)>,
}

/// What a sweep did.
#[derive(Debug, Clone)]
pub struct SweepReport {
    /// Points in this shard.
    pub points: usize,
    /// Points already complete in the folder, skipped.
    pub skipped: usize,
    /// Points run now.
    pub ran: usize,
    /// Whether it was interrupted (then no table is written).
    pub interrupted: bool,
    /// The shard's table, when every point has its row.
    pub table: Option<Table>,
    /// Rows whose outcome is not `completed`, `runaway` or `dry-whip`: (run id, outcome).
    pub failed: Vec<(u64, String)>,
}

const MANIFEST: &str = "sweep-manifest.json";

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SweepError + '_ {
    move |source| {
        SweepError::Output(OutputError::Io {
            path: path.display().to_string(),
            source,
        })
    }
}

fn row_path(dir: &Path, index: u64) -> PathBuf {
    dir.join("runs").join(format!("{index:06}.csv"))
}

/// Runs the points of `opts.shard` of `sweep` not yet complete in `opts.out_dir`, then
/// writes the shard's table.
pub fn run_sweep(sweep: &Sweep, opts: &SweepOptions<'_>) -> Result<SweepReport, SweepError> {
    let dir = &opts.out_dir;
    let cols = columns(sweep);
    let manifest = Manifest {
        sweep_hash: sweep.hash.clone(),
        runs: sweep.len(),
        shard: opts.shard.to_string(),
        columns: cols.clone(),
    };
    prepare(dir, &manifest, opts.force)?;
    std::fs::create_dir_all(dir.join("runs")).map_err(io(dir))?;
    write_atomic(&dir.join("sweep.toml"), sweep.text.as_bytes())?;
    write_atomic(&dir.join(MANIFEST), json(&manifest)?.as_bytes())?;

    let indices: Vec<u64> = opts.shard.indices(sweep.len()).collect();
    let pending: Vec<u64> = indices
        .iter()
        .copied()
        .filter(|&i| read_row(sweep, &cols, dir, i).is_none())
        .collect();
    let skipped = indices.len() - pending.len();
    let done = AtomicUsize::new(skipped);
    let ran = AtomicUsize::new(0);
    let first_error: Mutex<Option<SweepError>> = Mutex::new(None);
    let stop = || opts.interrupt.is_some_and(|f| f.load(Ordering::SeqCst));
    let work = |i: u64| {
        if stop() || first_error.lock().map_or(true, |e| e.is_some()) {
            return;
        }
        let keep = opts
            .keep_timeseries
            .then(|| dir.join("runs").join(format!("{i:06}")));
        let written = run_point(sweep, i, keep.as_deref(), opts.interrupt)
            .map_err(SweepError::Output)
            .and_then(|result| match result {
                PointResult::Row(row) => {
                    let table = Table {
                        columns: cols.clone(),
                        rows: vec![row],
                    };
                    write_atomic(&row_path(dir, i), table.to_csv().as_bytes())?;
                    ran.fetch_add(1, Ordering::SeqCst);
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    if let Some(p) = opts.progress {
                        p(n, indices.len());
                    }
                    Ok(())
                }
                PointResult::Interrupted => Ok(()),
            });
        if let Err(e) = written {
            if let Ok(mut slot) = first_error.lock() {
                slot.get_or_insert(e);
            }
        }
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.threads.unwrap_or(0))
        .build()
        .map_err(|e| SweepError::Threads(e.to_string()))?;
    // One point per task, so that a slow point never holds up a block of others.
    pool.install(|| pending.par_iter().with_max_len(1).for_each(|&i| work(i)));
    if let Some(e) = first_error.into_inner().ok().flatten() {
        return Err(e);
    }
    let mut report = SweepReport {
        points: indices.len(),
        skipped,
        ran: ran.load(Ordering::SeqCst),
        interrupted: stop(),
        table: None,
        failed: Vec::new(),
    };
    if report.interrupted {
        return Ok(report);
    }
    let mut rows = Vec::with_capacity(indices.len());
    for &i in &indices {
        let row = read_row(sweep, &cols, dir, i).ok_or_else(|| SweepError::Table {
            file: row_path(dir, i).display().to_string(),
            message: "the row written a moment ago cannot be read back".into(),
        })?;
        rows.push(row);
    }
    let table = Table {
        columns: cols,
        rows,
    };
    report.failed = failed_rows(&table);
    write_tables(dir, &table)?;
    report.table = Some(table);
    Ok(report)
}

/// Checks the folder against the manifest: a folder written with another sweep file or
/// shard is refused, or cleared with `force`.
fn prepare(dir: &Path, manifest: &Manifest, force: bool) -> Result<(), SweepError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let path = dir.join(MANIFEST);
    let Ok(text) = std::fs::read_to_string(&path) else {
        return Ok(());
    };
    let old: Option<Manifest> = serde_json::from_str(&text).ok();
    let same = old.as_ref().is_some_and(|m| m == manifest);
    if same {
        return Ok(());
    }
    if !force {
        let why = match &old {
            Some(m) if m.sweep_hash != manifest.sweep_hash => {
                "the sweep file (or its base case file) changed since it was written".to_string()
            }
            Some(m) if m.shard != manifest.shard => {
                format!("it holds shard {}, not {}", m.shard, manifest.shard)
            }
            Some(_) => "it was written by another version of rotorsim".into(),
            None => format!("its {MANIFEST} cannot be read"),
        };
        return Err(SweepError::Changed {
            dir: dir.display().to_string(),
            why,
        });
    }
    for name in ["runs", "sweep.csv", "sweep.parquet", MANIFEST] {
        let p = dir.join(name);
        let removed = if p.is_dir() {
            std::fs::remove_dir_all(&p)
        } else {
            std::fs::remove_file(&p)
        };
        if let Err(e) = removed {
            if e.kind() != std::io::ErrorKind::NotFound {
                return Err(io(&p)(e));
            }
        }
    }
    Ok(())
}

/// The row of run `i` in the folder, if it is there, complete and of this sweep (the run
/// id and varied values as the sweep says); otherwise the point is to be run.
fn read_row(sweep: &Sweep, cols: &[ColumnSpec], dir: &Path, i: u64) -> Option<Vec<Cell>> {
    let path = row_path(dir, i);
    let text = std::fs::read_to_string(&path).ok()?;
    let mut table = Table::from_csv(&text, cols, &path.display().to_string()).ok()?;
    let row = table.rows.pop().filter(|_| table.rows.is_empty())?;
    let values = value_cells(sweep, i);
    let ok = row.first() == Some(&Cell::Int(i as i64)) && row[1..=values.len()] == values[..];
    ok.then_some(row)
}

fn json<T: Serialize>(value: &T) -> Result<String, SweepError> {
    serde_json::to_string_pretty(value).map_err(|e| SweepError::Table {
        file: MANIFEST.into(),
        message: e.to_string(),
    })
}

fn write_tables(dir: &Path, table: &Table) -> Result<(), SweepError> {
    write_atomic(&dir.join("sweep.csv"), table.to_csv().as_bytes())?;
    write_atomic(&dir.join("sweep.parquet"), &table.to_parquet()?)?;
    Ok(())
}

/// Rows whose outcome is a failure to get a physical answer: not `completed`, `runaway` or
/// `dry-whip`.
fn failed_rows(table: &Table) -> Vec<(u64, String)> {
    let Some(o) = table.column_index("outcome") else {
        return Vec::new();
    };
    table
        .rows
        .iter()
        .filter_map(|r| match (&r[0], &r[o]) {
            (Cell::Int(id), Cell::Text(t))
                if !matches!(t.as_str(), "completed" | "runaway" | "dry-whip") =>
            {
                Some((*id as u64, t.clone()))
            }
            _ => None,
        })
        .collect()
}

/// What a merge did.
#[derive(Debug, Clone)]
pub struct MergeReport {
    /// The merged table, sorted by run id.
    pub table: Table,
    /// Shards read.
    pub shards: usize,
}

/// Joins the tables of shard folders into `out` (`sweep.csv`, `sweep.parquet`, a manifest
/// of shard 1/1), checking that they come from one sweep file and hold every run exactly
/// once.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<MergeReport, SweepError> {
    let refuse = |message: String| SweepError::Merge(message);
    let mut first: Option<(Manifest, String)> = None;
    let mut seen: Vec<Option<PathBuf>> = Vec::new();
    let mut rows = Vec::new();
    for dir in dirs {
        let path = dir.join(MANIFEST);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| refuse(format!("{}: {e}; is it a sweep folder?", path.display())))?;
        let m: Manifest =
            serde_json::from_str(&text).map_err(|e| refuse(format!("{}: {e}", path.display())))?;
        match &first {
            None => {
                seen = vec![
                    None;
                    usize::try_from(m.runs).map_err(|_| refuse("too many runs".into()))?
                ];
                let sweep_text =
                    std::fs::read_to_string(dir.join("sweep.toml")).unwrap_or_default();
                first = Some((m.clone(), sweep_text));
            }
            Some((f, _))
                if f.sweep_hash != m.sweep_hash || f.runs != m.runs || f.columns != m.columns =>
            {
                return Err(refuse(format!(
                    "{} and {} were written with different sweep files",
                    dirs[0].display(),
                    dir.display()
                )));
            }
            Some(_) => {}
        }
        let table_path = dir.join("sweep.csv");
        let text = std::fs::read_to_string(&table_path).map_err(|_| {
            let done = std::fs::read_dir(dir.join("runs")).map(|d| d.filter(|e| e.as_ref().is_ok_and(|e| e.path().extension().is_some_and(|x| x == "csv"))).count()).unwrap_or(0);
            refuse(format!("{} (shard {}) is not complete: no sweep.csv, {done} points done; run that shard again to finish it", dir.display(), m.shard))
        })?;
        let table = Table::from_csv(&text, &m.columns, &table_path.display().to_string())?;
        for row in table.rows {
            let id = match row.first() {
                Some(Cell::Int(id)) if *id >= 0 && (*id as u64) < m.runs => *id as usize,
                other => {
                    return Err(refuse(format!(
                        "{}: run id {other:?} outside 0 to {}",
                        table_path.display(),
                        m.runs.saturating_sub(1)
                    )))
                }
            };
            if let Some(prev) = &seen[id] {
                return Err(refuse(format!(
                    "run {id} is in both {} and {}",
                    prev.display(),
                    dir.display()
                )));
            }
            seen[id] = Some(dir.clone());
            rows.push((id, row));
        }
    }
    let (manifest, sweep_text) = first.ok_or_else(|| refuse("no folders to merge".into()))?;
    let missing: Vec<usize> = seen
        .iter()
        .enumerate()
        .filter(|(_, s)| s.is_none())
        .map(|(i, _)| i)
        .collect();
    if !missing.is_empty() {
        let shown: Vec<String> = missing.iter().take(10).map(ToString::to_string).collect();
        return Err(refuse(format!(
            "{} of {} runs are missing (run ids {}{}): is a shard left out?",
            missing.len(),
            manifest.runs,
            shown.join(", "),
            if missing.len() > 10 { ", ..." } else { "" }
        )));
    }
    rows.sort_by_key(|(id, _)| *id);
    let table = Table {
        columns: manifest.columns.clone(),
        rows: rows.into_iter().map(|(_, r)| r).collect(),
    };
    std::fs::create_dir_all(out).map_err(io(out))?;
    let merged = Manifest {
        shard: Shard::default().to_string(),
        ..manifest
    };
    write_atomic(&out.join("sweep.toml"), sweep_text.as_bytes())?;
    write_tables(out, &table)?;
    write_atomic(&out.join(MANIFEST), json(&merged)?.as_bytes())?;
    Ok(MergeReport {
        table,
        shards: dirs.len(),
    })
}
