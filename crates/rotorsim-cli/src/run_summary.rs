//! The console summary that `run` prints after a start-up, for both rotor models.

use rotorsim::simulate::Summary;
use rotorsim::units::{fixed, sci};
use std::path::Path;

/// What the console summary says differently of the two models.
pub(crate) enum SummaryModel {
    /// The paper's 4-DOF rotor; `torsion` is false for the lateral model (no psi).
    Paper { torsion: bool },
    /// A finite-element rotor: `coordinates` integrated of `dofs` DOFs, R_max per probe and
    /// the energy residual against its vibration scale.
    FiniteElement { coordinates: usize, dofs: usize },
}

/// Prints the run's summary `s` and its results directory `dir` on stdout.
pub(crate) fn print_summary(s: &Summary, model: &SummaryModel, dir: &Path) {
    match model {
        SummaryModel::Paper { .. } => outln!("case      {}", s.case),
        SummaryModel::FiniteElement { coordinates, dofs } => outln!(
            "case      {} (finite element, {coordinates} coordinates of {dofs} DOFs)",
            s.case
        ),
    }
    outln!("outcome   {}", s.outcome_description);
    match model {
        SummaryModel::Paper { .. } => outln!(
            "R_max     {} m at t = {} s ({} rpm)",
            sci(s.r_max_m, 4),
            fixed(s.t_at_r_max_s, 4),
            fixed(s.speed_at_r_max_rpm, 1)
        ),
        SummaryModel::FiniteElement { .. } => {
            for p in &s.probes {
                outln!(
                    "R_max     {} m at {} t = {} s ({} rpm)",
                    sci(p.r_max_m, 4),
                    p.probe,
                    fixed(p.t_at_r_max_s, 4),
                    fixed(p.speed_at_r_max_rpm, 1)
                );
            }
        }
    }
    if s.contact_count == 0 {
        outln!("contacts  0");
    } else {
        outln!(
            "contacts  {} ({} s in contact)",
            s.contact_count,
            sci(s.contact_time_s, 4)
        );
    }
    if let SummaryModel::Paper { torsion: false } = model {
        outln!("psi_max   none (the lateral model has no torsion)");
    } else {
        outln!("psi_max   {} rad", sci(s.psi_max_abs_rad, 4));
    }
    outln!(
        "speed     {} rpm at t = {} s",
        fixed(s.final_speed_rpm, 1),
        fixed(s.stop_time_s, 4)
    );
    match model {
        SummaryModel::Paper { .. } => outln!(
            "energy    motor work {} J, residual {} J",
            sci(s.energy.term("motor_work_j"), 6),
            sci(s.energy.residual_j, 3)
        ),
        SummaryModel::FiniteElement { .. } => outln!(
            "energy    motor work {} J, residual {} J of vibration scale {} J",
            sci(s.energy.term("motor_work_j"), 6),
            sci(s.energy.residual_j, 3),
            sci(s.energy.vibration_scale_j, 3)
        ),
    }
    if let Some(r) = &s.reduction {
        outln!(
            "reduction error estimate {} (tolerance {}; {} at {} rpm, steady unbalance response against the full order)",
            sci(r.relative_error, 2),
            sci(r.tolerance, 0),
            r.probe,
            fixed(r.speed_rpm, 0)
        );
    }
    outln!(
        "solver    {} rtol {}: {} steps, {} rejected, {} rhs calls, {} events, {} s",
        s.solver.method,
        sci(s.solver.rtol, 0),
        s.solver.steps,
        s.solver.rejected,
        s.solver.rhs_calls,
        s.solver.events,
        fixed(s.wall_time_s, 3)
    );
    outln!("results   {}", dir.display());
}
