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
