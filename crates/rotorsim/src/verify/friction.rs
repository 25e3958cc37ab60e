//! The sliding friction law converges as its regularisation width shrinks.

use super::{builtin, case_of, run_memory, CheckRow};
use crate::case::FrictionLawName;
use crate::simulate::Summary;

/// fig9 with the dry-whip and runaway rules raised, to 5.3 s (the rim's sliding nearly stops
/// in the whip after 5.2 s), under the sliding law of width `v_eps`.
fn raised_fig9(v_eps: f64) -> Summary {
    let mut f = builtin("fig9-torsion-stiff-rub");
    if let Some(st) = f.stator.as_mut() {
        st.friction_law = FrictionLawName::Sliding;
        st.sliding_velocity_scale_m_s = v_eps;
    }
    f.stop.dry_whip_contact_s = 100.0;
    f.stop.runaway_clearance_multiple = 1000.0;
    f.solver.end_time_s = 5.3;
    run_memory(&case_of(&f)).0
}

/// R_max and the final speed at v_eps = 1e-1, 1e-2 and 1e-3 m/s: the change from 1e-2 to
/// 1e-3 must be under a fifth of the change from 1e-1 to 1e-2 (a first-order law gives a
/// tenth), so that the limit v_eps -> 0 exists and the default 1e-3 is near it.
pub fn sliding_law_converges() -> Vec<CheckRow> {
    let [a, b, c] = [1e-1, 1e-2, 1e-3].map(raised_fig9);
    let ratio = |f: fn(&Summary) -> f64| {
        let (d1, d2) = ((f(&b) - f(&a)).abs(), (f(&c) - f(&b)).abs());
        (d2 / d1.max(f64::MIN_POSITIVE), d2 / f(&c).abs())
    };
    let mut rows = Vec::new();
    for (what, f) in [
        ("R_max", (|s: &Summary| s.r_max_m) as fn(&Summary) -> f64),
        ("final speed", |s: &Summary| s.final_speed_rpm),
    ] {
        let (r, rel) = ratio(f);
        rows.push(CheckRow::new(
            format!(
                "sliding law, fig9 past the whip to 5.3 s: {what} change from v_eps 1e-2 to 1e-3 m/s ({rel:.1e} relative) / change from 1e-1 to 1e-2 ({:.6e}, {:.6e}, {:.6e})",
                f(&a), f(&b), f(&c)
            ),
            "convergence as v_eps -> 0 (first order: 0.1)",
            0.2,
            r,
        ));
    }
    rows
}
