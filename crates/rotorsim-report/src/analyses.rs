//! Outputs of the analyses beyond the paper: steady runs (Poincare sections, spectra,
//! classification), parameter sweeps (bifurcation diagrams) and start-up waterfalls, as CSV,
//! JSON and PNG/SVG plots.

use crate::charts::{
    render_cascade, render_heat_map, render_line_chart, render_scatter_chart, Cascade, HeatMap,
    LineChart, PointSet, ScatterChart, Series,
};
use crate::paper::PaperError;
use rotorsim::analysis::bifurcation::{SweepParameter, SweepPoint};
use rotorsim::analysis::steady::SteadyResult;
use rotorsim::analysis::waterfall::Waterfall;
use rotorsim::output::write_atomic;
use std::fmt::Write as _;
use std::path::Path;

const MICRO: f64 = 1e6;

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PaperError + '_ {
    move |source| PaperError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Writes a steady run's results into `dir`: `poincare.csv`, `full_spectrum.csv`,
/// `steady.json`, and the plots (Poincare X-Y and X-X', full spectrum, Lyapunov convergence).
pub fn write_steady(
    r: &SteadyResult,
    name: &str,
    clearance_m: Option<f64>,
    dir: &Path,
) -> Result<(), PaperError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mut csv = String::from("t_s,x_m,y_m,x_dot_m_s,y_dot_m_s,psi_rad,in_contact\n");
    for p in &r.poincare {
        let _ = writeln!(
            csv,
            "{},{:e},{:e},{:e},{:e},{:e},{}",
            p.t_s,
            p.x_m,
            p.y_m,
            p.x_dot_m_s,
            p.y_dot_m_s,
            p.psi_rad,
            u8::from(p.in_contact)
        );
    }
    write_atomic(&dir.join("poincare.csv"), csv.as_bytes())?;
    let mut spec = String::from("frequency_hz,order,amplitude_m\n");
    for (f, a) in r.spectrum.frequency_hz.iter().zip(&r.spectrum.amplitude) {
        let _ = writeln!(spec, "{f},{},{a:e}", f / r.rotation_hz);
    }
    write_atomic(&dir.join("full_spectrum.csv"), spec.as_bytes())?;
    let json = serde_json::to_string_pretty(r).map_err(|e| PaperError::Io {
        path: "steady.json".into(),
        source: std::io::Error::other(e),
    })?;
    write_atomic(&dir.join("steady.json"), json.as_bytes())?;
    let title = |what: &str| format!("{name}, {:.0} rpm: {what}", r.speed_rpm);
    render_scatter_chart(
        &ScatterChart {
            title: title(&format!("Poincare X-Y, {}", r.response.label())),
            x_label: "X (µm)".into(),
            y_label: "Y (µm)".into(),
            sets: ScatterChart::single(
                r.poincare
                    .iter()
                    .map(|p| (p.x_m * MICRO, p.y_m * MICRO))
                    .collect(),
            ),
            equal_axes: true,
            circle: clearance_m.map(|c| c * MICRO),
            size: (640, 640),
        },
        &dir.join("poincare_xy"),
    )?;
    render_scatter_chart(
        &ScatterChart {
            title: title("Poincare section, X' against X"),
            x_label: "X (µm)".into(),
            y_label: "X' (mm/s)".into(),
            sets: ScatterChart::single(
                r.poincare
                    .iter()
                    .map(|p| (p.x_m * MICRO, p.x_dot_m_s * 1e3))
                    .collect(),
            ),
            equal_axes: false,
            circle: None,
            size: (700, 460),
        },
        &dir.join("poincare_x_xdot"),
    )?;
    let f_max = 4.0 * r.rotation_hz;
    render_line_chart(
        &LineChart {
            title: title("full spectrum of X + iY (negative: backward whirl)"),
            x_label: "frequency / rotation frequency (order)".into(),
            y_label: "amplitude (µm)".into(),
            series: vec![Series {
                label: "full spectrum".into(),
                points: r
                    .spectrum
                    .frequency_hz
                    .iter()
                    .zip(&r.spectrum.amplitude)
                    .filter(|(f, _)| f.abs() <= f_max)
                    .map(|(f, a)| (f / r.rotation_hz, a * MICRO))
                    .collect(),
                color: (31, 119, 180),
            }],
            marks_x: Vec::new(),
            size: (900, 420),
        },
        &dir.join("full_spectrum"),
    )?;
    // The same spectrum on a log amplitude scale, where small sub-harmonics and the backward
    // whirl show beside the 1X peak.
    let floor = r.spectrum.amplitude.iter().fold(0.0f64, |m, &a| m.max(a)) * 1e-8;
    render_line_chart(
        &LineChart {
            title: title("full spectrum of X + iY, log amplitude (negative: backward whirl)"),
            x_label: "frequency / rotation frequency (order)".into(),
            y_label: "log10 of the amplitude in µm".into(),
            series: vec![Series {
                label: String::new(),
                points: r
                    .spectrum
                    .frequency_hz
                    .iter()
                    .zip(&r.spectrum.amplitude)
                    .filter(|(f, _)| f.abs() <= f_max)
                    .map(|(f, a)| (f / r.rotation_hz, (a.max(floor) * MICRO).log10()))
                    .filter(|p| p.1.is_finite())
                    .collect(),
                color: (31, 119, 180),
            }],
            marks_x: Vec::new(),
            size: (900, 420),
        },
        &dir.join("full_spectrum_log"),
    )?;
    if let Some(l) = &r.lyapunov {
        render_line_chart(
            &LineChart {
                title: title(&format!(
                    "largest Lyapunov exponent: {:.4} 1/s at the end, {}",
                    l.exponent,
                    l.verdict.label()
                )),
                // On log time a zero exponent's 1/t decay is a straight fall, a converged one
                // a plateau.
                x_label: "log10 of the time since the estimate began (s)".into(),
                y_label: "running estimate (1/s)".into(),
                series: vec![Series {
                    label: "estimate".into(),
                    points: l
                        .history
                        .iter()
                        .filter(|&&(t, _)| t > r.summary.stop_time_s)
                        .map(|&(t, v)| ((t - r.summary.stop_time_s).log10(), v))
                        .collect(),
                    color: (214, 39, 40),
                }],
                marks_x: Vec::new(),
                size: (900, 380),
            },
            &dir.join("lyapunov"),
        )?;
    }
    Ok(())
}

