//! `rotorsim plot SWEEPDIR`: a heat map of one summary scalar of a sweep (`sweep.csv`, read
//! with the column types of its `sweep-manifest.json`) over two of its varied parameters.
//! Points not on a grid (random draws) cannot shade cells and are refused with the reason;
//! with more than two varied parameters each cell is the mean over the others, as the title
//! says.

use super::PlotRunError;
use crate::charts::{render_heat_map, HeatMap, Rendered};
use rotorsim::sweep::{Cell, ColumnType, Manifest, Table};
use std::path::Path;

/// The scalar drawn when none is asked for.
pub const DEFAULT_SCALAR: &str = "r_max_m";

/// A sweep folder's table and which of its columns are the varied parameters.
#[derive(Debug, Clone)]
pub struct SweepFolder {
    /// The folder.
    pub dir: std::path::PathBuf,
    /// The table (sweep.csv).
    pub table: Table,
    /// The varied keys, in table order (the columns between `run_id` and `outcome`).
    pub varied: Vec<String>,
}

impl SweepFolder {
    /// Whether `dir` is a sweep's output folder.
    pub fn is_sweep(dir: &Path) -> bool {
        dir.join("sweep.csv").is_file() && dir.join("sweep-manifest.json").is_file()
    }

    /// Reads sweep.csv with the column types of sweep-manifest.json.
    pub fn load(dir: &Path) -> Result<Self, PlotRunError> {
        let not_sweep = |reason: String| PlotRunError::Sweep {
            dir: dir.display().to_string(),
            reason,
        };
        let manifest_text = std::fs::read_to_string(dir.join("sweep-manifest.json"))
            .map_err(|e| not_sweep(format!("sweep-manifest.json: {e}")))?;
        let manifest: Manifest = serde_json::from_str(&manifest_text)
            .map_err(|e| not_sweep(format!("sweep-manifest.json: {e}")))?;
        let path = dir.join("sweep.csv");
        let text =
            std::fs::read_to_string(&path).map_err(|e| not_sweep(format!("sweep.csv: {e}")))?;
        let table = Table::from_csv(&text, &manifest.columns, &path.display().to_string())
            .map_err(|e| not_sweep(e.to_string()))?;
        let names: Vec<&str> = table.columns.iter().map(|c| c.name.as_str()).collect();
        let (Some(first), Some(outcome)) = (
            names.iter().position(|n| *n == "run_id"),
            names.iter().position(|n| *n == "outcome"),
        ) else {
            return Err(not_sweep(
                "sweep.csv has no run_id and outcome columns".into(),
            ));
        };
        let varied = names[first + 1..outcome.max(first + 1)]
            .iter()
            .map(|s| s.to_string())
            .collect();
        Ok(Self {
            dir: dir.to_path_buf(),
            table,
            varied,
        })
    }

    /// The numeric columns after `message` (the summary scalars), for error messages.
    pub fn scalars(&self) -> Vec<String> {
        let start = self.table.column_index("message").map_or(0, |i| i + 1);
        self.table.columns[start..]
            .iter()
            .filter(|c| matches!(c.kind, ColumnType::Float | ColumnType::Int))
            .map(|c| c.name.clone())
            .collect()
    }

    fn numbers(&self, name: &str) -> Option<Vec<Option<f64>>> {
        let i = self.table.column_index(name)?;
        Some(
            self.table
                .rows
                .iter()
                .map(|r| match &r[i] {
                    Cell::Float(v) if v.is_finite() => Some(*v),
                    Cell::Int(v) => Some(*v as f64),
                    _ => None,
                })
                .collect(),
        )
    }
}

/// What the heat map is of.
#[derive(Debug, Clone)]
pub struct MapChoice {
    /// The summary scalar (a column of sweep.csv).
    pub scalar: String,
    /// The two varied keys (x, then y); `None`: the first two.
    pub axes: Option<(String, String)>,
}

