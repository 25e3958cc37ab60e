//! Command-line arguments shared by several subcommands.

use anyhow::Context;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Which case, and overrides.
#[derive(clap::Args, Default, Clone)]
pub(crate) struct CaseArgs {
    /// Case file (TOML): the paper's 4-DOF rotor, or a finite-element rotor where the command
    /// takes one (`run`, `steady`, `campbell`, `unbalance-response`, `critical-speeds`).
    /// Without it, the built-in default (fig9) is used.
    pub(crate) case: Option<PathBuf>,
    /// A built-in case by name (see `rotorsim cases`).
    #[arg(long, conflicts_with = "case")]
    pub(crate) paper_case: Option<String>,
    /// Override a field: dotted key into the case schema (a finite-element case's array
    /// entries by index: `disk[1].mass_kg=20`), TOML value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub(crate) sets: Vec<String>,
    /// Output directory (default: out/<case name> for `run`, out/<case name>-<analysis>
    /// for an analysis).
    #[arg(short = 'o', long)]
    pub(crate) out: Option<PathBuf>,
}

impl CaseArgs {
    /// The case file when it holds a finite-element rotor.
    pub(crate) fn finite_element_file(&self) -> Option<&Path> {
        self.case.as_deref().filter(|p| is_finite_element_file(p))
    }
}

/// Whether `path` is a readable case file with `model = "finite-element"`.
pub(crate) fn is_finite_element_file(path: &Path) -> bool {
    rotorsim::case::read_case_text(path)
        .is_ok_and(|text| rotorsim::case::is_finite_element_text(&text))
}

/// The output directory of an analysis, created: `out`, or out/<name>-<analysis>.
pub(crate) fn analysis_dir(
    out: Option<&Path>,
    name: &str,
    analysis: &str,
) -> anyhow::Result<PathBuf> {
    let dir = out.map_or_else(
        || PathBuf::from("out").join(format!("{name}-{analysis}")),
        Path::to_path_buf,
    );
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    Ok(dir)
}

/// Bad input from the command line or a case file: the message on stderr, exit status 2.
pub(crate) fn bad_input(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("error: {msg}");
    ExitCode::from(2)
}

/// A count flag (`flag` as the user writes it) within `lo..=hi`, or the exit status of its
/// refusal, naming the flag, the value and the range. Count flags take any integer, negative
/// ones included, so that the refusal comes from here and not from the flag parser.
pub(crate) fn count_flag(flag: &str, value: i64, lo: usize, hi: usize) -> Result<usize, ExitCode> {
    match usize::try_from(value) {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(bad_input(format!("{flag} = {value}: must be {lo} to {hi}"))),
    }
}

#[derive(clap::Args)]
pub(crate) struct SteadyArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// Rotor speed (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) speed_rpm: f64,
    /// Revolutions discarded as transient.
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub(crate) discard_revs: f64,
    /// Revolutions recorded.
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub(crate) revs: f64,
    /// Rotor angle of the Poincare section (rad).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub(crate) section_rad: f64,
    /// Also compute the largest Lyapunov exponent (a second, perturbed trajectory; the 4-DOF
    /// rotor only).
    #[arg(long)]
    pub(crate) lyapunov: bool,
    /// The node whose probe a finite-element steady run analyses (default: its first probe;
    /// the disks' and stators' nodes are probes unless [[probe]] names others).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) probe_node: Option<i64>,
}

#[derive(clap::Args)]
pub(crate) struct WaterfallArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// The node whose probe a finite-element start-up's waterfall is taken at (default: its
    /// first probe).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) probe_node: Option<i64>,
}

/// A `--probe-node` value as a node number, or the exit status of its refusal.
pub(crate) fn probe_node(v: Option<i64>) -> Result<Option<usize>, ExitCode> {
    match v.map(usize::try_from) {
        None => Ok(None),
        Some(Ok(n)) => Ok(Some(n)),
        Some(Err(_)) => Err(bad_input(format!(
            "--probe-node = {}: must be a node number >= 0",
            v.unwrap_or_default()
        ))),
    }
}

#[derive(clap::Args)]
pub(crate) struct BifurcationArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// The swept parameter.
    #[arg(long, value_enum, default_value = "speed")]
    pub(crate) param: SweepParam,
    /// First value (rpm, m or -).
    #[arg(long, alias = "from-rpm", allow_negative_numbers = true)]
    pub(crate) from: f64,
    /// Last value.
    #[arg(long, alias = "to-rpm", allow_negative_numbers = true)]
    pub(crate) to: f64,
    /// Intervals between --from and --to, 1 to 1 000 000 (N + 1 values, both ends included;
    /// default 50), as --steps counts speed intervals in campbell and unbalance-response.
    /// It used to be the number of values (a note says so while --steps is given).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) steps: Option<i64>,
    /// Rotor speed for clearance and friction sweeps (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) speed_rpm: Option<f64>,
    /// Revolutions discarded per point.
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub(crate) discard_revs: f64,
    /// Revolutions recorded per point.
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub(crate) revs: f64,
    /// Start each point from the previous one's final state (sequential; shows hysteresis
    /// when run up and down).
    #[arg(long = "continue")]
    pub(crate) continuation: bool,
    /// A hysteresis run: from --from to --to with continuation, then back from the last
    /// state; the diagram overlays the up branch (dots) and the down branch (rings).
    #[arg(long)]
    pub(crate) up_down: bool,
    /// Also compute the largest Lyapunov exponent of every point.
    #[arg(long)]
    pub(crate) lyapunov: bool,
    /// Overwrite a directory that holds another sweep's results.
    #[arg(long)]
    pub(crate) force: bool,
    #[command(flatten)]
    pub(crate) jobs: crate::flags::JobsArg,
    /// The node whose probe a finite-element rotor's points are analysed at (default: its
    /// first probe).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) probe_node: Option<i64>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub(crate) enum SweepParam {
    Speed,
    Clearance,
    Friction,
}

#[derive(clap::Args, Default)]
pub(crate) struct RunArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// No progress bar, no summary on stdout.
    #[arg(short, long)]
    pub(crate) quiet: bool,
    /// Overwrite a directory that holds another case's results.
    #[arg(long)]
    pub(crate) force: bool,
    /// Stop after this much wall-clock time (s).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) max_wall_s: Option<f64>,
    /// Also draw the run's figures into DIR/plots (as `rotorsim plot DIR`), the orbit from
    /// the dense output every 0.1 ms rather than from the recorded samples.
    #[arg(long)]
    pub(crate) plot: bool,
}

#[derive(clap::Args)]
pub(crate) struct PlotArgs {
    /// Run folders (from `run`, `paper`, ...); two or more are overlaid, one line per run.
    #[arg(required = true, num_args = 1..)]
    pub(crate) dirs: Vec<PathBuf>,
    /// Output directory (default: DIR/plots for one run or sweep, out/overlay for several).
    #[arg(short = 'o', long)]
    pub(crate) out: Option<PathBuf>,
    /// For a sweep folder: the summary scalar of sweep.csv to shade (r_max_m,
    /// contact_count, final_speed_rpm, ...).
    #[arg(long, default_value = "r_max_m")]
    pub(crate) scalar: String,
    /// For a sweep folder: the two varied keys on the x and y axes (default: the first two).
    #[arg(long, value_name = "X_KEY,Y_KEY", value_delimiter = ',', num_args = 2)]
    pub(crate) axes: Vec<String>,
}
