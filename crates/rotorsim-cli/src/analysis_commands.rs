//! `steady`, `bifurcation` and `waterfall`.

use crate::args::{BifurcationArgs, CaseArgs, SteadyArgs, SweepParam};
use crate::load;
use rotorsim::case::Case;
use rotorsim::simulate::{self, RunControl};
use std::path::PathBuf;
use std::process::ExitCode;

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

pub(crate) fn steady(a: SteadyArgs) -> anyhow::Result<ExitCode> {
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

pub(crate) fn bifurcation(a: BifurcationArgs) -> anyhow::Result<ExitCode> {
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

pub(crate) fn waterfall(a: CaseArgs) -> anyhow::Result<ExitCode> {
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
