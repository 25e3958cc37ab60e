//! The verification suite behind `rotorsim verify`: each check compares a rotorsim result with
//! an independent number (a closed form, a conservation law, a linear eigen-analysis, another
//! tolerance, another method, another run) and says whether it is within its tolerance.

mod eigen;
mod energy;
mod friction;
mod linear;
mod unbalance_peak;

pub use energy::{audited_terms_against_quadrature, free_rotor_energy};
pub use friction::sliding_law_converges;
pub use linear::{cross_coupled_growth_rates, cross_coupled_onset_rad_s, eigenfrequencies};
mod fe;
mod fe_reduction;
mod fe_transient;

use crate::case::{paper_case, Case, CaseFile, DriveProfile, ModelName, PAPER_CASES};
use crate::simulate::{self, ContactRecord, MemorySink, RecordSink, RunControl, Summary};
use crate::units::rpm_to_rad_s;

/// One row of `verification.md`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CheckRow {
    /// What is compared.
    pub check: String,
    /// The independent number it is compared against.
    pub against: String,
    /// Largest difference allowed (in the unit of `measured`).
    pub tolerance: f64,
    /// The difference measured.
    pub measured: f64,
    /// measured <= tolerance.
    pub passed: bool,
}

impl CheckRow {
    fn new(
        check: impl Into<String>,
        against: impl Into<String>,
        tolerance: f64,
        measured: f64,
    ) -> Self {
        Self {
            check: check.into(),
            against: against.into(),
            tolerance,
            measured,
            passed: measured.is_finite() && measured <= tolerance,
        }
    }
}

fn case_of(file: &CaseFile) -> Case {
    // The built-in cases and their variants here are valid by construction; a failure is a bug
    // that the tests of this module would show.
    match Case::from_file(file, "verification") {
        Ok(c) => c,
        Err(e) => panic!("verification case invalid: {e}"),
    }
}

fn run_memory(case: &Case) -> (Summary, MemorySink) {
    let mut sink = MemorySink::default();
    let summary = match simulate::run(case, &mut sink, RunControl::default()) {
        Ok(r) => r.summary,
        Err(e) => panic!("memory sink cannot fail: {e}"),
    };
    (summary, sink)
}

fn builtin(name: &str) -> CaseFile {
    paper_case(name).unwrap_or_else(|| panic!("{name} is a built-in case"))
}

/// Steady unbalance response of the lateral model at a prescribed constant speed against the
/// closed form m_u e W^2 / sqrt((k - (M + m_u) W^2)^2 + (C W)^2).
pub fn steady_unbalance(rpm: f64) -> CheckRow {
    let mut f = builtin("fig5-lateral");
    f.model = ModelName::Lateral;
    f.drive.profile = DriveProfile::PrescribedSpeed;
    f.drive.target_speed_rpm = rpm;
    f.drive.initial_speed_rpm = rpm;
    f.drive.ramp_time_s = 0.0;
    f.solver.end_time_s = 8.0; // the free transient decays as exp(-zeta omega t): e^-24
    let case = case_of(&f);
    let (_, sink) = run_memory(&case);
    let tail: Vec<f64> = sink
        .samples()
        .iter()
        .filter(|s| s.t_s > 7.0)
        .map(|s| s.r_m)
        .collect();
    let r = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    let p = &case.eom.params;
    let w = rpm_to_rad_s(rpm);
    let exact = p.unbalance_mass_kg * p.eccentricity_sq().sqrt() * w * w
        / ((p.lateral_stiffness_n_per_m - p.lateral_mass_kg() * w * w).powi(2)
            + (p.lateral_damping_n_s_per_m * w).powi(2))
        .sqrt();
    CheckRow::new(
        format!("steady unbalance amplitude at {rpm} rpm (lateral, speed prescribed): relative difference"),
        format!("closed form {exact:.6e} m"),
        1e-3,
        (r - exact).abs() / exact,
    )
}

/// The energy balance residual of a paper case relative to its vibration energy scale.
pub fn energy_balance(name: &str) -> CheckRow {
    energy::balance_row(name, &run_memory(&case_of(&builtin(name))).0)
}

/// Each paper case at rtol 1e-7, 1e-9 and 1e-11: R_max (no-rub cases) or first contact time
/// and outcome (rub cases) against the tightest run.
pub fn self_convergence(name: &str) -> Vec<CheckRow> {
    convergence_rows(name, &convergence_runs(name))
}

/// The case at rtol 1e-7, 1e-9 and 1e-11.
fn convergence_runs(name: &str) -> [Summary; 3] {
    [1e-7, 1e-9, 1e-11].map(|rtol| {
        let mut f = builtin(name);
        f.solver.rtol = rtol;
        run_memory(&case_of(&f)).0
    })
}

fn convergence_rows(name: &str, runs: &[Summary; 3]) -> Vec<CheckRow> {
    let [loose, mid, tight] = runs;
    let mut rows = Vec::new();
    match (mid.first_contact_time_s, tight.first_contact_time_s) {
        (Some(a), Some(b)) => {
            rows.push(CheckRow::new(
                format!(
                    "{name}: first contact time at rtol 1e-9 (1e-7 differs by {:.1e} s)",
                    (loose.first_contact_time_s.unwrap_or(f64::NAN) - b).abs()
                ),
                format!("the same run at rtol 1e-11 ({b:.9} s)"),
                1e-6,
                (a - b).abs(),
            ));
            rows.push(CheckRow::new(
                format!(
                    "{name}: outcome at rtol 1e-9 ({}) equals the outcome at 1e-11 ({})",
                    mid.outcome, tight.outcome
                ),
                "the same run at rtol 1e-11",
                0.0,
                if mid.outcome == tight.outcome {
                    0.0
                } else {
                    1.0
                },
            ));
        }
        _ => {
            let e7 = (loose.r_max_m - tight.r_max_m).abs() / tight.r_max_m;
            let e9 = (mid.r_max_m - tight.r_max_m).abs() / tight.r_max_m;
            rows.push(CheckRow::new(
                format!("{name}: R_max at rtol 1e-9, relative (1e-7: {e7:.1e}; error falls {:.0}x per 100x tolerance)", e7 / e9.max(f64::MIN_POSITIVE)),
                format!("the same run at rtol 1e-11 ({:.9e} m)", tight.r_max_m),
                1e-6,
                e9,
            ));
        }
    }
    rows
}

