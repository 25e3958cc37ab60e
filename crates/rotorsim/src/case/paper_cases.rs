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

/// A rub case rerun with its clearance in the paper's ratio to rotorsim's own no-rub peak: the
/// paper chose its clearances below its no-rub peaks (2.65/2.88 of the lateral one, 1.7/1.88 of
/// the lateral-torsional one), and on Table 1 data rotorsim's peaks are lower, so the paper's
/// clearances are barely reached. The variant's name is `<rub>-scaled`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaledVariant {
    /// The rub case.
    pub rub: &'static str,
    /// The no-rub case whose R_max sets the clearance.
    pub no_rub: &'static str,
    /// The paper's clearance (m).
    pub paper_clearance_m: f64,
    /// The paper's no-rub peak it was chosen against (m).
    pub paper_peak_m: f64,
}

impl ScaledVariant {
    /// The variant's case name.
    pub fn name(&self) -> String {
        format!("{}-scaled", self.rub)
    }

    /// The scaled clearance (m) for a computed no-rub peak `r_max_m`.
    pub fn clearance_m(&self, r_max_m: f64) -> f64 {
        self.paper_clearance_m / self.paper_peak_m * r_max_m
    }
}

/// The three scaled-clearance variants.
pub const SCALED_VARIANTS: [ScaledVariant; 3] = [
    ScaledVariant {
        rub: "fig6-lateral-rub",
        no_rub: "fig5-lateral",
        paper_clearance_m: 2.65e-5,
        paper_peak_m: 2.88e-5,
    },
    ScaledVariant {
        rub: "fig9-torsion-stiff-rub",
        no_rub: "fig8-torsion-stiff",
        paper_clearance_m: 1.7e-5,
        paper_peak_m: 1.88e-5,
    },
    ScaledVariant {
        rub: "fig11-cross-coupled-rub",
        no_rub: "fig8-torsion-stiff",
        paper_clearance_m: 1.7e-5,
        paper_peak_m: 1.88e-5,
    },
];

/// The scaled variant called `name`, if there is one.
pub fn scaled_variant(name: &str) -> Option<ScaledVariant> {
    SCALED_VARIANTS.iter().copied().find(|v| v.name() == name)
}

/// Fig. 4 (the drive: the inverse-dynamics torque of the 0 -> 10 000 rpm ramp in 20 s and
/// the speed it gives) as a case of its own: the fig8 rotor without rub, so `rotorsim plot` of
/// its folder draws the motor torque, the speed and the speed deficit.
pub const FIG4_DRIVE: (&str, &str) = (
    "fig4-drive",
    "Fig. 4: the drive (inverse-dynamics torque, speed), the Fig. 8 rotor without rub",
);

/// Every built-in case, name and one-line description: the seven paper cases, `fig4-drive`
/// and the `-scaled` variants, in figure order.
pub fn builtin_cases() -> Vec<(String, String)> {
    let mut out = vec![(FIG4_DRIVE.0.to_string(), FIG4_DRIVE.1.to_string())];
    for (name, what) in PAPER_CASES {
        out.push((name.to_string(), what.to_string()));
        if let Some(v) = SCALED_VARIANTS.iter().find(|v| v.rub == name) {
            out.push((
                v.name(),
                format!(
                    "as {name}, clearance {:.2}/{:.2} of {}'s computed R_max (runs {} first)",
                    v.paper_clearance_m * 1e5,
                    v.paper_peak_m * 1e5,
                    v.no_rub,
                    v.no_rub
                ),
            ));
        }
    }
    out
}

/// The names of every built-in case, for error messages.
pub fn builtin_case_names() -> String {
    builtin_cases()
        .into_iter()
        .map(|c| c.0)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The built-in case `name`, if there is one: a paper case or `fig4-drive`. The `-scaled`
/// variants need a run of their no-rub case; `simulate::builtin_case` resolves them.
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
        "fig8-torsion-stiff" | "fig4-drive" => case.stator = None,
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
