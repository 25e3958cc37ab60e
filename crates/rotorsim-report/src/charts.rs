//! Line charts (time histories) and orbit charts, each rendered to PNG and SVG.

use plotters::coord::types::RangedCoordf64;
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
    /// The orbit, in plot units.
    pub points: Vec<(f64, f64)>,
    /// Clearance radius, in plot units, if there is a stator.
    pub clearance: Option<f64>,
    /// Where contacts began, in plot units.
    pub contacts: Vec<(f64, f64)>,
    /// Size in pixels (square).
    pub size: u32,
}

const BLUE: RGBColor = RGBColor(31, 119, 180);
const CONTACT_RED: RGBColor = RGBColor(214, 39, 40);
const STATOR_GREY: RGBColor = RGBColor(90, 90, 90);

fn draw_err<E: std::fmt::Debug>(path: &Path) -> impl Fn(E) -> PlotError + '_ {
    move |e| PlotError {
        path: path.display().to_string(),
        reason: format!("{e:?}"),
    }
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`; returns the two paths.
pub fn render_line_chart(chart: &LineChart, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    render(chart, stem)
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`; returns the two paths.
pub fn render_orbit_chart(chart: &OrbitChart, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    render(chart, stem)
}

/// A chart that can draw itself on any plotters backend.
trait Chart {
    fn pixels(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB>;
}

/// Draws `chart` once as PNG and once as SVG, at `<stem>.png` and `<stem>.svg`.
fn render<C: Chart>(chart: &C, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    crate::font::ensure_registered();
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    {
        let root = BitMapBackend::new(&png, chart.pixels()).into_drawing_area();
        chart.draw(&root).map_err(draw_err(&png))?;
        root.present().map_err(draw_err(&png))?;
    }
    {
        let root = SVGBackend::new(&svg, chart.pixels()).into_drawing_area();
        chart.draw(&root).map_err(draw_err(&svg))?;
        root.present().map_err(draw_err(&svg))?;
    }
    Ok([png, svg])
}

macro_rules! chart_impl {
    ($ty:ty, $pixels:expr, $draw:ident) => {
        impl Chart for $ty {
            fn pixels(&self) -> (u32, u32) {
                $pixels(self)
            }
            fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult<DB> {
                $draw(root, self)
            }
        }
    };
}

chart_impl!(LineChart, |c: &LineChart| c.size, draw_lines);
chart_impl!(OrbitChart, |c: &OrbitChart| (c.size, c.size), draw_orbit);
chart_impl!(ScatterChart, |c: &ScatterChart| c.size, draw_scatter);
chart_impl!(HeatMap, |c: &HeatMap| c.size, draw_heat);

/// Range of the values with a 5% margin; a degenerate range is widened to +-1.
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        let c = if lo.is_finite() { lo } else { 0.0 };
        return (c - 1.0, c + 1.0);
    }
    let m = 0.05 * (hi - lo);
    (lo - m, hi + m)
}

type DrawResult<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

type Axes<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A titled chart area with labelled axes over the given ranges and a light mesh.
fn axes<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x_label, y_label): (&str, &str),
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    y_label_area: u32,
) -> Result<Axes<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut ctx = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(y_label_area)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    ctx.configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    Ok(ctx)
}

