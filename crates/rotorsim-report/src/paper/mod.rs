//! `rotorsim paper`: the seven cases of the founding paper, plotted in its figure layout, and a
//! report that sets rotorsim's numbers beside the paper's.

mod claims;
mod linear;
mod plots;
mod report;
mod runs;

use rotorsim::case::{
    paper_case, CaseError, FrictionLawName, StatorSection, PAPER_CASES, SCALED_VARIANTS,
};
use rotorsim::output::OutputError;
use runs::{Job, RunOutput};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// What can stop the paper report.
#[derive(Debug, thiserror::Error)]
pub enum PaperError {
    /// A built-in case failed validation (a bug, or a bad `end_time_s`).
    #[error(transparent)]
    Case(#[from] CaseError),
    /// Writing run outputs failed.
    #[error(transparent)]
    Output(#[from] OutputError),
    /// Drawing a plot failed.
    #[error(transparent)]
    Plot(#[from] crate::charts::PlotError),
    /// SIGINT or SIGTERM: the runs stopped early (their directories hold valid partial
    /// results marked `interrupted`) and no report was written.
    #[error("interrupted")]
    Interrupted,
    /// Another I/O failure.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
}

/// Options of the paper run.
#[derive(Debug, Clone)]
pub struct PaperOptions {
    /// Report directory (default `out/paper`).
    pub out_dir: PathBuf,
    /// Simulated time of every run (default: the cases' own 20 s); shorter for tests.
    pub end_time_s: Option<f64>,
    /// Factor by which the convergence reruns tighten rtol (default 100).
    pub tighten: f64,
    /// Stop the runs when this becomes true ([`PaperError::Interrupted`]).
    pub interrupt: Option<&'static std::sync::atomic::AtomicBool>,
}

impl Default for PaperOptions {
    fn default() -> Self {
        Self {
            out_dir: PathBuf::from("out/paper"),
            end_time_s: None,
            tighten: 100.0,
            interrupt: None,
        }
    }
}

/// What the paper run produced.
#[derive(Debug, Clone)]
pub struct PaperSummary {
    /// `report.md`.
    pub markdown: PathBuf,
    /// `report.html` (self-contained).
    pub html: PathBuf,
    /// Every PNG written (SVG beside each).
    pub figures: Vec<PathBuf>,
}

fn job(
    name: &str,
    key: &str,
    opts: &PaperOptions,
    record: bool,
    rtol_factor: f64,
) -> Result<Job, PaperError> {
    let mut file = paper_case(name).ok_or_else(|| CaseError::Invalid {
        file: "built-in cases".into(),
        field: "name".into(),
        value: name.into(),
        allowed: "a built-in case".into(),
    })?;
    if let Some(t) = opts.end_time_s {
        file.solver.end_time_s = t;
    }
    file.solver.rtol /= rtol_factor;
    Ok(Job {
        key: key.into(),
        file,
        record,
    })
}

/// End of the raised-stop friction runs (s): past the reversal of fig9's sliding (5.2 s).
pub(crate) const RAISED_END_S: f64 = 5.3;

/// The rub cases under each friction law; keys `<case>.<law>` and `<case>.<law>.raised`.
fn friction_law_jobs(opts: &PaperOptions) -> Result<Vec<Job>, PaperError> {
    let mut jobs = Vec::new();
    for name in ["fig9-torsion-stiff-rub", "fig11-cross-coupled-rub"] {
        for (law, label) in [
            (FrictionLawName::Paper, "paper"),
            (FrictionLawName::Sliding, "sliding"),
        ] {
            for raised in [false, true] {
                let key = format!("{name}.{label}{}", if raised { ".raised" } else { "" });
                let mut j = job(name, &key, opts, false, 1.0)?;
                if let Some(st) = j.file.stator.as_mut() {
                    st.friction_law = law;
                }
                if raised {
                    j.file.stop.dry_whip_contact_s = 100.0;
                    j.file.stop.runaway_clearance_multiple = 1000.0;
                    j.file.solver.end_time_s = j.file.solver.end_time_s.min(RAISED_END_S);
                }
                jobs.push(j);
            }
        }
    }
    Ok(jobs)
}

/// Runs everything, draws the figures and writes `report.md` and `report.html`.
pub fn run_paper(opts: &PaperOptions) -> Result<PaperSummary, PaperError> {
    let out = &opts.out_dir;
    std::fs::create_dir_all(out).map_err(|e| PaperError::Io {
        path: out.display().to_string(),
        source: e,
    })?;
    // Phase 1: the seven cases, and each at the tighter tolerance.
    let mut jobs = Vec::new();
    for (name, _) in PAPER_CASES {
        jobs.push(job(name, name, opts, true, 1.0)?);
        jobs.push(job(
            name,
            &format!("{name}-tight"),
            opts,
            false,
            opts.tighten,
        )?);
    }
    let interrupted = || {
        opts.interrupt
            .is_some_and(|f| f.load(std::sync::atomic::Ordering::Relaxed))
    };
    let mut runs: HashMap<String, RunOutput> = runs::run_all(&jobs, out, opts.interrupt)?
        .into_iter()
        .map(|r| (r.key.clone(), r))
        .collect();
    if interrupted() {
        return Err(PaperError::Interrupted);
    }
    // Phase 2: the rub cases with the clearance in the paper's ratio to rotorsim's no-rub peak.
    let mut jobs = Vec::new();
    for v in SCALED_VARIANTS {
        let (rub, scaled) = (v.rub, v.clearance_m(runs[v.no_rub].summary.r_max_m));
        for (suffix, factor, record) in [
            ("-scaled", 1.0, true),
            ("-scaled-tight", opts.tighten, false),
        ] {
            let mut j = job(rub, &format!("{rub}{suffix}"), opts, record, factor)?;
            let stator = j.file.stator.get_or_insert_with(StatorSection::default);
            stator.clearance_m = scaled;
            jobs.push(j);
        }
    }
    runs.extend(
        runs::run_all(&jobs, out, opts.interrupt)?
            .into_iter()
            .map(|r| (r.key.clone(), r)),
    );
    if interrupted() {
        return Err(PaperError::Interrupted);
    }
    // Phase 3: the rub cases under both friction laws, with the paper's stop rules and with
    // the dry-whip and runaway rules raised past the reversal of the sliding (not recorded).
    let friction_runs = runs::run_all(&friction_law_jobs(opts)?, out, opts.interrupt)?;
    if interrupted() {
        return Err(PaperError::Interrupted);
    }
    // Figures, case by case (in parallel: each writes its own directory).
    let figure_of = |name: &str| {
        name.split('-').next().map_or(String::new(), |f| {
            format!("Fig. {}", f.trim_start_matches("fig"))
        })
    };
    let recorded: Vec<&RunOutput> = {
        let mut keys: Vec<&String> = runs.keys().filter(|k| !k.ends_with("-tight")).collect();
        keys.sort_by_key(|k| order_key(k));
        keys.into_iter().map(|k| &runs[k]).collect()
    };
    use rayon::prelude::*;
    let per_case: Vec<(String, plots::Figures)> = recorded
        .par_iter()
        .map(|r| plots::case_figures(r, &figure_of(&r.key), out).map(|f| (r.key.clone(), f)))
        .collect::<Result<_, _>>()?;
    let drive = plots::drive_figures(
        &runs["fig8-torsion-stiff"],
        &runs["fig9-torsion-stiff-rub"],
        out,
    )?;
    let blocks = report::build(&runs, &friction_runs, &drive, &per_case, opts);
    linear::write_json(&runs, out)?;
    let markdown = out.join("report.md");
    let html = out.join("report.html");
    let write = |p: &Path, text: &str| {
        rotorsim::output::write_atomic(p, text.as_bytes()).map_err(PaperError::from)
    };
    write(&markdown, &crate::doc::to_markdown(&blocks))?;
    write(
        &html,
        &crate::doc::to_html(&blocks, "rotorsim and the paper's figures 4-11", out),
    )?;
    let mut figures: Vec<PathBuf> = drive.iter().map(|f| out.join(&f.0)).collect();
    for (_, figs) in &per_case {
        figures.extend(figs.iter().map(|f| out.join(&f.0)));
    }
    Ok(PaperSummary {
        markdown,
        html,
        figures,
    })
}

/// Sorts fig5 .. fig11 numerically, scaled variants after their case.
fn order_key(key: &str) -> (u32, bool) {
    let n = key
        .trim_start_matches("fig")
        .split('-')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(99);
    (n, key.ends_with("-scaled"))
}
