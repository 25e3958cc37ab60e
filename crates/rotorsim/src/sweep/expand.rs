//! A validated sweep: the base case, the grid axes and random parameters, and the values of
//! run `i`. Runs are numbered from 0 with the first grid axis varying slowest and the Monte
//! Carlo sample fastest.

use super::draw::{normal, uniform};
use super::schema::{DistributionName, ParameterEntry, Scale, SweepFile};
use super::table::ColumnType;
use super::SweepError;
use crate::case::{self, AnyCaseFile};
use std::path::Path;

/// How one parameter gets its values.
#[derive(Debug, Clone)]
enum Source {
    /// Grid values (explicit or spaced), indexed by the axis position.
    Grid(Vec<toml::Value>),
    /// A random draw per run.
    Random(Distribution),
}

/// A distribution with its parameters, checked.
#[derive(Debug, Clone, Copy)]
enum Distribution {
    Uniform { low: f64, high: f64 },
    Normal { mean: f64, std: f64 },
    Lognormal { mu: f64, sigma: f64 },
}

/// One varied parameter: its key (and column name), column type and source.
#[derive(Debug, Clone)]
pub struct Parameter {
    /// The dotted case key.
    pub key: String,
    /// The column type of its values.
    pub kind: ColumnType,
    source: Source,
    /// The grid axis it belongs to (None for random parameters).
    axis: Option<usize>,
}

/// A checked sweep, ready to run: everything needed to build the case of any run index.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The base case (of either model), before any override.
    pub base: AnyCaseFile,
    /// Where the base case came from, for messages.
    pub base_source: String,
    /// The base overrides, as `key=value`.
    pub base_sets: Vec<String>,
    /// The varied parameters in column order.
    pub parameters: Vec<Parameter>,
    /// Grid axis lengths, first axis slowest.
    axes: Vec<usize>,
    /// Monte Carlo samples per grid point (1 without random parameters).
    samples: u64,
    /// Seed of the random draws.
    pub seed: u64,
    /// Per-run wall-clock limit (s).
    pub max_wall_s: Option<f64>,
    /// Hash of the sweep file and of the base case file it names (hex): a resumed sweep
    /// refuses a folder written with another.
    pub hash: String,
    /// The sweep file's text, kept in the output folder.
    pub text: String,
}

impl Sweep {
    /// Reads and checks the sweep file at `path`.
    pub fn from_path(path: &Path) -> Result<Self, SweepError> {
        let text = std::fs::read_to_string(path).map_err(|e| SweepError::Read {
            file: path.display().to_string(),
            reason: e.to_string(),
        })?;
        Self::from_text(&text, path)
    }

