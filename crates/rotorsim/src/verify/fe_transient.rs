//! Checks of the finite-element start-up transient (`rotorsim run` on a finite-element case):
//! the paper's rotor written as a finite-element case against the 4-DOF model in its
//! exact-rotation formulation (the 4-DOF limit of the same Lagrangian), and the energy audit of
//! every example rotor against the vibration energy it has to see.

use super::energy::balance_tolerance;
use super::CheckRow;
use crate::case::{
    paper_case, parse_fe_case_text, Case, FeCase, FeRun, FeSolverSection, FormulationName,
};
use crate::simulate::{self, run_model, MemorySink, RunControl, Summary};

/// The example rotors, embedded at build time, with the time each is run to here (s): the
/// two-disk runs are cut at 5 s, past two-disk-rub's first contact at 3.8 s, to keep `verify`
/// short; the others run their whole 20 s start-up.
const EXAMPLES: [(&str, &str, Option<f64>); 5] = [
    (
        "jeffcott-fe",
        include_str!("../../../../examples/rotors/jeffcott-fe.toml"),
        None,
    ),
    (
        "jeffcott-fe-rub",
        include_str!("../../../../examples/rotors/jeffcott-fe-rub.toml"),
        None,
    ),
    (
        "two-disk",
        include_str!("../../../../examples/rotors/two-disk.toml"),
        Some(5.0),
    ),
    (
        "two-disk-rub",
        include_str!("../../../../examples/rotors/two-disk-rub.toml"),
        Some(5.0),
    ),
    (
        "compressor",
        include_str!("../../../../examples/rotors/compressor.toml"),
        Some(5.0),
    ),
];

/// The tolerance the examples that set a looser one are checked against.
const REFERENCE_RTOL: f64 = 1e-11;

/// Runs an embedded finite-element example as `rotorsim run` would (at `rtol` instead of the
/// case's, if given).
fn run_example(
    name: &str,
    text: &str,
    end_time_s: Option<f64>,
    rtol: Option<f64>,
) -> Result<Summary, String> {
    let case = parse_fe_case_text(text, name)
        .and_then(|cf| FeCase::from_file(&cf, name))
        .map_err(|e| e.to_string())?;
    let mut run = FeRun::from_case(&case).map_err(|e| e.to_string())?;
    if let Some(t) = end_time_s {
        run.settings.end_time_s = t;
    }
    if let Some(r) = rtol {
        run.settings.options.rtol = r;
    }
    let mut model = run.model().map_err(|e| e.to_string())?;
    let mut sink = MemorySink::default();
    run_model(&mut model, &run.settings, &mut sink, RunControl::default())
        .map(|r| r.summary)
        .map_err(|e| e.to_string())
}

