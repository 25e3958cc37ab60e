//! Energy checks that can see every audited term: the balance residual against the vibration
//! energy scale (not the rigid-body spin energy, which is about 1e8 times larger), and each
//! audited term against its own integral recomputed from a fine sampling of the dense output.

use super::{builtin, case_of, run_memory, CheckRow};
use crate::case::{CaseFile, DriveProfile};
use crate::model::state;
use crate::simulate::{self, MemorySink, RunControl, Sample, Summary};
use crate::units::rpm_to_rad_s;

/// The largest residual allowed relative to the vibration scale: 1e-4, or a hundredth of the
/// smallest audited term, whichever is smaller, so that dropping any term fails the check.
pub(crate) fn balance_tolerance(s: &Summary) -> f64 {
    let scale = s.energy.vibration_scale_j;
    match s.energy.smallest_audited_term_j() {
        Some(small) if scale > 0.0 => (1e-2 * small / scale).min(1e-4),
        _ => 1e-4,
    }
}

/// The energy balance residual of a run relative to its vibration energy scale.
pub(crate) fn balance_row(name: &str, s: &Summary) -> CheckRow {
    let e = &s.energy;
    CheckRow::new(
        format!(
            "{name}: energy balance residual / vibration energy scale {:.3e} J ({}; smallest audited term {:.2e} J)",
            e.vibration_scale_j,
            s.outcome,
            e.smallest_audited_term_j().unwrap_or(0.0)
        ),
        "motor work = kinetic + strain + dissipated - cross-coupling work - friction work",
        balance_tolerance(s),
        e.residual_j.abs() / e.vibration_scale_j.max(f64::MIN_POSITIVE),
    )
}

/// A free rotor (no drive, damping or rub) keeps its energy: the audit residual relative to
/// its vibration energy.
pub fn free_rotor_energy() -> CheckRow {
    let mut f = builtin("fig8-torsion-stiff");
    f.rotor.lateral_damping_ratio = 0.0;
    f.rotor.torsional_damping_ratio = 0.0;
    f.rotor.unbalance_mass_kg = 0.05;
    f.drive.profile = DriveProfile::ConstantTorque;
    f.drive.torque_nm = Some(0.0);
    f.drive.initial_speed_rpm = 3000.0;
    f.solver.end_time_s = 1.0;
    f.solver.rtol = 1e-12;
    let (s, _) = run_memory(&case_of(&f));
    CheckRow::new(
        format!(
            "undamped free rotor, 1 s: energy change / vibration energy {:.3e} J",
            s.energy.vibration_scale_j
        ),
        "conservation of eq (8) + (9)",
        1e-6,
        s.energy.residual_j.abs() / s.energy.vibration_scale_j,
    )
}

/// Trapezoidal integral of `f` over consecutive samples.
fn integral(samples: &[Sample], f: impl Fn(&Sample) -> f64) -> f64 {
    samples
        .windows(2)
        .map(|w| 0.5 * (w[1].t_s - w[0].t_s) * (f(&w[0]) + f(&w[1])))
        .sum()
}

/// The stretch of fig11 (cross-coupling, torsion, rub with the paper's friction law) from
/// 3.5 s to 4.0 s, its first 40 or so contacts, recorded every 2 us; the audit integrals
/// start from zero at 3.5 s.
fn fine_rub_stretch() -> (CaseFile, Summary, MemorySink) {
    let mut f = builtin("fig11-cross-coupled-rub");
    f.solver.end_time_s = 3.5;
    f.solver.rtol = 1e-11;
    let mut lead = MemorySink::default();
    let start = match simulate::run(&case_of(&f), &mut lead, RunControl::default()) {
        Ok(r) => r.final_state,
        Err(e) => panic!("memory sink cannot fail: {e}"),
    };
    let mut y0 = start;
    for slot in &mut y0[state::MOTOR_WORK..] {
        *slot = 0.0;
    }
    f.solver.end_time_s = 0.5;
    f.solver.output_step_s = 2e-6;
    let mut sink = MemorySink::default();
    let control = RunControl {
        initial_state: Some(y0.to_vec()),
        ..RunControl::default()
    };
    let summary = match simulate::run(&case_of(&f), &mut sink, control) {
        Ok(r) => r.summary,
        Err(e) => panic!("memory sink cannot fail: {e}"),
    };
    (f, summary, sink)
}

