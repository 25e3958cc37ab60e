//! `campbell`, `unbalance-response` and `critical-speeds`: linear analyses of finite-element
//! rotors and of the paper's 4-DOF rotor linearised about steady rotation.

use crate::args::{analysis_dir, bad_input, CaseArgs};
use rotorsim::case::CaseError;
use rotorsim::linear::{self, AnyLinearRotor};
use rotorsim_report::linear_files::label;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub(crate) struct CampbellArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// Lowest speed (rpm).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub(crate) from_rpm: f64,
    /// Highest speed (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) to_rpm: f64,
    /// Speed intervals from --from-rpm to --to-rpm, 1 to 100 000 (N + 1 speeds, both ends
    /// included).
    #[arg(long, default_value_t = 50, allow_negative_numbers = true)]
    pub(crate) steps: i64,
    /// Modes to track (the lowest at the first speed; default 8, or every mode of a rotor with fewer
    /// DOFs, as the 4-DOF rotor's 4).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) modes: Option<i64>,
    /// Solve every mode densely at each speed (default: densely up to 100 DOFs, otherwise
    /// the lowest 2 x --modes modes by shift-invert Arnoldi, full order).
    #[arg(long, conflicts_with = "modal_basis")]
    pub(crate) all_modes: bool,
    /// Reduce the rotor to its N lowest undamped modes at rest first (faster, approximate;
    /// docs/linear-speed.md gives its accuracy).
    #[arg(long, value_name = "N")]
    pub(crate) modal_basis: Option<i64>,
    /// Take the least stable real part and the onset over the tracked spectrum only
    /// (default: over every mode of the full model, by a dense eigenvalue solve per speed).
    #[arg(long)]
    pub(crate) stability_over_spectrum: bool,
}

#[derive(clap::Args)]
pub(crate) struct UnbalanceArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// Lowest speed (rpm).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub(crate) from_rpm: f64,
    /// Highest speed (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) to_rpm: f64,
    /// Speed intervals from --from-rpm to --to-rpm, 2 to 1 000 000 (N + 1 speeds, both ends;
    /// the speed 0 is left out, where the unbalance force vanishes).
    #[arg(long, default_value_t = 400, allow_negative_numbers = true)]
    pub(crate) steps: i64,
    /// Operating speed range A..B (rpm), for the separation margins.
    #[arg(long)]
    pub(crate) operating_rpm: Option<String>,
    /// Nodes to report (default: the disks' nodes; the 4-DOF rotor has the one station 0).
    #[arg(long, value_delimiter = ',')]
    pub(crate) nodes: Vec<usize>,
}

#[derive(clap::Args)]
pub(crate) struct CriticalArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// Critical speeds per stiffness.
    #[arg(long, default_value_t = 4, allow_negative_numbers = true)]
    pub(crate) count: i64,
}

/// The case as a linear rotor and its name, or the message of a bad case.
fn load(args: &CaseArgs) -> Result<(AnyLinearRotor, String), CaseError> {
    let (file, source) = crate::load_any_file(args)?;
    AnyLinearRotor::of_file(&file, &source)
}

fn out_dir(args: &CaseArgs, name: &str, analysis: &str) -> anyhow::Result<PathBuf> {
    analysis_dir(args.out.as_deref(), name, analysis)
}

fn bad(msg: impl std::fmt::Display) -> anyhow::Result<ExitCode> {
    Ok(bad_input(msg))
}

