//! Line charts (time histories), orbit charts, scatter plots and colour maps, each rendered to
//! PNG and SVG by one drawing path. Long time series are drawn as per-pixel min/max envelopes
//! ([`envelope`]); legends sit in a band above the plotting area; every render returns the
//! [`Frame`] (where the plotting area and legend landed, and the axis ranges).

mod cascade;
mod decimate;
mod frame;

pub use cascade::{render_cascade, Cascade};
pub use decimate::envelope;
use frame::{axes, frame_of, titled, DrawResult, Entry, Swatch};
pub use frame::{tick_label, Frame};

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// A plotting failure, with the file.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {path}: {reason}")]
pub struct PlotError {
    /// The file being drawn.
    pub path: String,
    /// Why.
    pub reason: String,
}

/// One line of a chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Points (x, y) in plot units.
    pub points: Vec<(f64, f64)>,
    /// Colour (RGB).
    pub color: (u8, u8, u8),
}

/// A chart of lines against a common x axis.
#[derive(Debug, Clone)]
pub struct LineChart {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// x positions marked with short red ticks on the lower axis (contact onsets).
    pub marks_x: Vec<f64>,
    /// Size in pixels.
    pub size: (u32, u32),
}

/// An orbit (X against Y) on equal axes, with the clearance circle and contact points.
#[derive(Debug, Clone)]
pub struct OrbitChart {
    /// Title.
    pub title: String,
    /// Unit label of both axes (for example "µm").
    pub unit: String,
    /// The orbits (one per run when overlaid), in plot units.
    pub orbits: Vec<Series>,
    /// Clearance radius, in plot units, if there is a stator.
    pub clearance: Option<f64>,
    /// Where contacts began, in plot units.
    pub contacts: Vec<(f64, f64)>,
    /// Size in pixels (square).
    pub size: u32,
}

/// The files a render wrote and where its parts landed.
#[derive(Debug, Clone)]
pub struct Rendered {
    /// The PNG file.
    pub png: PathBuf,
    /// The SVG file.
    pub svg: PathBuf,
    /// The layout of the PNG (the SVG has the same).
    pub frame: Frame,
}

const CONTACT_RED: RGBColor = RGBColor(214, 39, 40);
const STATOR_GREY: RGBColor = RGBColor(90, 90, 90);
/// The cells of a linear colour map that have no value.
const NO_VALUE_GREY: RGBColor = RGBColor(200, 200, 200);

fn rgb(c: (u8, u8, u8)) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

