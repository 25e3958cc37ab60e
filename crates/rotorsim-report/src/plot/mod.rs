//! `rotorsim plot`: the figures of any run folder, read from its files by column name
//! (`timeseries.csv`, `contacts.csv`, `summary.json`, `case.toml`), and overlays of several
//! runs on the same axes with a legend by case name. A figure whose columns a folder lacks
//! (psi for a model without torsion, the drive deficit for a constant torque) is skipped and
//! the reason reported; per-probe columns `x_<probe>_m`, `y_<probe>_m` (finite-element
//! models) get their own deflection and orbit figures.

mod dense;
mod sweep_map;
mod table;

pub use dense::{DenseOrbit, DENSE_ORBIT_STEP_S};
pub use sweep_map::{plot_sweep_map, MapChoice, SweepFolder, DEFAULT_SCALAR};
pub use table::Table;

use crate::charts::{
    render_line_chart, render_orbit_chart, tick_label, LineChart, OrbitChart, PlotError, Series,
};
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

/// The speed profile a ramp or cycloid drive commands, from the case's `[drive]` table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Commanded {
    /// True for the cycloid, false for the linear ramp.
    pub cycloid: bool,
    /// Speed at t = 0 (rpm).
    pub initial_rpm: f64,
    /// Speed at the end of the ramp (rpm).
    pub target_rpm: f64,
    /// Ramp duration (s).
    pub ramp_s: f64,
}

impl Commanded {
    /// The commanded speed at `t` (rpm): the same profile the drive follows (see
    /// `rotorsim::model::drive::SpeedProfile`).
    pub fn speed_rpm(&self, t: f64) -> f64 {
        if t >= self.ramp_s || self.ramp_s <= 0.0 {
            return self.target_rpm;
        }
        let s = t / self.ramp_s;
        let tau = std::f64::consts::TAU;
        let f = if self.cycloid {
            s - (tau * s).sin() / tau
        } else {
            s
        };
        self.initial_rpm + (self.target_rpm - self.initial_rpm) * f
    }
}

/// One run folder as read from disk.
#[derive(Debug, Clone)]
pub struct RunFolder {
    /// The folder.
    pub dir: PathBuf,
    /// The case name (summary.json `case`, else case.toml `name`, else the folder name).
    pub name: String,
    /// timeseries.csv.
    pub series: Table,
    /// contacts.csv, if present.
    pub contacts: Option<Table>,
    /// The stator clearance (m), if the case has a stator.
    pub clearance_m: Option<f64>,
    /// The commanded speed, for ramp and cycloid drives.
    pub commanded: Option<Commanded>,
    /// The drive profile's name as in case.toml (`ramp`, `constant-torque`, ...).
    pub drive_profile: Option<String>,
    /// X and Y on a finer grid from the dense output (`run --plot`), drawn in the orbit
    /// figure instead of the recorded samples.
    pub dense_orbit: Option<DenseOrbit>,
}

