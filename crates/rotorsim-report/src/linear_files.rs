//! The files of the linear studies, as `rotorsim campbell` and `rotorsim unbalance-response`
//! write them and Python's `write(dir)` does: JSON (every number), CSV (one row per point)
//! and the figures.

use crate::paper::PaperError;
use crate::{render_line_chart, LineChart, Series};
use rotorsim::fe::{self, Bearing, Mode, StaticResults};
use rotorsim::linear::{Campbell, CriticalSpeedMap, UnbalanceResponse};
use rotorsim::output::write_atomic;
use rotorsim::units::{rad_s_to_rpm, rpm_to_rad_s};
use std::path::Path;

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PaperError + '_ {
    move |source| PaperError::Io {
        path: path.display().to_string(),
        source,
    }
}

fn write_json(path: &Path, v: &serde_json::Value) -> Result<(), PaperError> {
    let text = serde_json::to_string_pretty(v).map_err(|e| PaperError::Io {
        path: path.display().to_string(),
        source: std::io::Error::other(e),
    })?;
    write_atomic(path, text.as_bytes())?;
    Ok(())
}

/// A Campbell diagram with what it was run on.
#[derive(Debug, Clone)]
pub struct CampbellStudy {
    /// Case name.
    pub case: String,
    /// The rotor's DOFs.
    pub dofs: usize,
    /// Lowest speed (rpm).
    pub from_rpm: f64,
    /// Highest speed (rpm).
    pub to_rpm: f64,
    /// Speed intervals.
    pub steps: usize,
    /// The diagram.
    pub campbell: Campbell,
    /// Wall time of the computation (s).
    pub wall_time_s: f64,
}

impl CampbellStudy {
    /// campbell.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "case": self.case,
            "dofs": self.dofs,
            "from_rpm": self.from_rpm,
            "to_rpm": self.to_rpm,
            "steps": self.steps,
            "campbell": self.campbell,
            "wall_time_s": self.wall_time_s,
            "version": rotorsim::VERSION,
        })
    }

    /// Writes campbell.json, campbell.csv and the Campbell and stability figures into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        write_json(&dir.join("campbell.json"), &self.json())?;
        write_atomic(
            &dir.join("campbell.csv"),
            campbell_csv(&self.campbell).as_bytes(),
        )?;
        plot_campbell(dir, &self.case, &self.campbell)
    }
}

/// An unbalance response with what it was run on.
#[derive(Debug, Clone)]
pub struct UnbalanceStudy {
    /// Case name.
    pub case: String,
    /// The operating speed range (rpm), if given.
    pub operating_rpm: Option<(f64, f64)>,
    /// The response.
    pub response: UnbalanceResponse,
    /// Axial position of each station (m), for the deflected shapes.
    pub positions_m: Vec<f64>,
}

