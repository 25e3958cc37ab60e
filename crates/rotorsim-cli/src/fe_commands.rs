//! `modes` and `static`: linear analyses of finite-element rotors.

use crate::args::{analysis_dir, bad_input};
use rotorsim::case::{self, CaseError, FeCase};
use rotorsim::fe::{self, FeRotor};
use rotorsim::units::rpm_to_rad_s;
use rotorsim_report::linear_files::{FeModesStudy, LinearModesStudy, ModeRow, TABLE_HEADER};
use std::path::Path;
use std::process::ExitCode;

#[derive(clap::Args)]
pub(crate) struct ModesArgs {
    #[command(flatten)]
    pub(crate) case: crate::args::CaseArgs,
    /// Rotor speed (rpm).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub(crate) speed_rpm: f64,
    /// Modes to plot (the lowest).
    #[arg(long, default_value_t = 6, allow_negative_numbers = true)]
    pub(crate) plot_modes: i64,
}

/// Loads and validates a finite-element case.
pub(crate) fn load_fe(path: &Path, sets: &[String]) -> Result<FeCase, CaseError> {
    let source = path.display().to_string();
    let text = case::read_case_text(path)?;
    let file = case::parse_finite_element_case_text(&text, &source)?;
    let file = case::apply_fe_overrides(&file, sets, &source)?;
    FeCase::from_file(&file, &source)
}

pub(crate) fn modes(args: ModesArgs) -> anyhow::Result<ExitCode> {
    if !(args.speed_rpm.is_finite() && args.speed_rpm >= 0.0) {
        return Ok(bad_input(format!(
            "--speed-rpm = {}: must be a finite speed >= 0 (rpm)",
            args.speed_rpm
        )));
    }
    let plot_modes = match crate::args::count_flag("--plot-modes", args.plot_modes, 0, 1000) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    let (file, source) = match crate::load_any_file(&args.case) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let case = match &file {
        case::AnyCaseFile::FiniteElement(f) => match FeCase::from_file(f, &source) {
            Ok(c) => c,
            Err(e) => return Ok(bad_input(e)),
        },
        case::AnyCaseFile::FourDof(_) => return four_dof_modes(&args, &file, &source),
    };
    let rotor = FeRotor::new(case.rotor.clone());
    let res = fe::modes(&rotor, rpm_to_rad_s(args.speed_rpm))?;
    let dir = analysis_dir(args.case.out.as_deref(), &case.name, "modes")?;
    let study = FeModesStudy {
        case: case.name.clone(),
        speed_rpm: args.speed_rpm,
        dofs: rotor.dofs(),
        nodes: rotor.nodes(),
        result: res,
    };
    study.write(&dir, plot_modes)?;
    let res = &study.result;
    outln!(
        "case      {} at {} rpm ({} DOFs)",
        case.name,
        args.speed_rpm,
        rotor.dofs()
    );
    outln!("{TABLE_HEADER}");
    for (k, m) in res.modes.iter().take(20).enumerate() {
        outln!("{}", ModeRow::of_fe(m).table_line(k));
    }
    if res.modes.len() > 20 {
        outln!("    ... {} modes in all", res.modes.len());
    }
    outln!("rigid-body modes: {}", res.rigid_body_modes.len());
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

/// `modes` of the paper's 4-DOF rotor: its linearised modes at the speed (no node shapes: it
/// has one station), modes.json and modes.csv with the finite-element columns.
fn four_dof_modes(
    args: &ModesArgs,
    file: &case::AnyCaseFile,
    source: &str,
) -> anyhow::Result<ExitCode> {
    let (rotor, name) = match rotorsim::linear::AnyLinearRotor::of_file(file, source) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(e)),
    };
    let study = LinearModesStudy::compute(&rotor, &name, args.speed_rpm)?;
    let dir = analysis_dir(args.case.out.as_deref(), &name, "modes")?;
    study.write(&dir)?;
    outln!(
        "case      {name} at {} rpm ({} DOFs, the 4-DOF rotor linearised about steady rotation)",
        args.speed_rpm,
        study.dofs
    );
    outln!("{TABLE_HEADER}");
    for (k, m) in study.modes.iter().enumerate() {
        outln!("{}", ModeRow::of_linear(m).table_line(k));
    }
    outln!(
        "rigid-body modes: {} (the free rotation)",
        study.rigid_body.len()
    );
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn static_deflection(args: crate::args::CaseArgs) -> anyhow::Result<ExitCode> {
    let (file, source) = match crate::load_any_file(&args) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let case = match &file {
        case::AnyCaseFile::FiniteElement(f) => match FeCase::from_file(f, &source) {
            Ok(c) => c,
            Err(e) => return Ok(bad_input(e)),
        },
        case::AnyCaseFile::FourDof(_) => return four_dof_static(&args, &file, &source),
    };
    let rotor = FeRotor::new(case.rotor.clone());
    let res = match fe::static_deflection(&rotor) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(format!("{}: {e}", case.source))),
    };
    let dir = analysis_dir(args.out.as_deref(), &case.name, "static")?;
    rotorsim_report::linear_files::StaticStudy {
        case: case.name.clone(),
        result: res.clone(),
    }
    .write(&dir)?;
    let (i, ymin) = res.y_m.iter().enumerate().fold(
        (0, 0.0),
        |acc, (i, &y)| if y < acc.1 { (i, y) } else { acc },
    );
    outln!("case      {} (weight {:.3} N)", case.name, res.weight_n);
    outln!(
        "largest sag {:.4e} m at node {i} ({:.4} m)",
        -ymin,
        res.position_m[i]
    );
    for r in &res.reactions {
        outln!(
            "bearing {} at node {}: Fx {:.4} N, Fy {:.4} N",
            r.bearing,
            r.node,
            r.fx_n,
            r.fy_n
        );
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

/// `static` of the paper's 4-DOF rotor: the sag (M + m_u) g / k of its linearised model, carried
/// by the shaft stiffness (it has no bearings).
fn four_dof_static(
    args: &crate::args::CaseArgs,
    file: &case::AnyCaseFile,
    source: &str,
) -> anyhow::Result<ExitCode> {
    let (rotor, name) = match rotorsim::linear::AnyLinearRotor::of_file(file, source) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(e)),
    };
    let res = match rotorsim::linear::static_sag(rotor.rotor()) {
        Ok(r) => r,
        Err(e) => return Ok(bad_input(format!("{source}: {e}"))),
    };
    let dir = analysis_dir(args.out.as_deref(), &name, "static")?;
    rotorsim_report::linear_files::StaticStudy {
        case: name.clone(),
        result: res.clone(),
    }
    .write(&dir)?;
    outln!(
        "case      {name} (weight {:.3} N, the 4-DOF rotor linearised)",
        res.weight_n
    );
    outln!(
        "sag       {:.4e} m at the disk, carried by the shaft stiffness (no bearings)",
        -res.y_m.first().copied().unwrap_or(0.0)
    );
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}

