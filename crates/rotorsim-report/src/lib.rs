//! Plots and reports for rotorsim: time histories and orbits rendered to PNG and SVG with an
//! embedded font (no system fonts needed), and the `rotorsim paper` comparison with the
//! founding paper's figures 4-11.

pub mod charts;
mod doc;
mod encode;
mod font;
pub mod paper;

pub use charts::{
    render_cascade, render_heat_map, render_line_chart, render_orbit_chart, render_scatter_chart,
    Cascade, Frame, HeatMap, LineChart, OrbitChart, PlotError, PointSet, Rendered, ScatterChart,
    Series,
};
pub mod analyses;
pub mod linear_files;
pub mod plot;
