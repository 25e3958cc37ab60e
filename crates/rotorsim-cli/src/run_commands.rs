//! `run`, `check`, `paper`, `verify` and `plot`.

use crate::args::{bad_input, is_finite_element_file, PlotArgs, RunArgs};
use crate::run_summary::{print_summary, SummaryModel};
use crate::{interrupt_flag, load, load_case, progress};
use anyhow::Context;
use rotorsim::output::{prepare_dir, FileSink};
use rotorsim::simulate::{self, RunControl};
use std::path::PathBuf;
use std::process::ExitCode;

pub(crate) fn check(path: &PathBuf, sets: &[String]) -> anyhow::Result<ExitCode> {
    let name = if is_finite_element_file(path) {
        crate::fe_run_command::load_fe_run(path, sets).map(|run| {
            for w in &run.settings.warnings {
                eprintln!("warning: {w}");
            }
            run.case.name
        })
    } else {
        load(Some(path), None, sets).map(|case| {
            for w in &case.warnings {
                eprintln!("warning: {w}");
            }
            case.name
        })
    };
    Ok(match name {
        Ok(name) => {
            outln!("{}: case `{name}` is valid", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => bad_input(e),
    })
}

/// `--max-wall-s`, when given, must be a finite time > 0.
pub(crate) fn check_max_wall(max_wall_s: Option<f64>) -> Result<(), String> {
    match max_wall_s {
        Some(m) if !(m.is_finite() && m > 0.0) => Err(format!(
            "--max-wall-s = {m}: must be a finite number of seconds > 0"
        )),
        _ => Ok(()),
    }
}

/// The run's output directory: `--out`, or out/<case name>.
pub(crate) fn run_dir(args: &RunArgs, name: &str) -> PathBuf {
    args.case
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(name))
}

/// Makes `dir` ready for the results of case `name`; `Some(exit status)` when it holds
/// another case's results and `force` is not given.
pub(crate) fn prepare_run_dir(
    dir: &std::path::Path,
    name: &str,
    force: bool,
) -> anyhow::Result<Option<ExitCode>> {
    match prepare_dir(dir, name, force) {
        Ok(()) => Ok(None),
        Err(e @ rotorsim::output::OutputError::OtherCase { .. }) => Ok(Some(bad_input(e))),
        Err(e) => Err(e.into()),
    }
}

pub(crate) fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    if let Some(path) = args.case.finite_element_file() {
        let path = path.to_path_buf();
        return crate::fe_run_command::run_fe(args, path);
    }
    let case = match load_case(&args.case) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    if let Err(e) = check_max_wall(args.max_wall_s) {
        return Ok(bad_input(e));
    }
    for w in &case.warnings {
        eprintln!("warning: {w}");
    }
    let dir = run_dir(&args, &case.name);
    if let Some(code) = prepare_run_dir(&dir, &case.name, args.force)? {
        return Ok(code);
    }
    let mut sink = FileSink::create(&dir)?;
    let mut bar = progress::Bar::new(args.quiet, case.solver.end_time_s);
    let mut report = |p: simulate::Progress| bar.update(p);
    let interrupted = interrupt_flag();
    let mut dense =
        rotorsim_report::plot::DenseOrbit::new(rotorsim_report::plot::DENSE_ORBIT_STEP_S);
    let control = RunControl {
        max_wall_s: args.max_wall_s,
        interrupt: Some(interrupted),
        progress: Some(&mut report),
        dense_record: args.plot.then_some(simulate::DenseRecord {
            step_s: dense.step_s,
            sink: &mut dense,
        }),
        ..RunControl::default()
    };
    let result = simulate::run(&case, &mut sink, control)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    bar.finish();
    let case_toml = toml::to_string(&case.file).context("serialising the case")?;
    sink.finish(&result.summary, &case_toml)?;
    let s = &result.summary;
    if !args.quiet {
        // The lateral model has no torsional degree of freedom: no psi to report.
        let torsion = case.eom.params.kind != rotorsim::model::ModelKind::Lateral;
        print_summary(s, &SummaryModel::Paper { torsion }, &dir);
    }
    if args.plot {
        plot_after_run(&dir, Some(dense), args.quiet)?;
    }
    Ok(crate::exit_status(&s.outcome_detail))
}

/// `run --plot`: the figures of the finished run folder `dir` into `dir/plots`, the orbit
/// from `dense` when given.
pub(crate) fn plot_after_run(
    dir: &std::path::Path,
    dense: Option<rotorsim_report::plot::DenseOrbit>,
    quiet: bool,
) -> anyhow::Result<()> {
    use rotorsim_report::plot::{plot_runs, RunFolder};
    let mut folder = RunFolder::load(dir)?;
    folder.dense_orbit = dense;
    let out = dir.join("plots");
    let outcome = plot_runs(&[folder], &out)?;
    if !quiet {
        outln!(
            "plots     {} figures (PNG and SVG) in {}",
            outcome.written.len(),
            out.display()
        );
    }
    Ok(())
}