impl UnbalanceStudy {
    /// unbalance_response.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "case": self.case,
            "operating_rpm": self.operating_rpm,
            "response": self.response,
            "version": rotorsim::VERSION,
        })
    }

    /// Writes unbalance_response.json and .csv, the Bode plots and each peak's deflected
    /// shape into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let (name, res, positions) = (&self.case, &self.response, &self.positions_m);
        write_json(&dir.join("unbalance_response.json"), &self.json())?;
        let mut csv = String::from(
        "speed_rpm,node,x_amplitude_m,x_phase_rad,y_amplitude_m,y_phase_rad,major_semi_axis_m\n",
    );
        for p in &res.probes {
            for (i, r) in res.speeds_rpm.iter().enumerate() {
                csv.push_str(&format!(
                    "{r},{},{},{},{},{},{}\n",
                    p.station,
                    p.x_amplitude_m[i],
                    p.x_phase_rad[i],
                    p.y_amplitude_m[i],
                    p.y_phase_rad[i],
                    p.major_m[i]
                ));
            }
        }
        write_atomic(&dir.join("unbalance_response.csv"), csv.as_bytes())?;
        let (mut amp, mut phase) = (Vec::new(), Vec::new());
        for (k, p) in res.probes.iter().enumerate() {
            let c = COLORS[k % COLORS.len()];
            let pts = |v: &[f64], f: f64| -> Vec<(f64, f64)> {
                res.speeds_rpm
                    .iter()
                    .zip(v)
                    .map(|(&r, &y)| (r, f * y))
                    .collect()
            };
            amp.push(Series {
                label: format!("node {} major semi-axis", p.station),
                points: pts(&p.major_m, 1e6),
                color: c,
            });
            phase.push(Series {
                label: format!("node {} x phase", p.station),
                points: pts(&p.x_phase_rad, 180.0 / std::f64::consts::PI),
                color: c,
            });
        }
        let marks: Vec<f64> = res
            .probes
            .iter()
            .flat_map(|p| p.peaks.iter().map(|k| k.speed_rpm))
            .chain(res.onset_of_instability_rpm)
            .collect();
        let onset_note = res.onset_of_instability_rpm.map_or(String::new(), |r| {
            format!(
                "; onset of instability {r:.0} rpm marked, the response beyond it is not steady"
            )
        });
        render_line_chart(
            &LineChart {
                title: format!("{name}: unbalance response (peaks marked{onset_note})"),
                x_label: "speed (rpm)".into(),
                y_label: "amplitude (µm)".into(),
                series: amp,
                marks_x: marks.clone(),
                size: (1000, 500),
            },
            &dir.join("bode_amplitude"),
        )?;
        render_line_chart(
            &LineChart {
                title: format!("{name}: unbalance response phase"),
                x_label: "speed (rpm)".into(),
                y_label: "phase of x (deg)".into(),
                series: phase,
                marks_x: marks,
                size: (1000, 400),
            },
            &dir.join("bode_phase"),
        )?;
        for p in &res.probes {
            for (j, pk) in p.peaks.iter().enumerate() {
                let shape = |comp: usize, color| Series {
                    label: if comp == 0 {
                        "x (in phase)".into()
                    } else {
                        "y (in phase)".into()
                    },
                    points: positions
                        .iter()
                        .zip(&pk.shape)
                        .map(|(&z, s)| (z, 1e6 * s[comp][0]))
                        .collect(),
                    color,
                };
                render_line_chart(
                    &LineChart {
                        title: format!(
                            "{name}: deflected shape at the peak {:.1} rpm (node {})",
                            pk.speed_rpm, p.station
                        ),
                        x_label: "axial position (m)".into(),
                        y_label: "deflection (µm)".into(),
                        series: vec![shape(0, COLORS[0]), shape(1, COLORS[1])],
                        marks_x: vec![],
                        size: (900, 450),
                    },
                    &dir.join(format!("peak_node{}_{j}_shape", p.station)),
                )?;
            }
        }
        Ok(())
    }
}

/// An undamped critical speed map with what it was run on.
#[derive(Debug, Clone)]
pub struct CriticalSpeedStudy {
    /// Case name.
    pub case: String,
    /// The map (and the critical speeds at the bearings' own stiffness).
    pub map: CriticalSpeedMap,
    /// The rotor's bearings, whose stiffness against speed the map's figure overlays.
    pub bearings: Vec<Bearing>,
}

