//! `steady`, `bifurcation` and `waterfall`.

use crate::args::{bad_input, BifurcationArgs, SteadyArgs, SweepParam};
use crate::{exit_status, interrupt_flag};
use rotorsim::simulate;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};

fn raised(flag: &AtomicBool) -> bool {
    flag.load(Ordering::Relaxed)
}

fn finite(name: &str, v: f64) -> Result<(), ExitCode> {
    if v.is_finite() {
        Ok(())
    } else {
        eprintln!("error: {name} = {v}: must be a finite number");
        Err(ExitCode::from(2))
    }
}

fn non_negative(name: &str, v: f64) -> Result<(), ExitCode> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        eprintln!("error: {name} = {v}: must be a finite number >= 0");
        Err(ExitCode::from(2))
    }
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
    let (file, source) = match crate::load_any_file(&a.case) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let checks = positive("--speed-rpm", a.speed_rpm)
        .and_then(|()| positive("--revs", a.revs))
        .and_then(|()| non_negative("--discard-revs", a.discard_revs))
        .and_then(|()| finite("--section-rad", a.section_rad));
    if let Err(code) = checks {
        return Ok(code);
    }
    let probe_node = match crate::args::probe_node(a.probe_node) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    let interrupt = interrupt_flag();
    let opts = rotorsim::analysis::steady::SteadyOptions {
        speed_rpm: a.speed_rpm,
        discard_revs: a.discard_revs,
        record_revs: a.revs,
        section_rad: a.section_rad,
        lyapunov: a.lyapunov,
        interrupt: Some(interrupt),
        ..Default::default()
    };
    let r = match rotorsim::analysis::steady::run_steady_any(&file, &source, &opts, probe_node) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(e)),
    };
    if raised(interrupt) {
        eprintln!("interrupted: the steady run stopped early; nothing written");
        return Ok(ExitCode::from(130));
    }
    let name = file.name().to_string();
    let dir = a.case.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(format!("{name}-steady-{:.0}rpm", a.speed_rpm))
    });
    for w in &r.summary.warnings {
        eprintln!("warning: {w}");
    }
    rotorsim_report::analyses::write_steady(&r, &name, r.clearance_m, &dir)?;
    if let Some(p) = &r.probe {
        outln!("probe     {p}");
    }
    outln!(
        "speed     {:.1} rpm ({:.3} Hz), {} revolutions recorded after {} discarded",
        r.speed_rpm,
        r.rotation_hz,
        a.revs,
        a.discard_revs
    );
    outln!(
        "response  {}, whirl {}, contacts {} ({} in the record)",
        r.response.label(),
        kebab(&r.whirl),
        kebab(&r.contact_pattern),
        r.record_contacts
    );
    outln!("outcome   {}", r.summary.outcome_description);
    let orders: Vec<String> = r
        .orders
        .iter()
        .map(|(o, amp)| format!("{o:.3}X {amp:.3e} m"))
        .collect();
    outln!("orders    {}", orders.join(", "));
    if let Some(l) = &r.lyapunov {
        outln!("lyapunov  {:.5} 1/s: {}", l.exponent, l.verdict.label());
    }
    outln!("results   {}", dir.display());
    Ok(exit_status(&r.summary.outcome_detail))
}