pub(crate) fn paper(out: PathBuf, end_time_s: Option<f64>) -> anyhow::Result<ExitCode> {
    if let Some(t) = end_time_s {
        if !(t.is_finite() && t > 0.0) {
            eprintln!("error: --end-time-s = {t}: must be a finite number of seconds > 0");
            return Ok(ExitCode::from(2));
        }
    }
    let started = std::time::Instant::now();
    let opts = rotorsim_report::paper::PaperOptions {
        out_dir: out.clone(),
        end_time_s,
        interrupt: Some(interrupt_flag()),
        ..Default::default()
    };
    let summary = match rotorsim_report::paper::run_paper(&opts) {
        Ok(s) => s,
        Err(rotorsim_report::paper::PaperError::Interrupted) => {
            eprintln!(
                "interrupted: the runs in {} hold valid partial results marked `interrupted`; no report written",
                out.display()
            );
            return Ok(ExitCode::from(130));
        }
        Err(e) => return Err(e.into()),
    };
    outln!(
        "wrote {} and {} ({} figures, PNG and SVG) in {:.2} s",
        summary.markdown.display(),
        summary.html.display(),
        summary.figures.len(),
        started.elapsed().as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn verify(out: &std::path::Path, python: bool) -> anyhow::Result<ExitCode> {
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
        let py_rows = results["rows"]
            .as_array()
            .context("the Python comparison has no \"rows\" list")?;
        anyhow::ensure!(!py_rows.is_empty(), "the Python comparison has no rows");
        for row in py_rows {
            let text = |key: &str| row[key].as_str().unwrap_or("?").to_string();
            // A measurement the script could not make is null: a failed row.
            let measured = row["measured"].as_f64().unwrap_or(f64::NAN);
            let tolerance = row["tolerance"].as_f64().unwrap_or(f64::NAN);
            rows.push(CheckRow {
                check: text("check"),
                against: text("against"),
                tolerance,
                measured,
                passed: measured.is_finite() && measured <= tolerance,
            });
        }
    }
    let md = rotorsim::verify::to_markdown(&rows);
    rotorsim::output::write_atomic(&out.join("verification.md"), md.as_bytes())?;
    let json = serde_json::to_string_pretty(&rows).context("serialising the checks")?;
    rotorsim::output::write_atomic(&out.join("verification.json"), json.as_bytes())?;
    let failed = rows.iter().filter(|r| !r.passed).count();
    outln!(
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

/// `plot SWEEPDIR`: the heat map of a summary scalar over two varied parameters.
fn plot_sweep(args: &PlotArgs, dir: &std::path::Path) -> anyhow::Result<ExitCode> {
    use rotorsim_report::plot::{plot_sweep_map, MapChoice, PlotRunError, SweepFolder};
    let sweep = match SweepFolder::load(dir) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let out = args.out.clone().unwrap_or_else(|| dir.join("plots"));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let choice = MapChoice {
        scalar: args.scalar.clone(),
        axes: match args.axes.as_slice() {
            [x, y] => Some((x.clone(), y.clone())),
            _ => None,
        },
    };
    let name = dir
        .file_name()
        .map_or("sweep".into(), |n| n.to_string_lossy().into_owned());
    let stem = out.join(format!("heat_map_{}", choice.scalar));
    match plot_sweep_map(&sweep, &choice, &name, &stem) {
        Ok(r) => {
            outln!("wrote {} (and SVG)", r.png.display());
            Ok(ExitCode::SUCCESS)
        }
        Err(e @ PlotRunError::Sweep { .. }) => {
            eprintln!("error: {e}");
            Ok(ExitCode::from(2))
        }
        Err(e) => Err(e.into()),
    }
}

pub(crate) fn plot(args: PlotArgs) -> anyhow::Result<ExitCode> {
    use rotorsim_report::plot::{plot_runs, PlotRunError, RunFolder, SweepFolder};
    if let [one] = args.dirs.as_slice() {
        if SweepFolder::is_sweep(one) {
            return plot_sweep(&args, one);
        }
    }
    if let Some(s) = args.dirs.iter().find(|d| SweepFolder::is_sweep(d)) {
        eprintln!(
            "error: {} is a sweep folder: plot it on its own (a heat map), not overlaid with runs",
            s.display()
        );
        return Ok(ExitCode::from(2));
    }
    let mut runs = Vec::with_capacity(args.dirs.len());
    for d in &args.dirs {
        match RunFolder::load(d) {
            Ok(r) => runs.push(r),
            Err(e) => {
                eprintln!("error: {e}");
                return Ok(ExitCode::from(2));
            }
        }
    }
    let out = args.out.unwrap_or_else(|| match args.dirs.as_slice() {
        [one] => one.join("plots"),
        _ => PathBuf::from("out/overlay"),
    });
    let outcome = match plot_runs(&runs, &out) {
        Ok(o) => o,
        Err(e @ PlotRunError::NotARun { .. }) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
        Err(e) => return Err(e.into()),
    };
    for s in &outcome.skipped {
        outln!("skipped   {s}");
    }
    outln!(
        "wrote {} figures (PNG and SVG) in {}",
        outcome.written.len(),
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}
