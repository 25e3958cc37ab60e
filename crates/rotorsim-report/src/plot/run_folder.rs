//! A run folder as `rotorsim plot` reads it: its files by column name, its stators (one for
//! the 4-DOF rotor, any number at finite-element nodes) and the drive's commanded speed.

use super::{DenseOrbit, PlotRunError, Table};
use std::path::{Path, PathBuf};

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

/// A stator of a multi-node (finite-element) run, as its columns name it:
/// `in_contact_<label>`, `normal_force_<label>_n`, `friction_torque_<label>_nm`.
#[derive(Debug, Clone, PartialEq)]
pub struct StatorSite {
    /// Its label in the columns and in contacts.csv's `stator` column (`stator0_node4`).
    pub label: String,
    /// The probe at its node (`node4`): the part of the label after its index.
    pub probe: String,
    /// Its radial clearance (m), from case.toml's `[[stator]]` list, if the folder has one.
    pub clearance_m: Option<f64>,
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
    /// The stator clearance (m), if the case has a 4-DOF `[stator]`.
    pub clearance_m: Option<f64>,
    /// The stators at finite-element nodes, in the order of the case's `[[stator]]` list.
    pub stators: Vec<StatorSite>,
    /// The commanded speed, for ramp and cycloid drives.
    pub commanded: Option<Commanded>,
    /// The drive profile's name as in case.toml (`ramp`, `constant-torque`, ...).
    pub drive_profile: Option<String>,
    /// X and Y on a finer grid from the dense output (`run --plot`), drawn in the orbit
    /// figure of the probe it recorded instead of the recorded samples.
    pub dense_orbit: Option<DenseOrbit>,
}

fn number(v: Option<&toml::Value>) -> Option<f64> {
    v.and_then(|x| x.as_float().or_else(|| x.as_integer().map(|i| i as f64)))
}

/// The stators named by `in_contact_<label>` columns, `<label>` = `stator<k>_<probe>`, with
/// the clearance of entry k of case.toml's `[[stator]]` list.
fn stator_sites(series: &Table, case: Option<&toml::Value>) -> Vec<StatorSite> {
    let list = case
        .and_then(|c| c.get("stator"))
        .and_then(toml::Value::as_array);
    series
        .names()
        .iter()
        .filter_map(|n| n.strip_prefix("in_contact_"))
        .filter_map(|label| {
            let (index, probe) = label.strip_prefix("stator")?.split_once('_')?;
            let k: usize = index.parse().ok()?;
            Some(StatorSite {
                label: label.to_string(),
                probe: probe.to_string(),
                clearance_m: number(list.and_then(|l| l.get(k)?.get("clearance_m"))),
            })
        })
        .collect()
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
            .and_then(|c| number(c.get("stator")?.get("clearance_m")));
        let stators = stator_sites(&series, case.as_ref());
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
                initial_rpm: number(drive.and_then(|d| d.get("initial_speed_rpm"))).unwrap_or(0.0),
                target_rpm: number(drive.and_then(|d| d.get("target_speed_rpm")))
                    .unwrap_or(10_000.0),
                ramp_s: number(drive.and_then(|d| d.get("ramp_time_s"))).unwrap_or(20.0),
            }),
            _ => None,
        };
        Ok(Self {
            dir: dir.to_path_buf(),
            name,
            series,
            contacts,
            clearance_m,
            stators,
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
    pub(crate) fn against_time(&self, name: &str, scale: f64) -> Option<Vec<(f64, f64)>> {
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

    /// The probes of a multi-node model: `<probe>` of every `x_<probe>_m` column with a
    /// matching `y_<probe>_m`, in column order.
    pub fn probes(&self) -> Vec<String> {
        self.series
            .names()
            .iter()
            .filter_map(|n| n.strip_prefix("x_")?.strip_suffix("_m").map(String::from))
            .filter(|p| !p.is_empty() && !p.starts_with("dot"))
            .filter(|p| self.series.column(&format!("y_{p}_m")).is_some())
            .collect()
    }

    /// The stator at `probe`'s node, if any.
    pub fn stator_at(&self, probe: &str) -> Option<&StatorSite> {
        self.stators.iter().find(|s| s.probe == probe)
    }

    /// Contact onset times (s): every contact's, or with `stator` only that stator's (rows of
    /// contacts.csv whose `stator` column names it).
    pub fn onsets(&self, stator: Option<&str>) -> Vec<f64> {
        let Some(c) = self.contacts.as_ref() else {
            return Vec::new();
        };
        let Some(start) = c.column("start_s") else {
            return Vec::new();
        };
        let names = c.text("stator");
        start
            .iter()
            .enumerate()
            .filter(|(i, _)| match (stator, names) {
                (Some(label), Some(n)) => n[*i] == label,
                (Some(_), None) => false,
                (None, _) => true,
            })
            .map(|(_, &s)| s)
            .filter(|v| v.is_finite())
            .collect()
    }
}
