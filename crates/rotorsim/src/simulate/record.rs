//! What the driver records: grid samples and contacts, handed to a sink as they happen.

use crate::interface::{Column, ColumnKind, StatorInfo};
use serde::Serialize;

/// One row of the time series, on the output grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    /// Time (s).
    pub t_s: f64,
    /// Rotation theta (rad).
    pub theta_rad: f64,
    /// Rotor speed theta' (rpm).
    pub speed_rpm: f64,
    /// Torsional deflection psi (rad).
    pub psi_rad: f64,
    /// Torsional rate psi' (rad/s).
    pub psi_dot_rad_s: f64,
    /// Deflection X (m).
    pub x_m: f64,
    /// Deflection Y (m).
    pub y_m: f64,
    /// Velocity X' (m/s).
    pub x_dot_m_s: f64,
    /// Velocity Y' (m/s).
    pub y_dot_m_s: f64,
    /// Radial deflection R (m).
    pub r_m: f64,
    /// Whether the rub contact is closed.
    pub in_contact: bool,
    /// Normal contact force (N).
    pub normal_force_n: f64,
    /// Motor torque (N m).
    pub motor_torque_nm: f64,
    /// Rub friction torque on the disk (N m).
    pub friction_torque_nm: f64,
}

impl Sample {
    /// CSV header, in field order.
    pub const CSV_HEADER: &'static str = "t_s,theta_rad,speed_rpm,psi_rad,psi_dot_rad_s,x_m,y_m,x_dot_m_s,y_dot_m_s,r_m,in_contact,normal_force_n,motor_torque_nm,friction_torque_nm";

    /// The 4-DOF rotor's recorded columns, in [`Sample`] field order.
    pub fn columns() -> Vec<Column> {
        Self::CSV_HEADER
            .split(',')
            .map(|n| {
                if n == "in_contact" {
                    Column::flag(n)
                } else {
                    Column::real(n)
                }
            })
            .collect()
    }

    /// The sample of a row recorded in [`Sample::columns`] order.
    pub fn from_row(v: &[f64]) -> Self {
        Self {
            t_s: v[0],
            theta_rad: v[1],
            speed_rpm: v[2],
            psi_rad: v[3],
            psi_dot_rad_s: v[4],
            x_m: v[5],
            y_m: v[6],
            x_dot_m_s: v[7],
            y_dot_m_s: v[8],
            r_m: v[9],
            in_contact: v[10] != 0.0,
            normal_force_n: v[11],
            motor_torque_nm: v[12],
            friction_torque_nm: v[13],
        }
    }

    /// The numbers of the row in CSV order, `in_contact` as 0 or 1.
    pub fn values(&self) -> [f64; 14] {
        [
            self.t_s,
            self.theta_rad,
            self.speed_rpm,
            self.psi_rad,
            self.psi_dot_rad_s,
            self.x_m,
            self.y_m,
            self.x_dot_m_s,
            self.y_dot_m_s,
            self.r_m,
            f64::from(u8::from(self.in_contact)),
            self.normal_force_n,
            self.motor_torque_nm,
            self.friction_torque_nm,
        ]
    }

    /// Whether every number in the row is finite.
    pub fn is_finite(&self) -> bool {
        self.values().iter().all(|v| v.is_finite())
    }

    /// The row as CSV (shortest round-trip formatting of every number).
    pub fn csv_row(&self) -> String {
        let mut out = String::with_capacity(256);
        self.write_csv(&mut out);
        out
    }

    /// Appends the row as CSV (no line end) to `out`.
    pub fn write_csv(&self, out: &mut String) {
        write_csv_row(&Self::columns(), &self.values(), out);
    }
}

/// Whirl direction: the sign of X Y' - Y X'.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Whirl {
    /// In the direction of rotation.
    Forward,
    /// Against the direction of rotation.
    Backward,
}

impl Whirl {
    /// Direction of the whirl (X Y' - Y X') relative to the disk's spin `spin_rad_s`
    /// (theta' + psi'): backward when they have opposite signs.
    pub fn of(x: f64, y: f64, x_dot: f64, y_dot: f64, spin_rad_s: f64) -> Self {
        if (x * y_dot - y * x_dot) * spin_rad_s >= 0.0 {
            Self::Forward
        } else {
            Self::Backward
        }
    }
}

/// One closed contact, from onset to release (both located as events).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContactRecord {
    /// Index of the stator in the model's list.
    #[serde(skip)]
    pub stator: usize,
    /// Onset time (s).
    pub start_s: f64,
    /// Release time (s); the stop time if the run ended in contact.
    pub end_s: f64,
    /// Rotor speed at onset (rpm).
    pub speed_rpm: f64,
    /// Largest penetration R - Delta (m).
    pub max_penetration_m: f64,
    /// Largest normal force (N).
    pub max_normal_force_n: f64,
    /// Whirl direction at the deepest penetration.
    pub whirl: Whirl,
}

impl ContactRecord {
    /// CSV header.
    pub const CSV_HEADER: &'static str =
        "start_s,end_s,speed_rpm,max_penetration_m,max_normal_force_n,whirl";

