//! Which figures a set of run folders gets, as chart data (nothing drawn here): the 4-DOF
//! rotor's time histories, radius and orbit from `x_m`, `y_m`, `r_m`, `psi_rad`; a
//! finite-element run's per probe (deflection, radius, orbit, torsion, with the clearance and
//! the contact onsets of a stator at the probe's node) and per stator (friction torque,
//! normal force); the speed, torque and speed-deficit histories of both.

use super::{RunFolder, MICRO, PALETTE};
use crate::charts::{tick_label, LineChart, OrbitChart, Series};

/// One figure to draw: the file stem (PNG and SVG beside it) and its chart.
#[derive(Debug, Clone)]
pub enum Figure {
    /// Lines against time.
    Line {
        /// File stem.
        stem: String,
        /// The chart.
        chart: LineChart,
    },
    /// An orbit on equal axes.
    Orbit {
        /// File stem.
        stem: String,
        /// The chart.
        chart: OrbitChart,
    },
}

impl Figure {
    /// The file stem.
    pub fn stem(&self) -> &str {
        match self {
            Self::Line { stem, .. } | Self::Orbit { stem, .. } => stem,
        }
    }
}

/// The figures of some run folders, and those not drawn with the reason.
#[derive(Debug, Clone, Default)]
pub struct FigurePlan {
    /// In drawing order.
    pub figures: Vec<Figure>,
    /// Figures not drawn, with the reason.
    pub skipped: Vec<String>,
}

impl FigurePlan {
    /// The figure with file stem `stem`.
    pub fn get(&self, stem: &str) -> Option<&Figure> {
        self.figures.iter().find(|f| f.stem() == stem)
    }
}

/// What every figure of one plot shares.
struct Context<'a> {
    runs: &'a [RunFolder],
    labels: Vec<String>,
    single: bool,
    subject: String,
    t_label: String,
    resolution: String,
}

impl Context<'_> {
    fn title(&self, what: &str) -> String {
        format!("{}: {what}", self.subject)
    }

    /// One line per run that has `column` (scaled), or None when none has it.
    fn series(&self, column: &str, scale: f64) -> Option<Vec<Series>> {
        let series: Vec<Series> = self
            .runs
            .iter()
            .zip(&self.labels)
            .enumerate()
            .filter_map(|(k, (r, label))| {
                r.against_time(column, scale).map(|points| Series {
                    label: label.clone(),
                    points,
                    color: PALETTE[k % PALETTE.len()],
                })
            })
            .collect();
        (!series.is_empty()).then_some(series)
    }

    fn line(
        &self,
        stem: &str,
        what: &str,
        y_label: &str,
        series: Vec<Series>,
        marks: Vec<f64>,
    ) -> Figure {
        let drop = self.single && marks.is_empty();
        Figure::Line {
            stem: stem.into(),
            chart: LineChart {
                title: self.title(what),
                x_label: self.t_label.clone(),
                y_label: y_label.into(),
                series: one_label_dropped(series, drop),
                marks_x: marks,
                size: (900, 420),
            },
        }
    }

    /// The contact onsets a single run's figure marks: every contact's (4-DOF) or those of
    /// the stator at `probe`.
    fn onsets(&self, probe: Option<&str>) -> Vec<f64> {
        if !self.single {
            return Vec::new();
        }
        let r = &self.runs[0];
        match probe {
            None => r.onsets(None),
            Some(p) => r
                .stator_at(p)
                .map(|s| r.onsets(Some(&s.label)))
                .unwrap_or_default(),
        }
    }
}