impl CriticalSpeedStudy {
    /// critical_speeds.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({ "case": self.case, "map": self.map, "version": rotorsim::VERSION })
    }

    /// Writes critical_speeds.json and .csv and the map with the bearings' stiffness overlaid
    /// into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let (name, map) = (&self.case, &self.map);
        let count = map.critical_speeds.iter().map(Vec::len).max().unwrap_or(0);
        write_json(&dir.join("critical_speeds.json"), &self.json())?;
        let mut csv = String::from("stiffness_n_per_m,index,speed_rpm,whirl\n");
        for (k, row) in map.stiffnesses_n_per_m.iter().zip(&map.critical_speeds) {
            for (i, p) in row.iter().enumerate() {
                csv.push_str(&format!("{k},{i},{},{}\n", p.speed_rpm, label(p.whirl)));
            }
        }
        write_atomic(&dir.join("critical_speeds.csv"), csv.as_bytes())?;
        let mut series = Vec::new();
        for i in 0..count {
            series.push(Series {
                label: format!("critical speed {i}"),
                points: map
                    .stiffnesses_n_per_m
                    .iter()
                    .zip(&map.critical_speeds)
                    .filter_map(|(k, r)| Some((k.log10(), r.get(i)?.speed_rpm)))
                    .collect(),
                color: COLORS[i % COLORS.len()],
            });
        }
        let top = map
            .critical_speeds
            .iter()
            .flatten()
            .map(|p| p.speed_rpm)
            .fold(0.0, f64::max);
        for (b, brg) in self.bearings.iter().enumerate() {
            for (axis, pick) in [("kxx", 0usize), ("kyy", 1)] {
                let pts: Vec<(f64, f64)> = (0..=50)
                    .map(|s| top * s as f64 / 50.0)
                    .filter_map(|r| {
                        let c = brg.coefficients(rpm_to_rad_s(r));
                        let k = if pick == 0 { c.kxx } else { c.kyy };
                        (k > 0.0).then(|| (k.log10(), r))
                    })
                    .collect();
                if !pts.is_empty() {
                    series.push(Series {
                        label: format!("bearing {b} {axis}"),
                        points: pts,
                        color: (0, 0, 0),
                    });
                }
            }
        }
        render_line_chart(
            &LineChart {
                title: format!("{name}: undamped critical speed map, bearing stiffness overlaid"),
                x_label: "log10 bearing stiffness (N/m)".into(),
                y_label: "critical speed (rpm)".into(),
                series,
                marks_x: vec![],
                size: (1000, 600),
            },
            &dir.join("critical_speed_map"),
        )?;
        Ok(())
    }
}

/// A static deflection under gravity with what it was run on.
#[derive(Debug, Clone)]
pub struct StaticStudy {
    /// Case name.
    pub case: String,
    /// The deflection and the bearings' reactions.
    pub result: StaticResults,
}

impl StaticStudy {
    /// static.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({ "case": self.case, "static": self.result, "version": rotorsim::VERSION })
    }

    /// Writes static.json and the deflection's figure into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        write_json(&dir.join("static.json"), &self.json())?;
        let res = &self.result;
        render_line_chart(
            &LineChart {
                title: format!("{}: static deflection under gravity", self.case),
                x_label: "axial position (m)".into(),
                y_label: "y deflection (µm)".into(),
                series: vec![Series {
                    label: "y".into(),
                    points: res
                        .position_m
                        .iter()
                        .zip(&res.y_m)
                        .map(|(&z, &y)| (z, 1e6 * y))
                        .collect(),
                    color: COLORS[0],
                }],
                marks_x: vec![],
                size: (900, 450),
            },
            &dir.join("static_deflection"),
        )?;
        Ok(())
    }
}

/// The console table's heading.
pub const TABLE_HEADER: &str =
    "  #  natural rad/s    damped rad/s  damping ratio   log dec  whirl     kind";

/// One mode as `modes.csv` and the console table show it, for either model.
pub struct ModeRow {
    /// |lambda| (rad/s).
    pub natural_rad_s: f64,
    /// Im lambda (rad/s).
    pub damped_rad_s: f64,
    /// -Re lambda / |lambda|.
    pub damping_ratio: f64,
    /// The log decrement, absent for a real eigenvalue.
    pub log_decrement: Option<f64>,
    /// forward, backward, mixed or none.
    pub whirl: String,
    /// lateral or torsional.
    pub kind: String,
}

impl ModeRow {
    /// A finite-element mode's row.
    pub fn of_fe(m: &rotorsim::fe::Mode) -> Self {
        Self {
            natural_rad_s: m.natural_frequency_rad_s,
            damped_rad_s: m.damped_frequency_rad_s,
            damping_ratio: m.damping_ratio,
            log_decrement: m.log_decrement,
            whirl: format!("{:?}", m.whirl).to_lowercase(),
            kind: format!("{:?}", m.kind).to_lowercase(),
        }
    }

    /// A linear rotor's mode's row.
    pub fn of_linear(m: &rotorsim::linear::LinearMode) -> Self {
        Self {
            natural_rad_s: m.natural_frequency_rad_s,
            damped_rad_s: m.damped_frequency_rad_s,
            damping_ratio: m.damping_ratio,
            log_decrement: m.log_decrement,
            whirl: format!("{:?}", m.whirl).to_lowercase(),
            kind: format!("{:?}", m.kind).to_lowercase(),
        }
    }

