//! `rotorsim plot` reads run folders by column name: a 4-DOF run gets every figure, a folder
//! from another model (probe columns, no psi, no case.toml) gets its per-probe figures and
//! says what it skipped, several folders overlay, and a folder that is no run is refused.
//! (A finite-element rub run's figures: the report crate's tests/fe_plot.rs.)

use std::path::{Path, PathBuf};
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rotorsim"))
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("rotorsim-plot-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// A 4-DOF run folder: a whirl growing to the clearance, a speed ramp lagging its command.
fn four_dof(dir: &Path, name: &str, amplitude: f64) {
    let mut csv = String::from(
        "t_s,theta_rad,speed_rpm,psi_rad,psi_dot_rad_s,x_m,y_m,x_dot_m_s,y_dot_m_s,r_m,in_contact,normal_force_n,motor_torque_nm,friction_torque_nm\n",
    );
    for i in 0..5000 {
        let t = f64::from(i) * 1e-3;
        let a = amplitude * t / 5.0;
        let w = 2.0 * std::f64::consts::PI * 30.0 * t;
        let speed = 500.0 * t - 0.1 * t * t;
        csv.push_str(&format!(
            "{t},{w},{speed},{},0,{},{},0,0,{a},0,0,28.6,0\n",
            1e-4 * (2.0 * std::f64::consts::PI * 72.0 * t).sin(),
            a * w.cos(),
            a * w.sin()
        ));
    }
    std::fs::write(dir.join("timeseries.csv"), csv).expect("write");
    std::fs::write(
        dir.join("contacts.csv"),
        "start_s,end_s,speed_rpm,max_penetration_m,max_normal_force_n,whirl\n4.5,4.501,2250,1e-9,1,forward\n",
    )
    .expect("write");
    std::fs::write(
        dir.join("summary.json"),
        format!("{{\"case\": \"{name}\"}}"),
    )
    .expect("write");
    std::fs::write(
        dir.join("case.toml"),
        format!("name = \"{name}\"\n[stator]\nclearance_m = 1.7e-5\n[drive]\nprofile = \"ramp\"\ntarget_speed_rpm = 10000.0\nramp_time_s = 20.0\n"),
    )
    .expect("write");
}

fn pngs(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("out dir")
        .filter_map(|e| {
            let n = e.ok()?.file_name().to_string_lossy().into_owned();
            n.strip_suffix(".png").map(String::from)
        })
        .collect();
    v.sort();
    v
}

#[test]
fn plot_draws_every_figure_of_a_four_dof_run_and_overlays_two() {
    let base = temp("4dof");
    let (a, b) = (base.join("a"), base.join("b"));
    std::fs::create_dir_all(&a).expect("dir");
    std::fs::create_dir_all(&b).expect("dir");
    four_dof(&a, "case-a", 1.7e-5);
    four_dof(&b, "case-b", 1.2e-5);
    let out = bin().arg("plot").arg(&a).output().expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let figs = pngs(&a.join("plots"));
    for f in [
        "motor_torque",
        "orbit",
        "psi_torsion",
        "radius",
        "speed",
        "speed_deficit",
        "x_deflection",
        "y_deflection",
    ] {
        assert!(figs.iter().any(|g| g == f), "{f} missing from {figs:?}");
    }
    let over = base.join("overlay");
    let out = bin()
        .arg("plot")
        .arg(&a)
        .arg(&b)
        .arg("-o")
        .arg(&over)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = std::fs::read_to_string(over.join("y_deflection.svg")).expect("overlay drawn");
    assert!(
        svg.contains("case-a") && svg.contains("case-b"),
        "legend by case name"
    );
}

#[test]
fn plot_draws_what_a_probe_folder_allows_and_names_what_it_skips() {
    let d = temp("probes");
    let mut csv = String::from("t_s,speed_rpm,x_node2_m,y_node2_m,x_node5_m,y_node5_m\n");
    for i in 0..2000 {
        let t = f64::from(i) * 1e-3;
        let (s, c) = (10.0 * t).sin_cos();
        csv.push_str(&format!(
            "{t},{},{},{},{},{}\n",
            100.0 * t,
            1e-5 * c,
            1e-5 * s,
            2e-5 * c,
            2e-5 * s
        ));
    }
    std::fs::write(d.join("timeseries.csv"), csv).expect("write");
    let out = bin().arg("plot").arg(&d).output().expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Its per-probe figures stand in for the 4-DOF ones: no "skipped" line for x_m, y_m or
    // psi_rad, one for each probe's missing torsion column.
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        !stdout.contains("no y_m") && !stdout.contains("no psi_rad"),
        "{stdout}"
    );
    assert!(
        stdout.contains("torsion_node2: no psi_node2_rad column"),
        "{stdout}"
    );
    let figs = pngs(&d.join("plots"));
    for f in [
        "deflection_node2",
        "orbit_node2",
        "orbit_node5",
        "radius_node2",
        "radius_node5",
        "speed",
    ] {
        assert!(figs.iter().any(|g| g == f), "{f} missing from {figs:?}");
    }
}

#[test]
fn plot_refuses_a_folder_that_holds_no_run() {
    let d = temp("empty");
    let out = bin().arg("plot").arg(&d).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no timeseries.csv"));
}
