//! `campbell`, `unbalance-response` and `critical-speeds`: linear analyses of finite-element
//! rotors and of the paper's 4-DOF rotor linearised about steady rotation.

use crate::args::{analysis_dir, bad_input, write_atomic, CaseArgs};
use crate::fe_commands::load_fe;
use crate::load_case;
use rotorsim::case::CaseError;
use rotorsim::fe::FeRotor;
use rotorsim::linear::{self, Campbell, LinearRotor, PaperLinear};
use rotorsim::units::{rad_s_to_rpm, rpm_to_rad_s};
use rotorsim_report::{render_line_chart, LineChart, Series};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub(crate) struct CampbellArgs {
    #[command(flatten)]
    pub(crate) case: CaseArgs,
    /// Highest speed (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) to_rpm: f64,
    /// Speed intervals from 0 to --to-rpm, 1 to 100 000 (N + 1 speeds, both ends included).
    #[arg(long, default_value_t = 50, allow_negative_numbers = true)]
    pub(crate) steps: i64,
    /// Modes to track (the lowest at 0 rpm; default 8, or every mode of a rotor with fewer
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
    /// Highest speed (rpm).
    #[arg(long, allow_negative_numbers = true)]
    pub(crate) to_rpm: f64,
    /// Speed intervals from 0 to --to-rpm, 2 to 1 000 000 (N speeds: the speed 0 is left out,
    /// where the unbalance force vanishes).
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

enum Loaded {
    Fe(FeRotor),
    Paper(PaperLinear),
}

impl Loaded {
    fn rotor(&self) -> &dyn LinearRotor {
        match self {
            Self::Fe(r) => r,
            Self::Paper(p) => p,
        }
    }
}

/// The case as a linear rotor and its name, or the message of a bad case.
fn load(args: &CaseArgs) -> Result<(Loaded, String), CaseError> {
    if let Some(path) = args.finite_element_file() {
        let c = load_fe(path, &args.sets)?;
        return Ok((Loaded::Fe(FeRotor::new(c.rotor)), c.name));
    }
    let c = load_case(args)?;
    Ok((Loaded::Paper(PaperLinear::new(&c.eom)), c.name))
}

fn out_dir(args: &CaseArgs, name: &str, analysis: &str) -> anyhow::Result<PathBuf> {
    analysis_dir(args.out.as_deref(), name, analysis)
}

fn bad(msg: impl std::fmt::Display) -> anyhow::Result<ExitCode> {
    Ok(bad_input(msg))
}

const COLORS: [(u8, u8, u8); 8] = [
    (31, 119, 180),
    (255, 127, 14),
    (44, 160, 44),
    (214, 39, 40),
    (148, 103, 189),
    (140, 86, 75),
    (227, 119, 194),
    (127, 127, 127),
];

fn label(v: impl std::fmt::Debug) -> String {
    format!("{v:?}").to_lowercase()
}

pub(crate) fn campbell(args: CampbellArgs) -> anyhow::Result<ExitCode> {
    if !(args.to_rpm.is_finite() && args.to_rpm > 0.0) {
        return bad(format!(
            "--to-rpm = {}: must be a finite speed > 0 (rpm)",
            args.to_rpm
        ));
    }
    if !(1..=100_000).contains(&args.steps) {
        return bad(format!("--steps = {}: must be 1 to 100000", args.steps));
    }
    let (loaded, name) = match load(&args.case) {
        Ok(l) => l,
        Err(e) => return bad(e),
    };
    let mut opts = linear::CampbellOptions::up_to(rpm_to_rad_s(args.to_rpm), args.steps as usize);
    let dofs = loaded.rotor().dofs();
    let modes = args.modes.unwrap_or(8.min(dofs as i64));
    opts.modes = match crate::args::count_flag("--modes", modes, 1, dofs) {
        Ok(n) => n,
        Err(code) => return Ok(code),
    };
    match args.modal_basis {
        Some(n) if n < 1 || n as usize > dofs => {
            return bad(format!(
                "--modal-basis = {n}: must be 1 to the rotor's {dofs} DOFs (modes of the basis)"
            ))
        }
        Some(n) => opts.spectrum = linear::Spectrum::ModalBasis(n as usize),
        None if args.all_modes => opts.spectrum = linear::Spectrum::All,
        None => {}
    }
    opts.stability_over_every_mode = !args.stability_over_spectrum;
    let t0 = std::time::Instant::now();
    let res = linear::campbell(loaded.rotor(), &opts)?;
    let wall = t0.elapsed().as_secs_f64();
    let dir = out_dir(&args.case, &name, "campbell")?;
    let json = serde_json::json!({
        "case": name,
        "dofs": loaded.rotor().dofs(),
        "to_rpm": args.to_rpm,
        "steps": args.steps,
        "campbell": res,
        "wall_time_s": wall,
        "version": rotorsim::VERSION,
    });
    write_atomic(
        &dir.join("campbell.json"),
        &serde_json::to_string_pretty(&json)?,
    )?;
    write_atomic(&dir.join("campbell.csv"), &campbell_csv(&res))?;
    plot_campbell(&dir, &name, &res)?;
    outln!(
        "case      {name} ({} DOFs), 0 to {} rpm in {} steps, {wall:.3} s",
        loaded.rotor().dofs(),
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
        None if res.unstable_at_first_speed => outln!("unstable from 0 rpm"),
        None => outln!("stable up to {} rpm", args.to_rpm),
    }
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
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

fn plot_campbell(dir: &Path, name: &str, res: &Campbell) -> anyhow::Result<()> {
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

fn parse_range(s: &str) -> Option<(f64, f64)> {
    let (a, b) = s.split_once("..")?;
    let (a, b): (f64, f64) = (a.trim().parse().ok()?, b.trim().parse().ok()?);
    (a.is_finite() && b.is_finite() && 0.0 < a && a <= b).then_some((a, b))
}

pub(crate) fn unbalance_response(args: UnbalanceArgs) -> anyhow::Result<ExitCode> {
    if !(args.to_rpm.is_finite() && args.to_rpm > 0.0) {
        return bad(format!(
            "--to-rpm = {}: must be a finite speed > 0 (rpm)",
            args.to_rpm
        ));
    }
    if !(2..=1_000_000).contains(&args.steps) {
        return bad(format!("--steps = {}: must be 2 to 1000000", args.steps));
    }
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
    let (loaded, name) = match load(&args.case) {
        Ok(l) => l,
        Err(e) => return bad(e),
    };
    let rotor = loaded.rotor();
    let stations = rotor.stations().len();
    let probes = if !args.nodes.is_empty() {
        args.nodes.clone()
    } else {
        match &loaded {
            Loaded::Fe(r) => {
                let mut n: Vec<usize> = r.description().disks.iter().map(|d| d.node).collect();
                n.dedup();
                n
            }
            Loaded::Paper(_) => vec![0],
        }
    };
    if let Some(&p) = probes.iter().find(|&&p| p >= stations) {
        return bad(format!(
            "--nodes: node {p} does not exist (the rotor has {stations})"
        ));
    }
    if rotor.unbalance_force(1.0).iter().all(|f| f.norm() == 0.0) {
        return bad(format!("{name}: no unbalance (give a disk's unbalance_kg_m, or the 4-DOF rotor's unbalance_mass_kg)"));
    }
    let steps = args.steps as usize;
    let to = rpm_to_rad_s(args.to_rpm);
    let opts = linear::UnbalanceOptions {
        speeds_rad_s: (1..=steps).map(|i| to * i as f64 / steps as f64).collect(),
        probes,
        operating_rad_s: operating.map(|(a, b)| (rpm_to_rad_s(a), rpm_to_rad_s(b))),
        stability_speeds: linear::STABILITY_SPEEDS,
    };
    let res = linear::unbalance_response(rotor, &opts)?;
    let dir = out_dir(&args.case, &name, "unbalance")?;
    let json = serde_json::json!({
        "case": name,
        "operating_rpm": operating,
        "response": res,
        "version": rotorsim::VERSION,
    });
    write_atomic(
        &dir.join("unbalance_response.json"),
        &serde_json::to_string_pretty(&json)?,
    )?;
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
    write_atomic(&dir.join("unbalance_response.csv"), &csv)?;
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
        format!("; onset of instability {r:.0} rpm marked, the response beyond it is not steady")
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
    let positions = rotor.station_positions_m();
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
    let Loaded::Fe(rotor) = loaded else {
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
    let json = serde_json::json!({ "case": name, "map": map, "version": rotorsim::VERSION });
    write_atomic(
        &dir.join("critical_speeds.json"),
        &serde_json::to_string_pretty(&json)?,
    )?;
    let mut csv = String::from("stiffness_n_per_m,index,speed_rpm,whirl\n");
    for (k, row) in map.stiffnesses_n_per_m.iter().zip(&map.critical_speeds) {
        for (i, p) in row.iter().enumerate() {
            csv.push_str(&format!("{k},{i},{},{}\n", p.speed_rpm, label(p.whirl)));
        }
    }
    write_atomic(&dir.join("critical_speeds.csv"), &csv)?;
    let mut series = Vec::new();
    for i in 0..opts.count {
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
    for (b, brg) in rotor.description().bearings.iter().enumerate() {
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
    outln!(
        "case      {name}: {} stiffnesses from {:.0e} to {:.0e} N/m",
        map.stiffnesses_n_per_m.len(),
        map.stiffnesses_n_per_m[0],
        map.stiffnesses_n_per_m.last().copied().unwrap_or(0.0)
    );
    outln!("results   {}", dir.display());
    Ok(ExitCode::SUCCESS)
}
