//! The cascade view of a waterfall: each window's spectrum drawn as a line standing on its
//! speed, the nearer (slower) lines hiding the ones behind them, as a 3-D plot would.

use super::frame::{axes, frame_of, titled, DrawResult};
use super::{rgb, Chart, Frame, PlotError, Rendered};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// Spectra against frequency, one per speed, stacked by speed.
#[derive(Debug, Clone)]
pub struct Cascade {
    /// Title.
    pub title: String,
    /// Frequencies (Hz), ascending, shared by every spectrum.
    pub frequency_hz: Vec<f64>,
    /// The speed (rpm) each spectrum stands on, ascending.
    pub speed_rpm: Vec<f64>,
    /// Amplitude per speed (rows) and frequency (columns), in plot units.
    pub amplitude: Vec<Vec<f64>>,
    /// The amplitude's unit, for the title's scale ("µm").
    pub unit: String,
    /// How many line spacings the tallest peak rises.
    pub peak_rows: f64,
    /// Size in pixels.
    pub size: (u32, u32),
}

impl Cascade {
    /// rpm of height per unit of amplitude: the tallest peak spans `peak_rows` spacings.
    pub fn rpm_per_unit(&self) -> f64 {
        let top = self
            .amplitude
            .iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, &v| m.max(v));
        let n = self.speed_rpm.len().max(2) as f64;
        let span = self.speed_rpm.last().copied().unwrap_or(1.0)
            - self.speed_rpm.first().copied().unwrap_or(0.0);
        let spacing = if span > 0.0 { span / (n - 1.0) } else { 1.0 };
        if top > 0.0 {
            self.peak_rows * spacing / top
        } else {
            1.0
        }
    }
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`.
pub fn render_cascade(chart: &Cascade, stem: &Path) -> Result<Rendered, PlotError> {
    super::render(chart, stem)
}

impl Chart for Cascade {
    fn pixels(&self) -> (u32, u32) {
        self.size
    }
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB, Frame> {
        draw_cascade(root, self)
    }
}

fn draw_cascade<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: &Cascade,
) -> DrawResult<DB, Frame> {
    let scale = c.rpm_per_unit();
    let (body, legend_px) = titled(root, &c.title, &[])?;
    let f0 = c.frequency_hz.first().copied().unwrap_or(0.0);
    let f1 = c.frequency_hz.last().copied().unwrap_or(1.0);
    let s0 = c.speed_rpm.first().copied().unwrap_or(0.0);
    let s1 = c.speed_rpm.last().copied().unwrap_or(1.0);
    let top = c
        .speed_rpm
        .iter()
        .zip(&c.amplitude)
        .flat_map(|(s, row)| row.iter().map(move |a| s + a * scale))
        .filter(|v| v.is_finite())
        .fold(s1, f64::max);
    let margin = 0.03 * (top - s0).max(1.0);
    let x = if f1 > f0 {
        (f0, f1)
    } else {
        (f0 - 1.0, f0 + 1.0)
    };
    let mut ctx = axes(
        &body,
        (
            "frequency (Hz), negative: backward whirl",
            "rotor speed (rpm)",
        ),
        x,
        (s0 - margin, top + margin),
        70,
        true,
    )?;
    let line = rgb((31, 119, 180));
    // Back to front: the fastest window first, so each nearer line's white underside hides
    // what lies behind its peaks.
    for (s, row) in c.speed_rpm.iter().zip(&c.amplitude).rev() {
        let pts: Vec<(f64, f64)> = c
            .frequency_hz
            .iter()
            .zip(row)
            .filter(|(_, a)| a.is_finite())
            .map(|(&f, &a)| (f, s + a * scale))
            .collect();
        if pts.len() < 2 {
            continue;
        }
        let mut under = pts.clone();
        under.push((pts[pts.len() - 1].0, *s));
        under.push((pts[0].0, *s));
        ctx.draw_series(std::iter::once(Polygon::new(under, WHITE.filled())))?;
        ctx.draw_series(LineSeries::new(pts, line.stroke_width(1)))?;
    }
    Ok(frame_of(&ctx, legend_px))
}