fn draw_err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError {
        path: path.display().to_string(),
        reason: format!("{e:?}"),
    }
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`.
pub fn render_line_chart(chart: &LineChart, stem: &Path) -> Result<Rendered, PlotError> {
    render(chart, stem)
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`.
pub fn render_orbit_chart(chart: &OrbitChart, stem: &Path) -> Result<Rendered, PlotError> {
    render(chart, stem)
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`.
pub fn render_scatter_chart(chart: &ScatterChart, stem: &Path) -> Result<Rendered, PlotError> {
    render(chart, stem)
}

/// Renders `map` to `<stem>.png` and `<stem>.svg`.
pub fn render_heat_map(map: &HeatMap, stem: &Path) -> Result<Rendered, PlotError> {
    render(map, stem)
}

/// A chart that can draw itself on any plotters backend.
trait Chart {
    fn pixels(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB, Frame>;
}

/// Draws `chart` once as PNG and once as SVG, at `<stem>.png` and `<stem>.svg`.
fn render<C: Chart>(chart: &C, stem: &Path) -> Result<Rendered, PlotError> {
    crate::font::ensure_registered();
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let frame = {
        let root = BitMapBackend::new(&png, chart.pixels()).into_drawing_area();
        let frame = chart.draw(&root).map_err(draw_err(&png))?;
        root.present().map_err(draw_err(&png))?;
        frame
    };
    {
        let root = SVGBackend::new(&svg, chart.pixels()).into_drawing_area();
        chart.draw(&root).map_err(draw_err(&svg))?;
        root.present().map_err(draw_err(&svg))?;
    }
    Ok(Rendered { png, svg, frame })
}

macro_rules! chart_impl {
    ($ty:ty, $pixels:expr, $draw:ident) => {
        impl Chart for $ty {
            fn pixels(&self) -> (u32, u32) {
                $pixels(self)
            }
            fn draw<DB: DrawingBackend>(
                &self,
                root: &DrawingArea<DB, Shift>,
            ) -> DrawResult<DB, Frame> {
                $draw(root, self)
            }
        }
    };
}

chart_impl!(LineChart, |c: &LineChart| c.size, draw_lines);
chart_impl!(OrbitChart, |c: &OrbitChart| (c.size, c.size), draw_orbit);
chart_impl!(ScatterChart, |c: &ScatterChart| c.size, draw_scatter);
chart_impl!(HeatMap, |c: &HeatMap| c.size, draw_heat);

/// Range of the values with a 5% margin. A constant (or nearly constant: a spread below 1e-9
/// of its size) is shown against zero, so that a constant torque reads as one; an empty or
/// all-zero range becomes -1..1.
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) || hi < lo {
        return (-1.0, 1.0);
    }
    let size = lo.abs().max(hi.abs());
    if hi - lo <= 1e-9 * size {
        if size == 0.0 {
            return (-1.0, 1.0);
        }
        return padded(lo.min(0.0), hi.max(0.0));
    }
    let m = 0.05 * (hi - lo);
    (lo - m, hi + m)
}

/// Smallest and largest x and y of the finite points (infinite when there are none).
fn bounds<'p>(points: impl Iterator<Item = &'p (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    points.filter(|p| p.0.is_finite() && p.1.is_finite()).fold(
        (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        ),
        |((x0, x1), (y0, y1)), &(x, y)| ((x0.min(x), x1.max(x)), (y0.min(y), y1.max(y))),
    )
}

/// The points of `points` at least `min_step` from the last one kept (and the last point).
fn thinned(points: &[(f64, f64)], min_step: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points.len());
    for &p in points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
        match out.last() {
            Some(q) if (p.0 - q.0).hypot(p.1 - q.1) < min_step => {}
            _ => out.push(p),
        }
    }
    if let (Some(&last), Some(kept)) = (points.last(), out.last()) {
        if last != *kept && last.0.is_finite() && last.1.is_finite() {
            out.push(last);
        }
    }
    out
}

/// A circle of radius `r` about the origin, as a closed polyline.
fn circle_points(r: f64) -> Vec<(f64, f64)> {
    (0..=360)
        .map(|i| {
            let a = f64::from(i).to_radians();
            (r * a.cos(), r * a.sin())
        })
        .collect()
}

fn draw_lines<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &LineChart,
) -> DrawResult<DB, Frame> {
    let mut legend: Vec<Entry> = chart
        .series
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| Entry {
            label: s.label.clone(),
            swatch: Swatch::Line(rgb(s.color)),
        })
        .collect();
    if !chart.marks_x.is_empty() {
        legend.push(Entry {
            label: "contact onset".into(),
            swatch: Swatch::Tick(CONTACT_RED),
        });
    }
    let (body, legend_px) = titled(root, &chart.title, &legend)?;
    let ((x0, x1), (y0, y1)) = bounds(chart.series.iter().flat_map(|s| s.points.iter()));
    let (x0, x1) = padded(x0, x1);
    let (y0, y1) = padded(y0, y1);
    let mut ctx = axes(
        &body,
        (&chart.x_label, &chart.y_label),
        (x0, x1),
        (y0, y1),
        75,
        true,
    )?;
    let (columns, _) = ctx.plotting_area().dim_in_pixel();
    for s in &chart.series {
        let points = envelope(&s.points, (x0, x1), columns);
        ctx.draw_series(LineSeries::new(points, rgb(s.color).stroke_width(1)))?;
    }
    if !chart.marks_x.is_empty() {
        let tick = 0.04 * (y1 - y0);
        ctx.draw_series(chart.marks_x.iter().map(|&x| {
            PathElement::new(vec![(x, y0), (x, y0 + tick)], CONTACT_RED.stroke_width(1))
        }))?;
    }
    Ok(frame_of(&ctx, legend_px))
}

fn draw_orbit<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &OrbitChart,
) -> DrawResult<DB, Frame> {
    let mut legend: Vec<Entry> = chart
        .orbits
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| Entry {
            label: s.label.clone(),
            swatch: Swatch::Line(rgb(s.color)),
        })
        .collect();
    if chart.clearance.is_some() {
        legend.push(Entry {
            label: "clearance".into(),
            swatch: Swatch::Line(STATOR_GREY),
        });
    }
    if !chart.contacts.is_empty() {
        legend.push(Entry {
            label: "contact onset".into(),
            swatch: Swatch::Dot(CONTACT_RED),
        });
    }
    let (body, legend_px) = titled(root, &chart.title, &legend)?;
    let mut extent = chart
        .orbits
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .fold(0.0f64, |m, &(x, y)| m.max(x.abs()).max(y.abs()));
    if let Some(c) = chart.clearance {
        extent = extent.max(c);
    }
    let extent = if extent > 0.0 && extent.is_finite() {
        1.08 * extent
    } else {
        1.0
    };
    // Equal axes: measure the plotting area, then widen the longer side's range so that one
    // unit spans the same number of pixels on both axes.
    let (w, h) = {
        let probe = ChartBuilder::on(&body)
            .margin(12)
            .margin_top(6)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(-extent..extent, -extent..extent)?;
        probe.plotting_area().dim_in_pixel()
    };
    let (w, h) = (f64::from(w.max(1)), f64::from(h.max(1)));
    let (ex, ey) = if w >= h {
        (extent * w / h, extent)
    } else {
        (extent, extent * h / w)
    };
    let mut ctx = axes(
        &body,
        (
            &format!("X ({})", chart.unit),
            &format!("Y ({})", chart.unit),
        ),
        (-ex, ex),
        (-ey, ey),
        60,
        true,
    )?;
    // Points closer than a pixel to the last one drawn add nothing but breaks in a 1 px line
    // (a dense orbit has hundreds per revolution near the centre): they are skipped.
    let unit_px = 2.0 * ex / w;
    for s in &chart.orbits {
        ctx.draw_series(LineSeries::new(
            thinned(&s.points, unit_px),
            rgb(s.color).stroke_width(1),
        ))?;
    }
    if let Some(c) = chart.clearance {
        ctx.draw_series(LineSeries::new(
            circle_points(c),
            STATOR_GREY.stroke_width(2),
        ))?;
    }
    ctx.draw_series(
        chart
            .contacts
            .iter()
            .map(|&p| Circle::new(p, 2, CONTACT_RED.filled())),
    )?;
    Ok(frame_of(&ctx, legend_px))
}

/// A set of points drawn without lines, with its legend label and colour.
#[derive(Debug, Clone)]
pub struct PointSet {
    /// Legend label.
    pub label: String,
    /// The points, in plot units.
    pub points: Vec<(f64, f64)>,
    /// Colour (RGB).
    pub color: (u8, u8, u8),
    /// Drawn as open rings rather than filled dots (the down branch of a hysteresis run).
    pub hollow: bool,
}

/// Points (x, y) without lines: Poincare sections, bifurcation diagrams.
#[derive(Debug, Clone)]
pub struct ScatterChart {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The point sets (a legend when there are two or more), in plot units.
    pub sets: Vec<PointSet>,
    /// Same scale on both axes, centred on the origin (for X-Y sections).
    pub equal_axes: bool,
    /// A circle of this radius about the origin (the clearance), with equal axes.
    pub circle: Option<f64>,
    /// Size in pixels.
    pub size: (u32, u32),
}

impl ScatterChart {
    /// One blue set, no legend.
    pub fn single(points: Vec<(f64, f64)>) -> Vec<PointSet> {
        vec![PointSet {
            label: String::new(),
            points,
            color: (31, 119, 180),
            hollow: false,
        }]
    }
}

/// Marker radius (px) for `n` points in a plotting area of `area_px` pixels: large when the
/// points are few, down to 1 px when they would cover the area.
pub fn marker_radius(n: usize, area_px: f64) -> u32 {
    if n == 0 {
        return 2;
    }
    let per_point = area_px / n as f64;
    (0.25 * per_point.sqrt()).clamp(1.0, 4.0).round() as u32
}

fn draw_scatter<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &ScatterChart,
) -> DrawResult<DB, Frame> {
    let legend: Vec<Entry> = chart
        .sets
        .iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| Entry {
            label: s.label.clone(),
            swatch: if s.hollow {
                Swatch::Ring(rgb(s.color))
            } else {
                Swatch::Dot(rgb(s.color))
            },
        })
        .collect();
    let (body, legend_px) = titled(root, &chart.title, &legend)?;
    let ((x0, x1), (y0, y1)) = bounds(chart.sets.iter().flat_map(|s| s.points.iter()));
    let ((x0, x1), (y0, y1)) = if chart.equal_axes {
        let mut e =
            [x0, x1, y0, y1].iter().fold(
                0.0f64,
                |m, v| if v.is_finite() { m.max(v.abs()) } else { m },
            );
        if let Some(c) = chart.circle {
            e = e.max(c);
        }
        let e = if e > 0.0 { 1.1 * e } else { 1.0 };
        ((-e, e), (-e, e))
    } else {
        (padded(x0, x1), padded(y0, y1))
    };
    let mut ctx = axes(
        &body,
        (&chart.x_label, &chart.y_label),
        (x0, x1),
        (y0, y1),
        75,
        true,
    )?;
    if let Some(c) = chart.circle {
        ctx.draw_series(LineSeries::new(
            circle_points(c),
            STATOR_GREY.stroke_width(2),
        ))?;
    }
    let (w, h) = ctx.plotting_area().dim_in_pixel();
    let n: usize = chart.sets.iter().map(|s| s.points.len()).sum();
    let radius = marker_radius(n, f64::from(w) * f64::from(h));
    for s in &chart.sets {
        let c = rgb(s.color);
        // A ring one pixel larger than the dots, so that a dot inside it stays visible.
        let style = if s.hollow {
            c.stroke_width(1)
        } else {
            c.filled()
        };
        let r = if s.hollow { radius + 1 } else { radius };
        ctx.draw_series(
            s.points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&p| Circle::new(p, r, style)),
        )?;
    }
    Ok(frame_of(&ctx, legend_px))
}

/// A colour map: values on a grid of x (rows) and y (columns), shaded by log10 of the value
/// (or linearly, from the smallest to the largest), with a colour bar of its scale.
#[derive(Debug, Clone)]
pub struct HeatMap {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// Row coordinates, ascending.
    pub x: Vec<f64>,
    /// Column coordinates, ascending.
    pub y: Vec<f64>,
    /// Values per row and column (> 0 to be shaded).
    pub values: Vec<Vec<f64>>,
    /// Decades shown below the largest value (log shading).
    pub decades: f64,
    /// Shade linearly from the smallest to the largest finite value instead of by log10;
    /// a non-finite value is a grey cell.
    pub linear: bool,
    /// What the colour bar measures, with unit (for example "amplitude (µm)").
    pub value_label: String,
    /// Lines drawn over the map (order lines: 1X, 2X, -1X), each a labelled series.
    pub overlays: Vec<Series>,
    /// Size in pixels.
    pub size: (u32, u32),
}

/// A dark-blue to teal to yellow ramp for s in [0, 1].
fn ramp(s: f64) -> RGBColor {
    let s = s.clamp(0.0, 1.0);
    let (a, b, u) = if s < 0.5 {
        ([20.0, 20.0, 90.0], [30.0, 150.0, 140.0], s / 0.5)
    } else {
        ([30.0, 150.0, 140.0], [250.0, 230.0, 30.0], (s - 0.5) / 0.5)
    };
    let c = |k: usize| (a[k] + (b[k] - a[k]) * u).round() as u8;
    RGBColor(c(0), c(1), c(2))
}

fn draw_heat<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &HeatMap,
) -> DrawResult<DB, Frame> {
    let legend: Vec<Entry> = map
        .overlays
        .iter()
        .map(|s| Entry {
            label: s.label.clone(),
            swatch: Swatch::Line(rgb(s.color)),
        })
        .collect();
    let (body, legend_px) = titled(root, &map.title, &legend)?;
    let (w, _) = body.dim_in_pixel();
    let (main, bar) = body.split_horizontally(w.saturating_sub(110));
    let edges = |c: &[f64]| -> Vec<f64> {
        if c.len() < 2 {
            return vec![
                c.first().copied().unwrap_or(0.0) - 0.5,
                c.first().copied().unwrap_or(0.0) + 0.5,
            ];
        }
        let mut e = vec![c[0] - 0.5 * (c[1] - c[0])];
        e.extend(c.windows(2).map(|w| 0.5 * (w[0] + w[1])));
        e.push(c[c.len() - 1] + 0.5 * (c[c.len() - 1] - c[c.len() - 2]));
        e
    };
    let (xe, ye) = (edges(&map.x), edges(&map.y));
    let top = map.values.iter().flatten().fold(0.0f64, |m, &v| m.max(v));
    let floor = if top > 0.0 {
        top.log10() - map.decades
    } else {
        0.0
    };
    // Linear shading: the finite values' range (a constant spans one unit about itself).
    let (lin_lo, lin_hi) = {
        let (lo, hi) = map
            .values
            .iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                (a.min(v), b.max(v))
            });
        if !lo.is_finite() {
            (0.0, 1.0)
        } else if hi > lo {
            (lo, hi)
        } else {
            (lo - 0.5, hi + 0.5)
        }
    };
    let x_range = (xe[0], xe[xe.len() - 1]);
    let y_range = (ye[0], ye[ye.len() - 1]);
    let mut ctx = axes(
        &main,
        (&map.x_label, &map.y_label),
        x_range,
        y_range,
        70,
        false,
    )?;
    ctx.plotting_area()
        .fill(&if map.linear { NO_VALUE_GREY } else { ramp(0.0) })?;
    for (i, row) in map.values.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            if map.linear {
                if v.is_finite() {
                    let s = (v - lin_lo) / (lin_hi - lin_lo);
                    ctx.draw_series(std::iter::once(Rectangle::new(
                        [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                        ramp(s).filled(),
                    )))?;
                }
            } else if v > 0.0 && top > 0.0 {
                let s = (v.log10() - floor) / map.decades;
                if s > 0.0 {
                    ctx.draw_series(std::iter::once(Rectangle::new(
                        [(xe[i], ye[j]), (xe[i + 1], ye[j + 1])],
                        ramp(s).filled(),
                    )))?;
                }
            }
        }
    }
    for s in &map.overlays {
        ctx.draw_series(LineSeries::new(
            s.points
                .iter()
                .copied()
                .filter(|p| p.1 >= y_range.0 && p.1 <= y_range.1),
            rgb(s.color).stroke_width(1),
        ))?;
    }
    let frame = frame_of(&ctx, legend_px);
    // The colour bar: the same ramp against log10 of the value, over the decades shown.
    let (lo, hi) = if map.linear {
        (lin_lo, lin_hi)
    } else if top > 0.0 {
        (floor, top.log10())
    } else {
        (0.0, 1.0)
    };
    let mut bar_ctx = ChartBuilder::on(&bar)
        .caption(&map.value_label, ("sans-serif", 12))
        .margin(8)
        .x_label_area_size(45)
        .y_label_area_size(52)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    let steps = 100;
    bar_ctx.draw_series((0..steps).map(|k| {
        let a = lo + (hi - lo) * f64::from(k) / f64::from(steps);
        let b = lo + (hi - lo) * f64::from(k + 1) / f64::from(steps);
        Rectangle::new([(0.0, a), (1.0, b)], ramp((a - lo) / (hi - lo)).filled())
    }))?;
    let fmt = |v: &f64| {
        if map.linear {
            tick_label(*v, (lo, hi))
        } else {
            format!("{:.0e}", 10f64.powf(*v))
        }
    };
    bar_ctx
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_labels(6)
        .y_label_formatter(&fmt)
        .label_style(("sans-serif", 12))
        .draw()?;
    Ok(frame)
}
