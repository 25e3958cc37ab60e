//! The paper's figure layout: Fig. 4 (drive), and for each case (a) Y(t), (b) the orbit with
//! the clearance circle, (c) psi(t) where the model has torsion.

use super::runs::RunOutput;
use super::PaperError;
use crate::charts::{render_line_chart, render_orbit_chart, LineChart, OrbitChart, Series};
use rotorsim::model::ModelKind;
use std::path::Path;

const BLUE: (u8, u8, u8) = (31, 119, 180);
const ORANGE: (u8, u8, u8) = (255, 127, 14);
const MICRO: f64 = 1e6;

/// The PNG files written for one run, relative to the report directory, with captions.
pub(crate) type Figures = Vec<(String, String)>;

fn line(label: &str, points: Vec<(f64, f64)>, color: (u8, u8, u8)) -> Series {
    Series {
        label: label.into(),
        points,
        color,
    }
}

/// Figures (a)-(c) of one run, in its directory.
pub(crate) fn case_figures(
    run: &RunOutput,
    figure: &str,
    out_dir: &Path,
) -> Result<Figures, PaperError> {
    let dir = out_dir.join(&run.key);
    let onsets: Vec<f64> = run.contacts.iter().map(|c| c.start_s).collect();
    let mut figs = Vec::new();
    let title = |part: &str| format!("{figure}{part} - {}", run.key);
    let y = LineChart {
        title: title(" (a): vertical deflection"),
        x_label: "t (s)".into(),
        y_label: "Y (µm)".into(),
        series: vec![line(
            "Y",
            run.samples.iter().map(|s| (s.t_s, s.y_m * MICRO)).collect(),
            BLUE,
        )],
        marks_x: onsets,
        size: (900, 420),
    };
    render_line_chart(&y, &dir.join("y_deflection"))?;
    figs.push((format!("{}/y_deflection.png", run.key), y.title.clone()));
    // Contact onsets on the orbit: the state at the first grid row of each contact.
    let contact_points: Vec<(f64, f64)> = run
        .contacts
        .iter()
        .filter_map(|c| {
            let i = run.samples.partition_point(|s| s.t_s < c.start_s);
            run.samples
                .get(i.min(run.samples.len().saturating_sub(1)))
                .map(|s| (s.x_m * MICRO, s.y_m * MICRO))
        })
        .collect();
    let orbit = OrbitChart {
        title: title(" (b): orbit"),
        unit: "µm".into(),
        orbits: vec![line(
            "orbit",
            run.samples
                .iter()
                .map(|s| (s.x_m * MICRO, s.y_m * MICRO))
                .collect(),
            BLUE,
        )],
        clearance: run.case.eom.params.stator.map(|s| s.clearance_m * MICRO),
        contacts: contact_points,
        size: 560,
    };
    render_orbit_chart(&orbit, &dir.join("orbit"))?;
    figs.push((format!("{}/orbit.png", run.key), orbit.title.clone()));
    if run.case.eom.params.kind == ModelKind::LateralTorsional {
        let psi = LineChart {
            title: title(" (c): torsional deflection"),
            x_label: "t (s)".into(),
            y_label: "psi (mrad)".into(),
            series: vec![line(
                "psi",
                run.samples
                    .iter()
                    .map(|s| (s.t_s, s.psi_rad * 1e3))
                    .collect(),
                BLUE,
            )],
            marks_x: run.contacts.iter().map(|c| c.start_s).collect(),
            size: (900, 420),
        };
        render_line_chart(&psi, &dir.join("psi_torsion"))?;
        figs.push((format!("{}/psi_torsion.png", run.key), psi.title.clone()));
    }
    Ok(figs)
}

/// Fig. 4: motor torque and rotor speed against time, for the run without rub and, overlaid,
/// the rub run whose friction torque slows the rotor.
pub(crate) fn drive_figures(
    no_rub: &RunOutput,
    rub: &RunOutput,
    out_dir: &Path,
) -> Result<Figures, PaperError> {
    let dir = out_dir.join("fig4-drive");
    std::fs::create_dir_all(&dir).map_err(|e| PaperError::Io {
        path: dir.display().to_string(),
        source: e,
    })?;
    let torque = LineChart {
        title: format!(
            "Fig. 4(a): motor torque of {} (inverse dynamics of the speed ramp)",
            no_rub.key
        ),
        x_label: "t (s)".into(),
        y_label: "motor torque (N m)".into(),
        series: vec![line(
            "",
            no_rub
                .samples
                .iter()
                .map(|s| (s.t_s, s.motor_torque_nm))
                .collect(),
            BLUE,
        )],
        marks_x: Vec::new(),
        size: (900, 380),
    };
    render_line_chart(&torque, &dir.join("motor_torque"))?;
    let speed = LineChart {
        title: "Fig. 4(b): rotor speed".into(),
        x_label: "t (s)".into(),
        y_label: "speed (rpm)".into(),
        series: vec![
            line(
                &no_rub.key,
                no_rub
                    .samples
                    .iter()
                    .map(|s| (s.t_s, s.speed_rpm))
                    .collect(),
                BLUE,
            ),
            line(
                &rub.key,
                rub.samples.iter().map(|s| (s.t_s, s.speed_rpm)).collect(),
                ORANGE,
            ),
        ],
        marks_x: Vec::new(),
        size: (900, 380),
    };
    render_line_chart(&speed, &dir.join("rotor_speed"))?;
    // The deficit against the commanded ramp: a few rpm, invisible on the 10 000 rpm axis.
    let deficit_of = |r: &RunOutput| -> Vec<(f64, f64)> {
        let d = &r.case.file.drive;
        let cmd = crate::plot::Commanded {
            cycloid: d.profile == rotorsim::case::DriveProfile::Cycloid,
            initial_rpm: d.initial_speed_rpm,
            target_rpm: d.target_speed_rpm,
            ramp_s: d.ramp_time_s,
        };
        r.samples
            .iter()
            .map(|s| (s.t_s, cmd.speed_rpm(s.t_s) - s.speed_rpm))
            .collect()
    };
    let deficit = LineChart {
        title: "Fig. 4(c): commanded minus actual speed (rub friction slows the rotor)".into(),
        x_label: "t (s)".into(),
        y_label: "speed deficit (rpm)".into(),
        series: vec![
            line(&no_rub.key, deficit_of(no_rub), BLUE),
            line(&rub.key, deficit_of(rub), ORANGE),
        ],
        marks_x: Vec::new(),
        size: (900, 380),
    };
    render_line_chart(&deficit, &dir.join("speed_deficit"))?;
    Ok(vec![
        ("fig4-drive/motor_torque.png".into(), torque.title),
        ("fig4-drive/rotor_speed.png".into(), speed.title),
        ("fig4-drive/speed_deficit.png".into(), deficit.title),
    ])
}
