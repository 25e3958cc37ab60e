//! Spectra of lateral vibration: the one-sided spectrum of a real signal, the full spectrum of
//! the complex orbit X + iY (positive frequencies: forward whirl; negative: backward), and
//! amplitudes of chosen orders of the rotation frequency.

use rustfft::num_complex::Complex64;
use rustfft::FftPlanner;
use std::f64::consts::PI;

/// Hann window of length `n`.
pub fn hann(n: usize) -> Vec<f64> {
    if n < 2 {
        return vec![1.0; n];
    }
    (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / (n - 1) as f64).cos())
        .collect()
}

/// A spectrum: frequencies (Hz) and amplitudes (signal units).
#[derive(Debug, Clone, Default, serde::Serialize)]
pub struct Spectrum {
    /// Frequencies, ascending (Hz).
    pub frequency_hz: Vec<f64>,
    /// Amplitude of the sinusoid at each frequency (a pure tone on a bin reads its amplitude).
    pub amplitude: Vec<f64>,
}

impl Spectrum {
    /// The frequency and amplitude of the largest line.
    pub fn peak(&self) -> Option<(f64, f64)> {
        self.amplitude
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(i, &a)| (self.frequency_hz[i], a))
    }
}

/// Full spectrum of the orbit z = X + iY sampled every `dt` seconds, Hann-windowed: a
/// circular orbit of radius r whirling forward at f reads r at +f; backward, at -f.
pub fn full_spectrum(x: &[f64], y: &[f64], dt: f64) -> Spectrum {
    let n = x.len().min(y.len());
    if n < 2 {
        return Spectrum::default();
    }
    let w = hann(n);
    let norm: f64 = w.iter().sum();
    let mut buf: Vec<Complex64> = (0..n)
        .map(|i| Complex64::new(x[i] * w[i], y[i] * w[i]))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    // Reorder to ascending frequency: bins n/2.. are the negative frequencies.
    let half = n.div_ceil(2);
    let mut frequency_hz = Vec::with_capacity(n);
    let mut amplitude = Vec::with_capacity(n);
    for k in (half..n).chain(0..half) {
        let f = if k >= half {
            k as f64 - n as f64
        } else {
            k as f64
        } / (n as f64 * dt);
        frequency_hz.push(f);
        amplitude.push(buf[k].norm() / norm);
    }
    Spectrum {
        frequency_hz,
        amplitude,
    }
}

/// One-sided amplitude spectrum of a real signal sampled every `dt` seconds, Hann-windowed.
pub fn real_spectrum(signal: &[f64], dt: f64) -> Spectrum {
    let n = signal.len();
    if n < 2 {
        return Spectrum::default();
    }
    let w = hann(n);
    let norm: f64 = w.iter().sum();
    let mean = signal.iter().sum::<f64>() / n as f64;
    let mut buf: Vec<Complex64> = (0..n)
        .map(|i| Complex64::new((signal[i] - mean) * w[i], 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let bins = n / 2 + 1;
    Spectrum {
        frequency_hz: (0..bins).map(|k| k as f64 / (n as f64 * dt)).collect(),
        amplitude: (0..bins)
            .map(|k| {
                if k == 0 {
                    0.0
                } else {
                    2.0 * buf[k].norm() / norm
                }
            })
            .collect(),
    }
}

/// Complex amplitude of the component of z = X + iY at exactly `f_hz` (positive: forward
/// whirl), by a Hann-windowed single-frequency transform: a circular whirl of radius r at f
/// reads r, whatever the record length.
pub fn whirl_amplitude(t: &[f64], x: &[f64], y: &[f64], f_hz: f64) -> f64 {
    let n = t.len().min(x.len()).min(y.len());
    if n < 2 {
        return 0.0;
    }
    let w = hann(n);
    let norm: f64 = w.iter().sum();
    let mut acc = Complex64::new(0.0, 0.0);
    for i in 0..n {
        let phase = Complex64::from_polar(1.0, -2.0 * PI * f_hz * t[i]);
        acc += Complex64::new(x[i], y[i]) * w[i] * phase;
    }
    acc.norm() / norm
}

/// Amplitudes of the orders 1X, 2X, 3X, 1/2X, 1/3X (forward whirl) at rotation frequency
/// `f_rot_hz`, as (order, amplitude).
pub fn order_amplitudes(t: &[f64], x: &[f64], y: &[f64], f_rot_hz: f64) -> Vec<(f64, f64)> {
    [1.0, 2.0, 3.0, 0.5, 1.0 / 3.0]
        .iter()
        .map(|&o| (o, whirl_amplitude(t, x, y, o * f_rot_hz)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backward_circular_orbit_appears_at_negative_frequency() {
        let (dt, f, r) = (1e-3, 25.0, 3e-5);
        let t: Vec<f64> = (0..2000).map(|i| i as f64 * dt).collect();
        let x: Vec<f64> = t.iter().map(|&t| r * (2.0 * PI * f * t).cos()).collect();
        let y: Vec<f64> = t.iter().map(|&t| -r * (2.0 * PI * f * t).sin()).collect();
        let s = full_spectrum(&x, &y, dt);
        let (fp, a) = s.peak().expect("peak");
        assert!((fp + f).abs() < 0.5 + 1e-9, "peak at {fp} Hz");
        assert!((a - r).abs() < 0.01 * r, "amplitude {a}");
        assert!(whirl_amplitude(&t, &x, &y, f) < 1e-3 * r);
        assert!((whirl_amplitude(&t, &x, &y, -f) - r).abs() < 1e-6 * r);
    }

    #[test]
    fn real_tone_reads_its_amplitude() {
        let dt = 1e-3;
        let x: Vec<f64> = (0..1000)
            .map(|i| 2.0 * (2.0 * PI * 50.0 * i as f64 * dt).sin())
            .collect();
        let (f, a) = real_spectrum(&x, dt).peak().expect("peak");
        assert!((f - 50.0).abs() < 1e-9 && (a - 2.0).abs() < 0.02, "{f} {a}");
    }
}