    /// CSV header with a leading stator column, for models that name their stators.
    pub const CSV_HEADER_WITH_STATOR: &'static str =
        "stator,start_s,end_s,speed_rpm,max_penetration_m,max_normal_force_n,whirl";

    /// The row as CSV, after the stator's label and a comma when `label` is given.
    pub fn csv_row_labelled(&self, label: Option<&str>) -> String {
        match label {
            Some(l) => format!("{l},{}", self.csv_row()),
            None => self.csv_row(),
        }
    }

    /// The row as CSV.
    pub fn csv_row(&self) -> String {
        format!(
            "{},{},{:e},{:e},{:e},{}",
            self.start_s,
            self.end_s,
            self.speed_rpm,
            self.max_penetration_m,
            self.max_normal_force_n,
            match self.whirl {
                Whirl::Forward => "forward",
                Whirl::Backward => "backward",
            }
        )
    }
}

/// Writes one recorded row as CSV (no line end) to `out`: reals in shortest round-trip form,
/// flags as 0 or 1.
pub fn write_csv_row(columns: &[Column], row: &[f64], out: &mut String) {
    let mut buf = ryu::Buffer::new();
    for (i, (c, v)) in columns.iter().zip(row).enumerate() {
        if i > 0 {
            out.push(',');
        }
        match c.kind {
            ColumnKind::Flag => out.push(if *v != 0.0 { '1' } else { '0' }),
            ColumnKind::Real => out.push_str(buf.format(*v)),
        }
    }
}

/// Where recorded data goes as it is produced (a file writer, memory, ...).
pub trait RecordSink {
    /// The run's columns and stators, before any row.
    fn begin(&mut self, _columns: &[Column], _stators: &[StatorInfo]) -> std::io::Result<()> {
        Ok(())
    }
    /// A recorded row, one value per column.
    fn row(&mut self, row: &[f64]) -> std::io::Result<()>;
    /// A finished contact.
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()>;
    /// Whether the sink keeps the rows (default: yes). A sink that discards them says no, and
    /// the run then forms no grid rows: the integrator skips the dense output of every step
    /// that holds no possible event (unless a second grid, `RunControl::dense_record`, reads
    /// it). The summary is the same, except that a solution becoming
    /// non-finite is then caught by the integrator rather than at a row.
    fn wants_rows(&self) -> bool {
        true
    }
}

/// Keeps everything in memory (tests, analyses of short runs).
#[derive(Debug, Default, Clone)]
pub struct MemorySink {
    /// The recorded columns.
    pub columns: Vec<Column>,
    /// The rows, one after another (`columns.len()` values each).
    pub values: Vec<f64>,
    /// Contacts.
    pub contacts: Vec<ContactRecord>,
}

impl MemorySink {
    /// Number of recorded rows.
    pub fn len(&self) -> usize {
        self.values.len() / self.columns.len().max(1)
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The rows.
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.values.chunks(self.columns.len().max(1))
    }

    /// The values of column `name`, if there is one.
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let i = self.columns.iter().position(|c| c.name == name)?;
        Some(self.rows().map(|r| r[i]).collect())
    }

    /// The rows as the 4-DOF rotor's [`Sample`]s (empty for a model with other columns).
    pub fn samples(&self) -> Vec<Sample> {
        if self.columns != Sample::columns() {
            return Vec::new();
        }
        self.rows().map(Sample::from_row).collect()
    }
}

impl RecordSink for MemorySink {
    fn begin(&mut self, columns: &[Column], _stators: &[StatorInfo]) -> std::io::Result<()> {
        self.columns = columns.to_vec();
        Ok(())
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        self.values.extend_from_slice(row);
        Ok(())
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        self.contacts.push(*c);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::Whirl;

    #[test]
    fn whirl_direction_is_relative_to_the_spin() {
        // Counter-clockwise whirl (X Y' - Y X' > 0).
        assert_eq!(Whirl::of(1.0, 0.0, 0.0, 1.0, 100.0), Whirl::Forward);
        assert_eq!(Whirl::of(1.0, 0.0, 0.0, 1.0, -100.0), Whirl::Backward);
        assert_eq!(Whirl::of(1.0, 0.0, 0.0, -1.0, -100.0), Whirl::Forward);
        assert_eq!(Whirl::of(1.0, 0.0, 0.0, -1.0, 100.0), Whirl::Backward);
    }
}

/// Keeps nothing and asks for no rows: for a run whose summary is all the caller needs (a
/// sweep's row, the no-rub run behind a `-scaled` case). Without rows the integrator forms its
/// dense output only in steps where an event may lie; the summary is the same to the bit
/// (tests/summary_without_rows.rs).
#[derive(Debug, Default, Clone, Copy)]
pub struct NullSink;

impl RecordSink for NullSink {
    fn begin(&mut self, _: &[Column], _: &[StatorInfo]) -> std::io::Result<()> {
        Ok(())
    }
    fn row(&mut self, _: &[f64]) -> std::io::Result<()> {
        Ok(())
    }
    fn contact(&mut self, _: &ContactRecord) -> std::io::Result<()> {
        Ok(())
    }
    fn wants_rows(&self) -> bool {
        false
    }
}