/// Checks that `dir` holds no results of another sweep (another case or parameter, as
/// recorded in its `bifurcation.json`); returns the message to show if it does.
pub fn other_sweep_in(dir: &Path, name: &str, param: SweepParameter) -> Option<String> {
    let text = std::fs::read_to_string(dir.join("bifurcation.json")).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).unwrap_or_default();
    let field = |k: &str| {
        v.get(k)
            .and_then(|c| c.as_str())
            .unwrap_or("unknown")
            .to_string()
    };
    let (case, parameter) = (field("case"), field("parameter"));
    (case != name || parameter != param.name()).then(|| {
        format!(
            "{} holds the {parameter} sweep of case `{case}`; choose another directory or pass --force",
            dir.display()
        )
    })
}

/// Writes `bifurcation.csv` (one row per Poincare sample) and the diagram of X at the section.
pub fn write_sweep(
    points: &[SweepPoint],
    param: SweepParameter,
    name: &str,
    dir: &Path,
) -> Result<(), PaperError> {
    write_branches(&[("", points)], param, name, dir)
}

/// Writes a hysteresis run (its up and down branches, [`sweep_up_down`]): `bifurcation.csv`
/// with a `direction` column, `bifurcation.json` with `up` and `down` point lists, and the
/// diagram with the up branch as filled dots and the down branch as rings.
pub fn write_sweep_up_down(
    up: &[SweepPoint],
    down: &[SweepPoint],
    param: SweepParameter,
    name: &str,
    dir: &Path,
) -> Result<(), PaperError> {
    write_branches(&[("up", up), ("down", down)], param, name, dir)
}