    /// Checks the sweep file `text`; `path` names it in messages and anchors a relative
    /// `base.case` path.
    pub fn from_text(text: &str, path: &Path) -> Result<Self, SweepError> {
        let file_name = path.display().to_string();
        let invalid = |field: &str, value: String, allowed: &str| SweepError::Invalid {
            file: file_name.clone(),
            field: field.into(),
            value,
            allowed: allowed.into(),
        };
        let parsed: SweepFile = toml::from_str(text).map_err(|e| SweepError::Parse {
            file: file_name.clone(),
            message: e.to_string().lines().next().unwrap_or("").to_string(),
        })?;
        let mut hashed = text.as_bytes().to_vec();
        let b = &parsed.base;
        let chosen = [b.paper_case.is_some(), b.case.is_some(), b.inline.is_some()];
        let given = chosen.iter().filter(|c| **c).count();
        if given != 1 {
            return Err(invalid(
                "base",
                format!("{given} of paper_case, case, inline"),
                "exactly one of paper_case, case or [base.inline]",
            ));
        }
        let (base, base_source) = match (&b.paper_case, &b.case, &b.inline) {
            (Some(name), _, _) => {
                let case = crate::simulate::builtin_case(name)?.ok_or_else(|| {
                    invalid(
                        "base.paper_case",
                        name.clone(),
                        &format!("one of {}", case::builtin_case_names()),
                    )
                })?;
                (
                    AnyCaseFile::FourDof(Box::new(case)),
                    format!("built-in case {name}"),
                )
            }
            (_, Some(rel), _) => {
                let full = path.parent().unwrap_or(Path::new("")).join(rel);
                let case_text = case::read_case_text(&full)?;
                hashed.push(0xff);
                hashed.extend_from_slice(case_text.as_bytes());
                let source = full.display().to_string();
                (AnyCaseFile::parse_text(&case_text, &source)?, source)
            }
            (None, None, inline) => {
                let empty = toml::Table::new();
                let table = inline.as_ref().unwrap_or(&empty);
                let source = format!("{file_name} [base.inline]");
                let case_text = toml::to_string(table).map_err(|e| SweepError::Parse {
                    file: source.clone(),
                    message: e.to_string(),
                })?;
                (AnyCaseFile::parse_text(&case_text, &source)?, source)
            }
        };
        let base_sets: Vec<String> = b.set.iter().map(|(k, v)| format!("{k}={v}")).collect();
        // The base must be a valid case by itself, so that a bad base is one error, not a
        // table of failed rows.
        base.with_overrides(&base_sets, &base_source)?
            .validate(&base_source)?;

        let mut parameters = Vec::new();
        let mut axes: Vec<usize> = Vec::new();
        let mut groups: Vec<(String, usize)> = Vec::new();
        for (n, entry) in parsed.parameters.iter().enumerate() {
            let field = |name: &str| format!("parameter[{n}].{name}");
            if entry.key.trim().is_empty() {
                return Err(invalid(&field("key"), String::new(), "a dotted case key"));
            }
            if parameters.iter().any(|p: &Parameter| p.key == entry.key) {
                return Err(invalid(&field("key"), entry.key.clone(), "each key once"));
            }
            let (source, kind) = parameter_source(entry, &|name, value, allowed| {
                invalid(&field(name), value, allowed)
            })?;
            let axis = match &source {
                Source::Random(_) => None,
                Source::Grid(values) => {
                    let len = values.len();
                    match &entry.group {
                        Some(g) => match groups.iter().find(|(name, _)| name == g) {
                            Some(&(_, a)) if axes[a] == len => Some(a),
                            Some(&(_, a)) => {
                                return Err(invalid(
                                    &field("group"),
                                    format!("{g} with {len} values"),
                                    &format!("the group's length, {}", axes[a]),
                                ))
                            }
                            None => {
                                groups.push((g.clone(), axes.len()));
                                axes.push(len);
                                Some(axes.len() - 1)
                            }
                        },
                        None => {
                            axes.push(len);
                            Some(axes.len() - 1)
                        }
                    }
                }
            };
            if axis.is_none() && entry.group.is_some() {
                return Err(invalid(
                    &field("group"),
                    entry.group.clone().unwrap_or_default(),
                    "groups of grid parameters only",
                ));
            }
            parameters.push(Parameter {
                key: entry.key.clone(),
                kind,
                source,
                axis,
            });
        }
        let random = parameters.iter().any(|p| p.axis.is_none());
        let samples = match (parsed.sweep.samples, random) {
            (Some(0), _) => return Err(invalid("sweep.samples", "0".into(), "at least 1")),
            (Some(s), true) => s,
            (None, true) => {
                return Err(invalid(
                    "sweep.samples",
                    "missing".into(),
                    "a sample count for the random parameters",
                ))
            }
            (Some(s), false) => {
                return Err(invalid(
                    "sweep.samples",
                    s.to_string(),
                    "only with a parameter that has a distribution",
                ))
            }
            (None, false) => 1,
        };
        if let Some(m) = parsed.sweep.max_wall_s {
            if !(m.is_finite() && m > 0.0) {
                return Err(invalid(
                    "sweep.max_wall_s",
                    m.to_string(),
                    "a finite number of seconds > 0",
                ));
            }
        }
        let sweep = Self {
            base,
            base_source,
            base_sets,
            parameters,
            axes,
            samples,
            seed: parsed.sweep.seed.unwrap_or(0),
            max_wall_s: parsed.sweep.max_wall_s,
            hash: format!("{:016x}", fnv1a64(&hashed)),
            text: text.to_string(),
        };
        sweep.len_checked().ok_or_else(|| {
            invalid(
                "parameter",
                "the product of the grid".into(),
                "fewer than 2^63 runs",
            )
        })?;
        sweep.check_parameters(&file_name)?;
        Ok(sweep)
    }

    fn len_checked(&self) -> Option<u64> {
        self.axes
            .iter()
            .try_fold(self.samples, |acc, &len| acc.checked_mul(len as u64))
            .filter(|n| *n < (1 << 63))
    }

    /// The number of runs.
    pub fn len(&self) -> u64 {
        self.len_checked().unwrap_or(0)
    }

    /// Whether the sweep has no runs (never, once checked).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The varied values of run `index`, in parameter order. A random draw depends on the
    /// seed, the run index and the parameter's position only.
    pub fn values(&self, index: u64) -> Vec<toml::Value> {
        let mut grid = index / self.samples;
        let mut position = vec![0usize; self.axes.len()];
        for (a, &len) in self.axes.iter().enumerate().rev() {
            position[a] = (grid % len as u64) as usize;
            grid /= len as u64;
        }
        self.parameters
            .iter()
            .enumerate()
            .map(|(p, param)| match (&param.source, param.axis) {
                (Source::Grid(values), Some(a)) => values[position[a]].clone(),
                (Source::Random(d), _) => toml::Value::Float(d.draw(self.seed, index, p as u64)),
                (Source::Grid(values), None) => values[0].clone(),
            })
            .collect()
    }

