//! The report crate's tests, one module per file beside this one (one binary, so that a
//! change links one test executable instead of one per file).

mod analyses;
mod fe_plot;
mod paper_report;
mod render;
mod sweep_map;