/// A single run's lone line needs no legend entry: its title names it.
fn one_label_dropped(mut series: Vec<Series>, single: bool) -> Vec<Series> {
    if single && series.len() == 1 {
        series[0].label.clear();
    }
    series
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

/// "every 1 ms" for a step of 1e-3 s.
pub(crate) fn resolution(step_s: Option<f64>) -> String {
    match step_s {
        Some(s) if s < 0.999e-3 => format!("{} µs samples", tick_label(s * 1e6, (0.0, 1.0))),
        Some(s) => format!("{} ms samples", tick_label(s * 1e3, (0.0, 1.0))),
        None => "recorded samples".into(),
    }
}

/// Every figure the runs' columns allow: for one run its own figures, for several the same
/// figures with one line per run (legend by case name).
pub fn plan_figures(runs: &[RunFolder]) -> FigurePlan {
    let mut plan = FigurePlan::default();
    let Some(first) = runs.first() else {
        return plan;
    };
    let single = runs.len() == 1;
    let cx = Context {
        runs,
        labels: labels(runs),
        single,
        subject: if single {
            first.name.clone()
        } else {
            format!("{} runs", runs.len())
        },
        t_label: format!("t (s), {}", resolution(first.output_step_s())),
        resolution: resolution(first.output_step_s()),
    };
    // A finite-element run: probe columns and no 4-DOF x_m; its per-probe and per-stator
    // figures stand in for the 4-DOF ones.
    let probes = first.probes();
    let multi_node = first.series.column("x_m").is_none() && !probes.is_empty();
    let four_dof: [(&str, &str, &str, &str, f64); 3] = [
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
    ];
    if !multi_node {
        for (stem, what, y_label, column, scale) in four_dof {
            match cx.series(column, scale) {
                Some(s) => plan
                    .figures
                    .push(cx.line(stem, what, y_label, s, cx.onsets(None))),
                None => plan
                    .skipped
                    .push(format!("{stem}: no {column} column in timeseries.csv")),
            }
        }
    }
    for (stem, what, y_label, column) in [
        ("speed", "rotor speed", "speed (rpm)", "speed_rpm"),
        (
            "motor_torque",
            "motor torque",
            "motor torque (N m)",
            "motor_torque_nm",
        ),
    ] {
        match cx.series(column, 1.0) {
            Some(s) => plan
                .figures
                .push(cx.line(stem, what, y_label, s, Vec::new())),
            None => plan
                .skipped
                .push(format!("{stem}: no {column} column in timeseries.csv")),
        }
    }
    if !multi_node {
        friction_figure(&cx, &mut plan);
        let clearances: Vec<f64> = runs.iter().filter_map(|r| r.clearance_m).collect();
        radius_figure(
            &cx,
            ("radius", "radial deflection R"),
            ("r_m", "x_m", "y_m"),
            clearances,
            cx.onsets(None),
            &mut plan,
        );
        let clearance = same(runs.iter().map(|r| r.clearance_m));
        orbit_figure(
            &cx,
            ("orbit", "orbit"),
            ("x_m", "y_m"),
            clearance,
            cx.onsets(None),
            &mut plan,
        );
    }
    deficit_figure(&cx, &mut plan);
    for p in &probes {
        probe_figures(&cx, p, &mut plan);
    }
    if multi_node {
        for s in &first.stators {
            stator_figures(&cx, &s.label, &mut plan);
        }
    }
    plan
}

/// The value every run has, if they all have the same one.
fn same(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    let mut out: Option<f64> = None;
    for v in values {
        match (v, out) {
            (None, _) => return None,
            (Some(a), Some(b)) if a.to_bits() != b.to_bits() => return None,
            (Some(a), _) => out = Some(a),
        }
    }
    out
}

/// The 4-DOF rotor's rub friction torque.
fn friction_figure(cx: &Context, plan: &mut FigurePlan) {
    let stem = "friction_torque";
    let Some(series) = cx.series("friction_torque_nm", 1.0) else {
        plan.skipped.push(format!(
            "{stem}: no friction_torque_nm column in timeseries.csv"
        ));
        return;
    };
    if cx.runs.iter().all(|r| r.clearance_m.is_none()) {
        plan.skipped
            .push(format!("{stem}: no stator in the case, so no rub friction"));
        return;
    }
    plan.figures.push(cx.line(
        stem,
        "rub friction torque",
        "friction torque (N m)",
        series,
        Vec::new(),
    ));
}

/// One probe of a multi-node run: X and Y, R with the clearance, the orbit, the torsion.
fn probe_figures(cx: &Context, p: &str, plan: &mut FigurePlan) {
    let r0 = &cx.runs[0];
    let (xc, yc) = (format!("x_{p}_m"), format!("y_{p}_m"));
    let onsets = cx.onsets(Some(p));
    let series: Vec<Series> = [(&xc, "X", PALETTE[0]), (&yc, "Y", PALETTE[1])]
        .iter()
        .filter_map(|(c, l, color)| {
            r0.against_time(c, MICRO).map(|points| Series {
                label: (*l).into(),
                points,
                color: *color,
            })
        })
        .collect();
    plan.figures.push(Figure::Line {
        stem: format!("deflection_{p}"),
        chart: LineChart {
            title: format!("{}: deflection at {p}", r0.name),
            x_label: cx.t_label.clone(),
            y_label: "deflection (µm)".into(),
            series,
            marks_x: onsets.clone(),
            size: (900, 420),
        },
    });
    let clearance_at = |r: &RunFolder| r.stator_at(p).and_then(|s| s.clearance_m);
    let clearances: Vec<f64> = cx.runs.iter().filter_map(clearance_at).collect();
    let rc = format!("r_{p}_m");
    radius_figure(
        cx,
        (
            &format!("radius_{p}"),
            &format!("radial deflection R at {p}"),
        ),
        (&rc, &xc, &yc),
        clearances,
        onsets.clone(),
        plan,
    );
    let clearance = same(cx.runs.iter().map(clearance_at));
    orbit_figure(
        cx,
        (&format!("orbit_{p}"), &format!("orbit at {p}")),
        (&xc, &yc),
        clearance,
        onsets.clone(),
        plan,
    );
    let stem = format!("torsion_{p}");
    let column = format!("psi_{p}_rad");
    match cx.series(&column, 1e3) {
        Some(s) => plan.figures.push(cx.line(
            &stem,
            &format!("torsional deflection psi at {p}"),
            "psi (mrad)",
            s,
            onsets,
        )),
        None => plan
            .skipped
            .push(format!("{stem}: no {column} column in timeseries.csv")),
    }
}

/// One stator of a multi-node run: its friction torque and its normal force.
fn stator_figures(cx: &Context, label: &str, plan: &mut FigurePlan) {
    for (stem, what, y_label, column) in [
        (
            "friction_torque",
            "rub friction torque",
            "friction torque (N m)",
            format!("friction_torque_{label}_nm"),
        ),
        (
            "normal_force",
            "contact normal force",
            "normal force (N)",
            format!("normal_force_{label}_n"),
        ),
    ] {
        let stem = format!("{stem}_{label}");
        match cx.series(&column, 1.0) {
            Some(s) => plan.figures.push(cx.line(
                &stem,
                &format!("{what} at {label}"),
                y_label,
                s,
                cx.onsets(label.split_once('_').map(|(_, p)| p)),
            )),
            None => plan
                .skipped
                .push(format!("{stem}: no {column} column in timeseries.csv")),
        }
    }
}

/// R against time: the `r` column, else hypot(x, y); with a line at each clearance.
fn radius_figure(
    cx: &Context,
    (stem, what): (&str, &str),
    (rc, xc, yc): (&str, &str, &str),
    mut clearances: Vec<f64>,
    marks: Vec<f64>,
    plan: &mut FigurePlan,
) {
    let mut series = Vec::new();
    for (k, (r, label)) in cx.runs.iter().zip(&cx.labels).enumerate() {
        let points = r.against_time(rc, MICRO).or_else(|| {
            let (t, x, y) = (
                r.series.column("t_s")?,
                r.series.column(xc)?,
                r.series.column(yc)?,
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
        plan.skipped.push(format!(
            "{stem}: no {rc} (nor {xc} and {yc}) column in timeseries.csv"
        ));
        return;
    }
    let mut series = one_label_dropped(
        series,
        cx.single && clearances.is_empty() && marks.is_empty(),
    );
    let t_end = series
        .iter()
        .flat_map(|s| s.points.last())
        .map(|p| p.0)
        .fold(0.0f64, f64::max);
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
    plan.figures.push(Figure::Line {
        stem: stem.into(),
        chart: LineChart {
            title: cx.title(what),
            x_label: cx.t_label.clone(),
            y_label: "R (µm)".into(),
            series,
            marks_x: marks,
            size: (900, 420),
        },
    });
}

/// X against Y per run (a single run's from its dense output where that recorded these
/// columns), with the clearance circle and the points where contacts began.
fn orbit_figure(
    cx: &Context,
    (stem, what): (&str, &str),
    (xc, yc): (&str, &str),
    clearance_m: Option<f64>,
    onsets: Vec<f64>,
    plan: &mut FigurePlan,
) {
    let dense = match cx.runs {
        [r] => r.dense_orbit.as_ref().filter(|d| {
            d.points.len() > 1 && d.columns.as_ref().is_some_and(|(x, y)| x == xc && y == yc)
        }),
        _ => None,
    };
    let res = match dense {
        Some(d) => format!(
            "dense output every {}",
            resolution(Some(d.step_s)).trim_end_matches(" samples")
        ),
        None => cx.resolution.clone(),
    };
    let mut orbits = Vec::new();
    if let Some(d) = dense {
        orbits.push(Series {
            label: cx.labels[0].clone(),
            points: d
                .points
                .iter()
                .map(|&(_, x, y)| (x * MICRO, y * MICRO))
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .collect(),
            color: PALETTE[0],
        });
    } else {
        for (k, (r, label)) in cx.runs.iter().zip(&cx.labels).enumerate() {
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
    }
    if orbits.is_empty() {
        plan.skipped.push(format!(
            "{stem}: no {xc} and {yc} columns in timeseries.csv"
        ));
        return;
    }
    let orbits = one_label_dropped(orbits, cx.single && clearance_m.is_none());
    // Contact onsets, interpolated linearly between the samples around each onset.
    let columns = match (dense, cx.runs) {
        (Some(d), _) => Some((
            d.points.iter().map(|p| p.0).collect::<Vec<_>>(),
            d.points.iter().map(|p| p.1).collect::<Vec<_>>(),
            d.points.iter().map(|p| p.2).collect::<Vec<_>>(),
        )),
        (None, [r]) => match (
            r.series.column("t_s"),
            r.series.column(xc),
            r.series.column(yc),
        ) {
            (Some(t), Some(x), Some(y)) => Some((t.to_vec(), x.to_vec(), y.to_vec())),
            _ => None,
        },
        (None, _) => None,
    };
    let contacts = match columns {
        Some((t, x, y)) => onsets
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
    };
    plan.figures.push(Figure::Orbit {
        stem: stem.into(),
        chart: OrbitChart {
            title: cx.title(&format!("{what}, {res}")),
            unit: "µm".into(),
            orbits,
            clearance: clearance_m.map(|c| c * MICRO),
            contacts,
            size: 600,
        },
    });
}

/// Commanded minus actual speed, for the runs whose drive commands a ramp.
fn deficit_figure(cx: &Context, plan: &mut FigurePlan) {
    let mut series = Vec::new();
    for (k, (r, label)) in cx.runs.iter().zip(&cx.labels).enumerate() {
        let Some(cmd) = r.commanded else {
            plan.skipped.push(format!(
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
    if !series.is_empty() {
        plan.figures.push(cx.line(
            "speed_deficit",
            "commanded minus actual speed",
            "speed deficit (rpm)",
            series,
            Vec::new(),
        ));
    }
}