#[derive(clap::Args)]
pub(crate) struct BearingArgs {
    #[command(flatten)]
    pub(crate) case: crate::args::CaseArgs,
    /// The node of the fluid-film bearing (its `[[bearing]]` with `[bearing.fluid_film]`).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) node: i64,
    /// Speeds (rpm), each > 0: repeat the flag, or give a comma-separated list.
    #[arg(
        long = "speed-rpm",
        required = true,
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub(crate) speeds_rpm: Vec<f64>,
}

/// `bearing`: a fluid-film bearing's equilibrium and coefficients at the speeds asked for.
pub(crate) fn bearing(args: BearingArgs) -> anyhow::Result<ExitCode> {
    let (file, source) = match crate::load_any_file(&args.case) {
        Ok(c) => c,
        Err(e) => return Ok(bad_input(e)),
    };
    let case = match &file {
        case::AnyCaseFile::FiniteElement(f) => match FeCase::from_file(f, &source) {
            Ok(c) => c,
            Err(e) => return Ok(bad_input(e)),
        },
        case::AnyCaseFile::FourDof(_) => {
            return Ok(bad_input(format!(
                "{source}: `bearing` takes a finite-element case with a [bearing.fluid_film]; the 4-DOF rotor's film is Tam's linear cross-coupling"
            )))
        }
    };
    let index = match rotorsim::linear::fluid_film_request(&case.rotor, args.node, &args.speeds_rpm)
    {
        Ok(i) => i,
        Err(e) => return Ok(bad_input(format!("{source}: {}", e.as_flag()))),
    };
    let Some(study) = rotorsim_report::linear_files::BearingStudy::compute(
        &case.name,
        &case.rotor,
        index,
        &args.speeds_rpm,
    ) else {
        return Ok(bad_input(format!(
            "--node = {}: not a fluid film",
            args.node
        )));
    };
    let dir = analysis_dir(args.case.out.as_deref(), &case.name, "bearing")?;
    study.write(&dir)?;
    outln!(
        "case      {} bearing {index} at node {} (load {:.4} N in -y)",
        case.name,
        study.node,
        study.points.first().map_or(0.0, |p| p.load_n)
    );
    outln!("      rpm  Sommerfeld  eccentricity  attitude deg  min film um      kxx N/m      kxy N/m      kyx N/m      kyy N/m   cxx N s/m   cxy N s/m   cyy N s/m");
    for p in &study.points {
        outln!(
            "{:9.1}  {:10.4}  {:12.6}  {:12.3}  {:11.3}  {:11.4e}  {:11.4e}  {:11.4e}  {:11.4e}  {:10.4e}  {:10.4e}  {:10.4e}{}",
            p.speed_rpm,
            p.sommerfeld_number,
            p.eccentricity_ratio,
            p.attitude_angle_rad.to_degrees(),
            1e6 * p.min_film_m,
            p.k_n_per_m.xx,
            p.k_n_per_m.xy,
            p.k_n_per_m.yx,
            p.k_n_per_m.yy,
            p.c_n_s_per_m.xx,
            p.c_n_s_per_m.xy,
            p.c_n_s_per_m.yy,
            if p.lifted { "" } else { "  (below lift-off: at lift-off)" }
        );
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}
