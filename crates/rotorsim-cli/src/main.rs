//! The `rotorsim` command: run cases, list the built-in ones, print and check case files.

mod progress;

use anyhow::Context;
use clap::{Parser, Subcommand};
use rotorsim::case::{self, Case, CaseError, CaseFile};
use rotorsim::output::{prepare_dir, FileSink};
use rotorsim::simulate::{self, RunControl};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Transient torsional-lateral dynamics of unbalanced rotors with rotor-to-stator rub.
#[derive(Parser)]
#[command(name = "rotorsim", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a case (default: the paper's fig9 case) and write its results.
    Run(RunArgs),
    /// Run the paper's seven cases, plot them in its figure layout, and write a comparison
    /// report (report.md, report.html).
    Paper {
        /// Report directory.
        #[arg(short = 'o', long, default_value = "out/paper")]
        out: PathBuf,
        /// Shorten every run to this simulated time (s), for a quick look.
        #[arg(long)]
        end_time_s: Option<f64>,
    },
    /// Run the verification suite and write verification.md (exit 1 if a check fails).
    Verify {
        /// Output directory.
        #[arg(short = 'o', long, default_value = "out/verify")]
        out: PathBuf,
        /// Also compare with the independent Python model (validation/run.sh: creates its own
        /// venv with numpy and scipy on first use; about a minute).
        #[arg(long)]
        python: bool,
    },
    /// Run a case at constant speed: Poincare section, spectrum, classification.
    Steady(SteadyArgs),
    /// Bifurcation diagram: steady runs over a range of speed, clearance or friction.
    Bifurcation(BifurcationArgs),
    /// Waterfall of a start-up: spectra of X + iY against speed.
    Waterfall(CaseArgs),
    /// List the built-in cases.
    Cases,
    /// Case-file helpers.
    Case {
        /// Print a complete, commented case file with every field, its unit and its default.
        #[arg(long)]
        print_default: bool,
    },
    /// Validate a case file (and overrides) without running it.
    Check {
        /// The case file.
        case: PathBuf,
        /// Override a field: dotted key into the case schema, TOML value (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        sets: Vec<String>,
    },
}

/// Which case, and overrides.
#[derive(clap::Args, Default, Clone)]
struct CaseArgs {
    /// Case file (TOML). Without it, the built-in default (fig9) is used.
    case: Option<PathBuf>,
    /// A built-in case by name (see `rotorsim cases`).
    #[arg(long, conflicts_with = "case")]
    paper_case: Option<String>,
    /// Override a field: dotted key into the case schema, TOML value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// Output directory (default: out/<case name>-<analysis>).
    #[arg(short = 'o', long)]
    out: Option<PathBuf>,
}

#[derive(clap::Args)]
struct SteadyArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// Rotor speed (rpm).
    #[arg(long)]
    speed_rpm: f64,
    /// Revolutions discarded as transient.
    #[arg(long, default_value_t = 200.0)]
    discard_revs: f64,
    /// Revolutions recorded.
    #[arg(long, default_value_t = 200.0)]
    revs: f64,
    /// Rotor angle of the Poincare section (rad).
    #[arg(long, default_value_t = 0.0)]
    section_rad: f64,
    /// Also compute the largest Lyapunov exponent (a second, perturbed trajectory).
    #[arg(long)]
    lyapunov: bool,
}