/// Smallest and largest x and y of the points (infinite when there are none).
fn bounds<'p>(points: impl Iterator<Item = &'p (f64, f64)>) -> ((f64, f64), (f64, f64)) {
    points.fold(
        (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        ),
        |((x0, x1), (y0, y1)), &(x, y)| ((x0.min(x), x1.max(x)), (y0.min(y), y1.max(y))),
    )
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
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let ((x0, x1), (y0, y1)) = bounds(chart.series.iter().flat_map(|s| s.points.iter()));
    let (x0, x1) = padded(x0, x1);
    let (y0, y1) = padded(y0, y1);
    let mut ctx = axes(
        root,
        &chart.title,
        (&chart.x_label, &chart.y_label),
        (x0, x1),
        (y0, y1),
        75,
    )?;
    for s in &chart.series {
        let color = RGBColor(s.color.0, s.color.1, s.color.2);
        ctx.draw_series(LineSeries::new(
            s.points.iter().copied(),
            color.stroke_width(1),
        ))?
        .label(s.label.clone())
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    if !chart.marks_x.is_empty() {
        let tick = 0.04 * (y1 - y0);
        ctx.draw_series(chart.marks_x.iter().map(|&x| {
            PathElement::new(vec![(x, y0), (x, y0 + tick)], CONTACT_RED.stroke_width(1))
        }))?
        .label("contact onset")
        .legend(|(x, y)| {
            PathElement::new(
                vec![(x + 9, y - 6), (x + 9, y + 6)],
                CONTACT_RED.stroke_width(2),
            )
        });
    }
    if chart.series.len() > 1 || !chart.marks_x.is_empty() {
        ctx.configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    Ok(())
}

fn draw_orbit<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &OrbitChart,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let mut extent = chart
        .points
        .iter()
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
        let probe = ChartBuilder::on(root)
            .caption(&chart.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(-extent..extent, -extent..extent)?;
        probe.plotting_area().dim_in_pixel()
    };
    root.fill(&WHITE)?;
    let (w, h) = (f64::from(w.max(1)), f64::from(h.max(1)));
    let (ex, ey) = if w >= h {
        (extent * w / h, extent)
    } else {
        (extent, extent * h / w)
    };
    let mut ctx = ChartBuilder::on(root)
        .caption(&chart.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(-ex..ex, -ey..ey)?;
    ctx.configure_mesh()
        .x_desc(format!("X ({})", chart.unit))
        .y_desc(format!("Y ({})", chart.unit))
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    ctx.draw_series(LineSeries::new(
        chart.points.iter().copied(),
        BLUE.stroke_width(1),
    ))?
    .label("orbit")
    .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLUE.stroke_width(2)));
    if let Some(c) = chart.clearance {
        let circle = circle_points(c);
        ctx.draw_series(LineSeries::new(circle, STATOR_GREY.stroke_width(2)))?
            .label("clearance")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], STATOR_GREY.stroke_width(2))
            });
    }
    if !chart.contacts.is_empty() {
        ctx.draw_series(
            chart
                .contacts
                .iter()
                .map(|&p| Circle::new(p, 2, CONTACT_RED.filled())),
        )?
        .label("contact onset")
        .legend(|(x, y)| Circle::new((x + 9, y), 3, CONTACT_RED.filled()));
    }
    ctx.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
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
    /// The points, in plot units.
    pub points: Vec<(f64, f64)>,
    /// Same scale on both axes, centred on the origin (for X-Y sections).
    pub equal_axes: bool,
    /// A circle of this radius about the origin (the clearance), with equal axes.
    pub circle: Option<f64>,
    /// Size in pixels.
    pub size: (u32, u32),
}

/// Renders `chart` to `<stem>.png` and `<stem>.svg`.
pub fn render_scatter_chart(chart: &ScatterChart, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    render(chart, stem)
}

fn draw_scatter<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &ScatterChart,
) -> DrawResult<DB> {
    root.fill(&WHITE)?;
    let ((x0, x1), (y0, y1)) = bounds(chart.points.iter());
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
        root,
        &chart.title,
        (&chart.x_label, &chart.y_label),
        (x0, x1),
        (y0, y1),
        75,
    )?;
    if let Some(c) = chart.circle {
        ctx.draw_series(LineSeries::new(
            circle_points(c),
            STATOR_GREY.stroke_width(2),
        ))?;
    }
    ctx.draw_series(
        chart
            .points
            .iter()
            .map(|&p| Circle::new(p, 2, BLUE.filled())),
    )?;
    Ok(())
}

/// A colour map: values on a grid of x (rows) and y (columns), shaded by log10 of the value.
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
    /// Decades shown below the largest value.
    pub decades: f64,
    /// Size in pixels.
    pub size: (u32, u32),
}

/// Renders `map` to `<stem>.png` and `<stem>.svg`.
pub fn render_heat_map(map: &HeatMap, stem: &Path) -> Result<[PathBuf; 2], PlotError> {
    render(map, stem)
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

fn draw_heat<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, map: &HeatMap) -> DrawResult<DB> {
    root.fill(&WHITE)?;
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
    let mut ctx = ChartBuilder::on(root)
        .caption(&map.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(xe[0]..xe[xe.len() - 1], ye[0]..ye[ye.len() - 1])?;
    ctx.configure_mesh()
        .x_desc(&map.x_label)
        .y_desc(&map.y_label)
        .label_style(("sans-serif", 14))
        .disable_mesh()
        .draw()?;
    for (i, row) in map.values.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            if v > 0.0 && top > 0.0 {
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
    Ok(())
}
