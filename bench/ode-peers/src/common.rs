//! What the work-precision runs share: medians, the grid error, the CSV and the SVG diagram.

use std::path::Path;
use std::time::Instant;

/// Wall-clock and CPU time of the calling thread since `start`. On the shared, loaded machine
/// the thread's CPU time is the steadier measure (it leaves out the time the thread waits for a
/// core), so the diagrams use it; the wall times are printed beside.
pub struct Stopwatch {
    wall: Instant,
    cpu: cpu_time::ThreadTime,
}

impl Stopwatch {
    /// Starts both clocks.
    pub fn start() -> Self {
        Self {
            wall: Instant::now(),
            cpu: cpu_time::ThreadTime::now(),
        }
    }

    /// (CPU s, wall s) since the start.
    pub fn read(&self) -> (f64, f64) {
        (
            self.cpu.elapsed().as_secs_f64(),
            self.wall.elapsed().as_secs_f64(),
        )
    }
}

/// Medians of the CPU and wall times of repeated runs, (CPU s, wall s).
pub fn medians(t: &[(f64, f64)]) -> (f64, f64) {
    (
        median(t.iter().map(|p| p.0).collect()),
        median(t.iter().map(|p| p.1).collect()),
    )
}

/// The 1 ms output grid on which every solver's dense output is sampled.
pub const DT_OUT: f64 = 1e-3;

/// The grid times 0, DT_OUT, ..., `end`.
pub fn grid(end: f64) -> Vec<f64> {
    (0..=((end / DT_OUT).round() as usize))
        .map(|i| i as f64 * DT_OUT)
        .collect()
}

/// One point of a work-precision diagram.
pub struct Row {
    /// Solver name.
    pub solver: &'static str,
    /// Relative tolerance asked for.
    pub rtol: f64,
    /// Median CPU time of the solve (this thread), ms.
    pub ms: f64,
    /// Median wall time of the solve, ms.
    pub wall_ms: f64,
    /// Largest |R - R_ref| on the grid over the reference R_max.
    pub err: f64,
}

/// Median of a sample (the upper one of an even count).
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Largest |r - reference| over `scale`; NaN if the lengths differ (a solver that stopped short).
pub fn max_err(r: &[f64], reference: &[f64], scale: f64) -> f64 {
    if r.len() != reference.len() {
        return f64::NAN;
    }
    r.iter()
        .zip(reference)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
        / scale
}

/// Writes the rows as CSV at `path` and the diagram beside it (same name, .svg).
pub fn write(path: &Path, rows: &[Row], problem: &str) {
    write_labelled(path, rows, problem, GRID_ERROR);
}

/// What the fig8 and rub diagrams plot against time.
const GRID_ERROR: &str = "max |R - R_ref| / R_max on the 1 ms grid";

/// [`write`] with the error axis named `error` (the CSV's column keeps its name).
pub fn write_labelled(path: &Path, rows: &[Row], problem: &str, error: &str) {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).expect("output folder");
    }
    let mut csv = String::from("solver,rtol,median_cpu_ms,median_wall_ms,max_rel_error_r\n");
    for r in rows {
        csv.push_str(&format!(
            "{},{:e},{},{},{:e}\n",
            r.solver, r.rtol, r.ms, r.wall_ms, r.err
        ));
    }
    std::fs::write(path, csv).expect("write csv");
    std::fs::write(path.with_extension("svg"), svg(rows, problem, error)).expect("write svg");
    println!(
        "wrote {} and {}",
        path.display(),
        path.with_extension("svg").display()
    );
}

/// A log-log work-precision diagram (error against time), one polyline per solver;
/// `problem` names the run on the time axis, `error` the error axis.
pub fn svg(rows: &[Row], problem: &str, error: &str) -> String {
    let (w, h, m) = (720.0, 420.0, 60.0);
    let lx = |v: f64| v.log10();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &Row { ms, err, .. } in rows {
        if err.is_finite() && err > 0.0 {
            x0 = x0.min(lx(ms));
            x1 = x1.max(lx(ms));
            y0 = y0.min(lx(err));
            y1 = y1.max(lx(err));
        }
    }
    let (x0, x1, y0, y1) = (x0.floor(), x1.ceil(), y0.floor(), y1.ceil());
    let px = |v: f64| m + (lx(v) - x0) / (x1 - x0).max(1e-9) * (w - 2.0 * m);
    let py = |v: f64| h - m - (lx(v) - y0) / (y1 - y0).max(1e-9) * (h - 2.0 * m);
    let mut s = format!(
        "<svg xmlns='http://www.w3.org/2000/svg' width='{w}' height='{h}' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n"
    );
    s += &format!(
        "<rect x='{m}' y='{m}' width='{}' height='{}' fill='none' stroke='black'/>\n",
        w - 2.0 * m,
        h - 2.0 * m
    );
    for e in (x0 as i32)..=(x1 as i32) {
        let x = px(10f64.powi(e));
        s += &format!(
            "<text x='{x}' y='{}' text-anchor='middle'>1e{e} ms</text>\n",
            h - m + 16.0
        );
    }
    for e in (y0 as i32)..=(y1 as i32) {
        let y = py(10f64.powi(e));
        s += &format!(
            "<text x='{}' y='{y}' text-anchor='end'>1e{e}</text>\n",
            m - 4.0
        );
    }
    s += &format!(
        "<text x='{}' y='{}' text-anchor='middle'>median solver CPU time ({problem})</text>\n",
        w / 2.0,
        h - 12.0
    );
    s += &format!(
        "<text x='{}' y='20' text-anchor='middle'>{error}</text>\n",
        w / 2.0
    );
    let colours = [
        "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
    ];
    let mut names: Vec<&str> = Vec::new();
    for r in rows {
        if !names.contains(&r.solver) {
            names.push(r.solver);
        }
    }
    for (i, name) in names.iter().enumerate() {
        let pts: Vec<String> = rows
            .iter()
            .filter(|r| r.solver == *name && r.err.is_finite() && r.err > 0.0)
            .map(|r| format!("{:.1},{:.1}", px(r.ms), py(r.err)))
            .collect();
        let c = colours[i % colours.len()];
        s += &format!(
            "<polyline points='{}' fill='none' stroke='{c}' stroke-width='2'/>\n",
            pts.join(" ")
        );
        for p in &pts {
            let (x, y) = p.split_once(',').unwrap_or(("0", "0"));
            s += &format!("<circle cx='{x}' cy='{y}' r='3' fill='{c}'/>\n");
        }
        s += &format!(
            "<text x='{}' y='{}' fill='{c}'>{name}</text>\n",
            w - m - 280.0,
            m + 16.0 + 16.0 * i as f64
        );
    }
    s + "</svg>\n"
}