impl RunFolder {
    /// Reads the folder: timeseries.csv is required, the rest optional.
    pub fn load(dir: &Path) -> Result<Self, PlotRunError> {
        let not_run = |reason: String| PlotRunError::NotARun {
            dir: dir.display().to_string(),
            reason,
        };
        let ts = dir.join("timeseries.csv");
        if !ts.is_file() {
            return Err(not_run("no timeseries.csv".into()));
        }
        let series = Table::read(&ts).map_err(not_run)?;
        if series.column("t_s").is_none() {
            return Err(not_run("timeseries.csv has no t_s column".into()));
        }
        let contacts = Table::read(&dir.join("contacts.csv")).ok();
        let summary: Option<serde_json::Value> = std::fs::read_to_string(dir.join("summary.json"))
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok());
        let case: Option<toml::Value> = std::fs::read_to_string(dir.join("case.toml"))
            .ok()
            .and_then(|t| toml::from_str(&t).ok());
        let num = |v: Option<&toml::Value>| {
            v.and_then(|x| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)))
        };
        let name = summary
            .as_ref()
            .and_then(|s| s.get("case")?.as_str().map(String::from))
            .or_else(|| {
                case.as_ref()
                    .and_then(|c| c.get("name")?.as_str().map(String::from))
            })
            .unwrap_or_else(|| {
                dir.file_name()
                    .map_or("run".into(), |n| n.to_string_lossy().into_owned())
            });
        let clearance_m = case
            .as_ref()
            .and_then(|c| num(c.get("stator")?.get("clearance_m")));
        let drive = case.as_ref().and_then(|c| c.get("drive"));
        let drive_profile = case.as_ref().map(|_| {
            drive
                .and_then(|d| d.get("profile")?.as_str())
                .unwrap_or("ramp")
                .to_string()
        });
        // Defaults as in the case schema (Table 1): 0 -> 10 000 rpm over 20 s.
        let commanded = match drive_profile.as_deref() {
            Some(p @ ("ramp" | "cycloid")) => Some(Commanded {
                cycloid: p == "cycloid",
                initial_rpm: num(drive.and_then(|d| d.get("initial_speed_rpm"))).unwrap_or(0.0),
                target_rpm: num(drive.and_then(|d| d.get("target_speed_rpm"))).unwrap_or(10_000.0),
                ramp_s: num(drive.and_then(|d| d.get("ramp_time_s"))).unwrap_or(20.0),
            }),
            _ => None,
        };
        Ok(Self {
            dir: dir.to_path_buf(),
            name,
            series,
            contacts,
            clearance_m,
            commanded,
            drive_profile,
            dense_orbit: None,
        })
    }

    /// The output step (s): the median spacing of t_s.
    pub fn output_step_s(&self) -> Option<f64> {
        let t = self.series.column("t_s")?;
        let mut d: Vec<f64> = t
            .windows(2)
            .map(|w| w[1] - w[0])
            .filter(|d| *d > 0.0)
            .collect();
        if d.is_empty() {
            return None;
        }
        d.sort_by(f64::total_cmp);
        Some(d[d.len() / 2])
    }

    /// (t, scale * column) for the rows where both are finite.
    fn against_time(&self, name: &str, scale: f64) -> Option<Vec<(f64, f64)>> {
        let t = self.series.column("t_s")?;
        let v = self.series.column(name)?;
        Some(
            t.iter()
                .zip(v)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .map(|(&a, &b)| (a, b * scale))
                .collect(),
        )
    }

    /// Contact onset times (s).
    fn onsets(&self) -> Vec<f64> {
        self.contacts
            .as_ref()
            .and_then(|c| c.column("start_s"))
            .map(|s| s.iter().copied().filter(|v| v.is_finite()).collect())
            .unwrap_or_default()
    }
}

/// What `plot` wrote and what it skipped, and why.
#[derive(Debug, Clone, Default)]
pub struct PlotOutcome {
    /// The PNG files written (each with an SVG beside it).
    pub written: Vec<PathBuf>,
    /// Figures not drawn, with the reason.
    pub skipped: Vec<String>,
}

/// "every 1 ms" for a step of 1e-3 s.
fn resolution(step_s: Option<f64>) -> String {
    match step_s {
        Some(s) if s < 0.999e-3 => format!("{} µs samples", tick_label(s * 1e6, (0.0, 1.0))),
        Some(s) => format!("{} ms samples", tick_label(s * 1e3, (0.0, 1.0))),
        None => "recorded samples".into(),
    }
}

