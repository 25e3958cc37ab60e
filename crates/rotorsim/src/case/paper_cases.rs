//! The seven cases of the paper (CONVENTIONS.md), as case files on Table 1 data.

use super::schema::{
    CaseFile, CrossCouplingSetting, ModelName, StatorSection, TorsionalStiffness, TunedToLateral,
};

/// Name and one-line description of every built-in case.
pub const PAPER_CASES: [(&str, &str); 7] = [
    (
        "fig5-lateral",
        "Fig. 5: lateral model (theta, X, Y), no rub",
    ),
    (
        "fig6-lateral-rub",
        "Fig. 6: lateral model, rub at clearance 2.65e-5 m",
    ),
    (
        "fig7-torsion-tuned",
        "Fig. 7: lateral-torsional, omega_T = omega_L, no rub",
    ),
    (
        "fig8-torsion-stiff",
        "Fig. 8: lateral-torsional, k_T = 25 kN m/rad, no rub",
    ),
    (
        "fig9-torsion-stiff-rub",
        "Fig. 9: lateral-torsional, k_T = 25 kN m/rad, rub at 1.7e-5 m",
    ),
    (
        "fig10-cross-coupled",
        "Fig. 10: as Fig. 8 with Tam bearing cross-coupling, no rub",
    ),
    (
        "fig11-cross-coupled-rub",
        "Fig. 11: as Fig. 9 with Tam bearing cross-coupling",
    ),
];

/// The built-in case `name`, if there is one.
pub fn paper_case(name: &str) -> Option<CaseFile> {
    let base = CaseFile::default();
    let stator = |clearance_m| Some(StatorSection::paper(clearance_m));
    let mut case = CaseFile {
        name: name.to_string(),
        ..base
    };
    match name {
        "fig5-lateral" => {
            case.model = ModelName::Lateral;
            case.stator = None;
        }
        "fig6-lateral-rub" => {
            case.model = ModelName::Lateral;
            case.stator = stator(2.65e-5);
        }
        "fig7-torsion-tuned" => {
            case.rotor.torsional_stiffness_nm_per_rad =
                TorsionalStiffness::Tuned(TunedToLateral::TunedToLateral);
            case.stator = None;
        }
        "fig8-torsion-stiff" => case.stator = None,
        "fig9-torsion-stiff-rub" => case.stator = stator(1.7e-5),
        "fig10-cross-coupled" => {
            case.stator = None;
            case.bearing.cross_coupling = CrossCouplingSetting::Switch(true);
        }
        "fig11-cross-coupled-rub" => {
            case.stator = stator(1.7e-5);
            case.bearing.cross_coupling = CrossCouplingSetting::Switch(true);
        }
        _ => return None,
    }
    Some(case)
}
