//! `rotorsim demo sommerfeld`: the Sommerfeld effect on the paper's rotor with a large
//! unbalance. The same rotor is run up from 1400 rpm (on its steady orbit) by an ideal
//! drive (the inverse-dynamics ramp, which passes the critical speed whatever the drag), by a
//! weak DC-like motor (captured below the critical speed, where its torque equals the whirl's
//! drag c Omega |A|^2) and by a stronger one (which passes and jumps in speed); the runs are
//! written side by side and overlaid (speed and amplitude against time).

use anyhow::Context;
use rotorsim::case::{paper_case, Case, CaseFile, DriveProfile, InitialOrbitName};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Arguments of `demo sommerfeld`.
#[derive(clap::Args)]
pub(crate) struct DemoArgs {
    /// Output directory (default out/demo-sommerfeld).
    #[arg(short = 'o', long)]
    pub(crate) out: Option<PathBuf>,
}

/// The paper's lateral-torsional rotor, no stator, unbalance m_u e = 7.5e-3 kg m (75 times
/// Table 1's), from 1400 rpm on its steady orbit, 12 s.
fn base(name: &str) -> Option<CaseFile> {
    let mut f = paper_case("fig8-torsion-stiff")?;
    f.name = name.into();
    f.stator = None;
    f.rotor.unbalance_mass_kg = 0.05;
    f.solver.end_time_s = 12.0;
    f.drive.initial_speed_rpm = 1400.0;
    f.drive.initial_orbit = InitialOrbitName::Steady;
    Some(f)
}

/// The three runs: an ideal ramp to the motors' no-load speed, a weak and a strong motor.
fn cases() -> Option<Vec<CaseFile>> {
    let no_load_rpm = 300.0 * 30.0 / std::f64::consts::PI;
    let mut ideal = base("ideal-ramp")?;
    ideal.drive.target_speed_rpm = no_load_rpm;
    ideal.drive.ramp_time_s = 12.0;
    let motor = |name: &str, stall_nm: f64| {
        base(name).map(|mut f| {
            f.drive.profile = DriveProfile::LinearTorqueSpeed;
            f.drive.stall_torque_nm = Some(stall_nm);
            f.drive.no_load_speed_rpm = Some(no_load_rpm);
            f
        })
    };
    Some(vec![
        ideal,
        motor("motor-4-nm-captured", 4.0)?,
        motor("motor-20-nm-passes", 20.0)?,
    ])
}

fn run_one(file: &CaseFile, dir: &Path) -> anyhow::Result<rotorsim::simulate::Summary> {
    let case = Case::from_file(file, "demo sommerfeld").context("the demo's case")?;
    rotorsim::output::prepare_dir(dir, &case.name, true)?;
    let mut sink = rotorsim::output::FileSink::create(dir)?;
    let result = rotorsim::simulate::run(&case, &mut sink, Default::default())
        .with_context(|| format!("writing {}", dir.display()))?;
    let toml = toml::to_string(&case.file).context("serialising the case")?;
    sink.finish(&result.summary, &toml)?;
    Ok(result.summary)
}

/// Runs the demo and overlays the runs.
pub(crate) fn sommerfeld(args: DemoArgs) -> anyhow::Result<ExitCode> {
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from("out").join("demo-sommerfeld"));
    let files = cases().context("the paper's fig8 case is built in")?;
    let mut dirs = Vec::new();
    for f in &files {
        let dir = out.join(&f.name);
        let s = run_one(f, &dir)?;
        outln!(
            "{:<22} {}: final speed {:.0} rpm, R_max {:.3e} m at {:.0} rpm",
            f.name,
            s.outcome,
            s.final_speed_rpm,
            s.r_max_m,
            s.speed_at_r_max_rpm
        );
        dirs.push(dir);
    }
    let runs = dirs
        .iter()
        .map(|d| rotorsim_report::plot::RunFolder::load(d))
        .collect::<Result<Vec<_>, _>>()?;
    let plots = out.join("overlay");
    let outcome = rotorsim_report::plot::plot_runs(&runs, &plots)?;
    outln!(
        "critical speed {:.0} rpm; the weak motor stays below it, feeding the whirl (Sommerfeld); \
         {} figures in {}",
        files
            .first()
            .and_then(|f| Case::from_file(f, "demo").ok())
            .map_or(f64::NAN, |c| c.eom.params.lateral_natural_frequency_rad_s()
                * 30.0
                / std::f64::consts::PI),
        outcome.written.len(),
        plots.display()
    );
    Ok(ExitCode::SUCCESS)
}