/// Draws every figure the runs' columns allow into `out`: for one run its own figures, for
/// several the same figures with one line per run (legend by case name).
pub fn plot_runs(runs: &[RunFolder], out: &Path) -> Result<PlotOutcome, PlotRunError> {
    std::fs::create_dir_all(out).map_err(|source| PlotRunError::Io {
        path: out.display().to_string(),
        source,
    })?;
    let mut result = PlotOutcome::default();
    if runs.is_empty() {
        return Ok(result);
    }
    let single = runs.len() == 1;
    let labels = labels(runs);
    let res = resolution(runs[0].output_step_s());
    let subject = if single {
        runs[0].name.clone()
    } else {
        format!("{} runs", runs.len())
    };
    let title = |what: &str| format!("{subject}: {what}");
    let t_label = format!("t (s), {res}");
    let marks = |single: bool| {
        if single {
            runs[0].onsets()
        } else {
            Vec::new()
        }
    };
    // Time histories: (file stem, title, y label, column, scale).
    let histories: [(&str, &str, &str, &str, f64); 6] = [
        (
            "y_deflection",
            "vertical deflection Y",
            "Y (µm)",
            "y_m",
            MICRO,
        ),
        (
            "x_deflection",
            "horizontal deflection X",
            "X (µm)",
            "x_m",
            MICRO,
        ),
        (
            "psi_torsion",
            "torsional deflection psi",
            "psi (mrad)",
            "psi_rad",
            1e3,
        ),
        ("speed", "rotor speed", "speed (rpm)", "speed_rpm", 1.0),
        (
            "motor_torque",
            "motor torque",
            "motor torque (N m)",
            "motor_torque_nm",
            1.0,
        ),
        (
            "friction_torque",
            "rub friction torque",
            "friction torque (N m)",
            "friction_torque_nm",
            1.0,
        ),
    ];
    for (stem, what, y_label, column, scale) in histories {
        let series: Vec<Series> = runs
            .iter()
            .zip(&labels)
            .enumerate()
            .filter_map(|(k, (r, label))| {
                r.against_time(column, scale).map(|points| Series {
                    label: label.clone(),
                    points,
                    color: PALETTE[k % PALETTE.len()],
                })
            })
            .collect();
        if series.is_empty() {
            result
                .skipped
                .push(format!("{stem}: no {column} column in timeseries.csv"));
            continue;
        }
        if column == "friction_torque_nm" && runs.iter().all(|r| r.clearance_m.is_none()) {
            result
                .skipped
                .push(format!("{stem}: no stator in the case, so no rub friction"));
            continue;
        }
        let marks_x = if ["x_m", "y_m", "psi_rad"].contains(&column) {
            marks(single)
        } else {
            Vec::new()
        };
        let chart = LineChart {
            title: title(what),
            x_label: t_label.clone(),
            y_label: y_label.into(),
            series: one_label_dropped(series, single && marks_x.is_empty()),
            marks_x,
            size: (900, 420),
        };
        result
            .written
            .push(render_line_chart(&chart, &out.join(stem))?.png);
    }
    radius_figure(runs, &labels, (&title, &t_label), out, &mut result)?;
    orbit_figure(
        runs,
        &labels,
        ("x_m", "y_m", "orbit", "orbit"),
        &res,
        out,
        &mut result,
    )?;
    deficit_figure(runs, &labels, (&title, &t_label), out, &mut result)?;
    // Probe columns of multi-node models: x_<probe>_m with a matching y_<probe>_m.
    let probes: Vec<String> = runs[0]
        .series
        .names()
        .iter()
        .filter_map(|n| n.strip_prefix("x_")?.strip_suffix("_m").map(String::from))
        .filter(|p| !p.is_empty() && !p.starts_with("dot"))
        .filter(|p| runs[0].series.column(&format!("y_{p}_m")).is_some())
        .collect();
    for p in probes {
        let (xc, yc) = (format!("x_{p}_m"), format!("y_{p}_m"));
        let series: Vec<Series> = [(&xc, "X", PALETTE[0]), (&yc, "Y", PALETTE[1])]
            .iter()
            .filter_map(|(c, l, color)| {
                runs[0].against_time(c, MICRO).map(|points| Series {
                    label: (*l).into(),
                    points,
                    color: *color,
                })
            })
            .collect();
        let chart = LineChart {
            title: format!("{}: deflection at {p}", runs[0].name),
            x_label: t_label.clone(),
            y_label: "deflection (µm)".into(),
            series,
            marks_x: Vec::new(),
            size: (900, 420),
        };
        result
            .written
            .push(render_line_chart(&chart, &out.join(format!("deflection_{p}")))?.png);
        let stem = format!("orbit_{p}");
        let what = format!("orbit at {p}");
        orbit_figure(
            runs,
            &labels,
            (&xc, &yc, &stem, &what),
            &res,
            out,
            &mut result,
        )?;
    }
    Ok(result)
}