fn point_json(p: &SweepPoint) -> serde_json::Value {
    serde_json::json!({
        "value": p.value,
        "response": p.response,
        "outcome": p.outcome,
        "contacts": p.contacts,
        "lyapunov_1_s": p.lyapunov_1_s,
        "section": p.section.iter().map(|&(x, y)| serde_json::json!({
            "x_m": x,
            "y_m": y,
        })).collect::<Vec<_>>(),
    })
}

/// One branch (`("", points)`) or the up and down branches of a hysteresis run.
fn write_branches(
    branches: &[(&str, &[SweepPoint])],
    param: SweepParameter,
    name: &str,
    dir: &Path,
) -> Result<(), PaperError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let two = branches.len() > 1;
    let mut csv = format!(
        "{}{},section_x_m,section_y_m,response,outcome,lyapunov_1_s\n",
        if two { "direction," } else { "" },
        param.key()
    );
    for (direction, p) in branches
        .iter()
        .flat_map(|(d, pts)| pts.iter().map(move |p| (*d, p)))
    {
        // An exponent not asked for (or not computed) is an empty field, never NaN.
        let l = p
            .lyapunov_1_s
            .filter(|l| l.is_finite())
            .map_or(String::new(), |l| format!("{l:e}"));
        for (x, y) in &p.section {
            let direction = if two {
                format!("{direction},")
            } else {
                String::new()
            };
            let _ = writeln!(
                csv,
                "{direction}{},{x:e},{y:e},{},{},{l}",
                p.value, p.response, p.outcome
            );
        }
    }
    write_atomic(&dir.join("bifurcation.csv"), csv.as_bytes())?;
    let mut doc = serde_json::json!({
        "case": name,
        "parameter": param.name(),
        "parameter_key": param.key(),
        "parameter_unit": param.unit(),
    });
    for (direction, pts) in branches {
        let key = if two { *direction } else { "points" };
        doc[key] = pts.iter().map(point_json).collect::<Vec<_>>().into();
    }
    let json = serde_json::to_string_pretty(&doc).map_err(|e| PaperError::Io {
        path: "bifurcation.json".into(),
        source: std::io::Error::other(e),
    })?;
    write_atomic(&dir.join("bifurcation.json"), json.as_bytes())?;
    let scale = if param == SweepParameter::Clearance {
        MICRO
    } else {
        1.0
    };
    let mut sets = Vec::new();
    for (direction, pts) in branches {
        let mut branch = by_response(pts, scale, *direction == "down");
        if two {
            for s in &mut branch {
                s.label = format!("{direction}: {}", s.label);
            }
        }
        sets.extend(branch);
    }
    let all: Vec<&SweepPoint> = branches.iter().flat_map(|b| b.1.iter()).collect();
    let only = match all.first() {
        Some(p) if all.iter().all(|q| q.response == p.response) => {
            format!(", every point {}", p.response)
        }
        _ => String::new(),
    };
    if !only.is_empty() && !two {
        for s in &mut sets {
            s.label.clear();
        }
    }
    render_scatter_chart(
        &ScatterChart {
            title: format!("{name}: bifurcation diagram (X at the Poincare section{only})"),
            x_label: if param == SweepParameter::Clearance {
                "clearance (µm)".into()
            } else {
                param.label().into()
            },
            y_label: "X (µm)".into(),
            sets,
            equal_axes: false,
            circle: None,
            size: (900, 520),
        },
        &dir.join("bifurcation"),
    )?;
    Ok(())
}

/// The 1X, 2X and -1X order lines (frequency = order x speed / 60) over the speeds.
fn order_lines(speed_rpm: &[f64]) -> Vec<Series> {
    [
        (1.0, "1X", (255, 255, 255)),
        (2.0, "2X", (255, 160, 160)),
        (-1.0, "-1X (backward)", (170, 200, 255)),
    ]
    .iter()
    .map(|&(order, label, color)| Series {
        label: label.into(),
        points: speed_rpm.iter().map(|&n| (n, order * n / 60.0)).collect(),
        color,
    })
    .collect()
}

