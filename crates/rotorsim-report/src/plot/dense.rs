//! The orbit from the dense output: `run --plot` records X and Y on a second, finer grid from
//! the same dense output as the files (the integration is unchanged), so that an orbit whose
//! contact period (about 1.1 ms in the paper's rub cases) is close to the 1 ms output step is
//! not drawn as a polygon.

use rotorsim::interface::{Column, StatorInfo};
use rotorsim::simulate::{ContactRecord, RecordSink};

/// The spacing `run --plot` records the orbit at (s): about ten points per contact period.
pub const DENSE_ORBIT_STEP_S: f64 = 1e-4;

/// Keeps t, X and Y of every row of the dense grid: the columns `x_m`, `y_m` of the 4-DOF
/// rotor, else the first probe's `x_<probe>_m`, `y_<probe>_m` (a stator's node first, where
/// the rub is).
#[derive(Debug, Clone, Default)]
pub struct DenseOrbit {
    /// The grid spacing (s).
    pub step_s: f64,
    /// (t (s), X (m), Y (m)).
    pub points: Vec<(f64, f64, f64)>,
    /// The columns recorded (X, Y), once the run has begun.
    pub columns: Option<(String, String)>,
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

/// The X and Y columns the dense orbit records among `names`.
fn orbit_columns(names: &[&str], stators: &[StatorInfo]) -> Option<(String, String)> {
    if names.contains(&"x_m") && names.contains(&"y_m") {
        return Some(("x_m".into(), "y_m".into()));
    }
    let has = |p: &str| {
        names.contains(&format!("x_{p}_m").as_str()) && names.contains(&format!("y_{p}_m").as_str())
    };
    let at_stator = stators
        .iter()
        .filter_map(|s| s.label.split_once('_').map(|(_, p)| p.to_string()))
        .find(|p| has(p));
    let first = names
        .iter()
        .filter_map(|n| n.strip_prefix("x_")?.strip_suffix("_m"))
        .find(|p| !p.is_empty() && has(p))
        .map(String::from);
    at_stator
        .or(first)
        .map(|p| (format!("x_{p}_m"), format!("y_{p}_m")))
}

impl RecordSink for DenseOrbit {
    fn begin(&mut self, columns: &[Column], stators: &[StatorInfo]) -> std::io::Result<()> {
        let names: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
        let at = |name: &str| names.iter().position(|c| *c == name);
        self.columns = orbit_columns(&names, stators);
        self.index = self
            .columns
            .as_ref()
            .and_then(|(x, y)| Some((at("t_s")?, at(x)?, at(y)?)));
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