#[derive(clap::Args)]
struct BifurcationArgs {
    #[command(flatten)]
    case: CaseArgs,
    /// The swept parameter.
    #[arg(long, value_enum, default_value = "speed")]
    param: SweepParam,
    /// First value (rpm, m or -).
    #[arg(long, alias = "from-rpm")]
    from: f64,
    /// Last value.
    #[arg(long, alias = "to-rpm")]
    to: f64,
    /// Number of values.
    #[arg(long, default_value_t = 50)]
    steps: usize,
    /// Rotor speed for clearance and friction sweeps (rpm).
    #[arg(long)]
    speed_rpm: Option<f64>,
    /// Revolutions discarded per point.
    #[arg(long, default_value_t = 200.0)]
    discard_revs: f64,
    /// Revolutions recorded per point.
    #[arg(long, default_value_t = 200.0)]
    revs: f64,
    /// Start each point from the previous one's final state (sequential; shows hysteresis
    /// when run up and down).
    #[arg(long = "continue")]
    continuation: bool,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SweepParam {
    Speed,
    Clearance,
    Friction,
}

#[derive(clap::Args, Default)]
struct RunArgs {
    /// Case file (TOML). Without it, the built-in default (fig9) runs.
    case: Option<PathBuf>,
    /// Run a built-in case by name (see `rotorsim cases`).
    #[arg(long, conflicts_with = "case")]
    paper_case: Option<String>,
    /// Output directory (default: out/<case name>).
    #[arg(short = 'o', long)]
    out: Option<PathBuf>,
    /// Override a field: dotted key into the case schema, TOML value (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    /// No progress bar, no summary on stdout.
    #[arg(short, long)]
    quiet: bool,
    /// Overwrite a directory that holds another case's results.
    #[arg(long)]
    force: bool,
    /// Stop after this much wall-clock time (s).
    #[arg(long)]
    max_wall_s: Option<f64>,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command.unwrap_or(Command::Run(RunArgs::default())) {
        Command::Run(args) => run(args),
        Command::Paper { out, end_time_s } => paper(out, end_time_s),
        Command::Verify { out, python } => verify(&out, python),
        Command::Steady(a) => steady(a),
        Command::Bifurcation(a) => bifurcation(a),
        Command::Waterfall(a) => waterfall(a),
        Command::Cases => {
            for (name, what) in case::PAPER_CASES {
                println!("{name:26} {what}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Case { print_default } => {
            if print_default {
                print!("{}", case::default_case_template());
                Ok(ExitCode::SUCCESS)
            } else {
                eprintln!("rotorsim case: say what to do, e.g. `rotorsim case --print-default`");
                Ok(ExitCode::from(2))
            }
        }
        Command::Check { case, sets } => check(&case, &sets),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

/// Loads the case named by the arguments, applies overrides and validates it.
fn load(
    case_path: Option<&PathBuf>,
    paper: Option<&str>,
    sets: &[String],
) -> Result<Case, CaseError> {
    let (file, source): (CaseFile, String) = match (case_path, paper) {
        (Some(p), _) => (case::load_case_file(p)?, p.display().to_string()),
        (None, Some(name)) => match case::paper_case(name) {
            Some(c) => (c, format!("built-in case {name}")),
            None => {
                let names: Vec<&str> = case::PAPER_CASES.iter().map(|c| c.0).collect();
                return Err(CaseError::Invalid {
                    file: "command line".into(),
                    field: "--paper-case".into(),
                    value: name.into(),
                    allowed: format!("one of {}", names.join(", ")),
                });
            }
        },
        (None, None) => (CaseFile::default(), "built-in default case".into()),
    };
    let file = case::apply_overrides(&file, sets, &source)?;
    Case::from_file(&file, &source)
}

fn check(path: &PathBuf, sets: &[String]) -> anyhow::Result<ExitCode> {
    match load(Some(path), None, sets) {
        Ok(case) => {
            for w in &case.warnings {
                eprintln!("warning: {w}");
            }
            println!("{}: case `{}` is valid", path.display(), case.name);
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(2))
        }
    }
}

fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    let case = match load(args.case.as_ref(), args.paper_case.as_deref(), &args.sets) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    if let Some(m) = args.max_wall_s {
        if !(m.is_finite() && m > 0.0) {
            eprintln!("error: --max-wall-s = {m}: must be a finite number of seconds > 0");
            return Ok(ExitCode::from(2));
        }
    }
    for w in &case.warnings {
        eprintln!("warning: {w}");
    }
    let dir = args
        .out
        .unwrap_or_else(|| PathBuf::from("out").join(&case.name));
    match prepare_dir(&dir, &case.name, args.force) {
        Ok(()) => {}
        Err(e @ rotorsim::output::OutputError::OtherCase { .. }) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
        Err(e) => return Err(e.into()),
    }
    let mut sink = FileSink::create(&dir)?;
    let mut bar = progress::Bar::new(args.quiet, case.solver.end_time_s);
    let mut report = |p: simulate::Progress| bar.update(p);
    let interrupted = interrupt_flag();
    let control = RunControl {
        max_wall_s: args.max_wall_s,
        interrupt: Some(interrupted),
        progress: Some(&mut report),
        ..RunControl::default()
    };
    let result = simulate::run(&case, &mut sink, control)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    bar.finish();
    let case_toml = toml::to_string(&case.file).context("serialising the case")?;
    sink.finish(&result.summary, &case_toml)?;
    let s = &result.summary;
    if !args.quiet {
        println!("case      {}", s.case);
        println!("outcome   {}", s.outcome_description);
        println!(
            "R_max     {:.4e} m at t = {:.4} s ({:.1} rpm)",
            s.r_max_m, s.t_at_r_max_s, s.speed_at_r_max_rpm
        );
        println!(
            "contacts  {} ({:.4e} s in contact)",
            s.contact_count, s.contact_time_s
        );
        println!("psi_max   {:.4e} rad", s.psi_max_abs_rad);
        println!(
            "speed     {:.1} rpm at t = {:.4} s",
            s.final_speed_rpm, s.stop_time_s
        );
        println!(
            "energy    motor work {:.6e} J, residual {:.3e} J",
            s.energy.motor_work_j, s.energy.residual_j
        );
        println!(
            "solver    {} rtol {:e}: {} steps, {} rejected, {} rhs calls, {} events, {:.3} s",
            s.solver.method,
            s.solver.rtol,
            s.solver.steps,
            s.solver.rejected,
            s.solver.rhs_calls,
            s.solver.events,
            s.wall_time_s
        );
        println!("results   {}", dir.display());
    }
    Ok(if s.outcome_detail.is_failure() {
        ExitCode::from(1)
    } else if matches!(s.outcome_detail, simulate::Outcome::Interrupted { .. }) {
        ExitCode::from(130)
    } else {
        ExitCode::SUCCESS
    })
}

/// A flag raised by the first SIGINT or SIGTERM: the run finishes its current step and writes
/// a valid partial result marked `interrupted`. A second signal exits at once (status 130);
/// files still open then carry only their temporary names, never a final one.
fn interrupt_flag() -> &'static AtomicBool {
    static FLAG: AtomicBool = AtomicBool::new(false);
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let installed = ctrlc::set_handler(|| {
        if COUNT.fetch_add(1, Ordering::SeqCst) >= 1 {
            std::process::exit(130);
        }
        FLAG.store(true, Ordering::SeqCst);
    });
    if let Err(e) = installed {
        eprintln!(
            "warning: cannot handle interruption signals ({e}); Ctrl-C will end the run at once"
        );
    }
    &FLAG
}

fn paper(out: PathBuf, end_time_s: Option<f64>) -> anyhow::Result<ExitCode> {
    if let Some(t) = end_time_s {
        if !(t.is_finite() && t > 0.0) {
            eprintln!("error: --end-time-s = {t}: must be a finite number of seconds > 0");
            return Ok(ExitCode::from(2));
        }
    }
    let started = std::time::Instant::now();
    let opts = rotorsim_report::paper::PaperOptions {
        out_dir: out,
        end_time_s,
        ..Default::default()
    };
    let summary = rotorsim_report::paper::run_paper(&opts)?;
    println!(
        "wrote {} and {} ({} figures, PNG and SVG) in {:.2} s",
        summary.markdown.display(),
        summary.html.display(),
        summary.figures.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}

fn verify(out: &std::path::Path, python: bool) -> anyhow::Result<ExitCode> {
    use rotorsim::verify::CheckRow;
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    let started = std::time::Instant::now();
    let mut rows = rotorsim::verify::all_checks();
    if python {
        let script = PathBuf::from("validation/run.sh");
        anyhow::ensure!(
            script.exists(),
            "validation/run.sh not found: run `rotorsim verify --python` from the repository root"
        );
        let py_out = out.join("python");
        let status = std::process::Command::new("bash")
            .arg(&script)
            .arg(&py_out)
            .status()
            .context("running validation/run.sh")?;
        anyhow::ensure!(status.success(), "validation/run.sh failed ({status})");
        let json = std::fs::read_to_string(py_out.join("python_comparison.json"))
            .context("reading the Python comparison")?;
        let results: serde_json::Value =
            serde_json::from_str(&json).context("parsing the Python comparison")?;
        for case in ["fig5-lateral", "fig8-torsion-stiff", "fig10-cross-coupled"] {
            let relative = results[case]["relative"].as_f64().unwrap_or(f64::NAN);
            rows.push(CheckRow {
                check: format!(
                    "{case}: max |R(t)| difference on the 1 ms grid / R_max, rtol 1e-10"
                ),
                against:
                    "independent Python model (Lagrange's equations of eq (8)-(9), scipy DOP853)"
                        .into(),
                tolerance: 1e-6,
                measured: relative,
                passed: relative.is_finite() && relative <= 1e-6,
            });
        }
    }
    let md = rotorsim::verify::to_markdown(&rows);
    rotorsim::output::write_atomic(&out.join("verification.md"), md.as_bytes())?;
    let json = serde_json::to_string_pretty(&rows).context("serialising the checks")?;
    rotorsim::output::write_atomic(&out.join("verification.json"), json.as_bytes())?;
    let failed = rows.iter().filter(|r| !r.passed).count();
    println!(
        "{} checks, {failed} failed, in {:.1} s: {}",
        rows.len(),
        started.elapsed().as_secs_f64(),
        out.join("verification.md").display()
    );
    Ok(if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Loads the case of `a`, or prints the error and returns the exit status.
fn load_for_analysis(a: &CaseArgs) -> Result<Case, ExitCode> {
    load(a.case.as_ref(), a.paper_case.as_deref(), &a.sets).map_err(|e| {
        eprintln!("error: {e}");
        ExitCode::from(2)
    })
}

fn positive(name: &str, v: f64) -> Result<(), ExitCode> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        eprintln!("error: {name} = {v}: must be a finite number > 0");
        Err(ExitCode::from(2))
    }
}

fn steady(a: SteadyArgs) -> anyhow::Result<ExitCode> {
    let case = match load_for_analysis(&a.case) {
        Ok(c) => c,
        Err(code) => return Ok(code),
    };
    for (n, v) in [("--speed-rpm", a.speed_rpm), ("--revs", a.revs)] {
        if let Err(code) = positive(n, v) {
            return Ok(code);
        }
    }
    if !(a.discard_revs.is_finite() && a.discard_revs >= 0.0) {
        eprintln!(
            "error: --discard-revs = {}: must be a finite number >= 0",
            a.discard_revs
        );
        return Ok(ExitCode::from(2));
    }
    let opts = rotorsim::analysis::steady::SteadyOptions {
        speed_rpm: a.speed_rpm,
        discard_revs: a.discard_revs,
        record_revs: a.revs,
        section_rad: a.section_rad,
        lyapunov: a.lyapunov,
        ..Default::default()
    };
    let r = rotorsim::analysis::steady::run_steady(&case.file, &opts, None)?;
    let dir = a.case.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(format!("{}-steady-{:.0}rpm", case.name, a.speed_rpm))
    });
    let clearance = case.eom.params.stator.map(|s| s.clearance_m);
    rotorsim_report::analyses::write_steady(&r, &case.name, clearance, &dir)?;
    println!(
        "speed     {:.1} rpm ({:.3} Hz), {} revolutions recorded after {} discarded",
        r.speed_rpm, r.rotation_hz, a.revs, a.discard_revs
    );
    println!(
        "response  {}, whirl {:?}, contacts {:?} ({} in the record)",
        r.response.label(),
        r.whirl,
        r.contact_pattern,
        r.record_contacts
    );
    println!("outcome   {}", r.summary.outcome_description);
    let orders: Vec<String> = r
        .orders
        .iter()
        .map(|(o, amp)| format!("{o:.3}X {amp:.3e} m"))
        .collect();
    println!("orders    {}", orders.join(", "));
    if let Some(l) = &r.lyapunov {
        println!("lyapunov  {:.5} 1/s", l.exponent);
    }
    println!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

fn bifurcation(a: BifurcationArgs) -> anyhow::Result<ExitCode> {
    use rotorsim_report::analyses::{sweep, write_sweep, SweepParameter};
    let case = match load_for_analysis(&a.case) {
        Ok(c) => c,
        Err(code) => return Ok(code),
    };
    if a.steps < 2 || !a.from.is_finite() || !a.to.is_finite() {
        eprintln!(
            "error: --from {} --to {} --steps {}: need finite bounds and at least 2 steps",
            a.from, a.to, a.steps
        );
        return Ok(ExitCode::from(2));
    }
    let param = match a.param {
        SweepParam::Speed => SweepParameter::Speed,
        SweepParam::Clearance => SweepParameter::Clearance,
        SweepParam::Friction => SweepParameter::Friction,
    };
    let speed = match (param, a.speed_rpm) {
        (SweepParameter::Speed, _) => a.from,
        (_, Some(s)) => s,
        (_, None) => {
            eprintln!("error: --speed-rpm is needed for a {} sweep", param.label());
            return Ok(ExitCode::from(2));
        }
    };
    let values: Vec<f64> = (0..a.steps)
        .map(|i| a.from + (a.to - a.from) * i as f64 / (a.steps - 1) as f64)
        .collect();
    let opts = rotorsim::analysis::steady::SteadyOptions {
        speed_rpm: speed,
        discard_revs: a.discard_revs,
        record_revs: a.revs,
        ..Default::default()
    };
    let started = std::time::Instant::now();
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(values.len() as u64),
        if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
            indicatif::ProgressDrawTarget::stderr()
        } else {
            indicatif::ProgressDrawTarget::hidden()
        },
    );
    let tick = || bar.inc(1);
    let points = sweep(&case.file, param, &values, &opts, a.continuation, &tick)?;
    bar.finish_and_clear();
    let dir = a
        .case
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-bifurcation", case.name)));
    write_sweep(&points, param, &case.name, &dir)?;
    println!(
        "{} points in {:.2} s: {}",
        points.len(),
        started.elapsed().as_secs_f64(),
        dir.display()
    );
    Ok(ExitCode::SUCCESS)
}

fn waterfall(a: CaseArgs) -> anyhow::Result<ExitCode> {
    let case = match load_for_analysis(&a) {
        Ok(c) => c,
        Err(code) => return Ok(code),
    };
    let mut sink = rotorsim::simulate::MemorySink::default();
    let s = simulate::run(&case, &mut sink, RunControl::default())?.summary;
    let dt = case.solver.output_step_s;
    let window = ((0.5 / dt).round() as usize).max(64);
    let f_max = 4.0 * sink.samples.iter().fold(0.0f64, |m, r| m.max(r.speed_rpm)) / 60.0;
    let w =
        rotorsim::analysis::waterfall::waterfall(&sink.samples, window, window / 4, f_max.max(1.0));
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{}-waterfall", case.name)));
    rotorsim_report::analyses::write_waterfall(&w, &case.name, &dir)?;
    println!(
        "{} windows of {:.3} s up to {:.0} rpm ({}): {}",
        w.time_s.len(),
        window as f64 * dt,
        s.final_speed_rpm,
        s.outcome,
        dir.display()
    );
    Ok(ExitCode::SUCCESS)
}
