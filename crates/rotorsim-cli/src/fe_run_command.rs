//! `run` on a finite-element case: the start-up transient through the generic driver.

use crate::args::RunArgs;
use crate::{interrupt_flag, progress};
use anyhow::Context;
use rotorsim::case::FeRun;
use rotorsim::output::{prepare_dir, FileSink};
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
    if args.paper_case.is_some() {
        eprintln!("error: give either a case file or --paper-case, not both");
        return Ok(ExitCode::from(2));
    }
    let mut run = match load_fe_run(&path, &args.sets) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
    };
    let mut model = match run.model() {
        Ok(m) => m,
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
    let name = run.case.name.clone();
    let dir = args.out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    match prepare_dir(&dir, &name, args.force) {
        Ok(()) => {}
        Err(e @ rotorsim::output::OutputError::OtherCase { .. }) => {
            eprintln!("error: {e}");
            return Ok(ExitCode::from(2));
        }
        Err(e) => return Err(e.into()),
    }
    let mut sink = FileSink::create(&dir)?;
    let mut bar = progress::Bar::new(args.quiet, run.settings.end_time_s);
    let mut report = |p: simulate::Progress| bar.update(p);
    let control = RunControl {
        max_wall_s: args.max_wall_s,
        interrupt: Some(interrupt_flag()),
        progress: Some(&mut report),
        ..RunControl::default()
    };
    let result = run_model(&mut model, &run.settings, &mut sink, control)
        .with_context(|| format!("writing results to {}", dir.display()))?;
    bar.finish();
    let case_toml = toml::to_string(&run.case.file).context("serialising the case")?;
    sink.finish(&result.summary, &case_toml)?;
    let s = &result.summary;
    if !args.quiet {
        let b = model.basis();
        println!(
            "case      {} (finite element, {} coordinates of {} DOFs)",
            s.case,
            b.m,
            b.nq()
        );
        println!("outcome   {}", s.outcome_description);
        for p in &s.probes {
            println!(
                "R_max     {:.4e} m at {} t = {:.4} s ({:.1} rpm)",
                p.r_max_m, p.probe, p.t_at_r_max_s, p.speed_at_r_max_rpm
            );
        }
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
            "energy    motor work {:.6e} J, residual {:.3e} J of vibration scale {:.3e} J",
            s.energy.motor_work_j, s.energy.residual_j, s.energy.vibration_scale_j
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
