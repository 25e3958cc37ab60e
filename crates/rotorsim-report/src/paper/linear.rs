//! Each paper case linearised about steady rotation: its critical speeds (crossings of the
//! damped frequencies with 1X) and its stability threshold, from rotorsim's linear analyses.

use super::runs::RunOutput;
use super::PaperError;
use crate::doc::Block;
use rotorsim::case::{Case, PAPER_CASES};
use rotorsim::fe::{ModeKind, Whirl};
use rotorsim::linear::{self, CampbellOptions, PaperLinear, SpeedError};
use rotorsim::model::ModelKind;
use rotorsim::units::{rad_s_to_rpm, rpm_to_rad_s};
use serde::Serialize;
use std::collections::HashMap;
use std::path::Path;

/// Top of the scan (rpm): three times the paper's 10 000 rpm run-up, so that a threshold just
/// above the run-up (fig10's) is found.
pub(crate) const SCAN_TO_RPM: f64 = 30_000.0;
/// Speed intervals of the scan (the crossings and the onset are then located to 1e-10).
const SCAN_STEPS: usize = 120;

/// One case's linear numbers.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct LinearCase {
    pub case: String,
    /// sqrt(k / (M + m_u)) (rpm).
    pub undamped_lateral_rpm: f64,
    /// Lateral 1X crossings (rpm) with their whirl, lowest first.
    pub lateral_critical_speeds: Vec<(f64, Whirl)>,
    /// Torsional 1X crossing (rpm), when the model has torsion and it crosses.
    pub torsional_critical_speed_rpm: Option<f64>,
    /// Onset of instability (rpm) below [`SCAN_TO_RPM`], with the kind and whirl of the
    /// mode that loses stability; `None`: stable over the scan.
    pub onset_of_instability_rpm: Option<f64>,
    pub unstable_mode: Option<(ModeKind, Whirl)>,
    /// Whether the linearisation is already unstable at rest.
    pub unstable_at_rest: bool,
    pub scanned_to_rpm: f64,
}

/// The linear numbers of `case` (its stator plays no part: the linearisation is about the
/// centred, contact-free rotor).
pub(crate) fn analyse(name: &str, case: &Case) -> Result<LinearCase, SpeedError> {
    let lin = PaperLinear::new(&case.eom);
    let mut opts = CampbellOptions::up_to(rpm_to_rad_s(SCAN_TO_RPM), SCAN_STEPS);
    opts.harmonics = vec![1];
    let res = linear::campbell(&lin, &opts)?;
    let lateral_critical_speeds = res
        .critical_speeds
        .iter()
        .filter(|c| c.kind == ModeKind::Lateral)
        .map(|c| (c.speed_rpm, c.whirl))
        .collect();
    let torsional_critical_speed_rpm = res
        .critical_speeds
        .iter()
        .find(|c| c.kind == ModeKind::Torsional)
        .map(|c| c.speed_rpm);
    // The mode that loses stability: the least stable one just past the onset.
    let unstable_mode = match res.onset_of_instability_rad_s {
        Some(w) => {
            let past = linear::campbell(
                &lin,
                &CampbellOptions {
                    speeds_rad_s: vec![w * (1.0 + 1e-6)],
                    modes: lin_modes(&lin),
                    ..opts.clone()
                },
            )?;
            past.tracks
                .iter()
                .map(|t| &t.points[0])
                .max_by(|a, b| a.eigenvalue[0].total_cmp(&b.eigenvalue[0]))
                .map(|p| (p.kind, p.whirl))
        }
        None => None,
    };
    Ok(LinearCase {
        case: name.to_string(),
        undamped_lateral_rpm: rad_s_to_rpm(case.eom.params.lateral_natural_frequency_rad_s()),
        lateral_critical_speeds,
        torsional_critical_speed_rpm,
        onset_of_instability_rpm: res.onset_of_instability_rpm,
        unstable_mode,
        unstable_at_rest: res.unstable_at_first_speed,
        scanned_to_rpm: SCAN_TO_RPM,
    })
}

fn lin_modes(lin: &PaperLinear) -> usize {
    use rotorsim::linear::LinearRotor;
    2 * lin.dofs()
}

fn label(v: impl std::fmt::Debug) -> String {
    format!("{v:?}").to_lowercase()
}

/// Every paper case's linear numbers with its model, in the paper's order.
fn analyse_all(
    runs: &HashMap<String, RunOutput>,
) -> Result<Vec<(LinearCase, ModelKind)>, SpeedError> {
    PAPER_CASES
        .iter()
        .filter_map(|(name, _)| runs.get(*name).map(|r| (name, r)))
        .map(|(name, r)| Ok((analyse(name, &r.case)?, r.case.eom.params.kind)))
        .collect()
}

/// The report's section on the linear analyses.
pub(crate) fn section(runs: &HashMap<String, RunOutput>) -> Vec<Block> {
    match analyse_all(runs) {
        Ok(rows) => blocks(&rows),
        Err(e) => vec![
            Block::Heading(2, "Linear critical speeds and stability thresholds".into()),
            Block::Para(format!("The linear analysis failed: {e}.")),
        ],
    }
}