/// A paper case in the exact-rotation formulation (the 4-DOF limit of the FE transient).
fn run_exact_rotation(name: &str) -> Result<Summary, String> {
    let mut cf = paper_case(name).ok_or_else(|| format!("no built-in case {name}"))?;
    cf.formulation = FormulationName::ExactRotation;
    let case = Case::from_file(&cf, "verification").map_err(|e| e.to_string())?;
    let mut sink = MemorySink::default();
    simulate::run(&case, &mut sink, RunControl::default())
        .map(|r| r.summary)
        .map_err(|e| e.to_string())
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn failed(check: &str, why: &str) -> CheckRow {
    CheckRow::new(check, why, 0.0, f64::NAN)
}

/// jeffcott-fe against fig8 (R_max, its speed, psi_max), jeffcott-fe-rub against fig9 (the
/// first contact), and each example's energy residual against its vibration scale.
pub fn rows() -> Vec<CheckRow> {
    let mut rows = Vec::new();
    let runs: Vec<(&str, Result<Summary, String>)> = EXAMPLES
        .iter()
        .map(|(n, text, end)| (*n, run_example(n, text, *end, None)))
        .collect();
    let summary = |name: &str| runs.iter().find(|(n, _)| *n == name).map(|(_, s)| s);
    match (
        summary("jeffcott-fe"),
        run_exact_rotation("fig8-torsion-stiff"),
    ) {
        (Some(Ok(fe)), Ok(r)) => {
            let against = "4-DOF fig8, exact rotation";
            rows.push(CheckRow::new(
                "jeffcott-fe start-up: R_max, relative",
                format!("{against}: R_max = {:.6e} m", r.r_max_m),
                5e-3,
                rel(fe.r_max_m, r.r_max_m),
            ));
            rows.push(CheckRow::new(
                "jeffcott-fe start-up: speed at R_max, relative",
                format!("{against}: {:.2} rpm", r.speed_at_r_max_rpm),
                5e-3,
                rel(fe.speed_at_r_max_rpm, r.speed_at_r_max_rpm),
            ));
            rows.push(CheckRow::new(
                "jeffcott-fe start-up: psi_max, relative",
                format!("{against}: psi_max = {:.6e} rad", r.psi_max_abs_rad),
                1e-2,
                rel(fe.psi_max_abs_rad, r.psi_max_abs_rad),
            ));
        }
        (Some(Err(e)), _) => rows.push(failed("jeffcott-fe start-up", e)),
        (_, Err(e)) => rows.push(failed("jeffcott-fe start-up", &e)),
        (None, _) => rows.push(failed("jeffcott-fe start-up", "not run")),
    }
    match (
        summary("jeffcott-fe-rub"),
        run_exact_rotation("fig9-torsion-stiff-rub"),
    ) {
        (Some(Ok(fe)), Ok(r)) => match (fe.first_contact_time_s, r.first_contact_time_s) {
            (Some(t_fe), Some(t_ref)) => rows.push(CheckRow::new(
                "jeffcott-fe-rub: first contact time, relative",
                format!("4-DOF fig9, exact rotation: {t_ref:.6} s"),
                1e-3,
                rel(t_fe, t_ref),
            )),
            _ => rows.push(failed(
                "jeffcott-fe-rub: first contact time",
                "no contact in one of the runs",
            )),
        },
        (Some(Err(e)), _) => rows.push(failed("jeffcott-fe-rub", e)),
        (_, Err(e)) => rows.push(failed("jeffcott-fe-rub", &e)),
        (None, _) => rows.push(failed("jeffcott-fe-rub", "not run")),
    }
    rows.extend(tolerance_rows(&runs));
    for (name, s) in &runs {
        let check = format!("{name}: energy residual / largest audited vibration term");
        match s {
            // 1e-6 (the bound), or a hundredth of the smallest audited term where
            // that is smaller, so that dropping any term fails the row.
            Ok(s) => rows.push(CheckRow::new(
                check,
                format!(
                    "the work-energy balance (vibration scale {:.3e} J, smallest audited term {:.2e} J, outcome {})",
                    s.energy.vibration_scale_j,
                    s.energy.smallest_audited_term_j().unwrap_or(0.0),
                    s.outcome
                ),
                balance_tolerance(s).min(1e-6),
                s.energy.residual_j.abs() / s.energy.vibration_scale_j,
            )),
            Err(e) => rows.push(failed(&check, e)),
        }
    }
    rows
}

/// The examples that set another rtol than the default (the two-disk ones, whose step the
/// kept modes bound by stability) against the same run at [`REFERENCE_RTOL`]: R_max, psi_max
/// and the first contact, each within 1e-7 relative (the case files say 1e-8; a tolerance that
/// stopped being enough, say after a change to the model, fails here).
fn tolerance_rows(runs: &[(&str, Result<Summary, String>)]) -> Vec<CheckRow> {
    let mut rows = Vec::new();
    for (name, text, end) in EXAMPLES {
        let Some((_, Ok(s))) = runs.iter().find(|(n, _)| *n == name) else {
            continue;
        };
        if s.solver.rtol.to_bits() == FeSolverSection::default().rtol.to_bits() {
            continue;
        }
        let check = |what: &str| {
            format!(
                "{name}: {what} at the case's rtol {:.0e}, relative",
                s.solver.rtol
            )
        };
        let reference = match run_example(name, text, end, Some(REFERENCE_RTOL)) {
            Ok(r) => r,
            Err(e) => {
                rows.push(failed(&check("R_max"), &e));
                continue;
            }
        };
        let against = |v: f64| format!("rtol {REFERENCE_RTOL:.0e}: {v:.9e}");
        rows.push(CheckRow::new(
            check("R_max"),
            against(reference.r_max_m),
            1e-7,
            rel(s.r_max_m, reference.r_max_m),
        ));
        rows.push(CheckRow::new(
            check("psi_max"),
            against(reference.psi_max_abs_rad),
            1e-7,
            rel(s.psi_max_abs_rad, reference.psi_max_abs_rad),
        ));
        if let (Some(t), Some(t_ref)) = (s.first_contact_time_s, reference.first_contact_time_s) {
            rows.push(CheckRow::new(
                check("first contact time"),
                against(t_ref),
                1e-7,
                rel(t, t_ref),
            ));
        } else if s.first_contact_time_s.is_some() != reference.first_contact_time_s.is_some() {
            rows.push(failed(
                &check("first contact time"),
                "a contact in one run only",
            ));
        }
    }
    rows
}
