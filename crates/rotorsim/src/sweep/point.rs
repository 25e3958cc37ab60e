//! One point of a sweep as plain data: the base case, the overrides and the varied values of
//! one run id, everything a worker needs to run it and make its row. Written as TOML, a point
//! crosses process and machine boundaries (a Python executor, a Dask cluster) without the
//! sweep file or its base case file.

use super::expand::Sweep;
use super::SweepError;
use crate::case::AnyCaseFile;
use serde::{Deserialize, Serialize};

/// Run `run_id` of a sweep, self-contained.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point {
    /// The run id (its index in the sweep).
    pub run_id: u64,
    /// Where the case comes from, as messages name it (`... (run 7)`).
    pub source: String,
    /// The varied values, in the order of the sweep's parameters (the row's value columns).
    pub values: Vec<toml::Value>,
    /// The overrides: the base's, then the varied values, as `key=value`.
    pub sets: Vec<String>,
    /// Per-run wall-clock limit (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_wall_s: Option<f64>,
    /// The dotted keys a 4-DOF base case file wrote (not part of the case schema, but its
    /// warnings depend on them: a written field the options ignore is warned about).
    pub written: Vec<String>,
    /// The base case (of either model), before any override.
    pub base: AnyCaseFile,
}

impl Sweep {
    /// Run `index` as a self-contained point.
    pub fn point(&self, index: u64) -> Point {
        Point {
            run_id: index,
            source: format!("{} (run {index})", self.base_source),
            values: self.values(index),
            sets: self.sets(index),
            max_wall_s: self.max_wall_s,
            written: self
                .base
                .four_dof()
                .map(|c| c.written.iter().cloned().collect())
                .unwrap_or_default(),
            base: self.base.clone(),
        }
    }
}

impl Point {
    /// The point as TOML text.
    pub fn to_toml(&self) -> Result<String, SweepError> {
        toml::to_string(self).map_err(|e| SweepError::Parse {
            file: format!("sweep point {}", self.run_id),
            message: e.to_string(),
        })
    }

    /// Reads a point written by [`Point::to_toml`].
    pub fn from_toml(text: &str) -> Result<Self, SweepError> {
        toml::from_str(text).map_err(|e| SweepError::Parse {
            file: "sweep point".into(),
            message: e.message().to_string(),
        })
    }

    /// The base case with its written keys, as the sweep read it.
    pub fn base_case(&self) -> AnyCaseFile {
        let mut base = self.base.clone();
        if let AnyCaseFile::FourDof(c) = &mut base {
            c.written = self.written.iter().cloned().collect();
        }
        base
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    const SWEEP: &str = r#"
[sweep]
samples = 2
seed = 7
max_wall_s = 30
[base]
paper_case = "fig9-torsion-stiff-rub"
set = { "solver.end_time_s" = 0.5 }
[[parameter]]
key = "stator.clearance_m"
values = [1.5e-5, 1.7000000000000003e-5]
[[parameter]]
key = "rotor.unbalance_mass_kg"
distribution = "lognormal"
mu = -9.21
sigma = 0.2
[[parameter]]
key = "name"
values = ["a", "b"]
"#;

    #[test]
    fn a_point_read_back_from_its_toml_is_the_same_point() {
        let sweep = Sweep::from_text(SWEEP, Path::new("s.toml")).expect("a valid sweep");
        for i in 0..sweep.len() {
            let point = sweep.point(i);
            let text = point.to_toml().expect("a point writes as TOML");
            let back = Point::from_toml(&text).expect("and reads back");
            assert_eq!(back, point, "run {i}");
            assert_eq!(back.values, sweep.values(i));
            assert_eq!(back.max_wall_s, Some(30.0));
        }
    }

    #[test]
    fn a_point_that_is_no_point_is_refused_with_the_field() {
        let e = Point::from_toml("run_id = 1\nsource = \"x\"\n").expect_err("no point");
        assert!(e.to_string().contains("missing field"), "{e}");
    }
}
