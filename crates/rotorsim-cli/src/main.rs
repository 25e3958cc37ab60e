//! The `rotorsim` command: run cases, list the built-in ones, print and check case files.

/// `println!` to stdout that stops printing, instead of panicking, once stdout is closed
/// (`rotorsim run | head`): the command goes on and writes its files as without the pipe.
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// `print!` to stdout that ignores a closed stdout, as [`outln!`].
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($arg)*);
    }};
}

mod analysis_commands;
mod args;
mod demo_command;
mod fe_commands;
mod fe_run_command;
mod flags;
mod linear_commands;
mod progress;
mod run_commands;
mod run_summary;
mod sweep_commands;

use args::{BifurcationArgs, CaseArgs, PlotArgs, RunArgs, SteadyArgs};

use clap::{Parser, Subcommand};
use rotorsim::case::{self, Case, CaseError, CaseFile};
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
        #[arg(long, allow_negative_numbers = true)]
        end_time_s: Option<f64>,
    },
    /// Run the verification suite and write verification.md (exit 1 if a check fails).
    Verify {
        /// Output directory.
        #[arg(short = 'o', long, default_value = "out/verify")]
        out: PathBuf,
        /// Also compare with the independent Python model (validation/run.sh: creates its own
        /// venv with numpy and scipy on first use; about 1.5 minutes of CPU).
        #[arg(long)]
        python: bool,
    },
    /// Run a case at constant speed: Poincare section, spectrum, classification.
    Steady(SteadyArgs),
    /// Bifurcation diagram: steady runs over a range of speed, clearance or friction.
    Bifurcation(BifurcationArgs),
    /// Waterfall of a start-up: spectra of X + iY against speed.
    Waterfall(args::WaterfallArgs),
    /// Plot run folders: deflections, radius with the clearance, orbit, psi, speed, torques
    /// and the speed deficit, read from the files by column name; several folders overlay.
    Plot(PlotArgs),
    /// Demonstrations: `sommerfeld`, a weak motor captured below the critical speed.
    #[command(subcommand)]
    Demo(DemoCommand),
    /// Damped modes at a speed: modes.json, modes.csv and, for a finite-element rotor, mode
    /// shape plots (the 4-DOF rotor: its modes linearised about steady rotation).
    Modes(fe_commands::ModesArgs),
    /// Static deflection under gravity: a finite-element rotor's with its bearing reactions,
    /// the 4-DOF rotor's sag (M + m_u) g / k.
    Static(args::CaseArgs),
    /// A fluid-film bearing alone: its equilibrium (eccentricity, attitude, minimum film,
    /// Sommerfeld number) and its eight coefficients at each speed, into bearing.json.
    Bearing(fe_commands::BearingArgs),
    /// Run a sweep file: every point on all cores (or one shard of a job array), one row
    /// per run in DIR/sweep.csv and DIR/sweep.parquet; re-running resumes.
    Sweep(sweep_commands::SweepArgs),
    /// Join the tables of sweep shards into one, checking that no run is missing or doubled.
    Merge(sweep_commands::MergeArgs),
    /// Campbell diagram: damped frequencies, log decrements, critical speeds and the onset of
    /// instability against speed (finite-element or 4-DOF case).
    Campbell(linear_commands::CampbellArgs),
    /// Steady unbalance response against speed: Bode plot, peaks, amplification factors,
    /// separation margins.
    UnbalanceResponse(linear_commands::UnbalanceArgs),
    /// Undamped critical speed map against an isotropic bearing stiffness (finite-element case).
    CriticalSpeeds(linear_commands::CriticalArgs),
    /// List the built-in cases.
    Cases,
    /// Case-file helpers.
    Case {
        /// Print a complete, commented case file with every field, its unit and its default.
        #[arg(long)]
        print_default: bool,
        /// The model whose case file to print: "lateral-torsional" (default) or "lateral"
        /// (the paper's 4-DOF rotor: one template for both), or "finite-element" (a
        /// multi-station rotor: shaft sections, disks, bearings, motor, stators, probes).
        #[arg(long, default_value = "lateral-torsional")]
        model: String,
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command.unwrap_or(Command::Run(RunArgs::default())) {
        Command::Run(args) => run_commands::run(args),
        Command::Paper { out, end_time_s } => run_commands::paper(out, end_time_s),
        Command::Verify { out, python } => run_commands::verify(&out, python),
        Command::Steady(a) => analysis_commands::steady(a),
        Command::Bifurcation(a) => analysis_commands::bifurcation(a),
        Command::Waterfall(a) => analysis_commands::waterfall(a),
        Command::Plot(a) => run_commands::plot(a),
        Command::Demo(DemoCommand::Sommerfeld(a)) => demo_command::sommerfeld(a),
        Command::Modes(a) => fe_commands::modes(a),
        Command::Static(a) => fe_commands::static_deflection(a),
        Command::Bearing(a) => fe_commands::bearing(a),
        Command::Sweep(a) => sweep_commands::sweep(a),
        Command::Merge(a) => sweep_commands::merge(a),
        Command::Campbell(a) => linear_commands::campbell(a),
        Command::UnbalanceResponse(a) => linear_commands::unbalance_response(a),
        Command::CriticalSpeeds(a) => linear_commands::critical_speeds(a),
        Command::Cases => {
            for (name, what) in case::builtin_cases() {
                outln!("{name:33} {what}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Case {
            print_default,
            model,
        } => {
            if print_default {
                match model.as_str() {
                    "finite-element" => out!("{}", case::default_fe_case_template()),
                    // One template for both 4-DOF models: its `model` line names both.
                    "lateral-torsional" | "lateral" => out!("{}", case::default_case_template()),
                    other => {
                        let hint = case::nearest(other, &case::MODEL_NAMES)
                            .map_or(String::new(), |n| format!(" (did you mean \"{n}\"?)"));
                        return args::bad_input(format!(
                            "--model = \"{other}\": must be one of {}{hint}",
                            case::MODEL_NAMES.map(|m| format!("\"{m}\"")).join(", ")
                        ));
                    }
                }
                Ok(ExitCode::SUCCESS)
            } else {
                eprintln!("rotorsim case: say what to do, e.g. `rotorsim case --print-default`");
                Ok(ExitCode::from(2))
            }
        }
        Command::Check { case, sets } => run_commands::check(&case, &sets),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", one_message(&e));
            ExitCode::from(1)
        }
    }
}

/// The error and its causes on one line, each cause once: an error whose message already
/// quotes its cause (`cannot write <path>: <OS error>`) does not repeat it.
fn one_message(e: &anyhow::Error) -> String {
    let mut text = e.to_string();
    for cause in e.chain().skip(1) {
        let c = cause.to_string();
        if !text.contains(&c) {
            text.push_str(": ");
            text.push_str(&c);
        }
    }
    text
}

/// The exit status of a run that ended with `outcome`: 1 for a solver failure or the
/// wall-clock limit, 130 when interrupted, 0 otherwise.
pub(crate) fn exit_status(outcome: &rotorsim::simulate::Outcome) -> ExitCode {
    if outcome.is_failure() {
        ExitCode::from(1)
    } else if matches!(outcome, rotorsim::simulate::Outcome::Interrupted { .. }) {
        ExitCode::from(130)
    } else {
        ExitCode::SUCCESS
    }
}

/// A flag raised by the first SIGINT or SIGTERM: runs finish their current step and end
/// marked `interrupted`. A second signal exits at once (status 130); files still open then
/// carry only their temporary names, never a final one.
pub(crate) fn interrupt_flag() -> &'static AtomicBool {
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

/// Loads the 4-DOF case of the case arguments (a file, a built-in or the default).
pub(crate) fn load_case(args: &CaseArgs) -> Result<Case, CaseError> {
    load(args.case.as_ref(), args.paper_case.as_deref(), &args.sets)
}

/// The case file of either model named by the arguments, with its overrides, and where it came
/// from (for messages).
pub(crate) fn load_any_file(args: &CaseArgs) -> Result<(case::AnyCaseFile, String), CaseError> {
    match &args.case {
        Some(p) => {
            let source = p.display().to_string();
            let file = case::load_any_case_file(p)?.with_overrides(&args.sets, &source)?;
            Ok((file, source))
        }
        None => {
            let c = load(None, args.paper_case.as_deref(), &args.sets)?;
            Ok((case::AnyCaseFile::FourDof(Box::new(c.file)), c.source))
        }
    }
}

/// Loads the case named by the arguments, applies overrides and validates it.
pub(crate) fn load(
    case_path: Option<&PathBuf>,
    paper: Option<&str>,
    sets: &[String],
) -> Result<Case, CaseError> {
    let (file, source): (CaseFile, String) = match (case_path, paper) {
        (Some(p), _) => (case::load_case_file(p)?, p.display().to_string()),
        (None, Some(name)) => match rotorsim::simulate::builtin_case(name)? {
            Some(c) => (c, format!("built-in case {name}")),
            None => {
                return Err(CaseError::Invalid {
                    file: "command line".into(),
                    field: "--paper-case".into(),
                    value: name.into(),
                    allowed: format!("one of {}", case::builtin_case_names()),
                });
            }
        },
        (None, None) => (CaseFile::default(), "built-in default case".into()),
    };
    let file = case::apply_overrides(&file, sets, &source)?;
    Case::from_file(&file, &source)
}

/// The demonstrations.
#[derive(clap::Subcommand)]
enum DemoCommand {
    /// The Sommerfeld effect: an ideal drive, a weak motor captured at the critical speed and a
    /// stronger one that passes, on the paper's rotor with a large unbalance.
    Sommerfeld(demo_command::DemoArgs),
}

#[cfg(test)]
mod documented_commands;
