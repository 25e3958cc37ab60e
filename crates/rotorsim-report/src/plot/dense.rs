//! The orbit from the dense output: `run --plot` records X and Y on a second, finer grid from
//! the same dense output as the files (the integration is unchanged), so that an orbit whose
//! contact period (about 1.1 ms in the paper's rub cases) is close to the 1 ms output step is
//! not drawn as a polygon.

use rotorsim::interface::{Column, StatorInfo};
use rotorsim::simulate::{ContactRecord, RecordSink};

/// The spacing `run --plot` records the orbit at (s): about ten points per contact period.
pub const DENSE_ORBIT_STEP_S: f64 = 1e-4;

/// Keeps t, X and Y of every row of the dense grid (columns `t_s`, `x_m`, `y_m`).
#[derive(Debug, Clone, Default)]
pub struct DenseOrbit {
    /// The grid spacing (s).
    pub step_s: f64,
    /// (t (s), X (m), Y (m)).
    pub points: Vec<(f64, f64, f64)>,
    index: Option<(usize, usize, usize)>,
}

impl DenseOrbit {
    /// An empty record for a grid of spacing `step_s`.
    pub fn new(step_s: f64) -> Self {
        Self {
            step_s,
            ..Self::default()
        }
    }
}

impl RecordSink for DenseOrbit {
    fn begin(&mut self, columns: &[Column], _: &[StatorInfo]) -> std::io::Result<()> {
        let at = |name: &str| columns.iter().position(|c| c.name == name);
        self.index = match (at("t_s"), at("x_m"), at("y_m")) {
            (Some(t), Some(x), Some(y)) => Some((t, x, y)),
            _ => None,
        };
        Ok(())
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        if let Some((t, x, y)) = self.index {
            self.points.push((row[t], row[x], row[y]));
        }
        Ok(())
    }
    fn contact(&mut self, _: &ContactRecord) -> std::io::Result<()> {
        Ok(())
    }
}