    /// modes.csv's text.
    pub fn csv(rows: &[Self]) -> String {
        let mut s = String::from(
            "mode,natural_frequency_rad_s,damped_frequency_rad_s,damping_ratio,log_decrement,whirl,kind\n",
        );
        for (k, r) in rows.iter().enumerate() {
            s.push_str(&format!(
                "{k},{},{},{},{},{},{}\n",
                r.natural_rad_s,
                r.damped_rad_s,
                r.damping_ratio,
                r.log_decrement.map(|v| v.to_string()).unwrap_or_default(),
                r.whirl,
                r.kind,
            ));
        }
        s
    }

    /// Mode `k`'s line of the console table.
    pub fn table_line(&self, k: usize) -> String {
        format!(
            "{k:3} {:14.4} {:15.4} {:14.3e} {:9.4}  {:9} {}",
            self.natural_rad_s,
            self.damped_rad_s,
            self.damping_ratio,
            self.log_decrement.unwrap_or(f64::NAN),
            self.whirl,
            self.kind
        )
    }
}

/// The damped modes of a linear rotor at one speed without node shapes (the 4-DOF rotor's
/// `modes`), its rigid-body modes apart.
#[derive(Debug, Clone)]
pub struct LinearModesStudy {
    /// Case name.
    pub case: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// The rotor's DOFs.
    pub dofs: usize,
    /// The modes, by natural frequency.
    pub modes: Vec<rotorsim::linear::LinearMode>,
    /// The rigid-body modes (the 4-DOF rotor's free rotation, a double root at 0).
    pub rigid_body: Vec<rotorsim::linear::LinearMode>,
}

impl LinearModesStudy {
    /// The modes of `rotor` at `speed_rpm`, split as `fe::modes` splits a finite-element
    /// rotor's.
    pub fn compute(
        rotor: &rotorsim::linear::AnyLinearRotor,
        case: &str,
        speed_rpm: f64,
    ) -> Result<Self, rotorsim::linear::SpeedError> {
        let all = rotorsim::linear::modes_at(rotor.rotor(), rpm_to_rad_s(speed_rpm))?;
        let highest = all
            .iter()
            .map(|m| m.natural_frequency_rad_s)
            .fold(0.0, f64::max);
        let rigid = rotorsim::fe::modes::RIGID_BODY_RAD_S
            .max(rotorsim::fe::modes::RIGID_BODY_RELATIVE * highest);
        let (modes, rigid_body) = all
            .into_iter()
            .partition(|m| m.natural_frequency_rad_s >= rigid);
        Ok(Self {
            case: case.into(),
            speed_rpm,
            dofs: rotor.rotor().dofs(),
            modes,
            rigid_body,
        })
    }

    /// modes.json's content.
    pub fn json(&self) -> serde_json::Value {
        let row = |m: &rotorsim::linear::LinearMode| {
            serde_json::json!({
                "eigenvalue": [m.eigenvalue.re, m.eigenvalue.im],
                "natural_frequency_rad_s": m.natural_frequency_rad_s,
                "damped_frequency_rad_s": m.damped_frequency_rad_s,
                "damping_ratio": m.damping_ratio,
                "log_decrement": m.log_decrement,
                "whirl": label(m.whirl),
                "kind": label(m.kind),
            })
        };
        serde_json::json!({
            "case": self.case,
            "model": "lateral-torsional 4-DOF, linearised about steady rotation",
            "speed_rpm": self.speed_rpm,
            "speed_rad_s": rpm_to_rad_s(self.speed_rpm),
            "dofs": self.dofs,
            "modes": self.modes.iter().map(row).collect::<Vec<_>>(),
            "rigid_body_modes": self.rigid_body.iter().map(row).collect::<Vec<_>>(),
            "version": rotorsim::VERSION,
        })
    }