/// Each audited term against its integrand written out here from the case's parameters and
/// the recorded samples: c |Z'|^2, c_T psi'^2, k_XY (X Y' - Y X') with k_XY = c lambda theta',
/// -mu k_s (R - Delta) v_rel with v_rel = R_D (theta' + psi') + (X Y' - Y X') / R, and the
/// ramp's constant torque J_rb Omega_max / T times theta'.
pub fn audited_terms_against_quadrature() -> Vec<CheckRow> {
    let (file, s, sink) = fine_rub_stretch();
    let case = case_of(&file);
    let p = &case.eom.params;
    let c = p.lateral_damping_n_s_per_m;
    let c_t = p.torsional_damping_nm_s_per_rad;
    let lambda = p.cross_coupling.map_or(0.0, |cc| cc.lambda);
    let stator = match p.stator {
        Some(st) => st,
        None => panic!("fig11 has a stator"),
    };
    let w = |r: &Sample| rpm_to_rad_s(r.speed_rpm);
    let whirl = |r: &Sample| r.x_m * r.y_dot_m_s - r.y_m * r.x_dot_m_s;
    let torque = p.rigid_inertia_kg_m2() * rpm_to_rad_s(file.drive.target_speed_rpm)
        / file.drive.ramp_time_s;
    let samples = &sink.samples();
    let terms = [
        (
            "bearing dissipation",
            "integral of c |Z'|^2",
            s.energy.term("bearing_dissipated_j"),
            integral(samples, |r| c * (r.x_dot_m_s.powi(2) + r.y_dot_m_s.powi(2))),
        ),
        (
            "torsional dissipation",
            "integral of c_T psi'^2",
            s.energy.term("torsional_dissipated_j"),
            integral(samples, |r| c_t * r.psi_dot_rad_s.powi(2)),
        ),
        (
            "cross-coupling work",
            "integral of c lambda theta' (X Y' - Y X')",
            s.energy.term("cross_coupling_work_j"),
            integral(samples, |r| c * lambda * w(r) * whirl(r)),
        ),
        (
            "friction work",
            "integral of -mu k_s (R - Delta) v_rel",
            s.energy.term("friction_work_j"),
            integral(samples, |r| {
                if !r.in_contact {
                    return 0.0;
                }
                let v_rel = p.disk_radius_m * (w(r) + r.psi_dot_rad_s) + whirl(r) / r.r_m;
                -stator.friction_coefficient
                    * stator.stiffness_n_per_m
                    * (r.r_m - stator.clearance_m)
                    * v_rel
            }),
        ),
        (
            "motor work",
            "integral of J_rb (Omega_max / T) theta'",
            s.energy.term("motor_work_j"),
            integral(samples, |r| torque * w(r)),
        ),
    ];
    let mut rows: Vec<CheckRow> = terms
        .into_iter()
        .map(|(what, against, audited, recomputed)| {
            CheckRow::new(
                format!(
                    "fig11 3.5-4.0 s ({} contacts): audited {what} {audited:.6e} J, relative difference",
                    s.contact_count
                ),
                format!("{against} over samples every 2 us ({recomputed:.6e} J)"),
                1e-4,
                (audited - recomputed).abs() / recomputed.abs().max(f64::MIN_POSITIVE),
            )
        })
        .collect();
    rows.push(CheckRow::new(
        "fig11 3.5-4.0 s: the stretch rubs (contact onsets)",
        "at least 10",
        0.0,
        if s.contact_count >= 10 { 0.0 } else { 1.0 },
    ));
    rows
}
