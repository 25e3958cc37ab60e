//! `run`, `check`, `paper`, `verify` and `plot`.

use crate::args::{PlotArgs, RunArgs};
use crate::{interrupt_flag, load, progress};
use anyhow::Context;
use rotorsim::output::{prepare_dir, FileSink};
use rotorsim::simulate::{self, RunControl};
use std::path::PathBuf;
use std::process::ExitCode;

pub(crate) fn check(path: &PathBuf, sets: &[String]) -> anyhow::Result<ExitCode> {
    if let Ok(text) = rotorsim::case::read_case_text(path) {
        if rotorsim::case::is_finite_element_text(&text) {
            return Ok(match crate::fe_run_command::load_fe_run(path, sets) {
                Ok(case) => {
                    println!("{}: case `{}` is valid", path.display(), case.case.name);
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::from(2)
                }
            });
        }
    }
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

pub(crate) fn run(args: RunArgs) -> anyhow::Result<ExitCode> {
    if let Some(path) = args.case.clone() {
        let fe = rotorsim::case::read_case_text(&path)
            .is_ok_and(|text| rotorsim::case::is_finite_element_text(&text));
        if fe {
            return crate::fe_run_command::run_fe(args, path);
        }
    }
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
    Ok(crate::exit_status(&s.outcome_detail))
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
    println!(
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

pub(crate) fn plot(args: PlotArgs) -> anyhow::Result<ExitCode> {
    use rotorsim_report::plot::{plot_runs, PlotRunError, RunFolder};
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
        println!("skipped   {s}");
    }
    println!(
        "wrote {} figures (PNG and SVG) in {}",
        outcome.written.len(),
        out.display()
    );
    Ok(ExitCode::SUCCESS)
}