    /// Writes modes.json and modes.csv into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        write_json(&dir.join("modes.json"), &self.json())?;
        let rows: Vec<ModeRow> = self.modes.iter().map(ModeRow::of_linear).collect();
        write_atomic(&dir.join("modes.csv"), ModeRow::csv(&rows).as_bytes())?;
        Ok(())
    }
}

/// A finite-element rotor's damped modes at one speed with their node shapes.
#[derive(Debug, Clone)]
pub struct FeModesStudy {
    /// Case name.
    pub case: String,
    /// Speed (rpm).
    pub speed_rpm: f64,
    /// The rotor's DOFs.
    pub dofs: usize,
    /// The rotor's nodes.
    pub nodes: usize,
    /// The modes.
    pub result: rotorsim::fe::ModalResults,
}

impl FeModesStudy {
    /// modes.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "case": self.case,
            "speed_rpm": self.speed_rpm,
            "speed_rad_s": self.result.speed_rad_s,
            "dofs": self.dofs,
            "nodes": self.nodes,
            "modes": self.result.modes,
            "rigid_body_modes": self.result.rigid_body_modes,
            "version": rotorsim::VERSION,
        })
    }

    /// Writes modes.json, modes.csv and the shapes of the lowest `plot_modes` modes into
    /// `dir`.
    pub fn write(&self, dir: &Path, plot_modes: usize) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        write_json(&dir.join("modes.json"), &self.json())?;
        write_atomic(&dir.join("modes.csv"), modes_csv(&self.result).as_bytes())?;
        for (k, m) in self.result.modes.iter().take(plot_modes).enumerate() {
            plot_mode(dir, k, m)?;
        }
        Ok(())
    }
}

fn modes_csv(res: &rotorsim::fe::ModalResults) -> String {
    ModeRow::csv(&res.modes.iter().map(ModeRow::of_fe).collect::<Vec<_>>())
}

const BLUE: (u8, u8, u8) = (31, 119, 180);
const ORANGE: (u8, u8, u8) = (255, 127, 14);

/// The mode shape in each plane (real parts, at the phase where the largest component peaks)
/// and the whirl orbits along the shaft: each node's orbit drawn at its axial position, x
/// scaled to a tenth of the shaft length, joined at phase 0 (the deflected line).
fn plot_mode(dir: &Path, k: usize, m: &Mode) -> Result<(), PaperError> {
    let f = m.natural_frequency_rad_s;
    let title = format!(
        "mode {k}: {f:.2} rad/s, {} {}",
        format!("{:?}", m.whirl).to_lowercase(),
        format!("{:?}", m.kind).to_lowercase()
    );
    let pts = |g: &dyn Fn(&fe::NodeShape) -> f64| -> Vec<(f64, f64)> {
        m.shape.iter().map(|n| (n.position_m, g(n))).collect()
    };
    let series = match m.kind {
        fe::ModeKind::Lateral => vec![
            Series {
                label: "x (x-z plane)".into(),
                points: pts(&|n| n.x[0]),
                color: BLUE,
            },
            Series {
                label: "y (y-z plane)".into(),
                points: pts(&|n| n.y[0]),
                color: ORANGE,
            },
        ],
        fe::ModeKind::Torsional => vec![Series {
            label: "torsion".into(),
            points: pts(&|n| n.torsion[0]),
            color: BLUE,
        }],
    };
    render_line_chart(
        &LineChart {
            title: title.clone(),
            x_label: "axial position (m)".into(),
            y_label: "normalised amplitude (-)".into(),
            series,
            marks_x: vec![],
            size: (900, 450),
        },
        &dir.join(format!("mode_{k}_shape")),
    )?;
    if m.kind == fe::ModeKind::Lateral {
        let length = m
            .shape
            .last()
            .map_or(1.0, |n| n.position_m)
            .max(f64::MIN_POSITIVE);
        let scale = 0.1 * length;
        let mut orbit = Vec::new();
        for n in &m.shape {
            for s in 0..=48 {
                let t = std::f64::consts::TAU * s as f64 / 48.0;
                let (c, sn) = (t.cos(), t.sin());
                let x = n.x[0] * c - n.x[1] * sn;
                let y = n.y[0] * c - n.y[1] * sn;
                orbit.push((n.position_m + scale * x, y));
            }
        }
        render_line_chart(
            &LineChart {
                title: format!("{title}: orbits along the shaft"),
                x_label: "axial position (m), + x amplitude".into(),
                y_label: "y amplitude (-)".into(),
                series: vec![Series {
                    label: "orbit".into(),
                    points: orbit,
                    color: BLUE,
                }],
                marks_x: vec![],
                size: (900, 450),
            },
            &dir.join(format!("mode_{k}_orbits")),
        )?;
    }
    Ok(())
}