/// Legend labels: the case names, made unique by the folder name where two runs share one.
fn labels(runs: &[RunFolder]) -> Vec<String> {
    runs.iter()
        .map(|r| {
            if runs.iter().filter(|o| o.name == r.name).count() > 1 {
                format!("{} ({})", r.name, r.dir.display())
            } else {
                r.name.clone()
            }
        })
        .collect()
}

/// A single run's lone line needs no legend entry: its title names it.
fn one_label_dropped(mut series: Vec<Series>, single: bool) -> Vec<Series> {
    if single && series.len() == 1 {
        series[0].label.clear();
    }
    series
}

type Title<'a> = dyn Fn(&str) -> String + 'a;

fn radius_figure(
    runs: &[RunFolder],
    labels: &[String],
    (title, t_label): (&Title<'_>, &str),
    out: &Path,
    result: &mut PlotOutcome,
) -> Result<(), PlotRunError> {
    let mut series = Vec::new();
    for (k, (r, label)) in runs.iter().zip(labels).enumerate() {
        let points = r.against_time("r_m", MICRO).or_else(|| {
            let (t, x, y) = (
                r.series.column("t_s")?,
                r.series.column("x_m")?,
                r.series.column("y_m")?,
            );
            Some(
                t.iter()
                    .zip(x.iter().zip(y))
                    .map(|(&t, (&x, &y))| (t, x.hypot(y) * MICRO))
                    .filter(|p| p.1.is_finite())
                    .collect(),
            )
        });
        if let Some(points) = points {
            series.push(Series {
                label: label.clone(),
                points,
                color: PALETTE[k % PALETTE.len()],
            });
        }
    }
    if series.is_empty() {
        result
            .skipped
            .push("radius: no r_m (nor x_m and y_m) column in timeseries.csv".into());
        return Ok(());
    }
    let single = runs.len() == 1;
    let mut series = one_label_dropped(
        series,
        single && runs[0].clearance_m.is_none() && runs[0].onsets().is_empty(),
    );
    let t_end = series
        .iter()
        .flat_map(|s| s.points.last())
        .map(|p| p.0)
        .fold(0.0f64, f64::max);
    let mut clearances: Vec<f64> = runs.iter().filter_map(|r| r.clearance_m).collect();
    clearances.sort_by(f64::total_cmp);
    clearances.dedup();
    for (k, c) in clearances.iter().enumerate() {
        let label = if clearances.len() == 1 {
            "clearance".to_string()
        } else {
            format!("clearance {} µm", tick_label(c * MICRO, (0.0, 100.0)))
        };
        let grey = 60 + 40 * (k as u8 % 4);
        series.push(Series {
            label,
            points: vec![(0.0, c * MICRO), (t_end, c * MICRO)],
            color: (grey, grey, grey),
        });
    }
    let chart = LineChart {
        title: title("radial deflection R"),
        x_label: t_label.into(),
        y_label: "R (µm)".into(),
        series,
        marks_x: if single { runs[0].onsets() } else { Vec::new() },
        size: (900, 420),
    };
    result
        .written
        .push(render_line_chart(&chart, &out.join("radius"))?.png);
    Ok(())
}

/// The clearance (m) where every run has the same one.
fn clearance_of(runs: &[RunFolder]) -> Option<f64> {
    let c = runs.first()?.clearance_m?;
    runs.iter().all(|r| r.clearance_m == Some(c)).then_some(c)
}

fn orbit_figure(
    runs: &[RunFolder],
    labels: &[String],
    (xc, yc, stem, what): (&str, &str, &str, &str),
    res: &str,
    out: &Path,
    result: &mut PlotOutcome,
) -> Result<(), PlotRunError> {
    let mut orbits = Vec::new();
    // The dense orbit (one run, the main probe): its own resolution in the title.
    let dense = match (runs, xc) {
        ([r], "x_m") => r.dense_orbit.as_ref().filter(|d| d.points.len() > 1),
        _ => None,
    };
    let res = match dense {
        Some(d) => format!(
            "dense output every {}",
            resolution(Some(d.step_s)).trim_end_matches(" samples")
        ),
        None => res.to_string(),
    };
    if let Some(d) = dense {
        orbits.push(Series {
            label: labels[0].clone(),
            points: d
                .points
                .iter()
                .map(|&(_, x, y)| (x * MICRO, y * MICRO))
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect(),
            color: PALETTE[0],
        });
    }
    for (k, (r, label)) in runs.iter().zip(labels).enumerate() {
        if dense.is_some() {
            break;
        }
        if let (Some(x), Some(y)) = (r.series.column(xc), r.series.column(yc)) {
            orbits.push(Series {
                label: label.clone(),
                points: x
                    .iter()
                    .zip(y)
                    .filter(|(a, b)| a.is_finite() && b.is_finite())
                    .map(|(&a, &b)| (a * MICRO, b * MICRO))
                    .collect(),
                color: PALETTE[k % PALETTE.len()],
            });
        }
    }
    if orbits.is_empty() {
        result.skipped.push(format!(
            "{stem}: no {xc} and {yc} columns in timeseries.csv"
        ));
        return Ok(());
    }
    let single = runs.len() == 1;
    let orbits = one_label_dropped(orbits, single && clearance_of(runs).is_none());
    let clearance = clearance_of(runs).map(|c| c * MICRO);
    // Contact onsets, interpolated linearly between the samples around each onset.
    let contacts = if single && xc == "x_m" {
        let r = &runs[0];
        let columns = match dense {
            Some(d) => Some((
                d.points.iter().map(|p| p.0).collect::<Vec<_>>(),
                d.points.iter().map(|p| p.1).collect::<Vec<_>>(),
                d.points.iter().map(|p| p.2).collect::<Vec<_>>(),
            )),
            None => match (
                r.series.column("t_s"),
                r.series.column(xc),
                r.series.column(yc),
            ) {
                (Some(t), Some(x), Some(y)) => Some((t.to_vec(), x.to_vec(), y.to_vec())),
                _ => None,
            },
        };
        match columns {
            Some((t, x, y)) => r
                .onsets()
                .iter()
                .filter_map(|&s| {
                    let i = t.partition_point(|&v| v < s);
                    if i == 0 || i >= t.len() {
                        return None;
                    }
                    let u = (s - t[i - 1]) / (t[i] - t[i - 1]);
                    let lerp = |c: &[f64]| (c[i - 1] + u * (c[i] - c[i - 1])) * MICRO;
                    Some((lerp(&x), lerp(&y)))
                })
                .collect(),
            None => Vec::new(),
        }
    } else {
        Vec::new()
    };
    let subject = if single {
        runs[0].name.clone()
    } else {
        format!("{} runs", runs.len())
    };
    let chart = OrbitChart {
        title: format!("{subject}: {what}, {res}"),
        unit: "µm".into(),
        orbits,
        clearance,
        contacts,
        size: 600,
    };
    result
        .written
        .push(render_orbit_chart(&chart, &out.join(stem))?.png);
    Ok(())
}

fn deficit_figure(
    runs: &[RunFolder],
    labels: &[String],
    (title, t_label): (&Title<'_>, &str),
    out: &Path,
    result: &mut PlotOutcome,
) -> Result<(), PlotRunError> {
    let mut series = Vec::new();
    for (k, (r, label)) in runs.iter().zip(labels).enumerate() {
        let Some(cmd) = r.commanded else {
            result.skipped.push(format!(
                "speed_deficit of {}: the drive ({}) commands no speed ramp",
                r.name,
                r.drive_profile
                    .as_deref()
                    .unwrap_or("unknown: no case.toml")
            ));
            continue;
        };
        if let Some(points) = r.against_time("speed_rpm", 1.0) {
            series.push(Series {
                label: label.clone(),
                points: points
                    .into_iter()
                    .map(|(t, n)| (t, cmd.speed_rpm(t) - n))
                    .collect(),
                color: PALETTE[k % PALETTE.len()],
            });
        }
    }
    if series.is_empty() {
        return Ok(());
    }
    let chart = LineChart {
        title: title("commanded minus actual speed"),
        x_label: t_label.into(),
        y_label: "speed deficit (rpm)".into(),
        series: one_label_dropped(series, runs.len() == 1),
        marks_x: Vec::new(),
        size: (900, 420),
    };
    result
        .written
        .push(render_line_chart(&chart, &out.join("speed_deficit"))?.png);
    Ok(())
}