/// The Adams PECE method against DOP853 on a no-rub case: R_max.
pub fn abm_against_dop853(name: &str) -> CheckRow {
    let mut f = builtin(name);
    f.solver.rtol = 1e-10;
    let reference = run_memory(&case_of(&f)).0;
    f.solver.method = crate::case::MethodName::Abm;
    let abm = run_memory(&case_of(&f)).0;
    CheckRow::new(
        format!("{name}: R_max with Adams PECE, rtol 1e-10, relative difference"),
        format!("DOP853 at rtol 1e-10 ({:.9e} m)", reference.r_max_m),
        1e-6,
        (abm.r_max_m - reference.r_max_m).abs() / reference.r_max_m,
    )
}

/// Formats every recorded row as CSV, as `timeseries.csv` would hold it.
#[derive(Default)]
struct CsvBytes {
    columns: Vec<crate::interface::Column>,
    bytes: Vec<u8>,
}

impl RecordSink for CsvBytes {
    fn begin(
        &mut self,
        columns: &[crate::interface::Column],
        _stators: &[crate::interface::StatorInfo],
    ) -> std::io::Result<()> {
        self.columns = columns.to_vec();
        Ok(())
    }
    fn row(&mut self, row: &[f64]) -> std::io::Result<()> {
        let mut line = String::new();
        crate::simulate::write_csv_row(&self.columns, row, &mut line);
        self.bytes.extend_from_slice(line.as_bytes());
        self.bytes.push(b'\n');
        Ok(())
    }
    fn contact(&mut self, c: &ContactRecord) -> std::io::Result<()> {
        self.bytes.extend_from_slice(c.csv_row().as_bytes());
        self.bytes.push(b'\n');
        Ok(())
    }
}

/// The same rub case gives byte-identical records run alone and run two at a time on threads.
pub fn determinism() -> CheckRow {
    let case = case_of(&builtin("fig9-torsion-stiff-rub"));
    let once = |case: &Case| {
        let mut sink = CsvBytes::default();
        match simulate::run(case, &mut sink, RunControl::default()) {
            Ok(_) => sink.bytes,
            Err(e) => panic!("in-memory sink cannot fail: {e}"),
        }
    };
    let alone = once(&case);
    let (a, b) = std::thread::scope(|s| {
        let ha = s.spawn(|| once(&case));
        let hb = s.spawn(|| once(&case));
        (ha.join().unwrap_or_default(), hb.join().unwrap_or_default())
    });
    let differing = [&a, &b].iter().filter(|x| ***x != alone).count();
    CheckRow::new(
        format!(
            "fig9: records of runs on 2 concurrent threads differ from a lone run ({} bytes)",
            alone.len()
        ),
        "bit-identical output",
        0.0,
        differing as f64,
    )
}

/// Every check of the suite (a few seconds on one core).
pub fn all_checks() -> Vec<CheckRow> {
    let mut rows: Vec<CheckRow> = [600.0, 1663.8, 3000.0]
        .into_iter()
        .map(steady_unbalance)
        .collect();
    rows.push(free_rotor_energy());
    // One set of runs per paper case serves both its energy balance (at rtol 1e-9) and its
    // self-convergence.
    let runs: Vec<(&str, [Summary; 3])> = PAPER_CASES
        .iter()
        .map(|(n, _)| (*n, convergence_runs(n)))
        .collect();
    rows.extend(runs.iter().map(|(n, r)| energy::balance_row(n, &r[1])));
    rows.extend(audited_terms_against_quadrature());
    rows.extend(eigenfrequencies());
    rows.extend(cross_coupled_growth_rates());
    rows.extend(unbalance_peak::rows());
    rows.extend(sliding_law_converges());
    for (n, r) in &runs {
        rows.extend(convergence_rows(n, r));
    }
    for n in ["fig5-lateral", "fig8-torsion-stiff", "fig10-cross-coupled"] {
        rows.push(abm_against_dop853(n));
    }
    rows.push(determinism());
    rows.extend(fe::jeffcott_fe());
    rows.extend(fe::against_ross());
    rows.extend(fe_transient::rows());
    rows.extend(fe_reduction::rows());
    rows
}

/// `verification.md`: one row per check.
pub fn to_markdown(rows: &[CheckRow]) -> String {
    let passed = rows.iter().filter(|r| r.passed).count();
    let mut out = format!(
        "# rotorsim verification\n\n{passed} of {} checks pass. Each compares a rotorsim result with an independent number; `measured` is the difference (relative where the check says so), `tolerance` the largest allowed.\n\n| check | against | tolerance | measured | result |\n|---|---|---|---|---|\n",
        rows.len()
    );
    for r in rows {
        out.push_str(&format!(
            "| {} | {} | {:.1e} | {:.2e} | {} |\n",
            r.check.replace('|', "\\|"),
            r.against.replace('|', "\\|"),
            r.tolerance,
            r.measured,
            if r.passed { "pass" } else { "**FAIL**" }
        ));
    }
    out
}