/// Sorted distinct values.
fn distinct(values: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The heat map of `choice.scalar` over the two chosen varied keys, drawn at `stem`.
pub fn plot_sweep_map(
    sweep: &SweepFolder,
    choice: &MapChoice,
    title_name: &str,
    stem: &Path,
) -> Result<Rendered, PlotRunError> {
    let refuse = |reason: String| PlotRunError::Sweep {
        dir: sweep.dir.display().to_string(),
        reason,
    };
    let (kx, ky) = match &choice.axes {
        Some((x, y)) => (x.clone(), y.clone()),
        None if sweep.varied.len() >= 2 => (sweep.varied[0].clone(), sweep.varied[1].clone()),
        None => {
            return Err(refuse(format!(
                "a heat map needs two varied parameters; this sweep varies {} ({})",
                sweep.varied.len(),
                sweep.varied.join(", ")
            )))
        }
    };
    for k in [&kx, &ky] {
        if !sweep.varied.contains(k) {
            return Err(refuse(format!(
                "--axes: `{k}` is not a varied parameter of this sweep; allowed: {}",
                sweep.varied.join(", ")
            )));
        }
    }
    if kx == ky {
        return Err(refuse(format!(
            "--axes: `{kx}` twice; give two different parameters"
        )));
    }
    let values = sweep
        .numbers(&choice.scalar)
        .filter(|_| sweep.scalars().contains(&choice.scalar));
    let Some(values) = values else {
        return Err(refuse(format!(
            "--scalar `{}` is not a summary scalar of sweep.csv; allowed: {}",
            choice.scalar,
            sweep.scalars().join(", ")
        )));
    };
    let (Some(xs), Some(ys)) = (sweep.numbers(&kx), sweep.numbers(&ky)) else {
        return Err(refuse(format!(
            "`{kx}` or `{ky}` is not a numeric parameter"
        )));
    };
    let pairs: Vec<(f64, f64, Option<f64>)> = xs
        .iter()
        .zip(&ys)
        .zip(&values)
        .filter_map(|((x, y), v)| Some(((*x)?, (*y)?, *v)))
        .collect();
    let gx = distinct(&pairs.iter().map(|p| p.0).collect::<Vec<_>>());
    let gy = distinct(&pairs.iter().map(|p| p.1).collect::<Vec<_>>());
    if gx.len() < 2 || gy.len() < 2 {
        return Err(refuse(format!(
            "`{kx}` takes {} value(s) and `{ky}` {}: a heat map needs two or more of each",
            gx.len(),
            gy.len()
        )));
    }
    // Random draws put nearly every point on its own row and column: no cells to shade.
    if gx.len() * gy.len() > 4 * pairs.len() {
        return Err(refuse(format!(
            "the {} points are not on a grid of `{kx}` and `{ky}` ({} x {} distinct values): random draws have no cells to shade",
            pairs.len(),
            gx.len(),
            gy.len()
        )));
    }
    let mut sum = vec![vec![0.0; gy.len()]; gx.len()];
    let mut count = vec![vec![0usize; gy.len()]; gx.len()];
    for (x, y, v) in &pairs {
        if let Some(v) = v {
            let i = gx.partition_point(|g| g < x);
            let j = gy.partition_point(|g| g < y);
            sum[i][j] += v;
            count[i][j] += 1;
        }
    }
    let grid: Vec<Vec<f64>> = sum
        .iter()
        .zip(&count)
        .map(|(s, c)| {
            s.iter()
                .zip(c)
                .map(|(s, &c)| if c > 0 { s / c as f64 } else { f64::NAN })
                .collect()
        })
        .collect();
    let missing = count.iter().flatten().filter(|&&c| c == 0).count();
    let others: Vec<&String> = sweep
        .varied
        .iter()
        .filter(|k| **k != kx && **k != ky)
        .collect();
    let mut title = format!("{title_name}: {} over {kx} and {ky}", choice.scalar);
    if !others.is_empty() {
        title.push_str(&format!(
            ", mean over {}",
            others
                .iter()
                .map(|s| s.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    }
    if missing > 0 {
        title.push_str(&format!(", {missing} cell(s) without a value (grey)"));
    }
    let map = HeatMap {
        title,
        x_label: kx,
        y_label: ky,
        x: gx,
        y: gy,
        values: grid,
        decades: 0.0,
        linear: true,
        value_label: choice.scalar.clone(),
        overlays: Vec::new(),
        size: (900, 600),
    };
    Ok(render_heat_map(&map, stem)?)
}
