//! `run` on a finite-element case: the start-up transient through the generic driver.

use crate::args::{bad_input, RunArgs};
use crate::run_commands::{check_max_wall, prepare_run_dir, run_dir};
use crate::run_summary::{print_summary, SummaryModel};
use crate::{interrupt_flag, progress};
use anyhow::Context;
use rotorsim::case::FeRun;
use rotorsim::output::FileSink;
use rotorsim::simulate::{self, run_model, RunControl};
use std::path::PathBuf;
use std::process::ExitCode;

/// Loads a finite-element case and checks its transient sections too.
pub(crate) fn load_fe_run(
    path: &std::path::Path,
    sets: &[String],
) -> Result<FeRun, rotorsim::case::CaseError> {
    let case = crate::fe_commands::load_fe(path, sets)?;
    FeRun::from_case(&case)
}

pub(crate) fn run_fe(args: RunArgs, path: PathBuf) -> anyhow::Result<ExitCode> {
    let mut run = match load_fe_run(&path, &args.case.sets) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(e)),
    };
    let mut model = match run.model() {
        Ok(m) => m,
        Err(e) => return Ok(bad_input(e)),
    };
    if let Err(e) = check_max_wall(args.max_wall_s) {
        return Ok(bad_input(e));
    }
    for w in &run.settings.warnings {
        eprintln!("warning: {w}");
    }
    let name = run.case.name.clone();
    let dir = run_dir(&args, &name);
    if let Some(code) = prepare_run_dir(&dir, &name, args.force)? {
        return Ok(code);
    }
    let mut sink = FileSink::create(&dir)?;
    let mut bar = progress::Bar::new(args.quiet, run.settings.end_time_s);
    let mut report = |p: simulate::Progress| bar.update(p);
    // `--plot` draws the orbit at the stator's node (else the first probe) from the dense
    // output, as for the 4-DOF rotor.
    let mut dense =
        rotorsim_report::plot::DenseOrbit::new(rotorsim_report::plot::DENSE_ORBIT_STEP_S);
    let control = RunControl {
        max_wall_s: args.max_wall_s,
        interrupt: Some(interrupt_flag()),
        progress: Some(&mut report),
        dense_record: args.plot.then_some(simulate::DenseRecord {
            step_s: dense.step_s,
            sink: &mut dense,
        }),
        ..RunControl::default()
    };
    let mut result = run_model(&mut model, &run.settings, &mut sink, control)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    bar.finish();
    let before = result.summary.warnings.len();
    run.check_reduction(&model, &mut result.summary);
    for w in &result.summary.warnings[before..] {
        eprintln!("warning: {w}");
    }
    let case_toml = toml::to_string(&run.case.file).context("serialising the case")?;
    sink.finish(&result.summary, &case_toml)?;
    let s = &result.summary;
    if !args.quiet {
        let b = model.basis();
        let fe = SummaryModel::FiniteElement {
            coordinates: b.m,
            dofs: b.nq(),
        };
        print_summary(s, &fe, &dir);
    }
    if args.plot {
        crate::run_commands::plot_after_run(&dir, Some(dense), args.quiet)?;
    }
    Ok(crate::exit_status(&s.outcome_detail))
}