pub(crate) fn campbell(args: CampbellArgs) -> anyhow::Result<ExitCode> {
    let request = linear::CampbellRequest {
        from_rpm: args.from_rpm,
        to_rpm: args.to_rpm,
        steps: args.steps,
        modes: args.modes,
        all_modes: args.all_modes,
        modal_basis: args.modal_basis,
        stability_over_spectrum: args.stability_over_spectrum,
    };
    // The speed range first, so that a bad flag is named before the case is read.
    if let Err(e) = request.options(usize::MAX) {
        if ["from_rpm", "to_rpm", "steps"].contains(&e.option.as_str()) {
            return bad(e.as_flag());
        }
    }
    let (loaded, name) = match load(&args.case) {
        Ok(l) => l,
        Err(e) => return bad(e),
    };
    let opts = match request.options(loaded.rotor().dofs()) {
        Ok(o) => o,
        Err(e) => return bad(e.as_flag()),
    };
    let t0 = std::time::Instant::now();
    let res = linear::campbell(loaded.rotor(), &opts)?;
    let wall = t0.elapsed().as_secs_f64();
    let dir = out_dir(&args.case, &name, "campbell")?;
    rotorsim_report::linear_files::CampbellStudy {
        case: name.clone(),
        dofs: loaded.rotor().dofs(),
        from_rpm: args.from_rpm,
        to_rpm: args.to_rpm,
        steps: opts.speeds_rad_s.len() - 1,
        campbell: res.clone(),
        wall_time_s: wall,
    }
    .write(&dir)?;
    outln!(
        "case      {name} ({} DOFs), {} to {} rpm in {} steps, {wall:.3} s",
        loaded.rotor().dofs(),
        args.from_rpm,
        args.to_rpm,
        args.steps
    );
    outln!(
        "modes     {}",
        match res.spectrum {
            linear::Spectrum::Lowest(n) =>
                format!("the lowest {n} at each speed (shift-invert Arnoldi, full order)"),
            linear::Spectrum::ModalBasis(n) =>
                format!("all of the model reduced to its {n} lowest undamped modes at rest"),
            _ => "all, dense".into(),
        }
    );
    let count = |b: linear::StabilityBasis| res.stability_basis.iter().filter(|&&x| x == b).count();
    outln!(
        "stability {}",
        match res.stability_over_every_mode {
            true => format!(
                "every mode of the full model: solved at {} speeds, proved stable at {} (K and C symmetric semi-definite: no mode can grow)",
                count(linear::StabilityBasis::EveryModeSolved),
                count(linear::StabilityBasis::Dissipative)
            ),
            false => "over the tracked spectrum only (--stability-over-spectrum)".into(),
        }
    );
    for c in &res.critical_speeds {
        outln!(
            "critical  {:10.2} rpm  {}X  track {}  {} {}  log dec {}",
            c.speed_rpm,
            c.harmonic,
            c.track,
            label(c.whirl),
            label(c.kind),
            c.log_decrement.map_or("-".into(), |v| format!("{v:.4}"))
        );
    }
    match res.onset_of_instability_rpm {
        Some(r) => outln!("onset of instability {r:.4} rpm"),
        None if res.unstable_at_first_speed => outln!("unstable from {} rpm", args.from_rpm),
        None => outln!("stable up to {} rpm", args.to_rpm),
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

fn parse_range(s: &str) -> Option<(f64, f64)> {
    let (a, b) = s.split_once("..")?;
    let (a, b): (f64, f64) = (a.trim().parse().ok()?, b.trim().parse().ok()?);
    (a.is_finite() && b.is_finite() && 0.0 < a && a <= b).then_some((a, b))
}

pub(crate) fn unbalance_response(args: UnbalanceArgs) -> anyhow::Result<ExitCode> {
    let operating = match &args.operating_rpm {
        Some(s) => match parse_range(s) {
            Some(r) => Some(r),
            None => {
                return bad(format!(
                    "--operating-rpm = {s}: must be A..B with 0 < A <= B (rpm)"
                ))
            }
        },
        None => None,
    };
    let request = linear::UnbalanceRequest {
        from_rpm: args.from_rpm,
        to_rpm: args.to_rpm,
        steps: args.steps,
        operating_rpm: operating,
        nodes: args.nodes.clone(),
    };
    let (loaded, name) = match load(&args.case) {
        Ok(l) => l,
        Err(e) => return bad(e),
    };
    let opts = match request.options(&loaded) {
        Ok(o) => o,
        Err(e) => return bad(e.as_flag()),
    };
    let steps = opts.speeds_rad_s.len();
    let rotor = loaded.rotor();
    let res = linear::unbalance_response(rotor, &opts)?;
    let dir = out_dir(&args.case, &name, "unbalance")?;
    rotorsim_report::linear_files::UnbalanceStudy {
        case: name.clone(),
        operating_rpm: operating,
        response: res.clone(),
        positions_m: rotor.station_positions_m(),
    }
    .write(&dir)?;
    outln!(
        "case      {name}, {} to {} rpm, {steps} speeds",
        res.speeds_rpm[0],
        args.to_rpm
    );
    for p in &res.probes {
        for pk in &p.peaks {
            if pk.beyond_onset {
                outln!(
                    "node {:3}  peak {:10.2} rpm  {:.4e} m  beyond the onset of instability: no AF or margin (the rotor is unstable there)",
                    p.station,
                    pk.speed_rpm,
                    pk.amplitude_m,
                );
                continue;
            }
            outln!(
                "node {:3}  peak {:10.2} rpm  {:.4e} m  AF {}  margin {} (required {})",
                p.station,
                pk.speed_rpm,
                pk.amplitude_m,
                pk.amplification_factor
                    .map_or("-".into(), |v| format!("{v:.2}")),
                pk.separation_margin_percent
                    .map_or("-".into(), |v| format!("{v:.1} %")),
                pk.required_margin_percent
                    .map_or("-".into(), |v| format!("{v:.1} %")),
            );
        }
    }
    match (&res.stability, res.onset_of_instability_rpm) {
        (Some(s), _) if s.unstable_at_first_speed => {
            outln!("stability unstable from the first speed on (every mode checked)")
        }
        (Some(_), Some(r)) => {
            outln!("stability onset of instability {r:.2} rpm (every mode checked)")
        }
        (Some(_), None) => outln!("stability stable over the range (every mode checked)"),
        (None, _) => {}
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn critical_speeds(args: CriticalArgs) -> anyhow::Result<ExitCode> {
    let (loaded, name) = match load(&args.case) {
        Ok(l) => l,
        Err(e) => return bad(e),
    };
    let AnyLinearRotor::FiniteElement(rotor) = loaded else {
        return bad(format!("{name}: the critical speed map needs a finite-element rotor (its bearings are swept); the 4-DOF rotor's critical speed is in `rotorsim campbell`"));
    };
    let count = match crate::args::count_flag("--count", args.count, 1, 1000) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    let opts = linear::MapOptions {
        count,
        ..linear::MapOptions::default()
    };
    let map = linear::critical_speed_map(&rotor, &opts)?;
    let dir = out_dir(&args.case, &name, "critical-speeds")?;
    rotorsim_report::linear_files::CriticalSpeedStudy {
        case: name.clone(),
        map: map.clone(),
        bearings: rotor.description().bearings.clone(),
    }
    .write(&dir)?;
    outln!(
        "case      {name}: {} stiffnesses from {:.0e} to {:.0e} N/m",
        map.stiffnesses_n_per_m.len(),
        map.stiffnesses_n_per_m[0],
        map.stiffnesses_n_per_m.last().copied().unwrap_or(0.0)
    );
    for (i, p) in map.at_bearing_stiffness.iter().enumerate() {
        outln!(
            "critical  {i}  {:10.2} rpm  {} (undamped, at the bearings' direct stiffness)",
            p.speed_rpm,
            label(p.whirl)
        );
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}