pub(crate) fn bifurcation(a: BifurcationArgs) -> anyhow::Result<ExitCode> {
    use rotorsim::analysis::bifurcation::{sweep, sweep_up_down, Base, SweepParameter};
    use rotorsim_report::analyses::{write_sweep, write_sweep_up_down};
    let (file, source) = match crate::load_any_file(&a.case)
        .and_then(|(f, source)| f.validate(&source).map(|_| (f, source)))
    {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let probe_node = match crate::args::probe_node(a.probe_node) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    let base = Base {
        file: &file,
        source: &source,
        probe_node,
    };
    let name = file.name().to_string();
    let checks = finite("--from", a.from)
        .and_then(|()| finite("--to", a.to))
        .and_then(|()| positive("--revs", a.revs))
        .and_then(|()| non_negative("--discard-revs", a.discard_revs));
    if let Err(code) = checks {
        return Ok(code);
    }
    let steps = match crate::args::count_flag("--steps", a.steps.unwrap_or(50), 1, 1_000_000) {
        Ok(s) => s,
        Err(code) => return Ok(code),
    };
    if a.steps.is_some() {
        eprintln!(
            "note: --steps counts intervals ({steps} intervals, {} values from --from to --to), as in \
             campbell and unbalance-response (it used to count values)",
            steps + 1
        );
    }
    let threads = match a.jobs.threads() {
        Ok(t) => t,
        Err(code) => return Ok(code),
    };
    let param = match a.param {
        SweepParam::Speed => SweepParameter::Speed,
        SweepParam::Clearance => SweepParameter::Clearance,
        SweepParam::Friction => SweepParameter::Friction,
    };
    // The swept values must be legal for the parameter: a speed or clearance > 0, a
    // friction coefficient >= 0.
    let bound = |name: &str, v: f64| match param {
        SweepParameter::Friction => non_negative(name, v),
        _ => positive(name, v),
    };
    if let Err(code) = bound("--from", a.from).and_then(|()| bound("--to", a.to)) {
        return Ok(code);
    }
    let speed = match (param, a.speed_rpm) {
        (SweepParameter::Speed, _) => a.from,
        (_, Some(s)) => {
            if let Err(code) = positive("--speed-rpm", s) {
                return Ok(code);
            }
            s
        }
        (_, None) => {
            eprintln!("error: --speed-rpm is needed for a {} sweep", param.label());
            return Ok(ExitCode::from(2));
        }
    };
    let dir = a.case.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(format!("{name}-bifurcation-{}", param.name()))
    });
    if !a.force {
        if let Some(msg) = rotorsim_report::analyses::other_sweep_in(&dir, &name, param) {
            eprintln!("error: {msg}");
            return Ok(ExitCode::from(2));
        }
    }
    let interrupt = interrupt_flag();
    let values: Vec<f64> = (0..=steps)
        .map(|i| a.from + (a.to - a.from) * i as f64 / steps as f64)
        .collect();
    let opts = rotorsim::analysis::steady::SteadyOptions {
        speed_rpm: speed,
        discard_revs: a.discard_revs,
        record_revs: a.revs,
        lyapunov: a.lyapunov,
        interrupt: Some(interrupt),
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
    if a.up_down {
        bar.set_length(2 * values.len() as u64);
    }
    let run = crate::flags::on_threads(threads, || {
        if a.up_down {
            sweep_up_down(&base, param, &values, &opts, &tick).map(|(up, down)| (up, Some(down)))
        } else {
            sweep(&base, param, &values, &opts, a.continuation, &tick).map(|p| (p, None))
        }
    })?;
    let (mut points, mut down) = match run {
        Ok(r) => r,
        Err(e) => {
            bar.finish_and_clear();
            return Ok(bad_input(e));
        }
    };
    bar.finish_and_clear();
    let was_interrupted = raised(interrupt);
    if was_interrupted {
        // Keep the points that ran to their end; the rest stopped early.
        points.retain(|p| p.outcome != "interrupted");
        if let Some(d) = down.as_mut() {
            d.retain(|p| p.outcome != "interrupted");
        }
        if points.is_empty() {
            eprintln!("interrupted: no point of the sweep finished; nothing written");
            return Ok(ExitCode::from(130));
        }
    }
    match &down {
        Some(d) => write_sweep_up_down(&points, d, param, &name, &dir)?,
        None => write_sweep(&points, param, &name, &dir)?,
    }
    // The down branch's points count with the up branch's below.
    points.extend(down.unwrap_or_default());
    if was_interrupted {
        eprintln!(
            "interrupted: {} of {} points finished, written to {}",
            points.len(),
            values.len(),
            dir.display()
        );
        return Ok(ExitCode::from(130));
    }
    outln!(
        "{} points in {:.2} s: {}",
        points.len(),
        started.elapsed().as_secs_f64(),
        dir.display()
    );
    let failed = points
        .iter()
        .filter(|p| p.outcome != "completed" && p.outcome != "runaway" && p.outcome != "dry-whip")
        .count();
    if failed > 0 {
        eprintln!("error: {failed} of {} points ended in a solver failure (see `outcome` in bifurcation.csv)", points.len());
        return Ok(ExitCode::from(1));
    }
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn waterfall(a: crate::args::WaterfallArgs) -> anyhow::Result<ExitCode> {
    let probe_node = match crate::args::probe_node(a.probe_node) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    let case = match crate::load_any_file(&a.case).and_then(|(f, source)| f.validate(&source)) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let interrupt = interrupt_flag();
    let run = match rotorsim::analysis::waterfall::run_startup_waterfall(
        &case,
        probe_node,
        Some(interrupt),
    ) {
        Ok(r) => r,
        Err(simulate::RunFailure::Case(e)) => return Ok(bad_input(e)),
        Err(simulate::RunFailure::Output(e)) => return Err(e.into()),
    };
    let s = &run.summary;
    let w = &run.waterfall;
    if w.time_s.is_empty() {
        eprintln!(
            "{}: the run ended at t = {} s ({}), before one waterfall window of {} s; nothing written",
            if raised(interrupt) { "interrupted" } else { "error" },
            s.stop_time_s,
            s.outcome_description,
            run.window_s
        );
        let code = exit_status(&s.outcome_detail);
        return Ok(if code == ExitCode::SUCCESS {
            ExitCode::from(1)
        } else {
            code
        });
    }
    let name = case.name().to_string();
    let dir = a
        .case
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{name}-waterfall")));
    rotorsim_report::analyses::write_waterfall(w, &name, &dir)?;
    outln!(
        "{} windows of {:.3} s up to {:.0} rpm ({}){}: {}",
        w.time_s.len(),
        run.window_s,
        s.final_speed_rpm,
        s.outcome,
        run.probe
            .as_ref()
            .map(|p| format!(" at {p}"))
            .unwrap_or_default(),
        dir.display()
    );
    if raised(interrupt) {
        eprintln!(
            "interrupted: the waterfall covers the run up to t = {} s",
            s.stop_time_s
        );
    }
    Ok(exit_status(&s.outcome_detail))
}

/// A value's name as the JSON outputs spell it (kebab-case: "partial-rub", "forward").
fn kebab<T: serde::Serialize>(value: &T) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => s,
        Ok(other) => other.to_string(),
        Err(_) => String::from("?"),
    }
}