    /// The first run in which parameter `p` takes its grid value `k`: sample 0, every other
    /// axis at its first value (its zipped partners at their `k`-th). Run 0 for a random
    /// parameter.
    pub(super) fn run_with(&self, p: usize, k: usize) -> u64 {
        let Some(axis) = self.parameters[p].axis else {
            return 0;
        };
        let faster: u64 = self.axes[axis + 1..].iter().map(|&l| l as u64).product();
        k as u64 * faster * self.samples
    }

    /// The overrides of run `index`: the base's, then the varied values.
    pub fn sets(&self, index: u64) -> Vec<String> {
        let mut sets = self.base_sets.clone();
        for (p, v) in self.parameters.iter().zip(self.values(index)) {
            sets.push(format!("{}={}", p.key, v));
        }
        sets
    }
}

impl Parameter {
    /// The values a check before the run tries: a grid's values, at most `most` of them (the
    /// first, the last and evenly spaced ones between: every range a case field allows is an
    /// interval, so a spaced grid, monotone, is valid where its ends are); the ends of a
    /// uniform draw's range; mean +- `sigmas` standard deviations of a normal (and of a
    /// lognormal's underlying normal, exponentiated), with the mean or median itself.
    /// Each value comes with its grid index (`None` for a random draw's).
    pub(super) fn checked_values(
        &self,
        sigmas: f64,
        most: usize,
    ) -> Vec<(Option<usize>, toml::Value)> {
        match &self.source {
            Source::Grid(values) if values.len() > most.max(2) => {
                let (n, k) = (values.len(), most.max(2));
                (0..k)
                    .map(|j| j * (n - 1) / (k - 1))
                    .map(|i| (Some(i), values[i].clone()))
                    .collect()
            }
            Source::Grid(values) => values
                .iter()
                .cloned()
                .enumerate()
                .map(|(i, v)| (Some(i), v))
                .collect(),
            Source::Random(d) => {
                let ends = match *d {
                    Distribution::Uniform { low, high } => vec![low, high],
                    Distribution::Normal { mean, std } => {
                        vec![mean - sigmas * std, mean, mean + sigmas * std]
                    }
                    Distribution::Lognormal { mu, sigma } => vec![
                        (mu - sigmas * sigma).exp(),
                        mu.exp(),
                        (mu + sigmas * sigma).exp(),
                    ],
                };
                ends.into_iter()
                    .map(|v| (None, toml::Value::Float(v)))
                    .collect()
            }
        }
    }
}

impl Distribution {
    fn draw(self, seed: u64, run: u64, parameter: u64) -> f64 {
        match self {
            Self::Uniform { low, high } => low + (high - low) * uniform(seed, run, parameter, 0),
            Self::Normal { mean, std } => mean + std * normal(seed, run, parameter),
            Self::Lognormal { mu, sigma } => (mu + sigma * normal(seed, run, parameter)).exp(),
        }
    }
}

type Refuse<'a> = dyn Fn(&str, String, &str) -> SweepError + 'a;

