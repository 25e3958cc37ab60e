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
        use rotorsim::units::{fixed, sci};
        for p in &s.probes {
            println!(
                "R_max     {} m at {} t = {} s ({} rpm)",
                sci(p.r_max_m, 4),
                p.probe,
                fixed(p.t_at_r_max_s, 4),
                fixed(p.speed_at_r_max_rpm, 1)
            );
        }
        if s.contact_count == 0 {
            println!("contacts  0");
        } else {
            println!(
                "contacts  {} ({} s in contact)",
                s.contact_count,
                sci(s.contact_time_s, 4)
            );
        }
        println!("psi_max   {} rad", sci(s.psi_max_abs_rad, 4));
        println!(
            "speed     {} rpm at t = {} s",
            fixed(s.final_speed_rpm, 1),
            fixed(s.stop_time_s, 4)
        );
        println!(
            "energy    motor work {} J, residual {} J of vibration scale {} J",
            sci(s.energy.motor_work_j, 6),
            sci(s.energy.residual_j, 3),
            sci(s.energy.vibration_scale_j, 3)
        );
        println!(
            "solver    {} rtol {}: {} steps, {} rejected, {} rhs calls, {} events, {} s",
            s.solver.method,
            sci(s.solver.rtol, 0),
            s.solver.steps,
            s.solver.rejected,
            s.solver.rhs_calls,
            s.solver.events,
            fixed(s.wall_time_s, 3)
        );
        println!("results   {}", dir.display());
    }
    if args.plot {
        crate::run_commands::plot_after_run(&dir, None, args.quiet)?;
    }
    Ok(crate::exit_status(&s.outcome_detail))
}