/// Colour of the aperiodic points.
const APERIODIC_COLOUR: (u8, u8, u8) = (40, 40, 40);

/// Colours of period-1, period-2, ... (period-6 and above share the last).
const CLASS_COLOURS: [(u8, u8, u8); 6] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
];

/// The section points of a sweep as one coloured set per response class (period-1,
/// period-2, aperiodic, ...), with the parameter scaled by `scale`.
fn by_response(points: &[SweepPoint], scale: f64, hollow: bool) -> Vec<PointSet> {
    let mut sets: Vec<PointSet> = Vec::new();
    for p in points {
        let i = match sets.iter().position(|s| s.label == p.response) {
            Some(i) => i,
            None => {
                sets.push(PointSet {
                    label: p.response.clone(),
                    points: Vec::new(),
                    color: class_colour(&p.response),
                    hollow,
                });
                sets.len() - 1
            }
        };
        sets[i]
            .points
            .extend(p.section.iter().map(|s| (p.value * scale, s.0 * MICRO)));
    }
    sets
}

/// The colour of a response class: the same class has the same colour in both branches
/// (period-n by n, aperiodic its own).
fn class_colour(response: &str) -> (u8, u8, u8) {
    let k = match response
        .strip_prefix("period-")
        .and_then(|n| n.parse::<usize>().ok())
    {
        Some(n) => n.saturating_sub(1),
        None => return APERIODIC_COLOUR,
    };
    CLASS_COLOURS[k.min(CLASS_COLOURS.len() - 1)]
}

/// Writes `waterfall.csv` (speed, frequency, amplitude) and its colour map.
pub fn write_waterfall(w: &Waterfall, name: &str, dir: &Path) -> Result<(), PaperError> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let mut csv = String::from("time_s,speed_rpm,frequency_hz,amplitude_m\n");
    for (i, row) in w.amplitude_m.iter().enumerate() {
        for (f, a) in w.frequency_hz.iter().zip(row) {
            let _ = writeln!(csv, "{},{},{f},{a:e}", w.time_s[i], w.speed_rpm[i]);
        }
    }
    write_atomic(&dir.join("waterfall.csv"), csv.as_bytes())?;
    render_heat_map(
        &HeatMap {
            title: format!(
                "{name}: waterfall of X + iY, log colour over 3 decades (f < 0: backward whirl)"
            ),
            x_label: "rotor speed (rpm)".into(),
            y_label: "frequency (Hz)".into(),
            x: w.speed_rpm.clone(),
            y: w.frequency_hz.clone(),
            values: w.amplitude_m.clone(),
            decades: 3.0,
            linear: false,
            value_label: "amplitude (m)".into(),
            overlays: order_lines(&w.speed_rpm),
            size: (980, 560),
        },
        &dir.join("waterfall"),
    )?;
    // The cascade view: every window's spectrum as a line on its speed (at most 60 lines,
    // evenly chosen, so that they stay apart).
    let every = w.speed_rpm.len().div_ceil(60).max(1);
    let rows: Vec<usize> = (0..w.speed_rpm.len()).step_by(every).collect();
    let mut cascade = Cascade {
        title: String::new(),
        frequency_hz: w.frequency_hz.clone(),
        speed_rpm: rows.iter().map(|&i| w.speed_rpm[i]).collect(),
        amplitude: rows
            .iter()
            .map(|&i| w.amplitude_m[i].iter().map(|a| a * MICRO).collect())
            .collect(),
        unit: "µm".into(),
        peak_rows: 6.0,
        size: (980, 640),
    };
    cascade.title = format!(
        "{name}: cascade of X + iY spectra, line height {} rpm per µm",
        crate::charts::tick_label(cascade.rpm_per_unit(), (0.0, cascade.rpm_per_unit()))
    );
    render_cascade(&cascade, &dir.join("waterfall_cascade"))?;
    Ok(())
}
