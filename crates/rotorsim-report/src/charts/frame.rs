//! What every chart shares: the title, a legend drawn in a band above the plotting area (so it
//! never hides data), tick labels without a trailing ".0" or a "-0", a light grid, and the
//! [`Frame`] that says where everything landed in pixels (what the image tests check).

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Where a chart's parts landed in the image, in pixels from the top left.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// The plotting area (inside the axes): left, top, right, bottom (exclusive).
    pub plot_px: (i32, i32, i32, i32),
    /// The x range of the plotting area, in plot units.
    pub x_range: (f64, f64),
    /// The y range of the plotting area, in plot units.
    pub y_range: (f64, f64),
    /// The legend box, if the chart has one (two entries or more).
    pub legend_px: Option<(i32, i32, i32, i32)>,
}

impl Frame {
    /// The pixel of plot point (x, y), by the linear maps of the axes.
    pub fn to_pixel(&self, (x, y): (f64, f64)) -> (i32, i32) {
        let (l, t, r, b) = self.plot_px;
        let u = (x - self.x_range.0) / (self.x_range.1 - self.x_range.0);
        let v = (y - self.y_range.0) / (self.y_range.1 - self.y_range.0);
        (
            l + (u * f64::from(r - l - 1)).round() as i32,
            b - 1 - (v * f64::from(b - t - 1)).round() as i32,
        )
    }
}

/// How a legend entry is drawn.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Swatch {
    /// A short horizontal line.
    Line(RGBColor),
    /// A short vertical tick (event marks on the time axis).
    Tick(RGBColor),
    /// A filled dot (marked points).
    Dot(RGBColor),
    /// An open ring (a second branch of points).
    Ring(RGBColor),
}

/// One legend entry.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    pub label: String,
    pub swatch: Swatch,
}

/// A pixel rectangle: left, top, right, bottom (exclusive).
pub type PixelBox = (i32, i32, i32, i32);

pub(crate) type DrawResult<DB, T = ()> =
    Result<T, DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

pub(crate) type Axes<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

const TITLE_PX: u32 = 20;
const LEGEND_FONT: u32 = 13;
const ROW_PX: i32 = 20;

/// Fills `root` white, draws the title and, with two entries or more, the legend in a band
/// under it; returns the area left for the chart and the legend box.
pub(crate) fn titled<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    legend: &[Entry],
) -> DrawResult<DB, (DrawingArea<DB, Shift>, Option<PixelBox>)> {
    root.fill(&WHITE)?;
    let body = root.titled(title, ("sans-serif", TITLE_PX))?;
    if legend.len() < 2 {
        return Ok((body, None));
    }
    let font: TextStyle = ("sans-serif", LEGEND_FONT).into_font().color(&BLACK);
    let (w, _) = body.dim_in_pixel();
    // Lay the entries out in rows that fit the width.
    let widths: Vec<i32> = legend
        .iter()
        .map(|e| {
            let (tw, _) = body.estimate_text_size(&e.label, &font).unwrap_or((80, 12));
            26 + tw as i32 + 18
        })
        .collect();
    let max_row = w as i32 - 40;
    let mut rows: Vec<Vec<usize>> = vec![Vec::new()];
    let mut used = 0;
    for (i, &wi) in widths.iter().enumerate() {
        if used + wi > max_row && !rows.last().is_some_and(Vec::is_empty) {
            rows.push(Vec::new());
            used = 0;
        }
        used += wi;
        if let Some(r) = rows.last_mut() {
            r.push(i);
        }
    }
    let band_h = ROW_PX * rows.len() as i32 + 8;
    let (band, rest) = body.split_vertically(band_h as u32);
    let (bx, by) = band.get_base_pixel();
    let row_w = |r: &[usize]| r.iter().map(|&i| widths[i]).sum::<i32>();
    let box_w = rows.iter().map(|r| row_w(r)).max().unwrap_or(0) + 8;
    let left = (w as i32 - box_w) / 2;
    band.draw(&Rectangle::new(
        [(left, 1), (left + box_w, band_h - 2)],
        RGBColor(200, 200, 200).stroke_width(1),
    ))?;
    for (k, r) in rows.iter().enumerate() {
        let mut x = left + 4 + (box_w - 8 - row_w(r)) / 2;
        let y = 4 + ROW_PX * k as i32 + ROW_PX / 2;
        for &i in r {
            let e = &legend[i];
            match e.swatch {
                Swatch::Line(c) => {
                    band.draw(&PathElement::new(
                        vec![(x, y), (x + 20, y)],
                        c.stroke_width(2),
                    ))?;
                }
                Swatch::Tick(c) => {
                    band.draw(&PathElement::new(
                        vec![(x + 10, y - 6), (x + 10, y + 6)],
                        c.stroke_width(2),
                    ))?;
                }
                Swatch::Dot(c) => {
                    band.draw(&Circle::new((x + 10, y), 3, c.filled()))?;
                }
                Swatch::Ring(c) => {
                    band.draw(&Circle::new((x + 10, y), 3, c.stroke_width(1)))?;
                }
            }
            band.draw(&Text::new(e.label.clone(), (x + 26, y - 7), font.clone()))?;
            x += widths[i];
        }
    }
    Ok((
        rest,
        Some((bx + left, by + 1, bx + left + box_w + 1, by + band_h - 1)),
    ))
}

