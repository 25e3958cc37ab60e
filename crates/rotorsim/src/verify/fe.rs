//! Checks of the finite-element rotors: the paper's rotor as an FE case against the 4-DOF
//! omega_L and omega_T, and three reference rotors against ROSS 2.3's modes (the numbers
//! committed in `validation/fe_rotors/`, embedded at build time).

use super::CheckRow;
use crate::case::{parse_fe_case_text, FeCase};
use crate::fe::{self, FeRotor, ModeKind};

const JEFFCOTT_FE: &str = include_str!("../../../../examples/rotors/jeffcott-fe.toml");
const ROSS_REFERENCE: &str = include_str!("../../../../validation/fe_rotors/ross_reference.json");
const ROSS_ROTORS: [(&str, &str); 3] = [
    (
        "two_disk_isotropic",
        include_str!("../../../../validation/fe_rotors/two_disk_isotropic.toml"),
    ),
    (
        "overhung_disk",
        include_str!("../../../../validation/fe_rotors/overhung_disk.toml"),
    ),
    (
        "stepped_hollow_anisotropic",
        include_str!("../../../../validation/fe_rotors/stepped_hollow_anisotropic.toml"),
    ),
];

fn rotor(text: &str, name: &str) -> FeRotor {
    let case = parse_fe_case_text(text, name)
        .and_then(|cf| FeCase::from_file(&cf, name))
        .unwrap_or_else(|e| panic!("embedded case {name} invalid: {e}"));
    FeRotor::new(case.rotor)
}

fn lowest(res: &fe::ModalResults, kind: ModeKind) -> f64 {
    res.modes
        .iter()
        .find(|m| m.kind == kind)
        .map_or(f64::NAN, |m| m.natural_frequency_rad_s)
}

/// jeffcott-fe's lowest lateral and torsional frequencies against omega_L and omega_T.
pub fn jeffcott_fe() -> Vec<CheckRow> {
    let r = rotor(JEFFCOTT_FE, "jeffcott-fe.toml");
    let Ok(res) = fe::modes(&r, 0.0) else {
        return vec![CheckRow::new(
            "jeffcott-fe modes",
            "eigen solver",
            0.0,
            f64::NAN,
        )];
    };
    let (k, mass, k_t): (f64, f64, f64) = (5e5, 16.47 + 1e-4, 25e3);
    let j_d = 0.1861 + 1e-4 * 0.15 * 0.15;
    let j_red = crate::model::reduced_inertia(0.36, j_d);
    let (wl, wt) = ((k / mass).sqrt(), (k_t / j_red).sqrt());
    vec![
        CheckRow::new(
            "jeffcott-fe (FE) lowest lateral frequency, relative",
            format!("omega_L = sqrt(k / (M + m_u)) = {wl:.4} rad/s"),
            1e-3,
            (lowest(&res, ModeKind::Lateral) / wl - 1.0).abs(),
        ),
        CheckRow::new(
            "jeffcott-fe (FE) lowest torsional frequency, relative",
            format!("omega_T = sqrt(k_T / J_red) = {wt:.4} rad/s"),
            1e-3,
            (lowest(&res, ModeKind::Torsional) / wt - 1.0).abs(),
        ),
    ]
}

/// Each reference rotor's natural frequencies and log decrements against ROSS's, at 0 and
/// 10 000 rpm: the worst relative difference over the listed modes.
pub fn against_ross() -> Vec<CheckRow> {
    let refs: serde_json::Value = match serde_json::from_str(ROSS_REFERENCE) {
        Ok(v) => v,
        Err(_) => return vec![CheckRow::new("ROSS reference", "parse", 0.0, f64::NAN)],
    };
    ROSS_ROTORS
        .iter()
        .map(|(stem, text)| {
            let r = rotor(text, stem);
            let mut worst: f64 = 0.0;
            let speeds = refs["rotors"][stem]["speeds"].as_array().cloned().unwrap_or_default();
            let mut compared = 0;
            for s in &speeds {
                let omega = s["speed_rad_s"].as_f64().unwrap_or(f64::NAN);
                let Ok(res) = fe::modes(&r, omega) else {
                    worst = f64::NAN;
                    continue;
                };
                for (family, kind) in [("lateral", ModeKind::Lateral), ("torsional", ModeKind::Torsional)] {
                    let mine: Vec<_> = res.modes.iter().filter(|m| m.kind == kind).collect();
                    for (k, m) in s[family].as_array().cloned().unwrap_or_default().iter().enumerate() {
                        let (wn, ld) = (
                            m["wn_rad_s"].as_f64().unwrap_or(f64::NAN),
                            m["log_dec"].as_f64().unwrap_or(f64::NAN),
                        );
                        let (got_wn, got_ld) = mine.get(k).map_or((f64::NAN, f64::NAN), |g| {
                            (g.natural_frequency_rad_s, g.log_decrement.unwrap_or(f64::NAN))
                        });
                        let e = ((got_wn - wn).abs() / wn).max((got_ld - ld).abs() / ld.abs().max(1e-3));
                        worst = if e.is_nan() { f64::NAN } else { worst.max(e) };
                        compared += 1;
                    }
                }
            }
            if compared == 0 {
                worst = f64::NAN;
            }
            CheckRow::new(
                format!("FE rotor {stem}: natural frequencies and log decrements at 0 and 10 000 rpm, worst relative difference"),
                "ROSS 2.3 run_modal on the same mesh (validation/fe_rotors)",
                1e-5,
                worst,
            )
        })
        .collect()
}
