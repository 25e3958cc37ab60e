//! Waterfall of a start-up: full spectra of X + iY over sliding windows, against the rotor
//! speed at each window's centre (short-time Fourier transform on the output grid).

use super::spectrum::full_spectrum;
use crate::simulate::Sample;

/// A waterfall: one spectrum per window.
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Waterfall {
    /// Window centres (s).
    pub time_s: Vec<f64>,
    /// Mean rotor speed in each window (rpm).
    pub speed_rpm: Vec<f64>,
    /// Frequencies, ascending, negative for backward whirl (Hz).
    pub frequency_hz: Vec<f64>,
    /// Amplitude (m) per window (rows) and frequency (columns).
    pub amplitude_m: Vec<Vec<f64>>,
}

/// Windows of `window` samples every `hop` samples, frequencies within +-`f_max_hz`.
pub fn waterfall(samples: &[Sample], window: usize, hop: usize, f_max_hz: f64) -> Waterfall {
    let mut w = Waterfall::default();
    if samples.len() < window || window < 8 || hop == 0 {
        return w;
    }
    let dt = samples[1].t_s - samples[0].t_s;
    let mut start = 0;
    while start + window <= samples.len() {
        let part = &samples[start..start + window];
        let x: Vec<f64> = part.iter().map(|s| s.x_m).collect();
        let y: Vec<f64> = part.iter().map(|s| s.y_m).collect();
        let spec = full_spectrum(&x, &y, dt);
        let keep: Vec<usize> = (0..spec.frequency_hz.len())
            .filter(|&k| spec.frequency_hz[k].abs() <= f_max_hz)
            .collect();
        if w.frequency_hz.is_empty() {
            w.frequency_hz = keep.iter().map(|&k| spec.frequency_hz[k]).collect();
        }
        w.amplitude_m
            .push(keep.iter().map(|&k| spec.amplitude[k]).collect());
        w.time_s.push(part[window / 2].t_s);
        w.speed_rpm
            .push(part.iter().map(|s| s.speed_rpm).sum::<f64>() / window as f64);
        start += hop;
    }
    w
}

/// A start-up's waterfall at one station, with the run it came from.
#[derive(Debug, Clone)]
pub struct StartupWaterfall {
    /// The spectra (empty when the run ended before one window).
    pub waterfall: Waterfall,
    /// Output steps per window.
    pub window: usize,
    /// Window length (s).
    pub window_s: f64,
    /// The station analysed: a finite-element rotor's probe (`node4`); none for the 4-DOF
    /// rotor's disk.
    pub probe: Option<String>,
    /// The run's summary.
    pub summary: crate::simulate::Summary,
}

/// Windows of 0.5 s (at least 64 output steps), a quarter window apart.
fn window_of(output_step_s: f64) -> usize {
    ((0.5 / output_step_s).round() as usize).max(64)
}

/// Runs the start-up of `case` (either model) and forms its waterfall at the station: the
/// probe at `probe_node` of a finite-element rotor (its first probe when `None`), the 4-DOF
/// rotor's disk. Frequencies within +-4 times the highest speed's rotation frequency. A run
/// whose end time is shorter than one window is refused before it runs; one that stops early
/// (a stop rule, an interruption) before one window gives an empty waterfall.
pub fn run_startup_waterfall(
    case: &crate::case::AnyCase,
    probe_node: Option<usize>,
    interrupt: Option<&std::sync::atomic::AtomicBool>,
) -> Result<StartupWaterfall, crate::simulate::RunFailure> {
    use crate::case::{AnyCase, CaseError};
    let (dt, end, probe) = match case {
        AnyCase::FourDof(c) => {
            if let Some(n) = probe_node {
                return Err(crate::case::no_probe_node_on_four_dof(&c.source, n).into());
            }
            (c.solver.output_step_s, c.solver.end_time_s, None)
        }
        AnyCase::FiniteElement(r) => {
            let (_, node) = r.probe_at(probe_node)?;
            (
                r.settings.output_step_s,
                r.settings.end_time_s,
                Some(crate::fe::transient::probe_label(node)),
            )
        }
    };
    let window = window_of(dt);
    let window_s = window as f64 * dt;
    if ((end / dt).floor() as usize + 1) < window {
        let source = match case {
            AnyCase::FourDof(c) => c.source.clone(),
            AnyCase::FiniteElement(r) => r.case.source.clone(),
        };
        return Err(CaseError::Invalid {
            file: source,
            field: "solver.end_time_s".into(),
            value: format!("{end} s"),
            allowed: format!(
                "must be at least one waterfall window ({window_s} s, {window} output steps of {dt} s): solver.end_time_s >= {}",
                (window - 1) as f64 * dt
            ),
        }
        .into());
    }
    let control = crate::simulate::RunControl {
        interrupt,
        ..crate::simulate::RunControl::default()
    };
    let (summary, samples) = match &probe {
        None => {
            let mut sink = crate::simulate::MemorySink::default();
            let s = crate::simulate::run_case(case, &mut sink, control)?.summary;
            (s, sink.samples())
        }
        Some(label) => {
            let mut sink = super::steady_fe::ProbeRecord::new(0.0, label);
            let s = crate::simulate::run_case(case, &mut sink, control)?.summary;
            (s, sink.samples)
        }
    };
    let f_max = 4.0 * samples.iter().fold(0.0f64, |m, r| m.max(r.speed_rpm)) / 60.0;
    Ok(StartupWaterfall {
        waterfall: waterfall(&samples, window, window / 4, f_max.max(1.0)),
        window,
        window_s,
        probe,
        summary,
    })
}