/// A tick label for `v` on an axis spanning `range`: as few decimals as the tick spacing
/// needs, no trailing zeros or point, never "-0"; scientific notation for very small or very
/// large magnitudes.
pub fn tick_label(v: f64, (lo, hi): (f64, f64)) -> String {
    let span = (hi - lo).abs();
    let mag = lo.abs().max(hi.abs());
    if span > 0.0 && v.abs() < 1e-9 * span {
        return "0".into();
    }
    if mag > 0.0 && !(1e-3..1e7).contains(&mag) {
        let s = format!("{v:.3e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{e}", trim(m));
    }
    let decimals = if span > 0.0 {
        ((-(span / 12.0).log10()).ceil() + 1.0).clamp(0.0, 12.0) as usize
    } else {
        3
    };
    let s = trim(&format!("{v:.decimals$}"));
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// Drops trailing zeros after a decimal point, and the point itself.
fn trim(s: &str) -> String {
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s.to_string()
    }
}

/// Axes over the ranges with labelled ticks and a light grid.
pub(crate) fn axes<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    (x_label, y_label): (&str, &str),
    x: (f64, f64),
    y: (f64, f64),
    y_label_area: u32,
    grid: bool,
) -> DrawResult<DB, Axes<'a, DB>> {
    let mut ctx = ChartBuilder::on(area)
        .margin(12)
        .margin_top(6)
        .x_label_area_size(45)
        .y_label_area_size(y_label_area)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)?;
    let fx = move |v: &f64| tick_label(*v, x);
    let fy = move |v: &f64| tick_label(*v, y);
    let mut mesh = ctx.configure_mesh();
    mesh.x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 14))
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .axis_style(RGBColor(90, 90, 90))
        .bold_line_style(RGBColor(228, 228, 228))
        .light_line_style(TRANSPARENT);
    if !grid {
        mesh.disable_mesh();
    }
    mesh.draw()?;
    Ok(ctx)
}

/// The frame of a chart context.
pub(crate) fn frame_of<DB: DrawingBackend>(
    ctx: &Axes<'_, DB>,
    legend_px: Option<(i32, i32, i32, i32)>,
) -> Frame {
    let area = ctx.plotting_area();
    let (l, t) = area.get_base_pixel();
    let (w, h) = area.dim_in_pixel();
    let (xr, yr) = (ctx.x_range(), ctx.y_range());
    Frame {
        plot_px: (l, t, l + w as i32, t + h as i32),
        x_range: (xr.start, xr.end),
        y_range: (yr.start, yr.end),
        legend_px,
    }
}

#[cfg(test)]
mod tests {
    use super::tick_label;

    #[test]
    fn tick_labels_drop_trailing_zeros_and_negative_zero() {
        let r = (-1.05, 1.05);
        assert_eq!(tick_label(0.0, r), "0");
        assert_eq!(tick_label(-0.0, r), "0");
        assert_eq!(tick_label(-1e-17, r), "0");
        assert_eq!(tick_label(1.0, r), "1");
        assert_eq!(tick_label(-0.5, r), "-0.5");
        assert_eq!(tick_label(0.30000000000000004, r), "0.3");
        assert_eq!(tick_label(5000.0, (0.0, 10_000.0)), "5000");
        assert_eq!(tick_label(2.5, (0.0, 20.0)), "2.5");
        assert_eq!(tick_label(1.7e-5, (1.2e-5, 2.4e-5)), "1.7e-5");
    }
}
