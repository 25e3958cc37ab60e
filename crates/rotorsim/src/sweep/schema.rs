//! The sweep file as written (TOML): a base case, the parameters to vary and how.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// A sweep file: `[sweep]` settings, a `[base]` case and `[[parameter]]` entries.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    /// Monte Carlo settings and per-run limits.
    #[serde(default)]
    pub sweep: SweepSection,
    /// The case every point starts from.
    pub base: BaseSection,
    /// The varied parameters, in column order. Grids (and zipped groups) multiply; random
    /// parameters are drawn `samples` times for every grid point.
    #[serde(default, rename = "parameter")]
    pub parameters: Vec<ParameterEntry>,
}

/// `[sweep]`: Monte Carlo sample count, seed, and a wall-clock limit per run.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSection {
    /// Random draws per grid point (required when a parameter has a `distribution`).
    pub samples: Option<u64>,
    /// Seed of the random draws (default 0). A run's draws depend on the seed and its run
    /// index only.
    pub seed: Option<u64>,
    /// Stop each run after this much wall time (s): the row's outcome is `wall-clock-limit`.
    pub max_wall_s: Option<f64>,
}

/// `[base]`: exactly one of `paper_case`, `case` (a path, relative to the sweep file) or an
/// `[base.inline]` case table, plus overrides applied before the varied parameters.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BaseSection {
    /// A built-in case by name (`rotorsim cases`).
    pub paper_case: Option<String>,
    /// A case file, relative to the sweep file's folder.
    pub case: Option<PathBuf>,
    /// A case written inline, with the case file's schema.
    pub inline: Option<toml::Table>,
    /// Overrides as `--set` takes them: dotted key (array indices allowed) to TOML value.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
}

/// How a grid's points are spaced.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Scale {
    /// Equal steps from `from` to `to` (the default).
    #[default]
    Linear,
    /// Equal ratios from `from` to `to` (both > 0).
    Log,
}

/// A random parameter's distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum DistributionName {
    /// Uniform on [`low`, `high`).
    Uniform,
    /// Normal with `mean` and `std`.
    Normal,
    /// exp(N(`mu`, `sigma`)): `mu` and `sigma` are those of the logarithm.
    Lognormal,
}

/// One `[[parameter]]`: a dotted case key and one of an explicit list (`values`), a grid
/// (`from`, `to`, `steps`, `scale`) or a distribution.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterEntry {
    /// Dotted key into the case schema, as `--set` takes it (`stator.clearance_m`,
    /// `disk[1].unbalance_kg_m`). It names the parameter's column.
    pub key: String,
    /// Explicit values (numbers, strings, booleans or arrays; of one kind).
    pub values: Option<Vec<toml::Value>>,
    /// First grid value.
    pub from: Option<f64>,
    /// Last grid value.
    pub to: Option<f64>,
    /// Number of grid values (>= 1).
    pub steps: Option<u64>,
    /// Grid spacing (default linear).
    pub scale: Option<Scale>,
    /// Random draws from this distribution.
    pub distribution: Option<DistributionName>,
    /// Uniform lower bound.
    pub low: Option<f64>,
    /// Uniform upper bound.
    pub high: Option<f64>,
    /// Normal mean.
    pub mean: Option<f64>,
    /// Normal standard deviation (>= 0).
    pub std: Option<f64>,
    /// Lognormal: mean of the logarithm.
    pub mu: Option<f64>,
    /// Lognormal: standard deviation of the logarithm (>= 0).
    pub sigma: Option<f64>,
    /// Parameters with the same group vary together (zipped; equal lengths), as one axis of
    /// the grid.
    pub group: Option<String>,
}
