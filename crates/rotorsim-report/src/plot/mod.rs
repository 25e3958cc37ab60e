//! `rotorsim plot`: the figures of any run folder, read from its files by column name
//! (`timeseries.csv`, `contacts.csv`, `summary.json`, `case.toml`), and overlays of several
//! runs on the same axes with a legend by case name. `figures.rs` decides which figures the
//! columns allow (a 4-DOF run's from `x_m`, `y_m`, `psi_rad`; a finite-element run's per probe
//! `x_<probe>_m`, ... and per stator), as chart data; `plot_runs` draws them. A figure whose
//! columns a folder lacks is skipped and the reason reported.

mod dense;
mod figures;
mod run_folder;
mod sweep_map;
mod table;

pub use dense::{DenseOrbit, DENSE_ORBIT_STEP_S};
pub use figures::{plan_figures, Figure, FigurePlan};
pub use run_folder::{Commanded, RunFolder, StatorSite};
pub use sweep_map::{plot_sweep_map, MapChoice, SweepFolder, DEFAULT_SCALAR};
pub use table::Table;

use crate::charts::{render_line_chart, render_orbit_chart, PlotError};
use std::path::{Path, PathBuf};

const MICRO: f64 = 1e6;
const PALETTE: [(u8, u8, u8); 8] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
    (188, 189, 34),
];

/// What can stop `rotorsim plot`.
#[derive(Debug, thiserror::Error)]
pub enum PlotRunError {
    /// The folder is not a run's output folder.
    #[error("{dir}: not a run folder: {reason}")]
    NotARun {
        /// The folder.
        dir: String,
        /// What is missing or unreadable.
        reason: String,
    },
    /// A sweep folder whose heat map cannot be drawn as asked.
    #[error("{dir}: no heat map: {reason}")]
    Sweep {
        /// The sweep folder (or the figure's path).
        dir: String,
        /// Why, with what is allowed.
        reason: String,
    },
    /// Creating the output folder failed.
    #[error("cannot create {path}: {source}")]
    Io {
        /// The folder.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Drawing failed.
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// What `plot` wrote and what it skipped, and why.
#[derive(Debug, Clone, Default)]
pub struct PlotOutcome {
    /// The PNG files written (each with an SVG beside it).
    pub written: Vec<PathBuf>,
    /// Figures not drawn, with the reason.
    pub skipped: Vec<String>,
}

/// Draws every figure the runs' columns allow ([`plan_figures`]) into `out`.
pub fn plot_runs(runs: &[RunFolder], out: &Path) -> Result<PlotOutcome, PlotRunError> {
    std::fs::create_dir_all(out).map_err(|source| PlotRunError::Io {
        path: out.display().to_string(),
        source,
    })?;
    let plan = plan_figures(runs);
    let mut result = PlotOutcome {
        written: Vec::new(),
        skipped: plan.skipped,
    };
    for figure in &plan.figures {
        let png = match figure {
            Figure::Line { stem, chart } => render_line_chart(chart, &out.join(stem))?.png,
            Figure::Orbit { stem, chart } => render_orbit_chart(chart, &out.join(stem))?.png,
        };
        result.written.push(png);
    }
    Ok(result)
}
