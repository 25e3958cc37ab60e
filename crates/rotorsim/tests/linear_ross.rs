//! The Campbell diagram and the unbalance response of the part-1 finite-element rotors
//! against ROSS 2.3 on the same meshes (`validation/fe_rotors/ross_linear.json`, regenerated
//! by `validation/fe_rotors/run_ross_linear.sh`).

use rotorsim::case::{load_any_case_file, AnyCaseFile, FeCase};
use rotorsim::fe::{FeRotor, ModeKind};
use rotorsim::linear::{self, CampbellOptions, Spectrum};
use rotorsim::units::rpm_to_rad_s;
use serde_json::Value;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../validation/fe_rotors")
}

fn reference() -> Value {
    let text = std::fs::read_to_string(dir().join("ross_linear.json")).expect("reference file");
    serde_json::from_str(&text).expect("JSON")
}

fn description(file: &str) -> rotorsim::fe::RotorDescription {
    let AnyCaseFile::FiniteElement(cf) = load_any_case_file(&dir().join(file)).expect("case")
    else {
        panic!("{file} is not a finite-element case");
    };
    FeCase::from_file(&cf, file).expect("valid").rotor
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

fn campbell_against_ross(stem: &str) {
    // The dense solve of every mode, and the lowest modes by shift-invert Arnoldi.
    for spectrum in [Spectrum::All, Spectrum::Lowest(20)] {
        campbell_against_ross_with(stem, spectrum);
    }
}

fn campbell_against_ross_with(stem: &str, spectrum: Spectrum) {
    let refs = reference();
    let r = &refs["rotors"][stem];
    let rotor = FeRotor::new(description(r["file"].as_str().expect("file")));
    let rows = r["campbell"].as_array().expect("rows");
    let speeds: Vec<f64> = rows.iter().map(|s| num(&s["speed_rad_s"])).collect();
    let opts = CampbellOptions {
        speeds_rad_s: speeds,
        modes: 14,
        spectrum,
        ..CampbellOptions::up_to(1.0, 1)
    };
    let res = linear::campbell(&rotor, &opts).expect("campbell");
    let mut worst: f64 = 0.0;
    for (k, row) in rows.iter().enumerate() {
        for m in row["modes"].as_array().expect("modes") {
            let (wn, wd) = (num(&m["wn_rad_s"]), num(&m["wd_rad_s"]));
            let kind = match m["family"].as_str() {
                Some("torsional") => ModeKind::Torsional,
                _ => ModeKind::Lateral,
            };
            let got = res
                .tracks
                .iter()
                .map(|t| &t.points[k])
                .filter(|p| p.kind == kind)
                .min_by(|a, b| {
                    (a.natural_frequency_rad_s - wn)
                        .abs()
                        .total_cmp(&(b.natural_frequency_rad_s - wn).abs())
                })
                .expect("a tracked mode of that kind");
            let e = (got.damped_frequency_rad_s - wd).abs() / wd;
            assert!(
                e <= 1e-5,
                "{stem} at {} rpm: wd {} vs ROSS {wd} ({e:.1e})",
                num(&row["speed_rpm"]),
                got.damped_frequency_rad_s
            );
            worst = worst.max(e);
        }
    }
    eprintln!(
        "{stem} ({spectrum:?}): Campbell damped frequencies, worst relative difference from ROSS {worst:.2e}"
    );
}

fn unbalance_against_ross(stem: &str) {
    let refs = reference();
    let r = &refs["rotors"][stem];
    let u = &r["unbalance_response"];
    let mut desc = description(r["file"].as_str().expect("file"));
    let node = u["node"].as_u64().expect("node") as usize;
    let disk = desc
        .disks
        .iter_mut()
        .find(|d| d.node == node)
        .expect("a disk at the unbalance node");
    disk.unbalance_kg_m = num(&u["magnitude_kg_m"]);
    disk.unbalance_phase_rad = num(&u["phase_rad"]);
    let rotor = FeRotor::new(desc);
    let speeds: Vec<f64> = u["speeds_rpm"]
        .as_array()
        .expect("speeds")
        .iter()
        .map(|s| rpm_to_rad_s(num(s)))
        .collect();
    let probes: Vec<usize> = u["probes"]
        .as_array()
        .expect("probes")
        .iter()
        .map(|p| p["node"].as_u64().expect("node") as usize)
        .collect();
    let res = linear::unbalance_response(
        &rotor,
        &linear::UnbalanceOptions {
            speeds_rad_s: speeds,
            probes,
            operating_rad_s: None,
            stability_speeds: 0,
        },
    )
    .expect("response");
    let (mut worst_a, mut worst_p): (f64, f64) = (0.0, 0.0);
    for (p, theirs) in res
        .probes
        .iter()
        .zip(u["probes"].as_array().expect("probes"))
    {
        for (axis, amp, ph) in [
            ("x", &p.x_amplitude_m, &p.x_phase_rad),
            ("y", &p.y_amplitude_m, &p.y_phase_rad),
        ] {
            let ta = theirs[axis]["amplitude_m"].as_array().expect("amplitudes");
            let tp = theirs[axis]["phase_rad"].as_array().expect("phases");
            for i in 0..amp.len() {
                let (a, phase) = (num(&ta[i]), num(&tp[i]));
                let ea = (amp[i] - a).abs() / a;
                let d = ph[i] - phase;
                let ep = (d - std::f64::consts::TAU * (d / std::f64::consts::TAU).round()).abs();
                assert!(
                    ea <= 1e-4 && ep <= 1e-4,
                    "{stem} node {} {axis} at speed {i}: amplitude {} vs ROSS {a} ({ea:.1e}), phase {} vs {phase} ({ep:.1e})",
                    p.station,
                    amp[i],
                    ph[i]
                );
                worst_a = worst_a.max(ea);
                worst_p = worst_p.max(ep);
            }
        }
    }
    eprintln!("{stem}: unbalance response, worst difference from ROSS: amplitude {worst_a:.2e} (relative), phase {worst_p:.2e} rad");
}

#[test]
fn two_disk_isotropic_campbell_equals_ross() {
    campbell_against_ross("two_disk_isotropic");
}

#[test]
fn overhung_disk_campbell_equals_ross() {
    campbell_against_ross("overhung_disk");
}

#[test]
fn stepped_hollow_anisotropic_campbell_equals_ross() {
    campbell_against_ross("stepped_hollow_anisotropic");
}

#[test]
fn two_disk_isotropic_unbalance_response_equals_ross() {
    unbalance_against_ross("two_disk_isotropic");
}

#[test]
fn overhung_disk_unbalance_response_equals_ross() {
    unbalance_against_ross("overhung_disk");
}

#[test]
fn stepped_hollow_anisotropic_unbalance_response_equals_ross() {
    unbalance_against_ross("stepped_hollow_anisotropic");
}