/// `linear.json`: the same numbers per case.
pub(crate) fn write_json(runs: &HashMap<String, RunOutput>, out: &Path) -> Result<(), PaperError> {
    let value = match analyse_all(runs) {
        Ok(rows) => serde_json::json!({
            "scan_to_rpm": SCAN_TO_RPM,
            "scan_steps": SCAN_STEPS,
            "cases": rows.iter().map(|(r, _)| r).collect::<Vec<_>>(),
        }),
        Err(e) => serde_json::json!({ "error": e.to_string() }),
    };
    let text = serde_json::to_string_pretty(&value).unwrap_or_default();
    rotorsim::output::write_atomic(&out.join("linear.json"), text.as_bytes())?;
    Ok(())
}

fn blocks(rows: &[(LinearCase, ModelKind)]) -> Vec<Block> {
    let mut b = vec![Block::Heading(
        2,
        "Linear critical speeds and stability thresholds".into(),
    )];
    b.push(Block::Para(format!(
        "Each case linearised about steady rotation (`rotorsim::linear::PaperLinear`: the unbalance taken as forcing, the stator left out since the rotor is centred and clear of it), its Campbell diagram scanned from 0 to {SCAN_TO_RPM:.0} rpm in {SCAN_STEPS} steps, the 1X crossings and the onset of instability located by root finding to 1e-10. The lateral critical speed is where a lateral mode's damped frequency equals the speed; sqrt(k / (M + m_u)) is the undamped value from Table 1. The threshold is the lowest speed where a mode's real part turns positive; \"none\" means the linearised rotor is stable over the whole scan. fig10's threshold is the closed form of docs/conventions.md, Omega_th = sqrt(k / (m - 2 m_f)) / lambda. In the paper formulation the unbalance softens the torsion (k_T - m_u e^2 Omega^2), which would make it diverge where that stiffness reaches zero, Omega = sqrt(k_T / (m_u e^2)); no case reaches that speed within the scan, and the exact-rotation formulation has no such threshold."
    )));
    let rows = rows
        .iter()
        .map(|(r, kind)| {
            vec![
                r.case.clone(),
                match kind {
                    ModelKind::Lateral => "lateral".into(),
                    ModelKind::LateralTorsional => "lateral-torsional".into(),
                },
                if r.lateral_critical_speeds.is_empty() {
                    "none".into()
                } else {
                    r.lateral_critical_speeds
                        .iter()
                        .map(|(s, w)| format!("{s:.1} ({})", label(w)))
                        .collect::<Vec<_>>()
                        .join(", ")
                },
                format!("{:.1}", r.undamped_lateral_rpm),
                r.torsional_critical_speed_rpm
                    .map_or("-".into(), |s| format!("{s:.1}")),
                match (r.unstable_at_rest, r.onset_of_instability_rpm) {
                    (true, _) => "unstable at rest".into(),
                    (false, Some(s)) => format!(
                        "{s:.1} rpm ({})",
                        r.unstable_mode.map_or("-".into(), |(k, w)| match k {
                            ModeKind::Torsional => "torsional divergence".into(),
                            ModeKind::Lateral => format!("lateral, {} whirl", label(w)),
                        })
                    ),
                    (false, None) => format!("none up to {:.0} rpm", r.scanned_to_rpm),
                },
            ]
        })
        .collect();
    b.push(Block::Table {
        header: [
            "case",
            "model",
            "lateral critical speed, 1X (rpm)",
            "sqrt(k / (M + m_u)) (rpm)",
            "torsional 1X crossing (rpm)",
            "stability threshold",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    });
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorsim::case::paper_case;
    use rotorsim::verify::cross_coupled_onset_rad_s;

    fn case(name: &str) -> Case {
        let f = paper_case(name).expect("built-in case");
        Case::from_file(&f, "test").expect("valid")
    }

    #[test]
    fn fig10_threshold_is_the_closed_form() {
        let c = case("fig10-cross-coupled");
        let p = &c.eom.params;
        let cc = p.cross_coupling.expect("cross-coupled");
        let expected = rad_s_to_rpm(cross_coupled_onset_rad_s(
            p.lateral_stiffness_n_per_m,
            p.lateral_mass_kg(),
            cc.lambda,
            cc.fluid_mass_kg,
        ));
        let r = analyse("fig10-cross-coupled", &c).expect("linear");
        let got = r
            .onset_of_instability_rpm
            .expect("an onset below 30 000 rpm");
        eprintln!("fig10 threshold {got:.6} rpm, closed form {expected:.6} rpm");
        assert!(
            (got - expected).abs() / expected < 1e-6,
            "{got} vs {expected}"
        );
        assert_eq!(r.unstable_mode, Some((ModeKind::Lateral, Whirl::Forward)));
    }

    #[test]
    fn fig5_critical_speed_is_the_damped_jeffcott_frequency() {
        let c = case("fig5-lateral");
        let p = &c.eom.params;
        let (k, m, d) = (
            p.lateral_stiffness_n_per_m,
            p.lateral_mass_kg(),
            p.lateral_damping_n_s_per_m,
        );
        let zeta = d / (2.0 * (k * m).sqrt());
        let undamped = rad_s_to_rpm((k / m).sqrt());
        let damped = undamped * (1.0 - zeta * zeta).sqrt();
        let r = analyse("fig5-lateral", &c).expect("linear");
        assert!((r.undamped_lateral_rpm - undamped).abs() / undamped < 1e-12);
        assert_eq!(r.lateral_critical_speeds.len(), 2, "forward and backward");
        for (s, _) in &r.lateral_critical_speeds {
            assert!((s - damped).abs() / damped < 1e-9, "{s} vs {damped}");
        }
        assert!(r.onset_of_instability_rpm.is_none() && !r.unstable_at_rest);
    }
}