/// Line colours, one per mode or station.
pub const COLORS: [(u8, u8, u8); 8] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
];

/// An enum's variant as lower-case text (`Forward` -> `forward`).
pub fn label(v: impl std::fmt::Debug) -> String {
    format!("{v:?}").to_lowercase()
}

fn campbell_csv(res: &Campbell) -> String {
    let mut s = String::from(
        "speed_rpm,track,damped_frequency_rad_s,natural_frequency_rad_s,real_part_1_s,damping_ratio,log_decrement,whirl,kind,mac\n",
    );
    for t in &res.tracks {
        for p in &t.points {
            s.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{}\n",
                rad_s_to_rpm(p.speed_rad_s),
                t.track,
                p.damped_frequency_rad_s,
                p.natural_frequency_rad_s,
                p.eigenvalue[0],
                p.damping_ratio,
                p.log_decrement.map(|v| v.to_string()).unwrap_or_default(),
                label(p.whirl),
                label(p.kind),
                p.mac
            ));
        }
    }
    s
}

fn plot_campbell(dir: &Path, name: &str, res: &Campbell) -> Result<(), PaperError> {
    let top = res.speeds_rad_s.last().copied().unwrap_or(0.0);
    let mut freq = Vec::new();
    let mut logdec = Vec::new();
    for (k, t) in res.tracks.iter().enumerate() {
        let c = COLORS[k % COLORS.len()];
        let whirl = label(
            t.points
                .last()
                .map_or(rotorsim::fe::Whirl::None, |p| p.whirl),
        );
        let lbl = format!("mode {} ({}, {whirl})", t.track, label(t.points[0].kind));
        freq.push(Series {
            label: lbl.clone(),
            points: t
                .points
                .iter()
                .map(|p| (rad_s_to_rpm(p.speed_rad_s), p.damped_frequency_rad_s))
                .collect(),
            color: c,
        });
        logdec.push(Series {
            label: lbl,
            points: t
                .points
                .iter()
                .filter_map(|p| Some((rad_s_to_rpm(p.speed_rad_s), p.log_decrement?)))
                .collect(),
            color: c,
        });
    }
    for h in [1.0, 2.0] {
        freq.push(Series {
            label: format!("{h}X"),
            points: vec![(0.0, 0.0), (rad_s_to_rpm(top), h * top)],
            color: (0, 0, 0),
        });
    }
    let crit: Vec<f64> = res.critical_speeds.iter().map(|c| c.speed_rpm).collect();
    render_line_chart(
        &LineChart {
            title: format!("{name}: Campbell diagram (critical speeds marked)"),
            x_label: "speed (rpm)".into(),
            y_label: "damped natural frequency (rad/s)".into(),
            series: freq,
            marks_x: crit,
            size: (1000, 600),
        },
        &dir.join("campbell"),
    )?;
    logdec.push(Series {
        label: "stability limit".into(),
        points: vec![(0.0, 0.0), (rad_s_to_rpm(top), 0.0)],
        color: (0, 0, 0),
    });
    render_line_chart(
        &LineChart {
            title: format!(
                "{name}: log decrement against speed{}",
                res.onset_of_instability_rpm
                    .map_or(String::new(), |r| format!(" (onset {r:.1} rpm marked)"))
            ),
            x_label: "speed (rpm)".into(),
            y_label: "log decrement (-)".into(),
            series: logdec,
            marks_x: res.onset_of_instability_rpm.into_iter().collect(),
            size: (1000, 600),
        },
        &dir.join("stability"),
    )?;
    Ok(())
}

