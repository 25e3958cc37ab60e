//! `sweep` and `merge`.

use crate::interrupt_flag;
use rotorsim::sweep::{self, Shard, Sweep, SweepError, SweepOptions};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

/// What a sweep keeps of each run beyond its row.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub(crate) enum Keep {
    /// Each run's folder as `run` writes it (timeseries.csv, contacts.csv, summary.json,
    /// case.toml) in DIR/runs/<run_id>/.
    Timeseries,
}

#[derive(clap::Args)]
pub(crate) struct SweepArgs {
    /// The sweep file (TOML): a [base] case and [[parameter]] entries.
    pub(crate) sweep: PathBuf,
    /// Output folder (default: out/<sweep file name>).
    #[arg(short = 'o', long)]
    pub(crate) out: Option<PathBuf>,
    /// Run only the K-th of N interleaved parts (K from 1 to N), for a job array.
    #[arg(long, value_name = "K/N")]
    pub(crate) shard: Option<Shard>,
    /// Also keep each run's files.
    #[arg(long, value_enum)]
    pub(crate) keep: Option<Keep>,
    /// Start over in a folder written with another sweep file or shard.
    #[arg(long)]
    pub(crate) force: bool,
    #[command(flatten)]
    pub(crate) jobs: crate::flags::JobsArg,
    /// No progress bar, no summary on stdout.
    #[arg(short, long)]
    pub(crate) quiet: bool,
}

#[derive(clap::Args)]
pub(crate) struct MergeArgs {
    /// Shard folders written by `sweep --shard K/N`.
    #[arg(required = true, num_args = 1..)]
    pub(crate) dirs: Vec<PathBuf>,
    /// Output folder for the merged sweep.csv and sweep.parquet.
    #[arg(short = 'o', long)]
    pub(crate) out: PathBuf,
}

fn status_of(e: &SweepError) -> ExitCode {
    eprintln!("error: {e}");
    ExitCode::from(if e.is_bad_input() { 2 } else { 1 })
}

pub(crate) fn sweep(args: SweepArgs) -> anyhow::Result<ExitCode> {
    let threads = match args.jobs.threads() {
        Ok(t) => t,
        Err(code) => return Ok(code),
    };
    let sweep = match Sweep::from_path(&args.sweep) {
        Ok(s) => s,
        Err(e) => return Ok(status_of(&e)),
    };
    let dir = args.out.unwrap_or_else(|| {
        let stem = args.sweep.file_stem().unwrap_or_default();
        PathBuf::from("out").join(stem)
    });
    let shard = args.shard.unwrap_or_default();
    let total = shard.indices(sweep.len()).count();
    let bar = (!args.quiet && std::io::stderr().is_terminal()).then(|| {
        let bar = indicatif::ProgressBar::new(total as u64);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
        {
            bar.set_style(style);
        }
        bar
    });
    let progress = |done: usize, _: usize| {
        if let Some(b) = &bar {
            b.set_position(done as u64);
        }
    };
    let interrupted = interrupt_flag();
    let opts = SweepOptions {
        out_dir: dir.clone(),
        shard,
        keep_timeseries: args.keep == Some(Keep::Timeseries),
        force: args.force,
        threads,
        interrupt: Some(interrupted),
        progress: Some(&progress),
    };
    let started = std::time::Instant::now();
    let report = match sweep::run_sweep(&sweep, &opts) {
        Ok(r) => r,
        Err(e) => return Ok(status_of(&e)),
    };
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if report.interrupted {
        eprintln!(
            "interrupted: {} of {} points of shard {shard} done in {}; run the same command again to resume",
            report.skipped + report.ran,
            report.points,
            dir.display()
        );
        return Ok(ExitCode::from(130));
    }
    if !args.quiet {
        outln!(
            "{} runs (shard {shard} of {}), {} run now, {} already done, in {:.2} s",
            report.points,
            sweep.len(),
            report.ran,
            report.skipped,
            started.elapsed().as_secs_f64()
        );
        if !report.failed.is_empty() {
            let shown: Vec<String> = report
                .failed
                .iter()
                .take(5)
                .map(|(id, o)| format!("{id} ({o})"))
                .collect();
            outln!(
                "failed    {} runs: {}{} (their rows say why)",
                report.failed.len(),
                shown.join(", "),
                if report.failed.len() > 5 { ", ..." } else { "" }
            );
        }
        outln!(
            "results   {} and sweep.parquet",
            dir.join("sweep.csv").display()
        );
    }
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn merge(args: MergeArgs) -> anyhow::Result<ExitCode> {
    match sweep::merge(&args.dirs, &args.out) {
        Ok(r) => {
            outln!(
                "merged {} runs from {} folders into {} and sweep.parquet",
                r.table.rows.len(),
                r.shards,
                args.out.join("sweep.csv").display()
            );
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => Ok(status_of(&e)),
    }
}