/// The parameter's values or distribution, and the column type.
fn parameter_source(
    e: &ParameterEntry,
    refuse: &Refuse<'_>,
) -> Result<(Source, ColumnType), SweepError> {
    let grid = e.from.is_some() || e.to.is_some() || e.steps.is_some() || e.scale.is_some();
    let dist_fields = [e.low, e.high, e.mean, e.std, e.mu, e.sigma];
    let kinds = [e.values.is_some(), grid, e.distribution.is_some()];
    if kinds.iter().filter(|k| **k).count() != 1 {
        return Err(refuse(
            "key",
            e.key.clone(),
            "exactly one of values, from/to/steps or distribution",
        ));
    }
    if e.distribution.is_none() && dist_fields.iter().any(Option::is_some) {
        return Err(refuse(
            "distribution",
            "missing".into(),
            "low/high, mean/std and mu/sigma only with a distribution",
        ));
    }
    if let Some(values) = &e.values {
        return explicit_values(values, refuse).map(|(v, k)| (Source::Grid(v), k));
    }
    let finite = |name: &str, v: Option<f64>| -> Result<f64, SweepError> {
        match v {
            Some(x) if x.is_finite() => Ok(x),
            Some(x) => Err(refuse(name, x.to_string(), "a finite number")),
            None => Err(refuse(name, "missing".into(), "a number")),
        }
    };
    if grid {
        let (from, to) = (finite("from", e.from)?, finite("to", e.to)?);
        let steps = e
            .steps
            .ok_or_else(|| refuse("steps", "missing".into(), "a count >= 1"))?;
        if steps == 0 || steps > 10_000_000 {
            return Err(refuse("steps", steps.to_string(), "1 to 10 000 000"));
        }
        let scale = e.scale.unwrap_or_default();
        if scale == Scale::Log && !(from > 0.0 && to > 0.0) {
            return Err(refuse(
                "from",
                format!("{from} to {to}"),
                "both > 0 for scale = \"log\"",
            ));
        }
        let values = (0..steps)
            .map(|k| toml::Value::Float(grid_value(from, to, k, steps, scale)))
            .collect();
        return Ok((Source::Grid(values), ColumnType::Float));
    }
    let allowed_fields = |used: [&str; 2]| -> Result<(), SweepError> {
        let names = ["low", "high", "mean", "std", "mu", "sigma"];
        for (name, v) in names.iter().zip(dist_fields) {
            if v.is_some() && !used.contains(name) {
                return Err(refuse(
                    name,
                    "given".into(),
                    &format!("{} for this distribution", used.join(" and ")),
                ));
            }
        }
        Ok(())
    };
    let dist = match e.distribution {
        Some(DistributionName::Uniform) => {
            allowed_fields(["low", "high"])?;
            let (low, high) = (finite("low", e.low)?, finite("high", e.high)?);
            if low > high {
                return Err(refuse("high", high.to_string(), &format!(">= low ({low})")));
            }
            Distribution::Uniform { low, high }
        }
        Some(DistributionName::Normal) => {
            allowed_fields(["mean", "std"])?;
            let (mean, std) = (finite("mean", e.mean)?, finite("std", e.std)?);
            if std < 0.0 {
                return Err(refuse("std", std.to_string(), ">= 0"));
            }
            Distribution::Normal { mean, std }
        }
        Some(DistributionName::Lognormal) | None => {
            allowed_fields(["mu", "sigma"])?;
            let (mu, sigma) = (finite("mu", e.mu)?, finite("sigma", e.sigma)?);
            if sigma < 0.0 {
                return Err(refuse("sigma", sigma.to_string(), ">= 0"));
            }
            Distribution::Lognormal { mu, sigma }
        }
    };
    Ok((Source::Random(dist), ColumnType::Float))
}

/// The k-th of `steps` grid values; the ends are `from` and `to` exactly.
fn grid_value(from: f64, to: f64, k: u64, steps: u64, scale: Scale) -> f64 {
    if steps == 1 || k == 0 {
        return from;
    }
    if k + 1 == steps {
        return to;
    }
    let f = k as f64 / (steps - 1) as f64;
    match scale {
        Scale::Linear => from + (to - from) * f,
        Scale::Log => (from.ln() + (to.ln() - from.ln()) * f).exp(),
    }
}

/// Checks an explicit value list: non-empty, one kind. Integers mixed with floats become
/// floats; arrays and tables are kept as TOML text in a text column.
fn explicit_values(
    values: &[toml::Value],
    refuse: &Refuse<'_>,
) -> Result<(Vec<toml::Value>, ColumnType), SweepError> {
    use toml::Value as V;
    if values.is_empty() {
        return Err(refuse("values", "[]".into(), "at least one value"));
    }
    let kind_of = |v: &V| match v {
        V::Integer(_) => ColumnType::Int,
        V::Float(_) => ColumnType::Float,
        V::Boolean(_) => ColumnType::Bool,
        _ => ColumnType::Text,
    };
    let numeric = values
        .iter()
        .all(|v| matches!(v, V::Integer(_) | V::Float(_)));
    let kind = if numeric && values.iter().any(|v| matches!(v, V::Float(_))) {
        ColumnType::Float
    } else {
        kind_of(&values[0])
    };
    if !numeric && values.iter().any(|v| kind_of(v) != kind) {
        return Err(refuse(
            "values",
            format!("{values:?}"),
            "values of one kind (numbers, strings, booleans or arrays)",
        ));
    }
    if let Some(bad) = values
        .iter()
        .find(|v| matches!(v, V::Float(x) if !x.is_finite()))
    {
        return Err(refuse("values", bad.to_string(), "finite numbers"));
    }
    let values = values
        .iter()
        .map(|v| match (kind, v) {
            (ColumnType::Float, V::Integer(i)) => V::Float(*i as f64),
            _ => v.clone(),
        })
        .collect();
    Ok((values, kind))
}

/// FNV-1a, 64 bits: enough to tell a changed sweep file from the one a folder was written
/// with (not a defence against a deliberate collision).
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}