/// A fluid-film bearing's equilibrium and coefficients against speed (`rotorsim bearing`).
pub struct BearingStudy {
    /// Case name.
    pub case: String,
    /// The bearing's index in the case's `[[bearing]]` list and its node.
    pub bearing: usize,
    /// Its node.
    pub node: usize,
    /// Radial clearance (m), for the locus's circle.
    pub clearance_m: f64,
    /// One per speed asked for, in order.
    pub points: Vec<rotorsim::elements::fluid_film::BearingPoint>,
}

impl BearingStudy {
    /// The study of bearing `bearing` of `rotor` at `speeds_rpm`; `None` when that bearing
    /// is not a fluid film.
    pub fn compute(
        case: &str,
        rotor: &fe::RotorDescription,
        bearing: usize,
        speeds_rpm: &[f64],
    ) -> Option<Self> {
        let film = rotor.bearings.get(bearing)?.film()?;
        Some(Self {
            case: case.into(),
            bearing,
            node: film.node,
            clearance_m: film.radial_clearance_m,
            points: speeds_rpm
                .iter()
                .map(|&rpm| film.point(rpm_to_rad_s(rpm)))
                .collect(),
        })
    }

    /// bearing.json's content.
    pub fn json(&self) -> serde_json::Value {
        serde_json::json!({
            "case": self.case,
            "bearing": self.bearing,
            "node": self.node,
            "axes": "x horizontal, y vertical up, the load along -y, the journal spinning from x to y; force -K q - C q'",
            "points": self.points,
            "version": rotorsim::VERSION,
        })
    }

    /// Writes bearing.json, the journal centre's locus inside the clearance circle and the
    /// coefficients against speed into `dir`.
    pub fn write(&self, dir: &Path) -> Result<(), PaperError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        write_json(&dir.join("bearing.json"), &self.json())?;
        let um = |v: f64| 1e6 * v;
        crate::render_orbit_chart(
            &crate::OrbitChart {
                title: format!(
                    "{}: journal centre at bearing {} (node {}) against speed",
                    self.case, self.bearing, self.node
                ),
                unit: "µm".into(),
                orbits: vec![Series {
                    label: "equilibrium locus".into(),
                    points: self.points.iter().map(|p| (um(p.x_m), um(p.y_m))).collect(),
                    color: COLORS[0],
                }],
                clearance: Some(um(self.clearance_m)),
                contacts: vec![],
                size: 600,
            },
            &dir.join("bearing_locus"),
        )?;
        let line =
            |label: &str,
             k: usize,
             f: &dyn Fn(&rotorsim::elements::fluid_film::BearingPoint) -> f64| Series {
                label: label.into(),
                points: self.points.iter().map(|p| (p.speed_rpm, f(p))).collect(),
                color: COLORS[k % COLORS.len()],
            };
        render_line_chart(
            &LineChart {
                title: format!("{}: bearing {} stiffness", self.case, self.bearing),
                x_label: "speed (rpm)".into(),
                y_label: "stiffness (MN/m)".into(),
                series: vec![
                    line("k_xx", 0, &|p| 1e-6 * p.k_n_per_m.xx),
                    line("k_xy", 1, &|p| 1e-6 * p.k_n_per_m.xy),
                    line("k_yx", 2, &|p| 1e-6 * p.k_n_per_m.yx),
                    line("k_yy", 3, &|p| 1e-6 * p.k_n_per_m.yy),
                ],
                marks_x: vec![],
                size: (900, 450),
            },
            &dir.join("bearing_stiffness"),
        )?;
        render_line_chart(
            &LineChart {
                title: format!("{}: bearing {} damping", self.case, self.bearing),
                x_label: "speed (rpm)".into(),
                y_label: "damping (kN s/m)".into(),
                series: vec![
                    line("c_xx", 0, &|p| 1e-3 * p.c_n_s_per_m.xx),
                    line("c_xy = c_yx", 1, &|p| 1e-3 * p.c_n_s_per_m.xy),
                    line("c_yy", 3, &|p| 1e-3 * p.c_n_s_per_m.yy),
                ],
                marks_x: vec![],
                size: (900, 450),
            },
            &dir.join("bearing_damping"),
        )?;
        Ok(())
    }
}
